// indoorkit eval: DESIGN §8 metrics for one prediction, or a benchmark over generated worlds.
#include <nlohmann/json.hpp>

#include <chrono>
#include <array>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "common.h"
#include "indoorkit/export/export.h"
#include "indoorkit/navmodel/error.h"
#include "indoorkit/navmodel/evaluate.h"
#include "indoorkit/navmodel/io.h"
#include "indoorkit/navmodel/osm.h"
#include "indoorkit/plans/plan.h"
#include "indoorkit/samples/generator.h"

namespace indoorkit::cli {

namespace {

using json = nlohmann::json;

// A prediction method for the benchmark. The harness's own reference methods show that it is
// honest (truth scores perfectly, a shift shows as a shift, ...); the pipelines of later
// stages register here under their command's name.
struct Method {
  const char* name;
  const char* description;
  bool needs_photo;
  std::function<Building(const samples::World&)> predict;
  bool one_storey = false;  ///< predicts the plan storey only: score that storey
};

const std::vector<Method>& Methods() {
  static const std::vector<Method> methods = {
      {"truth", "the truth itself (scores perfectly)", false, [](const samples::World& w) { return w.building; }},
      {"shifted", "the truth moved 1 m east (boundary and centroid error ~1 m)", false,
       [](const samples::World& w) {
         Building b = w.building;
         const Vec2 d(1.0, 0.0);
         auto move = [&](Ring& r) { for (auto& p : r) p += d; };
         move(b.footprint.outer);
         for (auto& h : b.footprint.holes) move(h);
         for (auto& s : b.storeys) {
           for (auto& sp : s.spaces) {
             move(sp.polygon.outer);
             for (auto& h : sp.polygon.holes) move(h);
           }
           for (auto& o : s.openings) o.centre += d;
           for (auto& wl : s.walls) { wl.start += d; wl.end += d; }
         }
         return b;
       }},
      {"half", "every second room removed (recall ~0.5)", false,
       [](const samples::World& w) {
         Building b = w.building;
         for (auto& s : b.storeys) {
           std::vector<Space> keep;
           int k = 0;
           for (auto& sp : s.spaces)
             if (sp.kind != SpaceKind::kRoom || (k++ % 2) == 0) keep.push_back(sp);
           s.spaces = keep;
         }
         return b;
       }},
      {"plan", "indoorkit plan on the world's photo and OSM neighbourhood", true,
       [](const samples::World& w) {
         const OsmData osm = ReadOsmFromString(w.osm_xml, "neighbourhood.osm");
         PlanOptions opt;
         opt.storey = w.plan_storey;
         Report report;
         try {
           return RunPlanPipeline(w.photo_jpg, "photo.jpg", &osm, opt, &report).building;
         } catch (const InputError&) {
           Building b;  // scored as an empty prediction of the plan storey
           b.storeys.push_back(Storey{});
           b.storeys[0].index = w.plan_storey;
           return b;
         }
       },
       true},
      {"empty", "no spaces at all (scores zero)", false,
       [](const samples::World& w) {
         Building b = w.building;
         for (auto& s : b.storeys) {
           s.spaces.clear();
           s.openings.clear();
         }
         b.footprint = Polygon{};
         return b;
       }},
  };
  return methods;
}

std::string F(double v, int d) { return std::isfinite(v) ? FormatFixed(v, d) : "-"; }

void PrintResult(const EvalResult& r) {
  std::cout << "spaces: " << r.spaces.matched << " matched of " << r.spaces.true_count << " true, "
            << r.spaces.pred_count << " predicted\n"
            << "  recall@IoU0.5     " << F(r.spaces.recall, 3) << "\n"
            << "  precision@IoU0.5  " << F(r.spaces.precision, 3) << "\n"
            << "  mean IoU          " << F(r.spaces.mean_iou, 3) << "\n"
            << "  kind accuracy     " << F(r.spaces.kind_accuracy, 3) << "\n"
            << "  ref accuracy      " << F(r.spaces.ref_accuracy, 3) << " (" << r.spaces.true_with_ref << " refs)\n"
            << "  shown ref acc.    " << F(r.spaces.shown_ref_accuracy, 3) << " (" << r.spaces.true_with_shown_ref << " refs shown)\n"
            << "  ref precision     " << F(r.spaces.ref_precision, 3) << " (" << r.spaces.pred_with_ref << " refs given)\n"
            << "boundary RMS        " << F(r.boundary_rms_m, 3) << " m\n"
            << "georeference        " << (r.georeferenced ? "" : "(not georeferenced) ") << "centroid error "
            << F(r.centroid_error_m, 3) << " m, rotation error " << F(r.rotation_error_deg, 3) << " deg\n"
            << "storey height error " << F(r.storey_height_error_m, 3) << " m (where stairs are drawn "
            << F(r.storey_height_error_stairs_m, 3) << " m)\n"
            << "you are here        " << r.viewpoints_found << " found of " << r.viewpoints_true << ", position error "
            << F(r.viewpoint_error_m, 3) << " m, facing error " << F(r.viewpoint_facing_error_deg, 1) << " deg\n"
            << "doors: " << r.doors.matched << " matched of " << r.doors.true_count << " true, " << r.doors.pred_count
            << " predicted; recall " << F(r.doors.recall, 3) << ", precision " << F(r.doors.precision, 3)
            << ", mean error " << F(r.doors.mean_error_m, 3) << " m\n";
}

struct Row {
  std::string style;
  uint64_t seed;
  EvalResult r;
  double gen_ms, pred_ms, eval_ms;
};

// Mean of the finite values.
struct Mean {
  double sum = 0;
  int n = 0;
  void Add(double v) {
    if (std::isfinite(v)) { sum += v; ++n; }
  }
  double Get() const { return n ? sum / n : std::nan(""); }
};

struct Agg {
  int worlds = 0;
  Mean recall, precision, miou, kind, ref, ref_shown, ref_prec, brms, cerr, rerr, herr, herr_stairs, drec, dprec, gen, pred, eval, verr, vface;
  int true_spaces = 0, merged = 0, split = 0, poor = 0, absent = 0, views_true = 0, views_found = 0;
  std::array<int, kSpaceKindCount> kind_true{}, kind_matched{};
  void Add(const Row& w) {
    ++worlds;
    for (int k = 0; k < kSpaceKindCount; ++k) {
      kind_true[size_t(k)] += w.r.spaces.true_by_kind[size_t(k)];
      kind_matched[size_t(k)] += w.r.spaces.matched_by_kind[size_t(k)];
    }
    true_spaces += w.r.spaces.true_count;
    merged += w.r.spaces.missed_merged;
    split += w.r.spaces.missed_split;
    poor += w.r.spaces.missed_poor;
    absent += w.r.spaces.missed_absent;
    views_true += w.r.viewpoints_true;
    views_found += w.r.viewpoints_found;
    verr.Add(w.r.viewpoint_error_m);
    vface.Add(w.r.viewpoint_facing_error_deg);
    recall.Add(w.r.spaces.recall);
    precision.Add(w.r.spaces.precision);
    miou.Add(w.r.spaces.mean_iou);
    kind.Add(w.r.spaces.kind_accuracy);
    ref.Add(w.r.spaces.ref_accuracy);
    ref_shown.Add(w.r.spaces.shown_ref_accuracy);
    ref_prec.Add(w.r.spaces.ref_precision);
    brms.Add(w.r.boundary_rms_m);
    cerr.Add(w.r.centroid_error_m);
    rerr.Add(w.r.rotation_error_deg);
    herr.Add(w.r.storey_height_error_m);
    herr_stairs.Add(w.r.storey_height_error_stairs_m);
    drec.Add(w.r.doors.recall);
    dprec.Add(w.r.doors.precision);
    gen.Add(w.gen_ms);
    pred.Add(w.pred_ms);
    eval.Add(w.eval_ms);
  }
  json ByKind() const {
    json j = json::object();
    for (int k = 0; k < kSpaceKindCount; ++k)
      if (kind_true[size_t(k)] > 0)
        j[SpaceKindName(SpaceKind(k))] = {{"true", kind_true[size_t(k)]}, {"matched", kind_matched[size_t(k)]}};
    return j;
  }
  json Json() const {
    auto n = [](const Mean& m) -> json { return std::isfinite(m.Get()) ? json(m.Get()) : json(nullptr); };
    return {{"worlds", worlds}, {"by_kind", ByKind()}, {"recall", n(recall)}, {"precision", n(precision)}, {"mean_iou", n(miou)},
            {"kind_accuracy", n(kind)}, {"ref_accuracy", n(ref)}, {"shown_ref_accuracy", n(ref_shown)}, {"ref_precision", n(ref_prec)},
            {"boundary_rms_m", n(brms)},
            {"centroid_error_m", n(cerr)}, {"rotation_error_deg", n(rerr)}, {"storey_height_error_m", n(herr)},
            {"storey_height_error_stairs_m", n(herr_stairs)},
            {"door_recall", n(drec)}, {"door_precision", n(dprec)}, {"generate_ms", n(gen)},
            {"predict_ms", n(pred)}, {"evaluate_ms", n(eval)}, {"true_spaces", true_spaces},
            {"missed", {{"merged", merged}, {"split", split}, {"poor", poor}, {"absent", absent}}},
            {"viewpoint", {{"true_count", views_true}, {"found", views_found}, {"error_m", n(verr)}, {"facing_error_deg", n(vface)}}}};
  }
};

void PrintTable(const std::map<std::string, Agg>& by_style, const Agg& all) {
  std::cout << std::left << std::setw(8) << "style" << std::right << std::setw(7) << "worlds" << std::setw(8) << "recall"
            << std::setw(8) << "prec" << std::setw(7) << "mIoU" << std::setw(7) << "kind" << std::setw(7) << "ref" << std::setw(7) << "refS"
            << std::setw(9) << "bRMS_m" << std::setw(9) << "cent_m" << std::setw(8) << "rot_d" << std::setw(8)
            << "hgt_m" << std::setw(8) << "hgtS_m" << std::setw(8) << "doorR" << std::setw(9) << "gen_ms" << std::setw(9) << "pred_ms" << "\n";
  auto line = [](const std::string& name, const Agg& a) {
    std::cout << std::left << std::setw(8) << name << std::right << std::setw(7) << a.worlds << std::setw(8)
              << F(a.recall.Get(), 3) << std::setw(8) << F(a.precision.Get(), 3) << std::setw(7) << F(a.miou.Get(), 3)
              << std::setw(7) << F(a.kind.Get(), 3) << std::setw(7) << F(a.ref.Get(), 3) << std::setw(7) << F(a.ref_shown.Get(), 3) << std::setw(9)
              << F(a.brms.Get(), 3) << std::setw(9) << F(a.cerr.Get(), 3) << std::setw(8) << F(a.rerr.Get(), 2)
              << std::setw(8) << F(a.herr.Get(), 3) << std::setw(8) << F(a.herr_stairs.Get(), 3) << std::setw(8) << F(a.drec.Get(), 3) << std::setw(9)
              << F(a.gen.Get(), 0) << std::setw(9) << F(a.pred.Get(), 0) << "\n";
  };
  for (const auto& [s, a] : by_style) line(s, a);
  line("all", all);
  std::cout << "\nmissed true spaces (merged into a larger space / split / one poor overlap / absent):\n";
  auto missed = [](const std::string& name, const Agg& a) {
    std::cout << std::left << std::setw(8) << name << std::right << std::setw(7) << a.true_spaces << " true  "
              << std::setw(5) << a.merged << std::setw(6) << a.split << std::setw(6) << a.poor << std::setw(6)
              << a.absent << "\n";
  };
  for (const auto& [s, a] : by_style) missed(s, a);
  missed("all", all);
  std::cout << "\ntrue spaces matched at the IoU threshold, by their kind (matched / true):\n";
  auto kinds = [](const std::string& name, const Agg& a) {
    std::cout << std::left << std::setw(8) << name << std::right;
    for (int k = 0; k < kSpaceKindCount; ++k)
      if (a.kind_true[size_t(k)] > 0)
        std::cout << "  " << SpaceKindName(SpaceKind(k)) << " " << a.kind_matched[size_t(k)] << "/" << a.kind_true[size_t(k)];
    std::cout << "\n";
  };
  for (const auto& [s, a] : by_style) kinds(s, a);
  kinds("all", all);
  std::cout << "\nyou-are-here marker (found of true, mean position error m, mean facing error deg):\n";
  auto views = [](const std::string& name, const Agg& a) {
    std::cout << std::left << std::setw(8) << name << std::right << std::setw(7) << a.views_found << " of " << std::setw(4)
              << a.views_true << std::setw(9) << F(a.verr.Get(), 3) << std::setw(8) << F(a.vface.Get(), 1) << "\n";
  };
  for (const auto& [s, a] : by_style) views(s, a);
  views("all", all);
}

}  // namespace

std::function<int()> SetupEval(CLI::App* app) {
  struct Args {
    std::string pred, truth, json_out, seeds, styles = "cycle", method = "truth";
    double photo_mp = 12.0;
    bool predicted_storeys = false;
  };
  auto a = std::make_shared<Args>();
  std::vector<std::string> names;
  for (const auto& m : Methods()) names.push_back(m.name);
  app->add_option("PREDICTION", a->pred, "Predicted model (.indoor.json or .geojson)");
  app->add_option("-t,--truth", a->truth, "Truth model (.indoor.json)");
  app->add_option("--seeds", a->seeds, "Benchmark over generated worlds, e.g. 1-50");
  app->add_option("--styles", a->styles,
                  "With --seeds: 'cycle' (each seed's own style), 'all', or a list such as din,ru (each seed in each)");
  app->add_option("--method", a->method, "With --seeds: the predictor to benchmark")->check(CLI::IsMember(names));
  app->add_option("--photo-mp", a->photo_mp, "With --seeds: photo size for methods that read photos")->check(CLI::Range(0.3, 40.0));
  app->add_option("--json", a->json_out, "Also write the results as JSON to this file");
  app->add_flag("--predicted-storeys", a->predicted_storeys, "Score only the true storeys the prediction has (a plan shows one)");
  std::string footer = "Metrics (DESIGN §8): space recall/precision at IoU >= 0.5 (Hungarian matching), mean IoU,\n"
                       "kind and room-number accuracy, boundary RMS (true boundaries sampled every 0.1 m, capped\n"
                       "at 2 m), centroid (median offset of the spaces matched well) and rotation error, storey height error, door recall within 0.5 m;\nmatches counted by the true space's kind. With --seeds, refS is the room-number accuracy over\nthe numbers the world's plan prints (rooms too small for a label at the sheet's type size have none).\n"
                       "Methods for --seeds:\n";
  for (const auto& m : Methods()) footer += std::string("  ") + m.name + ": " + m.description + "\n";
  footer += "Examples:\n  indoorkit eval pred.indoor.json --truth truth.indoor.json\n"
            "  indoorkit eval --seeds 1-50 --method truth --json bench.json\n";
  app->footer(footer);
  return [a]() {
    if (a->seeds.empty()) {
      if (a->pred.empty() || a->truth.empty())
        throw CheckError("give PREDICTION and --truth, or --seeds for a benchmark");
      Report report;
      const Building truth = ReadModel(a->truth, &report);
      const Building pred = ReadModel(a->pred, &report);
      EvalOptions eo;
      eo.predicted_storeys_only = a->predicted_storeys;
      const EvalResult r = Evaluate(truth, pred, eo, &report);
      GetConsole().Findings(report, "eval");
      PrintResult(r);
      if (!a->json_out.empty()) WriteFileAtomic(a->json_out, EvalResultToJson(r) + "\n");
      return kExitOk;
    }
    if (!a->pred.empty() || !a->truth.empty()) throw CheckError("--seeds runs a benchmark: give no PREDICTION or --truth");
    const auto seeds = ParseSeedList(a->seeds);
    std::vector<std::string> styles;
    if (a->styles != "cycle") styles = ParseStyleList(a->styles);
    const Method* method = nullptr;
    for (const auto& m : Methods())
      if (a->method == m.name) method = &m;
    std::vector<Row> rows;
    const size_t total = seeds.size() * std::max<size_t>(1, styles.size());
    Progress progress("eval", total);
    for (uint64_t seed : seeds) {
      const std::vector<std::string> run_styles = styles.empty() ? std::vector<std::string>{""} : styles;
      for (const auto& style : run_styles) {
        samples::WorldOptions wo;
        wo.seed = seed;
        wo.style = style;
        wo.photo = method->needs_photo;
        wo.photo_megapixels = a->photo_mp;
        const auto t0 = std::chrono::steady_clock::now();
        Report report;
        const samples::World w = samples::GenerateWorld(wo, &report);
        const auto t1 = std::chrono::steady_clock::now();
        const Building pred = method->predict(w);
        const auto t2 = std::chrono::steady_clock::now();
        EvalOptions eo;
        eo.predicted_storeys_only = method->one_storey;
        eo.refs_shown = w.refs_shown;
        const EvalResult r = Evaluate(w.building, pred, eo, &report);
        const auto t3 = std::chrono::steady_clock::now();
        auto ms = [](auto x, auto y) { return std::chrono::duration<double, std::milli>(y - x).count(); };
        rows.push_back({w.style, seed, r, ms(t0, t1), ms(t1, t2), ms(t2, t3)});
        progress.Step("seed " + std::to_string(seed));
      }
    }
    std::map<std::string, Agg> by_style;
    Agg all;
    for (const auto& r : rows) {
      by_style[r.style].Add(r);
      all.Add(r);
    }
    std::cout << "method " << method->name << ", " << rows.size() << " worlds (seeds " << a->seeds << ")\n";
    PrintTable(by_style, all);
    if (!a->json_out.empty()) {
      json j;
      j["method"] = method->name;
      j["seeds"] = a->seeds;
      j["overall"] = all.Json();
      for (const auto& [s, agg] : by_style) j["per_style"][s] = agg.Json();
      json worlds = json::array();
      for (const auto& r : rows) {
        json w = json::parse(EvalResultToJson(r.r));
        w["seed"] = r.seed;
        w["style"] = r.style;
        w["generate_ms"] = r.gen_ms;
        w["predict_ms"] = r.pred_ms;
        w["evaluate_ms"] = r.eval_ms;
        worlds.push_back(w);
      }
      j["worlds"] = worlds;
      WriteFileAtomic(a->json_out, j.dump(1) + "\n");
    }
    return kExitOk;
  };
}

}  // namespace indoorkit::cli
