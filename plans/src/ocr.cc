// Stage 4b: room labels read with Tesseract (room numbers go to the spaces they lie in).
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <memory>
#include <optional>

#include "indoorkit/navmodel/io.h"
#include "stages.h"
#include "text_reader.h"

namespace indoorkit::plans {

namespace {

// A room number's separator between its fields.
bool IsSeparator(char c) { return c == '.' || c == '-'; }

// "2.041", "E17", "A-103", "B-12a": letters, digits, one separator; at least one digit.
bool LooksLikeRoomNumber(const std::string& s) {
  if (s.size() < 2 || s.size() > 8) return false;
  int digits = 0;
  for (char c : s) {
    if (std::isdigit(static_cast<unsigned char>(c))) ++digits;
    else if (!std::isalpha(static_cast<unsigned char>(c)) && !IsSeparator(c)) return false;
  }
  return digits >= 1 && !IsSeparator(s.front()) && !IsSeparator(s.back());
}

std::string WithoutSpaces(std::string s) {
  s.erase(std::remove_if(s.begin(), s.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)); }), s.end());
  return s;
}

// A room number's shape: digits as '9', letters as 'A', separators as they are.
std::string Shape(const std::string& s) {
  std::string out = s;
  for (char& c : out) {
    if (std::isdigit(static_cast<unsigned char>(c))) c = '9';
    else if (std::isalpha(static_cast<unsigned char>(c))) c = 'A';
  }
  return out;
}

// The shape a read votes for as its plan's scheme: an O beside a digit is taken for the zero
// it nearly always is ("EO1" votes for "A99").
std::string VoteShape(const std::string& s) {
  std::string out = Shape(s);
  for (size_t i = 0; i < s.size(); ++i)
    if (s[i] == 'O' && ((i > 0 && out[i - 1] == '9') || (i + 1 < s.size() && out[i + 1] == '9'))) out[i] = '9';
  return out;
}

// The digit Tesseract takes a blurred letter for, and the letters it takes a digit for.
char DigitFor(char letter) {
  switch (letter) {
    case 'O': case 'D': case 'Q': case 'U': return '0';
    case 'I': case 'L': case 'J': return '1';
    case 'Z': return '2';
    case 'A': return '4';
    case 'S': return '5';
    case 'G': return '6';
    case 'T': return '7';
    case 'B': return '8';
    default: return 0;
  }
}
const char* LettersFor(char digit) {
  switch (digit) {
    case '0': return "ODQ";
    case '1': return "IL";
    case '2': return "Z";
    case '4': return "A";
    case '3': return "B";
    case '5': return "SB";
    case '6': return "GB";
    case '8': return "B";
    default: return "";
  }
}

}  // namespace

namespace {

// A read fitted to one numbering scheme: what the reads of the scheme's shape have at each
// position, and a read of another shape taken to it where its odd characters are the usual
// confusions.
class SchemeFitter {
 public:
  // `exact`: the reads that vote for the scheme's shape as their own (VoteShape).
  SchemeFitter(std::string scheme, const std::vector<std::string>& reads, int exact)
      : scheme_(std::move(scheme)), exact_(exact), seen_(scheme_.size()) {
    for (const auto& r : reads)
      if (Shape(r) == scheme_)
        for (size_t i = 0; i < scheme_.size(); ++i) ++seen_[i][r[i]];
  }
  const std::string& scheme() const { return scheme_; }
  int exact() const { return exact_; }

  // The character nearly all reads of the scheme's shape have at position i (0: none).
  char Constant(size_t i, double share) const {
    for (const auto& [c, n] : seen_[i])
      if (n >= share * exact_) return c;
    return 0;
  }

