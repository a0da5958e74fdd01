#!/usr/bin/python3
"""A minimal rasterizer and raycaster for the scene `rastray export` writes: the two loops of the lecture in
Python with numpy (the standard library otherwise).

    python3 student.py raster|raytrace EXPORT_DIR OUT_DIR [--trace]
    rastray grade SCENE.json OUT_DIR          (or: rastray grade SCENE.json --run "python3 student.py raster {scene} {out}")

The rasterizer's inner loop (every pixel of the triangle's box) and the raycaster's inner loop (every
triangle for one pixel) are written as numpy array operations: the loop order is the lecture's, one
iteration of the outer loop at a time. The conventions (pixel centres, the tie rule, depth, ids, shading) are
in the export's scene.json, "conventions", and in rastray's docs/grading.md.
"""
import json
import math
import struct
import sys
import zlib

import numpy as np


def read_pfm_colour(path):
    with open(path, "rb") as f:
        magic = f.readline().split()[0]
        width, height = (int(v) for v in f.readline().split())
        scale = float(f.readline())
        data = np.frombuffer(f.read(), dtype="<f4" if scale < 0 else ">f4")
    if magic != b"PF":
        raise ValueError(path + ": not a colour PFM")
    return data.reshape(height, width, 3)[::-1].astype(np.float64)  # PFM rows go bottom to top


def read_scene(folder):
    with open(folder + "/scene.json") as f:
        j = json.load(f)
    cam = j["camera"]
    s = {
        "width": cam["width"], "height": cam["height"], "eye": np.array(cam["eye"]),
        "right": np.array(cam["basis"]["right"]), "up": np.array(cam["basis"]["up"]),
        "forward": np.array(cam["basis"]["forward"]), "tan": cam["tan_half_fovy"], "aspect": cam["aspect"],
        "near": cam["near"], "far": cam["far"], "ambient": np.array(j["ambient"]),
        "background": np.array(j["background"]), "lights": j.get("lights") or [], "materials": [],
    }
    for m in j["materials"]:
        tex = read_pfm_colour(folder + "/" + m["texture"]) if m["texture"] else None
        s["materials"].append({"diffuse": np.array(m["diffuse"]), "specular": np.array(m["specular"]),
                               "shininess": m["shininess"], "texture": tex})
    tris = j["triangles"]
    s["p"] = np.array([t["positions"] for t in tris], dtype=np.float64).reshape(-1, 3, 3)
    s["uv"] = np.array([t.get("uvs", [[0, 0]] * 3) for t in tris], dtype=np.float64).reshape(-1, 3, 2)
    s["n"] = np.array([t.get("normals", [[0, 0, 0]] * 3) for t in tris], dtype=np.float64).reshape(-1, 3, 3)
    s["material"] = [t["material"] for t in tris]
    if j.get("spheres"):
        raise ValueError("spheres are not part of this assignment")
    return s


def ray_direction(s, px, py):
    """The camera ray through image points (px, py); a pixel's centre is (x + 0.5, y + 0.5), y down."""
    ndc_x = 2.0 * px / s["width"] - 1.0
    ndc_y = 1.0 - 2.0 * py / s["height"]
    return (s["forward"] + np.multiply.outer(ndc_x * s["tan"] * s["aspect"], s["right"])
            + np.multiply.outer(ndc_y * s["tan"], s["up"]))


def det_rows(a, b, d):
    return np.einsum("...i,...i->...", a, np.cross(b, d))


def intersect(s, tris, o, d, t_min, t_max):
    """Triangles `tris` against rays o + t d (arrays broadcast together): t (inf where missed), barycentrics.

    A ray passes edge a -> b on the side det[a - o, b - o, d]; exactly zero means it meets the edge, and the tie
    rule moves d an infinitesimal step right, then down (the top-left rule)."""
    p = s["p"][tris]
    normal = np.cross(p[..., 1, :] - p[..., 0, :], p[..., 2, :] - p[..., 0, :])
    facing = np.einsum("...i,...i->...", normal, d)
    sides, deciding = [], []
    for i in range(3):
        a, b = p[..., i, :] - o, p[..., (i + 1) % 3, :] - o
        v = det_rows(a, b, d)
        sides.append(v)  # the barycentrics use the value itself; only the inside test breaks the tie
        v = np.where(v == 0, det_rows(a, b, np.broadcast_to(s["right"], a.shape)), v)
        deciding.append(np.where(v == 0, det_rows(a, b, np.broadcast_to(-s["up"], a.shape)), v))
    inside = (facing != 0) & np.all([(v > 0) == (facing > 0) for v in deciding], axis=0)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.einsum("...i,...i->...", p[..., 0, :] - o, normal) / facing
        total = sides[0] + sides[1] + sides[2]
        bary = np.stack([sides[1] / total, sides[2] / total, sides[0] / total], axis=-1)  # edge i opposite i + 2
    hit = inside & (t > t_min) & (t < t_max)
    return np.where(hit, t, np.inf), bary


