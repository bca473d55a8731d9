#!/usr/bin/env python3
"""Writes the mesh readers' benchmark files (bench/cpu/bench_mesh_io.cpp) into a folder, never into the
repository: grid.obj, a 1000 x 1000 quad grid written as 2,000,000 triangles with 1,002,001 v, vt and
vn lines and "f a/a/a b/b/b c/c/c" faces (210 MB), and grid.stl, a binary STL of a 1000 x 500
quad grid (1,000,000 triangles, 50 MB). Files already there are kept.

usage: bench/make_meshes.py FOLDER
"""
import math
import os
import struct
import sys


def wave(x, y):
    """The grid's height and unit normal at (x, y) in [0, 1]^2: a gentle wave, so numbers vary."""
    z = 0.05 * math.sin(20 * x) * math.cos(17 * y)
    nx, ny = -math.cos(20 * x) * math.cos(17 * y), math.sin(20 * x) * math.sin(17 * y)
    s = 1 / math.sqrt(nx * nx + ny * ny + 1)
    return z, (nx * s, ny * s, s)


def write_obj(path, n=1000):
    """An (n+1) x (n+1) point grid, each quad split into two triangles; every corner a full triplet."""
    with open(path + ".part", "w") as f:
        f.write("# abinitio benchmark grid: %d x %d quads as triangles\n" % (n, n))
        k = n + 1
        pts = [(i / n, j / n) for j in range(k) for i in range(k)]
        f.writelines("v %.6f %.6f %.6f\n" % (x, y, wave(x, y)[0]) for x, y in pts)
        f.writelines("vt %.6f %.6f\n" % (x, y) for x, y in pts)
        f.writelines("vn %.6f %.6f %.6f\n" % wave(x, y)[1] for x, y in pts)
        for j in range(n):
            rows = []
            for i in range(n):
                a = j * k + i + 1
                b, c, d = a + 1, a + k + 1, a + k
                rows.append("f %d/%d/%d %d/%d/%d %d/%d/%d\nf %d/%d/%d %d/%d/%d %d/%d/%d\n"
                            % (a, a, a, b, b, b, c, c, c, a, a, a, c, c, c, d, d, d))
            f.writelines(rows)
    os.replace(path + ".part", path)


def write_stl(path, nx=1000, ny=500):
    """A binary STL of an nx x ny quad grid: 2 nx ny triangles, each with its facet normal."""
    def point(i, j):
        x, y = i / nx, j / ny
        return (x, y, wave(x, y)[0])
    with open(path + ".part", "wb") as f:
        f.write(b"abinitio benchmark grid".ljust(80, b" ") + struct.pack("<I", 2 * nx * ny))
        rec = struct.Struct("<12fH")
        for j in range(ny):
            rows = []
            for i in range(nx):
                a, b, c, d = point(i, j), point(i + 1, j), point(i + 1, j + 1), point(i, j + 1)
                rows.append(rec.pack(0, 0, 1, *a, *b, *c, 0))
                rows.append(rec.pack(0, 0, 1, *a, *c, *d, 0))
            f.write(b"".join(rows))
    os.replace(path + ".part", path)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    folder = sys.argv[1]
    os.makedirs(folder, exist_ok=True)
    for name, write in (("grid.obj", write_obj), ("grid.stl", write_stl)):
        path = os.path.join(folder, name)
        if not os.path.exists(path):
            write(path)
        print("%s: %.1f MB" % (path, os.path.getsize(path) / 1e6))


if __name__ == "__main__":
    main()