  // `r` taken to the scheme's shape (empty where it cannot be): its characters of the wrong
  // kind the usual confusions, a separator lost, or a leading field not read.
  std::string Fit(const std::string& r) const {
    const size_t len = scheme_.size();
    std::string f = Confused(r);
    // A separator lost in the blur ("A217" for "A-217").
    for (size_t j = 0; f.empty() && j < len && r.size() + 1 == len; ++j)
      if (scheme_[j] != '9' && scheme_[j] != 'A') f = Confused(r.substr(0, j) + scheme_[j] + r.substr(j));
    // A leading letter or field nearly every other read shares, not read ("04" for "E04"): 85
    // in a hundred of the scheme's reads (at nine in ten, two leading E's of 19 read as C and
    // L left a plan's 13 two-digit reads out, world 230; seeds 1-80 ref accuracy 0.354 ->
    // 0.357, 201-240 0.322 -> 0.327).
    for (size_t k = 1; f.empty() && k <= 2 && r.size() + k == len; ++k) {
      std::string head;
      for (size_t i = 0; i < k; ++i)
        if (const char c = Constant(i, 0.85)) head += c;
      if (head.size() == k) f = Confused(head + r);
    }
    return f;
  }

 private:
  // A read of the scheme's length whose characters of the wrong kind are the usual confusions.
  std::string Confused(std::string r) const {
    const size_t len = scheme_.size();
    if (r.size() != len) return {};
    for (size_t i = 0; i < len; ++i) {
      const char want = scheme_[i];
      const bool digit = std::isdigit(static_cast<unsigned char>(r[i])), letter = std::isalpha(static_cast<unsigned char>(r[i]));
      if (want == '9' && !digit) {
        if (!letter || !DigitFor(r[i])) return {};
        r[i] = DigitFor(r[i]);
      } else if (want == 'A' && !letter) {
        if (!digit) return {};
        // The confusable letter most reads have there (a wing's letter the plan uses).
        char best = 0;
        int n_best = 0;
        for (const char* c = LettersFor(r[i]); *c; ++c) {
          const auto it = seen_[i].find(*c);
          if (it != seen_[i].end() && it->second > n_best) n_best = it->second, best = *c;
        }
        // None of them read there: a wing's letter next after one that is (wings are lettered
        // in order; a B wing read 8 or 5 on all its labels beside an A wing, world 236).
        // (Seeds 1-80 ref accuracy 0.357 -> 0.358, 201-240 0.327 -> 0.332; no world lost.)
        for (const char* c = LettersFor(r[i]); !best && *c; ++c)
          if (*c > 'A' && seen_[i].count(char(*c - 1))) best = *c;
        if (!best) return {};
        r[i] = best;
      } else if (want != '9' && want != 'A' && r[i] != want) {
        if (!IsSeparator(r[i])) return {};
        r[i] = want;
      }
    }
    return r;
  }

  std::string scheme_;
  int exact_ = 0;
  std::vector<std::map<char, int>> seen_;
};

}  // namespace

