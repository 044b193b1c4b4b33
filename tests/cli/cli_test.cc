// CLI golden tests: exit codes, one-line errors naming the file, atomic outputs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "../test_util.h"

namespace indoorkit {
namespace {

const std::string kCli = INDOORKIT_CLI_PATH;

test::RunResult Cli(const std::string& args) { return test::Run(kCli + " " + args); }

int Lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

TEST(Cli, VersionAndHelp) {
  auto r = Cli("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("indoorkit 0."), std::string::npos);
  for (const char* cmd : {"simulate", "info", "validate", "eval", "export"}) {
    r = Cli(std::string(cmd) + " --help");
    EXPECT_EQ(r.exit_code, 0) << cmd;
    EXPECT_NE(r.out.find("Example"), std::string::npos) << cmd << " --help has no examples";
  }
}

TEST(Cli, UsageErrorsExitOne) {
  EXPECT_EQ(Cli("").exit_code, 1);
  EXPECT_EQ(Cli("frobnicate").exit_code, 1);
  EXPECT_EQ(Cli("simulate --seed 1").exit_code, 1) << "missing -o";
  EXPECT_EQ(Cli("simulate --style comic -o x").exit_code, 1);
  EXPECT_EQ(Cli("eval").exit_code, 1);
}

TEST(Cli, BadInputExitsTwoWithOneLineNamingTheFile) {
  test::TempDir dir;
  {
    std::ofstream(dir / "garbage.indoor.json") << "{ this is not json";
    std::ofstream(dir / "image.indoor.json") << "\x89PNG\r\n";
  }
  for (const std::string& f : {dir / "garbage.indoor.json", dir / "image.indoor.json", dir / "missing.indoor.json"}) {
    for (const char* cmd : {"info", "validate"}) {
      const auto r = Cli(std::string(cmd) + " " + f);
      EXPECT_EQ(r.exit_code, 2) << cmd << " " << f << ": " << r.out;
      EXPECT_EQ(Lines(r.out), 1) << r.out;
      EXPECT_NE(r.out.find(f), std::string::npos) << r.out;
    }
  }
  const auto r = Cli("info " + test::DataPath("osm/truncated.osm"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("truncated.osm"), std::string::npos);
}

TEST(Cli, SimulateInfoValidateExportEval) {
  test::TempDir dir;
  auto r = Cli("simulate --seed 3 --photo-mp 0.5 -o " + (dir / "w"));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const char* f : {"truth.indoor.json", "sheet.png", "photo.jpg", "neighbourhood.osm", "world.json"})
    EXPECT_TRUE(std::filesystem::exists(dir / ("w/" + std::string(f)))) << f;
  for (const auto& e : std::filesystem::directory_iterator(dir / "w"))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << "temporary file left: " << e.path();
  r = Cli("info " + (dir / "w/truth.indoor.json"));
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("georeference"), std::string::npos);
  r = Cli("info " + (dir / "w/neighbourhood.osm"));
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("with geometry"), std::string::npos);
  r = Cli("validate " + (dir / "w/truth.indoor.json"));
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("valid, 0 error(s)"), std::string::npos) << r.out;
  r = Cli("export " + (dir / "w/truth.indoor.json") + " --format geojson -o " + (dir / "m.geojson"));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  r = Cli("eval " + (dir / "m.geojson") + " --truth " + (dir / "w/truth.indoor.json") + " --json " + (dir / "e.json"));
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("recall@IoU0.5     1.000"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir / "e.json"));
  // Export to a directory with several formats.
  r = Cli("export " + (dir / "w/truth.indoor.json") + " -f geojson -f native -o " + (dir / "out"));
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir / "out/truth.geojson"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out/truth.indoor.json"));
  // Every format at once.
  r = Cli("export " + (dir / "w/truth.indoor.json") +
          " -f citygml2 -f citygml3 -f cityjson -f indoorgml -f osm -f gltf -f obj -o " + (dir / "all"));
  EXPECT_EQ(r.exit_code, 0) << r.out;
  for (const char* f : {"truth.citygml2.gml", "truth.citygml3.gml", "truth.city.json", "truth.indoorgml.gml",
                        "truth.osm", "truth.glb", "truth.obj", "truth.mtl"})
    EXPECT_TRUE(std::filesystem::exists(dir / (std::string("all/") + f))) << f;
  // An unknown format is a usage error.
  r = Cli("export " + (dir / "w/truth.indoor.json") + " -f shapefile -o " + (dir / "x.shp"));
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.shp"));
}

