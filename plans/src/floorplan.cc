// Stages 2-5: enhancement, binarization, signal colours, wall bridging, spaces.
#include <opencv2/imgproc.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/ximgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <set>

#include "indoorkit/navmodel/error.h"
#include "indoorkit/navmodel/geometry.h"
#include "indoorkit/navmodel/io.h"
#include "stages.h"

namespace indoorkit::plans {

}  // namespace indoorkit::plans

namespace indoorkit {
void ExtractOptions::Check() const {
  IK_CHECK(dark_threshold > 0 && dark_threshold < 1);
  IK_CHECK(line_dip > 0 && line_dip < 1);
  IK_CHECK(hairline_dip > 0 && hairline_dip <= line_dip);
  IK_CHECK(colour_saturation_min > 0 && colour_saturation_min < 1);
  IK_CHECK_GT(exterior_wall_m, 0);
  IK_CHECK_GT(max_bridge_gap_m, 0);
  IK_CHECK_GE(min_space_area_m2, 0);
  IK_CHECK_GE(min_space_width_m, 0);
  IK_CHECK_GT(corridor_elongation, 1);
  IK_CHECK(min_label_px >= 4 && min_label_px <= 200);
  IK_CHECK(face_growth_px >= 0 && face_growth_px <= 10);
  IK_CHECK(split_neck_m >= 0 && split_neck_m <= 3);
}

}  // namespace indoorkit

namespace indoorkit::plans {

namespace {
// Red among the signal colours (OpenCV hue, 0-180): [0, kRedHueEnd) and [kRedHueStart, 180].
// The sign search and the you-are-here marker take red alike. Green (the escape routes, the
// exit signs): [kGreenHueStart, kGreenHueEnd); yellow lies below it, blue above.
constexpr int kRedHueEnd = 12, kRedHueStart = 160;
constexpr int kGreenHueStart = 35, kGreenHueEnd = 90;
// The signal colour a hue belongs to: 0 red, 1 yellow, 2 green, 3 blue (and beyond).
int HueClass(int hue) {
  return hue < kRedHueEnd || hue >= kRedHueStart ? 0 : hue < kGreenHueStart ? 1 : hue < kGreenHueEnd ? 2 : 3;
}

// r grown by k px on every side, clipped to an image of the given size.
cv::Rect Padded(const cv::Rect& r, int k, const cv::Size& bounds) {
  return (r - cv::Point(k, k) + cv::Size(2 * k, 2 * k)) & cv::Rect(cv::Point(0, 0), bounds);
}

// Hairlines that blur leaves only 1-3 % below the paper (about 4 grey levels): averaged over
// 31 px along an axis they still dip clearly, but so do the horizontal strokes of glyphs,
// smeared into streaks as long as the window. A line is dark at nearly every pixel along
// it, a streak only where its glyph is: a response counts when, at 70 % of its length, the
// line's row (3 px averaged) lies below the rows 3 px to either side.
cv::Mat1b Hairlines(const cv::Mat1b& gray, double dip) {
  constexpr int kAlong = 31, kAcross = 9, kMinLength = 24;
  cv::Mat1b out = cv::Mat1b::zeros(gray.size());
  if (gray.rows < 2 * kAcross || gray.cols < 2 * kAcross) return out;
  const int thr = std::max(2, int(std::lround(dip * 255)));
  for (int axis = 0; axis < 2; ++axis) {
    // Work on rows: the vertical axis is the transposed image.
    cv::Mat1b g;
    if (axis == 0) g = gray; else cv::transpose(gray, g);
    cv::Mat1b sm, cl, g3;
    cv::blur(g, sm, cv::Size(kAlong, 1));
    cv::morphologyEx(sm, cl, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(1, kAcross)));
    cv::Mat1b r = (cl - sm) >= thr;
    cv::Mat1b wide;
    cv::morphologyEx(r, wide, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(1, 7)));
    r &= ~wide;
    cv::blur(g, g3, cv::Size(3, 1));
    cv::Mat1i lab, st;
    cv::Mat cen;
    const int n = cv::connectedComponentsWithStats(r, lab, st, cen, 8, CV_32S);
    cv::Mat1b keep = cv::Mat1b::zeros(g.size());
    for (int i = 1; i < n; ++i) {
      const int x0 = st(i, cv::CC_STAT_LEFT), y0 = st(i, cv::CC_STAT_TOP);
      const int w = st(i, cv::CC_STAT_WIDTH), h = st(i, cv::CC_STAT_HEIGHT);
      if (w < kMinLength || h > 6 || y0 < 3 || y0 + h + 3 > g.rows) continue;
      // Per column: the component's darkest row, compared with the rows 3 px away.
      std::vector<int> row(size_t(w), -1);
      std::vector<uchar> is_dark(size_t(w), 0);
      int dark = 0, cols = 0;
      for (int x = x0; x < x0 + w; ++x) {
        int best_y = -1;
        for (int y = y0; y < y0 + h; ++y)
          if (lab(y, x) == i && (best_y < 0 || g3(y, x) < g3(best_y, x))) best_y = y;
        if (best_y < 0) continue;
        ++cols;
        row[size_t(x - x0)] = best_y;
        is_dark[size_t(x - x0)] = g3(best_y, x) < std::min(g3(best_y - 3, x), g3(best_y + 3, x));
        dark += is_dark[size_t(x - x0)];
      }
      if (cols < kMinLength || dark < 0.7 * cols) continue;
      // A response 6 rows tall is a hairline the camera blurred (sigma 1.5 px) when its
      // darkest pixels run straight: within a pixel of their least-squares line at 85 % of
      // its columns (the line may lean with the rectification's residual tilt); the smear of
      // a row of small glyphs wanders across its height.
      if (h > 5) {
        double sx = 0, sy = 0, sxx = 0, sxy = 0;
        for (int x = 0; x < w; ++x) {
          const int r = row[size_t(x)];
          if (r < 0) continue;
          sx += x;
          sy += r;
          sxx += double(x) * x;
          sxy += double(x) * r;
        }
        const double den = cols * sxx - sx * sx;
        const double slope = den > 0 ? (cols * sxy - sx * sy) / den : 0;
        const double at0 = (sy - slope * sx) / cols;
        int near = 0;
        for (int x = 0; x < w; ++x) {
          const int r = row[size_t(x)];
          near += r >= 0 && std::abs(r - (at0 + slope * x)) <= 1.0;
        }
        if (near < 0.85 * cols) continue;
      }
      // The window smears a line half its length past the line's ends (into the corridor a
      // partition stops at): only the stretches dark at 5 of 7 columns are kept.
      for (int x = 0; x < w; ++x) {
        int d = 0;
        for (int k = std::max(0, x - 3); k <= std::min(w - 1, x + 3); ++k) d += is_dark[size_t(k)];
        if (d >= 5 && row[size_t(x)] >= 0) keep(row[size_t(x)], x0 + x) = 255;
      }
    }
    if (axis == 0) out |= keep;
    else {
      cv::Mat1b kt;
      cv::transpose(keep, kt);
      out |= kt;
    }
  }
  return out;
}
}  // namespace

namespace {
// The pieces of `colour` drawn as the picture's line work (see Enhance): sparse (under 0.35 of
// their box), reaching across a tenth of the picture's long side, clear of its edge and not
// round 95 % of it, of a hue class (red, yellow, green, blue: the piece's most common) whose
// such pieces outweigh the neutral ink (`gray` under `dark_level`, outside `colour`).
cv::Mat1b LineWorkInColour(const cv::Mat1b& colour, const cv::Mat1b& hue, const cv::Mat1b& gray, double dark_level) {
  cv::Mat1b out = cv::Mat1b::zeros(colour.size());
  const int reach = std::max(colour.cols, colour.rows) / 10;
  cv::Mat1i lab, st;
  cv::Mat1d centroids;
  const int n = cv::connectedComponentsWithStats(colour, lab, st, centroids, 8, CV_32S);
  std::vector<uchar> line(size_t(n), 0);  // shaped as line work
  bool any = false;
  for (int l = 1; l < n; ++l) {
    const int x = st(l, cv::CC_STAT_LEFT), y = st(l, cv::CC_STAT_TOP);
    const int w = st(l, cv::CC_STAT_WIDTH), h = st(l, cv::CC_STAT_HEIGHT), a = st(l, cv::CC_STAT_AREA);
    const bool at_edge = x == 0 || y == 0 || x + w == colour.cols || y + h == colour.rows;
    const bool round_all = w >= 0.95 * colour.cols && h >= 0.95 * colour.rows;  // a frame, a backdrop
    line[size_t(l)] = !at_edge && !round_all && a < 0.35 * double(w) * h && std::max(w, h) >= reach;
    any = any || line[size_t(l)];
  }
  if (!any) return out;
  // Each piece's hue class by its pixels' votes.
  std::vector<std::array<int, 4>> votes(size_t(n), std::array<int, 4>{});
  for (int y = 0; y < lab.rows; ++y)
    for (int x = 0; x < lab.cols; ++x) {
      const int l = lab(y, x);
      if (!line[size_t(l)]) continue;
      ++votes[size_t(l)][size_t(HueClass(hue(y, x)))];
    }
  std::vector<int> line_class(size_t(n), -1);
  std::array<double, 4> line_work{};
  for (int l = 1; l < n; ++l) {
    if (!line[size_t(l)]) continue;
    const auto& v = votes[size_t(l)];
    line_class[size_t(l)] = int(std::max_element(v.begin(), v.end()) - v.begin());
    line_work[size_t(line_class[size_t(l)])] += st(l, cv::CC_STAT_AREA);
  }
  const double neutral = cv::countNonZero((gray < dark_level) & ~colour);
  std::vector<uchar> take(size_t(n), 0);
  any = false;
  for (int l = 1; l < n; ++l) {
    const int c = line_class[size_t(l)];
    take[size_t(l)] = c >= 0 && line_work[size_t(c)] > neutral;
    any = any || take[size_t(l)];
  }
  if (!any) return out;
  for (int y = 0; y < lab.rows; ++y)
    for (int x = 0; x < lab.cols; ++x)
      if (take[size_t(lab(y, x))]) out(y, x) = 255;
  return out;
}
}  // namespace

Enhanced Enhance(const cv::Mat3b& img, const ExtractOptions& opt) {
  opt.Check();
  Enhanced e;
  // White balance: the paper (bright pixels) becomes neutral.
  cv::Mat1b g0;
  cv::cvtColor(img, g0, cv::COLOR_BGR2GRAY);
  cv::Mat hist;
  {
    int hs = 256;
    float range[] = {0, 256};
    const float* ranges = range;
    int ch = 0;
    cv::calcHist(&g0, 1, &ch, cv::Mat(), hist, 1, &hs, &ranges);
  }
  double cum = 0, total = double(g0.total());
  int p80 = 255;
  for (int i = 0; i < 256; ++i) {
    cum += hist.at<float>(i);
    if (cum >= 0.8 * total) { p80 = i; break; }
  }
  cv::Mat1b bright = g0 >= p80;
  const cv::Scalar paper = cv::mean(img, bright);
  std::vector<cv::Mat1b> ch;
  cv::split(img, ch);
  for (int c = 0; c < 3; ++c) ch[size_t(c)].convertTo(ch[size_t(c)], CV_8U, 235.0 / std::max(1.0, paper[c]));
  cv::merge(ch, e.balanced);
  // Flat field (a Wallis-like local normalisation): divide by the local paper brightness.
  cv::Mat1b g;
  cv::cvtColor(e.balanced, g, cv::COLOR_BGR2GRAY);
  const int k = std::max(15, std::max(g.cols, g.rows) / 100) | 1;
  cv::Mat1b bg_small, gs;
  cv::resize(g, gs, cv::Size(), 0.25, 0.25, cv::INTER_AREA);
  cv::dilate(gs, bg_small, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(k / 4 * 2 + 1, k / 4 * 2 + 1)));
  cv::GaussianBlur(bg_small, bg_small, cv::Size(0, 0), k / 4.0);
  cv::Mat1b bg;
  cv::resize(bg_small, bg, g.size(), 0, 0, cv::INTER_LINEAR);
  cv::max(bg, 30, bg);
  cv::divide(g, bg, e.gray, 255.0);  // saturating 8-bit division
  // Signal colours: saturated and not dark.
  cv::cvtColor(e.balanced, e.hsv, cv::COLOR_BGR2HSV);
  std::vector<cv::Mat1b> hch;
  cv::split(e.hsv, hch);
  e.colour = (hch[1] > opt.colour_saturation_min * 255) & (hch[2] > 70);
  cv::morphologyEx(e.colour, e.colour, cv::MORPH_OPEN, cv::Mat());
  // A drawing may draw its walls in a colour (a floor plan in dark red or brown): a hue whose
  // line work - sparse pieces reaching across a tenth of the picture - outweighs all neutral
  // ink is the drawing's ink, not a signal colour. Signs, bars and filled insets are solid;
  // escape-route lines and panels' frames are thin beside the walls (generated sheets, seeds
  // 1-300: 0.42 of the neutral ink at most; deepfloorplan's 45719584, walls in dark red, 2.2).
  // A coloured board, frame or wall round the sheet (reaching the picture's edge, or round
  // all of it) is no line work: taken for ink, it had six generated plans lose every space.
  const cv::Mat1b drawn_in_colour = LineWorkInColour(e.colour, hch[0], g, opt.dark_threshold * 255);
  e.colour &= ~drawn_in_colour;
  e.drawn_in_colour_px = cv::countNonZero(drawn_in_colour);
  const cv::Mat1b colour_core = e.colour.clone();
  cv::dilate(e.colour, e.colour, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(5, 5)));
  // The blurred rim of a symbol is dark but still tinted; a wall the symbol touches (an
  // arrow pointing into a doorway) is dark and neutral and stays ink.
  const cv::Mat1b rim = e.colour & ~colour_core & (hch[1] > 0.4 * opt.colour_saturation_min * 255);
  // Ink: dark in absolute terms, or a thin line darker than its surroundings (black top-hat),
  // which keeps thin partitions that blur and JPEG leave only half dark; 1-pixel breaks are
  // healed.
  cv::Mat1b blackhat;
  cv::morphologyEx(e.gray, blackhat, cv::MORPH_BLACKHAT, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(9, 9)));
  // Faint thin lines (partitions drawn hairline, then blurred by the camera) dip only 10-20 %
  // below the paper: averaged along the drawing's axes first, a line keeps its dip while
  // noise and texture average out, so a much lower threshold holds. Step edges between
  // coloured fills give no dip and no response.
  cv::Mat1b lines = cv::Mat1b::zeros(e.gray.size());
  {
    const int along = 13, across = 9;
    for (int axis = 0; axis < 2; ++axis) {
      cv::Mat1b sm, cl;
      cv::blur(e.gray, sm, axis == 0 ? cv::Size(along, 1) : cv::Size(1, along));
      cv::morphologyEx(sm, cl, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, axis == 0 ? cv::Size(1, across) : cv::Size(across, 1)));
      // ... and the pixel itself is darker than its surroundings (the averaging smears the
      // glyphs of a label into a bar, but the paper between them dips little), and the
      // response is thin across the line: a hairline gives a few pixels, a smeared line of
      // text its glyph height.
      cv::Mat1b r = ((cl - sm) > opt.line_dip * 255) & (blackhat > 0.4 * opt.line_dip * 255);
      cv::Mat1b wide;
      cv::morphologyEx(r, wide, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, axis == 0 ? cv::Size(1, 7) : cv::Size(7, 1)));
      lines |= r & ~wide;
    }
  }
  const cv::Mat1b strong = (e.gray < opt.dark_threshold * 255) | (blackhat > 40) | drawn_in_colour;
  e.dark = (strong | lines) & ~colour_core & ~rim;
  cv::morphologyEx(e.dark, e.dark, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
  e.dark &= ~colour_core & ~rim;
  e.faint = e.dark & ~strong;
  return e;
}

namespace {
// The largest outer contour of a mask (empty when there is none).
std::vector<cv::Point> LargestContour(const cv::Mat1b& mask, cv::Point offset = {}) {
  std::vector<std::vector<cv::Point>> cs;
  cv::findContours(mask, cs, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE, offset);
  size_t best = 0;
  for (size_t i = 1; i < cs.size(); ++i)
    if (cv::contourArea(cs[i]) > cv::contourArea(cs[best])) best = i;
  return cs.empty() ? std::vector<cv::Point>{} : cs[best];
}

// A closing by a k x k square that takes the paper to run on beyond the image's edge.
// (OpenCV's default border lets the erosion keep what the dilation spread to the edge: a
// drawing cropped close to its walls had the strips between them and the edge closed in.)
cv::Mat1b ClosedWithPaperBeyond(const cv::Mat1b& mask, int k) {
  const int pad = k / 2 + 1;
  cv::Mat1b padded, closed;
  cv::copyMakeBorder(mask, padded, pad, pad, pad, pad, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::morphologyEx(padded, closed, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(k, k)));
  return closed(cv::Rect(pad, pad, mask.cols, mask.rows)).clone();
}
}  // namespace

namespace {
// Panels printed close beside the plan (instructions, legend tables) are closed into its
// region across a paper gap of about the closing size, and their frames and cells become
// spaces. A panel is a framed box drawn in thin lines, clear of the building's shell (the
// thickest strokes): a piece of ink whose bounding box its own lines outline, lying outside
// the convex hull of the long thick strokes. Such boxes are cut off the region with all they
// hold. A wing drawn thin (a façade of windows, pale walls) is no such box: its walls run on
// into the rest of the building.
void TrimThinInkPanels(PlanRegion* pr, int long_side, int closing_px) {
  const cv::Mat1b ink = pr->raw(pr->box);
  const int kt = std::max(3, int(0.5 * pr->exterior_wall_px));
  cv::Mat1b core;
  cv::morphologyEx(ink, core, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(kt, kt)));
  // An exterior wall drawn dashed (windows) is a row of short thick pieces: joined first.
  const int kj = 2 * kt + 1;
  cv::morphologyEx(core, core, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(kj, kj)));
  std::vector<cv::Point> pts;
  {
    cv::Mat1i l, st;
    cv::Mat c;
    const int n = cv::connectedComponentsWithStats(core, l, st, c, 8, CV_32S);
    // Long strokes only: a bold numeral in a panel survives the opening too.
    const int min_len = std::max(3 * kt, int(0.03 * std::max(pr->box.width, pr->box.height)));
    for (int i = 1; i < n; ++i) {
      const int x = st(i, cv::CC_STAT_LEFT), y = st(i, cv::CC_STAT_TOP), w = st(i, cv::CC_STAT_WIDTH), h = st(i, cv::CC_STAT_HEIGHT);
      if (std::max(w, h) < min_len) continue;
      for (const cv::Point p : {cv::Point(x, y), cv::Point(x + w, y), cv::Point(x, y + h), cv::Point(x + w, y + h)}) pts.push_back(p);
    }
  }
  if (pts.size() < 3) return;
  std::vector<cv::Point> hull;
  cv::convexHull(pts, hull);
  cv::Mat1b shell = cv::Mat1b::zeros(pr->box.size());
  cv::fillConvexPoly(shell, hull, 255);
  cv::dilate(shell, shell, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * kt + 1, 2 * kt + 1)));
  cv::Mat1i l, st;
  cv::Mat c;
  const int n = cv::connectedComponentsWithStats(ink, l, st, c, 8, CV_32S);
  const int min_side = int(0.03 * long_side);
  cv::Mat1b cut = cv::Mat1b::zeros(ink.size());
  for (int i = 1; i < n; ++i) {
    const cv::Rect bb(st(i, cv::CC_STAT_LEFT), st(i, cv::CC_STAT_TOP), st(i, cv::CC_STAT_WIDTH), st(i, cv::CC_STAT_HEIGHT));
    if (std::min(bb.width, bb.height) < min_side) continue;
    // Beside the shell, not round it (a building outline whose only thick strokes are a
    // stair block drawn filled is a box of thin lines too).
    if (cv::countNonZero(shell(bb)) > 0) continue;
    const cv::Mat1b mine = l(bb) == i;
    // Outlined: ink of its own within 3 px of nearly all of its box's border.
    cv::Mat1b near;
    cv::dilate(mine, near, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(7, 7)));
    int border = 0, on = 0;
    for (int x = 0; x < bb.width; ++x)
      for (const int y : {0, bb.height - 1}) ++border, on += near(y, x) > 0;
    for (int y = 1; y + 1 < bb.height; ++y)
      for (const int x : {0, bb.width - 1}) ++border, on += near(y, x) > 0;
    if (on < 0.9 * border) continue;
    // With the paper between it and the building, which the closing filled.
    const cv::Rect gap = cv::Rect(bb.x - closing_px, bb.y - closing_px, bb.width + 2 * closing_px, bb.height + 2 * closing_px) &
                         cv::Rect(0, 0, cut.cols, cut.rows);
    cut(gap).setTo(255);
  }
  cut &= pr->region(pr->box) & ~shell;
  const int cut_px = cv::countNonZero(cut);
  if (cut_px == 0) return;
  // Panels hold less of the ink than the plan: if not, the shell found is no building's.
  if (cv::countNonZero(ink & cut) > 0.4 * cv::countNonZero(ink)) return;
  pr->region(pr->box).setTo(0, cut);
  pr->raw(pr->box).setTo(0, cut);
  pr->trimmed_px = cut_px;
  pr->box = cv::boundingRect(pr->region);
}
}  // namespace

