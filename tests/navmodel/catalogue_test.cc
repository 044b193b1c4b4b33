// The report-code catalogue, the docs that list it and the fixture index stay in step.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "../test_util.h"
#include "indoorkit/navmodel/io.h"
#include "indoorkit/navmodel/report.h"

namespace indoorkit {
namespace {

TEST(Catalogue, EveryCodeIsDocumented) {
  const std::string doc = ReadFileToString(test::SourcePath("docs/report-codes.md"));
  std::set<int> seen;
  for (Code c : AllCodes()) {
    EXPECT_TRUE(seen.insert(int(c)).second) << "code listed twice: " << int(c);
    const std::string row = "| " + std::to_string(int(c)) + " | `" + CodeName(c) + "` |";
    EXPECT_NE(doc.find(row), std::string::npos) << "docs/report-codes.md lacks the row " << row;
    EXPECT_STRNE(CodeDescription(c), "");
  }
}

TEST(Catalogue, EveryFixtureIsIndexed) {
  const std::string index = ReadFileToString(test::DataPath("README.md"));
  for (const auto& e : std::filesystem::recursive_directory_iterator(test::DataPath(""))) {
    if (!e.is_regular_file() || e.path().filename() == "README.md") continue;
    std::string rel = std::filesystem::relative(e.path(), test::DataPath("")).string();
    // The schema tree is one entry, indexed in its own README (schemas/README.md).
    if (rel.rfind("schemas/", 0) == 0) rel = "schemas/";
    EXPECT_NE(index.find("`" + rel + "`"), std::string::npos) << "tests/data/README.md does not list " << rel;
  }
  std::istringstream in(index);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("| `", 0) != 0) continue;
    const std::string rel = line.substr(3, line.find('`', 3) - 3);
    EXPECT_TRUE(std::filesystem::exists(test::DataPath(rel))) << "listed but missing: " << rel;
  }
}

}  // namespace
}  // namespace indoorkit
