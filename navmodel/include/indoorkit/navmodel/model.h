#pragma once
/// \brief The indoor model (DESIGN §3): Building → Storey → Space, Wall, Opening, Stair.
///
/// All geometry is in the local frame (metres, east-north-up, origin at the footprint centroid
/// at ground level); the Georeference ties that frame to WGS84 and a projected CRS.
/// Every element carries Provenance. Ids are strings, unique within the building.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "indoorkit/navmodel/geometry.h"
#include "indoorkit/navmodel/georef.h"

namespace indoorkit {

using Attributes = std::map<std::string, std::string>;

enum class Source { kPlan, kOsm, kTrace, kOcr, kScan, kUser, kGenerator };
const char* SourceName(Source s);
bool ParseSource(const std::string& name, Source* out);

struct Provenance {
  Source source = Source::kUser;
  std::vector<std::string> evidence;  ///< ids of the evidence (file names, trace ids, ...)
  double confidence = 1.0;            ///< 0..1
};

enum class SpaceKind { kRoom, kCorridor, kStairs, kElevator, kShaft, kUnknown };
constexpr int kSpaceKindCount = 6;  ///< the kinds above, kUnknown the last
static_assert(int(SpaceKind::kUnknown) + 1 == kSpaceKindCount);
const char* SpaceKindName(SpaceKind k);
bool ParseSpaceKind(const std::string& name, SpaceKind* out);

struct Space {
  std::string id;
  SpaceKind kind = SpaceKind::kUnknown;
  Polygon polygon;   ///< inner wall faces
  std::string ref;   ///< room number as signed ("2.041"), may be empty
  std::string name;  ///< "Office", "WC", may be empty
  int occupants = -1;  ///< -1 = unknown
  Attributes attributes;
  Provenance provenance;
};

/// What a person reads on the door: the room number, else the name, else the id.
std::string SpaceLabel(const Space& s);

struct Wall {
  std::string id;
  Vec2 start{0, 0};  ///< centre line
  Vec2 end{0, 0};
  double thickness_m = 0.2;
  double height_m = 0;  ///< 0 = storey height
  bool exterior = false;
  std::string left_space;   ///< space on the left of start→end; empty = outside / none
  std::string right_space;
  Attributes attributes;
  Provenance provenance;
  double Length() const { return (end - start).norm(); }
};

enum class OpeningKind { kDoor, kWindow, kExit };
const char* OpeningKindName(OpeningKind k);
bool ParseOpeningKind(const std::string& name, OpeningKind* out);

struct Opening {
  std::string id;
  OpeningKind kind = OpeningKind::kDoor;
  std::string wall;   ///< id of the wall it sits in, may be empty if unknown
  Vec2 centre{0, 0};
  double width_m = 0.9;
  double height_m = 2.1;
  double sill_m = 0;
  std::string space_a;  ///< the spaces it joins; empty = outside
  std::string space_b;
  Attributes attributes;
  Provenance provenance;
};

struct Stair {
  std::string id;
  std::string space;  ///< id of the stairs space on the lower storey
  int steps = 0;
  double riser_m = 0.17;
  double tread_m = 0.29;
  int from_storey = 0;  ///< storey indices joined
  int to_storey = 1;
  Provenance provenance;
};

/// Where a person stands, e.g. a plan's "you are here" marker.
struct Viewpoint {
  Vec2 position{0, 0};
  double facing_deg = 0;  ///< compass bearing, clockwise from north (local +y)
};

/// An escape route as drawn on an evacuation plan (a polyline in the local frame, in the
/// direction drawn where known). Evidence for comparing computed evacuation routes.
struct EscapeRoute {
  std::vector<Vec2> line;
  bool directed = false;  ///< true: the line runs the way the plan's arrow points
  Provenance provenance;
};

struct Storey {
  int index = 0;  ///< 0 = ground, negative below
  std::string name;
  double elevation_m = 0;  ///< floor level above the building's ground
  double height_m = 3.0;   ///< floor to floor
  std::vector<Space> spaces;
  std::vector<Wall> walls;
  std::vector<Opening> openings;
  std::vector<Stair> stairs;
  std::optional<Viewpoint> viewpoint;
  std::vector<EscapeRoute> escape_routes;  ///< as drawn on a plan; empty for most models
  Attributes attributes;

  const Space* FindSpace(const std::string& id) const;
  const Wall* FindWall(const std::string& id) const;
};

struct Building {
  std::string id;
  std::string name;
  std::optional<Georeference> georeference;  ///< absent: not georeferenced
  Polygon footprint;  ///< outer face of the exterior walls, local frame
  std::vector<Storey> storeys;
  Attributes attributes;  ///< free, e.g. addr:street from OSM
  Provenance provenance;

  const Storey* FindStorey(int index) const;
  /// The space with this id on any storey (ids are unique within the building), or null.
  const Space* FindSpace(const std::string& id) const;
  /// The storeys in index order (the model keeps them in any order).
  std::vector<const Storey*> StoreysByIndex() const;
  size_t SpaceCount() const;
};

}  // namespace indoorkit
