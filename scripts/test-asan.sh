#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer: the `asan` preset
# (CMakePresets.json: -Og, -g1, no benchmarks) configures build-asan/, builds everything the tests
# need and runs every ctest, the Mesa (OSMesa) tests and the viewer under Xvfb included. Any sanitizer
# report fails its test (abort_on_error, halt_on_error); the CLI the tests run is the sanitized one.
# Two test presets: `asan` (every test but the viewer's screenshots, with leak checking; suppressions
# for system libraries in scripts/lsan-suppressions.txt) and `asan-viewer` (the three screenshot tests,
# ASan and UBSan without leak checking: docs/robustness.md says why).
# Extra arguments select tests of the first run (e.g. -R BadObj) and skip the second (run
# `ctest --preset asan-viewer` for it). CI (.ci/run) runs this after scripts/test.sh;
# docs/robustness.md has the times.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
start=$(date +%s)
cmake --preset asan >/dev/null
cmake --build --preset asan
built=$(date +%s)
echo "test-asan: build $((built - start)) s" >&2
status=0
ctest --preset asan "$@" || status=$?
if [ $# -eq 0 ]; then
  ctest --preset asan-viewer || status=$?
fi
echo "test-asan: build $((built - start)) s, tests $(($(date +%s) - built)) s" >&2
exit $status
