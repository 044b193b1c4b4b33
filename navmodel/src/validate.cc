#include "indoorkit/navmodel/validate.h"

#include <cmath>
#include <map>
#include <set>

#include "indoorkit/navmodel/error.h"

namespace indoorkit {

void ValidateOptions::Check() const {
  IK_CHECK_GE(overlap_tolerance_m2, 0);
  IK_CHECK_GE(opening_wall_tolerance_m, 0);
  IK_CHECK_GE(footprint_tolerance_m, 0);
  IK_CHECK_GE(stair_height_tolerance_m, 0);
  IK_CHECK_GE(min_space_area_m2, 0);
}

namespace {

constexpr const char* kStage = "validate";

bool RingFinite(const Ring& r) {
  for (const auto& p : r)
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) return false;
  return true;
}

bool RingsTouch(const Ring& a, const Ring& b) {
  if (!Bounds(a).Intersects(Bounds(b))) return false;
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t j = 0; j < b.size(); ++j)
      if (SegmentsIntersect(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()]))
        return true;
  return false;
}

// Checks one ring; returns false if it is unusable for further checks.
bool CheckRing(const Ring& r, const std::string& element, const std::string& stage,
               const char* which, Report* report) {
  if (!RingFinite(r)) {
    report->Add(Code::kNonFiniteCoordinate, Severity::kError, stage, element,
                std::string(which) + " has a NaN or infinite coordinate");
    return false;
  }
  const Ring clean = RemoveDuplicateVertices(r, 1e-9);
  if (clean.size() != r.size())
    report->Add(Code::kRingDuplicatePoints, Severity::kError, stage, element,
                std::string(which) + " repeats a vertex (" +
                    std::to_string(r.size() - clean.size()) + " duplicates)");
  if (clean.size() < 3) {
    report->Add(Code::kRingTooFewPoints, Severity::kError, stage, element,
                std::string(which) + " has " + std::to_string(clean.size()) + " distinct vertices");
    return false;
  }
  if (RingSelfIntersects(clean)) {
    report->Add(Code::kRingSelfIntersection, Severity::kError, stage, element,
                std::string(which) + " intersects itself");
    return false;
  }
  return true;
}

}  // namespace

void ValidatePolygon(const Polygon& p, const std::string& element, const std::string& stage,
                     Report* report) {
  IK_CHECK(report);
  if (!CheckRing(p.outer, element, stage, "outer ring", report)) return;
  if (std::abs(SignedArea(p.outer)) < 1e-6) {
    report->Add(Code::kZeroArea, Severity::kError, stage, element, "outer ring has no area");
    return;
  }
  if (SignedArea(p.outer) < 0)
    report->Add(Code::kOuterRingClockwise, Severity::kError, stage, element,
                "outer ring is clockwise");
  for (size_t i = 0; i < p.holes.size(); ++i) {
    const std::string which = "hole " + std::to_string(i);
    if (!CheckRing(p.holes[i], element, stage, which.c_str(), report)) continue;
    if (SignedArea(p.holes[i]) > 0)
      report->Add(Code::kHoleCounterClockwise, Severity::kError, stage, element,
                  which + " is counter-clockwise");
    if (RingsTouch(p.outer, p.holes[i])) {
      report->Add(Code::kRingsIntersect, Severity::kError, stage, element,
                  which + " crosses or touches the outer ring");
    } else if (!PointInRing(p.holes[i][0], p.outer)) {
      report->Add(Code::kHoleOutsideOuter, Severity::kError, stage, element,
                  which + " lies outside the outer ring");
    }
    for (size_t j = 0; j < i; ++j)
      if (RingsTouch(p.holes[i], p.holes[j]) || PointInRing(p.holes[i][0], p.holes[j]) ||
          PointInRing(p.holes[j][0], p.holes[i]))
        report->Add(Code::kRingsIntersect, Severity::kError, stage, element,
                    which + " overlaps hole " + std::to_string(j));
  }
}

