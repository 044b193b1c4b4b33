// Stage 4b: room labels read with Tesseract (room numbers go to the spaces they lie in).
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cctype>
#include <thread>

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
                                         double px_per_m, int min_label_px, Report* report) {
  std::vector<std::string> refs(fp.spaces.size());
  static const char* const kRoomNumberAlphabet = "0123456789.-ABCDEFGHIJKLMNOPQRSTUVWXYZ";
  TextLineReader reader(kRoomNumberAlphabet);
  int too_small = 0;
  bool warned = false;
  // Solid ink: the faint-line response would blur glyphs into taller blobs.
  const cv::Mat1b glyphs_all = e.dark & ~e.faint & fp.inside & ~fp.walls & ~fp.bridges;
  int read = 0;
  std::vector<size_t> words_of;      // the space of each word read
  std::vector<cv::Rect> word_boxes;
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
    cv::Rect best;
    for (const cv::Rect& r : JoinedWords(g, join)) {
      if (r.height < 6 || r.width < r.height) continue;
      if (r.height > best.height || (r.height == best.height && r.width > best.width)) best = r;
    }
    if (best.area() == 0) continue;
    // Below ~12 px Tesseract reads few labels right, at ~12 ms a label: not read by default
    // (min_label_px), counted.
    if (best.height < min_label_px) {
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
    words_of.push_back(i);
    word_boxes.push_back(best + box.tl() - cv::Point(3, 3) + cv::Size(6, 6));
  }
  // All labels in one pass per engine (one call per label cost ~18 ms each), the labels dealt
  // alternately to two engines running side by side (the second starts in its own thread).
  // The deal is fixed, so the texts are the same from run to run.
  std::vector<std::string> texts(word_boxes.size());
  if (!word_boxes.empty() && reader.Start()) {
    std::vector<cv::Rect> dealt[2];
    for (size_t k = 0; k < word_boxes.size(); ++k) dealt[k % 2].push_back(word_boxes[k]);
    std::vector<std::string> got[2];  // got[1] stays empty when the second engine does not start
    std::thread other;
    if (dealt[1].size() >= 4)
      other = std::thread([&] {
        TextLineReader second(kRoomNumberAlphabet);
        if (second.Start()) got[1] = second.ReadLines(e.gray, dealt[1], 48.0);
      });
    got[0] = reader.ReadLines(e.gray, dealt[0], 48.0);
    if (other.joinable()) other.join();
    if (got[1].size() != dealt[1].size()) got[1] = reader.ReadLines(e.gray, dealt[1], 48.0);
    for (size_t k = 0; k < word_boxes.size(); ++k) texts[k] = got[k % 2][k / 2];
  }
  for (size_t k = 0; k < texts.size(); ++k) {
    std::string t = texts[k];
    t.erase(std::remove_if(t.begin(), t.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)); }), t.end());
    if (LooksLikeRoomNumber(t)) {
      refs[words_of[k]] = t;
      ++read;
    }
  }
  if (report)
    report->Add(Code::kPlanOcrRead, Severity::kInfo, "ocr", "",
                std::to_string(read) + " room numbers read" +
                    (too_small ? "; " + std::to_string(too_small) + " labels too small to read (< " + std::to_string(min_label_px) + " px)" : ""));
  return refs;
}

}  // namespace indoorkit::plans
