"""Every output of the plugin through the common VTK/ParaView filters and writers.

Usage: pvpython TestDownstream.py <plugin .so> <Testing/Data> <work dir>
       mpirun -np 2 pvbatch TestDownstream.py <plugin .so> <Testing/Data> <work dir>

Asserts, for each output of the 12 proxies that make data (the two readers, the edge map, the
contouring, the smoothing, both conversions, resolution control, the deformation at its last
time step and its two tables, the parts, the check, the topology operator) and each consumer
that accepts its data type: the consumer runs with no crash and no VTK error, and its output is
not empty (a writer: the file exists and is not empty). The consumers are Clean,
vtkStaticCleanPolyData (through a Programmable Filter), Triangulate, Generate Surface Normals,
Connectivity, Append Datasets, Threshold, Decimate (triangle meshes), Feature Edges, Extract
Surface, Merge Blocks, Tetrahedralize, vtkCompositeDataGeometryFilter (blocks), and Save Data to
.vtp, .vtu, .ply, .stl, .vtm (blocks) and .csv (tables).
Prints the output x consumer table (ok, or - where the consumer does not take that data type)
and "DOWNSTREAM PASS" or "DOWNSTREAM FAIL". Under MPI every rank runs the pipeline on its
pieces; an error on rank 0 fails here, one on another rank fails the ctest (its "ERR|" line).
"""
import atexit
import os
import sys

from paraview.simple import *
from paraview import servermanager as sm
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow

plugin, data, work = sys.argv[1], sys.argv[2], sys.argv[3]
LoadPlugin(plugin, remote=False, ns=globals())
# Under mpirun pvbatch this script runs on rank 0 and drives the pipeline on every rank; the
# other ranks' VTK errors go to their stderr ("ERR|", which the ctest fails on).
ranks = sm.vtkProcessModule.GetProcessModule().GetGlobalController().GetNumberOfProcesses()
work = os.path.join(work, "np%d" % ranks)
os.makedirs(work, exist_ok=True)
# VTK's messages, and under pvpython Python's own stderr, go to this window: each consumer's
# share is checked for errors, and all of it is printed when the script ends.
errors = vtkStringOutputWindow()
vtkOutputWindow.SetInstance(errors)
atexit.register(lambda: sys.__stderr__.write(errors.GetOutput()))
failures = []


def say(msg):
    """Straight to the process's stdout (pvpython routes print() through the output window)."""
    sys.__stdout__.write(msg + "\n")
    sys.__stdout__.flush()


report = say


def tetgen_cube():
    """A unit cube as TetGen's five tetrahedra (labels 1 and 2), hand written."""
    base = os.path.join(work, "cube.1")
    with open(base + ".node", "w") as f:
        f.write("8 3 0 0\n")
        for i in range(8):
            f.write("%d %d %d %d\n" % (i, i & 1, (i >> 1) & 1, (i >> 2) & 1))
    with open(base + ".ele", "w") as f:
        tets = [(0, 1, 2, 4), (1, 3, 2, 7), (1, 2, 4, 7), (2, 4, 7, 6), (1, 4, 5, 7)]
        f.write("5 4 1\n")
        for i, t in enumerate(tets):
            f.write("%d %d %d %d %d %d\n" % ((i,) + t + (1 + i % 2,)))
    return TetGenMeshReader(FileName=base + ".ele")


