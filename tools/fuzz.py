#!/usr/bin/python3
"""Mutation fuzzer for the htloops command (issue 17).

Each case is made from a seed (a small torus, a double torus, an octahedron, two tori; a
solid-torus scalar volume) written in one of the formats htloops reads, then mutated:

  mesh       OFF, OBJ, PLY ascii / binary little and big endian, STL ascii / binary:
             geometric mutants (a flattened axis, two vertices swapped, a vertex moved onto
             another, NaN / huge / tiny coordinates, faces reversed, duplicated, removed, out
             of range), then byte and token mutants (numbers replaced by edge values, lines
             swapped, removed or repeated, header words changed, bits flipped, truncation)
  volume     NRRD (attached raw / ascii / gzip, detached .nhdr), MetaImage (.mha, .mhd with
             a .raw), NIfTI (.nii, .nii.gz, .hdr/.img), legacy VTK, headerless .raw: header
             fields replaced by edge values (sizes, types, encodings, spacings, directions,
             origins, data files), removed or repeated; NIfTI's binary fields
  cli        every subcommand with random options and values (in and out of range, NaN,
             huge, empty, not numbers) and outputs from a zoo of paths (new, existing,
             symbolic links, FIFOs, device nodes, folders, missing folders, names too long
             or with a newline, the input itself, another output of the run)

Each case runs the built binary in its own process group, with a timeout and a memory limit
(RLIMIT_AS), and is classified:

  ok, exit-N         exit 0 or a documented refusal (2..15, 17)
  crash-SIGNAME      killed by a signal (not ours)           } failures: the run exits 1,
  hang               still running at --timeout              } each failing case is saved
  exit-16            internal error (a bug), also "out of memory" under the limit
  exit-other         an exit code the README does not list
  stderr             a line not starting "htloops: ", a failure whose last line is not its
                     error, or (with -q) a failure that is not exactly one line
  destroyed          an input changed, or a pre-existing output changed by a failed run, or a
                     non-regular output (link, FIFO, device, folder) written through/replaced
  litter             a temporary .htloops.*.tmp left behind

A case is reproducible from (--seed, case number): `fuzz.py --htloops BIN --seed S --case N
--keep DIR` writes its files and prints its command. Python 3 standard library only.

usage: fuzz.py --htloops BIN [--runs N | --seconds S] [--seed S] [--jobs J] [--timeout T]
               [--memory-mb M] [--kinds mesh,volume,cli] [--save DIR] [--case N --keep DIR]
"""
import argparse
import gzip
import hashlib
import json
import math
import os
import random
import resource
import shutil
import signal
import stat
import struct
import sys
import tempfile
import time
import zlib

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DOCUMENTED_EXITS = {0, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 17}
OUTPUT_OPTIONS = ("--json", "--polyline", "--vtp", "--png", "--write-surface", "-o", "--output",
                  "--mrk-json")
FAILURES = ("crash", "hang", "exit-16", "exit-other", "stderr", "destroyed", "litter")

# ----------------------------------------------------------------------------- seeds


def torus(R=2.0, r=0.7, nu=10, nv=6, shift=(0.0, 0.0, 0.0)):
    V, F = [], []
    for i in range(nu):
        u = 2 * math.pi * i / nu
        for j in range(nv):
            v = 2 * math.pi * j / nv
            V.append([(R + r * math.cos(v)) * math.cos(u) + shift[0],
                      (R + r * math.cos(v)) * math.sin(u) + shift[1], r * math.sin(v) + shift[2]])
    for i in range(nu):
        for j in range(nv):
            a, b = i * nv + j, ((i + 1) % nu) * nv + j
            c, d = ((i + 1) % nu) * nv + (j + 1) % nv, i * nv + (j + 1) % nv
            F += [[a, b, c], [a, c, d]]
    return V, F


def octahedron():
    V = [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]]
    F = [[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]]
    return [list(map(float, p)) for p in V], F


def read_off(path):
    words = open(path).read().split()
    assert words[0] == "OFF"
    nv, nf = int(words[1]), int(words[2])
    at = 4
    V = [[float(w) for w in words[at + 3 * i: at + 3 * i + 3]] for i in range(nv)]
    at += 3 * nv
    F = []
    for _ in range(nf):
        k = int(words[at])
        F.append([int(w) for w in words[at + 1: at + 1 + k]])
        at += 1 + k
    return V, F


def mesh_seeds():
    seeds = {"torus": torus(), "octahedron": octahedron()}
    a, fa = torus(nu=8, nv=5)
    b, fb = torus(nu=8, nv=5, shift=(6.0, 0.0, 0.0))
    seeds["two_tori"] = (a + b, fa + [[i + len(a) for i in f] for f in fb])
    eight = os.path.join(REPO, "examples", "eight.off")
    if os.path.exists(eight):
        seeds["double_torus"] = read_off(eight)
    return seeds


def solid_torus_volume(nx=14, ny=14, nz=8):
    vals = bytearray()
    for z in range(nz):
        for y in range(ny):
            for x in range(nx):
                px, py, pz = x - (nx - 1) / 2, y - (ny - 1) / 2, (z - (nz - 1) / 2) * 1.5
                d = math.hypot(math.hypot(px, py) - nx / 4, pz)
                vals.append(200 if d < nx / 8 + 0.5 else 10)
    return (nx, ny, nz), bytes(vals)


# ----------------------------------------------------------------------------- edge values

INTERESTING_NUMBERS = ["0", "-0", "1", "-1", "2", "3", "255", "256", "65535", "65536",
                       "2147483647", "2147483648", "-2147483648", "4294967295", "4294967296",
                       "9223372036854775807", "9223372036854775808", "-9223372036854775809",
                       "18446744073709551616", "1e308", "-1e308", "1e309", "1e-308", "4.9e-324",
                       "1e-320", "nan", "NaN", "-nan", "inf", "-inf", "Infinity", "0x10", "1e",
                       "1.5", "-1.5", "3.0000000000000004", "1e15", "123456789012345678901234567890",
                       "", " ", "+", "-", ".", "a", "1,5", "1..2", "\x00", "#", "1#2"]


def interesting_number(rng):
    if rng.random() < 0.7:
        return rng.choice(INTERESTING_NUMBERS)
    return repr(rng.uniform(-1e6, 1e6)) if rng.random() < 0.5 else str(rng.randint(-10**6, 10**6))


INTERESTING_INT32 = [0, 1, 2, 3, 0x7F, 0x80, 0xFF, 0x100, 0x7FFF, 0x8000, 0xFFFF, 0x10000,
                     0x7FFFFFFF, 0x80000000, 0xFFFFFFFF, 0x40000000, 1000000, 100000000]

