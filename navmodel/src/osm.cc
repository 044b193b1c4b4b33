#include "indoorkit/navmodel/osm.h"

#include <libxml/xmlreader.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <set>
#include <sstream>
#include <unordered_map>

#include "indoorkit/navmodel/error.h"
#include "indoorkit/navmodel/georef.h"
#include "indoorkit/navmodel/io.h"

namespace indoorkit {

void OsmReadOptions::Check() const {
  IK_CHECK_GE(close_gap_m, 0);
  IK_CHECK_GE(min_area_m2, 0);
}

namespace {

constexpr const char* kStage = "osm";

Vec2 MeanLonLat(const std::vector<GeoPolygon>& parts) {
  Vec2 m(0, 0);
  size_t n = 0;
  for (const auto& p : parts)
    for (const auto& v : p.outer) {
      m += v;
      ++n;
    }
  return n ? Vec2(m / double(n)) : m;
}

struct RawWay {
  int64_t id;
  std::vector<int64_t> nodes;
  OsmTags tags;
};
struct RawMember {
  std::string type, role;
  int64_t ref;
};
struct RawRelation {
  int64_t id;
  std::vector<RawMember> members;
  OsmTags tags;
};

struct ParseState {
  std::unordered_map<int64_t, Vec2> nodes;  // lon, lat
  std::vector<OsmDoor> doors;
  std::vector<RawWay> ways;
  std::vector<RawRelation> relations;
  std::optional<Box2> bounds;
  size_t node_elements = 0;
};

std::string Attr(xmlTextReaderPtr r, const char* name) {
  xmlChar* v = xmlTextReaderGetAttribute(r, BAD_CAST name);
  if (!v) return {};
  std::string s(reinterpret_cast<const char*>(v));
  xmlFree(v);
  return s;
}

bool ParseInt64(const std::string& s, int64_t* out) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (errno || *end) return false;
  *out = v;
  return true;
}

bool ParseDouble(const std::string& s, double* out) {
  if (s.empty()) return false;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (*end || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

struct ErrorCapture {
  std::string message;
  int line = 0;
};

void CaptureError(void* ctx, xmlErrorPtr err) {
  auto* cap = static_cast<ErrorCapture*>(ctx);
  if (!err || !cap->message.empty()) return;
  if (err->level < XML_ERR_ERROR) return;
  cap->message = err->message ? err->message : "XML error";
  while (!cap->message.empty() && (cap->message.back() == '\n' || cap->message.back() == ' '))
    cap->message.pop_back();
  cap->line = err->line;
}

void Parse(const std::string& xml, const std::string& name, Report* report, ParseState* st) {
  // NONET: never fetch anything; no NOENT: entities are not substituted; no DTDLOAD.
  const int flags = XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING | XML_PARSE_NOCDATA;
  xmlTextReaderPtr r = xmlReaderForMemory(xml.data(), int(xml.size()), nullptr, nullptr, flags);
  if (!r) throw ParseError(name, "", "cannot start the XML parser");
  ErrorCapture cap;
  xmlTextReaderSetStructuredErrorHandler(r, CaptureError, &cap);
  struct Closer {
    xmlTextReaderPtr r;
    ~Closer() { xmlFreeTextReader(r); }
  } closer{r};

  bool seen_root = false;
  enum { kNone, kNode, kWay, kRelation } current = kNone;
  int64_t cur_id = 0;
  Vec2 cur_ll(0, 0);
  bool cur_ll_ok = false;
  OsmTags cur_tags;
  std::vector<int64_t> cur_nds;
  std::vector<RawMember> cur_members;

  auto finish = [&]() {
    if (current == kNode) {
      if (cur_ll_ok) {
        st->nodes[cur_id] = cur_ll;
        if (cur_tags.count("door") || cur_tags.count("entrance"))
          st->doors.push_back(OsmDoor{cur_id, cur_ll, cur_tags});
      }
    } else if (current == kWay) {
      st->ways.push_back(RawWay{cur_id, std::move(cur_nds), std::move(cur_tags)});
    } else if (current == kRelation) {
      st->relations.push_back(RawRelation{cur_id, std::move(cur_members), std::move(cur_tags)});
    }
    current = kNone;
    cur_tags.clear();
    cur_nds.clear();
    cur_members.clear();
  };

  int ret;
  while ((ret = xmlTextReaderRead(r)) == 1) {
    const int type = xmlTextReaderNodeType(r);
    const int depth = xmlTextReaderDepth(r);
    const char* el = reinterpret_cast<const char*>(xmlTextReaderConstLocalName(r));
    const std::string elname = el ? el : "";
    if (type == XML_READER_TYPE_DOCUMENT_TYPE) continue;
    if (type == XML_READER_TYPE_END_ELEMENT) {
      if (depth == 1) finish();
      continue;
    }
    if (type != XML_READER_TYPE_ELEMENT) continue;
    const bool empty = xmlTextReaderIsEmptyElement(r);
    const std::string line = "line " + std::to_string(xmlTextReaderGetParserLineNumber(r));
    if (depth == 0) {
      if (elname != "osm") throw ParseError(name, line, "root element is <" + elname + ">, not <osm>");
      const std::string version = Attr(r, "version");
      if (!version.empty() && version != "0.6")
        throw UnsupportedFormatError(name, "OSM XML version " + version + " (reads 0.6)");
      seen_root = true;
      continue;
    }
    if (depth == 1) {
      finish();
      if (elname == "bounds") {
        double a, b, c, d;
        if (ParseDouble(Attr(r, "minlon"), &a) && ParseDouble(Attr(r, "minlat"), &b) &&
            ParseDouble(Attr(r, "maxlon"), &c) && ParseDouble(Attr(r, "maxlat"), &d))
          st->bounds = Box2{Vec2(a, b), Vec2(c, d)};
        continue;
      }
      const bool is_node = elname == "node", is_way = elname == "way", is_rel = elname == "relation";
      if (!is_node && !is_way && !is_rel) continue;
      if (!ParseInt64(Attr(r, "id"), &cur_id))
        throw ParseError(name, line, "<" + elname + "> without a valid id");
      current = is_node ? kNode : is_way ? kWay : kRelation;
      if (is_node) {
        ++st->node_elements;
        double lat, lon;
        cur_ll_ok = ParseDouble(Attr(r, "lat"), &lat) && ParseDouble(Attr(r, "lon"), &lon) &&
                    lat >= -90 && lat <= 90 && lon >= -180 && lon <= 180;
        if (cur_ll_ok) {
          cur_ll = Vec2(lon, lat);
        } else if (Attr(r, "action") != "delete" && Attr(r, "visible") != "false") {
          if (report)
            report->Add(Code::kOsmBadCoordinate, Severity::kWarning, kStage,
                        "node:" + std::to_string(cur_id),
                        line + ": missing or out-of-range lat/lon; node dropped");
        }
      }
      if (empty) finish();
      continue;
    }
    if (depth == 2 && current != kNone) {
      if (elname == "tag") {
        cur_tags[Attr(r, "k")] = Attr(r, "v");
      } else if (elname == "nd" && current == kWay) {
        int64_t ref;
        if (ParseInt64(Attr(r, "ref"), &ref)) cur_nds.push_back(ref);
      } else if (elname == "member" && current == kRelation) {
        int64_t ref;
        if (ParseInt64(Attr(r, "ref"), &ref))
          cur_members.push_back(RawMember{Attr(r, "type"), Attr(r, "role"), ref});
      }
    }
  }
  if (ret != 0) {
    const std::string msg = cap.message.empty() ? "malformed XML" : cap.message;
    throw ParseError(name, cap.line ? "line " + std::to_string(cap.line) : "", msg);
  }
  if (!seen_root) throw ParseError(name, "", "no <osm> element (empty or not OSM XML)");
  finish();
}

// A ring of lon/lat vertices built from way node lists, or failure.
struct Assembly {
  std::vector<Ring> rings;        // closed, without closing repeat
  std::vector<std::string> roles; // role of the first way of each ring
};

std::vector<Vec2> Resolve(const RawWay& w, const ParseState& st, Report* report,
                          std::vector<int64_t>* ids) {
  std::vector<Vec2> pts;
  size_t missing = 0;
  for (int64_t n : w.nodes) {
    auto it = st.nodes.find(n);
    if (it == st.nodes.end()) {
      ++missing;
      continue;
    }
    pts.push_back(it->second);
    ids->push_back(n);
  }
  if (missing && report)
    report->Add(Code::kOsmMissingNode, Severity::kWarning, kStage, "way:" + std::to_string(w.id),
                std::to_string(missing) + " of " + std::to_string(w.nodes.size()) +
                    " nodes are missing from the file; the way is assembled without them");
  return pts;
}

double GapMetres(const Vec2& a, const Vec2& b) {
  return GeodesicDistanceM(a.y(), a.x(), b.y(), b.x());
}

// Joins way segments into closed rings by their end nodes.
Assembly AssembleRings(const std::vector<const RawWay*>& ways,
                       const std::vector<std::string>& roles, const ParseState& st,
                       const OsmReadOptions& opt, const std::string& element, Report* report) {
  struct Seg {
    std::vector<int64_t> ids;
    std::vector<Vec2> pts;
    std::string role;
    int64_t way;
  };
  std::vector<Seg> segs;
  for (size_t i = 0; i < ways.size(); ++i) {
    Seg s;
    s.pts = Resolve(*ways[i], st, report, &s.ids);
    s.role = roles[i];
    s.way = ways[i]->id;
    if (s.pts.size() >= 2) {
      segs.push_back(std::move(s));
    } else if (report) {
      report->Add(Code::kOsmDegenerateRing, Severity::kWarning, kStage, element,
                  "way " + std::to_string(ways[i]->id) + " has " + std::to_string(s.pts.size()) +
                      " usable node(s); dropped");
    }
  }
  Assembly out;
  std::vector<bool> used(segs.size(), false);
  for (size_t start = 0; start < segs.size(); ++start) {
    if (used[start]) continue;
    used[start] = true;
    std::vector<int64_t> ids = segs[start].ids;
    std::vector<Vec2> pts = segs[start].pts;
    std::string role = segs[start].role;
    bool extended = true;
    while (ids.front() != ids.back() && extended) {
      extended = false;
      for (size_t j = 0; j < segs.size(); ++j) {
        if (used[j]) continue;
        const auto& s = segs[j];
        if (s.ids.front() == ids.back()) {
          ids.insert(ids.end(), s.ids.begin() + 1, s.ids.end());
          pts.insert(pts.end(), s.pts.begin() + 1, s.pts.end());
        } else if (s.ids.back() == ids.back()) {
          ids.insert(ids.end(), s.ids.rbegin() + 1, s.ids.rend());
          pts.insert(pts.end(), s.pts.rbegin() + 1, s.pts.rend());
        } else {
          continue;
        }
        used[j] = true;
        extended = true;
        break;
      }
    }
    if (ids.front() != ids.back()) {
      const double gap = GapMetres(pts.front(), pts.back());
      if (gap <= opt.close_gap_m && pts.size() >= 3) {
        if (report)
          report->Add(Code::kOsmRingRepaired, Severity::kWarning, kStage, element,
                      "ring starting at way " + std::to_string(segs[start].way) +
                          " was open by " + FormatFixed(gap, 2) + " m and has been closed");
      } else {
        if (report)
          report->Add(Code::kOsmUnclosedRing, Severity::kWarning, kStage, element,
                      "ring starting at way " + std::to_string(segs[start].way) +
                          " does not close (gap " + FormatFixed(gap, 1) + " m); dropped");
        continue;
      }
    } else {
      pts.pop_back();
    }
    Ring ring = RemoveDuplicateVertices(pts, 0);
    // Area in square metres on the local scale of the ring (degrees are not square).
    const double m_per_deg = 111319.49;
    const double area_m2 = ring.empty() ? 0
        : std::abs(SignedArea(ring)) * m_per_deg * m_per_deg * std::cos(ring[0].y() * M_PI / 180);
    if (ring.size() < 3 || area_m2 < opt.min_area_m2) {
      if (report)
        report->Add(Code::kOsmDegenerateRing, Severity::kWarning, kStage, element,
                    "a ring has " + std::to_string(ring.size()) + " distinct nodes and " +
                        FormatFixed(area_m2, 2) + " m2; dropped");
      continue;
    }
    out.rings.push_back(std::move(ring));
    out.roles.push_back(role);
  }
  return out;
}

// Outer rings (even nesting depth) with their holes (odd depth, directly inside).
std::vector<GeoPolygon> RingsToPolygons(const Assembly& a, const std::string& element,
                                        Report* report) {
  const size_t n = a.rings.size();
  std::vector<double> area(n);
  for (size_t i = 0; i < n; ++i) area[i] = std::abs(SignedArea(a.rings[i]));
  std::vector<int> depth(n, 0), parent(n, -1);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) {
      if (i == j || area[j] <= area[i]) continue;
      if (PointInRing(a.rings[i][0], a.rings[j])) {
        ++depth[i];
        if (parent[i] < 0 || area[j] < area[size_t(parent[i])]) parent[i] = int(j);
      }
    }
  std::vector<GeoPolygon> polys;
  std::vector<int> poly_of(n, -1);
  std::vector<size_t> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t x, size_t y) { return depth[x] < depth[y]; });
  for (size_t i : order) {
    const bool outer = depth[i] % 2 == 0;
    const std::string& role = a.roles[i];
    if (report && !role.empty() && role != (outer ? "outer" : "inner"))
      report->Add(Code::kOsmRoleMismatch, Severity::kInfo, kStage, element,
                  "a ring with role \"" + role + "\" is " + (outer ? "an outer" : "an inner") +
                      " ring by containment; taken as " + (outer ? "outer" : "inner"));
    Ring r = a.rings[i];
    if (outer) {
      if (SignedArea(r) < 0) std::reverse(r.begin(), r.end());
      if (depth[i] > 0 && report)
        report->Add(Code::kOsmNestedOuter, Severity::kInfo, kStage, element,
                    "an outer ring lies inside a hole; kept as its own part");
      poly_of[i] = int(polys.size());
      polys.push_back(GeoPolygon{std::move(r), {}});
    } else {
      if (SignedArea(r) > 0) std::reverse(r.begin(), r.end());
      const int p = parent[i] >= 0 ? poly_of[size_t(parent[i])] : -1;
      if (p >= 0) polys[size_t(p)].holes.push_back(std::move(r));
    }
  }
  return polys;
}

