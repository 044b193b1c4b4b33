#include "skeleton.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/create_straight_skeleton_from_polygon_with_holes_2.h>

namespace indoorkit::internal {

std::vector<std::pair<Vec2, Vec2>> CentrelineSegments(const Polygon& in) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Poly = CGAL::Polygon_2<K>;
  Polygon p = in;
  Orient(&p);
  p.outer = RemoveCollinearVertices(RemoveDuplicateVertices(p.outer, 1e-6), 1e-6);
  if (p.outer.size() < 3) return {};
  Poly outer;
  for (const auto& v : p.outer) outer.push_back(K::Point_2(v.x(), v.y()));
  if (!outer.is_simple()) return {};
  CGAL::Polygon_with_holes_2<K> pwh(outer);
  for (auto h : p.holes) {
    h = RemoveCollinearVertices(RemoveDuplicateVertices(h, 1e-6), 1e-6);
    if (h.size() < 3) continue;
    Poly hole;
    for (const auto& v : h) hole.push_back(K::Point_2(v.x(), v.y()));
    if (!hole.is_simple()) continue;
    if (hole.orientation() != CGAL::CLOCKWISE) hole.reverse_orientation();
    pwh.add_hole(hole);
  }
  std::vector<std::pair<Vec2, Vec2>> out;
  try {
    auto ss = CGAL::create_interior_straight_skeleton_2(pwh, K());
    if (!ss) return {};
    for (auto h = ss->halfedges_begin(); h != ss->halfedges_end(); ++h) {
      if (!h->is_inner_bisector()) continue;
      const auto& a = h->opposite()->vertex()->point();
      const auto& b = h->vertex()->point();
      // Each edge is two halfedges: keep the one whose ends are in lexicographic order.
      if (std::make_pair(a.x(), a.y()) >= std::make_pair(b.x(), b.y())) continue;
      out.emplace_back(Vec2(a.x(), a.y()), Vec2(b.x(), b.y()));
    }
  } catch (const std::exception&) {
    return {};
  }
  std::sort(out.begin(), out.end(), [](const auto& x, const auto& y) {
    return std::make_tuple(x.first.x(), x.first.y(), x.second.x(), x.second.y()) <
           std::make_tuple(y.first.x(), y.first.y(), y.second.x(), y.second.y());
  });
  return out;
}

}  // namespace indoorkit::internal
