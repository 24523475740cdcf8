#!/usr/bin/python3
"""A plate of unit cubes with a k x k grid of square holes: a closed surface of genus k^2.

usage: gen_holey_plate.py K OUT.off [--jitter J]

The plate is (2k+1) x (2k+1) x 1 cubes; the cell (i, j) is a hole when i and j are both
odd. Every face is a unit square split into two triangles, so faces are coplanar with
their neighbours and vertices collinear along every edge of the plate (exact degeneracies
for the engines' predicates); --jitter moves each vertex by up to J (seeded) instead.
Faces are wound outward. Prints the genus, vertices and triangles.
"""
import random
import sys


def plate(k):
    n = 2 * k + 1
    filled = lambda x, y, z: z == 0 and 0 <= x < n and 0 <= y < n and not (x % 2 and y % 2)
    ids, V, F = {}, [], []

    def vid(p):
        if p not in ids:
            ids[p] = len(V)
            V.append(p)
        return ids[p]

    for x in range(n):
        for y in range(n):
            if not filled(x, y, 0):
                continue
            for axis in range(3):
                for side in (0, 1):
                    nb = [x, y, 0]
                    nb[axis] += 1 if side else -1
                    if filled(*nb):
                        continue
                    a, b = (axis + 1) % 3, (axis + 2) % 3
                    corners = []
                    for du, dv in ((0, 0), (1, 0), (1, 1), (0, 1)):
                        c = [x, y, 0]
                        c[axis] += side
                        c[a] += du
                        c[b] += dv
                        corners.append(vid(tuple(c)))
                    q = corners if side else corners[::-1]
                    F.append((q[0], q[1], q[2]))
                    F.append((q[0], q[2], q[3]))
    return V, F


def main():
    args = sys.argv[1:]
    jitter = 0.0
    if "--jitter" in args:
        i = args.index("--jitter")
        jitter = float(args[i + 1])
        del args[i:i + 2]
    if len(args) != 2:
        sys.exit(__doc__)
    k, out = int(args[0]), args[1]
    V, F = plate(k)
    rng = random.Random(1)
    with open(out, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(V), len(F)))
        for p in V:
            f.write("%.17g %.17g %.17g\n" % tuple(c + (rng.uniform(-jitter, jitter) if jitter else 0)
                                                  for c in p))
        for t in F:
            f.write("3 %d %d %d\n" % t)
    print("genus %d, %d vertices, %d triangles" % (k * k, len(V), len(F)))


if __name__ == "__main__":
    main()