def outputs():
    """{name: (proxy, time)} for every output the plugin makes."""
    labels = NIfTIWorldReader(FileName=os.path.join(data, "cit168_labels.nii.gz"),
                              LabelNamesFile=os.path.join(data, "cit168_labels_colors.tsv"))
    t1 = NIfTIWorldReader(FileName=os.path.join(data, "cit168_t1w.nii.gz"), ArrayName="T1w")
    contour = MultiMaterialDualContouring(Input=labels)
    simplex = TrianglesToSimplexMesh(Input=contour)
    coarse = SimplexResolutionControl(Input=simplex, TargetMode="Cell Count", TargetCellCount=15000)
    edges = ImageEdgeMap(Input=t1)
    deform = MultiMaterialSimplexDeformation(Input=simplex, Image=t1, Iterations=3)
    last = 3.0
    return {
        "labels (NIfTI reader)": (labels, None),
        "T1w (NIfTI reader)": (t1, None),
        "edge map": (edges, None),
        "contouring": (contour, None),
        "smoothing": (MultiMaterialSurfaceSmoothing(Input=contour), None),
        "simplex mesh": (simplex, None),
        "round trip": (SimplexMeshToTriangles(Input=simplex), None),
        "resolution control": (coarse, None),
        "resolution statistics": (OutputPort(coarse, 1), None),
        "deformation": (deform, last),
        "deformed to triangles": (SimplexMeshToTriangles(Input=deform), last),
        "convergence": (OutputPort(deform, 1), last),
        "mesh statistics": (OutputPort(deform, 2), last),
        "parts": (ExtractMaterialSurfaces(Input=contour), None),
        "check": (MaterialMeshCheck(Input=contour), None),
        "topology operator": (SimplexTopologyOperator(Input=simplex, Operator="TO2 split a cell",
                                                      CellIds=[120]), None),
        "TetGen reader": (tetgen_cube(), None),
    }


PARALLEL_EXTENSIONS = {".vtp": ".pvtp", ".vtu": ".pvtu"}
COMPOSITE_GEOMETRY = """
from vtkmodules.vtkFiltersGeometry import vtkCompositeDataGeometryFilter
f = vtkCompositeDataGeometryFilter()
f.SetInputData(self.GetInputDataObject(0, 0))
f.Update()
self.GetOutputDataObject(0).ShallowCopy(f.GetOutput())
"""
TRIANGLE_MESHES = ("contouring", "smoothing", "round trip", "deformed to triangles", "parts")
STATIC_CLEAN = """
from vtkmodules.vtkFiltersCore import vtkStaticCleanPolyData
def clean(mesh):
    f = vtkStaticCleanPolyData()
    f.SetInputData(mesh)
    f.Update()
    return f.GetOutput()
inp, out = self.GetInputDataObject(0, 0), self.GetOutputDataObject(0)
if inp.IsA("vtkPolyData"):
    out.ShallowCopy(clean(inp))
else:
    out.CopyStructure(inp)
    it = inp.NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        out.SetDataSet(it, clean(it.GetCurrentDataObject()))
        it.GoToNextItem()
"""


def first_cell_array(src):
    info = src.GetCellDataInformation()
    if info.GetNumberOfArrays():
        a = info.GetArray(0)
        return "CELLS", a.GetName(), a.GetRange(0)
    info = src.GetPointDataInformation()
    a = info.GetArray(0)
    return "POINTS", a.GetName(), a.GetRange(0)


def consumers(kind, triangles):
    """(name, make(src) -> proxy or a file path) for the consumers that take `kind`."""
    poly = kind in ("poly", "blocks")  # the parts are blocks of triangle meshes
    dataset = kind in ("poly", "image", "grid", "blocks")
    c = []
    if poly:
        c += [("Clean", lambda s: Clean(Input=s)),
              ("StaticClean", lambda s: ProgrammableFilter(Input=s, Script=STATIC_CLEAN,
                                                           OutputDataSetType="Same as Input")),
              ("Triangulate", lambda s: Triangulate(Input=s)),
              ("Normals", lambda s: GenerateSurfaceNormals(Input=Triangulate(Input=s))),
              ("FeatureEdges", lambda s: FeatureEdges(Input=s))]
        if triangles:
            c += [("Decimate", lambda s: Decimate(Input=s, TargetReduction=0.5))]
    if dataset:
        def threshold(s):
            assoc, name, (lo, hi) = first_cell_array(s)
            return Threshold(Input=s, Scalars=[assoc, name], LowerThreshold=lo,
                             UpperThreshold=hi)
        c += [("Connectivity", lambda s: Connectivity(Input=s))]
        if kind != "blocks":  # vtkAppendDataSets takes data sets only (blocks: Merge Blocks)
            c += [("Append", lambda s: AppendDatasets(Input=[s, s]))]
        c += [
              ("Threshold", threshold),
              ("ExtractSurface", lambda s: ExtractSurface(Input=s)),
              ("MergeBlocks", lambda s: MergeBlocks(Input=s)),
              ("Tetrahedralize", lambda s: Tetrahedralize(Input=s)),
              (".vtu", lambda s: (MergeBlocks(Input=s), ".vtu"))]
    if kind == "poly":
        c += [(".vtp", lambda s: (s, ".vtp")), (".ply", lambda s: (s, ".ply")),
              (".stl", lambda s: (s, ".stl"))]
    if kind == "blocks":
        c += [("CompositeGeometry", lambda s: ProgrammableFilter(Input=s, Script=COMPOSITE_GEOMETRY,
                                                                 OutputDataSetType="vtkPolyData")),
              (".vtm", lambda s: (s, ".vtm"))]
    if kind == "table":
        c += [(".csv", lambda s: (s, ".csv"))]
    return c


