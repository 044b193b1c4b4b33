// indoorkit validate: the model's invariants, findings with stable codes.
#include <iostream>

#include "common.h"
#include "indoorkit/export/export.h"
#include "indoorkit/navmodel/validate.h"

namespace indoorkit::cli {

std::function<int()> SetupValidate(CLI::App* app) {
  auto path = std::make_shared<std::string>();
  app->add_option("MODEL", *path, "A model (.indoor.json or .geojson)")->required();
  app->footer(
      "Prints one line per finding: severity, code, name, element, message (codes: docs/report-codes.md).\n"
      "Exit code 0 when there is no error-level finding, 2 otherwise.\n"
      "Example:\n  indoorkit validate model.indoor.json\n");
  return [path]() {
    Report report;
    const Building b = ReadModel(*path, &report);
    ValidateBuilding(b, {}, &report);
    for (const auto& f : report.findings())
      std::cout << SeverityName(f.severity) << " " << int(f.code) << " " << CodeName(f.code) << " "
                << (f.element.empty() ? "-" : f.element) << ": " << f.message << "\n";
    const size_t errors = report.CountSeverity(Severity::kError);
    std::cout << *path << ": " << (errors ? "invalid" : "valid") << ", " << errors << " error(s), "
              << report.CountSeverity(Severity::kWarning) << " warning(s), " << report.CountSeverity(Severity::kInfo)
              << " info\n";
    return errors ? kExitBadInput : kExitOk;
  };
}

}  // namespace indoorkit::cli
