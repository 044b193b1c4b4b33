#pragma once
/// \brief The metrics of DESIGN §8: a predicted model against a truth model.
///
/// The prediction is brought into the truth's local frame through WGS84 when both are
/// georeferenced; otherwise the frames are taken as equal and the georeference metrics are
/// unavailable (NaN, finding EVAL_NO_GEOREFERENCE).
#include <array>
#include <string>
#include <vector>

#include "indoorkit/navmodel/model.h"
#include "indoorkit/navmodel/report.h"

namespace indoorkit {

struct EvalOptions {
  double iou_threshold = 0.5;          ///< a match counts at IoU >= this
  double boundary_step_m = 0.1;        ///< sampling of the true boundaries
  double boundary_cap_m = 2.0;         ///< distances are capped here
  double door_radius_m = 0.5;          ///< a door matches within this distance
  /// Score only the true storeys the prediction has (a plan shows one storey).
  bool predicted_storeys_only = false;
  /// The ids of the true spaces whose ref the input shows (a plan prints the numbers of the
  /// rooms large enough for one): the shown-ref accuracy counts those only (NaN when empty).
  std::vector<std::string> refs_shown;
  void Check() const;
};

struct SpaceMetrics {
  int true_count = 0;
  int pred_count = 0;
  int matched = 0;          ///< matched pairs with IoU >= threshold
  double recall = 0;
  double precision = 0;
  double mean_iou = 0;      ///< over true spaces, unmatched = 0
  double kind_accuracy = 0; ///< over matched pairs; NaN when none matched
  int true_with_ref = 0;
  double ref_accuracy = 0;  ///< over true spaces with a ref; NaN when none has one
  int true_with_shown_ref = 0;
  double shown_ref_accuracy = 0;  ///< the same over EvalOptions::refs_shown; NaN when unknown or none
  int pred_with_ref = 0;          ///< matched predicted spaces that carry a ref
  double ref_precision = 0;       ///< the share of those whose ref is the true one; NaN when none
  /// Why the unmatched true spaces were missed (they sum to true_count - matched):
  int missed_merged = 0;  ///< half of it lies in a predicted space that also holds half of another true space
  int missed_split = 0;   ///< two or more predicted spaces lie mostly inside it
  int missed_poor = 0;    ///< one predicted space overlaps it, at 0.25 <= IoU < threshold
  int missed_absent = 0;  ///< nothing of the above: not found, or lost with the storey
  /// True spaces and those matched, by the true space's kind (indexed by SpaceKind): how the
  /// staircases, corridors and elevators fare apart from the rooms.
  std::array<int, kSpaceKindCount> true_by_kind{};
  std::array<int, kSpaceKindCount> matched_by_kind{};
};

struct DoorMetrics {
  int true_count = 0;
  int pred_count = 0;
  int matched = 0;
  double recall = 0;     ///< NaN when there are no true doors
  double precision = 0;  ///< NaN when there are no predicted doors
  double mean_error_m = 0;  ///< over matched doors; NaN when none
};

struct EvalResult {
  SpaceMetrics spaces;
  double boundary_rms_m = 0;       ///< true boundary samples to nearest predicted boundary
  bool georeferenced = false;
  double centroid_error_m = 0;     ///< median offset of matched spaces (else footprint centroids); NaN if unavailable
  double rotation_error_deg = 0;   ///< NaN if unavailable
  double storey_height_error_m = 0;  ///< max over matched storeys; NaN if none
  /// The same over matched storeys whose truth has stairs (where a plan can show the height:
  /// issue 3's target); NaN if none has.
  double storey_height_error_stairs_m = 0;
  /// The you-are-here marker: over matched storeys whose truth has a viewpoint, how many the
  /// prediction has, and the mean position (m) and facing (deg) errors of those; NaN if none.
  int viewpoints_true = 0;
  int viewpoints_found = 0;
  double viewpoint_error_m = 0;
  double viewpoint_facing_error_deg = 0;
  DoorMetrics doors;
  int storeys_true = 0;
  int storeys_matched = 0;
};

/// Hungarian assignment on a cost matrix (rows x cols, any shape); returns for each row the
/// assigned column or -1. Minimises the total cost. O(n^3).
std::vector<int> HungarianAssign(const std::vector<std::vector<double>>& cost);

EvalResult Evaluate(const Building& truth, const Building& prediction,
                    const EvalOptions& options = {}, Report* report = nullptr);

/// JSON object text of a result (NaN written as null), keys sorted.
std::string EvalResultToJson(const EvalResult& result);

}  // namespace indoorkit
