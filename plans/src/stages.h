#pragma once
// The stages of the plan pipeline on OpenCV images. Internal to indoorkit::plans; the tests
// include it to check each stage on small fixtures.
#include <opencv2/core.hpp>

#include <exception>
#include <functional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "indoorkit/navmodel/model.h"
#include "indoorkit/navmodel/osm.h"
#include "indoorkit/navmodel/report.h"
#include "indoorkit/plans/plan.h"

namespace indoorkit::plans {

class TextLineReader;
class OrientationDetector;
class TextReaders;

/// A task run on a second thread beside the caller's own work (the stages use both cores).
/// Join() waits for it and rethrows what it threw; the destructor waits too, so an exception
/// on the caller's side leaves no thread running on its locals.
class Beside {
 public:
  explicit Beside(std::function<void()> task)
      : thread_([this, task = std::move(task)] {
          try {
            task();
          } catch (...) {
            error_ = std::current_exception();
          }
        }) {}
  ~Beside() {
    if (thread_.joinable()) thread_.join();
  }
  Beside(const Beside&) = delete;
  Beside& operator=(const Beside&) = delete;
  void Join() {
    if (thread_.joinable()) thread_.join();
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  }

 private:
  std::exception_ptr error_;  // (before the thread: set by it)
  std::thread thread_;
};

/// Decodes a photo; refuses non-images, truncated files and absurd sizes before allocating.
cv::Mat3b DecodePhoto(const std::vector<uint8_t>& bytes, const std::string& name);

struct SheetResult {
  bool found = false;               // a quadrilateral was found (else the whole photo is used)
  std::vector<cv::Point2d> corners; // TL TR BR BL in the undistorted photo, full resolution
  double kappa = 0;                 // undistorted = c + d (1 + kappa |d|^2), d in pixels from c
  double aspect = 1.414;            // width / height of the rectified sheet
  double focal_px = 0;              // from the corners (0: fronto-parallel, not observable)
  double edge_residual_px = 0;      // straightness of the sheet edges after undistortion
  cv::Vec4i frame_px = {0, 0, 0, 0};  // a frame round the sheet cut off (left, top, right, bottom)
  cv::Mat3b rectified;
  cv::Matx33d photo_from_rectified; // undistorted photo pixels <- rectified pixels
};

SheetResult FindAndRectifySheet(const cv::Mat3b& photo, const SheetOptions& opt, Report* report);

struct Enhanced {
  cv::Mat3b balanced;  // white-balanced colour
  cv::Mat3b hsv;       // the same in HSV (the colour stages read it)
  cv::Mat1b gray;      // flat-fielded brightness, paper ~ 255
  cv::Mat1b dark;      // ink (not signal colour)
  cv::Mat1b faint;     // the part of it that is only a faint line (a hairline, a door drawn faintly)
  cv::Mat1b colour;    // signal colours (green, red, blue, yellow)
  int drawn_in_colour_px = 0;  // line work of a colour taken as ink (walls drawn in a colour)
};

Enhanced Enhance(const cv::Mat3b& rectified, const ExtractOptions& opt);

/// How UprightQuarterTurns decided a quarter turn.
struct UprightDetail {
  double osd_confidence = 0;  // Tesseract's orientation detection, where it decided (else 0)
  cv::Vec2d read_confidence = {-1, -1};  // else the words' mean read confidence, turns 1 and 3
};

/// Quarter turns clockwise (0, 1 or 3) that set the sheet's text along its rows: 0 where it
/// runs along them already or too little text is found; where it runs down the columns (a
/// photo or a scan taken sideways), the turn that stands the sheet's largest words upright
/// (Tesseract's orientation detection, else the turn they read better under, with
/// `readers`' first engine; 1 without either). A sheet upside down is left as it is.
int UprightQuarterTurns(const Enhanced& e, OrientationDetector* osd, TextReaders* readers, UprightDetail* detail = nullptr);

/// The rectified sheet and its enhancement turned by `quarter_turns` clockwise; the
/// rectification (homography, corners, aspect, frame) follows.
void TurnSheet(int quarter_turns, SheetResult* sheet, Enhanced* e);

struct FloorPlanPx {
  cv::Mat1b walls;           // cleaned wall mask of the building
  cv::Mat1b bridges;         // the bridging strokes added
  cv::Mat1b cuts;            // regions cut between room labels (partitions not drawn)
  cv::Mat1b inside;          // the building's interior (closed outline)
  std::vector<cv::Point> outline;  // outer contour, rectified pixels
  double px_per_m_estimate = 0;    // from the exterior wall thickness prior
  struct SpacePx {
    std::vector<std::vector<cv::Point>> rings;  // outer + holes, pixels
    double area_px = 0, width_px = 0;
    SpaceKind kind = SpaceKind::kRoom;
  };
  std::vector<SpacePx> spaces;
  struct DoorPx {
    cv::Point2d centre;
    double width_px = 0;
    int space_a = -1, space_b = -1;  // indices into spaces; -1 = outside
    bool exit = false;
    double confidence = 0.6;  // a gap seen; less for a door inferred where none showed
  };
  std::vector<DoorPx> doors;
  struct StairPx {
    cv::Rect box;     // the flights
    cv::Rect reach;   // the flights and their landings (the staircase's pieces are joined in it)
    bool run_x = true;    // the treads follow one another along x (else along y)
    bool leaked = false;  // run into a larger space through a door not closed: treads kept as walls
    int steps = 0;    // counted treads of all flights
    int space = -1;   // index into spaces
    double tread_px = 0;  // median tread spacing: a scale cue (treads are 0.26-0.31 m)
    cv::Point Centre() const { return {box.x + box.width / 2, box.y + box.height / 2}; }
  };
  std::vector<StairPx> stairs;
  bool you_are_here = false;
  cv::Point2d you_are_here_px;
  cv::Rect plan_box;
};

struct PlanRegion {
  cv::Mat1b region;                // the plan drawing's area (ink closed over ~1 m gaps)
  cv::Mat1b raw;                   // ink inside it
  cv::Rect box;
  std::vector<cv::Point> outline;  // outer contour of the region: the first footprint guess
  std::vector<std::vector<cv::Point>> holes;  // courtyards: large empty holes of the outline
  double exterior_wall_px = 0, px_per_m_estimate = 0;  // from the thickest strokes
  int trimmed_px = 0;  // thin-ink panels beside the shell cut off the region (pixels)
  bool fills_picture = false;  // the drawing reaches the picture's edge: the picture is the plan
};

/// Finds the plan drawing on the sheet, separated from legend, title, panels and insets.
/// Throws InputError when there is none.
PlanRegion FindPlanRegion(const Enhanced& e, const ExtractOptions& opt);

/// Words: the glyphs of `glyphs` joined along their rows across gaps of up to 2 `join` px;
/// each word's box as the joining leaves it (widened by `join` either side).
std::vector<cv::Rect> JoinedWords(const cv::Mat1b& glyphs, int join);

/// Words of solid glyphs (room labels): the glyph-sized pieces of `glyphs` (3 px high or more,
/// 4 px, at most 1.5 m) give the median glyph height; glyphs joined across half of it; each
/// word's own extent, at least 1.2 times as wide as tall, at most three glyphs high, filling
/// 15-90 % of its box (neither sparse specks nor a solid bar: no door's arc or sign). None
/// when there are fewer than `min_glyphs` glyph pieces. `join_out`: the joining distance used.
std::vector<cv::Rect> GlyphWords(const cv::Mat1b& glyphs, double px_per_m, size_t min_glyphs = 1, int* join_out = nullptr);

/// The edge of the pixel set a pixel contour bounds. A contour (findContours, a ring of
/// FloorPlanPx::SpacePx) runs through the centres of its region's border pixels; the region's
/// own edge lies half a pixel further out. Every edge of the ring is moved `d` px away from
/// the region (outwards for an outline, into the hole for a hole), so that a 60 x 60 px room
/// is 60 px wide, not 59 (rooms came out 3 % small on seeds 1-40). Sharp turns (a one-pixel
/// spur runs out and back) are bevelled rather than mitred.
std::vector<cv::Point2d> PixelSetBoundary(const std::vector<cv::Point>& ring, bool hole, double d = 0.5);

/// Walls, bridges, outline and spaces at the given scale (0: the region's estimate).
FloorPlanPx ExtractFloorPlan(const Enhanced& e, const PlanRegion& region, double px_per_m,
                             const ExtractOptions& opt, Report* report);

/// The escape routes drawn in green inside the building, as polylines in rectified pixels
/// (signs and arrowheads removed by their width).
/// A line runs towards its arrowhead where one was found at exactly one of its ends.
struct EscapeRoutePx {
  std::vector<cv::Point2d> line;
  bool directed = false;
};
std::vector<EscapeRoutePx> ExtractEscapeRoutes(const Enhanced& e, const FloorPlanPx& fp, double px_per_m);

/// A graphic scale bar with a "N m" label beside the drawing.
struct ScaleBar {
  double px_per_m = 0;  // 0: none found
  cv::Rect box;         // the bar with its labels
  bool in_region = false;  // drawn so close to the plan that the region took it in
};
/// Finds the scale bar outside the drawing, or inside the region when it stands on its own
/// there (no other ink on its line beyond its ends).
/// `reader`: an engine already started (its whitelist is set here); nullptr: one of its own.
ScaleBar FindScaleBar(const Enhanced& e, const PlanRegion& region, Report* report, TextLineReader* reader = nullptr);
/// The plan region found again with the bar and its labels left out (a bar drawn within a
/// metre or so of the building is closed into the region and would bulge its outline).
PlanRegion FindPlanRegionWithout(const Enhanced& e, const ScaleBar& bar, const ExtractOptions& opt);

/// The north arrow beside the plan: a ring with a needle and an "N" beyond its north end.
struct NorthArrow {
  bool found = false;
  cv::Point2d centre;
  cv::Point2d north;  // unit vector on the sheet (pixels, y down)
};
NorthArrow FindNorthArrow(const Enhanced& e, const PlanRegion& region);

/// Room numbers read with Tesseract, one per space ("" where none was read); labels lower
/// than min_label_px are counted as too small, not read. Reads not of the plan's numbering
/// scheme (FitToNumberingScheme), or of a plan whose three or more reads share none, are left
/// out and counted in the finding.
/// `first`, `second`: engines already started (nullptr: its own); the labels are dealt to both.
std::vector<std::string> ReadRoomNumbers(const Enhanced& e, const PlanRegion& region, const FloorPlanPx& fp,
                                         double px_per_m, int min_label_px, Report* report,
                                         TextLineReader* first = nullptr, TextLineReader* second = nullptr);

/// The photo's blur at the drawing: the sigma (px) of the Gaussian that blurs the step edges
/// of `gray` within `roi` as they are (each edge's two sides flat for 6 px, 60 grey levels
/// or more apart); 0 where fewer than 50 edge pixels qualify. It includes the sheet's own
/// anti-aliasing and the rectification's resampling.
double EdgeBlurSigma(const cv::Mat1b& gray, const cv::Rect& roi);

/// Room numbers read on one plan, fitted to the plan's numbering scheme: the shape (letters,
/// digits, separators) most reads share. A read of another shape whose odd characters are
/// Tesseract's usual confusions (O for 0, 8 for B, ...; a letter only one the plan uses
/// there), that lost a separator, or lost a leading field every other read shares, takes the
/// scheme's shape; the leading digits before the first separator (storey, building part)
/// that nearly all reads agree on are set on the few that differ. Returns the number of
/// reads changed.
/// `scheme_out`: the scheme's shape ("A-999"), left as it is when there is none.
int FitToNumberingScheme(std::vector<std::string>* reads, std::string* scheme_out = nullptr);

/// local = scale * R(angle) * (x, -y) + t  (sheet pixels, y down, to local metres)
struct Similarity {
  double scale = 1, angle = 0;
  Vec2 t{0, 0};
  double stretch = 1;  // the sheet's x is stretched by this before the similarity (aspect error)
  Vec2 Apply(const cv::Point2d& p) const;
  cv::Point2d Unapply(const Vec2& local) const;  // back to rectified pixels
};

struct Match {
  const OsmBuilding* building = nullptr;
  Similarity local_from_px;   // into the building's own local frame (origin at its centroid)
  Georeference geo = Georeference::FromOrigin(0, 0);
  Polygon footprint_local;
  double iou = 0, residual_m = 0, score = 0;
  std::string runner_up;
  double runner_up_score = 0;
};

/// Best similarity of the plan outline onto the candidate buildings. Returns no building when
/// none reaches options.min_iou.
Match MatchFootprint(const std::vector<cv::Point>& outline, const std::vector<std::vector<cv::Point>>& holes,
                     double px_per_m_estimate, const NorthArrow& north,
                     const std::vector<const OsmBuilding*>& candidates, const GeorefOptions& opt,
                     Report* report);

/// The scales along the sheet's two axes, refined after the match.
struct ScaleRefinement {
  bool refined = false;             // false: no building matched
  bool bar_used = false;            // the bar counted (false: none, or too far off the fit)
  double fit_px_per_m_x = 0, fit_px_per_m_y = 0;  // the footprint fit's, aspect free
  double sigma_x = 0, sigma_y = 0;  // their log-scale standard errors
  double measured_px_per_m = 0;     // the scale bar's (along x), 0: none
  double px_per_m_x = 0, px_per_m_y = 0;  // the result
};

/// Refits the match with the sheet's x stretched against its y (a rectification that missed
/// the sheet's aspect, from a focal length or principal point guessed wrong, stretches the
/// plan along the sheet's axes), then weighs the fit's two scales (standard errors from the
/// footprint corners' residuals) with the prior that the aspect was right (log-aspect standard
/// error aspect_sigma) and the scale bar along x (measured_sigma; 0 or a bar more than three
/// standard errors off the fit: left out), and fits rotation and translation again at those
/// scales. Updates m in place.
ScaleRefinement RefineScale(const std::vector<cv::Point>& outline, double measured_px_per_m, double measured_sigma,
                            double aspect_sigma, int icp_iterations, Match* m);

}  // namespace indoorkit::plans
