// CityGML 2.0 LOD4 and CityGML 3.0 writers (docs/exports.md says what maps where).
//
// Geometry is written once: each polygon lives in its thematic surface (boundedBy /
// boundary) and the solids reference those polygons by xlink, as the CityGML encoding
// guidelines recommend. A door joining two rooms is written in the wall of the first room
// and referenced from the second.
#include "formats.h"

#include <map>

#include "gml_common.h"
#include "indoorkit/navmodel/io.h"

namespace indoorkit::exporter {

namespace {

enum class Version { k2, k3 };

struct Names {
  std::string building;
  std::map<const Space*, std::string> rooms;
  std::map<const Opening*, std::string> openings;
  std::map<const Storey*, std::string> storeys;
};

class CityGmlWriter {
 public:
  CityGmlWriter(const Building& b, const BuildingShape& shape, const Frame& frame, Version v, XmlWriter& w)
      : b_(b), shape_(shape), frame_(frame), v_(v), w_(w) {}

  void Write() {
    MakeNames();
    w_.Start("core:CityModel");
    if (v_ == Version::k2) {
      w_.Attr("xmlns:core", "http://www.opengis.net/citygml/2.0");
      w_.Attr("xmlns:bldg", "http://www.opengis.net/citygml/building/2.0");
      w_.Attr("xmlns:gen", "http://www.opengis.net/citygml/generics/2.0");
      w_.Attr("xmlns:gml", "http://www.opengis.net/gml");
    } else {
      w_.Attr("xmlns:core", "http://www.opengis.net/citygml/3.0");
      w_.Attr("xmlns:bldg", "http://www.opengis.net/citygml/building/3.0");
      w_.Attr("xmlns:con", "http://www.opengis.net/citygml/construction/3.0");
      w_.Attr("xmlns:gen", "http://www.opengis.net/citygml/generics/3.0");
      w_.Attr("xmlns:gml", "http://www.opengis.net/gml/3.2");
    }
    w_.Attr("xmlns:xlink", "http://www.w3.org/1999/xlink");
    w_.Attr("xmlns:xsi", "http://www.w3.org/2001/XMLSchema-instance");
    if (v_ == Version::k2)
      w_.Attr("xsi:schemaLocation",
              "http://www.opengis.net/citygml/building/2.0 http://schemas.opengis.net/citygml/building/2.0/building.xsd "
              "http://www.opengis.net/citygml/generics/2.0 http://schemas.opengis.net/citygml/generics/2.0/generics.xsd");
    else
      w_.Attr("xsi:schemaLocation",
              "http://www.opengis.net/citygml/building/3.0 http://schemas.opengis.net/citygml/building/3.0/building.xsd "
              "http://www.opengis.net/citygml/generics/3.0 http://schemas.opengis.net/citygml/generics/3.0/generics.xsd");
    if (!b_.name.empty()) w_.Element("gml:name", b_.name);
    WriteEnvelope(w_, shape_, frame_);
    w_.Start("core:cityObjectMember");
    WriteBuilding();
    w_.End(2);
  }

 private:
  bool v2() const { return v_ == Version::k2; }

  void MakeNames() {
    n_.building = ids_.Make(b_.id.empty() ? "building" : b_.id);
    for (const auto& s : shape_.spaces) n_.rooms[s.space] = ids_.Make(n_.building + "_" + s.space->id);
    for (const auto& s : shape_.spaces)
      for (const auto& o : s.openings)
        if (o.primary) {
          const std::string id = ids_.Make(n_.building + "_" + o.opening->id);
          n_.openings[o.opening] = id;
          ids_.Make(id + "_p");  // reserved for its polygon and multi-surface
          ids_.Make(id + "_ms");
        }
    for (const Storey* st : b_.StoreysByIndex())
      n_.storeys[st] = ids_.Make(n_.building + "_storey" + std::to_string(st->index));
  }

