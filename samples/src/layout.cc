#include "layout.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <unordered_map>

#include "indoorkit/navmodel/error.h"

namespace indoorkit::samples::internal {

namespace {

enum : int { kOutside = 0, kWall = 1, kFree = 2, kCorridorTmp = 3, kFirstSpace = 10 };

int Px(double m) { return int(std::lround(m / kRes)); }
double M(int px) { return px * kRes; }

struct Wing {
  IRect r;
  bool horizontal;  // long axis along x
};

struct WallRec {
  IRect r;
  bool horizontal;  // long axis along x
};

struct Fixed {  // a rectangle fixed on every storey (stairs, elevator)
  IRect r;
  SpaceKind kind;
  StairDrawing drawing;  // for stairs, in metres
  std::vector<WallRec> walls;
};

// Localised names.
struct Names {
  std::vector<std::string> rooms_small, rooms_large;
  std::string stairs, elevator, lobby, shaft;
};
Names NamesFor(const std::string& lang) {
  if (lang == "de")
    return {{"WC", "Lager", "Technik", "Putzraum", "Archiv"},
            {"Büro", "Besprechung", "Küche", "Labor", "Seminarraum", "Bibliothek", "Sekretariat"},
            "Treppenhaus", "Aufzug", "Foyer", "Schacht"};
  if (lang == "fr")
    return {{"WC", "Réserve", "Local technique", "Archives"},
            {"Bureau", "Réunion", "Cuisine", "Salle de cours", "Bibliothèque", "Accueil"},
            "Escalier", "Ascenseur", "Hall", "Gaine"};
  if (lang == "ru")
    return {{"Санузел", "Склад", "Щитовая", "Архив"},
            {"Кабинет", "Переговорная", "Кухня", "Класс", "Библиотека", "Приёмная"},
            "Лестница", "Лифт", "Вестибюль", "Шахта"};
  return {{"WC", "Storage", "Plant", "Cleaner", "Archive"},
          {"Office", "Meeting", "Kitchen", "Lab", "Classroom", "Library", "Reception"},
          "Stairs", "Lift", "Lobby", "Shaft"};
}

void Paint(cv::Mat1i& lab, IRect r, int from, int to) {
  r.x0 = std::max(r.x0, 0);
  r.y0 = std::max(r.y0, 0);
  r.x1 = std::min(r.x1, lab.cols);
  r.y1 = std::min(r.y1, lab.rows);
  for (int y = r.y0; y < r.y1; ++y) {
    int* row = lab[y];
    for (int x = r.x0; x < r.x1; ++x)
      if (from < 0 || row[x] == from) row[x] = to;
  }
}

}  // namespace

// ------------------------------------------------------------------ tracing

std::vector<Polygon> TraceLabel(const cv::Mat1i& lab, int label, IRect roi) {
  roi.x0 = std::max(roi.x0 - 1, 0);
  roi.y0 = std::max(roi.y0 - 1, 0);
  roi.x1 = std::min(roi.x1 + 1, lab.cols);
  roi.y1 = std::min(roi.y1 + 1, lab.rows);
  auto in = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < lab.cols && y < lab.rows && lab(y, x) == label;
  };
  // Directed boundary edges on the pixel-corner lattice, inside on the left (y up).
  // Direction codes: 0 +x, 1 +y, 2 -x, 3 -y.
  auto key = [](int x, int y) { return (int64_t(x) << 32) | uint32_t(y); };
  std::unordered_map<int64_t, std::vector<int>> out;  // start vertex -> directions
  size_t edges = 0;
  for (int y = roi.y0; y < roi.y1; ++y)
    for (int x = roi.x0; x < roi.x1; ++x) {
      if (!in(x, y)) continue;
      if (!in(x, y - 1)) { out[key(x, y)].push_back(0); ++edges; }
      if (!in(x + 1, y)) { out[key(x + 1, y)].push_back(1); ++edges; }
      if (!in(x, y + 1)) { out[key(x + 1, y + 1)].push_back(2); ++edges; }
      if (!in(x - 1, y)) { out[key(x, y + 1)].push_back(3); ++edges; }
    }
  const int dx[4] = {1, 0, -1, 0}, dy[4] = {0, 1, 0, -1};
  std::vector<Ring> rings;
  // Deterministic start order: sorted keys.
  std::vector<int64_t> starts;
  starts.reserve(out.size());
  for (const auto& kv : out) starts.push_back(kv.first);
  std::sort(starts.begin(), starts.end());
  for (int64_t s : starts) {
    while (!out[s].empty()) {
      int x = int(s >> 32), y = int(int32_t(s & 0xffffffff));
      int dir = out[s].back();
      out[s].pop_back();
      Ring ring;
      const int sx = x, sy = y;
      int prev_dir = -1;
      for (size_t guard = 0; guard <= edges; ++guard) {
        if (dir != prev_dir) ring.emplace_back(M(x), M(y));
        prev_dir = dir;
        x += dx[dir];
        y += dy[dir];
        if (x == sx && y == sy) break;
        auto& cand = out[key(x, y)];
        // Prefer a left turn, then straight, then right: keeps 4-connected regions apart.
        int next = -1;
        for (int turn : {1, 0, 3}) {
          const int d = (dir + turn) % 4;
          auto it = std::find(cand.begin(), cand.end(), d);
          if (it != cand.end()) {
            next = d;
            cand.erase(it);
            break;
          }
        }
        if (next < 0) break;
        dir = next;
      }
      ring = RemoveCollinearVertices(ring, 1e-9);
      if (ring.size() >= 3) rings.push_back(std::move(ring));
    }
  }
  std::vector<Polygon> polys;
  std::vector<Ring> holes;
  for (auto& r : rings) {
    if (SignedArea(r) > 0) polys.push_back(Polygon{std::move(r), {}});
    else holes.push_back(std::move(r));
  }
  for (auto& h : holes) {
    // The smallest outer ring containing the hole's first vertex shifted inward.
    int best = -1;
    double best_a = 1e300;
    const Vec2 probe = h[0] + Vec2(1e-6, 1e-6);
    for (size_t i = 0; i < polys.size(); ++i) {
      const double a = SignedArea(polys[i].outer);
      if (a < best_a && PointInRing(probe, polys[i].outer)) {
        best_a = a;
        best = int(i);
      }
    }
    if (best >= 0) polys[size_t(best)].holes.push_back(std::move(h));
  }
  return polys;
}

// ------------------------------------------------------------------ layout

namespace {

class LayoutMaker {
 public:
  LayoutMaker(Rng& rng, const LayoutRequest& req, Report* report)
      : rng_(rng), req_(req), report_(report), names_(NamesFor(req.language)) {}

  BuildingLayout Make();

 private:
  void ChooseShape();
  void MakeFootprint();
  void MakeCorridors();
  void PlaceFixed(int count, bool elevator);
  void MakeStorey(int index, StoreyLayout* out);

  // Per-storey helpers.
  void PaintCorridors(cv::Mat1i& lab);
  void SplitRooms(cv::Mat1i& lab, Rng& rng);
  void SplitComponent(cv::Mat1i& lab, const cv::Mat1i& cc, int id, IRect bbox, Rng& rng, int depth);
  int CorridorSide(const cv::Mat1i& lab, IRect bbox, bool horizontal) const;

  Rng& rng_;
  LayoutRequest req_;
  Report* report_;
  Names names_;

