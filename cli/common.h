#pragma once
// Shared pieces of the command-line tool: the console (stdout for results, stderr for
// progress and messages), exit codes, and option parsing helpers.
#include <CLI/CLI.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "indoorkit/navmodel/report.h"

namespace indoorkit::cli {

/// Exit codes (docs/cli.md).
enum ExitCode : int { kExitOk = 0, kExitUsage = 1, kExitBadInput = 2, kExitInternal = 3 };

struct Console {
  bool quiet = false;
  bool verbose = false;
  bool stderr_tty = false;
  void Info(const std::string& msg) const;     ///< stderr unless --quiet
  void Verbose(const std::string& msg) const;  ///< stderr with --verbose
  void Warn(const std::string& msg) const;     ///< stderr always
  /// Prints findings at or above `min` severity (warnings by default; all with --verbose).
  void Findings(const Report& report, const std::string& source) const;
};
Console& GetConsole();

/// A progress bar on stderr, drawn only when stderr is a terminal and not --quiet.
class Progress {
 public:
  Progress(std::string label, size_t total);
  void Step(const std::string& what = "");
  ~Progress();

 private:
  std::string label_;
  size_t total_, done_ = 0;
  bool active_;
};

/// A command: name, one-line description, and two functions: one adds its options to the
/// subcommand, one runs it after parsing. The table is in main.cc.
struct Command {
  const char* name;
  const char* description;
  std::function<std::function<int()>(CLI::App*)> setup;
};

std::function<int()> SetupSimulate(CLI::App* app);
std::function<int()> SetupInfo(CLI::App* app);
std::function<int()> SetupValidate(CLI::App* app);
std::function<int()> SetupEval(CLI::App* app);
std::function<int()> SetupExport(CLI::App* app);
std::function<int()> SetupPlan(CLI::App* app);
std::function<int()> SetupRoute(CLI::App* app);
std::function<int()> SetupEvacuate(CLI::App* app);

/// "1-50", "3", "1-5,9,20-22" -> seeds. Throws CheckError with a clear message.
std::vector<uint64_t> ParseSeedList(const std::string& text);
/// "din,fr" or "all" -> styles (checked against the generator's list).
std::vector<std::string> ParseStyleList(const std::string& text);

}  // namespace indoorkit::cli
