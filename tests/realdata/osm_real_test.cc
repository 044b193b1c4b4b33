// The real OSM files in ../shared/data (this binary reports "skipped" where they are absent).
#include <gtest/gtest.h>

#include "../test_util.h"
#include "indoorkit/navmodel/osm.h"

namespace indoorkit {
namespace {

// The real files in ../shared (skipped with a reason where they are absent).
TEST(OsmRealData, BavariaExtract) {
  Report r;
  const OsmData d = ReadOsm(test::SharedPath("data/osm/bavaria_osmnx_extract.osm"), {}, &r);
  EXPECT_EQ(d.buildings.size() + d.dropped_buildings.size(), 34u);
  EXPECT_EQ(d.buildings.size(), 31u);
  // relation/318560 names four ways not in the extract; way/275490779 has one node;
  // way/514007867 is a 0.01 m2 sliver. All are reported, none silently lost.
  EXPECT_EQ(r.Count(Code::kOsmMissingMember), 4u);
  EXPECT_EQ(r.Count(Code::kOsmDegenerateRing), 3u);
  for (const auto& b : d.buildings) {
    EXPECT_GT(b.AreaM2(), 5.0) << b.Key();
    EXPECT_LT(b.AreaM2(), 5000.0) << b.Key();
    EXPECT_TRUE(b.tags.count("building"));
  }
  const OsmBuilding& levels = SelectBuildingById(d, "way/275490754");
  EXPECT_EQ(levels.tags.at("building:levels"), "2");
}

TEST(OsmRealData, HeidelbergIndoorOsm) {
  Report r;
  const OsmData d = ReadOsm(test::SharedPath("data/osm/heidelberg_1floor_indoorosm.osm"), {}, &r);
  ASSERT_EQ(d.buildings.size(), 1u);
  EXPECT_EQ(d.buildings[0].origin, "indoor-outline");
  EXPECT_EQ(r.Count(Code::kOsmIndoorOutlineUsed), 1u);
  EXPECT_EQ(d.indoor_parts.size(), 30u);
  EXPECT_EQ(d.doors.size(), 31u);
  int rooms = 0;
  for (const auto& p : d.indoor_parts) rooms += p.kind == "room";
  EXPECT_EQ(rooms, 25);
  EXPECT_NEAR(d.buildings[0].AreaM2(), 856.4, 1.0);
}

}  // namespace
}  // namespace indoorkit
