#include "text_reader.h"

#include <tesseract/baseapi.h>
#include <tesseract/resultiterator.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <mutex>
#include <string>
#include <vector>

namespace indoorkit::plans {

namespace {
// Tesseract's start-up sets process-wide parameters: one start-up at a time. Started engines
// are independent (Tesseract 4 and later) and may run side by side.
std::mutex& StartMutex() {
  static std::mutex mu;
  return mu;
}

// The box of `gray` scaled so that it is about `target_height_px` high (at most 6x, never
// down); empty when the box lies off the image.
cv::Mat1b ScaledCrop(const cv::Mat1b& gray, const cv::Rect& box, double target_height_px) {
  const cv::Rect r = box & cv::Rect(0, 0, gray.cols, gray.rows);
  cv::Mat1b crop;
  if (r.area() <= 0) return crop;
  const double f = std::clamp(target_height_px / r.height, 1.0, 6.0);
  cv::resize(gray(r), crop, cv::Size(), f, f, cv::INTER_CUBIC);
  return crop;
}

// Tesseract's text of one line, its line breaks and tabs taken out.
std::string WithoutLineBreaks(std::unique_ptr<char[]> text) {
  std::string t = text ? text.get() : "";
  t.erase(std::remove_if(t.begin(), t.end(), [](char c) { return c == '\n' || c == '\r' || c == '\t'; }), t.end());
  return t;
}
}  // namespace

TextLineReader::TextLineReader(std::string whitelist) : whitelist_(std::move(whitelist)) {}

TextLineReader::~TextLineReader() {
  if (started_) api_->End();
}

bool TextLineReader::Start() {
  if (started_ || failed_) return started_;
  const std::lock_guard<std::mutex> lock(StartMutex());
  // Single-threaded LSTM: results do not depend on timing.
  ::setenv("OMP_THREAD_LIMIT", "1", 0);
  api_ = std::make_unique<tesseract::TessBaseAPI>();
  // Room numbers and scale labels are no English words: without the dictionaries the engine
  // neither loads them nor searches them for every line.
  std::vector<std::string> names = {"load_system_dawg", "load_freq_dawg"}, values = {"0", "0"};
  if (api_->Init(nullptr, "eng", tesseract::OEM_LSTM_ONLY, nullptr, 0, &names, &values, false) != 0) {
    failed_ = true;
    return false;
  }
  api_->SetPageSegMode(tesseract::PSM_SINGLE_LINE);
  api_->SetVariable("tessedit_char_whitelist", whitelist_.c_str());
  api_->SetVariable("debug_file", "/dev/null");
  // Plans are dark on light: the second pass on the inverted image doubled the time per label.
  api_->SetVariable("tessedit_do_invert", "0");
  started_ = true;
  return true;
}

std::string TextLineReader::Read(const cv::Mat1b& gray, const cv::Rect& box, double target_height_px) {
  if (!started_) return {};
  cv::Mat1b crop = ScaledCrop(gray, box, target_height_px);
  if (crop.empty()) return {};
  // Tesseract binarizes blurred glyphs better than a global threshold would.
  cv::copyMakeBorder(crop, crop, 12, 12, 12, 12, cv::BORDER_CONSTANT, cv::Scalar(255));
  api_->SetImage(crop.data, crop.cols, crop.rows, 1, int(crop.step));
  api_->SetSourceResolution(300);
  return WithoutLineBreaks(std::unique_ptr<char[]>(api_->GetUTF8Text()));
}

std::vector<std::string> TextLineReader::ReadLines(const cv::Mat1b& gray, const std::vector<cv::Rect>& boxes,
                                                  double target_height_px) {
  std::vector<std::string> out(boxes.size());
  if (!started_ || boxes.empty()) return out;
  constexpr int kMargin = 12;
  const int gap = int(std::lround(0.75 * target_height_px));
  std::vector<cv::Mat1b> crops(boxes.size());
  std::vector<int> top(boxes.size(), -1);
  int width = 0, height = kMargin;
  for (size_t i = 0; i < boxes.size(); ++i) {
    crops[i] = ScaledCrop(gray, boxes[i], target_height_px);
    if (crops[i].empty()) continue;
    top[i] = height;
    height += crops[i].rows + gap;
    width = std::max(width, crops[i].cols);
  }
  if (width == 0) return out;
  cv::Mat1b page(height - gap + kMargin, width + 2 * kMargin, uchar(255));
  for (size_t i = 0; i < boxes.size(); ++i)
    if (top[i] >= 0) crops[i].copyTo(page(cv::Rect(kMargin, top[i], crops[i].cols, crops[i].rows)));
  api_->SetPageSegMode(tesseract::PSM_SINGLE_BLOCK);
  api_->SetImage(page.data, page.cols, page.rows, 1, int(page.step));
  api_->SetSourceResolution(300);
  if (api_->Recognize(nullptr) == 0) {
    std::unique_ptr<tesseract::ResultIterator> it(api_->GetIterator());
    if (it) {
      do {
        int l, t, r, b;
        if (!it->BoundingBox(tesseract::RIL_TEXTLINE, &l, &t, &r, &b)) continue;
        const int cy = (t + b) / 2;
        // The crop the line's middle lies in (a line between crops belongs to none).
        for (size_t i = 0; i < boxes.size(); ++i)
          if (top[i] >= 0 && cy >= top[i] && cy < top[i] + crops[i].rows) {
            out[i] += WithoutLineBreaks(std::unique_ptr<char[]>(it->GetUTF8Text(tesseract::RIL_TEXTLINE)));
            break;
          }
      } while (it->Next(tesseract::RIL_TEXTLINE));
    }
  }
  api_->SetPageSegMode(tesseract::PSM_SINGLE_LINE);
  return out;
}

}  // namespace indoorkit::plans