PlanRegion FindPlanRegion(const Enhanced& e, const ExtractOptions& opt) {
  opt.Check();
  PlanRegion pr;
  // The plan drawing: the densest ink structure not touching the sheet border (frames,
  // edges), found on a copy where gaps of about a metre are closed.
  const int long_side = std::max(e.dark.cols, e.dark.rows);
  const int kc0 = std::max(5, int(0.012 * long_side)) | 1;
  cv::Mat1b closed0;
  cv::morphologyEx(e.dark, closed0, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(kc0, kc0)));
  cv::Mat1i labels, stats;
  cv::Mat cents;
  const int nl = cv::connectedComponentsWithStats(closed0, labels, stats, cents, 8, CV_32S);
  std::vector<int> ink(size_t(nl), 0);
  for (int y = 0; y < labels.rows; ++y)
    for (int x = 0; x < labels.cols; ++x)
      if (e.dark(y, x)) ++ink[size_t(labels(y, x))];
  const int margin = int(0.01 * long_side);
  auto box_of = [&](int i) {
    return cv::Rect(stats(i, cv::CC_STAT_LEFT), stats(i, cv::CC_STAT_TOP), stats(i, cv::CC_STAT_WIDTH), stats(i, cv::CC_STAT_HEIGHT));
  };
  // Score: ink times the number of enclosed cells (rooms). A legend, a title block or an
  // instruction panel has much text and few cells; a floor plan has many.
  //
  // A structure with no cells or nearly none is a solid bar of text, or a plan drawn so
  // small that the closing shut its rooms (a long narrow building at 10 px/m, rooms of 30 px,
  // a stair hall left: it lost to a legend's table of cells or to a title of bold glyphs with
  // more ink, seeds 101, 122, 139, 193). Its cells are counted again on its ink closed over a
  // third of the size, holes down to a quarter, each rimmed by drawn lines: 60 % of the
  // pixels round it ink (a room's walls with a door gap: 0.57-0.87; the gaps that closed
  // words of a panel's text leave between its lines are rimmed by glyph edges and the paper
  // between them, 0.31-0.53, seed 65). That count stands where it is over eight times the
  // first: a bold title's glyphs hold some times its first count at the finer closing (5.5
  // times on the real plan-evakuacii), a panel's framed boxes about three (simple_capture's,
  // whose plan of two large rooms with open doorways counts one cell either way).
  const int kc_fine = std::max(3, int(0.004 * long_side)) | 1;
  const double total_px = double(labels.total());
  auto cells = [&](int i) {
    const cv::Rect bb = box_of(i);
    const cv::Mat1b mine = labels(bb) == i;
    std::vector<std::vector<cv::Point>> cs;
    std::vector<cv::Vec4i> hier;
    cv::findContours(mine.clone(), cs, hier, cv::RETR_CCOMP, cv::CHAIN_APPROX_SIMPLE);
    int n = 0;
    for (size_t c = 0; c < cs.size(); ++c)
      if (hier[c][3] >= 0 && cv::contourArea(cs[c]) > 0.0004 * total_px) ++n;
    const int coarse = n;
    cv::Mat1b fine;
    cv::morphologyEx(e.dark(bb), fine, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(kc_fine, kc_fine)));
    fine &= mine;
    cv::findContours(fine, cs, hier, cv::RETR_CCOMP, cv::CHAIN_APPROX_SIMPLE);
    std::vector<size_t> candidates;
    for (size_t c = 0; c < cs.size(); ++c)
      if (hier[c][3] >= 0 && cv::contourArea(cs[c]) > 0.0001 * total_px) candidates.push_back(c);
    if (int(candidates.size()) <= 8 * coarse) return coarse;
    n = 0;
    for (const size_t c : candidates) {
      const cv::Rect hb = Padded(cv::boundingRect(cs[c]), 4, bb.size());
      cv::Mat1b hole = cv::Mat1b::zeros(hb.size()), rim;
      cv::drawContours(hole, cs, int(c), 255, cv::FILLED, cv::LINE_8, cv::noArray(), 0, -hb.tl());
      cv::erode(hole, hole, cv::Mat());  // (the contour's own pixels are the closed ink's)
      cv::dilate(hole, rim, cv::Mat(), cv::Point(-1, -1), 3);
      rim &= ~hole;
      n += cv::countNonZero(rim & e.dark(bb)(hb)) >= 0.6 * cv::countNonZero(rim);
    }
    return n > 8 * coarse ? n : coarse;
  };
  std::vector<int> order;
  for (int i = 1; i < nl; ++i) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return ink[size_t(a)] > ink[size_t(b)]; });
  if (order.size() > 6) order.resize(6);
  int main = 0;
  double main_score = 0;
  for (int i : order) {
    const cv::Rect bb = box_of(i);
    if (bb.x <= margin || bb.y <= margin || bb.br().x >= labels.cols - margin || bb.br().y >= labels.rows - margin) continue;
    // A drawing border (CAD sheets) spans the sheet; the plan sits inside it.
    if (bb.width > 0.85 * labels.cols && bb.height > 0.8 * labels.rows) continue;
    const double score = double(ink[size_t(i)]) * (1 + cells(i));
    if (!main || score > main_score) {
      main = i;
      main_score = score;
    }
  }
  auto too_small = [&](int i) {
    const cv::Rect bb = box_of(i);
    return bb.width < 0.08 * e.dark.cols && bb.height < 0.08 * e.dark.rows;
  };
  // The picture may be the plan itself, cropped close to its walls (the real
  // simple_capture_project, the upstream crop of simple_capture, had "no plan drawing
  // found"; floor-plan rasters drawn to the picture's edge had a table symbol or a plant
  // beside the building taken for the plan), or a scan whose plan spans it as a drawing
  // border would (a closed outer wall a few percent in). A structure touching the edge is
  // taken where it is a line drawing, not a photographed surface or a bare frame: a
  // hundredth of the picture's pixels ink at least, under 0.4 of its box, and some of its
  // ink (3 %) inside its box's inner part (its walls, not only its rim: a frame's ink is
  // all at its box's edge).
  auto line_drawing = [&](int i) {
    const cv::Rect bb = box_of(i);
    const cv::Rect inner(bb.x + bb.width / 10, bb.y + bb.height / 10, bb.width * 8 / 10, bb.height * 8 / 10);
    const int inner_ink = cv::countNonZero(e.dark(inner) & (labels(inner) == i));
    return ink[size_t(i)] >= 0.01 * e.dark.total() && ink[size_t(i)] < 0.4 * bb.area() && inner_ink >= 0.03 * ink[size_t(i)];
  };
  // It is taken where nothing clear of the edge qualifies, or where it outscores what does
  // by more than ten times: the drawings touching the edge of the real rasters scored
  // 390-680 times the table in a room or the plant in the garden clear of them. (Of 142
  // generated photos, 33 had a line drawing touching the edge round the plan, a CAD sheet's
  // frame with its title block all but one, scoring up to 4 times the plan inside it.)
  if (!order.empty() && order.front() != main && line_drawing(order.front())) {
    const int i = order.front();
    const double score = double(ink[size_t(i)]) * (1 + cells(i));
    if (main == 0 || ink[size_t(main)] < 0.001 * e.dark.total() || too_small(main) || score > 10 * main_score) {
      main = i;
      pr.fills_picture = true;
    }
  }
  if (main == 0 || ink[size_t(main)] < 0.001 * e.dark.total()) throw InputError("no plan drawing found on the sheet");
  pr.box = box_of(main);
  if (too_small(main)) throw InputError("no plan drawing found on the sheet (the largest drawing is too small)");
  pr.region = labels == main;
  if (pr.fills_picture) {
    // A sheet photographed and rectified keeps a sliver of what lies round it along its
    // edge, a line of ink a few pixels wide that closes the paper between the walls and the
    // edge (the crop photographed on a wall: the notch and the strip below were rooms again).
    // A band of 0.4 % of the long side along the edge is no part of the drawing.
    const int band = std::max(2, int(0.004 * long_side));
    pr.region.rowRange(0, band).setTo(0);
    pr.region.rowRange(pr.region.rows - band, pr.region.rows).setTo(0);
    pr.region.colRange(0, band).setTo(0);
    pr.region.colRange(pr.region.cols - band, pr.region.cols).setTo(0);
  }
  // The plan region dilated by three closings over `window` (the structures that come so
  // near it are looked at to join it), and whether structure i's ink comes within it there.
  auto near_region = [&](const cv::Rect& window) {
    cv::Mat1b near;
    cv::dilate(pr.region(window), near, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(6 * kc0 + 1, 6 * kc0 + 1)));
    return near;
  };
  auto comes_near = [&](int i, const cv::Mat1b& near, const cv::Rect& window) {
    const cv::Rect in = box_of(i) & window;
    return in.area() > 0 && cv::countNonZero((labels(in) == i) & near(in - window.tl())) > 0;
  };
  {
    // Two wings side by side along a corridor wider than the closing, open at its ends
    // (exits at both): each row of rooms is a structure of its own, and the plan was half a
    // building (seeds 183, 184, 189: 0 of 14-17 spaces, no footprint fitted). A structure
    // beside the plan (its ink within three closings of the plan's), with a fifth of its ink
    // at least and two cells of its own, along most of the plan's side (its extent along
    // that side within the plan's by 80 %, and half the plan's at least) is the plan's other
    // wing. (Before the panels are cut: a framed panel of thin lines so close is cut off
    // below.)
    const cv::Rect box = pr.box;
    const cv::Rect reach = Padded(box, 3 * kc0, labels.size());
    const cv::Mat1b near = near_region(reach);
    auto overlap = [](int a0, int a1, int b0, int b1) { return std::max(0, std::min(a1, b1) - std::max(a0, b0)); };
    for (int i : order) {
      if (i == main || ink[size_t(i)] < 0.2 * ink[size_t(main)]) continue;
      const cv::Rect bb = box_of(i);
      if ((bb & box).area() >= 0.8 * bb.area()) continue;  // inside the plan's box: below
      const int ox = overlap(bb.x, bb.br().x, box.x, box.br().x), oy = overlap(bb.y, bb.br().y, box.y, box.br().y);
      // (Its depth off that side near the plan's: a title above the plan is as close and as
      // long, and the real simple_capture's counts a cell.)
      const bool along_x = ox >= 0.8 * bb.width && ox >= 0.5 * box.width && bb.height >= 0.4 * box.height;
      const bool along_y = oy >= 0.8 * bb.height && oy >= 0.5 * box.height && bb.width >= 0.4 * box.width;
      if (!(along_x || along_y) || cells(i) < 2 || !comes_near(i, near, reach)) continue;
      pr.region |= labels == i;
      pr.box |= bb;
    }
  }
  pr.raw = e.dark & pr.region;
  // Scale prior: the thickest strokes are exterior walls.
  cv::Mat1f dt;
  cv::distanceTransform(pr.raw, dt, cv::DIST_L2, 3);
  std::vector<float> vals;
  for (int y = 0; y < dt.rows; y += 2)
    for (int x = 0; x < dt.cols; x += 2)
      if (dt(y, x) > 0) vals.push_back(dt(y, x));
  std::sort(vals.begin(), vals.end());
  const double half_thick = vals.empty() ? 3 : vals[size_t(0.985 * (vals.size() - 1))];
  pr.exterior_wall_px = std::max(3.0, 2 * half_thick);
  pr.px_per_m_estimate = pr.exterior_wall_px / opt.exterior_wall_m;
  TrimThinInkPanels(&pr, long_side, kc0);
  {
    // A wing whose ink the closing did not join to the rest (a corridor wider than the
    // closing along its side, its ends open to the other wings' corridors: seed 91, the base
    // of a U, 3 of 22 spaces found) lies in the plan's box, beside it: a structure of a
    // twentieth of the plan's ink at least, its box mostly (80 %) within the plan's, its ink
    // within three closings of the plan's, is the plan's too. (After the panels beside the
    // plan are cut off: the text inside a panel's frame lies in the box until then. A panel
    // set in the notch of an L would be taken in.)
    const cv::Rect box = pr.box;
    const cv::Mat1b near = near_region(box);
    for (int i : order) {
      if (i == main || ink[size_t(i)] < 0.05 * ink[size_t(main)]) continue;
      const cv::Rect bb = box_of(i);
      if ((bb & box).area() < 0.8 * bb.area() || !comes_near(i, near, box)) continue;
      const cv::Mat1b wing = labels == i;
      pr.region |= wing;
      pr.raw |= e.dark & wing;
      pr.box |= bb;
    }
  }
  // The first footprint guess: the region closed over about 2.5 m (exits, rows of windows),
  // its outer contour.
  {
    const int k = std::clamp(int(2.5 * pr.px_per_m_estimate), int(0.02 * long_side), int(0.06 * long_side)) | 1;
    cv::Mat1b closed = ClosedWithPaperBeyond(pr.region, k);
    std::vector<std::vector<cv::Point>> cs;
    std::vector<cv::Vec4i> hier;
    cv::findContours(closed, cs, hier, cv::RETR_CCOMP, cv::CHAIN_APPROX_SIMPLE);
    size_t best = 0;
    for (size_t i = 0; i < cs.size(); ++i)
      if (hier[i][3] < 0 && (hier[best][3] >= 0 || cv::contourArea(cs[i]) > cv::contourArea(cs[best]))) best = i;
    pr.outline = cs[best];
    {
      // Thin appendages are no part of the building: the blurred rim of a red "you are here"
      // text joined to the wall by its pin, a label run into the outer wall. An opening of the
      // filled outline by about a metre takes them off (a notch of the footprint is wider).
      // (On the outline's box, padded by more than the kernel: the same result as on the
      // whole sheet for a fraction of the work.)
      const int ko = std::clamp(int(1.2 * pr.px_per_m_estimate), int(0.008 * long_side), int(0.02 * long_side)) | 1;
      const cv::Rect ob = cv::boundingRect(pr.outline) - cv::Point(ko, ko) + cv::Size(2 * ko, 2 * ko);
      cv::Mat1b fill = cv::Mat1b::zeros(ob.size());
      cv::drawContours(fill, cs, int(best), 255, cv::FILLED, cv::LINE_8, cv::noArray(), 0, -ob.tl());
      cv::morphologyEx(fill, fill, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(ko, ko)));
      const std::vector<cv::Point> opened = LargestContour(fill, ob.tl());
      if (!opened.empty() && cv::contourArea(opened) > 0.9 * cv::contourArea(pr.outline)) pr.outline = opened;
    }
    // Courtyards: large holes with (almost) no ink inside. A room drawn empty (no label: CAD
    // sheets) is such a hole too; the footprint match weighs both readings (match.cc).
    const double outer_area = cv::contourArea(pr.outline);
    for (size_t i = 0; i < cs.size(); ++i) {
      if (hier[i][3] != int(best) || cv::contourArea(cs[i]) < 0.03 * outer_area) continue;
      // (Padded: the erosion must take the contour's own pixels, next to the walls, off.)
      const cv::Rect bb = Padded(cv::boundingRect(cs[i]), 4, e.dark.size());
      cv::Mat1b m = cv::Mat1b::zeros(bb.size());
      cv::drawContours(m, cs, int(i), 255, cv::FILLED, cv::LINE_8, cv::noArray(), 0, -bb.tl());
      cv::erode(m, m, cv::Mat(), cv::Point(-1, -1), 3);
      if (cv::countNonZero(e.dark(bb) & m) < 0.004 * cv::countNonZero(m)) pr.holes.push_back(cs[i]);
    }
  }
  {
    // Islands: a block of rooms drawn inside a ring corridor wider than the closing is an
    // ink structure of its own, enclosed by the plan's. Its ink is the plan's (its walls were
    // lost, its rooms merged with the corridor round them); the region, which decides the
    // outline, its courtyards and the panels, stays as it is. Only structures of walls' size
    // (4 m, as the wall network's long pieces): a sign standing alone in a corridor of the
    // real render is an island too, and its rim, bridged, cut the corridor.
    std::vector<std::vector<cv::Point>> cs;
    cv::findContours(pr.region(pr.box).clone(), cs, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    cv::Mat1b filled = cv::Mat1b::zeros(pr.box.size());
    cv::drawContours(filled, cs, -1, 255, cv::FILLED);
    cv::Mat1b islands = closed0(pr.box) & filled & ~pr.region(pr.box);
    cv::Mat1i il, is;
    cv::Mat ic;
    const int ni = cv::connectedComponentsWithStats(islands, il, is, ic, 8, CV_32S);
    const double min_side = 4.0 * pr.px_per_m_estimate;
    for (int i = 1; i < ni; ++i)
      if (std::max(is(i, cv::CC_STAT_WIDTH), is(i, cv::CC_STAT_HEIGHT)) >= min_side) {
        const cv::Rect b(is(i, cv::CC_STAT_LEFT), is(i, cv::CC_STAT_TOP), is(i, cv::CC_STAT_WIDTH), is(i, cv::CC_STAT_HEIGHT));
        pr.raw(pr.box)(b) |= e.dark(pr.box)(b) & (il(b) == i);
      }
  }
  return pr;
}

namespace {

// Signs that hang over walls: compact, nearly filled colour blobs of 0.25-1.5 m, or up to 1 %
// of the sheet (route lines and arrows are long or sparse and are left out: an arrow pointing
// at a door would otherwise tie the room's label to the wall network). Each hue is looked at
// alone: a red fire sign on the green route line along a corridor wall is one colour blob,
// and no compact one.
cv::Mat1b SignBlobs(const cv::Mat1b& colour, const cv::Mat3b& hsv, int min_saturation, const cv::Rect& box, double s) {
  cv::Mat1b out = cv::Mat1b::zeros(colour.size());
  cv::Mat1b hue_class = cv::Mat1b::zeros(box.size());  // 1 red, 2 yellow, 3 green, 4 blue
  for (int y = 0; y < box.height; ++y) {
    const uchar* c = colour.ptr<uchar>(box.y + y) + box.x;
    const cv::Vec3b* h = hsv.ptr<cv::Vec3b>(box.y + y) + box.x;
    uchar* o = hue_class.ptr<uchar>(y);
    for (int x = 0; x < box.width; ++x) {
      // The colour mask reaches past the colour (its blurred rim); the rim takes the hue
      // of its colour below, the neutral paper's hue means nothing.
      if (!c[x] || h[x][1] < min_saturation) continue;
      o[x] = uchar(1 + HueClass(h[x][0]));
    }
  }
  // Signs are printed at a size on paper, not in metres: on a plan drawn small a sign
  // covers more than 1.5 m.
  const double max_side = std::max(1.5 * s, 0.011 * std::max(colour.cols, colour.rows));
  const int k = std::max(9, int(std::lround(0.4 * s))) | 1;
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(k, k));
  const cv::Mat close_kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(5, 5));
  for (int cls = 1; cls <= 4; ++cls) {
    // Pictograms leave holes in a sign: fill them; then open away the route lines (narrower
    // than a sign) that touch it.
    cv::Mat1b filled = hue_class == cls;
    if (cv::countNonZero(filled) == 0) continue;
    cv::dilate(filled, filled, close_kernel);
    filled &= colour(box);
    {
      // A pictogram that reaches the sign's rim leaves a notch: close it first.
      cv::Mat1b sealed;
      cv::morphologyEx(filled, sealed, cv::MORPH_CLOSE, close_kernel);
      std::vector<std::vector<cv::Point>> cs;
      cv::findContours(sealed, cs, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
      cv::drawContours(filled, cs, -1, 255, cv::FILLED);
      // A pictogram wide open to the rim (a hose reel's disc) leaves a ring the sealing does
      // not close, and the opening then broke it in pieces (seed 50): a sign-sized piece
      // whose convex hull fills its box is a sign, hull and all.
      for (const auto& c : cs) {
        const cv::Rect b = cv::boundingRect(c);
        if (std::max(b.width, b.height) > max_side + 4 || std::min(b.width, b.height) < 0.25 * s ||
            std::max(b.width, b.height) > 1.6 * std::min(b.width, b.height))
          continue;
        std::vector<cv::Point> hull;
        cv::convexHull(c, hull);
        if (cv::contourArea(hull) >= 0.8 * b.area()) cv::fillConvexPoly(filled, hull, 255);
      }
      cv::morphologyEx(filled, filled, cv::MORPH_OPEN, kernel);
    }
    cv::Mat1i l, st;
    cv::Mat c;
    const int n = cv::connectedComponentsWithStats(filled, l, st, c, 8, CV_32S);
    std::vector<uchar> sign(size_t(n), 0);
    for (int i = 1; i < n; ++i) {
      const int w = st(i, cv::CC_STAT_WIDTH), h = st(i, cv::CC_STAT_HEIGHT);
      const double fill = double(st(i, cv::CC_STAT_AREA)) / (double(w) * h);
      // The colour mask holds a 2 px rim around the colour: the sign is 4 px smaller.
      const int sw = w - 4, sh = h - 4;
      sign[size_t(i)] = std::max(sw, sh) <= max_side && std::min(sw, sh) >= 0.25 * s &&
                        std::max(w, h) <= 1.6 * std::min(w, h) && fill > 0.6;
    }
    for (int y = 0; y < l.rows; ++y)
      for (int x = 0; x < l.cols; ++x)
        if (sign[size_t(l(y, x))]) out(box.y + y, box.x + x) = 255;
  }
  return out;
}

// Closes, row by row, the gap between two wall runs when it is at most max_gap wide not
// counting sign pixels (a wall hidden by a sign), each stretch between signs by itself (a
// sign hung between two doors hides the wall stub between them, and the two doors are wider
// than one), and at most max_total in all. A gap whose both ends are faces of walls running
// across it (`across`: the runs along the other axis, reaching `reach` pixels to one side at
// least) lies between two parallel walls: a corridor narrower than a door gap, crossed where
// the partitions on either side meet it in line (seed 24: its ring corridor was cut at every
// pair). A door lies between a wall's end and a wall or a face, never between two faces.
cv::Mat1b BridgeAlongRows(const cv::Mat1b& runs, const cv::Mat1b& signs, const cv::Mat1b& across, int max_gap,
                          int max_total, int reach) {
  cv::Mat1b out = cv::Mat1b::zeros(runs.size());
  // (Within the run's last 3 pixels: a blurred junction reaches a little past the face.)
  auto face = [&](int x0, int y, int into) {
    for (int t = 0; t < 3; ++t) {
      const int x = x0 + t * into;
      if (x < 0 || x >= across.cols) break;
      bool up = true, down = true;
      for (int k = 1; k <= reach && (up || down); ++k) {
        up = up && y - k >= 0 && across(y - k, x);
        down = down && y + k < across.rows && across(y + k, x);
      }
      if (up || down) return true;
    }
    return false;
  };
  for (int y = 0; y < runs.rows; ++y) {
    const uchar* r = runs.ptr<uchar>(y);
    const uchar* sg = signs.ptr<uchar>(y);
    uchar* o = out.ptr<uchar>(y);
    int last_end = -1;  // last wall pixel of the previous run
    int open = 0;       // non-sign pixels since it, or since the last sign
    int widest = 0;     // the most of them
    for (int x = 0; x < runs.cols; ++x) {
      if (r[x]) {
        if (last_end >= 0 && x - last_end - 1 > 0 && std::max(widest, open) <= max_gap && x - last_end - 1 <= max_total &&
            !(face(last_end, y, -1) && face(x, y, 1)))
          std::fill(o + last_end + 1, o + x, uchar(255));
        last_end = x;
        open = widest = 0;
      } else if (!sg[x]) {
        ++open;
      } else {
        widest = std::max(widest, open);
        open = 0;
      }
    }
  }
  return out;
}

// The side safety signs are printed at on the plan (one size for all): the median side of
// the square red blobs among the sign components `lab`/`st` (labelled on the crop at `at`;
// fire-safety signs: the green blobs among them are arrowheads and route stubs as often as
// signs), or `fallback` without any.
double PrintedSignSide(const cv::Mat1i& lab, const cv::Mat1i& st, const cv::Point& at, const cv::Mat3b& hsv, double s,
                       double fallback) {
  std::vector<int> sides;
  for (int k = 1; k < st.rows; ++k) {
    const int w = st(k, cv::CC_STAT_WIDTH), h = st(k, cv::CC_STAT_HEIGHT);
    if (std::min(w, h) < 0.75 * std::max(w, h) || std::max(w, h) < 0.4 * s) continue;
    const int x0 = st(k, cv::CC_STAT_LEFT), y0 = st(k, cv::CC_STAT_TOP);
    int red = 0;
    for (int y = y0; y < y0 + h; ++y)
      for (int x = x0; x < x0 + w; ++x)
        if (lab(y, x) == k) {
          const int hue = hsv(at.y + y, at.x + x)[0];
          red += hue < kRedHueEnd || hue >= kRedHueStart;
        }
    if (2 * red > st(k, cv::CC_STAT_AREA)) sides.push_back(std::max(w, h));
  }
  if (sides.empty()) return fallback;
  std::nth_element(sides.begin(), sides.begin() + long(sides.size() / 2), sides.end());
  return sides[sides.size() / 2];
}

// The green signs on `box` (the exit signs, ISO 7010 E001/E002, and the first-aid ones): the
// green of the colour mask, its breaks in the blur closed (a quarter of a sign's side) and
// what it encloses filled (the pictogram's white), opened by a third of a sign's side so that
// route lines and small arrowheads go; an arrowhead pointing at a sign may stay one blob with it.
cv::Mat1b GreenSignCores(const cv::Mat3b& hsv, const cv::Mat1b& colour, const cv::Rect& box, double sign_side) {
  cv::Mat1b green;
  cv::inRange(hsv(box), cv::Scalar(kGreenHueStart, 0, 0), cv::Scalar(kGreenHueEnd, 255, 255), green);  // hue only: the mask says signal colour
  green &= colour(box);
  const int close_px = std::max(3, int(std::lround(0.25 * sign_side))) | 1;
  cv::morphologyEx(green, green, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(close_px, close_px)));
  cv::Mat1b holes;
  cv::copyMakeBorder(~green, holes, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(255));
  cv::floodFill(holes, cv::Point(0, 0), cv::Scalar(0));
  green |= holes(cv::Rect(1, 1, green.cols, green.rows));
  const int open_px = std::max(3, int(std::lround(0.35 * sign_side))) | 1;
  cv::morphologyEx(green, green, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(open_px, open_px)));
  return green;
}

// Calls f(y, x0, x1) for every span [x0, x1) of set pixels along each row of `mask`.
template <class F>
void RowSpans(const cv::Mat1b& mask, F&& f) {
  for (int y = 0; y < mask.rows; ++y) {
    const uchar* m = mask.ptr<uchar>(y);
    for (int x = 0; x < mask.cols;) {
      if (!m[x]) {
        ++x;
        continue;
      }
      int end = x;
      while (end < mask.cols && m[end]) ++end;
      f(y, x, end);
      x = end;
    }
  }
}

// A wall that runs into a sign (or the marker) hung over it runs on beneath it, along its
// rows: the corner a sign hides, where a door's frame meets the wall, is closed on the wall's
// line (a door beside a hidden corner was open on generated plans: the skeleton end prolonged
// across it found no wall). Looked at are the spans of `hidden` along a row up to `max_span`
// long with a run's end within 2 pixels of an end of theirs. Without `stop`, the spans with
// runs at both ends are filled (a wall passing beneath); with it, those with a run at one end
// (a wall ending beneath: a corner, a T), from that end up to the first pixel of `stop` (the
// walls across, and those passing beneath), or to the middle without one (the sign is hung
// centred on the wall the other meets: filled on, the wall would stand out of it, and its end
// prolonged across a corridor cut it).
cv::Mat1b RunsUnderSigns(const cv::Mat1b& runs, const cv::Mat1b& hidden, const cv::Mat1b* stop, int max_span) {
  cv::Mat1b out = cv::Mat1b::zeros(runs.size());
  RowSpans(hidden, [&](int y, int x0, int x1) {
    if (x1 - x0 > max_span) return;
    const uchar* r = runs.ptr<uchar>(y);
    auto run_near = [&](int from, int dir) {
      for (int k = 0; k < 3; ++k)
        if (const int x = from + dir * k; x >= 0 && x < runs.cols && r[x]) return true;
      return false;
    };
    const bool before = run_near(x0 - 1, -1), after = run_near(x1, 1);
    uchar* o = out.ptr<uchar>(y);
    if (!stop) {
      if (before && after) std::fill(o + x0, o + x1, uchar(255));
    } else if (before != after) {
      const uchar* st = stop->ptr<uchar>(y);
      const int dir = before ? 1 : -1, from = before ? x0 : x1 - 1, to = before ? x1 : x0 - 1;
      int p = from;
      while (p != to && !st[p]) p += dir;
      const int last = p != to ? p : (x0 + x1) / 2 + 2 * dir;  // the wall met, or the middle
      for (int q = from; q != last + dir; q += dir) o[q] = 255;
    }
  });
  return out;
}

// The spans of `hidden` along a row that hold a pixel of `fill`, all of them: the line of a
// wall filled in beneath a sign, across the sign.
cv::Mat1b AcrossSigns(const cv::Mat1b& fill, const cv::Mat1b& hidden) {
  cv::Mat1b out = cv::Mat1b::zeros(fill.size());
  RowSpans(hidden, [&](int y, int x0, int x1) {
    const uchar* f = fill.ptr<uchar>(y);
    if (std::any_of(f + x0, f + x1, [](uchar v) { return v != 0; }))
      std::fill(out.ptr<uchar>(y) + x0, out.ptr<uchar>(y) + x1, uchar(255));
  });
  return out;
}

// The brightness's variation along the rows of `r` per unit of ink darkness: glyphs, their
// counters and the gaps between them modulate it, a wall's ink is flat but for its ends.
double RowTexture(const cv::Mat1b& gray, const cv::Rect& r) {
  double var = 0, ink_sum = 0;
  for (int y = r.y; y < r.br().y; ++y)
    for (int x = r.x; x + 1 < r.br().x; ++x) {
      var += std::abs(int(gray(y, x + 1)) - int(gray(y, x)));
      ink_sum += 255 - gray(y, x);
    }
  return var / std::max(1.0, ink_sum);
}

