#include "indoorkit/navmodel/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace indoorkit {

double SignedArea(const Ring& ring) {
  const size_t n = ring.size();
  if (n < 3) return 0;
  // Shifted to the first vertex to keep precision far from the origin.
  const Vec2 o = ring[0];
  double a = 0;
  for (size_t i = 1; i + 1 < n; ++i) {
    const Vec2 p = ring[i] - o, q = ring[i + 1] - o;
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

double Area(const Polygon& polygon) {
  double a = std::abs(SignedArea(polygon.outer));
  for (const auto& h : polygon.holes) a -= std::abs(SignedArea(h));
  return a;
}

double Perimeter(const Ring& ring) {
  double p = 0;
  for (size_t i = 0; i < ring.size(); ++i) p += (ring[(i + 1) % ring.size()] - ring[i]).norm();
  return p;
}

namespace {
// Area-weighted centroid of a ring relative to `o`; returns signed area too.
void RingMoments(const Ring& ring, const Vec2& o, double* area, Vec2* first) {
  double a = 0;
  Vec2 c(0, 0);
  const size_t n = ring.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2 p = ring[i] - o, q = ring[(i + 1) % n] - o;
    const double cr = p.x() * q.y() - q.x() * p.y();
    a += cr;
    c += (p + q) * cr;
  }
  *area = 0.5 * a;
  *first = c / 6.0;
}
}  // namespace

Vec2 Centroid(const Polygon& polygon) {
  if (polygon.outer.empty()) return Vec2(0, 0);
  const Vec2 o = polygon.outer[0];
  double a, total_a = 0;
  Vec2 m, total_m(0, 0);
  RingMoments(polygon.outer, o, &a, &m);
  const double sign = a < 0 ? -1 : 1;
  total_a += sign * a;
  total_m += sign * m;
  for (const auto& h : polygon.holes) {
    RingMoments(h, o, &a, &m);
    total_a -= std::abs(a);
    total_m -= (a < 0 ? -m : m);
  }
  if (std::abs(total_a) < 1e-12) {
    Vec2 mean(0, 0);
    for (const auto& p : polygon.outer) mean += p;
    return mean / double(polygon.outer.size());
  }
  return o + total_m / total_a;
}

Box2 Bounds(const Ring& ring) {
  Box2 b;
  if (ring.empty()) return b;
  b.min = b.max = ring[0];
  for (const auto& p : ring) {
    b.min = b.min.cwiseMin(p);
    b.max = b.max.cwiseMax(p);
  }
  return b;
}

Box2 Bounds(const Polygon& polygon) { return Bounds(polygon.outer); }

bool PointInRing(const Vec2& p, const Ring& ring) {
  bool inside = false;
  const size_t n = ring.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = ring[i];
    const Vec2& b = ring[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x = (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x();
      if (p.x() < x) inside = !inside;
    }
  }
  return inside;
}

bool PointInPolygon(const Vec2& p, const Polygon& polygon) {
  if (!PointInRing(p, polygon.outer)) return false;
  for (const auto& h : polygon.holes)
    if (PointInRing(p, h)) return false;
  return true;
}

double DistancePointSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double l2 = ab.squaredNorm();
  if (l2 <= 0) return (p - a).norm();
  const double t = std::clamp((p - a).dot(ab) / l2, 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

double DistanceToBoundary(const Vec2& p, const Polygon& polygon) {
  double d = std::numeric_limits<double>::infinity();
  auto ring_d = [&](const Ring& r) {
    for (size_t i = 0; i < r.size(); ++i)
      d = std::min(d, DistancePointSegment(p, r[i], r[(i + 1) % r.size()]));
  };
  ring_d(polygon.outer);
  for (const auto& h : polygon.holes) ring_d(h);
  return d;
}

namespace {
double Orient2d(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}
bool OnSegment(const Vec2& a, const Vec2& b, const Vec2& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}
int Sign(double v, double eps) { return v > eps ? 1 : (v < -eps ? -1 : 0); }
}  // namespace

bool SegmentsIntersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double scale = std::max({(b - a).norm(), (d - c).norm(), 1e-12});
  const double eps = 1e-12 * scale * scale;
  const int d1 = Sign(Orient2d(c, d, a), eps), d2 = Sign(Orient2d(c, d, b), eps);
  const int d3 = Sign(Orient2d(a, b, c), eps), d4 = Sign(Orient2d(a, b, d), eps);
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  if (d1 == 0 && OnSegment(c, d, a)) return true;
  if (d2 == 0 && OnSegment(c, d, b)) return true;
  if (d3 == 0 && OnSegment(a, b, c)) return true;
  if (d4 == 0 && OnSegment(a, b, d)) return true;
  return false;
}

std::vector<Ring> SplitSelfIntersections(const Ring& ring, double tol) {
  const size_t n = ring.size();
  if (n < 3) return {};
  // 1. Node the ring: every proper crossing becomes a vertex on both edges.
  std::vector<std::vector<std::pair<double, Vec2>>> on_edge(n);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;
      const Vec2 &a = ring[i], &b = ring[(i + 1) % n], &c = ring[j], &d = ring[(j + 1) % n];
      const Vec2 r = b - a, q = d - c;
      const double den = r.x() * q.y() - r.y() * q.x();
      if (std::abs(den) < 1e-18) continue;
      const Vec2 ac = c - a;
      const double t = (ac.x() * q.y() - ac.y() * q.x()) / den, u = (ac.x() * r.y() - ac.y() * r.x()) / den;
      if (t < -1e-12 || t > 1 + 1e-12 || u < -1e-12 || u > 1 + 1e-12) continue;
      const Vec2 x = a + t * r;
      on_edge[i].push_back({t, x});
      on_edge[j].push_back({u, x});
    }
  Ring noded;
  for (size_t i = 0; i < n; ++i) {
    noded.push_back(ring[i]);
    auto& pts = on_edge[i];
    std::sort(pts.begin(), pts.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    for (const auto& [t, x] : pts) noded.push_back(x);
  }
  noded = RemoveDuplicateVertices(noded, tol);
  // 2. Walk; when a point repeats, the loop since its first visit is closed.
  std::vector<Ring> loops;
  Ring path;
  for (const Vec2& p : noded) {
    size_t k = path.size();
    for (size_t m = 0; m < path.size(); ++m)
      if ((path[m] - p).norm() <= std::max(tol, 1e-9)) k = m;
    if (k < path.size()) {
      Ring loop(path.begin() + static_cast<long>(k), path.end());
      path.resize(k + 1);
      if (loop.size() >= 3 && std::abs(SignedArea(loop)) > 1e-9) loops.push_back(std::move(loop));
    } else {
      path.push_back(p);
    }
  }
  if (path.size() >= 3 && std::abs(SignedArea(path)) > 1e-9) loops.push_back(std::move(path));
  return loops;
}

bool RingSelfIntersects(const Ring& ring) {
  const size_t n = ring.size();
  if (n < 4) return false;
  std::vector<Box2> boxes(n);
  for (size_t i = 0; i < n; ++i) boxes[i] = Bounds(Ring{ring[i], ring[(i + 1) % n]});
  // Sort edges by min x and sweep: O(n log n + k) on typical rings.
  std::vector<size_t> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](size_t a, size_t b) { return boxes[a].min.x() < boxes[b].min.x(); });
  for (size_t oi = 0; oi < n; ++oi) {
    const size_t i = order[oi];
    for (size_t oj = oi + 1; oj < n; ++oj) {
      const size_t j = order[oj];
      if (boxes[j].min.x() > boxes[i].max.x()) break;
      if (!boxes[i].Intersects(boxes[j])) continue;
      const size_t lo = std::min(i, j), hi = std::max(i, j);
      const bool adjacent = hi == lo + 1 || (lo == 0 && hi == n - 1);
      const Vec2 &a = ring[i], &b = ring[(i + 1) % n], &c = ring[j], &d = ring[(j + 1) % n];
      if (adjacent) {
        // Consecutive edges share one vertex; they intersect badly only if they fold back.
        const Vec2& shared = (hi == lo + 1) ? ring[hi] : ring[0];
        const Vec2 other1 = (hi == lo + 1) ? ring[lo] : ring[n - 1];
        const Vec2 other2 = (hi == lo + 1) ? ring[(hi + 1) % n] : ring[1];
        const Vec2 u = other1 - shared, v = other2 - shared;
        if (std::abs(u.x() * v.y() - u.y() * v.x()) <= 1e-12 * u.norm() * v.norm() &&
            u.dot(v) > 0)
          return true;  // spike: the two edges overlap
        continue;
      }
      if (SegmentsIntersect(a, b, c, d)) return true;
    }
  }
  return false;
}

