"""The pipeline of every filter, for the serial reference and the MPI comparison (TestMPIFilters).

pipeline(ns, labels_reader, t1_reader) returns {name: proxy (or (proxy, port))} on the bundled CIT168.
canonical(data) turns a mesh into rows that do not depend on point or cell order (each cell's
points from its smallest, winding kept, then its cell arrays; rows sorted), so that merged
pieces can be compared with a serial mesh; close(a, b) compares them within a tolerance.
"""
import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

DEFORM_STEPS = 5
RANKS = (2, 3)  # the MPI runs: the selection targets below depend on each rank's share


def share_start(n, rank, ranks):
    """First cell of a rank's share of n cells (mmvtkMPI.h ShareOf)."""
    return n * rank // ranks


def selection_targets(simplex, ranks):
    """Targets that test a selection made on a distributed simplex mesh of `ranks` ranks
    (shares as ShareOf cuts them), from the serial mesh: a cell near the end (on the last
    rank) for TO2, and for TO1 pairs of edge-adjacent cells, the first of rank 0's share and
    the second of rank 1's, nearest the seam first."""
    n = simplex.GetNumberOfCells()
    last = n - 7
    polys = simplex.GetPolys()
    offsets = vtk_to_numpy(polys.GetOffsetsArray())
    conn = vtk_to_numpy(polys.GetConnectivityArray())
    seam = share_start(n, 1, ranks)
    edges = {}
    for c in range(share_start(n, 2, ranks)):
        ids = conn[offsets[c]:offsets[c + 1]]
        for k in range(len(ids)):
            e = (min(ids[k], ids[(k + 1) % len(ids)]), max(ids[k], ids[(k + 1) % len(ids)]))
            edges.setdefault(e, []).append(c)
    pairs = sorted({(min(cs), max(cs)) for cs in edges.values()
                    if len(cs) == 2 and min(cs) < seam <= max(cs)},
                   key=lambda ab: (seam - ab[0]) + (ab[1] - seam))
    return last, pairs


def pipeline(ns, labels, t1):
    """ns: the namespace the plugin was loaded into (LoadPlugin(..., ns=globals()))."""
    MultiMaterialDualContouring = ns["MultiMaterialDualContouring"]
    TrianglesToSimplexMesh = ns["TrianglesToSimplexMesh"]
    SimplexResolutionControl = ns["SimplexResolutionControl"]
    ImageEdgeMap = ns["ImageEdgeMap"]
    MultiMaterialSimplexDeformation = ns["MultiMaterialSimplexDeformation"]
    MultiMaterialSurfaceSmoothing = ns["MultiMaterialSurfaceSmoothing"]
    SimplexMeshToTriangles = ns["SimplexMeshToTriangles"]
    ExtractMaterialSurfaces = ns["ExtractMaterialSurfaces"]
    MaterialMeshCheck = ns["MaterialMeshCheck"]
    SimplexTopologyOperator = ns["SimplexTopologyOperator"]
    contour = MultiMaterialDualContouring(Input=labels)
    contour.LabelArray = ["POINTS", "labels"]
    simplex = TrianglesToSimplexMesh(Input=contour)
    coarse = SimplexResolutionControl(Input=simplex)
    coarse.TargetMode = "Cell Count"
    coarse.TargetCellCount = 15000
    edges = ImageEdgeMap(Input=t1)
    edges.ImageArray = ["POINTS", "T1w"]
    deform = MultiMaterialSimplexDeformation(Input=simplex, Image=edges)
    deform.Iterations = DEFORM_STEPS
    return {
        "contour": contour,
        "smooth": MultiMaterialSurfaceSmoothing(Input=contour),
        # Label Voxels: the volume targets come from the contour's whole-image voxel counts.
        "smoothvoxels": MultiMaterialSurfaceSmoothing(Input=contour, VolumeTarget="Label Voxels"),
        "simplex": simplex,
        "back": SimplexMeshToTriangles(Input=simplex),
        "coarse": coarse,
        "deform": deform,
        "blocks": ExtractMaterialSurfaces(Input=contour),
        "check": MaterialMeshCheck(Input=contour),
        "simplexcheck": MaterialMeshCheck(Input=deform),
        "coarsecheck": MaterialMeshCheck(Input=coarse),
        "to2": SimplexTopologyOperator(Input=simplex, Operator="TO2 split a cell", CellIds=[120]),
    }


def canonical(poly, decimals=6):
    """Rows (one per cell) independent of point and cell order; also the point rows."""
    if poly.GetNumberOfCells() == 0:
        return np.zeros((0, 0)), np.zeros((0, 0))
    pts = vtk_to_numpy(poly.GetPoints().GetData()).astype(np.float64)
    polys = poly.GetPolys()
    offsets = vtk_to_numpy(polys.GetOffsetsArray())
    conn = vtk_to_numpy(polys.GetConnectivityArray())
    width = int(np.max(np.diff(offsets)))
    cellarrays = []
    cd = poly.GetCellData()
    for i in range(cd.GetNumberOfArrays()):
        a = cd.GetArray(i)
        if a is not None and a.GetName() in ("BoundaryLabels", "FaceLabels"):
            cellarrays.append(vtk_to_numpy(a).reshape(poly.GetNumberOfCells(), -1).astype(np.float64))
    rows = np.full((poly.GetNumberOfCells(), 3 * width), np.nan)
    for c in range(poly.GetNumberOfCells()):
        ids = conn[offsets[c]:offsets[c + 1]]
        x = pts[ids]
        start = min(range(len(ids)), key=lambda k: tuple(np.round(x[k], decimals)))
        x = np.roll(x, -start, axis=0)
        rows[c, :3 * len(ids)] = x.ravel()
    rows = np.hstack([rows] + cellarrays)
    key = np.nan_to_num(np.round(rows, decimals), nan=1e300)
    rows = rows[np.lexsort(key.T[::-1])]
    pointrows = [pts]
    pd = poly.GetPointData()
    for name in ("BoundaryLabels",):
        a = pd.GetArray(name)
        if a is not None:
            pointrows.append(vtk_to_numpy(a).reshape(poly.GetNumberOfPoints(), -1).astype(np.float64))
    prow = np.hstack(pointrows)
    # Merged pieces repeat the points their seams share: compare each point once.
    prow = np.unique(prow, axis=0)
    prow = prow[np.lexsort(np.round(prow, decimals).T[::-1])]
    return rows, prow


def close(a, b, tol):
    """Largest difference of two canonical row sets (inf when their shapes differ)."""
    if a.shape != b.shape:
        return float("inf")
    if a.size == 0:
        return 0.0
    same_nan = np.isnan(a) == np.isnan(b)
    if not same_nan.all():
        return float("inf")
    d = np.abs(np.nan_to_num(a) - np.nan_to_num(b))
    return float(d.max())
