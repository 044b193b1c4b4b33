// Main of the real-data tests: when ../shared/data is absent (a user's machine) the binary
// exits 77, which ctest shows as "Skipped" with this reason, instead of passing silently.
#include <gtest/gtest.h>

#include <cstdio>

#include "../test_util.h"

int main(int argc, char** argv) {
  if (!indoorkit::test::HaveShared()) {
    std::printf("SKIPPED: %s not found: the tests on real plans, OSM extracts and scans did not run\n",
                indoorkit::test::SharedPath("data").c_str());
    return 77;
  }
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
