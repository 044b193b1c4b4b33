// The world generator: deterministic, valid truth in every shape and style, realistic numbers.
#include "indoorkit/samples/generator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "../test_util.h"
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "indoorkit/navmodel/error.h"
#include "indoorkit/navmodel/io.h"
#include "indoorkit/navmodel/osm.h"
#include "indoorkit/navmodel/validate.h"

namespace indoorkit {
namespace {

samples::World Make(uint64_t seed, const std::string& shape = "", const std::string& style = "", bool photo = false) {
  samples::WorldOptions o;
  o.seed = seed;
  o.shape = shape;
  o.style = style;
  o.photo = photo;
  o.photo_megapixels = 0.5;
  return samples::GenerateWorld(o);
}

TEST(Generator, SameSeedSameBytes) {
  const auto a = Make(11, "", "", true), b = Make(11, "", "", true);
  EXPECT_EQ(BuildingToJson(a.building), BuildingToJson(b.building));
  EXPECT_EQ(a.sheet_png, b.sheet_png);
  EXPECT_EQ(a.photo_jpg, b.photo_jpg);
  EXPECT_EQ(a.osm_xml, b.osm_xml);
  EXPECT_EQ(a.metadata_json, b.metadata_json);
  const auto c = Make(12);
  EXPECT_NE(BuildingToJson(a.building), BuildingToJson(c.building));
}

TEST(Generator, SeedsCycleThroughTheStyles) {
  std::set<std::string> styles;
  for (uint64_t s = 1; s <= 4; ++s) styles.insert(Make(s).style);
  EXPECT_EQ(styles.size(), samples::PlanStyles().size());
}

class EveryShape : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryShape, TruthIsValidAndRealistic) {
  for (uint64_t seed : {3, 8}) {
    const auto w = Make(seed, GetParam());
    const Building& b = w.building;
    SCOPED_TRACE(GetParam() + " seed " + std::to_string(seed));
    Report r;
    ValidateBuilding(b, {}, &r);
    for (const auto& f : r.findings()) ADD_FAILURE() << CodeName(f.code) << " " << f.element << ": " << f.message;
    // Footprint extent 15..100 m.
    const Box2 box = Bounds(b.footprint);
    const double rot_free = std::max(box.max.x() - box.min.x(), box.max.y() - box.min.y());
    EXPECT_GE(rot_free, 15.0);
    EXPECT_LE(std::sqrt(Area(b.footprint)), 100.0);
    ASSERT_TRUE(b.georeference);
    EXPECT_EQ(b.attributes.at("generator:shape"), GetParam());
    const Storey& g = b.storeys[0];
    int exits = 0, doors = 0;
    for (const auto& o : g.openings) {
      exits += o.kind == OpeningKind::kExit;
      if (o.kind == OpeningKind::kDoor) {
        ++doors;
        EXPECT_GE(o.width_m, 0.8);
        EXPECT_LE(o.width_m, 1.2);
      }
    }
    EXPECT_GE(exits, 1);
    for (const auto& s : b.storeys) {
      EXPECT_GE(s.height_m, 2.6);
      EXPECT_LE(s.height_m, 4.5);
      // Every room has a door.
      for (const auto& sp : s.spaces) {
        if (sp.kind != SpaceKind::kRoom) continue;
        bool has_door = false;
        for (const auto& o : s.openings) has_door |= o.kind != OpeningKind::kWindow && (o.space_a == sp.id || o.space_b == sp.id);
        EXPECT_TRUE(has_door) << sp.id;
        EXPECT_FALSE(sp.ref.empty()) << sp.id;
        EXPECT_GE(Area(sp.polygon), 3.0) << sp.id;
      }
      for (const auto& st : s.stairs) EXPECT_NEAR(st.steps * st.riser_m, s.height_m, 1e-9);
    }
    if (b.storeys.size() > 1) {
      EXPECT_FALSE(b.storeys[0].stairs.empty());
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Shapes, EveryShape, ::testing::ValuesIn(samples::BuildingShapes()));

TEST(Generator, NeighbourhoodHoldsTheBuildingWithinDigitisingNoise) {
  for (uint64_t seed : {2, 5, 9}) {
    const auto w = Make(seed);
    Report r;
    const OsmData d = ReadOsmFromString(w.osm_xml, "world.osm", {}, &r);
    EXPECT_GE(d.buildings.size(), 5u) << "the building and its distractors";
    const OsmBuilding& b = SelectBuildingById(d, w.osm_building_key);
    const Georeference& g = *w.building.georeference;
    // Every digitised vertex lies within 1 m (+ a missed notch, at most 2 m) of the truth.
    for (const auto& v : b.parts[0].outer) {
      const Vec2 p = g.LocalFromWgs84(v);
      EXPECT_LT(DistanceToBoundary(p, w.building.footprint), 2.0 + 1e-6) << seed;
    }
    EXPECT_NEAR(b.AreaM2(), Area(w.building.footprint), 0.08 * Area(w.building.footprint));
    // The viewer stands in the plan storey, inside the building.
    const Storey& ps = w.building.storeys[size_t(w.plan_storey)];
    ASSERT_TRUE(ps.viewpoint);
    EXPECT_TRUE(PointInPolygon(ps.viewpoint->position, w.building.footprint));
  }
}

TEST(Generator, PhotoHasTheRequestedSizeAndItsHomography) {
  samples::WorldOptions o;
  o.seed = 4;
  o.photo_megapixels = 1.0;
  const auto w = samples::GenerateWorld(o);
  ASSERT_FALSE(w.photo_jpg.empty());
  EXPECT_EQ(w.photo_jpg[0], 0xFF);
  EXPECT_EQ(w.photo_jpg[1], 0xD8);
  EXPECT_NE(w.metadata_json.find("\"image_from_sheet\""), std::string::npos);
  EXPECT_NE(w.metadata_json.find("\"sheet_from_local\""), std::string::npos);
  EXPECT_NE(w.metadata_json.find("\"width\": 1155"), std::string::npos) << "4:3 at 1 MP";
}

TEST(Generator, StylesAreVisiblyDifferent) {
  // Mean colour of the sheet and of its top band, per style: every pair differs clearly.
  std::vector<cv::Scalar> means, bands;
  for (const auto& style : samples::PlanStyles()) {
    const auto w = Make(6, "rect", style);
    const cv::Mat img = cv::imdecode(w.sheet_png, cv::IMREAD_COLOR);
    ASSERT_FALSE(img.empty());
    means.push_back(cv::mean(img));
    bands.push_back(cv::mean(img(cv::Rect(0, 0, img.cols, img.rows / 12))));
  }
  for (size_t i = 0; i < means.size(); ++i)
    for (size_t j = i + 1; j < means.size(); ++j) {
      double d = 0;
      for (int c = 0; c < 3; ++c) d = std::max({d, std::abs(means[i][c] - means[j][c]), std::abs(bands[i][c] - bands[j][c])});
      EXPECT_GT(d, 12.0) << samples::PlanStyles()[i] << " vs " << samples::PlanStyles()[j];
    }
}

TEST(Generator, RejectsBadOptions) {
  samples::WorldOptions o;
  o.style = "comic";
  EXPECT_THROW(samples::GenerateWorld(o), CheckError);
  o = {};
  o.storeys = 2;
  o.plan_storey = 3;
  EXPECT_THROW(samples::GenerateWorld(o), CheckError);
}

TEST(Generator, ManySeedsAllValid) {
  for (uint64_t seed = 20; seed < 36; ++seed) {
    const auto w = Make(seed);
    Report r;
    EXPECT_EQ(ValidateBuilding(w.building, {}, &r), 0u) << "seed " << seed;
  }
}

// A staircase with its flights across a band of rooms takes the depth it needs, not the
// band's: 30 m deep blocks once made stair halls of 80 m2 (seeds 3, 8, 14, 23-26; 28 has
// its flights along a band 5.5 m deep, 34 m2).
TEST(Generator, StaircasesAreTheSizeOfAStaircase) {
  int stairs = 0;
  for (const uint64_t seed : {3, 8, 14, 23, 24, 25, 26, 28}) {
    const auto w = Make(seed);
    for (const auto& st : w.building.storeys)
      for (const auto& sp : st.spaces) {
        if (sp.kind != SpaceKind::kStairs) continue;
        ++stairs;
        EXPECT_LE(Area(sp.polygon), 40.0) << "seed " << seed << " " << sp.id;
        EXPECT_GE(Area(sp.polygon), 6.0) << "seed " << seed << " " << sp.id;
      }
  }
  EXPECT_GE(stairs, 8);
}

TEST(Generator, ALiftsCrossRunsCornerToCornerOfItsShaft) {
  // Seed 5's building is turned in the local frame: the cross drawn over its lift had run
  // across the shaft's box in that frame, not its corners, out through its walls.
  const auto w = Make(5);
  const nlohmann::json meta = nlohmann::json::parse(w.metadata_json);
  const auto& t = meta["sheet"]["sheet_from_local"];
  auto to_sheet = [&](const Vec2& p) {
    return cv::Point2d(t[0][0].get<double>() * p.x() + t[0][1].get<double>() * p.y() + t[0][2].get<double>(),
                       t[1][0].get<double>() * p.x() + t[1][1].get<double>() * p.y() + t[1][2].get<double>());
  };
  cv::Mat1b sheet = cv::imdecode(w.sheet_png, cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(sheet.empty());
  cv::erode(sheet, sheet, cv::Mat());  // within a pixel of the line
  int lifts = 0;
  for (const auto& st : w.building.storeys) {
    if (st.index != w.plan_storey) continue;
    for (const auto& sp : st.spaces) {
      if (sp.kind != SpaceKind::kElevator && sp.kind != SpaceKind::kShaft) continue;
      ASSERT_EQ(sp.polygon.outer.size(), 4u) << sp.id;
      ++lifts;
      for (int d = 0; d < 2; ++d)
        for (const double f : {0.3, 0.4, 0.6, 0.7}) {
          const Vec2 p = sp.polygon.outer[size_t(d)] + (sp.polygon.outer[size_t(d + 2)] - sp.polygon.outer[size_t(d)]) * f;
          const cv::Point2d q = to_sheet(p);
          EXPECT_LT(sheet(int(std::lround(q.y)), int(std::lround(q.x))), 128) << sp.id << " diagonal " << d << " at " << f;
        }
    }
  }
  EXPECT_GT(lifts, 0);
}

}  // namespace
}  // namespace indoorkit
