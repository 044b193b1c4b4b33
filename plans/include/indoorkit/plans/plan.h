#pragma once
/// \brief Evacuation-plan photo to a georeferenced coarse 3D model (DESIGN §1, §5).
///
/// Stages (each with its options and findings, each visible in the overlay or the report):
/// find and rectify the sheet (lens distortion estimated from the sheet's straight edges,
/// perspective from its corners, aspect from the camera geometry), enhance (white balance,
/// flat field) and binarize, segment the signal colours, bridge the walls hidden by door gaps,
/// symbols and text (skeleton end points prolonged), extract spaces and tell corridors from
/// rooms, find the "you are here" marker, match the plan outline to an OSM footprint
/// (similarity: scale, rotation, translation), extrude.
/// \code
///   indoorkit::PlanOptions opt;
///   indoorkit::OsmData osm = indoorkit::ReadOsm("city.osm");
///   indoorkit::PlanResult r = indoorkit::RunPlanPipeline(photo_bytes, "photo.jpg", &osm, opt, &report);
///   indoorkit::WriteBuilding(r.building, "model.indoor.json");
/// \endcode
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "indoorkit/navmodel/model.h"
#include "indoorkit/navmodel/osm.h"
#include "indoorkit/navmodel/report.h"

namespace indoorkit {

struct SheetOptions {
  int work_long_side_px = 1000;    ///< detection runs on a copy this large
  int rectified_long_side_px = 3000;
  double min_sheet_fraction = 0.08;  ///< of the photo's area, for a quadrilateral to count
  bool estimate_distortion = true;
  bool turn_upright = true;          ///< a sheet whose text runs down its columns is turned a quarter
  void Check() const;
};

struct ExtractOptions {
  double dark_threshold = 0.72;        ///< of the paper brightness, after flat-fielding
  double line_dip = 0.035;              ///< faint thin lines: dip below the paper, averaged along an axis
  double hairline_dip = 0.012;          ///< the faintest: averaged over 31 px, and darker at most of its pixels
  double colour_saturation_min = 0.35; ///< signal colours (symbols, escape routes)
  double exterior_wall_m = 0.4;        ///< prior for the first scale estimate
  double max_bridge_gap_m = 1.75;      ///< door gaps, symbols over walls (headroom for scale error)
  double min_space_area_m2 = 1.2;
  double min_space_width_m = 0.5;      ///< regions narrower than this everywhere are no spaces (slivers)
  double corridor_elongation = 4.5;    ///< area / width^2 above which a space is a corridor
  int min_label_px = 8;                ///< room labels lower than this (rectified px) are not read (~5 ms a label)
  bool split_at_labels = true;         ///< a region holding several room labels is cut between them
  bool labels_out_of_walls = true;     ///< room labels whose blurred glyphs touch the walls are no walls
  bool faint_partitions = true;        ///< a region is cut along a straight line too faint for the ink, found over its whole run
  bool faint_treads = true;            ///< a block whose treads the strict line test misses is looked at for faint ones
  bool crossed_cells = true;           ///< a wall cell 0.9-3.5 m across dark along both diagonals is a lift, its strokes unseen
  bool lift_sides = true;              ///< a lift's box is closed along its sides (its door too)
  bool past_specks = true;             ///< a wall end prolonged across a gap passes over specks (a door frame's piece) to a wall
  /// A region whose parts (each wider than a door) meet through a neck in a wall narrower than
  /// this (in the free space: a drawn door less the ink's reach) is two spaces joined through a
  /// door gap that was not closed: cut along the wall, a door. 0: off.
  double split_neck_m = 1.3;
  /// The ink mask reaches past the drawn walls' faces (the camera's blur, the top-hat's response
  /// to a blurred edge, the contour through the border pixels' centres): each space is grown by
  /// this much into the walls round it, up to halfway to the next space.
  double face_growth_px = 1.5;
  void Check() const;
};

struct GeorefOptions {
  std::string building_id;             ///< "way/123": only this building
  std::optional<double> near_lat_deg, near_lon_deg;  ///< only the building at/near this point
  double near_max_distance_m = 50;
  double min_iou = 0.6;                ///< below: no building fits
  double scale_prior_sigma = 0.3;      ///< log-scale spread of the plan-scale prior
  double scale_prior_weight = 0.5;     ///< score = IoU * (1 - w + w * prior)
  int icp_iterations = 30;
  /// Log-scale standard error of a scale bar's reading (along the sheet's x); the bar's scale
  /// and the footprint fit's are weighed by their inverse variances (0: the bar is a prior
  /// for choosing the building only).
  double scale_bar_sigma = 0.005;
  /// Log standard error of the rectified sheet's aspect ratio: the footprint fit may stretch
  /// the plan along the sheet's x against its y, held to the aspect by this prior (0: no
  /// stretch).
  double aspect_sigma = 0.01;
  void Check() const;
};

struct PlanOptions {
  SheetOptions sheet;
  ExtractOptions extract;
  GeorefOptions georef;
  int storey = 0;
  double storey_height_m = 3.0;        ///< used when no stairs are counted
  double riser_m = 0.17;
  /// Without OSM: metres per rectified-sheet pixel (0 = unknown: the model is in pixels/100).
  double scale_m_per_px = 0;
  /// Write each stage's time into report.json (`timings_ms`). Off by default: the outputs of
  /// the same inputs and options are byte-identical, and times are not.
  bool report_timings = false;
  void Check() const;
};

struct PlanStageTiming {
  std::string stage;
  double ms = 0;
};

struct PlanResult {
  Building building;
  bool georeferenced = false;
  std::string osm_building;            ///< key of the matched building
  double match_iou = 0, match_residual_m = 0;
  std::string runner_up;               ///< the second-best building and its score
  double runner_up_score = 0;
  double scale_m_per_px = 0;           ///< of the rectified sheet
  std::vector<PlanStageTiming> timings;
  std::vector<uint8_t> overlay_png;
  std::string report_json;             ///< stages, residuals, findings (timings on request)
};

/// Throws ParseError / UnsupportedFormatError for unreadable images (naming `name`), and
/// InputError when no plan is found or no building fits (and OSM was given).
PlanResult RunPlanPipeline(const std::vector<uint8_t>& image_bytes, const std::string& name,
                           const OsmData* osm, const PlanOptions& options, Report* report = nullptr);

/// For the process that runs the pipeline (the command-line tool, the benchmark): keeps the
/// allocator from giving each freed photo-sized buffer back to the system. The stages make
/// and drop some hundred full-size images a photo; with glibc's defaults each came back as
/// fresh pages, zero-filled by the kernel on first touch (page faults were a fifth of a run's
/// time). With glibc, buffers up to 32 MB are taken from the heap and the heap is not trimmed
/// below 1 GB; a no-op elsewhere. Outputs are unchanged; call it once, before any work.
void KeepPhotoBuffersForReuse();

}  // namespace indoorkit
