#!/usr/bin/env python3
"""Solids as CAD and printing exports write them: unit cubes (voxels) each written as its own
closed, outward-wound body on one lattice, so that cubes that touch share vertices, edges or
whole faces (the two sides of a wall between them), as a "multibody" export does.

    make_dirty_solids.py CASE OUT.off      (prints what repair should make of it: the sorted
                                            genus of each body, e.g. "0 0")
Cases:
  edge-cubes      two cubes sharing an edge                -> two cubes: 0 0
  vertex-cubes    two cubes sharing a vertex               -> 0 0
  face-cubes      two cubes sharing a face (a wall)        -> their union, a box: 0
  edge-ring       four cubes in a ring, each sharing an edge with the next -> 0 0 0 0
  face-ring       eight cubes around a hole, sharing faces -> a torus: 1
  ring-and-edge   the face ring and a cube on top of it sharing an edge with one -> 0 1
  doubled-wall    one cube with one of its squares written twice -> 0
  inside-out      edge-cubes with the second cube wound inside out -> 0 0
Every square is split along the diagonal from its lexicographically smallest corner, so that
the two sides of a wall are the same two triangles, wound oppositely.
"""
import sys

CASES = {
    "edge-cubes": ([(0, 0, 0), (1, 1, 0)], [0, 0]),
    "vertex-cubes": ([(0, 0, 0), (1, 1, 1)], [0, 0]),
    "face-cubes": ([(0, 0, 0), (1, 0, 0)], [0]),
    "edge-ring": ([(0, 0, 0), (1, 1, 0), (0, 2, 0), (-1, 1, 0)], [0, 0, 0, 0]),
    "face-ring": ([(x, y, 0) for x in range(3) for y in range(3) if (x, y) != (1, 1)], [1]),
    "ring-and-edge": ([(x, y, 0) for x in range(3) for y in range(3) if (x, y) != (1, 1)]
                      + [(0, -1, 1)], [0, 1]),
    "doubled-wall": ([(0, 0, 0)], [0]),
    "inside-out": ([(0, 0, 0), (1, 1, 0)], [0, 0]),
}


def cube_squares(x, y, z):
    """The six squares of the unit cube at (x, y, z), each as four corners counterclockwise
    seen from outside."""
    c = lambda i, j, k: (x + i, y + j, z + k)
    return [
        [c(0, 0, 0), c(0, 1, 0), c(1, 1, 0), c(1, 0, 0)],  # z = 0, normal -z
        [c(0, 0, 1), c(1, 0, 1), c(1, 1, 1), c(0, 1, 1)],  # z = 1, +z
        [c(0, 0, 0), c(1, 0, 0), c(1, 0, 1), c(0, 0, 1)],  # y = 0, -y
        [c(0, 1, 0), c(0, 1, 1), c(1, 1, 1), c(1, 1, 0)],  # y = 1, +y
        [c(0, 0, 0), c(0, 0, 1), c(0, 1, 1), c(0, 1, 0)],  # x = 0, -x
        [c(1, 0, 0), c(1, 1, 0), c(1, 1, 1), c(1, 0, 1)],  # x = 1, +x
    ]


def triangles(square):
    """The square's two triangles, split along the diagonal from its smallest corner."""
    s = min(range(4), key=lambda i: square[i])
    q = square[s:] + square[:s]
    return [(q[0], q[1], q[2]), (q[0], q[2], q[3])]


def main():
    case, out = sys.argv[1], sys.argv[2]
    cubes, genus = CASES[case]
    ids, verts, faces = {}, [], []

    def vid(p):
        if p not in ids:
            ids[p] = len(verts)
            verts.append(p)
        return ids[p]

    for i, cube in enumerate(cubes):
        for square in cube_squares(*cube):
            for t in triangles(square):
                if case == "inside-out" and i == 1:
                    t = t[::-1]
                faces.append(tuple(vid(p) for p in t))
    if case == "doubled-wall":
        faces += faces[:2]
    with open(out, "w") as f:
        f.write(f"OFF\n{len(verts)} {len(faces)} 0\n")
        for p in verts:
            f.write("%d %d %d\n" % p)
        for t in faces:
            f.write("3 %d %d %d\n" % t)
    print(" ".join(map(str, sorted(genus))))


if __name__ == "__main__":
    main()
