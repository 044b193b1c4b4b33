#include "indoorkit/navmodel/graph.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <queue>
#include <unordered_map>

#include "indoorkit/navmodel/error.h"
#include "indoorkit/navmodel/io.h"
#include "skeleton.h"

namespace indoorkit {

const char* NodeKindName(NodeKind k) {
  switch (k) {
    case NodeKind::kAnchor: return "anchor";
    case NodeKind::kDoor: return "door";
    case NodeKind::kDoorSide: return "door_side";
    case NodeKind::kCentreline: return "centreline";
    case NodeKind::kCorner: return "corner";
  }
  return "?";
}

int NavGraph::Find(const std::string& id) const {
  if (index_.size() != nodes.size()) {
    index_.clear();
    for (size_t i = 0; i < nodes.size(); ++i) index_.emplace(nodes[i].id, static_cast<int>(i));
  }
  auto it = index_.find(id);
  return it == index_.end() ? -1 : it->second;
}

int NavGraph::SpaceNode(const std::string& space_id) const { return Find("a:" + space_id); }

std::vector<int> NavGraph::Exits() const {
  std::vector<int> out;
  for (size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].exit) out.push_back(static_cast<int>(i));
  return out;
}

void NavGraph::BuildAdjacency() {
  offset.assign(nodes.size() + 1, 0);
  for (const auto& e : edges) {
    ++offset[e.a + 1];
    ++offset[e.b + 1];
  }
  for (size_t i = 0; i < nodes.size(); ++i) offset[i + 1] += offset[i];
  adj_node.assign(offset.back(), 0);
  adj_edge.assign(offset.back(), 0);
  std::vector<uint32_t> fill(offset.begin(), offset.end() - 1);
  for (size_t k = 0; k < edges.size(); ++k) {
    const auto& e = edges[k];
    adj_node[fill[e.a]] = e.b;
    adj_edge[fill[e.a]++] = static_cast<uint32_t>(k);
    adj_node[fill[e.b]] = e.a;
    adj_edge[fill[e.b]++] = static_cast<uint32_t>(k);
  }
}

bool SegmentInsidePolygon(const Vec2& a, const Vec2& b, const Polygon& polygon) {
  // Both ends inside (or on the boundary), no proper crossing of any edge, and the points
  // between boundary contacts inside: sample the midpoints of the pieces the boundary cuts.
  auto ring_check = [&](const Ring& r, std::vector<double>* cuts) {
    for (size_t i = 0; i < r.size(); ++i) {
      const Vec2& c = r[i];
      const Vec2& d = r[(i + 1) % r.size()];
      const Vec2 u = b - a, v = d - c;
      const double den = u.x() * v.y() - u.y() * v.x();
      const Vec2 w = c - a;
      if (std::abs(den) < 1e-15) continue;  // parallel: contacts show up in the samples
      const double t = (w.x() * v.y() - w.y() * v.x()) / den, s = (w.x() * u.y() - w.y() * u.x()) / den;
      if (t > 1e-9 && t < 1 - 1e-9 && s > 1e-9 && s < 1 - 1e-9) return false;  // proper crossing
      if (t >= -1e-9 && t <= 1 + 1e-9 && s >= -1e-9 && s <= 1 + 1e-9) cuts->push_back(std::clamp(t, 0.0, 1.0));
    }
    return true;
  };
  std::vector<double> cuts{0.0, 1.0};
  if (!ring_check(polygon.outer, &cuts)) return false;
  for (const auto& h : polygon.holes)
    if (!ring_check(h, &cuts)) return false;
  std::sort(cuts.begin(), cuts.end());
  for (size_t i = 0; i + 1 < cuts.size(); ++i) {
    if (cuts[i + 1] - cuts[i] < 1e-9) continue;
    const Vec2 m = a + (b - a) * ((cuts[i] + cuts[i + 1]) / 2);
    if (!PointInPolygon(m, polygon) && DistanceToBoundary(m, polygon) > 1e-7) return false;
  }
  return true;
}

