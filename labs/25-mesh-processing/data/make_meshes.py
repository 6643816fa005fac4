#!/usr/bin/env python3
"""Writes lab 25's mesh files (run from this folder; the files are committed):
  bumpy.obj  the icosahedron split 4 times onto the unit sphere (2562 vertices, 5120 triangles),
             each point moved along its normal by 0.15 sin(4 around) sin(3 up): shapes.h's
             bumpySphere(4), the driver's default mesh and the QEM tests' input
  plate.obj  a plate of 5 x 3 unit cubes, one thick, with cubes (1, 1) and (3, 1) taken out:
             a closed surface of genus 2 (shapes.h's plate(5, 3, {{1, 1}, {3, 1}}))
"""
import math


def icosphere(levels):
    t = (1 + math.sqrt(5)) / 2
    ps = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
          (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    norm = lambda p: tuple(c / math.sqrt(sum(x * x for x in p)) for c in p)
    ps = [norm(p) for p in ps]
    tris = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
            (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
            (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(levels):
        mid = {}

        def middle(a, b):
            k = (min(a, b), max(a, b))
            if k not in mid:
                ps.append(norm(tuple(x + y for x, y in zip(ps[a], ps[b]))))
                mid[k] = len(ps) - 1
            return mid[k]
        finer = []
        for (a, b, c) in tris:
            ab, bc, ca = middle(a, b), middle(b, c), middle(c, a)
            finer += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        tris = finer
    return ps, tris


def bumpy(levels, height=0.15):
    ps, tris = icosphere(levels)
    out = []
    for (x, y, z) in ps:
        around, up = math.atan2(y, x), math.acos(max(-1.0, min(1.0, z)))
        s = 1 + height * math.sin(4 * around) * math.sin(3 * up)
        out.append((x * s, y * s, z * s))
    return out, tris


def plate(w, h, holes):
    solid = lambda x, y, z: z == 0 and 0 <= x < w and 0 <= y < h and (x, y) not in holes
    ps, index, tris = [], {}, []

    def vertex(p):
        if p not in index:
            ps.append(p)
            index[p] = len(ps) - 1
        return index[p]
    for x in range(w):
        for y in range(h):
            if not solid(x, y, 0):
                continue
            for axis in range(3):
                for side in (-1, 1):
                    n = [0, 0, 0]
                    n[axis] = side
                    if solid(x + n[0], y + n[1], n[2]):
                        continue
                    u, v = (axis + 1) % 3, (axis + 2) % 3
                    base = [x, y, 0]
                    if side > 0:
                        base[axis] += 1
                    du, dv = [0, 0, 0], [0, 0, 0]
                    du[u], dv[v] = 1, 1
                    add = lambda p, q: tuple(a + b for a, b in zip(p, q))
                    c = [tuple(base), add(base, du), add(add(base, du), dv), add(base, dv)]
                    if side < 0:
                        c[1], c[3] = c[3], c[1]
                    a, b, cc, d = (vertex(q) for q in c)
                    tris += [(a, b, cc), (a, cc, d)]
    return ps, tris


def write(name, ps, tris, comment):
    with open(name, "w") as f:
        f.write(f"# {comment}\n# written by make_meshes.py\n")
        for p in ps:
            f.write("v %.9g %.9g %.9g\n" % p)
        for t in tris:
            f.write("f %d %d %d\n" % tuple(i + 1 for i in t))


if __name__ == "__main__":
    write("bumpy.obj", *bumpy(4), "a bumpy sphere: 2562 vertices, 5120 triangles, genus 0")
    write("plate.obj", *plate(5, 3, {(1, 1), (3, 1)}), "a plate with two holes: genus 2")
