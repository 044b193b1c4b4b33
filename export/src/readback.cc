#include "indoorkit/export/readback.h"

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <cstring>
#include <memory>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "indoorkit/navmodel/error.h"
#include "indoorkit/navmodel/io.h"

namespace indoorkit {

namespace {

// ------------------------------------------------------------------ XML helpers

std::string Name(const xmlNode* n) { return n && n->name ? reinterpret_cast<const char*>(n->name) : ""; }

std::string Prop(const xmlNode* n, const char* name, const char* ns_contains) {
  for (const xmlAttr* a = n->properties; a; a = a->next) {
    if (std::strcmp(reinterpret_cast<const char*>(a->name), name) != 0) continue;
    const char* href = a->ns && a->ns->href ? reinterpret_cast<const char*>(a->ns->href) : "";
    if (ns_contains && !std::strstr(href, ns_contains)) continue;
    xmlChar* v = xmlNodeListGetString(n->doc, a->children, 1);
    std::string s = v ? reinterpret_cast<const char*>(v) : "";
    xmlFree(v);
    return s;
  }
  return {};
}
std::string GmlId(const xmlNode* n) { return Prop(n, "id", "opengis.net/gml"); }
std::string Href(const xmlNode* n) { return Prop(n, "href", "w3.org/1999/xlink"); }

std::string Text(const xmlNode* n) {
  xmlChar* c = xmlNodeGetContent(n);
  std::string s = c ? reinterpret_cast<const char*>(c) : "";
  xmlFree(c);
  return s;
}

std::vector<const xmlNode*> Children(const xmlNode* n, const std::string& name = "") {
  std::vector<const xmlNode*> out;
  for (const xmlNode* c = n ? n->children : nullptr; c; c = c->next)
    if (c->type == XML_ELEMENT_NODE && (name.empty() || Name(c) == name)) out.push_back(c);
  return out;
}
const xmlNode* Child(const xmlNode* n, const std::string& name) {
  auto c = Children(n, name);
  return c.empty() ? nullptr : c[0];
}
void Descendants(const xmlNode* n, const std::set<std::string>& names, std::vector<const xmlNode*>* out) {
  for (const xmlNode* c = n->children; c; c = c->next) {
    if (c->type != XML_ELEMENT_NODE) continue;
    if (names.count(Name(c))) out->push_back(c);
    Descendants(c, names, out);
  }
}

class GmlDoc {
 public:
  GmlDoc(xmlDoc* doc, ExportContents* out) : doc_(doc), out_(out) { Index(xmlDocGetRootElement(doc)); }

  const xmlNode* Resolve(const xmlNode* ref) {
    const std::string h = Href(ref);
    if (h.empty()) return nullptr;
    auto it = ids_.find(h[0] == '#' ? h.substr(1) : h);
    return it == ids_.end() ? nullptr : it->second;
  }

  Ring3 ParseRing(const xmlNode* ring_prop) {
    Ring3 r;
    const xmlNode* lr = Child(ring_prop, "LinearRing");
    if (!lr) return r;
    std::vector<double> v;
    if (const xmlNode* pl = Child(lr, "posList")) {
      std::istringstream is(Text(pl));
      double x;
      while (is >> x) v.push_back(x);
    } else {
      for (const xmlNode* p : Children(lr, "pos")) {
        std::istringstream is(Text(p));
        double x;
        while (is >> x) v.push_back(x);
      }
    }
    for (size_t i = 0; i + 2 < v.size(); i += 3) r.emplace_back(v[i], v[i + 1], v[i + 2]);
    if (r.size() > 1 && r.front() == r.back()) r.pop_back();
    else if (!r.empty()) out_->problems.push_back("a LinearRing is not closed");
    return r;
  }

  Face ParsePolygon(const xmlNode* poly) {
    Face f;
    if (const xmlNode* e = Child(poly, "exterior")) f.outer = ParseRing(e);
    for (const xmlNode* i : Children(poly, "interior")) f.holes.push_back(ParseRing(i));
    return f;
  }