size_t ValidateBuilding(const Building& b, const ValidateOptions& opt, Report* report) {
  opt.Check();
  IK_CHECK(report);
  const size_t errors_before = report->CountSeverity(Severity::kError);
  std::set<std::string> ids;
  auto unique = [&](const std::string& id, const std::string& what) {
    if (id.empty()) {
      report->Add(Code::kDanglingReference, Severity::kError, kStage, what, what + " has an empty id");
      return;
    }
    if (!ids.insert(id).second)
      report->Add(Code::kDuplicateId, Severity::kError, kStage, what + ":" + id,
                  "id \"" + id + "\" is used more than once");
  };

  bool footprint_ok = false;
  if (!b.footprint.outer.empty()) {
    Report fp;
    ValidatePolygon(b.footprint, "footprint", kStage, &fp);
    footprint_ok = !fp.HasErrors();
    report->Merge(fp);
  }

  std::set<int> indices;
  for (const auto& s : b.storeys)
    if (!indices.insert(s.index).second)
      report->Add(Code::kStoreyDuplicateIndex, Severity::kError, kStage,
                  "storey:" + std::to_string(s.index), "storey index used twice");

  std::map<int, const Storey*> by_index;
  for (const auto& s : b.storeys) by_index[s.index] = &s;
  const Storey* prev = nullptr;
  for (const auto& [idx, s] : by_index) {
    const std::string se = "storey:" + std::to_string(idx);
    if (!(s->height_m > 0.5 && s->height_m < 20))
      report->Add(Code::kStoreyBadHeight, Severity::kError, kStage, se,
                  "height " + std::to_string(s->height_m) + " m is not plausible");
    if (prev && prev->elevation_m + prev->height_m > s->elevation_m + 1e-6)
      report->Add(Code::kStoreysOverlap, Severity::kError, kStage, se,
                  "storey " + std::to_string(prev->index) + " reaches above this floor");
    prev = s;
  }

  for (const auto& s : b.storeys) {
    std::map<std::string, const Space*> spaces;
    std::vector<const Space*> valid;
    for (const auto& sp : s.spaces) {
      unique(sp.id, "space");
      spaces[sp.id] = &sp;
      Report pr;
      const std::string el = "space:" + sp.id;
      ValidatePolygon(sp.polygon, el, kStage, &pr);
      report->Merge(pr);
      if (pr.HasErrors()) continue;
      valid.push_back(&sp);
      if (Area(sp.polygon) < opt.min_space_area_m2)
        report->Add(Code::kSpaceTooSmall, Severity::kWarning, kStage, el,
                    "area " + std::to_string(Area(sp.polygon)) + " m2 is below the minimum");
      if (footprint_ok) {
        for (const auto& v : sp.polygon.outer)
          if (!PointInPolygon(v, b.footprint) &&
              DistanceToBoundary(v, b.footprint) > opt.footprint_tolerance_m) {
            report->Add(Code::kSpaceOutsideFootprint, Severity::kError, kStage, el,
                        "vertex outside the footprint by " +
                            std::to_string(DistanceToBoundary(v, b.footprint)) + " m");
            break;
          }
      }
    }
    // Overlaps between spaces: bounding-box prefilter, then exact intersection area.
    std::vector<Box2> boxes;
    for (const auto* sp : valid) boxes.push_back(Bounds(sp->polygon));
    for (size_t i = 0; i < valid.size(); ++i)
      for (size_t j = i + 1; j < valid.size(); ++j) {
        if (!boxes[i].Intersects(boxes[j])) continue;
        const double a = IntersectionArea(valid[i]->polygon, valid[j]->polygon);
        if (a > opt.overlap_tolerance_m2)
          report->Add(Code::kSpacesOverlap, Severity::kError, kStage, "space:" + valid[i]->id,
                      "overlaps space " + valid[j]->id + " by " + std::to_string(a) + " m2");
      }

    std::map<std::string, const Wall*> walls;
    for (const auto& w : s.walls) {
      unique(w.id, "wall");
      walls[w.id] = &w;
      const std::string el = "wall:" + w.id;
      if (!(w.Length() > 1e-6) || !(w.thickness_m > 0))
        report->Add(Code::kWallDegenerate, Severity::kError, kStage, el,
                    "zero length or non-positive thickness");
      for (const auto* side : {&w.left_space, &w.right_space})
        if (!side->empty() && !spaces.count(*side))
          report->Add(Code::kDanglingReference, Severity::kError, kStage, el,
                      "names unknown space \"" + *side + "\"");
    }
    for (const auto& o : s.openings) {
      unique(o.id, "opening");
      const std::string el = "opening:" + o.id;
      if (!(o.width_m > 0) || !(o.height_m > 0))
        report->Add(Code::kOpeningBadSize, Severity::kError, kStage, el,
                    "width and height must be positive");
      for (const auto* sp : {&o.space_a, &o.space_b})
        if (!sp->empty() && !spaces.count(*sp))
          report->Add(Code::kOpeningUnknownSpace, Severity::kError, kStage, el,
                      "names unknown space \"" + *sp + "\"");
      if (o.wall.empty()) continue;
      auto it = walls.find(o.wall);
      if (it == walls.end()) {
        report->Add(Code::kOpeningUnknownWall, Severity::kError, kStage, el,
                    "names unknown wall \"" + o.wall + "\"");
        continue;
      }
      const Wall& w = *it->second;
      const double len = w.Length();
      if (len <= 1e-6) continue;
      const Vec2 dir = (w.end - w.start) / len;
      const Vec2 rel = o.centre - w.start;
      const double along = rel.dot(dir);
      const double across = std::abs(dir.x() * rel.y() - dir.y() * rel.x());
      if (across > opt.opening_wall_tolerance_m + w.thickness_m / 2 ||
          along < -opt.opening_wall_tolerance_m || along > len + opt.opening_wall_tolerance_m) {
        report->Add(Code::kOpeningOffWall, Severity::kError, kStage, el,
                    "centre is " + std::to_string(across) + " m off wall " + w.id);
      } else if (along - o.width_m / 2 < -opt.opening_wall_tolerance_m ||
                 along + o.width_m / 2 > len + opt.opening_wall_tolerance_m) {
        report->Add(Code::kOpeningWiderThanWall, Severity::kError, kStage, el,
                    "does not fit within wall " + w.id);
      }
    }
    for (const auto& st : s.stairs) {
      unique(st.id, "stair");
      const std::string el = "stair:" + st.id;
      auto it = spaces.find(st.space);
      if (it == spaces.end())
        report->Add(Code::kDanglingReference, Severity::kError, kStage, el,
                    "names unknown space \"" + st.space + "\"");
      else if (it->second->kind != SpaceKind::kStairs)
        report->Add(Code::kStairSpaceNotStairs, Severity::kWarning, kStage, el,
                    "space " + st.space + " is of kind " + SpaceKindName(it->second->kind));
      const Storey* from = b.FindStorey(st.from_storey);
      const Storey* to = b.FindStorey(st.to_storey);
      if (!from || !to || std::abs(st.to_storey - st.from_storey) != 1) {
        report->Add(Code::kStairBadStoreys, Severity::kError, kStage, el,
                    "joins storeys " + std::to_string(st.from_storey) + " and " +
                        std::to_string(st.to_storey));
        continue;
      }
      const Storey* lower = st.from_storey < st.to_storey ? from : to;
      const Storey* upper = lower == from ? to : from;
      const double rise = upper->elevation_m - lower->elevation_m;
      if (std::abs(st.steps * st.riser_m - rise) > opt.stair_height_tolerance_m)
        report->Add(Code::kStairHeightMismatch, Severity::kWarning, kStage, el,
                    std::to_string(st.steps) + " steps x " + std::to_string(st.riser_m) +
                        " m differs from the rise of " + std::to_string(rise) + " m");
    }
  }
  return report->CountSeverity(Severity::kError) - errors_before;
}

}  // namespace indoorkit
