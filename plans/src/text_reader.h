#pragma once
// One line of text read with Tesseract (LSTM, single-line page mode, a character whitelist).
// Shared by the room-number and scale-bar stages. Internal to indoorkit::plans.
#include <opencv2/core.hpp>

#include <memory>
#include <string>
#include <vector>

namespace tesseract {
class TessBaseAPI;
}

namespace indoorkit::plans {

class TextLineReader {
 public:
  /// Does not start the engine yet; Start() does, once, on first use. Engines of different
  /// readers may run in different threads at once (one reader, one thread).
  explicit TextLineReader(std::string whitelist);
  ~TextLineReader();
  /// False if Tesseract or its English data is missing.
  bool Start();
  /// The text of `box` in `gray`, scaled so that the box is about `target_height_px` high,
  /// with white space removed. Start() must have succeeded.
  std::string Read(const cv::Mat1b& gray, const cv::Rect& box, double target_height_px);
  /// The text of each box, read in one pass: the boxes, each scaled as Read does, are stacked
  /// one per line on one page (Tesseract's cost is mostly per call: 60 labels took 1 s read
  /// one by one). Lines are told apart by where they lie on the page.
  std::vector<std::string> ReadLines(const cv::Mat1b& gray, const std::vector<cv::Rect>& boxes,
                                     double target_height_px);

 private:
  std::string whitelist_;
  std::unique_ptr<tesseract::TessBaseAPI> api_;
  bool started_ = false, failed_ = false;
};

}  // namespace indoorkit::plans
