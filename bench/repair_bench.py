#!/usr/bin/python3
"""Repair at scale (issue 18): broken copies of large meshes, repaired by `htloops repair` and
by `htloops loops --repair`, each timed as a whole process under /usr/bin/time -v.

usage: bench/repair_bench.py [--htloops build/htloops] [--meshes PATH ...]
                             [--cases none deleted-face ... many] [--no-loops] [--repeat 1]
                             [--work DIR]

Each mesh (by default ../shared/data/good/oded__skull.obj, 100k faces, and
derived__Teapot_subdiv2.ply, 1M faces) is written as OFF by `htloops repair` (a closed mesh
comes out unchanged) and broken in each way of tests/cli/make_broken_mesh.py (deleted-face,
deleted-ring, seam, duplicate-faces, pinched, dust), plus "many": a seam, 1000 one-face holes
and 1000 duplicate faces (every other one reversed) at once; "none" is the unbroken OFF. Then
`htloops repair IN -o OUT.off --json` and `htloops loops IN --repair --json -q` run on each
(dust with --min-faces 2, as in tests/cli/repair_check.sh). --work keeps the broken meshes there
and reuses them on the next run (making them takes a minute at 1M faces).

Columns: mesh, faces of the broken input, breakage, command, wall seconds (median over
--repeat runs, all runs last), peak RSS in MB (of that run), what repair changed (its
nonzero counts), and genus after / want (the original's; twice it for pinched, whose input
is two copies). Not a test: nothing here asserts.
"""
import argparse
import json
import os
import random
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
DATA = os.path.join(ROOT, "..", "shared", "data", "good")
sys.path.insert(0, os.path.join(ROOT, "tests", "cli"))
import make_broken_mesh  # noqa: E402

CASES = ["none", "deleted-face", "deleted-ring", "seam", "duplicate-faces", "pinched", "dust",
         "many"]


def write_many(src, dst, holes=1000, duplicates=1000):
    """A seam (make_broken_mesh's), `holes` one-face holes and `duplicates` duplicate faces,
    the holes' and duplicates' faces apart from each other and from the seam: no two holes
    share a vertex (that would pinch it), so each is a disk of three edges."""
    verts, faces = make_broken_mesh.read_off(src)
    centre = make_broken_mesh.disk_centre(faces)
    taken = {v for i in make_broken_mesh.ring_faces(faces, centre, 2) for v in faces[i]}
    inner = make_broken_mesh.split_seam(verts, faces, centre)
    rng = random.Random(18)
    order = list(range(len(faces)))
    rng.shuffle(order)
    deleted, copied = set(), []
    for i in order:
        if len(deleted) == holes and len(copied) == duplicates:
            break
        if i in inner or taken & set(faces[i]):
            continue
        if len(deleted) < holes:
            deleted.add(i)
            taken |= set(faces[i])
        elif len(copied) < duplicates:
            copied.append(i)
    extra = [list(faces[i]) for i in copied]
    for k in range(0, len(extra), 2):
        extra[k].reverse()
    faces = [t for i, t in enumerate(faces) if i not in deleted] + extra
    make_broken_mesh.write_obj(dst, verts, faces)


def timed(cmd):
    """Runs cmd under /usr/bin/time -v: (exit code, wall seconds, peak RSS MB, stderr less
    time's lines)."""
    r = subprocess.run(["/usr/bin/time", "-v"] + cmd, capture_output=True, text=True)
    wall, rss = float("nan"), float("nan")
    kept = []
    for line in r.stderr.splitlines():
        m = re.search(r"Elapsed \(wall clock\) time .*: (?:(\d+):)?(\d+):([\d.]+)$", line)
        if m:
            wall = int(m.group(1) or 0) * 3600 + int(m.group(2)) * 60 + float(m.group(3))
            continue
        m = re.search(r"Maximum resident set size \(kbytes\): (\d+)", line)
        if m:
            rss = int(m.group(1)) / 1024.0
            continue
        if not line.startswith("\t") and not line.startswith("Command exited"):
            kept.append(line)
    return r.returncode, wall, rss, "\n".join(kept)


