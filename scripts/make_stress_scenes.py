#!/usr/bin/env python3
"""Writes the stress scenes of assets/scenes/stress/ (docs/stiff_cases.md): small JSON files, the large
meshes described procedurally ("shape": "grid") so nothing big is committed.
Run from the repository root: python3 scripts/make_stress_scenes.py"""
import json
import math
import random
from pathlib import Path

OUT = Path(__file__).resolve().parent.parent / "assets" / "scenes" / "stress"

WHITE = {"diffuse": [0.8, 0.8, 0.8]}
LIGHT = [{"position": [2.0, 4.0, 3.0], "shadows": True}]


def write(name, scene):
    scene["name"] = name
    (OUT / (name + ".json")).write_text(json.dumps(scene, indent=1) + "\n")


def slivers():
    """Aspect ratio 1e6 slivers, a fan of needles from aspect 80 to 2.5e4 that cover pixels here and there
    (a dotted line where a needle is thinner than a pixel), and zero-area, repeated-vertex and collinear
    triangles."""
    pos, tris = [], []
    for k in range(8):
        x = -1.0 + k * 0.25
        base = len(pos)
        pos += [[x, -1.0, 0.0], [x + 1e-6, -1.0, 0.0], [x, 1.0, 0.0]]  # 2 long, 1e-6 wide: too thin to cover
        tris.append([base, base + 1, base + 2])
    # The needles: from one apex, 2.6 long, their far ends 3e-2 down to 1e-4 wide, behind the first slivers.
    apex, length, z = [-1.3, -1.3], 2.6, -0.2
    for k, width in enumerate([3e-2, 1e-2, 3e-3, 1e-3, 3e-4, 1e-4]):
        angle = math.radians(15 + 12 * k)
        d, n = [math.cos(angle), math.sin(angle)], [-math.sin(angle), math.cos(angle)]
        end = [apex[i] + length * d[i] for i in range(2)]
        base = len(pos)
        pos += [apex + [z], [end[i] - width / 2 * n[i] for i in range(2)] + [z],
                [end[i] + width / 2 * n[i] for i in range(2)] + [z]]
        tris.append([base, base + 1, base + 2])
    base = len(pos)
    pos += [[0, 0, 0.1], [0, 0, 0.1], [0.5, 0.5, 0.1],      # repeated vertex
            [0, 0, 0.2], [0.5, 0.5, 0.2], [1.0, 1.0, 0.2],  # collinear
            [0.3, 0.3, 0.3]]
    tris += [[base, base + 1, base + 2], [base + 3, base + 4, base + 5], [base + 6, base + 6, base + 6]]
    write("slivers", {
        "camera": {"eye": [0, 0, 3], "target": [0, 0, 0], "width": 256, "height": 256, "fovy": 50},
        "materials": {"white": WHITE},
        "meshes": [{"positions": pos, "triangles": tris, "material": "white"}],
        "lights": [{"position": [0, 0, 3], "shadows": False}]})


