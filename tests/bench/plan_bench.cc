// Speed and memory of `indoorkit plan` on 12-megapixel photos of generated worlds: prints a
// table (median, p90, max per stage) and writes JSON. A benchmark, not a test: run it by hand,
//   build/tests/plan_bench [--seeds N] [--mp 12] [--json out.json]
#include <sys/resource.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "indoorkit/navmodel/osm.h"
#include "indoorkit/plans/plan.h"
#include "indoorkit/samples/generator.h"

using namespace indoorkit;

namespace {
double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[size_t(p * double(v.size() - 1) + 0.5)];
}
long PeakRssKb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}
}  // namespace

int main(int argc, char** argv) {
  KeepPhotoBuffersForReuse();  // as the command-line tool does
  int seeds = 8;
  double mp = 12;
  std::string json_out;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--seeds")) seeds = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--mp")) mp = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--json")) json_out = argv[i + 1];
  }
  // Generate first (the generator's own memory is not the pipeline's), then time.
  std::vector<samples::World> worlds;
  for (int s = 1; s <= seeds; ++s) {
    samples::WorldOptions o;
    o.seed = uint64_t(1000 + s);
    o.photo_megapixels = mp;
    worlds.push_back(samples::GenerateWorld(o));
    worlds.back().sheet_png.clear();
  }
  const long rss_before = PeakRssKb();
  std::vector<double> total;
  std::map<std::string, std::vector<double>> stages;
  nlohmann::json per_photo = nlohmann::json::array();
  for (const auto& w : worlds) {
    nlohmann::json one = {{"seed", w.options.seed}};
    const OsmData osm = ReadOsmFromString(w.osm_xml, "n.osm");
    PlanOptions opt;
    opt.storey = w.plan_storey;
    Report report;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      const PlanResult r = RunPlanPipeline(w.photo_jpg, "photo.jpg", &osm, opt, &report);
      for (const auto& t : r.timings) {
        stages[t.stage].push_back(t.ms);
        one["stages_ms"][t.stage] = t.ms;
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "seed failed: %s\n", e.what());
    }
    total.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    one["total_ms"] = total.back();
    per_photo.push_back(one);
  }
  const long rss = PeakRssKb();
  std::printf("indoorkit plan, %d photos of %.0f MP\n%-14s %10s %10s %10s\n", seeds, mp, "stage", "median_ms", "p90_ms", "max_ms");
  nlohmann::json j;
  j["photos"] = seeds;
  j["megapixels"] = mp;
  for (const auto& [name, v] : stages) {
    std::printf("%-14s %10.0f %10.0f %10.0f\n", name.c_str(), Percentile(v, 0.5), Percentile(v, 0.9), Percentile(v, 1.0));
    j["stages_ms"][name] = {{"median", Percentile(v, 0.5)}, {"p90", Percentile(v, 0.9)}, {"max", Percentile(v, 1.0)}};
  }
  std::printf("%-14s %10.0f %10.0f %10.0f\n", "total", Percentile(total, 0.5), Percentile(total, 0.9), Percentile(total, 1.0));
  std::printf("peak RSS %.0f MB (process, including the %d photos held in memory: %.0f MB before the runs)\n",
              rss / 1024.0, seeds, rss_before / 1024.0);
  j["total_ms"] = {{"median", Percentile(total, 0.5)}, {"p90", Percentile(total, 0.9)}, {"max", Percentile(total, 1.0)}};
  j["peak_rss_mb"] = rss / 1024.0;
  j["rss_before_mb"] = rss_before / 1024.0;
  j["per_photo"] = per_photo;  // where one photo's time went
  if (!json_out.empty()) std::ofstream(json_out) << j.dump(1) << "\n";
  return 0;
}