TEST(Cli, ExportIsAllOrNothingAndNamesTheProblem) {
  test::TempDir dir;
  ASSERT_EQ(Cli("simulate --seed 6 --no-photo -o " + (dir / "w")).exit_code, 0);
  // A model without georeference: CityGML is written (local), OSM is refused, so nothing stays.
  std::ifstream in(dir / "w/truth.indoor.json");
  nlohmann::json j = nlohmann::json::parse(in);
  j["building"].erase("georeference");
  std::ofstream(dir / "local.indoor.json") << j.dump();
  const auto r = Cli("export " + (dir / "local.indoor.json") + " -f citygml2 -f osm -o " + (dir / "out"));
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("not georeferenced"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "out/local.citygml2.gml")) << "the first file is removed again";
  EXPECT_FALSE(std::filesystem::exists(dir / "out/local.osm"));
}

TEST(Cli, ValidateFindsBrokenModelsAndExitsTwo) {
  test::TempDir dir;
  ASSERT_EQ(Cli("simulate --seed 5 --no-photo -o " + (dir / "w")).exit_code, 0);
  std::ifstream in(dir / "w/truth.indoor.json");
  nlohmann::json j = nlohmann::json::parse(in);
  // Make the first storey overlap itself: the first space again under a new id.
  auto& spaces = j["building"]["storeys"][0]["spaces"];
  nlohmann::json dup = spaces[0];
  dup["id"] = "dup";
  spaces.push_back(dup);
  std::ofstream(dir / "broken.indoor.json") << j.dump(1);
  const auto r = Cli("validate " + (dir / "broken.indoor.json"));
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("301 SPACES_OVERLAP"), std::string::npos) << r.out;
}

TEST(Cli, BenchmarkHarnessIsHonest) {
  test::TempDir dir;
  auto r = Cli("eval --seeds 1-4 --method truth --json " + (dir / "t.json"));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("all           4   1.000   1.000  1.000"), std::string::npos) << r.out;
  r = Cli("eval --seeds 1-4 --method half");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("all           4   0.5"), std::string::npos) << r.out;
  r = Cli("eval --seeds 1-2 --method empty");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("all           2   0.000   0.000  0.000"), std::string::npos) << r.out;
  EXPECT_EQ(Cli("eval --seeds 5-1").exit_code, 1);
}

