#!/usr/bin/env python3
"""The shadows of a small scene at 50 digits (mpmath): an answer that shares no code with rastray, to check
its shadow referee (src/compare/shadow_truth.h) against (docs/stiff_cases.md, case 26).

At each pixel centre the camera ray meets the scene's quads and tori in 50-digit arithmetic; from that point
the segment to the light is met with every primitive, the point's own torus included (its root at the point
itself is divided out). One character per pixel, one line per image row:
  .  no hit, or the surface faces away from the light (no shadow test)
  L  the light reaches the point          S  something blocks it
  ?  too close to call: a root, an edge or the facing within MARGIN of deciding otherwise
The scene may hold a camera, "quad" meshes (no transform), tori and one light (the subset the stress scenes
torus_self_shadow and far_light use); float fields are rounded to float as rastray's loader rounds them.

Usage: /usr/bin/python3 scripts/exact_shadows.py SCENE.json [--out FILE]   (writes FILE, or prints)
       /usr/bin/python3 scripts/exact_shadows.py SCENE.json --check FILE  (exit 1 if FILE differs)
Needs Debian's python3-mpmath (scripts/setup.sh)."""
import argparse
import json
import struct
import sys

import mpmath as mp

mp.mp.dps = 50
MARGIN = mp.mpf("1e-9")  # world units along a ray, and of a quad's (s, t): the scenes are about 1 across
T_MAX = 1 - mp.mpf("1e-4")  # rastray's shadow rays stop this far along, so the light's own geometry never shadows


def f32(x):
    """x rounded to float, as the loader stores positions and lights."""
    return mp.mpf(struct.unpack("f", struct.pack("f", float(x)))[0])


def vec(v, rounding=mp.mpf):
    return [rounding(c) for c in v]


def add(a, b): return [x + y for x, y in zip(a, b)]
def sub(a, b): return [x - y for x, y in zip(a, b)]
def mul(a, s): return [x * s for x in a]
def dot(a, b): return sum(x * y for x, y in zip(a, b))
def cross(a, b): return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
def unit(a): return mul(a, 1 / mp.sqrt(dot(a, a)))


class Undecided(Exception):
    """The answer is within MARGIN of changing."""


class Quad:
    def __init__(self, m):
        self.corner, self.u, self.v = vec(m["corner"], f32), vec(m["u"]), vec(m["v"])
        # The loader's corners are float: c, c + u, c + u + v, c + v.
        self.u = sub([f32(a + b) for a, b in zip(self.corner, self.u)], self.corner)
        self.v = sub([f32(a + b) for a, b in zip(self.corner, self.v)], self.corner)
        self.n = cross(self.u, self.v)

    def hits(self, o, d, own):
        """The t where o + t d meets the quad; its own plane never (a plane cannot shadow itself)."""
        if own:
            return []
        den = dot(self.n, d)
        if den == 0:
            return []
        t = dot(self.n, sub(self.corner, o)) / den
        w = sub(add(o, mul(d, t)), self.corner)
        # w = s u + r v: solve in the plane by the Gram matrix.
        uu, uv, vv, wu, wv = dot(self.u, self.u), dot(self.u, self.v), dot(self.v, self.v), dot(w, self.u), dot(w, self.v)
        g = uu * vv - uv * uv
        s, r = (vv * wu - uv * wv) / g, (uu * wv - uv * wu) / g
        inside = min(s, 1 - s, r, 1 - r)
        if inside < -MARGIN:
            return []
        if inside < MARGIN:
            raise Undecided("near an edge")
        return [t]

    def normal(self, p):
        return self.n


