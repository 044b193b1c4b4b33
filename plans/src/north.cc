// A direction cue from the sheet: the north arrow (compass rose) beside the plan. A footprint
// that is symmetric (a rectangle, a ring, a courtyard block) matches its OSM outline equally
// well turned by 180 (or 90) degrees; the north arrow tells which way the plan is drawn.
//
// What is looked for, outside the plan drawing: a ring (a circle found by the Hough transform,
// inked all round) with a needle inside it, and a glyph (the "N") just beyond one end of the
// needle: the ink outside the ring lies in one direction. The needle's axis is the principal
// axis of the ink inside the ring; the end towards the glyph is north. Without a glyph the
// arrow is not used: the filled half of a needle is drawn either way by different makers.
#include <opencv2/imgproc.hpp>

#include <cmath>

#include "stages.h"

namespace indoorkit::plans {

NorthArrow FindNorthArrow(const Enhanced& e, const PlanRegion& pr) {
  NorthArrow best;
  cv::Mat1b near_plan;
  cv::dilate(pr.region, near_plan, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(9, 9)));
  const cv::Mat1b ink = e.dark & ~near_plan;
  const int long_side = std::max(ink.cols, ink.rows);
  // Rings by the Hough transform at half resolution: the needle's tip and the N often touch
  // the ring, so a ring is not a component of its own.
  cv::Mat1b half;
  cv::resize(ink, half, cv::Size(), 0.5, 0.5, cv::INTER_AREA);
  cv::GaussianBlur(half, half, cv::Size(5, 5), 1.2);
  std::vector<cv::Vec3f> circles;
  cv::HoughCircles(half, circles, cv::HOUGH_GRADIENT, 1, 0.02 * long_side, 100, 30, int(0.004 * long_side),
                   int(0.04 * long_side));
  double best_score = 0;
  auto at = [&](double x, double y) {
    const int xi = int(std::lround(x)), yi = int(std::lround(y));
    return xi >= 0 && yi >= 0 && xi < ink.cols && yi < ink.rows && ink(yi, xi);
  };
  for (const auto& hc : circles) {
    cv::Point2d c(2.0 * hc[0], 2.0 * hc[1]);
    // The Hough centre is coarse (an N touching the ring pulls it): refit the circle to the
    // ink near it (Kasa's algebraic fit), twice.
    // The band narrows and the radius follows the fit: a glyph touching the ring pulls a
    // wide band's fit off by more than the ring is thick.
    double r0 = 2.0 * hc[2];
    for (int it = 0; it < 4; ++it) {
      const double tol = it == 0 ? 0.15 : it == 1 ? 0.1 : 0.07;
      double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0, sxz = 0, syz = 0, sz = 0, nn = 0;
      const cv::Rect win = cv::Rect(int(c.x - 1.3 * r0), int(c.y - 1.3 * r0), int(2.6 * r0) + 1, int(2.6 * r0) + 1) &
                           cv::Rect(0, 0, ink.cols, ink.rows);
      for (int y = win.y; y < win.br().y; ++y)
        for (int x = win.x; x < win.br().x; ++x) {
          if (!ink(y, x)) continue;
          const double d = std::hypot(x - c.x, y - c.y);
          if (std::abs(d - r0) > tol * r0) continue;
          const double z = double(x) * x + double(y) * y;
          sx += x; sy += y; sxx += double(x) * x; syy += double(y) * y; sxy += double(x) * y;
          sxz += x * z; syz += y * z; sz += z; nn += 1;
        }
      if (nn < 20) break;
      // Least squares for x^2 + y^2 + D x + E y + F = 0.
      const cv::Matx33d A(sxx, sxy, sx, sxy, syy, sy, sx, sy, nn);
      const cv::Vec3d b(-sxz, -syz, -sz);
      cv::Vec3d sol;
      if (!cv::solve(A, b, sol, cv::DECOMP_SVD)) break;
      c = cv::Point2d(-sol[0] / 2, -sol[1] / 2);
      const double rr = c.x * c.x + c.y * c.y - sol[2];
      if (rr > 0) r0 = std::sqrt(rr);
    }
    // The Hough radius is coarse: the ring is the peak of the radial ink profile, its outer
    // edge where the profile falls below half the peak.
    double r = r0, r_out = r;
    {
      std::vector<double> prof(size_t(2 * r) + 2, 0.0);
      for (int k = 0; k < 360; ++k) {
        const double a = 2 * M_PI * k / 360;
        for (size_t d = size_t(0.6 * r); d < prof.size(); ++d) prof[d] += at(c.x + d * std::cos(a), c.y + d * std::sin(a));
      }
      size_t peak = size_t(0.6 * r);
      for (size_t d = peak; d < size_t(1.5 * r) && d < prof.size(); ++d)
        if (prof[d] > prof[peak]) peak = d;
      size_t out = peak;
      while (out + 1 < prof.size() && prof[out + 1] > 0.5 * prof[peak]) ++out;
      r = double(peak);
      r_out = double(out) + 1;
    }
    // The ring: ink all round the circle.
    int on = 0;
    const int samples = 180;
    // (A ring a little elliptic, from a sheet rectified a few per cent off, still counts.)
    const double band = std::max(2.0, std::round(0.06 * r));
    for (int k = 0; k < samples; ++k) {
      const double a = 2 * M_PI * k / samples;
      bool hit = false;
      for (double dr = -band; dr <= band && !hit; dr += 1) hit = at(c.x + (r + dr) * std::cos(a), c.y + (r + dr) * std::sin(a));
      on += hit;
    }
    const double coverage = double(on) / samples;
    if (coverage < 0.85) continue;
    // The needle: the ink well inside the ring, elongated.
    const cv::Rect box = cv::Rect(int(c.x - 2 * r), int(c.y - 2 * r), int(4 * r) + 1, int(4 * r) + 1) & cv::Rect(0, 0, ink.cols, ink.rows);
    double m00 = 0, sx = 0, sy = 0;
    std::vector<cv::Point2d> needle;
    double gx = 0, gy = 0, gn = 0;  // beyond the ring: the N
    for (int y = box.y; y < box.br().y; ++y)
      for (int x = box.x; x < box.br().x; ++x) {
        if (!ink(y, x)) continue;
        const double dx = x + 0.5 - c.x, dy = y + 0.5 - c.y, d = std::hypot(dx, dy);
        if (d < 0.8 * r) {
          needle.emplace_back(x + 0.5, y + 0.5);
          m00 += 1;
          sx += x + 0.5;
          sy += y + 0.5;
        } else if (d > r_out + 2 && d < 2.0 * r) {
          gx += dx / d;
          gy += dy / d;
          gn += 1;
        }
      }
    if (m00 < 0.02 * M_PI * r * r || gn < 0.01 * M_PI * r * r) continue;
    const cv::Point2d g(sx / m00, sy / m00);
    double sxx = 0, syy = 0, sxy = 0;
    for (const auto& p : needle) {
      sxx += (p.x - g.x) * (p.x - g.x);
      syy += (p.y - g.y) * (p.y - g.y);
      sxy += (p.x - g.x) * (p.y - g.y);
    }
    const double theta = 0.5 * std::atan2(2 * sxy, sxx - syy);
    const double root = std::sqrt(0.25 * (sxx - syy) * (sxx - syy) + sxy * sxy);
    const double l1 = 0.5 * (sxx + syy) + root, l2 = 0.5 * (sxx + syy) - root;
    if (l2 > 0 && l1 / l2 < 2.5) continue;  // no elongated needle
    const cv::Point2d axis(std::cos(theta), std::sin(theta));
    // The N: the ink just beyond the ring lies in one direction, along the needle.
    const double rl = std::hypot(gx, gy);
    if (rl < 0.85 * gn) continue;
    const cv::Point2d dir(gx / rl, gy / rl);
    const double along = dir.x * axis.x + dir.y * axis.y;
    if (std::abs(along) < std::cos(25 * M_PI / 180)) continue;
    const double score = coverage * m00;
    if (score > best_score) {
      best_score = score;
      best.found = true;
      best.centre = c;
      best.north = axis * (along > 0 ? 1.0 : -1.0);
    }
  }
  return best;
}

}  // namespace indoorkit::plans