namespace {

// Stairs and lifts that join storey i to the next one up: a Stair record's space and the
// stairs space above it, and stacked stairs/lift spaces overlapping by >= 30 % (plans have no
// Stair records). The dual graph and the walkable network both take their vertical links
// from here.
struct StackedPair {
  int lower_storey = 0, upper_storey = 0;
  const Space* lower = nullptr;
  const Space* upper = nullptr;
  bool stairs = true;  // else a lift
  double run_m = 0, rise_m = 0;
  std::string via;     // stair id, or the lift space's id
};

std::vector<StackedPair> StackedPairs(const Building& b, Report* report) {
  std::vector<StackedPair> out;
  const std::vector<const Storey*> storeys = b.StoreysByIndex();
  for (size_t i = 0; i + 1 < storeys.size(); ++i) {
    const Storey& lo = *storeys[i];
    const Storey& hi = *storeys[i + 1];
    const double rise = hi.elevation_m - lo.elevation_m;
    std::set<std::pair<std::string, std::string>> linked;
    auto best_above = [&](const Space& s, SpaceKind kind) -> const Space* {
      const Space* best = nullptr;
      double best_a = 0.3 * Area(s.polygon);
      for (const auto& u : hi.spaces) {
        if (u.kind != kind) continue;
        const double a = IntersectionArea(u.polygon, s.polygon);
        if (a > best_a) best_a = a, best = &u;
      }
      return best;
    };
    auto add = [&](const Space& a, const Space& u, bool stairs, double run, const std::string& via) {
      if (!linked.insert({a.id, u.id}).second) return;
      out.push_back({lo.index, hi.index, &a, &u, stairs, run, rise, via});
    };
    for (const auto& stair : lo.stairs) {
      const Space* s = lo.FindSpace(stair.space);
      if (!s || stair.to_storey != hi.index) continue;
      const Space* up = best_above(*s, SpaceKind::kStairs);
      if (!up) {
        if (report)
          report->Add(Code::kGraphStairsUnlinked, Severity::kWarning, "graph", stair.id,
                      "no stairs space above on storey " + std::to_string(hi.index) + "; the flight is not walkable");
        continue;
      }
      add(*s, *up, true, stair.steps > 0 ? stair.steps * stair.tread_m : 0, stair.id);
    }
    for (const auto& s : lo.spaces) {
      if (s.kind != SpaceKind::kStairs && s.kind != SpaceKind::kElevator) continue;
      const Space* up = best_above(s, s.kind);
      if (up) add(s, *up, s.kind == SpaceKind::kStairs, rise / 0.17 * 0.29, s.id);
    }
  }
  return out;
}

class Builder {
 public:
  Builder(const Building& b, const GraphOptions& o, Report* r) : b_(b), o_(o), report_(r) {}

  NavGraph Build() {
    const std::vector<const Storey*> storeys = b_.StoreysByIndex();
    for (const Storey* st : storeys) StoreyGraph(*st);
    Vertical();
    g_.BuildAdjacency();
    // Spaces no door reaches are unreachable: say so.
    std::vector<int> comp = Components();
    std::map<int, size_t> size;
    for (int c : comp) ++size[c];
    int biggest = -1;
    size_t best = 0;
    for (const auto& [c, n] : size)
      if (n > best) best = n, biggest = c;
    for (size_t i = 0; i < g_.nodes.size(); ++i)
      if (g_.nodes[i].kind == NodeKind::kAnchor && comp[i] != biggest && report_ && !shafts_.count(g_.nodes[i].space))
        report_->Add(Code::kGraphSpaceUnreachable, Severity::kWarning, "graph", g_.nodes[i].space,
                     "no walkable path joins this space to the rest of the building");
    return std::move(g_);
  }

 private:
  int AddNode(NavNode n) {
    if (n.kind == NodeKind::kAnchor) anchor_[n.space] = static_cast<int>(g_.nodes.size());
    g_.nodes.push_back(std::move(n));
    return static_cast<int>(g_.nodes.size() - 1);
  }
  void AddEdge(int a, int b, const std::string& space, bool accessible = true, bool exit = false) {
    if (a == b) return;
    NavEdge e;
    e.a = a;
    e.b = b;
    e.length_m = (g_.nodes[a].position - g_.nodes[b].position).norm();
    e.time_s = e.length_m / o_.walking_speed_mps;
    e.space = space;
    e.accessible = accessible;
    e.exit = exit;
    g_.edges.push_back(e);
  }
  Vec3 At(const Vec2& p, const Storey& st) const { return Vec3(p.x(), p.y(), st.elevation_m); }

  void StoreyGraph(const Storey& st) {
    std::map<std::string, std::vector<int>> local;  // space id -> its nodes
    std::map<std::string, Polygon> polys;
    for (const auto& sp : st.spaces) {
      Polygon p = sp.polygon;
      Orient(&p);
      polys[sp.id] = p;
      if (sp.kind == SpaceKind::kShaft) shafts_.insert(sp.id);
      NavNode n;
      n.id = "a:" + sp.id;
      n.kind = NodeKind::kAnchor;
      n.storey = st.index;
      n.position = At(InteriorPoint(p), st);
      n.space = sp.id;
      local[sp.id].push_back(AddNode(n));
    }
    for (const auto& o : st.openings) {
      if (o.kind == OpeningKind::kWindow) continue;
      const bool exit = o.kind == OpeningKind::kExit || o.space_a.empty() || o.space_b.empty();
      NavNode d;
      d.id = "d:" + o.id;
      d.kind = NodeKind::kDoor;
      d.storey = st.index;
      d.position = At(o.centre, st);
      d.opening = o.id;
      d.exit = exit;
      const int di = AddNode(d);
      const bool wide = o.width_m >= o_.min_accessible_door_m;
      int sides = 0;
      for (const std::string* sid : {&o.space_a, &o.space_b}) {
        if (sid->empty() || !polys.count(*sid)) continue;
        Vec2 side;
        if (!DoorSide(o.centre, polys[*sid], &side)) continue;
        NavNode s;
        s.id = "ds:" + o.id + ":" + *sid;
        s.kind = NodeKind::kDoorSide;
        s.storey = st.index;
        s.position = At(side, st);
        s.space = *sid;
        s.opening = o.id;
        const int si = AddNode(s);
        local[*sid].push_back(si);
        AddEdge(di, si, "", wide, exit);
        ++sides;
      }
      if (sides == 0 && report_)
        report_->Add(Code::kGraphDoorUnplaced, Severity::kWarning, "graph", o.id,
                     "the opening lies by none of its spaces; it is not part of the walkable network");
    }
    for (const auto& sp : st.spaces) SpaceEdges(sp, polys[sp.id], local[sp.id], st);
  }

