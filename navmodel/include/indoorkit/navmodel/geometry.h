#pragma once
/// \brief 2D geometry on the local frame: rings, polygons with holes, and the predicates
/// the validator, the generator and the evaluation share.
///
/// Contract (as earcut spells out): a Ring is a list of vertices WITHOUT the closing repeat;
/// outer rings are counter-clockwise and holes clockwise in the local (east-north) frame.
#include <Eigen/Core>
#include <vector>

namespace indoorkit {

using Vec2 = Eigen::Vector2d;
using Ring = std::vector<Vec2>;

struct Polygon {
  Ring outer;
  std::vector<Ring> holes;
};

struct Box2 {
  Vec2 min{0, 0};
  Vec2 max{0, 0};
  bool Intersects(const Box2& o, double pad = 0) const {
    return min.x() <= o.max.x() + pad && o.min.x() <= max.x() + pad &&
           min.y() <= o.max.y() + pad && o.min.y() <= max.y() + pad;
  }
};

/// Shoelace area, positive for counter-clockwise rings.
double SignedArea(const Ring& ring);
/// Outer area minus holes' areas (absolute values).
double Area(const Polygon& polygon);
double Perimeter(const Ring& ring);
/// Area centroid (holes subtracted). Falls back to the vertex mean for degenerate polygons.
Vec2 Centroid(const Polygon& polygon);
Box2 Bounds(const Ring& ring);
Box2 Bounds(const Polygon& polygon);

/// Even-odd point-in-ring test; points on the boundary may go either way.
bool PointInRing(const Vec2& p, const Ring& ring);
/// Inside the outer ring and outside every hole.
bool PointInPolygon(const Vec2& p, const Polygon& polygon);

double DistancePointSegment(const Vec2& p, const Vec2& a, const Vec2& b);
/// Distance from p to the nearest edge of any ring of the polygon.
double DistanceToBoundary(const Vec2& p, const Polygon& polygon);
/// True if closed segments ab and cd share a point (collinear overlaps included).
bool SegmentsIntersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);
/// True if the ring crosses or touches itself anywhere except between consecutive edges.
bool RingSelfIntersects(const Ring& ring);
/// Splits a ring that crosses or touches itself into simple loops: intersections become
/// vertices, and each time the walk returns to a point already on it the loop closed there
/// is cut off. Loops of (almost) no area are dropped; the rest keep their direction, so a
/// figure-eight gives one counter-clockwise and one clockwise loop. A simple ring comes
/// back unchanged. O(n^2), for repairs, not hot paths.
std::vector<Ring> SplitSelfIntersections(const Ring& ring, double tol_m = 1e-9);
/// Returns a copy with consecutive duplicate vertices (closer than tol_m) and a closing
/// repeat removed.
Ring RemoveDuplicateVertices(const Ring& ring, double tol_m = 1e-9);
/// Removes vertices whose two edges are collinear within tol_m (distance of the vertex to
/// the line through its neighbours).
Ring RemoveCollinearVertices(const Ring& ring, double tol_m = 1e-9);
/// Makes the outer ring counter-clockwise and the holes clockwise.
void Orient(Polygon* polygon);
/// A point well inside the polygon (for labels and graph anchors): the centroid if it is
/// inside, otherwise the interior point farthest from the boundary on a scan grid.
Vec2 InteriorPoint(const Polygon& polygon);

/// Dominant edge direction modulo 90 degrees (length-weighted mean of 4 x edge angle), in
/// [0, pi/2): the "wall axis" of a rectilinear outline.
double DominantAxisRad(const Ring& ring);

/// Applies p' = R(angle) p + t to every vertex.
Polygon Transformed(const Polygon& polygon, double angle_rad, const Vec2& t);
Ring Transformed(const Ring& ring, double angle_rad, const Vec2& t);

/// Polygon boolean operations (Boost.Geometry, one translation unit).
double IntersectionArea(const Polygon& a, const Polygon& b);
double IntersectionOverUnion(const Polygon& a, const Polygon& b);
/// Union of many polygons; the result's polygons are oriented per the contract above.
std::vector<Polygon> Union(const std::vector<Polygon>& polygons);

}  // namespace indoorkit
