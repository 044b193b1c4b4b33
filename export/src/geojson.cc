#include "indoorkit/export/geojson.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <map>
#include <sstream>

#include "indoorkit/navmodel/error.h"
#include "indoorkit/navmodel/io.h"

namespace indoorkit {

using json = nlohmann::json;

void GeoJsonOptions::Check() const { IK_CHECK(decimals >= 5 && decimals <= 12); }

namespace {

class Writer {
 public:
  Writer(const Georeference& g, const GeoJsonOptions& o) : g_(g), o_(o) {}

  std::string Coord(const Vec2& local, const std::string& element) const {
    if (!std::isfinite(local.x()) || !std::isfinite(local.y()))
      throw InputError("non-finite coordinate in " + element + ": refused, nothing written");
    const Vec2 ll = g_.Wgs84FromLocal(local);
    return "[" + FormatFixed(ll.x(), o_.decimals) + "," + FormatFixed(ll.y(), o_.decimals) + "]";
  }
  std::string RingText(const Ring& r, const std::string& element) const {
    std::string s = "[";
    for (const auto& p : r) s += Coord(p, element) + ",";
    s += Coord(r.front(), element) + "]";  // closed
    return s;
  }
  std::string PolygonGeom(const Polygon& p, const std::string& element) const {
    std::string s = "{\"type\":\"Polygon\",\"coordinates\":[" + RingText(p.outer, element);
    for (const auto& h : p.holes) s += "," + RingText(h, element);
    return s + "]}";
  }