// Room labels among the plan's ink. Blurred glyphs merge into bars a glyph high; where a room
// is small for its label the bar meets the partitions either side, joins the wall network and
// cuts the room across (or, bridged along its row, seals it in two). A label is told from a
// wall by its body: the solid ink without the long lines that pass it (partitions, walls),
// opened by a square the thinnest walls do not hold, leaves a short bar at most a label high
// that fills most but not all of its box, does not lie on a wall's line, and whose brightness
// the glyphs modulate along it; where the photo left the glyphs apart, a word of them (below).
// Returns the ink of such bars (all of it round each, the long lines through it excepted) and
// words (their glyphs), to be taken out of the walls; `labels` counts them. All on the plan's
// box.
cv::Mat1b LabelInk(const Enhanced& e, const cv::Mat1b& raw, const cv::Rect& box, double s, int max_gap_px, int* labels) {
  *labels = 0;
  const cv::Mat1b gray = e.gray(box);
  cv::Mat1b out = cv::Mat1b::zeros(raw.size());
  const cv::Mat1b all = raw(box);
  const cv::Mat1b ink = all & e.dark(box) & ~e.faint(box);  // solid ink
  // Walls that pass a label: vertical lines of 2.4 m and more (longer than the tallest label
  // bar, below), and solid horizontal ones four times that (longer than a label).
  const int line_len = std::max(12, int(std::lround(2.0 * std::max(8.0, 1.2 * s))));
  cv::Mat1b lines_h, lines_v;
  cv::morphologyEx(all, lines_v, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(1, line_len)));
  cv::morphologyEx(ink, lines_h, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(4 * line_len, 1)));
  const cv::Mat1b keep = lines_v | lines_h;
  cv::Mat1b thick;
  // (Without the walls that pass: labels touching a partition from both sides are one bar
  // across it.)
  cv::morphologyEx(ink & ~keep, thick, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
  cv::Mat1i l, st;
  cv::Mat c;
  const int n = cv::connectedComponentsWithStats(thick, l, st, c, 8, CV_32S);
  cv::Mat1b o = out(box);
  // A label 5 mm high on a plan drawn 1:300 is 1.5 m high in it, with the blur a little more.
  const double max_h = std::max(8.0, 1.8 * s);
  // A door's leaf and swing drawn on a wall open into a bar too, and so does a piece of wall
  // between a door and a sign; but such a piece lies on its wall's line: beyond a gap no
  // wider than a door the wall runs on along the bar's rows, longer than the bar. Beyond a
  // label's end lie a partition's few pixels, the next room and its label.
  auto on_wall_line = [&](const cv::Rect& b) {
    const int run_len = std::max(int(std::lround(1.5 * s)), int(std::lround(1.5 * b.width)));
    for (int dir = -1; dir <= 1; dir += 2) {
      int run = 0;
      for (int k = 0; k <= max_gap_px + run_len; ++k) {
        const int x = dir < 0 ? b.x - 1 - k : b.br().x + k;
        if (x < 0 || x >= ink.cols) break;
        bool any = false;
        for (int y = b.y; y < b.br().y && !any; ++y) any = ink(y, x) != 0;
        run = any ? run + 1 : 0;
        // A wall runs on flat; the glyphs of the next room's label, set close (narrow rooms
        // in a row, their labels as wide as the rooms), modulate their rows (seed 102).
        if (run >= run_len) {
          const cv::Rect r(dir < 0 ? x : x - run + 1, b.y, run, b.height);
          if (RowTexture(gray, r) < 0.1) return true;
          break;
        }
      }
    }
    return false;
  };
  for (int i = 1; i < n; ++i) {
    const int w = st(i, cv::CC_STAT_WIDTH), h = st(i, cv::CC_STAT_HEIGHT);
    if (h < 4 || h > max_h || w < 1.2 * h || w > 8 * h) continue;
    const cv::Rect b(st(i, cv::CC_STAT_LEFT), st(i, cv::CC_STAT_TOP), w, h);
    const double fill = double(cv::countNonZero(ink(b))) / b.area();
    // Blurred glyphs fill their bar, but not all of it; a solid piece of wall does, a door's
    // leaf and frame drawn round its opening (a U) half of theirs at most.
    if (fill < 0.5 || fill > 0.92) continue;
    if (on_wall_line(b)) continue;
    // Glyphs, their counters and the gaps between them modulate the brightness along the
    // bar; a wall's ink is flat but for its ends. The horizontal variation per unit of ink
    // darkness (measured on generated plans): over the whole bar walls 0.02-0.07, blurred
    // labels 0.09-0.5; over its inside, the ends left out, walls under 0.03, labels 0.06-0.11.
    auto texture = [&](int inset_x, int inset_y) {
      return RowTexture(gray, cv::Rect(b.x + inset_x, b.y + inset_y, b.width - 2 * inset_x, b.height - 2 * inset_y));
    };
    if (texture(0, 0) < 0.1 && texture(2, 1) < 0.06) continue;
    const cv::Rect g = Padded(b, 2, ink.size());
    o(g) |= all(g) & ~keep(g);
    ++*labels;
  }
  // Labels whose glyphs the photo left apart are no bar: words of glyphs (as the OCR finds
  // them) a label high, off the walls' lines. Bridged along their row, such a label and the
  // partition it nearly touches, and the next room's label, were a wall across both rooms
  // (seed 44, cad at 15 px/m: 15 small rooms in two).
  // Each pass takes the words of `src`'s glyphs: the ink as it is, then opened by 3 px, which
  // parts glyphs from a door's arc drawn thin that touches them (the arc made the glyph it
  // touched no glyph, the word fell short of three, and the word's end, prolonged to the
  // partition beyond, cut the room across: seed 112).
  auto take_words = [&](const cv::Mat1b& src) {
    int join = 0;
    const std::vector<cv::Rect> words = GlyphWords(src, s, 4, &join);
    const int glyph_h = 2 * join;
    cv::Mat1i gl, gs;
    cv::Mat gc;
    if (!words.empty()) cv::connectedComponentsWithStats(src, gl, gs, gc, 8, CV_32S);
    for (const cv::Rect& b : words) {
      // (A word mostly taken already is skipped: a bar of its glyphs, the word found again in
      // the opened ink. A piece of it taken as a bar of its own - its first glyph and a bit
      // of the wall it touches - leaves the rest to take: seed 169.)
      if (b.height < 4 || b.height > max_h || b.width > 8 * b.height ||
          cv::countNonZero(o(b) & src(b)) >= 0.5 * cv::countNonZero(src(b)) || on_wall_line(b))
        continue;
      // Its glyphs only: a partition's stub the word's box takes in stays.
      cv::Mat1b glyphs = cv::Mat1b::zeros(b.size());
      std::set<int> glyph_ids;
      int word_ink = 0, glyph_ink = 0;
      for (int y = b.y; y < b.br().y; ++y)
        for (int x = b.x; x < b.br().x; ++x) {
          const int k = gl(y, x);
          if (k <= 0) continue;
          ++word_ink;
          if (gs(k, cv::CC_STAT_HEIGHT) <= 1.3 * glyph_h + 1 && gs(k, cv::CC_STAT_WIDTH) <= 2 * glyph_h + 1) {
            glyphs(y - b.y, x - b.x) = 255;
            if (gs(k, cv::CC_STAT_HEIGHT) >= 0.6 * glyph_h && gs(k, cv::CC_STAT_WIDTH) <= 1.5 * gs(k, cv::CC_STAT_HEIGHT))
              glyph_ids.insert(k);
            ++glyph_ink;
          }
        }
      // ... of three glyphs or more, each a glyph high and no wider than 1.5 times that, most of
      // its ink (a wall's piece between two doors, its partition's stub on it, is a word of one
      // or two pieces, seed 22; a dashed partition one of dashes a few pixels high, seed 39; a
      // corridor wall broken by doors, their leaves open, one of long L's).
      if (glyph_ids.size() < 3 || glyph_ink < 0.8 * word_ink) continue;
      const cv::Rect g = Padded(b, 2, ink.size());
      cv::Mat1b near = cv::Mat1b::zeros(g.size());
      glyphs.copyTo(near(b - g.tl()));
      cv::dilate(near, near, cv::Mat());
      o(g) |= all(g) & near & ~keep(g);
      ++*labels;
    }
  };
  take_words(ink & ~keep);
  take_words(thick);
  return out;
}

// The walls among the plan's ink. The wall network is the largest ink structure; signs that
// hang over a wall cut it, so connectivity is taken through them (their pixels are not
// walls). Other pieces count when they are long, or when they are straight and continue a wall
// of the network on their own line across a gap no wider than a door (a wall between two door
// gaps); labels, whose glyphs blur into bars, lie across a room, not on a wall's line.
cv::Mat1b WallNetwork(const cv::Mat1b& raw, const cv::Mat1b& signs, const cv::Rect& box, double s, int max_gap_px,
                      double exterior_px) {
  cv::Mat1b linked;
  cv::dilate(signs, linked, cv::Mat(), cv::Point(-1, -1), 2);
  const cv::Mat1b conn = raw | linked;
  cv::Mat1i wl, ws;
  cv::Mat wc;
  const int wn = cv::connectedComponentsWithStats(conn, wl, ws, wc, 8, CV_32S);
  int largest = 0;
  for (int i = 1; i < wn; ++i)
    if (!largest || ws(i, cv::CC_STAT_AREA) > ws(largest, cv::CC_STAT_AREA)) largest = i;
  std::vector<uchar> keep(size_t(wn), 0);
  for (int i = 1; i < wn; ++i)
    keep[size_t(i)] = i == largest || std::max(ws(i, cv::CC_STAT_WIDTH), ws(i, cv::CC_STAT_HEIGHT)) >= 4.0 * s;
  auto paint = [&]() {
    cv::Mat1b w = cv::Mat1b::zeros(raw.size());
    for (int y = box.y; y < box.br().y; ++y)
      for (int x = box.x; x < box.br().x; ++x)
        if (raw(y, x) && keep[size_t(wl(y, x))]) w(y, x) = 255;
    return w;
  };
  // A run is longer than the thickest wall: a thick wall across the axis is no run along it.
  const int run = std::max({5, int(std::lround(0.5 * s)), int(std::lround(1.5 * exterior_px))});
  cv::Mat1b runs[2];  // horizontal, vertical wall runs of the network so far
  auto find_runs = [&](const cv::Mat1b& w) {
    cv::morphologyEx(w, runs[0], cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(run, 1)));
    cv::morphologyEx(w, runs[1], cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(1, run)));
  };
  // A straight piece (its box and centroid) whose line meets a run of the network within a
  // door's width of one of its ends; with `beyond`, a run that goes on for that many pixels
  // along the line (on a plan drawn small a wall across is as thick as a run is long: a line
  // that meets its face continues no wall).
  auto continues_a_wall = [&](int bx, int by, int bw, int bh, int cx, int cy, int beyond = 1, int ratio = 3) {
    const int len = std::max(bw, bh), th = std::min(bw, bh);
    if (len < 0.3 * s || th > 0.45 * s || len < ratio * th) return false;
    const bool horiz = bw >= bh;
    const cv::Mat1b& r = runs[horiz ? 0 : 1];
    for (int dir = -1; dir <= 1; dir += 2) {
      // From the piece's end outwards along its line.
      for (int k = 1; k <= max_gap_px; ++k) {
        const int x = horiz ? (dir < 0 ? bx - k : bx + bw - 1 + k) : cx;
        const int y = horiz ? cy : (dir < 0 ? by - k : by + bh - 1 + k);
        if (x < 0 || y < 0 || x >= raw.cols || y >= raw.rows) break;
        bool hit = false;
        for (int o = -1; o <= 1 && !hit; ++o) {
          const int xx = horiz ? x : x + o, yy = horiz ? y + o : y;
          if (xx < 0 || yy < 0 || xx >= raw.cols || yy >= raw.rows || !r(yy, xx)) continue;
          hit = true;
          int t = 1;
          for (; t < beyond; ++t) {
            const int px = horiz ? xx + dir * t : xx, py = horiz ? yy : yy + dir * t;
            if (px < 0 || py < 0 || px >= raw.cols || py >= raw.rows || !r(py, px)) break;
          }
          if (t >= beyond) return true;
        }
        if (hit) break;
      }
    }
    return false;
  };
  const int beyond = 2 * run;  // for the pieces looked at in parts (below)
  // A corner or a T (a piece of the outer wall between windows, round the building's corner:
  // seed 34 lost a corner room with it) is no straight piece; each of its arms is. Returns
  // the arms of `piece` (its box at `at`, `area` pixels) that continue a wall, none when it
  // is too short, too thick for its size, or an arm is thicker than a wall (the bars a
  // label's glyphs leave).
  auto continuing_arms = [&](const cv::Mat1b& piece, cv::Point at, int area) {
    cv::Mat1b out = cv::Mat1b::zeros(piece.size());
    const int bw = piece.cols, bh = piece.rows;
    if (std::min(bw, bh) < 0.3 * s || std::max(bw, bh) < 1.0 * s || area > 0.45 * s * (bw + bh)) return out;
    cv::Mat1b arms[2];
    cv::Mat1i al[2], as[2];
    cv::Mat ac[2];
    int an[2];
    for (int horiz = 0; horiz < 2; ++horiz) {
      cv::morphologyEx(piece, arms[horiz], cv::MORPH_OPEN,
                       cv::getStructuringElement(cv::MORPH_RECT, horiz ? cv::Size(run, 1) : cv::Size(1, run)),
                       cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));  // (the box's edge is no ink)
      an[horiz] = cv::connectedComponentsWithStats(arms[horiz], al[horiz], as[horiz], ac[horiz], 8, CV_32S);
      for (int a = 1; a < an[horiz]; ++a)
        if (std::min(as[horiz](a, cv::CC_STAT_WIDTH), as[horiz](a, cv::CC_STAT_HEIGHT)) >
            std::max(0.45 * s, 1.2 * exterior_px))
          return out;
    }
    for (int horiz = 0; horiz < 2; ++horiz) {
      const cv::Mat1i& st = as[horiz];
      for (int a = 1; a < an[horiz]; ++a) {
        const int aw = st(a, cv::CC_STAT_WIDTH), ah = st(a, cv::CC_STAT_HEIGHT);
        if ((aw >= ah) != bool(horiz)) continue;
        // (An arm is straight by its making: twice as long as thick will do.)
        if (continues_a_wall(at.x + st(a, cv::CC_STAT_LEFT), at.y + st(a, cv::CC_STAT_TOP), aw, ah,
                             at.x + int(ac[horiz].at<double>(a, 0) + 0.5),
                             at.y + int(ac[horiz].at<double>(a, 1) + 0.5), beyond, 2))
          out |= al[horiz] == a;
      }
    }
    return out;
  };
  for (int pass = 0; pass < 2; ++pass) {
    find_runs(paint());
    bool grew = false;
    for (int i = 1; i < wn; ++i) {
      if (keep[size_t(i)]) continue;
      if (continues_a_wall(ws(i, cv::CC_STAT_LEFT), ws(i, cv::CC_STAT_TOP), ws(i, cv::CC_STAT_WIDTH),
                           ws(i, cv::CC_STAT_HEIGHT), int(wc.at<double>(i, 0) + 0.5), int(wc.at<double>(i, 1) + 0.5)) ||
          [&] {
            const cv::Rect b(ws(i, cv::CC_STAT_LEFT), ws(i, cv::CC_STAT_TOP), ws(i, cv::CC_STAT_WIDTH),
                             ws(i, cv::CC_STAT_HEIGHT));
            return cv::countNonZero(continuing_arms((wl(b) == i) & raw(b), b.tl(), ws(i, cv::CC_STAT_AREA))) > 0;
          }()) {
        keep[size_t(i)] = 1;
        grew = true;
      }
    }
    if (!grew) break;
  }
  cv::Mat1b walls = paint();
  // A piece joined to a sign's rim (the ink round a sign beside the wall it hangs on) is no
  // straight piece as a whole: the wall that runs on from under a sign to a door was lost
  // (seed 10: a room and the corridor one space). Such pieces are looked at without the
  // sign's surroundings.
  {
    cv::Mat1b rest = raw & ~walls;
    cv::dilate(linked, linked, cv::Mat(), cv::Point(-1, -1), 1);
    rest &= ~linked;
    find_runs(walls);
    cv::Mat1i rl, rs;
    cv::Mat rc;
    const int rn = cv::connectedComponentsWithStats(rest(box), rl, rs, rc, 8, CV_32S);
    for (int i = 1; i < rn; ++i) {
      const int bx = rs(i, cv::CC_STAT_LEFT), by = rs(i, cv::CC_STAT_TOP);
      const int bw = rs(i, cv::CC_STAT_WIDTH), bh = rs(i, cv::CC_STAT_HEIGHT);
      // (A piece no sign touches is a component judged above, and less strictly.) Whole when
      // straight, else its arms that continue a wall (an arrow's shaft joined to the wall
      // beside a door, seed 31, is no wall).
      const cv::Rect pb(bx, by, bw, bh);
      cv::Mat1b piece = rl(pb) == i;
      if (!continues_a_wall(box.x + bx, box.y + by, bw, bh, box.x + int(rc.at<double>(i, 0) + 0.5),
                            box.y + int(rc.at<double>(i, 1) + 0.5), beyond))
        piece = continuing_arms(piece, pb.tl() + box.tl(), rs(i, cv::CC_STAT_AREA));
      walls(pb + box.tl()) |= piece;
    }
  }
  return walls;
}

}  // namespace

std::vector<cv::Rect> JoinedWords(const cv::Mat1b& glyphs, int join) {
  cv::Mat1b joined;
  cv::dilate(glyphs, joined, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * join + 1, 1)));
  std::vector<std::vector<cv::Point>> cs;
  cv::findContours(joined, cs, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  std::vector<cv::Rect> boxes;
  boxes.reserve(cs.size());
  for (const auto& c : cs) boxes.push_back(cv::boundingRect(c));
  return boxes;
}

std::vector<cv::Rect> GlyphWords(const cv::Mat1b& glyphs, double px_per_m, size_t min_glyphs, int* join_out) {
  // Glyph height: the median of the glyph-sized pieces; words join glyphs closer than half of it.
  std::vector<int> heights;
  {
    cv::Mat1i gl, gs;
    cv::Mat gc;
    const int gn = cv::connectedComponentsWithStats(glyphs, gl, gs, gc, 8, CV_32S);
    for (int k = 1; k < gn; ++k)
      if (gs(k, cv::CC_STAT_HEIGHT) >= 3 && gs(k, cv::CC_STAT_AREA) >= 4 && gs(k, cv::CC_STAT_HEIGHT) <= 1.5 * px_per_m)
        heights.push_back(gs(k, cv::CC_STAT_HEIGHT));
  }
  std::vector<cv::Rect> words;
  if (heights.size() < std::max<size_t>(1, min_glyphs)) return words;
  std::nth_element(heights.begin(), heights.begin() + long(heights.size() / 2), heights.end());
  const int glyph_h = heights[heights.size() / 2];
  const int join = std::max(2, int(std::lround(0.5 * glyph_h)));
  if (join_out) *join_out = join;
  for (cv::Rect r : JoinedWords(glyphs, join)) {
    r.x += join, r.width -= 2 * join;  // the glyphs' own extent
    if (r.width <= 0 || r.height < 3 || r.height > 3 * glyph_h || r.width < 1.2 * r.height) continue;
    const double fill = double(cv::countNonZero(glyphs(r))) / r.area();
    if (fill < 0.15 || fill > 0.9) continue;  // not sparse specks, not a solid bar
    words.push_back(r);
  }
  return words;
}

// The pixel `t` of the way along a diagonal of `b`: from its top left (d 0) or bottom left (d 1).
cv::Point OnDiagonal(const cv::Rect& b, int d, double t) {
  return {b.x + int(std::lround(t * (b.width - 1))),
          d == 0 ? b.y + int(std::lround(t * (b.height - 1))) : b.y + int(std::lround((1 - t) * (b.height - 1)))};
}

// A lift's box `b` (its cross's corners) closed along its four sides. On each side the wall's
// line is the row (or column) from 0.15 m inside the box to 0.5 m out from it that the walls
// hold most along the side (the innermost of equals). A box is a lift's when the walls hold a
// third of every side at least and two of its sides nearly whole (80 %; a sign hides part of
// seed 18's third): then what the walls leave open on those lines (the lift's door; the wall
// pieces beside it are shorter than the axis runs the cross is told from, and were freed with
// it: `freed`) is drawn into `closure`, 3 px thick, and true returned. (An arrow's head, or a
// door's leaf and swing, reads as a small cross in a room or a corridor: no walls round it.)
bool CloseLiftSides(const cv::Mat1b& walls, const cv::Mat1b& freed, const cv::Rect& b, double s, cv::Mat1b* closure) {
  const int in = int(std::lround(0.15 * s)), out = int(std::lround(0.5 * s));
  const cv::Rect all(0, 0, walls.cols, walls.rows);
  std::vector<cv::Rect> bands;
  int whole = 0;
  for (int side = 0; side < 4; ++side) {
    const bool horiz = side < 2;  // the top and bottom sides run along x
    const int len = horiz ? b.width : b.height;
    const int edge = side == 0 ? b.y : side == 1 ? b.br().y - 1 : side == 2 ? b.x : b.br().x - 1;
    const int outward = side == 0 || side == 2 ? -1 : 1;
    int best = -1, best_count = 0;
    for (int k = -in; k <= out; ++k) {
      const int at = edge + outward * k;
      const cv::Rect line = horiz ? cv::Rect(b.x, at, b.width, 1) : cv::Rect(at, b.y, 1, b.height);
      if ((line & all) != line) continue;
      if (const int c = cv::countNonZero(walls(line)); c > best_count) best_count = c, best = at;
    }
    if (best < 0 || 3 * best_count < len) return false;
    whole += best_count >= 0.8 * len;
    bands.push_back((horiz ? cv::Rect(b.x, best - 1, b.width, 3) : cv::Rect(best - 1, b.y, 3, b.height)) & all);
  }
  if (whole < 2) return false;
  for (const cv::Rect& band : bands) (*closure)(band).setTo(255, ~walls(band) | freed(band));
  return true;
}

// Partitions drawn so faint that no pixel of them is ink, or only pieces (hairlines 2-4 grey
// levels below the paper after the photo's blur and noise; seed 45, din at 14 px/m): a line
// that runs straight across a free region from wall to wall is looked for on the whole run at
// once, where the noise averages out. On each row (column), a run is where the region lies
// 4 px either side and the row itself is the region or faint ink (the pieces the hairline
// test found); each run 1.5 m or longer is a candidate. Its dip: the mean grey of the darker
// side's row, 4 px off, less the row's (a line is darker than the paper on both sides, not
// beside a darker line; signal colours and the free space's other ink, glyphs, left out, 2 px
// round). It must be at least 2 grey levels and stand 4.5 noise units above zero (the noise:
// the spread of the pixels' dips over the region, divided by the root of half the run:
// neighbouring pixels share the blur); the largest within 2 px across (one cut a line); carried
// by 6 of the run's 8 stretches (a door's gap in it at most; a label's glyphs in a row dip on
// one or two), its median pixel dipping half the mean (a row of pale names spread across
// rooms dips at its glyphs only). The region must run on a metre beyond it on both sides, at
// 70 % of its length.
// Stair flights (their treads are such lines) are left alone. Returns the cuts.
cv::Mat1b FaintPartitionCuts(const Enhanced& e, const cv::Mat1b& free_all, const cv::Mat1b& faint_ink,
                             const std::vector<cv::Rect>& stair_boxes, double s, int* count) {
  cv::Mat1b cuts_all = cv::Mat1b::zeros(free_all.size());
  *count = 0;
  const cv::Rect roi = Padded(cv::boundingRect(free_all), 4, free_all.size());
  if (roi.area() <= 0) return cuts_all;
  constexpr int kOff = 4;
  const int min_run = std::max(12, int(std::lround(1.5 * s)));
  const int beyond = std::max(6, int(std::lround(1.0 * s)));
  cv::Mat1b usable = free_all(roi).clone();
  for (const auto& b : stair_boxes) {
    const cv::Rect pad = Padded(b - roi.tl(), int(std::lround(0.5 * s)), usable.size());
    if (pad.area() > 0) usable(pad).setTo(0);
  }
  cv::Mat1f g;
  e.gray(roi).convertTo(g, CV_32F);
  cv::Mat1b cuts = cuts_all(roi);
  for (int axis = 0; axis < 2; ++axis) {
    // Left out of the sums: signal colours and the ink in the free space (glyphs, a name set
    // small and pale under a room's number), 2 px round, but for faint ink that runs along the
    // axis for 7 px (what the hairline test found of the partition itself).
    cv::Mat1b along_axis, skip;
    cv::morphologyEx(faint_ink(roi), along_axis, cv::MORPH_OPEN,
                     cv::getStructuringElement(cv::MORPH_RECT, axis == 0 ? cv::Size(7, 1) : cv::Size(1, 7)));
    cv::dilate(e.colour(roi) | (e.dark(roi) & free_all(roi) & ~along_axis), skip,
               cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5)));
    // Rows of the (transposed, for columns) images.
    cv::Mat1b fr, sk, fa;
    cv::Mat1f gr;
    if (axis == 0) fr = usable, sk = skip, gr = g, fa = faint_ink(roi);
    else cv::transpose(usable, fr), cv::transpose(skip, sk), cv::transpose(g, gr), cv::transpose(faint_ink(roi), fa);
    cv::Mat1i lab;
    const int n = cv::connectedComponents(fr, lab, 4, CV_32S);
    // Each region's noise: the median absolute dip (the mean grey 4 px either side less the
    // pixel's) over a third of its pixels, x 1.4826, and no less than the grey's quantisation
    // leaves (paper that saturates at 254 has most dips exactly 0: a median of 0 had the
    // region skipped, seed 22's row of rooms merged into one).
    std::vector<std::vector<float>> vals(static_cast<size_t>(n));
    for (int y = kOff; y + kOff < gr.rows; ++y)
      for (int x = 0; x < gr.cols; ++x)
        if (const int l = lab(y, x); l > 0 && !sk(y, x) && (x + y) % 3 == 0)
          vals[size_t(l)].push_back(std::abs(0.5f * (gr(y - kOff, x) + gr(y + kOff, x)) - gr(y, x)));
    constexpr float kQuantNoise = 0.5f;
    std::vector<float> noise(size_t(n), 0.f);
    for (int l = 1; l < n; ++l) {
      auto& v = vals[size_t(l)];
      if (v.size() < 50) continue;
      std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
      noise[size_t(l)] = std::max(kQuantNoise, 1.4826f * v[v.size() / 2]);
    }
    struct Cand { int y, x0, x1; double z; };
    std::vector<Cand> cands;
    // Score of the run [x0, x1] on row y: its dip (the darker side's mean grey less the
    // line's: a line is darker than the paper on both sides, not beside a darker line) and
    // how many of its stretches carry it.
    auto score = [&](int y, int x0, int x1, double* mean, int* carried, double* median = nullptr) {
      constexpr int kParts = 8;
      double above[kParts + 1] = {0}, below[kParts + 1] = {0}, line[kParts + 1] = {0};
      int part_n[kParts + 1] = {0};
      std::vector<float> pixel_dips;  // for the median
      for (int x = x0; x <= x1; ++x) {
        if (sk(y, x)) continue;
        const int k = std::min(kParts - 1, (x - x0) * kParts / (x1 - x0 + 1));
        for (int q : {k, kParts}) {
          above[q] += gr(y - kOff, x), below[q] += gr(y + kOff, x), line[q] += gr(y, x);
          ++part_n[q];
        }
        if (median) pixel_dips.push_back(std::min(gr(y - kOff, x), gr(y + kOff, x)) - gr(y, x));
      }
      const int m = part_n[kParts];
      if (m < 0.6 * (x1 - x0 + 1)) return 0;
      auto dip_of = [&](int q) { return (std::min(above[q], below[q]) - line[q]) / part_n[q]; };
      *mean = dip_of(kParts);
      *carried = 0;
      for (int k = 0; k < kParts; ++k) *carried += part_n[k] == 0 || dip_of(k) > 0.3 * *mean;
      if (median) {
        std::nth_element(pixel_dips.begin(), pixel_dips.begin() + long(pixel_dips.size() / 2), pixel_dips.end());
        *median = pixel_dips[pixel_dips.size() / 2];
      }
      return m;
    };
    for (int y = kOff + 2; y + kOff + 2 < gr.rows; ++y) {
      // A column is on the run where the region lies kOff px either side and the row itself
      // is the region or a faint line (what the hairline detector found of the partition).
      auto on = [&](int x) {
        const int l = lab(y - kOff, x);
        return l > 0 && lab(y + kOff, x) == l && (lab(y, x) == l || fa(y, x)) ? l : 0;
      };
      for (int x = 0; x < gr.cols;) {
        const int l = on(x);
        if (l == 0) { ++x; continue; }
        int x1 = x;
        while (x1 + 1 < gr.cols && on(x1 + 1) == l) ++x1;
        const int x0 = x;
        x = x1 + 1;
        if (x1 - x0 + 1 < min_run || noise[size_t(l)] <= 0) continue;
        double mean = 0;
        int carried = 0;
        double median = 0;
        const int m = score(y, x0, x1, &mean, &carried, &median);
        if (m == 0 || mean < 2.0 || carried < 6 || median < 0.5 * mean) continue;
        const double z = mean / (noise[size_t(l)] / std::sqrt(0.5 * m));
        if (z < 4.5) continue;
        // The largest within 2 px across.
        bool peak = true;
        for (int d = -2; d <= 2 && peak; ++d) {
          if (d == 0) continue;
          double mm = 0;
          int cc = 0;
          if (score(y + d, x0, x1, &mm, &cc) && mm > mean) peak = false;
        }
        if (!peak) continue;
        // The region runs on a metre beyond it on both sides, at most of its columns.
        int deep = 0, looked = 0;
        for (int xx = x0; xx <= x1; xx += 3) {
          ++looked;
          bool up = true, down = true;
          for (int k = 1; k <= beyond && (up || down); ++k) {
            up = up && y - k >= 0 && (k < kOff || lab(y - k, xx) == l);
            down = down && y + k < gr.rows && (k < kOff || lab(y + k, xx) == l);
          }
          deep += up && down;
        }
        if (deep < 0.7 * looked) continue;
        cands.push_back({y, x0, x1, z});
      }
    }
    // One cut a line: of candidates within 2 px across that overlap, the strongest.
    std::vector<char> dropped(cands.size(), 0);
    for (size_t i = 0; i < cands.size(); ++i)
      for (size_t j = 0; j < cands.size(); ++j)
        if (i != j && std::abs(cands[i].y - cands[j].y) <= 2 && cands[j].z > cands[i].z &&
            std::min(cands[i].x1, cands[j].x1) - std::max(cands[i].x0, cands[j].x0) > 0)
          dropped[i] = 1;
    for (size_t i = 0; i < cands.size(); ++i) {
      if (dropped[i]) continue;
      const Cand& c = cands[i];
      for (int x = c.x0; x <= c.x1; ++x) {
        const cv::Point p = axis == 0 ? cv::Point(x, c.y) : cv::Point(c.y, x);
        cuts(p) = 255;
      }
      ++*count;
    }
  }
  return cuts_all;
}

