#include "indoorkit/navmodel/io.h"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <unistd.h>

#include "indoorkit/navmodel/error.h"
#include "indoorkit/navmodel/report.h"

namespace indoorkit {

using json = nlohmann::json;

// ---------------------------------------------------------------- files

std::string ReadFileToString(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path, std::string("cannot open: ") + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw IoError(path, "read failed");
  return ss.str();
}

void WriteFileAtomic(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw IoError(path, std::string("cannot create: ") + std::strerror(errno));
  const size_t n = std::fwrite(content.data(), 1, content.size(), f);
  const bool ok = n == content.size() && std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
  const int err = errno;
  std::fclose(f);
  if (!ok) {
    std::remove(tmp.c_str());
    throw IoError(path, std::string("write failed: ") + std::strerror(err));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    std::remove(tmp.c_str());
    throw IoError(path, std::string("cannot rename temporary file: ") + std::strerror(e));
  }
}

namespace {

// Decodes one UTF-8 sequence at s[i]; returns its length, or 0 if it is invalid.
size_t DecodeUtf8(const std::string& s, size_t i, char32_t* cp) {
  const auto b = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  size_t n;
  char32_t v;
  if (c < 0x80) { *cp = c; return 1; }
  if ((c & 0xE0) == 0xC0) { n = 2; v = c & 0x1F; }
  else if ((c & 0xF0) == 0xE0) { n = 3; v = c & 0x0F; }
  else if ((c & 0xF8) == 0xF0) { n = 4; v = c & 0x07; }
  else return 0;
  if (i + n > s.size()) return 0;
  for (size_t k = 1; k < n; ++k) {
    if ((b(i + k) & 0xC0) != 0x80) return 0;
    v = (v << 6) | (b(i + k) & 0x3F);
  }
  // Overlong forms, surrogates and values beyond Unicode are invalid.
  if ((n == 2 && v < 0x80) || (n == 3 && v < 0x800) || (n == 4 && v < 0x10000) || v > 0x10FFFF ||
      (v >= 0xD800 && v <= 0xDFFF))
    return 0;
  *cp = v;
  return n;
}

bool XmlAllowed(char32_t c) {
  return c == 0x9 || c == 0xA || c == 0xD || (c >= 0x20 && c <= 0xD7FF) || (c >= 0xE000 && c <= 0xFFFD) ||
         (c >= 0x10000 && c <= 0x10FFFF);
}

}  // namespace

std::string XmlSafeText(const std::string& in, int* replaced) {
  std::string out;
  out.reserve(in.size());
  for (size_t i = 0; i < in.size();) {
    char32_t cp = 0;
    const size_t n = DecodeUtf8(in, i, &cp);
    if (n == 0 || !XmlAllowed(cp)) {
      out += "\xEF\xBF\xBD";  // U+FFFD
      if (replaced) ++*replaced;
      i += n == 0 ? 1 : n;
      continue;
    }
    out.append(in, i, n);
    i += n;
  }
  return out;
}


std::string FormatFixed(double value, int decimals) {
  IK_CHECK_MSG(std::isfinite(value), "non-finite number cannot be written");
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  std::string s(buf);
  // "-0.000" -> "0.000"
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s = s.substr(1);
  return s;
}

// ---------------------------------------------------------------- writing

namespace {

void RequireFinite(double v, const std::string& element) {
  if (!std::isfinite(v)) throw InputError("non-finite coordinate in " + element + ": refused");
}

json Point(const Vec2& p, const std::string& element) {
  RequireFinite(p.x(), element);
  RequireFinite(p.y(), element);
  return json::array({p.x(), p.y()});
}

json RingJson(const Ring& r, const std::string& element) {
  json a = json::array();
  for (const auto& p : r) a.push_back(Point(p, element));
  return a;
}

json PolygonJson(const Polygon& p, const std::string& element) {
  json holes = json::array();
  for (const auto& h : p.holes) holes.push_back(RingJson(h, element));
  return {{"outer", RingJson(p.outer, element)}, {"holes", holes}};
}

json ProvenanceJson(const Provenance& p) {
  return {{"source", SourceName(p.source)}, {"evidence", p.evidence}, {"confidence", p.confidence}};
}

json AttributesJson(const Attributes& a) {
  json o = json::object();
  for (const auto& [k, v] : a) o[k] = v;
  return o;
}

json StoreyJson(const Storey& s) {
  json j;
  j["index"] = s.index;
  j["name"] = s.name;
  j["elevation_m"] = s.elevation_m;
  j["height_m"] = s.height_m;
  j["attributes"] = AttributesJson(s.attributes);
  if (s.viewpoint)
    j["viewpoint"] = {{"position", Point(s.viewpoint->position, "viewpoint")},
                      {"facing_deg", s.viewpoint->facing_deg}};
  json spaces = json::array();
  for (const auto& sp : s.spaces)
    spaces.push_back({{"id", sp.id},
                      {"kind", SpaceKindName(sp.kind)},
                      {"polygon", PolygonJson(sp.polygon, "space " + sp.id)},
                      {"ref", sp.ref},
                      {"name", sp.name},
                      {"occupants", sp.occupants},
                      {"attributes", AttributesJson(sp.attributes)},
                      {"provenance", ProvenanceJson(sp.provenance)}});
  j["spaces"] = spaces;
  json walls = json::array();
  for (const auto& w : s.walls)
    walls.push_back({{"id", w.id},
                     {"start", Point(w.start, "wall " + w.id)},
                     {"end", Point(w.end, "wall " + w.id)},
                     {"thickness_m", w.thickness_m},
                     {"height_m", w.height_m},
                     {"exterior", w.exterior},
                     {"left_space", w.left_space},
                     {"right_space", w.right_space},
                     {"attributes", AttributesJson(w.attributes)},
                     {"provenance", ProvenanceJson(w.provenance)}});
  j["walls"] = walls;
  json openings = json::array();
  for (const auto& o : s.openings)
    openings.push_back({{"id", o.id},
                        {"kind", OpeningKindName(o.kind)},
                        {"wall", o.wall},
                        {"centre", Point(o.centre, "opening " + o.id)},
                        {"width_m", o.width_m},
                        {"height_m", o.height_m},
                        {"sill_m", o.sill_m},
                        {"space_a", o.space_a},
                        {"space_b", o.space_b},
                        {"attributes", AttributesJson(o.attributes)},
                        {"provenance", ProvenanceJson(o.provenance)}});
  j["openings"] = openings;
  json stairs = json::array();
  for (const auto& st : s.stairs)
    stairs.push_back({{"id", st.id},
                      {"space", st.space},
                      {"steps", st.steps},
                      {"riser_m", st.riser_m},
                      {"tread_m", st.tread_m},
                      {"from_storey", st.from_storey},
                      {"to_storey", st.to_storey},
                      {"provenance", ProvenanceJson(st.provenance)}});
  j["stairs"] = stairs;
  if (!s.escape_routes.empty()) {  // optional: only plans carry them
    json routes = json::array();
    for (const auto& r : s.escape_routes)
      routes.push_back({{"line", RingJson(r.line, "escape route")}, {"directed", r.directed},
                        {"provenance", ProvenanceJson(r.provenance)}});
    j["escape_routes"] = routes;
  }
  return j;
}

}  // namespace

std::string BuildingToJson(const Building& b) {
  json jb;
  jb["id"] = b.id;
  jb["name"] = b.name;
  jb["attributes"] = AttributesJson(b.attributes);
  jb["provenance"] = ProvenanceJson(b.provenance);
  if (b.georeference) {
    const auto& g = *b.georeference;
    jb["georeference"] = {{"origin_lat_deg", g.origin_lat_deg()},
                          {"origin_lon_deg", g.origin_lon_deg()},
                          {"origin_height_m", g.origin_height_m()},
                          {"crs", g.EpsgName()}};
  } else {
    jb["georeference"] = nullptr;
  }
  jb["footprint"] = PolygonJson(b.footprint, "footprint");
  json storeys = json::array();
  for (const auto& s : b.storeys) storeys.push_back(StoreyJson(s));
  jb["storeys"] = storeys;
  json root = {{"schema_version", kNativeSchemaVersion},
               {"format", "indoorkit"},
               {"building", jb}};
  return root.dump(1, ' ', false, json::error_handler_t::replace) + "\n";
}

void WriteBuilding(const Building& b, const std::string& path) {
  WriteFileAtomic(path, BuildingToJson(b));
}

// ---------------------------------------------------------------- reading

namespace {

// Walks a JSON document with the JSON-pointer path of the current node, so every error
// names where it is.
class Reader {
 public:
  Reader(const std::string& file, Report* report) : file_(file), report_(report) {}

