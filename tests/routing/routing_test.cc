// The walkable network and routing: scenarios drawn as ASCII plans with the expected path,
// a property test that no edge of a generated building crosses a wall, step-free routing,
// and agreement with networkx (GraphML) and pgRouting (a real PostgreSQL server).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "../test_util.h"
#include "ascii_plan.h"
#include "indoorkit/export/export.h"
#include "indoorkit/navmodel/graph.h"
#include "indoorkit/navmodel/error.h"
#include "indoorkit/navmodel/io.h"
#include "indoorkit/navmodel/osm.h"
#include "indoorkit/samples/generator.h"
#include "indoorkit/samples/grid.h"

namespace indoorkit {
namespace {

// The spaces a route passes, by ref (or kind), without repeats; "exit" at an exit.
std::vector<std::string> Visits(const Building& b, const NavGraph& g, const RouteResult& r) {
  std::vector<std::string> out;
  for (int n : r.nodes) {
    std::string v;
    const NavNode& node = g.nodes[n];
    if (node.space.empty()) {
      if (!node.exit || n != r.nodes.back()) continue;
      v = "exit";
    } else {
      for (const auto& st : b.storeys)
        if (const Space* s = st.FindSpace(node.space)) v = s->ref.empty() ? SpaceKindName(s->kind) : s->ref;
      v += "@" + std::to_string(node.storey);
    }
    if (out.empty() || out.back() != v) out.push_back(v);
  }
  return out;
}

RouteResult RouteRefs(const Building& b, const NavGraph& g, const std::string& from, const std::string& to,
                      bool step_free = false) {
  auto node_of = [&](const std::string& ref) {
    for (const auto& st : b.storeys)
      for (const auto& s : st.spaces)
        if (s.ref == ref) return g.SpaceNode(s.id);
    return -1;
  };
  Router router(g);
  if (to == "exit") return router.RouteToNearest(node_of(from), g.Exits(), step_free);
  return router.Route(node_of(from), node_of(to), step_free);
}

using V = std::vector<std::string>;

TEST(RouteScenarios, NeverThroughAWall) {
  // A and B share a wall; the way is through the corridor.
  const Building b = test::AsciiBuilding({{
      "#########",
      "#A..#..B#",
      "#...#...#",
      "##d###d##",
      "#c......#",
      "#########",
  }});
  const NavGraph g = BuildNavGraph(b);
  const RouteResult r = RouteRefs(b, g, "A", "B");
  ASSERT_TRUE(r.found);
  EXPECT_EQ(Visits(b, g, r), (V{"A@0", "corridor@0", "B@0"}));
  EXPECT_GT(r.length_m, 5.0) << "longer than the straight line through the wall";
  EXPECT_LT(r.length_m, 12.0);
}

TEST(RouteScenarios, NearerDoorAndNearestExit) {
  // Two exits at the corridor's ends: each room leaves by the one nearer its door.
  const Building b = test::AsciiBuilding({{
      "###############",
      "#C....#......D#",
      "#.....#.......#",
      "##d#######d####",
      "e.c...........e",
      "###############",
  }});
  const NavGraph g = BuildNavGraph(b);
  RouteResult r = RouteRefs(b, g, "C", "exit");
  ASSERT_TRUE(r.found);
  EXPECT_EQ(Visits(b, g, r), (V{"C@0", "corridor@0", "exit"}));
  EXPECT_LT(g.nodes[r.nodes.back()].position.x(), 2.0) << "the west exit is nearer to C";
  r = RouteRefs(b, g, "D", "exit");
  ASSERT_TRUE(r.found);
  EXPECT_GT(g.nodes[r.nodes.back()].position.x(), 12.0) << "the east exit is nearer to D";
}

TEST(RouteScenarios, RoundTheCornerOfAnLShapedRoom) {
  const Building b = test::AsciiBuilding({{
      "#######",
      "#E....#",
      "#.....#",
      "#..####",
      "#..#",
      "#..#",
      "##d#",
      "#c.e",
      "####",
  }});
  const NavGraph g = BuildNavGraph(b);
  const RouteResult r = RouteRefs(b, g, "E", "exit");
  ASSERT_TRUE(r.found);
  EXPECT_EQ(Visits(b, g, r), (V{"E@0", "corridor@0", "exit"}));
  // Every edge inside E stays inside E.
  const Space* e = b.storeys[0].FindSpace(g.nodes[r.nodes[0]].space);
  for (int ei : r.edges) {
    if (g.edges[ei].space != e->id) continue;
    EXPECT_TRUE(SegmentInsidePolygon(g.nodes[g.edges[ei].a].position.head<2>(), g.nodes[g.edges[ei].b].position.head<2>(), e->polygon));
  }
}

TEST(RouteScenarios, StairsOrLiftBetweenLevels) {
  // Two levels; stairs at the west end, a lift at the east end.
  const std::vector<std::vector<std::string>> levels = {
      {
          "##############",
          "#s.#A.....#.l#",
          "#..#......#..#",
          "##d###d#####d#",
          "e.c..........#",
          "##############",
      },
      {
          "##############",
          "#s.#B.....#.l#",
          "#..#......#..#",
          "##d###d#####d#",
          "#.c..........#",
          "##############",
      }};
  const Building b = test::AsciiBuilding(levels);
  const NavGraph g = BuildNavGraph(b);
  RouteResult r = RouteRefs(b, g, "A", "B");
  ASSERT_TRUE(r.found);
  EXPECT_EQ(Visits(b, g, r), (V{"A@0", "corridor@0", "stairs@0", "stairs@1", "corridor@1", "B@1"}));
  bool stairs = false;
  for (int e : r.edges) stairs = stairs || g.edges[e].stairs;
  EXPECT_TRUE(stairs);
  // Step-free: the lift.
  r = RouteRefs(b, g, "A", "B", true);
  ASSERT_TRUE(r.found);
  EXPECT_EQ(Visits(b, g, r), (V{"A@0", "corridor@0", "elevator@0", "elevator@1", "corridor@1", "B@1"}));
  for (int e : r.edges) EXPECT_FALSE(g.edges[e].stairs);
  // From level 1 to the exit, and the instructions say how.
  r = RouteRefs(b, g, "B", "exit");
  ASSERT_TRUE(r.found);
  const auto steps = DescribeRoute(b, g, r);
  std::string all;
  for (const auto& s : steps) all += s + "\n";
  EXPECT_NE(all.find("leave B by the door"), std::string::npos) << all;
  EXPECT_NE(all.find("take the stairs down to level 0"), std::string::npos) << all;
  EXPECT_NE(all.find("exit the building"), std::string::npos) << all;
}

TEST(RouteScenarios, NoLiftMeansNoStepFreeRoute) {
  const Building b = test::AsciiBuilding({{
                                              "#######",
                                              "#s.#A.#",
                                              "##d##d#",
                                              "e.c...#",
                                              "#######",
                                          },
                                          {
                                              "#######",
                                              "#s.#B.#",
                                              "##d##d#",
                                              "#.c...#",
                                              "#######",
                                          }});
  const NavGraph g = BuildNavGraph(b);
  EXPECT_TRUE(RouteRefs(b, g, "A", "B").found);
  EXPECT_FALSE(RouteRefs(b, g, "A", "B", true).found) << "stairs only: no step-free route";
  EXPECT_TRUE(RouteRefs(b, g, "A", "exit", true).found);
}

TEST(RouteScenarios, NarrowDoorIsNotStepFreeAndARoomWithoutDoorIsReported) {
  const Building b = test::AsciiBuilding({{
      "##########",
      "#F.#G.#H.#",
      "##n##d####",
      "e.c......#",
      "##########",
  }});
  Report report;
  const NavGraph g = BuildNavGraph(b, {}, &report);
  EXPECT_TRUE(RouteRefs(b, g, "F", "exit").found);
  EXPECT_FALSE(RouteRefs(b, g, "F", "exit", true).found) << "0.7 m door";
  EXPECT_TRUE(RouteRefs(b, g, "G", "exit", true).found);
  EXPECT_FALSE(RouteRefs(b, g, "H", "exit").found);
  EXPECT_EQ(report.Count(Code::kGraphSpaceUnreachable), 1u) << "H has no door";
}

// ---------------------------------------------------------------- property: walls

// Does segment pq cross wall w (its centre line widened by its thickness) anywhere but
// through one of the wall's openings?
bool CrossesWall(const Vec2& p, const Vec2& q, const Wall& w, const Storey& st) {
  const Vec2 d = w.end - w.start;
  const double len = d.norm();
  if (len < 1e-6) return false;
  const Vec2 u = d / len, n(-u.y(), u.x());
  const double half = w.thickness_m / 2 - 1e-6;
  // Clip pq to the wall's slab |(x - start).n| < half, then test the along-wall interval.
  double t0 = 0, t1 = 1;
  const double a = (p - w.start).dot(n), b = (q - w.start).dot(n);
  if (std::abs(b - a) < 1e-12) {
    if (std::abs(a) >= half) return false;
  } else {
    double ta = (-half - a) / (b - a), tb = (half - a) / (b - a);
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 >= t1) return false;
  }
  for (int k = 0; k <= 20; ++k) {
    const Vec2 x = p + (q - p) * (t0 + (t1 - t0) * k / 20.0);
    const double s = (x - w.start).dot(u);
    if (s <= 1e-6 || s >= len - 1e-6) continue;
    bool in_opening = false;
    for (const auto& o : st.openings)
      if (o.wall == w.id && o.kind != OpeningKind::kWindow &&
          std::abs((x - o.centre).dot(u)) <= o.width_m / 2 + 1e-6)
        in_opening = true;
    if (!in_opening) return true;
  }
  return false;
}

TEST(RouteProperty, NoEdgeOfAGeneratedBuildingCrossesAWall) {
  std::vector<Building> buildings;
  for (uint64_t seed : {21, 22, 23, 24, 25, 26, 27, 28}) {
    samples::WorldOptions o;
    o.seed = seed;
    o.photo = false;
    o.storeys = 1 + static_cast<int>(seed % 3);
    buildings.push_back(samples::GenerateWorld(o).building);
  }
  buildings.push_back(samples::GridBuilding(2, 30));
  size_t checked = 0;
  for (const Building& b : buildings) {
    Report report;
    const NavGraph g = BuildNavGraph(b, {}, &report);
    EXPECT_EQ(report.Count(Code::kGraphSpaceUnreachable), 0u) << b.id;
    EXPECT_EQ(report.Count(Code::kGraphDoorUnplaced), 0u) << b.id;
    for (const auto& e : g.edges) {
      const NavNode& na = g.nodes[e.a];
      const NavNode& nb = g.nodes[e.b];
      if (na.storey != nb.storey) continue;  // stairs and lifts
      const Storey* st = b.FindStorey(na.storey);
      for (const auto& w : st->walls) {
        ++checked;
        ASSERT_FALSE(CrossesWall(na.position.head<2>(), nb.position.head<2>(), w, *st))
            << b.id << ": edge " << na.id << " - " << nb.id << " crosses wall " << w.id;
      }
      if (!e.space.empty()) {
        const Space* sp = st->FindSpace(e.space);
        ASSERT_NE(sp, nullptr);
        EXPECT_TRUE(SegmentInsidePolygon(na.position.head<2>(), nb.position.head<2>(), sp->polygon))
            << b.id << ": " << na.id << " - " << nb.id;
      }
    }
    // Every room reaches an exit.
    Router router(g);
    const auto tree = router.NearestTree(g.Exits());
    for (const auto& st : b.storeys)
      for (const auto& sp : st.spaces)
        if (sp.kind != SpaceKind::kShaft) {
          EXPECT_TRUE(std::isfinite(tree.dist[g.SpaceNode(sp.id)])) << b.id << " " << sp.id;
        }
  }
  EXPECT_GT(checked, 100000u);
}

TEST(Routing, AStarEqualsDijkstraAndIsDeterministic) {
  const Building b = samples::GridBuilding(3, 40);
  const NavGraph g = BuildNavGraph(b);
  Router router(g);
  std::mt19937 rng(5);
  std::uniform_int_distribution<size_t> pick(0, g.nodes.size() - 1);
  for (int i = 0; i < 200; ++i) {
    const int a = static_cast<int>(pick(rng)), c = static_cast<int>(pick(rng));
    const RouteResult astar = router.Route(a, c);
    const RouteResult dijkstra = router.RouteToNearest(a, {c});
    ASSERT_EQ(astar.found, dijkstra.found);
    EXPECT_NEAR(astar.length_m, dijkstra.length_m, 1e-9);
  }
  const NavGraph again = BuildNavGraph(b);
  ASSERT_EQ(again.nodes.size(), g.nodes.size());
  for (size_t i = 0; i < g.nodes.size(); ++i) EXPECT_EQ(again.nodes[i].id, g.nodes[i].id);
}

// ---------------------------------------------------------------- real tools

std::vector<std::pair<int, int>> Pairs(const NavGraph& g, int n, uint32_t seed) {
  std::vector<int> anchors;
  for (size_t i = 0; i < g.nodes.size(); ++i)
    if (g.nodes[i].kind == NodeKind::kAnchor) anchors.push_back(static_cast<int>(i));
  std::mt19937 rng(seed);
  std::uniform_int_distribution<size_t> pick(0, anchors.size() - 1);
  std::vector<std::pair<int, int>> out;
  for (int i = 0; i < n; ++i) out.push_back({anchors[pick(rng)], anchors[pick(rng)]});
  return out;
}

// The other tool's shortest lengths, one line per pair (`none` where it found no path),
// against ours within 1 mm; returns how many pairs had a path.
size_t CompareWithTool(const NavGraph& g, const std::vector<std::pair<int, int>>& pairs, const std::string& out,
                       const std::string& none) {
  std::istringstream lines(out);
  Router router(g);
  size_t compared = 0;
  for (auto [a, c] : pairs) {
    std::string v;
    if (!std::getline(lines, v)) {
      ADD_FAILURE() << "the tool answered fewer pairs than asked:\n" << out;
      break;
    }
    const RouteResult ours = router.Route(a, c);
    if (v == none) {
      EXPECT_FALSE(ours.found);
      continue;
    }
    EXPECT_TRUE(ours.found);
    EXPECT_NEAR(ours.length_m, std::stod(v), 1e-3) << g.nodes[a].id << " -> " << g.nodes[c].id;
    ++compared;
  }
  return compared;
}

TEST(RoutingTools, NetworkxAgreesWithinAMillimetre) {
  if (test::Run("/usr/bin/python3 -c 'import networkx'").exit_code != 0)
    GTEST_SKIP() << "python3-networkx is not installed; scripts/setup-deps.sh installs it";
  samples::WorldOptions o;
  o.seed = 31;
  o.storeys = 3;
  o.photo = false;
  const Building b = samples::GenerateWorld(o).building;
  const NavGraph g = BuildNavGraph(b);
  test::TempDir dir;
  ExportBuilding(b, "graphml", dir / "g.graphml");
  const auto pairs = Pairs(g, 60, 7);
  {
    std::ofstream q(dir / "pairs.txt");
    for (auto [a, c] : pairs) q << g.nodes[a].id << "\t" << g.nodes[c].id << "\n";
  }
  std::ofstream(dir / "nx.py") << "import sys, networkx as nx\n"
                                   "g = nx.read_graphml(sys.argv[1])\n"
                                   "for line in open(sys.argv[2]):\n"
                                   "    a, b = line.rstrip('\\n').split('\\t')\n"
                                   "    try:\n"
                                   "        print('%.6f' % nx.dijkstra_path_length(g, a, b, weight='length_m'))\n"
                                   "    except nx.NetworkXNoPath:\n"
                                   "        print('none')\n";
  const auto r = test::Run("/usr/bin/python3 " + (dir / "nx.py") + " " + (dir / "g.graphml") + " " + (dir / "pairs.txt"));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_GT(CompareWithTool(g, pairs, r.out, "none"), 50u);
}

TEST(RoutingTools, PgRoutingAgreesWithinAMillimetre) {
  const std::string harness = test::SourcePath("tests/routing/pg_harness.sh");
  test::TempDir dir;
  const std::string pg = dir / "pg";
  const std::string port = std::to_string(20000 + ::getpid() % 20000);
  auto r = test::Run(harness + " start " + pg + " " + port);
  if (r.exit_code == 77) GTEST_SKIP() << r.out;
  ASSERT_EQ(r.exit_code, 0) << r.out;
  struct Stop {
    std::string cmd;
    ~Stop() { test::Run(cmd); }
  } stop{harness + " stop " + pg + " " + port};
  samples::WorldOptions o;
  o.seed = 32;
  o.storeys = 2;
  o.photo = false;
  const Building b = samples::GenerateWorld(o).building;
  const NavGraph g = BuildNavGraph(b);
  ExportBuilding(b, "pgrouting", dir / "g.sql");
  r = test::Run(harness + " psql " + pg + " " + port + " -f " + (dir / "g.sql"));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  // The table holds what the graph holds, in the model's projected CRS.
  r = test::Run(harness + " psql " + pg + " " + port +
                " -At -c \"SELECT count(*), min(ST_SRID(geom)) FROM indoorkit_edges\"");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(r.out, std::to_string(g.edges.size()) + "|" + std::to_string(b.georeference->epsg()) + "\n");
  const auto pairs = Pairs(g, 40, 9);
  std::string sql;
  for (auto [a, c] : pairs)
    sql += "SELECT coalesce((SELECT agg_cost FROM pgr_dijkstra('SELECT id, source, target, cost, reverse_cost FROM "
           "indoorkit_edges', " + std::to_string(a + 1) + ", " + std::to_string(c + 1) +
           ") WHERE edge = -1), " + (a == c ? "0" : "-1") + ");\n";
  std::ofstream(dir / "q.sql") << sql;
  r = test::Run(harness + " psql " + pg + " " + port + " -At -f " + (dir / "q.sql"));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_GT(CompareWithTool(g, pairs, r.out, "-1"), 30u);
}

TEST(RoutingTools, GraphExportsCarryTheGraph) {
  const Building b = samples::GridBuilding(2, 10);
  const NavGraph g = BuildNavGraph(b);
  test::TempDir dir;
  for (const char* f : {"graphml", "graph-geojson", "pgrouting", "osm-routing"}) ExportBuilding(b, f, dir / f);
  const std::string gj = ReadFileToString(dir / "graph-geojson");
  size_t lines = 0, points = 0;
  for (size_t p = 0; (p = gj.find("\"LineString\"", p)) != std::string::npos; ++p) ++lines;
  for (size_t p = 0; (p = gj.find("\"Point\"", p)) != std::string::npos; ++p) ++points;
  EXPECT_EQ(lines, g.edges.size());
  EXPECT_EQ(points, g.nodes.size());
  const OsmData osm = ReadOsm(dir / "osm-routing");
  EXPECT_EQ(osm.doors.size(), static_cast<size_t>(std::count_if(g.nodes.begin(), g.nodes.end(), [](const NavNode& n) { return n.kind == NodeKind::kDoor; })));
  const std::string o = ReadFileToString(dir / "osm-routing");
  EXPECT_NE(o.find("k=\"highway\" v=\"steps\""), std::string::npos);
  EXPECT_NE(o.find("k=\"level\" v=\"0;1\""), std::string::npos);
  // A model without doors has no graph to export.
  Building none = b;
  for (auto& st : none.storeys) st.openings.clear();
  EXPECT_THROW(ExportBuilding(none, "graphml", dir / "x.graphml"), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "x.graphml"));
}

}  // namespace
}  // namespace indoorkit

