#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer: the `asan` preset
# (CMakePresets.json) configures build-asan/, builds everything and runs every ctest; any sanitizer
# report fails its test (abort_on_error, halt_on_error). The CLI the tests run is the sanitized one.
# ASAN_SKIP (a ctest -E regex) leaves out the slowest tests, which a sanitizer adds little to;
# set ASAN_SKIP='^$' to run them all. Extra arguments go to ctest (e.g. -R BadObj).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset asan >/dev/null
cmake --build --preset asan
skip=${ASAN_SKIP-'^(Stress|StressScenes|InterruptedWrites)\.'}
ctest --preset asan -E "$skip" "$@"