def data_kind(src, time):
    src.UpdatePipeline(time) if time is not None else src.UpdatePipeline()
    info = src.GetDataInformation()
    if info.DataInformation.IsCompositeDataSet():
        return "blocks"
    name = info.GetDataClassName()
    return {"vtkTable": "table", "vtkMultiBlockDataSet": "blocks", "vtkImageData": "image",
            "vtkUnstructuredGrid": "grid", "vtkPolyData": "poly"}.get(name, name)


def run(oname, src, time, cname, make):
    before = errors.GetOutput()
    made = make(src)
    if isinstance(made, tuple):
        proxy, ext = made
        # Under MPI ParaView writes the XML formats in pieces (.pvtp, .pvtu: a file per rank).
        ext = PARALLEL_EXTENSIONS.get(ext, ext) if ranks > 1 else ext
        path = os.path.join(work, "%s-%s%s" % (oname.split(" ")[0], cname.strip("."), ext))
        writer = CreateWriter(path, proxy)
        if writer is None:
            return "FAIL: no writer for " + ext
        writer.UpdatePipeline(time) if time is not None else writer.UpdatePipeline()
        Delete(writer)
        ok = os.path.exists(path) and os.path.getsize(path) > 0
        what = "file %s" % path
    else:
        made.UpdatePipeline(time) if time is not None else made.UpdatePipeline()
        info = made.GetDataInformation()
        ok = info.GetNumberOfPoints() + info.GetNumberOfCells() + info.GetNumberOfRows() > 0
        what = "output"
    text = errors.GetOutput()[len(before):]
    bad = [line for line in text.splitlines() if "ERROR" in line or "ERR|" in line]
    if bad or not ok:
        return "FAIL: %s" % (bad[0][:160] if bad else "empty " + what)
    return "ok"


names = ["Clean", "StaticClean", "Triangulate", "Normals", "FeatureEdges", "Decimate",
         "Connectivity", "Append", "Threshold", "ExtractSurface", "MergeBlocks", "Tetrahedralize",
         "CompositeGeometry",
         ".vtp", ".vtu", ".ply", ".stl", ".vtm", ".csv"]
table = []
pairs = 0
for oname, (src, time) in outputs().items():
    k = data_kind(src, time)
    triangles = oname in TRIANGLE_MESHES
    row = {}
    for cname, make in consumers(k, triangles):
        result = run(oname, src, time, cname, make)
        pairs += 1
        row[cname] = result
        if result != "ok":
            failures.append("%s x %s: %s" % (oname, cname, result))
        say("%s x %s: %s" % (oname, cname, result))
    table.append((oname, k, row))

report("| output (%d rank%s) | data | %s |" % (ranks, "s" if ranks > 1 else "", " | ".join(names)))
report("|---|---|%s" % ("---|" * len(names)))
for oname, k, row in table:
    report("| %s | %s | %s |" % (oname, k, " | ".join(
        "ok" if row.get(n) == "ok" else ("-" if n not in row else "FAIL") for n in names)))
nfail = len(failures)
report("%d output x consumer pairs, %d failing" % (pairs, nfail))
# No sys.exit: under pvbatch it would end rank 0 without MPI_Finalize (the ctest reads the line).
report("DOWNSTREAM %s" % ("PASS" if nfail == 0 else "FAIL"))