  // Polygons of a surface member: inline, or behind an xlink.
  void MemberPolygons(const xmlNode* member, Shell* shell) {
    const xmlNode* target = member;
    if (!Href(member).empty()) {
      target = Resolve(member);
      if (!target) {
        out_->problems.push_back("surfaceMember references a missing id: " + Href(member));
        return;
      }
      if (Name(target) == "Polygon") {
        shell->push_back(ParsePolygon(target));
        return;
      }
    }
    std::vector<const xmlNode*> polys;
    Descendants(target, {"Polygon"}, &polys);
    for (const xmlNode* p : polys) shell->push_back(ParsePolygon(p));
  }

  Shell ParseSolid(const xmlNode* solid) {
    Shell s;
    const xmlNode* ext = Child(solid, "exterior");
    if (!ext) {
      out_->problems.push_back("Solid without exterior");
      return s;
    }
    for (const xmlNode* shell : Children(ext))
      for (const xmlNode* m : Children(shell, "surfaceMember")) MemberPolygons(m, &s);
    if (!Children(solid, "interior").empty()) out_->problems.push_back("Solid with inner shells");
    return s;
  }

  // The Solid under a property element (lod4Solid, Geometry3D, ...).
  std::optional<Shell> SolidUnder(const xmlNode* n, const std::string& prop) {
    const xmlNode* p = Child(n, prop);
    if (!p) return std::nullopt;
    const xmlNode* solid = Child(p, "Solid");
    if (!solid) solid = Resolve(p);
    if (!solid) {
      out_->problems.push_back(prop + " without a Solid");
      return std::nullopt;
    }
    return ParseSolid(solid);
  }

  void CheckLinks(const xmlNode* n) {
    for (const xmlNode* c = n->children; c; c = c->next) {
      if (c->type != XML_ELEMENT_NODE) continue;
      const std::string h = Href(c);
      if (!h.empty() && !Resolve(c)) out_->problems.push_back("xlink:href to a missing id: " + h);
      CheckLinks(c);
    }
  }

  const std::map<std::string, const xmlNode*>& ids() const { return ids_; }

 private:
  void Index(const xmlNode* n) {
    if (!n) return;
    const std::string id = GmlId(n);
    if (!id.empty()) {
      out_->ids.push_back(id);
      if (!ids_.emplace(id, n).second) out_->problems.push_back("duplicate gml:id " + id);
    }
    for (const xmlNode* c = n->children; c; c = c->next)
      if (c->type == XML_ELEMENT_NODE) Index(c);
  }

