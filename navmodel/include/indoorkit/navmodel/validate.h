#pragma once
/// \brief Checks the model's invariants (DESIGN §3); findings carry codes of report.h.
#include "indoorkit/navmodel/model.h"
#include "indoorkit/navmodel/report.h"

namespace indoorkit {

struct ValidateOptions {
  double overlap_tolerance_m2 = 0.01;   ///< overlap area of two spaces tolerated
  double opening_wall_tolerance_m = 0.05;  ///< opening centre off its wall's centre line
  double footprint_tolerance_m = 0.05;  ///< a space vertex may stick out of the footprint
  double stair_height_tolerance_m = 0.02;  ///< |steps * riser - storey height|
  double min_space_area_m2 = 0.25;
  void Check() const;
};

/// Adds findings to `report`; returns the number of findings with Severity::kError.
size_t ValidateBuilding(const Building& building, const ValidateOptions& options,
                        Report* report);

/// Ring and polygon checks alone (codes 1xx, 2xx), for readers that validate as they go.
void ValidatePolygon(const Polygon& polygon, const std::string& element,
                     const std::string& stage, Report* report);

}  // namespace indoorkit
