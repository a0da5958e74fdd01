#!/usr/bin/python3
"""One known-bug student graded by `rastray grade` (tests/grade/CMakeLists.txt runs one per mistake).

Exports the scene, runs the student's program on it, grades its outputs and checks the verdict:
  --expect BUG   the main cause is BUG, it accounts for at least 95 % of the wrong pixels, exit status 1;
  --expect -     no wrong pixel and no cause at all, exit status 0.
When the student writes a trace, the correct one's must step in lockstep with rastray's loop, test for test, and
`rastray step --left-trace` must part from ours where grade says (and, in lockstep, cover what ours covers).
Prints one row of the table in docs/grading.md. Exit 77 (ctest's skip) when --needs-numpy and numpy is missing.
"""
import argparse
import json
import os
import shlex
import shutil
import subprocess
import sys

REQUIRED_SHARE = 0.95  # the bar: the named bug explains at least 95 % of the student's wrong pixels


def step_json(a, trace, loop, outer):
    s = subprocess.run([a.rastray, "step", a.scene, "--left-trace", trace, "--renderer", loop, "--outer", str(outer),
                        "--json"], capture_output=True, text=True)
    if s.returncode != 0:
        return None, "step --left-trace exited with %d: %s" % (s.returncode, s.stderr.strip())
    return json.loads(s.stdout), None


def step_problems(a, trace, lockstep):
    """`rastray step --left-trace` must part where grade says, and, in lockstep, draw what our loop drew at the
    same position (a third and two thirds of the outer loop): the same number of pixels covered."""
    j, error = step_json(a, trace, lockstep["loop"], 0)
    if error:
        return [error]
    problems = []
    if j["lockstep"]["matched"] != lockstep["matched"] or j["lockstep"]["in_lockstep"] != lockstep["in_lockstep"]:
        problems.append("step --left-trace parts at test %d, grade at test %d" %
                        (j["lockstep"]["matched"] + 1, lockstep["matched"] + 1))
    total = j["ours"]["outer_total"]
    for outer in (total // 3, 2 * total // 3) if lockstep["in_lockstep"] else ():
        k, error = step_json(a, trace, lockstep["loop"], outer)
        if error or k["yours"]["covered"] != k["ours"]["covered"]:
            problems.append(error or "at outer %d your trace covers %d pixels, %s %d" %
                            (outer, k["yours"]["covered"], lockstep["loop"], k["ours"]["covered"]))
    return problems


def main():
    p = argparse.ArgumentParser()
    for a in ("--rastray", "--scene", "--work", "--loop", "--expect", "--student"):
        p.add_argument(a, required=True)
    p.add_argument("--needs-numpy", action="store_true")
    a = p.parse_args()
    if a.needs_numpy:
        try:
            import numpy  # noqa: F401
        except ImportError:
            print("skipped: numpy is not installed for " + sys.executable + " (Debian: python3-numpy)")
            return 77
    shutil.rmtree(a.work, ignore_errors=True)
    export, out, result = (os.path.join(a.work, d) for d in ("export", "out", "result"))
    os.makedirs(out)
    subprocess.run([a.rastray, "export", a.scene, "--out", export], check=True, stdout=subprocess.DEVNULL)
    cmd = [w.replace("{scene}", export).replace("{out}", out) for w in shlex.split(a.student)]
    subprocess.run(cmd, check=True, timeout=60)
    g = subprocess.run([a.rastray, "grade", a.scene, out, "--out", result, "--loop", a.loop], capture_output=True,
                       text=True)
    print(g.stdout.strip())
    if g.returncode not in (0, 1):
        print("grade failed:", g.stderr.strip())
        return 1
    with open(os.path.join(result, "grade.json")) as f:
        j = json.load(f)
    wrong = j["wrong"]
    causes = [c for c in j["causes"] if c["pixels"] > 0]
    main_cause = j["main_cause"] or "-"
    main_pixels = causes[0]["pixels"] if causes else 0
    share = main_pixels / wrong if wrong else 1.0
    false_causes = [c["key"] + " " + str(c["pixels"]) for c in causes if c["key"] != a.expect]
    lockstep = j.get("lockstep")
    steps = "-" if lockstep is None else "all %d" % lockstep["theirs"] if lockstep["in_lockstep"] else \
        "parts at test %d" % (lockstep["matched"] + 1)
    print("| %s | %s | %d | %.1f %% | %s | %d | %s |" % (os.path.basename(a.work), main_cause, wrong, 100 * share,
                                                        ", ".join(false_causes) or "none", j["unexplained"], steps))
    problems = []
    if a.expect == "-":
        if wrong or causes or g.returncode != 0:
            problems.append("the correct student has %d wrong pixels and causes %s" % (wrong, false_causes))
        if lockstep is not None and not lockstep["in_lockstep"]:
            problems.append("the correct student's trace parts from rastray's loop at test %d" %
                            (lockstep["matched"] + 1))
    else:
        if main_cause != a.expect:
            problems.append("main cause %s, expected %s" % (main_cause, a.expect))
        if wrong == 0:
            problems.append("no wrong pixel: the bug does not show in this scene")
        if share < REQUIRED_SHARE:
            problems.append("the main cause explains %.1f %% of the wrong pixels, below %d %%" %
                            (100 * share, 100 * REQUIRED_SHARE))
        if g.returncode != 1:
            problems.append("exit status %d for a failing student, expected 1" % g.returncode)
    if lockstep is not None:
        problems += step_problems(a, os.path.join(out, "trace.jsonl"), lockstep)
    for problem in problems:
        print("FAIL:", problem)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
