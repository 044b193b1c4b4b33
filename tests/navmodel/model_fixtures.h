#pragma once
// Small hand-built models for the tests: two rooms and a corridor with doors and a stair.
#include "indoorkit/navmodel/model.h"

namespace indoorkit::test {

inline Ring Rect(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

/// Storey 0 and 1 of a 10 x 8 m box: rooms r1 (0..5 x 0..5), r2 (5..10 x 0..5) and corridor
/// c (0..10 x 5..8), inner faces 0.1 m off the 0.2 m walls; doors from both rooms; stairs.
inline Building TwoRoomBuilding() {
  Building b;
  b.id = "t";
  b.name = "Test & <Co>";
  b.georeference = Georeference::FromOrigin(48.7758, 9.1829, 250);
  b.footprint.outer = Rect(-0.3, -0.3, 10.3, 8.3);
  for (int level = 0; level < 2; ++level) {
    Storey s;
    s.index = level;
    s.elevation_m = 3.0 * level;
    s.height_m = 3.0;
    const std::string p = "L" + std::to_string(level) + ".";
    s.spaces.push_back({p + "r1", SpaceKind::kRoom, {Rect(0, 0, 4.9, 4.9), {}}, "0.01", "Office", 2, {}, {}});
    s.spaces.push_back({p + "r2", SpaceKind::kStairs, {Rect(5.1, 0, 10, 4.9), {}}, "", "Stairs", -1, {}, {}});
    s.spaces.push_back({p + "c", SpaceKind::kCorridor, {Rect(0, 5.1, 10, 8), {}}, "", "", -1, {}, {}});
    Wall w1;
    w1.id = p + "w1";
    w1.start = {0, 5};
    w1.end = {10, 5};
    w1.thickness_m = 0.2;
    w1.left_space = p + "c";
    w1.right_space = p + "r1";
    s.walls.push_back(w1);
    Wall w2 = w1;
    w2.id = p + "w2";
    w2.start = {5, 0};
    w2.end = {5, 5};
    w2.left_space = p + "r1";
    w2.right_space = p + "r2";
    s.walls.push_back(w2);
    Opening d1;
    d1.id = p + "d1";
    d1.wall = p + "w1";
    d1.centre = {2.5, 5};
    d1.width_m = 0.9;
    d1.space_a = p + "r1";
    d1.space_b = p + "c";
    s.openings.push_back(d1);
    Opening d2 = d1;
    d2.id = p + "d2";
    d2.centre = {7.5, 5};
    d2.space_a = p + "r2";
    s.openings.push_back(d2);
    if (level == 0) {
      Stair st;
      st.id = "st1";
      st.space = p + "r2";
      st.steps = 18;
      st.riser_m = 3.0 / 18;
      st.from_storey = 0;
      st.to_storey = 1;
      s.stairs.push_back(st);
      s.viewpoint = Viewpoint{{1, 6.5}, 90};
    }
    b.storeys.push_back(s);
  }
  return b;
}

}  // namespace indoorkit::test
