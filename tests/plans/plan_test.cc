// The plan pipeline: bad input, stages on small cases, the whole command on generated worlds.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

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

// A board (a sheet, or a sheet in its frame) photographed on a wall: warped so that its
// corners land on dst, then found and rectified to the given long side.
plans::SheetResult PhotographAndRectify(const cv::Mat3b& board, const std::vector<cv::Point2f>& dst,
                                        const cv::Vec3b& wall, int long_side, Report* r) {
  const std::vector<cv::Point2f> src = {{0, 0}, {float(board.cols), 0}, {float(board.cols), float(board.rows)},
                                        {0, float(board.rows)}};
  cv::Mat3b photo(900, 1200, wall);
  cv::warpPerspective(board, photo, cv::getPerspectiveTransform(src, dst), photo.size(), cv::INTER_LINEAR,
                      cv::BORDER_TRANSPARENT);
  SheetOptions opt;
  opt.rectified_long_side_px = long_side;
  return plans::FindAndRectifySheet(photo, opt, r);
}

// A sheet warped onto a photo already drawn (a wall with what stands round the sheet), its
// corners landing on dst; then found. The corners found are to be within tol of dst.
void ExpectSheetFoundAt(cv::Mat3b photo, const cv::Mat3b& sheet, const std::vector<cv::Point2f>& dst, double tol) {
  const std::vector<cv::Point2f> src = {{0, 0}, {float(sheet.cols), 0}, {float(sheet.cols), float(sheet.rows)},
                                        {0, float(sheet.rows)}};
  cv::warpPerspective(sheet, photo, cv::getPerspectiveTransform(src, dst), photo.size(), cv::INTER_LINEAR,
                      cv::BORDER_TRANSPARENT);
  Report r;
  const plans::SheetResult res = plans::FindAndRectifySheet(photo, SheetOptions{}, &r);
  ASSERT_TRUE(res.found);
  for (size_t i = 0; i < 4; ++i) EXPECT_LT(cv::norm(res.corners[i] - cv::Point2d(dst[i])), tol) << i;
}

TEST(PlanStages, SheetRectificationRecoversAKnownQuad) {
  // A white sheet with a black square, warped by a known homography onto a grey wall.
  cv::Mat3b sheet(707, 1000, cv::Vec3b(250, 250, 250));
  cv::rectangle(sheet, cv::Rect(300, 200, 300, 300), cv::Scalar(0, 0, 0), 12);
  const std::vector<cv::Point2f> dst = {{180, 140}, {1050, 190}, {1010, 800}, {150, 760}};
  Report r;
  const plans::SheetResult res = PhotographAndRectify(sheet, dst, cv::Vec3b(120, 110, 100), 1000, &r);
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

TEST(PlanStages, NotePinnedBesideTheSheetIsNoPartOfIt) {
  // A sheet in a red frame, a white note sticking out from behind the frame's right edge: the
  // note's outline joins the frame's, and the hull of both is a quadrilateral too, larger and
  // as bright, with one side along no edge (rectified, the plan was sheared out of the image:
  // "no plan drawing found"). The frame's own quad is taken.
  cv::Mat3b sheet(707, 1000, cv::Vec3b(60, 40, 170));
  cv::rectangle(sheet, cv::Rect(40, 40, 920, 627), cv::Scalar(250, 250, 250), cv::FILLED);
  cv::rectangle(sheet, cv::Rect(300, 200, 300, 300), cv::Scalar(0, 0, 0), 12);
  cv::Mat3b photo(900, 1200, cv::Vec3b(120, 110, 100));
  cv::rectangle(photo, cv::Rect(900, 520, 200, 160), cv::Scalar(245, 245, 245), cv::FILLED);  // the note
  ExpectSheetFoundAt(photo, sheet, {{180, 140}, {950, 150}, {970, 700}, {200, 760}}, 6.0);
}

TEST(PlanStages, TheSheetIsFoundOnAStretchOfWallBetweenAPillarAndTwoBands) {
  // The wall between a dark pillar on the left, a ceiling band and a skirting band is a
  // large bright quad of its own (its right side a few pixels inside the photo's edge, so
  // not the photo's crop), drawn square to the photo while the sheet is seen obliquely:
  // rectified by it, the plan stays sheared. The sheet (brighter, under half the stretch) is
  // taken, and not the legend box inside the sheet (brighter than its surround too).
  cv::Mat3b sheet(707, 1000, cv::Vec3b(250, 250, 250));
  cv::rectangle(sheet, cv::Rect(300, 150, 300, 300), cv::Scalar(0, 0, 0), 12);
  cv::rectangle(sheet, cv::Rect(150, 560, 700, 110), cv::Scalar(0, 0, 0), 3);  // the legend box
  cv::Mat3b photo(900, 1200, cv::Vec3b(200, 205, 210));
  cv::rectangle(photo, cv::Rect(0, 0, 120, 900), cv::Scalar(110, 90, 70), cv::FILLED);    // the pillar
  cv::rectangle(photo, cv::Rect(120, 0, 1080, 60), cv::Scalar(150, 145, 150), cv::FILLED);  // ceiling
  cv::rectangle(photo, cv::Rect(120, 840, 1080, 60), cv::Scalar(150, 145, 150), cv::FILLED);  // skirting
  cv::rectangle(photo, cv::Rect(1192, 60, 8, 780), cv::Scalar(120, 120, 120), cv::FILLED);  // a door frame
  ExpectSheetFoundAt(photo, sheet, {{380, 260}, {880, 220}, {900, 640}, {360, 600}}, 6.0);
}

TEST(PlanStages, TheSheetInAThinFrameIsNotPassedOverForThePlansOutline) {
  // Seed 253: a frame a few pixels wide, so the sheet's own quad covers 94 % of the frame's
  // (taken for one edge's contours, it was skipped), and the plan's outline inside is a quad
  // under half the frame's, brighter than the frame's with the sheet's dark title and
  // panels in it. Rectified by the plan's outline alone, there was no sheet left to cut the
  // drawing from: 0 of 71 spaces.
  cv::Mat3b board(735, 1028, cv::Vec3b(175, 178, 180));
  cv::Mat3b sheet = board(cv::Rect(14, 14, 1000, 707));
  sheet.setTo(cv::Vec3b(245, 245, 245));
  cv::rectangle(sheet, cv::Rect(20, 15, 640, 85), cv::Scalar(60, 140, 20), cv::FILLED);  // the title
  cv::rectangle(sheet, cv::Rect(700, 30, 280, 200), cv::Scalar(30, 30, 200), cv::FILLED);  // a red panel
  cv::rectangle(sheet, cv::Rect(700, 250, 280, 200), cv::Scalar(60, 140, 20), cv::FILLED);  // a green one
  for (int y = 480; y < 690; y += 14) cv::line(sheet, cv::Point(710, y), cv::Point(960, y), cv::Scalar(40, 40, 40), 4);
  cv::rectangle(sheet, cv::Rect(80, 150, 520, 440), cv::Scalar(0, 0, 0), 6);  // the plan
  const std::vector<cv::Point2f> dst = {{160, 130}, {1060, 170}, {1030, 790}, {140, 750}};
  Report r;
  const plans::SheetResult res = PhotographAndRectify(board, dst, cv::Vec3b(110, 100, 95), 1000, &r);
  ASSERT_TRUE(res.found);
  for (size_t i = 0; i < 4; ++i) EXPECT_LT(cv::norm(res.corners[i] - cv::Point2d(dst[i])), 8.0) << i;
}

TEST(PlanStages, ASheetWhoseOutlineANoteBreaksIsFoundByItsFourSides) {
  // Seed 281: a board seen 30 degrees off axis, a note pinned over its lower edge and hanging
  // below it, the paper inside a light rim, a title band near its top; a pillar and a ceiling
  // band on the wall round it. The board's outline joins the note's (no quad), the rim's inner
  // outline is cut across a corner by the title band: no closed edge gives the sheet. Its
  // four straight sides do, and not the pillar's and the ceiling's lines that meet above it
  // (two of that quad's corners are where no edges meet).
  cv::Mat3b board(707, 1000, cv::Vec3b(225, 228, 228));
  cv::rectangle(board, cv::Rect(12, 12, 976, 683), cv::Scalar(250, 250, 250), cv::FILLED);
  cv::rectangle(board, cv::Rect(24, 24, 952, 60), cv::Scalar(60, 140, 20), cv::FILLED);  // the title
  cv::rectangle(board, cv::Rect(300, 200, 300, 300), cv::Scalar(0, 0, 0), 12);
  cv::Mat3b photo(900, 1200, cv::Vec3b(150, 170, 150));
  cv::rectangle(photo, cv::Rect(90, 0, 40, 900), cv::Scalar(110, 100, 30), cv::FILLED);  // the pillar
  cv::rectangle(photo, cv::Rect(0, 0, 1200, 12), cv::Scalar(190, 200, 190), cv::FILLED);  // ceiling
  const std::vector<cv::Point2f> dst = {{300, 250}, {956, 130}, {1016, 655}, {227, 704}};
  const std::vector<cv::Point2f> src = {{0, 0}, {1000, 0}, {1000, 707}, {0, 707}};
  cv::warpPerspective(board, photo, cv::getPerspectiveTransform(src, dst), photo.size(), cv::INTER_LINEAR,
                      cv::BORDER_TRANSPARENT);
  cv::rectangle(photo, cv::Rect(640, 640, 130, 80), cv::Scalar(242, 242, 238), cv::FILLED);  // the note
  for (int y = 655; y < 710; y += 12) cv::line(photo, cv::Point(650, y), cv::Point(760, y), cv::Scalar(90, 90, 90), 2);
  cv::GaussianBlur(photo, photo, cv::Size(3, 3), 0.8);
  Report r;
  const plans::SheetResult res = plans::FindAndRectifySheet(photo, SheetOptions{}, &r);
  ASSERT_TRUE(res.found);
  EXPECT_EQ(r.Count(Code::kPlanSheetFromLines), 1u);
  for (size_t i = 0; i < 4; ++i) EXPECT_LT(cv::norm(res.corners[i] - cv::Point2d(dst[i])), 6.0) << i;
}

TEST(PlanStages, ARoomInThickWallsOnAScanIsNoSheet) {
  // A scan of a plan, no sheet edge in it: a room drawn in walls 14 px thick, doors in them,
  // is a bright quad bounded by four long straight dark edges ending in corners. But paper
  // lies beyond its walls, where a sheet has its background: the whole image is the sheet.
  cv::Mat3b scan(900, 1200, cv::Vec3b(252, 252, 252));
  cv::rectangle(scan, cv::Rect(30, 150, 720, 700), cv::Scalar(0, 0, 0), 14);
  cv::rectangle(scan, cv::Rect(743, 20, 430, 830), cv::Scalar(0, 0, 0), 14);
  for (const cv::Rect door : {cv::Rect(300, 140, 60, 20), cv::Rect(20, 500, 20, 60), cv::Rect(500, 840, 60, 20),
                              cv::Rect(1163, 400, 20, 60)})
    cv::rectangle(scan, door, cv::Scalar(252, 252, 252), cv::FILLED);
  cv::line(scan, cv::Point(400, 300), cv::Point(400, 700), cv::Scalar(40, 150, 40), 8);  // a route
  Report r;
  const plans::SheetResult res = plans::FindAndRectifySheet(scan, SheetOptions{}, &r);
  EXPECT_FALSE(res.found);
  EXPECT_EQ(r.Count(Code::kPlanSheetFromLines), 0u);
  EXPECT_EQ(r.Count(Code::kPlanNoSheetQuad), 1u);
}

TEST(PlanStages, ABuildingsClosedOuterWallOnAScanIsNoSheetsFrame) {
  // A render of a plan: a building whose outer wall runs closed round it, 60 px in from the
  // picture's edge, a title above; twelve rooms along a corridor. The wall's outline is a
  // bright quad with a band round it, and it was taken for a frame round the sheet: the plan
  // was cut out inside the wall, its rooms at the picture's edge (5 of 13 spaces). The paper
  // beyond the wall is the paper inside it.
  cv::Mat3b scan(1000, 1400, cv::Vec3b(250, 250, 250));
  const cv::Scalar k(0, 0, 0), paper(250, 250, 250);
  const cv::Rect b(60, 120, 1280, 820);
  cv::putText(scan, "EVACUATION PLAN", cv::Point(60, 100), cv::FONT_HERSHEY_SIMPLEX, 1.5, k, 3, cv::LINE_AA);
  cv::rectangle(scan, b, k, 14);
  const int cy = b.y + b.height / 2;
  for (const int y : {cy - 40, cy + 40}) cv::line(scan, cv::Point(b.x, y), cv::Point(b.br().x, y), k, 6);
  for (int i = 0; i < 6; ++i) {
    const int x = b.x + i * b.width / 6;
    if (i > 0) {
      cv::line(scan, cv::Point(x, b.y), cv::Point(x, cy - 40), k, 6);
      cv::line(scan, cv::Point(x, cy + 40), cv::Point(x, b.br().y), k, 6);
    }
    for (const int y : {cy - 40, cy + 40}) cv::line(scan, cv::Point(x + 40, y), cv::Point(x + 70, y), paper, 8);  // doors
    cv::putText(scan, std::to_string(101 + i), cv::Point(x + 40, b.y + 120), cv::FONT_HERSHEY_SIMPLEX, 0.8, k, 2, cv::LINE_AA);
    cv::putText(scan, std::to_string(201 + i), cv::Point(x + 40, cy + 160), cv::FONT_HERSHEY_SIMPLEX, 0.8, k, 2, cv::LINE_AA);
  }
  cv::line(scan, cv::Point(b.x + 60, cy), cv::Point(b.br().x - 60, cy), cv::Scalar(60, 160, 30), 4);  // the route
  cv::GaussianBlur(scan, scan, cv::Size(0, 0), 0.8);
  Report r;
  const plans::SheetResult res = plans::FindAndRectifySheet(scan, SheetOptions{}, &r);
  EXPECT_FALSE(res.found);
  EXPECT_EQ(r.Count(Code::kPlanSheetFrame), 0u);
  ExtractOptions opt;
  const plans::Enhanced en = plans::Enhance(res.rectified, opt);
  const plans::FloorPlanPx fp = plans::ExtractFloorPlan(en, plans::FindPlanRegion(en, opt), 40.0, opt, &r);
  EXPECT_EQ(fp.spaces.size(), 13u) << "twelve rooms and the corridor";
}

TEST(PlanStages, SheetInAFrameIsCutOutOfItWithItsOwnAspect) {
  // An A-series sheet (1.414) in a black frame 50 px wide all round: the frame's outline is
  // the bright quad's (1.373); the sheet's aspect is the sheet's, with a dark title band
  // along its top (where the paper does not start after the frame) notwithstanding.
  cv::Mat3b board(807, 1100, cv::Vec3b(30, 30, 30));
  cv::Mat3b sheet = board(cv::Rect(50, 50, 1000, 707));
  sheet.setTo(cv::Vec3b(250, 250, 250));
  cv::rectangle(sheet, cv::Rect(0, 0, 1000, 60), cv::Scalar(90, 60, 20), cv::FILLED);  // title band
  cv::rectangle(sheet, cv::Rect(300, 200, 300, 300), cv::Scalar(0, 0, 0), 12);
  // Seen head-on (the aspect is then the side ratio; Zhang & He's estimate of an oblique view
  // is tested above): 1100 x 807 board -> 990 x 726 px.
  const std::vector<cv::Point2f> dst = {{100, 80}, {1090, 80}, {1090, 806}, {100, 806}};
  Report r;
  const plans::SheetResult res = PhotographAndRectify(board, dst, cv::Vec3b(200, 200, 195), 1100, &r);
  ASSERT_TRUE(res.found);
  EXPECT_NEAR(res.aspect, 1000.0 / 707.0, 0.012);
  EXPECT_EQ(r.Count(Code::kPlanSheetFrame), 1u);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(res.frame_px[k], 50, 6) << k;  // rectified at 1100 px: 1:1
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
  opt.split_neck_m = 0;  // (else the open gap, 1.07 m in the free space, is cut as a neck)
  const plans::FloorPlanPx open = plans::ExtractFloorPlan(en, region, 40.0, opt, &r);
  EXPECT_EQ(open.spaces.size(), 1u);
}

// Two rooms side by side at 40 px/m, "2.041" in the left one (x 250-440), "E17" in the right.
cv::Mat3b TwoLabelledRooms() {
  cv::Mat3b img(800, 1200, cv::Vec3b(255, 255, 255));
  const cv::Scalar k(0, 0, 0);
  cv::rectangle(img, cv::Rect(100, 100, 1000, 600), k, 16);
  cv::line(img, cv::Point(600, 100), cv::Point(600, 700), k, 8);
  cv::putText(img, "2.041", cv::Point(250, 420), cv::FONT_HERSHEY_SIMPLEX, 2.0, k, 5, cv::LINE_AA);
  cv::putText(img, "E17", cv::Point(780, 420), cv::FONT_HERSHEY_SIMPLEX, 2.0, k, 5, cv::LINE_AA);
  return img;
}

TEST(PlanStages, RoomNumbersAreReadIntoTheirRooms) {
  ExtractOptions opt;
  const plans::Enhanced en = plans::Enhance(TwoLabelledRooms(), opt);
  const plans::PlanRegion region = plans::FindPlanRegion(en, opt);
  Report r;
  const plans::FloorPlanPx fp = plans::ExtractFloorPlan(en, region, 40.0, opt, &r);
  ASSERT_EQ(fp.spaces.size(), 2u);
  const auto refs = plans::ReadRoomNumbers(en, region, fp, 40.0, ExtractOptions().min_label_px, &r);
  std::vector<std::string> sorted = refs;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, (std::vector<std::string>{"2.041", "E17"}));
}

// Rooms in a row, 375 px wide at 40 px/m, each labelled with its text: the room numbers read,
// sorted (empty where the rooms are not found); the stages' findings go to `r`.
std::vector<std::string> ReadRoomsInARow(const std::vector<std::string>& labels, Report* r) {
  const int n = int(labels.size());
  cv::Mat3b img(700, 375 * n + 200, cv::Vec3b(255, 255, 255));
  const cv::Scalar k(0, 0, 0);
  cv::rectangle(img, cv::Rect(100, 100, 375 * n, 500), k, 16);
  for (int i = 0; i < n; ++i) {
    if (i > 0) cv::line(img, cv::Point(100 + 375 * i, 100), cv::Point(100 + 375 * i, 600), k, 8);
    cv::putText(img, labels[size_t(i)], cv::Point(160 + 375 * i, 380), cv::FONT_HERSHEY_SIMPLEX, 2.0, k, 5, cv::LINE_AA);
  }
  ExtractOptions opt;
  const plans::Enhanced en = plans::Enhance(img, opt);
  const plans::PlanRegion region = plans::FindPlanRegion(en, opt);
  const plans::FloorPlanPx fp = plans::ExtractFloorPlan(en, region, 40.0, opt, r);
  EXPECT_EQ(fp.spaces.size(), labels.size());
  if (fp.spaces.size() != labels.size()) return {};
  std::vector<std::string> refs = plans::ReadRoomNumbers(en, region, fp, 40.0, opt.min_label_px, r);
  std::sort(refs.begin(), refs.end());
  return refs;
}

// Whether the OCR's finding says `text`.
bool OcrSays(const Report& r, const std::string& text) {
  for (const auto& f : r.findings())
    if (f.code == Code::kPlanOcrRead && f.message.find(text) != std::string::npos) return true;
  return false;
}

TEST(PlanStages, ARoomNumberNotOfThePlansSchemeIsLeftOut) {
  // Four rooms: three numbered E01-E03, the fourth "2.041" (a misread, as far as the plan's
  // scheme can tell): it is left out, and said so.
  Report r;
  EXPECT_EQ(ReadRoomsInARow({"E01", "E02", "E03", "2.041"}, &r), (std::vector<std::string>{"", "E01", "E02", "E03"}));
  EXPECT_TRUE(OcrSays(r, "1 reads left out: not of the plan's numbering scheme A99"));
}

TEST(PlanStages, ANumberReadInTwoRoomsIsLeftOutOfBoth) {
  // Five rooms E01, E02, E04, E06, the last "E01" again: one of the two is a misread, and
  // Tesseract is as sure of both (printed alike), so neither is kept; said so.
  Report r;
  EXPECT_EQ(ReadRoomsInARow({"E01", "E02", "E04", "E06", "E01"}, &r), (std::vector<std::string>{"", "", "E02", "E04", "E06"}));
  EXPECT_TRUE(OcrSays(r, "2 reads left out: their number was read in another room too"));
}

TEST(PlanStages, ALabelRunningIntoTheWallImageIsReadWhole) {
  // A label joined to a door's arc is taken into the wall image in part: the word found in
  // the free ink ends there, its box is run on along its rows over the ink (the label split
  // and the walls are not redone here: the extracted walls are given the label's right half).
  ExtractOptions opt;
  const plans::Enhanced en = plans::Enhance(TwoLabelledRooms(), opt);
  const plans::PlanRegion region = plans::FindPlanRegion(en, opt);
  Report r;
  plans::FloorPlanPx fp = plans::ExtractFloorPlan(en, region, 40.0, opt, &r);
  ASSERT_EQ(fp.spaces.size(), 2u);
  const cv::Rect tail(345, 360, 120, 70);  // "41" of "2.041" (it spans x 250-440)
  fp.walls(tail) |= en.dark(tail);
  const auto refs = plans::ReadRoomNumbers(en, region, fp, 40.0, opt.min_label_px, &r);
  std::vector<std::string> sorted = refs;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, (std::vector<std::string>{"2.041", "E17"}));
}

