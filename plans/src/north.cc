// A direction cue from the sheet: the north arrow (compass rose) beside the plan. A footprint
// that is symmetric (a rectangle, a ring, a courtyard block) matches its OSM outline equally
// well turned by 180 (or 90) degrees; the north arrow tells which way the plan is drawn.
//
// What is looked for, outside the plan drawing: a ring (a thin circle) with a needle inside it,
// and a single glyph (the "N") just beyond one end of the needle. The needle's axis is the
// principal axis of the ink inside the ring; the end with the glyph is north. Without a glyph
// the arrow is not used: the filled half of a needle is drawn either way by different makers.
#include <opencv2/imgproc.hpp>

#include <cmath>

#include "stages.h"

namespace indoorkit::plans {

NorthArrow FindNorthArrow(const Enhanced& e, const PlanRegion& pr) {
  NorthArrow best;
  cv::Mat1b near_plan;
  cv::dilate(pr.region, near_plan, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(9, 9)));
  const cv::Mat1b ink = e.dark & ~near_plan;
  cv::Mat1i l, st;
  cv::Mat cen;
  const int n = cv::connectedComponentsWithStats(ink, l, st, cen, 8, CV_32S);
  const int long_side = std::max(ink.cols, ink.rows);
  double best_score = 0;
  for (int i = 1; i < n; ++i) {
    const int w = st(i, cv::CC_STAT_WIDTH), h = st(i, cv::CC_STAT_HEIGHT);
    if (w < 0.012 * long_side || w > 0.12 * long_side || std::abs(w - h) > 0.12 * std::max(w, h)) continue;
    const cv::Rect box(st(i, cv::CC_STAT_LEFT), st(i, cv::CC_STAT_TOP), w, h);
    // A ring: its outer contour is a circle, and most of the disc inside is paper.
    const cv::Mat1b m = l(box) == i;
    std::vector<std::vector<cv::Point>> cs;
    cv::findContours(m.clone(), cs, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    if (cs.empty()) continue;
    size_t outer = 0;
    for (size_t k = 1; k < cs.size(); ++k)
      if (cv::contourArea(cs[k]) > cv::contourArea(cs[outer])) outer = k;
    const double area = cv::contourArea(cs[outer]), per = cv::arcLength(cs[outer], true);
    if (per <= 0 || 4 * M_PI * area / (per * per) < 0.8) continue;
    const double r = 0.25 * (w + h);
    const cv::Point2d c(box.x + w / 2.0, box.y + h / 2.0);
    // The ring's own pixels lie within a few pixels of radius r.
    double ring = 0, total = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (m(y, x)) {
          total += 1;
          ring += std::abs(std::hypot(box.x + x + 0.5 - c.x, box.y + y + 0.5 - c.y) - r) < std::max(3.0, 0.08 * r);
        }
    if (total <= 0 || ring / total < 0.3 || total > 0.6 * area) continue;
    // The needle: ink well inside the ring (its own component or touching the ring).
    double m00 = 0, m10 = 0, m01 = 0;
    std::vector<cv::Point2d> pts;
    const cv::Rect in = box & cv::Rect(0, 0, ink.cols, ink.rows);
    for (int y = in.y; y < in.br().y; ++y)
      for (int x = in.x; x < in.br().x; ++x)
        if (ink(y, x) && std::hypot(x + 0.5 - c.x, y + 0.5 - c.y) < 0.8 * r) {
          pts.emplace_back(x + 0.5, y + 0.5);
          m00 += 1;
          m10 += x + 0.5;
          m01 += y + 0.5;
        }
    if (m00 < 0.02 * M_PI * r * r) continue;
    const cv::Point2d g(m10 / m00, m01 / m00);
    double sxx = 0, syy = 0, sxy = 0;
    for (const auto& p : pts) {
      sxx += (p.x - g.x) * (p.x - g.x);
      syy += (p.y - g.y) * (p.y - g.y);
      sxy += (p.x - g.x) * (p.y - g.y);
    }
    const double theta = 0.5 * std::atan2(2 * sxy, sxx - syy);
    const double l1 = 0.5 * (sxx + syy) + std::sqrt(0.25 * (sxx - syy) * (sxx - syy) + sxy * sxy);
    const double l2 = 0.5 * (sxx + syy) - std::sqrt(0.25 * (sxx - syy) * (sxx - syy) + sxy * sxy);
    if (l2 > 0 && l1 / l2 < 2.5) continue;  // no elongated needle
    const cv::Point2d axis(std::cos(theta), std::sin(theta));
    // The "N": a glyph-sized component just beyond one end of the needle.
    int sense = 0, glyphs = 0;
    for (int j = 1; j < n; ++j) {
      if (j == i) continue;
      const int gw = st(j, cv::CC_STAT_WIDTH), gh = st(j, cv::CC_STAT_HEIGHT);
      if (std::max(gw, gh) > 0.9 * r || std::max(gw, gh) < 0.12 * r) continue;
      const cv::Point2d q(cen.at<double>(j, 0), cen.at<double>(j, 1));
      const cv::Point2d d = q - c;
      const double dist = std::hypot(d.x, d.y);
      if (dist < 1.0 * r || dist > 1.9 * r) continue;
      const double along = (d.x * axis.x + d.y * axis.y) / dist;
      if (std::abs(along) < std::cos(20 * M_PI / 180)) continue;
      ++glyphs;
      sense = along > 0 ? 1 : -1;
    }
    if (glyphs != 1) continue;
    const double score = m00 * ring / total;
    if (score > best_score) {
      best_score = score;
      best.found = true;
      best.centre = c;
      best.north = axis * double(sense);
    }
  }
  return best;
}

}  // namespace indoorkit::plans