  // ---- generic attributes
  void Generic(const char* type2, const char* type3, const std::string& name, const std::string& value) {
    if (v2()) {
      w_.Start(type2);
      w_.Attr("name", name);
      w_.Element("gen:value", value);
      w_.End();
    } else {
      w_.Start("core:genericAttribute");
      w_.Start(type3);
      w_.Element("gen:name", name);
      w_.Element("gen:value", value);
      w_.End(2);
    }
  }
  void GenString(const std::string& name, const std::string& value) {
    Generic("gen:stringAttribute", "gen:StringAttribute", name, value);
  }
  void GenInt(const std::string& name, long long value) {
    Generic("gen:intAttribute", "gen:IntAttribute", name, std::to_string(value));
  }
  void GenDouble(const std::string& name, double value, int decimals) {
    Generic("gen:doubleAttribute", "gen:DoubleAttribute", name, FormatFixed(value, decimals));
  }

  // ---- geometry
  void MultiSurface(const char* prop, const std::vector<std::pair<const Face*, std::string>>& polys,
                    const std::string& id) {
    w_.Start(prop);
    w_.Start("gml:MultiSurface");
    w_.Attr("gml:id", id);
    WriteSrs(w_, frame_);
    for (const auto& [face, pid] : polys) {
      w_.Start("gml:surfaceMember");
      WritePolygon(w_, *face, pid, frame_);
      w_.End();
    }
    w_.End(2);
  }

  void SolidByReference(const char* prop, const std::vector<std::string>& poly_ids, const std::string& id) {
    w_.Start(prop);
    w_.Start("gml:Solid");
    w_.Attr("gml:id", id);
    WriteSrs(w_, frame_);
    w_.Start("gml:exterior");
    w_.Start(v2() ? "gml:CompositeSurface" : "gml:Shell");
    w_.Attr("gml:id", id + "_shell");
    for (const auto& pid : poly_ids) {
      w_.Start("gml:surfaceMember");
      w_.Attr("xlink:href", "#" + pid);
      w_.End();
    }
    w_.End(4);
  }

  static const char* SurfaceElement(SurfaceKind k, Version v) {
    const bool two = v == Version::k2;
    switch (k) {
      case SurfaceKind::kFloor: return two ? "bldg:FloorSurface" : "con:FloorSurface";
      case SurfaceKind::kCeiling: return two ? "bldg:CeilingSurface" : "con:CeilingSurface";
      case SurfaceKind::kInteriorWall: return two ? "bldg:InteriorWallSurface" : "con:InteriorWallSurface";
      case SurfaceKind::kGround: return two ? "bldg:GroundSurface" : "con:GroundSurface";
      case SurfaceKind::kRoof: return two ? "bldg:RoofSurface" : "con:RoofSurface";
      case SurfaceKind::kOuterWall: return two ? "bldg:WallSurface" : "con:WallSurface";
    }
    return "";
  }

  struct SurfIds {
    std::string surface, polygon, multi;
  };
  // Ids of one thematic surface per face, made before anything is written so that a solid
  // written before its surfaces can reference their polygons.
  std::vector<SurfIds> MakeSurfaceIds(const std::string& owner, const std::vector<SurfaceKind>& kinds) {
    std::vector<SurfIds> out;
    int walls = 0;
    for (const SurfaceKind k : kinds) {
      std::string sid = owner + "_" + SurfaceKindName(k);
      if (k == SurfaceKind::kInteriorWall || k == SurfaceKind::kOuterWall) sid += std::to_string(++walls);
      SurfIds ids;
      ids.surface = ids_.Make(sid);
      ids.polygon = ids_.Make(ids.surface + "_p");
      ids.multi = ids_.Make(ids.surface + "_ms");
      out.push_back(std::move(ids));
    }
    return out;
  }
  static std::vector<std::string> Polygons(const std::vector<SurfIds>& ids) {
    std::vector<std::string> out;
    for (const auto& i : ids) out.push_back(i.polygon);
    return out;
  }

  void Surfaces(const std::vector<SurfIds>& ids, const Shell& faces, const std::vector<SurfaceKind>& kinds,
                const char* lod, const SpaceShape* space) {
    for (size_t i = 0; i < faces.size(); ++i) {
      w_.Start(v2() ? "bldg:boundedBy" : "core:boundary");
      w_.Start(SurfaceElement(kinds[i], v_));
      w_.Attr("gml:id", ids[i].surface);
      const std::string ms = std::string(v2() ? "bldg:" : "core:") + lod + "MultiSurface";
      MultiSurface(ms.c_str(), {{&faces[i], ids[i].polygon}}, ids[i].multi);
      if (space)
        for (const auto& o : space->openings)
          if (o.host == static_cast<int>(i)) Opening(o, lod);
      w_.End(2);
    }
  }

