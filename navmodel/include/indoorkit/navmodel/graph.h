#pragma once
/// \brief Navigation graphs of a building (DESIGN §4) and shortest routes on them.
///
/// - The dual graph: a node per space, an edge per door; stairs and elevators join storeys.
/// - The walkable network: nodes at door centres, just inside each door on either side, at
///   space anchors, inside the reflex corners of non-convex rooms, and along corridor centre lines (the straight skeleton of the corridor,
///   CGAL); edges inside a space only where the straight segment stays inside the space's
///   polygon, so no path crosses a wall; each edge has its length, travel time and flags.
///
/// \code
///   NavGraph g = BuildNavGraph(building);
///   Router router(g);
///   RouteResult r = router.Route(g.SpaceNode("s0.4"), g.SpaceNode("s1.7"));
///   for (const auto& step : DescribeRoute(building, g, r)) std::cout << step << "\n";
/// \endcode
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include "indoorkit/navmodel/model.h"
#include "indoorkit/navmodel/report.h"
#include "indoorkit/navmodel/solid.h"

namespace indoorkit {

enum class NodeKind { kAnchor, kDoor, kDoorSide, kCentreline, kCorner };
const char* NodeKindName(NodeKind k);

struct NavNode {
  std::string id;       ///< deterministic: "a:s0.3", "d:o0.2", "ds:o0.2:s0.3", "c:s0.3:4", "k:s0.3:2"
  NodeKind kind = NodeKind::kAnchor;
  int storey = 0;       ///< storey index
  Vec3 position{0, 0, 0};  ///< local frame; z = the storey's floor elevation
  std::string space;    ///< the space it lies in (a door centre: empty)
  std::string opening;  ///< door / door side: the opening
  bool exit = false;    ///< a door to the outside
};

struct NavEdge {
  int a = 0, b = 0;     ///< node indices; edges are undirected
  double length_m = 0;
  double time_s = 0;
  bool stairs = false, elevator = false, exit = false;
  bool accessible = true;  ///< step-free and wide enough (doors >= 0.8 m)
  std::string space;       ///< the space it runs in; empty through a door; "stair"/"lift" ids between storeys
};

struct GraphOptions {
  double walking_speed_mps = 1.3;
  double stairs_speed_mps = 0.6;     ///< along the flight
  double elevator_speed_mps = 1.0;   ///< vertical
  double elevator_wait_s = 20;       ///< per ride
  double door_side_offset_m = 0.3;   ///< how far inside a space the door's side node lies
  double min_accessible_door_m = 0.8;
};

class NavGraph {
 public:
  std::vector<NavNode> nodes;
  std::vector<NavEdge> edges;
  /// Adjacency in compressed rows: for node n, entries [offset[n], offset[n+1]) of
  /// (neighbour, edge index).
  std::vector<uint32_t> offset, adj_node, adj_edge;

  /// Index of a node by id, -1 if none.
  int Find(const std::string& id) const;
  /// The anchor of a space, -1 if none.
  int SpaceNode(const std::string& space_id) const;
  /// Nodes flagged exit.
  std::vector<int> Exits() const;
  void BuildAdjacency();

 private:
  mutable std::unordered_map<std::string, int> index_;  // id -> node, built on first Find
};

/// Builds the walkable network. Spaces without doors, doors that fit no space and spaces
/// whose inside is not connected are reported (GRAPH_* codes), never dropped silently.
NavGraph BuildNavGraph(const Building& b, const GraphOptions& options = {}, Report* report = nullptr);

/// The dual graph as links between spaces (IndoorGML's transitions come from it).
struct DualLink {
  enum class Kind { kDoor, kStairs, kElevator } kind = Kind::kDoor;
  int storey_a = 0, storey_b = 0;
  std::string space_a, space_b;  ///< space_b empty: outside (an exit)
  std::string via;               ///< opening id, or stair id / elevator space id
};
std::vector<DualLink> BuildDualGraph(const Building& b);

struct RouteResult {
  bool found = false;
  std::vector<int> nodes;  ///< from start to goal
  std::vector<int> edges;
  double length_m = 0, time_s = 0;
  size_t settled = 0;      ///< nodes taken from the queue (for benchmarks)
};

/// Shortest paths by length: A* to one node, Dijkstra to the nearest of several. The A*
/// heuristic is the larger of the straight-line distance and the ALT bound from
/// `landmarks` landmarks (Goldberg & Harrelson: |d(L,t) - d(L,v)| for each landmark L,
/// chosen farthest-first), both admissible and consistent, so routes are exact. Reuses its
/// buffers: a Router per thread.
class Router {
 public:
  explicit Router(const NavGraph& g, int landmarks = 16);
  RouteResult Route(int from, int to, bool step_free = false);
  RouteResult RouteToNearest(int from, const std::vector<int>& targets, bool step_free = false);
  /// One Dijkstra from every target at once: distance and next hop towards the nearest
  /// target for every node (evacuation).
  struct Tree {
    std::vector<double> dist;
    std::vector<int> next_edge;  ///< -1 at targets and unreachable nodes
    std::vector<int> target;     ///< which target is nearest, -1 unreachable
  };
  Tree NearestTree(const std::vector<int>& targets, bool step_free = false);

 private:
  RouteResult Search(int from, const std::vector<int>& targets, bool step_free, bool astar);
  std::vector<double> Dijkstra(int source) const;
  const NavGraph& g_;
  std::vector<double> dist_;
  std::vector<int> prev_edge_;
  std::vector<uint32_t> stamp_, settled_, hstamp_;
  std::vector<double> hval_;
  std::vector<uint8_t> goal_;
  // Landmark distances node-major (node v's L values side by side): the heuristic of one
  // node reads one or two cache lines instead of L scattered ones.
  std::vector<double> landmark_dist_;
  int landmarks_ = 0;
  std::vector<double> goal_landmark_;
  std::vector<std::pair<double, int>> heap_;
  uint32_t now_ = 0;
};

/// Computed evacuation routes against the escape routes drawn on a plan (Storey::
/// escape_routes), per storey: how much of the drawn lines lies on computed routes, how
/// much of the computed corridor routes is drawn, where a drawn arrow points against the
/// computed direction, and each stretch of disagreement longer than `min_stretch_m`.
struct EscapeRouteComparison {
  int storey = 0;
  double drawn_m = 0, drawn_on_routes_m = 0;        ///< drawn length, and the part within tol of a computed route
  double computed_m = 0, computed_drawn_m = 0;      ///< computed corridor route length, and the part drawn
  double directed_m = 0, opposite_m = 0;            ///< drawn with an arrow, and the part pointing against the flow
  struct Place {
    enum class What { kDrawnNotComputed, kComputedNotDrawn, kOppositeDirection } what;
    Vec2 at{0, 0};      ///< middle of the stretch, local frame
    std::string space;  ///< the space it lies in, empty if none
    double length_m = 0;
  };
  std::vector<Place> disagreements;
};
std::vector<EscapeRouteComparison> CompareEscapeRoutes(const Building& b, const NavGraph& g, const Router::Tree& tree,
                                                       double tol_m = 1.5, double min_stretch_m = 3.0);

/// Turn-by-turn instructions for a route a person can follow.
std::vector<std::string> DescribeRoute(const Building& b, const NavGraph& g, const RouteResult& r);

/// True if segment ab stays inside the polygon (touching the boundary allowed).
bool SegmentInsidePolygon(const Vec2& a, const Vec2& b, const Polygon& polygon);

}  // namespace indoorkit
