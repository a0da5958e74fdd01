#!/usr/bin/env bash
# The whole test suite: set-up, build, then every ctest (unit, agreement, golden, CLI, ...).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --test-dir build -j2 --output-on-failure --timeout 900
