// Stage 1: find the plan sheet in the photo and rectify it.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "indoorkit/navmodel/error.h"
#include "stages.h"
#include "text_reader.h"

namespace indoorkit::plans {

namespace {

uint32_t Be32(const uint8_t* p) { return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3]; }

// Image size from the header, before decoding: PNG IHDR or JPEG SOFn.
bool PeekSize(const std::vector<uint8_t>& b, int* w, int* h, std::string* type) {
  if (b.size() >= 24 && b[0] == 0x89 && b[1] == 'P' && b[2] == 'N' && b[3] == 'G') {
    *type = "PNG";
    *w = int(std::min<uint32_t>(Be32(&b[16]), 1u << 30));
    *h = int(std::min<uint32_t>(Be32(&b[20]), 1u << 30));
    return true;
  }
  if (b.size() >= 4 && b[0] == 0xFF && b[1] == 0xD8) {
    *type = "JPEG";
    size_t i = 2;
    while (i + 9 < b.size()) {
      if (b[i] != 0xFF) { ++i; continue; }
      const uint8_t m = b[i + 1];
      if (m == 0xD8 || m == 0x01 || (m >= 0xD0 && m <= 0xD7)) { i += 2; continue; }
      const size_t len = size_t(b[i + 2]) << 8 | b[i + 3];
      if (m >= 0xC0 && m <= 0xCF && m != 0xC4 && m != 0xC8 && m != 0xCC) {
        *h = int(b[i + 5]) << 8 | b[i + 6];
        *w = int(b[i + 7]) << 8 | b[i + 8];
        return true;
      }
      i += 2 + len;
    }
    return false;
  }
  return false;
}

}  // namespace

cv::Mat3b DecodePhoto(const std::vector<uint8_t>& bytes, const std::string& name) {
  int w = 0, h = 0;
  std::string type;
  if (!PeekSize(bytes, &w, &h, &type)) {
    if (type == "JPEG") throw ParseError(name, "", "truncated or corrupt JPEG (no frame header)");
    throw UnsupportedFormatError(name, "not a PNG or JPEG image");
  }
  const double mp = double(w) * double(h) / 1e6;
  if (w <= 0 || h <= 0) throw ParseError(name, "", type + " header declares an empty image");
  if (mp > 80.0)
    throw InputError(name + ": " + type + " declares " + std::to_string(w) + "x" + std::to_string(h) +
                     " pixels (" + std::to_string(int(mp)) + " MP); refusing more than 80 MP");
  cv::Mat img = cv::imdecode(bytes, cv::IMREAD_COLOR);
  if (img.empty()) throw ParseError(name, "", "cannot decode the " + type + " image (truncated or corrupt)");
  if (type == "JPEG") {
    // libjpeg fills a truncated file's missing rows with grey and succeeds: look for the EOI.
    bool eoi = false;
    for (size_t i = bytes.size(); i >= 2 && i + 64 > bytes.size(); --i)
      if (bytes[i - 2] == 0xFF && bytes[i - 1] == 0xD9) { eoi = true; break; }
    if (!eoi) throw ParseError(name, "", "truncated JPEG (no end-of-image marker)");
  }
  return img;
}