bool IsBuildingTag(const OsmTags& t) {
  auto it = t.find("building");
  return it != t.end() && it->second != "no";
}

std::string IndoorKind(const OsmTags& t) {
  auto bp = t.find("buildingpart");
  if (bp != t.end()) {
    if (bp->second == "verticalpassage") {
      auto vp = t.find("buildingpart:verticalpassage");
      return vp != t.end() && vp->second == "elevator" ? "elevator" : "stairs";
    }
    return bp->second;  // room, corridor, hall, ...
  }
  auto in = t.find("indoor");
  if (in != t.end() && (in->second == "room" || in->second == "corridor" || in->second == "area"))
    return t.count("stairs") ? "stairs" : in->second;
  return {};
}

}  // namespace

Polygon LocalPolygon(const GeoPolygon& g, const Georeference& geo) {
  Polygon p;
  for (const auto& v : g.outer) p.outer.push_back(geo.LocalFromWgs84(v));
  for (const auto& h : g.holes) {
    p.holes.emplace_back();
    for (const auto& v : h) p.holes.back().push_back(geo.LocalFromWgs84(v));
  }
  return p;
}

double OsmBuilding::AreaM2() const {
  if (parts.empty()) return 0;
  const Vec2 c = MeanLonLat(parts);
  const auto geo = Georeference::FromOrigin(c.y(), c.x());
  double a = 0;
  for (const auto& p : parts) a += Area(LocalPolygon(p, geo));
  return a;
}