def changes(repair):
    skip = {"weld_tolerance", "max_hole_edges", "min_faces", "changed"}
    return ", ".join("%s %d" % (k, v) for k, v in repair.items() if k not in skip and v)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--htloops", default=os.path.join(ROOT, "build", "htloops"))
    ap.add_argument("--meshes", nargs="+", default=[
        os.path.join(DATA, "oded__skull.obj"), os.path.join(DATA, "derived__Teapot_subdiv2.ply")])
    ap.add_argument("--cases", nargs="+", default=CASES, choices=CASES)
    ap.add_argument("--no-loops", action="store_true", help="time `htloops repair` only")
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--work", help="keep (and reuse) the broken meshes in this folder")
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        work = a.work or tmp
        os.makedirs(work, exist_ok=True)
        rows = []
        for mesh in a.meshes:
            name = os.path.splitext(os.path.basename(mesh))[0]
            original = os.path.join(work, name + ".off")
            info = os.path.join(work, name + ".json")
            if not (os.path.exists(original) and os.path.exists(info)):
                subprocess.run([a.htloops, "repair", mesh, "-o", original, "--json", info],
                               check=True, capture_output=True)
            genus = json.load(open(info))["output"]["genus"]
            for case in a.cases:
                ext = "obj" if case in ("seam", "many") else "off"
                broken = original if case == "none" else os.path.join(
                    work, "%s.%s.%s" % (name, case, ext))
                if not os.path.exists(broken):
                    if case == "many":
                        write_many(original, broken)
                    else:
                        subprocess.run([sys.executable, make_broken_mesh.__file__, case,
                                        original, broken], check=True)
                faces = face_count(broken)
                flags = ["--min-faces", "2"] if case == "dust" else []
                want = 2 * genus if case == "pinched" else genus
                out = os.path.join(tmp, "out")
                commands = [("repair", [a.htloops, "repair", broken, "-o", out + ".off",
                                        "--json", out + ".json"] + flags)]
                if not a.no_loops:
                    commands.append(("loops --repair", [a.htloops, "loops", broken, "--repair",
                                                        "--json", out + ".json", "-q"] + flags))
                for what, cmd in commands:
                    runs = []
                    for _ in range(a.repeat):
                        code, wall, rss, err = timed(cmd)
                        if code != 0:
                            runs = None
                            break
                        runs.append((wall, rss))
                    if runs is None:
                        rows.append([name, str(faces), case, what,
                                     "exit %d: %s" % (code, err.strip().splitlines()[-1:])])
                        continue
                    j = json.load(open(out + ".json"))
                    after = j["output"]["genus"] if what == "repair" else j["genus"]
                    runs_sorted = sorted(runs)
                    wall, rss = runs_sorted[len(runs) // 2]
                    rows.append([name, str(faces), case, what, "%.2f" % wall, "%.0f" % rss,
                                 changes(j["repair"]) or "none", "%d / %d" % (after, want),
                                 " ".join("%.2f" % w for w, _ in runs)])
                    print("  " + " | ".join(rows[-1]), file=sys.stderr, flush=True)
        header = ["mesh", "faces", "breakage", "command", "seconds", "peak MB",
                  "repair changed", "genus after / want", "all runs"]
        print("| " + " | ".join(header) + " |")
        print("|" + "---|" * len(header))
        for r in rows:
            print("| " + " | ".join(r) + " |")


def face_count(path):
    """Triangles of an OFF (its header) or an OBJ (its f lines; make_broken_mesh writes
    triangles only)."""
    with open(path) as f:
        if path.endswith(".off"):
            f.readline()
            return int(f.readline().split()[1])
        return sum(1 for line in f if line.startswith("f "))


if __name__ == "__main__":
    main()