  // A point just inside `poly` in front of the door centre c.
  bool DoorSide(const Vec2& c, const Polygon& poly, Vec2* out) const {
    double best = 1e300;
    Vec2 q(0, 0), n(0, 0);
    auto ring = [&](const Ring& r) {
      for (size_t i = 0; i < r.size(); ++i) {
        const Vec2& a = r[i];
        const Vec2& e = r[(i + 1) % r.size()];
        const Vec2 d = e - a;
        const double len2 = d.squaredNorm();
        if (len2 <= 0) continue;
        const double t = std::clamp((c - a).dot(d) / len2, 0.0, 1.0);
        const Vec2 p = a + t * d;
        const double dist = (c - p).norm();
        if (dist < best) {
          best = dist;
          q = p;
          n = Vec2(-d.y(), d.x()) / std::sqrt(len2);  // interior on the left of every ring
        }
      }
    };
    ring(poly.outer);
    for (const auto& h : poly.holes) ring(h);
    if (best > 1.5) return false;  // the door is nowhere near this space
    for (double off : {o_.door_side_offset_m, o_.door_side_offset_m / 3, 0.02}) {
      const Vec2 s = q + n * off;
      if (PointInPolygon(s, poly)) {
        *out = s;
        return true;
      }
    }
    return false;
  }

  void SpaceEdges(const Space& sp, const Polygon& poly, std::vector<int> nodes, const Storey& st) {
    bool done = false;
    if (sp.kind == SpaceKind::kCorridor) done = Centreline(sp, poly, &nodes, st);
    if (!done) {
      // Rooms (and corridors whose skeleton failed): a visibility graph over the anchor,
      // the door sides and points just inside the reflex corners (so a path can turn round
      // the corner of an L-shaped room), every pair that sees each other.
      int k = 0;
      auto ring = [&](const Ring& r) {
        for (size_t i = 0; i < r.size(); ++i) {
          const Vec2& p0 = r[(i + r.size() - 1) % r.size()];
          const Vec2& p1 = r[i];
          const Vec2& p2 = r[(i + 1) % r.size()];
          const Vec2 u = p1 - p0, v = p2 - p1;
          if (u.norm() < 1e-6 || v.norm() < 1e-6 || u.x() * v.y() - u.y() * v.x() >= -1e-9 * u.norm() * v.norm()) continue;
          const Vec2 n1 = Vec2(-u.y(), u.x()).normalized(), n2 = Vec2(-v.y(), v.x()).normalized();
          const Vec2 bis = (n1 + n2).normalized();
          const Vec2 q = p1 + bis * 0.3;
          if (!PointInPolygon(q, poly)) continue;
          NavNode c;
          c.id = "k:" + sp.id + ":" + std::to_string(k++);
          c.kind = NodeKind::kCorner;
          c.storey = st.index;
          c.position = At(q, st);
          c.space = sp.id;
          nodes.push_back(AddNode(c));
        }
      };
      ring(poly.outer);
      for (const auto& h : poly.holes) ring(h);
      for (size_t i = 0; i < nodes.size(); ++i)
        for (size_t j = i + 1; j < nodes.size(); ++j)
          if (SegmentInsidePolygon(g_.nodes[nodes[i]].position.head<2>(), g_.nodes[nodes[j]].position.head<2>(), poly))
            AddEdge(nodes[i], nodes[j], sp.id);
    }
    // Every node of the space must reach its anchor inside it; connect stragglers to the
    // nearest node they see, or report.
    Connect(sp, poly, nodes);
  }

