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
  /// The characters read from now on.
  void SetWhitelist(const std::string& whitelist);
  /// The text of `box` in `gray`, scaled so that the box is about `target_height_px` high,
  /// with white space removed. Start() must have succeeded.
  std::string Read(const cv::Mat1b& gray, const cv::Rect& box, double target_height_px);
  /// The text of each box, read in one pass: the boxes, each scaled as Read does, are stacked
  /// one per line on one page (Tesseract's cost is mostly per call: 60 labels took 1 s read
  /// one by one). Lines are told apart by where they lie on the page. Small blurred glyphs:
  /// `deblur_sigma` > 0: each box is first deconvolved (Richardson-Lucy, 20 iterations) for a
  /// Gaussian blur of that sigma (px) and then sharpened by an unsharp mask of 1 px, amount 2;
  /// else `sharpen` > 0: sharpened by such a mask of that amount. `confidence`: each box's
  /// Tesseract confidence (0-100; of its least confident line, 0 where none was read).
  std::vector<std::string> ReadLines(const cv::Mat1b& gray, const std::vector<cv::Rect>& boxes,
                                     double target_height_px, double sharpen = 0, double deblur_sigma = 0,
                                     std::vector<float>* confidence = nullptr);

 private:
  std::string whitelist_;
  std::unique_ptr<tesseract::TessBaseAPI> api_;
  bool started_ = false, failed_ = false;
};

/// Tesseract's orientation and script detection (its `osd` data, any script), loaded (~150
/// ms) on first use; one thread at a time.
class OrientationDetector {
 public:
  OrientationDetector();
  ~OrientationDetector();
  /// False if Tesseract or its `osd` data is missing.
  bool Start();
  /// Whether the words in `boxes` of `gray` stand upright (+1) or upside down (-1), on a page
  /// of them stacked one per line, each scaled to about `target_height_px` high; 0 where the
  /// detection is missing, cannot tell or finds them turned a quarter. `confidence`: its.
  int WordsUpright(const cv::Mat1b& gray, const std::vector<cv::Rect>& boxes, double target_height_px,
                   double* confidence = nullptr);

 private:
  std::unique_ptr<tesseract::TessBaseAPI> api_;
  bool started_ = false, failed_ = false;
};

class Beside;

/// `given` when there is one, else a reader of its own made into `own`; its whitelist set to
/// `whitelist` either way (Start() it before use: a given engine is started already).
TextLineReader& GivenOrOwn(TextLineReader* given, std::unique_ptr<TextLineReader>* own, const std::string& whitelist);

/// Engines started in the background, each in a thread of its own, as soon as the pipeline
/// begins: a start-up costs ~95 ms, and the first text is read only after the plan region is
/// found. Get(i) waits for engine i's start-up; it is then the caller's (one thread at a time).
class TextReaders {
 public:
  TextReaders(int count, const std::string& whitelist);
  ~TextReaders();
  TextReaders(const TextReaders&) = delete;
  TextReaders& operator=(const TextReaders&) = delete;
  /// Engine i, started; nullptr when Tesseract or its data is missing.
  TextLineReader* Get(int i);

 private:
  std::vector<std::unique_ptr<TextLineReader>> readers_;
  std::vector<char> ok_;
  std::vector<std::unique_ptr<Beside>> starting_;  // (last: destroyed, so joined, first)
};

}  // namespace indoorkit::plans