Ring RemoveDuplicateVertices(const Ring& ring, double tol_m) {
  Ring out;
  for (const auto& p : ring)
    if (out.empty() || (p - out.back()).norm() > tol_m) out.push_back(p);
  while (out.size() > 1 && (out.front() - out.back()).norm() <= tol_m) out.pop_back();
  return out;
}

Ring RemoveCollinearVertices(const Ring& ring, double tol_m) {
  Ring r = RemoveDuplicateVertices(ring, tol_m);
  bool changed = true;
  while (changed && r.size() > 3) {
    changed = false;
    for (size_t i = 0; i < r.size() && r.size() > 3; ++i) {
      const size_t n = r.size();
      const Vec2& prev = r[(i + n - 1) % n];
      const Vec2& next = r[(i + 1) % n];
      const Vec2 d = next - prev;
      const double len = d.norm();
      const double dist = len > 0 ? std::abs(Orient2d(prev, next, r[i])) / len : 0;
      // Only drop vertices between their neighbours (no spikes folded away silently).
      if (dist <= tol_m && (r[i] - prev).dot(next - r[i]) >= 0) {
        r.erase(r.begin() + long(i));
        changed = true;
        --i;
      }
    }
  }
  return r;
}

void Orient(Polygon* polygon) {
  if (SignedArea(polygon->outer) < 0) std::reverse(polygon->outer.begin(), polygon->outer.end());
  for (auto& h : polygon->holes)
    if (SignedArea(h) > 0) std::reverse(h.begin(), h.end());
}