  xmlDoc* doc_;
  ExportContents* out_;
  std::map<std::string, const xmlNode*> ids_;
};

// CityGML generic attributes of one object: 2.0 gen:xxxAttribute@name/gen:value, 3.0
// core:genericAttribute/gen:XxxAttribute/gen:name + gen:value.
std::map<std::string, std::string> Generics(const xmlNode* n) {
  std::map<std::string, std::string> out;
  for (const xmlNode* c : Children(n)) {
    const std::string nm = Name(c);
    if (nm == "stringAttribute" || nm == "intAttribute" || nm == "doubleAttribute") {
      const xmlNode* v = Child(c, "value");
      out[Prop(c, "name", nullptr)] = v ? Text(v) : "";
    } else if (nm == "genericAttribute") {
      for (const xmlNode* a : Children(c)) {
        const xmlNode* k = Child(a, "name");
        const xmlNode* v = Child(a, "value");
        if (k) out[Text(k)] = v ? Text(v) : "";
      }
    }
  }
  return out;
}

void ReadCityGml(const xmlNode* root, GmlDoc& g, ExportContents* out) {
  const char* href = root->ns && root->ns->href ? reinterpret_cast<const char*>(root->ns->href) : "";
  out->format = std::strstr(href, "/3.0") ? "citygml3" : "citygml2";
  const bool v3 = out->format == "citygml3";
  if (const xmlNode* bb = Child(root, "boundedBy"))
    if (const xmlNode* env = Child(bb, "Envelope")) out->crs = Prop(env, "srsName", nullptr);
  std::vector<const xmlNode*> buildings, rooms, openings, storeys;
  Descendants(root, {"Building"}, &buildings);
  Descendants(root, {v3 ? "BuildingRoom" : "Room"}, &rooms);
  Descendants(root, v3 ? std::set<std::string>{"DoorSurface", "WindowSurface"} : std::set<std::string>{"Door", "Window"},
              &openings);
  Descendants(root, {"Storey"}, &storeys);
  out->storeys = storeys.size();
  for (const xmlNode* b : buildings)
    if (auto s = g.SolidUnder(b, "lod2Solid")) out->exterior = *s;
  std::set<int> storey_indices;
  for (const xmlNode* r : rooms) {
    if (GmlId(r).empty()) continue;  // a reference
    ExportRoom room;
    room.id = GmlId(r);
    const auto attr = Generics(r);
    auto get = [&](const char* k) {
      auto it = attr.find(k);
      return it == attr.end() ? std::string() : it->second;
    };
    room.space_id = get("space_id");
    room.kind = get("kind");
    room.ref = get("ref");
    room.name = get("name");
    room.storey = std::atoi(get("storey").c_str());
    storey_indices.insert(room.storey);
    auto s = g.SolidUnder(r, v3 ? "lod3Solid" : "lod4Solid");
    if (!s) out->problems.push_back("room " + room.id + " has no solid");
    else room.shell = *s;
    out->rooms.push_back(std::move(room));
  }
  if (!v3) out->storeys = storey_indices.size();
  for (const xmlNode* o : openings) {
    if (GmlId(o).empty()) continue;
    const std::string nm = Name(o);
    if (nm == "Window" || nm == "WindowSurface") ++out->windows;
    else ++out->doors;
  }
}

void ReadIndoorGml(const xmlNode* root, GmlDoc& g, ExportContents* out) {
  out->format = "indoorgml";
  if (const xmlNode* bb = Child(root, "boundedBy"))
    if (const xmlNode* env = Child(bb, "Envelope")) out->crs = Prop(env, "srsName", nullptr);
  std::vector<const xmlNode*> cells, states, transitions, boundaries;
  Descendants(root, {"GeneralSpace", "TransitionSpace", "CellSpace", "ConnectionSpace", "AnchorSpace"}, &cells);
  Descendants(root, {"State"}, &states);
  Descendants(root, {"Transition"}, &transitions);
  Descendants(root, {"CellSpaceBoundary", "ConnectionBoundary", "AnchorBoundary", "NavigableBoundary"}, &boundaries);
  out->states = states.size();
  out->transitions = transitions.size();
  out->boundaries = boundaries.size();
  auto dual_back = [&](const xmlNode* a, const char* what) {
    const xmlNode* d = Child(a, "duality");
    if (!d) return;
    const xmlNode* b = g.Resolve(d);
    const xmlNode* back = b ? Child(b, "duality") : nullptr;
    if (!b || !back || g.Resolve(back) != a)
      out->problems.push_back(std::string(what) + " " + GmlId(a) + ": duality is not mutual");
  };
  for (const xmlNode* c : cells) {
    const std::string nm = Name(c);
    dual_back(c, "cell");
    if (nm == "ConnectionSpace") ++out->connection_spaces;
    if (nm == "AnchorSpace") ++out->anchor_spaces;
    if (nm == "ConnectionSpace" || nm == "AnchorSpace") {
      ++out->doors;
      if (const xmlNode* geo = Child(c, "cellSpaceGeometry"))
        if (!g.SolidUnder(geo, "Geometry3D")) out->problems.push_back("door cell " + GmlId(c) + " has no solid");
      continue;
    }
    ExportRoom room;
    room.id = GmlId(c);
    if (const xmlNode* cl = Child(c, "class")) room.kind = Text(cl);
    else room.kind = "shaft";
    if (const xmlNode* ext = Child(c, "externalReference"))
      if (const xmlNode* obj = Child(ext, "externalObject"))
        if (const xmlNode* n = Child(obj, "name")) room.space_id = Text(n);
    if (const xmlNode* n = Child(c, "name")) room.name = Text(n);
    const xmlNode* geo = Child(c, "cellSpaceGeometry");
    auto s = geo ? g.SolidUnder(geo, "Geometry3D") : std::nullopt;
    if (!s) out->problems.push_back("cell " + room.id + " has no solid");
    else room.shell = *s;
    out->rooms.push_back(std::move(room));
  }
  for (const xmlNode* t : transitions) {
    dual_back(t, "transition");
    const auto c = Children(t, "connects");
    if (c.size() != 2) out->problems.push_back("transition " + GmlId(t) + " does not connect two states");
    for (const xmlNode* x : c) {
      const xmlNode* s = g.Resolve(x);
      if (!s || Name(s) != "State") out->problems.push_back("transition " + GmlId(t) + " connects a non-state");
    }
  }
  for (const xmlNode* s : states) dual_back(s, "state");
}

// ------------------------------------------------------------------ CityJSON

void ReadCityJson(const std::string& path, const std::string& text, ExportContents* out) {
  using json = nlohmann::json;
  json doc;
  try {
    doc = json::parse(text);
  } catch (const std::exception& e) {
    throw ParseError(path, "", std::string("not valid JSON: ") + e.what());
  }
  out->format = "cityjson";
  auto problem = [&](const std::string& p) { out->problems.push_back(p); };
  if (doc.value("type", "") != "CityJSON") problem("type is not CityJSON");
  if (doc.value("version", "") != "2.0") problem("version is not 2.0");
  if (!doc.contains("transform") || !doc["transform"].contains("scale") || !doc["transform"].contains("translate")) {
    problem("no transform");
    return;
  }
  const auto& tr = doc["transform"];
  const Vec3 scale(tr["scale"][0], tr["scale"][1], tr["scale"][2]);
  const Vec3 translate(tr["translate"][0], tr["translate"][1], tr["translate"][2]);
  if (doc.contains("metadata") && doc["metadata"].contains("referenceSystem")) {
    out->crs = doc["metadata"]["referenceSystem"];
    if (out->crs.rfind("https://www.opengis.net/def/crs/", 0) != 0 && out->crs.rfind("http://www.opengis.net/def/crs/", 0) != 0)
      problem("referenceSystem is not an OGC CRS URL: " + out->crs);
  }
  std::vector<Vec3> vertices;
  for (const auto& v : doc["vertices"]) {
    if (!v.is_array() || v.size() != 3 || !v[0].is_number_integer()) {
      problem("a vertex is not 3 integers");
      continue;
    }
    vertices.emplace_back(v[0].get<double>() * scale.x() + translate.x(), v[1].get<double>() * scale.y() + translate.y(),
                          v[2].get<double>() * scale.z() + translate.z());
  }
  std::vector<bool> used(vertices.size(), false);
  auto ring = [&](const json& r) {
    Ring3 out3;
    for (const auto& i : r) {
      const long long k = i.get<long long>();
      if (k < 0 || k >= static_cast<long long>(vertices.size())) {
        problem("vertex index out of range");
        continue;
      }
      used[k] = true;
      out3.push_back(vertices[k]);
    }
    return out3;
  };
  auto surface = [&](const json& s) {
    Face f;
    if (!s.is_array() || s.empty()) return f;
    f.outer = ring(s[0]);
    for (size_t i = 1; i < s.size(); ++i) f.holes.push_back(ring(s[i]));
    return f;
  };
  auto solid = [&](const json& g) {
    Shell shell;
    if (!g.contains("boundaries") || !g["boundaries"].is_array() || g["boundaries"].empty()) {
      problem("Solid without boundaries");
      return shell;
    }
    if (g["boundaries"].size() > 1) problem("Solid with inner shells");
    for (const auto& s : g["boundaries"][0]) shell.push_back(surface(s));
    if (g.contains("semantics")) {
      const auto& v = g["semantics"]["values"];
      if (!v.is_array() || v.size() != g["boundaries"].size() || v[0].size() != g["boundaries"][0].size())
        problem("semantics values do not match the boundaries");
    }
    return shell;
  };
  static const std::set<std::string> kTypes = {"Building", "BuildingPart", "BuildingStorey", "BuildingRoom",
                                               "BuildingUnit", "BuildingInstallation", "BuildingFurniture",
                                               "BuildingConstructiveElement"};
  const auto& objects = doc["CityObjects"];
  for (auto it = objects.begin(); it != objects.end(); ++it) {
    const std::string id = it.key();
    const json& o = it.value();
    out->ids.push_back(id);
    const std::string type = o.value("type", "");
    if (!kTypes.count(type)) problem(id + ": unknown type " + type);
    for (const char* rel : {"parents", "children"})
      if (o.contains(rel))
        for (const auto& other : o[rel]) {
          const std::string oid = other;
          if (!objects.contains(oid)) {
            problem(id + ": " + rel + " names a missing object " + oid);
            continue;
          }
          const char* back = std::strcmp(rel, "parents") == 0 ? "children" : "parents";
          const json& ob = objects[oid];
          bool found = false;
          if (ob.contains(back))
            for (const auto& x : ob[back]) found = found || x == id;
          if (!found) problem(id + ": " + rel + " link to " + oid + " is not mirrored");
        }
    if ((type == "BuildingStorey" || type == "BuildingRoom") && !o.contains("parents"))
      problem(id + ": a " + type + " needs parents");
    if (type == "BuildingStorey") ++out->storeys;
    const json geoms = o.value("geometry", json::array());
    for (const auto& g : geoms) {
      const std::string gt = g.value("type", "");
      if (gt == "MultiSurface" && g.contains("semantics")) {
        for (const auto& s : g["semantics"]["surfaces"]) {
          if (s.value("type", "") == "Door") ++out->doors;
          if (s.value("type", "") == "Window") ++out->windows;
        }
        for (const auto& s : g["boundaries"]) surface(s);
      }
    }
    const json* sg = nullptr;
    for (const auto& g : geoms)
      if (g.value("type", "") == "Solid") sg = &g;
    if (type == "Building" && sg) out->exterior = solid(*sg);
    if (type == "BuildingRoom") {
      ExportRoom r;
      r.id = id;
      const json a = o.value("attributes", json::object());
      r.space_id = a.value("space_id", "");
      r.kind = a.value("kind", "");
      r.ref = a.value("ref", "");
      r.name = a.value("name", "");
      r.storey = a.value("storey", 0);
      if (!sg) problem(id + ": room without a Solid");
      else r.shell = solid(*sg);
      out->rooms.push_back(std::move(r));
    }
  }
  size_t unused = 0;
  for (bool u : used) unused += u ? 0 : 1;
  if (unused) problem(std::to_string(unused) + " unused vertices");
}

}  // namespace

ExportContents ReadExport(const std::string& path) {
  const std::string text = ReadFileToString(path);
  ExportContents out;
  const size_t p = text.find_first_not_of(" \t\r\n");
  if (p != std::string::npos && text[p] == '{') {
    ReadCityJson(path, text, &out);
    return out;
  }
  xmlDoc* doc = xmlReadMemory(text.data(), static_cast<int>(text.size()), path.c_str(), nullptr,
                              XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING | XML_PARSE_HUGE);
  if (!doc) throw ParseError(path, "", "not well-formed XML");
  std::unique_ptr<xmlDoc, void (*)(xmlDoc*)> guard(doc, xmlFreeDoc);
  const xmlNode* root = xmlDocGetRootElement(doc);
  GmlDoc g(doc, &out);
  g.CheckLinks(root);
  const std::string rn = Name(root);
  if (rn == "CityModel") ReadCityGml(root, g, &out);
  else if (rn == "IndoorFeatures") ReadIndoorGml(root, g, &out);
  else throw UnsupportedFormatError(path, "XML, but neither CityGML nor IndoorGML (root element " + rn + ")");
  return out;
}

Shell ShellToLocal(const Shell& shell, const Georeference& geo) {
  const double h0 = geo.origin_height_m();
  auto ring = [&](const Ring3& r) {
    Ring3 o;
    for (const auto& p : r) {
      const Vec3 l = geo.LocalFromProjected(Vec3(p.x(), p.y(), h0));
      o.emplace_back(l.x(), l.y(), p.z() - h0);
    }
    return o;
  };
  Shell out;
  for (const auto& f : shell) {
    Face g{ring(f.outer), {}};
    for (const auto& h : f.holes) g.holes.push_back(ring(h));
    out.push_back(std::move(g));
  }
  return out;
}

}  // namespace indoorkit
