// The walkable network (navmodel/graph.h) for routers and graph tools: GraphML (networkx,
// Gephi, yEd), GeoJSON nodes and edges, a pgRouting edge table as SQL, OSM footways with
// level tags.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "formats.h"
#include "indoorkit/navmodel/error.h"
#include "indoorkit/navmodel/graph.h"
#include "indoorkit/navmodel/io.h"
#include "indoorkit/navmodel/osm.h"
#include "shapes.h"
#include "xml_writer.h"

namespace indoorkit::exporter {

namespace {

NavGraph Graph(const Building& b, Report* report) {
  CheckFinite(b);
  NavGraph g = BuildNavGraph(b, {}, report);
  const bool doors = std::any_of(g.nodes.begin(), g.nodes.end(), [](const NavNode& n) { return n.kind == NodeKind::kDoor; });
  if (!doors) throw InputError("model " + b.id + " has no walkable network (no doors): no graph to export");
  return g;
}

std::string Num(double v, int decimals) { return FormatFixed(v, decimals); }
const char* Bool(bool v) { return v ? "true" : "false"; }

}  // namespace

void WriteGraphMl(const Building& b, const std::string& path, Report* report) {
  const NavGraph g = Graph(b, report);
  XmlWriter w(path);
  w.Start("graphml");
  w.Attr("xmlns", "http://graphml.graphdrawing.org/xmlns");
  w.Attr("xmlns:xsi", "http://www.w3.org/2001/XMLSchema-instance");
  w.Attr("xsi:schemaLocation", "http://graphml.graphdrawing.org/xmlns http://graphml.graphdrawing.org/xmlns/1.0/graphml.xsd");
  struct Key {
    const char* id;
    const char* for_;
    const char* name;
    const char* type;
  };
  const Key keys[] = {{"n_kind", "node", "kind", "string"},      {"n_x", "node", "x", "double"},
                      {"n_y", "node", "y", "double"},            {"n_z", "node", "z", "double"},
                      {"n_level", "node", "level", "int"},       {"n_space", "node", "space", "string"},
                      {"n_opening", "node", "opening", "string"}, {"n_exit", "node", "exit", "boolean"},
                      {"e_length", "edge", "length_m", "double"}, {"e_time", "edge", "time_s", "double"},
                      {"e_stairs", "edge", "stairs", "boolean"},  {"e_elevator", "edge", "elevator", "boolean"},
                      {"e_exit", "edge", "exit", "boolean"},      {"e_accessible", "edge", "accessible", "boolean"},
                      {"e_space", "edge", "space", "string"}};
  for (const auto& k : keys) {
    w.Start("key");
    w.Attr("id", k.id);
    w.Attr("for", k.for_);
    w.Attr("attr.name", k.name);
    w.Attr("attr.type", k.type);
    w.End();
  }
  w.Start("graph");
  w.Attr("id", b.id.empty() ? "building" : b.id);
  w.Attr("edgedefault", "undirected");
  auto data = [&](const char* key, const std::string& v) {
    w.Start("data");
    w.Attr("key", key);
    w.Text(v);
    w.End();
  };
  for (const auto& n : g.nodes) {
    w.Start("node");
    w.Attr("id", n.id);
    data("n_kind", NodeKindName(n.kind));
    data("n_x", Num(n.position.x(), 4));
    data("n_y", Num(n.position.y(), 4));
    data("n_z", Num(n.position.z(), 4));
    data("n_level", std::to_string(n.storey));
    if (!n.space.empty()) data("n_space", n.space);
    if (!n.opening.empty()) data("n_opening", n.opening);
    data("n_exit", Bool(n.exit));
    w.End();
  }
  for (size_t i = 0; i < g.edges.size(); ++i) {
    const NavEdge& e = g.edges[i];
    w.Start("edge");
    w.Attr("id", "e" + std::to_string(i));
    w.Attr("source", g.nodes[e.a].id);
    w.Attr("target", g.nodes[e.b].id);
    data("e_length", Num(e.length_m, 6));
    data("e_time", Num(e.time_s, 3));
    data("e_stairs", Bool(e.stairs));
    data("e_elevator", Bool(e.elevator));
    data("e_exit", Bool(e.exit));
    data("e_accessible", Bool(e.accessible));
    if (!e.space.empty()) data("e_space", e.space);
    w.End();
  }
  w.End();
  w.End();
  w.Commit();
}

void WriteGraphGeoJson(const Building& b, const std::string& path, Report* report) {
  using json = nlohmann::json;
  if (!b.georeference) throw InputError("model " + b.id + " is not georeferenced: GeoJSON needs WGS84 coordinates");
  const NavGraph g = Graph(b, report);
  auto ll = [&](const Vec3& p) {
    const Vec2 w = b.georeference->Wgs84FromLocal(Vec2(p.x(), p.y()));
    return json::array({std::round(w.x() * 1e8) / 1e8, std::round(w.y() * 1e8) / 1e8, std::round(p.z() * 1e3) / 1e3});
  };
  json features = json::array();
  for (const auto& n : g.nodes) {
    json p = {{"id", n.id}, {"kind", NodeKindName(n.kind)}, {"level", n.storey}, {"exit", n.exit}};
    if (!n.space.empty()) p["space"] = n.space;
    if (!n.opening.empty()) p["opening"] = n.opening;
    features.push_back({{"type", "Feature"}, {"properties", p}, {"geometry", {{"type", "Point"}, {"coordinates", ll(n.position)}}}});
  }
  for (size_t i = 0; i < g.edges.size(); ++i) {
    const NavEdge& e = g.edges[i];
    json p = {{"id", "e" + std::to_string(i)}, {"source", g.nodes[e.a].id}, {"target", g.nodes[e.b].id},
              {"length_m", std::round(e.length_m * 1e6) / 1e6}, {"time_s", std::round(e.time_s * 1e3) / 1e3},
              {"stairs", e.stairs}, {"elevator", e.elevator}, {"exit", e.exit}, {"accessible", e.accessible},
              {"level", g.nodes[e.a].storey}};
    if (g.nodes[e.a].storey != g.nodes[e.b].storey) p["level_to"] = g.nodes[e.b].storey;
    if (!e.space.empty()) p["space"] = e.space;
    features.push_back({{"type", "Feature"},
                        {"properties", p},
                        {"geometry", {{"type", "LineString"}, {"coordinates", json::array({ll(g.nodes[e.a].position), ll(g.nodes[e.b].position)})}}}});
  }
  json fc = {{"type", "FeatureCollection"}, {"features", features}};
  WriteFileAtomic(path, fc.dump(-1, ' ', false, json::error_handler_t::replace) + "\n");
}

void WritePgRouting(const Building& b, const std::string& path, Report* report) {
  const NavGraph g = Graph(b, report);
  const Frame frame = Frame::For(b, "pgrouting", report);
  const int srid = frame.projected() ? frame.georeference()->epsg() : 0;
  auto sql_text = [](const std::string& s) {
    std::string out = "'";
    for (char c : XmlSafeText(s)) {
      if (c == '\'') out += "''";
      else out += c;
    }
    return out + "'";
  };
  auto pt = [&](const Vec3& p) {
    const Vec3 q = frame.Map(p);
    return Num(q.x(), 3) + " " + Num(q.y(), 3) + " " + Num(q.z(), 3);
  };
  std::string s;
  s.reserve(g.edges.size() * 220 + g.nodes.size() * 120 + 4096);
  s += "-- IndoorKit walkable network of building " + XmlSafeText(b.id) + " for pgRouting.\n";
  s += "-- Load: psql -v ON_ERROR_STOP=1 -d DB -f this.sql ; route: SELECT * FROM pgr_dijkstra(\n";
  s += "--   'SELECT id, source, target, cost, reverse_cost FROM indoorkit_edges', <source id>, <target id>);\n";
  s += "-- cost = reverse_cost = length in metres; node ids are indoorkit_nodes.id (node_id: IndoorKit's id).\n";
  s += "-- Geometry in EPSG:" + std::to_string(srid) + (srid ? " (the model's projected CRS)" : " (local metres: not georeferenced)") + ".\n";
  s += "SET client_min_messages = warning;\nBEGIN;\nCREATE EXTENSION IF NOT EXISTS postgis;\nCREATE EXTENSION IF NOT EXISTS pgrouting;\n";
  s += "DROP TABLE IF EXISTS indoorkit_edges;\nDROP TABLE IF EXISTS indoorkit_nodes;\n";
  s += "CREATE TABLE indoorkit_nodes (id bigint PRIMARY KEY, node_id text NOT NULL UNIQUE, kind text NOT NULL, level integer NOT NULL, "
       "space text, opening text, exit boolean NOT NULL, geom geometry(PointZ, " + std::to_string(srid) + ") NOT NULL);\n";
  s += "CREATE TABLE indoorkit_edges (id bigint PRIMARY KEY, source bigint NOT NULL REFERENCES indoorkit_nodes(id), "
       "target bigint NOT NULL REFERENCES indoorkit_nodes(id), cost double precision NOT NULL, reverse_cost double precision NOT NULL, "
       "length_m double precision NOT NULL, time_s double precision NOT NULL, stairs boolean NOT NULL, elevator boolean NOT NULL, "
       "exit boolean NOT NULL, accessible boolean NOT NULL, space text, geom geometry(LineStringZ, " + std::to_string(srid) + ") NOT NULL);\n";
  const size_t batch = 500;
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    const NavNode& n = g.nodes[i];
    s += i % batch == 0 ? "INSERT INTO indoorkit_nodes (id, node_id, kind, level, space, opening, exit, geom) VALUES\n" : ",\n";
    s += "(" + std::to_string(i + 1) + ", " + sql_text(n.id) + ", '" + NodeKindName(n.kind) + "', " + std::to_string(n.storey) +
         ", " + (n.space.empty() ? "NULL" : sql_text(n.space)) + ", " + (n.opening.empty() ? "NULL" : sql_text(n.opening)) +
         ", " + Bool(n.exit) + ", ST_GeomFromText('POINT Z (" + pt(n.position) + ")', " + std::to_string(srid) + "))";
    if (i % batch == batch - 1 || i + 1 == g.nodes.size()) s += ";\n";
  }
  for (size_t i = 0; i < g.edges.size(); ++i) {
    const NavEdge& e = g.edges[i];
    s += i % batch == 0 ? "INSERT INTO indoorkit_edges (id, source, target, cost, reverse_cost, length_m, time_s, stairs, "
                          "elevator, exit, accessible, space, geom) VALUES\n"
                        : ",\n";
    const std::string len = Num(e.length_m, 6);
    s += "(" + std::to_string(i + 1) + ", " + std::to_string(e.a + 1) + ", " + std::to_string(e.b + 1) + ", " + len + ", " + len +
         ", " + len + ", " + Num(e.time_s, 3) + ", " + Bool(e.stairs) + ", " + Bool(e.elevator) + ", " + Bool(e.exit) + ", " +
         Bool(e.accessible) + ", " + (e.space.empty() ? "NULL" : sql_text(e.space)) + ", ST_GeomFromText('LINESTRING Z (" +
         pt(g.nodes[e.a].position) + ", " + pt(g.nodes[e.b].position) + ")', " + std::to_string(srid) + "))";
    if (i % batch == batch - 1 || i + 1 == g.edges.size()) s += ";\n";
  }
  s += "CREATE INDEX indoorkit_edges_source ON indoorkit_edges (source);\n";
  s += "CREATE INDEX indoorkit_edges_target ON indoorkit_edges (target);\nCOMMIT;\n";
  WriteFileAtomic(path, s);
}