TEST(PlanStages, ThePhotosBlurIsMeasuredAcrossStepEdges) {
  // Walls 12 px thick and filled signs on paper, blurred by a known Gaussian, with the
  // photo's noise: the measure is the blur's sigma.
  cv::Mat1b sheet(600, 800, uchar(245));
  cv::rectangle(sheet, cv::Rect(60, 60, 680, 480), cv::Scalar(20), 12);
  cv::line(sheet, cv::Point(400, 60), cv::Point(400, 540), cv::Scalar(20), 12);
  cv::line(sheet, cv::Point(60, 300), cv::Point(740, 300), cv::Scalar(20), 12);
  for (int i = 0; i < 6; ++i) cv::rectangle(sheet, cv::Rect(100 + 100 * i, 120, 30, 30), cv::Scalar(40), cv::FILLED);
  cv::RNG rng(7);
  for (double sigma : {0.7, 1.1, 1.6}) {
    cv::Mat1f f;
    sheet.convertTo(f, CV_32F);
    cv::GaussianBlur(f, f, cv::Size(0, 0), sigma);
    cv::Mat1f noise(f.size());
    rng.fill(noise, cv::RNG::NORMAL, 0, 4);
    cv::Mat1b photo;
    cv::Mat1f(f + noise).convertTo(photo, CV_8U);
    EXPECT_NEAR(plans::EdgeBlurSigma(photo, cv::Rect(0, 0, 800, 600)), sigma, 0.1) << sigma;
  }
  // Nothing but paper and hairlines: no step edges to measure.
  cv::Mat1b hair(600, 800, uchar(245));
  cv::line(hair, cv::Point(50, 50), cv::Point(750, 50), cv::Scalar(20), 1);
  EXPECT_EQ(plans::EdgeBlurSigma(hair, cv::Rect(0, 0, 800, 600)), 0.0);
}

TEST(PlanStages, RoomNumbersAreFittedToThePlansNumberingScheme) {
  // Wings A to D: a B read as 8 or 6, a dash lost, an O for a 0; a fragment of another shape
  // and an empty read stay; the wing letters are no misreads of one another.
  std::vector<std::string> wings = {"A-201", "A-202", "B-203", "C-204", "D-205", "8-206",
                                    "6-207", "A208",  "A-2",   "",      "B-2O9", "C-210"};
  EXPECT_EQ(plans::FitToNumberingScheme(&wings), 4);
  EXPECT_EQ(wings, (std::vector<std::string>{"A-201", "A-202", "B-203", "C-204", "D-205", "B-206", "B-207",
                                             "A-208", "A-2", "", "B-209", "C-210"}));
  // The storey's digit every read shares: a 4 and a 5 where eight reads have 3.
  std::vector<std::string> dotted = {"3.001", "3.003", "3.004", "4.005", "3.006", "3.007",
                                     "3.009", "3.010", "5.011", "3.012"};
  EXPECT_EQ(plans::FitToNumberingScheme(&dotted), 2);
  EXPECT_EQ(dotted[3], "3.005");
  EXPECT_EQ(dotted[8], "3.011");
  // A leading letter all share, lost in one read; one misread as another letter.
  std::vector<std::string> letter = {"E01", "E02", "E03", "04", "E05", "E06", "E07", "E08", "E09", "E10", "L11"};
  EXPECT_EQ(plans::FitToNumberingScheme(&letter), 2);
  EXPECT_EQ(letter[3], "E04");
  EXPECT_EQ(letter[10], "E11");
  // The leading letter lost on most reads: the shorter reads vote for the longer shape, which
  // has three reads of its own; the lost letter is put back.
  std::vector<std::string> lost = {"E01", "02", "E03", "04", "E05", "06", "07"};
  std::string scheme;
  EXPECT_EQ(plans::FitToNumberingScheme(&lost, &scheme), 4);
  EXPECT_EQ(scheme, "A99");
  EXPECT_EQ(lost, (std::vector<std::string>{"E01", "E02", "E03", "E04", "E05", "E06", "E07"}));
  // A digit more read at the front of a field ("27.074" for "2.074") is no lost field: the
  // shorter reads do not vote for the longer shape (seed 6), which then has too few reads.
  std::vector<std::string> extra = {"2.071", "2.072", "2.073", "27.074", "27.075", "2.076", "27.077", "2.078"};
  EXPECT_EQ(plans::FitToNumberingScheme(&extra, &scheme), 0);
  EXPECT_EQ(scheme, "9.999");
  // The leading letter lost on two reads, where two of the 19 that kept it read it as another
  // (seed 230: at nine in ten needed, 17 of 19, the lost letters were not put back).
  std::vector<std::string> blurred = {"E01", "E02", "E03", "E04", "E05", "E06", "E07", "E08", "E09", "E10", "E11",
                                      "E12", "E13", "E14", "E15", "E16", "E17", "C26", "L09", "37", "31"};
  EXPECT_EQ(plans::FitToNumberingScheme(&blurred), 2);
  EXPECT_EQ(blurred[19], "E37");
  EXPECT_EQ(blurred[20], "E31");
  // A B wing whose letter was read as 8 or 5 on all its labels, beside an A wing: the letter
  // next after A. A 0 there is no wing's letter (O does not follow a letter read).
  std::vector<std::string> wing_b = {"A-001", "A-002", "A-003", "A-004", "8-001", "5-002", "0-003"};
  EXPECT_EQ(plans::FitToNumberingScheme(&wing_b), 2);
  EXPECT_EQ(wing_b, (std::vector<std::string>{"A-001", "A-002", "A-003", "A-004", "B-001", "B-002", "0-003"}));
  // The separator lost on most reads (seed 23): those vote for the shape with it, which has
  // three reads of its own; the separator is put back.
  std::vector<std::string> dash = {"A-101", "A-102", "A-103", "A104", "A105", "A106", "A107", "A108"};
  EXPECT_EQ(plans::FitToNumberingScheme(&dash, &scheme), 5);
  EXPECT_EQ(scheme, "A-999");
  EXPECT_EQ(dash[7], "A-108");
  // The digit after a constant leading letter read as many letters, each a digit's confusion
  // (seed 73, "AS1" for "A51"): that position is a digit. A letter field read as a few
  // letters stays one (the wings above).
  std::vector<std::string> digit = {"A44", "A32", "A17", "AS1", "AT4", "AG4", "AB3", "AZ1", "AS2", "AT7", "AO8"};
  EXPECT_EQ(plans::FitToNumberingScheme(&digit, &scheme), 8);
  EXPECT_EQ(scheme, "A99");
  EXPECT_EQ(digit, (std::vector<std::string>{"A44", "A32", "A17", "A51", "A74", "A64", "A83", "A21", "A52", "A77", "A08"}));
  std::vector<std::string> two_letters = {"EG1", "EG2", "EG3", "EG4", "UG1", "UG2", "E11", "E12", "E13"};
  EXPECT_EQ(plans::FitToNumberingScheme(&two_letters, &scheme), 0);
  EXPECT_EQ(scheme, "AA9");
  // No scheme most reads share: nothing changes.
  std::vector<std::string> mixed = {"A-1", "2.04", "E17", "8-206"};
  EXPECT_EQ(plans::FitToNumberingScheme(&mixed), 0);
  EXPECT_EQ(mixed[3], "8-206");
}

// A compass rose as plans draw it: a ring, a kite needle (north half filled), an N beyond the
// north tip that touches the ring.
void DrawCompass(cv::Mat3b& img, cv::Point2d c, double north_deg, bool letter = true) {
  const double a = north_deg * M_PI / 180;
  const cv::Point2d n(std::sin(a), -std::cos(a)), v(-n.y, n.x);
  const cv::Scalar k(20, 20, 20);
  cv::circle(img, c, 60, k, 3, cv::LINE_AA);
  std::vector<cv::Point> kite = {c + n * 55, c + v * 18, c - n * 40, c - v * 18};
  cv::fillConvexPoly(img, std::vector<cv::Point>{kite[0], kite[1], kite[2]}, k, cv::LINE_AA);
  cv::polylines(img, kite, true, k, 2, cv::LINE_AA);
  const cv::Point2d t = c + n * 78;
  if (letter) cv::putText(img, "N", cv::Point(int(t.x - 11), int(t.y + 12)), cv::FONT_HERSHEY_SIMPLEX, 1.0, k, 3, cv::LINE_AA);
}

cv::Mat3b SheetWithPlan() {
  cv::Mat3b img(900, 1400, cv::Vec3b(250, 250, 250));
  const cv::Scalar k(0, 0, 0);
  cv::rectangle(img, cv::Rect(100, 150, 800, 500), k, 14);
  cv::line(img, cv::Point(500, 150), cv::Point(500, 650), k, 6);
  return img;
}

TEST(PlanStages, ALongNarrowPlanDrawnSmallIsFoundBesideItsTitleAndLegend) {
  // A sheet 2400 px across: a bold title, a legend table of ten framed cells, and a building
  // 60 m x 8 m drawn at 10 px/m, rooms 35 x 30 px off a corridor. The metre-sized closing
  // that finds the drawings shuts its rooms: counted on its ink closed finer, the plan's
  // rooms outweigh the legend's cells and the title's ink. (A panel of text: the pipeline
  // test on seed 65.)
  cv::Mat3b img(1700, 2400, cv::Vec3b(250, 250, 250));
  const cv::Scalar k(0, 0, 0);
  cv::putText(img, "EVACUATION PLAN", cv::Point(500, 170), cv::FONT_HERSHEY_SIMPLEX, 4.0, k, 22, cv::LINE_AA);
  cv::rectangle(img, cv::Rect(1500, 700, 700, 800), k, 3);
  for (int r = 1; r < 5; ++r) cv::line(img, cv::Point(1500, 700 + 160 * r), cv::Point(2200, 700 + 160 * r), k, 3);
  cv::line(img, cv::Point(1850, 700), cv::Point(1850, 1500), k, 3);
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 2; ++c) cv::circle(img, cv::Point(1580 + 350 * c, 780 + 160 * r), 30, k, cv::FILLED);
  const cv::Rect plan(700, 450, 80, 600);
  cv::rectangle(img, plan, k, 5);
  for (const int x : {730, 750}) cv::line(img, cv::Point(x, 450), cv::Point(x, 1050), k, 2);  // the corridor
  for (int y = 485; y < 1050; y += 35) {
    cv::line(img, cv::Point(700, y), cv::Point(715, y), k, 2);  // each room's wall, a door gap in it
    cv::line(img, cv::Point(724, y), cv::Point(730, y), k, 2);
    cv::line(img, cv::Point(750, y), cv::Point(780, y), k, 2);
  }
  ExtractOptions opt;
  const plans::Enhanced en = plans::Enhance(img, opt);
  const plans::PlanRegion region = plans::FindPlanRegion(en, opt);
  EXPECT_GT((region.box & plan).area(), 0.9 * plan.area()) << region.box;
  EXPECT_LT(region.box.area(), 1.3 * plan.area()) << region.box;
}

TEST(PlanStages, TwoRowsOfRoomsAlongAWideCorridorOpenAtItsEndsAreOnePlan) {
  // Two rows of rooms along a corridor 100 px wide (the region's closing is 29 px here),
  // open at both ends (exits): each row is an ink structure of its own, and the plan was one
  // row. The other row beside it joins; the title above, as close and as long, does not.
  cv::Mat3b img(1700, 2400, cv::Vec3b(250, 250, 250));
  const cv::Scalar k(0, 0, 0);
  cv::putText(img, "EVACUATION PLAN", cv::Point(560, 360), cv::FONT_HERSHEY_SIMPLEX, 3.0, k, 14, cv::LINE_AA);
  for (const auto& [y0, y1] : {std::pair{420, 800}, std::pair{900, 1280}}) {
    cv::rectangle(img, cv::Rect(300, y0, 1800, y1 - y0), k, 14);
    const int door_y = y0 == 420 ? 800 : 900;  // the doors in the corridor's wall
    cv::rectangle(img, cv::Rect(301, door_y - 7, 1798, 14), cv::Scalar(250, 250, 250), cv::FILLED);
    for (int x = 300; x < 2100; x += 300) {
      cv::line(img, cv::Point(x, y0), cv::Point(x, y1), k, 8);
      cv::line(img, cv::Point(x, door_y), cv::Point(x + 200, door_y), k, 14);  // a door of 100 px
    }
    cv::line(img, cv::Point(2100, y0), cv::Point(2100, y1), k, 14);
  }
  ExtractOptions opt;
  const plans::Enhanced en = plans::Enhance(img, opt);
  const plans::PlanRegion region = plans::FindPlanRegion(en, opt);
  EXPECT_LT(region.box.y, 430) << region.box;
  EXPECT_GT(region.box.br().y, 1270) << region.box;
  EXPECT_GT(region.box.y, 380) << "the title is no part of the plan: " << region.box;
}

// A picture cropped close round the drawing (the real simple_capture_project): an L whose
// walls run a few pixels from the picture's edge, a notch of paper at the upper left and a
// strip below, an exit in the lower wall. With `sliver`, the crop photographed and rectified:
// a line of what lay round it, 2 px, along the picture's edge.
void ExpectTheCroppedPlanFound(bool sliver) {
  cv::Mat3b img(600, 900, cv::Vec3b(245, 245, 245));
  const cv::Scalar k(0, 0, 0), paper(245, 245, 245);
  const std::vector<cv::Point> shell = {{300, 6}, {892, 6}, {892, 570}, {6, 570}, {6, 40}, {300, 40}};
  cv::polylines(img, shell, true, k, 12);
  cv::line(img, cv::Point(560, 6), cv::Point(560, 570), k, 8);  // two rooms
  cv::line(img, cv::Point(560, 300), cv::Point(560, 328), paper, 10);  // the door between them
  cv::line(img, cv::Point(250, 570), cv::Point(280, 570), paper, 14);  // an exit, the route out
  cv::line(img, cv::Point(265, 420), cv::Point(265, 599), cv::Scalar(60, 160, 30), 4);
  cv::putText(img, "A1", cv::Point(250, 320), cv::FONT_HERSHEY_SIMPLEX, 1.5, k, 4, cv::LINE_AA);
  cv::putText(img, "A2", cv::Point(680, 320), cv::FONT_HERSHEY_SIMPLEX, 1.5, k, 4, cv::LINE_AA);
  if (sliver) cv::rectangle(img, cv::Rect(0, 0, img.cols, img.rows), cv::Scalar(90, 100, 110), 4);
  cv::GaussianBlur(img, img, cv::Size(0, 0), 1.0);
  ExtractOptions opt;
  const plans::Enhanced en = plans::Enhance(img, opt);
  const plans::PlanRegion region = plans::FindPlanRegion(en, opt);
  EXPECT_TRUE(region.fills_picture);
  Report r;
  const plans::FloorPlanPx fp = plans::ExtractFloorPlan(en, region, 30.0, opt, &r);
  EXPECT_EQ(fp.spaces.size(), 2u);
  for (const cv::Point outside : {cv::Point(100, 15), cv::Point(450, 590)}) {
    EXPECT_EQ(fp.inside(outside), 0) << "beyond the walls: " << outside;
    for (const auto& sp : fp.spaces) EXPECT_LT(cv::pointPolygonTest(sp.rings[0], outside, false), 0) << outside;
  }
  int exits = 0;
  for (const auto& d : fp.doors) exits += d.exit;
  EXPECT_EQ(exits, 1);
}

TEST(PlanStages, APlanCroppedToItsWallsIsThePlanAndWhatLiesBeyondThemIsOutside) {
  // It was "no plan drawing found" (every structure touched the edge); then, with the edge
  // taken for ink by the closing, the notch and the strip (through the exit) were rooms.
  ExpectTheCroppedPlanFound(false);
}

TEST(PlanStages, TheSliverRoundAPhotographedCropIsNoWall) {
  // The line along the edge closed the notch and the strip: rooms again.
  ExpectTheCroppedPlanFound(true);
}

TEST(PlanStages, AFloorPlanDrawnToThePicturesEdgeIsThePlanNotTheTableInsideIt) {
  // A floor-plan raster (an estate agent's, an architect's) whose walls run to the picture's
  // edge, a small framed table in its largest room: the table, the only structure clear of
  // the edge, was taken for the plan (the real floorplantoblender3d example2: 0 spaces).
  cv::Mat3b img(600, 900, cv::Vec3b(250, 250, 250));
  const cv::Scalar k(20, 20, 20), paper(250, 250, 250);
  cv::rectangle(img, cv::Point(20, 20), cv::Point(895, 580), k, 10);  // to the right edge
  cv::line(img, cv::Point(330, 20), cv::Point(330, 580), k, 8);
  cv::line(img, cv::Point(20, 300), cv::Point(330, 300), k, 8);
  cv::line(img, cv::Point(620, 20), cv::Point(620, 580), k, 8);
  cv::line(img, cv::Point(620, 260), cv::Point(899, 260), k, 8);
  for (const cv::Point door : {cv::Point(330, 140), cv::Point(330, 420), cv::Point(620, 420), cv::Point(620, 120)}) {
    // A door: the gap, its leaf and the arc it swings through.
    cv::line(img, door, door + cv::Point(0, 30), paper, 10);
    cv::line(img, door, door + cv::Point(30, 0), k, 2);
    cv::ellipse(img, door, cv::Size(30, 30), 0, 0, 90, k, 1, cv::LINE_AA);
  }
  for (const cv::Point at : {cv::Point(120, 170), cv::Point(120, 450), cv::Point(700, 150), cv::Point(700, 430)})
    cv::putText(img, "bed", at, cv::FONT_HERSHEY_SIMPLEX, 0.8, k, 2, cv::LINE_AA);  // rooms drawn empty are courtyards
  const cv::Rect table(430, 270, 90, 36);  // two rows of two cells, with a figure in each
  cv::rectangle(img, table, k, 2);
  cv::line(img, cv::Point(475, 270), cv::Point(475, 306), k, 2);
  cv::line(img, cv::Point(430, 288), cv::Point(520, 288), k, 2);
  for (const cv::Point at : {cv::Point(436, 285), cv::Point(481, 285), cv::Point(436, 303), cv::Point(481, 303)})
    cv::putText(img, "18", at, cv::FONT_HERSHEY_SIMPLEX, 0.45, k, 1, cv::LINE_AA);
  cv::GaussianBlur(img, img, cv::Size(0, 0), 0.8);
  ExtractOptions opt;
  const plans::Enhanced en = plans::Enhance(img, opt);
  const plans::PlanRegion region = plans::FindPlanRegion(en, opt);
  EXPECT_TRUE(region.fills_picture);
  EXPECT_GT(region.box.width, 0.9 * img.cols);
  EXPECT_GT(region.box.height, 0.9 * img.rows);
  Report r;
  const plans::FloorPlanPx fp = plans::ExtractFloorPlan(en, region, 30.0, opt, &r);
  EXPECT_EQ(fp.spaces.size(), 5u);
}

TEST(PlanStages, NorthArrowGivesTheSheetsNorth) {
  for (double deg : {0.0, 37.0, 90.0, 165.0, 200.0, 271.0}) {
    cv::Mat3b img = SheetWithPlan();
    DrawCompass(img, {1150, 300}, deg);
    ExtractOptions opt;
    const plans::Enhanced en = plans::Enhance(img, opt);
    const plans::PlanRegion region = plans::FindPlanRegion(en, opt);
    const plans::NorthArrow na = plans::FindNorthArrow(en, region);
    ASSERT_TRUE(na.found) << deg;
    const double got = std::fmod(std::atan2(na.north.x, -na.north.y) * 180 / M_PI + 360, 360);
    EXPECT_LT(std::abs(std::remainder(got - deg, 360.0)), 4.0) << deg << " read as " << got;
  }
  // A ring with a needle but no N: which end is north is not known, so nothing is claimed.
  cv::Mat3b img = SheetWithPlan();
  DrawCompass(img, {1150, 300}, 30, /*letter=*/false);
  ExtractOptions opt;
  const plans::Enhanced en = plans::Enhance(img, opt);
  EXPECT_FALSE(plans::FindNorthArrow(en, plans::FindPlanRegion(en, opt)).found);
}

TEST(PlanStages, NorthArrowDecidesASymmetricFootprint) {
  // A rectangle fits its footprint turned by 0 or 180 degrees equally well; the north arrow
  // picks the turn.
  const std::vector<cv::Point> outline = {{100, 100}, {900, 100}, {900, 400}, {100, 400}};
  OsmBuilding b;
  b.osm_type = "way";
  b.osm_id = 1;
  const Georeference g = Georeference::FromOrigin(48.0, 9.0);
  Ring fp = {{-20, -7.5}, {20, -7.5}, {20, 7.5}, {-20, 7.5}};
  GeoPolygon ll;
  for (const auto& p : fp) ll.outer.push_back(g.Wgs84FromLocal(p));
  b.parts.push_back(ll);
  for (double north_deg : {0.0, 180.0}) {
    plans::NorthArrow na;
    na.found = true;
    na.north = cv::Point2d(std::sin(north_deg * M_PI / 180), -std::cos(north_deg * M_PI / 180));
    Report r;
    const plans::Match m = plans::MatchFootprint(outline, {}, 20.0, na, {&b}, GeorefOptions{}, &r);
    ASSERT_TRUE(m.building);
    // The sheet's north must come out as local +y.
    const Vec2 o = m.local_from_px.Apply({500, 250});
    const Vec2 up = m.local_from_px.Apply(cv::Point2d(500, 250) + na.north * 100) - o;
    EXPECT_GT(up.y() / up.norm(), 0.99) << north_deg;
  }
}

// A drawing as a camera leaves it: blurred, with seeded Gaussian noise, in 8 bits.
cv::Mat3b Photographed(cv::Mat3f img, double blur_sigma, double noise_sigma, int seed) {
  cv::GaussianBlur(img, img, cv::Size(0, 0), blur_sigma);
  cv::Mat3f noise(img.size());
  cv::RNG rng(static_cast<uint64_t>(seed));
  rng.fill(noise, cv::RNG::NORMAL, 0, noise_sigma);
  img += noise;
  cv::Mat3b photo;
  img.convertTo(photo, CV_8UC3);
  return photo;
}

// The plan's stages 2-5 on a sheet image, at a known scale.
// (`report`, if given, receives the findings.)
plans::FloorPlanPx ExtractAt(const cv::Mat3b& img, double px_per_m, const ExtractOptions& opt = {},
                             Report* report = nullptr) {
  const plans::Enhanced en = plans::Enhance(img, opt);
  Report r;
  return plans::ExtractFloorPlan(en, plans::FindPlanRegion(en, opt), px_per_m, opt, report ? report : &r);
}

int Corridors(const plans::FloorPlanPx& fp) {
  int n = 0;
  for (const auto& sp : fp.spaces) n += sp.kind == SpaceKind::kCorridor;
  return n;
}

// The spaces other than corridors that lie wholly above the row y (the rooms of a row).
int RoomsAbove(const plans::FloorPlanPx& fp, int y) {
  int n = 0;
  for (const auto& sp : fp.spaces) n += sp.kind != SpaceKind::kCorridor && cv::boundingRect(sp.rings[0]).br().y < y;
  return n;
}

