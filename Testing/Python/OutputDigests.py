"""Digests of every filter's output on every label map (to prove a refactoring changes nothing).

Usage: pvpython OutputDigests.py <plugin .so> <Testing/Data> [<shared data dir>] > digests.txt

Not a ctest: a tool. Run it before and after a change that must not change any output, under
VTK_SMP_BACKEND_IN_USE=Sequential and =STDThread, and compare the files (`diff`). For each label
map (the bundled CIT168 sample and, when the shared data folder is given, every label map in
it) it runs the whole chain with the filters' defaults (the deformation with 10 iterations, to
keep the run short; every iteration takes the same code path): contouring, smoothing, the parts,
the check, triangles to simplex, resolution control (cell count), the topology operator,
the deformation toward the intensity image (or the label map where there is none) and its two
tables, and the deformed simplex mesh back to triangles. Each line is
"<map> <output> <sha256 of its points, cells and every array>".
"""
import hashlib
import os
import sys

from paraview.simple import *
from paraview import servermanager as sm
from vtkmodules.util.numpy_support import vtk_to_numpy

plugin, data = sys.argv[1], sys.argv[2]
shared = sys.argv[3] if len(sys.argv) > 3 else None
LoadPlugin(plugin, remote=False, ns=globals())


def say(msg):
    sys.__stdout__.write(msg + "\n")
    sys.__stdout__.flush()


def add_array(h, a):
    if a is None:
        return
    h.update((a.GetName() or "").encode())
    if a.IsA("vtkDataArray"):
        h.update(vtk_to_numpy(a).tobytes())
    else:  # string arrays
        for i in range(a.GetNumberOfValues()):
            h.update(str(a.GetValue(i)).encode())


def add_fields(h, fd):
    for i in range(fd.GetNumberOfArrays()):
        add_array(h, fd.GetAbstractArray(i))


def add_object(h, obj):
    h.update(obj.GetClassName().encode())
    if obj.IsA("vtkCompositeDataSet"):
        it = obj.NewIterator()
        it.InitTraversal()
        while not it.IsDoneWithTraversal():
            add_object(h, it.GetCurrentDataObject())
            it.GoToNextItem()
        return
    if obj.IsA("vtkTable"):
        add_fields(h, obj.GetRowData())
        return
    if obj.IsA("vtkPointSet") and obj.GetPoints():
        add_array(h, obj.GetPoints().GetData())
    if obj.IsA("vtkPolyData"):
        for cells in (obj.GetVerts(), obj.GetLines(), obj.GetPolys(), obj.GetStrips()):
            add_array(h, cells.GetOffsetsArray())
            add_array(h, cells.GetConnectivityArray())
    if obj.IsA("vtkUnstructuredGrid"):
        add_array(h, obj.GetCells().GetOffsetsArray())
        add_array(h, obj.GetCells().GetConnectivityArray())
        add_array(h, obj.GetCellTypesArray())
    if obj.IsA("vtkDataSet"):
        add_fields(h, obj.GetPointData())
        add_fields(h, obj.GetCellData())
    add_fields(h, obj.GetFieldData())


def digest(proxy, port=0, time=None):
    if time is not None:  # that time step, whatever the animation time
        proxy, port = ForceTime(Input=OutputPort(proxy, port), ForcedTime=time,
                                IgnorePipelineTime=1), 0
    h = hashlib.sha256()
    add_object(h, sm.Fetch(proxy, idx=port))
    return h.hexdigest()


def reader(path):
    if path.endswith((".nii", ".nii.gz")):
        return NIfTIWorldReader(FileName=path)
    return OpenDataFile(path)


def label_maps():
    """(name, label map, intensity image or None)."""
    yield "cit168_sample", os.path.join(data, "cit168_labels.nii.gz"), \
        os.path.join(data, "cit168_t1w.nii.gz")
    if not shared or not os.path.isdir(shared):
        return
    s = lambda *p: os.path.join(shared, *p)
    yield "cit168", s("brain_cit168_subcortical", "CIT168_maxprob_thr25_on_T1w_grid.nii.gz"), \
        s("brain_cit168_subcortical", "CIT168toMNI152-2009c_T1w_brain.nii.gz")
    yield "aal", s("brain_colin27_aal", "aal.nii.gz"), s("brain_colin27_aal", "ch2.nii.gz")
    yield "totalseg", s("ct_abdomen_totalsegmentator", "example_seg.nii.gz"), \
        s("ct_abdomen_totalsegmentator", "example_ct.nii.gz")
    yield "totalseg_split", s("ct_abdomen_totalsegmentator",
                              "example_seg_fast_force_split.nii.gz"), None
    yield "frog", s("frog_tissue_labels", "frogtissue.mhd"), None
    yield "dragon", s("stanford_dragon_decimated", "dragon_binary_h1.mha"), None


def chain(name, labels_path, image_path):
    labels = reader(labels_path)
    image = reader(image_path) if image_path else labels
    contour = MultiMaterialDualContouring(Input=labels)
    simplex = TrianglesToSimplexMesh(Input=contour)
    cells = int(sm.Fetch(simplex).GetNumberOfPoints() / 2 * 0.6) + 1  # ~60 % of the cells
    coarse = SimplexResolutionControl(Input=simplex, TargetMode="Cell Count",
                                      TargetCellCount=max(cells, 50))
    deform = MultiMaterialSimplexDeformation(Input=simplex, Image=image, Iterations=10)
    outputs = [
        ("contouring", contour, 0, None),
        ("smoothing", MultiMaterialSurfaceSmoothing(Input=contour), 0, None),
        ("parts", ExtractMaterialSurfaces(Input=contour), 0, None),
        ("check", MaterialMeshCheck(Input=contour), 0, None),
        ("simplex", simplex, 0, None),
        ("round_trip", SimplexMeshToTriangles(Input=simplex), 0, None),
        ("resolution", coarse, 0, None),
        ("resolution_stats", coarse, 1, None),
        ("TO2", SimplexTopologyOperator(Input=simplex, Operator="TO2 split a cell",
                                        CellIds=[7]), 0, None),
        ("deformation", deform, 0, 10.0),
        ("convergence", deform, 1, 10.0),
        ("mesh_stats", deform, 2, 10.0),
        ("deformed_triangles", SimplexMeshToTriangles(Input=deform), 0, 10.0),
    ]
    for what, proxy, port, time in outputs:
        say("%s %s %s" % (name, what, digest(proxy, port, time)))


for name, labels_path, image_path in label_maps():
    chain(name, labels_path, image_path)