  bool Centreline(const Space& sp, const Polygon& poly, std::vector<int>* nodes, const Storey& st) {
    auto segs = internal::CentrelineSegments(poly);
    std::vector<std::pair<Vec2, Vec2>> inside;
    for (const auto& s : segs)
      if ((s.first - s.second).norm() > 1e-6 && SegmentInsidePolygon(s.first, s.second, poly)) inside.push_back(s);
    if (inside.empty()) {
      if (report_ && sp.kind == SpaceKind::kCorridor && !segs.empty())
        report_->Add(Code::kGraphNoCentreline, Severity::kInfo, "graph", sp.id,
                     "no centre line inside the corridor; its nodes are joined by sight lines");
      return false;
    }
    // Skeleton nodes (merged within 1 mm) and, per segment, the points attached to it.
    std::vector<Vec2> pts;
    auto node_of = [&](const Vec2& p) {
      for (size_t i = 0; i < pts.size(); ++i)
        if ((pts[i] - p).norm() < 1e-3) return static_cast<int>(i);
      pts.push_back(p);
      return static_cast<int>(pts.size() - 1);
    };
    struct Seg {
      int a, b;
      std::vector<std::pair<double, int>> attached;  // (parameter, graph node)
    };
    std::vector<Seg> skel;
    for (const auto& s : inside) skel.push_back({node_of(s.first), node_of(s.second), {}});
    std::vector<int> gnode(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) {
      NavNode n;
      n.id = "c:" + sp.id + ":" + std::to_string(i);
      n.kind = NodeKind::kCentreline;
      n.storey = st.index;
      n.position = At(pts[i], st);
      n.space = sp.id;
      gnode[i] = AddNode(n);
    }
    // Attach each door side (and the anchor) at its nearest visible point of the line.
    int attach_count = 0;
    std::vector<int> extra;
    for (int ni : *nodes) {
      const Vec2 p = g_.nodes[ni].position.head<2>();
      int best_seg = -1;
      double best_d = 1e300, best_t = 0;
      for (size_t k = 0; k < skel.size(); ++k) {
        const Vec2 a = pts[skel[k].a], d = pts[skel[k].b] - a;
        const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
        const Vec2 q = a + t * d;
        const double dist = (p - q).norm();
        if (dist < best_d && SegmentInsidePolygon(p, q, poly)) {
          best_d = dist;
          best_seg = static_cast<int>(k);
          best_t = t;
        }
      }
      if (best_seg < 0) continue;
      ++attach_count;
      Seg& s = skel[best_seg];
      if (best_t < 1e-6) {
        AddEdge(ni, gnode[s.a], sp.id);
      } else if (best_t > 1 - 1e-6) {
        AddEdge(ni, gnode[s.b], sp.id);
      } else {
        NavNode n;
        n.id = "c:" + sp.id + ":" + g_.nodes[ni].id;
        n.kind = NodeKind::kCentreline;
        n.storey = st.index;
        n.position = At(pts[s.a] + best_t * (pts[s.b] - pts[s.a]), st);
        n.space = sp.id;
        const int ci = AddNode(n);
        s.attached.push_back({best_t, ci});
        AddEdge(ni, ci, sp.id);
        extra.push_back(ci);
      }
    }
    for (auto& s : skel) {
      std::sort(s.attached.begin(), s.attached.end());
      int prev = gnode[s.a];
      for (const auto& [t, n] : s.attached) {
        AddEdge(prev, n, sp.id);
        prev = n;
      }
      AddEdge(prev, gnode[s.b], sp.id);
    }
    for (int n : gnode) nodes->push_back(n);
    for (int n : extra) nodes->push_back(n);
    return attach_count > 0;
  }

  void Connect(const Space& sp, const Polygon& poly, const std::vector<int>& nodes) {
    if (nodes.size() < 2) return;
    // Union-find over the space's own edges.
    std::unordered_map<int, int> parent;
    for (int n : nodes) parent[n] = n;
    std::function<int(int)> find = [&](int x) { return parent[x] == x ? x : parent[x] = find(parent[x]); };
    for (const auto& e : g_.edges)
      if (e.space == sp.id && parent.count(e.a) && parent.count(e.b)) parent[find(e.a)] = find(e.b);
    const int anchor = nodes[0];
    for (size_t k = 1; k < nodes.size(); ++k) {
      const int n = nodes[k];
      if (find(n) == find(anchor)) continue;
      // Nearest node of the anchor's part that n sees.
      int best = -1;
      double best_d = 1e300;
      for (int m : nodes) {
        if (find(m) != find(anchor)) continue;
        const double d = (g_.nodes[m].position - g_.nodes[n].position).norm();
        if (d < best_d && SegmentInsidePolygon(g_.nodes[m].position.head<2>(), g_.nodes[n].position.head<2>(), poly)) {
          best_d = d;
          best = m;
        }
      }
      if (best >= 0) {
        AddEdge(n, best, sp.id);
        parent[find(n)] = find(anchor);
      } else if (report_) {
        report_->Add(Code::kGraphSpaceDisconnected, Severity::kWarning, "graph", sp.id,
                     "node " + g_.nodes[n].id + " sees no other node of its space (the space's inside is not connected)");
      }
    }
  }

  // Stairs and lifts between storeys: an edge between the anchors of each stacked pair.
  void Vertical() {
    for (const StackedPair& p : StackedPairs(b_, report_)) {
      const auto ia = anchor_.find(p.lower->id), ib = anchor_.find(p.upper->id);
      if (ia == anchor_.end() || ib == anchor_.end()) continue;
      NavEdge e;
      e.a = ia->second;
      e.b = ib->second;
      const double horiz = (g_.nodes[e.a].position - g_.nodes[e.b].position).head<2>().norm();
      if (p.stairs) {
        e.length_m = std::hypot(std::max(p.run_m, horiz), p.rise_m);
        e.time_s = e.length_m / o_.stairs_speed_mps;
        e.stairs = true;
        e.accessible = false;
      } else {
        e.length_m = std::abs(p.rise_m) + horiz;
        e.time_s = o_.elevator_wait_s + std::abs(p.rise_m) / o_.elevator_speed_mps;
        e.elevator = true;
      }
      e.space = p.via;
      g_.edges.push_back(e);
    }
  }

