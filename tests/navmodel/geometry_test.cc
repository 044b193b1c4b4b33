#include "indoorkit/navmodel/geometry.h"

#include <gtest/gtest.h>

namespace indoorkit {
namespace {

Ring Square(double x0, double y0, double s) { return {{x0, y0}, {x0 + s, y0}, {x0 + s, y0 + s}, {x0, y0 + s}}; }

TEST(Geometry, AreaAndCentroidWithHole) {
  Polygon p{Square(0, 0, 10), {}};
  Ring hole = Square(6, 6, 2);
  std::reverse(hole.begin(), hole.end());
  p.holes.push_back(hole);
  EXPECT_DOUBLE_EQ(Area(p), 96.0);
  const Vec2 c = Centroid(p);
  // (100*5 - 4*7) / 96 for both axes.
  EXPECT_NEAR(c.x(), (500.0 - 28.0) / 96.0, 1e-12);
  EXPECT_NEAR(c.y(), (500.0 - 28.0) / 96.0, 1e-12);
  EXPECT_TRUE(PointInPolygon({1, 1}, p));
  EXPECT_FALSE(PointInPolygon({7, 7}, p));
  EXPECT_FALSE(PointInPolygon({11, 1}, p));
}

TEST(Geometry, AreaFarFromOriginKeepsPrecision) {
  const Ring r = Square(500000.0, 5400000.0, 0.01);
  EXPECT_NEAR(SignedArea(r), 1e-4, 1e-10);
}

TEST(Geometry, SelfIntersection) {
  EXPECT_FALSE(RingSelfIntersects(Square(0, 0, 1)));
  const Ring bowtie = {{0, 0}, {1, 1}, {1, 0}, {0, 1}};
  EXPECT_TRUE(RingSelfIntersects(bowtie));
  const Ring spike = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 3}, {1, 1}, {0, 1}};
  EXPECT_TRUE(RingSelfIntersects(spike));
  // A ring touching itself at a vertex (two squares joined at a corner).
  const Ring touching = {{0, 0}, {1, 0}, {1, 1}, {2, 1}, {2, 2}, {1, 2}, {1, 1}, {0, 1}};
  EXPECT_TRUE(RingSelfIntersects(touching));
}

TEST(Geometry, CleaningRemovesDuplicatesAndCollinear) {
  const Ring r = {{0, 0}, {0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}, {0, 0}};
  EXPECT_EQ(RemoveDuplicateVertices(r).size(), 5u);
  EXPECT_EQ(RemoveCollinearVertices(r).size(), 4u);
}

TEST(Geometry, OrientFixesWinding) {
  Polygon p{Square(0, 0, 4), {Square(1, 1, 1)}};
  std::reverse(p.outer.begin(), p.outer.end());
  Orient(&p);
  EXPECT_GT(SignedArea(p.outer), 0);
  EXPECT_LT(SignedArea(p.holes[0]), 0);
}

TEST(Geometry, BooleanOps) {
  const Polygon a{Square(0, 0, 2), {}}, b{Square(1, 1, 2), {}};
  EXPECT_NEAR(IntersectionArea(a, b), 1.0, 1e-12);
  EXPECT_NEAR(IntersectionOverUnion(a, b), 1.0 / 7.0, 1e-12);
  EXPECT_NEAR(IntersectionOverUnion(a, a), 1.0, 1e-12);
  EXPECT_EQ(IntersectionArea(a, Polygon{Square(5, 5, 1), {}}), 0.0);
  const auto u = Union({a, b});
  ASSERT_EQ(u.size(), 1u);
  EXPECT_NEAR(Area(u[0]), 7.0, 1e-12);
}

TEST(Geometry, InteriorPointOfUShapeIsInside) {
  const Polygon u{{{0, 0}, {10, 0}, {10, 10}, {8, 10}, {8, 2}, {2, 2}, {2, 10}, {0, 10}}, {}};
  EXPECT_FALSE(PointInPolygon(Centroid(u), u));
  EXPECT_TRUE(PointInPolygon(InteriorPoint(u), u));
}

}  // namespace
}  // namespace indoorkit

namespace indoorkit {
namespace {

TEST(Geometry, SplitSelfIntersectionsCutsAFigureEightIntoTwoLoops) {
  const Ring eight{{0, 0}, {2, 2}, {2, 0}, {0, 2}};  // crosses at (1, 1)
  const auto loops = SplitSelfIntersections(eight);
  ASSERT_EQ(loops.size(), 2u);
  EXPECT_NEAR(std::abs(SignedArea(loops[0])) + std::abs(SignedArea(loops[1])), 2.0, 1e-12);
  for (const auto& l : loops) EXPECT_FALSE(RingSelfIntersects(l));
  const Ring square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const auto same = SplitSelfIntersections(square);
  ASSERT_EQ(same.size(), 1u);
  EXPECT_NEAR(SignedArea(same[0]), 1.0, 1e-12);
  // A spike through the base: the square survives as the largest loop.
  const Ring spike{{0, 0}, {4, 0}, {4, 4}, {0, 4}, {2, -1}};
  const auto parts = SplitSelfIntersections(spike);
  double best = 0;
  for (const auto& p : parts) {
    EXPECT_FALSE(RingSelfIntersects(p));
    best = std::max(best, std::abs(SignedArea(p)));
  }
  EXPECT_GT(best, 12.0);
}

}  // namespace
}  // namespace indoorkit