int FitToNumberingScheme(std::vector<std::string>* reads, std::string* scheme_out) {
  // The scheme: the shape most reads have (at least 3, at least 30 % of the room numbers). A
  // read that lost a leading field (Tesseract drops a blurred leading letter: "04" for "E04")
  // votes for the longer shape too where that has three reads of its own (seed 2: 15 reads of
  // "99", 14 of "A99"). A field: what the longer has before the shorter ends in a separator,
  // or is of another kind than what follows (a letter before digits); a digit more before
  // digits is a misread within the field, no field lost (seed 6: 3 of its "2.074" labels read
  // "27.074", and "99.999" took all the votes of "9.999").
  std::map<std::string, int> shapes;
  int valid = 0;
  for (const auto& r : *reads)
    if (LooksLikeRoomNumber(r)) ++valid, ++shapes[VoteShape(r)];
  std::map<std::string, int> votes = shapes;
  for (const auto& [longer, n_longer] : shapes)
    for (const auto& [shorter, n] : shapes)
      if (n_longer >= 3 && longer.size() > shorter.size() && longer.size() <= shorter.size() + 2 &&
          longer.compare(longer.size() - shorter.size(), shorter.size(), shorter) == 0) {
        const char before = longer[longer.size() - shorter.size() - 1], first = shorter.front();
        if (IsSeparator(before) || IsSeparator(first) || before != first) votes[longer] += n;
      }
  // A read that lost its separator in the blur ("A109" for "A-109") votes for the shape with
  // it where that has three reads of its own (a separator is lost, none is made up).
  for (const auto& [with, n_with] : shapes)
    for (const auto& [without, n] : shapes)
      if (n_with >= 3 && with.size() == without.size() + 1)
        for (size_t j = 1; j + 1 < with.size(); ++j)
          if (IsSeparator(with[j]) && with.compare(0, j, without, 0, j) == 0 &&
              with.compare(j + 1, std::string::npos, without, j, std::string::npos) == 0) {
            votes[with] += n;
            break;
          }
  std::string best;
  int most = 0;
  for (const auto& [sh, n] : votes)
    if (n > most) most = n, best = sh;
  if (shapes[best] < 3 || 10 * most < 3 * valid) return 0;
  // A letter field takes a few letters on one plan (its wings, its storey). Where the blur
  // turns the digit after a plan's constant leading letter into letters (S for 5, T for 7, G
  // for 6, B for 8: seed 73, "AS1" for "A51"), that position shows many letters, nearly all
  // of them a digit's confusions: it is a digit where the shape with a digit there has three
  // reads of its own. (A leading letter read many ways is the wing's or storey's letter
  // blurred: seed 3's "B01" read B, S, O, E.)
  const SchemeFitter voted(best, *reads, shapes[best]);
  for (size_t i = 1; i < best.size(); ++i) {
    if (best[i] != 'A' || best[i - 1] != 'A' || !voted.Constant(i - 1, 0.85)) continue;
    std::map<char, int> letters;
    int n = 0, confusable = 0;
    for (const auto& r : *reads)
      if (Shape(r) == best) ++letters[r[i]], ++n, confusable += DigitFor(r[i]) != 0;
    std::string digit = best;
    digit[i] = '9';
    if (letters.size() >= 4 && 10 * confusable >= 8 * n && shapes.count(digit) && shapes[digit] >= 3) best = digit;
  }
  // (The voted shape's fitter serves where no position was taken for a digit.)
  const SchemeFitter fitter = best == voted.scheme() ? voted : SchemeFitter(best, *reads, shapes[best]);
  const std::string& scheme = fitter.scheme();
  const int exact = fitter.exact();
  if (scheme_out) *scheme_out = scheme;
  const size_t len = scheme.size();
  int changed = 0;
  for (auto& r : *reads) {
    if (r.empty() || Shape(r) == scheme) continue;
    const std::string f = fitter.Fit(r);
    if (!f.empty() && f != r) r = f, ++changed;
  }
  // The leading field (before the first separator; without one, the leading letters) is the
  // storey or the building part, the same on one plan: where nearly all reads agree on a
  // character there, a read that differs is a misread. (A letter per wing is no such letter:
  // none has nine reads in ten.)
  size_t lead = scheme.find_first_of(".-");
  if (lead == std::string::npos) lead = scheme.find('9');
  if (exact >= 5)
    for (size_t i = 0; i < lead && i < len; ++i) {
      const char c = fitter.Constant(i, scheme[i] == '9' ? 0.8 : 0.9);
      if (!c) continue;
      for (auto& r : *reads)
        if (Shape(r) == scheme && r[i] != c) r[i] = c, ++changed;
    }
  return changed;
}