Vec2 InteriorPoint(const Polygon& polygon) {
  const Vec2 c = Centroid(polygon);
  const Box2 b = Bounds(polygon);
  const double size = std::max(b.max.x() - b.min.x(), b.max.y() - b.min.y());
  if (PointInPolygon(c, polygon) && DistanceToBoundary(c, polygon) > 0.03 * size)
    return c;
  Vec2 best = c;
  double best_d = -1;
  const int steps = 24;
  for (int iy = 0; iy <= steps; ++iy)
    for (int ix = 0; ix <= steps; ++ix) {
      const Vec2 p(b.min.x() + (b.max.x() - b.min.x()) * (ix + 0.5) / (steps + 1),
                   b.min.y() + (b.max.y() - b.min.y()) * (iy + 0.5) / (steps + 1));
      if (!PointInPolygon(p, polygon)) continue;
      const double d = DistanceToBoundary(p, polygon) - 1e-6 * (p - c).norm();
      if (d > best_d) {
        best_d = d;
        best = p;
      }
    }
  return best;
}

double DominantAxisRad(const Ring& r) {
  double sx = 0, sy = 0;
  for (size_t i = 0; i < r.size(); ++i) {
    const Vec2 d = r[(i + 1) % r.size()] - r[i];
    const double t = 4 * std::atan2(d.y(), d.x());
    sx += d.norm() * std::cos(t);
    sy += d.norm() * std::sin(t);
  }
  double a = std::atan2(sy, sx) / 4;
  if (a < 0) a += M_PI / 2;
  return a;
}

Ring Transformed(const Ring& ring, double angle_rad, const Vec2& t) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  Ring out;
  out.reserve(ring.size());
  for (const auto& p : ring) out.emplace_back(c * p.x() - s * p.y() + t.x(), s * p.x() + c * p.y() + t.y());
  return out;
}

Polygon Transformed(const Polygon& polygon, double angle_rad, const Vec2& t) {
  Polygon out;
  out.outer = Transformed(polygon.outer, angle_rad, t);
  for (const auto& h : polygon.holes) out.holes.push_back(Transformed(h, angle_rad, t));
  return out;
}

}  // namespace indoorkit
