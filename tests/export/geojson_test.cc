#include "indoorkit/export/geojson.h"

#include <gtest/gtest.h>

#include <cmath>

#include "../navmodel/model_fixtures.h"
#include "../test_util.h"
#include "indoorkit/export/export.h"
#include "indoorkit/navmodel/error.h"
#include "indoorkit/navmodel/evaluate.h"
#include "indoorkit/navmodel/io.h"

namespace indoorkit {
namespace {

TEST(GeoJson, RoundTripKeepsSpacesWithinMillimetres) {
  const Building b = test::TwoRoomBuilding();
  const std::string text = BuildingToGeoJson(b);
  EXPECT_EQ(BuildingToGeoJson(b), text) << "deterministic";
  Report r;
  const Building back = BuildingFromGeoJson(text, "mem", &r);
  ASSERT_EQ(back.storeys.size(), 2u);
  EXPECT_EQ(back.storeys[0].spaces.size(), 3u);
  EXPECT_EQ(back.storeys[0].openings.size(), 2u);
  EXPECT_EQ(back.storeys[0].spaces[0].ref, "0.01");
  EXPECT_DOUBLE_EQ(back.storeys[1].height_m, 3.0);
  const EvalResult e = Evaluate(b, back);
  EXPECT_NEAR(e.spaces.mean_iou, 1.0, 1e-3);
  EXPECT_LT(e.boundary_rms_m, 0.002);
  EXPECT_LT(e.centroid_error_m, 0.002);
  EXPECT_EQ(e.doors.recall, 1.0);
}

TEST(GeoJson, FollowsRfc7946) {
  const std::string text = BuildingToGeoJson(test::TwoRoomBuilding());
  EXPECT_EQ(text.find("\"crs\""), std::string::npos) << "RFC 7946 has no crs member";
  EXPECT_NE(text.find("\"kind\":\"level\""), std::string::npos);
  EXPECT_NE(text.find("\"storey_height_m\":3.000"), std::string::npos);
  EXPECT_NE(text.find("\"name\":\"Test & <Co>\""), std::string::npos);
  // Longitude first: Stuttgart is at 9.18 E, 48.78 N.
  EXPECT_NE(text.find("[9.18"), std::string::npos);
}

TEST(GeoJson, RefusesWhatItCannotWrite) {
  Building b = test::TwoRoomBuilding();
  b.georeference.reset();
  EXPECT_THROW(BuildingToGeoJson(b), InputError);
  b = test::TwoRoomBuilding();
  b.storeys[0].openings[0].centre.x() = INFINITY;
  EXPECT_THROW(BuildingToGeoJson(b), InputError);
  test::TempDir dir;
  EXPECT_THROW(ExportBuilding(b, "geojson", dir / "x.geojson"), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "x.geojson")) << "no partial output";
  EXPECT_THROW(FindExportFormat("shapefile"), UnsupportedFormatError);
}

TEST(GeoJson, ReaderErrors) {
  EXPECT_THROW(BuildingFromGeoJson("[1,2]", "a.geojson"), UnsupportedFormatError);
  EXPECT_THROW(BuildingFromGeoJson("{\"type\":\"FeatureCollection\",\"features\":[{\"type\":\"Feature\",\"properties\":{\"kind\":\"room\"},"
                                   "\"geometry\":{\"type\":\"Polygon\",\"coordinates\":[[[\"x\",1]]]}}]}",
                                   "b.geojson"),
               ParseError);
  Report r;
  const Building b = BuildingFromGeoJson("{\"type\":\"FeatureCollection\",\"features\":[]}", "c.geojson", &r);
  EXPECT_TRUE(b.storeys.empty());
}

TEST(GeoJson, OpensInGdal) {
  if (test::Run("command -v ogrinfo").exit_code != 0) GTEST_SKIP() << "ogrinfo (gdal-bin) not installed";
  test::TempDir dir;
  ExportBuilding(test::TwoRoomBuilding(), "geojson", dir / "m.geojson");
  const auto r = test::Run("ogrinfo -ro -al -so " + (dir / "m.geojson"));
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("Feature Count: 17"), std::string::npos) << r.out;  // building + 2 x (level + 3 spaces + 2 walls + 2 doors)
  EXPECT_EQ(r.out.find("ERROR"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace indoorkit
