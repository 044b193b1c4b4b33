#pragma once
// Helpers shared by the tests: fixture paths, temporary directories, running the CLI.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#ifndef INDOORKIT_TEST_DATA_DIR
#error "INDOORKIT_TEST_DATA_DIR must be defined by the build"
#endif

namespace indoorkit::test {

inline std::string DataPath(const std::string& rel) { return std::string(INDOORKIT_TEST_DATA_DIR) + "/" + rel; }
inline std::string SourcePath(const std::string& rel) { return std::string(INDOORKIT_SOURCE_DIR) + "/" + rel; }
inline std::string SharedPath(const std::string& rel) { return std::string(INDOORKIT_SHARED_DIR) + "/" + rel; }
inline bool HaveShared() { return std::filesystem::exists(SharedPath("data/README.md")); }

/// A fresh directory under the system temp dir, removed at the end of the scope.
class TempDir {
 public:
  TempDir() {
    const auto base = std::filesystem::temp_directory_path();
    for (int i = 0;; ++i) {
      path_ = base / ("indoorkit-test-" + std::to_string(::getpid()) + "-" + std::to_string(i));
      if (std::filesystem::create_directory(path_)) break;
    }
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

struct RunResult {
  int exit_code = -1;
  std::string out;  // stdout and stderr together
};

/// Runs a shell command, capturing stdout and stderr.
inline RunResult Run(const std::string& cmd) {
  RunResult r;
  FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = ::pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace indoorkit::test
