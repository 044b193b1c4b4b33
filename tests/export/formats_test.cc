// Every export format on generated buildings (one, several and many storeys; rectangular,
// L, U, courtyard and ring footprints; a 2-storey grid of 40 rooms): schema validity,
// val3dity-style solid checks on what is read back, round trips against the model, real
// tools (GDAL's ogrinfo, assimp) where installed, escaping, refusal of NaN, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "../test_util.h"
#include "indoorkit/export/export.h"
#include "indoorkit/export/readback.h"
#include "indoorkit/navmodel/error.h"
#include "indoorkit/navmodel/graph.h"
#include "indoorkit/navmodel/io.h"
#include "indoorkit/navmodel/osm.h"
#include "indoorkit/navmodel/solid.h"
#include "indoorkit/navmodel/validate.h"
#include "indoorkit/plans/plan.h"
#include "indoorkit/samples/generator.h"
#include "indoorkit/samples/grid.h"
#include "xsd.h"

namespace indoorkit {
namespace {

struct NamedBuilding {
  std::string name;
  Building building;
};

const std::vector<NamedBuilding>& Buildings() {
  static const std::vector<NamedBuilding> all = [] {
    std::vector<NamedBuilding> v;
    const std::vector<std::tuple<uint64_t, std::string, int>> cases = {
        {11, "rect", 1}, {12, "L", 2}, {13, "U", 3}, {14, "courtyard", 2}, {15, "ring", 1}, {16, "E", 8}};
    for (const auto& [seed, shape, storeys] : cases) {
      samples::WorldOptions o;
      o.seed = seed;
      o.shape = shape;
      o.storeys = storeys;
      o.photo = false;
      v.push_back({shape + "-" + std::to_string(storeys) + "st", samples::GenerateWorld(o).building});
    }
    v.push_back({"grid-2x40", samples::GridBuilding(2, 40)});
    return v;
  }();
  return all;
}

bool Have(const std::string& tool) { return test::Run("command -v " + tool).exit_code == 0; }

size_t CountOpenings(const Building& b, bool windows) {
  size_t n = 0;
  for (const auto& s : b.storeys)
    for (const auto& o : s.openings) n += (o.kind == OpeningKind::kWindow) == windows ? 1 : 0;
  return n;
}

const Space* FindSpace(const Building& b, const std::string& id, const Storey** st = nullptr) {
  for (const auto& s : b.storeys)
    if (const Space* sp = s.FindSpace(id)) {
      if (st) *st = &s;
      return sp;
    }
  return nullptr;
}

Polygon FloorPolygon(const Shell& shell) {
  // The face whose normal points down.
  for (const auto& f : shell)
    if (FaceNormal(f).z() < -0.99) {
      Polygon p;
      for (const auto& q : f.outer) p.outer.push_back(q.head<2>());
      for (const auto& h : f.holes) {
        p.holes.emplace_back();
        for (const auto& q : h) p.holes.back().push_back(q.head<2>());
      }
      Orient(&p);
      return p;
    }
  return {};
}

// Rooms read back against the model: valid solids, same floor areas and volumes, no
// overlaps between rooms of one storey, unique ids, no structural problems.
void CheckRooms(const Building& b, const ExportContents& c, const std::string& what) {
  EXPECT_TRUE(c.problems.empty()) << what << ": " << (c.problems.empty() ? "" : c.problems[0]);
  EXPECT_EQ(c.rooms.size(), b.SpaceCount()) << what;
  std::set<std::string> ids(c.ids.begin(), c.ids.end());
  EXPECT_EQ(ids.size(), c.ids.size()) << what << ": ids are not unique";
  std::map<int, std::vector<Polygon>> floors;
  for (const auto& r : c.rooms) {
    const auto errors = ValidateShell(r.shell);
    EXPECT_TRUE(errors.empty()) << what << " room " << r.id << ": " << static_cast<int>(errors[0].code) << " "
                                << errors[0].message;
    const Storey* st = nullptr;
    const Space* sp = FindSpace(b, r.space_id, &st);
    ASSERT_NE(sp, nullptr) << what << ": room " << r.id << " names no model space (" << r.space_id << ")";
    const Shell local = b.georeference ? ShellToLocal(r.shell, *b.georeference) : r.shell;
    const double area = Area(sp->polygon), volume = ShellVolume(local);
    EXPECT_NEAR(volume, area * st->height_m, 0.002 * area * st->height_m + 0.01) << what << " room " << r.id;
    const Polygon floor = FloorPolygon(local);
    EXPECT_NEAR(Area(floor), area, 0.002 * area + 0.005) << what << " room " << r.id;
    floors[st->index].push_back(floor);
  }
  for (const auto& [storey, polys] : floors)
    for (size_t i = 0; i < polys.size(); ++i)
      for (size_t j = i + 1; j < polys.size(); ++j) {
        if (!Bounds(polys[i]).Intersects(Bounds(polys[j]), 0)) continue;
        EXPECT_LT(IntersectionArea(polys[i], polys[j]), 1e-3) << what << ": rooms overlap on storey " << storey;
      }
}

void ExpectValid(const std::string& file, const std::string& xsd) {
  const std::string errors = test::ValidateXml(file, xsd);
  EXPECT_EQ(errors, "") << file;
}

std::string Slurp(const std::string& path) { return ReadFileToString(path); }

class AllFormats : public ::testing::TestWithParam<size_t> {};

TEST_P(AllFormats, ValidSolidsRoundTripAndDeterminism) {
  const NamedBuilding& nb = Buildings()[GetParam()];
  const Building& b = nb.building;
  SCOPED_TRACE(nb.name);
  test::TempDir dir;
  Report report;
  for (const auto& f : ExportFormats()) ExportBuilding(b, f.name, dir / ("m" + f.extension), &report);
  EXPECT_EQ(report.Count(Code::kExportOpeningSkipped), 0u) << "every door of a generated building fits a wall";
  EXPECT_EQ(report.Count(Code::kExportSpaceSkipped), 0u);

  // Schemas.
  ExpectValid(dir / "m.citygml2.gml", "opengis/citygml/profiles/base/2.0/CityGML.xsd");
  ExpectValid(dir / "m.citygml3.gml", "citygml3/citygml3-building.xsd");
  ExpectValid(dir / "m.indoorgml.gml", "opengis/indoorgml/1.0/indoorgmlnavi.xsd");

  const size_t doors = CountOpenings(b, false), windows = CountOpenings(b, true);
  for (const char* ext : {".citygml2.gml", ".citygml3.gml", ".city.json"}) {
    const ExportContents c = ReadExport(dir / (std::string("m") + ext));
    CheckRooms(b, c, ext);
    EXPECT_EQ(c.doors, doors) << ext;
    EXPECT_EQ(c.windows, windows) << ext;
    EXPECT_EQ(c.storeys, b.storeys.size()) << ext;
    ASSERT_TRUE(c.exterior.has_value()) << ext;
    EXPECT_TRUE(ValidateShell(*c.exterior).empty()) << ext << ": exterior solid";
    EXPECT_NE(c.crs.find(std::to_string(b.georeference->epsg())), std::string::npos) << ext << " crs " << c.crs;
  }
  // IndoorGML: cells, door cells, and the dual graph tied to them.
  const ExportContents ig = ReadExport(dir / "m.indoorgml.gml");
  CheckRooms(b, ig, "indoorgml");
  EXPECT_EQ(ig.doors, doors);
  EXPECT_EQ(ig.states, b.SpaceCount() + doors);
  size_t door_sides = 0, stair_links = 0;
  for (const auto& s : b.storeys) {
    for (const auto& o : s.openings)
      if (o.kind != OpeningKind::kWindow) door_sides += (o.space_a.empty() ? 0 : 1) + (o.space_b.empty() ? 0 : 1);
  }
  for (const auto& l : BuildDualGraph(b)) stair_links += l.kind != DualLink::Kind::kDoor ? 1 : 0;
  EXPECT_EQ(ig.transitions, door_sides + stair_links);

  // OSM: read back with the project's OSM reader.
  Report osm_report;
  const OsmData osm = ReadOsm(dir / "m.osm", {}, &osm_report);
  EXPECT_EQ(osm.buildings.size(), 1u);
  EXPECT_EQ(osm.indoor_parts.size(), b.SpaceCount());
  EXPECT_EQ(osm.doors.size(), doors);
  double model_area = 0, osm_area = 0;
  for (const auto& s : b.storeys)
    for (const auto& sp : s.spaces) model_area += Area(sp.polygon);
  for (const auto& p : osm.indoor_parts) osm_area += Area(LocalPolygon(p.polygon, *b.georeference));
  EXPECT_NEAR(osm_area, model_area, 1e-4 * model_area);

  // glTF: the container is well formed; assimp (a real loader) reads every mesh.
  const std::string glb = Slurp(dir / "m.glb");
  ASSERT_GE(glb.size(), 20u);
  uint32_t magic, version, length, json_len;
  std::memcpy(&magic, glb.data(), 4);
  std::memcpy(&version, glb.data() + 4, 4);
  std::memcpy(&length, glb.data() + 8, 4);
  std::memcpy(&json_len, glb.data() + 12, 4);
  EXPECT_EQ(magic, 0x46546C67u);
  EXPECT_EQ(version, 2u);
  EXPECT_EQ(length, glb.size());
  const auto gj = nlohmann::json::parse(glb.substr(20, json_len));
  const size_t meshes = gj["meshes"].size();
  EXPECT_EQ(meshes, b.SpaceCount() + 2 * b.storeys.size()) << "a mesh per space, walls and floor per storey";
  if (Have("assimp")) {
    for (const char* ext : {".glb", ".obj"}) {
      const auto r = test::Run("assimp info " + (dir / (std::string("m") + ext)));
      EXPECT_EQ(r.exit_code, 0) << r.out;
      EXPECT_NE(r.out.find("Meshes:             " + std::to_string(meshes)), std::string::npos)
          << ext << "\n" << r.out.substr(r.out.find("Meshes:"), 200);
    }
  }

  // Byte-identical output for the same model.
  test::TempDir again;
  for (const auto& f : ExportFormats()) {
    ExportBuilding(b, f.name, again / ("m" + f.extension));
    EXPECT_EQ(Slurp(again / ("m" + f.extension)), Slurp(dir / ("m" + f.extension))) << f.name << " is not deterministic";
  }
}

INSTANTIATE_TEST_SUITE_P(Generated, AllFormats, ::testing::Range<size_t>(0, 7),
                         [](const ::testing::TestParamInfo<size_t>& i) {
                           std::string n = Buildings()[i.param].name;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

TEST(Exports, GdalOpensThem) {
  if (!Have("ogrinfo")) GTEST_SKIP() << "ogrinfo (Debian gdal-bin) is not installed; scripts/setup-deps.sh installs it";
  const Building& b = Buildings()[2].building;
  test::TempDir dir;
  for (const char* f : {"citygml2", "citygml3", "indoorgml", "geojson", "osm"})
    ExportBuilding(b, f, dir / (std::string("m.") + f));
  for (const char* f : {"citygml2", "geojson"}) {
    const auto r = test::Run("ogrinfo -ro -al -so " + (dir / (std::string("m.") + f)));
    EXPECT_EQ(r.exit_code, 0) << f << "\n" << r.out;
    EXPECT_EQ(r.out.find("ERROR"), std::string::npos) << f << "\n" << r.out;
    EXPECT_NE(r.out.find("Feature Count"), std::string::npos) << f;
  }
  // GDAL's OSM driver needs this option for the negative ids of new (not uploaded) data.
  auto r = test::Run("OSM_USE_CUSTOM_INDEXING=NO ogrinfo -ro -al -so " + (dir / "m.osm"));
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(r.out.find("ERROR"), std::string::npos) << r.out;
  // GML 3.2 solids must use gml:Shell, which GDAL 3.6's GML reader does not parse (it fails
  // the same way on the OGC's own IndoorGML sample): the files open and list their
  // features; the only errors allowed are that one.
  for (const char* f : {"citygml3", "indoorgml"}) {
    r = test::Run("ogrinfo -ro -al -so " + (dir / (std::string("m.") + f)));
    EXPECT_EQ(r.exit_code, 0) << f << "\n" << r.out;
    EXPECT_NE(r.out.find("Feature Count"), std::string::npos) << f << "\n" << r.out;
    std::istringstream lines(r.out);
    std::string line;
    while (std::getline(lines, line))
      if (line.find("ERROR") != std::string::npos) {
        EXPECT_TRUE(line.find("<Shell>") != std::string::npos || line.find("Invalid exterior element") != std::string::npos ||
                    line.find("cannot be parsed") != std::string::npos)
            << f << ": " << line;
      }
  }
}

TEST(Exports, ValidatorRejectsBrokenDocuments) {
  // The schema check is not vacuous: a misspelt element and a missing required one fail.
  const Building& b = Buildings()[0].building;
  test::TempDir dir;
  ExportBuilding(b, "citygml2", dir / "m.gml");
  std::string text = Slurp(dir / "m.gml");
  const size_t p = text.find("<bldg:Room ");
  ASSERT_NE(p, std::string::npos);
  text.replace(p, 10, "<bldg:Rooom");
  const size_t q = text.find("</bldg:Room>");
  text.replace(q, 12, "</bldg:Rooom>");
  WriteFileAtomic(dir / "broken.gml", text);
  EXPECT_NE(test::ValidateXml(dir / "broken.gml", "opengis/citygml/profiles/base/2.0/CityGML.xsd"), "");
  ExportBuilding(b, "indoorgml", dir / "i.gml");
  text = Slurp(dir / "i.gml");
  const size_t u = text.find("<navi:usage>");
  ASSERT_NE(u, std::string::npos);
  text.erase(u, text.find("</navi:usage>", u) + 13 - u);
  WriteFileAtomic(dir / "broken2.gml", text);
  EXPECT_NE(test::ValidateXml(dir / "broken2.gml", "opengis/indoorgml/1.0/indoorgmlnavi.xsd"), "");
}

Building Nasty() {
  Building b = samples::GridBuilding(1, 4);
  b.name = "A & B <C> ]]> \"q\" 'a' Ωmega";
  b.storeys[0].spaces[1].name = "Büro \"Nord\" & <Süd> ]]> 東京 ключ";
  b.storeys[0].spaces[2].name = std::string("ctl\x01\x1f" "end");
  b.storeys[0].spaces[3].name = std::string("bad\xff\xfeutf8");
  return b;
}

TEST(Exports, EscapesTextAndReportsWhatItReplaced) {
  const Building b = Nasty();
  test::TempDir dir;
  for (const char* f : {"citygml2", "citygml3", "indoorgml", "cityjson", "osm", "geojson"}) {
    Report r;
    ExportBuilding(b, f, dir / (std::string("m.") + f), &r);
    if (std::string(f).find("gml") != std::string::npos) {
      EXPECT_GE(r.Count(Code::kExportTextReplaced), 1u) << f << ": the control characters are reported";
    }
  }
  ExpectValid(dir / "m.citygml2", "opengis/citygml/profiles/base/2.0/CityGML.xsd");
  ExpectValid(dir / "m.citygml3", "citygml3/citygml3-building.xsd");
  ExpectValid(dir / "m.indoorgml", "opengis/indoorgml/1.0/indoorgmlnavi.xsd");
  const std::string fffd = "\xEF\xBF\xBD";
  for (const char* f : {"citygml2", "citygml3", "cityjson"}) {
    const ExportContents c = ReadExport(dir / (std::string("m.") + f));
    std::map<std::string, std::string> names;
    for (const auto& r : c.rooms) names[r.space_id] = r.name;
    const auto& sp = b.storeys[0].spaces;
    EXPECT_EQ(names[sp[1].id], sp[1].name) << f;
    if (std::string(f) == "cityjson") {
      EXPECT_EQ(names[sp[2].id], sp[2].name) << "JSON carries control characters, escaped";
    } else {
      EXPECT_EQ(names[sp[2].id], "ctl" + fffd + fffd + "end") << f;
    }
    EXPECT_EQ(names[sp[3].id], "bad" + fffd + fffd + "utf8") << f << ": invalid UTF-8 replaced";
  }
  const OsmData osm = ReadOsm(dir / "m.osm");
  bool found = false;
  for (const auto& p : osm.indoor_parts)
    if (p.tags.count("name") && p.tags.at("name") == b.storeys[0].spaces[1].name) found = true;
  EXPECT_TRUE(found) << "the OSM name survives escaping";
}

TEST(Exports, RefusesNonFiniteCoordinates) {
  for (int what = 0; what < 3; ++what) {
    Building b = samples::GridBuilding(1, 4);
    if (what == 0) b.storeys[0].spaces[1].polygon.outer[2].x() = std::nan("");
    if (what == 1) b.storeys[0].height_m = INFINITY;
    if (what == 2) b.storeys[0].openings[0].centre.y() = -INFINITY;
    test::TempDir dir;
    for (const auto& f : ExportFormats()) {
      if (f.name == "native" || f.name == "geojson") continue;  // their own writers refuse too (io tests)
      const std::string path = dir / ("m" + f.extension);
      EXPECT_THROW(ExportBuilding(b, f.name, path), InputError) << f.name << " case " << what;
      EXPECT_FALSE(std::filesystem::exists(path)) << f.name;
    }
    EXPECT_TRUE(std::filesystem::is_empty(dir.path())) << "no partial or temporary files";
  }
}

TEST(Exports, NotGeoreferencedWritesLocalCoordinatesAndSaysSo) {
  Building b = samples::GridBuilding(1, 6);
  b.georeference.reset();
  test::TempDir dir;
  Report r;
  ExportBuilding(b, "citygml2", dir / "m.gml", &r);
  EXPECT_EQ(r.Count(Code::kExportNotGeoreferenced), 1u);
  ExpectValid(dir / "m.gml", "opengis/citygml/profiles/base/2.0/CityGML.xsd");
  const ExportContents c = ReadExport(dir / "m.gml");
  EXPECT_EQ(c.crs, "");
  CheckRooms(b, c, "local citygml2");
  EXPECT_THROW(ExportBuilding(b, "osm", dir / "m.osm"), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "m.osm"));
}

TEST(Exports, RoomWithHoleStaysOneValidSolid) {
  // A ring corridor round a core: floor and ceiling with a hole, walls facing the core.
  Building b = samples::GridBuilding(1, 4);
  Space& c = b.storeys[0].spaces[0];
  const Box2 bb = Bounds(c.polygon);
  c.polygon.holes.push_back({{bb.min.x() + 2, bb.min.y() + 0.5}, {bb.min.x() + 2, bb.max.y() - 0.5},
                             {bb.min.x() + 4, bb.max.y() - 0.5}, {bb.min.x() + 4, bb.min.y() + 0.5}});
  test::TempDir dir;
  for (const char* f : {"citygml2", "cityjson", "indoorgml"}) {
    ExportBuilding(b, f, dir / (std::string("m.") + f));
    const ExportContents x = ReadExport(dir / (std::string("m.") + f));
    for (const auto& r : x.rooms)
      if (r.space_id == c.id) {
        EXPECT_TRUE(ValidateShell(r.shell).empty()) << f;
        EXPECT_NEAR(ShellVolume(ShellToLocal(r.shell, *b.georeference)), Area(c.polygon) * 3.2, 0.01) << f;
      }
  }
  ExpectValid(dir / "m.citygml2", "opengis/citygml/profiles/base/2.0/CityGML.xsd");
  ExportBuilding(b, "gltf", dir / "m.glb");
  ExportBuilding(b, "osm", dir / "m.osm");
  const OsmData osm = ReadOsm(dir / "m.osm");
  size_t holes = 0;
  for (const auto& p : osm.indoor_parts) holes += p.polygon.holes.size();
  EXPECT_EQ(holes, 1u) << "written as a multipolygon relation";
}

}  // namespace
}  // namespace indoorkit

namespace indoorkit {
namespace {

// The output of `indoorkit plan` (the bundled 2 MP samples, one per style): every export
// is schema-valid and its solids pass the checks; what cannot be placed is reported.
class PlanOutput : public ::testing::TestWithParam<const char*> {};

TEST_P(PlanOutput, ExportsAreValid) {
  const std::string world = test::SourcePath(std::string("samples/worlds/") + GetParam());
  const std::string bytes = ReadFileToString(world + "/photo.jpg");
  const OsmData osm = ReadOsm(world + "/neighbourhood.osm");
  Report plan_report;
  const PlanResult r = RunPlanPipeline(std::vector<uint8_t>(bytes.begin(), bytes.end()), "photo.jpg", &osm, {}, &plan_report);
  ASSERT_GT(r.building.SpaceCount(), 0u);
  Report valid;
  ValidateBuilding(r.building, {}, &valid);
  EXPECT_EQ(valid.Count(Code::kRingSelfIntersection), 0u) << "the plan pipeline writes simple rings";
  test::TempDir dir;
  Report report;
  for (const auto& f : ExportFormats())
    if (r.georeferenced || (f.name != "osm" && f.name != "geojson"))
      ExportBuilding(r.building, f.name, dir / ("m" + f.extension), &report);
  ExpectValid(dir / "m.citygml2.gml", "opengis/citygml/profiles/base/2.0/CityGML.xsd");
  ExpectValid(dir / "m.citygml3.gml", "citygml3/citygml3-building.xsd");
  ExpectValid(dir / "m.indoorgml.gml", "opengis/indoorgml/1.0/indoorgmlnavi.xsd");
  size_t skipped_spaces = report.Count(Code::kExportSpaceSkipped) / 4;  // once per solid format
  for (const char* ext : {".citygml2.gml", ".citygml3.gml", ".city.json", ".indoorgml.gml"}) {
    const ExportContents c = ReadExport(dir / (std::string("m") + ext));
    EXPECT_TRUE(c.problems.empty()) << ext << ": " << (c.problems.empty() ? "" : c.problems[0]);
    EXPECT_EQ(c.rooms.size() + skipped_spaces, r.building.SpaceCount()) << ext;
    for (const auto& room : c.rooms) {
      const auto e = ValidateShell(room.shell);
      EXPECT_TRUE(e.empty()) << ext << " " << room.id << ": " << static_cast<int>(e[0].code) << " " << e[0].message;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Samples, PlanOutput, ::testing::Values("din-rect", "fr-L", "ru-courtyard", "cad-U"));

}  // namespace
}  // namespace indoorkit

namespace indoorkit {
namespace {

TEST(Exports, RepairsASelfIntersectingSpaceAndSaysSo) {
  Building b = samples::GridBuilding(1, 4);
  Ring& r = b.storeys[0].spaces[1].polygon.outer;  // a rectangle with a spike that crosses its base
  r.push_back(Vec2((r[0].x() + r[1].x()) / 2, r[0].y() - 0.5));
  test::TempDir dir;
  Report report;
  ExportBuilding(b, "citygml2", dir / "m.gml", &report);
  EXPECT_EQ(report.Count(Code::kExportSpaceRepaired), 1u);
  const ExportContents c = ReadExport(dir / "m.gml");
  ASSERT_EQ(c.rooms.size(), b.SpaceCount());
  for (const auto& room : c.rooms) EXPECT_TRUE(ValidateShell(room.shell).empty()) << room.id;
}

}  // namespace
}  // namespace indoorkit
