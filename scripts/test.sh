#!/usr/bin/env bash
# Sets up, builds and runs the default test suite (everything but tests labelled slow).
# Usage: scripts/test.sh [--all]   (--all includes the slow tests)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
jobs=$(nproc 2>/dev/null || echo 2)
# ctest shows a skipped test without its output: say here why realdata_tests will skip.
if [ ! -f ../shared/data/README.md ]; then
  echo "note: ../shared/data not found: realdata_tests will be skipped (the tests on real plans, OSM extracts and scans)"
fi
if [ "${1:-}" = "--all" ]; then
  ctest --test-dir build --output-on-failure -j "$jobs"
else
  ctest --test-dir build --output-on-failure -j "$jobs" -LE slow
fi
