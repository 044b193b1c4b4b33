#include "common.h"

#include <unistd.h>

#include <algorithm>
#include <iostream>
#include <sstream>

#include "indoorkit/navmodel/error.h"
#include "indoorkit/samples/generator.h"

namespace indoorkit::cli {

Console& GetConsole() {
  static Console c;
  return c;
}

void Console::Info(const std::string& msg) const {
  if (!quiet) std::cerr << msg << "\n";
}
void Console::Verbose(const std::string& msg) const {
  if (verbose && !quiet) std::cerr << msg << "\n";
}
void Console::Warn(const std::string& msg) const { std::cerr << msg << "\n"; }

void Console::Findings(const Report& report, const std::string& source) const {
  size_t shown = 0, hidden = 0;
  for (const auto& f : report.findings()) {
    const bool show = verbose || f.severity != Severity::kInfo;
    if (!show || quiet) {
      ++hidden;
      continue;
    }
    std::cerr << source << ": " << SeverityName(f.severity) << " " << int(f.code) << " " << CodeName(f.code)
              << (f.element.empty() ? "" : " [" + f.element + "]") << ": " << f.message << "\n";
    ++shown;
  }
  if (hidden && !quiet && verbose == false && report.findings().size() > shown)
    std::cerr << source << ": " << hidden << " informational finding(s) not shown (--verbose shows them)\n";
}

Progress::Progress(std::string label, size_t total)
    : label_(std::move(label)), total_(total),
      active_(GetConsole().stderr_tty && !GetConsole().quiet && total > 1) {}

void Progress::Step(const std::string& what) {
  ++done_;
  if (!active_) return;
  const int width = 30;
  const int filled = total_ ? int(width * done_ / total_) : width;
  std::cerr << "\r" << label_ << " [" << std::string(size_t(filled), '#') << std::string(size_t(width - filled), ' ')
            << "] " << done_ << "/" << total_ << " " << what << "\x1b[K" << std::flush;
}

Progress::~Progress() {
  if (active_) std::cerr << "\r\x1b[K" << std::flush;
}

std::vector<uint64_t> ParseSeedList(const std::string& text) {
  std::vector<uint64_t> out;
  std::stringstream ss(text);
  std::string part;
  auto num = [&](const std::string& s) {
    IK_CHECK_MSG(!s.empty() && s.find_first_not_of("0123456789") == std::string::npos,
                 "seed list \"" << text << "\": \"" << s << "\" is not a number");
    return std::stoull(s);
  };
  while (std::getline(ss, part, ',')) {
    const auto dash = part.find('-');
    if (dash == std::string::npos) {
      out.push_back(num(part));
    } else {
      const uint64_t a = num(part.substr(0, dash)), b = num(part.substr(dash + 1));
      IK_CHECK_MSG(a <= b && b - a < 100000, "seed range \"" << part << "\" is empty or too long");
      for (uint64_t s = a; s <= b; ++s) out.push_back(s);
    }
  }
  IK_CHECK_MSG(!out.empty(), "empty seed list");
  return out;
}

std::vector<std::string> ParseStyleList(const std::string& text) {
  const auto& all = samples::PlanStyles();
  if (text.empty() || text == "all") return all;
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string s;
  while (std::getline(ss, s, ',')) {
    IK_CHECK_MSG(std::find(all.begin(), all.end(), s) != all.end(), "unknown style \"" << s << "\" (din, fr, ru, cad)");
    out.push_back(s);
  }
  return out;
}

}  // namespace indoorkit::cli