  std::vector<int> Components() const {
    std::vector<int> comp(g_.nodes.size(), -1);
    int c = 0;
    for (size_t s = 0; s < g_.nodes.size(); ++s) {
      if (comp[s] >= 0) continue;
      std::vector<uint32_t> stack{static_cast<uint32_t>(s)};
      comp[s] = c;
      while (!stack.empty()) {
        const uint32_t n = stack.back();
        stack.pop_back();
        for (uint32_t k = g_.offset[n]; k < g_.offset[n + 1]; ++k)
          if (comp[g_.adj_node[k]] < 0) {
            comp[g_.adj_node[k]] = c;
            stack.push_back(g_.adj_node[k]);
          }
      }
      ++c;
    }
    return comp;
  }

  const Building& b_;
  const GraphOptions& o_;
  Report* report_;
  NavGraph g_;
  std::unordered_map<std::string, int> anchor_;
  std::set<std::string> shafts_;  // not walkable: no warning when unreachable
};

}  // namespace

NavGraph BuildNavGraph(const Building& b, const GraphOptions& options, Report* report) {
  return Builder(b, options, report).Build();
}

std::vector<DualLink> BuildDualGraph(const Building& b) {
  std::vector<DualLink> out;
  for (const Storey* st : b.StoreysByIndex())
    for (const auto& o : st->openings) {
      if (o.kind == OpeningKind::kWindow || (o.space_a.empty() && o.space_b.empty())) continue;
      DualLink l;
      l.storey_a = l.storey_b = st->index;
      l.space_a = o.space_a.empty() ? o.space_b : o.space_a;
      l.space_b = o.space_a.empty() ? "" : o.space_b;
      l.via = o.id;
      out.push_back(l);
    }
  for (const StackedPair& p : StackedPairs(b, nullptr)) {
    DualLink l;
    l.kind = p.stairs ? DualLink::Kind::kStairs : DualLink::Kind::kElevator;
    l.storey_a = p.lower_storey;
    l.storey_b = p.upper_storey;
    l.space_a = p.lower->id;
    l.space_b = p.upper->id;
    l.via = p.via;
    out.push_back(l);
  }
  return out;
}

// ------------------------------------------------------------------ routing

Router::Router(const NavGraph& g, int landmarks)
    : g_(g),
      dist_(g.nodes.size()),
      prev_edge_(g.nodes.size()),
      stamp_(g.nodes.size(), 0),
      settled_(g.nodes.size(), 0),
      hstamp_(g.nodes.size(), 0),
      hval_(g.nodes.size(), 0),
      goal_(g.nodes.size(), 0) {
  if (g.nodes.empty() || landmarks <= 0) return;
  // Farthest-first landmarks: each the node farthest (by path) from those chosen so far.
  std::vector<double> nearest(g.nodes.size(), std::numeric_limits<double>::infinity());
  int next = 0;
  {
    const std::vector<double> d0 = Dijkstra(0);
    double far = -1;
    for (size_t i = 0; i < d0.size(); ++i)
      if (std::isfinite(d0[i]) && d0[i] > far) far = d0[i], next = static_cast<int>(i);
  }
  std::vector<std::vector<double>> per_landmark;
  for (int k = 0; k < landmarks; ++k) {
    per_landmark.push_back(Dijkstra(next));
    const auto& d = per_landmark.back();
    double far = -1;
    int pick = -1;
    for (size_t i = 0; i < d.size(); ++i) {
      if (std::isfinite(d[i])) nearest[i] = std::min(nearest[i], d[i]);
      if (std::isfinite(nearest[i]) && nearest[i] > far) far = nearest[i], pick = static_cast<int>(i);
    }
    if (pick < 0 || far <= 0) break;
    next = pick;
  }
  landmarks_ = static_cast<int>(per_landmark.size());
  landmark_dist_.assign(g.nodes.size() * landmarks_, 0);
  for (size_t v = 0; v < g.nodes.size(); ++v)
    for (int k = 0; k < landmarks_; ++k) landmark_dist_[v * landmarks_ + k] = per_landmark[k][v];
}

