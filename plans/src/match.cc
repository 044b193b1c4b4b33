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
  IK_CHECK(scale_bar_sigma >= 0 && scale_bar_sigma < 1);
  IK_CHECK(aspect_sigma >= 0 && aspect_sigma < 1);
}

}  // namespace indoorkit

namespace indoorkit::plans {

Vec2 Similarity::Apply(const cv::Point2d& p) const {
  const double c = std::cos(angle), s = std::sin(angle);
  const double x = stretch * p.x, y = -p.y;
  return {scale * (c * x - s * y) + t.x(), scale * (s * x + c * y) + t.y()};
}

cv::Point2d Similarity::Unapply(const Vec2& local) const {
  const double c = std::cos(-angle), s = std::sin(-angle);
  const Vec2 d = (local - t) / scale;
  return {(c * d.x() - s * d.y()) / stretch, -(s * d.x() + c * d.y())};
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

// The outline in a y-up pixel frame, counter-clockwise, its duplicate and collinear vertices
// taken out.
Ring PlanRing(const std::vector<cv::Point>& outline) {
  Ring P;
  for (const auto& p : outline) P.emplace_back(p.x, -double(p.y));
  P = RemoveCollinearVertices(RemoveDuplicateVertices(P), 0.5);
  if (SignedArea(P) < 0) std::reverse(P.begin(), P.end());
  return P;
}

// The RMS distance of a ring's vertices to a polygon's boundary.
double RmsToBoundary(const Ring& r, const Polygon& q) {
  double ss = 0;
  for (const auto& p : r) ss += std::pow(DistanceToBoundary(p, q), 2);
  return std::sqrt(ss / double(r.size()));
}

// Umeyama: the similarity that maps src onto dst in least squares.
// With `fixed_scale`, the rotation and translation for that scale (the rotation does not depend
// on it).
void Umeyama(const std::vector<Vec2>& src, const std::vector<Vec2>& dst, double* scale, double* angle, Vec2* t,
             const double* fixed_scale = nullptr) {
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
  *scale = fixed_scale ? *fixed_scale : std::hypot(sxx, sxy) / std::max(1e-12, var);
  const double c = std::cos(*angle), s = std::sin(*angle);
  *t = md - *scale * Vec2(c * ms.x() - s * ms.y(), s * ms.x() + c * ms.y());
}

Ring ApplyRing(const Ring& r, double scale, double angle, const Vec2& t) {
  const double c = std::cos(angle), s = std::sin(angle);
  Ring out;
  for (const auto& p : r) out.push_back(Vec2(scale * (c * p.x() - s * p.y()), scale * (s * p.x() + c * p.y())) + t);
  return out;
}

// Symmetric closest points under (scale, angle, t): the plan samples onto the footprint, and
// the footprint samples' closest points on the transformed plan mapped back; the worst `trim`
// of the pairs left out (a missed notch, a digitising slip).
void Correspond(const Ring& P, const std::vector<Vec2>& ps, const Ring& Q, const std::vector<Vec2>& qs, double scale,
                double angle, const Vec2& t, std::vector<Vec2>* src_out, std::vector<Vec2>* dst_out, double trim = 0.1) {
  const Ring Pt = ApplyRing(P, scale, angle, t);
  std::vector<Vec2> src, dst;
  const double c = std::cos(angle), s = std::sin(angle);
  auto forward = [&](const Vec2& p) -> Vec2 { return scale * Vec2(c * p.x() - s * p.y(), s * p.x() + c * p.y()) + t; };
  for (const auto& p : ps) {
    src.push_back(p);
    dst.push_back(Closest(forward(p), Q));
  }
  for (const auto& q : qs) {
    const Vec2 on = Closest(q, Pt) - t;
    src.push_back(Vec2(c * on.x() + s * on.y(), -s * on.x() + c * on.y()) / scale);
    dst.push_back(q);
  }
  std::vector<double> d(src.size());
  for (size_t i = 0; i < src.size(); ++i) d[i] = (forward(src[i]) - dst[i]).norm();
  std::vector<double> sorted = d;
  std::sort(sorted.begin(), sorted.end());
  const double cut = sorted[size_t((1 - trim) * double(sorted.size() - 1))];
  src_out->clear();
  dst_out->clear();
  for (size_t i = 0; i < src.size(); ++i)
    if (d[i] <= cut) {
      src_out->push_back(src[i]);
      dst_out->push_back(dst[i]);
    }
}

// Trimmed symmetric ICP of the plan ring P (samples ps) onto the footprint ring Q (samples
// qs), from the similarity given; with `fixed_scale` only rotation and translation move.
void Icp(const Ring& P, const std::vector<Vec2>& ps, const Ring& Q, const std::vector<Vec2>& qs, int iterations,
         const double* fixed_scale, double* scale, double* angle, Vec2* t, double trim = 0.1) {
  std::vector<Vec2> src, dst;
  for (int it = 0; it < iterations; ++it) {
    Correspond(P, ps, Q, qs, *scale, *angle, *t, &src, &dst, trim);
    Umeyama(src, dst, scale, angle, t, fixed_scale);
  }
}

Ring Stretched(const Ring& r, double a) {
  Ring out = r;
  for (auto& p : out) p.x() *= a;
  return out;
}

// ICP with the sheet's x stretched by `stretch` too (the rectification's aspect error: a
// corner-preserving map between two rectangles is a stretch along the sheet's axes): each
// round fits the similarity to the stretched plan, then the stretch and translation to the
// pairs with the rotation and scale held (a line fit of the footprint's sheet-x on the plan's).
// No pairs are trimmed: on a long narrow building the worst tenth are the short ends, and
// without them the plan slides along its length (seeds 1-40, predicted doors within 0.5 m of
// a true one: 1536 of 1626 untrimmed, 1495 with a tenth trimmed here, 1330 for the trimmed
// similarity alone).
void IcpStretch(const Ring& P, const std::vector<Vec2>& ps, const Ring& Q, const std::vector<Vec2>& qs, int iterations,
                double* scale, double* angle, Vec2* t, double* stretch) {
  std::vector<Vec2> src, dst;
  for (int it = 0; it < iterations; ++it) {
    const Ring Pa = Stretched(P, *stretch), psa = Stretched(ps, *stretch);
    Correspond(Pa, psa, Q, qs, *scale, *angle, *t, &src, &dst, 0);
    Umeyama(src, dst, scale, angle, t);
    // v: the footprint point in the plan's unrotated, unscaled frame; x: the unstretched plan.
    const double c = std::cos(*angle), s = std::sin(*angle);
    double mx = 0, mvx = 0, mdy = 0;
    const size_t n = src.size();
    std::vector<double> x(n), vx(n);
    for (size_t i = 0; i < n; ++i) {
      const Vec2 v = Vec2(c * dst[i].x() + s * dst[i].y(), -s * dst[i].x() + c * dst[i].y()) / *scale;
      x[i] = src[i].x() / *stretch;
      vx[i] = v.x();
      mx += x[i];
      mvx += v.x();
      mdy += v.y() - src[i].y();
    }
    mx /= double(n);
    mvx /= double(n);
    mdy /= double(n);
    double sxv = 0, sxx = 0;
    for (size_t i = 0; i < n; ++i) {
      sxv += (x[i] - mx) * (vx[i] - mvx);
      sxx += (x[i] - mx) * (x[i] - mx);
    }
    if (sxx <= 0) return;
    *stretch = std::clamp(sxv / sxx, 0.9, 1.1);
    const Vec2 tau(mvx - *stretch * mx, mdy);
    *t = *scale * Vec2(c * tau.x() - s * tau.y(), s * tau.x() + c * tau.y());
  }
}

}  // namespace

Match MatchFootprint(const std::vector<cv::Point>& outline, const std::vector<std::vector<cv::Point>>& holes,
                     double px_per_m_estimate, const NorthArrow& north,
                     const std::vector<const OsmBuilding*>& candidates, const GeorefOptions& opt, Report* report) {
  opt.Check();
  Match best;
  const Ring P = PlanRing(outline);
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
  // Each candidate's best fit; the candidates are fitted on two threads (independent), the
  // best taken in the candidates' order.
  auto fit_one = [&](const OsmBuilding* b) {
    std::pair<double, Match> fit{-1.0, Match{}};
    if (b->parts.empty()) return fit;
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
    if (Area(Q) < 4) return fit;
    double qa = 0;  // the footprint's area, all parts
    for (const auto& q : parts) qa += Area(q);
    const std::vector<Vec2> qs = Sample(Q.outer, 300);
    double& local_best = fit.first;
    Match& m = fit.second;
    for (int k = 0; k < 4; ++k) {
      double angle = DominantAxisRad(Q.outer) - axis_p + k * M_PI / 2;
      double scale = std::sqrt(Area(Q) / area_p);
      Vec2 t = Centroid(Q) - scale * Vec2(std::cos(angle) * cp.x() - std::sin(angle) * cp.y(),
                                          std::sin(angle) * cp.x() + std::cos(angle) * cp.y());
      Icp(P, ps, Q.outer, qs, opt.icp_iterations, nullptr, &scale, &angle, &t);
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
        m.residual_m = RmsToBoundary(Pt.outer, Q);
      }
    }
    return fit;
  };
  std::vector<std::pair<double, Match>> fits(candidates.size(), {-1.0, Match{}});
  {
    Beside odd([&] {
      for (size_t i = 1; i < candidates.size(); i += 2) fits[i] = fit_one(candidates[i]);
    });
    for (size_t i = 0; i < candidates.size(); i += 2) fits[i] = fit_one(candidates[i]);
    odd.Join();
  }
  for (size_t i = 0; i < candidates.size(); ++i) {
    const OsmBuilding* b = candidates[i];
    const double local_best = fits[i].first;
    const Match& m = fits[i].second;
    if (local_best < 0) continue;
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

ScaleRefinement RefineScale(const std::vector<cv::Point>& outline, double measured_px_per_m, double measured_sigma,
                            double aspect_sigma, int icp_iterations, Match* m) {
  ScaleRefinement f;
  if (!m->building) return f;
  const Ring P = PlanRing(outline);
  const Ring& Q = m->footprint_local.outer;
  if (P.size() < 3 || Q.size() < 3) return f;
  const std::vector<Vec2> ps = Sample(P, 300), qs = Sample(Q, 300);
  double scale = m->local_from_px.scale, angle = m->local_from_px.angle, a = 1;
  Vec2 t = m->local_from_px.t;
  IcpStretch(P, ps, Q, qs, icp_iterations, &scale, &angle, &t, &a);
  // The fit's spread: the footprint's corners carry its digitising noise, one draw each; their
  // distances to the fitted outline (the worst tenth left out: a notch the footprint lacks) over
  // their spread along each of the sheet's axes give the log-scales' standard errors.
  const Ring Pt = ApplyRing(Stretched(P, a), scale, angle, t);
  const double c = std::cos(angle), sn = std::sin(angle);
  std::vector<double> d2;
  std::vector<Vec2> sheet;  // the corners in the sheet's axes, metres
  Vec2 mean(0, 0);
  for (const auto& q : Q) {
    d2.push_back((Closest(q, Pt) - q).squaredNorm());
    const Vec2 u = q - t;
    sheet.emplace_back(c * u.x() + sn * u.y(), -sn * u.x() + c * u.y());
    mean += sheet.back();
  }
  mean /= double(Q.size());
  std::sort(d2.begin(), d2.end());
  const size_t keep = std::min(d2.size(), std::max<size_t>(3, size_t(std::ceil(0.9 * double(d2.size())))));
  double ss = 0, sxx = 0, syy = 0;
  for (size_t i = 0; i < keep; ++i) ss += d2[i];
  for (const auto& u : sheet) {
    sxx += (u.x() - mean.x()) * (u.x() - mean.x());
    syy += (u.y() - mean.y()) * (u.y() - mean.y());
  }
  const double sigma_r = std::max(0.01, std::sqrt(ss / double(keep)));
  f.sigma_x = sigma_r / std::sqrt(std::max(1e-9, sxx));
  f.sigma_y = sigma_r / std::sqrt(std::max(1e-9, syy));
  f.fit_px_per_m_x = 1.0 / (scale * a);
  f.fit_px_per_m_y = 1.0 / scale;
  f.measured_px_per_m = measured_px_per_m;
  // Log metres per pixel along the sheet's x and y: the fit's two, the prior that the sheet was
  // rectified to its true aspect (log x - log y ~ 0, aspect_sigma), and the bar along x.
  const double lx_f = std::log(scale * a), ly_f = std::log(scale);
  const double wx = 1 / (f.sigma_x * f.sigma_x), wy = 1 / (f.sigma_y * f.sigma_y);
  const double wp = aspect_sigma > 0 ? 1 / (aspect_sigma * aspect_sigma) : 1e12;
  double wb = 0, lb = 0;
  if (measured_px_per_m > 0 && measured_sigma > 0) {
    lb = std::log(1.0 / measured_px_per_m);
    // A bar read wrong (a misread label) is no measurement: beyond three standard errors of
    // the two together it is left out.
    f.bar_used = std::abs(lx_f - lb) <= 3 * std::hypot(f.sigma_x, measured_sigma);
    if (f.bar_used) wb = 1 / (measured_sigma * measured_sigma);
  }
  const double a11 = wx + wp + wb, a12 = -wp, a22 = wy + wp;
  const double b1 = wx * lx_f + wb * lb, b2 = wy * ly_f;
  const double det = a11 * a22 - a12 * a12;
  const double lx = (b1 * a22 - a12 * b2) / det, ly = (a11 * b2 - a12 * b1) / det;
  scale = std::exp(ly);
  a = std::exp(lx - ly);
  // Rotation and translation settle again with both scales held (untrimmed, as above).
  const Ring Pa = Stretched(P, a);
  Icp(Pa, Stretched(ps, a), Q, qs, std::max(1, icp_iterations / 3), &scale, &scale, &angle, &t, 0);
  m->local_from_px = Similarity{scale, angle, t, a};
  m->residual_m = RmsToBoundary(ApplyRing(Pa, scale, angle, t), m->footprint_local);
  f.refined = true;
  f.px_per_m_x = 1.0 / (scale * a);
  f.px_per_m_y = 1.0 / scale;
  return f;
}

}  // namespace indoorkit::plans
