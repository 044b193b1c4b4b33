// indoorkit: the command-line tool. One executable with a subcommand table (COLMAP's
// colmap.cc); each command lives in its own <verb>.cc. Exit codes: 0 success, 1 usage,
// 2 bad input, 3 internal error.
#include <unistd.h>

#include <iostream>

#include "common.h"
#include "indoorkit/navmodel/error.h"
#include "indoorkit/plans/plan.h"

#ifndef INDOORKIT_VERSION
#define INDOORKIT_VERSION "0.0.0"
#endif

using namespace indoorkit;
using namespace indoorkit::cli;

int main(int argc, char** argv) {
  KeepPhotoBuffersForReuse();
  const std::vector<Command> commands = {
      {"plan", "Evacuation-plan photo to a georeferenced coarse 3D model (with an OSM footprint)", SetupPlan},
      {"simulate", "Generate a world with known truth: building, plan sheet, photo, OSM neighbourhood", SetupSimulate},
      {"info", "Summarise a model (.indoor.json, .geojson) or an OSM file", SetupInfo},
      {"validate", "Check a model's invariants and list the findings with their codes", SetupValidate},
      {"eval", "Score a predicted model against truth, or benchmark over generated worlds", SetupEval},
      {"export", "Write a model in standard formats (CityGML, CityJSON, IndoorGML, OSM, glTF, graphs, ...)", SetupExport},
      {"route", "Shortest route between rooms, points or the nearest exit, with turn-by-turn instructions", SetupRoute},
      {"evacuate", "The nearest exit and route from every space (table, GeoJSON)", SetupEvacuate},
  };
  CLI::App app{"IndoorKit " INDOORKIT_VERSION
               " - evacuation-plan photos to georeferenced 3D indoor models.\n"
               "Exit codes: 0 success, 1 usage error, 2 bad input, 3 internal error.",
               "indoorkit"};
  app.set_version_flag("--version", std::string("indoorkit ") + INDOORKIT_VERSION);
  app.require_subcommand(1);
  Console& console = GetConsole();
  console.stderr_tty = ::isatty(2);
  app.add_flag("-q,--quiet", console.quiet, "Print only results and errors");
  app.add_flag("-v,--verbose", console.verbose, "Print every finding and stage detail");
  std::vector<std::pair<CLI::App*, std::function<int()>>> runs;
  for (const auto& c : commands) {
    CLI::App* sub = app.add_subcommand(c.name, c.description);
    sub->fallthrough();
    runs.emplace_back(sub, c.setup(sub));
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitUsage;
  }
  try {
    for (auto& [sub, run] : runs)
      if (sub->parsed()) return run();
  } catch (const CheckError& e) {
    std::cerr << "indoorkit: error: " << e.message() << "\n";
    return kExitUsage;
  } catch (const Error& e) {
    // IoError, ParseError, UnsupportedFormatError, InputError: the input, not the program.
    std::cerr << "indoorkit: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "indoorkit: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
  return kExitUsage;
}