# ----------------------------------------------------------------------------- mesh writers


def fmt(x):
    return repr(float(x)) if isinstance(x, float) else str(x)


def write_off(V, F, rng):
    lines = ["OFF", "%d %d 0" % (len(V), len(F))]
    lines += [" ".join(fmt(c) for c in p) for p in V]
    lines += ["%d %s" % (len(f), " ".join(map(str, f))) for f in F]
    if rng.random() < 0.2:
        lines.insert(1, "# a comment")
    return ("\n".join(lines) + "\n").encode()


def write_obj(V, F, rng):
    lines = ["# fuzz"] + ["v " + " ".join(fmt(c) for c in p) for p in V]
    style = rng.randrange(4)
    if style == 1:
        lines += ["vt 0 0", "vn 0 0 1"]
    for f in F:
        if style == 0:
            lines.append("f " + " ".join(str(i + 1) for i in f))
        elif style == 1:
            lines.append("f " + " ".join("%d/1/1" % (i + 1) for i in f))
        elif style == 2:
            lines.append("f " + " ".join(str(i - len(V)) for i in f))  # negative ids
        else:
            lines.append("f " + " ".join("%d//1" % (i + 1) for i in f))
    if rng.random() < 0.2:
        lines.insert(rng.randrange(len(lines)), rng.choice(["g part", "o obj", "s 1", "usemtl m",
                                                            "mtllib x.mtl", "l 1 2"]))
    return ("\n".join(lines) + "\n").encode()


def write_ply(V, F, rng, binary=None):
    if binary is None:
        binary = rng.choice(["ascii", "binary_little_endian", "binary_big_endian"])
    coord = rng.choice(["float", "double", "float32", "float64"])
    count_t = rng.choice(["uchar", "uint8", "int", "ushort"])
    index_t = rng.choice(["int", "uint", "int32", "uint32", "ushort" if len(V) < 65536 else "int"])
    head = ["ply", "format %s 1.0" % binary, "comment fuzz",
            "element vertex %d" % len(V)] + ["property %s %s" % (coord, c) for c in "xyz"]
    extra = rng.random() < 0.3
    if extra:
        head.append("property uchar red")
    head += ["element face %d" % len(F), "property list %s %s vertex_indices" % (count_t, index_t),
             "end_header"]
    out = ("\n".join(head) + "\n").encode()
    if binary == "ascii":
        body = []
        for p in V:
            body.append(" ".join(fmt(c) for c in p) + (" 7" if extra else ""))
        for f in F:
            body.append("%d %s" % (len(f), " ".join(map(str, f))))
        return out + ("\n".join(body) + "\n").encode()
    e = "<" if binary == "binary_little_endian" else ">"
    cf = {"float": "f", "float32": "f", "double": "d", "float64": "d"}[coord]
    ct = {"uchar": "B", "uint8": "B", "int": "i", "ushort": "H"}[count_t]
    it = {"int": "i", "uint": "I", "int32": "i", "uint32": "I", "ushort": "H"}[index_t]
    chunks = [out]
    for p in V:
        if cf == "f":  # float32 overflows to infinity, as a C cast does
            p = [c if abs(c) < 3.4e38 or c != c else math.copysign(math.inf, c) for c in p]
        chunks.append(struct.pack(e + cf * 3, *p) + (b"\x07" if extra else b""))
    for f in F:
        chunks.append(struct.pack(e + ct + it * len(f), len(f), *[i % (1 << 16) if it == "H" else
                                                                   i % (1 << 31) for i in f]))
    return b"".join(chunks)


def triangles_of(F):
    for f in F:
        for k in range(1, len(f) - 1):
            yield f[0], f[k], f[k + 1]


def normal(a, b, c):
    u = [b[i] - a[i] for i in range(3)]
    v = [c[i] - a[i] for i in range(3)]
    return [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]


def vertex_of(V, i):
    return V[i] if 0 <= i < len(V) else [0.0, 0.0, 0.0]


def write_stl(V, F, rng, binary=None):
    if binary is None:
        binary = rng.random() < 0.5
    tris = [[vertex_of(V, i) for i in t] for t in triangles_of(F)]
    if not binary:
        lines = ["solid fuzz"]
        for a, b, c in tris:
            lines += ["facet normal " + " ".join(fmt(x) for x in normal(a, b, c)), "outer loop"]
            lines += ["vertex " + " ".join(fmt(x) for x in p) for p in (a, b, c)]
            lines += ["endloop", "endfacet"]
        lines.append("endsolid fuzz")
        return ("\n".join(lines) + "\n").encode()
    out = [b"binary fuzz".ljust(80, b" "), struct.pack("<I", len(tris))]
    for a, b, c in tris:
        values = [c if abs(c) < 3.4e38 or c != c else math.copysign(math.inf, c)
                  for c in normal(a, b, c) + a + b + c]
        out.append(struct.pack("<12fH", *values, 0))
    return b"".join(out)


MESH_FORMATS = {
    "off": ("off", write_off),
    "obj": ("obj", write_obj),
    "ply-ascii": ("ply", lambda V, F, r: write_ply(V, F, r, "ascii")),
    "ply-binary": ("ply", lambda V, F, r: write_ply(V, F, r, r.choice(["binary_little_endian",
                                                                       "binary_big_endian"]))),
    "stl-ascii": ("stl", lambda V, F, r: write_stl(V, F, r, False)),
    "stl-binary": ("stl", lambda V, F, r: write_stl(V, F, r, True)),
}

# ----------------------------------------------------------------------------- mesh mutants