void WriteOsmRouting(const Building& b, const std::string& path, Report* report) {
  if (!b.georeference) throw InputError("model " + b.id + " is not georeferenced: OSM needs WGS84 coordinates");
  const NavGraph g = Graph(b, report);
  OsmDocument doc;
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    const NavNode& n = g.nodes[i];
    const Vec2 ll = b.georeference->Wgs84FromLocal(Vec2(n.position.x(), n.position.y()));
    OsmTags t{{"level", std::to_string(n.storey)}, {"indoorkit:id", n.id}};
    if (n.kind == NodeKind::kDoor) {
      t["door"] = "yes";
      if (n.exit) t["entrance"] = "exit";
    }
    doc.nodes.push_back({-static_cast<int64_t>(i + 1), ll.y(), ll.x(), t});
  }
  for (size_t i = 0; i < g.edges.size(); ++i) {
    const NavEdge& e = g.edges[i];
    const int la = g.nodes[e.a].storey, lb = g.nodes[e.b].storey;
    OsmTags t{{"indoor", "yes"}};
    if (e.stairs) {
      t["highway"] = "steps";
      t["level"] = std::to_string(std::min(la, lb)) + ";" + std::to_string(std::max(la, lb));
      t["incline"] = la < lb ? "up" : "down";
    } else if (e.elevator) {
      t["highway"] = "footway";
      t["elevator"] = "yes";
      t["level"] = std::to_string(std::min(la, lb)) + ";" + std::to_string(std::max(la, lb));
    } else {
      t["highway"] = "footway";
      t["level"] = std::to_string(la);
    }
    if (!e.accessible) t["wheelchair"] = "no";
    t["length"] = Num(e.length_m, 2);
    doc.ways.push_back({-static_cast<int64_t>(g.nodes.size() + i + 1), {-static_cast<int64_t>(e.a + 1), -static_cast<int64_t>(e.b + 1)}, t});
  }
  WriteFileAtomic(path, OsmToXml(doc));
}

}  // namespace indoorkit::exporter
