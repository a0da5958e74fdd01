#!/usr/bin/env python3
"""The layer check: every #include under src/ must point down the layers of docs/architecture.md.

    python3 scripts/check_layers.py            # exit 0: every include goes the right way
    python3 scripts/check_layers.py --self-test  # shows that a wrong-way include is caught

A folder may include its own files, the folders listed for it below, and third-party headers
(<...>). Outside its own folder a renderer is seen only through its public headers.
"""
import re
import sys
from pathlib import Path

COMMON = ["common/util", "common/geometry", "common/image", "common/scene", "common/shading", "common/step"]

# Folder -> the folders it may include (besides itself). Order is the picture, lowest first.
ALLOWED = {
    "common/util": [],
    "common/geometry": [],
    "common/image": ["common/util"],
    "common/scene": ["common/util", "common/geometry", "common/image"],
    "common/shading": ["common/util", "common/geometry", "common/image", "common/scene"],
    "common/step": ["common/util", "common/geometry", "common/image", "common/scene", "common/shading"],
    "raster": COMMON,
    "raytrace": COMMON,
    "glref": COMMON,
    "compare": COMMON,
    "renderers": COMMON + ["raster", "raytrace", "glref", "compare"],
    "viewer": COMMON + ["compare", "renderers", "raster", "raytrace", "glref"],
    "cli": COMMON + ["compare", "renderers", "raster", "raytrace", "glref", "viewer"],
    # rastray-import, the child process the third-party parsers run in: common/ and nothing else.
    "import": COMMON,
}
# What the upper layers may see of a renderer: its public headers, not its internals.
PUBLIC = {
    "raster": {"raster/raster.h", "raster/raster_cursors.h"},
    # The acceleration structures' headers and their slab test: the viewer draws the structures and walks them.
    "raytrace": {"raytrace/raytrace.h", "raytrace/raytrace_cursors.h", "raytrace/bvh.h", "raytrace/box_test.h",
                 "raytrace/accel/accelerator.h", "raytrace/accel/object_bounds.h", "raytrace/accel/uniform_grid.h",
                 "raytrace/accel/kd_tree.h"},
    "glref": {"glref/glref.h"},
    "viewer": {"viewer/viewer.h"},
}
# Headers CMake generates into build/generated/rastray/: anyone may include them.
GENERATED = "rastray/"

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def folder_of(path):
    """The layer a path under src/ belongs to: the longest key of ALLOWED it starts with."""
    best = None
    for layer in ALLOWED:
        if path == layer or path.startswith(layer + "/"):
            if best is None or len(layer) > len(best):
                best = layer
    return best


def violations(files):
    """files: {path under src/: text}. Returns one line per include that runs against the layers."""
    found = []
    for path, text in sorted(files.items()):
        own = folder_of(path)
        if own is None:
            found.append(f"src/{path}: not in any layer (add its folder to scripts/check_layers.py)")
            continue
        for number, line in enumerate(text.splitlines(), 1):
            m = INCLUDE.match(line)
            if not m or m.group(1).startswith(GENERATED):
                continue
            target = m.group(1)
            layer = folder_of(target)
            if layer == own:
                continue
            if layer is None or layer not in ALLOWED[own]:
                found.append(f"src/{path}:{number}: {own}/ may not include \"{target}\" "
                             f"(it may include {', '.join(ALLOWED[own]) or 'nothing above it'})")
            elif layer in PUBLIC and target not in PUBLIC[layer]:
                found.append(f"src/{path}:{number}: \"{target}\" is internal to {layer}/; "
                             f"use its public headers: {', '.join(sorted(PUBLIC[layer]))}")
    return found


def source_files(src):
    return {str(p.relative_to(src)): p.read_text(errors="replace")
            for p in sorted(src.rglob("*")) if p.suffix in (".h", ".cpp")}


def self_test(src):
    """The real tree passes, and the same tree with one wrong-way include added fails on that line."""
    files = source_files(src)
    clean = violations(files)
    files["common/geometry/predicates.h"] += '\n#include "raster/raster.h"\n'
    files["viewer/probe.cpp"] += '\n#include "raster/zbuffer.h"\n'
    broken = violations(files)
    print("real tree:", "passes" if not clean else f"{len(clean)} violations")
    print("with two wrong-way includes added:")
    for line in broken:
        print("  " + line)
    ok = not clean and len(broken) == 2
    return 0 if ok else 1


def main():
    src = Path(__file__).resolve().parent.parent / "src"
    if "--self-test" in sys.argv:
        return self_test(src)
    found = violations(source_files(src))
    for line in found:
        print(line)
    print(f"layer check: {len(found)} include(s) against the layers" if found else "layer check: passes")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