namespace {
// Room labels as seeds. A room's number is printed in its middle, one label a room; a free
// region holding two labels side by side is two rooms whose partition is not drawn or too
// faint for the photo (plans drawn small or pale). Labels: words of solid glyphs in the free
// space, the tallest class of words (names set smaller under a number join its label). Such
// a region is cut between neighbouring labels in a row (along either axis) that nothing parts
// yet: at the column (row) between them where the paper dips most along the whole cut (the
// partition's remains), or midway when nothing dips. Returns the cuts; `split` counts the
// regions cut.
cv::Mat1b SplitAtRoomLabels(const Enhanced& e, const cv::Mat1b& free_all, const std::vector<cv::Rect>& stair_boxes,
                            double s, int* split) {
  cv::Mat1b cuts_all = cv::Mat1b::zeros(free_all.size());
  *split = 0;
  // All on the building's box (a third of the sheet, often less).
  const cv::Rect roi = Padded(cv::boundingRect(free_all), 4, free_all.size());
  if (roi.area() <= 0) return cuts_all;
  const cv::Mat1b free0 = free_all(roi), dark = e.dark(roi), faint = e.faint(roi), colour = e.colour(roi);
  const cv::Mat1b g = e.gray(roi);
  cv::Mat1b cuts = cuts_all(roi);
  cv::Mat1b glyphs = dark & ~faint & free0;
  for (const auto& b : stair_boxes) {
    const cv::Rect pad = Padded(b - roi.tl(), 4, glyphs.size());
    if (pad.area() > 0) glyphs(pad).setTo(0);
  }
  std::vector<cv::Rect> words = GlyphWords(glyphs, s, 4);
  {
    // Words framed by signal colour (over half the ring half their height round them) are a
    // sign's pictogram (a running man's dark outline inside an exit sign's white box, 0.56-
    // 0.63: the real simple_capture_project's big room was cut between two exit signs), not
    // a room's label on the paper (beside a route line or a sign: up to 0.44 on seeds 67 and
    // 267, where a quarter had dropped labels).
    size_t kept = 0;
    for (const cv::Rect& w : words) {
      const int pad = std::max(2, w.height / 2);
      const cv::Rect around = Padded(w, pad, colour.size());
      const int ring = around.area() - w.area();
      if (ring > 0 && cv::countNonZero(colour(around)) - cv::countNonZero(colour(w)) > 0.5 * ring) continue;
      words[kept++] = w;
    }
    words.resize(kept);
  }
  if (words.size() < 2) return cuts_all;
  // Numbers are the tallest class: words at least 0.7 of the 80th percentile height.
  std::vector<int> wh;
  for (const auto& w : words) wh.push_back(w.height);
  std::sort(wh.begin(), wh.end());
  const double tall = wh[std::min(wh.size() - 1, size_t(0.8 * double(wh.size())))];
  // Labels: a tall word and the words stacked under or beside it.
  std::vector<int> parent(words.size());
  for (size_t i = 0; i < words.size(); ++i) parent[i] = int(i);
  auto find = [&](int i) {
    while (parent[size_t(i)] != i) i = parent[size_t(i)] = parent[size_t(parent[size_t(i)])];
    return i;
  };
  for (size_t i = 0; i < words.size(); ++i)
    for (size_t j = i + 1; j < words.size(); ++j) {
      const cv::Rect& a = words[i];
      const cv::Rect& b = words[j];
      const int h = std::max(a.height, b.height);
      const bool x_overlap = std::min(a.br().x, b.br().x) > std::max(a.x, b.x);
      const bool y_overlap = std::min(a.br().y, b.br().y) > std::max(a.y, b.y);
      const int gap_y = std::max(a.y, b.y) - std::min(a.br().y, b.br().y);
      const int gap_x = std::max(a.x, b.x) - std::min(a.br().x, b.br().x);
      if ((x_overlap && gap_y < h) || (y_overlap && gap_x < h)) parent[size_t(find(int(i)))] = find(int(j));
    }
  std::map<int, cv::Rect> label_box;
  std::map<int, bool> label_tall;
  for (size_t i = 0; i < words.size(); ++i) {
    const int r = find(int(i));
    label_box[r] = label_box.count(r) ? (label_box[r] | words[i]) : words[i];
    label_tall[r] = label_tall[r] || words[i].height >= 0.7 * tall;
  }
  std::vector<cv::Rect> labels;
  for (const auto& [r, b] : label_box)
    if (label_tall[r]) labels.push_back(b);
  if (labels.size() < 2) return cuts_all;

  const int min_run = std::max(4, int(std::lround(0.8 * s)));
  auto centre = [&](size_t k) { return cv::Point(labels[k].x + labels[k].width / 2, labels[k].y + labels[k].height / 2); };
  for (int pass = 0; pass < 3; ++pass) {
    cv::Mat1i cl;
    const int n = cv::connectedComponents(free0 & ~cuts, cl, 4, CV_32S);
    std::vector<std::vector<size_t>> in(static_cast<size_t>(n));
    for (size_t k = 0; k < labels.size(); ++k) {
      const int id = cl(centre(k));
      if (id > 0) in[size_t(id)].push_back(k);
    }
    bool any = false;
    for (int id = 1; id < n; ++id) {
      const auto& ks = in[size_t(id)];
      if (ks.size() < 2) continue;
      bool cut_here = false;
      // Neighbours: rooms in a row have their labels in a row. For each label and axis, the
      // next label along the axis whose box overlaps its own across it by half.
      for (size_t qa : ks)
        for (int axis = 0; axis < 2; ++axis) {
          const bool along_x = axis == 0;
          const cv::Rect& A = labels[qa];
          auto lo_of = [&](const cv::Rect& r) { return along_x ? r.x : r.y; };
          auto hi_of = [&](const cv::Rect& r) { return along_x ? r.br().x : r.br().y; };
          auto across_overlap = [&](const cv::Rect& r, const cv::Rect& t) {
            const int o = along_x ? std::min(r.br().y, t.br().y) - std::max(r.y, t.y)
                                  : std::min(r.br().x, t.br().x) - std::max(r.x, t.x);
            return o >= 0.5 * std::min(along_x ? r.height : r.width, along_x ? t.height : t.width);
          };
          size_t qb = labels.size();
          for (size_t q : ks)
            if (q != qa && lo_of(labels[q]) > hi_of(A) && across_overlap(A, labels[q]) &&
                (qb == labels.size() || lo_of(labels[q]) < lo_of(labels[qb])))
              qb = q;
          if (qb == labels.size()) continue;
          const cv::Rect& B = labels[qb];
          // Nothing parts them yet: rooms whose partition stands and that a corridor joins
          // through open doors are one region too, but a wall lies between their labels,
          // across the labels' row. A stub that ends in the row (what is left of a partition
          // the photo blurred away: its end within a label's height of the labels) parts
          // nothing: the labels meet round its end within the row, and the cut carries the
          // stub on (`stub`: where along the axis it crosses the line between the labels).
          int stub = -1;
          const int lh = std::max(along_x ? A.height : A.width, along_x ? B.height : B.width);  // the labels' height
          {
            cv::LineIterator it(cl, centre(qa), centre(qb), 4);
            int b0 = -1, b1 = -1;
            for (int t = 0; t < it.count; ++t, ++it) {
              if (cl(it.pos()) == id && !cuts(it.pos())) {
                if (b0 >= 0) break;
                continue;
              }
              const int along = along_x ? it.pos().x : it.pos().y;
              if (b0 < 0) b0 = along;
              b1 = along;
            }
            if (b0 >= 0) {
              const cv::Rect both = A | B;
              cv::Rect row = along_x ? cv::Rect(centre(qa).x, both.y - lh, centre(qb).x - centre(qa).x + 1, both.height + 2 * lh)
                                     : cv::Rect(both.x - lh, centre(qa).y, both.width + 2 * lh, centre(qb).y - centre(qa).y + 1);
              row &= cv::Rect(0, 0, cl.cols, cl.rows);
              cv::Mat1i rl;
              cv::connectedComponents((cl(row) == id) & ~cuts(row), rl, 4, CV_32S);
              const int la = rl(centre(qa) - row.tl()), lb = rl(centre(qb) - row.tl());
              if (la == 0 || la != lb) continue;
              stub = (b0 + b1) / 2;
            }
          }
          // Along the axis: between the two labels' boxes; across: the free span through
          // the labels' row.
          const int lo = hi_of(A) + 1, hi = lo_of(B) - 2;
          if (hi < lo) continue;
          const int mid_across = along_x ? (centre(qa).y + centre(qb).y) / 2 : (centre(qa).x + centre(qb).x) / 2;
          auto free_at = [&](int along, int across) {
            const int x = along_x ? along : across, y = along_x ? across : along;
            return x >= 0 && y >= 0 && x < cl.cols && y < cl.rows && cl(y, x) == id && !cuts(y, x);
          };
          // A partition runs across a room, about as long as the room is deep: a span many
          // times the labels' spacing runs along a corridor that joins the two rooms.
          const double spacing = along_x ? centre(qb).x - centre(qa).x : centre(qb).y - centre(qa).y;
          const int max_run = int(3.5 * spacing);
          auto run_fits = [&](int a0, int a1) { return a1 - a0 + 1 >= min_run && a1 - a0 + 1 <= max_run; };
          auto span = [&](int c, int* a0, int* a1) {
            if (!free_at(c, mid_across)) return false;
            *a0 = *a1 = mid_across;
            while (free_at(c, *a0 - 1)) --*a0;
            while (free_at(c, *a1 + 1)) ++*a1;
            return run_fits(*a0, *a1);
          };
          auto cut = [&](int c, int a0, int a1) {  // across the axis at c, from a0 to a1
            for (int t = a0; t <= a1; ++t) cuts(along_x ? t : c, along_x ? c : t) = 255;
            cut_here = true;
          };
          if (stub >= 0) {
            // On the stub's line: from its end (the first free pixel on it beside the
            // labels' row) on to the wall beyond.
            const int reach = (along_x ? (A | B).height : (A | B).width) + lh;
            int from = -1, dir = 0;
            for (int t = 1; t <= reach && from < 0; ++t)
              for (const int d : {-1, 1})
                if (from < 0 && free_at(stub, mid_across + d * t)) from = mid_across + d * t, dir = d;
            if (from < 0) continue;
            int to = from;
            while (free_at(stub, to + dir)) to += dir;
            const int a0 = std::min(from, to), a1 = std::max(from, to);
            if (run_fits(a0, a1)) cut(stub, a0, a1);
            continue;
          }
          // Signal colours (a route line along a corridor) are no partition's remains: taken
          // as paper.
          auto px = [&](int along, int across) {
            const int x = std::clamp(along_x ? along : across, 0, g.cols - 1);
            const int y = std::clamp(along_x ? across : along, 0, g.rows - 1);
            return colour(y, x) ? 255 : int(g(y, x));
          };
          int best = -1, best_a0 = 0, best_a1 = 0;
          double best_dip = -1e9;
          for (int c = lo; c <= hi; ++c) {
            int a0, a1;
            if (!span(c, &a0, &a1)) continue;
            // The mean dip of the paper along the span, its solid ink (glyphs, arrows
            // crossing it) and colours left out: a faint line is what is looked for.
            double sum = 0;
            int cnt = 0;
            for (int t = a0; t <= a1; ++t) {
              const int x = along_x ? c : t, y = along_x ? t : c;
              if ((dark(y, x) && !faint(y, x)) || colour(y, x)) continue;
              sum += px(c - 3, t) + px(c + 3, t) - 2 * px(c, t);
              ++cnt;
            }
            if (cnt < 0.5 * (a1 - a0 + 1)) continue;
            const double dip = sum / cnt / 2.0;
            if (dip > best_dip) best_dip = dip, best = c, best_a0 = a0, best_a1 = a1;
          }
          if (best < 0) continue;
          // The largest of some 40 candidates' noise (about 0.8 grey levels each) is near 2.
          if (best_dip < 2) {  // nothing of the partition is left: midway between the labels
            const int c = std::clamp(along_x ? (centre(qa).x + centre(qb).x) / 2 : (centre(qa).y + centre(qb).y) / 2, lo, hi);
            int a0, a1;
            if (span(c, &a0, &a1)) best = c, best_a0 = a0, best_a1 = a1;
          }
          cut(best, best_a0, best_a1);
        }
      if (cut_here) ++*split, any = true;
    }
    if (!any) break;
  }
  return cuts_all;
}

}  // namespace