  BuildingLayout out_;
  int margin_ = 16;
  int te_ = 8, tc_ = 4, tp_ = 2, c_ = 40, r_ = 100;
  std::vector<Wing> wings_;
  std::vector<IRect> holes_;  // carved from the wings (courtyard)
  IRect notch_;
  int W_ = 0, H_ = 0;
  cv::Mat1b footprint_, inner_, midline_;
  std::vector<Wing> corridors_;
  std::vector<WallRec> corridor_walls_;
  std::vector<Fixed> fixed_;
  std::vector<WallRec> storey_walls_;  // walls painted on the storey being made
};

void LayoutMaker::ChooseShape() {
  static const std::vector<std::string> kShapes = {"rect", "rect", "L", "U", "T", "E", "courtyard", "ring"};
  out_.shape = req_.shape.empty() ? rng_.Pick(kShapes) : req_.shape;
  te_ = 2 * rng_.I(3, 5);          // 0.30 .. 0.50 m, even for an exact midline
  tc_ = rng_.I(4, 5);              // 0.20 .. 0.25 m corridor and stair walls
  tp_ = rng_.I(2, 3);              // 0.10 .. 0.15 m partitions
  c_ = Px(rng_.U(1.8, 2.6));
  r_ = Px(rng_.U(4.2, 6.5));
  const bool ring = out_.shape == "ring";
  const bool single = !ring && out_.shape != "courtyard" && rng_.B(0.3);
  out_.loading = ring ? "ring" : single ? "single" : "double";
  out_.exterior_wall_m = M(te_);
  const int d = single ? 2 * te_ + r_ + c_ + tc_ : 2 * te_ + 2 * r_ + 2 * tc_ + c_;
  auto len = [&](double lo, double hi) { return Px(rng_.U(lo, hi)); };
  const int m = margin_;
  auto R = [&](int x0, int y0, int x1, int y1) { return IRect{m + x0, m + y0, m + x1, m + y1}; };
  wings_.clear();
  holes_.clear();
  const double dm = M(d);
  if (out_.shape == "rect") {
    const int lx = len(std::max(15.0, dm + 4), 100);
    wings_.push_back({R(0, 0, lx, d), true});
  } else if (out_.shape == "ring") {
    const int lx = len(32, 100), dy = len(24, 34);
    wings_.push_back({R(0, 0, lx, dy), true});
  } else if (out_.shape == "L") {
    const int lx = len(2 * dm + 6, 90), ly = len(2 * dm + 6, 80);
    wings_.push_back({R(0, 0, lx, d), true});
    wings_.push_back({R(0, 0, d, ly), false});
  } else if (out_.shape == "T") {
    const int lx = len(3 * dm, 95), ly = len(2 * dm + 6, 80);
    const int cx = lx / 2 + Px(rng_.U(-0.15, 0.15) * M(lx) * 0.5);
    wings_.push_back({R(0, ly - d, lx, ly), true});
    wings_.push_back({R(cx - d / 2, 0, cx - d / 2 + d, ly), false});
  } else if (out_.shape == "U") {
    const int lx = len(3 * dm + 6, 95), ly = len(2 * dm + 4, 70);
    wings_.push_back({R(0, 0, lx, d), true});
    wings_.push_back({R(0, 0, d, ly), false});
    wings_.push_back({R(lx - d, 0, lx, ly), false});
  } else if (out_.shape == "E") {
    const int ly = len(std::max(5 * dm, 45.0), 100), lx = len(2 * dm + 6, 70);
    wings_.push_back({R(0, 0, d, ly), false});
    wings_.push_back({R(0, 0, lx, d), true});
    wings_.push_back({R(0, ly / 2 - d / 2, lx, ly / 2 - d / 2 + d), true});
    wings_.push_back({R(0, ly - d, lx, ly), true});
  } else if (out_.shape == "courtyard") {
    const int lx = len(2 * dm + 10, 95), ly = len(2 * dm + 10, 80);
    wings_.push_back({R(0, 0, lx, d), true});
    wings_.push_back({R(0, ly - d, lx, ly), true});
    wings_.push_back({R(0, 0, d, ly), false});
    wings_.push_back({R(lx - d, 0, lx, ly), false});
  } else {
    throw CheckError("unknown building shape \"" + out_.shape + "\"");
  }
  W_ = H_ = 0;
  for (const auto& w : wings_) {
    W_ = std::max(W_, w.r.x1 + m);
    H_ = std::max(H_, w.r.y1 + m);
  }
}

void LayoutMaker::MakeFootprint() {
  footprint_ = cv::Mat1b::zeros(H_, W_);
  for (const auto& w : wings_)
    footprint_(cv::Rect(w.r.x0, w.r.y0, w.r.W(), w.r.H())).setTo(255);
  cv::Mat1b no_notch = footprint_.clone();
  // A small recess (an entrance niche) that aerial digitising often misses.
  out_.has_notch = false;
  if (rng_.B(0.4)) {
    for (int attempt = 0; attempt < 30 && !out_.has_notch; ++attempt) {
      const Wing& w = rng_.Pick(wings_);
      const int depth = Px(rng_.U(1.0, 2.0));
      const int width = Px(rng_.U(2.5, 5.0));
      if (depth >= te_ + r_ / 2) continue;
      const bool low = rng_.B(0.5);
      IRect n;
      if (w.horizontal) {
        if (w.r.W() < width + Px(8)) continue;
        const int x0 = rng_.I(w.r.x0 + Px(3), w.r.x1 - Px(3) - width);
        n = low ? IRect{x0, w.r.y0, x0 + width, w.r.y0 + depth} : IRect{x0, w.r.y1 - depth, x0 + width, w.r.y1};
      } else {
        if (w.r.H() < width + Px(8)) continue;
        const int y0 = rng_.I(w.r.y0 + Px(3), w.r.y1 - Px(3) - width);
        n = low ? IRect{w.r.x0, y0, w.r.x0 + depth, y0 + width} : IRect{w.r.x1 - depth, y0, w.r.x1, y0 + width};
      }
      // The notch must touch the outside along its open side and stay away from corners.
      IRect probe = n;
      const int g = Px(2.0);
      if (w.horizontal) {
        probe.x0 -= g; probe.x1 += g;
        if (low) { probe.y0 = n.y0 - 2; probe.y1 = n.y0; } else { probe.y0 = n.y1; probe.y1 = n.y1 + 2; }
      } else {
        probe.y0 -= g; probe.y1 += g;
        if (low) { probe.x0 = n.x0 - 2; probe.x1 = n.x0; } else { probe.x0 = n.x1; probe.x1 = n.x1 + 2; }
      }
      bool ok = true;
      for (int y = probe.y0; y < probe.y1 && ok; ++y)
        for (int x = probe.x0; x < probe.x1 && ok; ++x)
          if (footprint_(y, x)) ok = false;
      IRect inner_probe{n.x0 - g, n.y0 - g, n.x1 + g, n.y1 + g};
      if (w.horizontal) { if (low) inner_probe.y0 = n.y0; else inner_probe.y1 = n.y1; }
      else { if (low) inner_probe.x0 = n.x0; else inner_probe.x1 = n.x1; }
      for (int y = inner_probe.y0; y < inner_probe.y1 && ok; ++y)
        for (int x = inner_probe.x0; x < inner_probe.x1 && ok; ++x)
          if (!footprint_(y, x)) ok = false;
      if (!ok) continue;
      footprint_(cv::Rect(n.x0, n.y0, n.W(), n.H())).setTo(0);
      notch_ = n;
      out_.has_notch = true;
    }
  }
  if (out_.shape == "courtyard") {
    // The courtyard is the hole between the four wings: already absent from the mask.
  }
  auto erode = [](const cv::Mat1b& src, int r) {
    cv::Mat1b dst;
    cv::erode(src, dst, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * r + 1, 2 * r + 1)),
              cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
    return dst;
  };
  inner_ = erode(footprint_, te_);
  midline_ = erode(footprint_, te_ / 2);
  cv::Mat1i fl(footprint_.size(), 0);
  fl.setTo(1, footprint_);
  auto polys = TraceLabel(fl, 1, IRect{0, 0, W_, H_});
  IK_CHECK_EQ(polys.size(), 1u);
  out_.footprint = polys[0];
  cv::Mat1i fn(no_notch.size(), 0);
  fn.setTo(1, no_notch);
  out_.footprint_no_notch = TraceLabel(fn, 1, IRect{0, 0, W_, H_})[0];
}

