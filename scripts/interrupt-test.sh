#!/usr/bin/env bash
# The long interrupt-and-full-disk run: every command that writes, RUNS interrupted runs each (SIGINT,
# SIGTERM and SIGKILL in turn, at random moments, half of them in the last 40 % of the run where the
# files are written), then the full-disk cases on a tiny tmpfs (root only; skipped otherwise).
# Prints, per command: runs, how many ended by the signal, old / new / mixed sets, and leftovers.
#   scripts/interrupt-test.sh                 # 100 runs per command
#   RUNS=300 scripts/interrupt-test.sh        # more
#   RASTRAY_INTERRUPT_SEED=123 scripts/interrupt-test.sh   # repeat one run's moments
#   RASTRAY_INTERRUPT_ONLY=compare,bench scripts/interrupt-test.sh   # only these commands
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}
cmake --build "$BUILD" -j2 --target rastray rastray_tests_cli >/dev/null
RASTRAY_INTERRUPT_RUNS=${RUNS:-100} "$BUILD/tests/rastray_tests_cli" --gtest_filter='InterruptAndFullDisk.*'