#include "indoorkit/plans/plan.h"

namespace indoorkit {
namespace {

// `indoorkit plan` keeps the escape routes drawn on the plan; evacuation routes computed on
// its model agree with most of them, and turning the drawn arrows round is detected.
TEST(PlanEscapeRoutes, ComputedEvacuationAgreesWithTheDrawnRoutes) {
  const std::string world = test::SourcePath("samples/worlds/din-E-12mp");
  const std::string bytes = ReadFileToString(world + "/photo.jpg");
  const OsmData osm = ReadOsm(world + "/neighbourhood.osm");
  const PlanResult plan = RunPlanPipeline(std::vector<uint8_t>(bytes.begin(), bytes.end()), "photo.jpg", &osm, {});
  Building b = plan.building;
  ASSERT_EQ(b.storeys.size(), 1u);
  size_t directed = 0;
  for (const auto& r : b.storeys[0].escape_routes) directed += r.directed ? 1 : 0;
  EXPECT_GE(b.storeys[0].escape_routes.size(), 20u);
  EXPECT_GE(directed, 10u) << "arrowheads give directions";
  // The native file keeps them.
  const Building back = BuildingFromJson(BuildingToJson(b));
  ASSERT_EQ(back.storeys[0].escape_routes.size(), b.storeys[0].escape_routes.size());
  EXPECT_EQ(back.storeys[0].escape_routes[0].line.size(), b.storeys[0].escape_routes[0].line.size());

  const NavGraph g = BuildNavGraph(b);
  Router router(g);
  const auto tree = router.NearestTree(g.Exits());
  auto cmp = CompareEscapeRoutes(b, g, tree);
  ASSERT_EQ(cmp.size(), 1u);
  const auto& c = cmp[0];
  EXPECT_GT(c.drawn_on_routes_m / c.drawn_m, 0.6) << c.drawn_on_routes_m << " of " << c.drawn_m;
  EXPECT_GT(c.computed_drawn_m / c.computed_m, 0.6) << c.computed_drawn_m << " of " << c.computed_m;
  ASSERT_GT(c.directed_m, 5.0);
  const double against = c.opposite_m / c.directed_m;
  EXPECT_LT(against, 0.4);
  // The plan drawn the wrong way round: the comparison says so.
  for (auto& r : b.storeys[0].escape_routes)
    if (r.directed) std::reverse(r.line.begin(), r.line.end());
  const auto flipped = CompareEscapeRoutes(b, g, tree)[0];
  EXPECT_GT(flipped.opposite_m / flipped.directed_m, 1 - against - 1e-9);
  EXPECT_GT(flipped.opposite_m / flipped.directed_m, 0.6);
}

}  // namespace
}  // namespace indoorkit