TEST(PlanStages, FaintHairlinePartitionIsAWall) {
  // A hairline partition a camera leaves at 85 % of the paper's brightness still splits the
  // room; with the faint-line detector off (an impossible dip) the room is one.
  cv::Mat3b img(700, 1000, cv::Vec3b(245, 245, 245));
  cv::rectangle(img, cv::Rect(100, 100, 800, 500), cv::Scalar(0, 0, 0), 14);
  cv::line(img, cv::Point(500, 100), cv::Point(500, 600), cv::Scalar(200, 200, 200), 2, cv::LINE_AA);
  // Labels: a room has text in it (an empty room walled all round would be a courtyard).
  cv::putText(img, "A1", cv::Point(260, 360), cv::FONT_HERSHEY_SIMPLEX, 1.5, cv::Scalar(0, 0, 0), 4, cv::LINE_AA);
  cv::putText(img, "A2", cv::Point(660, 360), cv::FONT_HERSHEY_SIMPLEX, 1.5, cv::Scalar(0, 0, 0), 4, cv::LINE_AA);
  cv::GaussianBlur(img, img, cv::Size(0, 0), 1.2);
  cv::Mat noise(img.size(), CV_8UC3);
  cv::RNG rng(3);
  rng.fill(noise, cv::RNG::NORMAL, 0, 2);
  img += noise;
  ExtractOptions opt;
  {
    const plans::Enhanced en = plans::Enhance(img, opt);
    Report r;
    EXPECT_EQ(plans::ExtractFloorPlan(en, plans::FindPlanRegion(en, opt), 40.0, opt, &r).spaces.size(), 2u);
  }
  opt.line_dip = 0.9;
  opt.split_at_labels = false;  // the two labels would split it too (next test)
  const plans::Enhanced en = plans::Enhance(img, opt);
  Report r;
  EXPECT_EQ(plans::ExtractFloorPlan(en, plans::FindPlanRegion(en, opt), 40.0, opt, &r).spaces.size(), 1u);
}

TEST(PlanStages, TheTextInsideExitSignsIsNoRoomLabel) {
  // One room with no label, two exit signs on its route: each a green box with a white
  // field, dark strokes in it (a running man's outline: the real simple_capture_project's
  // room was cut between two such signs, taken for two labels).
  cv::Mat3b img(700, 1000, cv::Vec3b(245, 245, 245));
  const cv::Scalar k(0, 0, 0);
  cv::rectangle(img, cv::Rect(100, 100, 800, 500), k, 14);
  cv::line(img, cv::Point(100, 350), cv::Point(115, 350), cv::Scalar(245, 245, 245), 40);  // its door
  cv::line(img, cv::Point(130, 450), cv::Point(870, 450), cv::Scalar(60, 160, 30), 6);  // the route
  for (const int x : {250, 690}) {
    cv::rectangle(img, cv::Rect(x, 160, 90, 60), cv::Scalar(60, 160, 30), cv::FILLED);
    cv::rectangle(img, cv::Rect(x + 13, 180, 58, 20), cv::Scalar(245, 245, 245), cv::FILLED);
    for (int i = 0; i < 4; ++i) cv::rectangle(img, cv::Rect(x + 16 + 15 * i, 182, 7, 16), k, cv::FILLED);
  }
  cv::GaussianBlur(img, img, cv::Size(0, 0), 1.0);
  ExtractOptions opt;
  const plans::Enhanced en = plans::Enhance(img, opt);
  Report r;
  const plans::FloorPlanPx fp = plans::ExtractFloorPlan(en, plans::FindPlanRegion(en, opt), 40.0, opt, &r);
  EXPECT_EQ(fp.spaces.size(), 1u);
  EXPECT_EQ(r.Count(Code::kPlanSplitAtLabels), 0u);
}

TEST(PlanStages, TheCoresOfWallsDrawnAsTwoLinesAreNoSpace) {
  // A render whose walls are drawn hollow: two lines 2 px thick, 8 px of paper between
  // them. Twelve rooms along a corridor, doors in the corridor's walls. The cores between
  // the lines, joined where the walls meet and where the doors open, were one space running
  // through every wall, wider than half a metre only at its crossings.
  cv::Mat3b img(1000, 1400, cv::Vec3b(250, 250, 250));
  const cv::Scalar k(0, 0, 0), paper(250, 250, 250);
  const cv::Rect b(60, 120, 1280, 820);
  const int cy = b.y + b.height / 2;
  std::vector<std::pair<cv::Point, cv::Point>> walls = {{b.tl(), {b.br().x, b.y}}, {{b.br().x, b.y}, b.br()},
                                                        {b.br(), {b.x, b.br().y}}, {{b.x, b.br().y}, b.tl()},
                                                        {{b.x, cy - 40}, {b.br().x, cy - 40}}, {{b.x, cy + 40}, {b.br().x, cy + 40}}};
  for (int i = 1; i < 6; ++i) {
    const int x = b.x + i * b.width / 6;
    walls.push_back({{x, b.y}, {x, cy - 40}});
    walls.push_back({{x, cy + 40}, {x, b.br().y}});
  }
  for (const auto& [p, q] : walls) cv::line(img, p, q, k, 12, cv::LINE_8);
  for (const auto& [p, q] : walls) cv::line(img, p, q, paper, 8, cv::LINE_8);
  for (int i = 0; i < 6; ++i) {
    const int x = b.x + i * b.width / 6 + 40;
    for (const int y : {cy - 40, cy + 40}) cv::rectangle(img, cv::Rect(x, y - 12, 30, 24), paper, cv::FILLED);  // doors
    cv::putText(img, std::to_string(101 + i), cv::Point(x, b.y + 120), cv::FONT_HERSHEY_SIMPLEX, 0.8, k, 2, cv::LINE_AA);
    cv::putText(img, std::to_string(201 + i), cv::Point(x, cy + 160), cv::FONT_HERSHEY_SIMPLEX, 0.8, k, 2, cv::LINE_AA);
  }
  cv::line(img, cv::Point(b.x + 60, cy), cv::Point(b.br().x - 60, cy), cv::Scalar(60, 160, 30), 4);  // the route
  cv::GaussianBlur(img, img, cv::Size(0, 0), 0.8);
  ExtractOptions opt;
  const plans::Enhanced en = plans::Enhance(img, opt);
  Report r;
  const plans::FloorPlanPx fp = plans::ExtractFloorPlan(en, plans::FindPlanRegion(en, opt), 18.5, opt, &r);
  EXPECT_EQ(fp.spaces.size(), 13u) << "twelve rooms and the corridor";
}

TEST(PlanStages, ALabelSplitCutsPastAPartitionsStub) {
  // Two labelled rooms whose partition the photo kept only as a stub from the outer wall: it
  // crosses the line between the labels and ends just past their row (a label's height).
  // The labels meet round its end within the row, and the room is cut between them, the
  // stub's line carried on. A partition that runs on well past the row (an opening 3.7 m
  // wide below it, as drawn) parts the labels: no cut.
  for (const int stub_end : {355, 450}) {
    cv::Mat3b img(700, 1000, cv::Vec3b(245, 245, 245));
    cv::rectangle(img, cv::Rect(100, 100, 800, 500), cv::Scalar(0, 0, 0), 14);
    cv::line(img, cv::Point(500, 100), cv::Point(500, stub_end), cv::Scalar(0, 0, 0), 4);
    cv::putText(img, "A11", cv::Point(230, 360), cv::FONT_HERSHEY_SIMPLEX, 1.5, cv::Scalar(0, 0, 0), 4, cv::LINE_AA);
    cv::putText(img, "A12", cv::Point(640, 360), cv::FONT_HERSHEY_SIMPLEX, 1.5, cv::Scalar(0, 0, 0), 4, cv::LINE_AA);
    cv::GaussianBlur(img, img, cv::Size(0, 0), 1.0);
    const plans::FloorPlanPx fp = ExtractAt(img, 40.0);
    if (stub_end == 355) {
      ASSERT_EQ(fp.spaces.size(), 2u) << "cut past the stub";
      for (const auto& sp : fp.spaces) {
        const cv::Rect b = cv::boundingRect(sp.rings[0]);
        EXPECT_TRUE(b.br().x < 510 || b.x > 490) << "the cut on the stub's line: " << b;
      }
    } else {
      EXPECT_EQ(fp.spaces.size(), 1u) << "the partition parts the labels";
    }
  }
}

TEST(PlanStages, BlockOfRoomsInsideARingCorridorKeepsItsWalls) {
  // Two rooms drawn as a block inside a ring corridor 7.5 m wide (20 px/m): the block is an
  // ink structure of its own, not joined to the outer walls by the region's closing. Its
  // walls are the plan's: the ring corridor and the two rooms, with or without the labels.
  cv::Mat3b img(700, 1200, cv::Vec3b(245, 245, 245));
  const cv::Scalar k(0, 0, 0);
  cv::rectangle(img, cv::Rect(100, 100, 1000, 500), k, 10);
  cv::rectangle(img, cv::Rect(250, 250, 700, 200), k, 4);
  cv::line(img, cv::Point(600, 250), cv::Point(600, 450), k, 4);
  cv::line(img, cv::Point(150, 170), cv::Point(1050, 170), cv::Scalar(60, 160, 30), 5);  // the route
  cv::putText(img, "C1", cv::Point(400, 365), cv::FONT_HERSHEY_SIMPLEX, 1.2, k, 3, cv::LINE_AA);
  cv::putText(img, "C2", cv::Point(750, 365), cv::FONT_HERSHEY_SIMPLEX, 1.2, k, 3, cv::LINE_AA);
  cv::GaussianBlur(img, img, cv::Size(0, 0), 1.0);
  for (bool split : {true, false}) {
    ExtractOptions opt;
    opt.split_at_labels = split;
    const plans::FloorPlanPx fp = ExtractAt(img, 20.0, opt);
    EXPECT_EQ(fp.spaces.size(), 3u) << "split at labels " << split;
    EXPECT_EQ(Corridors(fp), 1) << "split at labels " << split;
  }
}

TEST(PlanStages, SpacesReachTheDrawnWallFaces) {
  // Two rooms, an exterior wall 12 px and a partition 4 px thick, blurred as a camera does:
  // the ink mask reaches past the walls' faces, so the free regions alone are smaller than
  // the rooms drawn. Grown back into the walls (halfway at most), their bounds are within a
  // pixel of the faces (here exactly on them); without the growth they are a pixel short.
  cv::Mat3f img(600, 900, cv::Vec3f(245, 245, 245));
  const cv::Scalar k(0, 0, 0);
  cv::rectangle(img, cv::Rect(100, 100, 700, 400), k, cv::FILLED);
  cv::rectangle(img, cv::Rect(112, 112, 676, 376), cv::Scalar(245, 245, 245), cv::FILLED);
  cv::rectangle(img, cv::Rect(448, 112, 4, 376), k, cv::FILLED);
  cv::putText(img, "R1", cv::Point(250, 310), cv::FONT_HERSHEY_SIMPLEX, 1.0, k, 2, cv::LINE_AA);
  cv::putText(img, "R2", cv::Point(590, 310), cv::FONT_HERSHEY_SIMPLEX, 1.0, k, 2, cv::LINE_AA);
  const cv::Mat3b photo = Photographed(img, 1.2, 1.5, 11);
  // The rooms' pixels: x 112-447 and 452-787, y 112-487 (the contour runs through the border
  // pixels' centres, as the one of the drawn room would).
  const cv::Rect faces[] = {cv::Rect(112, 112, 335, 375), cv::Rect(452, 112, 335, 375)};
  auto worst_side = [&](double growth) {
    ExtractOptions opt;
    opt.face_growth_px = growth;
    const plans::FloorPlanPx fp = ExtractAt(photo, 25.0, opt);
    EXPECT_EQ(fp.spaces.size(), 2u);
    std::vector<cv::Rect> got;
    for (const auto& sp : fp.spaces) got.push_back(cv::boundingRect(sp.rings[0]));
    std::sort(got.begin(), got.end(), [](const cv::Rect& a, const cv::Rect& b) { return a.x < b.x; });
    double worst = 0;
    for (size_t i = 0; i < std::min<size_t>(2, got.size()); ++i) {
      const cv::Rect& g = got[i];
      const cv::Rect& f = faces[i];
      // (boundingRect counts the last column: its br is one past the contour's last x.)
      for (const double d : {g.x - f.x, g.y - f.y, (g.br().x - 1) - f.br().x, (g.br().y - 1) - f.br().y})
        worst = std::max(worst, std::abs(d));
    }
    return worst;
  };
  EXPECT_LE(worst_side(ExtractOptions{}.face_growth_px), 0.5);
  EXPECT_GE(worst_side(0.0), 1.0);
}

double RingArea(const std::vector<cv::Point2d>& r) {
  double a2 = 0;
  for (size_t i = 0; i < r.size(); ++i) a2 += r[i].x * r[(i + 1) % r.size()].y - r[(i + 1) % r.size()].x * r[i].y;
  return std::abs(a2) / 2;
}

TEST(PlanStages, ASpacesOutlineHasTheAreaOfItsPixels) {
  // The contour of a 60 x 40 px region runs through its border pixels' centres (59 x 39 px);
  // the outline taken for the space is the region's edge, 60 x 40, and a hole of 10 x 10
  // pixels inside it keeps its 100 px (but for its corners: the hole's contour cuts them).
  cv::Mat1b m = cv::Mat1b::zeros(80, 100);
  m(cv::Rect(20, 20, 60, 40)).setTo(255);
  m(cv::Rect(40, 30, 10, 10)).setTo(0);
  std::vector<std::vector<cv::Point>> cs;
  std::vector<cv::Vec4i> hier;
  cv::findContours(m, cs, hier, cv::RETR_CCOMP, cv::CHAIN_APPROX_SIMPLE);
  ASSERT_EQ(cs.size(), 2u);
  for (size_t c = 0; c < cs.size(); ++c) {
    const bool hole = hier[c][3] >= 0;
    std::vector<cv::Point2d> raw(cs[c].begin(), cs[c].end());
    const auto edge = plans::PixelSetBoundary(cs[c], hole);
    if (hole) {
      EXPECT_NEAR(RingArea(raw), 11.0 * 11.0 - 2, 1e-9);  // the room's pixels round the hole
      EXPECT_NEAR(RingArea(edge), 100.0 - 1, 1e-6);  // four half-pixel corners cut
    } else {
      EXPECT_NEAR(RingArea(raw), 59.0 * 39.0, 1e-9);
      EXPECT_NEAR(RingArea(edge), 2400.0, 1e-9);
    }
  }
  // An L of pixels and a one-pixel spur: the L's area, and the spur's within a pixel.
  cv::Mat1b l = cv::Mat1b::zeros(80, 100);
  l(cv::Rect(10, 10, 30, 10)).setTo(255);
  l(cv::Rect(10, 20, 10, 20)).setTo(255);
  l(cv::Rect(40, 14, 12, 1)).setTo(255);
  cv::findContours(l, cs, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  ASSERT_EQ(cs.size(), 1u);
  const double a = RingArea(plans::PixelSetBoundary(cs[0], false));
  EXPECT_NEAR(a, 300 + 200 + 12, 1.0);
}

// A 16 x 9 m building at 20 px/m: two rooms (R1, R2) above a corridor, and between them a
// lift shaft 2.2 x 2.0 m drawn as a box with an X, as plans draw lifts and shafts (the box: x
// 220-264, y 150-190). Each door is a gap in the corridor's wall (y 190) from x0 to x1.
cv::Mat3f LiftBetweenTwoRooms(const std::vector<std::pair<int, int>>& doors) {
  cv::Mat3f img(600, 900, cv::Vec3f(245, 245, 245));
  const cv::Scalar k(0, 0, 0);
  cv::rectangle(img, cv::Rect(100, 100, 320, 180), k, 5);
  cv::line(img, cv::Point(100, 190), cv::Point(420, 190), k, 3);  // the corridor's wall
  cv::line(img, cv::Point(220, 100), cv::Point(220, 190), k, 3);
  cv::line(img, cv::Point(264, 100), cv::Point(264, 190), k, 3);
  cv::line(img, cv::Point(220, 150), cv::Point(264, 150), k, 3);
  cv::line(img, cv::Point(220, 150), cv::Point(264, 190), k, 2, cv::LINE_AA);
  cv::line(img, cv::Point(264, 150), cv::Point(220, 190), k, 2, cv::LINE_AA);
  for (const auto& [x0, x1] : doors) cv::line(img, cv::Point(x0, 190), cv::Point(x1, 190), cv::Scalar(245, 245, 245), 5);
  cv::putText(img, "R1", cv::Point(150, 150), cv::FONT_HERSHEY_SIMPLEX, 0.5, k, 1, cv::LINE_AA);
  cv::putText(img, "R2", cv::Point(330, 150), cv::FONT_HERSHEY_SIMPLEX, 0.5, k, 1, cv::LINE_AA);
  return img;
}

TEST(PlanStages, ABoxCrossedCornerToCornerIsAnElevator) {
  // The X's four triangles (1.1 m2 each) are no rooms: the box is one space, an elevator.
  const cv::Mat3f img = LiftBetweenTwoRooms({{150, 168}, {320, 338}, {232, 252}});
  const plans::FloorPlanPx fp = ExtractAt(Photographed(img, 1.2, 1.5, 31), 20.0);
  int elevators = 0, small = 0;
  for (const auto& sp : fp.spaces) {
    if (sp.kind == SpaceKind::kElevator) {
      ++elevators;
      // (Its inside is 2.05 x 1.85 m = 3.8 m2; the blurred walls take a little of it.)
      EXPECT_GE(sp.area_px / 400.0, 0.75 * 3.8) << "the whole box";
      EXPECT_LE(sp.area_px / 400.0, 3.8);
    }
    small += sp.area_px < 2.0 * 400.0;
  }
  EXPECT_EQ(elevators, 1);
  EXPECT_EQ(small, 0) << "no triangle of the X is a space";
}

TEST(PlanStages, ALiftsDoorBetweenShortWallPiecesIsClosed) {
  // The box above, its door in the corridor's wall between the rooms' doors, which come right
  // up to the box (seeds 17 and 18): the pieces of wall beside the lift's door are 0.6 m, too
  // short for the axis runs the cross is told from, and were freed with it. The lift opened
  // into the corridor. Closed along the box's sides, it is an elevator again.
  const cv::Mat3f img = LiftBetweenTwoRooms({{200, 218}, {266, 284}, {233, 251}});
  const cv::Mat3b photo = Photographed(img, 1.2, 1.5, 31);
  Report report;
  auto elevators = [&](const ExtractOptions& opt) {
    int n = 0;
    report.Clear();
    for (const auto& sp : ExtractAt(photo, 20.0, opt, &report).spaces)
      if (sp.kind == SpaceKind::kElevator) {
        ++n;
        EXPECT_GE(sp.area_px / 400.0, 0.75 * 3.8) << "the whole box";
        EXPECT_LE(sp.area_px / 400.0, 3.8) << "not the corridor";
      }
    return n;
  };
  ExtractOptions opt;
  EXPECT_EQ(elevators(opt), 1);
  bool reported = false;  // the repair is said
  for (const auto& f : report.findings())
    reported = reported || (f.code == Code::kPlanElevators && f.message.rfind("1 lift box(es) closed", 0) == 0);
  EXPECT_TRUE(reported);
  opt.lift_sides = false;
  EXPECT_EQ(elevators(opt), 0) << "the rule off: the lift is the corridor's";
}

TEST(PlanStages, AThinStubInARoomStaysInItsOutline) {
  // A partition 2 px thick (a scan, no blur) that stops halfway across a room has the room on
  // both sides. Grown back to the walls' faces from both sides, the room would swallow it, and
  // the boundary it marks would leave the room's outline (seed 30: a door's 1 px bridge between
  // a room and the corridor it had merged with); its centre line is kept out of the growth.
  cv::Mat3b img(600, 900, cv::Vec3b(245, 245, 245));
  const cv::Scalar k(0, 0, 0);
  cv::rectangle(img, cv::Rect(100, 100, 700, 400), k, 12);
  cv::rectangle(img, cv::Rect(450, 106, 2, 194), k, cv::FILLED);
  cv::putText(img, "R1", cv::Point(250, 400), cv::FONT_HERSHEY_SIMPLEX, 1.0, k, 2, cv::LINE_AA);
  const plans::FloorPlanPx fp = ExtractAt(img, 25.0);
  ASSERT_EQ(fp.spaces.size(), 1u);
  ASSERT_GT(cv::countNonZero(fp.walls(cv::Rect(445, 140, 10, 140))), 200) << "the stub is a wall";
  int inside = 0;
  for (int y = 140; y <= 280; y += 10) inside += cv::pointPolygonTest(fp.spaces[0].rings[0], cv::Point2f(450.0f, float(y)), false) > 0;
  EXPECT_EQ(inside, 0) << "points of the stub's centre line inside the room's outline";
}

TEST(PlanStages, RoomsWhosePartitionsAreLostAreSplitBetweenTheirLabels) {
  // Two rows of four rooms along a 1.2 m corridor, drawn small (12 px/m) and blurred. Below
  // the corridor the partitions are drawn; above it they are so pale that nothing of them
  // survives (1 grey level). Each room has its number, one has a name set smaller under it.
  // The region holding the upper four labels is cut between neighbours; a name under its
  // number is no second room; the corridor (no label) and the rooms below are not cut.
  cv::Mat3f img(500, 1200, cv::Vec3f(245, 245, 245));
  const cv::Scalar k(0, 0, 0);
  cv::rectangle(img, cv::Rect(100, 100, 1000, 300), k, 5);
  cv::line(img, cv::Point(100, 240), cv::Point(1100, 240), k, 2);
  cv::line(img, cv::Point(100, 256), cv::Point(1100, 256), k, 2);
  cv::line(img, cv::Point(120, 248), cv::Point(1080, 248), cv::Scalar(60, 160, 30), 3);  // the route line
  const int xs[] = {100, 330, 560, 840, 1100};  // room bounds (widths 19-23 m)
  for (int i = 1; i < 4; ++i) {
    cv::line(img, cv::Point(xs[i], 103), cv::Point(xs[i], 239), cv::Scalar(244, 244, 244), 1);
    cv::line(img, cv::Point(xs[i], 257), cv::Point(xs[i], 397), cv::Scalar(120, 120, 120), 2);
  }
  for (int i = 0; i < 4; ++i)
    for (int y : {175, 335}) {
      const int cx = (xs[i] + xs[i + 1]) / 2;
      cv::putText(img, "B1" + std::to_string(i), cv::Point(cx - 20, y), cv::FONT_HERSHEY_SIMPLEX, 0.6, k, 2, cv::LINE_AA);
    }
  cv::putText(img, "Lab", cv::Point((xs[1] + xs[2]) / 2 - 12, 195), cv::FONT_HERSHEY_SIMPLEX, 0.4, k, 1, cv::LINE_AA);
  const cv::Mat3b photo = Photographed(img, 1.0, 1.5, 7);
  auto rooms = [&](const ExtractOptions& o, std::vector<int>* upper_bounds) {
    const plans::FloorPlanPx fp = ExtractAt(photo, 12.0, o);
    for (const auto& sp : fp.spaces) {
      const cv::Rect b = cv::boundingRect(sp.rings[0]);
      if (upper_bounds && sp.kind != SpaceKind::kCorridor && b.br().y < 245) {
        upper_bounds->push_back(b.x);
        upper_bounds->push_back(b.br().x);
      }
    }
    return std::make_pair(int(fp.spaces.size()), Corridors(fp));
  };
  ExtractOptions opt;
  std::vector<int> bounds;
  EXPECT_EQ(rooms(opt, &bounds), std::make_pair(9, 1)) << "eight rooms and the corridor";
  // Each cut lies between its two labels, within 1.5 m of the lost partition.
  std::sort(bounds.begin(), bounds.end());
  ASSERT_EQ(bounds.size(), 8u);
  for (size_t i = 1; i < 4; ++i) EXPECT_NEAR(0.5 * (bounds[2 * i - 1] + bounds[2 * i]), xs[i], 18.0) << i;
  opt.split_at_labels = false;
  EXPECT_EQ(rooms(opt, nullptr).first, 6) << "without the labels the upper rooms are one space";
}

TEST(PlanStages, LabelsThatTouchThePartitionsAreNoWalls) {
  // A row of narrow rooms drawn small (12 px/m, 3.5 m a room) above a corridor, each with a
  // bold number as wide as the room: blurred, the glyphs merge into a bar that meets the
  // partitions either side. Taken as a wall it would cut each room across (and bridged along
  // its row, seal it in two). Each door in the corridor wall has its leaf drawn open into
  // the room and a piece of wall beside it: those stay walls.
  cv::Mat3f img(420, 900, cv::Vec3f(245, 245, 245));
  const cv::Scalar k(0, 0, 0);
  cv::rectangle(img, cv::Rect(100, 100, 7 * 42, 128), k, 4);  // a 2 m corridor below y = 200
  cv::line(img, cv::Point(100, 200), cv::Point(100 + 7 * 42, 200), k, 2);  // the corridor wall
  for (int i = 1; i < 7; ++i) cv::line(img, cv::Point(100 + 42 * i, 102), cv::Point(100 + 42 * i, 199), k, 1);
  cv::line(img, cv::Point(110, 214), cv::Point(380, 214), cv::Scalar(60, 160, 30), 3);  // the route line
  for (int i = 0; i < 7; ++i) {
    const int x0 = 100 + 42 * i;
    cv::putText(img, "B" + std::to_string(20 + i), cv::Point(x0 + 3, 150), cv::FONT_HERSHEY_SIMPLEX, 0.5, k, 3, cv::LINE_AA);
    // A door 0.9 m wide, its leaf open into the room.
    cv::line(img, cv::Point(x0 + 12, 200), cv::Point(x0 + 23, 200), cv::Scalar(245, 245, 245), 3);
    cv::line(img, cv::Point(x0 + 23, 199), cv::Point(x0 + 23, 188), k, 1);
  }
  const cv::Mat3b photo = Photographed(img, 1.0, 1.5, 17);
  auto rooms = [&](const ExtractOptions& o) {
    const plans::FloorPlanPx fp = ExtractAt(photo, 12.0, o);
    return std::make_pair(RoomsAbove(fp, 205), Corridors(fp));
  };
  ExtractOptions opt;
  EXPECT_EQ(rooms(opt), std::make_pair(7, 1)) << "seven rooms and the corridor";
  opt.labels_out_of_walls = false;
  EXPECT_NE(rooms(opt).first, 7) << "the labels taken as walls cut the rooms";
}

TEST(PlanStages, LabelsAsWideAsTheirRoomsSetSideBySideAreNoWall) {
  // Seed 102's row of narrow rooms (fr, 11 px/m): each label nearly as wide as its room, printed
  // over the partitions on a patch of paper that hides them, the labels nearly touching. Each
  // label's glyphs blur into a bar, and beyond its ends the next labels run on along its
  // rows like a wall's line beyond a door - but modulated by their glyphs, not flat: they
  // are labels, and the rooms are not cut across.
  cv::Mat3f img(300, 900, cv::Vec3f(245, 245, 245));
  const cv::Scalar k(0, 0, 0), paper(245, 245, 245);
  const int room = 44, x_start = 100, rooms = 8;  // 4 m rooms at 11 px/m, labels 3.4 m wide
  cv::rectangle(img, cv::Rect(x_start, 100, rooms * room, 100), k, 4);  // a 2.7 m corridor below y = 170
  cv::line(img, cv::Point(x_start, 170), cv::Point(x_start + rooms * room, 170), k, 2);
  for (int i = 1; i < rooms; ++i) cv::line(img, cv::Point(x_start + room * i, 102), cv::Point(x_start + room * i, 169), k, 1);
  cv::line(img, cv::Point(x_start + 10, 185), cv::Point(x_start + 300, 185), cv::Scalar(60, 160, 30), 3);  // the route line
  for (int i = 0; i < rooms; ++i) {
    const int x0 = x_start + room * i;
    const std::string label = "B-00" + std::to_string(i + 1);
    int base = 0;
    const cv::Size ts = cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, 0.34, 1, &base);
    const cv::Point at(x0 + room / 2 - ts.width / 2, 134);
    cv::rectangle(img, cv::Rect(at.x - 1, at.y - ts.height - 1, ts.width + 2, ts.height + 3), paper, cv::FILLED);
    cv::putText(img, label, at, cv::FONT_HERSHEY_SIMPLEX, 0.34, k, 1, cv::LINE_AA);
    cv::line(img, cv::Point(x0 + 10, 170), cv::Point(x0 + 20, 170), paper, 3);  // a door 0.9 m wide
  }
  const cv::Mat3b photo = Photographed(img, 1.2, 1.5, 23);
  ExtractOptions opt;
  opt.split_at_labels = false;
  const plans::FloorPlanPx fp = ExtractAt(photo, 11.0, opt);
  EXPECT_EQ(RoomsAbove(fp, 175), rooms) << "a room each";
  EXPECT_EQ(Corridors(fp), 1);
}

