// CityJSON 2.0 writer: Building (lod 2 solid) -> BuildingStorey -> BuildingRoom (lod 3
// solid with semantic surfaces, plus a MultiSurface of its doors and windows).
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <tuple>

#include "formats.h"
#include "indoorkit/navmodel/io.h"
#include "shapes.h"

namespace indoorkit::exporter {

namespace {

using json = nlohmann::json;

class Vertices {
 public:
  explicit Vertices(const Vec3& translate, double scale) : t_(translate), scale_(scale) {}
  int Index(const Vec3& p) {
    const auto key = std::make_tuple(std::llround((p.x() - t_.x()) / scale_), std::llround((p.y() - t_.y()) / scale_),
                                     std::llround((p.z() - t_.z()) / scale_));
    auto [it, inserted] = index_.emplace(key, static_cast<int>(list_.size()));
    if (inserted) list_.push_back(json::array({std::get<0>(key), std::get<1>(key), std::get<2>(key)}));
    return it->second;
  }
  json Ring(const Ring3& r) {
    json a = json::array();
    for (const auto& p : r) a.push_back(Index(p));
    return a;
  }
  json Surface(const Face& f) {
    json s = json::array({Ring(f.outer)});
    for (const auto& h : f.holes) s.push_back(Ring(h));
    return s;
  }
  json& list() { return list_; }