  void Opening(const OpeningFace& of, const char* lod) {
    const indoorkit::Opening& o = *of.opening;
    const bool window = o.kind == OpeningKind::kWindow;
    if (!of.primary) {
      // The other side of a door already written: reference it.
      auto it = n_.openings.find(&o);
      if (it == n_.openings.end()) return;
      w_.Start(v2() ? "bldg:opening" : "con:fillingSurface");
      w_.Attr("xlink:href", "#" + it->second);
      w_.End();
      return;
    }
    const std::string id = n_.openings.at(&o);
    w_.Start(v2() ? "bldg:opening" : "con:fillingSurface");
    w_.Start(v2() ? (window ? "bldg:Window" : "bldg:Door") : (window ? "con:WindowSurface" : "con:DoorSurface"));
    w_.Attr("gml:id", id);
    w_.Element("gml:name", o.id);
    GenString("kind", OpeningKindName(o.kind));
    GenDouble("width_m", o.width_m, 3);
    GenDouble("height_m", o.height_m, 3);
    if (o.sill_m > 0) GenDouble("sill_m", o.sill_m, 3);
    if (!o.space_a.empty()) GenString("space_a", o.space_a);
    if (!o.space_b.empty()) GenString("space_b", o.space_b);
    const std::string ms = std::string(v2() ? "bldg:" : "core:") + lod + "MultiSurface";
    MultiSurface(ms.c_str(), {{&of.face, id + "_p"}}, id + "_ms");
    w_.End(2);
  }

  void StoreyAttributes() {
    int above = 0, below = 0;
    std::string heights_above, heights_below;
    for (const Storey* st : b_.StoreysByIndex()) {
      std::string& list = st->index >= 0 ? heights_above : heights_below;
      (st->index >= 0 ? above : below)++;
      if (!list.empty()) list += ' ';
      list += FormatFixed(st->height_m, 3);
    }
    if (!b_.storeys.empty()) {
      w_.Element("bldg:storeysAboveGround", std::to_string(above));
      w_.Element("bldg:storeysBelowGround", std::to_string(below));
    }
    auto heights = [&](const char* el, const std::string& list) {
      if (list.empty()) return;
      w_.Start(el);
      w_.Attr("uom", "m");
      w_.Text(list);
      w_.End();
    };
    heights("bldg:storeyHeightsAboveGround", heights_above);
    heights("bldg:storeyHeightsBelowGround", heights_below);
  }

  void WriteBuilding() {
    w_.Start("bldg:Building");
    w_.Attr("gml:id", n_.building);
    if (!b_.name.empty()) w_.Element("gml:name", b_.name);
    for (const auto& [k, v] : b_.attributes) GenString(k, v);
    GenString("provenance", SourceName(b_.provenance.source));
    if (v2()) {
      w_.Start("bldg:measuredHeight");
      w_.Attr("uom", "m");
      w_.Text(FormatFixed(shape_.z_max - shape_.z_min, 3));
      w_.End();
      StoreyAttributes();
      if (!shape_.exterior.empty()) {
        // lod2Solid comes before boundedBy in the 2.0 schema and references its polygons.
        const auto ids = MakeSurfaceIds(n_.building, shape_.exterior_kinds);
        SolidByReference("bldg:lod2Solid", Polygons(ids), ids_.Make(n_.building + "_lod2"));
        Surfaces(ids, shape_.exterior, shape_.exterior_kinds, "lod2", nullptr);
      }
      for (const auto& s : shape_.spaces) {
        w_.Start("bldg:interiorRoom");
        Room(s);
        w_.End();
      }
    } else {
      if (!shape_.exterior.empty()) {
        const auto ids = MakeSurfaceIds(n_.building, shape_.exterior_kinds);
        Surfaces(ids, shape_.exterior, shape_.exterior_kinds, "lod2", nullptr);
        SolidByReference("core:lod2Solid", Polygons(ids), ids_.Make(n_.building + "_lod2"));
      }
      StoreyAttributes();
      for (const auto& s : shape_.spaces) {
        w_.Start("bldg:buildingRoom");
        Room(s);
        w_.End();
      }
      for (const Storey* st : b_.StoreysByIndex()) {
        w_.Start("bldg:buildingSubdivision");
        w_.Start("bldg:Storey");
        w_.Attr("gml:id", n_.storeys.at(st));
        if (!st->name.empty()) w_.Element("gml:name", st->name);
        GenInt("storey", st->index);
        GenDouble("elevation_m", st->elevation_m, 3);
        GenDouble("height_m", st->height_m, 3);
        w_.Element("bldg:sortKey", std::to_string(st->index));
        for (const auto& s : shape_.spaces)
          if (s.storey == st) {
            w_.Start("bldg:buildingRoom");
            w_.Attr("xlink:href", "#" + n_.rooms.at(s.space));
            w_.End();
          }
        w_.End(2);
      }
    }
    w_.End();
  }

