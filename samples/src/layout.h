#pragma once
// The building layout of a generated world, made on an exact 5 cm label grid in the building
// frame (x along the main wing, y up, metres = pixels * kRes). Internal to indoorkit::samples.
#include <opencv2/core.hpp>

#include <string>
#include <vector>

#include "indoorkit/navmodel/model.h"
#include "indoorkit/navmodel/report.h"
#include "rng.h"

namespace indoorkit::samples::internal {

constexpr double kRes = 0.05;  // metres per grid cell

struct IRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // half-open [x0, x1) x [y0, y1)
  int W() const { return x1 - x0; }
  int H() const { return y1 - y0; }
  bool Empty() const { return x1 <= x0 || y1 <= y0; }
};

/// What the plan renderer needs beyond the model.
struct StairDrawing {
  std::string space;
  Vec2 origin{0, 0};     // corner of the stair rectangle where the first flight starts
  Vec2 run{1, 0};        // unit vector along the flights
  Vec2 across{0, 1};     // unit vector across (from flight 1 to flight 2)
  double flight_length_m = 0, flight_width_m = 0, landing_m = 0;
  int steps_per_flight = 0;
  double tread_m = 0.29;
};

struct StoreyLayout {
  Storey storey;  // building frame
  std::vector<std::vector<Vec2>> escape_routes;  // polylines, each directed to safety
  std::vector<StairDrawing> stairs;
  std::vector<Vec2> corridor_points;  // samples on corridor centre lines (for symbols)
};

struct LayoutRequest {
  std::string shape;   // rect, L, U, T, E, courtyard, ring; empty = draw one
  int storeys = 0;     // 0 = draw 1..4
  int ref_scheme = -1; // 0 dotted "2.041", 1 letter "E17", 2 wing "A-103"; -1 = draw
  std::string language = "en";  // room names
};

struct BuildingLayout {
  std::string shape;
  std::string loading;  // single, double, ring
  int ref_scheme = 0;
  double storey_height_m = 3.0;
  double riser_m = 0.17;
  int steps = 0;
  double exterior_wall_m = 0.4;
  Polygon footprint;          // outer face of the exterior walls, building frame
  Polygon footprint_no_notch; // as an aerial digitiser would miss a small recess
  bool has_notch = false;
  std::vector<StoreyLayout> storeys;
};

BuildingLayout MakeLayout(Rng& rng, const LayoutRequest& req, Report* report);

/// Exact outline of every 4-connected region of `label` within `roi`, in metres.
std::vector<Polygon> TraceLabel(const cv::Mat1i& labels, int label, IRect roi);

}  // namespace indoorkit::samples::internal