TEST(Cli, PlanWritesFourFilesOrNothing) {
  test::TempDir dir;
  ASSERT_EQ(Cli("simulate --seed 5 --photo-mp 6 -o " + (dir / "w")).exit_code, 0);
  auto r = Cli("plan " + (dir / "w/photo.jpg") + " --osm " + (dir / "w/neighbourhood.osm") + " -o " + (dir / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const char* f : {"model.indoor.json", "model.geojson", "overlay.png", "report.json"})
    EXPECT_TRUE(std::filesystem::exists(dir / ("out/" + std::string(f)))) << f;
  EXPECT_NE(r.out.find("georeferenced on"), std::string::npos) << r.out;
  // The same inputs and options give byte-identical files; stage times only on request.
  {
    auto read = [&](const std::string& f) {
      std::ifstream in(dir / f, std::ios::binary);
      return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    };
    const std::string args = "plan " + (dir / "w/photo.jpg") + " --osm " + (dir / "w/neighbourhood.osm");
    ASSERT_EQ(Cli(args + " -o " + (dir / "again")).exit_code, 0);
    for (const char* f : {"model.indoor.json", "model.geojson", "overlay.png", "report.json"})
      EXPECT_EQ(read("out/" + std::string(f)), read("again/" + std::string(f))) << f;
    EXPECT_EQ(read("out/report.json").find("timings_ms"), std::string::npos);
    ASSERT_EQ(Cli(args + " --timings -o " + (dir / "timed")).exit_code, 0);
    EXPECT_TRUE(nlohmann::json::parse(read("timed/report.json")).contains("timings_ms"));
  }
  // Without OSM it still extracts, and says it is not georeferenced.
  r = Cli("plan " + (dir / "w/photo.jpg") + " -o " + (dir / "out2"));
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("NOT georeferenced"), std::string::npos) << r.out;

  // Bad input: one line naming the file, exit 2, no output directory content.
  {
    std::ofstream(dir / "text.jpg") << "not an image at all";
    std::ofstream(dir / "empty.osm") << "<?xml version=\"1.0\"?><osm version=\"0.6\"></osm>";
    std::ifstream in(dir / "w/photo.jpg", std::ios::binary);
    std::string jpg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(dir / "cut.jpg", std::ios::binary) << jpg.substr(0, jpg.size() / 3);
  }
  struct Case {
    std::string args, names;
  };
  const std::vector<Case> cases = {
      {(dir / "text.jpg") + " --osm " + (dir / "w/neighbourhood.osm"), dir / "text.jpg"},
      {(dir / "cut.jpg") + " --osm " + (dir / "w/neighbourhood.osm"), dir / "cut.jpg"},
      {(dir / "w/photo.jpg") + " --osm " + (dir / "empty.osm"), dir / "empty.osm"},
      {(dir / "w/photo.jpg") + " --osm " + (dir / "w/neighbourhood.osm") + " --near 10.0,10.0", "m away"},
      {(dir / "w/sheet.png") + " --osm " + test::DataPath("osm/truncated.osm"), "truncated.osm"},
      {(dir / "nope.jpg"), dir / "nope.jpg"},
  };
  for (const auto& c : cases) {
    const std::string out = dir / "bad";
    r = Cli("plan " + c.args + " -o " + out);
    EXPECT_EQ(r.exit_code, 2) << c.args << ": " << r.out;
    EXPECT_EQ(Lines(r.out), 1) << r.out;
    EXPECT_NE(r.out.find(c.names), std::string::npos) << r.out;
    EXPECT_FALSE(std::filesystem::exists(out)) << "partial output for " << c.args;
  }
  EXPECT_EQ(Cli("plan " + (dir / "w/photo.jpg") + " --near 1,2 -o x").exit_code, 1) << "--near needs --osm";
}

TEST(Cli, RouteAndEvacuate) {
  test::TempDir dir;
  ASSERT_EQ(Cli("simulate --seed 8 --storeys 2 --no-photo -o " + (dir / "w")).exit_code, 0);
  const std::string model = dir / "w/truth.indoor.json";
  std::ifstream in(model);
  nlohmann::json j = nlohmann::json::parse(in);
  std::string ref, upper_ref;
  for (const auto& s : j["building"]["storeys"][0]["spaces"])
    if (s.value("ref", "") != "" && ref.empty()) ref = s["ref"];
  for (const auto& s : j["building"]["storeys"][1]["spaces"])
    if (s.value("ref", "") != "" && upper_ref.empty()) upper_ref = s["ref"];
  ASSERT_FALSE(ref.empty());
  auto r = Cli("route " + model + " --from " + ref + " --to exit");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("route " + ref + " -> exit"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("leave " + ref + " by the door"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("exit the building"), std::string::npos) << r.out;
  r = Cli("route " + model + " --from " + upper_ref + " --to " + ref + " --format geojson -o " + (dir / "r.geojson"));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::ifstream rj(dir / "r.geojson");
  const nlohmann::json route = nlohmann::json::parse(rj);
  ASSERT_GE(route["features"].size(), 2u) << "one LineString per level passed";
  EXPECT_EQ(route["features"][0]["geometry"]["type"], "LineString");
  EXPECT_GT(route["features"][0]["properties"]["length_m"].get<double>(), 3.0);
  // Clear errors, exit code 2.
  r = Cli("route " + model + " --from Z.999 --to exit");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("no space has this room number"), std::string::npos) << r.out;
  for (auto& st : j["building"]["storeys"]) st["openings"] = nlohmann::json::array();
  std::ofstream(dir / "nodoors.indoor.json") << j.dump();
  r = Cli("route " + (dir / "nodoors.indoor.json") + " --from " + ref + " --to exit");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("no doors"), std::string::npos) << r.out;
  // Evacuation: a row per walkable space, GeoJSON routes.
  r = Cli("evacuate " + model + " -o " + (dir / "evac.geojson"));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("0 space(s) without a route to an exit"), std::string::npos) << r.out;
  std::ifstream ej(dir / "evac.geojson");
  const nlohmann::json evac = nlohmann::json::parse(ej);
  EXPECT_GT(evac["features"].size(), 10u);
}

}  // namespace
}  // namespace indoorkit