  void Room(const SpaceShape& s) {
    const Space& sp = *s.space;
    const std::string id = n_.rooms.at(&sp);
    w_.Start(v2() ? "bldg:Room" : "bldg:BuildingRoom");
    w_.Attr("gml:id", id);
    w_.Element("gml:name", SpaceLabel(sp));
    GenString("space_id", sp.id);
    GenString("kind", SpaceKindName(sp.kind));
    if (!sp.ref.empty()) GenString("ref", sp.ref);
    if (!sp.name.empty()) GenString("name", sp.name);
    GenInt("storey", s.storey->index);
    if (v2()) {
      GenDouble("storey_elevation_m", s.storey->elevation_m, 3);
      if (!s.storey->name.empty()) GenString("storey_name", s.storey->name);
    }
    if (sp.occupants >= 0) GenInt("occupants", sp.occupants);
    for (const auto& st : s.storey->stairs)
      if (st.space == sp.id) {
        GenInt("stair_steps", st.steps);
        GenDouble("stair_riser_m", st.riser_m, 3);
        GenInt("stair_to_storey", st.to_storey);
      }
    for (const auto& [k, v] : sp.attributes) GenString("attr:" + k, v);
    GenString("provenance", SourceName(sp.provenance.source));
    const char* lod = v2() ? "lod4" : "lod3";
    if (v2()) {
      w_.Element("bldg:function", SpaceKindName(sp.kind));
      const auto ids = MakeSurfaceIds(id, s.kinds);
      SolidByReference("bldg:lod4Solid", Polygons(ids), ids_.Make(id + "_solid"));
      Surfaces(ids, s.faces, s.kinds, lod, &s);
    } else {
      const auto ids = MakeSurfaceIds(id, s.kinds);
      Surfaces(ids, s.faces, s.kinds, lod, &s);
      SolidByReference("core:lod3Solid", Polygons(ids), ids_.Make(id + "_solid"));
      w_.Element("bldg:function", SpaceKindName(sp.kind));
    }
    w_.End();
  }

  const Building& b_;
  const BuildingShape& shape_;
  const Frame& frame_;
  Version v_;
  XmlWriter& w_;
  IdMaker ids_;
  Names n_;
};

void Write(const Building& b, const std::string& path, Version v, Report* report) {
  CheckFinite(b);
  const std::string fmt = v == Version::k2 ? "citygml2" : "citygml3";
  const Frame frame = Frame::For(b, fmt, report);
  const BuildingShape shape = BuildShapes(b, frame, report);
  XmlWriter w(path);
  CityGmlWriter(b, shape, frame, v, w).Write();
  w.Commit();
  ReportReplaced(w, fmt, report);
}

}  // namespace

void WriteCityGml2(const Building& b, const std::string& path, Report* report) { Write(b, path, Version::k2, report); }
void WriteCityGml3(const Building& b, const std::string& path, Report* report) { Write(b, path, Version::k3, report); }

}  // namespace indoorkit::exporter
