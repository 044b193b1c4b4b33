#include "indoorkit/navmodel/osm.h"

#include <gtest/gtest.h>

#include <chrono>

#include "../test_util.h"
#include "indoorkit/navmodel/error.h"

namespace indoorkit {
namespace {

OsmData Read(const std::string& name, Report* report) { return ReadOsm(test::DataPath("osm/" + name), {}, report); }

TEST(Osm, ReadsAWayWithAllTags) {
  Report r;
  const OsmData d = Read("shell_l_shape.osm", &r);
  ASSERT_EQ(d.buildings.size(), 1u);
  const OsmBuilding& b = d.buildings[0];
  EXPECT_EQ(b.Key(), "way/10");
  EXPECT_EQ(b.tags.at("name"), "L & Co <Schule>");
  EXPECT_EQ(b.tags.at("building:levels"), "3");
  ASSERT_EQ(b.parts.size(), 1u);
  EXPECT_EQ(b.parts[0].outer.size(), 6u);
  EXPECT_GT(SignedArea(b.parts[0].outer), 0) << "outer ring must be counter-clockwise";
  // A 0.0004 x 0.0001 deg bar (29.79 x 11.12 m at 48 N) and a 0.00013 x 0.0002 deg arm.
  EXPECT_NEAR(b.AreaM2(), 29.79 * 11.12 + 9.68 * 22.24, 3.0);
  EXPECT_TRUE(r.empty());
}

TEST(Osm, AssemblesMultipolygonRingsWhateverTheRoles) {
  Report r;
  const OsmData d = Read("multipolygon_split_rings.osm", &r);
  ASSERT_EQ(d.buildings.size(), 1u);
  const OsmBuilding& b = d.buildings[0];
  EXPECT_EQ(b.Key(), "relation/30");
  ASSERT_EQ(b.parts.size(), 1u);
  EXPECT_EQ(b.parts[0].outer.size(), 4u);
  ASSERT_EQ(b.parts[0].holes.size(), 1u);
  EXPECT_LT(SignedArea(b.parts[0].holes[0]), 0) << "holes must be clockwise";
  EXPECT_EQ(r.Count(Code::kOsmRoleMismatch), 1u);
  EXPECT_EQ(r.Count(Code::kOsmMissingMember), 1u);
}

TEST(Osm, SurvivesMissingNodes) {
  Report r;
  const OsmData d = Read("broken_missing_node.osm", &r);
  ASSERT_EQ(d.buildings.size(), 1u);
  EXPECT_EQ(d.buildings[0].parts[0].outer.size(), 4u);
  EXPECT_EQ(r.Count(Code::kOsmMissingNode), 1u);
}

TEST(Osm, RepairsSmallGapsDropsLargeOnes) {
  Report r;
  const OsmData d = Read("broken_unclosed.osm", &r);
  ASSERT_EQ(d.buildings.size(), 1u);
  EXPECT_EQ(d.buildings[0].Key(), "way/10");
  EXPECT_EQ(r.Count(Code::kOsmRingRepaired), 1u);
  EXPECT_EQ(r.Count(Code::kOsmUnclosedRing), 1u);
  ASSERT_EQ(d.dropped_buildings.size(), 1u);
  EXPECT_EQ(d.dropped_buildings[0], "way/11");
}

TEST(Osm, DoesNotExpandEntities) {
  Report r;
  const auto t0 = std::chrono::steady_clock::now();
  OsmData d;
  try {
    d = Read("hostile_entities.osm", &r);
  } catch (const ParseError&) {
    return;  // refusing the document is fine too
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
  ASSERT_EQ(d.buildings.size(), 1u);
  const auto& tags = d.buildings[0].tags;
  EXPECT_LT(tags.at("name").size(), 1000u) << "entity was expanded";
  EXPECT_EQ(tags.count("note") ? tags.at("note").find_first_not_of(" \n") : std::string::npos, std::string::npos)
      << "external entity was loaded: " << tags.at("note");
}

TEST(Osm, RejectsWhatIsNotOsm) {
  EXPECT_THROW(Read("not_osm.xml", nullptr), ParseError);
  EXPECT_THROW(Read("truncated.osm", nullptr), ParseError);
  EXPECT_THROW(ReadOsmFromString("", "empty.osm"), ParseError);
  EXPECT_THROW(ReadOsmFromString("<osm version=\"0.5\"/>", "old.osm"), UnsupportedFormatError);
  EXPECT_THROW(ReadOsm("/nonexistent.osm"), IoError);
  try {
    Read("truncated.osm", nullptr);
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated.osm"), std::string::npos);
  }
}

TEST(Osm, NoBuildingsIsReported) {
  Report r;
  const OsmData d = Read("no_buildings.osm", &r);
  EXPECT_TRUE(d.buildings.empty());
  EXPECT_EQ(r.Count(Code::kOsmNoBuildings), 1u);
  EXPECT_THROW(SelectBuildingNear(d, 48, 9), InputError);
}

TEST(Osm, SelectsBuildings) {
  const OsmData d = Read("shell_l_shape.osm", nullptr);
  EXPECT_EQ(SelectBuildingById(d, "way/10").osm_id, 10);
  EXPECT_EQ(SelectBuildingById(d, "10").osm_id, 10);
  EXPECT_THROW(SelectBuildingById(d, "relation/10"), InputError);
  EXPECT_THROW(SelectBuildingById(d, "abc"), InputError);
  EXPECT_EQ(SelectBuildingNear(d, 48.00005, 9.0002).osm_id, 10);   // inside
  EXPECT_EQ(SelectBuildingNear(d, 47.99995, 9.0002).osm_id, 10);   // 5 m south of it
  try {
    SelectBuildingNear(d, 48.05, 9.0);  // 5.5 km north
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("way/10"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("m away"), std::string::npos);
  }
}

TEST(Osm, WriterRoundTripsThroughTheReader) {
  OsmDocument doc;
  doc.nodes = {{-1, 48.0, 9.0, {}}, {-2, 48.0, 9.001, {}}, {-3, 48.001, 9.001, {{"door", "yes"}}}};
  doc.ways = {{-10, {-1, -2, -3, -1}, {{"building", "yes"}, {"name", "A \"quoted\" & <odd>\tname"}}}};
  Report r;
  const OsmData d = ReadOsmFromString(OsmToXml(doc), "mem", {}, &r);
  ASSERT_EQ(d.buildings.size(), 1u);
  EXPECT_EQ(d.buildings[0].tags.at("name"), "A \"quoted\" & <odd>\tname");
  EXPECT_EQ(d.doors.size(), 1u);
}

}  // namespace
}  // namespace indoorkit
