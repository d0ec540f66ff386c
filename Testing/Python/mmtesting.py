"""Helpers shared by the pvpython/pvbatch tests and the sample job."""
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy


def table_rows(table):
    """A vtkTable as a list of dicts."""
    cols = [table.GetColumnName(c) for c in range(table.GetNumberOfColumns())]
    rows = []
    for r in range(table.GetNumberOfRows()):
        row = {}
        for c, name in enumerate(cols):
            v = table.GetValue(r, c)
            row[name] = v.ToString() if name == "Name" else (v.ToDouble() if v.IsNumeric() else v.ToString())
        rows.append(row)
    return rows


def bad_labels(rows):
    """Rows whose surface is not closed, 2-manifold and outward oriented."""
    return [r for r in rows if r["BoundaryEdges"] or r["NonManifoldEdges"] or r["NonManifoldVertices"]
            or r["Oriented"] != 1 or r["Volume"] <= 0]


def canonical_triangles(poly):
    """Triangles as rows (3 vertex coordinates starting at the smallest, winding kept, + labels), sorted."""
    pts = vtk_to_numpy(poly.GetPoints().GetData()) if poly.GetNumberOfPoints() else np.zeros((0, 3))
    conn = vtk_to_numpy(poly.GetPolys().GetConnectivityArray()).reshape(-1, 3) if poly.GetNumberOfCells() else np.zeros((0, 3), int)
    labels = vtk_to_numpy(poly.GetCellData().GetArray("BoundaryLabels")).reshape(-1, 2).astype(np.float64) if poly.GetNumberOfCells() else np.zeros((0, 2))
    tri = pts[conn]  # (n, 3, 3)
    keys = [tuple(map(tuple, t)) for t in tri]
    first = np.array([min(range(3), key=lambda c: k[c]) for k in keys], dtype=int)
    rolled = np.stack([tri[np.arange(len(tri)), (first + c) % 3] for c in range(3)], axis=1).reshape(-1, 9)
    rows = np.hstack([rolled, labels])
    order = np.lexsort(rows.T[::-1])
    return rows[order]


def layout_colours(path):
    """(saturated pixels, colour bins) of the upper half (a layout's render view) and of the
    lower third (its chart) of a picture: bins of 32 levels per channel, saturated = channel
    spread above 60."""
    from vtkmodules.vtkIOImage import vtkPNGReader
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    img = r.GetOutput()
    w, h, _ = img.GetDimensions()
    px = vtk_to_numpy(img.GetPointData().GetScalars())[:, :3].reshape(h, w, 3).astype(int)
    top, bottom = px[h // 2:], px[: h // 3]  # VTK rows run bottom-up
    saturated = lambda a: (a.max(axis=2) - a.min(axis=2)) > 60
    bins = lambda a: len({tuple(c // 32) for c in a[saturated(a)].reshape(-1, 3)})
    return int(saturated(top).sum()), bins(top), int(saturated(bottom).sum()), bins(bottom)


def say(text):
    """Straight to the process's stdout (the GUI and pvpython route print() elsewhere)."""
    sys.__stdout__.write(text + "\n")
    sys.__stdout__.flush()


failures = []


def check(cond, what):
    """Records and prints a failure (mmtesting.failures) unless cond holds."""
    if not cond:
        failures.append(what)
        say("FAIL: " + what)


def screen_pixels(path):
    """The RGB pixels of a PNG screenshot, one row per pixel (ints)."""
    from vtkmodules.vtkIOImage import vtkPNGReader
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    return vtk_to_numpy(r.GetOutput().GetPointData().GetScalars())[:, :3].astype(int)