def mutate_geometry(V, F, rng):
    """One geometric mutant of (V, F); returns the mutant and its name."""
    V = [list(p) for p in V]
    F = [list(f) for f in F]
    n = len(V)
    what = rng.choice(["flatten", "flatten-almost", "swap-vertices", "coincide", "nan", "inf",
                       "huge", "tiny", "scale-huge", "scale-tiny", "translate-far", "jitter",
                       "reverse-face", "duplicate-face", "remove-face", "index-out", "index-negative",
                       "repeat-vertex", "unreferenced", "overlap-copy", "quad", "none", "none"])
    i, j = rng.randrange(n), rng.randrange(n)
    if what == "flatten":
        axis = rng.randrange(3)
        for p in V:
            p[axis] = 0.0
    elif what == "flatten-almost":
        axis = rng.randrange(3)
        for p in V:
            p[axis] *= 1e-12
    elif what == "swap-vertices":
        V[i], V[j] = V[j], V[i]
    elif what == "coincide":
        V[i] = list(V[j]) if i != j else V[i]
    elif what in ("nan", "inf", "huge", "tiny"):
        V[i][rng.randrange(3)] = {"nan": float("nan"), "inf": rng.choice([1, -1]) * float("inf"),
                                  "huge": 1e300, "tiny": 5e-324}[what]
    elif what == "scale-huge":
        V = [[c * 1e300 for c in p] for p in V]
    elif what == "scale-tiny":
        V = [[c * 1e-300 for c in p] for p in V]
    elif what == "translate-far":
        V = [[c + 1e15 for c in p] for p in V]
    elif what == "jitter":
        V = [[c + rng.uniform(-1e-3, 1e-3) for c in p] for p in V]
    elif what == "reverse-face":
        F[rng.randrange(len(F))].reverse()
    elif what == "duplicate-face":
        F.append(list(F[rng.randrange(len(F))]))
    elif what == "remove-face":
        del F[rng.randrange(len(F))]
    elif what == "index-out":
        F[rng.randrange(len(F))][rng.randrange(3)] = n + rng.choice([0, 1, 1000, 2**31])
    elif what == "index-negative":
        F[rng.randrange(len(F))][rng.randrange(3)] = -rng.choice([1, 2, 2**31])
    elif what == "repeat-vertex":
        f = F[rng.randrange(len(F))]
        f[1] = f[0]
    elif what == "unreferenced":
        V.append([9.0, 9.0, 9.0])
    elif what == "overlap-copy":
        F = F + [[k + n for k in f] for f in F]
        V = V + [[c + 0.1 for c in p] for p in V]
    elif what == "quad":
        f = F.pop(rng.randrange(len(F)))
        F.append(f + [rng.randrange(n)])
    return V, F, what


def mutate_bytes(data, rng, text):
    """One byte- or token-level mutant of a file's contents."""
    if not data:
        return b"\x00", "empty"
    ops = ["bitflip", "byte", "insert", "delete", "duplicate", "truncate", "append", "int32"]
    if text:
        ops += ["token"] * 6 + ["line-swap", "line-delete", "line-duplicate", "line-insert",
                                "keyword", "crlf", "nul"]
    op = rng.choice(ops)
    b = bytearray(data)
    at = rng.randrange(len(b))
    if op == "bitflip":
        for _ in range(rng.randint(1, 8)):
            k = rng.randrange(len(b))
            b[k] ^= 1 << rng.randrange(8)
    elif op == "byte":
        b[at] = rng.choice([0, 0x0A, 0x0D, 0x20, 0x2D, 0x2E, 0x30, 0x39, 0x7F, 0x80, 0xFF])
    elif op == "insert":
        b[at:at] = bytes(rng.randrange(256) for _ in range(rng.randint(1, 16)))
    elif op == "delete":
        del b[at:at + rng.randint(1, 64)]
    elif op == "duplicate":
        k = rng.randint(1, 256)
        b[at:at] = b[at:at + k] * rng.randint(1, 4)
    elif op == "truncate":
        del b[at:]
    elif op == "append":
        b += rng.choice([b"\n", b"\x00" * 100, b"garbage\n", b"f 1 2 3\n", b"3 0 1 2\n", b"v 0 0 0\n"])
    elif op == "int32":
        k = rng.randrange(max(1, len(b) - 3))
        b[k:k + 4] = struct.pack(rng.choice("<>") + "I", rng.choice(INTERESTING_INT32))
    elif op == "token":
        s = b.decode("latin-1")
        tokens = s.split()
        if tokens:
            t = rng.randrange(len(tokens))
            pieces = s.split(tokens[t])
            # replace one occurrence (the k-th) of the token
            count = len(pieces) - 1
            if count > 0:
                k = rng.randrange(count)
                idx = -1
                for _ in range(k + 1):
                    idx = s.find(tokens[t], idx + 1)
                s = s[:idx] + interesting_number(rng) + s[idx + len(tokens[t]):]
        b = bytearray(s.encode("latin-1", "replace"))
    elif op.startswith("line"):
        lines = b.split(b"\n")
        i, j = rng.randrange(len(lines)), rng.randrange(len(lines))
        if op == "line-swap":
            lines[i], lines[j] = lines[j], lines[i]
        elif op == "line-delete":
            del lines[i]
        elif op == "line-duplicate":
            lines.insert(i, lines[j])
        else:
            lines.insert(i, rng.choice([b"", b"#", b"f", b"f 1", b"f 1 2 3 4 5 6 7 8 9",
                                        b"v 1 2", b"v 1 2 3 4", b"element vertex 9999999999",
                                        b"element face -1", b"property list uchar int x",
                                        b"end_header", b"OFF", b"solid", b"facet normal 0 0 0",
                                        b"endsolid", b"3 0 0 0", b"4 0 1 2 3",
                                        b"format binary_big_endian 1.0", b"\t\t", b"l 1 2 3"]))
        b = bytearray(b"\n".join(lines))
    elif op == "keyword":
        s = b.decode("latin-1")
        words = ["ply", "format", "element", "property", "list", "end_header", "vertex", "face",
                 "OFF", "solid", "facet", "vertex", "endloop", "f", "v", "uchar", "int", "float",
                 "double", "ascii", "binary_little_endian"]
        w = rng.choice(words)
        if w in s:
            s = s.replace(w, rng.choice(words + ["", "X", w.upper()]), 1)
        b = bytearray(s.encode("latin-1"))
    elif op == "crlf":
        b = bytearray(bytes(b).replace(b"\n", b"\r\n"))
    elif op == "nul":
        b[at] = 0
    return bytes(b), op


def make_mesh_case(rng, seeds, workdir):
    name = rng.choice(sorted(seeds))
    V, F = seeds[name]
    geometric = "none"
    if rng.random() < 0.5:
        V, F, geometric = mutate_geometry(V, F, rng)
    fmt_name = rng.choice(sorted(MESH_FORMATS))
    ext, writer = MESH_FORMATS[fmt_name]
    data = writer(V, F, rng)
    byte_op = "none"
    if geometric == "none" or rng.random() < 0.3:
        data, byte_op = mutate_bytes(data, rng, text=fmt_name in ("off", "obj", "ply-ascii",
                                                                  "stl-ascii") or rng.random() < 0.2)
    if rng.random() < 0.1:
        ext = ext.upper()
    path = os.path.join(workdir, "in." + ext)
    with open(path, "wb") as f:
        f.write(data)
    args = ["loops", path]
    if rng.random() < 0.35:
        args += ["--engine", rng.choice(["hantun", "linking", "dls"])]
    if rng.random() < 0.7:
        args.append("-q")
    args += ["--json", os.path.join(workdir, "out.json")]
    if rng.random() < 0.3:
        args += ["--polyline", os.path.join(workdir, "out.obj")]
    return args, "mesh:%s:%s:%s:%s" % (name, fmt_name, geometric, byte_op)


