// Polygon boolean operations through Boost.Geometry, kept to this one translation unit so
// its heavy templates are compiled once.
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>

#include "indoorkit/navmodel/geometry.h"

namespace bg = boost::geometry;

namespace indoorkit {
namespace {

// Counter-clockwise, open rings: the same contract as ours.
using BPoint = bg::model::d2::point_xy<double>;
using BPolygon = bg::model::polygon<BPoint, /*ClockWise=*/false, /*Closed=*/false>;
using BMulti = bg::model::multi_polygon<BPolygon>;

BPolygon ToBoost(const Polygon& p) {
  BPolygon out;
  for (const auto& v : p.outer) out.outer().emplace_back(v.x(), v.y());
  for (const auto& h : p.holes) {
    out.inners().emplace_back();
    for (const auto& v : h) out.inners().back().emplace_back(v.x(), v.y());
  }
  bg::correct(out);
  return out;
}

Ring FromBoost(const bg::model::ring<BPoint, false, false>& r) {
  Ring out;
  for (const auto& p : r) out.emplace_back(p.x(), p.y());
  return out;
}

}  // namespace

double IntersectionArea(const Polygon& a, const Polygon& b) {
  if (a.outer.size() < 3 || b.outer.size() < 3) return 0;
  if (!Bounds(a).Intersects(Bounds(b))) return 0;
  BMulti out;
  try {
    bg::intersection(ToBoost(a), ToBoost(b), out);
  } catch (const std::exception&) {
    return 0;  // invalid input (self-crossing rings): scored as no overlap
  }
  return bg::area(out);
}

double IntersectionOverUnion(const Polygon& a, const Polygon& b) {
  const double inter = IntersectionArea(a, b);
  const double uni = Area(a) + Area(b) - inter;
  return uni > 0 ? inter / uni : 0;
}

std::vector<Polygon> Union(const std::vector<Polygon>& polygons) {
  BMulti acc;
  for (const auto& p : polygons) {
    if (p.outer.size() < 3) continue;
    BMulti next;
    bg::union_(acc, ToBoost(p), next);
    acc.swap(next);
  }
  std::vector<Polygon> out;
  for (const auto& bp : acc) {
    Polygon p;
    p.outer = FromBoost(bp.outer());
    for (const auto& h : bp.inners()) p.holes.push_back(FromBoost(h));
    Orient(&p);
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace indoorkit
