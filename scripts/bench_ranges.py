#!/usr/bin/env python3
"""Five `rastray bench --out` runs in a row, as one table: for every scene and row, our median time, the
ratio ours / peer and the two-thread speed-up, each as the median of the runs with their range (min-max).

    python3 scripts/bench_ranges.py out/bench/run1/bench.json out/bench/run2/bench.json ...

Also the derived figure the issue asks for on each scene: the shaded raster frame over the raytrace frame.
"""
import json
import statistics
import sys


def spread(values, fmt):
    values = [v for v in values if v is not None]
    if not values:
        return "-"
    mid = statistics.median(values)
    if len(values) == 1:
        return fmt(mid)
    return f"{fmt(mid)} ({fmt(min(values))}-{fmt(max(values))})"


def ms(seconds):
    return f"{seconds * 1e3:.3g} ms" if seconds >= 1e-3 else f"{seconds * 1e6:.3g} us"


def ratio(x):
    return f"{x:.2f}"


def peer_speedup(row):
    """The peer's one-thread time over its N-thread time, where the row has both."""
    one, many = row.get("peer_1thread"), row.get("peer")
    if not one or not many or not many.get("median_s"):
        return None
    return one["median_s"] / many["median_s"]


def main(paths):
    runs = [json.load(open(p)) for p in paths]
    scenes = {}  # scene name -> loop -> list of rows, one per run
    order = []
    for run in runs:
        for scene in run["scenes"]:
            name = scene["scene"]
            if name not in scenes:
                scenes[name] = {}
                order.append(name)
            for row in scene["rows"]:
                scenes[name].setdefault(row["loop"], []).append(row)
    print(f"{len(runs)} runs, {runs[0]['threads']} threads; median of the runs' medians (min-max over runs)\n")
    for name in order:
        loops = scenes[name]
        print(f"### {name}\n")
        print("| loop | ours | peer | ours / peer | speed-up, 1 -> N threads | peer's speed-up |")
        print("|---|---|---|---|---|---|")
        for loop, rows in loops.items():
            first = rows[0]
            peer = first.get("peer") or {}
            print(f"| {first['label']} | {spread([r['ours']['median_s'] for r in rows], ms)} "
                  f"| {peer.get('name', '')} {spread([(r.get('peer') or {}).get('median_s') for r in rows], ms)} "
                  f"| {spread([r.get('ratio') for r in rows], ratio)} | {spread([r.get('speedup') for r in rows], ratio)} "
                  f"| {spread([peer_speedup(r) for r in rows], ratio)} |")
        if "raster" in loops and "raytrace" in loops:
            frame = [a["ours"]["median_s"] / b["ours"]["median_s"] for a, b in zip(loops["raster"], loops["raytrace"])]
            print(f"| raster frame / raytrace frame | | | {spread(frame, ratio)} | | |")
        print()


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
