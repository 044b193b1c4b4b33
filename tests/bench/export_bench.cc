// Speed and memory of every export format on a generated 10-storey building with 2,000
// rooms (samples::GridBuilding): prints a table and writes JSON. A benchmark, not a test:
//   build/tests/export_bench [--storeys 10] [--rooms 200] [--runs 3] [--json out.json]
// Each run of each format is a forked child, so its peak memory (ru_maxrss of the child)
// is that format's alone; the baseline row is a child that only builds the model.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "indoorkit/export/export.h"
#include "indoorkit/samples/grid.h"

using namespace indoorkit;

namespace {

struct Sample {
  double seconds = 0;
  long peak_kb = 0;
  long bytes = 0;
};

// Runs `format` (empty: model only) in a child; returns its time, peak RSS and file size.
Sample RunChild(int storeys, int rooms, const std::string& format, const std::string& path) {
  int fd[2];
  if (pipe(fd) != 0) return {};
  const pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    const Building b = samples::GridBuilding(storeys, rooms);
    double s = 0;
    if (!format.empty()) {
      const auto t0 = std::chrono::steady_clock::now();
      ExportBuilding(b, format, path);
      s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    if (write(fd[1], &s, sizeof s) != sizeof s) _exit(2);
    _exit(0);
  }
  close(fd[1]);
  Sample out;
  if (read(fd[0], &out.seconds, sizeof out.seconds) != sizeof out.seconds) out.seconds = -1;
  close(fd[0]);
  int status = 0;
  rusage ru{};
  wait4(pid, &status, 0, &ru);
  out.peak_kb = ru.ru_maxrss;
  std::error_code ec;
  if (!format.empty()) out.bytes = static_cast<long>(std::filesystem::file_size(path, ec));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  int storeys = 10, rooms = 200, runs = 3;
  std::string json_out;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--storeys")) storeys = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--rooms")) rooms = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--runs")) runs = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--json")) json_out = argv[i + 1];
  }
  const auto dir = std::filesystem::temp_directory_path() / ("indoorkit-export-bench-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::printf("export benchmark: %d storeys x %d rooms (%d spaces), %d runs each, median\n", storeys, rooms,
              storeys * (rooms + 1), runs);
  std::printf("%-10s %10s %12s %12s\n", "format", "time s", "peak MB", "file MB");
  nlohmann::json report = {{"storeys", storeys}, {"rooms_per_storey", rooms}, {"runs", runs}, {"formats", nlohmann::json::array()}};
  std::vector<std::string> names{""};
  for (const auto& f : ExportFormats()) names.push_back(f.name);
  for (const auto& name : names) {
    std::vector<Sample> s;
    const std::string ext = name.empty() ? "" : FindExportFormat(name).extension;
    for (int r = 0; r < runs; ++r) s.push_back(RunChild(storeys, rooms, name, (dir / ("m" + ext)).string()));
    std::sort(s.begin(), s.end(), [](const Sample& a, const Sample& b) { return a.seconds < b.seconds; });
    const Sample med = s[s.size() / 2];
    long peak = 0;
    for (const auto& x : s) peak = std::max(peak, x.peak_kb);
    const std::string label = name.empty() ? "(model)" : name;
    std::printf("%-10s %10.3f %12.1f %12.1f\n", label.c_str(), med.seconds, peak / 1024.0, med.bytes / 1e6);
    report["formats"].push_back(
        {{"format", label}, {"median_s", med.seconds}, {"peak_rss_mb", peak / 1024.0}, {"file_mb", med.bytes / 1e6}});
  }
  std::filesystem::remove_all(dir);
  if (!json_out.empty()) std::ofstream(json_out) << report.dump(2) << "\n";
  return 0;
}
