#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#if defined(__GLIBC__)  // (defined by any C library header, <cstdlib> here)
#include <malloc.h>
#endif
#include <fstream>
#include <cmath>

#include "indoorkit/navmodel/error.h"
#include "indoorkit/navmodel/io.h"
#include "indoorkit/plans/plan.h"
#include "stages.h"
#include "text_reader.h"

namespace indoorkit {

void PlanOptions::Check() const {
  sheet.Check();
  extract.Check();
  georef.Check();
  IK_CHECK_MSG(storey_height_m >= 2.0 && storey_height_m <= 10.0, "storey height must be within 2..10 m");
  IK_CHECK_MSG(riser_m >= 0.1 && riser_m <= 0.25, "riser must be within 0.10..0.25 m");
  IK_CHECK_MSG(scale_m_per_px >= 0, "scale must be positive");
}

namespace {

using Clock = std::chrono::steady_clock;
using json = nlohmann::json;

const cv::Scalar kKindColour[] = {
    {80, 200, 255},   // room: orange
    {120, 230, 120},  // corridor: green
    {230, 120, 200},  // stairs: violet
    {200, 200, 60},   // elevator
    {160, 160, 160},  // shaft
    {200, 200, 200},  // unknown
};

// What was found, over the rectified plan: walls, what the stages added, the spaces by kind,
// the signal colours, the fitted footprint, escape routes, doors, stairs, the marker.
void DrawOverlay(const plans::Enhanced& en, const plans::FloorPlanPx& fp, const plans::Match& match,
                 const std::vector<plans::EscapeRoutePx>& routes_px, std::vector<uchar>* png) {
  cv::Mat3b ov = en.balanced.clone();
  ov.setTo(cv::Scalar(60, 40, 20), fp.walls);
  ov.setTo(cv::Scalar(255, 0, 255), fp.bridges | fp.cuts);  // what the stages added to the walls
  cv::Mat3b fill = ov.clone();
  for (const auto& sp : fp.spaces) {
    std::vector<std::vector<cv::Point>> rings = sp.rings;
    cv::fillPoly(fill, rings, kKindColour[int(sp.kind)]);
  }
  cv::addWeighted(ov, 0.55, fill, 0.45, 0, ov);
  for (const auto& sp : fp.spaces) cv::polylines(ov, sp.rings, true, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  std::vector<std::vector<cv::Point>> cc;
  cv::findContours(en.colour.clone(), cc, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  cv::drawContours(ov, cc, -1, cv::Scalar(0, 140, 255), 2, cv::LINE_AA);
  if (match.building) {
    // The fitted footprint, drawn back onto the sheet.
    std::vector<cv::Point> q;
    for (const auto& v : match.footprint_local.outer) {
      const cv::Point2d r = match.local_from_px.Unapply(v);
      q.emplace_back(int(std::lround(r.x)), int(std::lround(r.y)));
    }
    cv::polylines(ov, std::vector<std::vector<cv::Point>>{q}, true, cv::Scalar(255, 200, 0), 4, cv::LINE_AA);
  }
  for (const auto& route : routes_px) {
    std::vector<cv::Point> q;
    for (const auto& p : route.line) q.emplace_back(int(std::lround(p.x)), int(std::lround(p.y)));
    cv::polylines(ov, std::vector<std::vector<cv::Point>>{q}, false, cv::Scalar(0, 160, 0), 3, cv::LINE_AA);
    if (route.directed && q.size() >= 2)
      cv::arrowedLine(ov, q[q.size() - 2], q.back(), cv::Scalar(0, 100, 0), 3, cv::LINE_AA, 0, 0.5);
  }
  for (const auto& d : fp.doors)
    cv::circle(ov, d.centre, int(d.width_px / 2), d.exit ? cv::Scalar(0, 200, 0) : cv::Scalar(255, 0, 0), d.confidence < 0.5 ? 1 : 3,
               cv::LINE_AA);  // (thin: a door inferred, none seen)
  for (const auto& st : fp.stairs) {
    cv::rectangle(ov, st.box, cv::Scalar(200, 0, 200), 3);
    cv::putText(ov, std::to_string(st.steps), st.box.tl() + cv::Point(4, 30), cv::FONT_HERSHEY_SIMPLEX, 1.0, cv::Scalar(200, 0, 200), 2);
  }
  if (fp.you_are_here) {
    cv::circle(ov, fp.you_are_here_px, 18, cv::Scalar(0, 0, 255), 4, cv::LINE_AA);
    cv::arrowedLine(ov, fp.you_are_here_px, fp.you_are_here_px + cv::Point2d(0, -60), cv::Scalar(0, 0, 255), 4, cv::LINE_AA);
  }
  cv::Mat3b small;
  const double f = std::min(1.0, 1800.0 / ov.cols);
  cv::resize(ov, small, cv::Size(), f, f, cv::INTER_AREA);
  cv::imencode(".png", small, *png);
}

}  // namespace

PlanResult RunPlanPipeline(const std::vector<uint8_t>& bytes, const std::string& name, const OsmData* osm,
                           const PlanOptions& opt, Report* report) {
  opt.Check();
  Report local;
  Report* rep = report ? report : &local;
  PlanResult res;
  auto t = Clock::now();
  auto lap = [&](const char* stage) {
    const auto now = Clock::now();
    res.timings.push_back({stage, std::chrono::duration<double, std::milli>(now - t).count()});
    t = now;
  };
  // Check the OSM side before any image work: a request that cannot be met fails early.
  std::vector<const OsmBuilding*> candidates;
  if (osm) {
    const std::string& src = osm->source.empty() ? std::string("OSM data") : osm->source;
    if (osm->buildings.empty()) throw InputError(src + ": the OSM file has no buildings");
    try {
      if (!opt.georef.building_id.empty()) {
        candidates.push_back(&SelectBuildingById(*osm, opt.georef.building_id));
      } else if (opt.georef.near_lat_deg) {
        candidates.push_back(&SelectBuildingNear(*osm, *opt.georef.near_lat_deg, *opt.georef.near_lon_deg,
                                                 opt.georef.near_max_distance_m));
      } else {
        for (const auto& b : osm->buildings) candidates.push_back(&b);
      }
    } catch (const InputError& e) {
      throw InputError(src + ": " + e.what());
    }
  }

  // Two Tesseract engines start beside the image stages (the scale bar's label, then the room
  // numbers, two engines side by side).
  plans::TextReaders readers(2, "0123456789");
  // And the orientation detection, started (~150 ms) only for a sheet taken sideways.
  plans::OrientationDetector osd;
  const cv::Mat3b photo = plans::DecodePhoto(bytes, name);
  lap("decode");
  plans::SheetResult sheet = plans::FindAndRectifySheet(photo, opt.sheet, rep);
  lap("sheet");
  plans::Enhanced en = plans::Enhance(sheet.rectified, opt.extract);
  lap("enhance");
  if (en.drawn_in_colour_px > 0)
    rep->Add(Code::kPlanDrawnInColour, Severity::kInfo, "enhance", "",
             "the drawing's lines are in a colour: " + std::to_string(en.drawn_in_colour_px) +
                 " px of its line work taken as ink, not as signs or routes");
  if (opt.sheet.turn_upright) {
    plans::UprightDetail how;
    const int turns = plans::UprightQuarterTurns(en, &osd, &readers, &how);
    if (turns) {
      plans::TurnSheet(turns, &sheet, &en);
      const cv::Vec2d& rc = how.read_confidence;  // (turn 1, turn 3)
      const int so = turns == 1 ? 0 : 1;
      std::string why = "no words to tell the way: clockwise";
      if (how.osd_confidence > 0)
        why = "its largest words stand upright so, orientation confidence " + FormatFixed(how.osd_confidence, 1);
      else if (rc[0] >= 0)
        why = "its largest words read with confidence " + FormatFixed(rc[so], 0) + " so, " + FormatFixed(rc[1 - so], 0) + " the other way";
      rep->Add(Code::kPlanSheetTurned, Severity::kInfo, "sheet", "",
               std::string("the sheet's text ran down its columns: the sheet is turned a quarter ") +
                   (turns == 1 ? "clockwise" : "anticlockwise") + " (" + why + ")");
    }
    lap("upright");
  }
  plans::PlanRegion region;
  try {
    region = plans::FindPlanRegion(en, opt.extract);
  } catch (const InputError& e) {
    throw InputError(name + ": " + e.what());
  }
  lap("region");
  // Georeference on the region's outline first: a matched footprint gives the plan its
  // scale, which the wall extraction then uses.
  plans::Match match;
  const plans::ScaleBar bar = plans::FindScaleBar(en, region, rep, readers.Get(0));
  const double px_per_m_bar = bar.px_per_m;
  if (bar.px_per_m > 0 && bar.in_region) region = plans::FindPlanRegionWithout(en, bar, opt.extract);
  lap("scalebar");
  if (region.fills_picture)
    rep->Add(Code::kPlanRegionFillsPicture, Severity::kInfo, "region", "",
             "the drawing reaches the picture's edge and nothing clear of it compares: the picture is taken as the plan itself");
  if (region.trimmed_px > 0)
    rep->Add(Code::kPlanPanelsCut, Severity::kInfo, "region", "",
             std::to_string(region.trimmed_px) + " px of thin-line drawing beside the building's shell (legend, instruction panels) cut off the plan region");
  const plans::NorthArrow north = plans::FindNorthArrow(en, region);
  if (north.found)
    rep->Add(Code::kPlanNorthArrow, Severity::kInfo, "georeference", "",
             "north arrow at (" + FormatFixed(north.centre.x, 0) + ", " + FormatFixed(north.centre.y, 0) + ") px points " +
                 FormatFixed(std::fmod(std::atan2(north.north.x, -north.north.y) * 180 / M_PI + 360, 360), 1) +
                 " degrees clockwise from the sheet's up");
  lap("north");
  // The match's scales along the sheet's two axes, weighed with the rectified aspect and the
  // scale bar (the bar is drawn along the sheet's x).
  auto RefineScales = [&](plans::Match* m) {
    const GeorefOptions& g = opt.georef;
    if (!m->building || (g.aspect_sigma <= 0 && (px_per_m_bar <= 0 || g.scale_bar_sigma <= 0))) return;
    const plans::ScaleRefinement f =
        plans::RefineScale(region.outline, px_per_m_bar, g.scale_bar_sigma, g.aspect_sigma, g.icp_iterations, m);
    if (!f.refined) return;
    std::string msg = "scale " + FormatFixed(f.px_per_m_x, 3) + " px/m along the sheet's x, " +
                      FormatFixed(f.px_per_m_y, 3) + " along its y: the footprint fit's " + FormatFixed(f.fit_px_per_m_x, 3) +
                      " and " + FormatFixed(f.fit_px_per_m_y, 3) + " (standard errors " + FormatFixed(100 * f.sigma_x, 2) +
                      " % and " + FormatFixed(100 * f.sigma_y, 2) + " %), weighed with the rectified aspect (" +
                      FormatFixed(100 * g.aspect_sigma, 2) + " %)";
    if (f.bar_used)
      msg += " and the scale bar's " + FormatFixed(f.measured_px_per_m, 3) + " (" + FormatFixed(100 * g.scale_bar_sigma, 2) + " %)";
    rep->Add(Code::kPlanScaleFused, Severity::kInfo, "georeference", m->building->Key(), msg);
    if (f.measured_px_per_m > 0 && g.scale_bar_sigma > 0 && !f.bar_used)
      rep->Add(Code::kPlanScaleFused, Severity::kWarning, "georeference", m->building->Key(),
               "the scale bar's " + FormatFixed(f.measured_px_per_m, 3) +
                   " px/m is more than three standard errors off the footprint fit's " + FormatFixed(f.fit_px_per_m_x, 3) +
                   " along the sheet's x: left out");
  };
  if (!candidates.empty()) {
    GeorefOptions go = opt.georef;
    double prior = region.px_per_m_estimate;
    // A scale bar is a measurement; the wall-thickness estimate only a guess.
    if (px_per_m_bar > 0) {
      prior = px_per_m_bar;
      go.scale_prior_sigma = std::min(go.scale_prior_sigma, 0.1);
      go.scale_prior_weight = std::max(go.scale_prior_weight, 0.8);
    }
    match = plans::MatchFootprint(region.outline, region.holes, prior, north, candidates, go, rep);
    RefineScales(&match);
    if (const char* dd = std::getenv("INDOORKIT_DEBUG_DIR")) {
      std::ofstream f(std::string(dd) + "/outline.txt");
      f.precision(10);
      f << match.local_from_px.scale << " " << match.local_from_px.angle << " " << match.local_from_px.t.x() << " " << match.local_from_px.t.y() << " " << match.local_from_px.stretch << "\n";
      for (const auto& p : region.outline) f << p.x << " " << p.y << "\n";
      f << "Q\n";
      for (const auto& q : match.footprint_local.outer) f << q.x() << " " << q.y() << "\n";
    }
  }
  lap("georeference");
  double px_per_m = 0;
  if (match.building) px_per_m = 1.0 / match.local_from_px.scale;
  else if (opt.scale_m_per_px > 0) px_per_m = 1.0 / opt.scale_m_per_px;
  else if (px_per_m_bar > 0) px_per_m = px_per_m_bar;
  plans::FloorPlanPx fp = plans::ExtractFloorPlan(en, region, px_per_m, opt.extract, rep);
  lap("extract");
  // Stair treads are a physical scale (0.26-0.31 m, DIN 18065 and kin): where they disagree
  // with the matched scale, the match is redone with the tread scale as a tight prior (a
  // smaller building of the same outline is the usual culprit).
  // Only staircases whose count makes a storey (under 2.2 m or over 6 m it makes none: a flight
  // cut short by a sign, a landing's lines counted on) vote, as they give the storey height
  // below: a comb of a few lines beside the true flights is no staircase (seed 152: six
  // steps, its treads farther apart, and the plan matched again on a neighbour).
  auto makes_storey = [](double height_m) { return height_m >= 2.2 && height_m <= 6.0; };
  std::vector<double> treads;
  for (const auto& st : fp.stairs)
    if (makes_storey(st.steps * opt.riser_m)) treads.push_back(st.tread_px);
  if (!candidates.empty() && !treads.empty()) {
    std::sort(treads.begin(), treads.end());
    const double s_treads = treads[treads.size() / 2] / 0.285;
    const double s_used = px_per_m > 0 ? px_per_m : fp.px_per_m_estimate;
    if (px_per_m_bar <= 0 && s_treads > 0 && std::abs(std::log(s_used / s_treads)) > 0.2) {
      GeorefOptions go = opt.georef;
      go.scale_prior_sigma = 0.1;
      go.scale_prior_weight = std::max(go.scale_prior_weight, 0.8);
      plans::Match again = plans::MatchFootprint(region.outline, region.holes, s_treads, north, candidates, go, rep);
      if (again.building && again.building != match.building) {
        rep->Add(Code::kPlanRunnerUp, Severity::kInfo, "georeference", again.building->Key(),
                 "re-matched with the stair-tread scale (" + FormatFixed(s_treads, 1) + " px/m): " +
                     again.building->Key() + " instead of " + (match.building ? match.building->Key() : "none"));
        match = again;
        RefineScales(&match);
        px_per_m = 1.0 / match.local_from_px.scale;
        fp = plans::ExtractFloorPlan(en, region, px_per_m, opt.extract, rep);
      }
    }
    lap("rescale");
  }
  // The escape routes and the overlay are found and drawn beside the room numbers' reading
  // and the spaces' outlines (the main thread waits for them before the routes go in).
  std::vector<plans::EscapeRoutePx> routes_px;
  plans::Beside overlay([&] {
    routes_px = plans::ExtractEscapeRoutes(en, fp, px_per_m > 0 ? px_per_m : fp.px_per_m_estimate);
    DrawOverlay(en, fp, match, routes_px, &res.overlay_png);
  });
  const std::vector<std::string> refs =
      plans::ReadRoomNumbers(en, region, fp, px_per_m > 0 ? px_per_m : fp.px_per_m_estimate,
                             opt.extract.min_label_px, rep, readers.Get(0), readers.Get(1));
  lap("ocr");

  Building& b = res.building;
  b.id = "plan";
  b.name = name;
  b.provenance = {Source::kPlan, {name}, 1.0};
  plans::Similarity sim;
  if (match.building) {
    res.georeferenced = true;
    res.osm_building = match.building->Key();
    res.match_iou = match.iou;
    res.match_residual_m = match.residual_m;
    res.runner_up = match.runner_up;
    res.runner_up_score = match.runner_up_score;
    sim = match.local_from_px;
    b.georeference = match.geo;
    b.footprint = match.footprint_local;
    for (const auto& [k, v] : match.building->tags) b.attributes[k] = v;
    b.attributes["osm:id"] = match.building->Key();
    auto it = match.building->tags.find("name");
    if (it != match.building->tags.end()) b.name = it->second;
  } else {
    if (osm)
      rep->Add(Code::kPlanNotGeoreferenced, Severity::kWarning, "georeference", "",
               "no OSM building fits the plan outline (best IoU " + FormatFixed(match.iou, 2) +
                   "): the model is NOT georeferenced");
    else
      rep->Add(Code::kPlanNotGeoreferenced, Severity::kWarning, "georeference", "",
               "no OSM file given: the model is NOT georeferenced");
    double m_per_px = opt.scale_m_per_px;
    if (m_per_px <= 0 && px_per_m_bar > 0) m_per_px = 1.0 / px_per_m_bar;
    if (m_per_px <= 0) {
      m_per_px = 1.0 / fp.px_per_m_estimate;
      rep->Add(Code::kPlanScaleEstimated, Severity::kWarning, "scale", "",
               "scale estimated from the wall thickness: " + FormatFixed(m_per_px * 1000, 2) + " mm per pixel");
    }
    sim.scale = m_per_px;
    // Centre the model on the outline.
    Ring r;
    for (const auto& p : fp.outline) r.push_back(sim.Apply(cv::Point2d(p)));
    if (SignedArea(r) < 0) std::reverse(r.begin(), r.end());
    const Vec2 c = Centroid(Polygon{r, {}});
    sim.t = -c;
    b.footprint.outer.clear();
    for (const auto& p : fp.outline) b.footprint.outer.push_back(sim.Apply(cv::Point2d(p)));
    Orient(&b.footprint);
  }
  res.scale_m_per_px = sim.scale;

  Storey s;
  s.index = opt.storey;
  // Storey height from the counted steps (the median staircase), else the default. A count
  // that makes no storey is reported and left out.
  std::vector<int> steps;
  for (const auto& st : fp.stairs) {
    const double h = st.steps * opt.riser_m;
    const bool storey = makes_storey(h);
    if (storey) steps.push_back(st.steps);
    rep->Add(Code::kPlanStairsCounted, Severity::kInfo, "stairs", "",
             std::to_string(st.steps) + " steps counted at (" + std::to_string(st.Centre().x) + ", " +
                 std::to_string(st.Centre().y) + ") px, tread " + FormatFixed(st.tread_px, 1) + " px: " +
                 FormatFixed(h, 2) + " m" + (storey ? "" : ", no storey height: left out"));
  }
  std::sort(steps.begin(), steps.end());
  if (!steps.empty()) {
    s.height_m = steps[steps.size() / 2] * opt.riser_m;
  } else {
    s.height_m = opt.storey_height_m;
    rep->Add(Code::kPlanStoreyHeightAssumed, Severity::kInfo, "stairs", "",
             "storey height " + FormatFixed(opt.storey_height_m, 2) + " m assumed (no stair steps counted)");
  }
  s.elevation_m = opt.storey * s.height_m;
  int n = 0;
  for (const auto& sp : fp.spaces) {
    Space out;
    out.id = "p" + std::to_string(opt.storey) + "." + std::to_string(++n);
    out.kind = sp.kind;
    out.ref = refs[size_t(n - 1)];
    out.provenance = {Source::kPlan, {name}, 0.7};
    for (size_t r = 0; r < sp.rings.size(); ++r) {
      Ring ring;
      for (const auto& p : plans::PixelSetBoundary(sp.rings[r], r > 0)) ring.push_back(sim.Apply(p));
      ring = RemoveDuplicateVertices(ring, 1e-6);
      // A pixel contour can pinch (pass one pixel twice): keep its largest simple loop. The
      // edge of the pixel set crosses itself, too, where a notch is narrower than a pixel
      // (its sides, each moved half a pixel out, cross): the notch closes, the inverted sliver
      // beyond the crossing is no part of the space, and that is no repair to report unless
      // the contour itself pinched or more than a sliver was left out.
      if (RingSelfIntersects(ring)) {
        auto loops = SplitSelfIntersections(ring);
        std::sort(loops.begin(), loops.end(),
                  [](const Ring& a, const Ring& b) { return std::abs(SignedArea(a)) > std::abs(SignedArea(b)); });
        const double before = std::abs(SignedArea(ring));
        if (loops.empty()) {
          if (r > 0) continue;
        } else {
          ring = loops[0];
        }
        Ring contour;
        for (const auto& p : sp.rings[r]) contour.push_back(sim.Apply(cv::Point2d(p)));
        contour = RemoveDuplicateVertices(contour, 1e-6);
        const bool pinched = RingSelfIntersects(contour);
        if (!pinched && std::abs(std::abs(SignedArea(ring)) - before) <= 0.005 * before) {
          // (the offset's own sliver)
        } else if (r > 0) {
          rep->Add(Code::kPlanSpaceRepaired, Severity::kInfo, "spaces", out.id, "a self-touching hole was simplified");
        } else {
          rep->Add(Code::kPlanSpaceRepaired, Severity::kInfo, "spaces", out.id,
                   "self-touching outline: its largest simple loop is kept (" + FormatFixed(std::abs(SignedArea(ring)), 2) +
                       " of " + FormatFixed(before, 2) + " m2)");
        }
      }
      if (r == 0) {
        out.polygon.outer = ring;
      } else if (ring.size() >= 3 && PointInRing(ring[0], out.polygon.outer)) {
        // A hole whose pixel contour touches the outline (an island of ink joined to the wall
        // at one pixel) would make an invalid polygon: it is dropped, and said so.
        bool touches = false;
        for (size_t i = 0; i < ring.size() && !touches; ++i)
          for (size_t j = 0; j < out.polygon.outer.size() && !touches; ++j)
            touches = SegmentsIntersect(ring[i], ring[(i + 1) % ring.size()], out.polygon.outer[j],
                                        out.polygon.outer[(j + 1) % out.polygon.outer.size()]);
        if (touches)
          rep->Add(Code::kPlanSpaceRepaired, Severity::kInfo, "spaces", out.id,
                   "a hole touching the outline was dropped (" + FormatFixed(std::abs(SignedArea(ring)), 2) + " m2)");
        else
          out.polygon.holes.push_back(ring);
      }
    }
    Orient(&out.polygon);
    s.spaces.push_back(std::move(out));
  }
  lap("spaces");
  overlay.Join();
  lap("overlay");
  for (const auto& route : routes_px) {
    EscapeRoute er;
    for (const auto& p : route.line) er.line.push_back(sim.Apply(p));
    er.directed = route.directed;
    er.provenance = {Source::kPlan, {name}, 0.6};
    s.escape_routes.push_back(std::move(er));
  }
  int door_no = 0;
  for (const auto& d : fp.doors) {
    Opening o;
    o.id = "d" + std::to_string(opt.storey) + "." + std::to_string(++door_no);
    o.kind = d.exit ? OpeningKind::kExit : OpeningKind::kDoor;
    o.centre = sim.Apply(d.centre);
    o.width_m = d.width_px * sim.scale;
    o.space_a = s.spaces[size_t(d.space_a)].id;
    o.space_b = d.space_b >= 0 ? s.spaces[size_t(d.space_b)].id : "";
    o.provenance = {Source::kPlan, {name}, d.confidence};
    s.openings.push_back(std::move(o));
  }
  int stair_no = 0;
  for (const auto& st : fp.stairs) {
    if (st.space < 0 || st.steps < 2) continue;
    Stair out;
    out.id = "st" + std::to_string(opt.storey) + "." + std::to_string(++stair_no);
    out.space = s.spaces[size_t(st.space)].id;
    out.steps = st.steps;
    out.riser_m = opt.riser_m;
    out.from_storey = opt.storey;
    out.to_storey = opt.storey + 1;
    out.provenance = {Source::kPlan, {name}, 0.6};
    s.stairs.push_back(out);
  }
  if (fp.you_are_here) {
    const Vec2 pos = sim.Apply(fp.you_are_here_px);
    const Vec2 up = sim.Apply(fp.you_are_here_px + cv::Point2d(0, -100)) - pos;
    double bearing = std::atan2(up.x(), up.y()) * 180 / M_PI;
    if (bearing < 0) bearing += 360;
    s.viewpoint = Viewpoint{pos, bearing};
  }
  const double s_height = s.height_m;
  b.storeys.push_back(std::move(s));
  lap("model");

  json j;
  j["input"] = name;
  j["sheet"] = {{"found", sheet.found}, {"kappa_per_px2", sheet.kappa}, {"aspect", sheet.aspect},
                {"focal_px", sheet.focal_px}, {"edge_residual_px", sheet.edge_residual_px},
                {"rectified_size", {sheet.rectified.cols, sheet.rectified.rows}}};
  json stairs = json::array();
  for (const auto& st : fp.stairs) stairs.push_back({{"steps", st.steps}, {"box", {st.box.x, st.box.y, st.box.width, st.box.height}}});
  j["scale_bar_px_per_m"] = px_per_m_bar;
  j["extract"] = {{"spaces", fp.spaces.size()}, {"doors", fp.doors.size()}, {"stairs", stairs}, {"storey_height_m", s_height}, {"px_per_m_estimate", fp.px_per_m_estimate},
                  {"plan_box", {fp.plan_box.x, fp.plan_box.y, fp.plan_box.width, fp.plan_box.height}},
                  {"you_are_here", fp.you_are_here}};
  j["georeference"] = {{"georeferenced", res.georeferenced}, {"osm_building", res.osm_building},
                       {"iou", res.match_iou}, {"residual_m", res.match_residual_m},
                       {"runner_up", res.runner_up}, {"runner_up_score", res.runner_up_score},
                       {"m_per_px", res.scale_m_per_px}, {"rotation_deg", sim.angle * 180 / M_PI},
                       // local = scale R(angle) (stretch x, -y) + t, from the rectified sheet's pixels
                       {"local_from_px",
                        {{"scale", sim.scale}, {"angle_deg", sim.angle * 180 / M_PI}, {"stretch", sim.stretch},
                         {"t", {sim.t.x(), sim.t.y()}}}}};
  if (opt.report_timings) {
    json tm = json::object();
    for (const auto& x : res.timings) tm[x.stage] = x.ms;
    j["timings_ms"] = tm;
  }
  json findings = json::array();
  for (const auto& f : rep->findings())
    findings.push_back({{"code", int(f.code)}, {"name", CodeName(f.code)}, {"severity", SeverityName(f.severity)},
                        {"stage", f.stage}, {"element", f.element}, {"message", f.message}});
  j["findings"] = findings;
  res.report_json = j.dump(1) + "\n";
  return res;
}

void KeepPhotoBuffersForReuse() {
#if defined(__GLIBC__)
  // (Setting either parameter also stops glibc's own threshold from moving.)
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
}

}  // namespace indoorkit
