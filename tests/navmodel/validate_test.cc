#include "indoorkit/navmodel/validate.h"

#include <gtest/gtest.h>

#include "model_fixtures.h"

namespace indoorkit {
namespace {

Report Validate(const Building& b) {
  Report r;
  ValidateBuilding(b, {}, &r);
  return r;
}

TEST(Validate, CleanModelHasNoFindings) {
  const Report r = Validate(test::TwoRoomBuilding());
  for (const auto& f : r.findings()) ADD_FAILURE() << CodeName(f.code) << " " << f.element << " " << f.message;
}

// One degenerate case per test, each with its stable code (val3dity style).
TEST(Validate, SelfIntersectingRing) {
  Building b = test::TwoRoomBuilding();
  b.storeys[0].spaces[0].polygon.outer = {{0, 0}, {4, 4}, {4, 0}, {0, 4}};
  EXPECT_EQ(Validate(b).Count(Code::kRingSelfIntersection), 1u);
}

TEST(Validate, ClockwiseOuterRing) {
  Building b = test::TwoRoomBuilding();
  auto& r = b.storeys[0].spaces[0].polygon.outer;
  std::reverse(r.begin(), r.end());
  EXPECT_EQ(Validate(b).Count(Code::kOuterRingClockwise), 1u);
}

TEST(Validate, HoleProblems) {
  Building b = test::TwoRoomBuilding();
  b.storeys[0].spaces[0].polygon.holes.push_back({{1, 1}, {1, 2}, {2, 2}, {2, 1}});
  EXPECT_TRUE(Validate(b).findings().empty());
  b.storeys[0].spaces[0].polygon.holes[0] = {{1, 1}, {2, 1}, {2, 2}, {1, 2}};
  EXPECT_EQ(Validate(b).Count(Code::kHoleCounterClockwise), 1u);
  b.storeys[0].spaces[0].polygon.holes[0] = {{6, 1}, {6, 2}, {7, 2}, {7, 1}};
  EXPECT_EQ(Validate(b).Count(Code::kHoleOutsideOuter), 1u);
  b.storeys[0].spaces[0].polygon.holes[0] = {{-1, 1}, {-1, 2}, {2, 2}, {2, 1}};
  EXPECT_EQ(Validate(b).Count(Code::kRingsIntersect), 1u);
}

TEST(Validate, DuplicateAndTooFewPoints) {
  Building b = test::TwoRoomBuilding();
  auto& r = b.storeys[0].spaces[0].polygon.outer;
  r.insert(r.begin() + 1, r[1]);
  EXPECT_EQ(Validate(b).Count(Code::kRingDuplicatePoints), 1u);
  r = {{0, 0}, {1, 0}};
  EXPECT_EQ(Validate(b).Count(Code::kRingTooFewPoints), 1u);
}

TEST(Validate, OverlappingSpaces) {
  Building b = test::TwoRoomBuilding();
  b.storeys[0].spaces[1].polygon.outer = test::Rect(4, 0, 10, 4.9);
  const Report r = Validate(b);
  EXPECT_EQ(r.Count(Code::kSpacesOverlap), 1u);
}

TEST(Validate, SpaceOutsideFootprint) {
  Building b = test::TwoRoomBuilding();
  b.storeys[0].spaces[0].polygon.outer = test::Rect(-2, 0, 4.9, 4.9);
  EXPECT_EQ(Validate(b).Count(Code::kSpaceOutsideFootprint), 1u);
}

TEST(Validate, OpeningsOffTheirWall) {
  Building b = test::TwoRoomBuilding();
  b.storeys[0].openings[0].centre = {2.5, 6.0};
  EXPECT_EQ(Validate(b).Count(Code::kOpeningOffWall), 1u);
  b = test::TwoRoomBuilding();
  b.storeys[0].openings[0].centre = {0.2, 5.0};
  EXPECT_EQ(Validate(b).Count(Code::kOpeningWiderThanWall), 1u);
  b = test::TwoRoomBuilding();
  b.storeys[0].openings[0].wall = "nope";
  EXPECT_EQ(Validate(b).Count(Code::kOpeningUnknownWall), 1u);
  b = test::TwoRoomBuilding();
  b.storeys[0].openings[0].space_b = "nope";
  EXPECT_EQ(Validate(b).Count(Code::kOpeningUnknownSpace), 1u);
  b = test::TwoRoomBuilding();
  b.storeys[0].openings[0].width_m = 0;
  EXPECT_EQ(Validate(b).Count(Code::kOpeningBadSize), 1u);
}

TEST(Validate, IdsAndReferences) {
  Building b = test::TwoRoomBuilding();
  b.storeys[0].spaces[1].id = b.storeys[0].spaces[0].id;
  EXPECT_GE(Validate(b).Count(Code::kDuplicateId), 1u);
  b = test::TwoRoomBuilding();
  b.storeys[0].walls[0].left_space = "ghost";
  EXPECT_EQ(Validate(b).Count(Code::kDanglingReference), 1u);
}

TEST(Validate, StairsAndStoreys) {
  Building b = test::TwoRoomBuilding();
  b.storeys[0].stairs[0].steps = 17;
  EXPECT_EQ(Validate(b).Count(Code::kStairHeightMismatch), 1u);
  b = test::TwoRoomBuilding();
  b.storeys[0].stairs[0].space = "L0.r1";
  EXPECT_EQ(Validate(b).Count(Code::kStairSpaceNotStairs), 1u);
  b = test::TwoRoomBuilding();
  b.storeys[0].stairs[0].to_storey = 5;
  EXPECT_EQ(Validate(b).Count(Code::kStairBadStoreys), 1u);
  b = test::TwoRoomBuilding();
  b.storeys[1].elevation_m = 2.0;
  EXPECT_EQ(Validate(b).Count(Code::kStoreysOverlap), 1u);
  b.storeys[1].index = 0;
  EXPECT_EQ(Validate(b).Count(Code::kStoreyDuplicateIndex), 1u);
  b = test::TwoRoomBuilding();
  b.storeys[1].height_m = 0;
  EXPECT_EQ(Validate(b).Count(Code::kStoreyBadHeight), 1u);
}

}  // namespace
}  // namespace indoorkit
