#include "indoorkit/navmodel/io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "../test_util.h"
#include "indoorkit/navmodel/error.h"
#include "indoorkit/navmodel/report.h"
#include "model_fixtures.h"

namespace indoorkit {
namespace {

TEST(NativeFile, RoundTripIsLossless) {
  Building b = test::TwoRoomBuilding();
  b.storeys[0].spaces[0].polygon.outer[1].x() = 4.9000000000000004;  // a number with all digits
  b.storeys[0].spaces[0].attributes["colour"] = "blau \"hell\"\n";
  b.storeys[0].spaces[0].provenance = {Source::kOcr, {"img_0042.jpg"}, 0.37};
  const std::string a = BuildingToJson(b);
  const Building c = BuildingFromJson(a);
  EXPECT_EQ(BuildingToJson(c), a);
  EXPECT_EQ(c.storeys[0].spaces[0].polygon.outer[1].x(), 4.9000000000000004);
  EXPECT_EQ(c.storeys[0].spaces[0].attributes.at("colour"), "blau \"hell\"\n");
  EXPECT_EQ(c.storeys[0].spaces[0].provenance.source, Source::kOcr);
  EXPECT_DOUBLE_EQ(c.storeys[0].spaces[0].provenance.confidence, 0.37);
  ASSERT_TRUE(c.storeys[0].viewpoint);
  EXPECT_DOUBLE_EQ(c.storeys[0].viewpoint->facing_deg, 90);
  ASSERT_TRUE(c.georeference);
  EXPECT_EQ(c.georeference->epsg(), 25832);
}

TEST(NativeFile, WriteIsAtomicAndDeterministic) {
  test::TempDir dir;
  const Building b = test::TwoRoomBuilding();
  WriteBuilding(b, dir / "m.indoor.json");
  const std::string first = ReadFileToString(dir / "m.indoor.json");
  WriteBuilding(b, dir / "m.indoor.json");
  EXPECT_EQ(ReadFileToString(dir / "m.indoor.json"), first);
  size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1u) << "a temporary file was left behind";
}

TEST(NativeFile, ErrorsNameTheFileAndThePlace) {
  try {
    BuildingFromJson("{\"schema_version\": \"1.0\", \"building\": {\"storeys\": [{\"index\": 0}]}}", "x.indoor.json");
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("x.indoor.json"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("/building/storeys/0"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("height_m"), std::string::npos) << e.what();
  }
  EXPECT_THROW(BuildingFromJson("{not json", "x"), ParseError);
  EXPECT_THROW(BuildingFromJson("{\"schema_version\": \"2.0\", \"building\": {}}", "x"), UnsupportedFormatError);
  EXPECT_THROW(BuildingFromJson("{\"type\": \"FeatureCollection\"}", "x"), UnsupportedFormatError);
  EXPECT_THROW(ReadBuilding("/nonexistent/model.indoor.json"), IoError);
}

TEST(NativeFile, UnknownFieldsAreReportedNotSilentlyDropped) {
  const std::string text = BuildingToJson(test::TwoRoomBuilding());
  std::string modified = text;
  modified.replace(modified.find("\"format\""), 8, "\"colour\": \"red\", \"format\"");
  Report report;
  BuildingFromJson(modified, "x", &report);
  EXPECT_EQ(report.Count(Code::kNativeUnknownField), 1u);
}

TEST(NativeFile, NonFiniteCoordinatesAreRefused) {
  Building b = test::TwoRoomBuilding();
  b.storeys[0].spaces[0].polygon.outer[0].x() = std::nan("");
  EXPECT_THROW(BuildingToJson(b), InputError);
  test::TempDir dir;
  EXPECT_THROW(WriteBuilding(b, dir / "bad.indoor.json"), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.indoor.json"));
}

TEST(FormatFixed, NoNegativeZeroAndRefusesNaN) {
  EXPECT_EQ(FormatFixed(-0.0000001, 3), "0.000");
  EXPECT_EQ(FormatFixed(-1.5, 1), "-1.5");
  EXPECT_THROW(FormatFixed(std::nan(""), 2), CheckError);
}

}  // namespace
}  // namespace indoorkit