void LayoutMaker::MakeCorridors() {
  corridors_.clear();
  const bool single = out_.loading == "single";
  for (const auto& w : wings_) {
    if (out_.loading == "ring") {
      const IRect& b = w.r;
      const int a = te_ + r_ + tc_;
      corridors_.push_back({{b.x0 + a, b.y0 + a, b.x1 - a, b.y0 + a + c_}, true});
      corridors_.push_back({{b.x0 + a, b.y1 - a - c_, b.x1 - a, b.y1 - a}, true});
      corridors_.push_back({{b.x0 + a, b.y0 + a, b.x0 + a + c_, b.y1 - a}, false});
      corridors_.push_back({{b.x1 - a - c_, b.y0 + a, b.x1 - a, b.y1 - a}, false});
      // Stubs through the outer band to the facade, for the entrances.
      const int stubs = b.W() > Px(60) ? 2 : 1;
      for (int s = 0; s < stubs; ++s) {
        const int xm = b.x0 + b.W() * (s + 1) / (stubs + 1) + Px(rng_.U(-3, 3));
        const bool bottom = s % 2 == 0;
        // The stub overlaps the ring corridor so that their centre lines meet.
        corridors_.push_back({bottom ? IRect{xm - c_ / 2, b.y0 + te_, xm - c_ / 2 + c_, b.y0 + a + c_}
                                     : IRect{xm - c_ / 2, b.y1 - a - c_, xm - c_ / 2 + c_, b.y1 - te_},
                              false});
      }
      continue;
    }
    const IRect& b = w.r;
    if (w.horizontal) {
      int y0;
      if (single) y0 = rng_.B(0.5) ? b.y0 + te_ : b.y1 - te_ - c_;
      else y0 = b.y0 + te_ + r_ + tc_;
      corridors_.push_back({{b.x0 + te_, y0, b.x1 - te_, y0 + c_}, true});
    } else {
      int x0;
      if (single) x0 = rng_.B(0.5) ? b.x0 + te_ : b.x1 - te_ - c_;
      else x0 = b.x0 + te_ + r_ + tc_;
      corridors_.push_back({{x0, b.y0 + te_, x0 + c_, b.y1 - te_}, false});
    }
  }
  corridor_walls_.clear();
  for (const auto& c : corridors_) {
    const IRect& r = c.r;
    if (c.horizontal) {
      corridor_walls_.push_back({{r.x0, r.y0 - tc_, r.x1, r.y0}, true});
      corridor_walls_.push_back({{r.x0, r.y1, r.x1, r.y1 + tc_}, true});
    } else {
      corridor_walls_.push_back({{r.x0 - tc_, r.y0, r.x0, r.y1}, false});
      corridor_walls_.push_back({{r.x1, r.y0, r.x1 + tc_, r.y1}, false});
    }
  }
}

void LayoutMaker::PaintCorridors(cv::Mat1i& lab) {
  for (const auto& c : corridors_) Paint(lab, c.r, kFree, kCorridorTmp);
  for (const auto& w : corridor_walls_) Paint(lab, w.r, kFree, kWall);
  for (const auto& w : corridor_walls_) storey_walls_.push_back(w);
}

int LayoutMaker::CorridorSide(const cv::Mat1i& lab, IRect b, bool horizontal) const {
  // Which long side of a band faces a corridor: -1 low, +1 high, 0 none.
  const int probe = tc_ + 1;
  int low = 0, high = 0;
  if (horizontal) {
    for (int x = b.x0; x < b.x1; ++x) {
      if (b.y0 - probe >= 0 && lab(b.y0 - probe, x) == kCorridorTmp) ++low;
      if (b.y1 + probe - 1 < lab.rows && lab(b.y1 + probe - 1, x) == kCorridorTmp) ++high;
    }
  } else {
    for (int y = b.y0; y < b.y1; ++y) {
      if (b.x0 - probe >= 0 && lab(y, b.x0 - probe) == kCorridorTmp) ++low;
      if (b.x1 + probe - 1 < lab.cols && lab(y, b.x1 + probe - 1) == kCorridorTmp) ++high;
    }
  }
  if (low == 0 && high == 0) return 0;
  return low >= high ? -1 : 1;
}