// Across a step edge whose two sides are flat for a few pixels (the side of a wall, of a bold
// glyph, of a sign), a step of height h blurred by sigma rises h * erf(0.5 / (sigma sqrt 2))
// over the pixel at its middle: each such edge pixel gives a sigma, the median is returned.
double EdgeBlurSigma(const cv::Mat1b& gray, const cv::Rect& roi_in) {
  const cv::Rect roi = roi_in & cv::Rect(0, 0, gray.cols, gray.rows);
  if (roi.width < 20 || roi.height < 20) return 0;
  cv::Mat1f g;
  gray(roi).convertTo(g, CV_32F);
  cv::Mat1f gx, gy;
  cv::Sobel(g, gx, CV_32F, 1, 0, 3, 1.0 / 8);
  cv::Sobel(g, gy, CV_32F, 0, 1, 3, 1.0 / 8);
  auto at = [&](double x, double y) {  // bilinear
    const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
    const float fx = float(x - x0), fy = float(y - y0);
    return (1 - fy) * ((1 - fx) * g(y0, x0) + fx * g(y0, x0 + 1)) + fy * ((1 - fx) * g(y0 + 1, x0) + fx * g(y0 + 1, x0 + 1));
  };
  constexpr int kReach = 6;
  std::vector<double> sigmas;
  for (int y = kReach + 2; y < g.rows - kReach - 2; ++y)
    for (int x = kReach + 2; x < g.cols - kReach - 2; ++x) {
      // (Squared magnitudes: the Sobel's eighths square exactly, and most pixels are paper.)
      const float dx = gx(y, x), dy = gy(y, x);
      const float m2 = dx * dx + dy * dy;
      if (m2 < 100) continue;
      const float m = std::sqrt(m2);
      const double ux = dx / m, uy = dy / m;
      // The edge's middle: the slope peaks here along the gradient.
      const int sx = int(std::lround(ux)), sy = int(std::lround(uy));
      auto m2_at = [&](int yy, int xx) { return gx(yy, xx) * gx(yy, xx) + gy(yy, xx) * gy(yy, xx); };
      if (m2_at(y + sy, x + sx) > m2 || m2_at(y - sy, x - sx) >= m2) continue;
      double p[2 * kReach + 1];
      for (int t = -kReach; t <= kReach; ++t) p[t + kReach] = at(x + t * ux, y + t * uy);
      const double lo = (p[0] + p[1] + p[2]) / 3, hi = (p[2 * kReach] + p[2 * kReach - 1] + p[2 * kReach - 2]) / 3;
      const double h = hi - lo;
      if (h < 60) continue;
      if (std::abs(p[0] - p[2]) > 0.1 * h || std::abs(p[2 * kReach] - p[2 * kReach - 2]) > 0.1 * h) continue;
      // The rise over the pixel at the middle (half a pixel either side of the steepest point).
      double rise = 0;
      for (double t = -1.5; t <= 1.5; t += 0.25) rise = std::max(rise, double(at(x + (t + 0.5) * ux, y + (t + 0.5) * uy) - at(x + (t - 0.5) * ux, y + (t - 0.5) * uy)));
      const double r = std::clamp(rise / h, 0.05, 0.999);
      // erf(0.5 / (s sqrt 2)) = r, by bisection on s.
      double a = 0.05, b = 6;
      for (int it = 0; it < 40; ++it) {
        const double mid = 0.5 * (a + b);
        (std::erf(0.5 / (mid * std::sqrt(2.0))) > r ? a : b) = mid;
      }
      sigmas.push_back(0.5 * (a + b));
    }
  if (sigmas.size() < 50) return 0;
  std::nth_element(sigmas.begin(), sigmas.begin() + long(sigmas.size() / 2), sigmas.end());
  return sigmas[sigmas.size() / 2];
}