 private:
  Vec3 t_;
  double scale_;
  std::map<std::tuple<long long, long long, long long>, int> index_;
  json list_ = json::array();
};

const char* SemanticType(SurfaceKind k) {
  switch (k) {
    case SurfaceKind::kFloor: return "FloorSurface";
    case SurfaceKind::kCeiling: return "CeilingSurface";
    case SurfaceKind::kInteriorWall: return "InteriorWallSurface";
    case SurfaceKind::kGround: return "GroundSurface";
    case SurfaceKind::kRoof: return "RoofSurface";
    case SurfaceKind::kOuterWall: return "WallSurface";
  }
  return "";
}

// A Solid with one semantic surface object per kind used.
json SolidGeometry(const Shell& faces, const std::vector<SurfaceKind>& kinds, const char* lod, Vertices& v) {
  json shell = json::array();
  json surfaces = json::array(), values = json::array();
  std::map<SurfaceKind, int> sem;
  for (size_t i = 0; i < faces.size(); ++i) {
    shell.push_back(v.Surface(faces[i]));
    auto [it, inserted] = sem.emplace(kinds[i], static_cast<int>(surfaces.size()));
    if (inserted) surfaces.push_back({{"type", SemanticType(kinds[i])}});
    values.push_back(it->second);
  }
  return {{"type", "Solid"},
          {"lod", lod},
          {"boundaries", json::array({shell})},
          {"semantics", {{"surfaces", surfaces}, {"values", json::array({values})}}}};
}

}  // namespace

void WriteCityJson(const Building& b, const std::string& path, Report* report) {
  CheckFinite(b);
  const Frame frame = Frame::For(b, "cityjson", report);
  const BuildingShape shape = BuildShapes(b, frame, report);

  // Translate: the lower corner, so the integer vertices stay small.
  Vec3 lo, hi;
  ShapeBounds(shape, &lo, &hi);
  const Vec3 translate(frame.Round(lo.x()), frame.Round(lo.y()), frame.Round(lo.z()));
  const double scale = std::pow(10.0, -frame.decimals());
  Vertices v(translate, scale);

  IdMaker ids;
  const std::string bid = ids.Make(b.id.empty() ? "building" : b.id);
  json objects = json::object();
  json building = {{"type", "Building"}};
  json battr = json::object();
  if (!b.name.empty()) battr["name"] = b.name;
  for (const auto& [k, val] : b.attributes) battr[k] = val;
  int above = 0, below = 0;
  for (const auto& st : b.storeys) (st.index >= 0 ? above : below)++;
  battr["storeysAboveGround"] = above;
  battr["storeysBelowGround"] = below;
  battr["measuredHeight"] = frame.Round(shape.z_max - shape.z_min);
  battr["provenance"] = SourceName(b.provenance.source);
  building["attributes"] = battr;
  if (!shape.exterior.empty())
    building["geometry"] = json::array({SolidGeometry(shape.exterior, shape.exterior_kinds, "2", v)});
  json bchildren = json::array();

  std::map<const Storey*, std::string> storey_ids;
  std::map<const Storey*, json> storey_children;
  for (const Storey* st : b.StoreysByIndex()) {
    storey_ids[st] = ids.Make(bid + "_storey" + std::to_string(st->index));
    storey_children[st] = json::array();
  }
  for (const auto& s : shape.spaces) {
    const Space& sp = *s.space;
    const std::string rid = ids.Make(bid + "_" + sp.id);
    json attr = {{"space_id", sp.id}, {"kind", SpaceKindName(sp.kind)}, {"function", SpaceKindName(sp.kind)},
                 {"storey", s.storey->index}, {"provenance", SourceName(sp.provenance.source)}};
    if (!sp.ref.empty()) attr["ref"] = sp.ref;
    if (!sp.name.empty()) attr["name"] = sp.name;
    if (sp.occupants >= 0) attr["occupants"] = sp.occupants;
    for (const auto& st : s.storey->stairs)
      if (st.space == sp.id) {
        attr["stair_steps"] = st.steps;
        attr["stair_riser_m"] = st.riser_m;
        attr["stair_to_storey"] = st.to_storey;
      }
    for (const auto& [k, val] : sp.attributes) attr["attr:" + k] = val;
    json geometry = json::array({SolidGeometry(s.faces, s.kinds, "3", v)});
    // Doors and windows placed in this room's walls (each written once, in its first room).
    json open_b = json::array(), open_s = json::array(), open_v = json::array();
    for (const auto& o : s.openings) {
      if (!o.primary) continue;
      open_b.push_back(v.Surface(o.face));
      json semantic = {{"type", o.opening->kind == OpeningKind::kWindow ? "Window" : "Door"},
                       {"opening_id", o.opening->id},
                       {"opening_kind", OpeningKindName(o.opening->kind)},
                       {"width_m", o.opening->width_m},
                       {"height_m", o.opening->height_m}};
      if (!o.opening->space_a.empty()) semantic["space_a"] = o.opening->space_a;
      if (!o.opening->space_b.empty()) semantic["space_b"] = o.opening->space_b;
      open_v.push_back(static_cast<int>(open_s.size()));
      open_s.push_back(semantic);
    }
    if (!open_b.empty())
      geometry.push_back({{"type", "MultiSurface"},
                          {"lod", "3"},
                          {"boundaries", open_b},
                          {"semantics", {{"surfaces", open_s}, {"values", open_v}}}});
    objects[rid] = {{"type", "BuildingRoom"},
                    {"parents", json::array({storey_ids.at(s.storey)})},
                    {"attributes", attr},
                    {"geometry", geometry}};
    storey_children[s.storey].push_back(rid);
  }
  for (const Storey* st : b.StoreysByIndex()) {
    json attr = {{"storey", st->index}, {"elevation_m", st->elevation_m}, {"height_m", st->height_m}};
    if (!st->name.empty()) attr["name"] = st->name;
    json obj = {{"type", "BuildingStorey"}, {"parents", json::array({bid})}, {"attributes", attr}};
    if (!storey_children[st].empty()) obj["children"] = storey_children[st];
    objects[storey_ids.at(st)] = obj;
    bchildren.push_back(storey_ids.at(st));
  }
  if (!bchildren.empty()) building["children"] = bchildren;
  objects[bid] = building;

  json metadata = {{"geographicalExtent", json::array({frame.Round(lo.x()), frame.Round(lo.y()), frame.Round(lo.z()),
                                                       frame.Round(hi.x()), frame.Round(hi.y()), frame.Round(hi.z())})}};
  if (frame.projected())
    metadata["referenceSystem"] = "https://www.opengis.net/def/crs/EPSG/0/" + std::to_string(frame.georeference()->epsg());
  if (!b.name.empty()) metadata["title"] = b.name;
  json doc = {{"type", "CityJSON"},
              {"version", "2.0"},
              {"transform", {{"scale", json::array({scale, scale, scale})},
                             {"translate", json::array({translate.x(), translate.y(), translate.z()})}}},
              {"metadata", metadata},
              {"CityObjects", objects},
              {"vertices", std::move(v.list())}};
  // Invalid UTF-8 in names would make dump() throw: replace it, and say so.
  std::string text;
  try {
    text = doc.dump();
  } catch (const json::type_error&) {
    text = doc.dump(-1, ' ', false, json::error_handler_t::replace);
    if (report)
      report->Add(Code::kExportTextReplaced, Severity::kWarning, "export", path,
                  "cityjson: invalid UTF-8 in names or attributes was replaced by U+FFFD");
  }
  text += '\n';
  WriteFileAtomic(path, text);
}

}  // namespace indoorkit::exporter