# ----------------------------------------------------------------------------- volumes

NRRD_TYPES = ["uchar", "uint8", "unsigned char", "short", "ushort", "int", "uint", "float",
              "double", "longlong", "ulonglong", "int64", "block", "complex", "char", "signed char"]


def nrrd_header(dims, encoding, data_file=None):
    fields = [("type", "uchar"), ("dimension", "3"), ("sizes", "%d %d %d" % dims),
              ("encoding", encoding), ("space", "left-posterior-superior"),
              ("space directions", "(1,0,0) (0,1,0) (0,0,1)"), ("space origin", "(0,0,0)")]
    if data_file:
        fields.append(("data file", data_file))
    return fields


def mutate_fields(fields, rng, choices):
    fields = list(fields)
    op = rng.choice(["value", "value", "value", "remove", "duplicate", "add"])
    if op == "remove" and fields:
        del fields[rng.randrange(len(fields))]
    elif op == "duplicate" and fields:
        fields.insert(rng.randrange(len(fields)), fields[rng.randrange(len(fields))])
    elif op == "add":
        key = rng.choice(sorted(choices))
        fields.append((key, choices[key](rng)))
    elif fields:
        k = rng.randrange(len(fields))
        key = fields[k][0]
        gen = choices.get(key)
        fields[k] = (key, gen(rng) if gen else interesting_number(rng))
    return fields, op


def triple(rng, sep=" ", paren=False):
    vals = [interesting_number(rng) if rng.random() < 0.5 else "1" for _ in range(3)]
    return ("(" + ",".join(vals) + ")") if paren else sep.join(vals)


def sizes(rng):
    return rng.choice(["2000 2000 2000", "100000 100000 100000", "0 0 0", "-1 14 8",
                       "4294967296 1 1", "65536 65536 1", "14 14", "14 14 8 2", "1 1 1",
                       "14 14 9", "14 14 7", "9223372036854775807 2 1"]) \
        if rng.random() < 0.7 else triple(rng)


def data_file_choice(workdir):
    return lambda rng: rng.choice(["data.raw", "/dev/zero", "/dev/null", "missing.raw", ".",
                                   "in.nhdr", "LIST", "data.raw.gz", "fifo.raw", "zero.raw",
                                   "data%d.raw 0 2 1"])


def volume_choices(workdir):
    return {
        "type": lambda r: r.choice(NRRD_TYPES),
        "dimension": lambda r: r.choice(["0", "1", "2", "3", "4", "16", "1000", "-1", "nan"]),
        "sizes": sizes,
        "encoding": lambda r: r.choice(["raw", "ascii", "text", "gzip", "gz", "bzip2", "hex", "zip"]),
        "endian": lambda r: r.choice(["big", "little", "middle"]),
        "space": lambda r: r.choice(["left-posterior-superior", "RAS", "3D-right-handed", "weird"]),
        "space directions": lambda r: " ".join(triple(r, paren=True) for _ in range(3))
        if r.random() < 0.6 else r.choice(["none none none", "(0,0,0) (0,0,0) (0,0,0)",
                                          "(1,0,0) (1,0,0) (0,0,1)", "(nan,0,0) (0,1,0) (0,0,1)"]),
        "space origin": lambda r: triple(r, paren=True),
        "spacings": lambda r: triple(r),
        "byte skip": lambda r: r.choice(["-1", "0", "1", "100000", "9223372036854775807"]),
        "line skip": lambda r: r.choice(["0", "1", "5", "-1", "100000"]),
        "kinds": lambda r: r.choice(["domain domain domain", "space space space", "vector domain domain",
                                     "RGB-color domain domain"]),
        "data file": data_file_choice(workdir),
    }


META_TYPES = ["MET_UCHAR", "MET_CHAR", "MET_SHORT", "MET_USHORT", "MET_INT", "MET_UINT",
              "MET_FLOAT", "MET_DOUBLE", "MET_LONG_LONG", "MET_ULONG_LONG", "MET_STRING",
              "MET_UCHAR_ARRAY", "MET_NONE", "MET_OTHER"]


def meta_choices():
    return {
        "NDims": lambda r: r.choice(["0", "1", "2", "3", "4", "100", "-1"]),
        "DimSize": sizes,
        "ElementType": lambda r: r.choice(META_TYPES),
        "ElementSpacing": lambda r: triple(r),
        "ElementSize": lambda r: triple(r),
        "Offset": lambda r: triple(r),
        "Position": lambda r: triple(r),
        "TransformMatrix": lambda r: " ".join(interesting_number(r) if r.random() < 0.3 else "0"
                                              for _ in range(9)),
        "BinaryData": lambda r: r.choice(["True", "False", "maybe"]),
        "BinaryDataByteOrderMSB": lambda r: r.choice(["True", "False"]),
        "CompressedData": lambda r: r.choice(["True", "False"]),
        "CompressedDataSize": lambda r: r.choice(["0", "1", "10", "99999999999", "-1"]),
        "ElementNumberOfChannels": lambda r: r.choice(["1", "2", "3", "0", "-1", "100000"]),
        "HeaderSize": lambda r: r.choice(["-1", "0", "10", "100000"]),
        "ElementDataFile": lambda r: r.choice(["LOCAL", "data.raw", "/dev/zero", "missing.raw",
                                               "LIST", "data%03d.raw 1 2 1", ".", "zero.raw",
                                               "fifo.raw"]),
    }


def nifti_header(dims, datatype=2, bitpix=8, vox_offset=352.0, magic=b"n+1\x00", big=False):
    e = ">" if big else "<"
    h = bytearray(348)
    struct.pack_into(e + "i", h, 0, 348)
    struct.pack_into(e + "8h", h, 40, 3, dims[0], dims[1], dims[2], 1, 1, 1, 1)
    struct.pack_into(e + "h", h, 70, datatype)
    struct.pack_into(e + "h", h, 72, bitpix)
    struct.pack_into(e + "8f", h, 76, 1, 1, 1, 1, 1, 1, 1, 1)
    struct.pack_into(e + "f", h, 108, vox_offset)
    struct.pack_into(e + "f", h, 112, 1.0)  # scl_slope
    struct.pack_into(e + "h", h, 252, 1)  # qform_code
    struct.pack_into(e + "h", h, 254, 1)  # sform_code
    struct.pack_into(e + "4f", h, 280, 1, 0, 0, 0)
    struct.pack_into(e + "4f", h, 296, 0, 1, 0, 0)
    struct.pack_into(e + "4f", h, 312, 0, 0, 1, 0)
    h[344:348] = magic
    return h