TEST(PlanStages, AHatchedWallBetweenDoorsIsNoLabel) {
  // The corridor wall drawn thick (0.5 m) in outline with a hatch, broken by a door into each
  // room: its pieces between the doors are short bars a few times as long as they are thick,
  // and the hatch modulates them as glyphs do. Their solid ink is outline and hatch strokes,
  // which the label test's opening does not hold (and they lie on the wall's line): walls,
  // not labels.
  cv::Mat3f img(420, 900, cv::Vec3f(245, 245, 245));
  const cv::Scalar k(0, 0, 0);
  cv::rectangle(img, cv::Rect(100, 100, 7 * 42, 128), k, 4);
  cv::line(img, cv::Point(110, 218), cv::Point(380, 218), cv::Scalar(60, 160, 30), 3);  // the route line
  for (int i = 0; i < 7; ++i) {
    const int x0 = 100 + 42 * i;
    if (i > 0) cv::line(img, cv::Point(x0, 102), cv::Point(x0, 196), k, 1);
    // The wall piece from this room's door to the next: outline, pale fill, hatch.
    const cv::Rect piece(x0 + 24, 196, 42 - 12 + (i == 6 ? -12 : 0), 6);
    cv::rectangle(img, piece, cv::Scalar(200, 200, 200), -1);
    for (int x = piece.x; x < piece.br().x; x += 3) cv::line(img, cv::Point(x, piece.br().y - 1), cv::Point(x + 5, piece.y), k, 1);
    cv::rectangle(img, piece, k, 1);
    if (i == 0) cv::rectangle(img, cv::Rect(102, 196, 10, 6), k, -1);
    cv::putText(img, "B" + std::to_string(20 + i), cv::Point(x0 + 10, 150), cv::FONT_HERSHEY_SIMPLEX, 0.35, k, 1, cv::LINE_AA);
  }
  const cv::Mat3b photo = Photographed(img, 1.0, 1.5, 19);
  const plans::FloorPlanPx fp = ExtractAt(photo, 12.0);
  EXPECT_EQ(RoomsAbove(fp, 205), 7);
  EXPECT_EQ(Corridors(fp), 1);
}

TEST(PlanStages, PaleHairlinesSplitRoomsButNotTheCorridorTheyEndAt) {
  // A plan drawn small (12 px/m) with camera noise. The partitions above a 1.2 m corridor are
  // 2 % below the paper (5 grey levels, under the enhancement's faint-line test), those below
  // it thin grey lines. The rooms are split by both; the corridor they end at is not: the
  // hairline test averages over 31 px and so smears every line 15 px past its end, from both
  // sides across the corridor.
  cv::Mat3f img(500, 1200, cv::Vec3f(245, 245, 245));
  const cv::Scalar k(0, 0, 0), pale(236, 236, 236), grey(150, 150, 150);
  cv::rectangle(img, cv::Rect(100, 100, 1000, 300), k, 5);
  cv::line(img, cv::Point(100, 240), cv::Point(1100, 240), k, 2);
  cv::line(img, cv::Point(100, 256), cv::Point(1100, 256), k, 2);  // a 14 px (1.2 m) corridor
  cv::line(img, cv::Point(120, 248), cv::Point(1080, 248), cv::Scalar(60, 160, 30), 3);  // its route line
  for (int x = 300; x < 1100; x += 200) {
    cv::line(img, cv::Point(x, 103), cv::Point(x, 239), pale, 1);
    cv::line(img, cv::Point(x, 257), cv::Point(x, 397), grey, 1);
  }
  for (int x = 150; x < 1100; x += 200)
    for (int y : {175, 335})
      cv::putText(img, "B12", cv::Point(x, y), cv::FONT_HERSHEY_SIMPLEX, 0.5, k, 1, cv::LINE_AA);
  const cv::Mat3b photo = Photographed(img, 0.8, 1.5, 5);
  ExtractOptions opt;
  auto spaces = [&](const ExtractOptions& o) {
    const plans::FloorPlanPx fp = ExtractAt(photo, 12.0, o);
    return std::make_pair(int(fp.spaces.size()), Corridors(fp));
  };
  EXPECT_EQ(spaces(opt), std::make_pair(11, 1)) << "ten rooms and the corridor";
  opt.hairline_dip = opt.line_dip;  // the hairline test as weak as the enhancement's
  opt.split_at_labels = false;      // (the labels would split the rooms too)
  EXPECT_EQ(spaces(opt).first, 11) << "the partitions found over their whole runs instead";
  opt.faint_partitions = false;
  EXPECT_EQ(spaces(opt).first, 7) << "without either the upper row of rooms is one space";
}

TEST(PlanStages, PartitionsTooFaintForTheInkStillPartTheirRooms) {
  // Seed 45's rooms (din, 14 px/m): partitions drawn so pale that after the photo's blur and
  // noise they dip 3 grey levels below the paper, no pixel of them ink, and the hairline test
  // (averaged over 31 px) sees a few pieces of them. Over the whole run from wall to wall the
  // noise averages out, and the line is there.
  cv::Mat3f img(400, 900, cv::Vec3f(245, 245, 245));
  const cv::Scalar k(0, 0, 0), pale(233, 233, 233);
  const int room = 84, x0 = 80, rooms = 8;  // 6 m rooms at 14 px/m, 5.4 m deep
  cv::rectangle(img, cv::Rect(x0, 80, rooms * room, 140), k, 5);
  cv::line(img, cv::Point(x0, 156), cv::Point(x0 + rooms * room, 156), k, 2);  // a corridor below y = 156
  cv::line(img, cv::Point(x0 + 20, 188), cv::Point(x0 + rooms * room - 20, 188), cv::Scalar(60, 160, 30), 3);
  for (int i = 0; i < rooms; ++i) {
    if (i > 0) cv::line(img, cv::Point(x0 + room * i, 82), cv::Point(x0 + room * i, 155), pale, 1);
    cv::putText(img, "E" + std::to_string(10 + i), cv::Point(x0 + room * i + 30, 122), cv::FONT_HERSHEY_SIMPLEX, 0.4, k, 1,
                cv::LINE_AA);
  }
  const cv::Mat3b photo = Photographed(img, 1.3, 3.0, 45);
  ExtractOptions opt;
  opt.split_at_labels = false;  // (the labels would part the rooms as well)
  EXPECT_EQ(RoomsAbove(ExtractAt(photo, 14.0, opt), 160), rooms) << "a room each";
  opt.faint_partitions = false;
  EXPECT_LT(RoomsAbove(ExtractAt(photo, 14.0, opt), 160), rooms / 2) << "the rule off: the rooms run together";
}

TEST(PlanStages, FaintPartitionsOnPaperTheCameraSaturatedStillPartTheirRooms) {
  // Seed 22 (fr, 16 px/m): the paper came out of the photo at the top of the grey scale, so
  // most pixels of a room are 254 and the noise measured on them is nil; the partitions dip
  // 2-3 levels. (A noise of 0 had every such region passed over: its row of rooms one space.)
  // And a row of small pale names across the rooms is no partition: its glyphs dip where they
  // are, the paper between them not at all.
  cv::Mat3f img(400, 900, cv::Vec3f(268, 268, 268));
  const cv::Scalar k(0, 0, 0), pale(212, 212, 212), name(180, 180, 180);
  const int room = 96, x0 = 60, rooms = 8;  // 6 m rooms at 16 px/m, 6 m deep
  cv::rectangle(img, cv::Rect(x0, 80, rooms * room, 150), k, 5);
  cv::line(img, cv::Point(x0, 176), cv::Point(x0 + rooms * room, 176), k, 2);  // a corridor below y = 176
  for (int i = 0; i < rooms; ++i) {
    if (i > 0) cv::line(img, cv::Point(x0 + room * i, 82), cv::Point(x0 + room * i, 175), pale, 1);
    cv::putText(img, "0.05" + std::to_string(i), cv::Point(x0 + room * i + 30, 112), cv::FONT_HERSHEY_SIMPLEX, 0.32, k, 1,
                cv::LINE_AA);
    cv::putText(img, "Buro", cv::Point(x0 + room * i + 8, 140), cv::FONT_HERSHEY_PLAIN, 0.7, name, 1, cv::LINE_AA);
    cv::putText(img, "Buro", cv::Point(x0 + room * i + 56, 140), cv::FONT_HERSHEY_PLAIN, 0.7, name, 1, cv::LINE_AA);
  }
  const cv::Mat3b photo = Photographed(img, 1.5, 1.0, 22);
  ExtractOptions opt;
  opt.split_at_labels = false;  // (the labels would part the rooms as well)
  const plans::FloorPlanPx fp = ExtractAt(photo, 16.0, opt);
  EXPECT_EQ(RoomsAbove(fp, 180), rooms) << "a room each, none cut along the names' row";
  int low = 0;  // spaces of the rooms' row that end above the names (a cut along their row)
  for (const auto& sp : fp.spaces)
    low += sp.kind != SpaceKind::kCorridor && cv::boundingRect(sp.rings[0]).br().y < 150;
  EXPECT_EQ(low, 0);
  opt.faint_partitions = false;
  EXPECT_LT(RoomsAbove(ExtractAt(photo, 16.0, opt), 180), rooms / 2) << "the rule off: the rooms run together";
}

TEST(PlanStages, LabelsWhoseGlyphsStayApartAreNoWallAcrossTheirRooms) {
  // Seed 44's small rooms (cad, 15 px/m): labels nearly as wide as their rooms, the glyphs
  // apart after the blur (no bar), a pixel or two from the partitions. Bridged along their
  // row, the labels and the partitions between them were one wall across every room.
  cv::Mat3f img(260, 900, cv::Vec3f(245, 245, 245));
  const cv::Scalar k(0, 0, 0);
  cv::rectangle(img, cv::Rect(60, 60, 780, 120), k, 4);  // 52 x 8 m
  for (int x = 120; x < 840; x += 60) cv::line(img, cv::Point(x, 60), cv::Point(x, 180), k, 2);
  for (int i = 0; i < 13; ++i)
    cv::putText(img, "1.0" + std::to_string(10 + i), cv::Point(65 + 60 * i, 125), cv::FONT_HERSHEY_SIMPLEX, 0.46, k, 1,
                cv::LINE_AA);
  const cv::Mat3b photo = Photographed(img, 0.9, 1.5, 5);
  ExtractOptions opt;
  opt.split_at_labels = false;
  EXPECT_EQ(ExtractAt(photo, 15.0, opt).spaces.size(), 13u);
}

TEST(PlanStages, WallPieceBetweenADoorAndASignIsKept) {
  // Corridor wall: ...wall | 1 m door | 0.4 m wall piece | sign over the wall | wall...
  // The short piece touches nothing; it is a wall all the same, and the door is found.
  cv::Mat3b img(700, 1200, cv::Vec3b(250, 250, 250));
  const cv::Scalar k(0, 0, 0);
  cv::rectangle(img, cv::Rect(100, 100, 1000, 500), k, 14);
  cv::line(img, cv::Point(100, 350), cv::Point(500, 350), k, 5);
  cv::line(img, cv::Point(540, 350), cv::Point(556, 350), k, 5);  // 40 px/m: door 1 m, piece 0.4 m
  cv::rectangle(img, cv::Rect(556, 334, 32, 32), cv::Scalar(19, 6, 227), cv::FILLED);  // red sign
  cv::line(img, cv::Point(588, 350), cv::Point(1100, 350), k, 5);
  cv::line(img, cv::Point(800, 100), cv::Point(800, 350), k, 5);
  ExtractOptions opt;
  const plans::Enhanced en = plans::Enhance(img, opt);
  Report r;
  const plans::FloorPlanPx fp = plans::ExtractFloorPlan(en, plans::FindPlanRegion(en, opt), 40.0, opt, &r);
  EXPECT_EQ(fp.spaces.size(), 3u);
  bool door = false;
  for (const auto& d : fp.doors) door |= !d.exit && std::abs(d.centre.x - 520) < 10 && std::abs(d.centre.y - 350) < 10;
  EXPECT_TRUE(door) << "the gap between the wall and the piece is a door";
}

TEST(PlanStages, RedSignOnTheGreenRouteLineHidesAWallBesideADoor) {
  // A plan drawn small (20 px/m): the corridor wall has a 1.2 m door and, right beside it, a
  // fire sign printed at its paper size (1.6 m here) over the wall, its pictogram reaching the
  // rim, standing on the green route line; a green arrow runs through the door. The door and
  // the sign together are wider than any door: only when the sign is known as a sign is the
  // gap a door, and the room is not merged into the corridor.
  cv::Mat3b img(900, 3000, cv::Vec3b(250, 250, 250));
  const cv::Scalar k(0, 0, 0), red(30, 30, 220), green(60, 160, 30), white(250, 250, 250);
  cv::rectangle(img, cv::Rect(100, 100, 2800, 700), k, 12);
  cv::line(img, cv::Point(100, 450), cv::Point(1000, 450), k, 4);
  cv::line(img, cv::Point(1056, 450), cv::Point(2900, 450), k, 4);
  cv::line(img, cv::Point(1500, 100), cv::Point(1500, 450), k, 4);
  cv::rectangle(img, cv::Rect(200, 466, 2600, 10), green, cv::FILLED);  // the route line
  cv::rectangle(img, cv::Rect(1024, 434, 32, 32), red, cv::FILLED);     // the sign
  cv::circle(img, cv::Point(1040, 450), 9, white, cv::FILLED);          // its pictogram...
  cv::rectangle(img, cv::Rect(1045, 449, 11, 3), white, cv::FILLED);    // ...reaching the rim
  cv::line(img, cv::Point(1012, 330), cv::Point(1012, 462), green, 5);  // an arrow through the door
  const std::vector<cv::Point> head = {{1002, 440}, {1022, 440}, {1012, 462}};
  cv::fillConvexPoly(img, head, green);
  ExtractOptions opt;
  const plans::Enhanced en = plans::Enhance(img, opt);
  Report r;
  const plans::FloorPlanPx fp = plans::ExtractFloorPlan(en, plans::FindPlanRegion(en, opt), 20.0, opt, &r);
  EXPECT_EQ(fp.spaces.size(), 3u) << "two rooms and the corridor";
}

// A 1200 x 700 px sheet with a building's 14 px outline, 25 x 12.5 m at 40 px/m, and the
// red of the signs hung over its walls.
cv::Mat3b Building40() {
  cv::Mat3b img(700, 1200, cv::Vec3b(250, 250, 250));
  cv::rectangle(img, cv::Rect(100, 100, 1000, 500), cv::Scalar(0, 0, 0), 14);
  return img;
}
const cv::Scalar kSignRed(19, 6, 227);

// The exits found, and how many of them lie within `tol` px of `at` along each axis.
std::pair<int, int> ExitsAndThoseAt(const plans::FloorPlanPx& fp, const cv::Point2d& at, double tol) {
  int exits = 0, here = 0;
  for (const auto& d : fp.doors) {
    if (!d.exit) continue;
    ++exits;
    here += std::abs(d.centre.x - at.x) < tol && std::abs(d.centre.y - at.y) < tol;
  }
  return {exits, here};
}

