#pragma once
/// \brief The world generator: a building with known truth, its evacuation-plan sheet in one
/// of several visual styles, a photograph of that sheet on a wall, and the OSM neighbourhood.
///
/// Seeded and deterministic: the same options give byte-identical files.
/// \code
///   indoorkit::samples::WorldOptions opt;
///   opt.seed = 7;
///   auto world = indoorkit::samples::GenerateWorld(opt);
///   indoorkit::samples::WriteWorld(world, "out/world7");
/// \endcode
/// Files written by WriteWorld (docs/generator.md):
///   truth.indoor.json  the building (native format, local frame, georeferenced)
///   sheet.png          the clean plan sheet as printed
///   photo.jpg          the photograph of the sheet hanging behind glass
///   neighbourhood.osm  the footprint as digitised from imagery, plus distractor buildings
///   world.json         metadata: style, transforms (sheet_from_local, image_from_sheet,
///                      lens), symbols, labels, escape routes, the OSM id of the building
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "indoorkit/navmodel/model.h"
#include "indoorkit/navmodel/report.h"

namespace indoorkit::samples {

/// The plan styles, in the order seeds cycle through them: "din", "fr", "ru", "cad".
const std::vector<std::string>& PlanStyles();
/// The building shapes: "rect", "L", "U", "T", "E", "courtyard", "ring".
const std::vector<std::string>& BuildingShapes();

struct WorldOptions {
  uint64_t seed = 1;
  std::string style;        ///< empty: PlanStyles()[(seed - 1) % 4]
  std::string shape;        ///< empty: drawn from the seed
  int storeys = 0;          ///< 0: drawn, 1..4
  int plan_storey = -1;     ///< storey whose plan is drawn; -1: drawn
  double photo_megapixels = 12.0;  ///< size of the photograph (4:3)
  bool photo = true;        ///< false: no photograph (faster; sheet and truth only)
  std::optional<double> lat_deg, lon_deg;  ///< place the building here; default: drawn
  void Check() const;
};

struct World {
  WorldOptions options;
  std::string style;
  Building building;  ///< truth, local frame
  int plan_storey = 0;
  std::string osm_building_key;  ///< "way/123": the building in neighbourhood.osm
  std::vector<uint8_t> sheet_png;
  std::vector<uint8_t> photo_jpg;  ///< empty when options.photo is false
  std::string osm_xml;
  std::string metadata_json;
  /// The ids of the plan storey's spaces whose ref the sheet prints (rooms too small for a
  /// label at the sheet's type size have none): what a reader of the plan can know.
  std::vector<std::string> refs_shown;
};

/// Throws CheckError on bad options.
World GenerateWorld(const WorldOptions& options, Report* report = nullptr);

/// Writes the files listed above into `dir` (created if missing), each atomically.
void WriteWorld(const World& world, const std::string& dir);

}  // namespace indoorkit::samples
