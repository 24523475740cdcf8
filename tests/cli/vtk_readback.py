#!/usr/bin/env python3
"""Reads the loops of `htloops loops --vtp --polyline` back with VTK's own readers
(Debian's python3-vtk9, as ParaView and 3D Slicer would) and checks them against the JSON
report: one closed polyline per loop through the report's vertices, its length the
report's, cell data kind and component; the OBJ with one segment per `l` line. And the
PLY of `htloops features` with vtkPLYReader: vertex and face colours (RGB, 3 unsigned
chars each, one per vertex and per face), feature faces green (handles) or red (tunnels),
each vertex coloured as a feature face around it or grey.

usage: vtk_readback.py HTLOOPS OUT_DIR MESH...   (exit 77 when VTK's Python module is missing)
"""
import json
import math
import os
import subprocess
import sys

try:
    from vtkmodules.vtkCommonCore import vtkIdList, vtkOutputWindow, vtkStringOutputWindow
    from vtkmodules.vtkIOGeometry import vtkOBJReader
    from vtkmodules.vtkIOPLY import vtkPLYReader
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
except ImportError:
    print("skipped: no VTK Python module (apt-get install python3-vtk9)")
    sys.exit(77)

# VTK reports problems on its output window, not by exceptions: keep them to check.
messages = vtkStringOutputWindow()
vtkOutputWindow.SetInstance(messages)

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


def array(data, name):
    a = data.GetArray(name)
    check(a is not None, f"array {name} present")
    return [a.GetValue(i) for i in range(a.GetNumberOfTuples())] if a else []


def read_back(htloops, out, mesh):
    name = os.path.basename(mesh)
    json_path = os.path.join(out, name + ".json")
    vtp_path = os.path.join(out, name + ".vtp")
    obj_path = os.path.join(out, name + ".obj")
    subprocess.run([htloops, "loops", "-q", mesh, "--json", json_path, "--vtp", vtp_path,
                    "--polyline", obj_path], check=True)
    with open(json_path) as f:
        loops = json.load(f)["loops"]
    check(len(loops) > 0, f"{name}: has loops")

    reader = vtkXMLPolyDataReader()
    reader.SetFileName(vtp_path)
    reader.Update()
    poly = reader.GetOutput()
    check(messages.GetOutput() == "", f"{name}: VTK read the .vtp silently: {messages.GetOutput()}")
    check(poly.GetNumberOfLines() == len(loops), f"{name}: one polyline per loop")
    check(poly.GetNumberOfPoints() == sum(len(l["vertices"]) for l in loops),
          f"{name}: points are the loops' vertices")
    kind = array(poly.GetCellData(), "kind")
    component = array(poly.GetCellData(), "component")
    index = array(poly.GetCellData(), "loop")
    vertex_id = array(poly.GetPointData(), "vertex_id")
    lines = poly.GetLines()
    lines.InitTraversal()
    ids = vtkIdList()
    for i, loop in enumerate(loops):
        if not lines.GetNextCell(ids):
            check(False, f"{name}: cell {i} exists")
            break
        cell = [ids.GetId(k) for k in range(ids.GetNumberOfIds())]
        walk = loop["vertices"]
        check(len(cell) == len(walk) + 1 and cell[0] == cell[-1], f"{name}: loop {i} is closed")
        check([vertex_id[p] for p in cell[:-1]] == walk, f"{name}: loop {i} has the report's vertices")
        check(kind[i] == (0 if loop["kind"] == "handle" else 1), f"{name}: loop {i} kind")
        check(component[i] == loop["component"], f"{name}: loop {i} component")
        check(index[i] == i, f"{name}: loop {i} index")
        points = [poly.GetPoint(p) for p in cell]
        length = sum(math.dist(a, b) for a, b in zip(points, points[1:]))
        check(math.isclose(length, loop["length"], rel_tol=1e-9),
              f"{name}: loop {i} length {length} vs {loop['length']}")

    obj = vtkOBJReader()
    obj.SetFileName(obj_path)
    obj.Update()
    lines_obj = obj.GetOutput()
    check(messages.GetOutput() == "", f"{name}: VTK read the .obj silently: {messages.GetOutput()}")
    segments = sum(len(l["vertices"]) for l in loops)
    check(lines_obj.GetNumberOfLines() == segments,
          f"{name}: OBJ has {lines_obj.GetNumberOfLines()} lines, one per segment ({segments})")


def read_back_features(htloops, out, mesh):
    name = os.path.basename(mesh)
    ply_path = os.path.join(out, name + ".features.ply")
    json_path = os.path.join(out, name + ".features.json")
    subprocess.run([htloops, "features", "-q", mesh, "-o", ply_path, "--json", json_path],
                   check=True, stdout=subprocess.DEVNULL)
    features = json.load(open(json_path))["features"]
    reader = vtkPLYReader()
    reader.SetFileName(ply_path)
    reader.Update()
    poly = reader.GetOutput()
    check(messages.GetOutput() == "", f"{name}: VTK read the PLY silently: {messages.GetOutput()}")
    n_points, n_cells = poly.GetNumberOfPoints(), poly.GetNumberOfCells()
    check(n_points > 0 and n_cells > 0, f"{name}: PLY has points and faces")
    colours = {}
    for where, data, count in (("vertex", poly.GetPointData(), n_points),
                               ("face", poly.GetCellData(), n_cells)):
        a = data.GetArray("RGB")
        check(a is not None, f"{name}: {where} colours (RGB) present")
        if a is None:
            return
        check(a.GetNumberOfComponents() == 3 and a.GetNumberOfTuples() == count and
              a.GetDataTypeAsString() == "unsigned char",
              f"{name}: {where} RGB is 3 unsigned chars x {count}")
        colours[where] = [a.GetTuple3(i) for i in range(a.GetNumberOfTuples())]
    grey = (200.0, 200.0, 200.0)
    kinds = {}  # face -> the kinds of the features it is in (features may overlap)
    for f in features:
        for t in f["faces"]:
            kinds.setdefault(t, set()).add(f["kind"])
    check(len(features) > 0 and kinds, f"{name}: has features")
    ids = vtkIdList()
    around = {}
    for t in range(n_cells):
        r, g, b = colours["face"][t]
        shown = "handle" if g > r else "tunnel" if r > g else None
        ok = shown in kinds[t] if t in kinds else colours["face"][t] == grey
        check(ok, f"{name}: face {t} green in a handle's feature, red in a tunnel's, else grey")
        if not ok:
            break
        poly.GetCellPoints(t, ids)
        for k in range(ids.GetNumberOfIds()):
            around.setdefault(ids.GetId(k), set()).add(colours["face"][t])
    for v in range(n_points):
        c = colours["vertex"][v]
        ok = c in around.get(v, set()) and (c != grey or all(x == grey for x in around[v]))
        check(ok, f"{name}: vertex {v} coloured as a feature face around it ({c})")
        if not ok:
            break


def main():
    htloops, out, meshes = sys.argv[1], sys.argv[2], sys.argv[3:]
    os.makedirs(out, exist_ok=True)
    for mesh in meshes:
        read_back(htloops, out, mesh)
        read_back_features(htloops, out, mesh)
    print("ok" if not failures else f"{len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
