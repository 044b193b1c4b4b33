#pragma once
/// \brief Large regular buildings for benchmarks and scaling tests: a double-loaded
/// corridor per storey, rooms on both sides, a staircase at each end joining every pair of
/// storeys, an elevator, doors from every room to the corridor and two exits on the ground
/// storey. Deterministic, georeferenced, valid (tested).
/// \code
///   Building b = indoorkit::samples::GridBuilding(10, 200);   // 10 storeys x 200 rooms
/// \endcode
#include "indoorkit/navmodel/model.h"

namespace indoorkit::samples {

/// `rooms_per_storey` counts every space but the corridor (stairs and the elevator
/// included); at least 4, rounded up to an even number. Throws CheckError otherwise.
Building GridBuilding(int storeys, int rooms_per_storey, double lat_deg = 48.7758, double lon_deg = 9.1829);

}  // namespace indoorkit::samples