def pixel_centre_grid(width=64, height=48, fovy=40.0, distance=2.0):
    """A grid facing the camera whose vertices project onto pixel centres; it reaches past the screen so
    every edge on screen is shared by two triangles."""
    t = math.tan(math.radians(fovy) / 2)
    aspect = width / height
    def world(px, py):  # image point (px, py) on the plane at `distance`
        return [(2 * px / width - 1) * t * aspect * distance, (1 - 2 * py / height) * t * distance, 0.0]
    step = 4  # pixels between grid lines
    xs = [i * step + 0.5 for i in range(-1, width // step + 2)]
    ys = [j * step + 0.5 for j in range(-1, height // step + 2)]
    pos = [world(x, y) for y in ys for x in xs]
    n = len(xs)
    tris = []
    for j in range(len(ys) - 1):
        for i in range(n - 1):
            a, b, c, d = j * n + i, j * n + i + 1, (j + 1) * n + i, (j + 1) * n + i + 1
            # Alternate the diagonal so both directions of shared diagonals occur.
            tris += [[a, b, d], [a, d, c]] if (i + j) % 2 == 0 else [[a, b, c], [b, d, c]]
    write("pixel_centre_grid", {
        "camera": {"eye": [0, 0, distance], "target": [0, 0, 0], "fovy": fovy, "width": width, "height": height,
                   "near": 0.1, "far": 10},
        "materials": {"white": WHITE},
        "meshes": [{"positions": pos, "triangles": tris, "material": "white"}],
        "lights": [{"position": [0, 0, distance], "shadows": False}]})


def million_subpixel():
    """About a million triangles (a 708 x 708 grid) filling a 40 x 40 pixel patch of the screen."""
    write("million_subpixel", {
        "camera": {"eye": [0, 3, 0.001], "target": [0, 0, 0], "width": 320, "height": 240, "fovy": 45},
        "materials": {"white": WHITE},
        "meshes": [{"shape": "grid", "cells": 708, "size": 0.5, "material": "white"}],
        "lights": [{"position": [1, 3, 1], "shadows": False}]})


def grazing():
    """A floor seen within 1e-4 rad of its plane, and a sphere whose silhouette is tangent to view rays."""
    write("grazing", {
        "camera": {"eye": [0, 1e-4 * 20, 20], "target": [0, 0, 0], "width": 256, "height": 96, "fovy": 10,
                   "near": 0.01, "far": 100},
        "materials": {"white": WHITE, "red": {"diffuse": [0.8, 0.2, 0.2]}},
        "meshes": [{"shape": "grid", "cells": 16, "size": 40, "material": "white"}],
        "spheres": [{"center": [0.6, 0.5, 0], "radius": 0.5, "material": "red"}],
        "lights": [{"position": [0, 5, 0], "shadows": True}]})


def offset(name, d):
    """The Cornell-like box and sphere translated by d along every axis (float spacing there: d * 2^-23)."""
    o = [d, d, d]
    add = lambda p: [p[0] + d, p[1] + d, p[2] + d]
    write(name, {
        "camera": {"eye": add([0, 1, 3.4]), "target": add([0, 1, 0]), "fovy": 40, "width": 128, "height": 128,
                   "near": 0.05, "far": 20},
        "materials": {"white": WHITE, "red": {"diffuse": [0.7, 0.1, 0.1]}},
        "meshes": [
            {"shape": "quad", "corner": [-1, 0, 1], "u": [2, 0, 0], "v": [0, 0, -2], "material": "white", "transform": {"translate": o}},
            {"shape": "quad", "corner": [-1, 0, -1], "u": [2, 0, 0], "v": [0, 2, 0], "material": "white", "transform": {"translate": o}},
            {"shape": "box", "size": [0.6, 1.2, 0.6], "material": "red", "transform": {"translate": add([-0.35, 0.6, -0.3]), "rotate": [0, 1, 0, 18]}}],
        "spheres": [{"center": add([0.45, 0.4, 0.35]), "radius": 0.4, "material": "white"}],
        "lights": [{"position": add([0.5, 1.9, 1.0]), "shadows": True}]})


def depth_range():
    """near = 1e-3, far = 1e6: two parallel planes 1e-4 apart at distance 50, and far-away boxes."""
    write("depth_range", {
        "camera": {"eye": [0, 0, 50], "target": [0, 0, 0], "width": 128, "height": 96, "fovy": 45, "near": 1e-3, "far": 1e6},
        "materials": {"a": {"diffuse": [0.9, 0.3, 0.2]}, "b": {"diffuse": [0.2, 0.4, 0.9]}},
        "meshes": [
            {"shape": "quad", "corner": [-10, -10, 0], "u": [20, 0, 0], "v": [0, 20, 0], "material": "a"},
            {"shape": "quad", "corner": [-5, -5, 1e-4], "u": [10, 0, 0], "v": [0, 10, 0], "material": "b"},
            {"shape": "box", "size": [2e4, 2e4, 2e4], "material": "a", "transform": {"translate": [3e4, 0, -5e5]}}],
        "lights": [{"position": [0, 0, 50], "shadows": False}]})


def coplanar():
    """Two coplanar overlapping quads (a z-fight decided by the tie rule) and two interpenetrating boxes."""
    write("coplanar", {
        "camera": {"eye": [0, 1.5, 4], "target": [0, 0.3, 0], "width": 160, "height": 120, "fovy": 45},
        "materials": {"a": {"diffuse": [0.9, 0.3, 0.2]}, "b": {"diffuse": [0.2, 0.4, 0.9]}},
        "meshes": [
            {"shape": "quad", "corner": [-2, 0, 1], "u": [3, 0, 0], "v": [0, 0, -3], "material": "a"},
            {"shape": "quad", "corner": [-1, 0, 2], "u": [3, 0, 0], "v": [0, 0, -3], "material": "b"},
            {"shape": "box", "size": [1, 1, 1], "material": "a", "transform": {"translate": [-0.2, 0.5, 0]}},
            {"shape": "box", "size": [1, 1, 1], "material": "b", "transform": {"translate": [0.3, 0.7, 0.2], "rotate": [0, 1, 0, 30]}}],
        "lights": [{"position": [2, 4, 3], "shadows": True}]})


def near_plane():
    """A floor that passes under the eye and behind it, a triangle crossing the near plane, one behind the eye."""
    write("near_plane", {
        "camera": {"eye": [0, 0.5, 0], "target": [0, 0.3, -1], "width": 160, "height": 120, "fovy": 60, "near": 0.1, "far": 100},
        "materials": {"white": WHITE, "red": {"diffuse": [0.8, 0.2, 0.2]}},
        "meshes": [
            {"shape": "quad", "corner": [-5, 0, 5], "u": [10, 0, 0], "v": [0, 0, -15], "material": "white"},
            {"positions": [[-0.3, 0.2, 0.5], [0.4, 0.3, -2], [0.1, 0.9, -1]], "triangles": [[0, 1, 2]], "material": "red"},
            {"positions": [[-1, 0, 3], [1, 0, 3], [0, 2, 3]], "triangles": [[0, 1, 2]], "material": "red"}],
        "lights": [{"position": [1, 3, 1], "shadows": True}]})


def shadow_acne():
    """A light at a grazing angle over a floor, with a box and a sphere casting long shadows."""
    write("shadow_acne", {
        "camera": {"eye": [0, 3, 6], "target": [0, 0, 0], "width": 160, "height": 120, "fovy": 45},
        "materials": {"white": WHITE},
        "meshes": [
            {"shape": "quad", "corner": [-6, 0, 6], "u": [12, 0, 0], "v": [0, 0, -12], "material": "white"},
            {"shape": "box", "size": [0.8, 0.8, 0.8], "material": "white", "transform": {"translate": [-1, 0.4, 0]}}],
        "spheres": [{"center": [1.2, 0.5, 0.5], "radius": 0.5, "material": "white"}],
        "lights": [{"position": [-12, 0.6, -2], "shadows": True}]})

def needle_fan(size=511):
    """Needles around an apex exactly on the centre pixel's centre, seen head on: every shared edge runs along
    a lattice line of pixel centres in exact arithmetic, and the camera's rounded tan(fovy/2) moves it 1e-15 to
    1e-13 px off them, so the rasterizer's projected edges and the raycaster's rays disagree by rounding
    unless both decide such pixels exactly (docs/stiff_cases.md, case 24)."""
    w = 2.0 ** -8  # world units per pixel at depth 1: coordinates k * w are exact in float
    fovy = math.degrees(2 * math.atan(size * w / 2))
    dirs = sorted({(q // math.gcd(q, p), p // math.gcd(q, p)) for q in range(-9, 10) for p in range(-9, 10)
                   if (q, p) != (0, 0)}, key=lambda v: math.atan2(v[1], v[0]))
    reach = 40  # the rim, in lattice steps along each direction (off screen for the long directions)
    pos = [[0.0, 0.0, 0.0]] + [[q * reach * w, p * reach * w, 0.0] for q, p in dirs]
    tris = [[0, 1 + k, 1 + (k + 1) % len(dirs)] for k in range(len(dirs))]
    write("needle_fan", {
        "camera": {"eye": [0, 0, 1], "target": [0, 0, 0], "fovy": fovy, "width": size, "height": size,
                   "near": 0.01, "far": 10},
        "materials": {"white": WHITE},
        "meshes": [{"positions": pos, "triangles": tris, "material": "white"}],
        "lights": [{"position": [0, 0, 1], "shadows": False}]})


def coplanar_fan(name="coplanar_fan", scale=1.0):
    """Concave polygons cut as a fan from their first corner, so the triangles overlap: one in the plane y = 0
    (its planes exactly equal: every overlap is a depth tie, decided by the lower id) and one tilted, its float
    corners off each other's planes by rounding (no ties: the exact order decides). `scale` moves and sizes
    everything by a power of ten (1e-6 and 1e6 variants)."""
    def star(n, r_out, r_in):
        return [[(r_out if k % 2 == 0 else r_in) * math.cos(math.pi * k / n),
                 (r_out if k % 2 == 0 else r_in) * math.sin(math.pi * k / n)] for k in range(2 * n)]
    flat = [[x - 0.95, 0.0, z] for x, z in star(7, 1.0, 0.35)]
    tilt = [[x + 0.95, 0.6 + 0.45 * x + 0.3 * z, z] for x, z in star(5, 1.0, 0.3)]
    def fan(points):
        return [[0, k, k + 1] for k in range(1, len(points) - 1)]
    def scaled(v):
        return [c * scale for c in v]
    write(name, {
        "camera": {"eye": scaled([0, 2.5, 3.2]), "target": scaled([0, 0.3, 0]), "fovy": 55, "width": 160,
                   "height": 120, "near": 0.05 * scale, "far": 50 * scale},
        "materials": {"a": {"diffuse": [0.9, 0.5, 0.2]}, "b": {"diffuse": [0.3, 0.6, 0.9]}},
        "meshes": [{"positions": [scaled(p) for p in flat], "triangles": fan(flat), "material": "a"},
                   {"positions": [scaled(p) for p in tilt], "triangles": fan(tilt), "material": "b"}],
        "lights": [{"position": scaled([1.5, 4, 2]), "shadows": True}]})


def shadow_offset(name, d, s=1.0):
    """A torus, a box and a sphere mesh standing on a floor, lit from the side by a low light (long shadows),
    every position (camera, light, geometry) scaled by s about the origin, then moved by (d, d, d)."""
    at = lambda p: [p[0] * s + d, p[1] * s + d, p[2] * s + d]
    scaled = lambda v: [x * s for x in v]
    def mesh(shape, material, translate, rotate=None):
        transform = {"translate": at(translate), "scale": s}
        if rotate:
            transform["rotate"] = rotate
        return dict(shape, material=material, transform=transform)
    write(name, {
        "camera": {"eye": at([0.5, 2.6, 4.2]), "target": at([0, 0.4, 0]), "fovy": 45, "width": 128, "height": 96,
                   "near": 0.1 * s, "far": 30 * s},
        "materials": {"white": WHITE, "red": {"diffuse": [0.8, 0.25, 0.2]}, "blue": {"diffuse": [0.2, 0.35, 0.8]}},
        "meshes": [
            {"shape": "quad", "corner": at([-4, 0, 4]), "u": scaled([8, 0, 0]), "v": scaled([0, 0, -8]), "material": "white"},
            # Upright, its lowest point on the floor: centre 0.8 up, major radius 0.6, minor 0.2.
            mesh({"shape": "torus", "major_radius": 0.6, "minor_radius": 0.2, "major_segments": 32, "minor_segments": 12},
                 "red", [-0.2, 0.8, -0.4], [1, 0, 0, 90]),
            mesh({"shape": "box", "size": [0.5, 0.7, 0.5]}, "blue", [0.9, 0.35, 0.3], [0, 1, 0, 25]),
            mesh({"shape": "uv_sphere", "radius": 0.35, "segments": 16}, "white", [-1.3, 0.35, 0.6])],
        "lights": [{"position": at([-5, 1.1, 1.5]), "shadows": True}]})


def float_specials():
    """Every float special through the builders (docs/stiff_cases.md, case 25): a
    denormal coordinate, signed zeros, and whole scenes at 1e-38, 1e-36 and 1e-30, where a node's extent is so
    small that bins / extent overflows a float. Each of them crashed the BVH build before issue 30."""
    # Eight triangles, every other one with its top vertex at z = 1e-45 (a float denormal, 2^-149), signed zeros
    # in the others; two lights, one of them casting shadows.
    pos, tris = [], []
    for k in range(8):
        x = -1.0 + k * 0.25
        z = 1e-45 if k % 2 else -0.0
        base = len(pos)
        pos += [[x, -0.5, 0.0], [x + 0.2, -0.5, -0.0], [x, 0.5, z]]
        tris.append([base, base + 1, base + 2])
    write("denormal_vertex", {
        "camera": {"eye": [0, 0, 3], "target": [0, 0, 0], "width": 64, "height": 48},
        "materials": {"white": WHITE},
        "meshes": [{"positions": pos, "triangles": tris, "material": "white"}],
        "lights": [{"position": [0, 0, 3], "shadows": True}, {"position": [-2, 1, 2], "shadows": False}]})

    def tiny(name, s, tris, camera_distance=3.0):
        write(name, {
            "camera": {"eye": [0, 0.5 * s, camera_distance * s], "target": [0, 0, 0], "width": 64, "height": 48,
                       "near": 0.01 * s, "far": 100 * s},
            "materials": {"white": WHITE},
            "meshes": [{"positions": [p for t in tris for p in t],
                        "triangles": [[3 * i, 3 * i + 1, 3 * i + 2] for i in range(len(tris))],
                        "material": "white"}],
            "lights": [{"position": [0.5 * s, 2 * s, 3 * s], "shadows": True}]})
    # Sixteen triangles 1e-38 across (floats there are normal, their differences not all), in a 4 x 4 grid.
    s = 1e-38
    tiny("tiny_1e-38", s, [[[(i - 2) * s, (j - 2) * s, 0.0], [(i - 1.2) * s, (j - 2) * s, 0.0],
                             [(i - 2) * s, (j - 1.2) * s, 0.3 * s]] for i in range(4) for j in range(4)])
    # A soup of 200 triangles within 1e-36 of the origin (the case), from a fixed seed.
    rng = random.Random(30)
    s = 1e-36
    tiny("soup_1e-36", s, [[[rng.uniform(-1, 1) * s for _ in range(3)] for _ in range(3)] for _ in range(200)])
    # A torus mesh of major radius 1e-300 (0 in float: the tube's rings coincide) and minor radius 1e-30, 1 536
    # triangles (at 32 x 16 the old build happened not to crash, at 48 x 16 it did).
    write("torus_mesh_1e-30", {
        "camera": {"eye": [0, 2e-30, 5e-30], "target": [0, 0, 0], "width": 64, "height": 48, "near": 1e-32,
                   "far": 1e-28},
        "materials": {"white": WHITE},
        "meshes": [{"shape": "torus", "major_radius": 1e-300, "minor_radius": 1e-30, "major_segments": 48,
                    "minor_segments": 16, "material": "white"}],
        "lights": [{"position": [3e-30, 5e-30, 3e-30], "shadows": True}]})


def torus_self_shadow():
    """A torus lying flat, lit low from the side: the near half of the ring shadows the inside of the far half,
    the only shadow in the scene (docs/stiff_cases.md, case 26; its 50-digit shadows: scripts/exact_shadows.py)."""
    write("torus_self_shadow", {
        "camera": {"eye": [0, 2.4, 2.2], "target": [0, 0, 0], "fovy": 45, "width": 96, "height": 72,
                   "near": 0.01, "far": 20},
        "materials": {"ring": {"diffuse": [0.9, 0.55, 0.2]}},
        "tori": [{"center": [0, 0, 0], "axis": [0, 1, 0], "major_radius": 1.0, "minor_radius": 0.3,
                  "material": "ring"}],
        "lights": [{"position": [5, 0.8, 0.5], "shadows": True}]})


def far_light():
    """A wall standing on a floor, the light 1.44e8 away behind it (a sun-like point light, exact in float):
    the wall's shadow must reach its foot, however far the light (docs/stiff_cases.md, case 16)."""
    write("far_light", {
        "camera": {"eye": [0.9, 1.1, 2.4], "target": [0, 0.1, 0.6], "fovy": 50, "width": 160, "height": 120,
                   "near": 0.01, "far": 50},
        "materials": {"white": WHITE, "wall": {"diffuse": [0.3, 0.5, 0.8]}},
        "meshes": [
            {"shape": "quad", "corner": [-4, 0, 4], "u": [8, 0, 0], "v": [0, 0, -8], "material": "white"},
            {"shape": "quad", "corner": [-2, 0, 0], "u": [4, 0, 0], "v": [0, 2, 0], "material": "wall"}],
        "lights": [{"position": [0, 1.2e8, -8.0e7], "shadows": True}]})


def exact_offset(name, d):
    """Boxes on a floor with integer corners, an integer light and a camera on dyadic coordinates, moved by
    (d, d, d): with d an integer below 2^24 every float and double of the scene is exact, so the moved scene is
    the same geometry and only the arithmetic's own rounding at d may change a colour (docs/stiff_cases.md,
    case 15)."""
    at = lambda p: [p[0] + d, p[1] + d, p[2] + d]
    def box(lo, hi, material):
        (x0, y0, z0), (x1, y1, z1) = lo, hi
        quads = [([x0, y0, z1], [x1 - x0, 0, 0], [0, y1 - y0, 0]), ([x1, y0, z0], [x0 - x1, 0, 0], [0, y1 - y0, 0]),
                 ([x0, y0, z0], [0, 0, z1 - z0], [0, y1 - y0, 0]), ([x1, y0, z1], [0, 0, z0 - z1], [0, y1 - y0, 0]),
                 ([x0, y1, z1], [x1 - x0, 0, 0], [0, 0, z0 - z1])]
        return [{"shape": "quad", "corner": at(c), "u": u, "v": v, "material": material} for c, u, v in quads]
    write(name, {
        "camera": {"eye": at([2.5, 6.25, 9.5]), "target": at([0.5, 0.75, 0]), "fovy": 45, "width": 256,
                   "height": 192, "near": 0.125, "far": 64},
        "materials": {"white": WHITE, "red": {"diffuse": [0.8, 0.25, 0.2], "specular": [0.4, 0.4, 0.4], "shininess": 24},
                      "blue": {"diffuse": [0.2, 0.35, 0.8], "specular": [0.4, 0.4, 0.4], "shininess": 24}},
        "meshes": [{"shape": "quad", "corner": at([-6, 0, 6]), "u": [12, 0, 0], "v": [0, 0, -12], "material": "white"}]
                  + box([-3, 0, -2], [-1, 3, 0], "red") + box([1, 0, 0], [3, 1, 3], "blue"),
        "lights": [{"position": at([-4, 7, 5]), "shadows": True}]})


def torus_scale(name, s):
    """assets/scenes/torus.json (a ring with a tilted axis and a thin torus, r / R = 0.1, on a floor) with every
    position and length scaled by s about the origin: one view at 1e-6, 1 and 1e6, which every root finder must
    draw alike (issue 30; tests/stress/scale_free_roots_test.cpp)."""
    scaled = lambda v: [x * s for x in v]
    write(name, {
        "camera": {"eye": scaled([0.0, 2.4, 4.2]), "target": scaled([0.0, 0.5, 0.0]), "up": [0, 1, 0], "fovy": 40,
                   "width": 160, "height": 120, "near": 0.1 * s, "far": 50 * s},
        "materials": {"floor": {"diffuse": [0.85, 0.85, 0.8]},
                      "ring": {"diffuse": [0.9, 0.55, 0.2], "specular": [0.4, 0.4, 0.4], "shininess": 48},
                      "thin": {"diffuse": [0.3, 0.6, 0.9], "specular": [0.3, 0.3, 0.3], "shininess": 32}},
        "meshes": [{"shape": "quad", "corner": scaled([-4, 0, -4]), "u": scaled([0, 0, 8]), "v": scaled([8, 0, 0]),
                    "material": "floor"}],
        "tori": [{"center": scaled([-0.55, 0.75, 0]), "axis": [0, 0.5, 0.866], "major_radius": 0.75 * s,
                  "minor_radius": 0.28 * s, "material": "ring"},
                 {"center": scaled([1.1, 0.35, 0.4]), "axis": [0, 1, 0], "major_radius": 0.6 * s,
                  "minor_radius": 0.06 * s, "material": "thin"}],
        "lights": [{"position": scaled([3.0, 5.0, 3.5]), "color": [1.0, 0.97, 0.9], "shadows": True}],
        "ambient": [0.08, 0.08, 0.1],
        "background": [0.02, 0.02, 0.03]})


def main():
    OUT.mkdir(parents=True, exist_ok=True)
    needle_fan()
    coplanar_fan()
    coplanar_fan("coplanar_fan_1e-6", 1e-6)
    coplanar_fan("coplanar_fan_1e6", 1e6)
    slivers()
    pixel_centre_grid()
    million_subpixel()
    grazing()
    offset("offset_1e5", 1e5)
    offset("offset_1e7", 1e7)
    depth_range()
    coplanar()
    near_plane()
    shadow_acne()
    for label, d in [("0", 0.0), ("1e3", 1e3), ("1e4", 1e4), ("1e5", 1e5), ("1e6", 1e6), ("1e7", 1e7)]:
        shadow_offset("shadow_offset_" + label, d)
    shadow_offset("shadow_scale_1e-6", 0.0, 1e-6)
    torus_self_shadow()
    far_light()
    exact_offset("exact_offset_0", 0)
    exact_offset("exact_offset_1e7", 10 ** 7)
    shadow_offset("shadow_scale_1e6", 0.0, 1e6)
    float_specials()
    for label, s in [("1e-6", 1e-6), ("1", 1.0), ("1e6", 1e6)]:
        torus_scale("torus_scale_" + label, s)
    (OUT / "nan_vertex.obj").write_text("# a vertex with a NaN coordinate: rejected at load\nv 0 0 0\nv 1 0 0\nv 0 nan 0\nf 1 2 3\n")
    (OUT / "inf_vertex.obj").write_text("# a vertex with an infinite coordinate: rejected at load\nv 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n")


if __name__ == "__main__":
    main()
