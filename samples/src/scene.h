#pragma once
// What the sheet renderer draws, in the local frame. Internal to indoorkit::samples.
#include <opencv2/core.hpp>

#include <string>
#include <vector>

#include "indoorkit/navmodel/model.h"
#include "layout.h"
#include "rng.h"

namespace indoorkit::samples::internal {

struct PlanScene {
  const Building* building = nullptr;
  const Storey* storey = nullptr;
  std::vector<std::vector<Vec2>> escape_routes;
  std::vector<StairDrawing> stairs;
  std::vector<Vec2> corridor_points;
  std::vector<Polygon> neighbours;  // other buildings, local frame
  std::string building_name, address;
};

struct SheetSymbol {
  std::string code;      // ISO 7010 style code: E001, F001, ... or "YAH" (you are here)
  std::string category;  // escape, fire, mandatory, warning, marker
  Vec2 local{0, 0};
  Vec2 sheet{0, 0};
  double size_px = 0;
  bool over_wall = false;
};

struct SheetLabel {
  std::string text;
  std::string space;  // id
  cv::Rect box;
};

struct SheetResult {
  cv::Mat3b image;
  // sheet_px = A * local + t
  double a = 0, b = 0, c = 0, d = 0, tx = 0, ty = 0;
  double scale_px_per_m = 0;
  double plan_rotation_deg = 0;
  cv::Rect plan_region, legend, title, inset, instructions;
  std::vector<SheetSymbol> symbols;
  std::vector<SheetLabel> labels;
  cv::Point2d you_are_here{0, 0};
  cv::Point2d north_arrow{0, 0};
  double north_deg_on_sheet = 0;  // clockwise from sheet up
  std::string font_note;          // empty, or why a fallback font was used
};

SheetResult RenderSheet(const PlanScene& scene, const std::string& style, Rng& rng);

struct PhotoResult {
  cv::Mat3b image;
  cv::Matx33d image_from_sheet;  // ideal (undistorted) pixels
  double k1 = 0;                 // ideal = distorted * (1 + k1 r^2), r normalised by focal_px
  double focal_px = 0, cx = 0, cy = 0;
  std::vector<cv::Point2d> sheet_corners_image;  // distorted pixels, TL TR BR BL
  double off_axis_deg = 0, jpeg_quality = 0, blur_sigma_px = 0, noise_sigma = 0;
};

PhotoResult TakePhoto(const cv::Mat3b& sheet, double megapixels, Rng& rng);

}  // namespace indoorkit::samples::internal
