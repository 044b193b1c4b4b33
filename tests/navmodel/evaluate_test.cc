// The evaluation harness is honest: truth scores perfectly, known damage shows as itself.
#include "indoorkit/navmodel/evaluate.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <Eigen/Geometry>
#include <cmath>

#include "model_fixtures.h"

namespace indoorkit {
namespace {

TEST(Hungarian, FindsTheOptimum) {
  const std::vector<std::vector<double>> c = {{4, 1, 3}, {2, 0, 5}, {3, 2, 2}};
  const auto a = HungarianAssign(c);
  EXPECT_EQ(a, (std::vector<int>{1, 0, 2}));  // 1 + 2 + 2 = 5
  const std::vector<std::vector<double>> wide = {{5, 1, 9, 9}, {1, 5, 9, 9}};
  EXPECT_EQ(HungarianAssign(wide), (std::vector<int>{1, 0}));
  const std::vector<std::vector<double>> tall = {{5}, {1}, {3}};
  EXPECT_EQ(HungarianAssign(tall), (std::vector<int>{-1, 0, -1}));
}

Building Shifted(Building b, Vec2 d) {
  auto move = [&](Ring& r) { for (auto& p : r) p += d; };
  move(b.footprint.outer);
  for (auto& s : b.storeys) {
    for (auto& sp : s.spaces) move(sp.polygon.outer);
    for (auto& o : s.openings) o.centre += d;
  }
  return b;
}

TEST(Evaluate, TruthAgainstItselfIsPerfect) {
  const Building t = test::TwoRoomBuilding();
  const EvalResult r = Evaluate(t, t);
  EXPECT_EQ(r.spaces.recall, 1.0);
  EXPECT_EQ(r.spaces.precision, 1.0);
  EXPECT_NEAR(r.spaces.mean_iou, 1.0, 1e-9);
  EXPECT_EQ(r.spaces.kind_accuracy, 1.0);
  EXPECT_EQ(r.spaces.ref_accuracy, 1.0);
  EXPECT_NEAR(r.boundary_rms_m, 0.0, 1e-9);
  EXPECT_NEAR(r.centroid_error_m, 0.0, 1e-6);
  EXPECT_NEAR(r.rotation_error_deg, 0.0, 1e-6);
  EXPECT_EQ(r.storey_height_error_m, 0.0);
  EXPECT_EQ(r.doors.recall, 1.0);
  EXPECT_EQ(r.doors.precision, 1.0);
}

TEST(Evaluate, CentroidErrorIsWhereTheSpacesAreNotWhereTheFootprintIs) {
  // A plan model copies its footprint from OSM: a right footprint with misplaced rooms must
  // still show the rooms' offset.
  const Building t = test::TwoRoomBuilding();
  Building p = Shifted(t, {0.4, 0.0});
  p.footprint = t.footprint;
  const EvalResult r = Evaluate(t, p);
  EXPECT_EQ(r.spaces.matched, 6);
  EXPECT_NEAR(r.centroid_error_m, 0.4, 1e-6);
}

// The two-room building with every corridor's outline replaced by `outline`.
Building WithCorridorsAs(Building b, const Ring& outline) {
  for (auto& s : b.storeys)
    for (auto& sp : s.spaces)
      if (sp.kind == SpaceKind::kCorridor) sp.polygon.outer = outline;
  return b;
}

TEST(Evaluate, CentroidErrorIsNotMovedByASpaceMatchedToAPartOfItself) {
  // The georeference is exact, but the corridor (the largest space) came out as a part of
  // itself (IoU 0.65): its centroid is 1.75 m off. That is a segmentation error, shown by
  // the IoU and the boundary RMS; the centroid error is taken from the spaces matched well.
  const Building t = test::TwoRoomBuilding();
  const EvalResult r = Evaluate(t, WithCorridorsAs(t, test::Rect(0, 5.1, 6.5, 8)));
  EXPECT_EQ(r.spaces.matched, 6);
  EXPECT_NEAR(r.centroid_error_m, 0.0, 1e-6);
  EXPECT_NEAR(r.rotation_error_deg, 0.0, 1e-6);
}

TEST(Evaluate, CentroidErrorIsNotMovedByALargeSpaceCutShortAtOneEnd) {
  // The georeference is exact; the corridors (the largest spaces) came out 1.5 m short at one
  // end, still matched well (IoU 0.85), their centroids 0.75 m off. The rooms sit exactly:
  // the centroid error is the spaces' median offset, 0, not their area-weighted mean (0.28).
  const Building t = test::TwoRoomBuilding();
  const EvalResult r = Evaluate(t, WithCorridorsAs(t, test::Rect(0, 5.1, 8.5, 8)));
  EXPECT_EQ(r.spaces.matched, 6);
  EXPECT_NEAR(r.centroid_error_m, 0.0, 1e-6);
}

TEST(Evaluate, OneMetreShiftShowsAsOneMetre) {
  const Building t = test::TwoRoomBuilding();
  const EvalResult r = Evaluate(t, Shifted(t, {1.0, 0.0}));
  EXPECT_NEAR(r.centroid_error_m, 1.0, 1e-6);
  EXPECT_NEAR(r.rotation_error_deg, 0.0, 1e-6);
  // Edges parallel to the shift stay on their lines, so the RMS is below 1 m; across-edges
  // are 1 m off (or nearer to a neighbour's shifted edge).
  EXPECT_GT(r.boundary_rms_m, 0.5);
  EXPECT_LE(r.boundary_rms_m, 1.0 + 1e-9);
  EXPECT_EQ(r.doors.recall, 0.0) << "doors 1 m off are outside the 0.5 m radius";
  // Diagonal shift of 1 m: every edge moves 0.71 m.
  const EvalResult d = Evaluate(t, Shifted(t, {std::sqrt(0.5), std::sqrt(0.5)}));
  EXPECT_NEAR(d.centroid_error_m, 1.0, 1e-6);
  EXPECT_NEAR(d.boundary_rms_m, std::sqrt(0.5), 0.15);
}

TEST(Evaluate, RotationIsMeasured) {
  const Building t = test::TwoRoomBuilding();
  Building p = t;
  const Vec2 c = Centroid(t.footprint);
  const double a = 2.0 * M_PI / 180;
  auto rot = [&](Ring& r) {
    for (auto& v : r) v = c + Eigen::Rotation2Dd(a) * (v - c);
  };
  rot(p.footprint.outer);
  for (auto& s : p.storeys)
    for (auto& sp : s.spaces) rot(sp.polygon.outer);
  const EvalResult r = Evaluate(t, p);
  EXPECT_NEAR(r.rotation_error_deg, 2.0, 0.01);
}

TEST(Evaluate, HalfTheRoomsGiveHalfTheRecall) {
  Building t = test::TwoRoomBuilding();
  // Twelve rooms per storey on a grid, then every second removed.
  for (auto& s : t.storeys) {
    s.spaces.clear();
    s.stairs.clear();
    for (int i = 0; i < 12; ++i)
      s.spaces.push_back({"s" + std::to_string(s.index) + "." + std::to_string(i), SpaceKind::kRoom,
                          {test::Rect(i % 4 * 2.5, i / 4 * 2.6, i % 4 * 2.5 + 2.4, i / 4 * 2.6 + 2.5), {}}, "", "", -1, {}, {}});
  }
  Building p = t;
  for (auto& s : p.storeys) {
    std::vector<Space> keep;
    for (size_t i = 0; i < s.spaces.size(); i += 2) keep.push_back(s.spaces[i]);
    s.spaces = keep;
  }
  const EvalResult r = Evaluate(t, p);
  EXPECT_NEAR(r.spaces.recall, 0.5, 1e-12);
  EXPECT_EQ(r.spaces.precision, 1.0);
  EXPECT_NEAR(r.spaces.mean_iou, 0.5, 1e-9);
}

TEST(Evaluate, MatchesAreCountedByTheTrueSpacesKind) {
  // The two-room building (per storey a room, a staircase, a corridor; two storeys) with the
  // staircases left out of the prediction: rooms and corridors matched, staircases not.
  const Building t = test::TwoRoomBuilding();
  Building p = t;
  for (auto& s : p.storeys) {
    std::vector<Space> keep;
    for (const auto& sp : s.spaces)
      if (sp.kind != SpaceKind::kStairs) keep.push_back(sp);
    s.spaces = keep;
  }
  const EvalResult r = Evaluate(t, p);
  auto at = [](const std::array<int, kSpaceKindCount>& a, SpaceKind k) { return a[size_t(k)]; };
  EXPECT_EQ(at(r.spaces.true_by_kind, SpaceKind::kRoom), 2);
  EXPECT_EQ(at(r.spaces.matched_by_kind, SpaceKind::kRoom), 2);
  EXPECT_EQ(at(r.spaces.true_by_kind, SpaceKind::kStairs), 2);
  EXPECT_EQ(at(r.spaces.matched_by_kind, SpaceKind::kStairs), 0);
  EXPECT_EQ(at(r.spaces.matched_by_kind, SpaceKind::kCorridor), 2);
  const nlohmann::json k = nlohmann::json::parse(EvalResultToJson(r))["spaces"]["by_kind"];
  EXPECT_EQ(k, nlohmann::json::parse(R"({"corridor": {"matched": 2, "true": 2}, "room": {"matched": 2, "true": 2},
                                         "stairs": {"matched": 0, "true": 2}})"))
      << k.dump();
}

TEST(Evaluate, MissedSpacesAreToldApartByHowTheyWereMissed) {
  // Per storey: r1 and r2 merged into one space, the corridor split in two halves.
  const Building t = test::TwoRoomBuilding();
  Building p = t;
  for (auto& s : p.storeys) {
    s.spaces.clear();
    s.spaces.push_back({"m", SpaceKind::kRoom, {test::Rect(0, 0, 10, 4.9), {}}, "", "", -1, {}, {}});
    s.spaces.push_back({"c1", SpaceKind::kCorridor, {test::Rect(0, 5.1, 4.9, 8), {}}, "", "", -1, {}, {}});
    s.spaces.push_back({"c2", SpaceKind::kCorridor, {test::Rect(5.1, 5.1, 10, 8), {}}, "", "", -1, {}, {}});
  }
  EvalResult r = Evaluate(t, p);
  EXPECT_EQ(r.spaces.matched, 0);
  EXPECT_EQ(r.spaces.missed_merged, 4);
  EXPECT_EQ(r.spaces.missed_split, 2);
  EXPECT_EQ(r.spaces.missed_poor + r.spaces.missed_absent, 0);
  // A room 40 % off its place overlaps poorly; a storey without spaces misses all of them.
  for (auto& s : p.storeys) {
    s.spaces.clear();
    s.spaces.push_back({"r1", SpaceKind::kRoom, {test::Rect(0, 0, 4.9, 4.9), {}}, "", "", -1, {}, {}});
    s.spaces.push_back({"r2", SpaceKind::kStairs, {test::Rect(7.1, 0, 12, 4.9), {}}, "", "", -1, {}, {}});
  }
  p.storeys.pop_back();
  r = Evaluate(t, p);
  EXPECT_EQ(r.spaces.matched, 1);
  EXPECT_EQ(r.spaces.missed_poor, 1);
  EXPECT_EQ(r.spaces.missed_absent, 1 + 3);
  EXPECT_EQ(r.spaces.missed_merged + r.spaces.missed_split, 0);
}

TEST(Evaluate, EmptyAndGarbageScoreZeroWithoutCrashing) {
  const Building t = test::TwoRoomBuilding();
  Building empty;
  EvalResult r = Evaluate(t, empty);
  EXPECT_EQ(r.spaces.recall, 0.0);
  EXPECT_EQ(r.spaces.mean_iou, 0.0);
  EXPECT_EQ(r.spaces.precision, 0.0);
  EXPECT_NEAR(r.boundary_rms_m, 2.0, 1e-9) << "every sample at the cap";
  EXPECT_TRUE(std::isnan(r.centroid_error_m));
  Building garbage = t;
  for (auto& s : garbage.storeys) {
    for (auto& sp : s.spaces) sp.polygon.outer = {{0, 0}, {5, 5}, {5, 0}, {0, 5}};  // bow ties
    s.spaces.push_back({"nan", SpaceKind::kRoom, {{{std::nan(""), 0}, {1, 0}, {1, 1}}, {}}, "", "", -1, {}, {}});
    s.spaces.push_back({"tiny", SpaceKind::kRoom, {{{0, 0}, {1e-9, 0}, {0, 1e-9}}, {}}, "", "", -1, {}, {}});
  }
  Report report;
  r = Evaluate(t, garbage, {}, &report);
  EXPECT_EQ(r.spaces.matched, 0);
  EXPECT_EQ(r.spaces.recall, 0.0);
  EXPECT_GE(report.Count(Code::kEvalInvalidPrediction), 1u);
}

TEST(Evaluate, StoreyHeightAndRefs) {
  const Building t = test::TwoRoomBuilding();
  Building p = t;
  p.storeys[0].height_m = 3.2;
  p.storeys[0].spaces[0].ref = "0.02";
  const EvalResult r = Evaluate(t, p);
  EXPECT_NEAR(r.storey_height_error_m, 0.2, 1e-12);
  ASSERT_FALSE(t.storeys[0].stairs.empty());
  EXPECT_NEAR(r.storey_height_error_stairs_m, 0.2, 1e-12);
  Building flat = t;
  flat.storeys[0].stairs.clear();
  EXPECT_TRUE(std::isnan(Evaluate(flat, p).storey_height_error_stairs_m));  // no stairs drawn
  EXPECT_NEAR(r.spaces.ref_accuracy, 0.5, 1e-12);  // one of the two refs is wrong
  EXPECT_EQ(r.spaces.pred_with_ref, 2);
  EXPECT_NEAR(r.spaces.ref_precision, 0.5, 1e-12);  // ... and so one of the two given
  // The wrong one left out instead: as many right, none given wrong.
  Building unread = p;
  unread.storeys[0].spaces[0].ref.clear();
  const EvalResult u = Evaluate(t, unread);
  EXPECT_NEAR(u.spaces.ref_accuracy, 0.5, 1e-12);
  EXPECT_EQ(u.spaces.pred_with_ref, 1);
  EXPECT_NEAR(u.spaces.ref_precision, 1.0, 1e-12);
  EXPECT_TRUE(std::isnan(r.spaces.shown_ref_accuracy));  // which refs the input shows: not given
  // Only the upper storey's room number is shown (printed on its plan): the misread one below
  // does not count against the shown-ref accuracy.
  ASSERT_GE(t.storeys.size(), 2u);
  EvalOptions shown;
  shown.refs_shown = {t.storeys[1].spaces[0].id};
  const EvalResult s = Evaluate(t, p, shown);
  EXPECT_EQ(s.spaces.true_with_shown_ref, 1);
  EXPECT_NEAR(s.spaces.shown_ref_accuracy, 1.0, 1e-12);
  EXPECT_NEAR(s.spaces.ref_accuracy, 0.5, 1e-12);
  shown.refs_shown = {t.storeys[0].spaces[0].id};
  EXPECT_NEAR(Evaluate(t, p, shown).spaces.shown_ref_accuracy, 0.0, 1e-12);
}

TEST(Evaluate, YouAreHereMarkerIsScored) {
  Building t = test::TwoRoomBuilding();
  t.storeys[0].viewpoint = Viewpoint{Vec2(2, 3), 350};
  Building p = t;
  p.storeys[0].viewpoint = Viewpoint{Vec2(2, 4.5), 10};
  const EvalResult r = Evaluate(t, p);
  EXPECT_EQ(r.viewpoints_true, 1);
  EXPECT_EQ(r.viewpoints_found, 1);
  EXPECT_NEAR(r.viewpoint_error_m, 1.5, 1e-6);
  EXPECT_NEAR(r.viewpoint_facing_error_deg, 20.0, 1e-6);  // across north
  p.storeys[0].viewpoint.reset();
  const EvalResult none = Evaluate(t, p);
  EXPECT_EQ(none.viewpoints_found, 0);
  EXPECT_TRUE(std::isnan(none.viewpoint_error_m));
}

TEST(Evaluate, FramesMeetThroughWgs84) {
  // The same building described from another origin 30 m away must still score perfectly.
  const Building t = test::TwoRoomBuilding();
  Building p = t;
  const Vec2 ll = t.georeference->Wgs84FromLocal(Vec2(30, -20));
  p.georeference = Georeference::FromOrigin(ll.y(), ll.x(), 250);
  auto conv = [&](Ring& r) {
    for (auto& v : r) v = p.georeference->LocalFromWgs84(t.georeference->Wgs84FromLocal(v));
  };
  conv(p.footprint.outer);
  for (auto& s : p.storeys) {
    for (auto& sp : s.spaces) conv(sp.polygon.outer);
    for (auto& o : s.openings) o.centre = p.georeference->LocalFromWgs84(t.georeference->Wgs84FromLocal(o.centre));
  }
  const EvalResult r = Evaluate(t, p);
  EXPECT_NEAR(r.spaces.mean_iou, 1.0, 1e-6);
  EXPECT_LT(r.centroid_error_m, 0.002);
  EXPECT_LT(r.boundary_rms_m, 0.002);
}

}  // namespace
}  // namespace indoorkit
