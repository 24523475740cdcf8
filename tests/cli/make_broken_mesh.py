#!/usr/bin/python3
"""Breaks a closed OFF mesh in one of the ways real scans and CAD exports are broken, for the
repair tests (tests/cli/repair_check.sh). Usage: make_broken_mesh.py CASE IN.off OUT

  deleted-face    one face removed (a hole of 3 edges)
  deleted-ring    the faces on the 2-ring of a vertex removed (a larger hole)
  seam            an OBJ whose faces around a vertex's 2-ring use their own copies of the
                  vertices on its rim (split vertices along a cut, as exporters write seams)
  duplicate-faces 5 faces written twice (one of them reversed)
  pinched         two copies of the mesh touching at one vertex, which both share
  dust            single triangles scattered beside the mesh (open components)
"""
import sys


def read_off(path):
    words = []
    with open(path) as f:
        for line in f:
            line = line.split('#')[0]
            words.extend(line.split())
    assert words[0] == 'OFF'
    nv, nf = int(words[1]), int(words[2])
    pos = 4
    verts = []
    for _ in range(nv):
        verts.append([float(w) for w in words[pos:pos + 3]])
        pos += 3
    faces = []
    for _ in range(nf):
        k = int(words[pos])
        poly = [int(w) for w in words[pos + 1:pos + 1 + k]]
        pos += 1 + k
        for i in range(1, k - 1):  # fans, as htloops reads polygons
            faces.append([poly[0], poly[i], poly[i + 1]])
    return verts, faces


def write_off(path, verts, faces):
    with open(path, 'w') as f:
        f.write('OFF\n%d %d 0\n' % (len(verts), len(faces)))
        for v in verts:
            f.write('%r %r %r\n' % tuple(v))
        for t in faces:
            f.write('3 %d %d %d\n' % tuple(t))


def write_obj(path, verts, faces):
    with open(path, 'w') as f:
        for v in verts:
            f.write('v %r %r %r\n' % tuple(v))
        for t in faces:
            f.write('f %d %d %d\n' % (t[0] + 1, t[1] + 1, t[2] + 1))


def ring_faces(faces, centre, rings):
    """Faces with a vertex within `rings` edges of `centre`, minus the outermost ring."""
    near = {centre}
    for _ in range(rings - 1):
        near |= {v for t in faces if set(t) & near for v in t}
    return [i for i, t in enumerate(faces) if set(t) & near]


def is_disk(faces, region):
    """Whether the faces `region` form a disk (connected, Euler characteristic 1): removing
    a region that is not (one around a thin wall, an annulus) removes topology that no hole
    filling can bring back."""
    vs = {v for i in region for v in faces[i]}
    es = {tuple(sorted((faces[i][k], faces[i][(k + 1) % 3]))) for i in region for k in range(3)}
    return len(vs) - len(es) + len(region) == 1


def disk_centre(faces):
    """The first vertex, from the middle of the face list on, whose 2-ring is a disk."""
    for i in list(range(len(faces) // 2, len(faces))) + list(range(len(faces) // 2)):
        if is_disk(faces, ring_faces(faces, faces[i][0], 2)):
            return faces[i][0]
    return faces[len(faces) // 2][0]


def split_seam(verts, faces, centre):
    """Gives the faces on the 2-ring of `centre` their own copies of the vertices on its rim
    (in place); returns the indices of those faces."""
    inner = set(ring_faces(faces, centre, 2))
    inner_vertices = {v for i in inner for v in faces[i]}
    outer_vertices = {v for i, t in enumerate(faces) if i not in inner for v in t}
    rim = sorted(inner_vertices & outer_vertices)
    copy = {}
    for v in rim:
        copy[v] = len(verts)
        verts.append(list(verts[v]))
    for i in inner:
        faces[i] = [copy.get(v, v) for v in faces[i]]
    return inner


def main():
    case, src, dst = sys.argv[1:4]
    verts, faces = read_off(src)
    centre = disk_centre(faces)
    if case == 'deleted-face':
        del faces[len(faces) // 2]
    elif case == 'deleted-ring':
        gone = set(ring_faces(faces, centre, 2))
        faces = [t for i, t in enumerate(faces) if i not in gone]
    elif case == 'seam':
        split_seam(verts, faces, centre)
        write_obj(dst, verts, faces)
        return
    elif case == 'duplicate-faces':
        step = len(faces) // 5
        extra = [list(faces[i * step]) for i in range(5)]
        extra[0].reverse()
        faces += extra
    elif case == 'pinched':
        # The copy is moved so that its lowest-x vertex lands on the original's highest-x
        # vertex; the copy uses the original's id there.
        hi = max(range(len(verts)), key=lambda v: (verts[v][0], v))
        lo = min(range(len(verts)), key=lambda v: (verts[v][0], v))
        shift = [verts[hi][d] - verts[lo][d] for d in range(3)]
        n = len(verts)
        verts += [[p[d] + shift[d] for d in range(3)] for p in verts]
        ids = [v + n if v != lo else hi for v in range(n)]
        faces += [[ids[v] for v in t] for t in faces]
    elif case == 'dust':
        lo = [min(p[d] for p in verts) for d in range(3)]
        size = max(max(p[d] for p in verts) - lo[d] for d in range(3))
        for k in range(4):
            base = len(verts)
            x = lo[0] - size * (0.5 + 0.1 * k)
            verts += [[x, lo[1], lo[2]], [x + 0.01 * size, lo[1], lo[2]],
                      [x, lo[1] + 0.01 * size, lo[2]]]
            faces.append([base, base + 1, base + 2])
    else:
        sys.exit('unknown case ' + case)
    write_off(dst, verts, faces)


if __name__ == '__main__':
    main()
