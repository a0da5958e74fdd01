#!/usr/bin/env bash
# A scanned mesh for the benchmark's acceptance run: the Stanford bunny as npm's `bunny` package ships it
# (a range scan of the Stanford 3D Scanning Repository, reduced to 1 839 vertices and 3 674 triangles),
# written out as an OBJ. It comes from the npm registry, like the Debian package assimp-testmodels that
# gives WusonOBJ: nothing is committed, and the benchmark runs without it when npm is missing.
#
#   bash scripts/scanned_mesh.sh [OUT_DIR]     (default out/scanned; prints the OBJ's path)
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out/scanned}"
mkdir -p "$out"
obj="$out/bunny.obj"
if [ ! -s "$obj" ]; then
  command -v npm >/dev/null && command -v node >/dev/null || { echo "scanned_mesh.sh: needs npm and node" >&2; exit 1; }
  (cd "$out" && npm pack bunny@1.0.1 --silent >/dev/null && tar xzf bunny-1.0.1.tgz)
  # index.js sets exports.positions (x, y, z) and exports.cells (0-based vertex triples).
  node -e '
    const b = require(process.argv[1]);
    const lines = ["# Stanford bunny, from npm bunny@1.0.1"];
    for (const p of b.positions) lines.push("v " + p.join(" "));
    for (const c of b.cells) lines.push("f " + c.map(i => i + 1).join(" "));
    require("fs").writeFileSync(process.argv[2], lines.join("\n") + "\n");
  ' "$(realpath "$out/package/index.js")" "$obj"
fi
echo "$obj"