namespace {

// The wall ink of a box that belongs to lines running on beyond it by `ext` px along a row
// or a column: the walls round a stair's flights, not its treads (a tread ends at the
// flight's side; a wall the flights abut runs on for metres).
cv::Mat1b WallsRunningOn(const cv::Mat1b& walls, const cv::Rect& box, int ext) {
  cv::Mat1b keep = cv::Mat1b::zeros(box.size());
  for (int axis = 0; axis < 2; ++axis) {
    const int lines = axis == 0 ? box.height : box.width;       // rows, then columns
    const int a0 = axis == 0 ? box.x : box.y, a1 = a0 + (axis == 0 ? box.width : box.height);
    const int amax = axis == 0 ? walls.cols : walls.rows;
    for (int l = 0; l < lines; ++l) {
      auto ink = [&](int a) { return axis == 0 ? walls(box.y + l, a) != 0 : walls(a, box.x + l) != 0; };
      for (int a = a0; a < a1;) {
        if (!ink(a)) {
          ++a;
          continue;
        }
        int b0 = a, b1 = a;
        while (b0 > 0 && ink(b0 - 1)) --b0;
        while (b1 + 1 < amax && ink(b1 + 1)) ++b1;
        if (a0 - b0 >= ext || b1 - (a1 - 1) >= ext)
          for (int t = std::max(b0, a0); t <= std::min(b1, a1 - 1); ++t)
            (axis == 0 ? keep(l, t - a0) : keep(t - a0, l)) = 255;
        a = b1 + 1;
      }
    }
  }
  return keep;
}

// The largest axis-parallel rectangle of set pixels in `mask` (the histogram of the runs up
// each column, with a stack per row).
cv::Rect LargestRectangle(const cv::Mat1b& mask) {
  std::vector<int> up(size_t(mask.cols) + 1, 0);
  std::vector<int> stack;
  cv::Rect best;
  for (int y = 0; y < mask.rows; ++y) {
    for (int x = 0; x < mask.cols; ++x) up[size_t(x)] = mask(y, x) ? up[size_t(x)] + 1 : 0;
    stack.clear();
    for (int x = 0; x <= mask.cols; ++x) {  // (up[cols] stays 0: the stack empties at the end)
      while (!stack.empty() && up[size_t(stack.back())] >= up[size_t(x)]) {
        const int h = up[size_t(stack.back())];
        stack.pop_back();
        const int x0 = stack.empty() ? 0 : stack.back() + 1;
        if (h * (x - x0) > best.area()) best = cv::Rect(x0, y - h + 1, x - x0, h);
      }
      stack.push_back(x);
    }
  }
  return best;
}

// The ink of `mask` in straight runs of at least `len` px along a row (RowRuns) or a row or a
// column (LongRuns).
cv::Mat1b RowRuns(const cv::Mat1b& mask, int len) {
  cv::Mat1b out = cv::Mat1b::zeros(mask.size());
  RowSpans(mask, [&](int y, int x0, int x1) {
    if (x1 - x0 >= len) out.row(y).colRange(x0, x1).setTo(255);
  });
  return out;
}

cv::Mat1b LongRuns(const cv::Mat1b& mask, int len) {
  const cv::Mat1b cols = RowRuns(mask.t(), len);
  return RowRuns(mask, len) | cv::Mat1b(cols.t());
}

constexpr uchar kColourHidden = 255;  // in TreadsAlong's mask: a sign or a label over the line (else a wall)

struct Treads {
  int lines = 0;          // tread lines of the longest regular run
  double spacing_px = 0;  // their period
  int across0 = 0, across1 = 0;  // where the comb is across the lines (the flights' width)
  int first = 0, last = 0;        // the run's first and last line along the profile
};

// The treads of a flight block seen across the columns (axis 0: the treads are columns, the
// run along x) or the rows (axis 1) of `dark` (a look along the run: the block's darkness, 0
// paper .. 1 ink, the block itself at [core0, core1); `hidden` marks walls running on and,
// kColourHidden, signs and labels, both left out). The profile across the lines (each
// column's mean darkness) is detrended over one and a half of the longest tread; its period is
// the strongest of its power spectrum within [min_px, max_px] on the block, and the comb's
// width across is where the block's rows carry it. Then the lines are looked for where the
// period and phase put them, along the whole look: a tread is dark against the paper half a
// period either side along most of the width (the glyphs of a label set evenly make a
// period, but no lines across the box). The count is the longest run of such lines, joined
// across lines missed under a sign, a label or an arrow's head. With `near_lines`, a line is
// also taken a pixel beside where the profile's peak puts it. With `faint`, a line is also
// one whose mean contrast is 0.02 in three bands of rows in four (a sixth of the width each):
// treads 3-4 px apart on a plan drawn small, as dark against the paper as the photo's noise.
Treads TreadsAlong(const cv::Mat1f& dark, const cv::Mat1b& hidden, int axis, int core0, int core1, double min_px,
                   double max_px, bool near_lines, bool faint) {
  Treads out;
  const int n = axis == 0 ? dark.cols : dark.rows, across = axis == 0 ? dark.rows : dark.cols;
  core0 = std::max(0, core0), core1 = std::min(n, core1);
  if (core1 - core0 < 5 * min_px || across < 3) return out;
  auto at = [&](int j, int k) { return axis == 0 ? dark(j, k) : dark(k, j); };
  auto mark = [&](int j, int k) { return axis == 0 ? hidden(j, k) : hidden(k, j); };
  auto off = [&](int j, int k) { return mark(j, k) != 0; };
  const size_t nn = size_t(n);
  std::vector<double> p(nn), q(nn), cum(nn + 1, 0.0);
  for (int k = 0; k < n; ++k) {
    double sum = 0;
    int seen = 0;
    for (int j = 0; j < across; ++j)
      if (!off(j, k)) sum += at(j, k), ++seen;
    p[size_t(k)] = seen > 0 ? sum / seen : 0.0;
  }
  for (int k = 0; k < n; ++k) {
    if (p[size_t(k)] == 0.0 && k > 0) p[size_t(k)] = p[size_t(k - 1)];  // wholly hidden: carried on
    cum[size_t(k) + 1] = cum[size_t(k)] + p[size_t(k)];
  }
  const int hw = std::max(2, int(std::lround(0.75 * max_px)));
  for (int k = 0; k < n; ++k) {
    const int a = std::max(0, k - hw), b = std::min(n, k + hw + 1);
    q[size_t(k)] = p[size_t(k)] - (cum[size_t(b)] - cum[size_t(a)]) / (b - a);
  }
  // The period, on the block itself, with the profile clipped at 2.5 robust sigmas (the
  // steps of the walls at the block's ends would outweigh the comb).
  std::vector<double> qc(q.begin() + core0, q.begin() + core1), mag;
  for (double v : qc) mag.push_back(std::abs(v));
  std::nth_element(mag.begin(), mag.begin() + long(mag.size() / 2), mag.end());
  const double clip = 2.5 * 1.4826 * mag[mag.size() / 2];
  if (clip <= 1e-9) return out;
  // The power spectrum of the clipped profile under a Hann window, at periods 0.05 px apart:
  // the strongest period's share of the whole (about 1 for a pure comb; a comb of thin lines
  // keeps its fundamental strongest).
  const int m = int(qc.size());
  std::vector<double> hann(static_cast<size_t>(m));
  for (int k = 0; k < m; ++k) hann[size_t(k)] = 0.5 - 0.5 * std::cos(2 * M_PI * (k + 0.5) / m);
  double r0 = 0;
  for (int k = 0; k < m; ++k) {
    qc[size_t(k)] = std::clamp(qc[size_t(k)], -clip, clip) * hann[size_t(k)];
    r0 += qc[size_t(k)] * qc[size_t(k)];
  }
  if (r0 <= 1e-12 || max_px <= min_px || m < 4 * min_px) return out;
  double period = 0, best = 0.1, zre = 0, zim = 0;
  for (double t = std::max(2.0, min_px); t <= max_px; t += 0.05) {
    double re = 0, im = 0;
    for (int k = 0; k < m; ++k) re += qc[size_t(k)] * std::cos(2 * M_PI * k / t), im += qc[size_t(k)] * std::sin(2 * M_PI * k / t);
    const double power = 3 * (re * re + im * im) / (m * r0);  // a pure sinusoid: 1
    if (power > best) best = power, period = t, zre = re, zim = im;
  }
  if (period <= 0) return out;
  // Across the lines, where the comb is: each line's (row's) own signal in phase with the
  // profile's, the longest stretch above a third of the best (gaps up to a quarter of the
  // stretch: the well between two flights, a walking line).
  {
    const double zn = std::hypot(zre, zim);
    std::vector<double> cosine(static_cast<size_t>(m)), sine(static_cast<size_t>(m));
    for (int i = 0; i < m; ++i) cosine[size_t(i)] = std::cos(2 * M_PI * i / period), sine[size_t(i)] = std::sin(2 * M_PI * i / period);
    std::vector<double> c(size_t(across), 0.0);
    for (int j = 0; j < across; ++j) {
      double mean = 0;
      int seen = 0;
      for (int k = core0; k < core1; ++k)
        if (!off(j, k)) mean += at(j, k), ++seen;
      if (seen < 0.5 * m) continue;
      mean /= seen;
      double re = 0, im = 0;
      for (int k = core0; k < core1; ++k) {
        if (off(j, k)) continue;
        const size_t i = size_t(k - core0);
        const double v = (at(j, k) - mean) * hann[i];
        re += v * cosine[i], im += v * sine[i];
      }
      c[size_t(j)] = (re * zre + im * zim) / zn;
    }
    const double cmax = *std::max_element(c.begin(), c.end());
    int b0 = 0, b1 = 0;
    for (int j = 0; j < across;) {
      if (c[size_t(j)] < cmax / 3) {
        ++j;
        continue;
      }
      int e = j, last = j;
      while (e + 1 < across) {
        int g = e + 1;
        while (g < across && c[size_t(g)] < cmax / 3) ++g;
        if (g >= across || g - e - 1 > std::max(2, (last - j + 1) / 4)) break;
        e = last = g;
      }
      if (last - j > b1 - b0) b0 = j, b1 = last + 1;
      j = last + 1;
    }
    out.across0 = b0, out.across1 = b1;
  }
  out.spacing_px = period;
  if (best < 0.28) return out;  // a comb, not noise
  // The comb's lines where the period and phase put them (each looked for within a quarter
  // period), from one end of the profile to the other.
  const double phase = std::atan2(zim, zre) / (2 * M_PI) * period;  // a line, from core0
  double k0 = core0 + phase;
  while (k0 - period >= 0) k0 -= period;
  const int h = std::max(1, int(std::lround(0.5 * period)));  // half a period
  auto is_line = [&](int k) {
    const int m0 = std::max(0, k - h), m1 = std::min(n - 1, k + h);
    int on = 0, seen = 0;
    // (`faint`: each band's mean contrast, the noise averaged out.)
    const int band = std::max(3, across / 6);
    int bands_on = 0, bands_seen = 0, band_rows = 0;
    double band_sum = 0;
    auto close_band = [&]() {
      if (band_rows >= (band + 1) / 2) ++bands_seen, bands_on += band_sum / band_rows > 0.02;
      band_rows = 0, band_sum = 0;
    };
    for (int j = 0; j < across; ++j) {
      if (j > 0 && j % band == 0) close_band();
      if (off(j, k)) continue;
      ++seen;
      float v = at(j, k);
      if (k > 0) v = std::max(v, at(j, k - 1));
      if (k + 1 < n) v = std::max(v, at(j, k + 1));
      const float d = v - 0.5f * (at(j, m0) + at(j, m1));
      on += d > 0.04f;
      band_sum += d, ++band_rows;
    }
    close_band();
    if (on >= 0.6 * seen && on >= 0.4 * across) return true;
    return faint && bands_seen >= 3 && bands_on >= 0.75 * bands_seen && seen >= 0.6 * across;
  };
  auto hidden_at = [&](int k) {
    int covered = 0;
    for (int j = 0; j < across; ++j) covered += mark(j, k) == kColourHidden;
    return covered >= 0.3 * across;
  };
  std::vector<int> pos;
  std::vector<char> seen_line;  // 1 a line, 2 hidden, 0 none
  for (double kk = k0; kk < n; kk += period) {
    const int c = int(std::lround(kk)), w = std::max(1, int(0.25 * period));
    int k = std::clamp(c, 0, n - 1);
    for (int t = std::max(0, c - w); t <= std::min(n - 1, c + w); ++t)
      if (q[size_t(t)] > q[size_t(k)]) k = t;
    // (Two positions on one thick line's edges are one line.)
    const bool again = !pos.empty() && k - pos.back() < 0.6 * period && seen_line.back() == 1;
    pos.push_back(k);
    // With `near_lines` (a block's rectangle looked at again, below), a line is looked for a
    // pixel beside the profile's peak too: a line two pixels thick, the next one's blur on
    // one side, put the peak beside its darkest row (seed 5: two of eleven treads missed so,
    // the flight counted as runs of five and three lines).
    const bool line = is_line(k) || (near_lines && ((k > 0 && is_line(k - 1)) || (k + 1 < n && is_line(k + 1))));
    seen_line.push_back(again ? 0 : line ? 1 : hidden_at(k) ? 2 : 0);
  }
  // Treads are drawn alike: a line far darker against its neighbourhood (half a period
  // either side) than the median line is a wall (the landing's, the room's) at the period by
  // chance.
  {
    auto contrast = [&](int k) { return p[size_t(k)] - 0.5 * (p[size_t(std::max(0, k - h))] + p[size_t(std::min(n - 1, k + h))]); };
    std::vector<double> amp;
    for (size_t i = 0; i < pos.size(); ++i)
      if (seen_line[i] == 1) amp.push_back(contrast(pos[i]));
    if (amp.empty()) return out;
    std::nth_element(amp.begin(), amp.begin() + long(amp.size() / 2), amp.end());
    const double med = amp[amp.size() / 2];
    for (size_t i = 0; i < pos.size(); ++i)
      if (seen_line[i] == 1 && contrast(pos[i]) > 2.5 * med) seen_line[i] = 0;
  }

  // Runs of lines, joined across one or two positions without a line seen (a tread under a
  // sign, a label, an arrow's head) where the runs either side hold two lines at least, and
  // two for each position missed that no sign or label hides (a landing's outline beyond a
  // gap is no flight).
  struct Seg { size_t a, b; };
  std::vector<Seg> segs;
  for (size_t i = 0; i < pos.size();) {
    if (seen_line[i] != 1) {
      ++i;
      continue;
    }
    size_t j = i;
    while (j + 1 < pos.size() && seen_line[j + 1] == 1) ++j;
    segs.push_back({i, j});
    i = j + 1;
  }
  // A short run joined is regular too: its lines a period apart (to a fifth, or a pixel).
  auto regular = [&](const Seg& x) {
    if (x.b - x.a >= 3) return true;
    for (size_t i = x.a; i < x.b; ++i)
      if (std::abs(pos[i + 1] - pos[i] - period) > std::max(0.2 * period, 1.0)) return false;
    return true;
  };
  auto joins = [&](const Seg& x, const Seg& y) {
    if (y.a - x.b > 3) return false;
    int missed = 0;
    for (size_t i = x.b + 1; i < y.a; ++i) missed += seen_line[i] == 0;
    const int need = std::max(2, 2 * missed);
    return int(x.b - x.a) + 1 >= need && int(y.b - y.a) + 1 >= need && regular(x) && regular(y);
  };
  int best_run = 0;
  for (size_t s0 = 0; s0 < segs.size(); ++s0) {
    size_t e = s0;
    while (e + 1 < segs.size() && joins(segs[e], segs[e + 1])) ++e;
    const int run = int(segs[e].b - segs[s0].a) + 1;
    if (run > best_run) best_run = run, out.first = pos[segs[s0].a], out.last = pos[segs[e].b];
  }
  out.lines = best_run;
  return out;
}

// The you-are-here marker: a red blob that is not a square sign, nor part of one; the widest
// such red (a pin, a dot). `mask` holds its red (the sign stages' hue classes and colour
// saturation, its centre dot filled): found before the bridging, which sees through it as
// through a sign (the marker stands before a door as often as not, and hides what walls it
// is printed over).
struct YouAreHerePx {
  bool found = false;
  cv::Point2d centre;  // of the largest circle inscribed in its red
  cv::Mat1b mask;
};

YouAreHerePx FindYouAreHere(const cv::Mat3b& hsv, const cv::Mat1b& inside, int smin, double s) {
  YouAreHerePx marker;
  // Red as the symbol stages take it (SignBlobs' hue classes, the colour mask's saturation):
  // a narrower band lost a small marker's ring, blurred to an orange-red.
  cv::Mat1b red, red2;
  cv::inRange(hsv, cv::Scalar(0, smin, 70), cv::Scalar(kRedHueEnd - 1, 255, 255), red);
  cv::inRange(hsv, cv::Scalar(kRedHueStart, smin, 70), cv::Scalar(180, 255, 255), red2);
  red |= red2;
  red &= inside;
  cv::Mat1i rl, rs;
  cv::Mat rc;
  const int rn = cv::connectedComponentsWithStats(red, rl, rs, rc, 8, CV_32S);
  struct Blob {
    cv::Rect box;
    double fill;
    bool square_sign;
    bool dotted;         // a small round white dot deep in its red (a ring, a pin)
    cv::Point2d centre;  // the dot's, else that of the largest inscribed circle
    double inscribed;    // the red's depth there (the circle's radius)
    int label;
  };
  auto measure = [&](int i) {
    const int w = rs(i, cv::CC_STAT_WIDTH), h = rs(i, cv::CC_STAT_HEIGHT);
    const cv::Rect box(rs(i, cv::CC_STAT_LEFT), rs(i, cv::CC_STAT_TOP), w, h);
    cv::Mat1b m = rl(box) == i;
    // A square sign's convex hull is its box, whatever its pictogram leaves of the red
    // inside (telephone signs, 0.7-0.8 of their box red, were taken for the marker on a
    // real plan); a disc's hull fills 0.785 of its box, a pin with its wedge less. (Not the
    // sign's corners: signs printed with a white rim or round corners leave them pale.)
    double hull_fill = 0;
    {
      std::vector<cv::Point> pts;
      cv::findNonZero(m, pts);
      std::vector<cv::Point> hull;
      cv::convexHull(pts, hull);
      hull_fill = (cv::contourArea(hull) + 0.5 * cv::arcLength(hull, true)) / (w * h);
    }
    const bool square_sign = w > 6 && h > 6 && hull_fill > 0.85;
    // Fill the white centre dot (small and round; a pictogram is neither), so that the
    // largest inscribed circle is the disc's; the round ones are the dots looked for below.
    struct Dot {
      cv::Point2d at;
      double radius;
    };
    std::vector<Dot> dots;
    {
      std::vector<std::vector<cv::Point>> cs;
      std::vector<cv::Vec4i> hier;
      cv::Mat1b tmp = m.clone();
      cv::findContours(tmp, cs, hier, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
      for (size_t c = 0; c < cs.size(); ++c) {
        if (hier[c][3] < 0) continue;
        const double ha = cv::contourArea(cs[c]), hp = cv::arcLength(cs[c], true);
        const double roundness = hp > 0 ? 4 * M_PI * ha / (hp * hp) : 0;
        if (ha < M_PI * 0.16 * s * s && roundness > 0.6) {
          cv::drawContours(m, cs, int(c), 255, cv::FILLED);
          // (A dot is round; an extinguisher's pictogram, a hole in its sign where a route
          // line crosses the sign's rim, is 0.61-0.66 round, the markers' dots 0.80-0.90.)
          const cv::Moments mo = cv::moments(cs[c]);
          if (roundness > 0.75 && mo.m00 > 0) dots.push_back({{mo.m10 / mo.m00, mo.m01 / mo.m00}, std::sqrt(ha / M_PI)});
        }
      }
    }
    // (Padded with paper: the transform takes what lies beyond the image for red.)
    cv::Mat1b padded;
    cv::copyMakeBorder(m, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
    cv::Mat1f mdt;
    cv::distanceTransform(padded, mdt, cv::DIST_L2, 3);
    cv::Point at;
    double inscribed = 0;
    cv::minMaxLoc(mdt, nullptr, &inscribed, nullptr, &at);
    at -= cv::Point(1, 1);
    cv::Point2d centre(box.tl() + at);
    // A marker's dot lies deep in its red (a ring round it half as thick as the dot at
    // least: a pin's disc, a ring), and is the marker's centre; the blob's widest red may be
    // a sign the marker touches. The deepest such dot counts.
    double dot_depth = 0;
    for (const Dot& d : dots) {
      const cv::Point q(int(std::lround(d.at.x)) + 1, int(std::lround(d.at.y)) + 1);
      if (q.x < 0 || q.y < 0 || q.x >= mdt.cols || q.y >= mdt.rows) continue;
      const double depth = mdt(q);
      if (depth >= 1.5 * d.radius && depth > dot_depth) {
        dot_depth = depth;
        centre = cv::Point2d(box.tl()) + d.at;
      }
    }
    // (The share of its box that is red: a disc 0.785, a pin less; a blob filling its box
    // more than 0.82 is a solid patch, no marker.)
    return Blob{box, double(rs(i, cv::CC_STAT_AREA)) / (w * h), square_sign, dot_depth > 0, centre,
                dot_depth > 0 ? dot_depth : inscribed, i};
  };
  std::vector<Blob> blobs;
  std::vector<int> larger;  // over 5 m across, measured once the signs' side is known
  for (int i = 1; i < rn; ++i) {
    if (rs(i, cv::CC_STAT_AREA) < 0.04 * s * s) continue;
    if (std::max(rs(i, cv::CC_STAT_WIDTH), rs(i, cv::CC_STAT_HEIGHT)) > 5 * s)
      larger.push_back(i);
    else
      blobs.push_back(measure(i));
  }
  // A marker drawn touching a sign is one blob with it: up to 5 m across, or five of the
  // plan's sign sides where its signs are printed larger than a metre (the signs keep their
  // size on the sheet, and on a plan drawn at 9-12 px/m a sign is 2 m: seed 73's marker, one
  // blob with the two signs beside it and a red line, was 9 m across and went unseen).
  std::vector<int> sides;
  for (const Blob& b : blobs)
    if (b.square_sign) sides.push_back(std::max(b.box.width, b.box.height));
  if (!sides.empty()) {
    std::nth_element(sides.begin(), sides.begin() + sides.size() / 2, sides.end());
    const double limit = 5.0 * sides[sides.size() / 2];
    for (int i : larger)
      if (std::max(rs(i, cv::CC_STAT_WIDTH), rs(i, cv::CC_STAT_HEIGHT)) <= limit) blobs.push_back(measure(i));
  }
  std::pair<bool, double> best(false, 0.0);
  int label = 0;
  cv::Rect box;
  for (const Blob& b : blobs) {
    if (b.square_sign || b.fill >= 0.82) continue;
    // A ring or a flame inside a sign's red frame (a fire-alarm sign) is the sign's.
    const cv::Point mid = b.box.tl() + cv::Point(b.box.width / 2, b.box.height / 2);
    if (std::any_of(blobs.begin(), blobs.end(), [&](const Blob& o) { return o.square_sign && o.box.contains(mid); })) continue;
    // The marker is a disc (a pin, a dot): the widest red, where the glyphs of its red
    // label, as many pixels, are strokes (the largest blob was a word's letters); first a
    // disc holding a round white dot (a ring, a pin): a sign whose pictogram reaches its rim,
    // or that a route line crosses, is no square, and its red bars were as wide as a small
    // marker's disc (seeds 7, 44, 66).
    const std::pair<bool, double> score(b.dotted, b.inscribed);
    if (score > best) {
      best = score;
      marker.found = true;
      marker.centre = b.centre;
      label = b.label;
      box = b.box;
    }
  }
  marker.mask = cv::Mat1b::zeros(hsv.size());
  if (marker.found) {
    // With its white dot: all of it hides what lies below.
    std::vector<std::vector<cv::Point>> cs;
    cv::findContours(cv::Mat1b(rl(box) == label), cs, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    cv::Mat1b m = marker.mask(box);
    cv::drawContours(m, cs, -1, 255, cv::FILLED);
  }
  return marker;
}

}  // namespace

// Regions that are two spaces joined through a door gap the bridging left open (a door beside
// a corner a sign hides, a frame drawn faintly, a wall end lost in the blur). The parts wider
// than a door are the region's cores (farther than half a neck from its edge, a square metre
// at least); between two cores the widest path passes a saddle of the distance to the edge
// (found by adding the region's pixels from the farthest inwards, a union-find joining them:
// where two components holding cores meet). A saddle is a door when a line through it along
// the rows or the columns (or up to 0.2 m to either side) runs free for less than the neck's
// width, ends in walls both ways and runs on in one of them for 0.8 m (80 % of it in a wall
// of the network, thin across: a partition), and cutting that run parts the region in two,
// each with a core. The other end may be a wall's face (a door beside a corner). Where a
// corridor is narrowed by a sign, a door's leaf or a stub, a wall runs along the passage on
// the other side, and the line across is free again past it: no cut; a label joined to a
// wall is as thick as it is high; a route's dashes down a corridor's middle are no wall of
// the network, and cutting between them parts nothing. Staircases (their flights' strips
// joined on purpose) are left whole; one run into a larger space is cut, not across its
// flights.
void SplitAtNecks(const cv::Mat1b& free_mask, const cv::Mat1i& sl, const cv::Mat1i& ss, int n,
                  const std::vector<FloorPlanPx::StairPx>& stairs, double s, double neck_m, int* count,
                  cv::Mat1b* along_rows, cv::Mat1b* along_cols) {
  *along_rows = cv::Mat1b::zeros(free_mask.size());
  *along_cols = cv::Mat1b::zeros(free_mask.size());
  const double r_core = 0.5 * neck_m * s;
  const double min_core_area = 1.0 * s * s;
  const int beyond = std::max(2, int(std::lround(0.8 * s)));
  const int max_run = int(std::floor(neck_m * s));
  const int reach = std::max(1, int(std::lround(0.2 * s)));
  const int max_thick = std::max(4, int(std::lround(0.45 * s)));  // a partition, across (blurred)
  // A staircase's region is not cut (its walking line and landings make necks), unless it
  // leaked into a larger space: then only not across its flights.
  std::vector<char> stair_region(size_t(n), 0);
  std::vector<cv::Rect> flights;
  for (const auto& st : stairs) {
    const int l = sl(st.Centre());
    if (l > 0 && !st.leaked) stair_region[size_t(l)] = 1;
    if (st.leaked) flights.push_back(Padded(st.box, int(std::lround(0.3 * s)), free_mask.size()));
  }
  // The distance to the walls and the cores over the plan at once (a region's nearest pixel
  // not its own is a wall's: regions are parted by walls), and the regions with two cores.
  const cv::Rect roi = Padded(cv::boundingRect(free_mask), 1, free_mask.size());
  if (roi.area() == 0) return;
  cv::Mat1f gdt;
  cv::distanceTransform(free_mask(roi), gdt, cv::DIST_L2, cv::DIST_MASK_3);
  cv::Mat1i gcl, gcs;
  cv::Mat gcc;
  const int gn = cv::connectedComponentsWithStats(gdt > r_core, gcl, gcs, gcc, 8, CV_32S);
  std::vector<char> kept_core(size_t(gn), 0);
  std::vector<int> cores_in(size_t(n), 0);
  {
    std::vector<char> seen(size_t(gn), 0);
    for (int y = 0; y < gcl.rows; ++y)
      for (int x = 0; x < gcl.cols; ++x)
        if (const int c = gcl(y, x); c > 0 && !seen[size_t(c)]) {
          seen[size_t(c)] = 1;
          if (gcs(c, cv::CC_STAT_AREA) < min_core_area) continue;
          kept_core[size_t(c)] = 1;
          ++cores_in[size_t(sl(y + roi.y, x + roi.x))];
        }
  }
  // The walls a door opens in belong to the wall network: a label's glyphs, a route's dash,
  // a speck are pieces of their own (less than 3 m across). Found when first needed.
  cv::Mat1b network;
  auto in_network = [&](const cv::Point& g) {
    if (network.empty()) {
      cv::Mat1i wl, ws;
      cv::Mat wc;
      const int wn = cv::connectedComponentsWithStats(free_mask(roi) == 0, wl, ws, wc, 8, CV_32S);
      std::vector<uchar> big(size_t(wn), 0);
      for (int k = 1; k < wn; ++k)
        big[size_t(k)] = std::max(ws(k, cv::CC_STAT_WIDTH), ws(k, cv::CC_STAT_HEIGHT)) >= 3 * s ? 255 : 0;
      network = cv::Mat1b(wl.size());
      for (int y = 0; y < wl.rows; ++y)
        for (int x = 0; x < wl.cols; ++x) network(y, x) = big[size_t(wl(y, x))];
    }
    const cv::Point l = g - roi.tl();
    return l.x >= 0 && l.y >= 0 && l.x < network.cols && l.y < network.rows && network(l) != 0;
  };
  for (int i = 1; i < n; ++i) {
    if (stair_region[size_t(i)] || cores_in[size_t(i)] < 2) continue;
    const cv::Rect box(ss(i, cv::CC_STAT_LEFT), ss(i, cv::CC_STAT_TOP), ss(i, cv::CC_STAT_WIDTH), ss(i, cv::CC_STAT_HEIGHT));
    const cv::Rect pad = Padded(box, 1, sl.size()) & roi;
    cv::Mat1b m = sl(pad) == i;
    const cv::Mat1f dt = gdt(pad - roi.tl());
    const cv::Mat1i cl = gcl(pad - roi.tl());
    auto core_at = [&](int y, int x) { const int c = cl(y, x); return c > 0 && kept_core[size_t(c)] ? c : 0; };
    // Saddles: the region's pixels from the farthest from its edge inwards (by quarter
    // pixels; in raster order within one), joined to their 4-neighbours already added.
    const int W = m.cols, H = m.rows;
    std::vector<int> order;
    {
      std::vector<int> bucket_size;
      for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x)
          if (m(y, x)) {
            const size_t b = size_t(dt(y, x) * 4);
            if (b >= bucket_size.size()) bucket_size.resize(b + 1, 0);
            ++bucket_size[b];
          }
      std::vector<int> start(bucket_size.size() + 1, 0);
      for (size_t b = bucket_size.size(); b-- > 0;) start[b] = start[b + 1] + bucket_size[b];  // farthest first
      order.assign(size_t(start[0]), 0);
      for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x)
          if (m(y, x)) {
            const size_t b = size_t(dt(y, x) * 4);
            order[size_t(start[b + 1] + --bucket_size[b])] = y * W + x;
          }
      // (Filled from each bucket's end: reversed within a bucket; put back in raster order.)
      for (size_t b = 0; b + 1 < start.size(); ++b) std::reverse(order.begin() + start[b + 1], order.begin() + start[b]);
    }
    std::vector<int> parent(size_t(W * H), -1), core_of(size_t(W * H), 0);
    auto find = [&](int k) {
      int r = k;
      while (parent[size_t(r)] != r) r = parent[size_t(r)];
      while (parent[size_t(k)] != r) {
        const int up = parent[size_t(k)];
        parent[size_t(k)] = r;
        k = up;
      }
      return r;
    };
    std::vector<cv::Point> saddles;
    for (const int k : order) {
      parent[size_t(k)] = k;
      core_of[size_t(k)] = core_at(k / W, k % W);
      const int x = k % W, y = k / W;
      const int nbs[4] = {x > 0 ? k - 1 : -1, x + 1 < W ? k + 1 : -1, y > 0 ? k - W : -1, y + 1 < H ? k + W : -1};
      for (const int q : nbs) {
        if (q < 0 || parent[size_t(q)] < 0) continue;
        const int ra = find(k), rb = find(q);
        if (ra == rb) continue;
        const int ca = core_of[size_t(ra)], cb = core_of[size_t(rb)];
        if (ca > 0 && cb > 0 && ca != cb) saddles.emplace_back(x, y);
        parent[size_t(rb)] = ra;
        core_of[size_t(ra)] = ca > 0 ? ca : cb;
      }
    }
    auto is_free = [&](const cv::Point& p) { return p.x >= 0 && p.y >= 0 && p.x < W && p.y < H && m(p) != 0; };
    // Each part of a cut region: a core at least (the pixels farther than r_core).
    auto parts_with_cores = [&](const cv::Mat1b& mm) {
      cv::Mat1i pl;
      const int pn = cv::connectedComponents(mm, pl, 4, CV_32S);
      std::vector<char> has(size_t(pn), 0);
      for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x)
          if (pl(y, x) > 0 && core_at(y, x) > 0) has[size_t(pl(y, x))] = 1;
      return int(std::count(has.begin(), has.end(), 1));
    };
    int parts = 1, cut_here = 0;
    for (const cv::Point& c : saddles) {
      bool cut = false;
      for (int axis = 0; axis < 2 && !cut; ++axis) {
        const cv::Point d = axis == 0 ? cv::Point(1, 0) : cv::Point(0, 1), perp(d.y, d.x);
        for (int off = 0; off <= 2 * reach && !cut; ++off) {
          const int o = (off + 1) / 2 * (off % 2 ? 1 : -1);  // 0, 1, -1, 2, -2, ...
          const cv::Point p0 = c + perp * o;
          if (!is_free(p0)) continue;
          int run[2] = {0, 0};
          bool blocked = true, wall = false;
          for (int side = 0; side < 2 && blocked; ++side) {
            const cv::Point dir = side == 0 ? d : -d;
            int k = 1;
            while (k <= max_run && is_free(p0 + dir * k)) ++k;
            run[side] = k - 1;
            blocked = k <= max_run;
            // (A partition: thin across. A label's glyphs joined to a wall, a sign, are as
            // thick as they are wide.)
            int on = 0, thin = 0;
            for (int t = k; t < k + beyond && blocked; ++t) {
              const cv::Point g = p0 + dir * t + pad.tl();
              if (!in_network(g)) continue;
              ++on;
              int across = 1;
              for (int f = -1; f <= 1; f += 2)
                for (int u = 1; u <= max_thick; ++u) {
                  const cv::Point h = g + perp * (f * u);
                  if (h.x < 0 || h.y < 0 || h.x >= free_mask.cols || h.y >= free_mask.rows || free_mask(h)) break;
                  ++across;
                }
              thin += across <= max_thick;
            }
            wall = wall || (on >= 0.8 * beyond && thin >= 0.8 * beyond);
          }
          const bool ok = blocked && wall &&
                          std::none_of(flights.begin(), flights.end(), [&](const cv::Rect& f) { return f.contains(p0 + pad.tl()); });
          if (!ok || run[0] + run[1] + 1 > max_run) continue;
          cv::Mat1b trial = m.clone();
          for (int t = -run[1]; t <= run[0]; ++t) trial(p0 + d * t) = 0;
          const int np = parts_with_cores(trial);
          if (np <= parts) continue;
          m = trial, parts = np, cut = true, ++cut_here;
          cv::Mat1b& along = axis == 0 ? *along_rows : *along_cols;
          for (int t = -run[1]; t <= run[0]; ++t) along(p0 + d * t + pad.tl()) = 255;
        }
      }
    }
    *count += cut_here > 0;
  }
}

namespace {

// A space of this area and width (both in pixels) is a corridor by its shape.
bool CorridorShaped(double area_px, double width_px, const ExtractOptions& opt) {
  return width_px > 0 && area_px / (width_px * width_px) > opt.corridor_elongation;
}

}  // namespace

std::vector<cv::Point2d> PixelSetBoundary(const std::vector<cv::Point>& ring, bool hole, double d) {
  std::vector<cv::Point2d> v;
  for (const auto& p : ring)
    if (v.empty() || cv::Point2d(p) != v.back()) v.emplace_back(p);
  while (v.size() > 1 && v.front() == v.back()) v.pop_back();
  const size_t n = v.size();
  if (n < 3) return v;
  double a2 = 0;
  for (size_t i = 0; i < n; ++i) a2 += v[i].x * v[(i + 1) % n].y - v[(i + 1) % n].x * v[i].y;
  // With the left normal (-dy, dx), a ring of positive signed area has it pointing inwards.
  const double out = ((a2 > 0) != hole) ? -d : d;
  auto normal = [](const cv::Point2d& a, const cv::Point2d& b) {
    const cv::Point2d e = b - a;
    const double l = std::hypot(e.x, e.y);
    return cv::Point2d(-e.y / l, e.x / l);
  };
  std::vector<cv::Point2d> o;
  o.reserve(n + 4);
  for (size_t i = 0; i < n; ++i) {
    const cv::Point2d& p = v[(i + n - 1) % n];
    const cv::Point2d& c = v[i];
    const cv::Point2d& q = v[(i + 1) % n];
    const cv::Point2d n1 = normal(p, c), n2 = normal(c, q);
    const double k = 1 + n1.dot(n2);
    if (k > 0.5) {
      o.push_back(c + (n1 + n2) * (out / k));
    } else {
      o.push_back(c + n1 * out);
      o.push_back(c + n2 * out);
    }
  }
  return o;
}

