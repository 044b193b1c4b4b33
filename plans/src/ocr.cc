// Stage 4b: room labels read with Tesseract (room numbers go to the spaces they lie in).
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cctype>

#include "stages.h"
#include "text_reader.h"

namespace indoorkit::plans {

namespace {

// "2.041", "E17", "A-103", "B-12a": letters, digits, one separator; at least one digit.
bool LooksLikeRoomNumber(const std::string& s) {
  if (s.size() < 2 || s.size() > 8) return false;
  int digits = 0;
  for (char c : s) {
    if (std::isdigit(static_cast<unsigned char>(c))) ++digits;
    else if (!std::isalpha(static_cast<unsigned char>(c)) && c != '.' && c != '-') return false;
  }
  return digits >= 1 && s.front() != '.' && s.front() != '-' && s.back() != '.' && s.back() != '-';
}

}  // namespace

std::vector<std::string> ReadRoomNumbers(const Enhanced& e, const PlanRegion& pr, const FloorPlanPx& fp,
                                         double px_per_m, Report* report) {
  std::vector<std::string> refs(fp.spaces.size());
  TextLineReader reader("0123456789.-ABCDEFGHIJKLMNOPQRSTUVWXYZ");
  int too_small = 0;
  bool warned = false;
  // Solid ink: the faint-line response would blur glyphs into taller blobs.
  const cv::Mat1b glyphs_all = e.dark & ~e.faint & fp.inside & ~fp.walls & ~fp.bridges;
  int read = 0;
  for (size_t i = 0; i < fp.spaces.size(); ++i) {
    const auto& sp = fp.spaces[i];
    if (sp.kind != SpaceKind::kRoom) continue;
    const cv::Rect box = cv::boundingRect(sp.rings[0]) & cv::Rect(0, 0, glyphs_all.cols, glyphs_all.rows);
    if (box.area() <= 0) continue;
    cv::Mat1b mask = cv::Mat1b::zeros(box.size());
    cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{sp.rings[0]}, 255, cv::LINE_8, 0, -box.tl());
    cv::erode(mask, mask, cv::Mat(), cv::Point(-1, -1), 2);
    cv::Mat1b g = glyphs_all(box) & mask;
    if (cv::countNonZero(g) < 10) continue;
    // Words: glyphs joined horizontally; the tallest word is the number (set in bold, larger).
    cv::Mat1b words;
    // Glyph gaps scale with the glyphs: join by a fraction of the tallest glyph.
    int tallest = 0;
    {
      cv::Mat1i gl, gs;
      cv::Mat gc;
      const int gn = cv::connectedComponentsWithStats(g, gl, gs, gc, 8, CV_32S);
      for (int k = 1; k < gn; ++k)
        tallest = std::max(tallest, gs(k, cv::CC_STAT_HEIGHT));
    }
    const int join = std::max(2, int(0.45 * tallest));
    (void)px_per_m;
    cv::dilate(g, words, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * join + 1, 1)));
    std::vector<std::vector<cv::Point>> cs;
    cv::findContours(words, cs, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    cv::Rect best;
    for (const auto& c : cs) {
      const cv::Rect r = cv::boundingRect(c);
      if (r.height < 6 || r.width < r.height) continue;
      if (r.height > best.height || (r.height == best.height && r.width > best.width)) best = r;
    }
    if (best.area() == 0) continue;
    // Below ~12 px the glyphs are not legible to Tesseract (nor to people): not read, counted.
    if (best.height < 12) {
      ++too_small;
      continue;
    }
    if (!reader.Start()) {
      if (report && !warned)
        report->Add(Code::kPlanOcrUnavailable, Severity::kWarning, "ocr", "",
                    "Tesseract English data not found: room numbers not read");
      warned = true;
      break;
    }
    const cv::Rect word = best + box.tl() - cv::Point(3, 3) + cv::Size(6, 6);
    std::string t = reader.Read(e.gray, word, 48.0);
    t.erase(std::remove_if(t.begin(), t.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)); }), t.end());
    if (LooksLikeRoomNumber(t)) {
      refs[i] = t;
      ++read;
    }
  }
  if (report)
    report->Add(Code::kPlanOcrRead, Severity::kInfo, "ocr", "",
                std::to_string(read) + " room numbers read" +
                    (too_small ? "; " + std::to_string(too_small) + " labels too small to read (< 12 px)" : ""));
  return refs;
}

}  // namespace indoorkit::plans