std::vector<double> Router::Dijkstra(int source) const {
  std::vector<double> d(g_.nodes.size(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  d[source] = 0;
  open.push({0, source});
  while (!open.empty()) {
    const auto [dv, v] = open.top();
    open.pop();
    if (dv > d[v]) continue;
    for (uint32_t k = g_.offset[v]; k < g_.offset[v + 1]; ++k) {
      const int w = static_cast<int>(g_.adj_node[k]);
      const double nd = dv + g_.edges[g_.adj_edge[k]].length_m;
      if (nd < d[w]) {
        d[w] = nd;
        open.push({nd, w});
      }
    }
  }
  return d;
}

RouteResult Router::Route(int from, int to, bool step_free) { return Search(from, {to}, step_free, true); }

RouteResult Router::RouteToNearest(int from, const std::vector<int>& targets, bool step_free) {
  return Search(from, targets, step_free, false);
}

RouteResult Router::Search(int from, const std::vector<int>& targets, bool step_free, bool astar) {
  RouteResult r;
  const int n = static_cast<int>(g_.nodes.size());
  if (from < 0 || from >= n || targets.empty()) return r;
  if (++now_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0);
    std::fill(settled_.begin(), settled_.end(), 0);
    std::fill(hstamp_.begin(), hstamp_.end(), 0);
    now_ = 1;
  }
  for (int t : targets)
    if (t >= 0 && t < n) goal_[t] = 1;
  const int goal = targets[0] >= 0 && targets[0] < n ? targets[0] : 0;
  const Vec3 goal_pos = g_.nodes[goal].position;
  // Landmark bounds are valid for the full graph; a step-free search only removes edges,
  // which can only lengthen paths, so they stay admissible.
  std::vector<double>& lt = goal_landmark_;
  lt.assign(landmark_dist_.begin() + static_cast<long>(goal) * landmarks_,
            landmark_dist_.begin() + static_cast<long>(goal + 1) * landmarks_);
  auto h = [&](int v) {
    if (!astar) return 0.0;
    if (hstamp_[v] == now_) return hval_[v];  // a node is often reached more than once
    double best = (g_.nodes[v].position - goal_pos).norm();
    const double* dv = landmark_dist_.data() + static_cast<size_t>(v) * landmarks_;
    for (int k = 0; k < landmarks_; ++k)
      if (std::isfinite(dv[k]) && std::isfinite(lt[k])) best = std::max(best, std::abs(lt[k] - dv[k]));
    hstamp_[v] = now_;
    hval_[v] = best;
    return best;
  };
  // A binary heap in a member vector: no allocation once warm.
  std::vector<std::pair<double, int>>& heap = heap_;
  heap.clear();
  const auto cmp = std::greater<std::pair<double, int>>();
  auto push = [&](double f, int v) {
    heap.emplace_back(f, v);
    std::push_heap(heap.begin(), heap.end(), cmp);
  };
  stamp_[from] = now_;
  dist_[from] = 0;
  prev_edge_[from] = -1;
  push(h(from), from);
  int reached = -1;
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), cmp);
    const int v = heap.back().second;
    heap.pop_back();
    if (settled_[v] == now_) continue;  // consistent heuristic: the first pop is final
    settled_[v] = now_;
    ++r.settled;
    if (goal_[v]) {
      reached = v;
      break;
    }
    for (uint32_t k = g_.offset[v]; k < g_.offset[v + 1]; ++k) {
      const NavEdge& e = g_.edges[g_.adj_edge[k]];
      if (step_free && !e.accessible) continue;
      const int w = static_cast<int>(g_.adj_node[k]);
      if (settled_[w] == now_) continue;
      const double d = dist_[v] + e.length_m;
      if (stamp_[w] != now_ || d < dist_[w] - 1e-12) {
        stamp_[w] = now_;
        dist_[w] = d;
        prev_edge_[w] = static_cast<int>(g_.adj_edge[k]);
        push(d + h(w), w);
      }
    }
  }
  for (int t : targets)
    if (t >= 0 && t < n) goal_[t] = 0;
  if (reached < 0) return r;
  r.found = true;
  r.length_m = dist_[reached];
  for (int v = reached; v != from;) {
    const int e = prev_edge_[v];
    r.edges.push_back(e);
    r.nodes.push_back(v);
    r.time_s += g_.edges[e].time_s;
    v = g_.edges[e].a == v ? g_.edges[e].b : g_.edges[e].a;
  }
  r.nodes.push_back(from);
  std::reverse(r.nodes.begin(), r.nodes.end());
  std::reverse(r.edges.begin(), r.edges.end());
  return r;
}

