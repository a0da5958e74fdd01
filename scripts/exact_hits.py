#!/usr/bin/env python3
"""The exact first hit of a ray on a torus, a cylinder or a capsule: the oracle that the referee's test
(tests/stress/exact_oracle_test.cpp) holds the referee's depths and shadow verdicts to.

    /usr/bin/python3 scripts/exact_hits.py QUERIES ANSWERS

Every number arrives as a C99 hex float (printf's %a), so the doubles the C++ side used are taken exactly. The
surface's equation along the ray is then a polynomial in t with exact rational coefficients (Python's
Fraction). A Sturm sequence counts its real roots in (tmin, tmax) exactly (Sturm, 1829), bisection isolates
the first one, mpmath (50 digits) refines it, and exact evaluation at the two half-ulp points around the
double nearest it certifies that double: the answer is the correctly rounded t, not an estimate.

A query line:  SHAPE PARAMS RAY tmin tmax
    torus     cx cy cz  ax ay az  R r           (the axis need not be unit: its direction is used)
    cylinder  p0x p0y p0z  p1x p1y p1z  radius caps(0/1)
    capsule   p0x p0y p0z  p1x p1y p1z  radius
    RAY:      ray ox oy oz dx dy dz             the points o + t d
              segment px py pz lx ly lz         o = p, d = l - p exactly (a shadow ray to the light at l)
An answer line: `miss`, or `hit T DECIMAL`: T the correctly rounded first t in hex, DECIMAL it to 40 digits.
"""
import math
import sys
from fractions import Fraction

import mpmath

mpmath.mp.dps = 50

# ---- polynomials: lists of Fractions, lowest power first ----


def trim(p):
    while len(p) > 1 and p[-1] == 0:
        p = p[:-1]
    return p


def add(p, q):
    n = max(len(p), len(q))
    return trim([(p[i] if i < len(p) else 0) + (q[i] if i < len(q) else 0) for i in range(n)])


def scale(p, k):
    return trim([k * c for c in p])


def mul(p, q):
    out = [Fraction(0)] * (len(p) + len(q) - 1)
    for i, a in enumerate(p):
        for j, b in enumerate(q):
            out[i + j] += a * b
    return trim(out)


def evaluate(p, x):
    y = Fraction(0)
    for c in reversed(p):
        y = y * x + c
    return y


def derivative(p):
    return trim([i * p[i] for i in range(1, len(p))]) if len(p) > 1 else [Fraction(0)]


def remainder(a, b):
    a = list(a)
    while len(a) >= len(b) and any(a):
        f = a[-1] / b[-1]
        shift = len(a) - len(b)
        for i, c in enumerate(b):
            a[i + shift] -= f * c
        a = trim(a[:-1]) if len(a) > 1 else [Fraction(0)]
    return trim(a)


def is_zero(p):
    return all(c == 0 for c in p)


def gcd(a, b):
    while not is_zero(b):
        a, b = b, remainder(a, b)
    return a


def quotient(a, b):
    """a / b for b dividing a exactly."""
    a, q = list(a), [Fraction(0)] * max(1, len(a) - len(b) + 1)
    while len(a) >= len(b) and any(a):
        f = a[-1] / b[-1]
        shift = len(a) - len(b)
        q[shift] = f
        for i, c in enumerate(b):
            a[i + shift] -= f * c
        a = a[:-1]
    return trim(q)


def sign(x):
    return (x > 0) - (x < 0)


# ---- the real roots of a polynomial in an interval, exactly counted ----


