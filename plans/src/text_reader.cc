#include "text_reader.h"

#include <tesseract/baseapi.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cctype>
#include <cstdlib>

namespace indoorkit::plans {

namespace {
// Tesseract's globals are not thread-safe: one engine at a time in the process.
std::mutex& EngineMutex() {
  static std::mutex mu;
  return mu;
}
}  // namespace

TextLineReader::TextLineReader(std::string whitelist) : whitelist_(std::move(whitelist)) {}

TextLineReader::~TextLineReader() {
  if (started_) api_->End();
}

bool TextLineReader::Start() {
  if (started_ || failed_) return started_;
  lock_ = std::unique_lock<std::mutex>(EngineMutex());
  // Single-threaded LSTM: results do not depend on timing.
  ::setenv("OMP_THREAD_LIMIT", "1", 0);
  api_ = std::make_unique<tesseract::TessBaseAPI>();
  if (api_->Init(nullptr, "eng", tesseract::OEM_LSTM_ONLY) != 0) {
    failed_ = true;
    lock_.unlock();
    return false;
  }
  api_->SetPageSegMode(tesseract::PSM_SINGLE_LINE);
  api_->SetVariable("tessedit_char_whitelist", whitelist_.c_str());
  api_->SetVariable("debug_file", "/dev/null");
  started_ = true;
  return true;
}

std::string TextLineReader::Read(const cv::Mat1b& gray, const cv::Rect& box, double target_height_px) {
  const cv::Rect r = box & cv::Rect(0, 0, gray.cols, gray.rows);
  if (!started_ || r.area() <= 0) return {};
  cv::Mat1b crop;
  const double f = std::clamp(target_height_px / r.height, 1.0, 6.0);
  cv::resize(gray(r), crop, cv::Size(), f, f, cv::INTER_CUBIC);
  // Tesseract binarizes blurred glyphs better than a global threshold would.
  cv::copyMakeBorder(crop, crop, 12, 12, 12, 12, cv::BORDER_CONSTANT, cv::Scalar(255));
  api_->SetImage(crop.data, crop.cols, crop.rows, 1, int(crop.step));
  api_->SetSourceResolution(300);
  char* text = api_->GetUTF8Text();
  std::string t = text ? text : "";
  delete[] text;
  t.erase(std::remove_if(t.begin(), t.end(), [](char c) { return c == '\n' || c == '\r' || c == '\t'; }), t.end());
  return t;
}

}  // namespace indoorkit::plans