TEST(PlanStages, WallsDrawnInDarkRedAreInkNotASignalColour) {
  // A floor plan drawn in dark red (as estate agents' plans are: V 150, S 250) at 40 px/m:
  // four rooms off a corridor, their walls broken by door gaps, a fire sign in signal red and a
  // green route line. The walls' line work outweighs all neutral ink (a few labels): it is the
  // drawing's ink. The sign and the route stay signal colours.
  cv::Mat3b img(700, 1200, cv::Vec3b(245, 245, 245));
  const cv::Scalar wall(20, 15, 150), k(30, 30, 30);
  cv::rectangle(img, cv::Rect(100, 100, 1000, 500), wall, 12);
  cv::line(img, cv::Point(100, 300), cv::Point(1100, 300), wall, 6);
  cv::line(img, cv::Point(100, 400), cv::Point(1100, 400), wall, 6);
  for (int x : {350, 600, 850}) {
    cv::line(img, cv::Point(x, 100), cv::Point(x, 300), wall, 6);
    cv::line(img, cv::Point(x, 400), cv::Point(x, 600), wall, 6);
  }
  for (int x : {200, 450, 700, 950}) {  // door gaps into the corridor
    img(cv::Rect(x, 296, 40, 8)).setTo(cv::Vec3b(245, 245, 245));
    img(cv::Rect(x, 396, 40, 8)).setTo(cv::Vec3b(245, 245, 245));
  }
  cv::putText(img, "101", cv::Point(200, 220), cv::FONT_HERSHEY_SIMPLEX, 0.8, k, 2);
  cv::putText(img, "102", cv::Point(700, 500), cv::FONT_HERSHEY_SIMPLEX, 0.8, k, 2);
  cv::rectangle(img, cv::Rect(520, 150, 32, 32), kSignRed, cv::FILLED);        // the sign
  cv::rectangle(img, cv::Rect(150, 345, 900, 8), cv::Scalar(60, 160, 30), cv::FILLED);  // the route
  ExtractOptions opt;
  const plans::Enhanced en = plans::Enhance(img, opt);
  EXPECT_GT(en.drawn_in_colour_px, 0);
  EXPECT_EQ(en.dark(200, 106), 255) << "the outer wall is ink";
  EXPECT_EQ(en.dark(200, 350), 255) << "a partition is ink";
  EXPECT_EQ(en.colour(200, 106), 0);
  EXPECT_EQ(en.colour(166, 536), 255) << "the sign is a signal colour still";
  EXPECT_EQ(en.colour(349, 600), 255) << "so is the route";
  Report r;
  const plans::FloorPlanPx fp = plans::ExtractFloorPlan(en, plans::FindPlanRegion(en, opt), 40.0, opt, &r);
  EXPECT_EQ(fp.spaces.size(), 9u) << "eight rooms and the corridor";
}

TEST(PlanStages, ASignHidingACornerClosesTheDoorBesideIt) {
  // 40 px/m. A room in the lower left corner of an L-shaped corridor; its door is in its top
  // wall right beside the corner, and a sign hangs over the corner: the top wall ends at the
  // door, the side wall starts below the sign. The side wall runs on beneath the sign to the
  // top wall's line, and the top wall's end, prolonged across the door, meets it there: the
  // room is not merged into the corridor.
  cv::Mat3b img = Building40();
  const cv::Scalar k(0, 0, 0);
  cv::line(img, cv::Point(100, 350), cv::Point(545, 350), k, 5);   // the top wall, up to the 1 m door
  cv::line(img, cv::Point(600, 350), cv::Point(600, 600), k, 5);   // the side wall
  cv::rectangle(img, cv::Rect(584, 334, 32, 32), kSignRed, cv::FILLED);  // the sign
  const plans::FloorPlanPx fp = ExtractAt(img, 40.0);
  ASSERT_EQ(fp.spaces.size(), 2u) << "the room and the corridor";
  int room = -1;
  for (size_t i = 0; i < fp.spaces.size(); ++i)
    if (cv::pointPolygonTest(fp.spaces[i].rings[0], cv::Point2f(350, 475), false) > 0) room = int(i);
  ASSERT_GE(room, 0);
  const cv::Rect b = cv::boundingRect(fp.spaces[size_t(room)].rings[0]);
  EXPECT_LT(b.br().x, 610) << "the room ends at its side wall";
  EXPECT_GT(b.y, 340) << "and at its top wall";
}

// A plan drawn small (20 px/m), its signs printed at their paper size (1.6 m here). The
// corridor wall ends 0.5 m short of a sign printed with a dark rim; beyond the sign the wall
// runs on 1 m to the room's 1 m door (the two wider than any door). Joined to the sign's rim
// the piece is no straight line, nor a corner of thin arms; without the rim it is, and it is
// kept: the gap before the sign is bridged and so is the door, and the room is not merged
// into the corridor (seed 10). With `arrow`, an escape-route arrow printed dark runs from the
// room to the piece and joins it (seed 31): the piece's arm along the wall is kept.
void ExpectTheWallBeyondTheSignKept(bool arrow) {
  cv::Mat3b img = Building40();
  const cv::Scalar k(0, 0, 0);
  cv::line(img, cv::Point(100, 350), cv::Point(490, 350), k, 5);   // the wall, up to 0.5 m before the sign
  cv::rectangle(img, cv::Rect(500, 334, 32, 32), kSignRed, cv::FILLED);  // the sign
  cv::rectangle(img, cv::Rect(500, 334, 32, 32), k, 2);                   // its dark rim
  cv::line(img, cv::Point(532, 350), cv::Point(552, 350), k, 5);   // the piece beyond it
  cv::line(img, cv::Point(572, 350), cv::Point(1100, 350), k, 5);  // the wall after the door
  cv::line(img, cv::Point(800, 100), cv::Point(800, 350), k, 5);   // two rooms above the corridor
  if (arrow) cv::line(img, cv::Point(520, 300), cv::Point(545, 348), k, 3);
  const plans::FloorPlanPx fp = ExtractAt(img, 20.0);
  EXPECT_EQ(fp.spaces.size(), 3u) << "two rooms and the corridor";
  for (const auto& sp : fp.spaces) {
    const cv::Rect b = cv::boundingRect(sp.rings[0]);
    EXPECT_TRUE(b.br().y < 360 || b.y > 340) << "no space on both sides of the corridor wall";
  }
}

TEST(PlanStages, AWallRunningOnFromUnderASignToADoorIsKept) { ExpectTheWallBeyondTheSignKept(false); }
TEST(PlanStages, AWallRunningOnFromUnderASignIsKeptWithTheArrowOnIt) { ExpectTheWallBeyondTheSignKept(true); }

TEST(PlanStages, ACornerOfTheOuterWallBetweenWindowsIsAWall) {
  // 40 px/m. The outer wall's top left corner is a piece of its own between two windows
  // (0.7 m, drawn pale grey, no ink): 1.5 m along the top, 3.5 m down the side, no straight
  // line and shorter than a wall kept for its length alone. Its arms are straight and continue
  // the outer wall across the windows: it is a wall, the building's outline keeps its corner
  // and the corner room is a space of its drawn size (seed 34). (A sheet wide enough that the
  // plan region's closing holds the piece.)
  cv::Mat3b img(900, 2400, cv::Vec3b(250, 250, 250));
  const cv::Scalar k(0, 0, 0), pale(200, 200, 200);
  auto wall = [&](cv::Point a, cv::Point b, const cv::Scalar& c) { cv::line(img, a, b, c, 14); };
  wall({100, 100}, {160, 100}, k);    // the corner piece: along the top...
  wall({100, 100}, {100, 240}, k);    // ...and down the side
  wall({160, 100}, {188, 100}, pale); // the windows
  wall({100, 240}, {100, 268}, pale);
  wall({188, 100}, {1100, 100}, k);
  wall({100, 268}, {100, 600}, k);
  wall({1100, 100}, {1100, 600}, k);
  wall({100, 600}, {1100, 600}, k);
  cv::line(img, cv::Point(400, 100), cv::Point(400, 350), k, 5);   // the corner room's side
  cv::line(img, cv::Point(100, 350), cv::Point(300, 350), k, 5);   // its front, a 1 m door,
  cv::line(img, cv::Point(340, 350), cv::Point(1100, 350), k, 5);  // and the corridor wall on
  cv::line(img, cv::Point(800, 100), cv::Point(800, 350), k, 5);
  const plans::FloorPlanPx fp = ExtractAt(img, 40.0);
  double area = 0;
  for (const auto& sp : fp.spaces)
    if (cv::pointPolygonTest(sp.rings[0], cv::Point2f(250, 225), false) > 0) area = sp.area_px;
  EXPECT_GT(area, 0.9 * 293 * 243) << "the corner room, 7.3 x 6.1 m inside its walls";
  EXPECT_LT(area, 1.1 * 293 * 243);
}

TEST(PlanStages, ADoorMostlyHiddenByASignBesideItIsADoor) {
  // 40 px/m. A corridor over two rooms; the left room's door, 0.9 m wide, has a 1 m sign hung
  // over its far end and the wall beyond: a quarter metre of the gap shows. The wall runs on
  // beneath the sign, the gap with it: the door is the part that shows and what the gap holds
  // under the sign, its middle where the door's is.
  cv::Mat3b img = Building40();
  const cv::Scalar k(0, 0, 0);
  cv::line(img, cv::Point(100, 350), cv::Point(500, 350), k, 5);    // the wall, up to the door
  cv::line(img, cv::Point(536, 350), cv::Point(1100, 350), k, 5);   // and on beyond it
  cv::line(img, cv::Point(750, 350), cv::Point(750, 600), k, 5);    // between the two rooms
  cv::line(img, cv::Point(900, 350), cv::Point(940, 350), cv::Scalar(250, 250, 250), 7);  // the right room's door, 1 m
  cv::rectangle(img, cv::Rect(510, 330, 40, 40), kSignRed, cv::FILLED);  // the sign
  const plans::FloorPlanPx fp = ExtractAt(img, 40.0);
  ASSERT_EQ(fp.spaces.size(), 3u) << "the corridor and the two rooms";
  int doors_here = 0;
  for (const auto& d : fp.doors)
    if (!d.exit && std::abs(d.centre.y - 350) < 8 && std::abs(d.centre.x - 518) < 8) ++doors_here;
  EXPECT_EQ(doors_here, 1);
}

// The doors (no exits) within dx, dy px of `at`: seen (a gap, confidence 0.5 and more) or inferred.
int DoorsNear(const plans::FloorPlanPx& fp, cv::Point2d at, double dx, double dy, bool inferred) {
  int n = 0;
  for (const auto& d : fp.doors)
    n += !d.exit && std::abs(d.centre.x - at.x) < dx && std::abs(d.centre.y - at.y) < dy && (d.confidence < 0.5) == inferred;
  return n;
}

TEST(PlanStages, ARoomWhoseDoorShowsNoGapHasItWhereItsWallIsPalest) {
  // 40 px/m. A corridor over two rooms. The left room's door is a gap; the right room's is
  // drawn with its leaf closed across the opening, as thick as the wall and a little paler,
  // and shows no gap (as a door's leaf blurred at 10 px/m does). Every room has a door: the
  // right room's is where its wall to the corridor is palest, at the leaf, inferred (a lower
  // confidence).
  cv::Mat3b img = Building40();
  const cv::Scalar k(0, 0, 0);
  cv::line(img, cv::Point(100, 300), cv::Point(400, 300), k, 5);
  cv::line(img, cv::Point(436, 300), cv::Point(800, 300), k, 5);   // the left room's door, a gap
  cv::line(img, cv::Point(836, 300), cv::Point(1100, 300), k, 5);
  cv::line(img, cv::Point(800, 300), cv::Point(836, 300), cv::Scalar(90, 90, 90), 5);   // the right room's, its leaf closed
  cv::line(img, cv::Point(600, 300), cv::Point(600, 600), k, 5);   // between the two rooms
  const plans::FloorPlanPx fp = ExtractAt(img, 40.0);
  ASSERT_EQ(fp.spaces.size(), 3u) << "the corridor and the two rooms";
  EXPECT_EQ(DoorsNear(fp, {418, 300}, 10, 8, false), 1) << "the door seen";
  EXPECT_EQ(DoorsNear(fp, {818, 300}, 10, 8, true), 1) << "the door inferred at the leaf";
  EXPECT_EQ(fp.doors.size(), 2u);
}

TEST(PlanStages, RoomsJoinedOnlyToEachOtherAreJoinedToTheCorridor) {
  // 40 px/m. A corridor with an exit, over two rooms that a door joins to each other; neither
  // shows a door to the corridor (their wall to it is whole, paler over a door's width above
  // the right room). Both have a door, but no exit can be reached from them: the pair is
  // joined to the corridor where its wall to it is palest, once.
  cv::Mat3b img = Building40();
  const cv::Scalar k(0, 0, 0);
  cv::line(img, cv::Point(100, 300), cv::Point(1100, 300), k, 5);                          // the corridor's wall
  cv::line(img, cv::Point(800, 300), cv::Point(836, 300), cv::Scalar(90, 90, 90), 5);      // paler over 0.9 m
  cv::line(img, cv::Point(600, 300), cv::Point(600, 430), k, 5);
  cv::line(img, cv::Point(600, 466), cv::Point(600, 600), k, 5);                           // the rooms' door
  cv::rectangle(img, cv::Rect(93, 180, 14, 40), cv::Scalar(250, 250, 250), cv::FILLED);     // the exit, 1 m,
  cv::line(img, cv::Point(60, 200), cv::Point(300, 200), cv::Scalar(60, 160, 30), 6);       // an escape route through it
  const plans::FloorPlanPx fp = ExtractAt(img, 40.0);
  ASSERT_EQ(fp.spaces.size(), 3u) << "the corridor and the two rooms";
  int exits = 0;
  for (const auto& d : fp.doors) exits += d.exit;
  EXPECT_EQ(exits, 1);
  EXPECT_EQ(DoorsNear(fp, {600, 448}, 8, 10, false), 1) << "the rooms' own door";
  EXPECT_EQ(DoorsNear(fp, {818, 300}, 12, 8, true), 1) << "the door to the corridor, inferred where the wall is palest";
  EXPECT_EQ(fp.doors.size(), 3u);
}

TEST(PlanStages, ARoomWhoseDoorASignHidesWhollyHasItBeneathTheSign) {
  // 40 px/m. A 2.5 m corridor over two rooms. The left room's only door is hidden wholly by a
  // sign hung over it (the wall shows on both sides, and is filled through): every room has a
  // door, so the door is beneath the sign. The right room has its own door in sight; a sign on
  // the wall between the two rooms (no corridor there) makes no door.
  cv::Mat3b img = Building40();
  const cv::Scalar k(0, 0, 0);
  cv::line(img, cv::Point(100, 200), cv::Point(900, 200), k, 5);    // the corridor's wall,
  cv::line(img, cv::Point(940, 200), cv::Point(1100, 200), k, 5);   // the right room's 1 m door in it
  cv::line(img, cv::Point(750, 200), cv::Point(750, 600), k, 5);    // between the two rooms
  cv::rectangle(img, cv::Rect(400, 180, 40, 40), kSignRed, cv::FILLED);  // over the left room's door
  cv::rectangle(img, cv::Rect(730, 380, 40, 40), kSignRed, cv::FILLED);  // between the rooms
  const plans::FloorPlanPx fp = ExtractAt(img, 40.0);
  ASSERT_EQ(fp.spaces.size(), 3u) << "the corridor and the two rooms";
  int beneath = 0, right = 0, between = 0;
  for (const auto& d : fp.doors) {
    if (d.exit) continue;
    if (std::abs(d.centre.y - 200) < 8 && std::abs(d.centre.x - 420) < 10) ++beneath;
    if (std::abs(d.centre.y - 200) < 8 && std::abs(d.centre.x - 920) < 10) ++right;
    if (std::abs(d.centre.x - 750) < 10) ++between;
  }
  EXPECT_EQ(beneath, 1) << "the door beneath the sign";
  EXPECT_EQ(right, 1) << "the right room's own door";
  EXPECT_EQ(between, 0) << "no door where the sign hangs between two rooms";
  EXPECT_EQ(fp.doors.size(), 2u);
}

TEST(PlanStages, AnExitSignOnTheOuterWallHidesAnExit) {
  // 40 px/m. A 2.5 m corridor over two rooms; its exit, 1 m wide in the left outer wall, is
  // covered by an exit sign hung over it (a green square, its pictogram white, the escape
  // route's arrow pointing into it along the corridor). No gap shows: the exit is beneath the
  // sign. A first-aid sign (green too) hung inside the right room makes none.
  cv::Mat3b img = Building40();
  const cv::Scalar k(0, 0, 0), green(60, 160, 30), white(250, 250, 250);
  cv::line(img, cv::Point(100, 200), cv::Point(900, 200), k, 5);    // the corridor's wall,
  cv::line(img, cv::Point(940, 200), cv::Point(1100, 200), k, 5);   // the right room's 1 m door in it
  cv::line(img, cv::Point(300, 200), cv::Point(300, 600), k, 5);    // between the two rooms
  cv::line(img, cv::Point(275, 130), cv::Point(1000, 130), green, 6);  // the escape route,
  const std::vector<cv::Point> head = {{120, 130}, {160, 112}, {160, 148}};
  cv::line(img, cv::Point(160, 130), cv::Point(275, 130), green, 6);
  cv::fillConvexPoly(img, head, green);                                 // its arrow at the exit
  cv::rectangle(img, cv::Rect(80, 110, 40, 40), green, cv::FILLED);    // the exit sign over the wall,
  cv::rectangle(img, cv::Rect(90, 116, 10, 28), white, cv::FILLED);    // its pictogram
  cv::rectangle(img, cv::Rect(104, 120, 8, 20), white, cv::FILLED);
  cv::rectangle(img, cv::Rect(700, 400, 40, 40), green, cv::FILLED);   // a first-aid sign in a room
  cv::rectangle(img, cv::Rect(716, 406, 8, 28), white, cv::FILLED);
  cv::rectangle(img, cv::Rect(706, 416, 28, 8), white, cv::FILLED);
  const plans::FloorPlanPx fp = ExtractAt(img, 40.0);
  ASSERT_EQ(fp.spaces.size(), 3u) << "the corridor and the two rooms";
  const auto [exits, here] = ExitsAndThoseAt(fp, {100, 130}, 12);
  EXPECT_EQ(here, 1) << "the exit beneath the sign, in the outer wall";
  EXPECT_EQ(exits, 1);
}

TEST(PlanStages, AnExitFoundBesideAnExitSignIsMovedBeneathIt) {
  // 40 px/m. A 2.3 m corridor along the left outer wall, two rooms beside it; the escape route
  // runs down the corridor to the exit in the bottom wall, which an exit sign hung over the
  // wall hides. A window just above the corner is a gap in the left wall that the route's arrow
  // beside it makes an exit; the exit sign's exit is the one beneath the sign: it is moved
  // there (PLAN_EXITS_MOVED), and there is one exit, not two.
  cv::Mat3b img = Building40();
  const cv::Scalar k(0, 0, 0), green(60, 160, 30), white(250, 250, 250);
  cv::rectangle(img, cv::Rect(90, 530, 20, 44), white, cv::FILLED);   // the window's gap
  cv::line(img, cv::Point(200, 100), cv::Point(200, 300), k, 5);      // the corridor's wall,
  cv::line(img, cv::Point(200, 340), cv::Point(200, 600), k, 5);      // the room's 1 m door in it
  cv::line(img, cv::Point(200, 200), cv::Point(1100, 200), k, 5);     // a room above the room
  cv::line(img, cv::Point(135, 150), cv::Point(135, 540), green, 6);  // the escape route,
  const std::vector<cv::Point> head = {{135, 580}, {117, 540}, {153, 540}};
  cv::fillConvexPoly(img, head, green);                                 // its arrow at the exit
  cv::rectangle(img, cv::Rect(115, 580, 40, 40), green, cv::FILLED);   // the exit sign over the wall,
  cv::rectangle(img, cv::Rect(121, 590, 10, 24), white, cv::FILLED);   // its pictogram
  cv::rectangle(img, cv::Rect(135, 592, 8, 20), white, cv::FILLED);
  const ExtractOptions opt;
  const plans::Enhanced en = plans::Enhance(img, opt);
  Report report;
  const plans::FloorPlanPx fp = plans::ExtractFloorPlan(en, plans::FindPlanRegion(en, opt), 40.0, opt, &report);
  ASSERT_EQ(fp.spaces.size(), 3u) << "the corridor and the two rooms";
  const auto [exits, here] = ExitsAndThoseAt(fp, {135, 600}, 12);
  EXPECT_EQ(here, 1) << "the exit beneath the sign, in the bottom wall";
  EXPECT_EQ(exits, 1);
  bool moved = false;
  for (const auto& f : report.findings()) moved = moved || f.code == Code::kPlanExitsMoved;
  EXPECT_TRUE(moved);
}

TEST(PlanStages, ASignWhosePictogramOpensToItsRimHidesTheCorner) {
  // As above, but the sign's pictogram is a white disc that opens wide to the sign's rim (a
  // hose reel): its red is a ring open on one side, which no sealing closes. The sign is
  // still known as a sign, and the corner beneath it closed.
  cv::Mat3b img = Building40();
  const cv::Scalar k(0, 0, 0), white(250, 250, 250);
  cv::line(img, cv::Point(100, 350), cv::Point(545, 350), k, 5);
  cv::line(img, cv::Point(600, 350), cv::Point(600, 600), k, 5);
  cv::rectangle(img, cv::Rect(580, 330, 40, 40), kSignRed, cv::FILLED);
  cv::circle(img, cv::Point(600, 350), 14, white, cv::FILLED);
  cv::rectangle(img, cv::Rect(600, 345, 21, 11), white, cv::FILLED);  // open to the right rim
  const plans::FloorPlanPx fp = ExtractAt(img, 40.0);
  EXPECT_EQ(fp.spaces.size(), 2u) << "the room and the corridor";
}

TEST(PlanStages, TwoWallsMeetingBeneathASignSetOffTheCornerAreJoined) {
  // 40 px/m. A room in the upper left corner; its side and bottom walls both end beneath a
  // sign hung up and left of their corner. Each wall, filled on to the sign's middle, stops
  // short of the other's line; the side wall runs on to the bottom wall's line across the
  // sign, and the bottom wall to the side wall: the room is closed off the corridor round it.
  cv::Mat3b img = Building40();
  const cv::Scalar k(0, 0, 0);
  cv::line(img, cv::Point(600, 100), cv::Point(600, 350), k, 5);  // the side wall
  cv::line(img, cv::Point(100, 350), cv::Point(600, 350), k, 5);  // the bottom wall
  cv::rectangle(img, cv::Rect(568, 318, 40, 40), kSignRed, cv::FILLED);  // the sign
  const plans::FloorPlanPx fp = ExtractAt(img, 40.0);
  EXPECT_EQ(fp.spaces.size(), 2u) << "the room and the corridor";
}

