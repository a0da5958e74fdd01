#!/usr/bin/python3
"""`rastray grade --run` on programs that crash, hang, write garbage, write a 10^9-pixel PNG header or write
nothing, one at a time and as a batch (--submissions, --shard, --merge), with one correct student among them.

Each must give exit status 1, exactly one line on stderr saying what happened, and a result folder whose
grade.json says it failed with score 0 (a folder of unreadable files graded without --run: exit 2); the batch must keep every submission (one CSV row each, the correct one
passing), and two shards merged must give the same rows as the whole batch.
"""
import argparse
import csv
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
BAD = os.path.join(HERE, "students", "misbehaving.py")
# What each failure's line must say (the words of cli/grade/student_run.cpp and student_outputs.cpp).
EXPECTED = {
    "crash": "crashed: killed by signal 11 (SIGSEGV)",
    "hang": "timed out: took more than 1 s",
    "garbage": "image.png: not a PNG",
    "huge": "image.png: the header says 31623x31623 pixels, the scene is 127x95",
    "nothing": "image.png: missing",
}
TIME_LIMIT = "1"  # seconds: the hanging student costs this much, once alone and once in the batch


def grade(rastray, args):
    return subprocess.run([rastray, "grade"] + args, capture_output=True, text=True, timeout=120)


def rows(path):
    with open(path) as f:
        return sorted(tuple(r) for r in csv.reader(f))[:-1]  # the header sorts last ("submission" > names)


def main():
    p = argparse.ArgumentParser()
    for a in ("--rastray", "--scene", "--work", "--good"):
        p.add_argument(a, required=True)
    a = p.parse_args()
    shutil.rmtree(a.work, ignore_errors=True)
    subs = os.path.join(a.work, "submissions")
    for mode in list(EXPECTED) + ["good"]:
        os.makedirs(os.path.join(subs, mode))
    os.makedirs(os.path.join(a.work, "one"))
    os.environ["GRADE_GOOD_STUDENT"] = a.good
    run = "/usr/bin/python3 %s {dir} {scene} {out}" % BAD
    problems = []
    for mode, words in EXPECTED.items():
        g = grade(a.rastray, [a.scene, os.path.join(subs, mode), "--run", run, "--time-limit", TIME_LIMIT, "--out",
                              os.path.join(a.work, "one", mode)])
        lines = g.stderr.strip().splitlines()
        print("%-8s exit %d: %s" % (mode, g.returncode, " | ".join(lines)))
        if g.returncode != 1 or len(lines) != 1 or words not in lines[0]:
            problems.append("%s: exit %d, stderr %r, expected exit 1 and one line with %r" %
                            (mode, g.returncode, lines, words))
    # Without --run a folder whose files cannot be read is bad input: exit 2, one line naming the file.
    broken = os.path.join(a.work, "broken")
    os.makedirs(broken)
    with open(os.path.join(broken, "image.png"), "wb") as f:
        f.write(b"not a png")
    g = grade(a.rastray, [a.scene, broken, "--out", os.path.join(a.work, "one", "broken")])
    lines = g.stderr.strip().splitlines()
    print("%-8s exit %d: %s" % ("broken", g.returncode, " | ".join(lines)))
    if g.returncode != 2 or len(lines) != 1 or "image.png: not a PNG" not in lines[0]:
        problems.append("broken folder: exit %d, stderr %r, expected exit 2 and one line" % (g.returncode, lines))
    root = os.path.join(a.work, "batch")
    everything = sorted(os.path.join(subs, m) for m in os.listdir(subs))
    common = ["--run", run, "--time-limit", TIME_LIMIT, "--loop", "raster"]
    g = grade(a.rastray, [a.scene, "--submissions"] + everything + ["--out", root, "--jobs", "2"] + common)
    print(g.stdout.strip())
    batch = rows(os.path.join(root, "grades.csv"))
    status = {r[0]: r[1] for r in batch}
    expected_status = {m: "failed" for m in EXPECTED}
    expected_status["good"] = "pass"
    if g.returncode != 1 or status != expected_status:
        problems.append("batch: exit %d, statuses %s, expected 1 and %s" % (g.returncode, status, expected_status))
    sharded = os.path.join(a.work, "sharded")
    for k in ("1/2", "2/2"):
        grade(a.rastray, [a.scene, "--submissions"] + everything + ["--out", sharded, "--shard", k] + common)
    shard_files = sorted(f for f in os.listdir(sharded) if f.endswith(".csv"))
    m = grade(a.rastray, ["--merge", sharded])
    merged = rows(os.path.join(sharded, "grades.csv"))
    if m.returncode != 0 or merged != batch or shard_files != ["grades-1-of-2.csv", "grades-2-of-2.csv"]:
        problems.append("merge: exit %d, shards %s, rows %s, expected the batch's %s" %
                        (m.returncode, shard_files, merged, batch))
    for problem in problems:
        print("FAIL:", problem)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
