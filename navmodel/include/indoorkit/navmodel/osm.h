#pragma once
/// \brief OSM XML 0.6: building shells and IndoorOSM parts, read safely with libxml2
/// (no network, no entity expansion, no DTD), and written back.
///
/// Building ways and `type=multipolygon|building` relations with `building=*` become shells;
/// every tag is kept. Multipolygon rings are assembled from their member ways whatever the
/// roles say (roles are checked against containment and mismatches reported). Broken data
/// (missing nodes or ways, unclosed rings) is reported with codes 10xx and survived.
/// Files with no `building=*` but an IndoorOSM level outline (`level` + `level:usage`) or
/// Simple Indoor Tagging parts use those as the shell (reported as OSM_INDOOR_OUTLINE_USED).
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "indoorkit/navmodel/geometry.h"
#include "indoorkit/navmodel/report.h"

namespace indoorkit {

using OsmTags = std::map<std::string, std::string>;

/// A polygon in WGS84: x = lon, y = lat. Outer ring counter-clockwise.
struct GeoPolygon {
  Ring outer;
  std::vector<Ring> holes;
};

struct OsmBuilding {
  std::string osm_type;  ///< "way" or "relation"
  int64_t osm_id = 0;
  OsmTags tags;
  std::vector<GeoPolygon> parts;  ///< one per outer ring
  /// "osm" for building=*, "indoor-outline" when taken from an IndoorOSM level outline.
  std::string origin = "osm";
  std::string Key() const { return osm_type + "/" + std::to_string(osm_id); }
  double AreaM2() const;     ///< on a local tangent plane at the centroid
  Vec2 CentroidLonLat() const;
};

/// An indoor part (IndoorOSM `buildingpart=*` or Simple Indoor Tagging `indoor=room|...`).
struct OsmIndoorPart {
  int64_t osm_id = 0;
  OsmTags tags;
  GeoPolygon polygon;
  std::string kind;  ///< "room", "corridor", "stairs", "area", ...
};

struct OsmDoor {
  int64_t osm_id = 0;
  Vec2 lon_lat{0, 0};
  OsmTags tags;
};

struct OsmData {
  std::string source;  ///< the file (or name) it was read from, for messages
  std::vector<OsmBuilding> buildings;  ///< with geometry, sorted by (type, id)
  /// Tagged building=* but without usable geometry ("relation/318560"); each is reported.
  std::vector<std::string> dropped_buildings;
  std::vector<OsmIndoorPart> indoor_parts;
  std::vector<OsmDoor> doors;
  size_t node_count = 0, way_count = 0, relation_count = 0;
  std::optional<Box2> bounds;  ///< from <bounds>, lon/lat
};

struct OsmReadOptions {
  /// A way whose ends are this close (metres) is closed and reported as repaired.
  double close_gap_m = 1.0;
  /// Rings smaller than this (slivers, single points) are dropped and reported.
  double min_area_m2 = 1.0;
  void Check() const;
};

/// Throws IoError / ParseError (not XML, not an <osm> root, version other than 0.6).
OsmData ReadOsm(const std::string& path, const OsmReadOptions& options = {},
                Report* report = nullptr);
OsmData ReadOsmFromString(const std::string& xml, const std::string& name = "<memory>",
                          const OsmReadOptions& options = {}, Report* report = nullptr);

/// A WGS84 polygon on the local tangent plane of `geo` (see georef.h).
class Georeference;
Polygon LocalPolygon(const GeoPolygon& polygon, const Georeference& geo);

/// Choose a building: by "way/123", "relation/45", or a bare id (ways first).
/// Throws InputError if there is none.
const OsmBuilding& SelectBuildingById(const OsmData& data, const std::string& id);
/// The building containing the point, otherwise the nearest within max_distance_m
/// (boundary distance). Throws InputError naming the distance to the nearest otherwise.
const OsmBuilding& SelectBuildingNear(const OsmData& data, double lat_deg, double lon_deg,
                                      double max_distance_m = 50.0);

/// A minimal OSM document to write: nodes and ways with tags (used for generated
/// neighbourhoods and the OSM exports). Ids are written as given.
struct OsmNodeOut {
  int64_t id;
  double lat, lon;
  OsmTags tags;
};
struct OsmWayOut {
  int64_t id;
  std::vector<int64_t> nodes;
  OsmTags tags;
};
struct OsmRelationMemberOut {
  std::string type;  ///< "node", "way", "relation"
  int64_t ref;
  std::string role;
};
struct OsmRelationOut {
  int64_t id;
  std::vector<OsmRelationMemberOut> members;
  OsmTags tags;
};
struct OsmDocument {
  std::string generator = "IndoorKit";
  bool upload = true;  ///< false writes upload="never" (JOSM)
  std::vector<OsmNodeOut> nodes;
  std::vector<OsmWayOut> ways;
  std::vector<OsmRelationOut> relations;
};
/// XML text of the document, coordinates with 8 decimals, attribute values escaped.
std::string OsmToXml(const OsmDocument& doc);

}  // namespace indoorkit