TEST(PlanStages, APartitionEndingBeneathASignDoesNotCutTheCorridor) {
  // 40 px/m. A 1.5 m corridor; a partition meets its upper wall where a sign hangs, set off
  // the wall's line towards the corridor. The partition runs on beneath the sign only up to
  // the wall it meets (which passes beneath the sign): filled on to the sign's middle, it
  // would stand out into the corridor, and its end, prolonged across, cut the corridor.
  cv::Mat3b img = Building40();
  const cv::Scalar k(0, 0, 0);
  cv::line(img, cv::Point(100, 300), cv::Point(1100, 300), k, 5);
  cv::line(img, cv::Point(100, 360), cv::Point(1100, 360), k, 5);
  cv::line(img, cv::Point(400, 100), cv::Point(400, 300), k, 5);
  cv::line(img, cv::Point(800, 100), cv::Point(800, 300), k, 5);
  cv::rectangle(img, cv::Rect(780, 298, 40, 40), kSignRed, cv::FILLED);  // the sign
  const plans::FloorPlanPx fp = ExtractAt(img, 40.0);
  EXPECT_EQ(fp.spaces.size(), 5u) << "three rooms above, the corridor, the room below";
  int whole = 0;
  for (const auto& sp : fp.spaces) {
    const cv::Rect b = cv::boundingRect(sp.rings[0]);
    whole += b.y > 290 && b.br().y < 370 && b.width > 900;
  }
  EXPECT_EQ(whole, 1) << "the corridor is one space from end to end";
}

TEST(PlanStages, DoorLeafOpenIntoTheCorridorDoesNotCutIt) {
  // A door in the corridor wall drawn with its leaf open into the 1.5 m corridor: the leaf's
  // free end points across the corridor at the opposite wall. Prolonged like a wall end it
  // would cut the corridor in two; the door is closed along its wall instead.
  cv::Mat3b img(700, 1200, cv::Vec3b(250, 250, 250));
  const cv::Scalar k(0, 0, 0);
  cv::rectangle(img, cv::Rect(100, 100, 1000, 500), k, 14);
  cv::line(img, cv::Point(100, 400), cv::Point(300, 400), k, 5);
  cv::line(img, cv::Point(340, 400), cv::Point(1100, 400), k, 5);  // a 1 m door at 40 px/m
  cv::line(img, cv::Point(300, 400), cv::Point(300, 436), k, 3);   // its leaf, open into the corridor
  cv::line(img, cv::Point(100, 460), cv::Point(1100, 460), k, 5);
  cv::line(img, cv::Point(600, 100), cv::Point(600, 400), k, 5);
  for (int x : {450, 750}) cv::line(img, cv::Point(x, 460), cv::Point(x, 600), k, 5);  // (not in line with the one above)
  cv::line(img, cv::Point(150, 430), cv::Point(1050, 430), cv::Scalar(60, 160, 30), 4);  // route line
  for (int x : {330, 830}) cv::putText(img, "B12", cv::Point(x, 260), cv::FONT_HERSHEY_SIMPLEX, 1.0, k, 2, cv::LINE_AA);
  for (int x : {230, 560, 880}) cv::putText(img, "B14", cv::Point(x, 540), cv::FONT_HERSHEY_SIMPLEX, 1.0, k, 2, cv::LINE_AA);
  const plans::FloorPlanPx fp = ExtractAt(img, 40.0);
  EXPECT_EQ(fp.spaces.size(), 6u) << "two rooms above the corridor, three below, and the corridor";
  EXPECT_EQ(Corridors(fp), 1);
}

TEST(PlanStages, ADoorGapLeftOpenIsCutAtItsNeck) {
  // 40 px/m. A 2.5 m corridor over a room, the room's 0.9 m door in the corridor wall. With
  // the bridging held to 0.5 m the door stays open and the two are one region; they meet
  // through a neck narrower than a door, in a wall that runs on either side: two spaces, cut
  // along the wall's line. Without the neck split they stay one.
  cv::Mat3b img = Building40();
  const cv::Scalar k(0, 0, 0);
  cv::line(img, cv::Point(100, 200), cv::Point(500, 200), k, 5);
  cv::line(img, cv::Point(536, 200), cv::Point(1100, 200), k, 5);  // the door at x 500-536
  ExtractOptions opt;
  opt.max_bridge_gap_m = 0.5;
  const plans::FloorPlanPx fp = ExtractAt(img, 40.0, opt);
  ASSERT_EQ(fp.spaces.size(), 2u) << "the corridor and the room";
  for (const auto& sp : fp.spaces) {
    const cv::Rect b = cv::boundingRect(sp.rings[0]);
    EXPECT_TRUE(b.br().y < 215 || b.y > 185) << "each on its own side of the wall: " << b;
  }
  EXPECT_GT(cv::countNonZero(fp.cuts(cv::Rect(498, 190, 40, 20))), 0) << "the cut lies in the door";
  int doors_here = 0;
  for (const auto& d : fp.doors) doors_here += !d.exit && std::abs(d.centre.y - 200) < 6 && std::abs(d.centre.x - 518) < 8;
  EXPECT_EQ(doors_here, 1) << "and is the door between the two";
  opt.split_neck_m = 0;
  EXPECT_EQ(ExtractAt(img, 40.0, opt).spaces.size(), 1u);
}

TEST(PlanStages, ACorridorNarrowedBySomethingOnOneSideIsNotCut) {
  // 40 px/m. A 2 m corridor narrowed to 0.8 m for a metre by a block standing against its
  // lower wall (a cupboard, a sign's bulk): a neck as narrow as a door, but the wall across
  // from the block runs along the passage, and the line across the neck is free again beyond
  // it. One corridor.
  cv::Mat3b img = Building40();
  const cv::Scalar k(0, 0, 0);
  cv::line(img, cv::Point(100, 300), cv::Point(1100, 300), k, 5);
  cv::line(img, cv::Point(100, 380), cv::Point(1100, 380), k, 5);  // the corridor, y 300-380
  cv::rectangle(img, cv::Rect(600, 332, 40, 48), k, cv::FILLED);   // the block, 1.2 m deep
  for (int x : {400, 800}) {
    cv::line(img, cv::Point(x, 100), cv::Point(x, 300), k, 5);
    cv::line(img, cv::Point(x, 380), cv::Point(x, 600), k, 5);
  }
  ExtractOptions opt;
  opt.max_bridge_gap_m = 0.5;  // (the rooms have no doors; the corridor is what is looked at)
  const plans::FloorPlanPx fp = ExtractAt(img, 40.0, opt);
  EXPECT_EQ(Corridors(fp), 1);
  int long_ones = 0;
  for (const auto& sp : fp.spaces) long_ones += cv::boundingRect(sp.rings[0]).width > 900;
  EXPECT_EQ(long_ones, 1) << "the corridor runs the building's length";
}

TEST(PlanStages, PartitionsInLineAcrossANarrowCorridorDoNotCutIt) {
  // Rooms on both sides of a 1.4 m corridor (narrower than the longest door gap bridged, at
  // 40 px/m), their partitions in line across it. A partition meeting the corridor wall ends
  // at the wall's face, and so does the one opposite: a gap between two faces of walls that
  // run across it is the corridor, not a door. The doors into the corridor, between a wall's
  // free ends, are still closed.
  cv::Mat3b img(700, 1200, cv::Vec3b(250, 250, 250));
  const cv::Scalar k(0, 0, 0);
  cv::rectangle(img, cv::Rect(100, 100, 1000, 500), k, 14);
  cv::line(img, cv::Point(100, 344), cv::Point(200, 344), k, 5);
  cv::line(img, cv::Point(240, 344), cv::Point(1100, 344), k, 5);  // a 1 m door at x 200-240
  cv::line(img, cv::Point(100, 400), cv::Point(820, 400), k, 5);
  cv::line(img, cv::Point(860, 400), cv::Point(1100, 400), k, 5);  // another at x 820-860
  for (int x : {450, 750}) {
    cv::line(img, cv::Point(x, 100), cv::Point(x, 344), k, 5);
    cv::line(img, cv::Point(x, 400), cv::Point(x, 600), k, 5);
  }
  for (int x : {250, 570, 900})
    for (int y : {240, 520}) cv::putText(img, "B12", cv::Point(x, y), cv::FONT_HERSHEY_SIMPLEX, 1.0, k, 2, cv::LINE_AA);
  const plans::FloorPlanPx fp = ExtractAt(Photographed(cv::Mat3f(img), 1.0, 1.5, 13), 40.0);
  EXPECT_EQ(fp.spaces.size(), 7u) << "three rooms on either side and the corridor";
  EXPECT_EQ(Corridors(fp), 1);
  int seen = 0;
  for (const auto& d : fp.doors) seen += d.confidence >= 0.5;
  EXPECT_EQ(seen, 2) << "the two doors into the corridor (the other rooms' doors are inferred)";
  // Nothing bridged inside the corridor (the doors' bridges lie in its walls' lines).
  EXPECT_EQ(cv::countNonZero(fp.bridges(cv::Rect(110, 352, 980, 42))), 0);
}

TEST(PlanStages, NarrowCorridorBetweenParallelWallsStaysOpen) {
  // Two walls 1.2 m apart (less than the longest door gap bridged) enclose a corridor: gap
  // bridging along the walls must not fill the space between them.
  cv::Mat3b img(700, 1200, cv::Vec3b(250, 250, 250));
  const cv::Scalar k(0, 0, 0);
  cv::rectangle(img, cv::Rect(100, 100, 1000, 500), k, 14);
  cv::line(img, cv::Point(100, 326), cv::Point(1100, 326), k, 5);
  cv::line(img, cv::Point(100, 374), cv::Point(1100, 374), k, 5);  // 48 px = 1.2 m at 40 px/m
  ExtractOptions opt;
  const plans::Enhanced en = plans::Enhance(img, opt);
  Report r;
  const plans::FloorPlanPx fp = plans::ExtractFloorPlan(en, plans::FindPlanRegion(en, opt), 40.0, opt, &r);
  ASSERT_EQ(fp.spaces.size(), 3u);
  int narrow = 0;
  for (const auto& sp : fp.spaces) narrow += sp.width_px < 50 && sp.kind == SpaceKind::kCorridor;
  EXPECT_EQ(narrow, 1) << "the 1.2 m corridor is a space of its own";
}

TEST(PlanPipeline, CourtyardWithWindowsIsOutside) {
  // The bundled ru-courtyard sample (2 MP): the windows drawn in the courtyard's walls make them
  // look thinner than exterior walls, but the courtyard is empty, so it is outside, not a room.
  const std::string world = test::SourcePath("samples/worlds/ru-courtyard");
  const std::string bytes = ReadFileToString(world + "/photo.jpg");
  const OsmData osm = ReadOsm(world + "/neighbourhood.osm");
  const Building truth = BuildingFromJson(ReadFileToString(world + "/truth.indoor.json"));
  ASSERT_FALSE(truth.footprint.holes.empty());
  Report report;
  const PlanResult r = RunPlanPipeline(std::vector<uint8_t>(bytes.begin(), bytes.end()), "photo.jpg", &osm, {}, &report);
  ASSERT_TRUE(r.georeferenced);
  EXPECT_EQ(report.Count(Code::kPlanCourtyard), 1u);
  // Both models are in the building's local frame (origin at the OSM footprint's centroid,
  // within a metre of the truth's): the courtyard's centre lies in no space.
  const Vec2 c = Centroid(Polygon{truth.footprint.holes[0], {}});
  for (const auto& sp : r.building.storeys[0].spaces) {
    bool in = PointInRing(c, sp.polygon.outer);  // a corridor round the courtyard has it as a hole
    for (const auto& h : sp.polygon.holes) in = in && !PointInRing(c, h);
    EXPECT_FALSE(in) << sp.id << " covers the courtyard";
  }
}

// A sheet with a two-room building: a 1200 x 800 px outer wall, one partition.
cv::Mat3b TwoRoomSheet() {
  cv::Mat3b img(1400, 2400, cv::Vec3b(250, 250, 250));
  cv::rectangle(img, cv::Rect(300, 200, 1200, 800), cv::Scalar(0, 0, 0), 14);
  cv::line(img, cv::Point(900, 200), cv::Point(900, 1000), cv::Scalar(0, 0, 0), 6);
  return img;
}

TEST(PlanStages, AStripNoOneFitsInIsNoSpace) {
  // Two rooms at 40 px/m, a line drawn 16 px (0.4 m) inside the lower outer wall along both:
  // the strip between them, walled all round and over 1.2 m2, is no space (the strip of paper
  // between the real plan-evakuacii's outer wall and a panel's frame, its windows then taken
  // for doors into it). Said so.
  cv::Mat3b img = TwoRoomSheet();
  cv::line(img, cv::Point(300, 977), cv::Point(1500, 977), cv::Scalar(0, 0, 0), 6);
  const plans::Enhanced en = plans::Enhance(img, {});
  Report r;
  EXPECT_EQ(plans::ExtractFloorPlan(en, plans::FindPlanRegion(en, {}), 40.0, {}, &r).spaces.size(), 2u);
  const auto& fs = r.findings();
  EXPECT_TRUE(std::any_of(fs.begin(), fs.end(), [](const auto& f) {
    return f.code == Code::kPlanSpaceDropped && f.message.find("narrower than 0.50 m") != std::string::npos;
  }));
  ExtractOptions without;  // (the strip, parted by the partition, is two spaces more)
  without.min_space_width_m = 0;
  EXPECT_EQ(ExtractAt(img, 40.0, without).spaces.size(), 4u);
}

TEST(PlanPipeline, ANotchNarrowerThanAPixelIsNoRepair) {
  // A thin wedge of ink runs from the partition into the left room: the room's contour has a
  // notch only a few pixels wide, and moving its sides half a pixel out (to the pixel set's
  // edge) crosses them. Closing the notch is part of finding the edge, not a repair: no
  // PLAN_SPACE_REPAIRED finding (a 50-room plan had one on nearly every space), and the two
  // rooms are whole.
  cv::Mat3b sheet = TwoRoomSheet();
  const std::vector<cv::Point> wedge = {{897, 500}, {897, 504}, {860, 502}};
  cv::fillConvexPoly(sheet, wedge, cv::Scalar(0, 0, 0));
  cv::Mat3b photo(1800, 3000, cv::Vec3b(110, 120, 130));  // the sheet on a wall
  sheet.copyTo(photo(cv::Rect(300, 200, sheet.cols, sheet.rows)));
  Report report;
  const PlanResult r = RunPlanPipeline(Png(photo), "notch.png", nullptr, {}, &report);
  ASSERT_EQ(r.building.storeys.size(), 1u);
  const auto& spaces = r.building.storeys[0].spaces;
  ASSERT_EQ(spaces.size(), 2u);
  EXPECT_EQ(report.Count(Code::kPlanSpaceRepaired), 0u);
  EXPECT_NEAR(Area(spaces[0].polygon) / Area(spaces[1].polygon), 1.0, 0.03) << "two rooms of a size";
}

// "0 ---- 10 m" at (x, y): a filled segment and an open one, each `half` px long and `h` px
// high (the open one outlined in `open` at `thickness`), the labels `dy` px above it.
void DrawScaleBar(cv::Mat3b& img, int x, int y, int half, int h, const cv::Scalar& open, int thickness, int dy,
                  double font) {
  const cv::Scalar k(0, 0, 0);
  cv::rectangle(img, cv::Rect(x, y, half, h), k, cv::FILLED);
  cv::rectangle(img, cv::Rect(x + half, y, half, h), open, thickness);
  cv::putText(img, "0", cv::Point(x - 8, y - dy), cv::FONT_HERSHEY_SIMPLEX, font, k, 2, cv::LINE_AA);
  cv::putText(img, "10 m", cv::Point(x + 2 * half - 20, y - dy), cv::FONT_HERSHEY_SIMPLEX, font, k, 2, cv::LINE_AA);
}

TEST(PlanStages, ScaleBarWithAnOpenSegmentIsMeasuredToItsEnd) {
  // "0 ---- 10 m": a filled segment and an open one drawn only in a light outline (as small
  // drawings leave it). The bar is the two together: 120 px for 10 m.
  cv::Mat3b img = TwoRoomSheet();
  DrawScaleBar(img, 200, 1200, 60, 8, cv::Scalar(120, 120, 120), 1, 15, 0.8);
  ExtractOptions opt;
  const plans::Enhanced en = plans::Enhance(img, opt);
  Report r;
  EXPECT_NEAR(plans::FindScaleBar(en, plans::FindPlanRegion(en, opt), &r).px_per_m, 12.0, 0.3);
}

// The scale a black bar of two halves of `half` px, `h` px high, reads on the two-room sheet
// photographed (blurred over some 2 px, as a camera leaves it).
double PhotographedBarPxPerM(int half, int h, int dy, double font) {
  cv::Mat3b img = TwoRoomSheet();
  DrawScaleBar(img, 200, 1200, half, h, cv::Scalar(0, 0, 0), 2, dy, font);
  cv::Mat3f f;
  img.convertTo(f, CV_32FC3);
  const cv::Mat3b photo = Photographed(f, 1.6, 2.0, 7);
  ExtractOptions opt;
  const plans::Enhanced en = plans::Enhance(photo, opt);
  Report r;
  return plans::FindScaleBar(en, plans::FindPlanRegion(en, opt), &r).px_per_m;
}

TEST(PlanStages, ABlurredScaleBarIsMeasuredFromEdgeToEdge) {
  // A 10 m bar of 240 px (24 px/m), photographed. The ink mask reaches past the blurred ends
  // (the bar read 2 % long, 245 px); its length is taken where its grey crosses halfway
  // between paper and ink.
  EXPECT_NEAR(PhotographedBarPxPerM(120, 12, 20, 1.0), 24.0, 0.12);
}

TEST(PlanStages, AShortBlurredScaleBarIsMeasuredFromEdgeToEdgeToo) {
  // A 10 m bar of 150 px (15 px/m) blurred as strongly: the ink mask's box reaches some 3 px
  // past each end, more than a short bar's 3 % (the generated bars of seeds 1-40 read up to
  // 4.6 % long where the edges were dropped for the box); the edges, agreeing row by row, hold.
  EXPECT_NEAR(PhotographedBarPxPerM(75, 10, 18, 0.9), 15.0, 0.1);
}

TEST(PlanStages, ScaleBarDrawnAgainstThePlanIsTakenOutOfItsRegion) {
  // The bar and its labels some 40 px below the outer wall: the region (closed over gaps of
  // about a metre) takes them in. The bar is still found, and the region found again without
  // it ends at the wall.
  cv::Mat3b img = TwoRoomSheet();
  DrawScaleBar(img, 320, 1040, 120, 9, cv::Scalar(0, 0, 0), 2, 8, 0.8);
  ExtractOptions opt;
  const plans::Enhanced en = plans::Enhance(img, opt);
  const plans::PlanRegion region = plans::FindPlanRegion(en, opt);
  ASSERT_GT(cv::boundingRect(region.outline).br().y, 1020) << "the fixture must put the bar into the region";
  Report r;
  const plans::ScaleBar bar = plans::FindScaleBar(en, region, &r);
  EXPECT_NEAR(bar.px_per_m, 24.0, 0.5);
  EXPECT_TRUE(bar.in_region);
  const plans::PlanRegion again = plans::FindPlanRegionWithout(en, bar, opt);
  EXPECT_LT(cv::boundingRect(again.outline).br().y, 1012);
}

TEST(PlanStages, WallPiecesInsideThePlanAreNoScaleBar) {
  // Exterior wall pieces between windows are long solid bars too; inside the region they have
  // their neighbours on their line and are not read as a scale bar.
  cv::Mat3b img(1400, 2400, cv::Vec3b(250, 250, 250));
  const cv::Scalar k(0, 0, 0);
  for (int x = 300; x < 1500; x += 200) cv::rectangle(img, cv::Rect(x, 200, 160, 12), k, cv::FILLED);
  cv::rectangle(img, cv::Rect(300, 200, 1200, 800), k, 12);
  cv::rectangle(img, cv::Rect(300, 200, 1200, 12), cv::Scalar(250, 250, 250), cv::FILLED);
  for (int x = 300; x < 1500; x += 200) cv::rectangle(img, cv::Rect(x, 200, 160, 12), k, cv::FILLED);
  cv::putText(img, "10 m", cv::Point(400, 185), cv::FONT_HERSHEY_SIMPLEX, 0.8, k, 2, cv::LINE_AA);
  ExtractOptions opt;
  const plans::Enhanced en = plans::Enhance(img, opt);
  Report r;
  EXPECT_EQ(plans::FindScaleBar(en, plans::FindPlanRegion(en, opt), &r).px_per_m, 0.0);
}

TEST(PlanStages, ThinAppendageIsNoPartOfTheOutline) {
  // A "you are here" text whose blurred rim joins the outer wall: a thin strip of ink running
  // 150 px out of the building. The outline ends at the wall.
  cv::Mat3b img = TwoRoomSheet();
  const cv::Scalar k(0, 0, 0);
  for (int x = 1507; x < 1660; x += 12) cv::rectangle(img, cv::Rect(x, 400, 9, 12), k, 2);
  cv::line(img, cv::Point(1500, 406), cv::Point(1660, 406), k, 1);
  ExtractOptions opt;
  const plans::Enhanced en = plans::Enhance(img, opt);
  const cv::Rect bb = cv::boundingRect(plans::FindPlanRegion(en, opt).outline);
  EXPECT_LT(bb.br().x, 1530);
  EXPECT_GT(bb.br().x, 1490);
}

