#pragma once
/// \brief GeoJSON (RFC 7946, WGS84 lon/lat) of a building (DESIGN §7), and back.
///
/// Features: one `building` (footprint), one `level` per storey (footprint, `storey_height_m`),
/// one per space (`room`, `corridor`, `stairs`, `elevator`, `shaft`, `unknown`), one `wall` per
/// wall (centre line), one per opening (`door`, `window`, `exit`, a Point). Properties:
/// `kind`, `id`, `level`, `ref`, `name`, `height_m`, `elevation_m`. Outer rings
/// counter-clockwise, holes clockwise, rings closed; coordinates with 8 decimals (~1 mm).
#include <string>

#include "indoorkit/navmodel/model.h"
#include "indoorkit/navmodel/report.h"

namespace indoorkit {

struct GeoJsonOptions {
  int decimals = 8;  ///< of a degree; 8 is about 1 mm
  bool walls = true;
  bool openings = true;
  void Check() const;
};

/// Throws InputError if the building is not georeferenced or has a non-finite coordinate.
std::string BuildingToGeoJson(const Building& building, const GeoJsonOptions& options = {});

/// Reads a FeatureCollection written by IndoorKit or by others with the same properties
/// (features of unknown kind are skipped and reported). The local frame's origin is the
/// centroid of the building feature, else of all coordinates. Throws ParseError.
Building BuildingFromGeoJson(const std::string& text, const std::string& path = "<memory>",
                             Report* report = nullptr);

}  // namespace indoorkit