void LayoutMaker::PlaceFixed(int count, bool elevator) {
  // Stairs are placed on a scratch storey and then fixed for every storey.
  cv::Mat1i lab(H_, W_, kOutside);
  lab.setTo(kWall, footprint_);
  lab.setTo(kFree, inner_);
  storey_walls_.clear();
  PaintCorridors(lab);
  cv::Mat1b free_mask = lab == kFree;
  cv::Mat1i cc, stats;
  cv::Mat centroids;
  const int n = cv::connectedComponentsWithStats(free_mask, cc, stats, centroids, 4, CV_32S);
  struct Cand { int id; IRect b; bool horizontal; int side; };
  std::vector<Cand> cands;
  for (int i = 1; i < n; ++i) {
    IRect b{stats(i, cv::CC_STAT_LEFT), stats(i, cv::CC_STAT_TOP),
            stats(i, cv::CC_STAT_LEFT) + stats(i, cv::CC_STAT_WIDTH),
            stats(i, cv::CC_STAT_TOP) + stats(i, cv::CC_STAT_HEIGHT)};
    const bool hz = b.W() >= b.H();
    const int side = CorridorSide(lab, b, hz);
    if (side == 0 || std::max(b.W(), b.H()) < Px(8)) continue;
    cands.push_back({i, b, hz, side});
  }
  // Spread staircases: order candidates by a draw, then keep those far from the chosen.
  std::vector<size_t> order(cands.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  for (size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[size_t(rng_.I(0, int(i) - 1))]);
  const double tread = rng_.U(0.26, 0.31);
  const int per_flight = out_.steps / 2;
  const double flight_len = per_flight * tread;
  const double landing0 = 0.9, landing1 = rng_.U(1.1, 1.5);
  const double need_len = landing0 + flight_len + landing1;
  std::vector<Vec2> centres;
  fixed_.clear();
  for (size_t oi : order) {
    if (int(fixed_.size()) >= count) break;
    const Cand& c = cands[oi];
    const int along0 = c.horizontal ? c.b.x0 : c.b.y0;
    const int along1 = c.horizontal ? c.b.x1 : c.b.y1;
    const int depth = c.horizontal ? c.b.H() : c.b.W();
    // (b) flights across the band if it is deep enough, else (a) along it.
    const bool across_band = M(depth) >= need_len;
    if (!across_band && M(depth) < 2.3) continue;
    const int width = across_band ? Px(rng_.U(2.4, 2.9)) : Px(need_len);
    const int ew = elevator && fixed_.empty() ? Px(2.0) : 0;
    const int total = width + (ew ? tc_ + ew : 0);
    if (along1 - along0 < total + Px(3)) continue;
    const int pos = rng_.B(0.5) ? along0 : along1 - total;
    const int s0 = std::clamp(pos, along0, along1 - total);
    IRect sr = c.horizontal ? IRect{s0, c.b.y0, s0 + width, c.b.y1} : IRect{c.b.x0, s0, c.b.x1, s0 + width};
    // Flights across a band much deeper than the staircase needs (a block of rooms 30 m
    // deep) take only the staircase's depth from the corridor side, closed by a wall; the
    // rest of the band stays for rooms. (The whole depth made stair halls 25 m long.)
    const int stair_depth = Px(need_len);
    const bool capped = across_band && M(depth) > need_len + 3.0;
    if (capped) {
      int& lo = c.horizontal ? sr.y0 : sr.x0;
      int& hi = c.horizontal ? sr.y1 : sr.x1;
      if (c.side < 0) hi = lo + stair_depth;
      else lo = hi - stair_depth;
    }
    // The band must be a full rectangle there.
    bool ok = true;
    for (int y = sr.y0; y < sr.y1 && ok; ++y)
      for (int x = sr.x0; x < sr.x1 && ok; ++x)
        if (cc(y, x) != c.id) ok = false;
    if (!ok) continue;
    const Vec2 centre(M(sr.x0 + sr.x1) / 2, M(sr.y0 + sr.y1) / 2);
    bool far = true;
    for (const auto& q : centres) far = far && (q - centre).norm() > 20.0;
    if (!far) continue;
    Fixed f;
    f.r = sr;
    f.kind = SpaceKind::kStairs;
    // Walls at both ends of the stair along the band (fire walls, corridor thickness).
    if (c.horizontal) {
      f.walls.push_back({{sr.x0 - tc_, sr.y0, sr.x0, sr.y1}, false});
      f.walls.push_back({{sr.x1, sr.y0, sr.x1 + tc_, sr.y1}, false});
    } else {
      f.walls.push_back({{sr.x0, sr.y0 - tc_, sr.x1, sr.y0}, true});
      f.walls.push_back({{sr.x0, sr.y1, sr.x1, sr.y1 + tc_}, true});
    }
    if (capped) {  // the far end, across the band
      if (c.horizontal)
        f.walls.push_back(c.side < 0 ? WallRec{{sr.x0 - tc_, sr.y1, sr.x1 + tc_, sr.y1 + tc_}, true}
                                     : WallRec{{sr.x0 - tc_, sr.y0 - tc_, sr.x1 + tc_, sr.y0}, true});
      else
        f.walls.push_back(c.side < 0 ? WallRec{{sr.x1, sr.y0 - tc_, sr.x1 + tc_, sr.y1 + tc_}, false}
                                     : WallRec{{sr.x0 - tc_, sr.y0 - tc_, sr.x0, sr.y1 + tc_}, false});
    }
    // Drawing: origin at the corridor side.
    StairDrawing& d = f.drawing;
    const Vec2 ax = c.horizontal ? Vec2(1, 0) : Vec2(0, 1);   // along the band
    const Vec2 dp = c.horizontal ? Vec2(0, 1) : Vec2(1, 0);   // across the band (depth)
    const double a0 = M(c.horizontal ? sr.x0 : sr.y0), a1 = M(c.horizontal ? sr.x1 : sr.y1);
    const double d0 = M(c.horizontal ? sr.y0 : sr.x0), d1 = M(c.horizontal ? sr.y1 : sr.x1);
    const double corridor_d = c.side < 0 ? d0 : d1;
    const double far_d = c.side < 0 ? d1 : d0;
    const Vec2 into = c.side < 0 ? dp : Vec2(-dp);  // from the corridor side into the band
    if (across_band) {
      d.run = into;
      d.across = ax;
      d.origin = ax * a0 + dp * corridor_d + into * landing0;
      d.flight_width_m = (a1 - a0 - 0.15) / 2;
      d.landing_m = std::abs(far_d - corridor_d) - landing0 - flight_len;
    } else {
      d.run = ax;
      d.across = into;
      d.origin = ax * (a0 + landing0) + dp * corridor_d;
      d.flight_width_m = std::min((std::abs(far_d - corridor_d) - 0.15) / 2, 1.4);
      d.landing_m = (a1 - a0) - landing0 - flight_len;
    }
    d.flight_length_m = flight_len;
    d.steps_per_flight = per_flight;
    d.tread_m = tread;
    fixed_.push_back(f);
    centres.push_back(centre);
    if (ew) {
      const int e0 = s0 + width + tc_;
      const int edepth = std::min(Px(2.2), depth);
      IRect er;
      if (c.horizontal)
        er = c.side < 0 ? IRect{e0, c.b.y0, e0 + ew, c.b.y0 + edepth} : IRect{e0, c.b.y1 - edepth, e0 + ew, c.b.y1};
      else
        er = c.side < 0 ? IRect{c.b.x0, e0, c.b.x0 + edepth, e0 + ew} : IRect{c.b.x1 - edepth, e0, c.b.x1, e0 + ew};
      Fixed e;
      e.r = er;
      e.kind = SpaceKind::kElevator;
      if (c.horizontal) {
        e.walls.push_back({{er.x1, er.y0, er.x1 + tc_, er.y1}, false});
        if (edepth < depth)
          e.walls.push_back(c.side < 0 ? WallRec{{er.x0, er.y1, er.x1, er.y1 + tc_}, true}
                                       : WallRec{{er.x0, er.y0 - tc_, er.x1, er.y0}, true});
      } else {
        e.walls.push_back({{er.x0, er.y1, er.x1, er.y1 + tc_}, true});
        if (edepth < depth)
          e.walls.push_back(c.side < 0 ? WallRec{{er.x1, er.y0, er.x1 + tc_, er.y1}, false}
                                       : WallRec{{er.x0 - tc_, er.y0, er.x0, er.y1}, false});
      }
      fixed_.push_back(e);
    }
  }
  if (fixed_.empty() || fixed_[0].kind != SpaceKind::kStairs) {
    if (report_)
      report_->Add(Code::kGeneratorRetry, Severity::kInfo, "generator", "",
                   "no band fits a staircase; layout drawn again");
    throw std::runtime_error("retry");
  }
}

void LayoutMaker::SplitComponent(cv::Mat1i& lab, const cv::Mat1i& cc, int id, IRect b, Rng& rng,
                                 int depth_level) {
  const bool hz = b.W() >= b.H();
  const int depth = hz ? b.H() : b.W();
  auto paint_cut = [&](bool cut_vertical, int p, int t) {
    // A wall across the component at position p (x if cut_vertical, else y).
    int lo = INT32_MAX, hi = INT32_MIN;
    if (cut_vertical) {
      for (int y = b.y0; y < b.y1; ++y)
        for (int x = p; x < p + t; ++x)
          if (cc(y, x) == id && lab(y, x) == kFree) {
            lab(y, x) = kWall;
            lo = std::min(lo, y);
            hi = std::max(hi, y + 1);
          }
      if (lo < hi) storey_walls_.push_back({{p, lo, p + t, hi}, false});
    } else {
      for (int y = p; y < p + t; ++y)
        for (int x = b.x0; x < b.x1; ++x)
          if (cc(y, x) == id && lab(y, x) == kFree) {
            lab(y, x) = kWall;
            lo = std::min(lo, x);
            hi = std::max(hi, x + 1);
          }
      if (lo < hi) storey_walls_.push_back({{lo, p, hi, p + t}, true});
    }
  };
  if (depth > Px(9.5) && depth_level == 0) {
    // Too deep for one room: a partition parallel to the long side first.
    const int p = (hz ? b.y0 : b.x0) + depth / 2 + Px(rng.U(-1.0, 1.0)) - tp_ / 2;
    paint_cut(!hz, p, tp_);
  }
  // Cuts across the long axis at room widths.
  const int start = hz ? b.x0 : b.y0, end = hz ? b.x1 : b.y1;
  int pos = start;
  while (true) {
    const double w = rng.B(0.2) ? rng.U(2.2, 3.2) : rng.U(3.2, 6.2);
    const int next = pos + Px(w);
    if (end - next < Px(2.4) + tp_) break;
    paint_cut(hz, next, tp_);
    pos = next + tp_;
  }
}

void LayoutMaker::SplitRooms(cv::Mat1i& lab, Rng& rng) {
  cv::Mat1b free_mask = lab == kFree;
  cv::Mat1i cc, stats;
  cv::Mat centroids;
  const int n = cv::connectedComponentsWithStats(free_mask, cc, stats, centroids, 4, CV_32S);
  for (int i = 1; i < n; ++i) {
    IRect b{stats(i, cv::CC_STAT_LEFT), stats(i, cv::CC_STAT_TOP),
            stats(i, cv::CC_STAT_LEFT) + stats(i, cv::CC_STAT_WIDTH),
            stats(i, cv::CC_STAT_TOP) + stats(i, cv::CC_STAT_HEIGHT)};
    SplitComponent(lab, cc, i, b, rng, 0);
  }
}

struct Run {
  int label_left, label_right;  // spaces either side (kOutside for exterior)
  Vec2 start, end;              // centre line, extended into junctions
  Vec2 inner_start, inner_end;  // where both sides really are these spaces
  double thickness_m;
  bool exterior;
};

// Splits a wall band into runs of constant side labels.
void RunsOfBand(const cv::Mat1i& lab, const WallRec& w, cv::Mat1b& claimed, std::vector<Run>* runs) {
  const bool hz = w.horizontal;
  const int t = hz ? w.r.H() : w.r.W();
  const int a0 = hz ? w.r.x0 : w.r.y0, a1 = hz ? w.r.x1 : w.r.y1;
  const int c_lo = hz ? w.r.y0 : w.r.x0;  // band spans [c_lo, c_lo + t)
  const double centre = M(c_lo) + M(t) / 2;
  auto at = [&](int a, int c) { return hz ? lab(c, a) : lab(a, c); };
  struct Cell { int l, r; bool wall; };
  std::vector<Cell> cells;
  for (int a = a0; a < a1; ++a) {
    const int mid = c_lo + t / 2;
    const bool is_wall = at(a, mid) == kWall && !(hz ? claimed(mid, a) : claimed(a, mid));
    // For +x (hz) the left side is +y (high c); for +y the left side is -x (low c).
    const int low = c_lo - 1 >= 0 ? at(a, c_lo - 1) : kOutside;
    const int high = at(a, c_lo + t);
    cells.push_back(hz ? Cell{high, low, is_wall} : Cell{low, high, is_wall});
  }
  const int n = int(cells.size());
  auto good = [&](int i) {
    const auto& c = cells[size_t(i)];
    return c.wall && c.l >= kFirstSpace && c.r >= kFirstSpace && c.l != c.r;
  };
  int i = 0;
  while (i < n) {
    if (!good(i)) { ++i; continue; }
    int j = i;
    while (j + 1 < n && good(j + 1) && cells[size_t(j + 1)].l == cells[size_t(i)].l &&
           cells[size_t(j + 1)].r == cells[size_t(i)].r)
      ++j;
    // Extend into junctions: half of the neighbouring wall-only stretch on each side.
    int lo = i, hi = j;
    while (lo - 1 >= 0 && cells[size_t(lo - 1)].wall && !good(lo - 1) &&
           cells[size_t(lo - 1)].l < kFirstSpace && cells[size_t(lo - 1)].r < kFirstSpace) --lo;
    while (hi + 1 < n && cells[size_t(hi + 1)].wall && !good(hi + 1) &&
           cells[size_t(hi + 1)].l < kFirstSpace && cells[size_t(hi + 1)].r < kFirstSpace) ++hi;
    const double ext_lo = (i - lo) / 2.0, ext_hi = (hi - j) / 2.0;
    if (j - i + 1 >= 4) {
      Run r;
      r.label_left = cells[size_t(i)].l;
      r.label_right = cells[size_t(i)].r;
      auto pt = [&](double a) { return hz ? Vec2(M(1) * a, centre) : Vec2(centre, M(1) * a); };
      r.inner_start = pt(a0 + i);
      r.inner_end = pt(a0 + j + 1);
      r.start = pt(a0 + i - ext_lo);
      r.end = pt(a0 + j + 1 + ext_hi);
      r.thickness_m = M(t);
      r.exterior = false;
      runs->push_back(r);
      for (int k = i; k <= j; ++k) {
        const int a = a0 + k, mid = c_lo + t / 2;
        if (hz) claimed(mid, a) = 1; else claimed(a, mid) = 1;
      }
    }
    i = j + 1;
  }
}

}  // namespace