TEST(PlanStages, PanelsPrintedBelowThePlanAreCutOffItsRegion) {
  // An instruction panel and a legend table framed in thin lines 20 px below the outer wall
  // (the region is closed over ~28 px here): taken in, their frames and cells were spaces.
  // They are cut off; the two rooms stay the only spaces.
  cv::Mat3b img = TwoRoomSheet();
  const cv::Scalar k(0, 0, 0);
  cv::rectangle(img, cv::Rect(300, 1020, 560, 240), k, 2);
  for (int y = 1080; y < 1260; y += 60) cv::line(img, cv::Point(300, y), cv::Point(860, y), k, 2);
  cv::line(img, cv::Point(420, 1080), cv::Point(420, 1260), k, 2);
  cv::rectangle(img, cv::Rect(900, 1020, 600, 240), k, 2);
  for (int y = 1070; y < 1250; y += 36)
    cv::putText(img, "- legend entry", cv::Point(960, y), cv::FONT_HERSHEY_SIMPLEX, 0.8, k, 2, cv::LINE_AA);
  cv::putText(img, "1", cv::Point(330, 1130), cv::FONT_HERSHEY_SIMPLEX, 1.6, k, 4, cv::LINE_AA);
  ExtractOptions opt;
  const plans::Enhanced en = plans::Enhance(img, opt);
  const plans::PlanRegion region = plans::FindPlanRegion(en, opt);
  EXPECT_GT(region.trimmed_px, 0);
  EXPECT_LT(cv::boundingRect(region.outline).br().y, 1019) << "the outline reaches the panels";
  Report r;
  const plans::FloorPlanPx fp = plans::ExtractFloorPlan(en, region, 40.0, opt, &r);
  EXPECT_EQ(fp.spaces.size(), 2u);
  for (const auto& sp : fp.spaces) EXPECT_LT(cv::boundingRect(sp.rings[0]).br().y, 1019);
}

TEST(PlanStages, WingDrawnInThinLinesStaysInTheRegion) {
  // A wing whose walls are drawn thin (a façade of windows) beside the thick-walled main
  // block: its walls run on into the block's, so it is no panel and stays.
  cv::Mat3b img = TwoRoomSheet();
  const cv::Scalar k(0, 0, 0);
  cv::rectangle(img, cv::Rect(1500, 200, 500, 400), k, 2);
  cv::line(img, cv::Point(1750, 200), cv::Point(1750, 600), k, 2);
  ExtractOptions opt;
  const plans::Enhanced en = plans::Enhance(img, opt);
  const plans::PlanRegion region = plans::FindPlanRegion(en, opt);
  EXPECT_EQ(region.trimmed_px, 0);
  EXPECT_GT(cv::boundingRect(region.outline).br().x, 1990);
}

TEST(PlanStages, YouAreHereIsTheRoundMarkerNotASign) {
  // Red signs (a telephone whose pictogram reaches the rim, a fire-alarm button: a red frame
  // round a red ring) and the round marker with its wedge: the marker is found, and without
  // it nothing is.
  auto sheet = [](bool marker) {
    cv::Mat3b img = TwoRoomSheet();
    const cv::Scalar red(30, 30, 220), white(250, 250, 250);
    cv::rectangle(img, cv::Rect(400, 300, 40, 40), red, cv::FILLED);
    cv::rectangle(img, cv::Rect(410, 310, 20, 30), white, cv::FILLED);  // to the rim
    cv::rectangle(img, cv::Rect(1000, 300, 40, 40), red, 4);
    cv::circle(img, cv::Point(1020, 320), 10, red, 3);
    if (marker) {
      const std::vector<cv::Point> wedge = {{700, 640}, {690, 670}, {710, 670}};
      cv::fillConvexPoly(img, wedge, red, cv::LINE_AA);
      cv::circle(img, cv::Point(700, 670), 12, red, cv::FILLED, cv::LINE_AA);
      cv::circle(img, cv::Point(700, 670), 5, white, cv::FILLED, cv::LINE_AA);
    }
    return img;
  };
  ExtractOptions opt;
  for (const bool marker : {true, false}) {
    const plans::Enhanced en = plans::Enhance(sheet(marker), opt);
    Report r;
    const plans::FloorPlanPx fp = plans::ExtractFloorPlan(en, plans::FindPlanRegion(en, opt), 40.0, opt, &r);
    EXPECT_EQ(fp.you_are_here, marker);
    if (marker && fp.you_are_here) {
      EXPECT_LT(cv::norm(fp.you_are_here_px - cv::Point2d(700, 670)), 4.0);
    }
  }
}

TEST(PlanStages, YouAreHereIsTheDottedMarkerBesideACutSign) {
  // An extinguisher sign whose pictogram reaches its rim and whose lower half a route's
  // arrowhead covers is no square, and its red beside the pictogram is wider than the small
  // marker's disc; the marker is the red holding a round white dot.
  cv::Mat3b img = TwoRoomSheet();
  const cv::Scalar red(30, 30, 220), white(250, 250, 250), green(60, 160, 30);
  cv::rectangle(img, cv::Rect(400, 300, 70, 70), red, cv::FILLED);
  cv::rectangle(img, cv::Rect(410, 300, 10, 40), white, cv::FILLED);  // to the rim
  const std::vector<cv::Point> cut = {{400, 300}, {400, 372}, {472, 372}};
  cv::fillConvexPoly(img, cut, green);
  cv::circle(img, cv::Point(700, 670), 12, red, cv::FILLED, cv::LINE_AA);
  cv::circle(img, cv::Point(700, 670), 5, white, cv::FILLED, cv::LINE_AA);
  const plans::FloorPlanPx fp = ExtractAt(img, 40.0);
  ASSERT_TRUE(fp.you_are_here);
  EXPECT_LT(cv::norm(fp.you_are_here_px - cv::Point2d(700, 670)), 4.0) << fp.you_are_here_px;
}

TEST(PlanStages, YouAreHereTouchingLargeSignsIsFound) {
  // Signs keep their size on the sheet: on a plan drawn at few pixels a metre a sign is two
  // metres, and the marker printed touching two of them is one red blob with them, over 5 m
  // across. Two more signs of that size stand apart. The marker is found, at its dot.
  cv::Mat3b img = TwoRoomSheet();
  const cv::Scalar red(30, 30, 220), white(250, 250, 250);
  auto sign = [&](int x, int y) {
    cv::rectangle(img, cv::Rect(x, y, 90, 90), red, cv::FILLED);
    cv::rectangle(img, cv::Rect(x + 35, y + 15, 20, 60), white, cv::FILLED);
  };
  sign(400, 250);
  sign(1000, 250);
  sign(556, 496);                                                      // up left of the marker,
  cv::circle(img, cv::Point(660, 600), 24, red, cv::FILLED, cv::LINE_AA);
  cv::circle(img, cv::Point(660, 600), 10, white, cv::FILLED, cv::LINE_AA);
  sign(672, 612);                                                      // and down right of it
  const plans::FloorPlanPx fp = ExtractAt(img, 40.0);
  ASSERT_TRUE(fp.you_are_here);
  EXPECT_LT(cv::norm(fp.you_are_here_px - cv::Point2d(660, 600)), 4.0) << fp.you_are_here_px;
}

TEST(PlanStages, EmptyCourtyardIsAHoleOfTheRegion) {
  // A ring of rooms around an empty courtyard: the region's outline has it as a hole.
  cv::Mat3b img(1400, 2400, cv::Vec3b(250, 250, 250));
  const cv::Scalar k(0, 0, 0);
  cv::rectangle(img, cv::Rect(300, 200, 1400, 900), k, 14);
  cv::rectangle(img, cv::Rect(600, 450, 800, 400), k, 14);
  for (int x = 450; x < 1700; x += 250) cv::line(img, cv::Point(x, 200), cv::Point(x, 450), k, 5);
  for (int x = 450; x < 1700; x += 250) cv::line(img, cv::Point(x, 850), cv::Point(x, 1100), k, 5);
  cv::line(img, cv::Point(300, 650), cv::Point(600, 650), k, 5);
  cv::line(img, cv::Point(1400, 650), cv::Point(1700, 650), k, 5);
  // Labelled rooms (a room drawn empty is a hole too: the match weighs both readings).
  for (int x = 340; x < 1700; x += 250)
    for (int y : {330, 980}) cv::putText(img, "R12", cv::Point(x, y), cv::FONT_HERSHEY_SIMPLEX, 1.2, k, 3);
  for (int y : {560, 760})
    for (int x : {360, 1460}) cv::putText(img, "R12", cv::Point(x, y), cv::FONT_HERSHEY_SIMPLEX, 1.2, k, 3);
  ExtractOptions opt;
  const plans::Enhanced en = plans::Enhance(img, opt);
  const plans::PlanRegion region = plans::FindPlanRegion(en, opt);
  ASSERT_EQ(region.holes.size(), 1u);
  const cv::Rect h = cv::boundingRect(region.holes[0]);
  EXPECT_NEAR(h.width, 786, 12);
  EXPECT_NEAR(h.height, 386, 12);
}

TEST(PlanStages, EmptyRoomsAreNoCourtyardsForTheFootprintMatch) {
  // The plan outline with two empty holes (rooms drawn without labels look so): matched to a
  // footprint without courtyards, the fit counts without them.
  const std::vector<cv::Point> outline = {{100, 100}, {900, 100}, {900, 400}, {100, 400}};
  const std::vector<std::vector<cv::Point>> holes = {{{120, 120}, {320, 120}, {320, 240}, {120, 240}},
                                                     {{400, 260}, {600, 260}, {600, 380}, {400, 380}}};
  OsmBuilding b;
  b.osm_type = "way";
  b.osm_id = 1;
  const Georeference g = Georeference::FromOrigin(48.0, 9.0);
  GeoPolygon ll;
  for (const auto& p : Ring{{-20, -7.5}, {20, -7.5}, {20, 7.5}, {-20, 7.5}}) ll.outer.push_back(g.Wgs84FromLocal(p));
  b.parts.push_back(ll);
  Report r;
  const plans::Match m = plans::MatchFootprint(outline, holes, 20.0, plans::NorthArrow{}, {&b}, GeorefOptions{}, &r);
  ASSERT_TRUE(m.building);
  EXPECT_GT(m.iou, 0.95);
  EXPECT_NEAR(1.0 / m.local_from_px.scale, 20.0, 0.3);
}

// An L-shaped footprint (metres, local) as an OSM building, its corners moved by `noise`
// (a fixed pattern of up to noise metres).
OsmBuilding LFootprint(double noise) {
  OsmBuilding b;
  b.osm_type = "way";
  b.osm_id = 7;
  const Georeference g = Georeference::FromOrigin(48.0, 9.0);
  const Ring fp = {{-30, -12}, {30, -12}, {30, 12}, {-6, 12}, {-6, 2}, {-30, 2}};
  const double jitter[][2] = {{0.3, -0.2}, {-0.25, 0.3}, {0.2, 0.25}, {-0.3, -0.1}, {0.1, 0.3}, {-0.2, -0.3}};
  GeoPolygon ll;
  for (size_t i = 0; i < fp.size(); ++i)
    ll.outer.push_back(g.Wgs84FromLocal(Vec2(fp[i] + noise / 0.3 * Vec2(jitter[i][0], jitter[i][1]))));
  b.parts.push_back(ll);
  return b;
}

// That footprint drawn as a plan outline at px_per_m, turned by `deg`, with the sheet's x
// stretched by `stretch` (the rectification's aspect error).
std::vector<cv::Point> LOutline(double px_per_m, double deg, double stretch) {
  const Ring fp = {{-30, -12}, {30, -12}, {30, 12}, {-6, 12}, {-6, 2}, {-30, 2}};
  std::vector<cv::Point> out;
  const double c = std::cos(deg * M_PI / 180), s = std::sin(deg * M_PI / 180);
  for (const auto& p : fp) {
    const Vec2 r(c * p.x() - s * p.y(), s * p.x() + c * p.y());
    out.emplace_back(int(std::lround(1000 + stretch * px_per_m * r.x())), int(std::lround(800 - px_per_m * r.y())));
  }
  return out;
}

TEST(PlanStages, TheFootprintFitUndoesTheSheetsAspectError) {
  // The plan drawn 3 % wide (a rectification whose focal length was guessed wrong): the
  // similarity alone leaves half a metre at the ends; the refinement finds the stretch.
  const OsmBuilding b = LFootprint(0);
  const std::vector<cv::Point> outline = LOutline(20.0, 20, 1.03);
  Report r;
  plans::Match m = plans::MatchFootprint(outline, {}, 20.0, plans::NorthArrow{}, {&b}, GeorefOptions{}, &r);
  ASSERT_TRUE(m.building);
  const double before = m.residual_m;
  const plans::ScaleRefinement f = plans::RefineScale(outline, 0, 0, 0.05, 30, &m);
  ASSERT_TRUE(f.refined);
  EXPECT_NEAR(m.local_from_px.stretch, 1 / 1.03, 0.004);
  EXPECT_NEAR(f.px_per_m_y, 20.0, 0.1);
  EXPECT_NEAR(f.px_per_m_x, 20.6, 0.1);
  EXPECT_GT(before, 0.2);
  EXPECT_LT(m.residual_m, 0.5 * before);
  // The far corner lands where it belongs.
  const Vec2 far = m.local_from_px.Apply(cv::Point2d(outline[2]));
  EXPECT_LT((far - m.footprint_local.outer[2]).norm(), 0.15);
  // With the aspect held (no stretch allowed), the scale stays the fit's.
  plans::Match held = plans::MatchFootprint(outline, {}, 20.0, plans::NorthArrow{}, {&b}, GeorefOptions{}, &r);
  plans::RefineScale(outline, 0, 0, 1e-6, 30, &held);
  EXPECT_NEAR(held.local_from_px.stretch, 1.0, 1e-4);
}

TEST(PlanStages, TheScaleBarIsWeighedWithTheFootprintFit) {
  // A footprint digitised with 0.4 m slips at its corners reads the scale ~1 % off; a scale bar
  // (exact here) pulls it back. A bar read twice too long (a misread label) is left out.
  const OsmBuilding b = LFootprint(0.4);
  const std::vector<cv::Point> outline = LOutline(20.0, -35, 1.0);
  Report r;
  plans::Match fit = plans::MatchFootprint(outline, {}, 20.0, plans::NorthArrow{}, {&b}, GeorefOptions{}, &r);
  ASSERT_TRUE(fit.building);
  const double fit_err = std::abs(std::log(1 / fit.local_from_px.scale / 20.0));
  plans::Match with_bar = fit;
  const plans::ScaleRefinement f = plans::RefineScale(outline, 20.0, 0.002, 1e-6, 30, &with_bar);
  EXPECT_TRUE(f.bar_used);
  EXPECT_GT(fit_err, 0.002);
  EXPECT_LT(std::abs(std::log(f.px_per_m_x / 20.0)), 0.5 * fit_err);
  plans::Match wrong = fit;
  const plans::ScaleRefinement g = plans::RefineScale(outline, 40.0, 0.002, 1e-6, 30, &wrong);
  EXPECT_FALSE(g.bar_used);
  EXPECT_NEAR(g.px_per_m_x, 1 / fit.local_from_px.scale, 0.05);
}

// The whole pipeline on generated worlds: regression floors well below the targets of the
// issue; docs/plan.md holds the measured figures.
// A plan model scored against the true storey the plan shows.
EvalResult ScoreAgainstItsStorey(const samples::World& w, const PlanResult& r) {
  EvalOptions eo;
  eo.predicted_storeys_only = true;
  eo.refs_shown = w.refs_shown;
  return Evaluate(w.building, r.building, eo);
}

// The same for the spaces of one kind alone, in the truth and in the model.
EvalResult ScoreSpacesOfKind(const samples::World& w, const PlanResult& r, SpaceKind kind) {
  auto only = [kind](Building b) {
    for (auto& st : b.storeys)
      st.spaces.erase(std::remove_if(st.spaces.begin(), st.spaces.end(), [kind](const Space& sp) { return sp.kind != kind; }),
                      st.spaces.end());
    return b;
  };
  EvalOptions eo;
  eo.predicted_storeys_only = true;
  return Evaluate(only(w.building), only(r.building), eo);
}

// A generated world and the plan pipeline run on its photo and OSM file, for its plan storey.
struct GeneratedRun {
  samples::World world;
  OsmData osm;
  PlanOptions opt;
  PlanResult result;
};
GeneratedRun RunOnGeneratedWorld(const samples::WorldOptions& wo, Report* report, const ExtractOptions& extract = {}) {
  GeneratedRun g;
  g.world = samples::GenerateWorld(wo);
  g.osm = ReadOsmFromString(g.world.osm_xml, "n.osm");
  g.opt.extract = extract;
  g.opt.storey = g.world.plan_storey;
  g.result = RunPlanPipeline(g.world.photo_jpg, "photo.jpg", &g.osm, g.opt, report);
  return g;
}

// The generated world of `seed` (default options) run through the pipeline; georeferenced.
GeneratedRun RunOnSeed(uint64_t seed, Report* report) {
  samples::WorldOptions wo;
  wo.seed = seed;
  GeneratedRun g = RunOnGeneratedWorld(wo, report);
  EXPECT_TRUE(g.result.georeferenced) << "seed " << seed;
  return g;
}

// The same, scored against the world's plan storey.
EvalResult RunAndScore(uint64_t seed) {
  Report report;
  const GeneratedRun g = RunOnSeed(seed, &report);
  return ScoreAgainstItsStorey(g.world, g.result);
}

// A stair room (4.5 x 4 m) at one end of a 16 x 6 m building drawn at 18 px/m: two flights of
// 9 steps side by side (10 tread lines each, 0.28 m apart, 2 px), each with a walking line
// in 1 px, a red sign over two treads; its door to the corridor `door_m` wide. Blurred as a
// camera leaves it, the treads merge into blocks of ink.
cv::Mat3f StairRoom(bool treads, double door_m = 0.9) {
  const double s = 18.0;
  cv::Mat3f img(300, 460, cv::Vec3f(245, 245, 245));
  const cv::Scalar k(0, 0, 0);
  auto P = [&](double x, double y) { return cv::Point(int(std::lround(100 + x * s)), int(std::lround(60 + y * s))); };
  cv::rectangle(img, P(0, 0), P(16, 6), k, 5);       // the building
  cv::line(img, P(4.5, 0), P(4.5, 4), k, 3);         // the stair room's wall
  cv::line(img, P(0, 4), P(16, 4), k, 3);            // the corridor's wall, two doors in it
  cv::line(img, P(4.1 - door_m, 4), P(4.1, 4), cv::Scalar(245, 245, 245), 5);
  cv::line(img, P(9, 4), P(9.9, 4), cv::Scalar(245, 245, 245), 5);
  cv::putText(img, "B2", P(9.6, 2.2), cv::FONT_HERSHEY_SIMPLEX, 0.4, k, 1, cv::LINE_AA);  // a room, no courtyard
  cv::line(img, P(1, 5), P(15, 5), cv::Scalar(60, 160, 30), 3);                              // the route line
  if (treads) {
    for (int f = 0; f < 2; ++f) {
      const double y0 = 0.4 + f * 1.25, y1 = y0 + 1.1;  // the flight's sides
      for (int t = 0; t <= 9; ++t) cv::line(img, P(0.9 + t * 0.28, y0), P(0.9 + t * 0.28, y1), k, 2);
      cv::line(img, P(0.9, y0), P(0.9 + 9 * 0.28, y0), k, 1, cv::LINE_AA);
      cv::line(img, P(0.9, y1), P(0.9 + 9 * 0.28, y1), k, 1, cv::LINE_AA);
      cv::line(img, P(0.9, (y0 + y1) / 2), P(0.9 + 9 * 0.28 + 0.3, (y0 + y1) / 2), k, 1, cv::LINE_AA);
    }
    cv::rectangle(img, P(1.7, 1.9), P(2.2, 2.4), cv::Scalar(30, 30, 220), cv::FILLED);  // the sign
  }
  return img;
}

TEST(PlanStages, StairTreadsAreCountedOnTheGreyImage) {
  const cv::Mat3b photo = Photographed(StairRoom(true), 1.2, 1.5, 23);
  const plans::FloorPlanPx fp = ExtractAt(photo, 18.0);
  ASSERT_EQ(fp.stairs.size(), 1u) << "one staircase";
  EXPECT_EQ(fp.stairs[0].steps, 18) << "nine steps a flight, two flights";
  EXPECT_NEAR(fp.stairs[0].tread_px / 18.0, 0.28, 0.03);
  // The staircase is one space: its flights' lines do not part it into strips.
  ASSERT_GE(fp.stairs[0].space, 0);
  int stairs = 0;
  for (const auto& sp : fp.spaces) stairs += sp.kind == SpaceKind::kStairs;
  EXPECT_EQ(stairs, 1);
  EXPECT_GT(fp.spaces[size_t(fp.stairs[0].space)].area_px, 0.8 * 4.3 * 3.8 * 18 * 18) << "the whole stair room";
  EXPECT_EQ(fp.spaces.size(), 3u) << "the stair room, the room beside it and the corridor";
  // Without treads: no staircase.
  EXPECT_TRUE(ExtractAt(Photographed(StairRoom(false), 1.2, 1.5, 23), 18.0).stairs.empty());
}

TEST(PlanStages, AStaircaseOpenToTheCorridorKeepsItsTreads) {
  // The stair room's door 2.6 m wide, beyond the bridging (as a door under the you-are-here
  // marker is on generated plans): the treads given back to the free space would make the
  // flights part of the corridor, and the corridor the staircase. The steps are still
  // counted; the flights stay out of every space and no space is called stairs.
  const plans::FloorPlanPx fp = ExtractAt(Photographed(StairRoom(true, 2.6), 1.2, 1.5, 29), 18.0);
  ASSERT_EQ(fp.stairs.size(), 1u);
  EXPECT_EQ(fp.stairs[0].steps, 18);
  EXPECT_EQ(fp.stairs[0].space, -1);
  const cv::Rect& f = fp.stairs[0].box;
  const cv::Point2f centre(float(f.x + f.width / 2), float(f.y + f.height / 2));
  for (const auto& sp : fp.spaces) {
    EXPECT_NE(sp.kind, SpaceKind::kStairs);
    EXPECT_LT(cv::pointPolygonTest(sp.rings[0], centre, false), 0) << "the flights are in a space";
  }
}

// Worlds that once went wrong, each for a reason of its own (regression floors, far below
// what they score now): 13, a scale-bar label misread five times too long, fitted to a small
// neighbour; 14, a sheet whose side edges were not traced, rectified 8 % too long from an
// implausible focal length; 15, a scale bar closed into the plan region, unseen.
TEST(PlanPipeline, WorldsThatOnceWentWrong) {
  for (const auto& [seed, min_recall] : std::vector<std::pair<uint64_t, double>>{{13, 0.5}, {14, 0.8}, {15, 0.6}}) {
    samples::WorldOptions wo;
    wo.seed = seed;
    Report report;
    const GeneratedRun g = RunOnGeneratedWorld(wo, &report);
    const samples::World& w = g.world;
    const PlanResult& r = g.result;
    ASSERT_TRUE(r.georeferenced) << seed;
    EXPECT_EQ(r.osm_building, w.osm_building_key) << seed;
    const EvalResult e = ScoreAgainstItsStorey(w, r);
    EXPECT_GT(e.spaces.recall, min_recall) << seed;
    EXPECT_LT(e.boundary_rms_m, 0.4) << seed;
  }
}

