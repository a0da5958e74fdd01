#!/usr/bin/env bash
# Every output of every command on every asset and stress scene, hashed into one manifest, so a
# change that should not change behaviour (a refactor) can be checked byte for byte:
#
#   bash scripts/output-identity.sh build/src/cli/rastray before.txt   # on the old commit
#   bash scripts/output-identity.sh build/src/cli/rastray after.txt    # on the new one
#   diff before.txt after.txt                                          # empty: nothing changed
#
# Times are the one thing allowed to differ: JSON fields whose names say they are times
# ("seconds", "_ms", "time") are dropped before hashing, and so is the accuracy plot (its x axis
# is run time). Small frames keep the whole run to a few minutes on two cores.
set -uo pipefail
bin=$(realpath "$1")
manifest=$2
root=${RASTRAY_ROOT:-$(cd "$(dirname "$0")/.." && pwd)}  # the source tree (its assets)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
size=96x72

# Drops time fields from a JSON document (or JSON lines) so the rest can be hashed; the run's
# temporary folder becomes @WORK.
strip_times() {
  WORK="$work" python3 -c '
import json, os, sys
def is_time(k):
    return k.endswith("_s") or any(t in k for t in ("second", "_ms", "time", "elapsed", "per_s"))
def clean(v):
    if isinstance(v, dict):
        return {k: clean(x) for k, x in v.items() if not is_time(k)}
    if isinstance(v, list):
        return [clean(x) for x in v if not (isinstance(x, str) and x.startswith("time:"))]
    return v
text = sys.stdin.read().replace(os.environ["WORK"], "@WORK")
try:
    print(json.dumps(clean(json.loads(text)), sort_keys=True))
except ValueError:
    for line in text.splitlines():
        try:
            print(json.dumps(clean(json.loads(line)), sort_keys=True))
        except ValueError:
            print(line)
'
}

# One line per output file: the run's name, the file, its hash.
record() {
  local name=$1 dir=$2 status=$3
  echo "$name exit $status" >>"$manifest"
  find "$dir" -type f | sort | while read -r f; do
    local rel=${f#"$dir"/}
    case "$f" in
      *.json) h=$(strip_times <"$f" | sha256sum | cut -c1-16) ;;
      *.csv) h=$(python3 -c '
import csv, sys
rows = list(csv.reader(sys.stdin))
keep = [i for i, k in enumerate(rows[0]) if not (k.endswith("_s") or "time" in k)] if rows else []
for r in rows:
    print(",".join(r[i] for i in keep if i < len(r)))' <"$f" | sha256sum | cut -c1-16) ;;
      *accuracy*.png | *error_vs_time*) continue ;;
      *) h=$(sha256sum <"$f" | cut -c1-16) ;;
    esac
    echo "$name $rel $h" >>"$manifest"
  done
}

# Console text without the lines that carry a time, the run's folder shown as @WORK.
keep_untimed() {
  grep -viE '[0-9] ?(s|ms)\b|second|time' | sed "s|$work|@WORK|g"
}

run() {  # run NAME -- rastray arguments (with @OUT for the run's folder)
  local name=$1
  shift 2
  local out="$work/$name"
  mkdir -p "$out"
  local args=("${@//@OUT/$out}")
  "$bin" "${args[@]}" >"$out/stdout.txt" 2>"$out/stderr.txt"
  local status=$?
  # stdout JSON loses its times; plain text keeps only lines without a time in them.
  if head -c1 "$out/stdout.txt" | grep -q '[{[]'; then
    strip_times <"$out/stdout.txt" >"$out/stdout.json" && rm "$out/stdout.txt"
  elif [ "$name" = accuracy ]; then
    rm "$out/stdout.txt"  # a table whose second column is run time; its numbers are in accuracy.csv
  else
    keep_untimed <"$out/stdout.txt" >"$out/stdout.kept"; rm "$out/stdout.txt"
  fi
  keep_untimed <"$out/stderr.txt" >"$out/stderr.kept"; rm "$out/stderr.txt"
  record "$name" "$out" "$status"
}

: >"$manifest"
scenes=("$root"/assets/scenes/*.json "$root"/assets/scenes/stress/* "$root"/assets/meshes/cube.obj)
for m in /usr/share/assimp/models/OBJ/WusonOBJ.obj /usr/share/assimp/models/OBJ/concave_polygon.obj; do
  [ -f "$m" ] && scenes+=("$m")
done
renderers=(raster raster-naive raytrace raytrace-naive)
for s in "${scenes[@]}"; do
  n=$(basename "$s"); n=${n%.*}
  run "compare-$n" -- compare "$s" --size $size --out @OUT/o --json
  run "compare-naive-$n" -- compare "$s" --left raster-naive --right raytrace-naive --size $size --out @OUT/o
  for r in "${renderers[@]}"; do
    run "render-$r-$n" -- render "$s" --renderer "$r" --size $size --out @OUT/i.png --depth @OUT/d.pfm --json
  done
  run "check-$n" -- check "$s" --size $size --json
  run "step-raster-$n" -- step "$s" --renderer raster-naive --size 32x24 --outer 3 --inner 40 --out @OUT/s.png --trace @OUT/t.jsonl --json
  run "step-ray-$n" -- step "$s" --renderer raytrace-naive --size 32x24 --outer 50 --out @OUT/s.png --json
done
# The variants, each on the default scene (one compare per option value).
d="$root"/assets/scenes/default.json
for v in "--ray-triangle moller" "--ray-triangle planar" "--precision float" "--edge-functions float" \
         "--edge-functions fixed4" "--edge-functions fixed8" "--no-top-left" "--affine" \
         "--depth-format float" "--depth-format reversed" "--depth-format int24" "--spp 4" \
         "--texture-filter nearest" "--shadow-epsilon 0" "--shadow-bias 0" "--sphere-segments 6"; do
  # shellcheck disable=SC2086
  run "variant-${v// /_}" -- compare "$d" --size $size --out @OUT/o $v
done
run "three-way" -- compare "$d" --size $size --three-way --out @OUT/o
run "step-gif" -- step "$d" --renderer raster --size 48x36 --gif @OUT/a.gif --every 2
run "step-lockstep" -- step "$d" --left raster-naive --right raytrace-naive --size 32x24 --outer 20 --out @OUT/l.png
run "accuracy" -- accuracy "$d" --size 64x48 --out @OUT/a --json
# diff on the compare outputs of the default scene.
a="$work/compare-default/o"
run "diff-same" -- diff "$a/left.png" "$a/left.png" --json
run "diff-lr" -- diff "$a/left.png" "$a/right.png" --depth-a "$a/left_depth.pfm" --depth-b "$a/right_depth.pfm" --out @OUT/d.png --json
echo "$(wc -l <"$manifest") lines in $manifest"