def texel(tex, u, v):
    """Nearest texel: x = floor(frac(u) W), y = floor((1 - frac(v)) H)."""
    h, w = tex.shape[:2]
    x = np.floor((u - np.floor(u)) * w).astype(int) % w
    y = np.floor((1.0 - (v - np.floor(v))) * h).astype(int) % h
    return tex[y, x]


def shade(s, prim, bary):
    """Blinn-Phong at the visible points (prim, bary: arrays over pixels), shadow rays to each light."""
    p = np.einsum("ni,nij->nj", bary, s["p"][prim])
    geo = np.cross(s["p"][prim, 1] - s["p"][prim, 0], s["p"][prim, 2] - s["p"][prim, 0])
    geo /= np.linalg.norm(geo, axis=1, keepdims=True)
    v = s["eye"] - p
    v /= np.linalg.norm(v, axis=1, keepdims=True)
    geo = np.where((np.einsum("ni,ni->n", geo, v) < 0)[:, None], -geo, geo)  # the normal faces the viewer
    n = np.einsum("ni,nij->nj", bary, s["n"][prim])
    length = np.linalg.norm(n, axis=1, keepdims=True)
    n = np.where(length > 0, n / np.where(length > 0, length, 1), geo)
    n = np.where((np.einsum("ni,ni->n", n, geo) < 0)[:, None], -n, n)
    uv = np.einsum("ni,nij->nj", bary, s["uv"][prim])
    kd = np.array([s["materials"][s["material"][k]]["diffuse"] for k in prim]).reshape(-1, 3)
    for m_id, m in enumerate(s["materials"]):
        mine = np.array([s["material"][k] == m_id for k in prim], dtype=bool)
        if m["texture"] is not None and mine.any():
            kd[mine] = kd[mine] * texel(m["texture"], uv[mine, 0], uv[mine, 1])
    colour = s["ambient"] * kd
    shadowed = np.zeros(len(prim), dtype=np.uint8)
    for l, light in enumerate(s["lights"]):
        to_light = np.array(light["position"]) - p
        l_dir = to_light / np.linalg.norm(to_light, axis=1, keepdims=True)
        n_dot_l = np.einsum("ni,ni->n", n, l_dir)
        lit = n_dot_l > 0
        if light["shadows"]:
            blocked = np.zeros(len(prim), dtype=bool)
            for k in range(len(s["material"])):  # the shadow pass: for each triangle, every point's ray
                t, _ = intersect(s, np.full(len(prim), k), p, to_light, 1e-9, 1.0 - 1e-4)
                blocked |= np.isfinite(t)
            shadowed |= np.where(lit & blocked, np.uint8(1 << l), np.uint8(0))
            lit &= ~blocked
        c = n_dot_l[:, None] * kd
        for m_id, m in enumerate(s["materials"]):
            mine = np.array([s["material"][k] == m_id for k in prim], dtype=bool)
            if m["shininess"] > 0 and mine.any():
                h = l_dir[mine] + v[mine]
                h /= np.linalg.norm(h, axis=1, keepdims=True)
                c[mine] += np.maximum(0, np.einsum("ni,ni->n", n[mine], h))[:, None] ** m["shininess"] * m["specular"]
        colour += np.where(lit[:, None], np.array(light["color"]) * c, 0)
    return colour, shadowed


def raytrace(s, trace):
    """For each pixel, for each triangle: keep the closest hit (equal t: the first, lower id)."""
    w, h, count = s["width"], s["height"], len(s["material"])
    prim = np.full(w * h, -1)
    t_best = np.full(w * h, np.inf)
    bary = np.zeros((w * h, 3))
    along = np.zeros(w * h)
    for i in range(w * h):
        x, y = i % w, i // w
        d = ray_direction(s, np.array(x + 0.5), np.array(y + 0.5))
        along[i] = d @ s["forward"]
        t, b = intersect(s, np.arange(count), s["eye"], d, s["near"] / along[i], s["far"] / along[i])
        k = int(np.argmin(t))  # the first of the smallest t
        if np.isfinite(t[k]):
            prim[i], t_best[i], bary[i] = k, t[k], b[k]
        if trace:
            for j in range(count):
                trace.append((i, j, x, y, j, t[j], j == k and np.isfinite(t[k])))
    return prim, bary, t_best * along


