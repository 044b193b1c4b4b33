// A scale cue from the sheet: a graphic scale bar ("0 ... 10 m") beside the plan. The bar is a
// long thin ink structure outside the drawing; its numbers are read with Tesseract.
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <sstream>

#include "stages.h"
#include "text_reader.h"

namespace indoorkit::plans {

double FindScaleBar(const Enhanced& e, const PlanRegion& pr, Report* report) {
  cv::Mat1b outside;
  cv::dilate(pr.region, outside, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(15, 15)));
  // Solid dark ink only: the faint-line response would join the bar to its ticks and labels.
  cv::Mat1b ink = (e.gray < 0.6 * 255) & ~e.colour & ~outside;
  cv::Mat1i l, st;
  cv::Mat c;
  const int n = cv::connectedComponentsWithStats(ink, l, st, c, 8, CV_32S);
  struct Bar {
    cv::Rect box;
  };
  std::vector<Bar> bars;
  for (int i = 1; i < n; ++i) {
    const cv::Rect b(st(i, cv::CC_STAT_LEFT), st(i, cv::CC_STAT_TOP), st(i, cv::CC_STAT_WIDTH), st(i, cv::CC_STAT_HEIGHT));
    if (b.width < 0.03 * e.dark.cols || b.height < 4 || b.height * 8 > b.width) continue;
    if (double(st(i, cv::CC_STAT_AREA)) < 0.3 * b.area()) continue;  // a bar, not a line
    bars.push_back({b});
  }
  if (bars.empty()) return 0;
  // Reading costs tens of milliseconds a strip: the eight most bar-like (longest for their
  // height) are read.
  std::stable_sort(bars.begin(), bars.end(), [](const Bar& a, const Bar& b) {
    return double(a.box.width) / a.box.height > double(b.box.width) / b.box.height;
  });
  if (bars.size() > 8) bars.resize(8);
  TextLineReader reader("0123456789m ");
  if (!reader.Start()) return 0;
  double best = 0;
  for (const auto& bar : bars) {
    // The labels: a strip above the bar, from a little left of it to a little beyond.
    const int h = std::max(20, bar.box.height * 4);
    const cv::Rect strip = cv::Rect(bar.box.x - h, bar.box.y - h, bar.box.width + 3 * h, h) & cv::Rect(0, 0, e.gray.cols, e.gray.rows);
    if (strip.area() <= 0) continue;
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
      const cv::Rect t = cv::boundingRect(e.gray(r) < 0.6 * 255);
      if (t.area() <= 0) return r;
      return (t + r.tl() - cv::Point(4, 4) + cv::Size(8, 8)) & cv::Rect(0, 0, e.gray.cols, e.gray.rows);
    };
    double metres = metres_in(reader.Read(e.gray, strip, 60.0));
    if (metres <= 0) {
      // A single-line read of "0      10 m" can lose the far label in the white space: read
      // the strip over the bar's far end on its own.
      const cv::Rect end = cv::Rect(bar.box.br().x - 2 * h, bar.box.y - h, 4 * h, h) & cv::Rect(0, 0, e.gray.cols, e.gray.rows);
      if (end.area() > 0) metres = metres_in(reader.Read(e.gray, Tight(end), 44.0));
    }
    if (metres >= 1 && metres <= 200) {
      best = bar.box.width / metres;
      if (report) {
        std::ostringstream os;
        os << "scale bar of " << metres << " m, " << bar.box.width << " px: " << best << " px/m";
        report->Add(Code::kPlanScaleBar, Severity::kInfo, "scale", "", os.str());
      }
      break;
    }
  }
  return best;
}

}  // namespace indoorkit::plans
