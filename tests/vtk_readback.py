#!/usr/bin/env python3
"""Reads the loops of `htloops loops --vtp --polyline` back with VTK's own readers
(Debian's python3-vtk9, as ParaView and 3D Slicer would) and checks them against the JSON
report: one closed polyline per loop through the report's vertices, its length the
report's, cell data kind and component; the OBJ with one segment per `l` line.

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


def main():
    htloops, out, meshes = sys.argv[1], sys.argv[2], sys.argv[3:]
    os.makedirs(out, exist_ok=True)
    for mesh in meshes:
        read_back(htloops, out, mesh)
    print("ok" if not failures else f"{len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