Router::Tree Router::NearestTree(const std::vector<int>& targets, bool step_free) {
  Tree t;
  const size_t n = g_.nodes.size();
  t.dist.assign(n, std::numeric_limits<double>::infinity());
  t.next_edge.assign(n, -1);
  t.target.assign(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  for (int s : targets) {
    if (s < 0 || static_cast<size_t>(s) >= n) continue;
    t.dist[s] = 0;
    t.target[s] = s;
    open.push({0, s});
  }
  while (!open.empty()) {
    const auto [d, v] = open.top();
    open.pop();
    if (d > t.dist[v]) continue;
    for (uint32_t k = g_.offset[v]; k < g_.offset[v + 1]; ++k) {
      const NavEdge& e = g_.edges[g_.adj_edge[k]];
      if (step_free && !e.accessible) continue;
      const int w = static_cast<int>(g_.adj_node[k]);
      const double nd = d + e.length_m;
      if (nd < t.dist[w] - 1e-12) {
        t.dist[w] = nd;
        t.next_edge[w] = static_cast<int>(g_.adj_edge[k]);
        t.target[w] = t.target[v];
        open.push({nd, w});
      }
    }
  }
  return t;
}

// ------------------------------------------------------------------ plan comparison

std::vector<EscapeRouteComparison> CompareEscapeRoutes(const Building& b, const NavGraph& g, const Router::Tree& tree,
                                                       double tol, double min_stretch) {
  std::vector<EscapeRouteComparison> out;
  // Every edge on some space's way out, with the direction it is walked.
  struct Used {
    Vec2 a, b;  // walked from a to b
    bool corridor;
  };
  std::map<int, std::vector<Used>> used;  // by storey
  std::vector<uint8_t> seen(g.edges.size(), 0);
  for (size_t n = 0; n < g.nodes.size(); ++n) {
    if (g.nodes[n].kind != NodeKind::kAnchor || !std::isfinite(tree.dist[n])) continue;
    for (int v = static_cast<int>(n); tree.next_edge[v] >= 0;) {
      const int e = tree.next_edge[v];
      const int w = g.edges[e].a == v ? g.edges[e].b : g.edges[e].a;
      if (!seen[e] && g.nodes[v].storey == g.nodes[w].storey) {
        seen[e] = 1;
        const Space* sp = b.FindSpace(g.edges[e].space);
        const bool corridor = sp && sp->kind == SpaceKind::kCorridor;
        used[g.nodes[v].storey].push_back({g.nodes[v].position.head<2>(), g.nodes[w].position.head<2>(), corridor});
      }
      v = w;
    }
  }
  auto space_at = [&](const Storey& st, const Vec2& p) {
    for (const auto& sp : st.spaces)
      if (PointInPolygon(p, sp.polygon)) return sp.id;
    return std::string();
  };
  for (const auto& st : b.storeys) {
    if (st.escape_routes.empty()) continue;
    EscapeRouteComparison c;
    c.storey = st.index;
    const auto& u = used[st.index];
    using What = EscapeRouteComparison::Place::What;
    // Stretches of consecutive samples with the same verdict.
    auto stretches = [&](const std::vector<std::pair<Vec2, bool>>& samples, double step, What what) {
      size_t i = 0;
      while (i < samples.size()) {
        if (samples[i].second) {
          ++i;
          continue;
        }
        size_t j = i;
        while (j < samples.size() && !samples[j].second) ++j;
        const double len = (j - i) * step;
        if (len >= min_stretch) {
          const Vec2 mid = samples[(i + j) / 2].first;
          c.disagreements.push_back({what, mid, space_at(st, mid), len});
        }
        i = j;
      }
    };
    const double step = 0.5;
    for (const auto& r : st.escape_routes) {
      std::vector<std::pair<Vec2, bool>> on, along;
      for (size_t k = 0; k + 1 < r.line.size(); ++k) {
        const Vec2 a = r.line[k], d = r.line[k + 1] - a;
        const double len = d.norm();
        if (len < 1e-9) continue;
        for (double t = step / 2; t < len; t += step) {
          const Vec2 p = a + d * (t / len);
          double best = 1e300;
          const Used* near = nullptr;
          for (const auto& e : u) {
            const double dist = DistancePointSegment(p, e.a, e.b);
            if (dist < best) best = dist, near = &e;
          }
          const bool hit = best <= tol;
          c.drawn_m += step;
          if (hit) c.drawn_on_routes_m += step;
          on.push_back({p, hit});
          if (r.directed && hit && (near->b - near->a).norm() > 1e-6) {
            c.directed_m += step;
            const bool against = (near->b - near->a).dot(d) < 0;
            if (against) c.opposite_m += step;
            along.push_back({p, !against});
          }
        }
      }
      stretches(on, step, What::kDrawnNotComputed);
      stretches(along, step, What::kOppositeDirection);
    }
    for (const auto& e : u) {
      if (!e.corridor) continue;
      std::vector<std::pair<Vec2, bool>> drawn;
      const Vec2 d = e.b - e.a;
      const double len = d.norm();
      for (double t = step / 2; t < len; t += step) {
        const Vec2 p = e.a + d * (t / len);
        bool hit = false;
        for (const auto& r : st.escape_routes)
          for (size_t k = 0; k + 1 < r.line.size() && !hit; ++k) hit = DistancePointSegment(p, r.line[k], r.line[k + 1]) <= tol;
        c.computed_m += step;
        if (hit) c.computed_drawn_m += step;
        drawn.push_back({p, hit});
      }
      stretches(drawn, step, What::kComputedNotDrawn);
    }
    out.push_back(std::move(c));
  }
  return out;
}

// ------------------------------------------------------------------ instructions

namespace {

std::string Label(const Space* s) {
  if (!s) return "outside";
  if (!s->ref.empty()) return s->ref;
  if (!s->name.empty()) return s->name;
  if (s->kind == SpaceKind::kStairs) return "the stairwell";
  if (s->kind == SpaceKind::kElevator) return "the lift";
  if (s->kind == SpaceKind::kRoom || s->kind == SpaceKind::kUnknown) return "room " + s->id;
  return std::string("the ") + SpaceKindName(s->kind);
}

std::string Turn(const Vec2& from, const Vec2& to) {
  if (from.squaredNorm() < 1e-12 || to.squaredNorm() < 1e-12) return "";
  const double cross = from.x() * to.y() - from.y() * to.x();
  const double ang = std::atan2(cross, from.dot(to)) * 180 / M_PI;
  if (std::abs(ang) < 30) return "";
  if (std::abs(ang) > 150) return "turn around";
  if (std::abs(ang) < 60) return ang > 0 ? "bear left" : "bear right";
  return ang > 0 ? "turn left" : "turn right";
}

std::string Metres(double m) { return FormatFixed(std::max(1.0, std::round(m)), 0) + " m"; }

}  // namespace

std::vector<std::string> DescribeRoute(const Building& b, const NavGraph& g, const RouteResult& r) {
  std::vector<std::string> out;
  if (!r.found || r.nodes.empty()) return out;
  const NavNode& first = g.nodes[r.nodes.front()];
  const Space* start = b.FindSpace(first.space);
  Vec2 heading(0, 0);
  double leg = 0;              // metres walked since the last instruction
  const Space* in = start;     // where we are
  bool first_door = true;
  bool after_door = false;
  auto flush_leg = [&](const std::string& what) {
    if (leg >= 3 && in && in->kind == SpaceKind::kCorridor) out.push_back("follow the corridor " + Metres(leg));
    else if (leg >= 3) out.push_back("walk " + Metres(leg) + " through " + Label(in));
    leg = 0;
    if (!what.empty()) out.push_back(what);
  };
  for (size_t k = 0; k < r.edges.size(); ++k) {
    const NavEdge& e = g.edges[r.edges[k]];
    const NavNode& a = g.nodes[r.nodes[k]];
    const NavNode& c = g.nodes[r.nodes[k + 1]];
    const Vec2 dir = (c.position - a.position).head<2>();
    if (e.stairs || e.elevator) {
      const int to = c.storey;
      const std::string upd = to > a.storey ? "up" : "down";
      // Merge consecutive flights into one instruction.
      size_t last = k;
      while (last + 1 < r.edges.size() && (g.edges[r.edges[last + 1]].stairs == e.stairs) &&
             (g.edges[r.edges[last + 1]].stairs || g.edges[r.edges[last + 1]].elevator))
        ++last;
      const int final_level = g.nodes[r.nodes[last + 1]].storey;
      flush_leg(std::string(e.stairs ? "take the stairs " + upd : "take the lift " + upd) + " to level " +
                std::to_string(final_level));
      k = last;
      in = b.FindSpace(g.nodes[r.nodes[last + 1]].space);
      heading = Vec2(0, 0);
      continue;
    }
    if (e.space.empty()) {
      // Through a door: from a door side to the door centre, or on to the other side.
      if (a.kind == NodeKind::kDoorSide && c.kind == NodeKind::kDoor) {
        if (first_door && in == start) {
          leg = 0;  // walking to the door of the start room needs no instruction
          out.push_back("leave " + Label(start) + " by the door" +
                        (heading.squaredNorm() > 0 ? (Turn(heading, dir).empty() ? " ahead" : " on your " + std::string(Turn(heading, dir).find("left") != std::string::npos ? "left" : "right")) : ""));
        } else {
          const std::string t = Turn(heading, dir);
          flush_leg((t.empty() ? "" : t + " and ") + std::string("go through the door"));
        }
        first_door = false;
        if (c.exit && k + 1 == r.edges.size()) {
          out.back() += " and exit the building";
          in = nullptr;
        }
      } else if (c.kind == NodeKind::kDoorSide) {
        in = b.FindSpace(c.space);
        if (!out.empty() && in) out.back() += " into " + Label(in);
      } else if (c.exit) {
        // Leaving through an exit door's centre.
      }
      heading = dir;
      after_door = true;
      continue;
    }
    const std::string t = Turn(heading, dir);
    // Right after a door the first turn counts even before a metre is walked (the way into
    // a corridor is a step across it, then along it).
    if (!t.empty() && heading.squaredNorm() > 0 && dir.norm() > 0.5 && (leg >= 1 || after_door)) flush_leg(t);
    leg += e.length_m;
    if (leg >= 1.5) after_door = false;
    if (dir.norm() > 0.05) heading = dir;
  }
  const NavNode& last = g.nodes[r.nodes.back()];
  if (last.exit) {
    flush_leg("");
    if (out.empty() || out.back().find("exit the building") == std::string::npos) out.push_back("exit the building");
  } else {
    flush_leg("you have arrived at " + Label(b.FindSpace(last.space)));
  }
  return out;
}

}  // namespace indoorkit
