// A scale cue from the sheet: a graphic scale bar ("0 ... 10 m") beside the plan. The bar is a
// long thin ink structure outside the drawing; its numbers are read with Tesseract.
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <sstream>
#include <tuple>

#include "indoorkit/navmodel/io.h"
#include "stages.h"
#include "text_reader.h"

#include <memory>

namespace indoorkit::plans {

namespace {

// The bar's length from edge to edge where its grey crosses halfway between the paper beside
// its ends and its ink, on the rows of its middle: the ink mask's box reaches past a blurred
// edge (the generated bars measured 1.9 % long, 39 of 40 of them long). The box's width where
// that is not found, or is far off it.
double EdgeToEdge(const cv::Mat1b& gray, const cv::Rect& box) {
  std::vector<double> widths;
  const int pad = 6;
  if (box.x - pad < 0 || box.br().x + pad > gray.cols) return box.width;
  for (int y = box.y + box.height / 5; y < box.br().y - box.height / 5; ++y) {
    const uchar* g = gray.ptr<uchar>(y);
    const double paper = 0.5 * (std::max(g[box.x - pad], g[box.x - pad + 1]) + std::max(g[box.br().x + pad - 1], g[box.br().x + pad - 2]));
    const double ink = *std::min_element(g + box.x, g + box.br().x);
    if (paper - ink < 40) continue;
    const double half = 0.5 * (paper + ink);
    double left = -1, right = -1;
    for (int x = box.x - pad + 1; x < box.x + pad && left < 0; ++x)
      if (g[x] <= half) left = x - (half - g[x]) / std::max(1.0, double(g[x - 1]) - g[x]);
    for (int x = box.br().x + pad - 2; x > box.br().x - 1 - pad && right < 0; --x)
      if (g[x] <= half) right = x + (half - g[x]) / std::max(1.0, double(g[x + 1]) - g[x]);
    if (left >= 0 && right > left) widths.push_back(right - left);
  }
  if (widths.size() < 3) return box.width;
  // The rows must agree: their middle half within 2 px. The box may reach a few pixels past
  // the ink (followed along a blurred outline: seven on a 158 px bar), never far short of it.
  std::sort(widths.begin(), widths.end());
  const double w = widths[widths.size() / 2];
  const double spread = widths[3 * widths.size() / 4] - widths[widths.size() / 4];
  return spread <= 2 && w <= box.width + 3 && w >= 0.85 * box.width ? w : box.width;
}

}  // namespace

ScaleBar FindScaleBar(const Enhanced& e, const PlanRegion& pr, Report* report, TextLineReader* started) {
  ScaleBar result;
  cv::Mat1b outside;
  cv::dilate(pr.region, outside, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(15, 15)));
  // Solid dark ink only: the faint-line response would join the bar to its ticks and labels.
  // A bar drawn within a metre or so of the building is taken into the plan region (closed
  // over such gaps): there it must stand on its own (below).
  cv::Mat1b ink = (e.gray < 0.6 * 255) & ~e.colour;
  cv::Mat1i l, st;
  cv::Mat c;
  const int n = cv::connectedComponentsWithStats(ink, l, st, c, 8, CV_32S);
  const cv::Mat1b& any = e.dark;
  struct Bar {
    cv::Rect box;
    bool followed = false;   // measured along its outline
    bool in_region = false;  // inside the plan region
  };
  // Inside the region a bar must stand alone: on its rows, half its length beyond either end,
  // no ink but glyphs (a wall piece between two windows has its neighbours there; a bar only
  // its "10 m" when that is written beside it), and nothing joins it to other ink around it.
  auto stands_alone = [&](const cv::Rect& b) {
    const cv::Rect frame = cv::Rect(b.x - b.width / 2, b.y - 2 * b.height, 2 * b.width, 5 * b.height) &
                           cv::Rect(0, 0, any.cols, any.rows);
    cv::Mat1i l2, st2;
    cv::Mat c2;
    const int n2 = cv::connectedComponentsWithStats(any(frame), l2, st2, c2, 8, CV_32S);
    const cv::Rect inner = b - frame.tl();
    for (int i = 1; i < n2; ++i) {
      const cv::Rect cb(st2(i, cv::CC_STAT_LEFT), st2(i, cv::CC_STAT_TOP), st2(i, cv::CC_STAT_WIDTH), st2(i, cv::CC_STAT_HEIGHT));
      const bool on_bar = (cb & inner).area() > 0;
      const bool on_rows = cb.y < inner.br().y && cb.br().y > inner.y;
      if (on_bar) {
        // The bar's own component: ticks and an outline, no more.
        if (cb.x < inner.x - 3 || cb.br().x > inner.br().x + 3 || cb.height > 3 * inner.height) return false;
      } else if (on_rows && std::max(cb.width, cb.height) > 3 * inner.height) {
        return false;
      }
    }
    return true;
  };
  // A bar of alternating filled and open segments is solid ink only where filled; it goes on
  // as far as its outline does (ink, faint too, along both its top and its bottom row).
  auto extend = [&](const cv::Rect& b) {
    auto outline_at = [&](int x) {
      if (x < 0 || x >= any.cols) return false;
      bool top = false, bottom = false;
      // The open segment's outline may sit a pixel or two inside the filled segment's edges
      // (a stroke drawn centred on the outline of the same rectangle).
      for (int dy = -2; dy <= 3; ++dy) {
        const int yt = b.y + dy, yb = b.y + b.height - 1 - dy;
        top = top || (yt >= 0 && yt < any.rows && any(yt, x));
        bottom = bottom || (yb >= 0 && yb < any.rows && any(yb, x));
      }
      return top && bottom;
    };
    int x1 = b.br().x, x0 = b.x - 1;
    while (x1 - b.br().x < 3 * b.width && outline_at(x1)) ++x1;
    while (b.x - x0 < 3 * b.width && outline_at(x0)) --x0;
    return cv::Rect(x0 + 1, b.y, x1 - x0 - 1, b.height);
  };
  std::vector<Bar> bars;
  for (int i = 1; i < n; ++i) {
    const cv::Rect b0(st(i, cv::CC_STAT_LEFT), st(i, cv::CC_STAT_TOP), st(i, cv::CC_STAT_WIDTH), st(i, cv::CC_STAT_HEIGHT));
    if (b0.width < 0.012 * e.dark.cols || b0.height < 4 || b0.height * 3 > b0.width) continue;
    if (double(st(i, cv::CC_STAT_AREA)) < 0.3 * b0.area()) continue;  // a bar, not a line
    // A filled part is followed along its outline (a bar of a filled and an open half is
    // measured to its end, however long the filled half is).
    const cv::Rect b = extend(b0);
    if (b.width < 0.03 * e.dark.cols || b.height * 6 > b.width) continue;
    // A graphic scale is a short part of the sheet's width; ink across a third of it is a
    // frame, a title rule or a wall (and reading its strip, thousands of pixels long scaled
    // to glyph height, took seconds).
    if (b.width > e.dark.cols / 3) continue;
    const bool in_region = cv::countNonZero(outside(b)) > 0;
    if (in_region && !stands_alone(b)) continue;
    bars.push_back({b, b.width > 1.3 * b0.width, in_region});
  }
  // One bar found twice (its filled segments are components of their own).
  std::sort(bars.begin(), bars.end(), [](const Bar& a, const Bar& b) {
    return std::make_tuple(a.box.x, a.box.y, a.box.width) < std::make_tuple(b.box.x, b.box.y, b.box.width);
  });
  bars.erase(std::unique(bars.begin(), bars.end(), [](const Bar& a, const Bar& b) { return a.box == b.box; }), bars.end());
  if (bars.empty()) return result;
  // Reading costs tens of milliseconds a strip: the eight most bar-like (longest for their
  // height) are read, those clear of the plan first, solid bars before those measured along
  // their outline.
  std::stable_sort(bars.begin(), bars.end(), [](const Bar& a, const Bar& b) {
    if (a.in_region != b.in_region) return !a.in_region;
    if (a.followed != b.followed) return !a.followed;
    return double(a.box.width) / a.box.height > double(b.box.width) / b.box.height;
  });
  if (bars.size() > 8) bars.resize(8);
  static const char* const kScaleAlphabet = "0123456789m ";
  std::unique_ptr<TextLineReader> own;
  TextLineReader& reader = GivenOrOwn(started, &own, kScaleAlphabet);
  if (!reader.Start()) return result;
  // The largest number followed by "m" is the bar's length.
  auto metres_in = [](const std::string& t) {
    double metres = 0;
    for (size_t k = 0; k < t.size(); ++k) {
      if (!std::isdigit(static_cast<unsigned char>(t[k]))) continue;
      size_t j = k;
      while (j < t.size() && std::isdigit(static_cast<unsigned char>(t[j]))) ++j;
      size_t m = j;
      while (m < t.size() && t[m] == ' ') ++m;
      if (m < t.size() && t[m] == 'm') metres = std::max(metres, std::atof(t.substr(k, j - k).c_str()));
      k = j;
    }
    return metres;
  };
  // Tesseract wants glyphs some 30 px high: the strip is cut down to its ink first.
  auto Tight = [&](const cv::Rect& r) {
    const cv::Rect t = cv::boundingRect(e.dark(r));
    if (t.area() <= 0) return r;
    return (t + r.tl() - cv::Point(4, 4) + cv::Size(8, 8)) & cv::Rect(0, 0, e.gray.cols, e.gray.rows);
  };
  for (const auto& bar : bars) {
    // The labels: a strip above the bar, from a little left of it to a little beyond.
    const int h = std::max(20, bar.box.height * 4);
    const cv::Rect strip = cv::Rect(bar.box.x - h, bar.box.y - h, bar.box.width + 3 * h, h) & cv::Rect(0, 0, e.gray.cols, e.gray.rows);
    if (strip.area() <= 0) continue;
    // The strip cut down to its ink first: glyphs of 10-15 px read in the loose strip came
    // out as "1 2 mm" for "0 10 m" (a bar five times too long), never so when cut down.
    double metres = metres_in(reader.Read(e.gray, Tight(strip), 48.0));
    if (metres <= 0) metres = metres_in(reader.Read(e.gray, strip, 60.0));
    if (metres <= 0) {
      // A single-line read of "0      10 m" can lose the far label in the white space: read
      // the strip over the bar's far end on its own.
      const cv::Rect end = cv::Rect(bar.box.br().x - 2 * h, bar.box.y - h, 4 * h, h) & cv::Rect(0, 0, e.gray.cols, e.gray.rows);
      if (end.area() > 0) metres = metres_in(reader.Read(e.gray, Tight(end), 44.0));
    }
    if (metres >= 1 && metres <= 200) {
      const double length_px = EdgeToEdge(e.gray, bar.box);
      result.px_per_m = length_px / metres;
      result.box = strip | bar.box;
      result.in_region = bar.in_region;
      if (report) {
        std::ostringstream os;
        os << "scale bar of " << metres << " m, " << FormatFixed(length_px, 1) << " px: " << result.px_per_m << " px/m";
        if (bar.in_region) os << " (drawn against the plan: taken out of its region)";
        report->Add(Code::kPlanScaleBar, Severity::kInfo, "scale", "", os.str());
      }
      break;
    }
  }
  return result;
}

PlanRegion FindPlanRegionWithout(const Enhanced& e, const ScaleBar& bar, const ExtractOptions& opt) {
  Enhanced without = e;  // shares all but the ink
  without.dark = e.dark.clone();
  without.dark(bar.box & cv::Rect(0, 0, e.dark.cols, e.dark.rows)).setTo(0);
  return FindPlanRegion(without, opt);
}

}  // namespace indoorkit::plans