  [[noreturn]] void Fail(const std::string& where, const std::string& what) const {
    throw ParseError(file_, where.empty() ? "/" : where, what);
  }

  const json& Field(const json& obj, const std::string& where, const char* key) const {
    auto it = obj.find(key);
    if (it == obj.end()) Fail(where, std::string("missing field \"") + key + "\"");
    return *it;
  }

  void KnownFields(const json& obj, const std::string& where,
                   std::initializer_list<const char*> keys) const {
    if (!report_) return;
    std::set<std::string> known(keys.begin(), keys.end());
    for (auto it = obj.begin(); it != obj.end(); ++it)
      if (!known.count(it.key()))
        report_->Add(Code::kNativeUnknownField, Severity::kWarning, "read", where,
                     "unknown field \"" + it.key() + "\" ignored");
  }

  const json& Object(const json& v, const std::string& where) const {
    if (!v.is_object()) Fail(where, "expected an object");
    return v;
  }
  const json& Array(const json& v, const std::string& where) const {
    if (!v.is_array()) Fail(where, "expected an array");
    return v;
  }
  double Number(const json& v, const std::string& where) const {
    if (!v.is_number()) Fail(where, "expected a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) Fail(where, "number is not finite");
    return d;
  }
  int Int(const json& v, const std::string& where) const {
    if (!v.is_number_integer()) Fail(where, "expected an integer");
    return v.get<int>();
  }
  std::string String(const json& v, const std::string& where) const {
    if (!v.is_string()) Fail(where, "expected a string");
    return v.get<std::string>();
  }
  bool Bool(const json& v, const std::string& where) const {
    if (!v.is_boolean()) Fail(where, "expected true or false");
    return v.get<bool>();
  }

  double NumberField(const json& o, const std::string& w, const char* k) const {
    return Number(Field(o, w, k), w + "/" + k);
  }
  double NumberFieldOr(const json& o, const std::string& w, const char* k, double d) const {
    return o.contains(k) ? NumberField(o, w, k) : d;
  }
  std::string StringFieldOr(const json& o, const std::string& w, const char* k) const {
    return o.contains(k) ? String(o.at(k), w + "/" + k) : std::string();
  }

  Vec2 Point(const json& v, const std::string& where) const {
    if (!v.is_array() || v.size() != 2) Fail(where, "expected [x, y]");
    return {Number(v[0], where + "/0"), Number(v[1], where + "/1")};
  }
  Ring RingOf(const json& v, const std::string& where) const {
    Array(v, where);
    Ring r;
    for (size_t i = 0; i < v.size(); ++i) r.push_back(Point(v[i], where + "/" + std::to_string(i)));
    return r;
  }
  Polygon PolygonOf(const json& v, const std::string& where) const {
    Object(v, where);
    KnownFields(v, where, {"outer", "holes"});
    Polygon p;
    p.outer = RingOf(Field(v, where, "outer"), where + "/outer");
    if (v.contains("holes")) {
      const auto& hs = Array(v.at("holes"), where + "/holes");
      for (size_t i = 0; i < hs.size(); ++i)
        p.holes.push_back(RingOf(hs[i], where + "/holes/" + std::to_string(i)));
    }
    return p;
  }
  Attributes AttributesOf(const json& o, const std::string& where) const {
    Attributes a;
    if (!o.contains("attributes")) return a;
    const auto& v = Object(o.at("attributes"), where + "/attributes");
    for (auto it = v.begin(); it != v.end(); ++it)
      a[it.key()] = String(it.value(), where + "/attributes/" + it.key());
    return a;
  }
  Provenance ProvenanceOf(const json& o, const std::string& where) const {
    Provenance p;
    if (!o.contains("provenance")) return p;
    const std::string w = where + "/provenance";
    const auto& v = Object(o.at("provenance"), w);
    KnownFields(v, w, {"source", "evidence", "confidence"});
    if (v.contains("source")) {
      const std::string s = String(v.at("source"), w + "/source");
      if (!ParseSource(s, &p.source)) Fail(w + "/source", "unknown source \"" + s + "\"");
    }
    if (v.contains("evidence")) {
      const auto& e = Array(v.at("evidence"), w + "/evidence");
      for (size_t i = 0; i < e.size(); ++i)
        p.evidence.push_back(String(e[i], w + "/evidence/" + std::to_string(i)));
    }
    p.confidence = NumberFieldOr(v, w, "confidence", 1.0);
    if (p.confidence < 0 || p.confidence > 1) Fail(w + "/confidence", "must be within 0..1");
    return p;
  }

  Storey StoreyOf(const json& v, const std::string& w) const;

 private:
  std::string file_;
  Report* report_;
};

Storey Reader::StoreyOf(const json& v, const std::string& w) const {
  Object(v, w);
  KnownFields(v, w, {"index", "name", "elevation_m", "height_m", "attributes", "viewpoint",
                     "spaces", "walls", "openings", "stairs", "escape_routes"});
  Storey s;
  s.index = Int(Field(v, w, "index"), w + "/index");
  s.name = StringFieldOr(v, w, "name");
  s.elevation_m = NumberFieldOr(v, w, "elevation_m", 0);
  s.height_m = NumberField(v, w, "height_m");
  s.attributes = AttributesOf(v, w);
  if (v.contains("viewpoint") && !v.at("viewpoint").is_null()) {
    const std::string vw = w + "/viewpoint";
    const auto& vp = Object(v.at("viewpoint"), vw);
    s.viewpoint = Viewpoint{Point(Field(vp, vw, "position"), vw + "/position"),
                            NumberField(vp, vw, "facing_deg")};
  }
  auto each = [&](const char* key, auto fn) {
    if (!v.contains(key)) return;
    const std::string aw = w + "/" + key;
    const auto& a = Array(v.at(key), aw);
    for (size_t i = 0; i < a.size(); ++i) {
      const std::string ew = aw + "/" + std::to_string(i);
      fn(Object(a[i], ew), ew);
    }
  };
  each("spaces", [&](const json& e, const std::string& ew) {
    KnownFields(e, ew, {"id", "kind", "polygon", "ref", "name", "occupants", "attributes",
                        "provenance"});
    Space sp;
    sp.id = String(Field(e, ew, "id"), ew + "/id");
    const std::string kind = String(Field(e, ew, "kind"), ew + "/kind");
    if (!ParseSpaceKind(kind, &sp.kind)) Fail(ew + "/kind", "unknown space kind \"" + kind + "\"");
    sp.polygon = PolygonOf(Field(e, ew, "polygon"), ew + "/polygon");
    sp.ref = StringFieldOr(e, ew, "ref");
    sp.name = StringFieldOr(e, ew, "name");
    sp.occupants = e.contains("occupants") ? Int(e.at("occupants"), ew + "/occupants") : -1;
    sp.attributes = AttributesOf(e, ew);
    sp.provenance = ProvenanceOf(e, ew);
    s.spaces.push_back(std::move(sp));
  });
  each("walls", [&](const json& e, const std::string& ew) {
    KnownFields(e, ew, {"id", "start", "end", "thickness_m", "height_m", "exterior",
                        "left_space", "right_space", "attributes", "provenance"});
    Wall wl;
    wl.id = String(Field(e, ew, "id"), ew + "/id");
    wl.start = Point(Field(e, ew, "start"), ew + "/start");
    wl.end = Point(Field(e, ew, "end"), ew + "/end");
    wl.thickness_m = NumberField(e, ew, "thickness_m");
    wl.height_m = NumberFieldOr(e, ew, "height_m", 0);
    wl.exterior = e.contains("exterior") ? Bool(e.at("exterior"), ew + "/exterior") : false;
    wl.left_space = StringFieldOr(e, ew, "left_space");
    wl.right_space = StringFieldOr(e, ew, "right_space");
    wl.attributes = AttributesOf(e, ew);
    wl.provenance = ProvenanceOf(e, ew);
    s.walls.push_back(std::move(wl));
  });
  each("openings", [&](const json& e, const std::string& ew) {
    KnownFields(e, ew, {"id", "kind", "wall", "centre", "width_m", "height_m", "sill_m",
                        "space_a", "space_b", "attributes", "provenance"});
    Opening o;
    o.id = String(Field(e, ew, "id"), ew + "/id");
    const std::string kind = String(Field(e, ew, "kind"), ew + "/kind");
    if (!ParseOpeningKind(kind, &o.kind)) Fail(ew + "/kind", "unknown opening kind \"" + kind + "\"");
    o.wall = StringFieldOr(e, ew, "wall");
    o.centre = Point(Field(e, ew, "centre"), ew + "/centre");
    o.width_m = NumberField(e, ew, "width_m");
    o.height_m = NumberFieldOr(e, ew, "height_m", 2.1);
    o.sill_m = NumberFieldOr(e, ew, "sill_m", 0);
    o.space_a = StringFieldOr(e, ew, "space_a");
    o.space_b = StringFieldOr(e, ew, "space_b");
    o.attributes = AttributesOf(e, ew);
    o.provenance = ProvenanceOf(e, ew);
    s.openings.push_back(std::move(o));
  });
  each("stairs", [&](const json& e, const std::string& ew) {
    KnownFields(e, ew, {"id", "space", "steps", "riser_m", "tread_m", "from_storey",
                        "to_storey", "provenance"});
    Stair st;
    st.id = String(Field(e, ew, "id"), ew + "/id");
    st.space = String(Field(e, ew, "space"), ew + "/space");
    st.steps = Int(Field(e, ew, "steps"), ew + "/steps");
    st.riser_m = NumberField(e, ew, "riser_m");
    st.tread_m = NumberFieldOr(e, ew, "tread_m", 0.29);
    st.from_storey = Int(Field(e, ew, "from_storey"), ew + "/from_storey");
    st.to_storey = Int(Field(e, ew, "to_storey"), ew + "/to_storey");
    st.provenance = ProvenanceOf(e, ew);
    s.stairs.push_back(std::move(st));
  });
  each("escape_routes", [&](const json& e, const std::string& ew) {
    KnownFields(e, ew, {"line", "directed", "provenance"});
    EscapeRoute r;
    r.line = RingOf(Field(e, ew, "line"), ew + "/line");
    if (e.contains("directed")) r.directed = e.at("directed").is_boolean() && e.at("directed").get<bool>();
    r.provenance = ProvenanceOf(e, ew);
    s.escape_routes.push_back(std::move(r));
  });
  return s;
}

}  // namespace

Building BuildingFromJson(const std::string& text, const std::string& path, Report* report) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    // e.byte is the position of the error.
    throw ParseError(path, "byte " + std::to_string(e.byte), "not valid JSON");
  }
  Reader r(path, report);
  r.Object(root, "");
  if (!root.contains("schema_version"))
    throw UnsupportedFormatError(path, "not an IndoorKit model (no \"schema_version\")");
  const std::string version = r.String(root.at("schema_version"), "/schema_version");
  if (version.substr(0, version.find('.')) != "1")
    throw UnsupportedFormatError(path, "schema_version " + version + " is not supported (reads 1.x)");
  r.KnownFields(root, "", {"schema_version", "format", "building"});
  const auto& jb = r.Object(r.Field(root, "", "building"), "/building");
  const std::string w = "/building";
  r.KnownFields(jb, w, {"id", "name", "attributes", "provenance", "georeference", "footprint",
                        "storeys"});
  Building b;
  b.id = r.StringFieldOr(jb, w, "id");
  b.name = r.StringFieldOr(jb, w, "name");
  b.attributes = r.AttributesOf(jb, w);
  b.provenance = r.ProvenanceOf(jb, w);
  if (jb.contains("georeference") && !jb.at("georeference").is_null()) {
    const std::string gw = w + "/georeference";
    const auto& g = r.Object(jb.at("georeference"), gw);
    r.KnownFields(g, gw, {"origin_lat_deg", "origin_lon_deg", "origin_height_m", "crs"});
    const double lat = r.NumberField(g, gw, "origin_lat_deg");
    const double lon = r.NumberField(g, gw, "origin_lon_deg");
    const double h = r.NumberFieldOr(g, gw, "origin_height_m", 0);
    if (lat < -90 || lat > 90 || lon < -180 || lon > 180)
      r.Fail(gw, "origin out of range");
    b.georeference = Georeference::FromOrigin(lat, lon, h);
  }
  if (jb.contains("footprint")) b.footprint = r.PolygonOf(jb.at("footprint"), w + "/footprint");
  const auto& storeys = r.Array(r.Field(jb, w, "storeys"), w + "/storeys");
  for (size_t i = 0; i < storeys.size(); ++i)
    b.storeys.push_back(r.StoreyOf(storeys[i], w + "/storeys/" + std::to_string(i)));
  return b;
}

Building ReadBuilding(const std::string& path, Report* report) {
  return BuildingFromJson(ReadFileToString(path), path, report);
}

}  // namespace indoorkit