class Torus:
    def __init__(self, t):
        self.c = vec(t["center"])
        axis = vec(t.get("axis", [0, 1, 0]))
        self.a = unit(axis)
        self.R, self.r = mp.mpf(t["major_radius"]), mp.mpf(t["minor_radius"])

    def quartic(self, o, d):
        """Coefficients (t^4 first) of (|q|^2 + R^2 - r^2)^2 - 4 R^2 (|q|^2 - (q.a)^2), q = o + t d - c."""
        q0 = sub(o, self.c)
        A, B, C = dot(d, d), 2 * dot(q0, d), dot(q0, q0)
        al, be = dot(d, self.a), dot(q0, self.a)
        g = [A, B, C + self.R ** 2 - self.r ** 2]  # t^2, t, 1
        h = [A - al * al, B - 2 * al * be, C - be * be]
        k = 4 * self.R ** 2
        return [g[0] * g[0], 2 * g[0] * g[1], g[1] * g[1] + 2 * g[0] * g[2] - k * h[0],
                2 * g[1] * g[2] - k * h[1], g[2] * g[2] - k * h[2]]

    def hits(self, o, d, own):
        # A line that passes the bounding sphere (radius R + r) by more than the margin meets nothing.
        q0, dd = sub(o, self.c), dot(d, d)
        miss = dot(q0, q0) - dot(q0, d) ** 2 / dd - (self.R + self.r) ** 2
        if not own and miss > MARGIN:
            return []
        c = self.quartic(o, d)
        if own:  # the point itself is a root: divide it out (synthetic division by t)
            c = c[:-1]
        roots = mp.polyroots(c, maxsteps=200, extraprec=60)
        scale = max(1, max(abs(x) for x in roots))
        margin = MARGIN / mp.sqrt(dot(d, d))  # in t
        out = []
        for x in roots:
            if abs(mp.im(x)) <= mp.mpf("1e-30") * scale:
                out.append(mp.re(x))
            elif abs(mp.im(x)) < margin and -margin < mp.re(x):
                raise Undecided("a near-tangent root")  # a grazing ray: two roots about to become real
        return out

    def normal(self, p):
        q = sub(p, self.c)
        g = dot(q, q) + self.R ** 2 - self.r ** 2
        radial = sub(q, mul(self.a, dot(q, self.a)))
        return sub(mul(q, 4 * g), mul(radial, 8 * self.R ** 2))


def load(path):
    s = json.load(open(path))
    prims = [Quad(m) for m in s.get("meshes", []) if m.get("shape") == "quad" and "transform" not in m]
    if len(prims) != len(s.get("meshes", [])):
        sys.exit("exact_shadows: %s: only quad meshes without a transform are read" % path)
    prims += [Torus(t) for t in s.get("tori", [])]
    if len(s["lights"]) != 1 or set(s) - {"name", "camera", "materials", "meshes", "tori", "lights", "ambient"}:
        sys.exit("exact_shadows: %s: expected quads, tori and one light" % path)
    return s["camera"], prims, vec(s["lights"][0]["position"], f32)


def camera_rays(cam):
    eye, target = vec(cam["eye"]), vec(cam["target"])
    forward = unit(sub(target, eye))
    right = unit(cross(forward, vec(cam.get("up", [0, 1, 0]))))
    up = cross(right, forward)
    w, h = cam["width"], cam["height"]
    tan = mp.tan(mp.radians(mp.mpf(cam.get("fovy", 45))) / 2)
    for y in range(h):
        for x in range(w):
            nx, ny = 2 * (mp.mpf(x) + 0.5) / w - 1, 1 - 2 * (mp.mpf(y) + 0.5) / h
            yield x, y, eye, add(forward, add(mul(right, nx * tan * w / h), mul(up, ny * tan)))


def first_hit(prims, o, d):
    best = None
    for i, p in enumerate(prims):
        for t in p.hits(o, d, False):
            if t > 0 and (best is None or t < best[0]):
                if best is not None and abs(t - best[0]) * mp.sqrt(dot(d, d)) < MARGIN:
                    raise Undecided("two surfaces at one depth")
                best = (t, i)
    return best


def pixel(prims, light, o, d):
    hit = first_hit(prims, o, d)
    if hit is None:
        return "."
    t, own = hit
    p = add(o, mul(d, t))
    n = prims[own].normal(p)
    if dot(n, sub(o, p)) < 0:
        n = mul(n, -1)  # toward the viewer, as rastray faces every surface
    to_light = sub(light, p)
    facing = dot(n, to_light) / mp.sqrt(dot(n, n) * dot(to_light, to_light))
    if abs(facing) < MARGIN:
        raise Undecided("the light grazes the surface")
    if facing < 0:
        return "."
    margin = MARGIN / mp.sqrt(dot(to_light, to_light))  # world units, in t
    for i, q in enumerate(prims):
        for s in q.hits(p, to_light, i == own):
            if abs(s) < margin or abs(s - T_MAX) < margin:
                raise Undecided("an occluder at the segment's end")
            if 0 < s < T_MAX:
                return "S"
    return "L"


def table(path):
    cam, prims, light = load(path)
    rows = [[] for _ in range(cam["height"])]
    for x, y, o, d in camera_rays(cam):
        try:
            rows[y].append(pixel(prims, light, o, d))
        except Undecided:
            rows[y].append("?")
    return "".join("".join(r) + "\n" for r in rows)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("scene")
    ap.add_argument("--out")
    ap.add_argument("--check")
    a = ap.parse_args()
    t = table(a.scene)
    if a.check:
        same = open(a.check).read() == t
        print("exact_shadows: %s %s %s" % (a.check, "matches" if same else "DIFFERS from", a.scene))
        sys.exit(0 if same else 1)
    if a.out:
        open(a.out, "w").write(t)
    else:
        sys.stdout.write(t)


if __name__ == "__main__":
    main()