void LayoutMaker::MakeStorey(int index, StoreyLayout* out) {
  Rng rng = rng_.Fork(uint64_t(index + 100));
  cv::Mat1i lab(H_, W_, kOutside);
  lab.setTo(kWall, footprint_);
  lab.setTo(kFree, inner_);
  storey_walls_.clear();
  PaintCorridors(lab);
  int next_label = kFirstSpace;
  std::map<int, SpaceKind> kinds;
  std::map<int, const Fixed*> fixed_of;
  for (const auto& f : fixed_) {
    Paint(lab, f.r, kFree, next_label);
    kinds[next_label] = f.kind;
    fixed_of[next_label] = &f;
    ++next_label;
    for (const auto& w : f.walls) {
      Paint(lab, w.r, kFree, kWall);
      storey_walls_.push_back(w);
    }
  }
  SplitRooms(lab, rng);
  // Final labels: corridors, then rooms, in component order.
  std::map<int, IRect> boxes;
  auto label_components = [&](int tmp, SpaceKind kind) {
    cv::Mat1b mask = lab == tmp;
    cv::Mat1i cc, stats;
    cv::Mat centroids;
    const int n = cv::connectedComponentsWithStats(mask, cc, stats, centroids, 4, CV_32S);
    std::vector<int> map(size_t(n), 0);
    for (int i = 1; i < n; ++i) {
      const double area_m2 = stats(i, cv::CC_STAT_AREA) * kRes * kRes;
      if (area_m2 < 1.0) { map[size_t(i)] = kWall; continue; }
      map[size_t(i)] = next_label;
      kinds[next_label] = kind == SpaceKind::kRoom && area_m2 < 3.0 ? SpaceKind::kShaft : kind;
      boxes[next_label] = IRect{stats(i, cv::CC_STAT_LEFT), stats(i, cv::CC_STAT_TOP),
                                stats(i, cv::CC_STAT_LEFT) + stats(i, cv::CC_STAT_WIDTH),
                                stats(i, cv::CC_STAT_TOP) + stats(i, cv::CC_STAT_HEIGHT)};
      ++next_label;
    }
    for (int y = 0; y < lab.rows; ++y)
      for (int x = 0; x < lab.cols; ++x)
        if (cc(y, x) > 0) lab(y, x) = map[size_t(cc(y, x))];
  };
  label_components(kCorridorTmp, SpaceKind::kCorridor);
  label_components(kFree, SpaceKind::kRoom);
  for (const auto& [l, f] : fixed_of) boxes[l] = f->r;

  Storey& st = out->storey;
  st.index = index;
  st.height_m = out_.storey_height_m;
  st.elevation_m = index * out_.storey_height_m;
  std::map<int, std::string> id_of;
  std::map<std::string, size_t> space_index;
  for (const auto& [l, kind] : kinds) {
    auto polys = TraceLabel(lab, l, boxes[l]);
    if (polys.empty()) continue;
    // Keep the largest part (a label is one 4-connected component by construction).
    std::sort(polys.begin(), polys.end(), [](const Polygon& a, const Polygon& b) { return Area(a) > Area(b); });
    Space sp;
    sp.id = "s" + std::to_string(index) + "." + std::to_string(st.spaces.size() + 1);
    sp.kind = kind;
    sp.polygon = polys[0];
    sp.provenance.source = Source::kGenerator;
    id_of[l] = sp.id;
    space_index[sp.id] = st.spaces.size();
    st.spaces.push_back(std::move(sp));
  }

  // Walls: interior bands, then the exterior midline.
  std::vector<Run> runs;
  cv::Mat1b claimed(H_, W_, uchar(0));
  for (const auto& w : storey_walls_) RunsOfBand(lab, w, claimed, &runs);
  {
    cv::Mat1i ml(midline_.size(), 0);
    ml.setTo(1, midline_);
    const int h = te_ / 2;
    for (const auto& poly : TraceLabel(ml, 1, IRect{0, 0, W_, H_})) {
      std::vector<Ring> rings = poly.holes;
      rings.insert(rings.begin(), poly.outer);
      for (const auto& ring : rings)
        for (size_t e = 0; e < ring.size(); ++e) {
          const Vec2 a = ring[e], b = ring[(e + 1) % ring.size()];
          const Vec2 d = (b - a).normalized();
          const Vec2 left(-d.y(), d.x());
          const int steps = int(std::lround((b - a).norm() / kRes));
          // Inner label per cell along the edge.
          std::vector<int> inner = std::vector<int>(size_t(steps));
          for (int k = 0; k < steps; ++k) {
            const Vec2 p = a + d * (kRes * (k + 0.5)) + left * (kRes * (h + 0.5));
            const int x = int(std::floor(p.x() / kRes)), y = int(std::floor(p.y() / kRes));
            inner[size_t(k)] = lab(y, x);
          }
          // Runs of one space; boundaries in the middle of wall stretches, ends at corners.
          std::vector<std::pair<int, int>> segs;  // [k0, k1] cells of a space
          for (int k = 0; k < steps;) {
            if (inner[size_t(k)] < kFirstSpace) { ++k; continue; }
            int j = k;
            while (j + 1 < steps && inner[size_t(j + 1)] == inner[size_t(k)]) ++j;
            segs.push_back({k, j});
            k = j + 1;
          }
          for (size_t s = 0; s < segs.size(); ++s) {
            const double lo = s == 0 ? 0.0 : (segs[s - 1].second + 1 + segs[s].first) / 2.0;
            const double hi = s + 1 == segs.size() ? double(steps) : (segs[s].second + 1 + segs[s + 1].first) / 2.0;
            Run r;
            r.label_left = inner[size_t(segs[s].first)];
            r.label_right = kOutside;
            r.start = a + d * (kRes * lo);
            r.end = a + d * (kRes * hi);
            r.inner_start = a + d * (kRes * segs[s].first);
            r.inner_end = a + d * (kRes * (segs[s].second + 1));
            r.thickness_m = M(te_);
            r.exterior = true;
            runs.push_back(r);
          }
        }
    }
  }
  struct WallInfo { size_t wall; Run run; };
  std::vector<WallInfo> wall_runs;
  for (const auto& r : runs) {
    if (!id_of.count(r.label_left) || (r.label_right != kOutside && !id_of.count(r.label_right))) continue;
    Wall w;
    w.id = "w" + std::to_string(index) + "." + std::to_string(st.walls.size() + 1);
    w.start = r.start;
    w.end = r.end;
    w.thickness_m = r.thickness_m;
    w.exterior = r.exterior;
    w.left_space = id_of[r.label_left];
    w.right_space = r.label_right == kOutside ? "" : id_of[r.label_right];
    w.provenance.source = Source::kGenerator;
    wall_runs.push_back({st.walls.size(), r});
    st.walls.push_back(std::move(w));
  }

  // Doors.
  auto kind_of = [&](const std::string& id) { return st.spaces[space_index[id]].kind; };
  int opening_no = 0;
  auto add_opening = [&](const WallInfo& wi, OpeningKind kind, double width, const std::string& a,
                         const std::string& b, Rng& r) -> bool {
    const Vec2 s = wi.run.inner_start, e = wi.run.inner_end;
    const double len = (e - s).norm();
    const double margin = kind == OpeningKind::kWindow ? 0.4 : 0.15;
    if (len < width + 2 * margin) return false;
    double off;
    if (kind == OpeningKind::kDoor && r.B(0.6)) {
      off = margin + width / 2 + r.U(0, std::min(0.6, len - width - 2 * margin));
      if (r.B(0.5)) off = len - off;
    } else {
      off = r.U(margin + width / 2, len - margin - width / 2);
    }
    // Snap to the 5 cm grid for a clean drawing.
    off = std::round(off / kRes) * kRes;
    off = std::clamp(off, margin + width / 2, len - margin - width / 2);
    Opening o;
    o.id = "o" + std::to_string(index) + "." + std::to_string(++opening_no);
    o.kind = kind;
    o.wall = st.walls[wi.wall].id;
    o.centre = s + (e - s) / len * off;
    o.width_m = width;
    o.height_m = kind == OpeningKind::kWindow ? 1.3 : (width > 1.05 ? 2.2 : 2.1);
    o.sill_m = kind == OpeningKind::kWindow ? 0.9 : 0;
    o.space_a = a;
    o.space_b = b;
    o.provenance.source = Source::kGenerator;
    if (kind != OpeningKind::kWindow) {
      o.attributes["hinge"] = r.B(0.5) ? "start" : "end";
      o.attributes["swing_into"] = kind == OpeningKind::kExit ? "" : a;
    }
    st.openings.push_back(std::move(o));
    return true;
  };
  auto door_width = [&](SpaceKind k, Rng& r) {
    if (k == SpaceKind::kStairs) return r.Pick(std::vector<double>{1.0, 1.1, 1.2});
    if (k == SpaceKind::kElevator) return r.Pick(std::vector<double>{0.9, 1.0, 1.1});
    return r.B(0.15) ? r.Pick(std::vector<double>{1.1, 1.2}) : r.Pick(std::vector<double>{0.8, 0.85, 0.9, 1.0});
  };
  std::set<std::string> reached;
  for (const auto& sp : st.spaces)
    if (sp.kind == SpaceKind::kCorridor) reached.insert(sp.id);
  // Rooms, stairs, elevators: a door on their longest wall to a corridor.
  for (const auto& sp : st.spaces) {
    if (sp.kind == SpaceKind::kCorridor || sp.kind == SpaceKind::kShaft) continue;
    const WallInfo* best = nullptr;
    double best_len = 0;
    std::string other;
    for (const auto& wi : wall_runs) {
      const Wall& w = st.walls[wi.wall];
      if (w.exterior) continue;
      const std::string o = w.left_space == sp.id ? w.right_space : w.right_space == sp.id ? w.left_space : "";
      if (o.empty() || kind_of(o) != SpaceKind::kCorridor) continue;
      const double l = (wi.run.inner_end - wi.run.inner_start).norm();
      if (l > best_len) { best_len = l; best = &wi; other = o; }
    }
    if (best && add_opening(*best, OpeningKind::kDoor, door_width(sp.kind, rng), sp.id, other, rng))
      reached.insert(sp.id);
  }
  // Rooms without a corridor wall: a door to a reached neighbour, until all are reached.
  for (bool progress = true; progress;) {
    progress = false;
    for (const auto& sp : st.spaces) {
      if (reached.count(sp.id) || sp.kind != SpaceKind::kRoom) continue;
      for (const auto& wi : wall_runs) {
        const Wall& w = st.walls[wi.wall];
        if (w.exterior) continue;
        const std::string o = w.left_space == sp.id ? w.right_space : w.right_space == sp.id ? w.left_space : "";
        if (o.empty() || !reached.count(o) || kind_of(o) != SpaceKind::kRoom) continue;
        if (add_opening(wi, OpeningKind::kDoor, 0.85, sp.id, o, rng)) {
          reached.insert(sp.id);
          progress = true;
          break;
        }
      }
    }
  }
  for (auto& sp : st.spaces)
    if (!reached.count(sp.id) && sp.kind == SpaceKind::kRoom) sp.kind = SpaceKind::kShaft;

  // Exits on the ground storey: where a corridor meets the facade, else through a lobby.
  if (index == 0) {
    std::vector<const WallInfo*> cands;
    for (const auto& wi : wall_runs) {
      const Wall& w = st.walls[wi.wall];
      if (w.exterior && kind_of(w.left_space) == SpaceKind::kCorridor &&
          (wi.run.inner_end - wi.run.inner_start).norm() >= 1.6)
        cands.push_back(&wi);
    }
    if (cands.empty()) {
      // A room on the facade next to the corridor becomes the lobby.
      for (auto& sp : st.spaces) {
        if (sp.kind != SpaceKind::kRoom) continue;
        const WallInfo* facade = nullptr;
        bool on_corridor = false;
        for (const auto& o : st.openings)
          if (o.space_a == sp.id && kind_of(o.space_b) == SpaceKind::kCorridor) on_corridor = true;
        for (const auto& wi : wall_runs)
          if (st.walls[wi.wall].exterior && st.walls[wi.wall].left_space == sp.id &&
              (wi.run.inner_end - wi.run.inner_start).norm() >= 2.0)
            facade = &wi;
        if (on_corridor && facade) {
          sp.kind = SpaceKind::kCorridor;
          sp.name = names_.lobby;
          cands.push_back(facade);
          break;
        }
      }
    }
    std::vector<size_t> order(cands.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    for (size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[size_t(rng.I(0, int(i) - 1))]);
    const int want = std::min<int>(int(cands.size()), rng.I(2, 3));
    std::vector<Vec2> used;
    for (size_t k : order) {
      if (int(used.size()) >= want) break;
      const WallInfo& wi = *cands[k];
      const Vec2 mid = (wi.run.inner_start + wi.run.inner_end) / 2;
      bool far = true;
      for (const auto& u : used) far = far && (u - mid).norm() > 10;
      if (!far) continue;
      const double wdt = rng.Pick(std::vector<double>{1.0, 1.1, 1.2});
      if (add_opening(wi, OpeningKind::kExit, wdt, st.walls[wi.wall].left_space, "", rng)) used.push_back(mid);
    }
  }
  // Windows on facade walls of rooms (and corridor ends without an exit).
  for (const auto& wi : wall_runs) {
    const Wall& w = st.walls[wi.wall];
    if (!w.exterior) continue;
    const SpaceKind k = kind_of(w.left_space);
    if (k == SpaceKind::kShaft || k == SpaceKind::kElevator) continue;
    bool has_exit = false;
    for (const auto& o : st.openings) has_exit = has_exit || (o.wall == w.id);
    if (has_exit) continue;
    const double len = (wi.run.inner_end - wi.run.inner_start).norm();
    const int count = int((len - 0.6) / 2.8);
    const double width = rng.U(1.0, 1.6);
    for (int c = 0; c < count; ++c) {
      WallInfo part = wi;
      const Vec2 d = (wi.run.inner_end - wi.run.inner_start) / len;
      part.run.inner_start = wi.run.inner_start + d * (len * c / count);
      part.run.inner_end = wi.run.inner_start + d * (len * (c + 1) / count);
      add_opening(part, OpeningKind::kWindow, std::round(width / kRes) * kRes, w.left_space, "", rng);
    }
  }

  // Stairs elements and drawings.
  int stair_no = 0;
  for (const auto& [l, f] : fixed_of) {
    Space& sp = st.spaces[space_index[id_of[l]]];
    if (f->kind == SpaceKind::kStairs) {
      ++stair_no;
      sp.name = names_.stairs + " " + std::to_string(stair_no);
      StairDrawing d = f->drawing;
      d.space = sp.id;
      out->stairs.push_back(d);
      {
        Stair s;
        s.id = "st" + std::to_string(index) + "." + std::to_string(stair_no);
        s.space = sp.id;
        s.steps = out_.steps;
        s.riser_m = out_.riser_m;
        s.tread_m = f->drawing.tread_m;
        s.from_storey = index;
        s.to_storey = index + 1;
        s.provenance.source = Source::kGenerator;
        st.stairs.push_back(s);
      }
    } else {
      sp.name = names_.elevator;
    }
  }

  // Room numbers and names.
  std::vector<size_t> rooms;
  for (size_t i = 0; i < st.spaces.size(); ++i)
    if (st.spaces[i].kind == SpaceKind::kRoom) rooms.push_back(i);
  std::vector<Vec2> cen(st.spaces.size());
  for (size_t i = 0; i < st.spaces.size(); ++i) cen[i] = Centroid(st.spaces[i].polygon);
  auto wing_of = [&](const Vec2& p) {
    for (size_t w = 0; w < wings_.size(); ++w) {
      const IRect& r = wings_[w].r;
      if (p.x() >= M(r.x0) && p.x() < M(r.x1) && p.y() >= M(r.y0) && p.y() < M(r.y1)) return int(w);
    }
    return 0;
  };
  std::sort(rooms.begin(), rooms.end(), [&](size_t a, size_t b) {
    const int wa = wing_of(cen[a]), wb = wing_of(cen[b]);
    if (wa != wb) return wa < wb;
    const bool hz = wings_[size_t(wa)].horizontal;
    const double ka = hz ? cen[a].x() : cen[a].y(), kb = hz ? cen[b].x() : cen[b].y();
    if (std::abs(ka - kb) > 0.5) return ka < kb;
    return (hz ? cen[a].y() : cen[a].x()) < (hz ? cen[b].y() : cen[b].x());
  });
  int number = 0;
  std::map<int, int> per_wing;
  static const char* kLetter = "UEABCDEFGH";
  for (size_t i : rooms) {
    Space& sp = st.spaces[i];
    ++number;
    const int wing = wing_of(cen[i]);
    char buf[32];
    if (out_.ref_scheme == 0) {
      std::snprintf(buf, sizeof buf, "%d.%03d", index, number);
    } else if (out_.ref_scheme == 1) {
      std::snprintf(buf, sizeof buf, "%c%02d", kLetter[std::clamp(index + 1, 0, 9)], number);
    } else {
      const int n = ++per_wing[wing];
      std::snprintf(buf, sizeof buf, "%c-%d%02d", char('A' + wing), index, n);
    }
    sp.ref = buf;
    const double area = Area(sp.polygon);
    if (rng.B(area < 10 ? 0.55 : 0.2)) sp.name = rng.Pick(area < 10 ? names_.rooms_small : names_.rooms_large);
    sp.occupants = rng.I(0, std::max(1, int(area / 8)));
  }
  for (auto& sp : st.spaces)
    if (sp.kind == SpaceKind::kShaft) sp.name = names_.shaft;

  // Corridor centre-line network and escape routes.
  struct Seg { Vec2 a, b; };
  std::vector<Seg> segs;
  for (const auto& c : corridors_) {
    const IRect& r = c.r;
    if (c.horizontal) segs.push_back({Vec2(M(r.x0), M(r.y0 + r.y1) / 2), Vec2(M(r.x1), M(r.y0 + r.y1) / 2)});
    else segs.push_back({Vec2(M(r.x0 + r.x1) / 2, M(r.y0)), Vec2(M(r.x0 + r.x1) / 2, M(r.y1))});
  }
  std::vector<Vec2> nodes;
  auto node_of = [&](const Vec2& p) {
    for (size_t i = 0; i < nodes.size(); ++i)
      if ((nodes[i] - p).norm() < 1e-6) return i;
    nodes.push_back(p);
    return nodes.size() - 1;
  };
  // Split every segment at crossings with the others and at attachment points.
  std::vector<std::vector<double>> cuts(segs.size());
  for (size_t i = 0; i < segs.size(); ++i)
    for (size_t j = 0; j < segs.size(); ++j) {
      if (i == j) continue;
      const Seg &s = segs[i], &t = segs[j];
      const bool sh = std::abs(s.a.y() - s.b.y()) < 1e-9, th = std::abs(t.a.y() - t.b.y()) < 1e-9;
      if (sh == th) continue;
      const Vec2 x = sh ? Vec2(t.a.x(), s.a.y()) : Vec2(s.a.x(), t.a.y());
      auto within = [](const Seg& g, const Vec2& p) {
        return p.x() >= std::min(g.a.x(), g.b.x()) - 1e-9 && p.x() <= std::max(g.a.x(), g.b.x()) + 1e-9 &&
               p.y() >= std::min(g.a.y(), g.b.y()) - 1e-9 && p.y() <= std::max(g.a.y(), g.b.y()) + 1e-9;
      };
      if (within(s, x) && within(t, x)) cuts[i].push_back((x - s.a).norm());
    }
  // Targets: exits on the ground storey, stair doors above.
  struct Target { Vec2 attach; std::vector<Vec2> tail; };
  std::vector<Target> targets;
  auto nearest_on_segs = [&](const Vec2& p, size_t* seg, double* t) {
    double best = 1e300;
    for (size_t i = 0; i < segs.size(); ++i) {
      const Vec2 ab = segs[i].b - segs[i].a;
      const double u = std::clamp((p - segs[i].a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      const double d = (segs[i].a + ab * u - p).norm();
      if (d < best) { best = d; *seg = i; *t = u * ab.norm(); }
    }
    return best;
  };
  auto door_into = [&](const Opening& o, const std::string& space) {
    // The door centre moved 0.8 m into `space`, perpendicular to the wall.
    const Wall* w = st.FindWall(o.wall);
    Vec2 d = (w->end - w->start).normalized();
    Vec2 n(-d.y(), d.x());
    const bool left = w->left_space == space;
    return Vec2(o.centre + (left ? n : Vec2(-n)) * (w->thickness_m / 2 + 0.8));
  };
  for (const auto& o : st.openings) {
    const bool exit = o.kind == OpeningKind::kExit;
    const bool stair_door = index > 0 && o.kind == OpeningKind::kDoor && kind_of(o.space_a) == SpaceKind::kStairs;
    if (!exit && !stair_door) continue;
    const std::string via = exit ? o.space_a : o.space_b;
    Vec2 inside = door_into(o, via);
    std::vector<Vec2> tail = {inside, o.centre};
    if (kind_of(via) == SpaceKind::kCorridor && !st.spaces[space_index[via]].name.empty()) {
      // A lobby: from the lobby's door to the corridor, through the lobby, to the exit.
      for (const auto& d : st.openings)
        if (d.space_a == via && d.kind == OpeningKind::kDoor) {
          tail.insert(tail.begin(), d.centre);
          inside = door_into(d, d.space_b);
          tail.insert(tail.begin(), inside);
          break;
        }
    }
    size_t sg = 0;
    double t = 0;
    nearest_on_segs(inside, &sg, &t);
    cuts[sg].push_back(t);
    const Vec2 ab = (segs[sg].b - segs[sg].a).normalized();
    targets.push_back({segs[sg].a + ab * t, tail});
  }
  std::vector<std::vector<std::pair<size_t, double>>> adj;
  auto add_edge = [&](size_t u, size_t v) {
    if (u == v) return;
    adj.resize(nodes.size());
    const double l = (nodes[u] - nodes[v]).norm();
    adj[u].push_back({v, l});
    adj[v].push_back({u, l});
  };
  for (size_t i = 0; i < segs.size(); ++i) {
    auto& c = cuts[i];
    c.push_back(0);
    c.push_back((segs[i].b - segs[i].a).norm());
    std::sort(c.begin(), c.end());
    const Vec2 dir = (segs[i].b - segs[i].a).normalized();
    for (size_t k = 0; k + 1 < c.size(); ++k) {
      if (c[k + 1] - c[k] < 1e-6) continue;
      add_edge(node_of(segs[i].a + dir * c[k]), node_of(segs[i].a + dir * c[k + 1]));
    }
  }
  adj.resize(nodes.size());
  std::vector<double> dist(nodes.size(), 1e300);
  for (const auto& tg : targets) {
    const size_t n = node_of(tg.attach);
    adj.resize(nodes.size());
    dist.resize(nodes.size(), 1e300);
    double tail_len = 0;
    for (size_t k = 0; k + 1 < tg.tail.size(); ++k) tail_len += (tg.tail[k + 1] - tg.tail[k]).norm();
    dist[n] = std::min(dist[n], tail_len + (tg.tail.front() - tg.attach).norm());
  }
  {
    std::vector<bool> done(nodes.size(), false);
    for (size_t it = 0; it < nodes.size(); ++it) {
      size_t u = nodes.size();
      for (size_t i = 0; i < nodes.size(); ++i)
        if (!done[i] && dist[i] < 1e299 && (u == nodes.size() || dist[i] < dist[u])) u = i;
      if (u == nodes.size()) break;
      done[u] = true;
      for (const auto& [v, l] : adj[u]) dist[v] = std::min(dist[v], dist[u] + l);
    }
  }
  std::set<std::pair<size_t, size_t>> seen;
  for (size_t u = 0; u < nodes.size(); ++u)
    for (const auto& [v, l] : adj[u]) {
      if (seen.count({std::min(u, v), std::max(u, v)})) continue;
      seen.insert({std::min(u, v), std::max(u, v)});
      if (dist[u] > 1e299 || dist[v] > 1e299) continue;
      if (dist[u] >= dist[v] + l - 1e-6) out->escape_routes.push_back({nodes[u], nodes[v]});
      else if (dist[v] >= dist[u] + l - 1e-6) out->escape_routes.push_back({nodes[v], nodes[u]});
      else {
        const double x = (l + dist[v] - dist[u]) / 2;  // watershed from u
        const Vec2 w = nodes[u] + (nodes[v] - nodes[u]) / l * x;
        out->escape_routes.push_back({w, nodes[u]});
        out->escape_routes.push_back({w, nodes[v]});
      }
    }
  for (const auto& tg : targets) {
    std::vector<Vec2> line = {tg.attach};
    line.insert(line.end(), tg.tail.begin(), tg.tail.end());
    out->escape_routes.push_back(line);
  }
  for (const auto& s : segs) {
    const double l = (s.b - s.a).norm();
    for (double t = 1.5; t < l - 1.0; t += 3.0) out->corridor_points.push_back(s.a + (s.b - s.a) / l * t);
  }
}

BuildingLayout LayoutMaker::Make() {
  for (int attempt = 0;; ++attempt) {
    try {
      ChooseShape();
      out_.ref_scheme = req_.ref_scheme >= 0 ? req_.ref_scheme : rng_.I(0, 2);
      const int n = req_.storeys > 0 ? req_.storeys : rng_.I(1, 4);
      out_.storey_height_m = std::round(rng_.U(2.6, 4.5) * 100) / 100;
      int steps = int(std::lround(out_.storey_height_m / rng_.U(0.155, 0.185)));
      steps += steps % 2;  // two equal flights
      out_.steps = steps;
      out_.riser_m = out_.storey_height_m / steps;
      MakeFootprint();
      MakeCorridors();
      double area = 0;
      for (const auto& w : wings_) area += M(w.r.W()) * M(w.r.H());
      PlaceFixed(area > 1500 ? 2 : 1, n > 1 && rng_.B(0.6));
      out_.storeys.clear();
      out_.storeys.reserve(size_t(n));
      for (int i = 0; i < n; ++i) {
        StoreyLayout sl;
        MakeStorey(i, &sl);
        out_.storeys.push_back(std::move(sl));
      }
      // Stair elements only where a storey above exists.
      for (auto& sl : out_.storeys) {
        auto& stairs = sl.storey.stairs;
        stairs.erase(std::remove_if(stairs.begin(), stairs.end(),
                                    [&](const Stair& s) { return s.to_storey >= n; }),
                     stairs.end());
      }
      return out_;
    } catch (const std::runtime_error& e) {
      if (std::string(e.what()) != "retry" || attempt > 20) throw;
    }
  }
}

BuildingLayout MakeLayout(Rng& rng, const LayoutRequest& req, Report* report) {
  LayoutMaker maker(rng, req, report);
  return maker.Make();
}

}  // namespace indoorkit::samples::internal
