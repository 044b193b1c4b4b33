// Draws routes over a storey of a model for the docs: spaces coloured by kind, walls, doors,
// exits, and the LineStrings of a GeoJSON written by `indoorkit route --format geojson` or
// `indoorkit evacuate -o` (those on the chosen level; evacuation routes coloured by length).
//   build/tests/draw_routes MODEL.indoor.json ROUTES.geojson OUT.png [--level N] [--width PX]
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "indoorkit/navmodel/io.h"

using namespace indoorkit;

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: draw_routes MODEL ROUTES.geojson OUT.png [--level N] [--width PX]\n");
    return 2;
  }
  int level = 0, width = 1600;
  for (int i = 4; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--level")) level = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--width")) width = std::atoi(argv[i + 1]);
  }
  const Building b = ReadBuilding(argv[1]);
  const Storey* st = b.FindStorey(level);
  if (!st || !b.georeference) {
    std::fprintf(stderr, "%s: no level %d, or not georeferenced\n", argv[1], level);
    return 1;
  }
  std::ifstream in(argv[2]);
  const nlohmann::json fc = nlohmann::json::parse(in);
  const Box2 box = Bounds(b.footprint.outer.empty() ? st->spaces[0].polygon : b.footprint);
  const double margin = 2, scale = width / (box.max.x() - box.min.x() + 2 * margin);
  const int height = static_cast<int>((box.max.y() - box.min.y() + 2 * margin) * scale);
  cv::Mat3b img(height, width, cv::Vec3b(255, 255, 255));
  auto px = [&](const Vec2& p) {
    return cv::Point(static_cast<int>((p.x() - box.min.x() + margin) * scale),
                     static_cast<int>((box.max.y() + margin - p.y()) * scale));
  };
  auto poly = [&](const Ring& r) {
    std::vector<cv::Point> pts;
    for (const auto& p : r) pts.push_back(px(p));
    return pts;
  };
  if (!b.footprint.outer.empty()) cv::fillPoly(img, std::vector<std::vector<cv::Point>>{poly(b.footprint.outer)}, cv::Scalar(90, 90, 95));
  for (const auto& sp : st->spaces) {
    cv::Scalar c(160, 215, 245);  // rooms (BGR)
    if (sp.kind == SpaceKind::kCorridor) c = cv::Scalar(245, 225, 190);
    if (sp.kind == SpaceKind::kStairs) c = cv::Scalar(90, 150, 245);
    if (sp.kind == SpaceKind::kElevator) c = cv::Scalar(230, 160, 190);
    std::vector<std::vector<cv::Point>> rings{poly(sp.polygon.outer)};
    cv::fillPoly(img, rings, c, cv::LINE_AA);
    for (const auto& h : sp.polygon.holes) cv::fillPoly(img, std::vector<std::vector<cv::Point>>{poly(h)}, cv::Scalar(90, 90, 95));
  }
  for (const auto& o : st->openings) {
    if (o.kind == OpeningKind::kWindow) continue;
    const int r = std::max(2, static_cast<int>(o.width_m / 2 * scale));
    cv::circle(img, px(o.centre), r, o.kind == OpeningKind::kExit ? cv::Scalar(60, 170, 40) : cv::Scalar(255, 255, 255), cv::FILLED, cv::LINE_AA);
  }
  // Routes on this level; the longest sets the colour scale.
  double longest = 0;
  for (const auto& f : fc["features"]) longest = std::max(longest, f["properties"].value("length_m", 0.0));
  for (const auto& f : fc["features"]) {
    if (f["properties"].value("level", 0) != level || f["geometry"]["type"] != "LineString") continue;
    std::vector<cv::Point> pts;
    for (const auto& c : f["geometry"]["coordinates"]) pts.push_back(px(b.georeference->LocalFromWgs84(Vec2(c[0], c[1]))));
    const double t = longest > 0 ? f["properties"].value("length_m", 0.0) / longest : 1;
    const cv::Scalar col = fc["features"].size() > 3 ? cv::Scalar(40, 200 * (1 - t), 60 + 195 * t) : cv::Scalar(30, 30, 220);
    cv::polylines(img, pts, false, col, std::max(2, width / 500), cv::LINE_AA);
    if (fc["features"].size() <= 3) {
      cv::circle(img, pts.front(), width / 150, cv::Scalar(200, 60, 30), cv::FILLED, cv::LINE_AA);
      cv::circle(img, pts.back(), width / 150, cv::Scalar(30, 30, 220), cv::FILLED, cv::LINE_AA);
    }
  }
  if (!cv::imwrite(argv[3], img)) return 1;
  std::printf("%s: level %d drawn with %zu route feature(s) -> %s\n", argv[1], level, fc["features"].size(), argv[3]);
  return 0;
}