namespace {

cv::Point2d Undistort(const cv::Point2d& p, const cv::Point2d& c, double kappa) {
  const cv::Point2d d = p - c;
  return c + d * (1 + kappa * (d.x * d.x + d.y * d.y));
}

cv::Point2d Distort(const cv::Point2d& u, const cv::Point2d& c, double kappa) {
  const cv::Point2d du = u - c;
  cv::Point2d d = du;
  for (int i = 0; i < 8; ++i) d = du / (1 + kappa * (d.x * d.x + d.y * d.y));
  return c + d;
}

struct Line {  // n . p = d, |n| = 1
  cv::Point2d n;
  double d;
};

Line FitLine(const std::vector<cv::Point2d>& pts, double* rms) {
  cv::Point2d m(0, 0);
  for (const auto& p : pts) m += p;
  m /= double(pts.size());
  double sxx = 0, sxy = 0, syy = 0;
  for (const auto& p : pts) {
    const cv::Point2d q = p - m;
    sxx += q.x * q.x;
    sxy += q.x * q.y;
    syy += q.y * q.y;
  }
  const double theta = 0.5 * std::atan2(2 * sxy, sxx - syy);  // direction of the line
  const cv::Point2d n(-std::sin(theta), std::cos(theta));
  Line l{n, n.dot(m)};
  double ss = 0;
  for (const auto& p : pts) ss += std::pow(n.dot(p) - l.d, 2);
  *rms = std::sqrt(ss / double(pts.size()));
  return l;
}

cv::Point2d Intersect(const Line& a, const Line& b) {
  const double det = a.n.x * b.n.y - a.n.y * b.n.x;
  return {(a.d * b.n.y - a.n.y * b.d) / det, (a.n.x * b.d - a.d * b.n.x) / det};
}

// The share of `samples` - 1 points evenly along the stretch [t0, t1] of segment a-b (points
// in the frame `dist` is offset from by `origin`) that lie within `within` px of an edge of
// `dist` (a distance transform to the edges): how far a quad's side runs along them.
double ShareAlongEdges(const cv::Mat1f& dist, cv::Point origin, const cv::Point2d& a, const cv::Point2d& b, double t0,
                       double t1, int samples, float within) {
  int n = 0;
  for (int k = 1; k < samples; ++k) {
    const cv::Point2d p = a + (b - a) * (t0 + (t1 - t0) * k / samples);
    const int x = int(std::lround(p.x)) - origin.x, y = int(std::lround(p.y)) - origin.y;
    n += x >= 0 && y >= 0 && x < dist.cols && y < dist.rows && dist(y, x) < within;
  }
  return double(n) / (samples - 1);
}

// Orders four points TL, TR, BR, BL.
std::vector<cv::Point2d> OrderCorners(std::vector<cv::Point2d> p) {
  cv::Point2d c(0, 0);
  for (const auto& q : p) c += q;
  c /= 4.0;
  std::sort(p.begin(), p.end(), [&](const cv::Point2d& a, const cv::Point2d& b) {
    return std::atan2(a.y - c.y, a.x - c.x) < std::atan2(b.y - c.y, b.x - c.x);
  });
  // atan2 order from -pi: TL (-135), TR (-45), BR (45), BL (135) for a roughly upright quad.
  return p;
}

// Zhang & He, "Whiteboard scanning": aspect ratio and focal length from a rectangle's image.
double RectangleAspect(const std::vector<cv::Point2d>& q, const cv::Point2d& pp, double* focal) {
  // m1 (0,0) TL, m2 (w,0) TR, m3 (0,h) BL, m4 (w,h) BR.
  auto H = [&](const cv::Point2d& p) { return cv::Vec3d(p.x - pp.x, p.y - pp.y, 1); };
  const cv::Vec3d m1 = H(q[0]), m2 = H(q[1]), m4 = H(q[2]), m3 = H(q[3]);
  const double k2 = m1.cross(m4).dot(m3) / m2.cross(m4).dot(m3);
  const double k3 = m1.cross(m4).dot(m2) / m3.cross(m4).dot(m2);
  const cv::Vec3d n2 = k2 * m2 - m1, n3 = k3 * m3 - m1;
  const double f2 = -(n2[0] * n3[0] + n2[1] * n3[1]) / (n2[2] * n3[2]);
  // With the focal length: the rectangle's true aspect. Near a fronto-parallel view, or with
  // the sheet tilted about one axis only, the focal is not observable; the side lengths alone
  // would keep the foreshortening (10 % at a 25 degree tilt), so a typical phone focal length
  // (0.9 x the long side, a 58 degree field of view) stands in for it.
  auto aspect_for = [&](double ff2) {
    const double a2 = (n2[0] * n2[0] + n2[1] * n2[1]) / ff2 + n2[2] * n2[2];
    const double a3 = (n3[0] * n3[0] + n3[1] * n3[1]) / ff2 + n3[2] * n3[2];
    return std::sqrt(a2 / a3);
  };
  const double f_typical = 0.9 * 2 * std::max(pp.x, pp.y);
  const double side_ratio = (std::hypot(q[1].x - q[0].x, q[1].y - q[0].y) + std::hypot(q[2].x - q[3].x, q[2].y - q[3].y)) /
                            (std::hypot(q[3].x - q[0].x, q[3].y - q[0].y) + std::hypot(q[2].x - q[1].x, q[2].y - q[1].y));
  auto fallback = [&]() {
    *focal = 0;
    const double a = aspect_for(f_typical * f_typical);
    return std::isfinite(a) && a > 0.3 && a < 3.5 ? a : side_ratio;
  };
  if (!(f2 > 0) || std::abs(n2[2] * n3[2]) < 1e-12) return fallback();
  const double f = std::sqrt(f2);
  const double aspect = aspect_for(f2);
  // An unstable focal (nearly fronto-parallel view) is not worth trusting, nor one no camera
  // has: phone and compact lenses span about 0.6 (ultra-wide aside) to 2.2 (3x tele) times
  // the image's long side. Out of that range the quad's corners, not the lens, speak (a
  // corner a few pixels off gave 0.45 x and a sheet 12 % too long).
  const double long_side = 2 * std::max(pp.x, pp.y);
  if (f < 0.6 * long_side || f > 2.2 * long_side || !std::isfinite(aspect)) return fallback();
  *focal = f;
  return aspect;
}

// The sheet inside a frame, in the frame's rectified image: from each side inwards, the
// first stretch that is paper-bright (92 % of the paper) for 5 px, provided the band outside
// it is clearly not paper (below 80 %: a vignetted edge of a bare sheet is no frame). Sides
// are looked at in the middle 60 % of their length, by the median across (plan lines and
// text are sparse there). The whole image when there is no frame, or when the bands are not
// of one width.
cv::Rect PaperInsideFrame(const cv::Mat3b& rect) {
  const cv::Rect whole(0, 0, rect.cols, rect.rows);
  if (rect.cols < 100 || rect.rows < 100) return whole;
  cv::Mat1b g;
  cv::cvtColor(rect, g, cv::COLOR_BGR2GRAY);
  std::vector<uchar> centre;
  for (int y = rect.rows / 4; y < 3 * rect.rows / 4; y += 4)
    for (int x = rect.cols / 4; x < 3 * rect.cols / 4; x += 4) centre.push_back(g(y, x));
  std::nth_element(centre.begin(), centre.begin() + long(0.9 * double(centre.size())), centre.end());
  const double paper = centre[size_t(0.9 * double(centre.size()))];
  if (paper < 60) return whole;
  // Median of line k (a column for the left and right sides, a row for top and bottom) over
  // the middle 60 % across.
  auto line_median = [&](bool column, int k) {
    std::vector<uchar> v;
    const int n = column ? g.rows : g.cols;
    for (int i = n / 5; i < 4 * n / 5; i += 2) v.push_back(column ? g(i, k) : g(k, i));
    std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
    return double(v[v.size() / 2]);
  };
  // Per side (left, right, top, bottom): the profile inwards and the first paper stretch.
  const int kSides = 4;
  std::vector<double> prof[kSides];
  int at[kSides];
  for (int sd = 0; sd < kSides; ++sd) {
    const bool column = sd < 2, from_end = sd % 2 == 1;
    const int n = column ? g.cols : g.rows;
    const int limit = n / 10;
    auto& m = prof[sd];
    m.resize(size_t(limit + 5));
    for (int i = 0; i < limit + 5; ++i) m[size_t(i)] = line_median(column, from_end ? n - 1 - i : i);
    at[sd] = -1;
    for (int i = 0; i < limit && at[sd] < 0; ++i) {
      bool bright = true;
      for (int k = 0; k < 5 && bright; ++k) bright = m[size_t(i + k)] >= 0.92 * paper;
      if (bright) at[sd] = i;
    }
  }
  // The band outside an inset is frame when it is clearly darker than paper.
  auto band_is_frame = [&](int sd, int w) {
    if (w < 3 || w + 5 > int(prof[sd].size())) return false;
    double outside = 0;
    for (int k = 0; k + 2 < w; ++k) outside += prof[sd][size_t(k)];
    return outside / (w - 2) < 0.8 * paper;
  };
  std::vector<int> good;
  for (int sd = 0; sd < kSides; ++sd)
    if (at[sd] >= 3 && band_is_frame(sd, at[sd])) good.push_back(at[sd]);
  if (good.size() < 2) return whole;
  std::sort(good.begin(), good.end());
  const int w = good[good.size() / 2];
  // A frame is a band of one width all round (so it is in the rectified image, whatever the
  // perspective). A side whose paper starts elsewhere (a coloured title band, a legend
  // panel along the edge) takes the others' width if its band is frame-dark as well.
  int v[kSides];
  for (int sd = 0; sd < kSides; ++sd) {
    if (at[sd] >= 0 && std::abs(at[sd] - w) <= 0.3 * w + 3) v[sd] = at[sd];
    else if (band_is_frame(sd, w)) v[sd] = w;
    else return whole;
  }
  const int l = v[0], r = v[1], t = v[2], b = v[3];
  return cv::Rect(l, t, rect.cols - l - r, rect.rows - t - b);
}

// A sheet whose outline no closed edge follows (a note pinned over the board's edge joins its
// contour; a white board on a pale wall has its outline broken where the two meet): its four
// sides are still long straight edges. Segments (LSD) are gathered into lines; any two lines
// of each orientation bound a quad, taken where every side runs along an edge (half its
// length, and half of each end's eighth: a corner where two edges meet, not two lines crossing
// on the open wall) and the band outside each side, 3-6 % of the photo's long side out, is
// background clearly darker than the quad's paper (on a scan a room drawn in thick walls has
// paper beyond them). The largest such quad; its contour the edge pixels along its sides.
bool QuadFromLines(const cv::Mat1b& gray, const cv::Mat1b& edges, double min_area,
                   std::vector<cv::Point>* quad, std::vector<cv::Point>* contour) {
  const double long_side = std::max(gray.cols, gray.rows);
  struct Cluster {
    cv::Point2d p, d;
    std::vector<std::pair<double, double>> spans;
    double cover = 0;
  };
  std::vector<cv::Vec4f> segs;
  cv::createLineSegmentDetector(cv::LSD_REFINE_STD)->detect(gray, segs);
  auto seg_len = [](const cv::Vec4f& s) { return std::hypot(s[2] - s[0], s[3] - s[1]); };
  std::stable_sort(segs.begin(), segs.end(),
                   [&](const cv::Vec4f& a, const cv::Vec4f& b) { return seg_len(a) > seg_len(b); });
  std::vector<Cluster> lines;
  for (const auto& s : segs) {
    const double len = seg_len(s);
    if (len < 0.03 * long_side) break;
    const cv::Point2d a(s[0], s[1]), b(s[2], s[3]), d = (b - a) / len;
    Cluster* home = nullptr;
    for (auto& l : lines)
      if (std::abs(l.d.cross(d)) < std::sin(2.0 * CV_PI / 180) && std::abs((a - l.p).cross(l.d)) < 3 &&
          std::abs((b - l.p).cross(l.d)) < 3) {
        home = &l;
        break;
      }
    if (!home) {
      lines.push_back({(a + b) * 0.5, d, {}, 0});
      home = &lines.back();
    }
    const double ta = (a - home->p).dot(home->d), tb = (b - home->p).dot(home->d);
    home->spans.push_back({std::min(ta, tb), std::max(ta, tb)});
  }
  for (auto& l : lines) {  // the length the line's segments cover
    std::sort(l.spans.begin(), l.spans.end());
    double end = -1e18;
    for (const auto& [t0, t1] : l.spans) {
      if (t1 > end) l.cover += t1 - std::max(t0, end);
      end = std::max(end, t1);
    }
  }
  std::stable_sort(lines.begin(), lines.end(), [](const Cluster& a, const Cluster& b) { return a.cover > b.cover; });
  std::vector<const Cluster*> across, down;  // nearer horizontal, nearer vertical
  for (const auto& l : lines) {
    if (l.cover < 0.1 * long_side || across.size() + down.size() >= 40) break;
    (std::abs(l.d.x) >= std::abs(l.d.y) ? across : down).push_back(&l);
  }
  cv::Mat1f dist;
  cv::distanceTransform(~edges, dist, cv::DIST_L2, 3);
  auto on_edge = [&](const cv::Point2d& a, const cv::Point2d& b, double t0, double t1) {
    return ShareAlongEdges(dist, {0, 0}, a, b, t0, t1, 40, 2.5f);
  };
  auto meet = [](const Cluster& a, const Cluster& b) {
    return a.p + a.d * ((b.p - a.p).cross(b.d) / a.d.cross(b.d));
  };
  struct Quad {
    std::vector<cv::Point2d> c;  // TL TR BR BL
    double area;
  };
  std::vector<Quad> quads;
  for (size_t i = 0; i < across.size(); ++i)
    for (size_t j = 0; j < across.size(); ++j)
      for (size_t k = 0; k < down.size(); ++k)
        for (size_t m = 0; m < down.size(); ++m) {
          if (i == j || k == m) continue;
          const cv::Point2d tl = meet(*across[i], *down[k]), tr = meet(*across[i], *down[m]),
                            br = meet(*across[j], *down[m]), bl = meet(*across[j], *down[k]);
          if (tl.y >= bl.y || tr.y >= br.y || tl.x >= tr.x || bl.x >= br.x) continue;
          const std::vector<cv::Point2d> c{tl, tr, br, bl};
          bool inside = true;
          for (const auto& p : c) inside = inside && p.x > 4 && p.y > 4 && p.x < gray.cols - 5 && p.y < gray.rows - 5;
          if (!inside) continue;
          const std::vector<cv::Point2f> cf(c.begin(), c.end());
          if (!cv::isContourConvex(cf)) continue;
          const double area = cv::contourArea(cf);
          if (area < min_area) continue;
          bool sides = true;
          for (int e = 0; e < 4 && sides; ++e) {
            const cv::Point2d a = c[size_t(e)], b = c[size_t((e + 1) % 4)];
            sides = on_edge(a, b, 0, 1) >= 0.5 && on_edge(a, b, 0, 0.125) >= 0.5 && on_edge(a, b, 0.875, 1) >= 0.5;
          }
          if (sides) quads.push_back({c, area});
        }
  std::stable_sort(quads.begin(), quads.end(), [](const Quad& a, const Quad& b) { return a.area > b.area; });
  // The largest 200 looked at: on a scan, every room and panel bounds quads.
  if (quads.size() > 200) quads.resize(200);
  for (const auto& q : quads) {
    // The paper: the median over a grid spanning the quad (bilinear in its corners).
    std::vector<uchar> v;
    for (int a = 1; a < 40; ++a)
      for (int b = 1; b < 40; ++b) {
        const double u = a / 40.0, w = b / 40.0;
        const cv::Point2d p = (q.c[0] * (1 - u) + q.c[1] * u) * (1 - w) + (q.c[3] * (1 - u) + q.c[2] * u) * w;
        v.push_back(gray(int(std::lround(p.y)), int(std::lround(p.x))));
      }
    std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
    const double paper = std::max(1, int(v[v.size() / 2]));
    const cv::Point2d centre = (q.c[0] + q.c[1] + q.c[2] + q.c[3]) * 0.25;
    int bands = 0;
    double sum = 0, worst = 0;
    for (int e = 0; e < 4; ++e) {
      const cv::Point2d a = q.c[size_t(e)], b = q.c[size_t((e + 1) % 4)];
      const cv::Point2d d = (b - a) / cv::norm(b - a);
      cv::Point2d out(d.y, -d.x);
      if (out.dot((a + b) * 0.5 - centre) < 0) out = -out;
      std::vector<uchar> band;
      for (int t = 1; t < 50; ++t)
        for (int o = 0; o <= 6; ++o) {
          const cv::Point2d p = a + (b - a) * (t / 50.0) + out * ((0.03 + 0.005 * o) * long_side);
          const int x = int(std::lround(p.x)), y = int(std::lround(p.y));
          if (x >= 0 && y >= 0 && x < gray.cols && y < gray.rows) band.push_back(gray(y, x));
        }
      if (band.size() < 50) continue;  // the side runs along the photo's edge
      std::nth_element(band.begin(), band.begin() + long(band.size() / 2), band.end());
      const double r = band[band.size() / 2] / paper;
      ++bands;
      sum += r;
      worst = std::max(worst, r);
    }
    if (bands < 3 || worst >= 0.95 || sum / bands >= 0.85) continue;
    quad->clear();
    for (const auto& p : q.c) quad->emplace_back(int(std::lround(p.x)), int(std::lround(p.y)));
    contour->clear();
    for (int y = 0; y < edges.rows; ++y)
      for (int x = 0; x < edges.cols; ++x) {
        if (!edges(y, x)) continue;
        bool near = false;
        for (int e = 0; e < 4 && !near; ++e) {
          const cv::Point2d a = q.c[size_t(e)], ab = q.c[size_t((e + 1) % 4)] - a, p(x, y);
          const double t = (p - a).dot(ab) / ab.dot(ab);
          near = t >= 0 && t <= 1 && std::abs((p - a).cross(ab)) / cv::norm(ab) < 2.0;
        }
        if (near) contour->emplace_back(x, y);
      }
    return true;
  }
  return false;
}

// The grey level that the given share of the mask's pixels reach or exceed (0.5: the median).
double Level(const cv::Mat1b& gray, const cv::Mat1b& mask, double share) {
  int hist[256] = {0}, n = 0;
  for (int y = 0; y < gray.rows; ++y)
    for (int x = 0; x < gray.cols; ++x)
      if (mask(y, x)) ++hist[gray(y, x)], ++n;
  for (int v = 255, above = 0; v >= 0; --v)
    if ((above += hist[v]) >= share * n) return double(v);
  return 0.0;
}

}  // namespace

}  // namespace indoorkit::plans

