#include "indoorkit/samples/grid.h"

#include <string>

#include "indoorkit/navmodel/error.h"

namespace indoorkit::samples {

Building GridBuilding(int storeys, int rooms_per_storey, double lat_deg, double lon_deg) {
  IK_CHECK_MSG(storeys >= 1 && storeys <= 200, "storeys must be within 1..200");
  IK_CHECK_MSG(rooms_per_storey >= 4 && rooms_per_storey <= 10000, "rooms_per_storey must be within 4..10000");
  const int per_side = (rooms_per_storey + 1) / 2;
  const double bay = 4.0, depth = 5.0, corridor = 2.0, ti = 0.15, te = 0.3, height = 3.2;
  const double length = per_side * bay, width = 2 * depth + corridor;
  const Vec2 shift(-length / 2, -width / 2);  // origin at the footprint centre
  auto P = [&](double x, double y) -> Vec2 { return Vec2(x, y) + shift; };
  auto rect = [&](double x0, double y0, double x1, double y1) {
    return Polygon{{P(x0, y0), P(x1, y0), P(x1, y1), P(x0, y1)}, {}};
  };

  Building b;
  b.id = "grid" + std::to_string(storeys) + "x" + std::to_string(rooms_per_storey);
  b.name = "Grid building " + std::to_string(storeys) + " x " + std::to_string(rooms_per_storey);
  b.georeference = Georeference::FromOrigin(lat_deg, lon_deg, 250.0);
  b.footprint = rect(-te / 2, -te / 2, length + te / 2, width + te / 2);
  b.provenance.source = Source::kGenerator;
  b.attributes["building:levels"] = std::to_string(storeys);

  for (int s = 0; s < storeys; ++s) {
    Storey st;
    st.index = s;
    st.name = s == 0 ? "Ground floor" : "Floor " + std::to_string(s);
    st.elevation_m = s * height;
    st.height_m = height;
    const std::string p = std::to_string(s) + ".";
    const std::string corr = "s" + p + "0";
    Space c;
    c.id = corr;
    c.kind = SpaceKind::kCorridor;
    c.polygon = rect(te / 2, depth + ti / 2, length - te / 2, depth + corridor - ti / 2);
    c.provenance.source = Source::kGenerator;
    st.spaces.push_back(c);
    int next_wall = 1, next_open = 1;
    auto wall = [&](Vec2 a, Vec2 e, double t, bool ext, const std::string& left, const std::string& right) {
      Wall w;
      w.id = "w" + p + std::to_string(next_wall++);
      w.start = P(a.x(), a.y());
      w.end = P(e.x(), e.y());
      w.thickness_m = t;
      w.exterior = ext;
      w.left_space = left;
      w.right_space = right;
      w.provenance.source = Source::kGenerator;
      st.walls.push_back(w);
      return w.id;
    };
    for (int side = 0; side < 2; ++side)
      for (int i = 0; i < per_side; ++i) {
        const int k = side * per_side + i + 1;
        Space r;
        r.id = "s" + p + std::to_string(k);
        const double x0 = i * bay, x1 = (i + 1) * bay;
        const double y0 = side == 0 ? 0 : depth + corridor, y1 = side == 0 ? depth : width;
        r.polygon = rect(x0 + (i == 0 ? te : ti) / 2, y0 + (side == 0 ? te : ti) / 2,
                         x1 - (i == per_side - 1 ? te : ti) / 2, y1 - (side == 0 ? ti : te) / 2);
        const bool west_stairs = side == 0 && i == 0, east_stairs = side == 1 && i == per_side - 1;
        const bool lift = side == 1 && i == 0;
        r.kind = west_stairs || east_stairs ? SpaceKind::kStairs : lift ? SpaceKind::kElevator : SpaceKind::kRoom;
        if (r.kind == SpaceKind::kRoom) r.ref = std::to_string(s) + "." + (k < 10 ? "00" : k < 100 ? "0" : "") + std::to_string(k);
        if (r.kind == SpaceKind::kStairs) r.name = west_stairs ? "Stairs West" : "Stairs East";
        if (lift) r.name = "Lift";
        r.provenance.source = Source::kGenerator;
        // Walls: the corridor side (with the door), the exterior side, the partition east.
        const double yc = side == 0 ? depth : depth + corridor, ye = side == 0 ? 0 : width;
        const std::string cw = side == 0 ? wall({x0, yc}, {x1, yc}, ti, false, corr, r.id)
                                         : wall({x1, yc}, {x0, yc}, ti, false, corr, r.id);
        if (side == 0) wall({x1, ye}, {x0, ye}, te, true, r.id, "");
        else wall({x0, ye}, {x1, ye}, te, true, r.id, "");
        if (i + 1 < per_side) {
          const std::string east = "s" + p + std::to_string(k + 1);
          if (side == 0) wall({x1, y0}, {x1, y1}, ti, false, r.id, east);
          else wall({x1, y1}, {x1, y0}, ti, false, r.id, east);
        } else {
          wall({x1, side == 0 ? y0 : y1}, {x1, side == 0 ? y1 : y0}, te, true, r.id, "");
        }
        if (i == 0) wall({x0, side == 0 ? y1 : y0}, {x0, side == 0 ? y0 : y1}, te, true, r.id, "");
        Opening d;
        d.id = "o" + p + std::to_string(next_open++);
        d.kind = OpeningKind::kDoor;
        d.wall = cw;
        d.centre = P((x0 + x1) / 2, yc);
        d.width_m = r.kind == SpaceKind::kElevator ? 1.1 : 0.9;
        d.space_a = r.id;
        d.space_b = corr;
        d.provenance.source = Source::kGenerator;
        st.openings.push_back(d);
        if (r.kind == SpaceKind::kStairs && s + 1 < storeys) {
          Stair sr;
          sr.id = "st" + p + (west_stairs ? "1" : "2");
          sr.space = r.id;
          sr.steps = 18;
          sr.riser_m = height / 18;
          sr.from_storey = s;
          sr.to_storey = s + 1;
          sr.provenance.source = Source::kGenerator;
          st.stairs.push_back(sr);
        }
        st.spaces.push_back(r);
      }
    // Corridor end walls, with the exits on the ground storey.
    for (int end = 0; end < 2; ++end) {
      const double x = end == 0 ? 0 : length;
      const std::string w = end == 0 ? wall({x, depth + corridor}, {x, depth}, te, true, corr, "")
                                     : wall({x, depth}, {x, depth + corridor}, te, true, corr, "");
      if (s != 0) continue;
      Opening e;
      e.id = "o" + p + std::to_string(next_open++);
      e.kind = OpeningKind::kExit;
      e.wall = w;
      e.centre = P(x, depth + corridor / 2);
      e.width_m = 1.2;
      e.space_a = corr;
      e.provenance.source = Source::kGenerator;
      st.openings.push_back(e);
    }
    b.storeys.push_back(std::move(st));
  }
  return b;
}

}  // namespace indoorkit::samples
