// indoorkit plan: evacuation-plan photo to a georeferenced coarse 3D model.
#include <filesystem>
#include <iostream>
#include <sstream>

#include "common.h"
#include "indoorkit/export/geojson.h"
#include "indoorkit/navmodel/error.h"
#include "indoorkit/navmodel/io.h"
#include "indoorkit/navmodel/osm.h"
#include "indoorkit/plans/plan.h"

namespace indoorkit::cli {

std::function<int()> SetupPlan(CLI::App* app) {
  struct Args {
    std::string photo, osm, building, near, out, scale;
    int storey = 0, min_label_px = ExtractOptions().min_label_px;
    double riser = 0.17, height = 3.0;
    bool timings = false;
  };
  auto a = std::make_shared<Args>();
  app->add_option("PHOTO", a->photo, "Photo or scan of the evacuation plan (upright or sideways), or its drawing cropped out (JPEG or PNG)")->required();
  app->add_option("--osm", a->osm, "OSM XML with the building footprint (for scale, orientation, position)");
  app->add_option("--building", a->building, "The OSM building: way/ID, relation/ID or ID");
  app->add_option("--near", a->near, "The OSM building at or near LAT,LON");
  app->add_option("--storey", a->storey, "Storey index of the plan (0 = ground)")->check(CLI::Range(-5, 200));
  app->add_option("--storey-height", a->height, "Storey height when no stairs are counted (m)")->check(CLI::Range(2.0, 10.0));
  app->add_option("--riser", a->riser, "Riser height for counted steps (m)")->check(CLI::Range(0.1, 0.25));
  app->add_option("--scale", a->scale, "Without OSM: metres per pixel of the rectified sheet, or 1:N@DPI");
  app->add_option("--min-label-px", a->min_label_px,
                  "Room labels lower than this (rectified sheet px) are not read (below ~8 px Tesseract reads few right)")
      ->check(CLI::Range(4, 200));
  app->add_flag("--timings", a->timings,
               "Write each stage's time (ms) into report.json; without it the same inputs give byte-identical files");
  app->add_option("-o,--output", a->out, "Output directory")->required();
  app->footer(
      "Writes model.indoor.json, model.geojson, overlay.png and report.json into the directory.\n"
      "Without --osm (or when no building fits) the model is extracted in metres from --scale (or an\n"
      "estimate from the wall thickness) and is NOT georeferenced.\n"
      "Examples:\n"
      "  indoorkit plan photo.jpg --osm city.osm -o out/\n"
      "  indoorkit plan photo.jpg --osm city.osm --near 48.7758,9.1829 --storey 2 -o out/\n"
      "  indoorkit plan scan.png --scale 1:200@150 -o out/\n");
  return [a]() {
    PlanOptions opt;
    opt.storey = a->storey;
    opt.riser_m = a->riser;
    opt.extract.min_label_px = a->min_label_px;
    opt.report_timings = a->timings;
    opt.storey_height_m = a->height;
    opt.georef.building_id = a->building;
    if (!a->building.empty() && !a->near.empty()) throw CheckError("give --building or --near, not both");
    if ((!a->building.empty() || !a->near.empty()) && a->osm.empty()) throw CheckError("--building and --near need --osm");
    if (!a->near.empty()) {
      double lat, lon;
      char comma;
      std::istringstream in(a->near);
      if (!(in >> lat >> comma >> lon) || comma != ',' || std::abs(lat) > 90 || std::abs(lon) > 180)
        throw CheckError("--near takes LAT,LON in degrees, e.g. 48.7758,9.1829");
      opt.georef.near_lat_deg = lat;
      opt.georef.near_lon_deg = lon;
    }
    if (!a->scale.empty()) {
      double n = 0, dpi = 0;
      if (std::sscanf(a->scale.c_str(), "1:%lf@%lf", &n, &dpi) == 2 && n > 0 && dpi > 0)
        opt.scale_m_per_px = n * 0.0254 / dpi;
      else if (std::sscanf(a->scale.c_str(), "%lf", &n) == 1 && n > 0)
        opt.scale_m_per_px = n;
      else
        throw CheckError("--scale takes metres per pixel (0.02) or 1:N@DPI (1:200@150)");
    }
    std::optional<OsmData> osm;
    Report report;
    if (!a->osm.empty()) {
      osm = ReadOsm(a->osm, {}, &report);
    }
    const std::string text = ReadFileToString(a->photo);
    const std::vector<uint8_t> bytes(text.begin(), text.end());
    const PlanResult r = RunPlanPipeline(bytes, a->photo, osm ? &*osm : nullptr, opt, &report);
    // Everything is in memory: now the files, each atomically.
    const std::string geojson = r.georeferenced ? BuildingToGeoJson(r.building) : std::string();
    std::error_code ec;
    std::filesystem::create_directories(a->out, ec);
    if (ec) throw IoError(a->out, "cannot create directory: " + ec.message());
    const std::filesystem::path dir(a->out);
    WriteBuilding(r.building, (dir / "model.indoor.json").string());
    if (r.georeferenced) {
      WriteFileAtomic((dir / "model.geojson").string(), geojson);
    } else {
      // GeoJSON must be WGS84: write the plan in its local metres as a non-standard note.
      WriteFileAtomic((dir / "model.geojson").string(),
                      "{\"type\":\"FeatureCollection\",\"features\":[],\"note\":\"not georeferenced: see model.indoor.json\"}\n");
    }
    WriteFileAtomic((dir / "overlay.png").string(), std::string(r.overlay_png.begin(), r.overlay_png.end()));
    WriteFileAtomic((dir / "report.json").string(), r.report_json);
    GetConsole().Findings(report, a->photo);
    const Storey& s = r.building.storeys[0];
    std::cout << a->photo << ": " << s.spaces.size() << " spaces";
    if (r.georeferenced)
      std::cout << ", georeferenced on " << r.osm_building << " (IoU " << FormatFixed(r.match_iou, 3) << ", residual "
                << FormatFixed(r.match_residual_m, 2) << " m" << (r.runner_up.empty() ? "" : ", runner-up " + r.runner_up + " " + FormatFixed(r.runner_up_score, 3)) << ")";
    else
      std::cout << ", NOT georeferenced";
    double total = 0;
    for (const auto& t : r.timings) total += t.ms;
    std::cout << ", " << int(total) << " ms -> " << a->out << "\n";
    return kExitOk;
  };
}

}  // namespace indoorkit::cli