# (offset, struct format) of NIfTI-1 fields worth mutating
NIFTI_FIELDS = [(0, "i"), (40, "h"), (42, "h"), (44, "h"), (46, "h"), (48, "h"), (70, "h"),
                (72, "h"), (76, "f"), (80, "f"), (84, "f"), (88, "f"), (108, "f"), (112, "f"),
                (116, "f"), (252, "h"), (254, "h"), (256, "f"), (260, "f"), (264, "f"), (268, "f"),
                (272, "f"), (276, "f"), (280, "f"), (284, "f"), (296, "f"), (312, "f"), (324, "f")]
NIFTI_INTS = [0, 1, -1, 2, 3, 4, 7, 8, 16, 64, 128, 255, 256, 512, 768, 1024, 1280, 1536, 1792,
              2048, 2304, 32767, -32768, 2147483647]
NIFTI_FLOATS = [0.0, -0.0, 1.0, -1.0, 1e-30, 1e30, 3.4e38, float("nan"), float("inf"),
                -float("inf"), 352.0, 348.0, 1e9, 2.5]


def make_volume_case(rng, workdir):
    dims, data = solid_torus_volume()
    kind = rng.choice(["nrrd", "nrrd", "nhdr", "mha", "mha", "mhd", "nii", "nii", "nii.gz",
                       "hdr", "vtk", "raw"])
    with open(os.path.join(workdir, "data.raw"), "wb") as f:
        f.write(data)
    with open(os.path.join(workdir, "zero.raw"), "wb") as f:
        f.write(b"")
    os.mkfifo(os.path.join(workdir, "fifo.raw"))
    extra = []
    what = kind
    if kind in ("nrrd", "nhdr"):
        encoding = rng.choice(["raw", "ascii", "gzip"])
        fields = nrrd_header(dims, encoding, "data.raw" if kind == "nhdr" else None)
        if kind == "nhdr":
            encoding = "raw"
        op = "none"
        if rng.random() < 0.85:
            fields, op = mutate_fields(fields, rng, volume_choices(workdir))
        payload = data
        if encoding == "ascii":
            payload = (" ".join(map(str, data)) + "\n").encode()
        elif encoding == "gzip":
            payload = gzip.compress(data)
        header = "NRRD0004\n" + "".join("%s: %s\n" % kv for kv in fields) + "\n"
        blob = header.encode("latin-1", "replace") + (payload if kind == "nrrd" else b"")
        what += ":" + encoding + ":" + op
    elif kind in ("mha", "mhd"):
        fields = [("ObjectType", "Image"), ("NDims", "3"), ("DimSize", "%d %d %d" % dims),
                  ("ElementType", "MET_UCHAR"), ("ElementSpacing", "1 1 1"), ("Offset", "0 0 0"),
                  ("TransformMatrix", "1 0 0 0 1 0 0 0 1"), ("BinaryData", "True"),
                  ("BinaryDataByteOrderMSB", "False"), ("CompressedData", "False"),
                  ("ElementDataFile", "LOCAL" if kind == "mha" else "data.raw")]
        payload = data
        if kind == "mha" and rng.random() < 0.3:
            payload = zlib.compress(data)
            fields[9] = ("CompressedData", "True")
            fields.insert(10, ("CompressedDataSize", str(len(payload))))
        op = "none"
        if rng.random() < 0.85:
            fields, op = mutate_fields(fields, rng, meta_choices())
        # ElementDataFile must stay last: MetaImage reads the data right after it
        last = [kv for kv in fields if kv[0] == "ElementDataFile"]
        fields = [kv for kv in fields if kv[0] != "ElementDataFile"] + last[-1:]
        header = "".join("%s = %s\n" % kv for kv in fields)
        blob = header.encode("latin-1", "replace") + (payload if kind == "mha" else b"")
        what += ":" + op
    elif kind in ("nii", "nii.gz", "hdr"):
        big = rng.random() < 0.2
        h = nifti_header(dims, big=big, magic=b"ni1\x00" if kind == "hdr" else b"n+1\x00",
                         vox_offset=0.0 if kind == "hdr" else 352.0)
        op = "none"
        for _ in range(rng.randint(0, 3)):
            off, code = rng.choice(NIFTI_FIELDS)
            val = rng.choice(NIFTI_INTS) if code in "hi" else rng.choice(NIFTI_FLOATS)
            try:
                struct.pack_into((">" if big else "<") + code, h, off, val)
                op = "%d=%r" % (off, val)
            except struct.error:
                pass
        if kind == "hdr":
            blob = bytes(h)
            with open(os.path.join(workdir, "in.img"), "wb") as f:
                f.write(data)
        else:
            blob = bytes(h) + b"\x00" * 4 + data
            if kind == "nii.gz":
                blob = gzip.compress(blob)
        what += ":" + op
    elif kind == "vtk":
        head = ("# vtk DataFile Version 3.0\nfuzz\nBINARY\nDATASET STRUCTURED_POINTS\n"
                "DIMENSIONS %d %d %d\nSPACING 1 1 1\nORIGIN 0 0 0\nPOINT_DATA %d\n"
                "SCALARS s unsigned_char 1\nLOOKUP_TABLE default\n" % (dims + (len(data),)))
        blob = head.encode() + data
        what += ":plain"
    else:  # raw: the options describe the data
        blob = data
        dims_arg = [str(d) for d in dims]
        if rng.random() < 0.5:
            dims_arg[rng.randrange(3)] = interesting_number(rng)
        extra = ["--dims"] + dims_arg + ["--type", rng.choice(["uint8", "int8", "uint16", "float64",
                                                              "float32", "int64", "bogus", ""])]
        if rng.random() < 0.3:
            extra += ["--spacing", triple(rng)]
        if rng.random() < 0.3:
            extra += ["--origin", triple(rng)]
        if rng.random() < 0.3:
            extra += ["--endian", rng.choice(["big", "little", "x"])]
        what += ":" + " ".join(extra[1:4])
    if kind != "raw" and rng.random() < 0.25:
        blob, bop = mutate_bytes(blob, rng, text=kind not in ("nii", "nii.gz", "hdr"))
        what += ":" + bop
    path = os.path.join(workdir, "in." + kind)
    with open(path, "wb") as f:
        f.write(blob)
    args = ["loops", path, "--iso", rng.choice(["100", "100", "0.5", "nan", "1e308", "-5", "250"])]
    args += extra
    if rng.random() < 0.7:
        args.append("-q")
    args += ["--json", os.path.join(workdir, "out.json")]
    if rng.random() < 0.5:
        args += ["--write-surface", os.path.join(workdir, "surface." + rng.choice(["ply", "off", "obj"]))]
    if rng.random() < 0.3:
        args += ["--volume-complex", rng.choice(["auto", "grid", "tetgen", "delaunay"])]
    return args, "volume:" + what


