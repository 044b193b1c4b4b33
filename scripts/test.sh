#!/usr/bin/env bash
# Sets up, builds and runs the default test suite (everything but tests labelled slow).
# Usage: scripts/test.sh [--all]   (--all includes the slow tests)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
jobs=$(nproc 2>/dev/null || echo 2)
if [ "${1:-}" = "--all" ]; then
  ctest --test-dir build --output-on-failure -j "$jobs"
else
  ctest --test-dir build --output-on-failure -j "$jobs" -LE slow
fi
