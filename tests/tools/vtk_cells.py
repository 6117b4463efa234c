#!/usr/bin/env python3
"""Test: VTK reads `quadmesh report --cells X.vtk` and its VERDICT arrays equal vtkMeshQuality's on every quad.

Usage (CTest runs it with a Python that has python3-vtk9): vtk_cells.py QUADMESH INPUT WORKDIR

Remeshes INPUT (the fandisk at 30 regions and delta 5%), writes the report's cell data as legacy VTK, reads it
with VTK's vtkPolyDataReader and checks: no error or warning from VTK; the points and polygons are the result's
(read from its OBJ); every cell array the report writes is there with one value per cell; the valence array is
each cell's number of points; the VERDICT arrays are NaN on every non-quad and, on every quad, equal to what
vtkMeshQuality computes on the same cells (scaled Jacobian, aspect ratio, skew, taper, warpage, min and max
angle). Exit 0 when all holds, 1 with one line per failure."""
import math
import os
import subprocess
import sys

try:
    from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow
    from vtkmodules.vtkFiltersVerdict import vtkMeshQuality
    from vtkmodules.vtkIOLegacy import vtkPolyDataReader
except ImportError as e:
    print(f"vtk_cells: VTK's Python modules are missing ({e}); install python3-vtk9 (scripts/install-deps)")
    sys.exit(1)

ARRAYS = ["valence", "t_joints", "energy", "angle_deviation_deg", "scaled_jacobian", "aspect_ratio", "skew", "taper",
          "warpage", "min_angle_deg", "max_angle_deg"]
# Our array -> the quad measure of vtkMeshQuality (SetQuadQualityMeasureTo...).
VERDICT = {"scaled_jacobian": "ScaledJacobian", "aspect_ratio": "AspectRatio", "skew": "Skew", "taper": "Taper",
           "warpage": "Warpage", "min_angle_deg": "MinAngle", "max_angle_deg": "MaxAngle"}
VTK_QUAD = 9

failures = []


def fail(message):
    failures.append(message)
    print("FAIL:", message)


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        print(f"vtk_cells: {' '.join(cmd)} exited {r.returncode}: {r.stderr.strip()}")
        sys.exit(1)


def read_obj(path):
    points, faces = [], []
    with open(path) as f:
        for line in f:
            t = line.split()
            if t and t[0] == "v":
                points.append(tuple(float(c) for c in t[1:4]))
            elif t and t[0] == "f":
                faces.append([int(c.split("/")[0]) - 1 for c in t[1:]])
    return points, faces


def main():
    exe, model, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    result, cells = os.path.join(work, "fandisk_quads.obj"), os.path.join(work, "fandisk_cells.vtk")
    run([exe, "remesh", model, "-o", result, "--regions", "30", "--delta", "5%", "--quiet"])
    run([exe, "report", model, result, "--cells", cells, "--quiet"])

    window = vtkStringOutputWindow()
    vtkOutputWindow.SetInstance(window)
    reader = vtkPolyDataReader()
    reader.SetFileName(cells)
    reader.Update()
    if window.GetOutput().strip():
        fail(f"VTK reported while reading {cells}: {window.GetOutput().strip()}")
    if reader.GetErrorCode() != 0:
        fail(f"vtkPolyDataReader error code {reader.GetErrorCode()}")
    mesh = reader.GetOutput()

    points, faces = read_obj(result)
    n = mesh.GetNumberOfCells()
    if mesh.GetNumberOfPoints() != len(points) or n != len(faces):
        fail(f"VTK has {mesh.GetNumberOfPoints()} points and {n} cells, the result {len(points)} and {len(faces)}")
        return
    for i, p in enumerate(points):
        if mesh.GetPoint(i) != p:
            fail(f"point {i}: VTK {mesh.GetPoint(i)}, OBJ {p}")
            break
    for c, face in enumerate(faces):
        ids = mesh.GetCell(c).GetPointIds()
        if [ids.GetId(k) for k in range(ids.GetNumberOfIds())] != face:
            fail(f"cell {c}: VTK and the OBJ differ")
            break

    data = mesh.GetCellData()
    names = [data.GetArrayName(i) for i in range(data.GetNumberOfArrays())]
    for name in ARRAYS:
        array = data.GetArray(name)
        if array is None:
            fail(f"cell array {name} is missing (VTK read {names})")
        elif array.GetNumberOfTuples() != n or array.GetNumberOfComponents() != 1:
            fail(f"cell array {name} has {array.GetNumberOfTuples()} x {array.GetNumberOfComponents()} values for {n} cells")
    if failures:
        return

    quads = [c for c in range(n) if mesh.GetCellType(c) == VTK_QUAD]
    others = [c for c in range(n) if mesh.GetCellType(c) != VTK_QUAD]
    if len(quads) < n // 2:
        fail(f"only {len(quads)} of {n} cells are quads")
    valence = data.GetArray("valence")
    for c in range(n):
        if valence.GetValue(c) != mesh.GetCell(c).GetNumberOfPoints():
            fail(f"cell {c}: valence {valence.GetValue(c)}, VTK's cell has {mesh.GetCell(c).GetNumberOfPoints()} points")
            break

    worst = {}
    for ours, measure in VERDICT.items():
        quality = vtkMeshQuality()
        quality.SetInputData(mesh)
        getattr(quality, "SetQuadQualityMeasureTo" + measure)()
        quality.Update()
        theirs = quality.GetOutput().GetCellData().GetArray("Quality")
        array = data.GetArray(ours)
        worst[ours] = 0.0
        for c in quads:
            a, b = array.GetValue(c), theirs.GetValue(c)
            difference = abs(a - b) / max(1.0, abs(b))
            worst[ours] = max(worst[ours], difference)
            if not difference <= 1e-9:
                fail(f"{ours} of quad {c}: ours {a!r}, vtkMeshQuality's {measure} {b!r}")
                break
        for c in others:
            if not math.isnan(array.GetValue(c)):
                fail(f"{ours} of the {mesh.GetCell(c).GetNumberOfPoints()}-gon {c} is {array.GetValue(c)}, not NaN")
                break
    print(f"{n} cells ({len(quads)} quads, {len(others)} other polygons), {len(names)} cell arrays read by VTK "
          f"without a message; largest relative difference to vtkMeshQuality: " +
          ", ".join(f"{k} {v:.1e}" for k, v in worst.items()))


if __name__ == "__main__":
    main()
    if failures:
        print(f"vtk_cells: {len(failures)} failures")
        sys.exit(1)
    print("vtk_cells: passed")
