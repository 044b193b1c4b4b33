#pragma once
/// \brief Boundary representations of solids (a shell of planar polygons in 3D) and the
/// geometric validation of ISO 19107 solids as val3dity does it, with val3dity's error codes.
///
/// Used to check every solid an exporter writes after reading it back from the file, so a
/// defect in any writer (or in the model) is caught where it ends up.
/// \code
///   Shell shell = ExtrudePolygon(space.polygon, 0.0, 3.0);
///   for (const auto& e : ValidateShell(shell)) std::cout << e.code << " " << e.message << "\n";
///   double v = ShellVolume(shell);   // > 0 for an outward-oriented shell
/// \endcode
#include <Eigen/Core>
#include <string>
#include <vector>

#include "indoorkit/navmodel/geometry.h"

namespace indoorkit {

using Vec3 = Eigen::Vector3d;
/// A ring in 3D, without the closing repeat (as Ring in 2D).
using Ring3 = std::vector<Vec3>;

/// A planar polygon in 3D: its normal, by the right-hand rule on `outer`, points out of the
/// solid it bounds; holes run the other way.
struct Face {
  Ring3 outer;
  std::vector<Ring3> holes;
};

using Shell = std::vector<Face>;

/// val3dity's error codes (https://val3dity.readthedocs.io/en/latest/errors/), the subset
/// that applies to single-shell solids.
enum class SolidError : int {
  kTooFewPoints = 101,
  kConsecutivePointsSame = 102,
  kRingSelfIntersection = 104,
  kIntersectionRings = 201,
  kNonPlanarDistancePlane = 203,
  kInnerRingOutside = 206,
  kTooFewPolygons = 301,
  kShellNotClosed = 302,
  kNonManifoldCase = 303,
  kMultipleConnectedComponents = 305,
  kPolygonWrongOrientation = 307,
  kWrongOrientationShell = 405,
};

struct SolidFinding {
  SolidError code;
  int face = -1;  ///< index of the face concerned, -1 for the whole shell
  std::string message;
};

struct SolidCheckOptions {
  double planarity_tolerance_m = 0.01;  ///< max distance of a vertex from the face's plane
  double snap_tolerance_m = 0.0005;     ///< vertices closer than this are the same vertex
};

/// Checks rings (1xx), polygons (2xx) and the shell (3xx, 405). Empty result: valid.
std::vector<SolidFinding> ValidateShell(const Shell& shell, const SolidCheckOptions& options = {});

/// Signed volume by the divergence theorem: positive when the faces point outwards.
double ShellVolume(const Shell& shell);
/// Area of one planar face (holes subtracted).
double FaceArea(const Face& face);
/// Unit normal of a face's outer ring (Newell's method); zero for a degenerate ring.
Vec3 FaceNormal(const Face& face);

/// 2D coordinates of a ring in the plane with normal `n`: the axis n is largest along is
/// dropped, keeping the orientation (counter-clockwise seen along +n stays counter-clockwise).
Ring ProjectToPlane(const Ring3& ring, const Vec3& n);

/// The prism over a 2D polygon from z0 to z1 (z1 > z0): bottom (normal down), top (normal
/// up), one vertical quad per edge of the outer ring and of every hole, all outward.
/// The polygon is oriented first (outer counter-clockwise, holes clockwise).
Shell ExtrudePolygon(const Polygon& polygon, double z0, double z1);

}  // namespace indoorkit
