#include "indoorkit/navmodel/evaluate.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <unordered_map>

#include "indoorkit/navmodel/error.h"

namespace indoorkit {

void EvalOptions::Check() const {
  IK_CHECK(iou_threshold > 0 && iou_threshold <= 1);
  IK_CHECK_GT(boundary_step_m, 0);
  IK_CHECK_GT(boundary_cap_m, 0);
  IK_CHECK_GT(door_radius_m, 0);
}

std::vector<int> HungarianAssign(const std::vector<std::vector<double>>& cost) {
  const int rows = int(cost.size());
  if (rows == 0) return {};
  const int cols = int(cost[0].size());
  if (cols == 0) return std::vector<int>(size_t(rows), -1);
  const int n = std::max(rows, cols);
  // Square padding with zero-cost dummies; classic O(n^3) potentials (Kuhn-Munkres).
  auto c = [&](int i, int j) -> double {
    return (i < rows && j < cols) ? cost[size_t(i)][size_t(j)] : 0.0;
  };
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(size_t(n) + 1, 0), v(size_t(n) + 1, 0);
  std::vector<int> p(size_t(n) + 1, 0), way(size_t(n) + 1, 0);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(size_t(n) + 1, inf);
    std::vector<bool> used(size_t(n) + 1, false);
    do {
      used[size_t(j0)] = true;
      const int i0 = p[size_t(j0)];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= n; ++j) {
        if (used[size_t(j)]) continue;
        const double cur = c(i0 - 1, j - 1) - u[size_t(i0)] - v[size_t(j)];
        if (cur < minv[size_t(j)]) {
          minv[size_t(j)] = cur;
          way[size_t(j)] = j0;
        }
        if (minv[size_t(j)] < delta) {
          delta = minv[size_t(j)];
          j1 = j;
        }
      }
      for (int j = 0; j <= n; ++j) {
        if (used[size_t(j)]) {
          u[size_t(p[size_t(j)])] += delta;
          v[size_t(j)] -= delta;
        } else {
          minv[size_t(j)] -= delta;
        }
      }
      j0 = j1;
    } while (p[size_t(j0)] != 0);
    do {
      const int j1 = way[size_t(j0)];
      p[size_t(j0)] = p[size_t(j1)];
      j0 = j1;
    } while (j0);
  }
  std::vector<int> assign(size_t(rows), -1);
  for (int j = 1; j <= n; ++j)
    if (p[size_t(j)] >= 1 && p[size_t(j)] <= rows && j <= cols) assign[size_t(p[size_t(j)] - 1)] = j - 1;
  return assign;
}

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

// Nearest-segment queries on a uniform grid whose cell equals the distance cap.
class SegmentGrid {
 public:
  explicit SegmentGrid(double cell) : cell_(cell) {}
  void Add(const Vec2& a, const Vec2& b) {
    const size_t id = segs_.size();
    segs_.push_back({a, b});
    const Box2 box = Bounds(Ring{a, b});
    for (long x = Key(box.min.x()); x <= Key(box.max.x()); ++x)
      for (long y = Key(box.min.y()); y <= Key(box.max.y()); ++y) cells_[Hash(x, y)].push_back(id);
  }
  double Nearest(const Vec2& p, double cap) const {
    double best = cap;
    const long cx = Key(p.x()), cy = Key(p.y());
    for (long x = cx - 1; x <= cx + 1; ++x)
      for (long y = cy - 1; y <= cy + 1; ++y) {
        auto it = cells_.find(Hash(x, y));
        if (it == cells_.end()) continue;
        for (size_t id : it->second)
          best = std::min(best, DistancePointSegment(p, segs_[id].first, segs_[id].second));
      }
    return best;
  }

 private:
  long Key(double v) const { return long(std::floor(v / cell_)); }
  static long long Hash(long x, long y) { return (static_cast<long long>(x) << 32) ^ (y & 0xffffffffLL); }
  double cell_;
  std::vector<std::pair<Vec2, Vec2>> segs_;
  std::unordered_map<long long, std::vector<size_t>> cells_;
};

template <typename F>
void ForEachEdge(const Polygon& p, F f) {
  auto ring = [&](const Ring& r) {
    for (size_t i = 0; i < r.size(); ++i) f(r[i], r[(i + 1) % r.size()]);
  };
  ring(p.outer);
  for (const auto& h : p.holes) ring(h);
}

bool ValidForScoring(const Polygon& p) {
  if (p.outer.size() < 3 || Area(p) <= 0) return false;
  for (const auto& v : p.outer)
    if (!std::isfinite(v.x()) || !std::isfinite(v.y())) return false;
  return !RingSelfIntersects(p.outer);
}

