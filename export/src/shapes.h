#pragma once
// The 3D shapes every solid-writing exporter shares: a prism per space (floor, ceiling and
// one wall face per polygon edge, outward), door and window rectangles placed in the wall
// face they open, and the building's exterior prism. Built directly in the output frame and
// already rounded to the written precision, so what a writer prints is exactly what the
// solid checks saw: no rounding can reopen a closed shell.
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "indoorkit/navmodel/model.h"
#include "indoorkit/navmodel/report.h"
#include "indoorkit/navmodel/solid.h"

namespace indoorkit::exporter {

/// Local model coordinates -> the coordinates a format writes (projected CRS, or the local
/// frame when the model is not georeferenced), rounded to `decimals`.
class Frame {
 public:
  static Frame Projected(const Georeference& geo, int decimals = 3);
  static Frame Local(int decimals = 4);
  /// Projected if the building is georeferenced, else local (and a finding saying so).
  static Frame For(const Building& b, const std::string& format, Report* report);

  Vec2 MapXY(const Vec2& local) const;
  double MapZ(double local_z) const;
  Vec3 Map(const Vec3& local) const { Vec2 p = MapXY(local.head<2>()); return Vec3(p.x(), p.y(), MapZ(local.z())); }
  double Round(double v) const;
  int decimals() const { return decimals_; }
  bool projected() const { return geo_.has_value(); }
  const Georeference* georeference() const { return geo_ ? &*geo_ : nullptr; }

 private:
  std::optional<Georeference> geo_;
  int decimals_ = 3;
  double h0_ = 0;
};

enum class SurfaceKind { kFloor, kCeiling, kInteriorWall, kGround, kRoof, kOuterWall };
const char* SurfaceKindName(SurfaceKind k);

struct OpeningFace {
  const Opening* opening = nullptr;
  int host = -1;          ///< index of the wall face in SpaceShape::faces
  bool primary = false;   ///< the space that owns the opening's geometry (space_a if placed there)
  Face face;              ///< in the host face's plane, same orientation
};

struct SpaceShape {
  const Storey* storey = nullptr;
  const Space* space = nullptr;
  double z0 = 0, z1 = 0;              ///< output frame
  Shell faces;                        ///< [0] floor, [1] ceiling, then walls
  std::vector<SurfaceKind> kinds;     ///< per face
  std::vector<OpeningFace> openings;  ///< doors, windows and exits in this space's walls
};

struct BuildingShape {
  Shell exterior;                    ///< empty if the building has no footprint
  std::vector<SurfaceKind> exterior_kinds;
  double z_min = 0, z_max = 0;       ///< output frame
  std::vector<SpaceShape> spaces;    ///< storeys in index order, spaces in model order
  size_t openings_placed = 0, openings_skipped = 0;
};

/// Builds all shapes; spaces whose polygon collapses at the written precision and openings
/// that fit no wall face are left out with a finding (EXPORT_SPACE_SKIPPED,
/// EXPORT_OPENING_SKIPPED).
BuildingShape BuildShapes(const Building& b, const Frame& frame, Report* report);

/// The bounding box of every written vertex (zero when there is none).
void ShapeBounds(const BuildingShape& shape, Vec3* lo, Vec3* hi);

/// Throws InputError naming the element if any coordinate or height of the model is NaN or
/// infinite: such a model is refused, never written.
void CheckFinite(const Building& b);

/// Unique, stable XML ids (NCName): the model id with characters outside the NCName set
/// replaced by '_', a prefix if it does not start with a letter, a suffix if already taken.
class IdMaker {
 public:
  std::string Make(const std::string& wanted);
 private:
  std::set<std::string> used_;
};


}  // namespace indoorkit::exporter
