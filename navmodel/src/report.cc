#include "indoorkit/navmodel/report.h"

#include <algorithm>

namespace indoorkit {

const char* SeverityName(Severity s) {
  switch (s) {
    case Severity::kInfo: return "info";
    case Severity::kWarning: return "warning";
    case Severity::kError: return "error";
  }
  return "?";
}

namespace {
struct CodeInfo {
  Code code;
  const char* name;
  const char* description;
};
// The catalogue. docs/report-codes.md lists the same; a test keeps them in step.
const CodeInfo kCodes[] = {
    {Code::kRingTooFewPoints, "RING_TOO_FEW_POINTS", "a ring has fewer than 3 distinct vertices"},
    {Code::kRingDuplicatePoints, "RING_DUPLICATE_POINTS", "a ring repeats a vertex consecutively"},
    {Code::kRingNotClosed, "RING_NOT_CLOSED", "a ring's first and last vertex differ where closure is required"},
    {Code::kRingSelfIntersection, "RING_SELF_INTERSECTION", "a ring crosses or touches itself"},
    {Code::kNonFiniteCoordinate, "NON_FINITE_COORDINATE", "a coordinate is NaN or infinite"},
    {Code::kOuterRingClockwise, "OUTER_RING_CLOCKWISE", "an outer ring is clockwise (must be counter-clockwise)"},
    {Code::kHoleCounterClockwise, "HOLE_COUNTER_CLOCKWISE", "a hole is counter-clockwise (must be clockwise)"},
    {Code::kHoleOutsideOuter, "HOLE_OUTSIDE_OUTER", "a hole is not inside its outer ring"},
    {Code::kRingsIntersect, "RINGS_INTERSECT", "two rings of one polygon cross or touch"},
    {Code::kZeroArea, "ZERO_AREA", "a polygon has (almost) no area"},
    {Code::kSpacesOverlap, "SPACES_OVERLAP", "two spaces of a storey overlap"},
    {Code::kSpaceOutsideFootprint, "SPACE_OUTSIDE_FOOTPRINT", "a space sticks out of the building footprint"},
    {Code::kSpaceTooSmall, "SPACE_TOO_SMALL", "a space is smaller than the minimum area"},
    {Code::kOpeningOffWall, "OPENING_OFF_WALL", "an opening's centre is not on its wall"},
    {Code::kOpeningWiderThanWall, "OPENING_WIDER_THAN_WALL", "an opening does not fit within its wall's length"},
    {Code::kOpeningUnknownWall, "OPENING_UNKNOWN_WALL", "an opening names a wall that does not exist"},
    {Code::kOpeningUnknownSpace, "OPENING_UNKNOWN_SPACE", "an opening names a space that does not exist"},
    {Code::kOpeningBadSize, "OPENING_BAD_SIZE", "an opening's width or height is not positive"},
    {Code::kWallDegenerate, "WALL_DEGENERATE", "a wall has zero length or a non-positive thickness"},
    {Code::kDuplicateId, "DUPLICATE_ID", "two elements share an id"},
    {Code::kDanglingReference, "DANGLING_REFERENCE", "an element refers to an id that does not exist"},
    {Code::kStairHeightMismatch, "STAIR_HEIGHT_MISMATCH", "steps x riser differs from the storey height"},
    {Code::kStairSpaceNotStairs, "STAIR_SPACE_NOT_STAIRS", "a stair's space is not of kind stairs"},
    {Code::kStairBadStoreys, "STAIR_BAD_STOREYS", "a stair joins storeys that do not exist or are not adjacent"},
    {Code::kStoreyBadHeight, "STOREY_BAD_HEIGHT", "a storey's height is not positive or implausible"},
    {Code::kStoreysOverlap, "STOREYS_OVERLAP", "a storey reaches above the next one's floor"},
    {Code::kStoreyDuplicateIndex, "STOREY_DUPLICATE_INDEX", "two storeys share an index"},
    {Code::kGeoreferenceInvalid, "GEOREFERENCE_INVALID", "the georeference origin is out of range"},
    {Code::kGraphSpaceUnreachable, "GRAPH_SPACE_UNREACHABLE", "no walkable path joins a space to the rest of the building (no door, or doors that lead nowhere)"},
    {Code::kGraphDoorUnplaced, "GRAPH_DOOR_UNPLACED", "an opening lies by none of its spaces and is not part of the walkable network"},
    {Code::kGraphSpaceDisconnected, "GRAPH_SPACE_DISCONNECTED", "a node of a space sees no other node of it: the space's inside is not connected"},
    {Code::kGraphNoCentreline, "GRAPH_NO_CENTRELINE", "no straight-skeleton centre line inside a corridor; its nodes are joined by sight lines"},
    {Code::kGraphStairsUnlinked, "GRAPH_STAIRS_UNLINKED", "a flight of stairs has no stairs space above it; it is not walkable"},
    {Code::kOsmMissingNode, "OSM_MISSING_NODE", "a way refers to a node the file does not contain"},
    {Code::kOsmUnclosedRing, "OSM_UNCLOSED_RING", "member ways do not form a closed ring"},
    {Code::kOsmMissingMember, "OSM_MISSING_MEMBER", "a relation refers to a way the file does not contain"},
    {Code::kOsmDegenerateRing, "OSM_DEGENERATE_RING", "a ring has fewer than 3 distinct nodes or no area"},
    {Code::kOsmRoleMismatch, "OSM_ROLE_MISMATCH", "a member's role disagrees with the ring's containment"},
    {Code::kOsmNoBuildings, "OSM_NO_BUILDINGS", "the file has no building=* way or relation"},
    {Code::kOsmIndoorOutlineUsed, "OSM_INDOOR_OUTLINE_USED", "no building=*; an indoor level outline was used as the shell"},
    {Code::kOsmBadCoordinate, "OSM_BAD_COORDINATE", "a node has a missing or out-of-range coordinate"},
    {Code::kOsmRingRepaired, "OSM_RING_REPAIRED", "an almost closed ring was closed"},
    {Code::kOsmNestedOuter, "OSM_NESTED_OUTER", "an outer ring lies inside a hole (an island), kept as its own part"},
    {Code::kNativeUnknownField, "NATIVE_UNKNOWN_FIELD", "a native file has a field this version does not know"},
    {Code::kGeneratorRetry, "GENERATOR_RETRY", "the generator rejected a layout and drew another"},
    {Code::kEvalNoGeoreference, "EVAL_NO_GEOREFERENCE", "a model is not georeferenced; frames taken as equal"},
    {Code::kEvalStoreyUnmatched, "EVAL_STOREY_UNMATCHED", "a true storey has no predicted storey of that index"},
    {Code::kEvalInvalidPrediction, "EVAL_INVALID_PREDICTION", "a predicted space is invalid and was scored as empty"},
    {Code::kPlanNoSheetQuad, "PLAN_NO_SHEET_QUAD", "no sheet outline in the photo; the whole photo is taken as the sheet"},
    {Code::kPlanNoBuilding, "PLAN_NO_BUILDING", "no building drawing was found on the sheet"},
    {Code::kPlanNotGeoreferenced, "PLAN_NOT_GEOREFERENCED", "no OSM building fits the plan outline; the model is not georeferenced"},
    {Code::kPlanWallsBridged, "PLAN_WALLS_BRIDGED", "wall gaps (doors, symbols, text) were bridged"},
    {Code::kPlanSpaceDropped, "PLAN_SPACE_DROPPED", "a region too small, too narrow to walk in or outside the building was not taken as a space"},
    {Code::kPlanNoYouAreHere, "PLAN_NO_YOU_ARE_HERE", "no you-are-here marker was found"},
    {Code::kPlanRunnerUp, "PLAN_RUNNER_UP", "the second-best OSM building and its score"},
    {Code::kPlanStoreyHeightAssumed, "PLAN_STOREY_HEIGHT_ASSUMED", "no stairs were counted; the default storey height is used"},
    {Code::kPlanScaleEstimated, "PLAN_SCALE_ESTIMATED", "the plan scale was estimated from the wall thickness, not measured"},
    {Code::kPlanCourtyard, "PLAN_COURTYARD", "a region enclosed by exterior walls was taken as a courtyard (outside)"},
    {Code::kPlanOcrUnavailable, "PLAN_OCR_UNAVAILABLE", "Tesseract or its English data is missing; room numbers were not read"},
    {Code::kPlanOcrRead, "PLAN_OCR_READ", "how many room numbers were read"},
    {Code::kPlanScaleBar, "PLAN_SCALE_BAR", "a graphic scale bar was read and gives the plan's scale"},
    {Code::kPlanSpaceRepaired, "PLAN_SPACE_REPAIRED", "a space outline that touched itself was reduced to its largest simple loop, or a hole touching the outline was dropped"},
    {Code::kPlanNorthArrow, "PLAN_NORTH_ARROW", "a north arrow was read; it decides between footprint orientations that fit equally well"},
    {Code::kPlanLabelsOutOfWalls, "PLAN_LABELS_OUT_OF_WALLS", "room labels whose blurred glyphs touched the walls were taken out of the wall image"},
    {Code::kPlanStairsCounted, "PLAN_STAIRS_COUNTED", "a staircase's treads were counted; the count gives the storey height unless it makes no storey (under 2.2 m or over 6 m)"},
    {Code::kPlanScaleFused, "PLAN_SCALE_FUSED", "the matched footprint's scales along the sheet's two axes were refined: the fit's, weighed by their standard errors with the rectified aspect and the scale bar (a warning when the bar is too far off the fit to count)"},
    {Code::kPlanSplitAtNecks, "PLAN_SPLIT_AT_NECKS", "a region whose parts, each wider than a door, meet through a neck narrower than a door was cut at the neck: two spaces joined through a door gap not closed"},
    {Code::kPlanDoorsInferred, "PLAN_DOORS_INFERRED", "rooms that showed no door were given one (every room has a door): beneath a sign hung on their wall to a corridor, or where that wall is palest; such doors carry a lower confidence"},
    {Code::kPlanElevators, "PLAN_ELEVATORS", "boxes crossed corner to corner (an X, as plans draw lifts and shafts) were each taken as one space, an elevator (a shaft under 2.5 m2), not the four triangles the cross parts; a lift whose door ran it into a larger space was closed along its box"},
    {Code::kPlanExitsMoved, "PLAN_EXITS_MOVED", "an exit found in the part of its gap that an exit sign hung over the outer wall leaves showing was moved beneath the sign"},
    {Code::kPlanSheetFromLines, "PLAN_SHEET_FROM_LINES", "no closed outline round the sheet was found; its four sides were found as long straight edges, each ending in a corner, with darker background beyond"},
    {Code::kPlanRegionFillsPicture, "PLAN_REGION_FILLS_PICTURE", "the line drawing of most ink reaches the picture's edge and nothing clear of the edge compares with it (none does, or none scores a tenth of it: a table or a plant beside a floor plan drawn to the edge): the picture is taken as the plan itself, cropped close to its walls or a scan, the paper taken to run on beyond its edge"},
    {Code::kPlanSheetTurned, "PLAN_SHEET_TURNED", "the sheet's text ran down its columns (a photo or scan taken sideways): the sheet was turned a quarter, the way that stands its largest words upright"},
    {Code::kPlanDrawnInColour, "PLAN_DRAWN_IN_COLOUR", "the drawing's lines are in a colour (walls drawn in dark red, brown or blue): that colour's line work, outweighing all neutral ink, was taken as ink, not as a signal colour"},
    {Code::kPlanFaintPartitions, "PLAN_FAINT_PARTITIONS", "free regions were cut along straight lines too faint for any pixel of them to be ink (partitions drawn as hairlines and blurred by the photo), each found as a dip along its whole run from wall to wall"},
    {Code::kPlanCorridorsJoined, "PLAN_CORRIDORS_JOINED", "a bridge wider than a door with a corridor on either side was opened again: a corridor's mouth the bridging had taken for a gap in the other's wall"},
    {Code::kPlanSheetFrame, "PLAN_SHEET_FRAME", "the quadrilateral found was a frame round the sheet; the sheet inside it was cut out"},
    {Code::kPlanPanelsCut, "PLAN_PANELS_CUT", "thin-line panels (legend, instructions) closed into the plan region outside the building's shell were cut off it"},
    {Code::kPlanSplitAtLabels, "PLAN_SPLIT_AT_LABELS", "a region holding several room labels was cut between them: a partition not drawn, or too faint to see"},
    {Code::kExportNotGeoreferenced, "EXPORT_NOT_GEOREFERENCED", "the model has no georeference: coordinates are written in the local frame, without a CRS"},
    {Code::kExportSpaceSkipped, "EXPORT_SPACE_SKIPPED", "a space whose polygon collapses at the written precision was left out of the export"},
    {Code::kExportOpeningSkipped, "EXPORT_OPENING_SKIPPED", "an opening that fits no wall face of its spaces was left out of the export"},
    {Code::kExportTextReplaced, "EXPORT_TEXT_REPLACED", "characters XML cannot carry (invalid UTF-8, control characters) were replaced by U+FFFD"},
    {Code::kExportNoFootprint, "EXPORT_NO_FOOTPRINT", "the building has no footprint: no exterior shell is written"},
    {Code::kExportOpeningNarrowed, "EXPORT_OPENING_NARROWED", "an opening wider than its wall face was narrowed to fit"},
    {Code::kExportNotCarried, "EXPORT_NOT_CARRIED", "elements the format has no place for were left out (e.g. windows in IndoorGML)"},
    {Code::kExportSpaceRepaired, "EXPORT_SPACE_REPAIRED", "a self-intersecting space polygon was made valid (its largest valid part) before it was written"},
};
}  // namespace

const char* CodeName(Code code) {
  for (const auto& c : kCodes)
    if (c.code == code) return c.name;
  return "UNKNOWN";
}

const char* CodeDescription(Code code) {
  for (const auto& c : kCodes)
    if (c.code == code) return c.description;
  return "";
}

const std::vector<Code>& AllCodes() {
  static const std::vector<Code> all = [] {
    std::vector<Code> v;
    for (const auto& c : kCodes) v.push_back(c.code);
    std::sort(v.begin(), v.end(), [](Code a, Code b) { return int(a) < int(b); });
    return v;
  }();
  return all;
}

void Report::Add(Finding f) {
  if (sink_) sink_(f);
  findings_.push_back(std::move(f));
}

void Report::Add(Code code, Severity severity, std::string stage, std::string element,
                 std::string message) {
  Add(Finding{code, severity, std::move(stage), std::move(element), std::move(message)});
}

size_t Report::Count(Code code) const {
  return std::count_if(findings_.begin(), findings_.end(),
                       [&](const Finding& f) { return f.code == code; });
}

size_t Report::CountSeverity(Severity s) const {
  return std::count_if(findings_.begin(), findings_.end(),
                       [&](const Finding& f) { return f.severity == s; });
}

void Report::Merge(const Report& other) {
  for (const auto& f : other.findings_) Add(f);
}

}  // namespace indoorkit