// The median (the lower of the two middle values where their count is even); NaN if empty.
double LowerMedian(std::vector<double> v) {
  if (v.empty()) return kNaN;
  const auto mid = v.begin() + std::ptrdiff_t((v.size() - 1) / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

bool IsDoor(const Opening& o) { return o.kind == OpeningKind::kDoor || o.kind == OpeningKind::kExit; }

std::string NormaliseRef(std::string s) {
  std::string out;
  for (char c : s)
    if (!std::isspace(static_cast<unsigned char>(c))) out += char(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

EvalResult Evaluate(const Building& truth, const Building& pred_in, const EvalOptions& opt,
                    Report* report) {
  opt.Check();
  EvalResult res;
  res.georeferenced = truth.georeference.has_value() && pred_in.georeference.has_value();
  if (!res.georeferenced && report)
    report->Add(Code::kEvalNoGeoreference, Severity::kInfo, "eval", "",
                "a model is not georeferenced: frames taken as equal, georeference metrics unavailable");

  // The prediction in the truth's local frame.
  auto to_truth = [&](const Vec2& p) -> Vec2 {
    if (!res.georeferenced) return p;
    return truth.georeference->LocalFromWgs84(pred_in.georeference->Wgs84FromLocal(p));
  };
  auto poly_to_truth = [&](const Polygon& p) {
    Polygon out;
    for (const auto& v : p.outer) out.outer.push_back(to_truth(v));
    for (const auto& h : p.holes) {
      out.holes.emplace_back();
      for (const auto& v : h) out.holes.back().push_back(to_truth(v));
    }
    return out;
  };

  double sq_sum = 0;
  size_t samples = 0;
  double iou_sum = 0;
  int kind_ok = 0, ref_ok = 0, shown_ref_ok = 0;
  const std::set<std::string> shown(opt.refs_shown.begin(), opt.refs_shown.end());
  double door_err_sum = 0;
  double height_err = kNaN, height_err_stairs = kNaN;
  double view_err_sum = 0, facing_err_sum = 0;
  std::vector<std::pair<Vec2, Vec2>> centroid_pairs;  // truth, pred
  std::vector<double> pair_weights, pair_iou;

  res.storeys_true = int(truth.storeys.size());
  for (const auto& ts : truth.storeys) {
    const Storey* ps = pred_in.FindStorey(ts.index);
    if (!ps && truth.storeys.size() == 1 && pred_in.storeys.size() == 1) ps = &pred_in.storeys[0];
    if (!ps && opt.predicted_storeys_only) {
      --res.storeys_true;
      continue;
    }
    res.spaces.true_count += int(ts.spaces.size());
    for (const auto& sp : ts.spaces) ++res.spaces.true_by_kind[size_t(sp.kind)];
    for (const auto& sp : ts.spaces)
      if (!sp.ref.empty()) {
        ++res.spaces.true_with_ref;
        if (shown.count(sp.id)) ++res.spaces.true_with_shown_ref;
      }
    int true_doors = 0;
    for (const auto& o : ts.openings)
      if (IsDoor(o)) ++true_doors;
    res.doors.true_count += true_doors;
    if (!ps) {
      if (report)
        report->Add(Code::kEvalStoreyUnmatched, Severity::kWarning, "eval",
                    "storey:" + std::to_string(ts.index), "no predicted storey with this index");
      res.spaces.missed_absent += int(ts.spaces.size());
      // Every boundary sample of this storey is at the cap.
      for (const auto& sp : ts.spaces)
        ForEachEdge(sp.polygon, [&](const Vec2& a, const Vec2& b) {
          const size_t k = std::max<size_t>(1, size_t(std::ceil((b - a).norm() / opt.boundary_step_m)));
          sq_sum += double(k) * opt.boundary_cap_m * opt.boundary_cap_m;
          samples += k;
        });
      continue;
    }
    ++res.storeys_matched;
    const double he = std::abs(ps->height_m - ts.height_m);
    height_err = std::isnan(height_err) ? he : std::max(height_err, he);
    if (!ts.stairs.empty()) height_err_stairs = std::isnan(height_err_stairs) ? he : std::max(height_err_stairs, he);
    if (ts.viewpoint) {
      ++res.viewpoints_true;
      if (ps->viewpoint) {
        ++res.viewpoints_found;
        view_err_sum += (to_truth(ps->viewpoint->position) - ts.viewpoint->position).norm();
        const double df = std::fmod(std::abs(ps->viewpoint->facing_deg - ts.viewpoint->facing_deg), 360.0);
        facing_err_sum += std::min(df, 360.0 - df);
      }
    }

    std::vector<Polygon> pp;
    std::vector<const Space*> psp;
    for (const auto& sp : ps->spaces) {
      Polygon p = poly_to_truth(sp.polygon);
      if (!ValidForScoring(p)) {
        if (report)
          report->Add(Code::kEvalInvalidPrediction, Severity::kWarning, "eval", "space:" + sp.id,
                      "invalid polygon scored as empty");
        p = Polygon{};
      }
      pp.push_back(std::move(p));
      psp.push_back(&sp);
    }
    res.spaces.pred_count += int(pp.size());
    const size_t nt = ts.spaces.size(), np = pp.size();
    std::vector<std::vector<double>> iou(nt, std::vector<double>(np, 0.0));
    std::vector<Box2> pbox(np);
    for (size_t j = 0; j < np; ++j) pbox[j] = Bounds(pp[j]);
    for (size_t i = 0; i < nt; ++i) {
      const Box2 tb = Bounds(ts.spaces[i].polygon);
      for (size_t j = 0; j < np; ++j)
        if (!pp[j].outer.empty() && tb.Intersects(pbox[j]))
          iou[i][j] = IntersectionOverUnion(ts.spaces[i].polygon, pp[j]);
    }
    std::vector<std::vector<double>> cost(nt, std::vector<double>(np));
    for (size_t i = 0; i < nt; ++i)
      for (size_t j = 0; j < np; ++j) cost[i][j] = 1.0 - iou[i][j];
    const auto assign = HungarianAssign(cost);
    // Intersection areas from the IoU and the two areas: I = IoU (A + B) / (1 + IoU).
    std::vector<double> ta(nt), pa(np);
    for (size_t i = 0; i < nt; ++i) ta[i] = Area(ts.spaces[i].polygon);
    for (size_t j = 0; j < np; ++j) pa[j] = pp[j].outer.empty() ? 0.0 : Area(pp[j]);
    auto inter = [&](size_t i, size_t j) { return iou[i][j] * (ta[i] + pa[j]) / (1.0 + iou[i][j]); };
    // How many true spaces each predicted space holds at least half of.
    std::vector<int> halves_held(np, 0);
    for (size_t i = 0; i < nt; ++i)
      for (size_t j = 0; j < np; ++j)
        if (iou[i][j] > 0 && inter(i, j) >= 0.5 * ta[i]) ++halves_held[j];
    for (size_t i = 0; i < nt; ++i) {
      const int j = i < assign.size() ? assign[i] : -1;
      const double v = j >= 0 ? iou[i][size_t(j)] : 0;
      iou_sum += v;
      const bool matched = j >= 0 && v >= opt.iou_threshold;
      if (!matched) {
        bool merged = false, poor = false;
        int inside = 0;
        for (size_t q = 0; q < np; ++q) {
          if (iou[i][q] <= 0) continue;
          const double a = inter(i, q);
          if (a >= 0.5 * ta[i] && halves_held[q] >= 2) merged = true;  // it and another
          if (pa[q] > 0 && a >= 0.5 * pa[q]) ++inside;
          if (iou[i][q] >= 0.25) poor = true;
        }
        if (merged) ++res.spaces.missed_merged;
        else if (inside >= 2) ++res.spaces.missed_split;
        else if (poor) ++res.spaces.missed_poor;
        else ++res.spaces.missed_absent;
      }
      if (matched) {
        ++res.spaces.matched;
        const Space& t = ts.spaces[i];
        ++res.spaces.matched_by_kind[size_t(t.kind)];
        const Space& p = *psp[size_t(j)];
        if (t.kind == p.kind) ++kind_ok;
        if (!t.ref.empty() && NormaliseRef(t.ref) == NormaliseRef(p.ref)) {
          ++ref_ok;
          if (shown.count(t.id)) ++shown_ref_ok;
        }
        if (!NormaliseRef(p.ref).empty()) ++res.spaces.pred_with_ref;
        centroid_pairs.push_back({Centroid(t.polygon), Centroid(pp[size_t(j)])});
        pair_weights.push_back(Area(t.polygon));
        pair_iou.push_back(v);
      }
    }

    SegmentGrid grid(opt.boundary_cap_m);
    for (const auto& p : pp) ForEachEdge(p, [&](const Vec2& a, const Vec2& b) { grid.Add(a, b); });
    for (const auto& sp : ts.spaces)
      ForEachEdge(sp.polygon, [&](const Vec2& a, const Vec2& b) {
        const double len = (b - a).norm();
        const size_t k = std::max<size_t>(1, size_t(std::ceil(len / opt.boundary_step_m)));
        for (size_t s = 0; s < k; ++s) {
          const Vec2 q = a + (b - a) * ((double(s) + 0.5) / double(k));
          const double d = grid.Nearest(q, opt.boundary_cap_m);
          sq_sum += d * d;
          ++samples;
        }
      });

    // Doors: Hungarian on centre distances, matched within the radius.
    std::vector<Vec2> td, pd;
    for (const auto& o : ts.openings)
      if (IsDoor(o)) td.push_back(o.centre);
    for (const auto& o : ps->openings)
      if (IsDoor(o)) pd.push_back(to_truth(o.centre));
    res.doors.pred_count += int(pd.size());
    if (!td.empty() && !pd.empty()) {
      std::vector<std::vector<double>> dc(td.size(), std::vector<double>(pd.size()));
      for (size_t i = 0; i < td.size(); ++i)
        for (size_t j = 0; j < pd.size(); ++j) {
          const double d = (td[i] - pd[j]).norm();
          dc[i][j] = d <= opt.door_radius_m ? d : 1e6;
        }
      const auto da = HungarianAssign(dc);
      for (size_t i = 0; i < td.size(); ++i)
        if (da[i] >= 0 && dc[i][size_t(da[i])] <= opt.door_radius_m) {
          ++res.doors.matched;
          door_err_sum += dc[i][size_t(da[i])];
        }
    }
  }

  auto& s = res.spaces;
  s.recall = s.true_count ? double(s.matched) / s.true_count : kNaN;
  s.precision = s.pred_count ? double(s.matched) / s.pred_count : 0.0;
  s.mean_iou = s.true_count ? iou_sum / s.true_count : kNaN;
  s.kind_accuracy = s.matched ? double(kind_ok) / s.matched : kNaN;
  s.ref_accuracy = s.true_with_ref ? double(ref_ok) / s.true_with_ref : kNaN;
  s.shown_ref_accuracy = s.true_with_shown_ref ? double(shown_ref_ok) / s.true_with_shown_ref : kNaN;
  s.ref_precision = s.pred_with_ref ? double(ref_ok) / s.pred_with_ref : kNaN;
  res.boundary_rms_m = samples ? std::sqrt(sq_sum / double(samples)) : kNaN;
  res.storey_height_error_m = height_err;
  res.storey_height_error_stairs_m = height_err_stairs;
  res.viewpoint_error_m = res.viewpoints_found ? view_err_sum / res.viewpoints_found : kNaN;
  res.viewpoint_facing_error_deg = res.viewpoints_found ? facing_err_sum / res.viewpoints_found : kNaN;
  auto& d = res.doors;
  d.recall = d.true_count ? double(d.matched) / d.true_count : kNaN;
  d.precision = d.pred_count ? double(d.matched) / d.pred_count : kNaN;
  d.mean_error_m = d.matched ? door_err_sum / d.matched : kNaN;

  res.centroid_error_m = kNaN;
  res.rotation_error_deg = kNaN;
  if (res.georeferenced) {
    if (!truth.footprint.outer.empty() && !pred_in.footprint.outer.empty())
      res.centroid_error_m =
          (Centroid(truth.footprint) - Centroid(poly_to_truth(pred_in.footprint))).norm();
    // Rotation: weighted 2D Kabsch on matched space centroids when they spread enough,
    // otherwise the footprints' dominant wall axes (modulo 90 degrees). Centroid error: the
    // median offset of those matched spaces, else the footprints' centroids.
    // Only spaces matched well (IoU >= 0.8) where there are three or more: a corridor
    // matched to a part of itself at IoU 0.5 has its centroid metres off with the georeference
    // exact, and as the largest space it carried the mean (seeds 14, 17 and 19 read 3-3.7 m).
    const size_t well = size_t(std::count_if(pair_iou.begin(), pair_iou.end(), [](double v) { return v >= 0.8; }));
    if (well >= 3)
      for (size_t i = 0; i < pair_iou.size(); ++i)
        if (pair_iou[i] < 0.8) pair_weights[i] = 0;
    double wsum = 0;
    Vec2 ct(0, 0), cp(0, 0);
    for (size_t i = 0; i < centroid_pairs.size(); ++i) {
      wsum += pair_weights[i];
      ct += pair_weights[i] * centroid_pairs[i].first;
      cp += pair_weights[i] * centroid_pairs[i].second;
    }
    double spread = 0;
    if (wsum > 0) {
      ct /= wsum;
      cp /= wsum;
      double sxx = 0, sxy = 0;
      for (size_t i = 0; i < centroid_pairs.size(); ++i) {
        const Vec2 a = centroid_pairs[i].first - ct, b = centroid_pairs[i].second - cp;
        sxx += pair_weights[i] * a.dot(b);
        sxy += pair_weights[i] * (a.x() * b.y() - a.y() * b.x());
        if (pair_weights[i] > 0) spread = std::max(spread, a.norm());
      }
      if (centroid_pairs.size() >= 3 && spread > 2.0) {
        res.rotation_error_deg = std::abs(std::atan2(sxy, sxx)) * 180.0 / M_PI;
        // Where the plan's own content lies: the offset of the matched spaces (of those that
        // count), its median along each axis, one vote a space. A predicted footprint copied
        // from OSM would only measure OSM's digitising. (The area-weighted mean let one long
        // corridor matched at IoU 0.81, its centroid 4.9 m off where an end was cut off, read
        // 1.03 m for a world whose rooms all sit within 0.2 m: seed 15.)
        std::vector<double> dx, dy;
        for (size_t i = 0; i < centroid_pairs.size(); ++i)
          if (pair_weights[i] > 0) {
            dx.push_back(centroid_pairs[i].second.x() - centroid_pairs[i].first.x());
            dy.push_back(centroid_pairs[i].second.y() - centroid_pairs[i].first.y());
          }
        res.centroid_error_m = Vec2(LowerMedian(dx), LowerMedian(dy)).norm();
      }
    }
    if (std::isnan(res.rotation_error_deg) && !truth.footprint.outer.empty() &&
        !pred_in.footprint.outer.empty()) {
      double diff = std::abs(DominantAxisRad(truth.footprint.outer) - DominantAxisRad(poly_to_truth(pred_in.footprint).outer));
      diff = std::fmod(diff, M_PI / 2);
      res.rotation_error_deg = std::min(diff, M_PI / 2 - diff) * 180.0 / M_PI;
    }
  }
  return res;
}

std::string EvalResultToJson(const EvalResult& r) {
  using nlohmann::json;
  auto num = [](double v) -> json { return std::isfinite(v) ? json(v) : json(nullptr); };
  json by_kind = json::object();  // the kinds the truth has
  for (int k = 0; k < kSpaceKindCount; ++k)
    if (r.spaces.true_by_kind[size_t(k)] > 0)
      by_kind[SpaceKindName(SpaceKind(k))] = {{"true", r.spaces.true_by_kind[size_t(k)]},
                                              {"matched", r.spaces.matched_by_kind[size_t(k)]}};
  json j = {
      {"spaces",
       {{"true_count", r.spaces.true_count},
        {"pred_count", r.spaces.pred_count},
        {"matched", r.spaces.matched},
        {"recall", num(r.spaces.recall)},
        {"precision", num(r.spaces.precision)},
        {"mean_iou", num(r.spaces.mean_iou)},
        {"kind_accuracy", num(r.spaces.kind_accuracy)},
        {"true_with_ref", r.spaces.true_with_ref},
        {"ref_accuracy", num(r.spaces.ref_accuracy)},
        {"true_with_shown_ref", r.spaces.true_with_shown_ref},
        {"shown_ref_accuracy", num(r.spaces.shown_ref_accuracy)},
        {"pred_with_ref", r.spaces.pred_with_ref},
        {"ref_precision", num(r.spaces.ref_precision)},
        {"missed", {{"merged", r.spaces.missed_merged}, {"split", r.spaces.missed_split},
                    {"poor", r.spaces.missed_poor}, {"absent", r.spaces.missed_absent}}},
        {"by_kind", by_kind}}},
      {"boundary_rms_m", num(r.boundary_rms_m)},
      {"georeferenced", r.georeferenced},
      {"centroid_error_m", num(r.centroid_error_m)},
      {"rotation_error_deg", num(r.rotation_error_deg)},
      {"storey_height_error_m", num(r.storey_height_error_m)},
      {"storey_height_error_stairs_m", num(r.storey_height_error_stairs_m)},
      {"viewpoint",
       {{"true_count", r.viewpoints_true},
        {"found", r.viewpoints_found},
        {"error_m", num(r.viewpoint_error_m)},
        {"facing_error_deg", num(r.viewpoint_facing_error_deg)}}},
      {"doors",
       {{"true_count", r.doors.true_count},
        {"pred_count", r.doors.pred_count},
        {"matched", r.doors.matched},
        {"recall", num(r.doors.recall)},
        {"precision", num(r.doors.precision)},
        {"mean_error_m", num(r.doors.mean_error_m)}}},
      {"storeys_true", r.storeys_true},
      {"storeys_matched", r.storeys_matched}};
  return j.dump(1);
}

}  // namespace indoorkit