Vec2 OsmBuilding::CentroidLonLat() const {
  if (parts.empty()) return Vec2(0, 0);
  const Vec2 c = MeanLonLat(parts);
  const auto geo = Georeference::FromOrigin(c.y(), c.x());
  Vec2 m(0, 0);
  double total = 0;
  for (const auto& p : parts) {
    const Polygon lp = LocalPolygon(p, geo);
    const double a = Area(lp);
    m += a * Centroid(lp);
    total += a;
  }
  return total > 0 ? geo.Wgs84FromLocal(Vec2(m / total)) : c;
}

OsmData ReadOsmFromString(const std::string& xml, const std::string& name,
                          const OsmReadOptions& opt, Report* report) {
  opt.Check();
  ParseState st;
  Parse(xml, name, report, &st);
  OsmData data;
  data.source = name;
  data.bounds = st.bounds;
  data.node_count = st.node_elements;
  data.way_count = st.ways.size();
  data.relation_count = st.relations.size();
  data.doors = st.doors;
  std::sort(data.doors.begin(), data.doors.end(),
            [](const OsmDoor& a, const OsmDoor& b) { return a.osm_id < b.osm_id; });

  std::unordered_map<int64_t, const RawWay*> way_by_id;
  for (const auto& w : st.ways) way_by_id[w.id] = &w;

  for (const auto& w : st.ways) {
    const bool building = IsBuildingTag(w.tags);
    const std::string indoor = IndoorKind(w.tags);
    if (!building && indoor.empty()) continue;
    const std::string element = "way:" + std::to_string(w.id);
    Assembly a = AssembleRings({&w}, {""}, st, opt, element, report);
    if (a.rings.empty()) {
      if (building) data.dropped_buildings.push_back("way/" + std::to_string(w.id));
      continue;
    }
    Ring r = a.rings[0];
    if (SignedArea(r) < 0) std::reverse(r.begin(), r.end());
    if (building) {
      OsmBuilding b{"way", w.id, w.tags, {GeoPolygon{r, {}}}, "osm"};
      data.buildings.push_back(std::move(b));
    } else {
      data.indoor_parts.push_back(OsmIndoorPart{w.id, w.tags, GeoPolygon{r, {}}, indoor});
    }
  }
  for (const auto& rel : st.relations) {
    auto type = rel.tags.find("type");
    const bool mp = type != rel.tags.end() && type->second == "multipolygon";
    const bool building = mp && IsBuildingTag(rel.tags);
    const std::string indoor = mp && !building ? IndoorKind(rel.tags) : std::string();
    if (!building && indoor.empty()) continue;
    const std::string element = "relation:" + std::to_string(rel.id);
    std::vector<const RawWay*> members;
    std::vector<std::string> roles;
    for (const auto& m : rel.members) {
      if (m.type != "way") continue;
      auto it = way_by_id.find(m.ref);
      if (it == way_by_id.end()) {
        if (report)
          report->Add(Code::kOsmMissingMember, Severity::kWarning, kStage, element,
                      "member way " + std::to_string(m.ref) + " is not in the file");
        continue;
      }
      members.push_back(it->second);
      roles.push_back(m.role);
    }
    Assembly a = AssembleRings(members, roles, st, opt, element, report);
    auto polys = RingsToPolygons(a, element, report);
    if (polys.empty()) {
      if (report)
        report->Add(Code::kOsmDegenerateRing, Severity::kWarning, kStage, element,
                    std::string("no closed outer ring could be assembled; ") + (building ? "building" : "indoor part") +
                        " dropped");
      if (building) data.dropped_buildings.push_back("relation/" + std::to_string(rel.id));
      continue;
    }
    if (!building) {
      // An indoor multipolygon (a ring corridor round a core): one part per outer ring.
      for (auto& p : polys) data.indoor_parts.push_back(OsmIndoorPart{rel.id, rel.tags, std::move(p), indoor});
      continue;
    }
    data.buildings.push_back(OsmBuilding{"relation", rel.id, rel.tags, std::move(polys), "osm"});
  }
  std::sort(data.indoor_parts.begin(), data.indoor_parts.end(),
            [](const OsmIndoorPart& a, const OsmIndoorPart& b) { return a.osm_id < b.osm_id; });

  if (data.buildings.empty()) {
    // IndoorOSM level outline (level + level:usage / indoor=level), the shell of the floor.
    for (const auto& w : st.ways) {
      auto in = w.tags.find("indoor");
      const bool outline = (w.tags.count("level") && IndoorKind(w.tags).empty() &&
                            (w.tags.count("level:usage") || w.tags.count("height"))) ||
                           (in != w.tags.end() && in->second == "level");
      if (!outline) continue;
      const std::string element = "way:" + std::to_string(w.id);
      Assembly a = AssembleRings({&w}, {""}, st, opt, element, report);
      if (a.rings.empty()) continue;
      Ring r = a.rings[0];
      if (SignedArea(r) < 0) std::reverse(r.begin(), r.end());
      data.buildings.push_back(OsmBuilding{"way", w.id, w.tags, {GeoPolygon{r, {}}}, "indoor-outline"});
      if (report)
        report->Add(Code::kOsmIndoorOutlineUsed, Severity::kInfo, kStage, element,
                    "no building=* in the file; the indoor level outline is used as the shell");
    }
  }
  std::sort(data.buildings.begin(), data.buildings.end(),
            [](const OsmBuilding& a, const OsmBuilding& b) {
              return a.osm_type != b.osm_type ? a.osm_type > b.osm_type : a.osm_id < b.osm_id;
            });
  if (data.buildings.empty() && report)
    report->Add(Code::kOsmNoBuildings, Severity::kWarning, kStage, "",
                "the file has no building=* way or relation");
  return data;
}

