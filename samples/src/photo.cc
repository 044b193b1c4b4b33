// Photographs a plan sheet hanging behind glass on a wall: frame, perspective, lens
// distortion, uneven light, colour cast, vignetting, glare, blur, noise, JPEG.
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "indoorkit/navmodel/error.h"
#include "scene.h"

namespace indoorkit::samples::internal {

namespace {

// Smooth random field in [0, 1] at the given size.
cv::Mat1f SmoothNoise(cv::Size size, int cells, Rng& rng) {
  cv::Mat1f small(cells, cells);
  for (int y = 0; y < cells; ++y)
    for (int x = 0; x < cells; ++x) small(y, x) = float(rng.U());
  cv::Mat1f big;
  cv::resize(small, big, size, 0, 0, cv::INTER_CUBIC);
  return big;
}

}  // namespace

PhotoResult TakePhoto(const cv::Mat3b& sheet, double megapixels, Rng& rng) {
  IK_CHECK_GT(megapixels, 0.1);
  PhotoResult res;
  const int W = int(std::lround(std::sqrt(megapixels * 1e6 * 4.0 / 3.0)));
  const int H = int(std::lround(W * 0.75));

  // The board: sheet in a frame (aluminium, black or coloured plastic).
  const int fw = int(sheet.cols * rng.U(0.015, 0.04));
  static const std::vector<cv::Vec3b> frames = {{190, 190, 195}, {30, 30, 30}, {40, 40, 170}, {230, 230, 230}, {60, 120, 30}};
  const cv::Vec3b frame_color = rng.Pick(frames);
  cv::Mat3b board(sheet.rows + 2 * fw, sheet.cols + 2 * fw, frame_color);
  sheet.copyTo(board(cv::Rect(fw, fw, sheet.cols, sheet.rows)));
  // A bevel line on the frame.
  cv::rectangle(board, cv::Rect(fw / 3, fw / 3, board.cols - 2 * (fw / 3), board.rows - 2 * (fw / 3)),
                cv::Scalar(frame_color[0] * 0.7, frame_color[1] * 0.7, frame_color[2] * 0.7), std::max(1, fw / 8));

  // Camera: a pinhole looking at the board from off axis.
  const double f = W * rng.U(0.85, 1.25);
  const double cx = W / 2.0 + rng.U(-0.01, 0.01) * W, cy = H / 2.0 + rng.U(-0.01, 0.01) * H;
  const double off = rng.U(0, 35) * M_PI / 180;   // total off-axis angle
  const double az = rng.U(0, 2 * M_PI);            // its direction
  const double yaw = off * std::cos(az), pitch = off * std::sin(az);
  const double roll = rng.N(0, 3.0) * M_PI / 180;
  res.off_axis_deg = off * 180 / M_PI;
  cv::Matx33d Rx(1, 0, 0, 0, std::cos(pitch), -std::sin(pitch), 0, std::sin(pitch), std::cos(pitch));
  cv::Matx33d Ry(std::cos(yaw), 0, std::sin(yaw), 0, 1, 0, -std::sin(yaw), 0, std::cos(yaw));
  cv::Matx33d Rz(std::cos(roll), -std::sin(roll), 0, std::sin(roll), std::cos(roll), 0, 0, 0, 1);
  const cv::Matx33d R = Rz * Rx * Ry;
  const cv::Matx33d K(f, 0, cx, 0, f, cy, 0, 0, 1);
  // Board plane: board pixel (u, v) -> (u - bw/2, v - bh/2, 0) in board-pixel units.
  const double bw = board.cols, bh = board.rows;
  auto homography_at = [&](double dist, double sx, double sy) {
    // x_cam = R * X + t, t = (sx, sy, dist)
    const cv::Vec3d r1(R(0, 0), R(1, 0), R(2, 0)), r2(R(0, 1), R(1, 1), R(2, 1));
    const cv::Vec3d t(sx, sy, dist);
    cv::Matx33d M(r1[0], r2[0], t[0], r1[1], r2[1], t[1], r1[2], r2[2], t[2]);
    const cv::Matx33d C(1, 0, -bw / 2, 0, 1, -bh / 2, 0, 0, 1);
    return K * M * C;
  };
  auto project = [](const cv::Matx33d& Hm, double u, double v) {
    const cv::Vec3d p = Hm * cv::Vec3d(u, v, 1);
    return cv::Point2d(p[0] / p[2], p[1] / p[2]);
  };
  // Distance so that the board spans a drawn fraction of the image; then a shift.
  const double fill = rng.U(0.5, 0.85);
  double dist = f * bw / (fill * W);
  cv::Matx33d Hb;
  for (int it = 0; it < 40; ++it) {
    Hb = homography_at(dist, rng.U(-0.06, 0.06) * bw, rng.U(-0.06, 0.06) * bh);
    double minx = 1e300, maxx = -1e300, miny = 1e300, maxy = -1e300;
    for (auto [u, v] : {std::pair<double, double>{0, 0}, {bw, 0}, {bw, bh}, {0, bh}}) {
      const cv::Point2d p = project(Hb, u, v);
      minx = std::min(minx, p.x); maxx = std::max(maxx, p.x);
      miny = std::min(miny, p.y); maxy = std::max(maxy, p.y);
    }
    if (minx > 0.03 * W && maxx < 0.97 * W && miny > 0.03 * H && maxy < 0.97 * H) break;
    dist *= 1.06;
  }
  // image_from_sheet: board offset by the frame width.
  res.image_from_sheet = Hb * cv::Matx33d(1, 0, fw, 0, 1, fw, 0, 0, 1);
  res.focal_px = f;
  res.cx = cx;
  res.cy = cy;
  res.k1 = rng.U(-0.10, 0.04);

  // Per output (distorted) pixel: ideal = distorted * (1 + k1 r^2); board = Hb^-1 * ideal.
  const cv::Matx33d Hinv = Hb.inv();
  cv::Mat2f map(H, W);
  for (int y = 0; y < H; ++y) {
    cv::Vec2f* row = map[y];
    const double ny = (y - cy) / f;
    for (int x = 0; x < W; ++x) {
      const double nx = (x - cx) / f;
      const double k = 1 + res.k1 * (nx * nx + ny * ny);
      const double ux = cx + nx * k * f, uy = cy + ny * k * f;
      const double bx = Hinv(0, 0) * ux + Hinv(0, 1) * uy + Hinv(0, 2);
      const double by = Hinv(1, 0) * ux + Hinv(1, 1) * uy + Hinv(1, 2);
      const double bz = Hinv(2, 0) * ux + Hinv(2, 1) * uy + Hinv(2, 2);
      row[x] = cv::Vec2f(float(bx / bz), float(by / bz));
    }
  }
  // Supersample the board where it is much larger than its image.
  cv::Mat3b warped;
  cv::Mat1b mask;
  {
    cv::Mat3b src = board;
    cv::Mat2f m = map;
    cv::Mat3b blurred;
    cv::GaussianBlur(src, blurred, cv::Size(0, 0), 0.6);
    cv::remap(blurred, warped, m, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0, 0, 0));
    cv::Mat1b ones(board.size(), uchar(255));
    cv::remap(ones, mask, m, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
  }

  // The wall: a base colour with a faint plaster texture, a shadow under the board.
  static const std::vector<cv::Vec3f> walls = {{200, 210, 215}, {170, 190, 200}, {215, 215, 210}, {150, 170, 190}, {190, 200, 180}};
  const cv::Vec3f wall = rng.Pick(walls);
  cv::Mat1f tex = SmoothNoise(cv::Size(W, H), 6, rng);
  cv::Mat1f fine = SmoothNoise(cv::Size(W, H), 160, rng);
  cv::Mat3f scene(H, W);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const float t = 0.94f + 0.08f * tex(y, x) + 0.04f * fine(y, x);
      scene(y, x) = wall * t;
    }
  // Clutter on the wall: a door frame edge, a light switch, a cable duct, a notice.
  {
    const int objects = rng.I(1, 4);
    for (int i = 0; i < objects; ++i) {
      const int kind = rng.I(0, 3);
      const cv::Scalar c = kind == 0 ? cv::Scalar(rng.U(60, 200), rng.U(60, 180), rng.U(60, 160))
                                     : cv::Scalar(235, 235, 232);
      if (kind == 0) {
        const int x = rng.B(0.5) ? rng.I(0, W / 12) : rng.I(W - W / 12, W - 1);
        cv::rectangle(scene, cv::Rect(x, 0, W / 30, H), c, -1);
      } else if (kind == 1) {
        const cv::Point p(rng.I(0, W - 1), rng.I(0, H - 1));
        cv::rectangle(scene, cv::Rect(p.x, p.y, W / 50, W / 50), c, -1, cv::LINE_AA);
        cv::rectangle(scene, cv::Rect(p.x + W / 200, p.y + W / 200, W / 80, W / 80), cv::Scalar(200, 200, 200), -1);
      } else if (kind == 2) {
        const int y = rng.B(0.5) ? rng.I(0, H / 15) : rng.I(H - H / 15, H - 1);
        cv::rectangle(scene, cv::Rect(0, y, W, H / 60), c, -1);
      } else {
        const cv::Rect r(rng.I(0, W - W / 8), rng.I(0, H - H / 6), W / 10, H / 7);
        cv::rectangle(scene, r, cv::Scalar(250, 250, 250), -1);
        for (int l = 0; l < 8; ++l)
          cv::line(scene, cv::Point(r.x + r.width / 10, r.y + r.height * (l + 2) / 11),
                   cv::Point(r.x + r.width * 9 / 10, r.y + r.height * (l + 2) / 11), cv::Scalar(60, 60, 60), 2);
      }
    }
  }
  cv::Mat1f shadow;
  {
    cv::Mat1b sm;
    const cv::Mat T = (cv::Mat_<double>(2, 3) << 1, 0, W * 0.006, 0, 1, H * 0.01);
    cv::warpAffine(mask, sm, T, mask.size());
    sm.convertTo(shadow, CV_32F, 1.0 / 255);
    cv::GaussianBlur(shadow, shadow, cv::Size(0, 0), W * 0.006);
  }
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const float a = mask(y, x) / 255.0f;
      cv::Vec3f wv = scene(y, x) * (1.0f - 0.35f * shadow(y, x));
      const cv::Vec3b b = warped(y, x);
      scene(y, x) = wv * (1 - a) + cv::Vec3f(b[0], b[1], b[2]) * a;
    }

  // Light: a gradient, a colour cast, vignetting and glare on the glass.
  const double gx = rng.U(-0.25, 0.25), gy = rng.U(-0.25, 0.25);
  const cv::Vec3f cast(float(rng.U(0.88, 1.08)), float(rng.U(0.94, 1.04)), float(rng.U(0.92, 1.12)));
  const double vig = rng.U(0.1, 0.45);
  const double glare_x = rng.U(0.2, 0.8) * W, glare_y = rng.U(0.2, 0.8) * H;
  const double glare_r = rng.U(0.05, 0.2) * W, glare_i = rng.B(0.7) ? rng.U(30, 140) : 0;
  const double exposure = rng.U(0.85, 1.08);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const double nx = (x - W / 2.0) / W, ny = (y - H / 2.0) / H;
      double gain = exposure * (1 + gx * nx * 2 + gy * ny * 2) * (1 - vig * (nx * nx + ny * ny) * 2);
      const double dx = (x - glare_x) / glare_r, dy = (y - glare_y) / (glare_r * 0.6);
      const double g = glare_i * std::exp(-(dx * dx + dy * dy)) * (mask(y, x) / 255.0);
      cv::Vec3f& p = scene(y, x);
      for (int c = 0; c < 3; ++c) p[c] = float(std::clamp(p[c] * cast[c] * gain + g, 0.0, 255.0));
    }
  res.blur_sigma_px = rng.U(0.3, 1.6) * W / 4000.0;
  cv::GaussianBlur(scene, scene, cv::Size(0, 0), std::max(0.3, res.blur_sigma_px));
  res.noise_sigma = rng.U(1.0, 6.0);
  cv::Mat3f noise(H, W);
  cv::RNG cvrng(rng.Next());
  cvrng.fill(noise, cv::RNG::NORMAL, cv::Scalar::all(0), cv::Scalar::all(res.noise_sigma));
  scene += noise;
  scene.convertTo(res.image, CV_8UC3);
  res.jpeg_quality = rng.I(60, 95);

  // Sheet corners in the (distorted) image: invert the lens model by fixed-point iteration.
  for (auto [u, v] : {std::pair<double, double>{0, 0}, {double(sheet.cols), 0},
                      {double(sheet.cols), double(sheet.rows)}, {0, double(sheet.rows)}}) {
    const cv::Point2d ideal = project(res.image_from_sheet, u, v);
    const double ux = (ideal.x - cx) / f, uy = (ideal.y - cy) / f;
    double dx = ux, dy = uy;
    for (int it = 0; it < 50; ++it) {
      const double k = 1 + res.k1 * (dx * dx + dy * dy);
      dx = ux / k;
      dy = uy / k;
    }
    res.sheet_corners_image.push_back({cx + dx * f, cy + dy * f});
  }
  return res;
}

}  // namespace indoorkit::samples::internal
