#!/usr/bin/python3
"""The mesh importer under mutations of Debian's test models (docs/robustness.md, "The importer sandbox").

    /usr/bin/python3 scripts/mutate_models.py --rastray build/src/cli/rastray --count 10000
    /usr/bin/python3 scripts/mutate_models.py --rastray ... --count 200 --seed 1   # the ctest's short run

Each mutation copies one model (PLY, STL, OFF, glTF 2.0 and 1.0 with their .bin and images, .glb) from
/usr/share/assimp/models (package assimp-testmodels) into a scratch folder, changes it (byte flips,
a truncation, or for glTF JSON one field set to an edge value: 0, -1, 2^31, 2^53, a huge number, a node
that is its own child, a mode, a data: URI, an absolute path...) and runs `rastray check` on it. Counted:
exit statuses, signals of the rastray process, timeouts, and runs whose stderr is not exactly one line
(exit 2) or that print nothing they should. A child (rastray-import) dying is fine: rastray says so in one
line and exits 2 ("failed on it", counted separately). Inputs that broke the rule are kept in --keep.
Exit status 1 when any did.
"""
import argparse
import concurrent.futures
import json
import os
import random
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import time
from pathlib import Path

MODELS = Path("/usr/share/assimp/models")
# Small and mid-sized models of every format rastray reads through Assimp (33 files).
MODEL_FILES = [
    "PLY/cube.ply", "PLY/cube_binary.ply", "PLY/cube_uv.ply", "PLY/float-color.ply", "PLY/issue623.ply",
    "PLY/points.ply", "PLY/Wuson.ply", "STL/triangle.stl", "STL/Spider_binary.stl", "STL/Spider_ascii.stl",
    "STL/sphereWithHole.stl", "STL/triangle_with_two_solids.stl", "OFF/Cube.off", "OFF/Wuson.off",
    "glTF2/BoxTextured-glTF/BoxTextured.gltf", "glTF2/BoxTextured-glTF-Binary/BoxTextured.glb",
    "glTF2/BoxTextured-glTF-Embedded/BoxTextured.gltf", "glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb",
    "glTF2/BoxBadNormals-glTF-Binary/BoxBadNormals.glb", "glTF2/BoxTexcoords-glTF/boxTexcoords.gltf",
    "glTF2/cameras/Cameras.gltf", "glTF2/simple_skin/simple_skin.gltf",
    "glTF2/glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf",
    "glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_05.gltf",
    "glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_12.gltf",
    "glTF2/textureTransform/TextureTransformTest.gltf", "glTF2/IndexOutOfRange/IndexOutOfRange.gltf",
    "glTF2/issue_3269/texcoord_crash.gltf", "glTF2/RecursiveNodes/RecursiveNodes.gltf",
    "glTF/TwoBoxes/TwoBoxes.gltf", "glTF/BoxTextured-glTF/BoxTextured.gltf",
    "glTF/BoxTextured-glTF-Binary/BoxTextured.glb", "glTF/IncorrectVertexArrays/Cube_v1.gltf",
]

EDGE_NUMBERS = [0, 1, 2, -1, 3, 5, 6, 255, 65535, 2**31, 2**32 + 1, 2**53, 10**20, 1e39, 0.5, -2**31]
EDGE_STRINGS = ["", "data:image;base64,AAAA", "data:,", "data:image/png;base64,!!!!", "/etc/passwd", "..",
                "x" * 300, "image/jpeg", "VEC3", "SCALAR", "MAT4", "\u00ff\u0000"]


def flip_bytes(data, rng):
    data = bytearray(data)
    for _ in range(rng.randint(1, 8)):
        if data:
            data[rng.randrange(len(data))] = rng.randrange(256)
    return bytes(data)


def truncate(data, rng):
    return data[: rng.randrange(len(data) + 1)]


def json_paths(value, path=()):
    """Every (path, value) of a JSON document."""
    yield path, value
    if isinstance(value, dict):
        for k, v in value.items():
            yield from json_paths(v, path + (k,))
    elif isinstance(value, list):
        for i, v in enumerate(value):
            yield from json_paths(v, path + (i,))


def edit_json(doc, rng):
    """One field of the document set to an edge value (or a node made its own child)."""
    paths = [p for p, _ in json_paths(doc) if p]
    if not paths:
        return doc
    nodes = doc.get("nodes") if isinstance(doc, dict) else None
    if isinstance(nodes, list) and nodes and rng.random() < 0.1:
        n = rng.randrange(len(nodes))
        if isinstance(nodes[n], dict):
            nodes[n]["children"] = [n]
            return doc
    path = rng.choice(paths)
    parent = doc
    for key in path[:-1]:
        parent = parent[key]
    choice = rng.random()
    if choice < 0.6:
        parent[path[-1]] = rng.choice(EDGE_NUMBERS)
    elif choice < 0.85:
        parent[path[-1]] = rng.choice(EDGE_STRINGS)
    elif choice < 0.93:
        parent[path[-1]] = [] if rng.random() < 0.5 else {}
    elif isinstance(parent, dict):
        del parent[path[-1]]
    return doc


