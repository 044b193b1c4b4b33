#include "text_reader.h"

#include "stages.h"

#include <tesseract/baseapi.h>
#include <tesseract/resultiterator.h>

#include <opencv2/imgproc.hpp>
#include <omp.h>

#include <algorithm>
#include <cctype>
#include <mutex>
#include <string>
#include <vector>

namespace indoorkit::plans {

namespace {
// Tesseract's LSTM runs its gates in OpenMP regions of a fixed team size. A team per call on
// two cores, beside a second engine, cost ~30 ms a label against ~5 ms with none: each reader's
// thread makes every region inactive (no active levels; num_threads would not do, the regions
// name their team size). OMP_THREAD_LIMIT does the same only when set before the program
// starts: setting it at the first start-up, as was done, came too late.
void NoOpenMpTeam() { omp_set_max_active_levels(0); }

// Tesseract's start-up sets process-wide parameters: one start-up at a time. Started engines
// are independent (Tesseract 4 and later) and may run side by side.
std::mutex& StartMutex() {
  static std::mutex mu;
  return mu;
}

// A crop deconvolved by Richardson-Lucy iterations for a Gaussian blur of `sigma` px: the
// ink (255 - grey, kept positive) is the image the iterations restore. The crop's edges are
// run on by replication so that the blur sees no border.
cv::Mat1b Deconvolved(const cv::Mat1b& src, double sigma, int iterations) {
  constexpr int kPad = 8;
  cv::Mat1b padded;
  cv::copyMakeBorder(src, padded, kPad, kPad, kPad, kPad, cv::BORDER_REPLICATE);
  cv::Mat1f observed;
  padded.convertTo(observed, CV_32F, -1.0, 256.0);  // ink + 1: never zero
  cv::Mat1f estimate = observed.clone(), blurred, ratio;
  for (int i = 0; i < iterations; ++i) {
    cv::GaussianBlur(estimate, blurred, cv::Size(0, 0), sigma, sigma, cv::BORDER_REPLICATE);
    cv::divide(observed, cv::max(blurred, 1e-3f), ratio);
    cv::GaussianBlur(ratio, ratio, cv::Size(0, 0), sigma, sigma, cv::BORDER_REPLICATE);
    estimate = estimate.mul(ratio);
  }
  cv::Mat1b out;
  estimate.convertTo(out, CV_8U, -1.0, 256.0);  // saturates
  return out(cv::Rect(kPad, kPad, src.cols, src.rows)).clone();
}

// `src` sharpened by an unsharp mask of 1 px with amount `amount`.
cv::Mat1b Sharpened(const cv::Mat1b& src, double amount) {
  cv::Mat1f f, blurred;
  src.convertTo(f, CV_32F);
  cv::GaussianBlur(f, blurred, cv::Size(0, 0), 1.0, 1.0, cv::BORDER_REPLICATE);
  const cv::Mat1f out = f * (1 + amount) - blurred * amount;
  cv::Mat1b sharpened;
  out.convertTo(sharpened, CV_8U);  // saturates
  return sharpened;
}

// The box of `gray` scaled so that it is about `target_height_px` high (at most 6x, never
// down); empty when the box lies off the image. Before scaling, at the crop's own
// resolution: with `deblur_sigma` > 0 deconvolved for that blur and then sharpened by an
// unsharp mask of amount 2; else with `sharpen` > 0 sharpened by one of that amount.
cv::Mat1b ScaledCrop(const cv::Mat1b& gray, const cv::Rect& box, double target_height_px, double sharpen = 0,
                     double deblur_sigma = 0) {
  const cv::Rect r = box & cv::Rect(0, 0, gray.cols, gray.rows);
  cv::Mat1b crop;
  if (r.area() <= 0) return crop;
  cv::Mat1b src = gray(r);  // (a view: a filtered crop is a copy of its own)
  constexpr int kIterations = 20;
  if (deblur_sigma > 0) src = Sharpened(Deconvolved(src, deblur_sigma, kIterations), 2);
  else if (sharpen > 0) src = Sharpened(src, sharpen);
  const double f = std::clamp(target_height_px / r.height, 1.0, 6.0);
  cv::resize(src, crop, cv::Size(), f, f, cv::INTER_CUBIC);
  return crop;
}

// The boxes of `gray`, each scaled as ScaledCrop does, stacked one per line on a white page
// with a gap of 0.75 of the target height between them; `top`: each crop's top row on the
// page (-1 where the box lies off the image), `rows`: its height.
cv::Mat1b StackedPage(const cv::Mat1b& gray, const std::vector<cv::Rect>& boxes, double target_height_px, double sharpen,
                      double deblur_sigma, std::vector<int>* top, std::vector<int>* rows) {
  constexpr int kMargin = 12;
  const int gap = int(std::lround(0.75 * target_height_px));
  std::vector<cv::Mat1b> crops(boxes.size());
  top->assign(boxes.size(), -1);
  rows->assign(boxes.size(), 0);
  int width = 0, height = kMargin;
  for (size_t i = 0; i < boxes.size(); ++i) {
    crops[i] = ScaledCrop(gray, boxes[i], target_height_px, sharpen, deblur_sigma);
    if (crops[i].empty()) continue;
    (*top)[i] = height;
    (*rows)[i] = crops[i].rows;
    height += crops[i].rows + gap;
    width = std::max(width, crops[i].cols);
  }
  if (width == 0) return {};
  cv::Mat1b page(height - gap + kMargin, width + 2 * kMargin, uchar(255));
  for (size_t i = 0; i < boxes.size(); ++i)
    if ((*top)[i] >= 0) crops[i].copyTo(page(cv::Rect(kMargin, (*top)[i], crops[i].cols, crops[i].rows)));
  return page;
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
  NoOpenMpTeam();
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

void TextLineReader::SetWhitelist(const std::string& whitelist) {
  whitelist_ = whitelist;
  if (started_) api_->SetVariable("tessedit_char_whitelist", whitelist_.c_str());
}

TextLineReader& GivenOrOwn(TextLineReader* given, std::unique_ptr<TextLineReader>* own, const std::string& whitelist) {
  if (!given) {
    *own = std::make_unique<TextLineReader>(whitelist);
    return **own;
  }
  given->SetWhitelist(whitelist);
  return *given;
}

TextReaders::TextReaders(int count, const std::string& whitelist) : ok_(size_t(count), 0) {
  for (int i = 0; i < count; ++i) readers_.push_back(std::make_unique<TextLineReader>(whitelist));
  for (int i = 0; i < count; ++i)
    starting_.push_back(std::make_unique<Beside>([this, i] { ok_[size_t(i)] = readers_[size_t(i)]->Start(); }));
}

TextReaders::~TextReaders() = default;

TextLineReader* TextReaders::Get(int i) {
  if (i < 0 || size_t(i) >= readers_.size()) return nullptr;
  starting_[size_t(i)]->Join();
  return ok_[size_t(i)] ? readers_[size_t(i)].get() : nullptr;
}

std::string TextLineReader::Read(const cv::Mat1b& gray, const cv::Rect& box, double target_height_px) {
  if (!started_) return {};
  NoOpenMpTeam();
  cv::Mat1b crop = ScaledCrop(gray, box, target_height_px);
  if (crop.empty()) return {};
  // Tesseract binarizes blurred glyphs better than a global threshold would.
  cv::copyMakeBorder(crop, crop, 12, 12, 12, 12, cv::BORDER_CONSTANT, cv::Scalar(255));
  api_->SetImage(crop.data, crop.cols, crop.rows, 1, int(crop.step));
  api_->SetSourceResolution(300);
  return WithoutLineBreaks(std::unique_ptr<char[]>(api_->GetUTF8Text()));
}

std::vector<std::string> TextLineReader::ReadLines(const cv::Mat1b& gray, const std::vector<cv::Rect>& boxes,
                                                  double target_height_px, double sharpen, double deblur_sigma,
                                                  std::vector<float>* confidence) {
  std::vector<std::string> out(boxes.size());
  if (confidence) confidence->assign(boxes.size(), 0.0f);
  if (!started_ || boxes.empty()) return out;
  NoOpenMpTeam();
  std::vector<int> top, rows;
  const cv::Mat1b page = StackedPage(gray, boxes, target_height_px, sharpen, deblur_sigma, &top, &rows);
  if (page.empty()) return out;
  api_->SetPageSegMode(tesseract::PSM_SINGLE_BLOCK);
  api_->SetImage(page.data, page.cols, page.rows, 1, int(page.step));
  api_->SetSourceResolution(300);
  if (api_->Recognize(nullptr) == 0) {
    std::vector<int> lines(boxes.size(), 0);  // the lines found in each box so far
    std::unique_ptr<tesseract::ResultIterator> it(api_->GetIterator());
    if (it) {
      do {
        int l, t, r, b;
        if (!it->BoundingBox(tesseract::RIL_TEXTLINE, &l, &t, &r, &b)) continue;
        const int cy = (t + b) / 2;
        // The crop the line's middle lies in (a line between crops belongs to none).
        for (size_t i = 0; i < boxes.size(); ++i)
          if (top[i] >= 0 && cy >= top[i] && cy < top[i] + rows[i]) {
            out[i] += WithoutLineBreaks(std::unique_ptr<char[]>(it->GetUTF8Text(tesseract::RIL_TEXTLINE)));
            if (confidence) {
              const float c = it->Confidence(tesseract::RIL_TEXTLINE);
              (*confidence)[i] = lines[i]++ ? std::min((*confidence)[i], c) : c;
            }
            break;
          }
      } while (it->Next(tesseract::RIL_TEXTLINE));
    }
  }
  api_->SetPageSegMode(tesseract::PSM_SINGLE_LINE);
  return out;
}

OrientationDetector::OrientationDetector() = default;

OrientationDetector::~OrientationDetector() {
  if (started_) api_->End();
}

bool OrientationDetector::Start() {
  if (started_ || failed_) return started_;
  const std::lock_guard<std::mutex> lock(StartMutex());
  api_ = std::make_unique<tesseract::TessBaseAPI>();
  if (api_->Init(nullptr, "osd", tesseract::OEM_TESSERACT_ONLY) != 0) {
    failed_ = true;
    return false;
  }
  api_->SetVariable("debug_file", "/dev/null");
  api_->SetPageSegMode(tesseract::PSM_OSD_ONLY);
  started_ = true;
  return true;
}

int OrientationDetector::WordsUpright(const cv::Mat1b& gray, const std::vector<cv::Rect>& boxes, double target_height_px,
                                      double* confidence) {
  if (confidence) *confidence = 0;
  if (!Start()) return 0;
  std::vector<int> top, rows;
  const cv::Mat1b page = StackedPage(gray, boxes, target_height_px, 0, 0, &top, &rows);
  if (page.empty()) return 0;
  NoOpenMpTeam();
  api_->SetImage(page.data, page.cols, page.rows, 1, int(page.step));
  api_->SetSourceResolution(300);
  int deg = 0;
  float conf = 0, script_conf = 0;
  const char* script = nullptr;
  if (!api_->DetectOrientationScript(&deg, &conf, &script, &script_conf)) return 0;
  if (confidence) *confidence = conf;
  return deg == 0 ? 1 : deg == 180 ? -1 : 0;
}

}  // namespace indoorkit::plans