OsmData ReadOsm(const std::string& path, const OsmReadOptions& opt, Report* report) {
  return ReadOsmFromString(ReadFileToString(path), path, opt, report);
}

const OsmBuilding& SelectBuildingById(const OsmData& data, const std::string& id) {
  std::string type, num = id;
  const auto slash = id.find('/');
  if (slash != std::string::npos) {
    type = id.substr(0, slash);
    num = id.substr(slash + 1);
  }
  int64_t n;
  if (!ParseInt64(num, &n)) throw InputError("building id \"" + id + "\" is not a number");
  for (const char* t : {"way", "relation"}) {
    if (!type.empty() && type != t) continue;
    for (const auto& b : data.buildings)
      if (b.osm_type == t && b.osm_id == n) return b;
  }
  throw InputError("no building with id " + id + " in the file (" +
                   std::to_string(data.buildings.size()) + " buildings)");
}

const OsmBuilding& SelectBuildingNear(const OsmData& data, double lat, double lon,
                                      double max_distance_m) {
  if (data.buildings.empty()) throw InputError("the file has no buildings");
  const auto geo = Georeference::FromOrigin(lat, lon);
  const OsmBuilding* best = nullptr;
  double best_d = std::numeric_limits<double>::infinity();
  for (const auto& b : data.buildings)
    for (const auto& part : b.parts) {
      const Polygon lp = LocalPolygon(part, geo);
      if (PointInPolygon(Vec2(0, 0), lp)) return b;
      const double d = DistanceToBoundary(Vec2(0, 0), lp);
      if (d < best_d) {
        best_d = d;
        best = &b;
      }
    }
  if (best && best_d <= max_distance_m) return *best;
  std::ostringstream os;
  os << "no building contains " << FormatFixed(lat, 6) << "," << FormatFixed(lon, 6)
     << "; the nearest, " << best->Key() << ", is " << FormatFixed(best_d, 0)
     << " m away (limit " << FormatFixed(max_distance_m, 0) << " m)";
  throw InputError(os.str());
}