# ----------------------------------------------------------------------------- CLI


def number_value(rng, lo, hi, integer):
    r = rng.random()
    if r < 0.4:
        v = rng.uniform(lo, hi) if not integer else rng.randint(int(lo), int(hi))
        return str(v)
    if r < 0.55:
        return str(rng.choice([lo, hi]))
    return interesting_number(rng)


def path_zoo(rng, workdir, ext, inputs, outputs):
    """An output path of a kind; creates what it needs. Returns the path."""
    kind = rng.choice(["new", "new", "new", "existing", "existing", "symlink", "dangling",
                       "fifo", "device", "folder", "missing-folder", "long", "newline", "input",
                       "other-output", "wrong-ext", "unicode", "dash", "empty", "dot-dot",
                       "hardlink-input", "proc"])
    base = os.path.join(workdir, "o%d" % rng.randrange(10**6))
    p = base + "." + ext
    if kind == "existing":
        with open(p, "w") as f:
            f.write("sentinel\n")
    elif kind == "symlink":
        target = base + ".target"
        with open(target, "w") as f:
            f.write("sentinel\n")
        os.symlink(target, p)
    elif kind == "dangling":
        os.symlink(base + ".nowhere", p)
    elif kind == "fifo":
        os.mkfifo(p)
    elif kind == "device":
        if os.geteuid() == 0:
            os.mknod(p, 0o666 | stat.S_IFCHR, os.makedev(1, 3))  # a copy of /dev/null
        else:
            os.mkfifo(p)
    elif kind == "folder":
        os.mkdir(p)
    elif kind == "missing-folder":
        p = os.path.join(workdir, "nofolder", "x." + ext)
    elif kind == "long":
        p = os.path.join(workdir, "L" * 300 + "." + ext)
    elif kind == "newline":
        p = base + "\nsecond line." + ext
    elif kind == "input" and inputs:
        p = rng.choice(inputs)
    elif kind == "other-output" and outputs:
        p = rng.choice(outputs)
    elif kind == "wrong-ext":
        p = base + rng.choice([".txt", "", ".json.bak", ".PNG", ".Obj"])
    elif kind == "unicode":
        p = base + "-\u00e9\u4e2d." + ext
    elif kind == "dash":
        p = os.path.join(workdir, "-x." + ext)
    elif kind == "empty":
        p = ""
    elif kind == "dot-dot" and inputs:
        p = os.path.join(workdir, "..", os.path.basename(workdir), os.path.basename(inputs[0]))
    elif kind == "hardlink-input" and inputs:
        p = base + "." + ext
        try:
            os.link(inputs[0], p)
        except OSError:
            pass
    elif kind == "proc":
        p = "/proc/htloops-fuzz." + ext
    return p


def input_zoo(rng, workdir, good_path):
    kind = rng.choices(["good", "missing", "folder", "fifo", "device", "symlink", "empty-name"],
                       weights=[20, 1, 1, 1, 1, 1, 1])[0]
    ext = os.path.splitext(good_path)[1]
    p = os.path.join(workdir, "input-%s%s" % (kind, ext))
    if kind == "good":
        return good_path
    if kind == "folder":
        os.mkdir(p)
    elif kind == "fifo":
        os.mkfifo(p)
    elif kind == "device":
        if os.geteuid() == 0:
            os.mknod(p, 0o666 | stat.S_IFCHR, os.makedev(1, 5))  # a copy of /dev/zero
        else:
            os.mkfifo(p)
    elif kind == "symlink":
        os.symlink(good_path, p)
    elif kind == "empty-name":
        return ""
    return p


