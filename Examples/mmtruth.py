"""A fit whose answer is known, in paraview.simple: an image made from the labels themselves
(its edges are exactly the labels' surfaces), the atlas eroded by a voxel as the start, and
each structure's distance to the true surface before and after the deformation.

    import sys; sys.path.insert(0, "<repo>/Examples")
    from mmtruth import ImageFromLabels, ErodedLabels, PrintDistancesToTruth
    nuclei = [11, 12, 31, 32]
    truth = MultiMaterialDualContouring(Input=labels, Labels=nuclei)
    image = ImageFromLabels(labels, nuclei)                  # the known-truth image
    start = TrianglesToSimplexMesh(Input=MultiMaterialDualContouring(
        Input=ErodedLabels(labels, nuclei, 1), Labels=nuclei))  # one voxel too small
    fit = MultiMaterialSimplexDeformation(Input=start, Image=image)
    PrintDistancesToTruth(truth, start, fit)

The image is the test suite's known-truth model (Testing/Cxx/mmTestSyntheticImage.h, after
SynthSeg, Billot et al. 2023): one intensity per structure, touching structures and the
background at least `contrast` apart, a smooth multiplicative bias field (1 +- `bias`), a
Gaussian partial-volume blur (sigma `blur` voxels) and seeded Gaussian noise (sigma
contrast / `cnr`). Both sources are Programmable Filters whose scripts are self-contained, so a
saved state holds them. They run on one process (the ghost-free erosion and blur are per piece).
"""
import math

from paraview import servermanager as sm
from paraview.simple import OutputPort, ProgrammableFilter

_filters = sm.filters

# The scripts run in the Programmable Filter (self: the filter; numpy available). KEEP is the
# list of structures; every other label becomes background 0.
_LABELS = """
import numpy as np
from vtkmodules.util import numpy_support as ns
inp = self.GetInputDataObject(0, 0)
out = self.GetOutputDataObject(0)
out.ShallowCopy(inp)
d = inp.GetDimensions()
v = ns.vtk_to_numpy(inp.GetPointData().GetScalars()).astype(np.int32).reshape(d[2], d[1], d[0])
v = np.where(np.isin(v, KEEP), v, 0)
name = inp.GetPointData().GetScalars().GetName() or "Labels"
out.GetPointData().Initialize()
"""

_ERODE = _LABELS + """
for _ in range(VOXELS):  # a voxel keeps its label only if its 6 neighbours share it
    p = np.pad(v, 1, constant_values=-1)
    same = np.ones(v.shape, bool)
    for a in range(3):
        for s in (-1, 1):
            same &= np.roll(p, s, axis=a)[1:-1, 1:-1, 1:-1] == v
    v = np.where(same, v, 0)
a = ns.numpy_to_vtk(v.ravel(), deep=1)
a.SetName(name)
out.GetPointData().SetScalars(a)
"""

_IMAGE = _LABELS + """
from vtkmodules.vtkImagingGeneral import vtkImageGaussianSmooth
# Levels k * CONTRAST, greedily so that touching labels (6-neighbours) differ.
touch = {}
for a in range(3):
    lo = [slice(None)] * 3; hi = [slice(None)] * 3
    lo[a] = slice(0, -1); hi[a] = slice(1, None)
    x, y = v[tuple(lo)].ravel(), v[tuple(hi)].ravel()
    for p, q in set(zip(x[x != y].tolist(), y[x != y].tolist())):
        touch.setdefault(p, set()).add(q); touch.setdefault(q, set()).add(p)
level = {}
for label in sorted(set(np.unique(v).tolist())):
    taken = {level.get(t) for t in touch.get(label, ())}
    level[label] = next(k for k in range(1, len(taken) + 2) if k not in taken)
lut = np.zeros(int(v.max()) + 1)
for label, k in level.items():
    lut[label] = CONTRAST * k
k, j, i = np.meshgrid(*(np.arange(n) / n for n in (d[2], d[1], d[0])), indexing="ij")
rng = np.random.default_rng(SEED)
phi = rng.uniform(0, 2 * np.pi, 3)
bias = 1 + BIAS * np.sin(2 * np.pi * i + phi[0]) * np.sin(2 * np.pi * j + phi[1]) \\
    * np.sin(2 * np.pi * k + phi[2])
a = ns.numpy_to_vtk((bias * lut[v]).ravel().astype(np.float32), deep=1)
a.SetName("Intensity")
out.GetPointData().SetScalars(a)
if BLUR > 0:
    g = vtkImageGaussianSmooth()
    g.SetInputData(out)
    g.SetDimensionality(3)
    g.SetStandardDeviations(BLUR, BLUR, BLUR)
    g.SetRadiusFactors(4, 4, 4)
    g.Update()
    a = g.GetOutput().GetPointData().GetScalars()
s = ns.vtk_to_numpy(a).astype(np.float32)
if CNR > 0:
    s = s + rng.normal(0, CONTRAST / CNR, s.shape).astype(np.float32)
a = ns.numpy_to_vtk(s, deep=1)
a.SetName("Intensity")
out.GetPointData().SetScalars(a)
"""