def rasterize(s, trace):
    """For each triangle, for each pixel of its box: the edge functions, the depth test (equal: first drawn)."""
    w, h = s["width"], s["height"]
    prim, depth, bary = np.full(w * h, -1), np.full(w * h, np.inf), np.zeros((w * h, 3))
    for k in range(len(s["material"])):
        e = s["p"][k] - s["eye"]
        z = e @ s["forward"]
        if np.any(z < s["near"]):
            continue  # this kit does not clip against the near plane
        sx = ((e @ s["right"]) / z / (s["tan"] * s["aspect"]) + 1.0) * 0.5 * w
        sy = (1.0 - (e @ s["up"]) / z / s["tan"]) * 0.5 * h
        area = (sx[1] - sx[0]) * (sy[2] - sy[0]) - (sy[1] - sy[0]) * (sx[2] - sx[0])
        if area == 0:
            continue
        x0, x1 = max(0, int(math.floor(sx.min()))), min(w - 1, int(math.ceil(sx.max())))
        y0, y1 = max(0, int(math.floor(sy.min()))), min(h - 1, int(math.ceil(sy.max())))
        if x1 < x0 or y1 < y0:
            continue
        py, px = np.mgrid[y0:y1 + 1, x0:x1 + 1] + 0.5
        px, py = px.ravel(), py.ravel()
        edges, sides = [], []
        for i in range(3):  # the edge opposite vertex i; exactly zero: the point moved right, then down
            a, b = (i + 1) % 3, (i + 2) % 3
            ev = (sx[b] - sx[a]) * (py - sy[a]) - (sy[b] - sy[a]) * (px - sx[a])
            edges.append(ev)  # the weights use the value itself; only the inside test breaks the tie
            side = np.where(ev == 0, -(sy[b] - sy[a]), ev)
            sides.append(np.where(side == 0, sx[b] - sx[a], side))
        inside = np.all([(side > 0) == (area > 0) for side in sides], axis=0)
        wgt = np.stack([edges[i] / area / z[i] for i in range(3)], axis=-1)  # perspective-correct
        d = 1.0 / wgt.sum(axis=1)
        index = (py - 0.5).astype(int) * w + (px - 0.5).astype(int)
        accepted = inside & (d < depth[index])
        prim[index[accepted]] = k
        depth[index[accepted]] = d[accepted]
        bary[index[accepted]] = wgt[accepted] * d[accepted, None]
        if trace:
            for n in np.nonzero(inside)[0]:
                trace.append((k, int(index[n]), int(px[n]), int(py[n]), k, float(d[n]), bool(accepted[n])))
    return prim, bary, depth


def write_png(path, width, height, rgb):
    raw = b"".join(b"\x00" + rgb[y].tobytes() for y in range(height))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def srgb(linear):
    v = np.clip(linear, 0, 1)
    e = np.where(v <= 0.0031308, 12.92 * v, 1.055 * v ** (1 / 2.4) - 0.055)
    return np.floor(e * 255 + 0.5).astype(np.uint8)


def main(argv):
    if len(argv) < 4 or argv[1] not in ("raster", "raytrace"):
        print("usage: student.py raster|raytrace EXPORT_DIR OUT_DIR [--trace]", file=sys.stderr)
        return 2
    s = read_scene(argv[2])
    out, w, h = argv[3], s["width"], s["height"]
    trace = [] if "--trace" in argv[4:] else None
    prim, bary, depth = (rasterize if argv[1] == "raster" else raytrace)(s, trace)
    colour = np.tile(s["background"], (w * h, 1))
    shadowed = np.zeros(w * h, dtype=np.uint8)
    seen = prim >= 0
    if seen.any():
        colour[seen], shadowed[seen] = shade(s, prim[seen], bary[seen])
    write_png(out + "/image.png", w, h, srgb(colour).reshape(h, w * 3))
    code = (prim + 1).astype(np.uint32)
    ids = np.stack([(code >> 16) & 255, (code >> 8) & 255, code & 255], axis=-1).astype(np.uint8)
    write_png(out + "/prim.png", w, h, ids.reshape(h, w * 3))
    write_png(out + "/shadow.png", w, h, np.repeat(shadowed, 3).reshape(h, w * 3))
    with open(out + "/depth.pfm", "wb") as f:
        f.write(b"Pf\n%d %d\n-1\n" % (w, h) + depth.reshape(h, w)[::-1].astype("<f4").tobytes())
    if trace is not None:
        with open(out + "/trace.jsonl", "w") as f:
            for o, i, x, y, p, t, a in trace:
                t = float(t) if math.isfinite(t) else -1.0
                f.write(json.dumps({"outer": o, "inner": i, "x": x, "y": y, "prim": p, "t": t, "accepted": a}) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
