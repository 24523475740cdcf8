#!/usr/bin/env python3
"""Inputs that no face-by-face repair can mend, as real files have them: bodies of one file
that overlap (each closed, together self-intersecting) and a surface among loose triangles.

    make_overlapping_solids.py CASE OUT.off    (prints the genus the solid they mean has)
Cases:
  overlapping-tori   two tori side by side whose solids overlap -> their union: genus 2
  sphere-in-torus    a sphere through the tube of a torus       -> the union: genus 1
  torus-in-soup      a torus among 100 loose triangles           -> the torus: genus 1
"""
import math
import random
import sys
from pathlib import Path


sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "data"))
import make_small_meshes  # noqa: E402  (tests/data: the torus and the sphere)


def moved(body, scale, dx, dy, dz=0.0):
    verts, faces = body
    return [(scale * x + dx, scale * y + dy, scale * z + dz) for x, y, z in verts], faces


def torus(R, r, cx, cy):
    return moved(make_small_meshes.torus(n=48, m=24, R=R, r=r), 1.0, cx, cy)


def sphere(radius, cx, cy, cz):
    return moved(make_small_meshes.sphere(levels=3), radius, cx, cy, cz)


def joined(*bodies):
    verts, faces = [], []
    for v, f in bodies:
        base = len(verts)
        verts += v
        faces += [tuple(base + i for i in t) for t in f]
    return verts, faces


def main():
    case, out = sys.argv[1], sys.argv[2]
    if case == "overlapping-tori":
        (verts, faces), genus = joined(torus(1.5, 0.5, 0, 0), torus(1.5, 0.5, 2.4, 0)), 2
    elif case == "sphere-in-torus":
        (verts, faces), genus = joined(torus(1.5, 0.5, 0, 0), sphere(0.8, 1.5, 0, 0)), 1
    elif case == "torus-in-soup":
        rng = random.Random(7)
        soup = ([], [])
        for k in range(100):
            # a small triangle on a sphere of radius 4 around the torus, away from it
            t, u = math.acos(rng.uniform(-1, 1)), rng.uniform(0, 2 * math.pi)
            c = (4 * math.sin(t) * math.cos(u), 4 * math.sin(t) * math.sin(u), 4 * math.cos(t))
            base = len(soup[0])
            soup[0].extend([c, (c[0] + 0.1, c[1], c[2]), (c[0], c[1] + 0.1, c[2])])
            soup[1].append((base, base + 1, base + 2))
        (verts, faces), genus = joined(torus(1.5, 0.5, 0, 0), soup), 1
    else:
        sys.exit(f"unknown case {case}")
    with open(out, "w") as f:
        f.write(f"OFF\n{len(verts)} {len(faces)} 0\n")
        for p in verts:
            f.write("%.9g %.9g %.9g\n" % p)
        for t in faces:
            f.write("3 %d %d %d\n" % t)
    print(genus)


if __name__ == "__main__":
    main()
