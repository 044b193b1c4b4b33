#pragma once
/// \brief Data-quality findings with stable codes (the catalogue is docs/report-codes.md).
///
/// Usage:
/// \code
///   indoorkit::Report report;
///   ValidateBuilding(building, {}, &report);
///   for (const auto& f : report.findings()) std::cout << f.code << " " << f.message << "\n";
/// \endcode
#include <functional>
#include <string>
#include <vector>

namespace indoorkit {

enum class Severity { kInfo, kWarning, kError };
const char* SeverityName(Severity s);

/// Stable numeric codes. Never renumber; add new ones at the end of their range.
/// 1xx ring, 2xx polygon, 3xx space layout, 4xx openings, 5xx ids and references,
/// 6xx stairs, 7xx storeys, 8xx georeference, 9xx navigation graph, 10xx OSM input, 11xx native file,
/// 12xx generator, 13xx evaluation, 14xx plan pipeline, 15xx export.
enum class Code : int {
  kRingTooFewPoints = 101,
  kRingDuplicatePoints = 102,
  kRingNotClosed = 103,
  kRingSelfIntersection = 104,
  kNonFiniteCoordinate = 105,
  kOuterRingClockwise = 201,
  kHoleCounterClockwise = 202,
  kHoleOutsideOuter = 203,
  kRingsIntersect = 204,
  kZeroArea = 205,
  kSpacesOverlap = 301,
  kSpaceOutsideFootprint = 302,
  kSpaceTooSmall = 303,
  kOpeningOffWall = 401,
  kOpeningWiderThanWall = 402,
  kOpeningUnknownWall = 403,
  kOpeningUnknownSpace = 404,
  kOpeningBadSize = 405,
  kWallDegenerate = 406,
  kDuplicateId = 501,
  kDanglingReference = 502,
  kStairHeightMismatch = 601,
  kStairSpaceNotStairs = 602,
  kStairBadStoreys = 603,
  kStoreyBadHeight = 701,
  kStoreysOverlap = 702,
  kStoreyDuplicateIndex = 703,
  kGeoreferenceInvalid = 801,
  kGraphSpaceUnreachable = 901,
  kGraphDoorUnplaced = 902,
  kGraphSpaceDisconnected = 903,
  kGraphNoCentreline = 904,
  kGraphStairsUnlinked = 905,
  kOsmMissingNode = 1001,
  kOsmUnclosedRing = 1002,
  kOsmMissingMember = 1003,
  kOsmDegenerateRing = 1004,
  kOsmRoleMismatch = 1005,
  kOsmNoBuildings = 1006,
  kOsmIndoorOutlineUsed = 1007,
  kOsmBadCoordinate = 1008,
  kOsmRingRepaired = 1009,
  kOsmNestedOuter = 1010,
  kNativeUnknownField = 1101,
  kGeneratorRetry = 1201,
  kEvalNoGeoreference = 1301,
  kEvalStoreyUnmatched = 1302,
  kEvalInvalidPrediction = 1303,
  kPlanNoSheetQuad = 1401,
  kPlanNoBuilding = 1402,
  kPlanNotGeoreferenced = 1403,
  kPlanWallsBridged = 1404,
  kPlanSpaceDropped = 1405,
  kPlanNoYouAreHere = 1406,
  kPlanRunnerUp = 1407,
  kPlanStoreyHeightAssumed = 1408,
  kPlanScaleEstimated = 1409,
  kPlanCourtyard = 1410,
  kPlanOcrUnavailable = 1411,
  kPlanOcrRead = 1412,
  kPlanScaleBar = 1413,
  kPlanSpaceRepaired = 1414,
  kPlanNorthArrow = 1415,
  kPlanSheetFrame = 1416,
  kPlanPanelsCut = 1417,
  kPlanSplitAtLabels = 1418,
  kPlanLabelsOutOfWalls = 1419,
  kPlanStairsCounted = 1420,
  kPlanScaleFused = 1421,
  kPlanSplitAtNecks = 1422,
  kPlanDoorsInferred = 1423,
  kPlanElevators = 1424,
  kPlanCorridorsJoined = 1425,
  kPlanExitsMoved = 1426,
  kPlanSheetFromLines = 1427,
  kPlanRegionFillsPicture = 1428,
  kPlanSheetTurned = 1429,
  kPlanDrawnInColour = 1430,
  kPlanFaintPartitions = 1431,
  kExportNotGeoreferenced = 1501,
  kExportSpaceSkipped = 1502,
  kExportOpeningSkipped = 1503,
  kExportTextReplaced = 1504,
  kExportNoFootprint = 1505,
  kExportOpeningNarrowed = 1506,
  kExportNotCarried = 1507,
  kExportSpaceRepaired = 1508,
};

/// Short stable name of a code ("RING_SELF_INTERSECTION"); "UNKNOWN" if not in the catalogue.
const char* CodeName(Code code);
/// One-line description of what a code means.
const char* CodeDescription(Code code);
/// Every code in the catalogue, in numeric order (tests check the docs list them all).
const std::vector<Code>& AllCodes();

struct Finding {
  Code code = Code::kRingTooFewPoints;
  Severity severity = Severity::kWarning;
  std::string stage;    ///< "validate", "osm", "generator", ...
  std::string element;  ///< id of the element concerned ("space:s0.12", "way:42"), may be empty
  std::string message;  ///< one line, human readable
};

/// Collects findings. A sink may be installed to see them as they arrive (libosmium's
/// ProblemReporter); findings are kept in order of arrival.
class Report {
 public:
  using Sink = std::function<void(const Finding&)>;

  void Add(Finding f);
  void Add(Code code, Severity severity, std::string stage, std::string element,
           std::string message);
  void SetSink(Sink sink) { sink_ = std::move(sink); }

  const std::vector<Finding>& findings() const { return findings_; }
  size_t Count(Code code) const;
  size_t CountSeverity(Severity s) const;
  bool HasErrors() const { return CountSeverity(Severity::kError) > 0; }
  bool empty() const { return findings_.empty(); }
  void Clear() { findings_.clear(); }
  /// Appends another report's findings.
  void Merge(const Report& other);

 private:
  std::vector<Finding> findings_;
  Sink sink_;
};

}  // namespace indoorkit
