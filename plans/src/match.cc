// Stage 7: match the plan outline to an OSM footprint (similarity), robust to digitising
// noise, missing notches and any drawing orientation.
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "indoorkit/navmodel/error.h"
#include "indoorkit/navmodel/io.h"
#include "stages.h"

namespace indoorkit::plans {

}  // namespace indoorkit::plans

namespace indoorkit {
void GeorefOptions::Check() const {
  IK_CHECK(min_iou > 0 && min_iou <= 1);
  IK_CHECK_GT(scale_prior_sigma, 0);
  IK_CHECK(scale_prior_weight >= 0 && scale_prior_weight <= 1);
  IK_CHECK(icp_iterations >= 1 && icp_iterations <= 1000);
  IK_CHECK_GT(near_max_distance_m, 0);
}

}  // namespace indoorkit

namespace indoorkit::plans {

Vec2 Similarity::Apply(const cv::Point2d& p) const {
  const double c = std::cos(angle), s = std::sin(angle);
  const double x = p.x, y = -p.y;
  return {scale * (c * x - s * y) + t.x(), scale * (s * x + c * y) + t.y()};
}

namespace {

std::vector<Vec2> Sample(const Ring& r, int n) {
  const double per = Perimeter(r);
  std::vector<Vec2> out;
  if (per <= 0) return out;
  const double step = per / n;
  double carry = 0;
  for (size_t i = 0; i < r.size(); ++i) {
    const Vec2 a = r[i], b = r[(i + 1) % r.size()];
    const double l = (b - a).norm();
    double t = carry;
    while (t < l) {
      out.push_back(a + (b - a) * (t / l));
      t += step;
    }
    carry = t - l;
  }
  return out;
}

Vec2 Closest(const Vec2& p, const Ring& r) {
  double best = std::numeric_limits<double>::infinity();
  Vec2 out = p;
  for (size_t i = 0; i < r.size(); ++i) {
    const Vec2 a = r[i], b = r[(i + 1) % r.size()];
    const Vec2 ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / std::max(1e-12, ab.squaredNorm()), 0.0, 1.0);
    const Vec2 q = a + ab * t;
    const double d = (q - p).squaredNorm();
    if (d < best) {
      best = d;
      out = q;
    }
  }
  return out;
}

// Umeyama: the similarity that maps src onto dst in least squares.
void Umeyama(const std::vector<Vec2>& src, const std::vector<Vec2>& dst, double* scale, double* angle, Vec2* t) {
  Vec2 ms(0, 0), md(0, 0);
  for (size_t i = 0; i < src.size(); ++i) {
    ms += src[i];
    md += dst[i];
  }
  ms /= double(src.size());
  md /= double(src.size());
  double sxx = 0, sxy = 0, var = 0;
  for (size_t i = 0; i < src.size(); ++i) {
    const Vec2 a = src[i] - ms, b = dst[i] - md;
    sxx += a.dot(b);
    sxy += a.x() * b.y() - a.y() * b.x();
    var += a.squaredNorm();
  }
  *angle = std::atan2(sxy, sxx);
  *scale = std::hypot(sxx, sxy) / std::max(1e-12, var);
  const double c = std::cos(*angle), s = std::sin(*angle);
  *t = md - *scale * Vec2(c * ms.x() - s * ms.y(), s * ms.x() + c * ms.y());
}

Ring ApplyRing(const Ring& r, double scale, double angle, const Vec2& t) {
  const double c = std::cos(angle), s = std::sin(angle);
  Ring out;
  for (const auto& p : r) out.push_back(Vec2(scale * (c * p.x() - s * p.y()), scale * (s * p.x() + c * p.y())) + t);
  return out;
}

}  // namespace

