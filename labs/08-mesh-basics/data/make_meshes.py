#!/usr/bin/env python3
"""Makes this folder's meshes (lab 08): python3 make_meshes.py, in this folder. Generated test
surfaces, since no Debian package ships a scanned one: a wavy sheet with two holes (sheet.ply),
a torus of quads (torus.obj), a bumpy ball with its top cut off (blob.ply) and a polyline
(polyline.obj). broken.obj is written by hand."""
import math


def ply(path, comment, verts, tris):
    with open(path, "w") as f:
        f.write("ply\nformat ascii 1.0\n")
        for c in comment:
            f.write("comment %s\n" % c)
        f.write("element vertex %d\nproperty float x\nproperty float y\nproperty float z\n" % len(verts))
        f.write("element face %d\nproperty list uchar int vertex_indices\nend_header\n" % len(tris))
        for v in verts:
            f.write("%.6f %.6f %.6f\n" % v)
        for t in tris:
            f.write("3 %d %d %d\n" % t)


def compact(verts, tris):
    """Drops the vertices no triangle uses, renumbering the rest in order."""
    used = sorted({i for t in tris for i in t})
    new = {old: k for k, old in enumerate(used)}
    return [verts[i] for i in used], [tuple(new[i] for i in t) for t in tris]


def sheet():
    nx, ny = 24, 16
    verts, tris = [], []
    for j in range(ny + 1):
        for i in range(nx + 1):
            x = -1.5 + 3.0 * i / nx + (0.04 * math.sin(7.3 * i + 3.1 * j) if 0 < i < nx else 0)
            y = -1.0 + 2.0 * j / ny
            verts.append((x, y, 0.15 * math.sin(2 * x) * math.cos(3 * y)))
    holes = [(-0.6, 0.1, 0.38), (0.75, -0.2, 0.3)]
    at = lambda i, j: j * (nx + 1) + i
    for j in range(ny):
        for i in range(nx):
            for t in ((at(i, j), at(i + 1, j), at(i + 1, j + 1)), (at(i, j), at(i + 1, j + 1), at(i, j + 1))):
                cx = sum(verts[k][0] for k in t) / 3
                cy = sum(verts[k][1] for k in t) / 3
                if any((cx - hx) ** 2 + (cy - hy) ** 2 < r * r for hx, hy, r in holes):
                    continue
                tris.append(t)
    verts, tris = compact(verts, tris)
    ply("sheet.ply", ["a wavy sheet with two holes: 3 boundary loops, Euler characteristic -1",
                      "made by make_meshes.py"], verts, tris)


def torus():
    nu, nv, R, r = 16, 8, 1.0, 0.4
    with open("torus.obj", "w") as f:
        f.write("# A torus of %d x %d quads: closed, genus 1, Euler characteristic 0 (make_meshes.py)\n" % (nu, nv))
        for i in range(nu):
            for j in range(nv):
                a, b = 2 * math.pi * i / nu, 2 * math.pi * j / nv
                f.write("v %.6f %.6f %.6f\n" % ((R + r * math.cos(b)) * math.cos(a), r * math.sin(b),
                                                 -(R + r * math.cos(b)) * math.sin(a)))
        at = lambda i, j: (i % nu) * nv + (j % nv) + 1
        for i in range(nu):
            for j in range(nv):
                f.write("f %d %d %d %d\n" % (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)))


def blob():
    t = (1 + 5 ** 0.5) / 2
    verts = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
             (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    tris = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2),
            (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5),
            (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    norm = lambda v: tuple(c / math.sqrt(sum(d * d for d in v)) for c in v)
    verts = [norm(v) for v in verts]
    for _ in range(4):
        mid, out = {}, []
        def m(a, b):
            key = (min(a, b), max(a, b))
            if key not in mid:
                verts.append(norm(tuple((p + q) / 2 for p, q in zip(verts[a], verts[b]))))
                mid[key] = len(verts) - 1
            return mid[key]
        for a, b, c in tris:
            ab, bc, ca = m(a, b), m(b, c), m(c, a)
            out += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        tris = out
    def bump(v):
        x, y, z = v
        s = 1 + 0.12 * math.sin(5 * x + 1) * math.sin(4 * y) * math.sin(3 * z + 2) + 0.05 * math.sin(9 * y)
        return (x * s, y * s * 0.9, z * s)
    verts = [bump(v) for v in verts]
    tris = [t for t in tris if sum(verts[k][1] for k in t) / 3 < 0.62]
    verts, tris = compact(verts, tris)
    ply("blob.ply", ["a bumpy ball with its top cut off: one boundary loop, Euler characteristic 1",
                     "made by make_meshes.py"], verts, tris)


def polyline():
    with open("polyline.obj", "w") as f:
        f.write("# Polylines for Task 08.1 (make_meshes.py): an open chain, a closed loop, and three\n"
                "# chains meeting at one vertex, in the plane z = 0\n")
        pts = [(-8, -4), (-6, 2), (-3, -1), (-1, 3),            # open chain 1-4
               (3, 3), (7, 4), (8, 0), (5, -1),                 # closed loop 5-8
               (0, -4), (-4, -7), (4, -7), (0, -1)]              # a Y: 9 is where three meet
        for x, y in pts:
            f.write("v %g %g 0\n" % (x, y))
        f.write("l 1 2 3 4\nl 5 6 7 8 5\nl 9 10\nl 9 11\nl 9 12\n")


sheet()
torus()
blob()
polyline()
