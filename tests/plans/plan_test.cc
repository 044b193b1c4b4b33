// The plan pipeline: bad input, stages on small cases, the whole command on generated worlds.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "../../plans/src/stages.h"
#include "../test_util.h"
#include "indoorkit/navmodel/error.h"
#include "indoorkit/navmodel/evaluate.h"
#include "indoorkit/navmodel/io.h"
#include "indoorkit/plans/plan.h"
#include "indoorkit/samples/generator.h"

namespace indoorkit {
namespace {

std::vector<uint8_t> Png(const cv::Mat& m) {
  std::vector<uint8_t> b;
  cv::imencode(".png", m, b);
  return b;
}

TEST(PlanInput, RefusesWhatIsNotAnImage) {
  const std::vector<uint8_t> text = {'h', 'e', 'l', 'l', 'o'};
  EXPECT_THROW(plans::DecodePhoto(text, "a.jpg"), UnsupportedFormatError);
  EXPECT_THROW(plans::DecodePhoto({}, "empty.jpg"), UnsupportedFormatError);
  // A PNG that declares 65535 x 65535 pixels is refused before anything is allocated.
  std::vector<uint8_t> huge = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R',
                               0, 0, 0xff, 0xff, 0, 0, 0xff, 0xff, 8, 2, 0, 0, 0, 0, 0, 0, 0};
  try {
    plans::DecodePhoto(huge, "huge.png");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("huge.png"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("65535x65535"), std::string::npos);
  }
  // A truncated JPEG.
  cv::Mat img(200, 300, CV_8UC3, cv::Scalar(200, 100, 50));
  cv::randu(img, 0, 255);
  std::vector<uint8_t> jpg;
  cv::imencode(".jpg", img, jpg);
  jpg.resize(jpg.size() / 2);
  EXPECT_THROW(plans::DecodePhoto(jpg, "cut.jpg"), ParseError);
}

TEST(PlanInput, PhotoWithoutAPlanIsRejected) {
  cv::Mat wall(900, 1200, CV_8UC3, cv::Scalar(180, 190, 200));
  cv::RNG rng(1);
  cv::Mat noise(wall.size(), CV_8UC3);
  rng.fill(noise, cv::RNG::NORMAL, 0, 6);
  wall += noise;
  Report r;
  EXPECT_THROW(RunPlanPipeline(Png(wall), "wall.png", nullptr, {}, &r), InputError);
}

TEST(PlanStages, SheetRectificationRecoversAKnownQuad) {
  // A white sheet with a black square, warped by a known homography onto a grey wall.
  cv::Mat3b sheet(707, 1000, cv::Vec3b(250, 250, 250));
  cv::rectangle(sheet, cv::Rect(300, 200, 300, 300), cv::Scalar(0, 0, 0), 12);
  const std::vector<cv::Point2f> src = {{0, 0}, {1000, 0}, {1000, 707}, {0, 707}};
  const std::vector<cv::Point2f> dst = {{180, 140}, {1050, 190}, {1010, 800}, {150, 760}};
  const cv::Mat H = cv::getPerspectiveTransform(src, dst);
  cv::Mat3b photo(900, 1200, cv::Vec3b(120, 110, 100));
  cv::warpPerspective(sheet, photo, H, photo.size(), cv::INTER_LINEAR, cv::BORDER_TRANSPARENT);
  Report r;
  SheetOptions opt;
  opt.rectified_long_side_px = 1000;
  const plans::SheetResult res = plans::FindAndRectifySheet(photo, opt, &r);
  ASSERT_TRUE(res.found);
  for (size_t i = 0; i < 4; ++i) EXPECT_LT(cv::norm(res.corners[i] - cv::Point2d(dst[i])), 4.0) << i;
  EXPECT_NEAR(std::abs(res.kappa) * 600 * 600, 0.0, 0.01) << "no distortion to find";
  // The square comes back square.
  cv::Mat1b g;
  cv::cvtColor(res.rectified, g, cv::COLOR_BGR2GRAY);
  std::vector<std::vector<cv::Point>> cs;
  cv::findContours(g < 100, cs, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  ASSERT_FALSE(cs.empty());
  const cv::Rect box = cv::boundingRect(cs[0]);
  EXPECT_NEAR(double(box.width) / box.height, 1.0, 0.03);
}

TEST(PlanStages, BridgingClosesADoorGap) {
  // Two rooms side by side sharing a wall with a door gap: without bridging one space.
  cv::Mat3b img(700, 1000, cv::Vec3b(255, 255, 255));
  const cv::Scalar k(0, 0, 0);
  cv::rectangle(img, cv::Rect(100, 100, 800, 500), k, 16);
  cv::line(img, cv::Point(500, 100), cv::Point(500, 330), k, 6);
  cv::line(img, cv::Point(500, 380), cv::Point(500, 600), k, 6);  // a 50 px gap
  ExtractOptions opt;
  const plans::Enhanced en = plans::Enhance(img, opt);
  const plans::PlanRegion region = plans::FindPlanRegion(en, opt);
  Report r;
  const plans::FloorPlanPx fp = plans::ExtractFloorPlan(en, region, 40.0, opt, &r);  // 40 px/m: gap 1.25 m
  EXPECT_EQ(fp.spaces.size(), 2u);
  opt.max_bridge_gap_m = 0.5;
  const plans::FloorPlanPx open = plans::ExtractFloorPlan(en, region, 40.0, opt, &r);
  EXPECT_EQ(open.spaces.size(), 1u);
}

TEST(PlanStages, RoomNumbersAreReadIntoTheirRooms) {
  cv::Mat3b img(800, 1200, cv::Vec3b(255, 255, 255));
  const cv::Scalar k(0, 0, 0);
  cv::rectangle(img, cv::Rect(100, 100, 1000, 600), k, 16);
  cv::line(img, cv::Point(600, 100), cv::Point(600, 700), k, 8);
  cv::putText(img, "2.041", cv::Point(250, 420), cv::FONT_HERSHEY_SIMPLEX, 2.0, k, 5, cv::LINE_AA);
  cv::putText(img, "E17", cv::Point(780, 420), cv::FONT_HERSHEY_SIMPLEX, 2.0, k, 5, cv::LINE_AA);
  ExtractOptions opt;
  const plans::Enhanced en = plans::Enhance(img, opt);
  const plans::PlanRegion region = plans::FindPlanRegion(en, opt);
  Report r;
  const plans::FloorPlanPx fp = plans::ExtractFloorPlan(en, region, 40.0, opt, &r);
  ASSERT_EQ(fp.spaces.size(), 2u);
  const auto refs = plans::ReadRoomNumbers(en, region, fp, 40.0, &r);
  std::vector<std::string> sorted = refs;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, (std::vector<std::string>{"2.041", "E17"}));
}

// The whole pipeline on generated worlds: regression floors well below the targets of the
// issue; docs/plan.md holds the measured figures.
TEST(PlanPipeline, GeneratedWorldIsGeoreferencedOnTheRightBuilding) {
  samples::WorldOptions wo;
  wo.seed = 5;
  wo.photo_megapixels = 12;
  const samples::World w = samples::GenerateWorld(wo);
  const OsmData osm = ReadOsmFromString(w.osm_xml, "n.osm");
  PlanOptions opt;
  opt.storey = w.plan_storey;
  Report report;
  const PlanResult r = RunPlanPipeline(w.photo_jpg, "photo.jpg", &osm, opt, &report);
  ASSERT_TRUE(r.georeferenced);
  EXPECT_EQ(r.osm_building, w.osm_building_key);
  EvalOptions eo;
  eo.predicted_storeys_only = true;
  const EvalResult e = Evaluate(w.building, r.building, eo);
  EXPECT_LT(e.centroid_error_m, 0.5);
  EXPECT_LT(e.rotation_error_deg, 1.0);
  EXPECT_GT(e.spaces.recall, 0.6);
  EXPECT_GT(e.spaces.precision, 0.7);
  EXPECT_LT(e.boundary_rms_m, 0.5);
  // Deterministic: the same photo gives the same model.
  const PlanResult again = RunPlanPipeline(w.photo_jpg, "photo.jpg", &osm, opt, &report);
  EXPECT_EQ(BuildingToJson(again.building), BuildingToJson(r.building));
  // Restricted to a building far away: an error naming the distance.
  opt.georef.near_lat_deg = w.building.georeference->origin_lat_deg() + 0.05;
  opt.georef.near_lon_deg = w.building.georeference->origin_lon_deg();
  EXPECT_THROW(RunPlanPipeline(w.photo_jpg, "photo.jpg", &osm, opt, &report), InputError);
  OsmData empty;
  opt.georef = {};
  EXPECT_THROW(RunPlanPipeline(w.photo_jpg, "photo.jpg", &empty, opt, &report), InputError);
}

}  // namespace
}  // namespace indoorkit