def _script(text, **values):
    return "".join("%s = %r\n" % item for item in sorted(values.items())) + text


def ErodedLabels(labels, keep, voxels=1, **kwargs):
    """The label image with only the structures `keep`, each eroded by `voxels`."""
    return ProgrammableFilter(Input=labels, Script=_script(_ERODE, KEEP=list(keep), VOXELS=voxels),
                              **kwargs)


def ImageFromLabels(labels, keep, contrast=100.0, cnr=6.0, blur=0.6, bias=0.1, seed=1, **kwargs):
    """An intensity image (point array Intensity) whose edges are the structures' surfaces."""
    script = _script(_IMAGE, KEEP=list(keep), CONTRAST=contrast, CNR=cnr, BLUR=blur, BIAS=bias,
                     SEED=seed)
    return ProgrammableFilter(Input=labels, Script=script, **kwargs)


def _last(fit):
    steps = list(fit.TimestepValues) if fit.TimestepValues else [0.0]
    return _filters.ForceTime(Input=fit, ForcedTime=steps[-1], IgnorePipelineTime=1)


def MeanDistances(simplex, truth):
    """{label: mean distance of the label's simplex vertices to its triangles in truth}."""
    from vtkmodules.vtkCommonCore import mutable
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkGenericCell, vtkPolyData, \
        vtkStaticCellLocator
    mesh, ref = sm.Fetch(simplex), sm.Fetch(truth)
    rl = ref.GetCellData().GetArray("BoundaryLabels")
    sl = mesh.GetPointData().GetArray("BoundaryLabels")
    structures = {int(rl.GetComponent(c, k)) for c in range(ref.GetNumberOfCells()) for k in (0, 1)}
    out = {}
    for label in sorted(structures - {0}):
        cells = vtkCellArray()
        for c in range(ref.GetNumberOfCells()):
            if label in (rl.GetComponent(c, 0), rl.GetComponent(c, 1)):
                cells.InsertNextCell(ref.GetCell(c).GetPointIds())
        surface = vtkPolyData()
        surface.SetPoints(ref.GetPoints())
        surface.SetPolys(cells)
        locator = vtkStaticCellLocator()
        locator.SetDataSet(surface)
        locator.BuildLocator()
        closest, cell = [0.0, 0.0, 0.0], vtkGenericCell()
        cid, sub, d2 = mutable(0), mutable(0), mutable(0.0)
        total, count = 0.0, 0
        for v in range(mesh.GetNumberOfPoints()):
            if label in (sl.GetComponent(v, 0), sl.GetComponent(v, 1)):
                locator.FindClosestPoint(mesh.GetPoint(v), closest, cell, cid, sub, d2)
                total += math.sqrt(d2)
                count += 1
        if count:
            out[label] = total / count
    return out


def DistancesToTruth(truth, start, fit):
    """(stop iteration, rows): per structure of the triangle mesh truth, the mean distance of the
    simplex vertices to the true surface at the start and after the fit's last time step."""
    final = _last(fit)
    history = sm.Fetch(_filters.ForceTime(Input=OutputPort(fit, 1), ForcedTime=final.ForcedTime,
                                          IgnorePipelineTime=1))
    before, after = MeanDistances(start, truth), MeanDistances(final, truth)
    fd = sm.Fetch(truth).GetFieldData()
    names = {}
    if fd.GetAbstractArray("LabelValues") and fd.GetAbstractArray("LabelNames"):
        values, text = fd.GetAbstractArray("LabelValues"), fd.GetAbstractArray("LabelNames")
        names = {int(values.GetTuple1(i)): text.GetValue(i) for i in range(values.GetNumberOfTuples())}
    rows = [{"label": label, "name": names.get(label, str(label)), "before": before[label],
             "after": after.get(label, float("nan"))} for label in sorted(before)]
    return history.GetNumberOfRows(), rows


def PrintDistancesToTruth(truth, start, fit):
    """Prints DistancesToTruth as a table (world units: mm for NIfTI images)."""
    iterations, rows = DistancesToTruth(truth, start, fit)
    print("stopped after %d iterations; mean distance to the true surface:" % iterations)
    print("%-28s %9s %9s %10s" % ("structure", "start", "fitted", "reduction"))
    for r in rows:
        print("%-28s %9.3f %9.3f %9.0f%%" % (r["name"][:28], r["before"], r["after"],
                                              100 * (1 - r["after"] / r["before"])))
    return rows