def edit_glb(data, rng):
    """A field of a .glb's JSON chunk edited, and the lengths made to fit again."""
    if len(data) < 20 or data[:4] != b"glTF":
        return flip_bytes(data, rng)
    length = struct.unpack_from("<I", data, 12)[0]
    try:
        doc = json.loads(data[20:20 + length])
    except ValueError:
        return flip_bytes(data, rng)
    text = json.dumps(edit_json(doc, rng)).encode()
    text += b" " * (-len(text) % 4)
    rest = data[20 + length:]
    body = struct.pack("<I", len(text)) + b"JSON" + text + rest
    return data[:8] + struct.pack("<I", 12 + len(body)) + body


def mutate(model, data, rng):
    kind = rng.random()
    if model.endswith(".gltf") and kind < 0.5:
        try:
            return json.dumps(edit_json(json.loads(data), rng)).encode(), "field edit"
        except ValueError:
            pass
    if model.endswith(".glb") and kind < 0.4:
        return edit_glb(data, rng), "field edit"
    if kind < 0.75:
        return flip_bytes(data, rng), "byte flips"
    return truncate(data, rng), "truncation"


def run_one(args, index):
    rng = random.Random(args.seed * 1000003 + index)
    model = MODEL_FILES[index % len(MODEL_FILES)]
    source = MODELS / model
    work = Path(tempfile.mkdtemp(prefix="rastray-mutate-"))
    try:
        for companion in source.parent.iterdir():  # a glTF's .bin and images
            if companion.is_file() and companion.stat().st_size < (4 << 20):
                shutil.copy(companion, work / companion.name)
        data, how = mutate(model, source.read_bytes(), rng)
        target = work / ("m" + source.suffix.lower())
        target.write_bytes(data)
        start = time.monotonic()
        try:
            proc = subprocess.run([args.rastray, "check", str(target)], capture_output=True, timeout=args.timeout,
                                  stdin=subprocess.DEVNULL)
        except subprocess.TimeoutExpired:
            return {"index": index, "model": model, "how": how, "outcome": "timeout", "data": data}
        seconds = time.monotonic() - start
        err = proc.stderr.decode("utf-8", "replace")
        outcome = outcome_of(proc.returncode, err)
        result = {"index": index, "model": model, "how": how, "outcome": outcome, "seconds": seconds,
                  "child_failed": err.split("failed on it: ", 1)[1].strip() if "failed on it: " in err else ""}
        if outcome not in ("exit 0", "exit 1", "exit 2"):
            result["data"] = data
            result["stderr"] = err[-2000:]
        return result
    finally:
        shutil.rmtree(work, ignore_errors=True)


def outcome_of(code, err):
    if code < 0:
        return "signal %s" % signal.Signals(-code).name
    if code == 2 and (err.count("\n") != 1 or not err.endswith("\n") or not err.startswith("rastray: ")):
        return "exit 2 without one line"
    if code in (0, 1) and any(not line.startswith("warning: ") for line in err.splitlines()):
        return "exit %d with an error line" % code  # check exits 1 for a mesh with problems, printed on stdout
    return "exit %d" % code


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--rastray", required=True)
    parser.add_argument("--count", type=int, default=10000)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--timeout", type=float, default=150, help="seconds before a run counts as a timeout")
    parser.add_argument("--keep", default="", help="folder for the inputs that broke the rule")
    args = parser.parse_args()
    if not MODELS.is_dir():
        print("mutate_models: %s missing (apt-get install assimp-testmodels); skipped" % MODELS)
        return 0
    counts, child_failures, slowest, bad = {}, {}, (0.0, ""), []
    start = time.monotonic()
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        for r in pool.map(lambda i: run_one(args, i), range(args.count)):
            counts[r["outcome"]] = counts.get(r["outcome"], 0) + 1
            if r.get("child_failed"):
                why = r["child_failed"].split(" (")[0]
                child_failures[why] = child_failures.get(why, 0) + 1
            if r.get("seconds", 0) > slowest[0]:
                slowest = (r["seconds"], r["model"] + " (" + r["how"] + ")")
            if r["outcome"] not in ("exit 0", "exit 1", "exit 2"):
                bad.append(r)
    elapsed = time.monotonic() - start
    print("mutate_models: %d mutations of %d models in %.0f s (seed %d)" %
          (args.count, len(MODEL_FILES), elapsed, args.seed))
    for outcome in sorted(counts):
        print("  %-28s %d" % (outcome, counts[outcome]))
    print("  of the exits 2, the importer child failed (one line, as it should): %d" % sum(child_failures.values()))
    for why in sorted(child_failures):
        print("    %-40s %d" % (why, child_failures[why]))
    print("  slowest: %.2f s, %s" % slowest)
    for r in bad[:20]:
        print("  BROKE THE RULE: #%d %s (%s): %s %s" % (r["index"], r["model"], r["how"], r["outcome"],
                                                        r.get("stderr", "").strip()[-300:]))
        if args.keep:
            os.makedirs(args.keep, exist_ok=True)
            name = "%d-%s" % (r["index"], Path(r["model"]).name)
            (Path(args.keep) / name).write_bytes(r["data"])
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