TEST(PlanPipeline, LabelsTouchingDoorArcsOrWallsDoNotCutTheirRooms) {
  // Seeds 112 and 116 (cad, 14 px/m): a room's number set beside the door in its side wall,
  // the door's swing drawn thin touching its first glyph. Joined to the arc, that glyph was
  // no glyph, the word fell short of three and stayed in the walls, and its end, prolonged to
  // the wall across, cut the room in two: precision 0.68 and 0.72, recall 0.79 and 0.78. The
  // glyphs part from the arc in the ink opened by 3 px. Seed 169 (din): a bar of a label's
  // first glyph and a bit of the wall beside it, taken, kept the rest of the word in the walls
  // (precision 0.812, recall 0.886; 0.851, 0.909 before the bar was taken).
  for (const auto& [seed, min_precision] :
       std::vector<std::pair<uint64_t, double>>{{112, 0.85}, {116, 0.85}, {169, 0.83}}) {
    samples::WorldOptions wo;
    wo.seed = seed;
    Report report;
    const GeneratedRun g = RunOnGeneratedWorld(wo, &report);
    ASSERT_TRUE(g.result.georeferenced) << seed;
    const EvalResult e = ScoreAgainstItsStorey(g.world, g.result);
    EXPECT_GT(e.spaces.precision, min_precision) << seed;
    EXPECT_GT(e.spaces.recall, 0.85) << seed;
  }
}

// The true spaces of `kind` matched on the generated world of `seed`, extracted with `opt`.
int MatchedOfKind(uint64_t seed, SpaceKind kind, const ExtractOptions& opt) {
  samples::WorldOptions wo;
  wo.seed = seed;
  Report report;
  const GeneratedRun g = RunOnGeneratedWorld(wo, &report, opt);
  return ScoreAgainstItsStorey(g.world, g.result).spaces.matched_by_kind[size_t(kind)];
}

// The true spaces of `kind` matched on the world of `seed` with the rule `flag` on, against
// those matched with it off: it must find more.
void ExpectTheRuleMatchesMore(uint64_t seed, SpaceKind kind, bool ExtractOptions::*flag) {
  ExtractOptions opt;
  const int with = MatchedOfKind(seed, kind, opt);
  opt.*flag = false;
  EXPECT_GT(with, MatchedOfKind(seed, kind, opt)) << seed;
}

TEST(PlanPipeline, FaintTreadsOfStaircasesDrawnSmallAreCounted) {
  // Seeds 2 (fr, 11.6 px/m) and 25 (din): treads 3-4 px apart that the photo's blur and noise
  // leave a few grey levels darker than the gaps between them, at half of their rows. The
  // strict line test found no flight there (seed 2's far stair room a ring round its block,
  // IoU 0.40); the bands' mean contrast finds every line, and the stair room is one space.
  for (const uint64_t seed : {2u, 25u}) ExpectTheRuleMatchesMore(seed, SpaceKind::kStairs, &ExtractOptions::faint_treads);
}

TEST(PlanPipeline, AWallEndProlongedIntoADoorsCornerPassesOverAFramesSpeck) {
  // Seed 7 (ru, 11.5 px/m): a room's door in its corner beside the wall across, a speck of
  // its frame (a few pixels, joined to the walls through the route's arrow) a pixel below the
  // wall's end. Prolonged, the wall stopped at the speck, and the room (E13) and the corridor
  // were one space.
  ExpectTheRuleMatchesMore(7, SpaceKind::kRoom, &ExtractOptions::past_specks);
}

TEST(PlanPipeline, LiftsWhoseCrossTheStrokeTestMissesAreElevators) {
  // Seeds 6 (fr, 16.7 px/m) and 76 (cad): lifts drawn grey with their cross thick and blurred,
  // or the cross joined to the ink beside the box: the axis runs cut the strokes apart where
  // they cross and meet the corners, no piece spans the box, and the triangles were specks.
  // The cell the box's walls enclose is dark along both diagonals.
  for (const uint64_t seed : {6u, 76u}) ExpectTheRuleMatchesMore(seed, SpaceKind::kElevator, &ExtractOptions::crossed_cells);
}

TEST(PlanPipeline, ALiftOpenThroughItsDoorIsClosedAlongItsBox) {
  // Seed 17 (din, 24.7 px/m): the lift's door in the corridor's wall, a room's door right
  // beside it; the wall pieces beside the lift's door were freed with its cross, and the lift
  // was the corridor's.
  ExpectTheRuleMatchesMore(17, SpaceKind::kElevator, &ExtractOptions::lift_sides);
}

TEST(PlanStages, ATurnedSheetKeepsItsRectification) {
  // Each pixel of the turned sheet maps to the photo where the pixel it came from did.
  plans::SheetResult s;
  s.rectified.create(5, 7);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x) s.rectified(y, x) = cv::Vec3b(uchar(x), uchar(y), 0);
  s.photo_from_rectified = cv::Matx33d(2, 0.1, 30, -0.2, 1.5, 40, 1e-4, 2e-4, 1);
  s.corners = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  s.aspect = 1.4;
  s.frame_px = {1, 2, 3, 4};
  for (const int k : {1, 2, 3}) {
    plans::SheetResult t = s;
    plans::Enhanced e;
    plans::TurnSheet(k, &t, &e);
    ASSERT_EQ(t.rectified.size(), k % 2 ? cv::Size(5, 7) : cv::Size(7, 5)) << k;
    for (int y = 0; y < t.rectified.rows; ++y)
      for (int x = 0; x < t.rectified.cols; ++x) {
        const cv::Vec3b from = t.rectified(y, x);
        const cv::Vec3d a = t.photo_from_rectified * cv::Vec3d(x, y, 1), b = s.photo_from_rectified * cv::Vec3d(from[0], from[1], 1);
        EXPECT_NEAR(a[0] / a[2], b[0] / b[2], 1e-9) << k << " " << x << "," << y;
        EXPECT_NEAR(a[1] / a[2], b[1] / b[2], 1e-9) << k << " " << x << "," << y;
      }
    EXPECT_NEAR(t.aspect, k % 2 ? 1 / 1.4 : 1.4, 1e-12);
    // A clockwise turn: the bottom-left corner is the top-left, the bottom margin the left.
    if (k == 1) {
      EXPECT_EQ(t.corners[0], cv::Point2d(0, 1));
      EXPECT_EQ(t.frame_px, cv::Vec4i(4, 1, 2, 3));
    }
  }
}

TEST(PlanPipeline, APhotoTakenSidewaysIsTurnedUpright) {
  // A plan photographed with the camera turned a quarter (a portrait photo without its
  // orientation tag, a scan fed sideways): the labels ran down the columns, were no words to
  // the label stages and unread by Tesseract: seed 17 read none of its 14 room numbers either
  // way (13 upright) and lost 2 of its 17 spaces one way. (The photo's own processing, the
  // sheet found at 1000 px, differs turned: a space may come or go.)
  samples::WorldOptions wo;
  wo.seed = 17;
  const samples::World w = samples::GenerateWorld(wo);
  const OsmData osm = ReadOsmFromString(w.osm_xml, "n.osm");
  PlanOptions opt;
  opt.storey = w.plan_storey;
  Report upright_report;
  const PlanResult upright = RunPlanPipeline(w.photo_jpg, "photo.jpg", &osm, opt, &upright_report);
  EXPECT_EQ(upright_report.Count(Code::kPlanSheetTurned), 0u);
  const double upright_recall = ScoreAgainstItsStorey(w, upright).spaces.recall;
  const cv::Mat3b photo = cv::imdecode(w.photo_jpg, cv::IMREAD_COLOR);
  for (const auto& [code, way] : {std::pair{cv::ROTATE_90_CLOCKWISE, "quarter anticlockwise"},
                                  std::pair{cv::ROTATE_90_COUNTERCLOCKWISE, "quarter clockwise"}}) {
    cv::Mat3b sideways;
    cv::rotate(photo, sideways, code);
    std::vector<uint8_t> jpg;
    cv::imencode(".jpg", sideways, jpg, {cv::IMWRITE_JPEG_QUALITY, 95});
    Report report;
    const PlanResult r = RunPlanPipeline(jpg, "sideways.jpg", &osm, opt, &report);
    bool turned = false;
    for (const auto& f : report.findings())
      turned = turned || (f.code == Code::kPlanSheetTurned && f.message.find(way) != std::string::npos);
    EXPECT_TRUE(turned) << way;
    ASSERT_TRUE(r.georeferenced) << way;
    const EvalResult e = ScoreAgainstItsStorey(w, r);
    EXPECT_GT(e.spaces.recall, upright_recall - 0.15) << way;
    EXPECT_GT(e.spaces.ref_accuracy, 0.6) << way;
    EXPECT_LT(e.rotation_error_deg, 0.5) << way;
  }
}

// Staircases whose door the bridging left open, run into the corridor: seed 15 (ru), a
// sign over the stair room's corner beside its door and the you-are-here label across its
// flights; seed 38 (fr), a sign over its door. Each is closed in its room (its sides the
// first lines of wall round the flights) and is one space, the staircase drawn.
TEST(PlanPipeline, AStaircaseOpenToTheCorridorIsClosedInItsRoom) {
  for (const uint64_t seed : {15, 38}) {
    samples::WorldOptions wo;
    wo.seed = seed;
    const GeneratedRun g = RunOnGeneratedWorld(wo, nullptr);
    const EvalResult r = ScoreSpacesOfKind(g.world, g.result, SpaceKind::kStairs);
    EXPECT_EQ(r.spaces.true_count, 1) << "seed " << seed;
    EXPECT_EQ(r.spaces.matched, r.spaces.true_count) << "seed " << seed << ": the staircase at IoU >= 0.5";
    EXPECT_GE(r.spaces.mean_iou, 0.7) << "seed " << seed;
  }
}

TEST(PlanPipeline, ACourtyardWhoseWindowsAreGapsIsLeftOut) {
  // Seed 22 (fr): the courtyard's walls have windows drawn as gaps; through them the
  // courtyard was one space of 1100 m2 with the rooms and the corridor beside it. Shut by
  // the closing that shuts the outline's windows, it is an empty hole clear of the outer
  // walls, and left out of the interior: no space holds its middle.
  Report report;
  const GeneratedRun g = RunOnSeed(22, &report);
  ASSERT_FALSE(g.world.building.footprint.holes.empty());
  bool found = false;
  for (const auto& f : report.findings())
    found = found || (f.code == Code::kPlanCourtyard && f.message.find("windows") != std::string::npos);
  EXPECT_TRUE(found);
  // (Both models in the building's local frame, their origins within a metre.)
  const Vec2 c = Centroid(Polygon{g.world.building.footprint.holes[0], {}});
  for (const auto& sp : g.result.building.storeys[0].spaces) {
    bool in = PointInRing(c, sp.polygon.outer);
    for (const auto& h : sp.polygon.holes) in = in && !PointInRing(c, h);
    EXPECT_FALSE(in) << sp.id << " covers the courtyard";
  }
}

TEST(PlanPipeline, SpecksUnderTheSignsDoNotCutTheCorridors) {
  // Seed 32 (cad): the blurred rim of a sign hung on a corridor wall leaves specks of ink
  // joined to the walls through the sign; prolonged across the corridor, their ends cut it
  // into pieces (precision 0.77 before they were left alone, 0.88 after; with the scales
  // refined after the footprint match, 0.71 without the rule, 0.81 with it: one true room's
  // best piece dropped under IoU 0.5 while the mean IoU rose 0.76 -> 0.80).
  const EvalResult e = RunAndScore(32);
  EXPECT_GT(e.spaces.precision, 0.76);
  EXPECT_GT(e.spaces.recall, 0.9);
}

TEST(PlanPipeline, HairlinePartitionsTheCameraBlurredSplitTheRooms) {
  // Seed 74 (fr, 16 px/m, the photo blurred at sigma 1.5 px): the rooms' partitions are pale
  // hairlines whose response in the hairline test is 6 rows tall. Taken as walls when their
  // darkest pixels run straight, 48 of 53 rooms are found (33 before, rooms pairwise one).
  const EvalResult e = RunAndScore(74);
  EXPECT_GT(e.spaces.recall, 0.85);
  EXPECT_GT(e.spaces.precision, 0.9);
}

TEST(PlanPipeline, ASimplifiedOutlineDoesNotCrossItselfAndLoseAPartOfItsSpace) {
  // Seed 36 (cad): a corridor runs round both sides of a wall a pixel thin by its stairs;
  // simplified within 1.2 px its two sides came closer than a pixel, the pixel set's edge
  // crossed itself there and the outline was cut to its largest loop (401 of 492 m2,
  // boundary RMS 0.43 m). Simplified finer there, nothing is cut.
  Report report;
  const GeneratedRun g = RunOnSeed(36, &report);
  for (const auto& f : report.findings())
    EXPECT_NE(f.code, Code::kPlanSpaceRepaired) << f.element << ": " << f.message;
  const EvalResult e = ScoreAgainstItsStorey(g.world, g.result);
  EXPECT_LT(e.boundary_rms_m, 0.3);
  EXPECT_GT(e.spaces.recall, 0.9);
}

// A generated world's plan found: its model within `centroid_m` of the truth, more than
// `recall` of its spaces matched.
void ExpectThePlanFound(uint64_t seed, double recall, double centroid_m = 0.5) {
  const EvalResult e = RunAndScore(seed);
  EXPECT_LT(e.centroid_error_m, centroid_m) << "seed " << seed;
  EXPECT_GT(e.spaces.recall, recall) << "seed " << seed;
}

TEST(PlanPipeline, ALongNarrowBuildingDrawnSmallIsFoundBesideItsTitle) {
  // Seed 139 (ru): a building 12 m x 83 m drawn at 11 px/m; the closing that finds the
  // drawings shut its rooms, and the title's bold glyphs, more ink, were taken for the plan
  // (0 of 29 spaces). Its rooms counted on its ink closed finer: the plan.
  ExpectThePlanFound(139, 0.8);
}

TEST(PlanPipeline, ALongNarrowPlanWithOneLargeSpaceLeftIsFoundBesideTheLegend) {
  // Seed 193 (din): a building 13 m x 89 m at 15 px/m; the closing that finds the drawings
  // left it one cell, the legend beside it four: the legend and the inset map were taken for
  // the plan (0 of 39 spaces). At the finer closing the plan shows 41 cells.
  ExpectThePlanFound(193, 0.9);
}

TEST(PlanPipeline, APanelOfTextIsNoPlanDrawnSmall) {
  // Seed 65 (din): a building 10 m x 96 m at 11.6 px/m, one cell at the coarse closing; the
  // instruction panel beside it none, and at the finer closing eleven gaps between its lines
  // of text, rimmed by glyph edges and paper (a third to a half of the rim ink): no rooms,
  // and the plan stays the plan (counted as rooms, the panel was taken: 0 of 23 spaces).
  ExpectThePlanFound(65, 0.7);
}

TEST(PlanPipeline, AWingTheClosingLeftApartIsThePlansToo) {
  // Seed 91 (ru): the base of a U, its corridor wider than the closing that finds the
  // drawings and open at both ends to the wings' corridors, was a structure of its own and
  // left out of the plan (3 of 22 spaces matched; the outline fitted no footprint).
  ExpectThePlanFound(91, 0.9);
}

TEST(PlanPipeline, TheOtherRowOfRoomsAcrossAWideCorridorIsThePlansToo) {
  // Seed 184 (cad): two rows of rooms along a corridor wider than the region's closing, with
  // exits at both ends; one row was the plan (0 of 14 spaces matched, no footprint fitted).
  ExpectThePlanFound(184, 0.9);
}

TEST(PlanPipeline, ThePlanIsFoundOnASheetHungBetweenAPillarAndTwoBands) {
  // Seed 72: the wall stretch round the sheet was taken for the board (0 of 22 spaces, the
  // footprint matched on a building 120 m away).
  ExpectThePlanFound(72, 0.9, 0.3);
}

TEST(PlanPipeline, AWhiteBoardOnAPaleWallSeenObliquelyIsFoundByItsSides) {
  // Seed 290 (fr): a white board 33 degrees off axis on a pale wall, notes pinned round it;
  // no closed edge follows its outline, and the whole photo was taken as the sheet (0 of 66
  // spaces matched, no footprint fitted).
  ExpectThePlanFound(290, 0.9, 0.3);
}

TEST(PlanPipeline, TheStepsOfAStairCoreWithALiftAreCounted) {
  // Seed 5 (din, the demo sample): a lift beside the stairs, its cross meeting the corner its
  // shaft shares with the stair room. Closed, the cross joined the shaft to the flights' block,
  // which then held no comb (the storey height assumed, 0.35 m off); looked at on its own, the
  // flights' rectangle lost two of its eleven lines to the profile's peak a pixel beside them.
  Report report;
  const GeneratedRun g = RunOnSeed(5, &report);
  double truth = 0;
  for (const auto& st : g.world.building.storeys)
    if (st.index == g.world.plan_storey) truth = st.height_m;
  ASSERT_EQ(g.result.building.storeys.size(), 1u);
  EXPECT_NEAR(g.result.building.storeys[0].height_m, truth, 0.15);
  EXPECT_GE(report.Count(Code::kPlanStairsCounted), 1u);
}

TEST(PlanPipeline, AFlightTooShortForAStoreyDoesNotRescaleThePlan) {
  // Seed 152 (cad): a block's rectangle beside the true staircase showed a comb of seven
  // lines, six steps (no storey), its treads farther apart; as a vote for the tread scale it
  // had the footprint matched again on a neighbour (0 of 78 spaces).
  ExpectThePlanFound(152, 0.9, 0.3);
}

// A generated world's plan scored, its printed room numbers more than `printed`, and more than
// `accuracy` of them read right.
EvalResult ExpectRoomNumbersRead(uint64_t seed, int printed, double accuracy) {
  const EvalResult e = RunAndScore(seed);
  EXPECT_GT(e.spaces.true_with_shown_ref, printed);
  EXPECT_GT(e.spaces.shown_ref_accuracy, accuracy);
  return e;
}

TEST(PlanPipeline, SmallBlurredRoomNumbersAreRead) {
  // Seed 14 (fr): its 69 room numbers are printed 8-10 px high and blurred by the photo.
  // Read as they are, 0.28 of them came out right (an E dropped, 1 for I); sharpened before
  // scaling, fitted to the plan's scheme, 0.90.
  ExpectRoomNumbersRead(14, 60, 0.8);
}

TEST(PlanPipeline, HeavilyBlurredRoomNumbersAreDeconvolvedBeforeTheyAreRead) {
  // Seed 9 (din): its 65 room numbers ("B-012") are 9 px high on a photo blurred by a
  // Gaussian of 1.2 px; sharpened, the glyphs stayed blobs and 1 in 65 was read right. Each
  // label is deconvolved for the blur measured across the drawing's edges first: 0.83.
  ExpectRoomNumbersRead(9, 60, 0.7);
}

TEST(PlanPipeline, ReadsOffTheSchemeAreReadAgainWithItsCharactersOnly) {
  // Seed 13 (din, "E07"): reads with a stray mark of the blur at an end ("EO7.", "E14-",
  // "-E46") are no room numbers the scheme's fit could take, and were left out (0.71 of the
  // 76 printed numbers right); read again with only the scheme's characters (the digits and
  // E, no separator), 0.83, none given wrong.
  const EvalResult e = ExpectRoomNumbersRead(13, 70, 0.78);
  EXPECT_GT(e.spaces.ref_precision, 0.95);
}

TEST(PlanPipeline, GeneratedWorldIsGeoreferencedOnTheRightBuilding) {
  samples::WorldOptions wo;
  wo.seed = 5;
  wo.photo_megapixels = 12;
  Report report;
  const GeneratedRun g = RunOnGeneratedWorld(wo, &report);
  const samples::World& w = g.world;
  const OsmData& osm = g.osm;
  PlanOptions opt = g.opt;
  const PlanResult& r = g.result;
  ASSERT_TRUE(r.georeferenced);
  EXPECT_EQ(r.osm_building, w.osm_building_key);
  const EvalResult e = ScoreAgainstItsStorey(w, r);
  EXPECT_LT(e.centroid_error_m, 0.5);
  EXPECT_LT(e.rotation_error_deg, 1.0);
  EXPECT_GT(e.spaces.recall, 0.6);
  EXPECT_GT(e.spaces.precision, 0.7);
  EXPECT_LT(e.boundary_rms_m, 0.5);
  // Its corridors, three wings' on a long one, are one space: the wings' mouths the bridging
  // closed (signs and the route's junction symbol over their corners) are opened again.
  const EvalResult c = ScoreSpacesOfKind(w, r, SpaceKind::kCorridor);
  EXPECT_EQ(c.spaces.true_count, 1);
  EXPECT_GT(c.spaces.mean_iou, 0.7) << "the whole corridor in one space (its wings apart: 0.34)";
  bool joined = false;
  for (const auto& f : report.findings()) joined = joined || f.code == Code::kPlanCorridorsJoined;
  EXPECT_TRUE(joined);
  // The report's transform from the sheet's pixels to the model's metres takes the plan's
  // box round the footprint: every footprint corner, taken back to pixels, lies in the box.
  {
    const nlohmann::json j = nlohmann::json::parse(r.report_json);
    const auto& t = j["georeference"]["local_from_px"];
    const double scale = t["scale"], angle = double(t["angle_deg"]) * M_PI / 180, stretch = t["stretch"];
    const Vec2 off(t["t"][0], t["t"][1]);
    const auto& b = j["extract"]["plan_box"];
    const cv::Rect box(b[0], b[1], b[2], b[3]);
    const double pad = 1.0 / scale;  // a metre
    for (const Vec2& p : r.building.footprint.outer) {
      const Vec2 d = (p - off) / scale;
      const double x = std::cos(angle) * d.x() + std::sin(angle) * d.y(), y = -std::sin(angle) * d.x() + std::cos(angle) * d.y();
      const cv::Point2d px(x / stretch, -y);
      EXPECT_TRUE(px.x > box.x - pad && px.x < box.br().x + pad && px.y > box.y - pad && px.y < box.br().y + pad)
          << px << " outside " << box;
    }
  }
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
