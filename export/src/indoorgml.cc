// IndoorGML 1.0 writer (core + navigation modules), the "thick door" encoding:
//  - a cell per space: navi:GeneralSpace (rooms), navi:TransitionSpace (corridors, stairs,
//    elevators), core:CellSpace (shafts: not navigable);
//  - stairs and lifts between storeys as in the router's dual graph (BuildDualGraph);
//  - a cell per door (navi:ConnectionSpace) and per exit (navi:AnchorSpace): a box through
//    the wall;
//  - a navi:ConnectionBoundary where a door cell meets a space (the door's face in that
//    space's wall), a core:CellSpaceBoundary per interior wall between two spaces, and a
//    navi:ConnectionBoundary between stacked stair cells;
//  - one SpaceLayer: a State per cell (duality both ways), a Transition per connection
//    boundary (duality both ways), weighted by its length in metres. Transitions are
//    undirected: each joins its two states once.
#include <cmath>
#include <map>

#include "formats.h"
#include "gml_common.h"
#include "indoorkit/navmodel/graph.h"
#include "indoorkit/navmodel/io.h"

namespace indoorkit::exporter {

namespace {

struct Cell {
  std::string id, state, element, name, function;
  const SpaceShape* space = nullptr;
  const Opening* opening = nullptr;
  Shell solid;
  Vec3 point{0, 0, 0};
  std::vector<std::string> boundaries, transitions;
};

struct Boundary {
  std::string id, element, transition;  // transition empty: not navigable
  Face face;
};

struct Transition {
  std::string id, boundary;
  int a = -1, b = -1;  // cells
  double weight = 0;
};

const char* CellElement(SpaceKind k) {
  switch (k) {
    case SpaceKind::kCorridor:
    case SpaceKind::kStairs:
    case SpaceKind::kElevator: return "navi:TransitionSpace";
    case SpaceKind::kShaft: return "core:CellSpace";
    default: return "navi:GeneralSpace";
  }
}

}  // namespace

void WriteIndoorGml(const Building& b, const std::string& path, Report* report) {
  CheckFinite(b);
  const Frame frame = Frame::For(b, "indoorgml", report);
  const BuildingShape shape = BuildShapes(b, frame, report);
  IdMaker ids;
  const std::string bid = ids.Make(b.id.empty() ? "building" : b.id);

  std::vector<Cell> cells;
  std::vector<Boundary> boundaries;
  std::vector<Transition> transitions;
  std::map<std::pair<const Storey*, std::string>, int> space_cell;
  std::map<const Opening*, int> opening_cell;

  for (const auto& s : shape.spaces) {
    Cell c;
    c.id = ids.Make("C_" + bid + "_" + s.space->id);
    c.state = ids.Make("S_" + bid + "_" + s.space->id);
    c.element = CellElement(s.space->kind);
    c.name = SpaceLabel(*s.space);
    c.function = SpaceKindName(s.space->kind);
    c.space = &s;
    c.solid = s.faces;
    Polygon p;
    for (const auto& q : s.faces[1].outer) p.outer.push_back(q.head<2>());
    for (const auto& h : s.faces[1].holes) {
      p.holes.emplace_back();
      for (const auto& q : h) p.holes.back().push_back(q.head<2>());
    }
    const Vec2 ip = InteriorPoint(p);
    c.point = Vec3(frame.Round(ip.x()), frame.Round(ip.y()), frame.Round(s.z0 + std::min(1.0, (s.z1 - s.z0) / 2)));
    space_cell[{s.storey, s.space->id}] = static_cast<int>(cells.size());
    cells.push_back(std::move(c));
  }

  auto connect = [&](int a, int bcell, Face face, const std::string& name) {
    Boundary bd;
    bd.id = ids.Make("B_" + name);
    bd.element = "navi:ConnectionBoundary";
    bd.face = std::move(face);
    Transition t;
    t.id = ids.Make("T_" + name);
    t.boundary = bd.id;
    t.a = a;
    t.b = bcell;
    t.weight = (cells[a].point - cells[bcell].point).norm();
    bd.transition = t.id;
    cells[a].boundaries.push_back(bd.id);
    cells[bcell].boundaries.push_back(bd.id);
    cells[a].transitions.push_back(t.id);
    cells[bcell].transitions.push_back(t.id);
    boundaries.push_back(std::move(bd));
    transitions.push_back(std::move(t));
  };

  // Doors and exits: a box cell through the wall, joined to each space it was placed in.
  size_t windows = 0;
  for (const auto& s : shape.spaces)
    for (const auto& of : s.openings) {
      const Opening& o = *of.opening;
      if (o.kind == OpeningKind::kWindow) {
        if (of.primary) ++windows;
        continue;
      }
      auto it = opening_cell.find(&o);
      if (it == opening_cell.end()) {
        Cell c;
        c.id = ids.Make("C_" + bid + "_" + o.id);
        c.state = ids.Make("S_" + bid + "_" + o.id);
        c.element = o.kind == OpeningKind::kExit ? "navi:AnchorSpace" : "navi:ConnectionSpace";
        c.name = o.id;
        c.function = OpeningKindName(o.kind);
        c.opening = &o;
        const Wall* wall = o.wall.empty() ? nullptr : s.storey->FindWall(o.wall);
        const Face& f = of.face;  // in the host wall face: outer[0..1] along the wall at the sill
        const Vec2 a = f.outer[0].head<2>(), e = f.outer[1].head<2>();
        const Vec2 d = (e - a).normalized(), n(d.y(), -d.x());  // n: out of the host space
        // The box runs from this face to the face of the door in the other space (so it
        // touches both cells and enters neither); an exit gets the wall's thickness.
        double depth = std::max(0.05, wall ? wall->thickness_m : 0.2);
        for (const auto& other : shape.spaces)
          for (const auto& of2 : other.openings)
            if (of2.opening == &o && &other != &s) {
              // The nearer end of the other face (it need not be parallel).
              const double t = std::min((of2.face.outer[0].head<2>() - a).dot(n), (of2.face.outer[1].head<2>() - a).dot(n));
              if (t > 0.01 && t < 1.5) depth = t;
            }
        // 1 mm clear of both faces: the cells must not overlap where the written (rounded)
        // coordinates put the faces a fraction of a millimetre off their exact planes.
        const double gap = 0.001;
        depth = std::max(0.01, depth - 2 * gap);
        const Vec2 a0 = a + n * gap, e0 = e + n * gap;
        const Vec2 centre = (a0 + e0) / 2 + n * (depth / 2);
        Polygon box;
        for (const Vec2& q : {a0, e0, Vec2(e0 + n * depth), Vec2(a0 + n * depth)})
          box.outer.push_back(Vec2(frame.Round(q.x()), frame.Round(q.y())));
        c.solid = ExtrudePolygon(box, f.outer[0].z(), f.outer[2].z());
        c.point = Vec3(frame.Round(centre.x()), frame.Round(centre.y()), cells[space_cell.at({s.storey, s.space->id})].point.z());
        it = opening_cell.emplace(&o, static_cast<int>(cells.size())).first;
        cells.push_back(std::move(c));
      }
      connect(space_cell.at({s.storey, s.space->id}), it->second, of.face, bid + "_" + o.id + "_" + s.space->id);
    }

  // Stairs and lifts between storeys, from the same dual graph the router uses
  // (navmodel/graph.h): the lower cell meets the upper one at the upper cell's floor.
  int vertical = 0;
  for (const auto& link : BuildDualGraph(b)) {
    if (link.kind == DualLink::Kind::kDoor) continue;
    const Storey* sa = b.FindStorey(link.storey_a);
    const Storey* sb = b.FindStorey(link.storey_b);
    if (!sa || !sb) continue;
    const auto lo = space_cell.find({sa, link.space_a}), hi = space_cell.find({sb, link.space_b});
    if (lo == space_cell.end() || hi == space_cell.end()) continue;
    const bool up = link.storey_b > link.storey_a;
    const int lower = up ? lo->second : hi->second, upper = up ? hi->second : lo->second;
    connect(lower, upper, cells[upper].space->faces[0], bid + "_" + link.via + "_" + std::to_string(++vertical));
  }

  // Interior walls between two spaces: non-navigable boundaries on the centre line.
  for (const Storey* st : b.StoreysByIndex())
    for (const auto& w : st->walls) {
      if (w.left_space.empty() || w.right_space.empty() || w.Length() <= 0) continue;
      const auto l = space_cell.find({st, w.left_space}), r = space_cell.find({st, w.right_space});
      if (l == space_cell.end() || r == space_cell.end()) continue;
      const Vec2 a = frame.MapXY(w.start), e = frame.MapXY(w.end);
      if (a == e) continue;
      const double z0 = frame.MapZ(st->elevation_m);
      const double z1 = frame.MapZ(st->elevation_m + (w.height_m > 0 ? w.height_m : st->height_m));
      Boundary bd;
      bd.id = ids.Make("B_" + bid + "_" + w.id);
      bd.element = "core:CellSpaceBoundary";
      bd.face.outer = {Vec3(a.x(), a.y(), z0), Vec3(e.x(), e.y(), z0), Vec3(e.x(), e.y(), z1), Vec3(a.x(), a.y(), z1)};
      cells[l->second].boundaries.push_back(bd.id);
      cells[r->second].boundaries.push_back(bd.id);
      boundaries.push_back(std::move(bd));
    }
  if (windows > 0 && report)
    report->Add(Code::kExportNotCarried, Severity::kInfo, "export", b.id,
                "indoorgml: " + std::to_string(windows) + " window(s) not written (not navigable)");

  // ---- write
  XmlWriter w(path);
  w.Start("core:IndoorFeatures");
  w.Attr("xmlns:core", "http://www.opengis.net/indoorgml/1.0/core");
  w.Attr("xmlns:navi", "http://www.opengis.net/indoorgml/1.0/navigation");
  w.Attr("xmlns:gml", "http://www.opengis.net/gml/3.2");
  w.Attr("xmlns:xlink", "http://www.w3.org/1999/xlink");
  w.Attr("xmlns:xsi", "http://www.w3.org/2001/XMLSchema-instance");
  w.Attr("xsi:schemaLocation",
         "http://www.opengis.net/indoorgml/1.0/core http://schemas.opengis.net/indoorgml/1.0/indoorgmlcore.xsd "
         "http://www.opengis.net/indoorgml/1.0/navigation http://schemas.opengis.net/indoorgml/1.0/indoorgmlnavi.xsd");
  w.Attr("gml:id", ids.Make("IF_" + bid));
  if (!b.name.empty()) w.Element("gml:name", b.name);
  WriteEnvelope(w, shape, frame);
  w.Start("core:primalSpaceFeatures");
  w.Start("core:PrimalSpaceFeatures");
  w.Attr("gml:id", ids.Make("PS_" + bid));
  for (const auto& c : cells) {
    w.Start("core:cellSpaceMember");
    w.Start(c.element.c_str());
    w.Attr("gml:id", c.id);
    w.Element("gml:name", c.name);
    w.Start("core:cellSpaceGeometry");
    w.Start("core:Geometry3D");
    w.Start("gml:Solid");
    w.Attr("gml:id", ids.Make(c.id + "_solid"));
    WriteSrs(w, frame);
    w.Start("gml:exterior");
    w.Start("gml:Shell");
    w.Attr("gml:id", ids.Make(c.id + "_shell"));
    for (size_t i = 0; i < c.solid.size(); ++i) {
      w.Start("gml:surfaceMember");
      WritePolygon(w, c.solid[i], ids.Make(c.id + "_f" + std::to_string(i)), frame);
      w.End();
    }
    w.End(5);
    w.Start("core:duality");
    w.Attr("xlink:href", "#" + c.state);
    w.End();
    if (c.space) {
      w.Start("core:externalReference");
      w.Element("core:informationSystem", "urn:indoorkit:model");
      w.Start("core:externalObject");
      w.Element("core:name", c.space->space->id);
      w.End(2);
    }
    for (const auto& bd : c.boundaries) {
      w.Start("core:partialboundedBy");
      w.Attr("xlink:href", "#" + bd);
      w.End();
    }
    if (c.element != "core:CellSpace") {
      w.Element("navi:class", c.function);
      w.Element("navi:function", c.function);
      w.Element("navi:usage", c.function);
    }
    w.End(2);
  }
  for (const auto& bd : boundaries) {
    w.Start("core:cellSpaceBoundaryMember");
    w.Start(bd.element.c_str());
    w.Attr("gml:id", bd.id);
    if (!bd.transition.empty()) {
      w.Start("core:duality");
      w.Attr("xlink:href", "#" + bd.transition);
      w.End();
    }
    w.Start("core:cellSpaceBoundaryGeometry");
    w.Start("core:geometry3D");
    WritePolygon(w, bd.face, ids.Make(bd.id + "_p"), frame);
    w.End(4);
  }
  w.End(2);

  w.Start("core:multiLayeredGraph");
  w.Start("core:MultiLayeredGraph");
  w.Attr("gml:id", ids.Make("MLG_" + bid));
  w.Start("core:spaceLayers");
  w.Attr("gml:id", ids.Make("SLS_" + bid));
  w.Start("core:spaceLayerMember");
  w.Start("core:SpaceLayer");
  w.Attr("gml:id", ids.Make("SL_" + bid));
  w.Element("gml:name", "topographic");
  w.Element("core:class", "TOPOGRAPHIC");
  w.Start("core:nodes");
  w.Attr("gml:id", ids.Make("N_" + bid));
  for (const auto& c : cells) {
    w.Start("core:stateMember");
    w.Start("core:State");
    w.Attr("gml:id", c.state);
    w.Element("gml:name", c.name);
    w.Start("core:duality");
    w.Attr("xlink:href", "#" + c.id);
    w.End();
    for (const auto& t : c.transitions) {
      w.Start("core:connects");
      w.Attr("xlink:href", "#" + t);
      w.End();
    }
    w.Start("core:geometry");
    w.Start("gml:Point");
    w.Attr("gml:id", ids.Make(c.state + "_pt"));
    WriteSrs(w, frame);
    w.Element("gml:pos", Pos(c.point, frame));
    w.End(4);
  }
  w.End();
  if (!transitions.empty()) {
    w.Start("core:edges");
    w.Attr("gml:id", ids.Make("E_" + bid));
    for (const auto& t : transitions) {
      w.Start("core:transitionMember");
      w.Start("core:Transition");
      w.Attr("gml:id", t.id);
      w.Element("core:weight", FormatFixed(t.weight, 3));
      for (int ci : {t.a, t.b}) {
        w.Start("core:connects");
        w.Attr("xlink:href", "#" + cells[ci].state);
        w.End();
      }
      w.Start("core:duality");
      w.Attr("xlink:href", "#" + t.boundary);
      w.End();
      w.Start("core:geometry");
      w.Start("gml:LineString");
      w.Attr("gml:id", ids.Make(t.id + "_ls"));
      WriteSrs(w, frame);
      w.Start("gml:posList");
      w.Text(Pos(cells[t.a].point, frame) + " " + Pos(cells[t.b].point, frame));
      w.End(5);
    }
    w.End();
  }
  w.End(6);
  w.Commit();
  ReportReplaced(w, "indoorgml", report);
}

}  // namespace indoorkit::exporter