namespace {

// A label's box run on along its rows over ink the wall image took (a label joined to a door's
// arc is a wall there): columns of ink within the label's rows, up to `join` px apart and three
// label heights far, and none in the bands just above and below it (a wall or an arc across).
cv::Rect RunOnAlongRows(const cv::Mat1b& ink, cv::Rect b, int join) {
  const int m = std::max(2, b.height / 4);
  const int y0 = b.y, y1 = b.br().y;
  if (y0 - m < 0 || y1 + m > ink.rows) return b;
  auto any = [&](int x, int from, int to) {
    for (int y = from; y < to; ++y)
      if (ink(y, x)) return true;
    return false;
  };
  for (const int dir : {1, -1}) {
    int last = dir > 0 ? b.br().x - 1 : b.x, gap = 0;
    for (int x = last + dir, steps = 0; x >= 0 && x < ink.cols && steps < 3 * b.height; x += dir, ++steps) {
      if (any(x, y0 - m, y0) || any(x, y1, y1 + m)) break;
      if (any(x, y0, y1)) last = x, gap = 0;
      else if (++gap > join) break;
    }
    if (dir > 0) b.width = last + 1 - b.x;
    else b.width += b.x - last, b.x = last;
  }
  return b;
}

// The box of each room's number (empty where none): the plan's words of solid glyphs
// (GlyphWords), each in the room most of its ink lies in. A room's number is set larger than
// the names under it: of the words in rooms, those at least 0.7 of the 80th percentile height
// are the numbers' class (no larger than 1.6 of it); a room's number is its tallest such word,
// the upper of two as tall; then run on along its rows (RunOnAlongRows).
std::vector<cv::Rect> RoomNumberBoxes(const cv::Mat1b& glyphs_all, const cv::Mat1b& ink, const FloorPlanPx& fp,
                                      double px_per_m) {
  std::vector<cv::Rect> out(fp.spaces.size());
  const cv::Rect roi = fp.plan_box & cv::Rect(0, 0, glyphs_all.cols, glyphs_all.rows);
  if (roi.area() <= 0) return out;
  const cv::Mat1b glyphs = glyphs_all(roi);
  cv::Mat1i owner(glyphs.size(), -1);
  for (size_t i = 0; i < fp.spaces.size(); ++i)
    if (fp.spaces[i].kind == SpaceKind::kRoom)
      cv::fillPoly(owner, std::vector<std::vector<cv::Point>>{fp.spaces[i].rings[0]}, int(i), cv::LINE_8, 0, -roi.tl());
  struct Word {
    cv::Rect box;
    int room;
  };
  std::vector<Word> words;
  int join = 2;
  for (const cv::Rect& r : GlyphWords(glyphs, px_per_m, 1, &join)) {
    // The room most of the word's ink lies in.
    std::map<int, int> votes;
    int inked = 0;
    for (int y = r.y; y < r.br().y; ++y)
      for (int x = r.x; x < r.br().x; ++x)
        if (glyphs(y, x)) ++inked, ++votes[owner(y, x)];
    int room = -1, most = 0;
    for (const auto& [k, n] : votes)
      if (n > most) most = n, room = k;
    if (room < 0 || 2 * most < inked) continue;
    words.push_back({r + roi.tl(), room});
  }
  if (words.empty()) return out;
  std::vector<int> wh;
  for (const auto& w : words) wh.push_back(w.box.height);
  std::sort(wh.begin(), wh.end());
  const double tall = wh[std::min(wh.size() - 1, size_t(0.8 * double(wh.size())))];
  for (const auto& w : words) {
    if (w.box.height < 0.7 * tall || w.box.height > 1.6 * tall) continue;
    cv::Rect& best = out[size_t(w.room)];
    if (best.area() == 0 || w.box.height > best.height || (w.box.height == best.height && w.box.y < best.y)) best = w.box;
  }
  for (auto& b : out)
    if (b.area() > 0) b = RunOnAlongRows(ink, b, join);
  return out;
}

}  // namespace