def make_cli_case(rng, seeds, workdir):
    V, F = seeds[rng.choice(["torus", "two_tori", "octahedron", "torus"])]
    mesh = os.path.join(workdir, "m.off")
    with open(mesh, "wb") as f:
        f.write(write_off(V, F, rng))
    report = os.path.join(workdir, "r.json")
    loops = {"loops": [{"kind": "handle", "component": 0, "vertices": list(range(0, 60, 6))},
                       {"kind": "tunnel", "component": 0, "vertices": list(range(6))}]}
    if rng.random() < 0.4:
        loops["loops"][rng.randrange(2)]["vertices"] = rng.choice(
            [[], [0], [2**32], [-1], [0, 1], [0, 1, 2, 3], [0.5], ["a"], [2**64], [10**30],
             [0, 6, 12, 18, 24, 30, 36, 42, 48, 54, 0]])
    if rng.random() < 0.1:
        loops = rng.choice([[], {}, {"loops": 3}, {"loops": [3]}, {"features": [{"faces": [99999]}]}, None])
    with open(report, "w") as f:
        json.dump(loops, f)
    mesh_in = input_zoo(rng, workdir, mesh)
    inputs = [mesh] + ([mesh_in] if mesh_in and mesh_in != mesh else [])
    outputs = []

    def out(ext):
        p = path_zoo(rng, workdir, ext, inputs + [report], outputs)
        outputs.append(p)
        return p

    def num(lo, hi, integer=False):
        return number_value(rng, lo, hi, integer)

    sub = rng.choice(["loops", "loops", "loops", "classify", "features", "simplify", "render",
                      "view"])
    common = {"--threads": lambda: num(1, 8, True), "-q": None}
    table = {
        "loops": {"--json": lambda: out("json"), "--polyline": lambda: out("obj"),
                  "--vtp": lambda: out("vtp"), "--png": lambda: out("png"),
                  "--engine": lambda: rng.choice(["hantun", "linking", "dls", "x", ""]),
                  "--linking-roots": lambda: num(0, 50, True),
                  "--tetgen-timeout": lambda: num(0, 100),
                  "--no-perturb": None, "--no-geodesic": None, "--no-first-surface-loop": None,
                  "--no-shorten": None, "--delaunay": None,
                  "--volume-complex": lambda: rng.choice(["auto", "delaunay", "grid", "tetgen", "x"]),
                  "--tetgen-delaunay-recovery": lambda: rng.choice(["auto", "always", "never", "1"]),
                  "--geodesic-max-radius": lambda: num(0, 2),
                  "--geodesic-budget": lambda: num(0, 1000),
                  "--dls-collapse": lambda: rng.choice(["geodesic", "euclidean", "geodesic-dijkstra"]),
                  "--iso": lambda: num(-1, 1), "--write-surface": lambda: out("ply"),
                  "--dims": lambda: " ".join(num(1, 20, True) for _ in range(3)),
                  "--inside": lambda: rng.choice(["above", "below", "x"])},
        "classify": {"--json": lambda: out("json"),
                     "--engine": lambda: rng.choice(["exact", "linking", "dls", "hantun"])},
        "features": {"-o": lambda: out(rng.choice(["ply", "off", "obj", "stl"])),
                     "--json": lambda: out("json"), "--report": lambda: report,
                     "--ratio": lambda: num(0, 5), "--engine": lambda: rng.choice(["hantun", "linking"])},
        "simplify": {"-o": lambda: out(rng.choice(["ply", "off", "obj", "stl"])),
                     "--json": lambda: out("json"), "--genus0": None, "--handles": None,
                     "--tunnels": None, "--surface-loops": None,
                     "--count": lambda: num(-1, 3, True), "--max-length": lambda: num(-1, 10),
                     "--max-relative-length": lambda: num(-1, 1),
                     "--method": lambda: rng.choice(["surgery", "volume", "x"]),
                     "--offset": lambda: num(0, 1),
                     "--engine": lambda: rng.choice(["hantun", "linking"])},
        "render": {"-o": lambda: out("png"), "--report": lambda: report,
                   "--size": lambda: rng.choice(["64x48", "1x1", "0x0", "100000x100000", "x", "-5x3",
                                                 "64x48x2", "4294967296x1", "2000x2000"]),
                   "--view": lambda: rng.choice(["iso", "+x", "0,0,0", "nan,1,1", "1,2", "q"]),
                   "--background": lambda: rng.choice(["white", "#12345", "#zzzzzz", "transparent"]),
                   "--tube-pixels": lambda: num(0, 10),
                   "--loops": lambda: rng.choice(["all", "handles", "x"]), "--no-hidden": None},
        "view": {"-o": lambda: out("html"), "--report": lambda: report,
                 "--title": lambda: rng.choice(["t", "", "</script><b>", "\u00e9\n\t"])},
    }
    options = dict(table[sub])
    if sub not in ("render", "view"):
        options.update(common)
    args = [sub, mesh_in]
    if sub == "classify":
        args.append(report if rng.random() < 0.9 else out("json"))
    required = {"features": "-o", "simplify": "-o", "render": "-o", "view": "-o"}.get(sub)
    chosen = rng.sample(sorted(options), rng.randint(0, min(5, len(options))))
    if required and required not in chosen and rng.random() < 0.9:
        chosen.append(required)
    if sub in ("loops", "features", "simplify") and rng.random() < 0.5 and "-q" not in chosen:
        chosen.append("-q")
    if sub == "render" and "--size" not in chosen:
        args += ["--size", "64x48"]
    for opt in chosen:
        gen = options[opt]
        args.append(opt)
        if gen is not None:
            value = gen()
            args += value.split(" ") if opt == "--dims" else [value]
    if rng.random() < 0.05:
        args.insert(rng.randrange(1, len(args) + 1), rng.choice(["--jsn", "-x", "--", "extra", "-",
                                                                 "--threads=", "--help"]))
    if sub == "simplify" and rng.random() < 0.5:
        args.append("--surface-loops")  # keeps most simplify cases clear of TetGen
    return args, "cli:" + sub


# ----------------------------------------------------------------------------- running


def snapshot(paths):
    """What each existing path is: type, link target, content hash."""
    snap = {}
    for p in paths:
        if not p:
            continue
        try:
            st = os.lstat(p)
        except OSError:
            continue
        entry = {"mode": stat.S_IFMT(st.st_mode), "rdev": st.st_rdev}
        if stat.S_ISLNK(st.st_mode):
            entry["target"] = os.readlink(p)
        elif stat.S_ISREG(st.st_mode):
            with open(p, "rb") as f:
                entry["sha"] = hashlib.sha256(f.read()).hexdigest()
        snap[p] = entry
    return snap


def files_of(workdir):
    out = []
    for root, dirs, files in os.walk(workdir):
        for name in files + dirs:
            out.append(os.path.join(root, name))
    return out


def limit_child(memory_bytes):
    def f():
        os.setpgid(0, 0)
        resource.setrlimit(resource.RLIMIT_AS, (memory_bytes, memory_bytes))
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    return f


class Run:
    def __init__(self, number, args, what, workdir, binary, memory_bytes, timeout):
        self.number, self.args, self.what, self.workdir = number, args, what, workdir
        self.timeout = timeout
        # what the run reads (never to change) and the outputs it was asked to write
        self.inputs = {os.path.realpath(a) for a in args[1:3 if args[0] == "classify" else 2] if a}
        self.outputs = set()
        for i, a in enumerate(args[:-1]):
            if a == "--report":
                self.inputs.add(os.path.realpath(args[i + 1]))
            if a in OUTPUT_OPTIONS and args[i + 1]:
                self.outputs.add(os.path.abspath(args[i + 1]))
        self.before = snapshot(files_of(workdir))
        self.stdout = open(os.path.join(workdir, ".stdout"), "wb")
        self.stderr = open(os.path.join(workdir, ".stderr"), "wb")
        self.start = time.monotonic()
        self.pid = os.fork()
        if self.pid == 0:
            try:
                limit_child(memory_bytes)()
                os.dup2(self.stdout.fileno(), 1)
                os.dup2(self.stderr.fileno(), 2)
                devnull = os.open(os.devnull, os.O_RDONLY)
                os.dup2(devnull, 0)
                os.execv(binary, [binary] + args)
            finally:
                os._exit(127)
        self.status = None
        self.timed_out = False
        self.rusage = None

    def poll(self):
        pid, status, usage = os.wait4(self.pid, os.WNOHANG)
        if pid == 0:
            if time.monotonic() - self.start > self.timeout and not self.timed_out:
                self.timed_out = True
                os.killpg(self.pid, signal.SIGKILL)
            return False
        self.status, self.rusage = status, usage
        try:  # TetGen children left in the group, if any
            os.killpg(self.pid, signal.SIGKILL)
        except OSError:
            pass
        self.seconds = time.monotonic() - self.start
        self.stdout.close()
        self.stderr.close()
        return True

    def outcome(self):
        """(category, detail)."""
        err = open(os.path.join(self.workdir, ".stderr"), "rb").read().decode("utf-8", "replace")
        self.err = err
        if self.timed_out:
            return "hang", "still running after %g s" % self.timeout
        if os.WIFSIGNALED(self.status):
            sig = os.WTERMSIG(self.status)
            return "crash", "killed by " + signal.Signals(sig).name
        code = os.WEXITSTATUS(self.status)
        if code == 16:
            return "exit-16", err.strip().splitlines()[-1] if err.strip() else ""
        if code not in DOCUMENTED_EXITS:
            return "exit-other", "exit %d" % code
        lines = err.split("\n")
        if lines and lines[-1] == "":
            lines.pop()
        quiet = "-q" in self.args or "--quiet" in self.args
        help_asked = "--help" in self.args or "-h" in self.args
        if not help_asked:
            for line in lines:
                if not line.startswith("htloops: "):
                    return "stderr", "a line not from htloops: %r" % line[:200]
            if code != 0:
                if not lines or lines[-1].startswith("htloops: warning:"):
                    return "stderr", "failure without an error line"
                if quiet and len(lines) != 1 and self.args[0] in ("loops", "features", "simplify",
                                                                  "classify"):
                    return "stderr", "-q failure with %d lines" % len(lines)
        after = snapshot(files_of(self.workdir))
        for p, entry in self.before.items():
            if os.path.basename(p) in (".stdout", ".stderr"):
                continue
            now = after.get(p)
            is_output = p in self.outputs and os.path.realpath(p) not in self.inputs
            regular = entry["mode"] == stat.S_IFREG
            if is_output and regular and code == 0:
                continue  # a successful run may replace a regular output
            if now != entry:
                return "destroyed", "%s %s" % (p, "removed" if now is None else "changed")
        for p in after:
            if os.path.basename(p).startswith(".htloops.") and p.endswith(".tmp"):
                return "litter", p
        return ("ok" if code == 0 else "exit-%d" % code), ""


