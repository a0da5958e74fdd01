#!/usr/bin/env bash
# The performance section's numbers, from one run: `rastray bench` on WusonOBJ and a generated 1e6-triangle
# sphere at 1024x1024 (ours vs Embree and Mesa llvmpipe, 1 and N threads), the scaling sweep and its plot,
# the Google Benchmark micro-benchmarks, and the peak memory of `rastray compare` on the 1e6-triangle mesh.
#
#   bash scripts/bench.sh [OUT]        (default OUT: out/bench; THREADS=2 RUNS=5 to change the defaults)
#
# Timings on a shared machine are noisy: the script prints the load average before and after; rerun when
# `uptime` shows the machine quiet (load below the core count), or give the timed runs the cores with
# PRIORITY="chrt -f 10" (real-time scheduling, as root: builds beside it wait; the quoted run did this).
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out/bench}"
threads="${THREADS:-2}"
runs="${RUNS:-5}"
read -r -a priority <<< "${PRIORITY:-}"
mkdir -p "$out"

bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j2 --target rastray
if cmake --build build -j2 --target rastray_bench_micro >/dev/null 2>&1; then micro=build/bench/rastray_bench_micro; else micro=""; fi

wuson=/usr/share/assimp/models/OBJ/WusonOBJ.obj
scenes=(sphere:1e6)
[ -f "$wuson" ] && scenes=("$wuson" "${scenes[@]}")

echo "load before: $(uptime); priority: ${PRIORITY:-normal}" | tee "$out/load.txt"
"${priority[@]}" build/src/cli/rastray bench "${scenes[@]}" --size 1024x1024 --threads "$threads" --runs "$runs" --scaling --out "$out" \
  | tee "$out/bench.txt"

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
echo "wrote $out: bench.txt, bench.json, bench.csv, scaling.png, scaling.csv, micro.txt, memory.txt"