Match MatchFootprint(const std::vector<cv::Point>& outline, const std::vector<std::vector<cv::Point>>& holes,
                     double px_per_m_estimate, const NorthArrow& north,
                     const std::vector<const OsmBuilding*>& candidates, const GeorefOptions& opt, Report* report) {
  opt.Check();
  Match best;
  // The outline in a y-up pixel frame.
  Ring P;
  for (const auto& p : outline) P.emplace_back(p.x, -double(p.y));
  P = RemoveCollinearVertices(RemoveDuplicateVertices(P), 0.5);
  if (SignedArea(P) < 0) std::reverse(P.begin(), P.end());
  if (P.size() < 3) return best;
  Polygon Pp{P, {}};
  for (const auto& h : holes) {
    Ring r;
    for (const auto& p : h) r.emplace_back(p.x, -double(p.y));
    r = RemoveDuplicateVertices(r);
    if (r.size() < 3) continue;
    if (SignedArea(r) > 0) std::reverse(r.begin(), r.end());
    Pp.holes.push_back(r);
  }
  const double area_p = Area(Pp);
  const Vec2 cp = Centroid(Pp);
  const double axis_p = DominantAxisRad(P);
  const std::vector<Vec2> ps = Sample(P, 300);
  double second = 0;
  std::string second_key;
  for (const OsmBuilding* b : candidates) {
    if (b->parts.empty()) continue;
    const Vec2 c = b->CentroidLonLat();
    const Georeference geo = Georeference::FromOrigin(c.y(), c.x());
    // The largest part carries the match; holes count for the overlap.
    size_t big = 0;
    double big_a = 0;
    std::vector<Polygon> parts;
    for (size_t i = 0; i < b->parts.size(); ++i) {
      const Polygon q = LocalPolygon(b->parts[i], geo);
      if (Area(q) > big_a) {
        big_a = Area(q);
        big = i;
      }
      parts.push_back(q);
    }
    const Polygon& Q = parts[big];
    if (Area(Q) < 4) continue;
    double qa = 0;  // the footprint's area, all parts
    for (const auto& q : parts) qa += Area(q);
    const std::vector<Vec2> qs = Sample(Q.outer, 300);
    double local_best = -1;
    Match m;
    for (int k = 0; k < 4; ++k) {
      double angle = DominantAxisRad(Q.outer) - axis_p + k * M_PI / 2;
      double scale = std::sqrt(Area(Q) / area_p);
      Vec2 t = Centroid(Q) - scale * Vec2(std::cos(angle) * cp.x() - std::sin(angle) * cp.y(),
                                          std::sin(angle) * cp.x() + std::cos(angle) * cp.y());
      for (int it = 0; it < opt.icp_iterations; ++it) {
        // Symmetric closest points: plan samples onto the footprint and back.
        const Ring Pt = ApplyRing(P, scale, angle, t);
        std::vector<Vec2> src, dst;
        for (const auto& p : ps) {
          src.push_back(p);
          const double c2 = std::cos(angle), s2 = std::sin(angle);
          const Vec2 pt = scale * Vec2(c2 * p.x() - s2 * p.y(), s2 * p.x() + c2 * p.y()) + t;
          dst.push_back(Closest(pt, Q.outer));
        }
        // Footprint samples: their closest point on the transformed plan, mapped back.
        const double c2 = std::cos(-angle), s2 = std::sin(-angle);
        for (const auto& q : qs) {
          const Vec2 on = Closest(q, Pt) - t;
          src.push_back(Vec2(c2 * on.x() - s2 * on.y(), s2 * on.x() + c2 * on.y()) / scale);
          dst.push_back(q);
        }
        // Trim the worst 10% (a missed notch, a digitising slip).
        std::vector<double> d(src.size());
        for (size_t i = 0; i < src.size(); ++i) {
          const double cc = std::cos(angle), ss = std::sin(angle);
          const Vec2 pt = scale * Vec2(cc * src[i].x() - ss * src[i].y(), ss * src[i].x() + cc * src[i].y()) + t;
          d[i] = (pt - dst[i]).norm();
        }
        std::vector<double> sorted = d;
        std::sort(sorted.begin(), sorted.end());
        const double cut = sorted[size_t(0.9 * (sorted.size() - 1))];
        std::vector<Vec2> s3, d3;
        for (size_t i = 0; i < src.size(); ++i)
          if (d[i] <= cut) {
            s3.push_back(src[i]);
            d3.push_back(dst[i]);
          }
        Umeyama(s3, d3, &scale, &angle, &t);
      }
      // The plan's empty holes are courtyards or rooms drawn empty: the overlap is taken
      // both with and without them, the better reading counts.
      Polygon Pt{ApplyRing(P, scale, angle, t), {}};
      double iou = 0;
      for (int with_holes = 0; with_holes <= (Pp.holes.empty() ? 0 : 1); ++with_holes) {
        if (with_holes)
          for (const auto& h : Pp.holes) Pt.holes.push_back(ApplyRing(h, scale, angle, t));
        double inter = 0;
        for (const auto& q : parts) inter += IntersectionArea(Pt, q);
        iou = std::max(iou, inter / (Area(Pt) + qa - inter));
      }
      const double px_per_m = 1.0 / scale;
      const double lr = std::log(px_per_m / std::max(1e-9, px_per_m_estimate));
      const double prior = std::exp(-0.5 * lr * lr / (opt.scale_prior_sigma * opt.scale_prior_sigma));
      // The north arrow breaks the ties of symmetric footprints: an orientation that turns the
      // plan's north more than 30 degrees away from the local +y loses 15 % of its score (a
      // tie-breaker, not a veto: an asymmetric outline that fits only one way keeps it).
      double north_factor = 1;
      if (north.found) {
        const double c3 = std::cos(angle), s3 = std::sin(angle);
        const Vec2 nl(c3 * north.north.x - s3 * -north.north.y, s3 * north.north.x + c3 * -north.north.y);
        if (nl.y() / std::max(1e-12, nl.norm()) < std::cos(30 * M_PI / 180)) north_factor = 0.85;
      }
      const double score = iou * (1 - opt.scale_prior_weight + opt.scale_prior_weight * prior) * north_factor;
      if (score > local_best) {
        local_best = score;
        m.building = b;
        m.local_from_px = Similarity{scale, angle, t};
        m.geo = geo;
        m.footprint_local = Q;
        m.iou = iou;
        m.score = score;
        double ss = 0;
        for (const auto& p : Pt.outer) ss += std::pow(DistanceToBoundary(p, Q), 2);
        m.residual_m = std::sqrt(ss / double(Pt.outer.size()));
      }
    }
    if (local_best > best.score) {
      if (best.building) {
        second = best.score;
        second_key = best.building->Key();
      }
      best = m;
    } else if (local_best > second) {
      second = local_best;
      second_key = b->Key();
    }
  }
  best.runner_up = second_key;
  best.runner_up_score = second;
  if (report && !second_key.empty())
    report->Add(Code::kPlanRunnerUp, Severity::kInfo, "georeference", second_key,
                "runner-up score " + FormatFixed(second, 3) + " (best " + FormatFixed(best.score, 3) + ")");
  if (best.building && best.iou < opt.min_iou) best.building = nullptr;
  return best;
}

}  // namespace indoorkit::plans