namespace {
std::string XmlAttrEscape(const std::string& raw) {
  const std::string s = XmlSafeText(raw);
  std::string out;
  for (unsigned char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      case '\t': out += "&#9;"; break;
      case '\n': out += "&#10;"; break;
      case '\r': out += "&#13;"; break;
      default:
        if (c < 0x20) out += "&#xFFFD;";  // not representable in XML 1.0
        else out += char(c);
    }
  }
  return out;
}
void WriteTags(std::ostringstream& os, const OsmTags& tags) {
  for (const auto& [k, v] : tags)
    os << "    <tag k=\"" << XmlAttrEscape(k) << "\" v=\"" << XmlAttrEscape(v) << "\"/>\n";
}
}  // namespace

std::string OsmToXml(const OsmDocument& doc) {
  std::ostringstream os;
  os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  os << "<osm version=\"0.6\" generator=\"" << XmlAttrEscape(doc.generator) << "\""
     << (doc.upload ? "" : " upload=\"never\"") << ">\n";
  for (const auto& n : doc.nodes) {
    os << "  <node id=\"" << n.id << "\" visible=\"true\" version=\"1\" lat=\"" << FormatFixed(n.lat, 8)
       << "\" lon=\"" << FormatFixed(n.lon, 8) << "\"";
    if (n.tags.empty()) {
      os << "/>\n";
    } else {
      os << ">\n";
      WriteTags(os, n.tags);
      os << "  </node>\n";
    }
  }
  for (const auto& w : doc.ways) {
    os << "  <way id=\"" << w.id << "\" visible=\"true\" version=\"1\">\n";
    for (int64_t n : w.nodes) os << "    <nd ref=\"" << n << "\"/>\n";
    WriteTags(os, w.tags);
    os << "  </way>\n";
  }
  for (const auto& r : doc.relations) {
    os << "  <relation id=\"" << r.id << "\" visible=\"true\" version=\"1\">\n";
    for (const auto& m : r.members)
      os << "    <member type=\"" << m.type << "\" ref=\"" << m.ref << "\" role=\""
         << XmlAttrEscape(m.role) << "\"/>\n";
    WriteTags(os, r.tags);
    os << "  </relation>\n";
  }
  os << "</osm>\n";
  return os.str();
}

}  // namespace indoorkit
