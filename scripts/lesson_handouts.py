#!/usr/bin/python3
"""Every lesson's handout, written and opened in a browser (docs/lessons.md, "Handouts").

For each lesson `rastray lessons --json` lists, runs `rastray lesson NAME --out OUT/NAME`, then opens every
handout at once in headless Chromium (Debian's `chromium`) from one page of iframes and checks, from the
browser's own DOM, that each handout shows as many images as its numbers.json lists panels and that every
image loaded (decoded, with a width). Exit 1 with one line per problem.

--table prints the wait table (lesson, step, what it shows, seconds to render and judge both sides) as
Markdown, the slowest step named; --screenshot FILE saves Chromium's picture of one handout.
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys

# The check page: the handouts in iframes (file:// pages may read each other only with
# --allow-file-access-from-files), each image's load state written into the DOM that --dump-dom prints.
CHECK_PAGE = """<!DOCTYPE html><html><body>
%s
<script>
window.onload = () => {
  const out = [];
  for (const f of document.querySelectorAll('iframe')) {
    const d = f.contentDocument;
    if (!d) { out.push({lesson: f.dataset.lesson, error: 'no document'}); continue; }
    const images = [...d.images];
    out.push({lesson: f.dataset.lesson, images: images.length, title: d.title,
              broken: images.filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.getAttribute('src'))});
  }
  const p = document.createElement('pre');
  p.id = 'result';
  p.textContent = JSON.stringify(out);
  document.body.appendChild(p);
};
</script></body></html>
"""

CHROMIUM = ["chromium", "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars", "--mute-audio"]


def run(cmd, **kw):
    return subprocess.run(cmd, capture_output=True, text=True, **kw)


def write_handouts(rastray, out, names, threads):
    lessons = json.loads(run([rastray, "lessons", "--json"], check=True).stdout)
    if names:
        lessons = [l for l in lessons if l["name"] in names]
    results = []
    for l in lessons:
        folder = os.path.join(out, l["name"])
        r = run([rastray, "lesson", l["name"], "--out", folder, "--threads", str(threads)])
        if r.returncode != 0:
            sys.exit("lesson %s: rastray lesson failed (exit %d): %s" % (l["name"], r.returncode, r.stderr.strip()))
        with open(os.path.join(folder, "numbers.json")) as f:
            results.append((l, json.load(f)))
    return results


def check_in_chromium(out, results):
    frames = "\n".join('<iframe data-lesson="%s" src="%s/index.html"></iframe>' % (l["name"], l["name"])
                       for l, _ in results)
    page = os.path.join(out, "check.html")
    with open(page, "w") as f:
        f.write(CHECK_PAGE % frames)
    r = run(CHROMIUM + ["--allow-file-access-from-files", "--dump-dom", "--virtual-time-budget=20000",
                        "file://" + os.path.abspath(page)], timeout=300)
    found = re.search(r'<pre id="result">(.*?)</pre>', r.stdout, re.S)
    if not found:
        return ["chromium printed no result (exit %d): %s" % (r.returncode, r.stderr.strip()[-300:])]
    seen = {x["lesson"]: x for x in json.loads(found.group(1).replace("&quot;", '"').replace("&amp;", "&"))}
    problems = []
    for l, numbers in results:
        x = seen.get(l["name"])
        panels = sum(len(s["panels"]) for s in numbers["steps"])
        if x is None or "error" in x:
            problems.append("lesson %s: the handout did not open (%s)" % (l["name"], x and x["error"]))
        elif x["images"] != panels or x["broken"]:
            problems.append("lesson %s: %d images of %d panels, not loaded: %s" %
                            (l["name"], x["images"], panels, ", ".join(x["broken"]) or "none"))
    return problems


def what(step):
    """The step in a few words: the two sides (with their own settings) or the lab page."""
    if step["tab"] != "compare":
        return step["facts"][0].split(":")[0] + ":" + step["facts"][0].split(":")[1]
    loops = [f for f in step["facts"] if f.startswith("left: ")]
    return loops[0] if loops else "compare"


def print_table(results):
    rows, slowest = [], None
    for l, numbers in results:
        for s in numbers["steps"]:
            rows.append("| %s | %d | %s | %.2f |" % (l["name"], s["step"], what(s), s["seconds"]))
            if slowest is None or s["seconds"] > slowest[2]:
                slowest = (l["name"], s["step"], s["seconds"])
    print("| lesson | step | both sides | seconds |\n|---|---|---|---|")
    print("\n".join(rows))
    print("\nslowest: %s step %d, %.2f s" % slowest)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--rastray", required=True)
    p.add_argument("--out", required=True, help="a folder for the handouts (made if missing)")
    p.add_argument("--lessons", default="", help="comma-separated names (default: every lesson)")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--table", action="store_true", help="print the wait table")
    p.add_argument("--screenshot", help="save a picture of the first lesson's handout to this PNG")
    p.add_argument("--no-browser", action="store_true", help="write the handouts only")
    a = p.parse_args()
    if not a.no_browser and shutil.which("chromium") is None:
        sys.exit("lesson_handouts.py: chromium is not installed (Debian package chromium; scripts/setup.sh)")
    os.makedirs(a.out, exist_ok=True)
    results = write_handouts(a.rastray, a.out, [n for n in a.lessons.split(",") if n], a.threads)
    if not results:
        sys.exit("no lessons")
    if a.table:
        print_table(results)
    problems = [] if a.no_browser else check_in_chromium(a.out, results)
    if a.screenshot:
        first = os.path.abspath(os.path.join(a.out, results[0][0]["name"], "index.html"))
        run(CHROMIUM + ["--window-size=1280,1600", "--screenshot=" + os.path.abspath(a.screenshot),
                        "file://" + first], timeout=120)
        if not os.path.exists(a.screenshot):
            problems.append("no screenshot written to " + a.screenshot)
    for line in problems:
        print(line, file=sys.stderr)
    if not problems and not a.no_browser:
        print("%d handouts, %d images, every one loaded in chromium" %
              (len(results), sum(len(s["panels"]) for _, n in results for s in n["steps"])))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
