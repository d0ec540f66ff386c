"""Per-structure report of a Multi-Material Simplex Deformation run, in paraview.simple.

    import sys; sys.path.insert(0, "<repo>/Examples")
    from mmreport import PrintStructureChanges
    fit = MultiMaterialSimplexDeformation(Input=simplex, Image=t1)
    PrintStructureChanges(simplex, fit)

Prints where the run stopped (the iteration whose largest displacement fell below Tolerance, or
the last one) and, per structure (name from the label names file, if any), its volume before
and after (the triangle dual's enclosed volume, Material Mesh Check) and the mean distance its
vertices moved. Returns the rows as dictionaries.
"""
import math

from paraview import servermanager as sm
from paraview.simple import OutputPort

# The plugin's proxies (LoadPlugin puts its functions in the caller's namespace, not here).
_filters = sm.filters


def _volumes(simplex):
    """{label: volume} of a simplex mesh's triangle dual."""
    tri = _filters.SimplexMeshToTriangles(Input=simplex)
    table = sm.Fetch(_filters.MaterialMeshCheck(Input=tri))
    labels, volumes = table.GetColumnByName("Label"), table.GetColumnByName("Volume")
    return {int(labels.GetValue(r)): volumes.GetValue(r) for r in range(table.GetNumberOfRows())}


def StructureChanges(start, fit):
    """(stop iteration, rows) of the deformation fit of the simplex mesh start, at its last
    time step."""
    steps = list(fit.TimestepValues) if fit.TimestepValues else [0.0]
    final = _filters.ForceTime(Input=fit, ForcedTime=steps[-1], IgnorePipelineTime=1)
    mesh = sm.Fetch(final)
    history = sm.Fetch(_filters.ForceTime(Input=OutputPort(fit, 1), ForcedTime=steps[-1],
                                          IgnorePipelineTime=1))
    before, after = _volumes(start), _volumes(final)
    labels = mesh.GetPointData().GetArray("BoundaryLabels")
    moved = mesh.GetPointData().GetArray("Displacement")
    sums = {}
    for v in range(mesh.GetNumberOfPoints()):
        d = math.sqrt(sum(x * x for x in moved.GetTuple3(v)))
        for c in range(2):
            label = int(labels.GetComponent(v, c))
            if label in before:
                s = sums.setdefault(label, [0.0, 0])
                s[0] += d
                s[1] += 1
    names = {}
    fd = mesh.GetFieldData()
    if fd.GetAbstractArray("LabelValues") and fd.GetAbstractArray("LabelNames"):
        values, text = fd.GetAbstractArray("LabelValues"), fd.GetAbstractArray("LabelNames")
        names = {int(values.GetTuple1(i)): text.GetValue(i) for i in range(values.GetNumberOfTuples())}
    rows = []
    for label in sorted(before):
        total, count = sums.get(label, (0.0, 0))
        rows.append({"label": label, "name": names.get(label, str(label)),
                     "volume_before": before[label], "volume_after": after.get(label, 0.0),
                     "mean_moved": total / count if count else 0.0})
    return history.GetNumberOfRows(), rows


def PrintStructureChanges(start, fit):
    """Prints StructureChanges as a table (world units: mm for NIfTI images)."""
    iterations, rows = StructureChanges(start, fit)
    print("stopped after %d iterations (Tolerance %g voxel, Iterations %d)"
          % (iterations, fit.Tolerance, fit.Iterations))
    print("%-28s %12s %12s %8s %11s" % ("structure", "volume", "after", "change", "mean moved"))
    for r in rows:
        change = 100.0 * (r["volume_after"] / r["volume_before"] - 1) if r["volume_before"] else 0
        print("%-28s %12.1f %12.1f %+7.1f%% %11.3f" % (r["name"][:28], r["volume_before"],
                                                         r["volume_after"], change, r["mean_moved"]))
    return rows