 private:
  const Georeference& g_;
  const GeoJsonOptions& o_;
};

// Invalid UTF-8 (never from a parsed model, possibly from OCR) becomes U+FFFD, not a throw.
std::string Str(const std::string& s) { return json(s).dump(-1, ' ', false, json::error_handler_t::replace); }
std::string Num(double v) {
  if (!std::isfinite(v)) throw InputError("non-finite property value refused");
  return FormatFixed(v, 3);
}

}  // namespace

std::string BuildingToGeoJson(const Building& b, const GeoJsonOptions& opt) {
  opt.Check();
  if (!b.georeference)
    throw InputError("model is not georeferenced: GeoJSON needs WGS84 coordinates");
  Writer w(*b.georeference, opt);
  std::ostringstream os;
  os << "{\"type\":\"FeatureCollection\",\n\"features\":[\n";
  bool first = true;
  auto feature = [&](const std::string& geom, const std::string& props) {
    if (!first) os << ",\n";
    first = false;
    os << "{\"type\":\"Feature\",\"properties\":{" << props << "},\"geometry\":" << geom << "}";
  };
  if (!b.footprint.outer.empty()) {
    std::string props = "\"kind\":\"building\",\"id\":" + Str(b.id) + ",\"name\":" + Str(b.name);
    for (const auto& [k, v] : b.attributes) props += "," + Str(k) + ":" + Str(v);
    feature(w.PolygonGeom(b.footprint, "footprint"), props);
  }
  for (const auto& s : b.storeys) {
    const std::string lvl = std::to_string(s.index);
    if (!b.footprint.outer.empty())
      feature(w.PolygonGeom(b.footprint, "footprint"),
              "\"kind\":\"level\",\"id\":" + Str("level:" + lvl) + ",\"level\":" + lvl + ",\"name\":" +
                  Str(s.name) + ",\"elevation_m\":" + Num(s.elevation_m) + ",\"height_m\":" + Num(s.height_m) +
                  ",\"storey_height_m\":" + Num(s.height_m));
    for (const auto& sp : s.spaces) {
      std::string props = "\"kind\":" + Str(SpaceKindName(sp.kind)) + ",\"id\":" + Str(sp.id) + ",\"level\":" + lvl +
                          ",\"ref\":" + Str(sp.ref) + ",\"name\":" + Str(sp.name) + ",\"height_m\":" +
                          Num(s.height_m) + ",\"elevation_m\":" + Num(s.elevation_m) + ",\"area_m2\":" +
                          Num(Area(sp.polygon)) + ",\"source\":" + Str(SourceName(sp.provenance.source)) +
                          ",\"confidence\":" + Num(sp.provenance.confidence);
      feature(w.PolygonGeom(sp.polygon, "space " + sp.id), props);
    }
    if (opt.walls)
      for (const auto& wl : s.walls)
        feature("{\"type\":\"LineString\",\"coordinates\":[" + w.Coord(wl.start, "wall " + wl.id) + "," +
                    w.Coord(wl.end, "wall " + wl.id) + "]}",
                "\"kind\":\"wall\",\"id\":" + Str(wl.id) + ",\"level\":" + lvl + ",\"thickness_m\":" +
                    Num(wl.thickness_m) + ",\"exterior\":" + (wl.exterior ? "true" : "false") + ",\"height_m\":" +
                    Num(wl.height_m > 0 ? wl.height_m : s.height_m) + ",\"left_space\":" + Str(wl.left_space) +
                    ",\"right_space\":" + Str(wl.right_space));
    if (opt.openings)
      for (const auto& o : s.openings)
        feature("{\"type\":\"Point\",\"coordinates\":" + w.Coord(o.centre, "opening " + o.id) + "}",
                "\"kind\":" + Str(OpeningKindName(o.kind)) + ",\"id\":" + Str(o.id) + ",\"level\":" + lvl +
                    ",\"width_m\":" + Num(o.width_m) + ",\"height_m\":" + Num(o.height_m) + ",\"sill_m\":" +
                    Num(o.sill_m) + ",\"wall\":" + Str(o.wall) + ",\"space_a\":" + Str(o.space_a) +
                    ",\"space_b\":" + Str(o.space_b));
  }
  os << "\n]}\n";
  return os.str();
}

namespace {

[[noreturn]] void Fail(const std::string& path, const std::string& where, const std::string& what) {
  throw ParseError(path, where, what);
}

Vec2 LonLat(const json& c, const std::string& path, const std::string& where) {
  if (!c.is_array() || c.size() < 2 || !c[0].is_number() || !c[1].is_number())
    Fail(path, where, "expected a [lon, lat] position");
  const double lon = c[0].get<double>(), lat = c[1].get<double>();
  if (!std::isfinite(lon) || !std::isfinite(lat) || std::abs(lat) > 90 || std::abs(lon) > 180)
    Fail(path, where, "position out of range");
  return {lon, lat};
}

std::vector<Ring> Rings(const json& coords, const std::string& path, const std::string& where) {
  if (!coords.is_array()) Fail(path, where, "Polygon coordinates must be an array of rings");
  std::vector<Ring> out;
  for (size_t i = 0; i < coords.size(); ++i) {
    if (!coords[i].is_array()) Fail(path, where, "a ring must be an array of positions");
    Ring r;
    for (const auto& c : coords[i]) r.push_back(LonLat(c, path, where));
    if (r.size() >= 2 && (r.front() - r.back()).norm() == 0) r.pop_back();
    out.push_back(std::move(r));
  }
  return out;
}

std::string PropStr(const json& props, const char* key) {
  auto it = props.find(key);
  if (it == props.end() || it->is_null()) return {};
  if (it->is_string()) return it->get<std::string>();
  return it->dump();
}

double PropNum(const json& props, const char* key, double def) {
  auto it = props.find(key);
  return it != props.end() && it->is_number() ? it->get<double>() : def;
}

}  // namespace

Building BuildingFromGeoJson(const std::string& text, const std::string& path, Report* report) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    throw ParseError(path, "byte " + std::to_string(e.byte), "not valid JSON");
  }
  if (!root.is_object() || root.value("type", "") != "FeatureCollection")
    throw UnsupportedFormatError(path, "not a GeoJSON FeatureCollection");
  if (!root.contains("features") || !root["features"].is_array()) Fail(path, "/features", "missing features array");
  const json& feats = root["features"];

  // First pass: the origin.
  Vec2 sum(0, 0);
  size_t count = 0;
  std::optional<Vec2> building_origin;
  for (const auto& f : feats) {
    if (!f.is_object() || !f.contains("geometry") || !f["geometry"].is_object()) continue;
    const json& g = f["geometry"];
    if (g.value("type", "") != "Polygon" || !g.contains("coordinates")) continue;
    const auto rings = Rings(g["coordinates"], path, "feature");
    if (rings.empty()) continue;
    Vec2 m(0, 0);
    for (const auto& p : rings[0]) m += p;
    if (!rings[0].empty()) m /= double(rings[0].size());
    const json props = f.value("properties", json::object());
    if (PropStr(props, "kind") == "building" && !building_origin) building_origin = m;
    sum += m;
    ++count;
  }
  Building b;
  if (count == 0) {
    if (report)
      report->Add(Code::kEvalInvalidPrediction, Severity::kWarning, "read", "", "no polygon features in the file");
    return b;
  }
  const Vec2 o = building_origin ? *building_origin : Vec2(sum / double(count));
  b.georeference = Georeference::FromOrigin(o.y(), o.x());
  const Georeference& geo = *b.georeference;
  auto local_ring = [&](const Ring& r) {
    Ring out;
    for (const auto& p : r) out.push_back(geo.LocalFromWgs84(p));
    return out;
  };
  std::map<int, Storey> storeys;
  auto storey = [&](int lvl) -> Storey& {
    auto it = storeys.find(lvl);
    if (it == storeys.end()) {
      Storey s;
      s.index = lvl;
      s.height_m = 0;
      it = storeys.emplace(lvl, s).first;
    }
    return it->second;
  };
  for (size_t i = 0; i < feats.size(); ++i) {
    const std::string where = "feature " + std::to_string(i);
    const json& f = feats[i];
    if (!f.is_object()) Fail(path, where, "a feature must be an object");
    const json props = f.contains("properties") && f["properties"].is_object() ? f["properties"] : json::object();
    const std::string kind = PropStr(props, "kind");
    if (!f.contains("geometry") || !f["geometry"].is_object()) {
      if (report) report->Add(Code::kEvalInvalidPrediction, Severity::kWarning, "read", where, "feature without geometry skipped");
      continue;
    }
    const json& g = f["geometry"];
    const std::string gtype = g.value("type", "");
    const int lvl = props.contains("level") && props["level"].is_number_integer() ? props["level"].get<int>()
                    : props.contains("level") && props["level"].is_string() ? std::atoi(props["level"].get<std::string>().c_str())
                                                                             : 0;
    SpaceKind sk;
    OpeningKind ok;
    if (kind == "building" && gtype == "Polygon") {
      const auto rings = Rings(g["coordinates"], path, where);
      if (!rings.empty()) {
        b.footprint.outer = local_ring(rings[0]);
        for (size_t k = 1; k < rings.size(); ++k) b.footprint.holes.push_back(local_ring(rings[k]));
      }
      b.id = PropStr(props, "id");
      b.name = PropStr(props, "name");
    } else if (kind == "level") {
      Storey& s = storey(lvl);
      s.name = PropStr(props, "name");
      s.elevation_m = PropNum(props, "elevation_m", 0);
      s.height_m = PropNum(props, "storey_height_m", PropNum(props, "height_m", s.height_m));
    } else if (ParseSpaceKind(kind, &sk) && gtype == "Polygon") {
      const auto rings = Rings(g["coordinates"], path, where);
      if (rings.empty()) continue;
      Space sp;
      sp.id = PropStr(props, "id");
      if (sp.id.empty()) sp.id = "f" + std::to_string(i);
      sp.kind = sk;
      sp.ref = PropStr(props, "ref");
      sp.name = PropStr(props, "name");
      sp.polygon.outer = local_ring(rings[0]);
      for (size_t k = 1; k < rings.size(); ++k) sp.polygon.holes.push_back(local_ring(rings[k]));
      Storey& s = storey(lvl);
      if (s.height_m <= 0) s.height_m = PropNum(props, "height_m", 0);
      s.spaces.push_back(std::move(sp));
    } else if (ParseOpeningKind(kind, &ok) && gtype == "Point") {
      Opening o;
      o.id = PropStr(props, "id");
      o.kind = ok;
      o.centre = geo.LocalFromWgs84(LonLat(g["coordinates"], path, where));
      o.width_m = PropNum(props, "width_m", 0.9);
      o.height_m = PropNum(props, "height_m", 2.1);
      o.space_a = PropStr(props, "space_a");
      o.space_b = PropStr(props, "space_b");
      storey(lvl).openings.push_back(std::move(o));
    } else if (kind == "wall" && gtype == "LineString" && g["coordinates"].is_array() && g["coordinates"].size() >= 2) {
      Wall wl;
      wl.id = PropStr(props, "id");
      wl.start = geo.LocalFromWgs84(LonLat(g["coordinates"][0], path, where));
      wl.end = geo.LocalFromWgs84(LonLat(g["coordinates"][g["coordinates"].size() - 1], path, where));
      wl.thickness_m = PropNum(props, "thickness_m", 0.2);
      wl.exterior = props.value("exterior", false);
      storey(lvl).walls.push_back(std::move(wl));
    } else if (report) {
      report->Add(Code::kEvalInvalidPrediction, Severity::kInfo, "read", where,
                  "feature of kind \"" + kind + "\" with " + gtype + " geometry skipped");
    }
  }
  for (auto& [k, s] : storeys) {
    if (s.height_m <= 0) s.height_m = 3.0;
    b.storeys.push_back(std::move(s));
  }
  return b;
}

}  // namespace indoorkit
