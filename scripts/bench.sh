#!/usr/bin/env bash
# The performance section's numbers: `rastray bench` five times in a row (ROUNDS) on the built-in scene,
# WusonOBJ, a generated 1e6-triangle sphere and a scanned mesh (npm's Stanford bunny, scripts/scanned_mesh.sh)
# at 1024x1024 (ours vs Embree and Mesa llvmpipe, 1 and N threads), the rounds' ranges as one table
# (scripts/bench_ranges.py), the scaling sweep and its plot, the Google Benchmark micro-benchmarks, and the
# peak memory of `rastray compare` on the 1e6-triangle mesh.
#
#   bash scripts/bench.sh [OUT]        (default OUT: out/bench; THREADS=2 RUNS=5 ROUNDS=5 to change the defaults)
#
# Timings on a shared machine are noisy: the script prints the load average before and after; rerun when
# `uptime` shows the machine quiet (load below the core count), or give the timed runs the cores with
# PRIORITY="chrt -f 10" (real-time scheduling, as root: builds beside it wait; the quoted run did this).
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out/bench}"
threads="${THREADS:-2}"
runs="${RUNS:-5}"
rounds="${ROUNDS:-5}"
read -r -a priority <<< "${PRIORITY:-}"
mkdir -p "$out"

bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j2 --target rastray
if cmake --build build -j2 --target rastray_bench_micro >/dev/null 2>&1; then micro=build/bench/rastray_bench_micro; else micro=""; fi

wuson=/usr/share/assimp/models/OBJ/WusonOBJ.obj
scenes=(default)
[ -f "$wuson" ] && scenes+=("$wuson")
scenes+=(sphere:1e6)
if scanned=$(bash scripts/scanned_mesh.sh "$out/scanned"); then scenes+=("$scanned"); fi

echo "load before: $(uptime); priority: ${PRIORITY:-normal}" | tee "$out/load.txt"
runs_json=()
for round in $(seq 1 "$rounds"); do
  extra=()
  mkdir -p "$out/round$round"
  [ "$round" = 1 ] && extra=(--scaling)  # the sweep once: it is minutes, and its plot is one figure
  "${priority[@]}" build/src/cli/rastray bench "${scenes[@]}" --size 1024x1024 --threads "$threads" --runs "$runs" \
    "${extra[@]}" --out "$out/round$round" | tee "$out/round$round/bench.txt"
  runs_json+=("$out/round$round/bench.json")
done
python3 scripts/bench_ranges.py "${runs_json[@]}" | tee "$out/ranges.md"

if [ -n "$micro" ]; then
  "${priority[@]}" "$micro" --benchmark_out="$out/micro.json" --benchmark_out_format=json | tee "$out/micro.txt"
fi

# Peak memory of compare on the generated 1e6-triangle sphere (the same mesh as sphere:1e6), as a scene file.
cat > "$out/sphere_1e6.json" <<'EOF'
{ "meshes": [ { "shape": "uv_sphere", "segments": 1001 } ] }
EOF
"${priority[@]}" /usr/bin/time -v build/src/cli/rastray compare "$out/sphere_1e6.json" --size 1024x1024 --threads "$threads" \
  --out "$out/compare_1e6" > /dev/null 2> "$out/compare_1e6_time.txt"
grep -E "Maximum resident|Elapsed" "$out/compare_1e6_time.txt" | tee "$out/memory.txt"
echo "load after: $(uptime)" | tee -a "$out/load.txt"
echo "wrote $out: round1..$rounds/{bench.txt,bench.json,bench.csv}, ranges.md, round1/scaling.png, micro.txt, memory.txt"
