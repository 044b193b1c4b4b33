// indoorkit route / evacuate: shortest routes on the walkable network, and the nearest exit
// from every space.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>

#include "common.h"
#include "indoorkit/export/export.h"
#include "indoorkit/navmodel/error.h"
#include "indoorkit/navmodel/graph.h"
#include "indoorkit/navmodel/io.h"

namespace indoorkit::cli {

namespace {

using json = nlohmann::json;

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

struct Place {
  std::vector<int> nodes;  // candidates (several: the nearest is taken)
  std::string label;
  bool point = false;      // a coordinate: the route starts/ends off the graph
  Vec3 at{0, 0, 0};
};

// A room number, a space name or id, "lat,lon[,level]" or "exit".
Place Resolve(const Building& b, const NavGraph& g, const std::string& text, const std::string& what) {
  Place p;
  if (Lower(text) == "exit") {
    p.nodes = g.Exits();
    p.label = "exit";
    if (p.nodes.empty()) throw InputError("the model has no exit (no opening of kind exit or to the outside)");
    return p;
  }
  static const std::regex coord(R"(^\s*(-?\d+(\.\d+)?)\s*,\s*(-?\d+(\.\d+)?)\s*(,\s*(-?\d+))?\s*$)");
  std::smatch m;
  if (std::regex_match(text, m, coord)) {
    if (!b.georeference) throw InputError(what + " " + text + ": the model is not georeferenced, so lat,lon cannot be placed");
    const double lat = std::stod(m[1]), lon = std::stod(m[3]);
    const int level = m[6].matched ? std::stoi(m[6]) : (b.storeys.empty() ? 0 : b.storeys.front().index);
    const Storey* st = b.FindStorey(level);
    if (!st) throw InputError(what + " " + text + ": the model has no level " + std::to_string(level));
    const Vec2 local = b.georeference->LocalFromWgs84(Vec2(lon, lat));
    for (const auto& sp : st->spaces)
      if (PointInPolygon(local, sp.polygon)) {
        // The nearest node of that space the point sees.
        double best = 1e300;
        int bi = -1;
        for (size_t i = 0; i < g.nodes.size(); ++i) {
          const NavNode& n = g.nodes[i];
          if (n.space != sp.id) continue;
          const double d = (n.position.head<2>() - local).norm();
          if (d < best && SegmentInsidePolygon(local, n.position.head<2>(), sp.polygon)) best = d, bi = static_cast<int>(i);
        }
        if (bi < 0) bi = g.SpaceNode(sp.id);
        p.nodes = {bi};
        p.point = true;
        p.at = Vec3(local.x(), local.y(), st->elevation_m);
        p.label = SpaceLabel(sp) + " (" + text + ")";
        return p;
      }
    throw InputError(what + " " + text + ": the point is in no space of level " + std::to_string(level));
  }
  std::vector<const Space*> hits;
  for (const int pass : {0, 1, 2})
    if (hits.empty())
      for (const auto& st : b.storeys)
        for (const auto& sp : st.spaces) {
          const bool hit = pass == 0 ? sp.ref == text : pass == 1 ? (!sp.name.empty() && Lower(sp.name) == Lower(text)) : sp.id == text;
          if (hit) hits.push_back(&sp);
        }
  if (hits.empty()) {
    std::string known;
    int n = 0;
    for (const auto& st : b.storeys)
      for (const auto& sp : st.spaces)
        if (!sp.ref.empty() && n++ < 6) known += (known.empty() ? "" : ", ") + sp.ref;
    throw InputError(what + " \"" + text + "\": no space has this room number, name or id" +
                     (known.empty() ? "" : " (room numbers: " + known + ", ...)"));
  }
  for (const Space* s : hits) {
    const int n = g.SpaceNode(s->id);
    if (n >= 0) p.nodes.push_back(n);
  }
  p.label = hits.size() == 1 ? SpaceLabel(*hits[0]) : text;
  return p;
}

// The route as GeoJSON: one LineString per level it passes, in WGS84 (z: the level's floor).
json RouteGeoJson(const Building& b, const NavGraph& g, const RouteResult& r, const json& props) {
  if (!b.georeference) throw InputError("the model is not georeferenced: GeoJSON needs WGS84 coordinates");
  json features = json::array();
  auto ll = [&](const Vec3& p) {
    const Vec2 w = b.georeference->Wgs84FromLocal(Vec2(p.x(), p.y()));
    return json::array({std::round(w.x() * 1e8) / 1e8, std::round(w.y() * 1e8) / 1e8, std::round(p.z() * 1e3) / 1e3});
  };
  json coords = json::array();
  int level = r.nodes.empty() ? 0 : g.nodes[r.nodes[0]].storey;
  auto flush = [&]() {
    if (coords.size() >= 2) {
      json pr = props;
      pr["level"] = level;
      features.push_back({{"type", "Feature"}, {"properties", pr}, {"geometry", {{"type", "LineString"}, {"coordinates", coords}}}});
    }
    coords = json::array();
  };
  for (int n : r.nodes) {
    if (g.nodes[n].storey != level) {
      flush();
      level = g.nodes[n].storey;
    }
    coords.push_back(ll(g.nodes[n].position));
  }
  flush();
  return features;
}

// Reads the model, builds its walkable network (printing the findings) and refuses models
// it cannot route on.
void LoadGraph(const std::string& path, Building* b, NavGraph* g) {
  Report report;
  *b = ReadModel(path, &report);
  *g = BuildNavGraph(*b, {}, &report);
  GetConsole().Findings(report, path);
  const Building& bb = *b;
  size_t doors = 0;
  for (const auto& n : g->nodes) doors += n.kind == NodeKind::kDoor ? 1 : 0;
  if (bb.SpaceCount() == 0) throw InputError(path + ": the model has no spaces");
  if (doors == 0) throw InputError(path + ": the model has no doors, so there is no walkable network");
}

}  // namespace

std::function<int()> SetupRoute(CLI::App* app) {
  struct Args {
    std::string model, from, to, format = "text", out;
    bool step_free = false;
  };
  auto a = std::make_shared<Args>();
  app->add_option("MODEL", a->model, "A model (.indoor.json or .geojson)")->required();
  app->add_option("--from", a->from, "Start: room number, space name or id, lat,lon[,level]")->required();
  app->add_option("--to", a->to, "Goal: room number, name, id, lat,lon[,level], or exit (the nearest)")->required();
  app->add_flag("--step-free", a->step_free, "Avoid stairs and doors narrower than 0.8 m");
  app->add_option("--format", a->format, "text (instructions) or geojson")->check(CLI::IsMember({"text", "geojson"}));
  app->add_option("-o,--output", a->out, "Write the result to this file instead of stdout");
  app->footer(
      "A name shared by several spaces (\"WC\") as --to means the nearest of them.\n"
      "Examples:\n  indoorkit route model.indoor.json --from 2.041 --to exit\n"
      "  indoorkit route model.indoor.json --from 0.12 --to 1.07 --step-free --format geojson -o r.geojson\n");
  return [a]() {
    Building b;
    NavGraph g;
    LoadGraph(a->model, &b, &g);
    const Place from = Resolve(b, g, a->from, "--from");
    const Place to = Resolve(b, g, a->to, "--to");
    if (from.nodes.size() != 1)
      throw InputError("--from \"" + a->from + "\" names " + std::to_string(from.nodes.size()) + " spaces; give a room number or id");
    Router router(g);
    RouteResult r = to.nodes.size() == 1 ? router.Route(from.nodes[0], to.nodes[0], a->step_free)
                                         : router.RouteToNearest(from.nodes[0], to.nodes, a->step_free);
    if (!r.found) {
      if (a->step_free && (to.nodes.size() == 1 ? router.Route(from.nodes[0], to.nodes[0]) : router.RouteToNearest(from.nodes[0], to.nodes)).found)
        throw InputError("no step-free route from " + from.label + " to " + to.label + " (there is one with stairs)");
      throw InputError("no route from " + from.label + " to " + to.label + ": no walkable path joins them");
    }
    double extra = 0;
    if (from.point) extra += (from.at - g.nodes[r.nodes.front()].position).norm();
    if (to.point) extra += (to.at - g.nodes[r.nodes.back()].position).norm();
    const double length = r.length_m + extra, time = r.time_s + extra / GraphOptions{}.walking_speed_mps;
    const std::string goal = g.nodes[r.nodes.back()].exit ? "exit " + g.nodes[r.nodes.back()].opening
                                                           : g.nodes[r.nodes.back()].space;
    std::string text;
    if (a->format == "geojson") {
      json props = {{"from", from.label}, {"to", to.label}, {"length_m", std::round(length * 1000) / 1000},
                    {"time_s", std::round(time * 10) / 10}, {"step_free", a->step_free}};
      json fc = {{"type", "FeatureCollection"}, {"features", RouteGeoJson(b, g, r, props)}};
      text = fc.dump(1) + "\n";
    } else {
      text = "route " + from.label + " -> " + to.label + ": " + FormatFixed(length, 1) + " m, " + FormatFixed(time, 0) +
             " s" + (a->step_free ? " (step-free)" : "") + "\n";
      int k = 0;
      for (const auto& step : DescribeRoute(b, g, r)) text += std::to_string(++k) + ". " + step + "\n";
    }
    if (a->out.empty()) std::cout << text;
    else WriteFileAtomic(a->out, text);
    (void)goal;
    return kExitOk;
  };
}

std::function<int()> SetupEvacuate(CLI::App* app) {
  struct Args {
    std::string model, out;
    bool step_free = false;
  };
  auto a = std::make_shared<Args>();
  app->add_option("MODEL", a->model, "A model (.indoor.json or .geojson)")->required();
  app->add_option("-o,--output", a->out, "Write the routes as GeoJSON (WGS84) to this file");
  app->add_flag("--step-free", a->step_free, "Only step-free routes (no stairs, doors >= 0.8 m)");
  app->footer("Prints, for every space, the nearest exit, the route's length and time. For a model\n"
              "made by `indoorkit plan`, also compares the routes with the escape routes drawn on the\n"
              "plan and lists where they disagree.\n"
              "Example:\n  indoorkit evacuate model.indoor.json -o evacuation.geojson\n");
  return [a]() {
    Building b;
    NavGraph g;
    LoadGraph(a->model, &b, &g);
    const std::vector<int> exits = g.Exits();
    if (exits.empty()) throw InputError(a->model + ": the model has no exit (no opening of kind exit or to the outside)");
    Router router(g);
    const Router::Tree tree = router.NearestTree(exits, a->step_free);
    std::string table = "level  space            exit        length_m  time_s\n";
    json features = json::array();
    size_t unreachable = 0;
    double worst = 0;
    std::string worst_space;
    for (const Storey* st : b.StoreysByIndex())
      for (const auto& sp : st->spaces) {
        if (sp.kind == SpaceKind::kShaft) continue;  // not walkable
        const int n = g.SpaceNode(sp.id);
        char line[160];
        if (n < 0 || !std::isfinite(tree.dist[n])) {
          ++unreachable;
          std::snprintf(line, sizeof line, "%5d  %-15s  %-10s  %8s  %6s\n", st->index, SpaceLabel(sp).c_str(), "-", "none", "-");
          table += line;
          continue;
        }
        RouteResult r;
        r.found = true;
        for (int v = n;;) {
          r.nodes.push_back(v);
          const int e = tree.next_edge[v];
          if (e < 0) break;
          r.edges.push_back(e);
          r.time_s += g.edges[e].time_s;
          v = g.edges[e].a == v ? g.edges[e].b : g.edges[e].a;
        }
        r.length_m = tree.dist[n];
        const std::string exit_id = g.nodes[tree.target[n]].opening;
        std::snprintf(line, sizeof line, "%5d  %-15s  %-10s  %8.1f  %6.0f\n", st->index, SpaceLabel(sp).c_str(),
                      exit_id.c_str(), r.length_m, r.time_s);
        table += line;
        if (r.length_m > worst) worst = r.length_m, worst_space = SpaceLabel(sp);
        if (!a->out.empty()) {
          json props = {{"space", sp.id}, {"label", SpaceLabel(sp)}, {"kind", SpaceKindName(sp.kind)},
                        {"exit", exit_id}, {"length_m", std::round(r.length_m * 1000) / 1000},
                        {"time_s", std::round(r.time_s * 10) / 10}, {"space_level", st->index}};
          for (auto& f : RouteGeoJson(b, g, r, props)) features.push_back(f);
        }
      }
    std::cout << table;
    std::cout << "longest: " << worst_space << " " << FormatFixed(worst, 1) << " m; " << unreachable
              << " space(s) without a route to an exit\n";
    if (unreachable)
      GetConsole().Warn(a->model + ": " + std::to_string(unreachable) + " space(s) cannot reach an exit" +
                        (a->step_free ? " step-free" : ""));
    // A plan model carries the escape routes drawn on the plan: compare.
    for (const auto& c : CompareEscapeRoutes(b, g, tree)) {
      auto pct = [](double part, double all) { return all > 0 ? FormatFixed(100 * part / all, 0) + "%" : std::string("-"); };
      std::cout << "plan escape routes, level " << c.storey << ": " << pct(c.drawn_on_routes_m, c.drawn_m) << " of "
                << FormatFixed(c.drawn_m, 0) << " m drawn lie on computed routes; " << pct(c.computed_drawn_m, c.computed_m)
                << " of " << FormatFixed(c.computed_m, 0) << " m of computed corridor routes are drawn; "
                << pct(c.opposite_m, c.directed_m) << " of the arrows point against the computed flow\n";
      size_t shown = 0;
      for (const auto& d : c.disagreements) {
        using W = EscapeRouteComparison::Place::What;
        const char* what = d.what == W::kDrawnNotComputed   ? "drawn, but no computed route passes"
                           : d.what == W::kComputedNotDrawn ? "computed routes pass, not drawn"
                                                            : "the drawn arrow points against the computed flow";
        const Space* sp = b.FindSpace(d.space);
        const std::string where = sp ? SpaceLabel(*sp) : d.space;
        if (shown++ < 12)
          std::cout << "  disagree: " << what << ", " << FormatFixed(d.length_m, 1) << " m in "
                    << (where.empty() ? "no space" : where) << " at (" << FormatFixed(d.at.x(), 1) << ", "
                    << FormatFixed(d.at.y(), 1) << ")\n";
        if (!a->out.empty() && b.georeference) {
          const Vec2 w = b.georeference->Wgs84FromLocal(d.at);
          features.push_back({{"type", "Feature"},
                              {"properties", {{"kind", "disagreement"}, {"what", what}, {"level", c.storey},
                                              {"space", d.space}, {"length_m", std::round(d.length_m * 10) / 10}}},
                              {"geometry", {{"type", "Point"}, {"coordinates", {std::round(w.x() * 1e8) / 1e8, std::round(w.y() * 1e8) / 1e8}}}}});
        }
      }
      if (shown > 12) std::cout << "  ... and " << (shown - 12) << " more\n";
    }
    if (!a->out.empty()) {
      json fc = {{"type", "FeatureCollection"}, {"features", features}};
      WriteFileAtomic(a->out, fc.dump(-1) + "\n");
    }
    return kExitOk;
  };
}

}  // namespace indoorkit::cli
