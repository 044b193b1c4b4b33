// indoorkit simulate: a generated world with known truth.
#include <chrono>
#include <iostream>

#include "common.h"
#include "indoorkit/navmodel/error.h"
#include "indoorkit/samples/generator.h"

namespace indoorkit::cli {

std::function<int()> SetupSimulate(CLI::App* app) {
  struct Args {
    samples::WorldOptions opt;
    std::string out;
    bool no_photo = false;
    double lat = 1000, lon = 1000;
  };
  auto a = std::make_shared<Args>();
  app->add_option("--seed", a->opt.seed, "World seed (same seed, same files)")->default_val(1);
  app->add_option("--style", a->opt.style, "Plan style: din, fr, ru, cad (default: by seed)")
      ->check(CLI::IsMember(samples::PlanStyles()));
  app->add_option("--shape", a->opt.shape, "Footprint: rect, L, U, T, E, courtyard, ring (default: drawn)")
      ->check(CLI::IsMember(samples::BuildingShapes()));
  app->add_option("--storeys", a->opt.storeys, "Number of storeys, 1-12 (default: drawn 1-4)")->check(CLI::Range(1, 12));
  app->add_option("--plan-storey", a->opt.plan_storey, "Storey whose plan is drawn (default: drawn)")->check(CLI::Range(0, 11));
  app->add_option("--photo-mp", a->opt.photo_megapixels, "Photo size in megapixels")->default_val(12.0)->check(CLI::Range(0.3, 40.0));
  app->add_flag("--no-photo", a->no_photo, "Skip the photograph (sheet, truth and OSM only)");
  app->add_option("--lat", a->lat, "Place the building at this latitude")->check(CLI::Range(-84.0, 84.0));
  app->add_option("--lon", a->lon, "... and this longitude")->check(CLI::Range(-180.0, 180.0));
  app->add_option("-o,--output", a->out, "Output directory")->required();
  app->footer(
      "Writes truth.indoor.json, sheet.png, photo.jpg, neighbourhood.osm and world.json.\n"
      "Examples:\n"
      "  indoorkit simulate --seed 7 -o worlds/7\n"
      "  indoorkit simulate --seed 3 --style ru --shape courtyard --storeys 3 --photo-mp 4 -o worlds/ru3\n");
  return [a]() {
    if ((a->lat < 999) != (a->lon < 999)) throw CheckError("give both --lat and --lon, or neither");
    if (a->lat < 999) {
      a->opt.lat_deg = a->lat;
      a->opt.lon_deg = a->lon;
    }
    a->opt.photo = !a->no_photo;
    if (a->opt.plan_storey >= 0 && a->opt.storeys > 0 && a->opt.plan_storey >= a->opt.storeys)
      throw CheckError("--plan-storey must be below --storeys");
    const auto t0 = std::chrono::steady_clock::now();
    Report report;
    const samples::World w = samples::GenerateWorld(a->opt, &report);
    samples::WriteWorld(w, a->out);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    GetConsole().Findings(report, "simulate");
    size_t rooms = w.building.SpaceCount();
    std::cout << "world " << a->opt.seed << ": style " << w.style << ", " << w.building.attributes.at("generator:shape")
              << ", " << w.building.storeys.size() << " storeys, " << rooms << " spaces, plan of storey "
              << w.plan_storey << ", OSM building " << w.osm_building_key << " -> " << a->out << " ("
              << int(s * 1000) << " ms)\n";
    return kExitOk;
  };
}

}  // namespace indoorkit::cli