def make_case(seed, number, seeds, workdir, kinds):
    rng = random.Random("%d:%d" % (seed, number))
    kind = rng.choice(kinds)
    if kind == "mesh":
        args, what = make_mesh_case(rng, seeds, workdir)
    elif kind == "volume":
        args, what = make_volume_case(rng, workdir)
    else:
        args, what = make_cli_case(rng, seeds, workdir)
    return [x.replace("\x00", "") for x in args], what  # no NUL in a command line


def shell_quote(a):
    if a and all(c.isalnum() or c in "-_./=:,+" for c in a):
        return a
    return "'" + a.replace("'", "'\\''") + "'"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--htloops", required=True)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--runs", type=int, default=0, help="cases to run (cases 0..N-1)")
    ap.add_argument("--seconds", type=float, default=0, help="or run cases until this much time")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=60, help="seconds per case before it is a hang")
    ap.add_argument("--memory-mb", type=int, default=2048, help="RLIMIT_AS of each case")
    ap.add_argument("--kinds", default="mesh,volume,cli")
    ap.add_argument("--save", help="copy each failing case's files here")
    ap.add_argument("--case", type=int, help="make only this case")
    ap.add_argument("--keep", help="with --case: write its files here and run it")
    ap.add_argument("--verbose", action="store_true", help="a line per case")
    a = ap.parse_args()
    binary = os.path.abspath(a.htloops)
    if not os.access(binary, os.X_OK):
        print("fuzz.py: %s is not an executable" % binary, file=sys.stderr)
        return 2
    kinds = a.kinds.split(",")
    seeds = mesh_seeds()
    memory = a.memory_mb << 20
    if a.case is not None:
        workdir = os.path.abspath(a.keep or tempfile.mkdtemp(prefix="htloops-fuzz-"))
        os.makedirs(workdir, exist_ok=True)
        args, what = make_case(a.seed, a.case, seeds, workdir, kinds)
        print(what)
        print(" ".join(shell_quote(x) for x in [binary] + args))
        r = Run(a.case, args, what, workdir, binary, memory, a.timeout)
        while not r.poll():
            time.sleep(0.02)
        cat, detail = r.outcome()
        print(cat, detail, "%.2f s" % r.seconds)
        sys.stdout.write(r.err)
        return 0 if cat not in FAILURES else 1
    if not a.runs and not a.seconds:
        a.runs = 200
    root = tempfile.mkdtemp(prefix="htloops-fuzz-")
    counts, failures, slowest, peak_rss = {}, [], (0.0, None), 0
    running, number, start = [], 0, time.monotonic()

    def more():
        if a.runs:
            return number < a.runs
        return time.monotonic() - start < a.seconds

    while running or more():
        while len(running) < a.jobs and more():
            workdir = os.path.join(root, "case%d" % number)
            os.mkdir(workdir)
            args, what = make_case(a.seed, number, seeds, workdir, kinds)
            running.append(Run(number, args, what, workdir, binary, memory, a.timeout))
            number += 1
        time.sleep(0.01)
        for r in list(running):
            if not r.poll():
                continue
            running.remove(r)
            cat, detail = r.outcome()
            key = cat if cat in FAILURES else cat
            counts[key] = counts.get(key, 0) + 1
            peak_rss = max(peak_rss, r.rusage.ru_maxrss)
            if r.seconds > slowest[0]:
                slowest = (r.seconds, r.number)
            if a.verbose:
                print("case %d %s %s %.2fs %s" % (r.number, r.what, cat, r.seconds, detail), flush=True)
            if cat in FAILURES:
                failures.append((r.number, r.what, cat, detail, r.err.strip()[-300:]))
                print("FAIL case %d (%s): %s %s" % (r.number, r.what, cat, detail), flush=True)
                if a.save:
                    dest = os.path.join(a.save, "seed%d-case%d" % (a.seed, r.number))
                    shutil.copytree(r.workdir, dest, symlinks=True, dirs_exist_ok=True,
                                    ignore_dangling_symlinks=True,
                                    copy_function=lambda s, d: shutil.copy2(s, d) if os.path.isfile(s) and not os.path.islink(s) else None)
                    with open(os.path.join(dest, "case.txt"), "w") as f:
                        f.write("%s\n%r\n%s %s\n" % (r.what, r.args, cat, detail))
            else:
                shutil.rmtree(r.workdir, ignore_errors=True)
    shutil.rmtree(root, ignore_errors=True)
    total = sum(counts.values())
    print("htloops fuzz: seed %d, %d cases in %.0f s (jobs %d, timeout %g s, RLIMIT_AS %d MB)"
          % (a.seed, total, time.monotonic() - start, a.jobs, a.timeout, a.memory_mb))
    print("%-14s %7s" % ("outcome", "cases"))

    def order(k):
        if k == "ok":
            return (0, 0)
        if k.startswith("exit-") and k[5:].isdigit() and k != "exit-16":
            return (1, int(k[5:]))
        return (2, k)
    for k in sorted(counts, key=order):
        print("%-14s %7d%s" % (k, counts[k], "   FAILURE" if k in FAILURES else ""))
    print("slowest case %s: %.1f s; peak RSS %.0f MB" % (slowest[1], slowest[0], peak_rss / 1024))
    if failures:
        print("%d failing cases (reproduce: fuzz.py --htloops BIN --seed %d --case N --keep DIR)"
              % (len(failures), a.seed))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