FloorPlanPx ExtractFloorPlan(const Enhanced& e, const PlanRegion& pr, double px_per_m, const ExtractOptions& opt,
                             Report* report) {
  opt.Check();
  FloorPlanPx fp;
  fp.plan_box = pr.box;
  fp.px_per_m_estimate = pr.px_per_m_estimate;
  const double s = px_per_m > 0 ? px_per_m : pr.px_per_m_estimate;
  const double ext_px = std::max(3.0, std::min(pr.exterior_wall_px, 0.6 * s));
  const int max_gap_px = std::max(3, int(std::lround(opt.max_bridge_gap_m * s)));
  // The signs that hang over walls (see SignBlobs), found in a thread beside the hairlines
  // (independent of each other, and mostly loops of their own; the result does not depend
  // on the timing).
  cv::Mat1b signs;
  Beside sign_search([&] { signs = SignBlobs(e.colour, e.hsv, int(opt.colour_saturation_min * 255), pr.box, s); });
  // Hairline partitions too faint for the enhancement's line test (plans drawn small or
  // pale): looked for on the plan only, they take part as faint ink (they separate spaces,
  // they close no door).
  cv::Mat1b hair = cv::Mat1b::zeros(e.gray.size());
  Hairlines(e.gray(pr.box), opt.hairline_dip).copyTo(hair(pr.box));
  sign_search.Join();
  {
    cv::Mat1b plan = pr.region.clone();  // the region is closed ink: its rooms' middles are not in it
    if (!pr.outline.empty()) cv::drawContours(plan, std::vector<std::vector<cv::Point>>{pr.outline}, 0, 255, cv::FILLED);
    hair &= plan & ~pr.raw & ~e.colour;
  }
  // The plan's ink without its label bars (see LabelInk), and the hairlines added to it.
  cv::Mat1b label_ink = cv::Mat1b::zeros(pr.raw.size());
  if (opt.labels_out_of_walls) {
    int labels = 0;
    label_ink = LabelInk(e, pr.raw, pr.box, s, max_gap_px, &labels);
    if (report && labels)
      report->Add(Code::kPlanLabelsOutOfWalls, Severity::kInfo, "bridge", "",
                  std::to_string(labels) + " labels (bars of blurred glyphs, words of glyphs apart) taken out of the wall image");
  }
  const cv::Mat1b plan_ink = pr.raw & ~label_ink;
  hair &= ~label_ink;
  cv::Mat1b raw = plan_ink | hair;
  if (cv::countNonZero(hair)) {
    // As the enhancement does for its ink: 1-pixel breaks healed (a hairline meets its wall).
    cv::Mat1b healed;
    cv::morphologyEx(raw, healed, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
    hair |= healed & ~plan_ink & ~label_ink & ~e.colour;
    raw = plan_ink | hair;
  }
  const cv::Mat1b faint = e.faint | hair;
  cv::Mat1f dt;
  // Walls: the wall network and the wall pieces that continue it (see WallNetwork).
  const cv::Mat1b walls = WallNetwork(raw, signs, pr.box, s, max_gap_px, ext_px);
  cv::distanceTransform(walls, dt, cv::DIST_L2, 3);
  // Local wall thickness, to tell courtyards (all exterior walls around) from rooms.
  cv::Mat1f thick;
  cv::dilate(dt, thick, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(int(ext_px) | 1, int(ext_px) | 1)));
  // Windows are faint strokes inside an exterior wall's band: they do not make a wall thin.
  // A faint partition leaves the band and counts as the thin wall it is.
  cv::Mat1b exterior_band;
  cv::dilate(dt > 0.35 * ext_px, exterior_band,
             cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * int(ext_px) + 5, 2 * int(ext_px) + 5)));
  // Of a ring round a region (its box at `at`), the wall pixels (windows aside) that are
  // exterior-thick, as a share of them; 0 with none.
  auto exterior_share = [&](const cv::Mat1b& ring, cv::Point at) {
    double n = 0, thick_n = 0;
    for (int y = 0; y < ring.rows; ++y)
      for (int x = 0; x < ring.cols; ++x)
        if (ring(y, x) && walls(at.y + y, at.x + x) && !(faint(at.y + y, at.x + x) && exterior_band(at.y + y, at.x + x))) {
          n += 1;
          thick_n += thick(at.y + y, at.x + x) * 2 > 0.7 * ext_px;
        }
    return n > 0 ? thick_n / n : 0.0;
  };

  // The building's interior: close the outline across exits and windows, fill.
  // A 3 m closing bridges exits and rows of windows; courtyards are far wider and stay open
  // in the space stage below.
  const int kc = std::max(3, int(std::lround(3.0 * s))) | 1;
  const cv::Mat1b closed = ClosedWithPaperBeyond(walls, kc);
  {
    fp.outline = LargestContour(closed);
    if (fp.outline.empty()) throw InputError("no building outline found on the sheet");
    fp.inside = cv::Mat1b::zeros(walls.size());
    cv::drawContours(fp.inside, std::vector<std::vector<cv::Point>>{fp.outline}, 0, 255, cv::FILLED);
  }
  // Courtyards whose walls have windows: the closing shuts the windows as it does the
  // outline's, and a courtyard is a hole of it, empty (no label, sign, route or door inside)
  // and walled by exterior walls (half its ring at least: the thinner walls between the
  // windows). Left open, the windows joined it to the rooms and the
  // corridor beside it (seed 22: one space of 1100 m2 over the courtyard and twelve rooms).
  // (The spaces stage tells the courtyards with no windows.)
  int window_courtyards = 0;
  {
    std::vector<std::vector<cv::Point>> cs;
    std::vector<cv::Vec4i> hier;
    cv::findContours(closed(pr.box), cs, hier, cv::RETR_CCOMP, cv::CHAIN_APPROX_SIMPLE, pr.box.tl());
    const double min_px = 20 * opt.min_space_area_m2 * s * s;
    const int away = std::max(2, int(std::lround(0.5 * s)));
    // (On the plan's box: the holes lie in it.)
    const cv::Rect pb = pr.box;
    // (Only where the plan region has an empty hole too: at 10 px/m a room's label is no
    // dark ink and its walls are as thick as the outer ones, seed 11.)
    cv::Mat1b region_holes = cv::Mat1b::zeros(pb.size());
    if (!pr.holes.empty()) cv::drawContours(region_holes, pr.holes, -1, 255, cv::FILLED, cv::LINE_8, cv::noArray(), INT_MAX, -pb.tl());
    // (A courtyard lies among the rooms, clear of the outer walls: a corner room drawn empty
    // has two exterior walls of its four.)
    cv::Mat1b deep_inside;
    const int margin = int(std::lround(ext_px + 1.0 * s));
    cv::erode(fp.inside(pb), deep_inside, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * margin + 1, 2 * margin + 1)));
    for (size_t i = 0; i < cs.size(); ++i) {
      if (hier[i][3] < 0 || cv::contourArea(cs[i]) < min_px) continue;  // holes only, large
      const cv::Rect b = Padded(cv::boundingRect(cs[i]), away + 2, walls.size()) & pb, bl = b - pb.tl();
      cv::Mat1b hole = cv::Mat1b::zeros(b.size());
      cv::drawContours(hole, cs, int(i), 255, cv::FILLED, cv::LINE_8, cv::noArray(), 0, -b.tl());
      cv::Mat1b core, ring;
      cv::erode(hole, core, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * away + 1, 2 * away + 1)));
      const double ink = double(cv::countNonZero((e.dark(b) | e.colour(b)) & core)) / std::max(1, cv::countNonZero(core));
      if (ink > 0.004 || cv::countNonZero(region_holes(bl) & hole) < 0.5 * cv::countNonZero(hole) ||
          cv::countNonZero(hole & ~deep_inside(bl)) > 0)
        continue;
      cv::dilate(hole, ring, cv::Mat(), cv::Point(-1, -1), 3);
      ring &= ~hole;
      if (exterior_share(ring, b.tl()) < 0.5) continue;
      fp.inside(b).setTo(0, hole);
      ++window_courtyards;
    }
  }
  const YouAreHerePx marker = FindYouAreHere(e.hsv, fp.inside, int(opt.colour_saturation_min * 255), s);
  // What hangs over the walls and hides them: the signs and the marker (with the 2-pixel rim
  // the colour mask holds round a sign).
  cv::Mat1b over_walls = signs.clone();
  if (marker.found) {
    cv::Mat1b rim;
    cv::dilate(marker.mask, rim, cv::Mat(), cv::Point(-1, -1), 2);
    over_walls |= rim;
  }

  // Bridging, first along the drawing's axes: a gap shorter than the limit between two wall
  // pieces on one line (a door, a sign hung over the wall) is closed.
  // Only runs of wall along the axis take part: closing the whole wall image along an axis
  // would also fill the space between two parallel walls (a narrow corridor, a closet)
  // whenever they are closer than the limit.
  cv::Mat1b bridges_h, bridges_v;  // kept apart: a door gap is a thin run along one axis
  {
    // A run is a stretch of wall along the axis. For closing the spaces it must be longer
    // than the thickest wall (a thick wall across the axis is no run along it, and bridging
    // from it cuts rooms); door candidates take shorter runs (a wall stub beside a door).
    const int run_long = std::max({5, int(std::lround(0.5 * s)), int(std::lround(1.5 * ext_px))});
    const int run_short = std::max(5, int(std::lround(0.5 * s)));
    const int max_total = max_gap_px + int(std::lround(1.5 * s));  // plus a sign hung over the wall
    // Runs of solid wall: a door drawn only faintly across its opening (an outline, a
    // threshold line) is a gap between them too.
    const cv::Mat1b solid_walls = walls & ~faint;
    cv::Mat1b st;
    cv::transpose(over_walls, st);
    // A sign over a wall is at most as long as SignBlobs takes one; a longer span of the
    // marker's red (up to 5 m where it touches a sign) is not looked beneath.
    const int max_sign = int(std::lround(std::max(1.5 * s, 0.011 * std::max(walls.cols, walls.rows)))) + 4;
    auto bridge = [&](const cv::Mat1b& w, int run, bool under_signs, cv::Mat1b* bh, cv::Mat1b* bv) {
      cv::Mat1b h, v, vt, ht;
      cv::morphologyEx(w, h, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(run, 1)));
      cv::morphologyEx(w, v, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(1, run)));
      // (The runs across the axis tell a wall's face from a wall's end; see BridgeAlongRows.)
      cv::transpose(h, ht);
      *bh = BridgeAlongRows(h, over_walls, v, max_gap_px, max_total, run);
      cv::transpose(v, vt);
      cv::Mat1b bvt = BridgeAlongRows(vt, st, ht, max_gap_px, max_total, run);
      if (under_signs) {
        // The walls passing beneath first, then those ending beneath up to a wall across: the
        // vertical ones, the horizontal ones up to those; the vertical ones again, up to the
        // lines of these across the sign, and the horizontal ones up to them (two walls
        // meeting at a corner a sign hides off its middle, each filled to the middle, missed
        // each other).
        // (On the plan's box: the signs that matter hang there.)
        const cv::Rect r = Padded(pr.box, 4, w.size()), rt(r.y, r.x, r.height, r.width);
        const cv::Mat1b hr = h(r), vr = v(r), vtr = vt(rt), ow = over_walls(r), owt = st(rt);
        const cv::Mat1b pass_h = RunsUnderSigns(hr, ow, nullptr, max_sign);
        const cv::Mat1b pass_vt = RunsUnderSigns(vtr, owt, nullptr, max_sign);
        const cv::Mat1b pass_v = pass_vt.t();
        cv::Mat1b across = (hr | pass_h).t();
        const cv::Mat1b end_v = cv::Mat1b(RunsUnderSigns(vtr, owt, &across, max_sign).t());
        across = vr | pass_v | end_v;
        const cv::Mat1b end_h = RunsUnderSigns(hr, ow, &across, max_sign);
        across = (hr | pass_h | AcrossSigns(end_h, ow)).t();
        const cv::Mat1b end_vt = RunsUnderSigns(vtr, owt, &across, max_sign);
        across = vr | pass_v | end_vt.t();
        cv::Mat1b bh_r = (*bh)(r), bvt_r = bvt(rt);
        bh_r |= pass_h | RunsUnderSigns(hr, ow, &across, max_sign);
        bvt_r |= pass_vt | end_vt;
      }
      cv::transpose(bvt, *bv);
    };
    cv::Mat1b all_h, all_v;
    bridge(walls, run_long, true, &all_h, &all_v);
    fp.bridges = (all_h | all_v) & ~walls;
    // Door candidates: the gaps (and faint strokes) between solid runs; the part of a gap
    // under a sign is told apart below.
    bridge(solid_walls, run_short, false, &bridges_h, &bridges_v);
    bridges_h &= ~solid_walls;
    bridges_v &= ~solid_walls;
  }
  // Then skeleton end points prolonged across what remains.
  cv::Mat1b skel;
  const cv::Mat1b closed_walls = walls | fp.bridges;
  const cv::Rect box_roi = Padded(pr.box, 4, walls.size());  // the prolonging's reach
  {
    // Thinning is iterative and slow: only over the plan's box.
    skel = cv::Mat1b::zeros(walls.size());
    cv::Mat1b part;
    cv::ximgproc::thinning(closed_walls(box_roi), part, cv::ximgproc::THINNING_ZHANGSUEN);
    part.copyTo(skel(box_roi));
  }
  const int max_gap = max_gap_px;
  int bridged = 0;
  // Specks (a piece of a door's frame or arc, a sign's rim: under half a metre) are no wall to
  // stop at: a wall end prolonged into a room's corner met a speck of the door's frame a pixel
  // on, and the room stayed open to the corridor (seed 7).
  cv::Mat1i speck_lab;
  std::vector<char> speck;
  {
    cv::Mat1i st;
    cv::Mat ct;
    const int n = cv::connectedComponentsWithStats(closed_walls(box_roi), speck_lab, st, ct, 8, CV_32S);
    speck.assign(size_t(n), 0);
    for (int i = 1; i < n; ++i)
      speck[size_t(i)] = opt.past_specks && std::max(st(i, cv::CC_STAT_WIDTH), st(i, cv::CC_STAT_HEIGHT)) < 0.5 * s;
  }
  auto stops_at = [&](int x, int y) {  // (x, y) on the image, in the box
    return closed_walls(y, x) && !speck[size_t(speck_lab(y - box_roi.y, x - box_roi.x))];
  };
  auto skel_at = [&](int x, int y) { return x >= 0 && y >= 0 && x < skel.cols && y < skel.rows && skel(y, x); };
  // One step along a skeleton branch: the neighbours of `at` other than `from`; with exactly
  // one, it moves there.
  auto step = [&](cv::Point& at, cv::Point& from) {
    cv::Point next(-1, -1);
    int count = 0;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (!dx && !dy) continue;
        const cv::Point q(at.x + dx, at.y + dy);
        if (q == from || !skel_at(q.x, q.y)) continue;
        ++count;
        next = q;
      }
    if (count == 1) {
      from = at;
      at = next;
    }
    return count;
  };
  for (int y = 1; y + 1 < skel.rows; ++y)
    for (int x = 1; x + 1 < skel.cols; ++x) {
      if (!skel(y, x)) continue;
      int nb = 0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) nb += (dx || dy) && skel(y + dy, x + dx);
      if (nb != 1) continue;
      // Walk back along the branch for a direction; a short branch that meets a junction
      // is a spur of a thick corner, not a wall end.
      cv::Point p(x, y), prev(-1, -1);
      const int back = std::max(6, int(0.5 * s));
      int steps = 0;
      bool junction = false;
      for (; steps < back; ++steps) {
        const int count = step(p, prev);
        if (count != 1) { junction = count > 1; break; }
      }
      if (steps < 3 || (junction && steps < 0.8 * ext_px)) continue;
      // A piece shorter than that, ending both ways (a speck: the blurred rim of a sign taken
      // for ink, joined to the walls through the sign), is no wall to prolong; across a
      // corridor narrower than a door gap its ends cut it (seed 24). The walls beside it
      // reach it where it is one.
      if (!junction && steps < back) continue;
      cv::Point2d d(x - p.x, y - p.y);
      d /= std::hypot(d.x, d.y);
      // A stub hanging off a wall within a door's width is a door leaf drawn open (or a wall
      // stub standing out of a wall): prolonged, a leaf that opens into a corridor would cut
      // the corridor across. The door it belongs to is closed along the wall's own line.
      if (!junction && steps == back) {
        cv::Point pp = p, pprev = prev;
        bool stub = false;
        for (int k = steps; k < int(1.3 * s) && !stub; ++k) {
          const int count = step(pp, pprev);
          if (count == 0) break;
          stub = count > 1;
        }
        if (stub) continue;
      }
      // Only along the plan's axes (rectilinear drawings).
      // (|heading| in [0, 180]: 0 or 180 along x, 90 along y.)
      const double ang = std::abs(std::atan2(d.y, d.x)) * 180 / M_PI;
      const bool along_x = ang <= 12 || ang >= 168, along_y = std::abs(ang - 90) <= 12;
      if (!along_x && !along_y) continue;
      if (along_x) d = cv::Point2d(d.x > 0 ? 1 : -1, 0); else d = cv::Point2d(0, d.y > 0 ? 1 : -1);
      // March: leave the own wall, then find the next wall within the gap.
      cv::Point2d q(x, y);
      int i = 0;
      while (i < max_gap * 2) {
        q += d;
        ++i;
        const int qx = int(std::lround(q.x)), qy = int(std::lround(q.y));
        if (qx < 0 || qy < 0 || qx >= walls.cols || qy >= walls.rows) break;
        if (!closed_walls(qy, qx)) break;
      }
      int gap = 0;
      bool hit = false;
      cv::Point end;
      while (gap <= max_gap) {
        q += d;
        ++gap;
        const int qx = int(std::lround(q.x)), qy = int(std::lround(q.y));
        if (!box_roi.contains(cv::Point(qx, qy)) || !fp.inside(qy, qx)) break;
        if (stops_at(qx, qy)) {
          hit = true;
          end = cv::Point(qx, qy);
          break;
        }
      }
      if (!hit) continue;  // a one-pixel gap too (a faint partition stopping short of a wall)
      const int th = std::max(2, int(std::lround(2 * dt(y, x))));
      cv::line(fp.bridges, cv::Point(x, y), end, 255, th);
      ++bridged;
    }
  if (report && bridged)
    report->Add(Code::kPlanWallsBridged, Severity::kInfo, "bridge", "",
                std::to_string(bridged) + " wall gaps bridged (max " + std::to_string(max_gap) + " px)");
  fp.walls = walls;

  // Stairs: flights of parallel tread lines. Drawn at 0.26-0.31 m and blurred by the photo,
  // the treads merge into a solid block in the ink at the usual scales (10-30 px/m), so the
  // ink only proposes the blocks (the treads' gaps closed, then opened by a square wider than
  // any wall) and the treads are counted on the grey darkness (TreadsAlong). The walls
  // round the flights (lines running on beyond them) stay; the rest of the flights goes back
  // to the free space, so that the staircase is one space.
  cv::Mat1b stair_free = cv::Mat1b::zeros(walls.size());
  {
    // Treads are drawn as lines, not hairlines: a hairline the enhancement could not see
    // (partitions drawn pale) is no tread evidence, and false flights re-scale the plan.
    const cv::Mat1b tread_ink = walls & ~hair;
    const cv::Rect roi = Padded(pr.box, 2, walls.size());
    const int kt = std::max(3, int(std::lround(0.45 * s)));
    cv::Mat1b flights_h, flights_v;
    cv::morphologyEx(tread_ink(roi), flights_h, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(kt, 1)));
    cv::morphologyEx(tread_ink(roi), flights_v, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(1, kt)));
    cv::Mat1b blocks;
    const int ko = std::max(3, int(std::lround(0.6 * s)));
    const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(ko, ko));
    cv::morphologyEx(flights_h | flights_v, blocks, cv::MORPH_OPEN, kernel);
    // Blocks 0.8-12 m across (offset by `at`); with `split`, one larger is the flights that
    // abut a wall thick enough to stay in the blocks, one block with the wall network: its
    // walls running on for 5 m taken out, they are blocks of their own.
    struct Block {
      cv::Rect box;
      bool cored;  // the rectangle of a block that showed no flight
    };
    std::vector<Block> boxes;
    std::function<void(const cv::Mat1b&, cv::Point, bool)> add_blocks = [&](const cv::Mat1b& m, cv::Point at, bool split) {
      cv::Mat1i bl, bs;
      cv::Mat bc;
      const int bn = cv::connectedComponentsWithStats(m, bl, bs, bc, 8, CV_32S);
      for (int i = 1; i < bn; ++i) {
        const cv::Rect b(bs(i, cv::CC_STAT_LEFT), bs(i, cv::CC_STAT_TOP), bs(i, cv::CC_STAT_WIDTH), bs(i, cv::CC_STAT_HEIGHT));
        if (std::min(b.width, b.height) < 0.8 * s) continue;
        if (std::max(b.width, b.height) <= 12 * s) {
          boxes.push_back({b + at, false});
        } else if (split) {
          cv::Mat1b part = (bl(b) == i) & ~LongRuns(walls(b + at), int(std::lround(5.0 * s)));
          cv::morphologyEx(part, part, cv::MORPH_OPEN, kernel);
          add_blocks(part, b.tl() + at, false);
        }
      }
    };
    add_blocks(blocks, roi.tl(), true);
    const int ext = std::max(3, int(std::lround(0.6 * s)));
    for (size_t bi = 0; bi < boxes.size(); ++bi) {
      // (Copies: a block's rectangle may be pushed below. Not a structured binding: the
      // lambdas below capture them.)
      const cv::Rect box = boxes[bi].box;
      const bool cored = boxes[bi].cored;
      // Looked at along the run two metres beyond the block either way, and a metre further
      // (up to 4 m) while the treads run on to the end: the ink of a flight crossed by a
      // sign or a label is not all in its block (nor in one block).
      bool faint_look = false;  // TreadsAlong's `faint`, below (a second look)
      auto look_along = [&](int axis, int lo, int hi, cv::Rect* rect) {
        cv::Rect r = axis == 0 ? cv::Rect(box.x - lo, box.y, box.width + lo + hi, box.height)
                               : cv::Rect(box.x, box.y - lo, box.width, box.height + lo + hi);
        r &= pr.box;
        cv::Mat1b hidden = WallsRunningOn(walls, r, ext) / 2;
        hidden.setTo(kColourHidden, e.colour(r));
        cv::Mat1f dark;
        e.gray(r).convertTo(dark, CV_32F, -1.0 / 255, 1.0);
        dark.setTo(0, hidden);
        const int core0 = axis == 0 ? box.x - r.x : box.y - r.y;
        const int core1 = core0 + (axis == 0 ? box.width : box.height);
        Treads t = TreadsAlong(dark, hidden, axis, core0, core1, 0.18 * s, 0.40 * s, cored, faint_look);
        // Narrowed to the flights' width where the block holds more (walls drawn double,
        // a shaft beside): once.
        const int across = axis == 0 ? r.height : r.width;
        if (t.spacing_px > 0 && t.across1 - t.across0 < 0.85 * across && t.across1 - t.across0 >= 0.8 * s) {
          const cv::Rect sub = axis == 0 ? cv::Rect(0, t.across0, r.width, t.across1 - t.across0)
                                         : cv::Rect(t.across0, 0, t.across1 - t.across0, r.height);
          t = TreadsAlong(dark(sub), hidden(sub), axis, core0, core1, 0.18 * s, 0.40 * s, cored, faint_look);
          r = cv::Rect(r.tl() + sub.tl(), sub.size());
        }
        *rect = r;
        return t;
      };
      Treads best;
      bool run_x = true;
      cv::Rect look = box;
      const int metre = std::max(1, int(std::lround(s)));
      // Treads as the strict test finds them, else as faint lines (the bands' test: a flight
      // drawn small and blurred, its treads 3-4 px apart; seed 2's far staircase at 11.6 px/m
      // was a ring round its block, IoU 0.40). A flight found by the strict test keeps its
      // box: the looser test also finds the landing's outline beside it.
      for (faint_look = false;; faint_look = true) {
        for (int axis = 0; axis < 2; ++axis) {
          int lo = 2 * metre, hi = 2 * metre;
          cv::Rect r;
          Treads t = look_along(axis, lo, hi, &r);
          for (int more = 0; more < 6 && t.lines >= 4; ++more) {
            const int n = axis == 0 ? r.width : r.height;
            const int start = axis == 0 ? r.x : r.y, plan0 = axis == 0 ? pr.box.x : pr.box.y;
            const int plan1 = plan0 + (axis == 0 ? pr.box.width : pr.box.height);
            const bool at_lo = t.first < 1.5 * t.spacing_px && start > plan0 && lo < 4 * metre;
            const bool at_hi = t.last > n - 1 - 1.5 * t.spacing_px && start + n < plan1 && hi < 4 * metre;
            if (!at_lo && !at_hi) break;
            lo += at_lo ? metre : 0, hi += at_hi ? metre : 0;
            t = look_along(axis, lo, hi, &r);
          }
          if (t.lines > best.lines) best = t, run_x = axis == 0, look = r;
        }
        if (best.lines >= 6 || faint_look || !opt.faint_treads) break;
      }
      if (best.lines < 6) {
        // Flights are a rectangle of treads; what the closing joined to them through a wall's
        // corner is not (a lift's cross, closed into a block where it meets the corner its
        // shaft shares with the stair core, seed 5: one block of both, no period in it).
        // Where a block shows no flight, its largest rectangle, if clearly smaller than its
        // box and most of the block, is looked at on its own (its comb's lines looked for a
        // pixel beside the profile's peaks too).
        if (!cored) {
          const cv::Mat1b block = blocks(box - roi.tl());
          const cv::Rect core = LargestRectangle(block) + box.tl();
          if (std::min(core.width, core.height) >= 0.8 * s && core.area() < 0.8 * box.area() &&
              core.area() >= 0.5 * cv::countNonZero(block)) {
            boxes.push_back({core, true});
          }
        }
        continue;
      }
      // Two flights side by side (a dog-leg stair) when the block is wider than one flight.
      const double across_m = (run_x ? look.height : look.width) / s;
      // The flights: the run of treads, half a period beyond its end lines, across the
      // comb's width.
      const int h = int(std::ceil(0.5 * best.spacing_px));
      cv::Rect flights = run_x ? cv::Rect(look.x + best.first - h, look.y, best.last - best.first + 2 * h + 1, look.height)
                               : cv::Rect(look.x, look.y + best.first - h, look.width, best.last - best.first + 2 * h + 1);
      flights &= pr.box;
      // (The pieces of one flight cut apart by a label are one staircase.)
      bool again = false;
      for (const auto& other : fp.stairs)
        again = again || (other.box & flights).area() > 0.5 * std::min(other.box.area(), flights.area());
      if (again) continue;
      FloorPlanPx::StairPx st;
      st.box = flights;
      st.run_x = run_x;
      const int land = int(std::lround(1.5 * s)), side = int(std::lround(0.4 * s));
      st.reach = run_x ? cv::Rect(flights.x - land, flights.y - side, flights.width + 2 * land, flights.height + 2 * side)
                       : cv::Rect(flights.x - side, flights.y - land, flights.width + 2 * side, flights.height + 2 * land);
      st.reach &= pr.box;
      st.steps = (best.lines - 1) * (across_m > 1.8 ? 2 : 1);
      st.tread_px = best.spacing_px;
      fp.stairs.push_back(st);
      cv::Mat1b give = stair_free(flights);
      give |= ~WallsRunningOn(walls, flights, ext);
    }
  }

  // Elevators and shafts: a box 0.9-3.5 m across crossed corner to corner. The cross's
  // strokes are the walls' pixels no axis-parallel run of 1 m holds (drawn thick and
  // blurred, a diagonal holds runs of half a metre); those that lie along both diagonals of
  // their bounding box, thin, are an X and go back to the free space (its four triangles
  // were rooms of 1 m2, or dropped). The space there is an elevator (a shaft under 2.5 m2).
  std::vector<cv::Rect> crossed;
  cv::Mat1b cross_free = cv::Mat1b::zeros(walls.size());
  {
    const cv::Rect roi = Padded(pr.box, 2, walls.size());
    const int kl = std::max(9, int(std::lround(1.0 * s)));
    cv::Mat1b axis_h, axis_v;
    cv::morphologyEx(walls(roi), axis_h, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(kl, 1)));
    cv::morphologyEx(walls(roi), axis_v, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(1, kl)));
    const cv::Mat1b axis_runs = axis_h | axis_v;
    cv::Mat1b axis;
    cv::dilate(axis_runs, axis, cv::Mat());
    const cv::Mat1b diag = walls(roi) & ~axis;
    cv::Mat1i dl, ds;
    cv::Mat dc;
    const int dn = cv::connectedComponentsWithStats(diag, dl, ds, dc, 8, CV_32S);
    const int near = std::max(2, int(std::lround(0.08 * s)));
    // A lift's box: 0.9-3.5 m across, its sides within 1.8 times each other.
    auto lift_sized = [&](const cv::Rect& b) {
      return std::min(b.width, b.height) >= 0.9 * s && std::max(b.width, b.height) <= 3.5 * s &&
             b.width <= 1.8 * b.height && b.height <= 1.8 * b.width;
    };
    // A crossed box `b` (on the roi) taken: freed, what no axis-parallel run holds within
    // 0.3 m of it (its ends where they meet the box's walls too); the bridging took the X's
    // arms for walls broken off and joined them: not within it.
    auto take_cross = [&](const cv::Rect& b) {
      crossed.push_back(b + roi.tl());
      const cv::Rect near_box = Padded(b, int(std::lround(0.3 * s)), roi.size());
      cross_free(near_box + roi.tl()) |= walls(near_box + roi.tl()) & ~axis_runs(near_box);
      fp.bridges(b + roi.tl()).setTo(0);
    };
    for (int i = 1; i < dn; ++i) {
      const cv::Rect b(ds(i, cv::CC_STAT_LEFT), ds(i, cv::CC_STAT_TOP), ds(i, cv::CC_STAT_WIDTH), ds(i, cv::CC_STAT_HEIGHT));
      if (!lift_sized(b)) continue;
      // Along both diagonals, from a fifth to four fifths of the way: the cross's pixels.
      int on = 0, samples = 0;
      for (int d = 0; d < 2; ++d)
        for (double t = 0.2; t <= 0.8; t += 0.05) {
          const cv::Point p = OnDiagonal(b, d, t);
          ++samples;
          bool hit = false;
          for (int dy = -near; dy <= near && !hit; ++dy)
            for (int dx = -near; dx <= near && !hit; ++dx) {
              const cv::Point q(p.x + dx, p.y + dy);
              hit = q.x >= 0 && q.y >= 0 && q.x < dl.cols && q.y < dl.rows && dl(q) == i;
            }
          on += hit;
        }
      // (And thin: two strokes, not a blot of ink.)
      const double stroke = 2.0 * std::hypot(b.width, b.height);
      if (on < 0.9 * samples || ds(i, cv::CC_STAT_AREA) > stroke * std::max(4.0, 0.3 * s)) continue;
      take_cross(b);
    }
    // A cross the strokes above miss (drawn thick at 9-20 px/m and blurred, the axis runs cut
    // them where they cross and meet the corners, or they join ink beside the box): the cells
    // the axis-parallel walls and the bridges (a lift's door closed) enclose, 0.9-3.5 m across,
    // rectangles (filling half their box), whose grey is dark along both diagonals - from 0.15
    // to 0.85 of the way, 40 levels darker than the cell's upper quartile grey (its paper, or a
    // lift's grey fill: a thick cross covers half of it) at 80 % of the points, the darkest
    // pixel within one of each.
    if (opt.crossed_cells) {
      cv::Mat1b cells = fp.inside(roi) & ~(axis_runs | fp.bridges(roi));
      cv::Mat1i cl, cs;
      cv::Mat cc;
      const int cn = cv::connectedComponentsWithStats(cells, cl, cs, cc, 4, CV_32S);
      const cv::Mat1b g = e.gray(roi);
      const cv::Rect whole(0, 0, g.cols, g.rows);
      for (int i = 1; i < cn; ++i) {
        const cv::Rect b(cs(i, cv::CC_STAT_LEFT), cs(i, cv::CC_STAT_TOP), cs(i, cv::CC_STAT_WIDTH), cs(i, cv::CC_STAT_HEIGHT));
        if (!lift_sized(b) || cs(i, cv::CC_STAT_AREA) < 0.5 * b.area()) continue;
        bool again = false;
        for (const auto& x : crossed) again = again || (x & (b + roi.tl())).area() > 0.3 * b.area();
        if (again) continue;
        std::vector<uchar> grey;
        for (int y = b.y; y < b.br().y; y += 2)
          for (int x = b.x; x < b.br().x; x += 2)
            if (cl(y, x) == i) grey.push_back(g(y, x));
        if (grey.empty()) continue;
        std::nth_element(grey.begin(), grey.begin() + long(3 * grey.size() / 4), grey.end());
        const int fill = grey[3 * grey.size() / 4];
        int dark = 0, points = 0;
        for (int d = 0; d < 2; ++d)
          for (double f = 0.15; f <= 0.851; f += 0.05) {
            const cv::Point p = OnDiagonal(b, d, f);
            ++points;
            int darkest = 255;
            for (int dy = -1; dy <= 1; ++dy)
              for (int dx = -1; dx <= 1; ++dx)
                if (whole.contains(p + cv::Point(dx, dy))) darkest = std::min<int>(darkest, g(p + cv::Point(dx, dy)));
            dark += darkest < fill - 40;
          }
        if (dark < 0.8 * points) continue;
        take_cross(b);
      }
    }
  }

  // Spaces: free regions inside the outline.
  cv::Mat1b free_mask = fp.inside & ~((walls & ~stair_free & ~cross_free) | fp.bridges);
  {
    std::vector<cv::Rect> stair_boxes;
    for (const auto& st : fp.stairs) stair_boxes.push_back(st.box);
    int faint_cuts = 0;
    const cv::Mat1b faint_partitions = opt.faint_partitions ? FaintPartitionCuts(e, free_mask, faint, stair_boxes, s, &faint_cuts)
                                                            : cv::Mat1b::zeros(walls.size());
    free_mask &= ~faint_partitions;
    int split = 0;
    fp.cuts = opt.split_at_labels ? SplitAtRoomLabels(e, free_mask, stair_boxes, s, &split)
                                  : cv::Mat1b::zeros(walls.size());
    free_mask &= ~fp.cuts;
    fp.cuts |= faint_partitions;
    if (report && faint_cuts)
      report->Add(Code::kPlanFaintPartitions, Severity::kInfo, "spaces", "",
                  std::to_string(faint_cuts) + " cut(s) along faint straight lines across free regions (partitions drawn too pale for the ink)");
    if (report && split)
      report->Add(Code::kPlanSplitAtLabels, Severity::kInfo, "spaces", "",
                  std::to_string(split) + " region(s) holding several room labels cut between them (partitions not drawn or too faint)");
  }
  cv::Mat1i sl, ss;
  cv::Mat sc;
  int n = cv::connectedComponentsWithStats(free_mask, sl, ss, sc, 4, CV_32S);
  // A lift's space is no larger than three times its cross's box (the cross's ends are lost
  // to the walls it meets: its box is half the space's area); a cross in a larger space is
  // something drawn in a room, or a lift run into that space through its door.
  auto lift_sized_space = [](double area_px, const cv::Rect& cross) { return area_px <= 3.0 * cross.area(); };
  // A lift run into a larger space (the region most of its box lies in): its door was not
  // closed. Its box is closed along its sides where that parts it from the larger space (the
  // region most of the box lies in, looked at over three times the box, is then lift-sized).
  if (opt.lift_sides && !crossed.empty()) {
    auto main_label = [](const cv::Mat1i& labels, const cv::Rect& r) {
      std::map<int, int> in_box;
      for (int y = r.y; y < r.br().y; ++y)
        for (int x = r.x; x < r.br().x; ++x)
          if (const int l = labels(y, x); l > 0) ++in_box[l];
      int l = 0, most = 0;
      for (const auto& [label, count] : in_box)
        if (count > most) most = count, l = label;
      return l;
    };
    int closed = 0;
    for (const cv::Rect& x : crossed) {
      const int l = main_label(sl, x);
      if (l <= 0 || lift_sized_space(ss(l, cv::CC_STAT_AREA), x)) continue;
      const cv::Rect around = Padded(x, std::max(x.width, x.height), walls.size());  // (the sides' reach within it)
      const cv::Rect box = x - around.tl();
      cv::Mat1b closure = cv::Mat1b::zeros(around.size());
      if (!CloseLiftSides(walls(around), cross_free(around), box, s, &closure)) continue;
      cv::Mat1i al, as;
      cv::Mat ac;
      cv::connectedComponentsWithStats(free_mask(around) & ~closure, al, as, ac, 4, CV_32S);
      const int a = main_label(al, box);
      if (a <= 0 || !lift_sized_space(as(a, cv::CC_STAT_AREA), x)) continue;
      fp.bridges(around) |= closure;
      free_mask(around) &= ~closure;
      ++closed;
    }
    if (closed) n = cv::connectedComponentsWithStats(free_mask, sl, ss, sc, 4, CV_32S);
    if (report && closed)
      report->Add(Code::kPlanElevators, Severity::kInfo, "spaces", "",
                  std::to_string(closed) + " lift box(es) closed along their sides: their doors had run them into a larger space");
  }
  // A staircase run into a larger space: more of the region at its flights outside their
  // reach than in it.
  auto run_into_larger = [&](const FloorPlanPx::StairPx& st) {
    const int l = sl(st.Centre());
    return l > 0 && ss(l, cv::CC_STAT_AREA) > 2 * cv::countNonZero(sl(st.reach) == l);
  };
  // A staircase is one space: the stair's own lines that stay (a walking line, the
  // stringers, a landing's outline) part its flights and landings into strips. The regions
  // that overlap the flights and lie within their reach are joined across gaps up to 0.25 m.
  if (!fp.stairs.empty()) {
    const int k = std::max(3, int(std::lround(0.25 * s))) | 1;
    bool joined = false;
    for (const auto& st : fp.stairs) {
      const cv::Rect r = st.reach;
      std::map<int, std::pair<int, bool>> in_reach;  // label: its pixels in the reach, whether on the flights
      for (int y = r.y; y < r.y + r.height; ++y)
        for (int x = r.x; x < r.x + r.width; ++x)
          if (const int l = sl(y, x); l > 0) {
            auto& [count, on_flights] = in_reach[l];
            ++count;
            on_flights = on_flights || st.box.contains(cv::Point(x, y));
          }
      std::vector<char> piece(size_t(n), 0);
      int count = 0;
      for (const auto& [l, c] : in_reach)
        if (c.second && c.first >= 0.8 * ss(l, cv::CC_STAT_AREA)) piece[size_t(l)] = 1, ++count;
      if (count < 2) continue;
      cv::Mat1b pieces(r.size());
      for (int y = 0; y < r.height; ++y)
        for (int x = 0; x < r.width; ++x) pieces(y, x) = piece[size_t(sl(r.y + y, r.x + x))] ? 255 : 0;
      cv::morphologyEx(pieces, pieces, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(k, k)));
      free_mask(r) |= pieces & fp.inside(r);
      joined = true;
    }
    if (joined) n = cv::connectedComponentsWithStats(free_mask, sl, ss, sc, 4, CV_32S);
    // A staircase run into a larger space (its door to the corridor not closed: beside a
    // corner a sign hides, or fused with the treads in the ink) is marked: closed in its room
    // below, or else it takes its treads back, for the corridor is not to take the
    // staircase's shape. (A stair room drawn as a long strip is taken so too.)
    for (auto& st : fp.stairs) st.leaked = run_into_larger(st);
  }
  // (A leaked staircase is first cut off at its door's neck, like two rooms joined through a
  // door gap; only one still leaked afterwards takes its treads back.)
  cv::Mat1b neck_rows, neck_cols;  // the neck cuts, along the rows and the columns: doors
  if (opt.split_neck_m > 0) {
    int necks = 0;
    SplitAtNecks(free_mask, sl, ss, n, fp.stairs, s, opt.split_neck_m, &necks, &neck_rows, &neck_cols);
    if (necks > 0) {
      const cv::Mat1b neck_cuts = neck_rows | neck_cols;
      free_mask &= ~neck_cuts;
      fp.cuts |= neck_cuts;
      n = cv::connectedComponentsWithStats(free_mask, sl, ss, sc, 4, CV_32S);
      if (report)
        report->Add(Code::kPlanSplitAtNecks, Severity::kInfo, "spaces", "",
                    std::to_string(necks) + " region(s) cut where two parts wider than a door meet through a neck narrower than " +
                        FormatFixed(opt.split_neck_m, 2) + " m (a door gap not closed)");
    }
  }
  {
    // A staircase is closed in its room: from the flights outwards, each side to the first
    // line that is mostly wall or sign (a door's gap at most), no farther than 3.2 m along
    // the run and 0.8 m across it; the free pixels left on those lines are cut (doors' gaps,
    // as the neck cuts), and the room is one space (its walking line's loop and landings'
    // lines part it no more). Kept when the staircase is not leaked afterwards; one that
    // still is takes its treads back.
    const cv::Mat1b closing = walls | fp.bridges | e.colour;
    const int min_gap = std::max(2, int(std::lround(0.25 * s)));
    std::vector<cv::Mat1b> closed_by(fp.stairs.size());  // the cuts round each room closed
    std::vector<cv::Rect> room_of(fp.stairs.size());
    for (size_t i = 0; i < fp.stairs.size(); ++i) {
      const auto& st = fp.stairs[i];
      cv::Rect room = st.box;
      bool ok = true;
      for (int side = 0; side < 4 && ok; ++side) {
        const bool along_x = side < 2;  // the side moves along x (left, right), else y (up, down)
        const int limit = int(std::lround((along_x == st.run_x ? 3.2 : 0.8) * s));
        const int sign = side % 2 == 0 ? -1 : 1;
        bool stop = false;
        for (int k = 1; k <= limit && !stop; ++k) {
          const cv::Rect line = along_x ? cv::Rect(sign < 0 ? room.x - k : room.br().x - 1 + k, room.y, 1, room.height)
                                        : cv::Rect(room.x, sign < 0 ? room.y - k : room.br().y - 1 + k, room.width, 1);
          if ((line & cv::Rect(0, 0, walls.cols, walls.rows)) != line) break;
          if (cv::countNonZero(closing(line)) < 0.6 * line.area()) continue;
          // (A wall with a door in it leaves one gap; the top of a walking line's loop, a
          // landing's outline inside the room, two: one either side.)
          int gaps = 0, run = 0;
          for (int t = 0; t <= line.area(); ++t) {
            const bool open = t < line.area() && !closing(along_x ? cv::Point(line.x, line.y + t) : cv::Point(line.x + t, line.y));
            if (open) ++run;
            else gaps += run >= min_gap, run = 0;
          }
          if (gaps > 1) continue;
          stop = true;
          const int grow = k - 1;
          (along_x ? room.width : room.height) += grow;
          if (sign < 0) (along_x ? room.x : room.y) -= grow;
        }
        ok = stop;
      }
      if (!ok) continue;
      // The free pixels on the lines round the room, over its final extent (a side's gap
      // beside a corner the next side moved past is cut too).
      const cv::Rect ring = Padded(room, 1, free_mask.size());
      cv::Mat1b c = cv::Mat1b::zeros(free_mask.size());
      c(ring) |= free_mask(ring);
      c(room).setTo(0);
      free_mask &= ~c;
      fp.cuts |= c;
      closed_by[i] = c;
      room_of[i] = room;
    }
    if (std::any_of(closed_by.begin(), closed_by.end(), [](const cv::Mat1b& c) { return !c.empty(); }))
      n = cv::connectedComponentsWithStats(free_mask, sl, ss, sc, 4, CV_32S);
    bool relabel = false;
    for (size_t i = 0; i < fp.stairs.size(); ++i) {
      auto& st = fp.stairs[i];
      const bool leaked_now = run_into_larger(st);
      if (!closed_by[i].empty()) {
        relabel = true;
        if (leaked_now) {  // the room did not close: no doors there
          free_mask |= closed_by[i];
          fp.cuts &= ~closed_by[i];
        } else {  // it closed: one space, its walking line and landings' lines inside it
          free_mask(room_of[i]) = fp.inside(room_of[i]) & ~fp.cuts(room_of[i]);
        }
      }
      st.leaked = st.leaked && leaked_now;
      if (!st.leaked) continue;
      const cv::Rect r = st.reach;
      free_mask(r) = fp.inside(r) & ~(walls(r) | fp.bridges(r)) & ~fp.cuts(r);
      relabel = true;
    }
    if (relabel) n = cv::connectedComponentsWithStats(free_mask, sl, ss, sc, 4, CV_32S);
  }
  const double min_area_px = opt.min_space_area_m2 * s * s;
  // Corridors parted by a bridge: where a corridor's mouth opens in the wall of another, the
  // bridging takes the mouth for a gap in that wall (its corners hidden by the signs and the
  // route symbol hung at the junction). A bridge wider than a door (1.3 m) with a corridor
  // on either side, two different regions, no longer than the narrower is wide (a mouth,
  // not a wall along two strips side by side), one of them running away from it, is
  // opened again: it is one corridor.
  {
    const cv::Rect image(0, 0, sl.cols, sl.rows);
    // (The free space's box, a pixel of walls round it: the distances as over the whole sheet.)
    const cv::Rect fbox = Padded(cv::boundingRect(free_mask), 1, sl.size());
    cv::Mat1f fdt;
    cv::distanceTransform(free_mask(fbox), fdt, cv::DIST_L2, 3);
    std::vector<float> reach(size_t(n), 0.f);  // each region's farthest from its edge
    for (int y = 0; y < fbox.height; ++y)
      for (int x = 0; x < fbox.width; ++x)
        if (const int l = sl(fbox.y + y, fbox.x + x); l > 0) reach[size_t(l)] = std::max(reach[size_t(l)], fdt(y, x));
    std::vector<char> corridor(size_t(n), 0);
    for (int l = 1; l < n; ++l)
      corridor[size_t(l)] = ss(l, cv::CC_STAT_AREA) >= min_area_px && CorridorShaped(ss(l, cv::CC_STAT_AREA), 2.0 * reach[size_t(l)], opt);
    const int look = std::max(3, int(std::lround(0.25 * s)));
    auto label_from = [&](cv::Point p, cv::Point d) {
      for (int k = 1; k <= look; ++k) {
        const cv::Point q = p + d * k;
        if (!image.contains(q)) return 0;
        if (const int l = sl(q); l > 0) return l;
        if (!fp.bridges(q) && !fp.cuts(q)) return 0;  // a wall first
      }
      return 0;
    };
    cv::Mat1b joins = cv::Mat1b::zeros(free_mask.size());
    cv::Mat1f narrower = cv::Mat1f::zeros(free_mask.size());  // the narrower corridor's width
    const cv::Rect box = cv::boundingRect(fp.bridges);
    for (int y = box.y; y < box.y + box.height; ++y)
      for (int x = box.x; x < box.x + box.width; ++x) {
        if (!fp.bridges(y, x) || walls(y, x) || !fp.inside(y, x)) continue;
        for (const cv::Point d : {cv::Point(0, 1), cv::Point(1, 0)}) {
          const int a = label_from({x, y}, d), b = label_from({x, y}, -d);
          if (a > 0 && b > 0 && a != b && corridor[size_t(a)] && corridor[size_t(b)]) {
            joins(y, x) = 255;
            narrower(y, x) = std::max(narrower(y, x), 2.f * std::min(reach[size_t(a)], reach[size_t(b)]));
          }
        }
      }
    cv::Mat1i jl, js;
    cv::Mat jc;
    const int jn = cv::connectedComponentsWithStats(joins, jl, js, jc, 8, CV_32S);
    int opened = 0;
    for (int j = 1; j < jn; ++j) {
      const int len = std::max(js(j, cv::CC_STAT_WIDTH), js(j, cv::CC_STAT_HEIGHT));
      if (len < 1.3 * s) continue;
      const cv::Rect r(js(j, cv::CC_STAT_LEFT), js(j, cv::CC_STAT_TOP), js(j, cv::CC_STAT_WIDTH), js(j, cv::CC_STAT_HEIGHT));
      const cv::Mat1b piece = jl(r) == j;
      double wide = 0;
      cv::minMaxLoc(narrower(r), nullptr, &wide, nullptr, nullptr, piece);
      if (len > 1.5 * wide + 0.3 * s) continue;
      // (A corridor runs away from its mouth, 3 m at least, as wide as the mouth; a long room
      // beside a corridor, its doors bridged with the signs beside them, is wider, or as deep
      // as it is wide.)
      const cv::Point normal = r.width >= r.height ? cv::Point(0, 1) : cv::Point(1, 0);
      const cv::Point mid(int(std::lround(jc.at<double>(j, 0))), int(std::lround(jc.at<double>(j, 1))));
      int deepest = 0;
      for (const int dir : {1, -1}) {
        cv::Point q = mid;
        int k = 0;
        while (k < 2 * look && image.contains(q) && !free_mask(q)) q += normal * dir, ++k;
        if (!image.contains(q) || sl(q) <= 0) continue;
        // (The corridor that runs away is as wide as its mouth.)
        if (2.0 * reach[size_t(sl(q))] > 1.3 * len + 0.3 * s) continue;
        int depth = 0;
        while (image.contains(q) && free_mask(q) && depth <= 3 * s) q += normal * dir, ++depth;
        deepest = std::max(deepest, depth);
      }
      if (deepest < 3 * s) continue;
      free_mask(r).setTo(255, piece);
      fp.bridges(r).setTo(0, piece);  // (no wall the stages added: the overlay draws none)
      ++opened;
    }
    if (opened) {
      n = cv::connectedComponentsWithStats(free_mask, sl, ss, sc, 4, CV_32S);
      if (report)
        report->Add(Code::kPlanCorridorsJoined, Severity::kInfo, "spaces", "",
                    std::to_string(opened) + " bridge(s) wider than a door between two corridors opened: one corridor");
    }
  }
  // The walls' pixels within face_growth_px of a free region, each given to its nearest
  // region (a wall between two spaces is shared halfway). Never the walls' centre lines: a
  // thin wall with one region on both sides (a partition's stub in a room merged with its
  // neighbour) would vanish from the region's contour, and with it the boundary it marks
  // (seed 30: boundary RMS 0.120 -> 0.177 m).
  cv::Mat1i grown = cv::Mat1i::zeros(sl.size());
  const double growth = opt.face_growth_px;
  if (growth > 0) {
    const cv::Rect roi = Padded(cv::boundingRect(free_mask), 12, sl.size());
    if (roi.area() > 0) {
      const cv::Mat1b nonfree = free_mask(roi) == 0;
      cv::Mat1f gd;
      cv::Mat1i glab;
      cv::distanceTransform(nonfree, gd, glab, cv::DIST_L2, cv::DIST_MASK_5, cv::DIST_LABEL_PIXEL);
      double maxl = 0;
      cv::minMaxLoc(glab, nullptr, &maxl);
      std::vector<int> region_of(size_t(maxl) + 1, 0);
      for (int y = 0; y < roi.height; ++y)
        for (int x = 0; x < roi.width; ++x)
          if (!nonfree(y, x)) region_of[size_t(glab(y, x))] = sl(roi.y + y, roi.x + x);
      for (int y = 0; y < roi.height; ++y)
        for (int x = 0; x < roi.width; ++x)
          if (nonfree(y, x) && gd(y, x) <= growth && fp.inside(roi.y + y, roi.x + x) && !skel(roi.y + y, roi.x + x))
            grown(roi.y + y, roi.x + x) = region_of[size_t(glab(y, x))];
    }
  }
  int dropped = 0, narrow = 0, courtyards = 0, elevators = 0;
  std::vector<int> space_of(size_t(n), -1);
  for (int i = 1; i < n; ++i) {
    const int area = ss(i, cv::CC_STAT_AREA);
    if (area < min_area_px) {
      dropped += area > 0.2 * min_area_px;
      continue;
    }
    const cv::Rect box(ss(i, cv::CC_STAT_LEFT), ss(i, cv::CC_STAT_TOP), ss(i, cv::CC_STAT_WIDTH), ss(i, cv::CC_STAT_HEIGHT));
    const cv::Rect pad = Padded(box, 3, sl.size());
    cv::Mat1b m = sl(pad) == i;
    cv::Mat1b ring;
    cv::dilate(m, ring, cv::Mat(), cv::Point(-1, -1), 2);
    ring &= ~m;
    // A courtyard is enclosed by exterior walls and empty: no labels, signs or routes in it.
    const double ink_inside = double(cv::countNonZero((e.dark(pad) | e.colour(pad)) & m)) +
                              double(cv::countNonZero(raw(pad) & ~m & ~walls(pad)));
    // (Windows drawn in the courtyard's walls make them look thinner: with no ink at all
    // inside, most of the ring being exterior wall is enough.)
    const double thick_share = exterior_share(ring, pad.tl());
    if (area > 20 * min_area_px && ((thick_share > 0.93 && ink_inside < 0.004 * area) ||
                                    (thick_share > 0.8 && ink_inside < 0.0005 * area))) {
      ++courtyards;
      continue;
    }
    cv::Mat1f mdt;
    cv::distanceTransform(m, mdt, cv::DIST_L2, 3);
    double maxv;
    cv::minMaxLoc(mdt, nullptr, &maxv);
    FloorPlanPx::SpacePx sp;
    sp.area_px = area;
    sp.width_px = 2 * maxv;
    // A region no one fits in (narrower than half a metre everywhere) is no space: the strip
    // of paper between the outer wall and a panel's frame printed just below it (real
    // plan-evakuacii: 0.40 m wide along 15 m, and its windows taken for doors into it).
    if (sp.width_px < opt.min_space_width_m * s) {
      ++narrow;
      continue;
    }
    {
      // Nor is a long network of such strips, wider only where they cross or open into a
      // gap: the cores of walls drawn as two lines (a render's hollow walls: the cores,
      // joined at the junctions and the door gaps, were one corridor through every wall).
      // Where the region is thin on average (its area under half a metre times half its
      // perimeter; the ring round it is two pixels wide), its skeleton says: three quarters
      // of it narrower than half a metre, and it runs on for eight times that width.
      const double min_w = opt.min_space_width_m * s;
      if (area < 0.5 * min_w * 0.5 * cv::countNonZero(ring)) {
        cv::Mat1b skel;
        cv::ximgproc::thinning(m, skel, cv::ximgproc::THINNING_ZHANGSUEN);
        std::vector<float> along;
        for (int y = 0; y < skel.rows; ++y)
          for (int x = 0; x < skel.cols; ++x)
            if (skel(y, x)) along.push_back(mdt(y, x));
        if (!along.empty()) {
          const auto q3 = along.begin() + long(0.75 * double(along.size() - 1));
          std::nth_element(along.begin(), q3, along.end());
          const double w75 = 2.0 * *q3;
          if (w75 < min_w && double(along.size()) > 8 * w75) {
            ++narrow;
            continue;
          }
        }
      }
    }
    std::vector<std::vector<cv::Point>> cs;
    std::vector<cv::Vec4i> hier;
    cv::findContours(m | (grown(pad) == i), cs, hier, cv::RETR_CCOMP, cv::CHAIN_APPROX_SIMPLE, pad.tl());
    for (size_t c = 0; c < cs.size(); ++c) {
      if (hier[c][3] >= 0 && cv::contourArea(cs[c]) < min_area_px * 0.5) continue;  // specks
      // Simplified within 1.2 px, or finer where the pixel set's edge of that (the model's
      // outline, PixelSetBoundary) would cross itself: simplified, two parts of a space on
      // either side of a wall a pixel thin come closer than a pixel, their edges cross, and
      // the outline is cut to its largest loop (seed 36: a corridor lost 91 of its 492 m2).
      std::vector<cv::Point> a;
      const bool hole = hier[c][3] >= 0;
      for (double eps : {1.2, 0.5, 0.0}) {
        if (eps > 0) cv::approxPolyDP(cs[c], a, eps, true);
        else a = cs[c];
        if (a.size() < 3) break;
        Ring edge;
        for (const auto& p : PixelSetBoundary(a, hole)) edge.emplace_back(p.x, p.y);
        if (!RingSelfIntersects(edge)) break;
      }
      if (a.size() < 3) continue;
      if (hier[c][3] < 0) sp.rings.insert(sp.rings.begin(), a);
      else sp.rings.push_back(a);
    }
    if (sp.rings.empty()) continue;
    sp.kind = CorridorShaped(sp.area_px, sp.width_px, opt) ? SpaceKind::kCorridor : SpaceKind::kRoom;
    for (const cv::Rect& x : crossed)
      if (sl(x.y + x.height / 2, x.x + x.width / 2) == i && lift_sized_space(sp.area_px, x)) {
        sp.kind = sp.area_px >= 2.5 * s * s ? SpaceKind::kElevator : SpaceKind::kShaft;
        ++elevators;
      }
    for (auto& st : fp.stairs) {
      // (A staircase run into a corridor through a door not closed leaves it its kind.)
      if (sl(st.Centre()) == i && !st.leaked) {
        sp.kind = SpaceKind::kStairs;
        st.space = int(fp.spaces.size());
      }
    }
    space_of[size_t(i)] = int(fp.spaces.size());
    fp.spaces.push_back(std::move(sp));
  }
  if (report && dropped)
    report->Add(Code::kPlanSpaceDropped, Severity::kInfo, "spaces", "",
                std::to_string(dropped) + " regions below " + FormatFixed(opt.min_space_area_m2, 2) + " m2 not taken as spaces");
  if (report && narrow)
    report->Add(Code::kPlanSpaceDropped, Severity::kInfo, "spaces", "",
                std::to_string(narrow) + " regions narrower than " + FormatFixed(opt.min_space_width_m, 2) +
                    " m everywhere not taken as spaces");
  if (report && elevators)
    report->Add(Code::kPlanElevators, Severity::kInfo, "spaces", "",
                std::to_string(elevators) + " box(es) crossed corner to corner taken as elevators or shafts");
  if (report && courtyards)
    report->Add(Code::kPlanCourtyard, Severity::kInfo, "spaces", "", std::to_string(courtyards) + " courtyard(s)");
  if (report && window_courtyards)
    report->Add(Code::kPlanCourtyard, Severity::kInfo, "spaces", "",
                std::to_string(window_courtyards) + " courtyard(s) with windows in their walls");

  // Developer aid (docs/plan.md): INDOORKIT_DEBUG_DIR=DIR writes the stage masks as PNG.
  if (const char* dd = std::getenv("INDOORKIT_DEBUG_DIR")) {
    const std::string d(dd);
    cv::imwrite(d + "/walls.png", walls);
    cv::imwrite(d + "/free.png", free_mask);
    cv::imwrite(d + "/bridges.png", fp.bridges);
    cv::imwrite(d + "/cuts.png", fp.cuts);
    cv::imwrite(d + "/inside.png", fp.inside);
    cv::imwrite(d + "/signs.png", over_walls);
    cv::imwrite(d + "/hair.png", hair);
    cv::imwrite(d + "/dark.png", e.dark);
    cv::imwrite(d + "/gray.png", e.gray);
    cv::imwrite(d + "/colour.png", e.colour);
    cv::imwrite(d + "/raw.png", raw);
    cv::imwrite(d + "/labels.png", label_ink);
    cv::imwrite(d + "/region.png", pr.region);
    cv::imwrite(d + "/balanced.png", e.balanced);
    cv::Mat3b lab(sl.size(), cv::Vec3b(0, 0, 0));
    for (int y = 0; y < sl.rows; ++y)
      for (int x = 0; x < sl.cols; ++x)
        if (sl(y, x) > 0 && space_of[size_t(sl(y, x))] >= 0) {
          const unsigned h = unsigned(space_of[size_t(sl(y, x))] + 1) * 2654435761u;
          lab(y, x) = cv::Vec3b(uchar(h >> 8), uchar(h >> 16), uchar(h >> 24));
        }
    cv::imwrite(d + "/spaces.png", lab);
  }
  // Doors: the bridged gaps between two spaces; exits where a gap to the outside carries an
  // escape route (green) across it.
  {
    cv::Mat1i dl, ds;
    cv::Mat dc;
    // Gaps along the horizontal walls and along the vertical ones, each a thin run.
    cv::Mat1b gaps_h = bridges_h & ~stair_free, gaps_v = bridges_v & ~stair_free;
    if (!neck_rows.empty()) gaps_h |= neck_rows, gaps_v |= neck_cols;  // a neck cut is a door's gap
    cv::morphologyEx(gaps_h, gaps_h, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 1)));
    cv::morphologyEx(gaps_v, gaps_v, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(1, 3)));
    cv::Mat1b gaps = gaps_h | gaps_v;
    const int dn = cv::connectedComponentsWithStats(gaps, dl, ds, dc, 4, CV_32S);
    auto space_at = [&](const cv::Point2d& p) -> int {
      const int x = int(std::lround(p.x)), y = int(std::lround(p.y));
      if (x < 0 || y < 0 || x >= sl.cols || y >= sl.rows) return -2;
      if (!fp.inside(y, x)) return -2;  // outside
      return space_of[size_t(sl(y, x))];
    };
    for (int i = 1; i < dn; ++i) {
      const int w = ds(i, cv::CC_STAT_WIDTH), h = ds(i, cv::CC_STAT_HEIGHT);
      const double th = std::min(w, h);
      // A sign hung over the wall covers part of a gap, or all of it (then there is no
      // door): the door is the part of the gap that is not under a sign.
      const cv::Rect gap_box(ds(i, cv::CC_STAT_LEFT), ds(i, cv::CC_STAT_TOP), w, h);
      const cv::Mat1b gap_all = dl(gap_box) == i;
      const cv::Mat1b open_all = gap_all & ~over_walls(gap_box);
      cv::Mat1b along, along_all;
      const bool horiz = w >= h;
      cv::reduce(open_all, along, horiz ? 0 : 1, cv::REDUCE_MAX);
      cv::reduce(gap_all, along_all, horiz ? 0 : 1, cv::REDUCE_MAX);
      // A sign hung between two doors (a wall stub it hides) leaves a gap over both, one
      // door each side of it.
      if (!horiz) {
        along = along.t();
        along_all = along_all.t();
      }
      RowSpans(along, [&](int, int a0, int a1) {
        const cv::Rect part = horiz ? cv::Rect(a0, 0, a1 - a0, h) : cv::Rect(0, a0, w, a1 - a0);
        const cv::Mat1b open = open_all(part);
        const cv::Point part_at = gap_box.tl() + part.tl();
        // A sign hung beside a door hides the door's far end: the gap runs on beneath it, and
        // what shows (a decimetre at least) may be narrower than a door. Then the door starts
        // where the gap shows and runs under the sign for what the gap holds there, up to a
        // common door's width (0.9 m): its middle lies within a few decimetres of the true one
        // (seeds 1-40: doors matched 1513 -> 1559 of 1951, predicted 1913 -> 1981).
        int hidden_hi = 0, hidden_lo = 0;
        for (int k = a1; k < along_all.cols && along_all(0, k) && !along(0, k); ++k) ++hidden_hi;
        for (int k = a0 - 1; k >= 0 && along_all(0, k) && !along(0, k); --k) ++hidden_lo;
        double len = a1 - a0, mid = -1;
        if (len < 0.55 * s && (hidden_hi > 0) != (hidden_lo > 0) && len >= 0.1 * s) {
          const double full = std::min(len + hidden_hi + hidden_lo, 0.9 * s);
          if (full < 0.55 * s) return;
          mid = hidden_hi > 0 ? a0 + full / 2 : a1 - full / 2;
          len = full;
        }
        const double width_m = len / s;
        if (width_m < 0.55 || width_m > 1.7 || th > 0.7 * s || th > 0.6 * len) return;
        const cv::Moments mo = cv::moments(open, true);
        if (mo.m00 <= 0) return;
        // The part that shows, or for a door running on under a sign: across the wall from
        // the part that shows, along it the door's middle.
        cv::Point2d c(part_at.x + mo.m10 / mo.m00, part_at.y + mo.m01 / mo.m00);
        if (mid >= 0) (horiz ? c.x : c.y) = (horiz ? gap_box.x : gap_box.y) + mid;
        const cv::Point2d n = horiz ? cv::Point2d(0, 1) : cv::Point2d(1, 0);  // across the wall
        int a = -1, b = -1;
        // A door drawn with its leaf and swing arc closes a quarter-circle cell off the room
        // (too small to be a space): look across it, up to a little more than the door's width.
        for (double off = th / 2 + 2; off < th / 2 + std::max(0.4 * s, 1.2 * len) && (a == -1 || b == -1); off += 1) {
          if (a == -1) a = space_at(c + n * off);
          if (b == -1) b = space_at(c - n * off);
        }
        FloorPlanPx::DoorPx d;
        d.centre = c;
        d.width_px = len;
        if (a >= 0 && b >= 0 && a != b) {
          d.space_a = a;
          d.space_b = b;
        } else if ((a >= 0 && b == -2) || (b >= 0 && a == -2)) {
          const cv::Rect area = (cv::Rect(int(c.x - len / 2), int(c.y - len / 2), int(len), int(len))) & cv::Rect(0, 0, sl.cols, sl.rows);
          if (cv::countNonZero(e.colour(area)) < 0.02 * area.area()) return;  // a window
          d.space_a = a >= 0 ? a : b;
          d.exit = true;
        } else {
          return;
        }
        fp.doors.push_back(d);
      });
    }
    // One gap found twice (a bridge split it, or both its wall lines held a gap): doors
    // joining the same two spaces less than 1 m apart are one door, the wider one.
    std::vector<FloorPlanPx::DoorPx> kept;
    std::stable_sort(fp.doors.begin(), fp.doors.end(),
                     [](const FloorPlanPx::DoorPx& x, const FloorPlanPx::DoorPx& y) { return x.width_px > y.width_px; });
    for (const auto& d : fp.doors) {
      bool dup = false;
      for (const auto& k : kept) {
        const bool same = (k.space_a == d.space_a && k.space_b == d.space_b) || (k.space_a == d.space_b && k.space_b == d.space_a);
        if (same && k.exit == d.exit && cv::norm(k.centre - d.centre) < 1.0 * s) dup = true;
      }
      if (!dup) kept.push_back(d);
    }
    int beneath_signs = 0, palest = 0;  // doors inferred (every room has one), for the report
    int exits_beneath_signs = 0, exits_moved_beneath_signs = 0;
    // Every room has a door. A room left with none, whose wall to a corridor a sign hangs over,
    // has it beneath the sign (hung over the door, it hides the whole gap, and the wall filled
    // through it closes the room): there, on the wall between the two, where the sign's
    // middle is (a 1 m sign over a 0.9 m door: its middle within half a metre of the door's
    // about half the time; seeds 1-40: 43 of 85 such doors matched a true one; without it
    // the room has no way in for routing).
    // (The doors each space has so far, kept up as doors are inferred; half a metre, the
    // reach of both rules below across a wall.)
    std::vector<int> doors_of(fp.spaces.size(), 0);
    for (const auto& d : kept) {
      if (d.space_a >= 0) ++doors_of[size_t(d.space_a)];
      if (d.space_b >= 0) ++doors_of[size_t(d.space_b)];
    }
    const int reach = std::max(2, int(std::lround(0.5 * s)));
    // The signs on the plan's box only (the rest of the sheet holds the legend's), labelled
    // once for the rules below.
    const cv::Rect plan = pr.box & cv::Rect(0, 0, sl.cols, sl.rows);
    cv::Mat1i bl, bs;
    cv::Mat bc;
    const int bn = cv::connectedComponentsWithStats(signs(plan), bl, bs, bc, 8, CV_32S);
    // A door inferred beneath a sign: across the wall between a (in space_a) and b (in
    // space_b; outside where -1, an exit), a common door's width wide.
    auto beneath_sign = [&](const cv::Point2d& a, const cv::Point2d& b, int space_a, int space_b) {
      FloorPlanPx::DoorPx d;
      d.centre = 0.5 * (a + b);
      d.width_px = 0.9 * s;
      d.space_a = space_a;
      d.space_b = space_b;
      d.exit = space_b < 0;
      d.confidence = 0.4;
      kept.push_back(d);
      ++doors_of[size_t(space_a)];
    };
    {
      // An exit sign hung over the outer wall hides its exit: the gap is covered and the wall
      // closed beneath it (seeds 41-80: 53 exit signs hang over the outer wall, each over an
      // exit, and 31 of those exits were missed). A green sign (GreenSignCores; on the route
      // line it is one colour blob with the line, and so none of SignBlobs'), 0.4-2.5 of the
      // plan's sign side across, that reaches out of the building, no exit found within its
      // size: the exit is under its part at the wall (within 0.6 of a sign's side of the
      // outside), between the space and the outside nearest that part's middle, into that
      // space. (A sign inside the building, the first-aid one, reaches nowhere out.)
      const double sign_side = PrintedSignSide(bl, bs, plan.tl(), e.hsv, s, 1.0 * s);
      // (Hung over the outer wall, a sign stands out of the plan's box by most of itself.)
      const cv::Rect box = Padded(pr.box, 4 + int(std::lround(1.5 * sign_side)), sl.size());
      cv::Mat1i gl, gs;
      cv::Mat gc;
      const int gn = cv::connectedComponentsWithStats(GreenSignCores(e.hsv, e.colour, box, sign_side), gl, gs, gc, 8, CV_32S);
      for (int k = 1; k < gn; ++k) {
        const cv::Rect r = cv::Rect(gs(k, cv::CC_STAT_LEFT), gs(k, cv::CC_STAT_TOP), gs(k, cv::CC_STAT_WIDTH),
                                    gs(k, cv::CC_STAT_HEIGHT)) + box.tl();
        const double side = std::max(r.width, r.height);
        if (std::min(r.width, r.height) < 0.4 * sign_side || side > 2.5 * sign_side) continue;
        cv::Mat1f to_out;
        cv::distanceTransform(fp.inside(r), to_out, cv::DIST_L2, cv::DIST_MASK_3);
        double sx = 0, sy = 0, at_wall = 0;
        bool out_of_building = false;
        for (int y = 0; y < r.height; ++y)
          for (int x = 0; x < r.width; ++x)
            if (gl(r.y - box.y + y, r.x - box.x + x) == k && to_out(y, x) <= 0.6 * sign_side) {
              sx += x, sy += y, ++at_wall;
              out_of_building = out_of_building || to_out(y, x) == 0;
            }
        if (!out_of_building) continue;
        const cv::Point2d c(r.x + sx / at_wall, r.y + sy / at_wall);
        // An exit the gaps gave within the sign's size but not beneath it (a window beside the
        // corner that the route's arrow passes, seed 60; the part of the gap the sign leaves
        // showing) is the sign's exit: it is moved beneath the sign, on the same space's wall.
        int found = -1;
        double found_at = side + 0.5 * s;  // (the nearest such exit)
        for (size_t i = 0; i < kept.size(); ++i)
          if (kept[i].exit && cv::norm(kept[i].centre - c) < found_at) found = int(i), found_at = cv::norm(kept[i].centre - c);
        const cv::Rect near = Padded(r, reach, sl.size());
        std::pair<double, cv::Point2d> in{1e18, {}}, out{1e18, {}};
        int space = -1;
        for (int y = near.y; y < near.br().y; ++y)
          for (int x = near.x; x < near.br().x; ++x) {
            const double d2 = (x - c.x) * (x - c.x) + (y - c.y) * (y - c.y);
            if (!fp.inside(y, x)) {
              if (d2 < out.first) out = {d2, cv::Point2d(x, y)};
            } else if (sl(y, x) > 0 && space_of[size_t(sl(y, x))] >= 0 && d2 < in.first) {
              in = {d2, cv::Point2d(x, y)};
              space = space_of[size_t(sl(y, x))];
            }
          }
        if (space < 0 || out.first > 1e17 || cv::norm(in.second - out.second) > side + 0.5 * s) continue;
        if (found >= 0) {
          FloorPlanPx::DoorPx& d = kept[size_t(found)];
          if (d.space_a == space && cv::norm(d.centre - 0.5 * (in.second + out.second)) > 0.25 * s) {
            d.centre = 0.5 * (in.second + out.second);
            ++exits_moved_beneath_signs;
          }
          continue;
        }
        beneath_sign(in.second, out.second, space, -1);
        ++exits_beneath_signs;
      }
    }
    {
      for (int k = 1; k < bn; ++k) {
        const cv::Rect r = cv::Rect(bs(k, cv::CC_STAT_LEFT), bs(k, cv::CC_STAT_TOP), bs(k, cv::CC_STAT_WIDTH),
                                    bs(k, cv::CC_STAT_HEIGHT)) + plan.tl();
        if (std::max(r.width, r.height) > 2.0 * s) continue;
        const cv::Rect near = (r - cv::Point(reach, reach) + cv::Size(2 * reach, 2 * reach)) & cv::Rect(0, 0, sl.cols, sl.rows);
        const cv::Point2d c(plan.x + bc.at<double>(k, 0), plan.y + bc.at<double>(k, 1));
        // The nearest pixel of each space round the sign.
        std::map<int, std::pair<double, cv::Point2d>> nearest;
        for (int y = near.y; y < near.br().y; ++y)
          for (int x = near.x; x < near.br().x; ++x) {
            if (sl(y, x) <= 0) continue;
            const int sp = space_of[size_t(sl(y, x))];
            if (sp < 0) continue;
            const double d2 = (x - c.x) * (x - c.x) + (y - c.y) * (y - c.y);
            auto it = nearest.find(sp);
            if (it == nearest.end() || d2 < it->second.first) nearest[sp] = {d2, cv::Point2d(x, y)};
          }
        for (const auto& [room, rn] : nearest) {
          if (fp.spaces[size_t(room)].kind != SpaceKind::kRoom || doors_of[size_t(room)] > 0) continue;
          int corridor = -1;
          double best = 1e18;
          for (const auto& [other, on] : nearest)
            if (fp.spaces[size_t(other)].kind == SpaceKind::kCorridor && on.first < best) {
              best = on.first;
              corridor = other;
            }
          if (corridor < 0) continue;
          const cv::Point2d a = rn.second, b = nearest[corridor].second;
          if (cv::norm(a - b) > 1.0 * s) continue;  // not across one wall
          beneath_sign(a, b, room, corridor);
          ++beneath_signs;
        }
      }
    }
    // A room still without a door: its door is drawn, but no gap shows (at 9-12 px/m a
    // door's leaf drawn closed along the wall, 0.025 m wide, blurs into a wall barely
    // thinner than the rest; seed 16: ten rooms of a wing). It is where the wall between the
    // room and its corridor is palest: along the wall (the pixels of neither within half a
    // metre of both), the darkness summed across it over a door's width, at its least. Then
    // spaces that no exit can be reached from (a group of rooms, a room taken for a corridor
    // for its length, a staircase: all with doors among themselves or none) are joined so to
    // a space beyond the group, a corridor where one is beside them: every space has a way out.
    {
      const int door_px = std::max(3, int(std::lround(0.9 * s)));
      struct Best { double score = 1e18; cv::Point2d centre; int other = -1; };
      // The palest door's place between `room` and a neighbour `allowed` takes.
      auto palest_door = [&](size_t room, const std::function<bool(int)>& allowed) {
        Best best;
        const cv::Rect rb = Padded(cv::boundingRect(fp.spaces[room].rings[0]), reach, sl.size());
        cv::Mat1b in_room(rb.size(), uchar(0));
        std::map<int, cv::Mat1b> others;
        for (int y = 0; y < rb.height; ++y)
          for (int x = 0; x < rb.width; ++x) {
            const int l = sl(rb.y + y, rb.x + x);
            if (l <= 0) continue;
            const int sp = space_of[size_t(l)];
            if (sp == int(room)) {
              in_room(y, x) = 255;
            } else if (sp >= 0 && allowed(sp)) {
              auto it = others.find(sp);
              if (it == others.end()) it = others.emplace(sp, cv::Mat1b(rb.size(), uchar(0))).first;
              it->second(y, x) = 255;
            }
          }
        if (others.empty()) return best;
        cv::Mat1f d_room;
        cv::distanceTransform(~in_room, d_room, cv::DIST_L2, cv::DIST_MASK_3);
        for (const auto& [other, cm] : others) {
          cv::Mat1f d_other;
          cv::distanceTransform(~cm, d_other, cv::DIST_L2, cv::DIST_MASK_3);
          // The wall between the two, and its axis.
          cv::Mat1b wall = (d_room <= reach) & (d_other <= reach) & ~in_room & ~cm;
          const cv::Rect wb = cv::boundingRect(wall);
          if (wb.area() == 0) continue;
          const bool horiz = wb.width >= wb.height;
          const int len = horiz ? wb.width : wb.height;
          if (len < door_px + 2) continue;
          // The darkness across the wall at each place along it (a sign's colour left out).
          std::vector<double> across(size_t(len), 0.0);
          std::vector<int> seen(size_t(len), 0);
          for (int y = wb.y; y < wb.br().y; ++y)
            for (int x = wb.x; x < wb.br().x; ++x) {
              if (!wall(y, x) || e.colour(rb.y + y, rb.x + x)) continue;
              const size_t k = size_t(horiz ? x - wb.x : y - wb.y);
              across[k] += 1.0 - e.gray(rb.y + y, rb.x + x) / 255.0;
              ++seen[k];
            }
          // Over a door's width, the least ink; places with no wall seen (a sign) are no door.
          for (int k0 = 0; k0 + door_px <= len; ++k0) {
            double sum = 0;
            bool blind = false;
            for (int k = k0; k < k0 + door_px; ++k) sum += across[size_t(k)], blind = blind || seen[size_t(k)] == 0;
            if (blind || sum >= best.score) continue;
            // The door's middle, on the wall's line (where the wall pixels lie across it).
            const int km = k0 + door_px / 2;
            double at = 0;
            int n_at = 0;
            for (int t = 0; t < (horiz ? wb.height : wb.width); ++t) {
              const int x = horiz ? wb.x + km : wb.x + t, y = horiz ? wb.y + t : wb.y + km;
              if (wall(y, x)) at += t, ++n_at;
            }
            if (n_at == 0) continue;
            const double mid = at / n_at;
            best.score = sum;
            best.other = other;
            best.centre = horiz ? cv::Point2d(rb.x + wb.x + km, rb.y + wb.y + mid) : cv::Point2d(rb.x + wb.x + mid, rb.y + wb.y + km);
          }
        }
        return best;
      };
      auto add_door = [&](size_t room, const Best& best) {
        FloorPlanPx::DoorPx d;
        d.centre = best.centre;
        d.width_px = 0.9 * s;
        d.space_a = int(room);
        d.space_b = best.other;
        d.confidence = 0.2;
        kept.push_back(d);
        ++doors_of[room];
        ++doors_of[size_t(best.other)];
        ++palest;
      };
      auto is_corridor = [&](int sp) { return fp.spaces[size_t(sp)].kind == SpaceKind::kCorridor; };
      for (size_t room = 0; room < fp.spaces.size(); ++room) {
        if (fp.spaces[room].kind != SpaceKind::kRoom || doors_of[room] > 0) continue;
        const Best best = palest_door(room, is_corridor);
        if (best.other >= 0) add_door(room, best);
      }
      // The groups of spaces the doors join; those without an exit are joined to a space
      // beyond them, a door a group, the palest of the group's walls to its neighbours (to a
      // corridor where one is beside the group). Not on a plan whose exits were all missed
      // (no group has one: the building is not to be joined to itself).
      std::vector<int> group(fp.spaces.size());
      for (size_t k = 0; k < group.size(); ++k) group[k] = int(k);
      std::function<int(int)> root = [&](int k) { return group[size_t(k)] == k ? k : group[size_t(k)] = root(group[size_t(k)]); };
      for (const auto& d : kept)
        if (d.space_a >= 0 && d.space_b >= 0) group[size_t(root(d.space_a))] = root(d.space_b);
      std::vector<char> out(fp.spaces.size(), 0);
      for (const auto& d : kept)
        if (d.exit && d.space_a >= 0) out[size_t(root(d.space_a))] = 1;
      const bool any_exit = std::find(out.begin(), out.end(), 1) != out.end();
      // (A group that found no door finds none again until a group joins it.)
      std::vector<char> stuck(fp.spaces.size(), 0);
      for (int pass = 0; pass < 8 && any_exit; ++pass) {
        bool added = false;
        for (size_t g = 0; g < fp.spaces.size(); ++g) {
          if (root(int(g)) != int(g) || out[g] || stuck[g]) continue;
          Best best;
          size_t from = 0;
          for (int corridor_only = 1; corridor_only >= 0 && best.other < 0; --corridor_only)
            for (size_t room = 0; room < fp.spaces.size(); ++room) {
              if (root(int(room)) != int(g)) continue;
              const Best b = palest_door(room, [&](int sp) { return root(sp) != int(g) && (!corridor_only || is_corridor(sp)); });
              if (b.other >= 0 && b.score < best.score) best = b, from = room;
            }
          if (best.other < 0) {
            stuck[g] = 1;
            continue;
          }
          add_door(from, best);
          const int other = root(best.other);
          group[g] = other;
          stuck[size_t(other)] = 0;
          out[size_t(other)] = out[size_t(other)] || out[g];
          added = true;
        }
        if (!added) break;
      }
    }
    if (report && beneath_signs + palest + exits_beneath_signs > 0)
      report->Add(Code::kPlanDoorsInferred, Severity::kInfo, "doors", "",
                  std::to_string(beneath_signs + palest + exits_beneath_signs) + " door(s) inferred where none showed: " +
                      std::to_string(exits_beneath_signs) + " exit(s) beneath an exit sign on the outer wall (confidence 0.4), " +
                      std::to_string(beneath_signs) + " of rooms beneath a sign on their wall to a corridor (0.4), " +
                      std::to_string(palest) + " where the wall to a corridor (or beyond spaces no exit is reached from) is palest (0.2)");
    if (report && exits_moved_beneath_signs > 0)
      report->Add(Code::kPlanExitsMoved, Severity::kInfo, "doors", "",
                  std::to_string(exits_moved_beneath_signs) +
                      " exit(s) found beside an exit sign hung over the outer wall moved beneath it");
    std::sort(kept.begin(), kept.end(), [](const FloorPlanPx::DoorPx& x, const FloorPlanPx::DoorPx& y) {
      return std::make_pair(x.centre.y, x.centre.x) < std::make_pair(y.centre.y, y.centre.x);
    });
    fp.doors = std::move(kept);
  }

  // You are here (found above, before the bridging).
  if (marker.found) {
    fp.you_are_here = true;
    fp.you_are_here_px = marker.centre;
  } else if (report) {
    report->Add(Code::kPlanNoYouAreHere, Severity::kInfo, "symbols", "", "no you-are-here marker found");
  }
  return fp;
}

}  // namespace indoorkit::plans