class Roots:
    def __init__(self, p):
        p = trim(p)
        g = gcd(p, derivative(p))
        self.p = quotient(p, g) if len(g) > 1 else p  # square-free: every root simple, a sign change
        self.seq = [self.p, derivative(self.p)]
        while len(self.seq[-1]) > 1:
            r = remainder(self.seq[-2], self.seq[-1])
            if is_zero(r):
                break
            self.seq.append(scale(r, -1))

    def changes(self, x):
        signs = [sign(evaluate(q, x)) for q in self.seq]
        signs = [s for s in signs if s != 0]
        return sum(1 for a, b in zip(signs, signs[1:]) if a != b)

    def bound(self):
        """Every real root lies within this of 0 (Cauchy)."""
        return 1 + max(abs(c / self.p[-1]) for c in self.p[:-1]) if len(self.p) > 1 else Fraction(1)

    def first_in(self, lo, hi):
        """The smallest root in the open (lo, hi) as (a, b, exact): a < root < b with a sign change of p, or
        exact the root itself; None when there is none."""
        if len(self.p) < 2:
            return None
        at = lambda x: evaluate(self.p, x)
        n = self.changes(lo) - self.changes(hi) - (at(hi) == 0)  # Sturm counts (lo, hi]
        if n <= 0:
            return None
        while True:
            pa, pb = at(lo), at(hi)
            inside = self.changes(lo) - self.changes(hi) - (pb == 0)
            if inside == 1 and pa != 0 and pb != 0 and sign(pa) != sign(pb):
                return (lo, hi, None)
            m = (lo + hi) / 2
            left = self.changes(lo) - self.changes(m)  # roots in (lo, m]
            if left > 0:
                if at(m) == 0 and left == 1:
                    return (m, m, m)
                hi = m
            else:
                lo = m


def to_mp(x):
    return mpmath.mpf(x.numerator) / x.denominator


def refine(p, a, b):
    """The root of p in (a, b), where p changes sign, by bisection-guarded Newton in mpmath."""
    c = [to_mp(k) for k in p]
    f = lambda x: mpmath.polyval(c[::-1], x)
    df = lambda x: mpmath.polyval([i * c[i] for i in range(len(c) - 1, 0, -1)], x)
    lo, hi = to_mp(a), to_mp(b)
    flo = f(lo)
    x = (lo + hi) / 2
    for _ in range(400):
        fx = f(x)
        if fx == 0:
            return x
        if (fx < 0) == (flo < 0):
            lo, flo = x, fx
        else:
            hi = x
        d = df(x)
        nx = x - fx / d if d != 0 else lo - 1
        if not (lo < nx < hi):
            nx = (lo + hi) / 2
        if abs(hi - lo) <= abs(x) * mpmath.mpf(10) ** -45 or nx == x:
            return nx
        x = nx
    return x


def next_double(x, up):
    return math.nextafter(x, math.inf if up else -math.inf)


def certified_double(p, a, b, x):
    """The double nearest the root of p in (a, b) (approximately x), proved by exact signs at half-ulp points."""
    t = float(x)
    pa = sign(evaluate(p, a))
    for _ in range(64):
        lo = max(a, (Fraction(next_double(t, False)) + Fraction(t)) / 2)
        hi = min(b, (Fraction(t) + Fraction(next_double(t, True))) / 2)
        slo, shi = sign(evaluate(p, lo)) if lo > a else pa, sign(evaluate(p, hi))
        if slo == 0 or shi == 0 or slo != shi:
            return t  # the root lies within half an ulp of t (on a half-ulp point: a tie, either is nearest)
        t = next_double(t, slo == pa)  # both on the root's left (a's sign): move right; else left
    raise RuntimeError("exact_hits: the refinement did not converge")


# ---- the shapes: their polynomials along the ray and the conditions on the part a root belongs to ----


def vec(xs):
    return [Fraction(v) for v in xs]


def dot(u, v):
    return sum(a * b for a, b in zip(u, v))


def sub(u, v):
    return [a - b for a, b in zip(u, v)]


def line_poly(o, d, a):
    """(o + t d) . a as a polynomial in t."""
    return [dot(o, a), dot(d, a)]


def norm2_poly(o, d):
    """|o + t d|^2."""
    return [dot(o, o), 2 * dot(o, d), dot(d, d)]


def perp2_poly(o, d, a):
    """The squared distance of o + t d from the line through 0 along a: |q|^2 - (q.a)^2 / (a.a)."""
    s = line_poly(o, d, a)
    return add(norm2_poly(o, d), scale(mul(s, s), Fraction(-1) / dot(a, a)))


def torus_parts(args, o, d):
    c, a, R, r = vec(args[0:3]), vec(args[3:6]), Fraction(args[6]), Fraction(args[7])
    q = sub(o, c)
    g = add(norm2_poly(q, d), [R * R - r * r])
    # (|q|^2 + R^2 - r^2)^2 - 4 R^2 (distance from the axis)^2: the torus's quartic
    return [(add(mul(g, g), scale(perp2_poly(q, d, a), -4 * R * R)), lambda t: True)]


