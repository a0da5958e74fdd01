#!/usr/bin/env python3
"""Makes the small committed assets: a textured cube (OBJ + MTL + PNG texture) and a UV test texture.
Nothing is downloaded; run from the repository root: python3 scripts/make_assets.py"""
import math
import struct
import zlib
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def write_png(path, width, height, pixel):
    """pixel(x, y) -> (r, g, b) bytes; PNG written with zlib, no third-party module."""
    rows = bytearray()
    for y in range(height):
        rows.append(0)  # filter type: none
        for x in range(width):
            rows.extend(pixel(x, y))

    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)

    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(bytes(rows), 9)) + chunk(b"IEND", b"")
    path.write_bytes(png)


def crate_texture(x, y, size=128):
    """A numbered-face style texture: warm checker with a dark border and a diagonal stripe."""
    border = x < 6 or y < 6 or x >= size - 6 or y >= size - 6
    stripe = abs(x - y) < 5 or abs(x + y - size) < 5
    check = ((x // 16) + (y // 16)) % 2
    if border:
        return (40, 30, 20)
    if stripe:
        return (200, 120, 40)
    return (230, 200, 150) if check else (180, 140, 90)


def cube_obj():
    """A unit cube with per-face normals and uvs; each face's 4 corners are its own vertices."""
    faces = [  # corner, u edge, v edge (u x v points outward)
        ((-1, -1, 1), (2, 0, 0), (0, 2, 0)), ((1, -1, -1), (-2, 0, 0), (0, 2, 0)),
        ((1, -1, 1), (0, 0, -2), (0, 2, 0)), ((-1, -1, -1), (0, 0, 2), (0, 2, 0)),
        ((-1, 1, 1), (2, 0, 0), (0, 0, -2)), ((-1, -1, -1), (2, 0, 0), (0, 0, 2)),
    ]
    lines = ["# textured cube made by scripts/make_assets.py", "mtllib cube.mtl", "usemtl crate"]
    vi = 1
    for c, u, v in faces:
        n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
        ln = math.sqrt(sum(k * k for k in n))
        for du, dv in ((0, 0), (1, 0), (1, 1), (0, 1)):
            p = [0.5 * (c[i] + du * u[i] + dv * v[i]) for i in range(3)]
            lines.append("v %g %g %g" % tuple(p))
            lines.append("vt %g %g" % (du, dv))
            lines.append("vn %g %g %g" % tuple(k / ln for k in n))
        lines.append("f %d/%d/%d %d/%d/%d %d/%d/%d %d/%d/%d" % tuple(
            k for i in range(4) for k in (vi + i, vi + i, vi + i)))
        vi += 4
    return "\n".join(lines) + "\n"


def main():
    tex = ROOT / "assets" / "textures"
    mesh = ROOT / "assets" / "meshes"
    tex.mkdir(parents=True, exist_ok=True)
    mesh.mkdir(parents=True, exist_ok=True)
    write_png(tex / "crate.png", 128, 128, crate_texture)
    (mesh / "cube.obj").write_text(cube_obj())
    (mesh / "cube.mtl").write_text("# made by scripts/make_assets.py\nnewmtl crate\nKd 1 1 1\nKs 0.1 0.1 0.1\nNs 24\n"
                                   "map_Kd ../textures/crate.png\n")


if __name__ == "__main__":
    main()