namespace indoorkit {
void SheetOptions::Check() const {
  IK_CHECK(work_long_side_px >= 300 && work_long_side_px <= 4000);
  IK_CHECK(rectified_long_side_px >= 500 && rectified_long_side_px <= 10000);
  IK_CHECK(min_sheet_fraction > 0 && min_sheet_fraction < 1);
}

}  // namespace indoorkit

namespace indoorkit::plans {

SheetResult FindAndRectifySheet(const cv::Mat3b& photo, const SheetOptions& opt, Report* report) {
  opt.Check();
  SheetResult res;
  const double f = double(opt.work_long_side_px) / std::max(photo.cols, photo.rows);
  cv::Mat3b small;
  cv::resize(photo, small, cv::Size(), f, f, cv::INTER_AREA);
  cv::Mat1b gray;
  cv::cvtColor(small, gray, cv::COLOR_BGR2GRAY);
  cv::GaussianBlur(gray, gray, cv::Size(5, 5), 1.2);
  cv::Mat1b thin_edges, edges;
  cv::Canny(gray, thin_edges, 20, 60);
  cv::dilate(thin_edges, edges, cv::Mat());
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(edges, contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
  const double img_area = double(small.cols) * small.rows;
  const int long_side = std::max(small.cols, small.rows);
  // Candidates: large convex quadrilaterals whose inside is bright.
  struct Cand {
    std::vector<cv::Point> contour;
    std::vector<cv::Point> quad;
    double area, brightness;
  };
  std::vector<Cand> cands;
  for (const auto& c : contours) {
    if (c.size() < 40) continue;
    std::vector<cv::Point> hull;
    cv::convexHull(c, hull);
    const double a = cv::contourArea(hull);
    if (a < opt.min_sheet_fraction * img_area || a > 0.985 * img_area) continue;
    std::vector<cv::Point> q;
    cv::approxPolyDP(hull, q, 0.02 * cv::arcLength(hull, true), true);
    if (q.size() != 4 || !cv::isContourConvex(q)) continue;
    // A quad with two corners on the image border is the photo's own crop of a wall or a
    // backdrop, not a sheet.
    int on_border = 0;
    for (const auto& p : q)
      on_border += p.x <= 3 || p.y <= 3 || p.x >= small.cols - 4 || p.y >= small.rows - 4;
    if (on_border >= 2) continue;
    // The contour must follow the quad's sides (not a blob whose hull happens to be a quad).
    double on = 0;
    for (const auto& p : c) on += std::abs(cv::pointPolygonTest(q, p, true)) < 4.0;
    if (on < 0.6 * c.size()) continue;
    // ... and every side of it: a note pinned beside the frame joins its contour, and the
    // hull's quad then has a side along no edge at all (rectified, the plan was sheared out
    // of the image).
    {
      const cv::Rect bb = cv::boundingRect(c) - cv::Point(5, 5) + cv::Size(10, 10);
      cv::Mat1b line(bb.size(), uchar(255));
      for (const auto& p : c) line(p.y - bb.y, p.x - bb.x) = 0;
      cv::Mat1f dist;
      cv::distanceTransform(line, dist, cv::DIST_L2, 3);
      bool followed = true;
      for (int k = 0; k < 4 && followed; ++k)
        followed = ShareAlongEdges(dist, bb.tl(), q[size_t(k)], q[size_t((k + 1) % 4)], 0, 1, 20, 4.0f) >= 0.5;
      if (!followed) continue;
    }
    cv::Mat1b mask = cv::Mat1b::zeros(small.size());
    cv::fillConvexPoly(mask, q, 255);
    const double bright = cv::mean(gray, mask)[0];
    {
      // A quad drawn on the paper (a building's closed outer wall on a scan or a render, a
      // panel's frame) has the same paper beyond its line: the band 1.5-4 % of the long side
      // out from it is, by its median, as bright as the paper inside (its 90th percentile;
      // 0.95 at least). A sheet's or a board's edge has the wall beyond it, or its frame
      // (generated photos, the largest quad: 0.60-0.85). Taken for a frame, a scan's outer
      // wall had the plan cut out inside it, its rooms at the picture's edge. Where most of
      // that band lies outside the picture, nothing is told: a render's thin border drawn a
      // few pixels from its edge (the real simple_capture) is its sheet's outline.
      const int r1 = std::max(2, int(0.015 * long_side)), r2 = std::max(r1 + 2, int(0.04 * long_side));
      const cv::Rect roi = (cv::boundingRect(q) - cv::Point(r2, r2) + cv::Size(2 * r2, 2 * r2)) & cv::Rect(cv::Point(0, 0), small.size());
      cv::Mat1f out;
      cv::distanceTransform(~mask(roi), out, cv::DIST_L2, cv::DIST_MASK_PRECISE);
      const cv::Mat1b band = (out > r1) & (out <= r2);
      const double whole_band = cv::arcLength(q, true) * (r2 - r1) + M_PI * (r2 * r2 - r1 * r1);
      if (cv::countNonZero(band) >= 0.6 * whole_band && Level(gray(roi), band, 0.5) >= 0.95 * Level(gray(roi), mask(roi), 0.1))
        continue;
    }
    cands.push_back({c, q, a, bright});
  }
  if (cands.empty()) {
    Cand c;
    if (QuadFromLines(gray, thin_edges, opt.min_sheet_fraction * img_area, &c.quad, &c.contour)) {
      c.area = cv::contourArea(c.quad);
      cv::Mat1b mask = cv::Mat1b::zeros(small.size());
      cv::fillConvexPoly(mask, c.quad, 255);
      c.brightness = cv::mean(gray, mask)[0];
      cands.push_back(std::move(c));
      if (report)
        report->Add(Code::kPlanSheetFromLines, Severity::kInfo, "sheet", "",
                    "no closed outline round the sheet; its sides were found as four straight edges");
    }
  }
  if (cands.empty()) {
    // No sheet edge: the photo is the sheet (a scan or a render).
    if (report)
      report->Add(Code::kPlanNoSheetQuad, Severity::kInfo, "sheet", "",
                  "no sheet outline found; the whole photo is taken as the sheet");
    res.found = false;
    res.rectified = photo.clone();
    res.aspect = double(photo.cols) / photo.rows;
    res.photo_from_rectified = cv::Matx33d::eye();
    res.corners = {{0, 0}, {double(photo.cols), 0}, {double(photo.cols), double(photo.rows)}, {0, double(photo.rows)}};
    return res;
  }
  // The largest bright quadrilateral: the board or the sheet (coplanar rectangles, either
  // rectifies the plan).
  double best_bright = 0;
  for (const auto& c : cands) best_bright = std::max(best_bright, c.brightness);
  const Cand* best = nullptr;
  for (const auto& c : cands)
    if (c.brightness > 0.75 * best_bright && (!best || c.area > best->area)) best = &c;
  // ... unless it is a stretch of wall round the sheet (bounded by a pillar, a ceiling, a
  // skirting board; seed 72). A board's frame is a band, so the next quad inside a board (a
  // quad's edge gives a few contours a pixel or two apart, within 3 % in area) covers most of
  // it; a wall's stretch round a sheet is wall, no paper: when the next quad inside covers
  // under half, is clearly brighter, and the ring between the two holds no paper (its bright
  // pixels, the 90th percentile, clearly darker than the inner quad's), the inner quad is the
  // sheet or its board. A sheet round its plan's outline, a title band and panels darkening
  // it, has paper in that ring (seed 253).
  for (;;) {
    const Cand* inner = nullptr;
    for (const auto& c : cands) {
      if (c.area >= 0.97 * best->area || (inner && c.area <= inner->area)) continue;
      bool inside = true;
      for (const auto& p : c.quad) inside = inside && cv::pointPolygonTest(best->quad, p, false) > 0;
      if (inside) inner = &c;
    }
    if (!inner || inner->area >= 0.5 * best->area || inner->brightness < 1.08 * best->brightness) break;
    cv::Mat1b in = cv::Mat1b::zeros(gray.size()), ring = cv::Mat1b::zeros(gray.size());
    cv::fillConvexPoly(in, inner->quad, 255);
    cv::fillConvexPoly(ring, best->quad, 255);
    ring &= ~in;
    if (Level(gray, ring, 0.1) >= 0.92 * Level(gray, in, 0.1)) break;
    best = inner;
  }
  res.found = true;

  // Sides: contour points near each quad side, away from the corners, in full-res pixels.
  std::vector<cv::Point2d> q(4);
  for (int i = 0; i < 4; ++i) q[size_t(i)] = cv::Point2d(best->quad[size_t(i)]) / f;
  q = OrderCorners(q);
  std::vector<std::vector<cv::Point2d>> side_pts(4);
  for (const auto& p0 : best->contour) {
    const cv::Point2d p = cv::Point2d(p0) / f;
    for (int s = 0; s < 4; ++s) {
      const cv::Point2d a = q[size_t(s)], b = q[size_t((s + 1) % 4)];
      const cv::Point2d ab = b - a;
      const double t = (p - a).dot(ab) / ab.dot(ab);
      if (t < 0.08 || t > 0.92) continue;
      const double dist = std::abs((p - a).cross(ab)) / std::sqrt(ab.dot(ab));
      if (dist < 6.0 / f) side_pts[size_t(s)].push_back(p);
    }
  }
  const cv::Point2d centre(photo.cols / 2.0, photo.rows / 2.0);
  auto residual = [&](double kappa, std::vector<Line>* lines) {
    double total = 0;
    size_t n = 0;
    for (int s = 0; s < 4; ++s) {
      if (side_pts[size_t(s)].size() < 10) return 1e9;
      std::vector<cv::Point2d> u;
      for (const auto& p : side_pts[size_t(s)]) u.push_back(Undistort(p, centre, kappa));
      double rms;
      const Line l = FitLine(u, &rms);
      if (lines) lines->push_back(l);
      total += rms * rms * double(u.size());
      n += u.size();
    }
    return std::sqrt(total / double(n));
  };
  // Plumb-line estimate of the radial distortion: the sheet's edges must be straight.
  double kappa = 0;
  if (opt.estimate_distortion) {
    const double r2 = centre.x * centre.x + centre.y * centre.y;
    double best_r = residual(0, nullptr);
    for (double k = -0.30; k <= 0.15 + 1e-9; k += 0.005) {
      const double r = residual(k / r2, nullptr);
      if (r < best_r) {
        best_r = r;
        kappa = k / r2;
      }
    }
    for (double step = 0.0025; step > 1e-5; step /= 2) {
      for (double k : {kappa * r2 - step, kappa * r2 + step}) {
        const double r = residual(k / r2, nullptr);
        if (r < best_r) {
          best_r = r;
          kappa = k / r2;
        }
      }
    }
  }
  std::vector<Line> lines;
  res.edge_residual_px = residual(kappa, &lines);
  res.kappa = kappa;
  if (lines.size() == 4) {
    for (int i = 0; i < 4; ++i) q[size_t(i)] = Intersect(lines[size_t((i + 3) % 4)], lines[size_t(i)]);
  } else {
    for (auto& p : q) p = Undistort(p, centre, kappa);
  }
  res.corners = q;
  res.aspect = RectangleAspect(q, centre, &res.focal_px);
  if (!(res.aspect > 0.3 && res.aspect < 3.5)) res.aspect = 1.414;
  // No larger than the sheet's resolution in the photo: upsampling adds pixels, not detail.
  double src_long = 0;
  for (int i = 0; i < 4; ++i) src_long = std::max(src_long, cv::norm(q[size_t(i)] - q[size_t((i + 1) % 4)]));
  // Small inputs are upsampled to 2000 px: the morphology below has pixel-sized steps.
  const int long_px = std::clamp(int(std::lround(1.1 * src_long)), std::min(2000, opt.rectified_long_side_px), opt.rectified_long_side_px);
  const int W = res.aspect >= 1 ? long_px : int(std::lround(long_px * res.aspect));
  const int H = res.aspect >= 1 ? int(std::lround(long_px / res.aspect)) : long_px;
  const std::vector<cv::Point2f> dst = {{0, 0}, {float(W), 0}, {float(W), float(H)}, {0, float(H)}};
  std::vector<cv::Point2f> src;
  for (const auto& p : q) src.emplace_back(float(p.x), float(p.y));
  const cv::Matx33d Hm = cv::getPerspectiveTransform(dst, src);
  res.photo_from_rectified = Hm;
  // One remap: rectified pixel -> undistorted photo pixel -> distorted photo pixel. The map is
  // smooth, so it is computed every 8 pixels and interpolated (error well below 0.05 px).
  const int step = 8;
  const int gw = W / step + 2, gh = H / step + 2;
  cv::Mat2f coarse(gh, gw);
  for (int gy = 0; gy < gh; ++gy) {
    cv::Vec2f* row = coarse[gy];
    for (int gx = 0; gx < gw; ++gx) {
      const double x = gx * step, y = gy * step;
      const double X = Hm(0, 0) * x + Hm(0, 1) * y + Hm(0, 2);
      const double Y = Hm(1, 0) * x + Hm(1, 1) * y + Hm(1, 2);
      const double Z = Hm(2, 0) * x + Hm(2, 1) * y + Hm(2, 2);
      const cv::Point2d d = kappa == 0 ? cv::Point2d(X / Z, Y / Z) : Distort({X / Z, Y / Z}, centre, kappa);
      row[gx] = cv::Vec2f(float(d.x), float(d.y));
    }
  }
  // Bilinear upsampling that puts grid node k exactly at pixel k * step.
  cv::Mat2f map(H, W);
  for (int y = 0; y < H; ++y) {
    const int gy = y / step;
    const float fy = float(y - gy * step) / step;
    const cv::Vec2f* r0 = coarse[gy];
    const cv::Vec2f* r1 = coarse[gy + 1];
    cv::Vec2f* out = map[y];
    for (int x = 0; x < W; ++x) {
      const int gx = x / step;
      const float fx = float(x - gx * step) / step;
      out[x] = (r0[gx] * (1 - fx) + r0[gx + 1] * fx) * (1 - fy) + (r1[gx] * (1 - fx) + r1[gx + 1] * fx) * fy;
    }
  }
  cv::remap(photo, res.rectified, map, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  // The quad found may be the frame around the sheet (a board behind glass). The frame is a
  // rectangle too, so its rectified image shows the sheet as an upright rectangle inside a
  // band; the sheet's own aspect is that rectangle's (a 60 px band round a 2000 px sheet
  // made the aspect 2.3 % short).
  const cv::Rect paper = PaperInsideFrame(res.rectified);
  if (paper.area() > 0 && paper != cv::Rect(0, 0, W, H)) {
    res.rectified = res.rectified(paper).clone();
    const cv::Matx33d shift(1, 0, paper.x, 0, 1, paper.y, 0, 0, 1);
    res.photo_from_rectified = Hm * shift;
    res.aspect = double(paper.width) / paper.height;
    res.frame_px = {paper.x, paper.y, W - paper.br().x, H - paper.br().y};
    if (report)
      report->Add(Code::kPlanSheetFrame, Severity::kInfo, "sheet", "",
                  "the quad was a frame round the sheet: the sheet is inset " + std::to_string(res.frame_px[0]) + ", " +
                      std::to_string(res.frame_px[1]) + ", " + std::to_string(res.frame_px[2]) + ", " +
                      std::to_string(res.frame_px[3]) + " px (left, top, right, bottom)");
  }
  return res;
}

namespace {
// A glyph-sized blob of dark ink (at the working scale of UprightQuarterTurns).
struct Glyph {
  cv::Point2f c;
  int w, h;
};
}  // namespace

int UprightQuarterTurns(const Enhanced& e, OrientationDetector* osd, TextReaders* readers, UprightDetail* detail) {
  if (detail) *detail = {};
  // Text runs along its lines: a glyph's nearest glyph of like size lies beside it along the
  // line, not above it (letters stand closer than lines). Counted on a copy of 1600 px long
  // side at most (the generated labels' glyphs keep 4 px and more), dark ink at two thirds
  // of the flat-fielded paper; glyphs are blobs 4 px to 4 % of the sheet's short side long,
  // at most four times as long as wide, filling 15-90 % of their box; neighbours within 1.5
  // times their size, of like size (1.5 times), at over twice the offset along one axis
  // than across it. On generated sheets the text's own axis holds 15-90 times the other's
  // neighbours, on the real plans and rasters 3.5-30 times (two with too little text to
  // tell: no turn); the sheet is taken as turned where the columns hold 20 neighbours and
  // three times the rows'.
  const double f = std::min(1.0, 1600.0 / std::max(e.gray.cols, e.gray.rows));
  cv::Mat1b g;
  if (f < 1) cv::resize(e.gray, g, cv::Size(), f, f, cv::INTER_AREA);
  else g = e.gray;
  const cv::Mat1b ink = g < 170;
  cv::Mat1i lab, st;
  cv::Mat cen;
  const int n = cv::connectedComponentsWithStats(ink, lab, st, cen, 8, CV_32S);
  const int max_long = std::max(8, int(0.04 * std::min(g.cols, g.rows)));
  std::vector<Glyph> glyphs;
  for (int i = 1; i < n; ++i) {
    const int w = st(i, cv::CC_STAT_WIDTH), h = st(i, cv::CC_STAT_HEIGHT);
    const int lo = std::min(w, h), hi = std::max(w, h);
    if (hi < 4 || hi > max_long || lo < 2 || hi > 4 * lo) continue;
    const double fill = st(i, cv::CC_STAT_AREA) / double(w * h);
    if (fill < 0.15 || fill > 0.9) continue;
    glyphs.push_back({cv::Point2f(float(cen.at<double>(i, 0)), float(cen.at<double>(i, 1))), w, h});
  }
  // Nearest neighbours through a grid of cells of the largest glyph's size.
  const float cell = float(max_long);
  const int gw = int(g.cols / cell) + 1, gh = int(g.rows / cell) + 1;
  std::vector<std::vector<int>> grid(size_t(gw * gh));
  auto cell_of = [&](const cv::Point2f& p) { return cv::Point(std::min(gw - 1, int(p.x / cell)), std::min(gh - 1, int(p.y / cell))); };
  for (size_t i = 0; i < glyphs.size(); ++i) {
    const cv::Point q = cell_of(glyphs[i].c);
    grid[size_t(q.y * gw + q.x)].push_back(int(i));
  }
  int along_rows = 0, along_cols = 0;
  for (size_t i = 0; i < glyphs.size(); ++i) {
    const Glyph& a = glyphs[i];
    const cv::Point q = cell_of(a.c);
    double best = 1e30;
    int bj = -1;
    for (int y = std::max(0, q.y - 1); y <= std::min(gh - 1, q.y + 1); ++y)
      for (int x = std::max(0, q.x - 1); x <= std::min(gw - 1, q.x + 1); ++x)
        for (const int j : grid[size_t(y * gw + x)]) {
          if (j == int(i)) continue;
          const cv::Point2f d = glyphs[size_t(j)].c - a.c;
          const double d2 = d.dot(d);
          if (d2 < best) best = d2, bj = j;
        }
    if (bj < 0) continue;
    const Glyph& b = glyphs[size_t(bj)];
    const int size = std::max({a.w, a.h, b.w, b.h});
    if (std::sqrt(best) > 1.5 * size) continue;
    const float dx = std::abs(a.c.x - b.c.x), dy = std::abs(a.c.y - b.c.y);
    // (Of like size across the line: glyphs of a line share their height.)
    if (dx > 2 * dy && std::max(a.h, b.h) < 1.5 * std::min(a.h, b.h)) ++along_rows;
    if (dy > 2 * dx && std::max(a.w, b.w) < 1.5 * std::min(a.w, b.w)) ++along_cols;
  }
  // (Upside down, the text runs along the rows as well: Tesseract's orientation detection
  // told it from upright on 10 of 12 sheets turned over, and found 10 of 300 generated
  // upright sheets upside down, as sure of them as of the true ones: a wrong half turn costs
  // every room number, seed 21 all its spaces. Sheets along the rows are left as they are.)
  if (along_cols < 20 || along_cols < 3 * along_rows) return 0;
  // The largest words. Words: the glyphs joined down the columns across half a glyph of
  // their own size (the glyph's width, across the line); at least 2.5 times as long as wide
  // and 8 px wide; the 24 widest (the largest type reads best), in the sheet's pixels,
  // padded by a glyph along the word (its first and last glyphs may have joined a frame).
  cv::Mat1b words = cv::Mat1b::zeros(g.size());
  for (const Glyph& gl : glyphs)
    cv::rectangle(words, cv::Rect(int(gl.c.x - gl.w / 2.0), int(gl.c.y - gl.h / 2.0 - gl.w / 4.0), gl.w, int(gl.h + gl.w / 2.0)),
                  255, cv::FILLED);
  cv::Mat1i wl, ws;
  cv::Mat wc;
  const int nw = cv::connectedComponentsWithStats(words, wl, ws, wc, 8, CV_32S);
  std::vector<cv::Rect> boxes;  // at the working scale
  for (int i = 1; i < nw; ++i) {
    const cv::Rect r(ws(i, cv::CC_STAT_LEFT), ws(i, cv::CC_STAT_TOP), ws(i, cv::CC_STAT_WIDTH), ws(i, cv::CC_STAT_HEIGHT));
    if (r.height >= 2.5 * r.width && r.width >= 8 * f) boxes.push_back(r);
  }
  std::sort(boxes.begin(), boxes.end(), [](const cv::Rect& a, const cv::Rect& b) {
    return a.width != b.width ? a.width > b.width : (a.y != b.y ? a.y < b.y : a.x < b.x);
  });
  if (boxes.size() > 24) boxes.resize(24);
  if (boxes.empty()) return 1;
  const int W = e.gray.cols, H = e.gray.rows;
  std::vector<cv::Rect> full;
  for (const cv::Rect& r : boxes) {
    const int pad = int(r.width / f);
    full.push_back(cv::Rect(int(r.x / f) - 2, int(r.y / f) - pad, int(r.width / f) + 4, int(r.height / f) + 2 * pad) & cv::Rect(0, 0, W, H));
  }
  // The sheet and its words a quarter turned: clockwise (x, y) goes to (H-1-y, x),
  // anticlockwise to (y, W-1-x).
  auto turned = [&](bool clockwise, cv::Mat1b* img, std::vector<cv::Rect>* in) {
    cv::rotate(e.gray, *img, clockwise ? cv::ROTATE_90_CLOCKWISE : cv::ROTATE_90_COUNTERCLOCKWISE);
    in->clear();
    for (const cv::Rect& b : full)
      in->push_back(clockwise ? cv::Rect(H - b.y - b.height, b.x, b.height, b.width) : cv::Rect(b.y, W - b.x - b.width, b.height, b.width));
  };
  // Which quarter: Tesseract's orientation detection on the words turned clockwise says
  // whether that stands them upright or upside down (tried again on them turned the other
  // way, which it sees afresh); where it cannot tell, the turn they read better under (the
  // LSTM's mean confidence, letters and digits) is taken.
  cv::Mat1b img[2];
  std::vector<cv::Rect> in[2];
  turned(true, &img[0], &in[0]);
  turned(false, &img[1], &in[1]);
  for (int t = 0; t < 2; ++t) {
    double osd_conf = 0;
    const int upright = osd ? osd->WordsUpright(img[t], in[t], 40, &osd_conf) : 0;
    if (upright) {
      if (detail) detail->osd_confidence = osd_conf;
      return (upright > 0) == (t == 0) ? 1 : 3;
    }
  }
  TextLineReader* reader = readers ? readers->Get(0) : nullptr;
  if (!reader) return 1;
  double mean[2] = {0, 0};
  reader->SetWhitelist("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789");
  for (int t = 0; t < 2; ++t) {
    std::vector<float> conf;
    reader->ReadLines(img[t], in[t], 40, 0, 0, &conf);
    for (const float c : conf) mean[t] += c / double(conf.size());
  }
  if (detail) detail->read_confidence = cv::Vec2d(mean[0], mean[1]);
  return mean[1] > mean[0] ? 3 : 1;
}

void TurnSheet(int quarter_turns, SheetResult* sheet, Enhanced* e) {
  const int k = ((quarter_turns % 4) + 4) % 4;
  if (k == 0) return;
  const int code = k == 1 ? cv::ROTATE_90_CLOCKWISE : k == 2 ? cv::ROTATE_180 : cv::ROTATE_90_COUNTERCLOCKWISE;
  const double W = sheet->rectified.cols, H = sheet->rectified.rows;
  // The old sheet's pixels from the turned sheet's.
  const cv::Matx33d old_from_new = k == 1 ? cv::Matx33d(0, 1, 0, -1, 0, H - 1, 0, 0, 1)
                                   : k == 2 ? cv::Matx33d(-1, 0, W - 1, 0, -1, H - 1, 0, 0, 1)
                                            : cv::Matx33d(0, -1, W - 1, 1, 0, 0, 0, 0, 1);
  sheet->photo_from_rectified = sheet->photo_from_rectified * old_from_new;
  // (cv::rotate cannot work in place.)
  auto turn = [code](auto& m) {
    std::decay_t<decltype(m)> t;
    cv::rotate(m, t, code);
    m = t;
  };
  turn(sheet->rectified);
  for (cv::Mat1b* m : {&e->gray, &e->dark, &e->faint, &e->colour}) turn(*m);
  turn(e->balanced);
  turn(e->hsv);
  if (sheet->corners.size() == 4) {
    // TL TR BR BL: a clockwise turn makes the bottom-left corner the top-left.
    std::vector<cv::Point2d> c(4);
    for (int i = 0; i < 4; ++i) c[size_t(i)] = sheet->corners[size_t((i + 4 - k) % 4)];
    sheet->corners = c;
  }
  if (k % 2) sheet->aspect = 1 / sheet->aspect;
  // (left, top, right, bottom) likewise: clockwise, the bottom margin becomes the left.
  const cv::Vec4i fr = sheet->frame_px;
  for (int i = 0; i < 4; ++i) sheet->frame_px[i] = fr[(i + 4 - k) % 4];
}

}  // namespace indoorkit::plans
