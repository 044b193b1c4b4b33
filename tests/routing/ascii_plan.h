#pragma once
// Small floor plans drawn in ASCII for routing scenarios (as OSRM's cucumber tests draw
// their maps). One character is one metre:
//   '#' wall        'd' door in a wall (joins the spaces on either side; 'n' a narrow one)
//   'e' exit in an outer wall            ' ' or '.' floor
//   'A'-'Z' a room's number (ref), written anywhere inside it
//   'c' marks a corridor, 's' stairs, 'l' a lift (the space it lies in gets that kind)
// Several levels: one drawing each, level 0 first, 3 m apart; stairs and lifts that sit on
// top of each other are joined.
#include <map>
#include <set>
#include <string>
#include <vector>

#include "indoorkit/navmodel/geometry.h"
#include "indoorkit/navmodel/model.h"

namespace indoorkit::test {

inline Building AsciiBuilding(const std::vector<std::vector<std::string>>& levels) {
  Building b;
  b.id = "ascii";
  b.georeference = Georeference::FromOrigin(48.7758, 9.1829, 250);
  for (size_t li = 0; li < levels.size(); ++li) {
    const auto& rows = levels[li];
    Storey st;
    st.index = static_cast<int>(li);
    st.elevation_m = 3.0 * li;
    st.height_m = 3.0;
    const int H = static_cast<int>(rows.size());
    int W = 0;
    for (const auto& r : rows) W = std::max(W, static_cast<int>(r.size()));
    auto at = [&](int x, int y) -> char {
      if (y < 0 || y >= H || x < 0 || x >= static_cast<int>(rows[y].size())) return '\0';
      return rows[y][x];
    };
    auto floor = [&](char c) { return c != '\0' && c != '#' && c != 'd' && c != 'n' && c != 'e'; };
    std::vector<int> region(W * H, -1);
    int regions = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        if (!floor(at(x, y)) || region[y * W + x] >= 0) continue;
        std::vector<std::pair<int, int>> stack{{x, y}};
        region[y * W + x] = regions;
        while (!stack.empty()) {
          auto [cx, cy] = stack.back();
          stack.pop_back();
          for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
            const int nx = cx + dx, ny = cy + dy;
            if (floor(at(nx, ny)) && region[ny * W + nx] < 0) {
              region[ny * W + nx] = regions;
              stack.push_back({nx, ny});
            }
          }
        }
        ++regions;
      }
    // Each region: the union of its cells (x right, y up: row 0 is the north edge).
    for (int r = 0; r < regions; ++r) {
      std::vector<Polygon> cells;
      Space sp;
      sp.id = "r" + std::to_string(li) + "." + std::to_string(r);
      sp.kind = SpaceKind::kRoom;
      for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
          if (region[y * W + x] != r) continue;
          const double x0 = x, y0 = H - 1 - y;
          cells.push_back(Polygon{{{x0, y0}, {x0 + 1, y0}, {x0 + 1, y0 + 1}, {x0, y0 + 1}}, {}});
          const char c = at(x, y);
          if (c >= 'A' && c <= 'Z') sp.ref = std::string(1, c);
          if (c == 'c') sp.kind = SpaceKind::kCorridor;
          if (c == 's') sp.kind = SpaceKind::kStairs;
          if (c == 'l') sp.kind = SpaceKind::kElevator;
        }
      auto u = Union(cells);
      sp.polygon = u.front();
      sp.polygon.outer = RemoveCollinearVertices(sp.polygon.outer, 1e-9);
      st.spaces.push_back(sp);
    }
    int next = 1;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const char c = at(x, y);
        if (c != 'd' && c != 'n' && c != 'e') continue;
        std::set<int> sides;
        for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
          if (floor(at(x + dx, y + dy))) sides.insert(region[(y + dy) * W + x + dx]);
        Opening o;
        o.id = "o" + std::to_string(li) + "." + std::to_string(next++);
        o.kind = c == 'e' ? OpeningKind::kExit : OpeningKind::kDoor;
        o.centre = Vec2(x + 0.5, H - 1 - y + 0.5);
        o.width_m = c == 'n' ? 0.7 : 0.9;
        auto it = sides.begin();
        if (it != sides.end()) o.space_a = st.spaces[*it++].id;
        if (it != sides.end()) o.space_b = st.spaces[*it].id;
        st.openings.push_back(o);
      }
    b.storeys.push_back(std::move(st));
  }
  return b;
}

}  // namespace indoorkit::test
