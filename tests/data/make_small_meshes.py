#!/usr/bin/env python3
"""Writes the generated meshes of tests/data: torus.obj (a 6 x 4 torus: 24 vertices, 48
triangles, genus 1) and sphere.off (an icosahedron subdivided twice onto the unit sphere:
162 vertices, 320 triangles, genus 0). Usage: make_small_meshes.py [DIR]"""
import math
import os
import sys


def torus(n=6, m=4, R=2.0, r=0.7):
    verts = [((R + r * math.cos(2 * math.pi * j / m)) * math.cos(2 * math.pi * i / n),
              (R + r * math.cos(2 * math.pi * j / m)) * math.sin(2 * math.pi * i / n),
              r * math.sin(2 * math.pi * j / m)) for i in range(n) for j in range(m)]
    faces = []
    for i in range(n):
        for j in range(m):
            a, b = i * m + j, ((i + 1) % n) * m + j
            c, d = ((i + 1) % n) * m + (j + 1) % m, i * m + (j + 1) % m
            faces += [(a, b, c), (a, c, d)]
    return verts, faces


def sphere(levels=2):
    t = (1 + math.sqrt(5)) / 2
    verts = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
             (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
             (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
             (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(levels):
        mid = {}

        def middle(a, b):
            key = (min(a, b), max(a, b))
            if key not in mid:
                verts.append(tuple((p + q) / 2 for p, q in zip(verts[a], verts[b])))
                mid[key] = len(verts) - 1
            return mid[key]
        faces = [f for a, b, c in faces
                 for f in ((a, middle(a, b), middle(c, a)), (b, middle(b, c), middle(a, b)),
                           (c, middle(c, a), middle(b, c)),
                           (middle(a, b), middle(b, c), middle(c, a)))]
    verts = [tuple(x / math.sqrt(sum(y * y for y in v)) for x in v) for v in verts]
    return verts, faces


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    v, f = torus()
    with open(os.path.join(out, "torus.obj"), "w") as o:
        o.writelines(f"v {x:.6f} {y:.6f} {z:.6f}\n" for x, y, z in v)
        o.writelines(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in f)
    v, f = sphere()
    with open(os.path.join(out, "sphere.off"), "w") as o:
        o.write(f"OFF\n{len(v)} {len(f)} 0\n")
        o.writelines(f"{x:.6f} {y:.6f} {z:.6f}\n" for x, y, z in v)
        o.writelines(f"3 {a} {b} {c}\n" for a, b, c in f)


if __name__ == "__main__":
    main()