std::vector<std::string> ReadRoomNumbers(const Enhanced& e, const PlanRegion& pr, const FloorPlanPx& fp,
                                         double px_per_m, int min_label_px, Report* report, TextLineReader* first,
                                         TextLineReader* second) {
  std::vector<std::string> refs(fp.spaces.size());
  static const char* const kRoomNumberAlphabet = "0123456789.-ABCDEFGHIJKLMNOPQRSTUVWXYZ";
  std::unique_ptr<TextLineReader> own;
  TextLineReader& reader = GivenOrOwn(first, &own, kRoomNumberAlphabet);
  int too_small = 0;
  bool warned = false;
  // Solid ink: the faint-line response would blur glyphs into taller blobs.
  const cv::Mat1b ink = e.dark & ~e.faint;
  const cv::Mat1b glyphs_all = ink & fp.inside & ~fp.walls & ~fp.bridges;
  int read = 0;
  std::vector<size_t> words_of;      // the space of each word read
  std::vector<cv::Rect> word_boxes;
  const std::vector<cv::Rect> label = RoomNumberBoxes(glyphs_all, ink, fp, px_per_m);
  for (size_t i = 0; i < fp.spaces.size(); ++i) {
    const cv::Rect& best = label[i];
    if (best.area() == 0) continue;
    // Below ~8 px Tesseract reads few labels right: not read (min_label_px), counted.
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
    word_boxes.push_back(best - cv::Point(3, 3) + cv::Size(6, 6));
  }
  // All labels in one pass per engine (one call per label cost ~18 ms each), the labels dealt
  // alternately to two engines running side by side (the second in a thread of its own; one
  // started for it when none is given). Sharpened: the labels of plans drawn small are
  // 8-12 px high and blurred by the photo. On 11 tuning worlds blurred under 0.9 px, labels
  // read right 0.59 unsharpened, 0.85 at amounts 3-7; on 10 blurred 1.0-1.3 px, 0.17 at 3,
  // 0.24-0.30 at 5-7, 0.27 at 10 (seeds 1-40: ref accuracy 0.391 at 3, 0.404 at 6). Scaled to
  // 64 px high (the padded box): of the labels the plan prints, read right before the scheme's
  // fit, seeds 1-40 0.487 at 48 px, 0.498 at 64, 0.501 at 72; seeds 41-80 0.345, 0.362, 0.356
  // (0.351 at 80, 0.352 at 96). The deal is fixed, so the texts are the same from run to run.
  std::vector<std::string> texts(word_boxes.size());
  std::vector<float> confidence(word_boxes.size(), 0.0f);  // Tesseract's, 0-100
  constexpr double kLabelHeightPx = 64, kSharpen = 6;
  // Deconvolved where the photo's blur is measured (EdgeBlurSigma): 0.8 of the measure, whose
  // edges include the sheet's own anti-aliasing and the rectification's resampling. A blur
  // under half a pixel is none to undo (a drawing rendered sharp): sharpened only.
  const double blur = word_boxes.empty() ? 0 : EdgeBlurSigma(e.gray, pr.box);
  const double deblur = 0.8 * blur >= 0.5 ? 0.8 * blur : 0;
  if (!word_boxes.empty() && reader.Start()) {
    std::vector<cv::Rect> dealt[2];
    for (size_t k = 0; k < word_boxes.size(); ++k) dealt[k % 2].push_back(word_boxes[k]);
    std::vector<std::string> got[2];  // got[1] stays empty when the second engine does not start
    std::vector<float> sure[2];
    std::optional<Beside> other;
    if (dealt[1].size() >= 4)
      other.emplace([&] {
        std::unique_ptr<TextLineReader> mine;
        TextLineReader& r2 = GivenOrOwn(second, &mine, kRoomNumberAlphabet);
        if (r2.Start()) got[1] = r2.ReadLines(e.gray, dealt[1], kLabelHeightPx, kSharpen, deblur, &sure[1]);
      });
    got[0] = reader.ReadLines(e.gray, dealt[0], kLabelHeightPx, kSharpen, deblur, &sure[0]);
    if (other) other->Join();
    if (got[1].size() != dealt[1].size()) got[1] = reader.ReadLines(e.gray, dealt[1], kLabelHeightPx, kSharpen, deblur, &sure[1]);
    for (size_t k = 0; k < word_boxes.size(); ++k) texts[k] = got[k % 2][k / 2], confidence[k] = sure[k % 2][k / 2];
  }
  for (auto& t : texts) t = WithoutSpaces(t);
  std::string scheme;
  int fitted = FitToNumberingScheme(&texts, &scheme);
  // The reads the scheme does not take are read again with only the scheme's characters
  // (its digits and separators, and the letters its reads have), then all fitted again: a
  // blurred 0 is then no O or D, a 1 no I or L, and a letter field takes the plan's letters.
  int reread = 0;
  if (!scheme.empty() && reader.Start()) {
    std::string chars = "0123456789";
    for (char c : scheme)
      if (IsSeparator(c) && chars.find(c) == std::string::npos) chars += c;
    for (const auto& t : texts)
      if (Shape(t) == scheme)
        for (char c : t)
          if (std::isalpha(static_cast<unsigned char>(c)) && chars.find(c) == std::string::npos) chars += c;
    std::vector<cv::Rect> again;
    std::vector<size_t> which;
    for (size_t k = 0; k < texts.size(); ++k)
      if (Shape(texts[k]) != scheme) again.push_back(word_boxes[k]), which.push_back(k);
    if (!again.empty()) {
      reader.SetWhitelist(chars);
      std::vector<float> second_sure;
      std::vector<std::string> second_reads = reader.ReadLines(e.gray, again, kLabelHeightPx, kSharpen, deblur, &second_sure);
      reader.SetWhitelist(kRoomNumberAlphabet);
      for (size_t j = 0; j < which.size(); ++j) {
        const std::string t = WithoutSpaces(second_reads[j]);
        if (!t.empty()) texts[which[j]] = t, confidence[which[j]] = second_sure[j], ++reread;
      }
      scheme.clear();
      fitted += FitToNumberingScheme(&texts, &scheme);
    }
  }
  // A read the plan's numbering scheme does not bear out is left out: a wrong room number is
  // worse than none. On 21 tuning worlds (860 printed numbers) the 10 reads of another shape
  // than their plan's scheme were all wrong, and where a plan's reads share no scheme (its
  // labels blurred past legibility) 64 of 78 were. A plan with fewer than three numbers read
  // keeps them: too few to tell.
  const int valid = int(std::count_if(texts.begin(), texts.end(), LooksLikeRoomNumber));
  int off_scheme = 0;
  std::map<std::string, std::vector<size_t>> rooms_of;  // the reads kept of each number
  for (size_t k = 0; k < texts.size(); ++k) {
    const std::string& t = texts[k];
    if (!LooksLikeRoomNumber(t)) continue;
    if (scheme.empty() ? valid >= 3 : Shape(t) != scheme) {
      ++off_scheme;
      continue;
    }
    rooms_of[t].push_back(k);
  }
  // A room number names one room: a number read in two rooms is wrong in one of them at
  // least. The read Tesseract is surest of keeps it where it is 20 points surer than each
  // other; the rest are left out. (On the label crops of seeds 1-80, 171 reads shared their
  // number: 57 right, 114 wrong; the surest kept 28 right and 16 wrong.)
  int duplicates = 0;
  for (const auto& [number, ks] : rooms_of) {
    size_t surest = ks.front();
    for (size_t k : ks)
      if (confidence[k] > confidence[surest]) surest = k;
    bool keep_surest = true;
    for (size_t k : ks)
      if (k != surest && confidence[k] + 20 > confidence[surest]) keep_surest = false;
    for (size_t k : ks) {
      if (ks.size() > 1 && !(keep_surest && k == surest)) {
        ++duplicates;
        continue;
      }
      refs[words_of[k]] = number;
      ++read;
    }
  }
  if (report)
    report->Add(Code::kPlanOcrRead, Severity::kInfo, "ocr", "",
                std::to_string(read) + " room numbers read" +
                    (fitted ? " (" + std::to_string(fitted) + " fitted to the plan's numbering scheme)" : "") +
                    (reread ? "; " + std::to_string(reread) + " read again with the scheme's characters only" : "") +
                    (off_scheme ? "; " + std::to_string(off_scheme) +
                                      (scheme.empty() ? " reads left out: they share no numbering scheme"
                                                      : " reads left out: not of the plan's numbering scheme " + scheme)
                                : "") +
                    (duplicates ? "; " + std::to_string(duplicates) + " reads left out: their number was read in another room too" : "") +
                    (too_small ? "; " + std::to_string(too_small) + " labels too small to read (< " + std::to_string(min_label_px) + " px)" : "") +
                    (deblur > 0 ? "; labels deconvolved for a blur of " + FormatFixed(deblur, 2) + " px" : ""));
  return refs;
}

}  // namespace indoorkit::plans
