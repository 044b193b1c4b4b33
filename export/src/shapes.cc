#include "shapes.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <cctype>

#include "indoorkit/navmodel/error.h"
#include "indoorkit/navmodel/io.h"

namespace indoorkit::exporter {

const char* SurfaceKindName(SurfaceKind k) {
  switch (k) {
    case SurfaceKind::kFloor: return "floor";
    case SurfaceKind::kCeiling: return "ceiling";
    case SurfaceKind::kInteriorWall: return "interior_wall";
    case SurfaceKind::kGround: return "ground";
    case SurfaceKind::kRoof: return "roof";
    case SurfaceKind::kOuterWall: return "wall";
  }
  return "?";
}

Frame Frame::Projected(const Georeference& geo, int decimals) {
  Frame f;
  f.geo_ = geo;
  f.decimals_ = decimals;
  f.h0_ = geo.origin_height_m();
  return f;
}

Frame Frame::Local(int decimals) {
  Frame f;
  f.decimals_ = decimals;
  return f;
}

Frame Frame::For(const Building& b, const std::string& format, Report* report) {
  if (b.georeference) return Projected(*b.georeference);
  if (report)
    report->Add(Code::kExportNotGeoreferenced, Severity::kWarning, "export", b.id,
                format + ": the model is not georeferenced; coordinates are local metres without a CRS");
  return Local(3);
}

double Frame::Round(double v) const {
  const double s = std::pow(10.0, decimals_);
  const double r = std::round(v * s) / s;
  return r == 0 ? 0.0 : r;  // no -0
}

Vec2 Frame::MapXY(const Vec2& local) const {
  if (!geo_) return Vec2(Round(local.x()), Round(local.y()));
  const Vec3 p = geo_->ProjectedFromLocal(Vec3(local.x(), local.y(), 0));
  return Vec2(Round(p.x()), Round(p.y()));
}

double Frame::MapZ(double z) const { return Round(h0_ + z); }

namespace {

bool Valid(const Polygon& p) {
  if (RingSelfIntersects(p.outer)) return false;
  for (const auto& h : p.holes)
    if (RingSelfIntersects(h)) return false;
  return true;
}

// Maps a polygon to the output frame and drops what collapses there (repeated vertices,
// rings of fewer than 3 points or no area). Returns false if the outer ring collapses.
bool MapPolygonOnce(const Polygon& in, const Frame& frame, Polygon* out) {
  auto ring = [&](const Ring& r) {
    Ring m;
    for (const auto& p : r) {
      const Vec2 q = frame.MapXY(p);
      if (m.empty() || m.back() != q) m.push_back(q);
    }
    while (m.size() > 1 && m.front() == m.back()) m.pop_back();
    return m;
  };
  out->outer = ring(in.outer);
  out->holes.clear();
  if (out->outer.size() < 3 || std::abs(SignedArea(out->outer)) < 1e-6) return false;
  for (const auto& h : in.holes) {
    Ring m = ring(h);
    if (m.size() >= 3 && std::abs(SignedArea(m)) >= 1e-6) out->holes.push_back(std::move(m));
  }
  Orient(out);
  return true;
}

// As MapPolygonOnce; a ring that crosses itself (in the model, or once rounded) is
// replaced by the largest part of the polygon's union with itself, which is valid.
bool MapPolygon(const Polygon& in, const Frame& frame, Polygon* out, bool* repaired = nullptr) {
  if (!MapPolygonOnce(in, frame, out)) return false;
  if (Valid(*out)) return true;
  // The largest simple loop of the outer ring; holes that cross themselves or leave it go.
  std::vector<Ring> loops = SplitSelfIntersections(out->outer);
  if (loops.empty()) return false;
  std::sort(loops.begin(), loops.end(),
            [](const Ring& a, const Ring& b) { return std::abs(SignedArea(a)) > std::abs(SignedArea(b)); });
  Polygon part{loops[0], {}};
  for (const auto& h : out->holes)
    if (!RingSelfIntersects(h) && PointInRing(h[0], part.outer)) part.holes.push_back(h);
  Polygon fixed;
  const Frame local = Frame::Local(frame.decimals());  // already in the output frame: round only
  if (!MapPolygonOnce(part, local, &fixed) || !Valid(fixed)) return false;
  *out = std::move(fixed);
  if (repaired) *repaired = true;
  return true;
}

void CheckFiniteRing(const Ring& r, const std::string& what) {
  for (const auto& p : r)
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
      throw InputError(what + " has a NaN or infinite coordinate; such a model cannot be exported");
}

}  // namespace

void CheckFinite(const Building& b) {
  auto poly = [](const Polygon& p, const std::string& what) {
    CheckFiniteRing(p.outer, what);
    for (const auto& h : p.holes) CheckFiniteRing(h, what);
  };
  poly(b.footprint, "building " + b.id + " footprint");
  for (const auto& s : b.storeys) {
    const std::string st = "storey " + std::to_string(s.index);
    if (!std::isfinite(s.elevation_m) || !std::isfinite(s.height_m))
      throw InputError(st + " has a NaN or infinite elevation or height; such a model cannot be exported");
    for (const auto& sp : s.spaces) poly(sp.polygon, "space " + sp.id);
    for (const auto& w : s.walls) CheckFiniteRing({w.start, w.end}, "wall " + w.id);
    for (const auto& o : s.openings) {
      CheckFiniteRing({o.centre}, "opening " + o.id);
      if (!std::isfinite(o.width_m) || !std::isfinite(o.height_m) || !std::isfinite(o.sill_m))
        throw InputError("opening " + o.id + " has a NaN or infinite size; such a model cannot be exported");
    }
  }
}

BuildingShape BuildShapes(const Building& b, const Frame& frame, Report* report) {
  BuildingShape out;
  const auto storeys = b.StoreysByIndex();
  double zlo = 0, zhi = 3.0;
  if (!storeys.empty()) {
    zlo = storeys.front()->elevation_m;
    zhi = zlo;
    for (const Storey* s : storeys) {
      zlo = std::min(zlo, s->elevation_m);
      zhi = std::max(zhi, s->elevation_m + s->height_m);
    }
  }
  out.z_min = frame.MapZ(zlo);
  out.z_max = frame.MapZ(zhi);

  Polygon fp;
  if (!b.footprint.outer.empty() && MapPolygon(b.footprint, frame, &fp)) {
    out.exterior = ExtrudePolygon(fp, out.z_min, out.z_max);
    out.exterior_kinds.assign(out.exterior.size(), SurfaceKind::kOuterWall);
    out.exterior_kinds[0] = SurfaceKind::kGround;
    out.exterior_kinds[1] = SurfaceKind::kRoof;
  } else if (report) {
    report->Add(Code::kExportNoFootprint, Severity::kWarning, "export", b.id,
                "no usable footprint: the building's exterior shell is not written");
  }

  for (const Storey* st : storeys) {
    const double z0 = frame.MapZ(st->elevation_m), z1 = frame.MapZ(st->elevation_m + st->height_m);
    std::vector<size_t> first_index;  // space index in out.spaces per st->spaces entry
    for (const auto& sp : st->spaces) {
      Polygon p;
      bool repaired = false;
      if (z1 <= z0 || !MapPolygon(sp.polygon, frame, &p, &repaired)) {
        if (report)
          report->Add(Code::kExportSpaceSkipped, Severity::kWarning, "export", sp.id,
                      "space polygon (or storey height) collapses at the written precision; left out");
        continue;
      }
      if (repaired && report)
        report->Add(Code::kExportSpaceRepaired, Severity::kWarning, "export", sp.id,
                    "self-intersecting polygon; its largest valid part (" + FormatFixed(Area(p), 2) + " m2 of " +
                        FormatFixed(Area(sp.polygon), 2) + " m2) is written");
      SpaceShape s;
      s.storey = st;
      s.space = &sp;
      s.z0 = z0;
      s.z1 = z1;
      s.faces = ExtrudePolygon(p, z0, z1);
      s.kinds.assign(s.faces.size(), SurfaceKind::kInteriorWall);
      s.kinds[0] = SurfaceKind::kFloor;
      s.kinds[1] = SurfaceKind::kCeiling;
      out.spaces.push_back(std::move(s));
    }
    // Openings: placed in the nearest parallel wall face of each space they join.
    for (const auto& o : st->openings) {
      const Wall* wall = o.wall.empty() ? nullptr : st->FindWall(o.wall);
      const Vec2 c = frame.MapXY(o.centre);
      Vec2 wdir(0, 0);
      if (wall && wall->Length() > 0) wdir = (frame.MapXY(wall->end) - frame.MapXY(wall->start)).normalized();
      const double reach = (wall ? wall->thickness_m / 2 : 0.3) + 0.3;
      bool placed_any = false;
      for (const std::string* sid : {&o.space_a, &o.space_b}) {
        if (sid->empty()) continue;
        SpaceShape* host = nullptr;
        for (auto& s : out.spaces)
          if (s.storey == st && s.space->id == *sid) host = &s;
        if (!host) continue;
        int best = -1;
        double best_d = reach;
        for (size_t fi = 2; fi < host->faces.size(); ++fi) {
          const Vec2 a = host->faces[fi].outer[0].head<2>(), e = host->faces[fi].outer[1].head<2>();
          const Vec2 dir = (e - a).normalized();
          if (wdir.squaredNorm() > 0 && std::abs(dir.x() * wdir.y() - dir.y() * wdir.x()) > 0.17) continue;
          const double d = DistancePointSegment(c, a, e);
          if (d < best_d) {
            best_d = d;
            best = static_cast<int>(fi);
          }
        }
        if (best < 0) continue;
        const Face& f = host->faces[best];
        const Vec3 a = f.outer[0], e = f.outer[1];
        const double len = (e - a).head<2>().norm();
        double width = o.width_m;
        if (len < 0.1) continue;
        if (width > len - 0.04) {
          width = len - 0.04;
          if (report)
            report->Add(Code::kExportOpeningNarrowed, Severity::kInfo, "export", o.id,
                        "narrowed from " + FormatFixed(o.width_m, 2) + " m to the wall face's " +
                            FormatFixed(width, 2) + " m in space " + *sid);
        }
        const double t = std::clamp((c - a.head<2>()).dot((e - a).head<2>()) / (len * len),
                                    (width / 2 + 0.02) / len, 1 - (width / 2 + 0.02) / len);
        const double h0 = width / 2 / len;
        const double zs = frame.Round(host->z0 + std::max(0.0, o.sill_m));
        const double ze = frame.Round(std::min(host->z0 + o.sill_m + o.height_m, host->z1 - 0.01));
        if (ze <= zs + 0.05) continue;
        auto at = [&](double u, double z) {
          const Vec3 p = a + u * (e - a);
          return Vec3(frame.Round(p.x()), frame.Round(p.y()), z);
        };
        OpeningFace of;
        of.opening = &o;
        of.host = best;
        of.primary = !placed_any;
        of.face.outer = {at(t - h0, zs), at(t + h0, zs), at(t + h0, ze), at(t - h0, ze)};
        host->openings.push_back(std::move(of));
        placed_any = true;
      }
      if (placed_any) {
        ++out.openings_placed;
      } else {
        ++out.openings_skipped;
        if (report)
          report->Add(Code::kExportOpeningSkipped, Severity::kWarning, "export", o.id,
                      std::string(OpeningKindName(o.kind)) + " fits no wall face of its spaces; left out");
      }
    }
  }
  return out;
}

void ShapeBounds(const BuildingShape& shape, Vec3* lo, Vec3* hi) {
  *lo = Vec3::Constant(std::numeric_limits<double>::max());
  *hi = -*lo;
  auto take = [&](const Shell& s) {
    for (const auto& f : s)
      for (const auto& p : f.outer) {
        *lo = lo->cwiseMin(p);
        *hi = hi->cwiseMax(p);
      }
  };
  take(shape.exterior);
  for (const auto& s : shape.spaces) take(s.faces);
  if (lo->x() > hi->x()) *lo = *hi = Vec3::Zero();
}

std::string IdMaker::Make(const std::string& wanted) {
  std::string id;
  for (unsigned char c : wanted) {
    const bool ok = std::isalnum(c) || c == '_' || c == '-' || c == '.';
    id += ok ? static_cast<char>(c) : '_';
  }
  if (id.empty() || !(std::isalpha(static_cast<unsigned char>(id[0])) || id[0] == '_')) id = "id_" + id;
  std::string unique = id;
  for (int k = 2; used_.count(unique); ++k) unique = id + "_" + std::to_string(k);
  used_.insert(unique);
  return unique;
}

}  // namespace indoorkit::exporter