def tube_parts(p0, p1, radius, o, d):
    a, q = sub(p1, p0), sub(o, p0)
    h2 = dot(a, a)
    along = line_poly(q, d, a)  # s |a| where s is the height along the axis
    side = add(perp2_poly(q, d, a), [-radius * radius])
    return a, q, along, h2, [(side, lambda t: 0 <= along[0] + along[1] * t <= h2)]


def cylinder_parts(args, o, d):
    p0, p1, radius, caps = vec(args[0:3]), vec(args[3:6]), Fraction(args[6]), args[7] != 0
    a, q, along, h2, parts = tube_parts(p0, p1, radius, o, d)
    if caps and along[1] != 0:
        for height in (Fraction(0), h2):  # the planes q.a = 0 and q.a = |a|^2, linear in t
            inside = lambda t: evaluate(perp2_poly(q, d, a), t) <= radius * radius
            parts.append(([along[0] - height, along[1]], inside))
    return parts


def capsule_parts(args, o, d):
    p0, p1, radius = vec(args[0:3]), vec(args[3:6]), Fraction(args[6])
    a, q, along, h2, parts = tube_parts(p0, p1, radius, o, d)
    if h2 == 0:
        parts = []
    for end, beyond in ((p0, lambda s: s <= 0), (p1, lambda s: s >= 0)):
        e = sub(o, end)
        ball = add(norm2_poly(e, d), [-radius * radius])
        s = line_poly(e, d, a)
        parts.append((ball, lambda t, s=s, beyond=beyond: beyond(s[0] + s[1] * t)))
    return parts


SHAPES = {"torus": (8, torus_parts), "cylinder": (8, cylinder_parts), "capsule": (7, capsule_parts)}


def first_hit(parts, tmin, tmax):
    """The smallest root in (tmin, tmax) of any part whose condition holds there: (double, mp value) or None."""
    best = None
    for poly, holds in parts:
        if len(trim(poly)) < 2:
            continue
        roots = Roots(poly)
        lo = tmin
        hi = tmax if tmax != float("inf") else roots.bound() + 1
        lo = Fraction(lo) if lo != float("-inf") else -roots.bound() - 1
        hi = Fraction(hi)
        while True:
            found = roots.first_in(lo, hi)
            if not found:
                break
            a, b, exact = found
            x = to_mp(exact) if exact is not None else refine(roots.p, a, b)
            t = float(exact) if exact is not None else certified_double(roots.p, a, b, x)
            # The part's condition at the root: exact at an exact root, else at the 50-digit value.
            ok = holds(exact) if exact is not None else holds_mp(holds, x)
            if ok:
                if best is None or x < best[1]:
                    best = (t, x)
                break
            lo = b  # that root is on the part's extension: the next one
    return best


def holds_mp(holds, x):
    """A condition on a Fraction evaluated at an mpmath value: through the nearest 200-bit dyadic."""
    m, e = mpmath.frexp(x)
    return holds(Fraction(int(mpmath.ldexp(m, 200))) * Fraction(2) ** (e - 200))


def answer(line):
    w = line.split()
    kind = w[0]
    count, parts_of = SHAPES[kind]
    args = [float.fromhex(v) for v in w[1:1 + count]]
    k = 1 + count
    mode = w[k]
    o, d = vec(float.fromhex(v) for v in w[k + 1:k + 4]), vec(float.fromhex(v) for v in w[k + 4:k + 7])
    if mode == "segment":
        d = sub(d, o)
    elif mode != "ray":
        raise ValueError("expected `ray` or `segment`, got " + mode)
    tmin, tmax = float.fromhex(w[k + 7]), float.fromhex(w[k + 8])
    hit = first_hit(parts_of(args, o, d), tmin, tmax)
    if hit is None:
        return "miss"
    return "hit %s %s" % (hit[0].hex(), mpmath.nstr(hit[1], 40))


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: exact_hits.py QUERIES ANSWERS")
    with open(sys.argv[1]) as f:
        lines = [ln for ln in f.read().splitlines() if ln.strip()]
    out = []
    for n, line in enumerate(lines, 1):
        try:
            out.append(answer(line))
        except (ValueError, IndexError, KeyError) as e:
            sys.exit("exact_hits: %s: line %d: %s" % (sys.argv[1], n, e))
    with open(sys.argv[2], "w") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
