#include "indoorkit/navmodel/solid.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace indoorkit {
namespace {

Shell Cube() { return ExtrudePolygon(Polygon{{{0, 0}, {2, 0}, {2, 1}, {0, 1}}, {}}, 0, 3); }

bool Has(const std::vector<SolidFinding>& f, SolidError e) {
  return std::any_of(f.begin(), f.end(), [&](const SolidFinding& x) { return x.code == e; });
}

TEST(Solid, ExtrudedPolygonIsValidAndOutward) {
  const Shell s = Cube();
  EXPECT_EQ(s.size(), 6u);
  EXPECT_TRUE(ValidateShell(s).empty());
  EXPECT_NEAR(ShellVolume(s), 6.0, 1e-12);
  EXPECT_NEAR(FaceArea(s[0]), 2.0, 1e-12);
  EXPECT_NEAR(FaceNormal(s[0]).z(), -1.0, 1e-12) << "floor points down";
  EXPECT_NEAR(FaceNormal(s[1]).z(), 1.0, 1e-12) << "ceiling points up";
  // A clockwise input is oriented first.
  const Shell cw = ExtrudePolygon(Polygon{{{0, 1}, {2, 1}, {2, 0}, {0, 0}}, {}}, 0, 3);
  EXPECT_TRUE(ValidateShell(cw).empty());
  EXPECT_GT(ShellVolume(cw), 0);
}

TEST(Solid, PolygonWithHoleGivesOneValidShell) {
  Polygon p{{{0, 0}, {10, 0}, {10, 10}, {0, 10}}, {{{4, 4}, {4, 6}, {6, 6}, {6, 4}}}};
  const Shell s = ExtrudePolygon(p, 1, 4);
  EXPECT_EQ(s.size(), 2u + 4u + 4u);
  EXPECT_TRUE(ValidateShell(s).empty());
  EXPECT_NEAR(ShellVolume(s), 96.0 * 3, 1e-9);
  EXPECT_NEAR(FaceArea(s[1]), 96.0, 1e-9);
}

TEST(Solid, FindsEachDefectWithVal3dityCodes) {
  Shell s = Cube();
  std::reverse(s[3].outer.begin(), s[3].outer.end());
  EXPECT_TRUE(Has(ValidateShell(s), SolidError::kPolygonWrongOrientation));

  s = Cube();
  s.pop_back();
  EXPECT_TRUE(Has(ValidateShell(s), SolidError::kShellNotClosed));

  s = Cube();
  s[1].outer[0].z() += 0.05;  // lifts one ceiling corner 5 cm
  EXPECT_TRUE(Has(ValidateShell(s), SolidError::kNonPlanarDistancePlane));
  s = Cube();
  s[1].outer[0].z() += 0.004;  // within the 1 cm tolerance, yet the shell opens there
  EXPECT_FALSE(Has(ValidateShell(s), SolidError::kNonPlanarDistancePlane));

  s = Cube();
  s[0].outer.insert(s[0].outer.begin() + 1, s[0].outer[1]);
  EXPECT_TRUE(Has(ValidateShell(s), SolidError::kConsecutivePointsSame));

  s = Cube();
  for (auto& f : s) std::reverse(f.outer.begin(), f.outer.end());
  EXPECT_TRUE(Has(ValidateShell(s), SolidError::kWrongOrientationShell));

  s = Cube();
  for (const auto& f : ExtrudePolygon(Polygon{{{5, 5}, {6, 5}, {6, 6}, {5, 6}}, {}}, 0, 1)) s.push_back(f);
  EXPECT_TRUE(Has(ValidateShell(s), SolidError::kMultipleConnectedComponents));

  s = Cube();
  s.push_back(s[2]);  // a wall twice: its edges now belong to three polygons
  EXPECT_TRUE(Has(ValidateShell(s), SolidError::kNonManifoldCase));

  Shell bowtie = Cube();
  std::swap(bowtie[1].outer[1], bowtie[1].outer[2]);
  EXPECT_TRUE(Has(ValidateShell(bowtie), SolidError::kRingSelfIntersection));

  const Shell cube = Cube();
  EXPECT_TRUE(Has(ValidateShell(Shell(cube.begin(), cube.begin() + 3)), SolidError::kTooFewPolygons));
}

}  // namespace
}  // namespace indoorkit
