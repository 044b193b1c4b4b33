#pragma once
// Corridor centre lines from CGAL's straight skeleton (this translation unit alone sees CGAL).
#include <utility>
#include <vector>

#include "indoorkit/navmodel/geometry.h"

namespace indoorkit::internal {

/// The inner bisectors of the polygon's interior straight skeleton: the segments whose two
/// ends are both skeleton nodes (not polygon corners): a corridor's centre line. Empty if
/// CGAL fails on the input (it is then reported by the caller).
std::vector<std::pair<Vec2, Vec2>> CentrelineSegments(const Polygon& polygon);

}  // namespace indoorkit::internal
