// indoorkit plan on the real evacuation plans in ../shared/data/plans (no vector truth).
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "../../plans/src/stages.h"
#include "../test_util.h"
#include "indoorkit/navmodel/io.h"
#include "indoorkit/plans/plan.h"

namespace indoorkit {
namespace {

std::vector<uint8_t> Bytes(const std::string& path) {
  const std::string s = ReadFileToString(path);
  return {s.begin(), s.end()};
}

TEST(PlanRealData, SimpleCaptureFindsThePlanRegion) {
  const std::string path = test::SharedPath("data/plans/ermakovss/simple_capture.jpg");
  const cv::Mat3b photo = plans::DecodePhoto(Bytes(path), path);
  Report report;
  const plans::SheetResult sheet = plans::FindAndRectifySheet(photo, {}, &report);
  const plans::Enhanced en = plans::Enhance(sheet.rectified, {});
  const plans::PlanRegion region = plans::FindPlanRegion(en, {});
  // The upstream crop of the plan region, located in the full render by template matching,
  // must overlap the region found (IoU of the boxes, in photo pixels).
  const cv::Mat crop = cv::imread(test::SharedPath("data/plans/ermakovss/simple_capture_project.jpg"));
  ASSERT_FALSE(crop.empty());
  cv::Mat res;
  cv::matchTemplate(photo, crop, res, cv::TM_CCOEFF_NORMED);
  cv::Point at;
  double score;
  cv::minMaxLoc(res, nullptr, &score, nullptr, &at);
  ASSERT_GT(score, 0.8);
  const cv::Rect truth(at, crop.size());
  // Region box back in photo pixels (the whole photo is the sheet here, or a rectification).
  std::vector<cv::Point2d> corners = {cv::Point2d(region.box.tl()), cv::Point2d(region.box.br())};
  std::vector<cv::Point2d> mapped;
  cv::perspectiveTransform(corners, mapped, cv::Mat(sheet.photo_from_rectified));
  const cv::Rect found(cv::Point(int(mapped[0].x), int(mapped[0].y)), cv::Point(int(mapped[1].x), int(mapped[1].y)));
  const double iou = double((found & truth).area()) / double((found | truth).area());
  EXPECT_GT(iou, 0.6) << "found " << found << " truth " << truth;
}

TEST(PlanRealData, BothRealPlansGiveAPlausibleModel) {
  for (const char* f : {"simple_capture.jpg", "plan-evakuacii-pri-pozhare.jpg"}) {
    const std::string path = test::SharedPath(std::string("data/plans/ermakovss/") + f);
    Report report;
    PlanOptions opt;
    const PlanResult r = RunPlanPipeline(Bytes(path), path, nullptr, opt, &report);
    ASSERT_EQ(r.building.storeys.size(), 1u) << f;
    const size_t n = r.building.storeys[0].spaces.size();
    EXPECT_GE(n, 3u) << f;
    EXPECT_LE(n, 80u) << f;
    EXPECT_FALSE(r.georeferenced);
    EXPECT_GT(report.Count(Code::kPlanNotGeoreferenced), 0u);
    EXPECT_FALSE(r.overlay_png.empty());
    // Neither marks the viewer in red (a green sign, a black dot): no red sign is claimed.
    EXPECT_FALSE(r.building.storeys[0].viewpoint.has_value()) << f;
    // Their green and red are signal colours, not the drawing's ink.
    EXPECT_EQ(report.Count(Code::kPlanDrawnInColour), 0u) << f;
  }
}

TEST(PlanRealData, TheUpstreamCropOfThePlanIsAPlanToo) {
  // simple_capture_project.jpg is the plan alone, cropped to its walls: it was "no plan
  // drawing found". Looked at (twenty-third session): four spaces (the narrow room at the
  // left, the large room, the vestibule above it with its door beneath an exit sign, the
  // room at the right), four doors and the exit, the paper beyond the walls (the notch at
  // the upper left, the strip below the exit) outside. The exit signs' pictograms are no
  // room labels: the large room was cut between two of them.
  const std::string path = test::SharedPath("data/plans/ermakovss/simple_capture_project.jpg");
  Report report;
  const PlanResult r = RunPlanPipeline(Bytes(path), path, nullptr, PlanOptions{}, &report);
  EXPECT_GT(report.Count(Code::kPlanRegionFillsPicture), 0u);
  EXPECT_EQ(report.Count(Code::kPlanSplitAtLabels), 0u);
  EXPECT_EQ(report.Count(Code::kPlanDrawnInColour), 0u);
  ASSERT_EQ(r.building.storeys.size(), 1u);
  EXPECT_GE(r.building.storeys[0].spaces.size(), 4u);
  EXPECT_LE(r.building.storeys[0].spaces.size(), 5u);
  const cv::Mat3b photo = plans::DecodePhoto(Bytes(path), path);
  Report stage_report;
  const plans::SheetResult sheet = plans::FindAndRectifySheet(photo, {}, &stage_report);
  const plans::Enhanced en = plans::Enhance(sheet.rectified, {});
  const plans::PlanRegion region = plans::FindPlanRegion(en, {});
  const plans::FloorPlanPx fp = plans::ExtractFloorPlan(en, region, region.px_per_m_estimate, {}, &stage_report);
  ASSERT_EQ(fp.inside.size(), cv::Size(669, 517));
  for (const cv::Point outside : {cv::Point(100, 30), cv::Point(500, 490)}) EXPECT_EQ(fp.inside(outside), 0) << outside;
  EXPECT_NE(fp.inside(250, 250), 0);
}

TEST(PlanRealData, TheUpstreamCropPhotographedOnAWallIsItsPlan) {
  // The crop printed and photographed obliquely on a wall: the sheet is found and rectified,
  // and a sliver of the wall stays along its edge; it closed the notch and the strip below
  // the plan, which were rooms.
  const std::string path = test::SharedPath("data/plans/ermakovss/simple_capture_project.jpg");
  const cv::Mat3b crop = plans::DecodePhoto(Bytes(path), path);
  cv::Mat3b photo(1800, 2400, cv::Vec3b(150, 170, 185));
  const std::vector<cv::Point2f> src = {{0, 0}, {float(crop.cols), 0}, {float(crop.cols), float(crop.rows)}, {0, float(crop.rows)}};
  const std::vector<cv::Point2f> dst = {{520, 300}, {1880, 420}, {1930, 1380}, {350, 1500}};
  cv::warpPerspective(crop, photo, cv::getPerspectiveTransform(src, dst), photo.size(), cv::INTER_LINEAR, cv::BORDER_TRANSPARENT);
  cv::GaussianBlur(photo, photo, cv::Size(0, 0), 1.0);
  Report report;
  const plans::SheetResult sheet = plans::FindAndRectifySheet(photo, {}, &report);
  ASSERT_TRUE(sheet.found);
  const plans::Enhanced en = plans::Enhance(sheet.rectified, {});
  const plans::PlanRegion region = plans::FindPlanRegion(en, {});
  EXPECT_TRUE(region.fills_picture);
  const plans::FloorPlanPx fp = plans::ExtractFloorPlan(en, region, region.px_per_m_estimate, {}, &report);
  const cv::Size n = fp.inside.size();
  for (const cv::Point2d at : {cv::Point2d(0.15, 0.06), cv::Point2d(0.75, 0.95)})  // the notch, the strip
    EXPECT_EQ(fp.inside(int(at.y * n.height), int(at.x * n.width)), 0) << at;
  EXPECT_NE(fp.inside(n.height / 2, n.width / 2), 0);
  EXPECT_GE(fp.spaces.size(), 4u);
  EXPECT_LE(fp.spaces.size(), 5u);
}

TEST(PlanRealData, PanelsBelowTheRenderedPlanAreNoSpaces) {
  // The product render has an instruction panel and a legend table framed in thin lines a few
  // pixels below the plan; they were closed into its region (37 spaces, ten in the panels).
  // Looked at: the plan itself holds 24-27 spaces at this resolution.
  const std::string path = test::SharedPath("data/plans/ermakovss/plan-evakuacii-pri-pozhare.jpg");
  Report report;
  const PlanResult r = RunPlanPipeline(Bytes(path), path, nullptr, PlanOptions{}, &report);
  EXPECT_GT(report.Count(Code::kPlanPanelsCut), 0u);
  // The strip of paper left between the outer wall and the panel's frame (0.40 m wide along
  // the wall, its windows taken for doors into it) is no space.
  bool strip = false;
  for (const auto& f : report.findings())
    strip = strip || (f.code == Code::kPlanSpaceDropped && f.message.find("narrower than") != std::string::npos);
  EXPECT_TRUE(strip);
  ASSERT_EQ(r.building.storeys.size(), 1u);
  EXPECT_LE(r.building.storeys[0].spaces.size(), 30u);
  EXPECT_GE(r.building.storeys[0].spaces.size(), 20u);
}

TEST(PlanRealData, TheRealPlansTurnedSidewaysAreTurnedBack) {
  // Both renders turned a quarter either way: their text (Russian; the title, the panels, the
  // legend) runs down the columns, and the sheet is turned back the way that stands it
  // upright; upright or turned over, neither is turned.
  for (const char* f : {"simple_capture.jpg", "plan-evakuacii-pri-pozhare.jpg"}) {
    const std::string path = test::SharedPath(std::string("data/plans/ermakovss/") + f);
    const cv::Mat3b photo = plans::DecodePhoto(Bytes(path), path);
    for (const auto& [code, way] : {std::pair{-1, ""}, std::pair{int(cv::ROTATE_90_CLOCKWISE), "quarter anticlockwise "},
                                    std::pair{int(cv::ROTATE_90_COUNTERCLOCKWISE), "quarter clockwise "},
                                    std::pair{int(cv::ROTATE_180), ""}}) {
      cv::Mat3b turned = photo;
      if (code >= 0) cv::rotate(photo, turned, code);
      std::vector<uint8_t> png;
      cv::imencode(".png", turned, png);
      Report report;
      RunPlanPipeline(png, path, nullptr, PlanOptions{}, &report);
      std::string found = "not turned";
      for (const auto& fi : report.findings())
        if (fi.code == Code::kPlanSheetTurned) found = fi.message;
      if (!*way) EXPECT_EQ(found, "not turned") << f << " " << code;
      else EXPECT_NE(found.find(way), std::string::npos) << f << ": " << found;
    }
  }
}

TEST(PlanRealData, FloorPlanRastersDrawnToTheirEdgeAreTheirPlans) {
  // Estate agents' and architects' floor plans (no evacuation plans, no signal colours) whose
  // drawing runs to the picture's edge: the structure clear of the edge that was taken for
  // the plan was a framed table, a plant in the garden, a text label (0 spaces each). Looked
  // at (twenty-fourth session): example2's rooms and balcony found, the strip between its
  // outer wall and the dimension lines a corridor; example3's rooms but for the tiled
  // bathrooms; 45765448's bedrooms, reception room and hall, its bathrooms and kitchen filled
  // with fixtures.
  struct Case {
    const char* file;
    size_t min_spaces, max_spaces;
  };
  for (const Case& c : {Case{"floorplantoblender3d/example2.png", 15, 45}, Case{"floorplantoblender3d/example3.png", 8, 20},
                        Case{"deepfloorplan_demo/45765448.jpg", 4, 15}}) {
    const std::string path = test::SharedPath(std::string("data/floorplans/") + c.file);
    Report report;
    const PlanResult r = RunPlanPipeline(Bytes(path), path, nullptr, PlanOptions{}, &report);
    EXPECT_GT(report.Count(Code::kPlanRegionFillsPicture), 0u) << c.file;
    ASSERT_EQ(r.building.storeys.size(), 1u) << c.file;
    EXPECT_GE(r.building.storeys[0].spaces.size(), c.min_spaces) << c.file;
    EXPECT_LE(r.building.storeys[0].spaces.size(), c.max_spaces) << c.file;
  }
}

TEST(PlanRealData, AFloorPlanWithItsWallsInDarkRedHasWalls) {
  // deepfloorplan_demo 45719584 draws its walls in dark red (V 144, S 250): taken for a signal
  // colour they were no ink, and no space was found. Its line work outweighs the neutral ink
  // (2.2 times): it is the drawing's ink. (Its scale, estimated from the thickest ink - a
  // table drawn solid - is a third of the true one; the rooms merge where doors are wider
  // than that scale's doors.)
  const std::string path = test::SharedPath("data/floorplans/deepfloorplan_demo/45719584.jpg");
  Report report;
  const PlanResult r = RunPlanPipeline(Bytes(path), path, nullptr, PlanOptions{}, &report);
  EXPECT_EQ(report.Count(Code::kPlanDrawnInColour), 1u);
  ASSERT_EQ(r.building.storeys.size(), 1u);
  EXPECT_GE(r.building.storeys[0].spaces.size(), 3u);
  // (That the real evacuation plans' signal colours are no ink is checked where they are run:
  // BothRealPlansGiveAPlausibleModel, TheUpstreamCropOfThePlanIsAPlanToo.)
}

}  // namespace
}  // namespace indoorkit
