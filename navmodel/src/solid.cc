#include "indoorkit/navmodel/solid.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>
#include <tuple>

namespace indoorkit {

namespace {

Vec3 Newell(const Ring3& r) {
  Vec3 n(0, 0, 0);
  for (size_t i = 0; i < r.size(); ++i) {
    const Vec3& a = r[i];
    const Vec3& b = r[(i + 1) % r.size()];
    n.x() += (a.y() - b.y()) * (a.z() + b.z());
    n.y() += (a.z() - b.z()) * (a.x() + b.x());
    n.z() += (a.x() - b.x()) * (a.y() + b.y());
  }
  return n;  // length = 2 x area
}

}  // namespace

Ring ProjectToPlane(const Ring3& r, const Vec3& n) {
  int axis = 0;
  if (std::abs(n.y()) > std::abs(n[axis])) axis = 1;
  if (std::abs(n.z()) > std::abs(n[axis])) axis = 2;
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  const bool flip = n[axis] < 0;
  Ring out;
  out.reserve(r.size());
  for (const auto& p : r) out.push_back(flip ? Vec2(p[v], p[u]) : Vec2(p[u], p[v]));
  return out;
}

namespace {

using Key = std::tuple<long long, long long, long long>;

}  // namespace

Vec3 FaceNormal(const Face& face) {
  const Vec3 n = Newell(face.outer);
  const double len = n.norm();
  return len > 0 ? Vec3(n / len) : Vec3(0, 0, 0);
}

double FaceArea(const Face& face) {
  double a = 0.5 * Newell(face.outer).norm();
  for (const auto& h : face.holes) a -= 0.5 * Newell(h).norm();
  return a;
}

double ShellVolume(const Shell& shell) {
  // Sum over a fan triangulation of every ring: holes run the other way and subtract.
  double v = 0;
  auto ring = [&](const Ring3& r) {
    for (size_t i = 1; i + 1 < r.size(); ++i) v += r[0].dot(r[i].cross(r[i + 1]));
  };
  for (const auto& f : shell) {
    ring(f.outer);
    for (const auto& h : f.holes) ring(h);
  }
  return v / 6.0;
}

std::vector<SolidFinding> ValidateShell(const Shell& shell, const SolidCheckOptions& opt) {
  std::vector<SolidFinding> out;
  auto add = [&](SolidError c, int face, std::string msg) { out.push_back({c, face, std::move(msg)}); };
  const double snap = opt.snap_tolerance_m;
  auto key = [&](const Vec3& p) {
    return Key{std::llround(p.x() / snap), std::llround(p.y() / snap), std::llround(p.z() / snap)};
  };

  // ---- rings and polygons
  bool rings_ok = true;
  for (size_t fi = 0; fi < shell.size(); ++fi) {
    const Face& f = shell[fi];
    const int id = static_cast<int>(fi);
    std::vector<const Ring3*> rings{&f.outer};
    for (const auto& h : f.holes) rings.push_back(&h);
    for (const Ring3* r : rings) {
      if (r->size() < 3) {
        add(SolidError::kTooFewPoints, id, "ring with " + std::to_string(r->size()) + " points");
        rings_ok = false;
        continue;
      }
      for (size_t i = 0; i < r->size(); ++i)
        if (key((*r)[i]) == key((*r)[(i + 1) % r->size()])) {
          add(SolidError::kConsecutivePointsSame, id, "two consecutive points are the same");
          rings_ok = false;
          break;
        }
    }
    // Planarity: distance of every vertex from the least-squares plane.
    std::vector<Vec3> pts;
    for (const Ring3* r : rings) pts.insert(pts.end(), r->begin(), r->end());
    if (pts.size() < 3) continue;
    Vec3 c = Vec3::Zero();
    for (const auto& p : pts) c += p;
    c /= static_cast<double>(pts.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& p : pts) cov += (p - c) * (p - c).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
    const Vec3 pn = es.eigenvectors().col(0);
    double dmax = 0;
    for (const auto& p : pts) dmax = std::max(dmax, std::abs((p - c).dot(pn)));
    if (dmax > opt.planarity_tolerance_m)
      add(SolidError::kNonPlanarDistancePlane, id,
          "a vertex lies " + std::to_string(dmax) + " m from the polygon's plane");
    // A ring whose area cancels out (a bow tie) has no Newell normal: use the plane's.
    Vec3 n = FaceNormal(f);
    const bool degenerate = n.squaredNorm() == 0;
    if (degenerate) n = pn;
    // Self-intersections and ring interactions, in the plane.
    const Ring outer2 = ProjectToPlane(f.outer, n);
    if (RingSelfIntersects(outer2)) {
      add(SolidError::kRingSelfIntersection, id, "outer ring self-intersects");
      rings_ok = false;
    } else if (degenerate) {
      add(SolidError::kTooFewPoints, id, "degenerate ring (zero area)");
      rings_ok = false;
    }
    for (const auto& h : f.holes) {
      const Ring h2 = ProjectToPlane(h, n);
      if (RingSelfIntersects(h2)) add(SolidError::kRingSelfIntersection, id, "inner ring self-intersects");
      bool crosses = false;
      for (size_t i = 0; i < h2.size() && !crosses; ++i)
        for (size_t j = 0; j < outer2.size() && !crosses; ++j)
          crosses = SegmentsIntersect(h2[i], h2[(i + 1) % h2.size()], outer2[j], outer2[(j + 1) % outer2.size()]);
      if (crosses) add(SolidError::kIntersectionRings, id, "inner ring touches or crosses the outer ring");
      else if (!h2.empty() && !PointInRing(h2[0], outer2))
        add(SolidError::kInnerRingOutside, id, "inner ring lies outside the outer ring");
    }
  }
  if (shell.size() < 4) add(SolidError::kTooFewPolygons, -1, "a shell needs at least 4 polygons");
  if (!rings_ok || shell.size() < 4) return out;

  // ---- shell: every directed edge must be matched by exactly one opposite edge.
  std::map<std::pair<Key, Key>, std::vector<int>> directed;
  for (size_t fi = 0; fi < shell.size(); ++fi) {
    auto ring = [&](const Ring3& r) {
      for (size_t i = 0; i < r.size(); ++i)
        directed[{key(r[i]), key(r[(i + 1) % r.size()])}].push_back(static_cast<int>(fi));
    };
    ring(shell[fi].outer);
    for (const auto& h : shell[fi].holes) ring(h);
  }
  std::vector<int> parent(shell.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> find = [&](int x) { return parent[x] == x ? x : parent[x] = find(parent[x]); };
  int open = 0, nonmanifold = 0, wrong = 0;
  int open_face = -1, nm_face = -1, wrong_face = -1;
  for (const auto& [edge, faces] : directed) {
    const auto rev = directed.find({edge.second, edge.first});
    const size_t n_rev = rev == directed.end() ? 0 : rev->second.size();
    if (faces.size() > 1) {
      ++wrong;
      if (wrong_face < 0) wrong_face = faces[1];
    }
    if (faces.size() + n_rev > 2) {
      ++nonmanifold;
      if (nm_face < 0) nm_face = faces[0];
    }
    if (n_rev == 0 && faces.size() == 1) {
      ++open;
      if (open_face < 0) open_face = faces[0];
    }
    if (n_rev > 0)
      for (int a : faces)
        for (int b : rev->second) parent[find(a)] = find(b);
    // An edge used twice in the same direction still joins its faces.
    for (int a : faces) parent[find(a)] = find(faces[0]);
  }
  if (open > 0)
    add(SolidError::kShellNotClosed, open_face, std::to_string(open) + " edge(s) belong to one polygon only");
  if (nonmanifold > 0)
    add(SolidError::kNonManifoldCase, nm_face, std::to_string(nonmanifold) + " edge(s) shared by more than 2 polygons");
  if (wrong > 0)
    add(SolidError::kPolygonWrongOrientation, wrong_face,
        std::to_string(wrong) + " edge(s) run the same way in two polygons");
  int components = 0;
  for (size_t i = 0; i < shell.size(); ++i)
    if (find(static_cast<int>(i)) == static_cast<int>(i)) ++components;
  if (components > 1)
    add(SolidError::kMultipleConnectedComponents, -1, std::to_string(components) + " unconnected parts");
  if (open == 0 && nonmanifold == 0 && wrong == 0 && components == 1 && ShellVolume(shell) <= 0)
    add(SolidError::kWrongOrientationShell, -1, "the polygons point into the solid");
  return out;
}

Shell ExtrudePolygon(const Polygon& polygon, double z0, double z1) {
  Polygon p = polygon;
  Orient(&p);
  Shell shell;
  auto lift = [](const Ring& r, double z, bool reverse) {
    Ring3 out;
    out.reserve(r.size());
    for (const auto& v : r) out.emplace_back(v.x(), v.y(), z);
    if (reverse) std::reverse(out.begin(), out.end());
    return out;
  };
  Face bottom{lift(p.outer, z0, true), {}};
  Face top{lift(p.outer, z1, false), {}};
  for (const auto& h : p.holes) {
    bottom.holes.push_back(lift(h, z0, true));
    top.holes.push_back(lift(h, z1, false));
  }
  shell.push_back(std::move(bottom));
  shell.push_back(std::move(top));
  auto sides = [&](const Ring& r) {
    for (size_t i = 0; i < r.size(); ++i) {
      const Vec2& a = r[i];
      const Vec2& b = r[(i + 1) % r.size()];
      shell.push_back(Face{{Vec3(a.x(), a.y(), z0), Vec3(b.x(), b.y(), z0), Vec3(b.x(), b.y(), z1),
                            Vec3(a.x(), a.y(), z1)},
                           {}});
    }
  };
  sides(p.outer);
  for (const auto& h : p.holes) sides(h);
  return shell;
}

}  // namespace indoorkit
