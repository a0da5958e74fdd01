#!/usr/bin/env bash
# The long fuzz run (docs/robustness.md): builds the `fuzz` preset (clang-14, libFuzzer, ASan and
# UBSan) into build-fuzz/ and runs each target for FUZZ_SECONDS (default 600 = 10 minutes), one after
# another. Usage: scripts/fuzz.sh [target ...]   (default: all eight)
#        scripts/fuzz.sh mutate [COUNT]   the importer sandbox under COUNT (default 10 000) mutations of
#                                         Debian's test models, run by the Release build (build/), 2 at a time
# Corpora grow in build-fuzz/tests/fuzz/corpus/<target>/ (the seeds in tests/fuzz/corpus/ are only
# read); a finding is saved as build-fuzz/tests/fuzz/artifacts/<target>-crash-* (or leak-, oom-,
# timeout-) and the script exits 1. Reproduce one with: build-fuzz/tests/fuzz/<target> <artifact>
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${FUZZ_SECONDS:-600}
if [ "${1:-}" = mutate ]; then
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build build -j2 --target rastray rastray-import
  mkdir -p build/mutate-artifacts
  exec /usr/bin/python3 scripts/mutate_models.py --rastray build/src/cli/rastray --count "${2:-10000}" \
    --seed "${MUTATE_SEED:-1}" --keep build/mutate-artifacts
fi
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_obj fuzz_scene_json fuzz_pfm fuzz_diff_png fuzz_exr fuzz_scene_render fuzz_mesh_formats fuzz_bvh_build fuzz_import_reply)

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz
dir=build-fuzz/tests/fuzz
mkdir -p "$dir/artifacts"
status=0
for t in "${targets[@]}"; do
  mkdir -p "$dir/corpus/$t"
  dict=()
  [ -f "tests/fuzz/dict/$t.dict" ] && dict=(-dict="tests/fuzz/dict/$t.dict")
  log="$dir/$t.log"
  echo "fuzz: $t for $seconds s (log: $log)"
  if "$dir/$t" -max_total_time="$seconds" -timeout=25 -rss_limit_mb=2560 -max_len=65536 -print_final_stats=1 \
      "${dict[@]}" -artifact_prefix="$dir/artifacts/$t-" "$dir/corpus/$t" "tests/fuzz/corpus/$t" >"$log" 2>&1; then
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
    rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log")
    cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1)
    echo "fuzz: $t: no finding, $runs executions ($rate/s), $cov, corpus $(ls "$dir/corpus/$t" | wc -l) inputs"
    # libFuzzer saves an input that took over 10 s as slow-unit-*: not a failure (a loaded machine can
    # do that), but worth a look (one was a 325-byte EXR that took 6 s, docs/robustness.md).
    slow=$(grep -c 'Test unit written to .*slow-unit-' "$log" || true)
    [ "$slow" -eq 0 ] || echo "fuzz: $t: $slow slow input(s) (over 10 s) saved as $dir/artifacts/$t-slow-unit-*" >&2
  else
    status=1
    echo "fuzz: $t: FINDING, see $log and $dir/artifacts/$t-*" >&2
    grep -m3 -E 'ERROR|runtime error|invariant' "$log" >&2 || true
  fi
done
exit $status