namespace indoorkit::plans {

// Escape routes: the green strokes inside the building. Signs (filled squares) and the cores
// of arrowheads are wider than a route line and are opened away; what remains is thinned
// to a one-pixel skeleton and traced into polylines.
std::vector<EscapeRoutePx> ExtractEscapeRoutes(const Enhanced& e, const FloorPlanPx& fp, double px_per_m) {
  std::vector<EscapeRoutePx> out;
  if (e.hsv.empty() || fp.inside.empty() || px_per_m <= 0) return out;
  cv::Mat1b green;
  cv::inRange(e.hsv, cv::Scalar(kGreenHueStart, 90, 60), cv::Scalar(kGreenHueEnd, 255, 255), green);
  green &= e.colour;
  cv::Mat1b inside;
  cv::dilate(fp.inside, inside, cv::Mat(), cv::Point(-1, -1), 2);
  green &= inside;
  // Wider than 0.45 m: a sign or an arrowhead's core, not a route line.
  const int wide = std::max(3, static_cast<int>(0.45 * px_per_m)) | 1;
  cv::Mat1b blobs;
  cv::morphologyEx(green, blobs, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(wide, wide)));
  cv::dilate(blobs, blobs, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(5, 5)));
  green &= ~blobs;
  cv::morphologyEx(green, green, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(5, 5)));
  // Thin only where there is green, at half resolution when lines are wide enough (Zhang-
  // Suen on a full 12 MP sheet costs a few hundred milliseconds).
  cv::Mat1b skel = cv::Mat1b::zeros(green.size());
  const cv::Rect roi = cv::boundingRect(green);
  if (roi.area() > 0) {
    const int f = px_per_m > 30 ? 2 : 1;
    cv::Mat1b part, thin;
    cv::resize(green(roi), part, cv::Size(), 1.0 / f, 1.0 / f, cv::INTER_AREA);
    cv::threshold(part, part, 100, 255, cv::THRESH_BINARY);
    cv::ximgproc::thinning(part, thin, cv::ximgproc::THINNING_ZHANGSUEN);
    std::vector<cv::Point> on;
    cv::findNonZero(thin, on);
    for (const auto& p : on) {
      const cv::Point q(roi.x + p.x * f, roi.y + p.y * f);
      if (q.x < skel.cols && q.y < skel.rows) skel(q) = 255;
    }
    if (f > 1) {
      // Rejoin the pixels spread apart by the upscaling, then thin again (cheap: sparse).
      cv::dilate(skel(roi), skel(roi), cv::getStructuringElement(cv::MORPH_RECT, cv::Size(f + 1, f + 1)));
      cv::Mat1b rethin;
      cv::ximgproc::thinning(skel(roi), rethin, cv::ximgproc::THINNING_ZHANGSUEN);
      rethin.copyTo(skel(roi));
    }
  }
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(skel, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  std::sort(contours.begin(), contours.end(), [](const auto& a, const auto& b) {
    return std::make_pair(a[0].y, a[0].x) < std::make_pair(b[0].y, b[0].x);
  });
  for (const auto& c : contours) {
    // The contour of a one-pixel line runs along it and back: keep the first half, from
    // one end to the point farthest along the contour from it.
    if (c.size() < 2 || cv::arcLength(c, false) / 2 < 1.0 * px_per_m) continue;
    std::vector<cv::Point> half(c.begin(), c.begin() + static_cast<long>(c.size() / 2 + 1));
    std::vector<cv::Point> simple;
    cv::approxPolyDP(half, simple, std::max(1.5, 0.1 * px_per_m), false);
    EscapeRoutePx r;
    for (const auto& p : simple) r.line.emplace_back(p.x, p.y);
    if (r.line.size() >= 2) out.push_back(std::move(r));
  }
  // Arrowheads give the direction: a wide blob at the end of a line points from the line
  // to its own centre. Each becomes a short directed segment; blobs away from every line
  // are signs.
  std::vector<cv::Point> skel_px;
  cv::findNonZero(skel, skel_px);
  cv::Mat1i labels;
  cv::Mat stats, centroids;
  const int n = cv::connectedComponentsWithStats(blobs, labels, stats, centroids, 8);
  const double reach = 0.6 * px_per_m, min_area = 0.04 * px_per_m * px_per_m, max_area = 1.0 * px_per_m * px_per_m;
  for (int i = 1; i < n; ++i) {
    const double area = stats.at<int>(i, cv::CC_STAT_AREA);
    if (area < min_area || area > max_area) continue;
    const cv::Point2d c(centroids.at<double>(i, 0), centroids.at<double>(i, 1));
    double best = reach;
    cv::Point2d q;
    bool found = false;
    for (const auto& p : skel_px) {
      const double d = std::hypot(p.x - c.x, p.y - c.y);
      if (d < best) best = d, q = cv::Point2d(p.x, p.y), found = true;
    }
    if (!found || best < 0.05 * px_per_m) continue;
    out.push_back({{q, c}, true});
  }
  return out;
}

}  // namespace indoorkit::plans
