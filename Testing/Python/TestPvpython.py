"""pvpython test: the three filters through paraview.simple on the bundled CIT168 sample.

Usage: pvpython TestPvpython.py <plugin .so> <Testing/Data>
"""
import os
import sys

from paraview.simple import *
from paraview import servermanager as sm
import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mmtesting import bad_labels, check, failures, table_rows

plugin, data = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, remote=False, ns=globals())


labels = XMLImageDataReader(FileName=[os.path.join(data, "cit168_labels.vti")])
# Made before the reader ran, the filter still gets the array the GUI would pick (the
# vtkSMInputArrayInitializationHelper); a caller's choice is kept.
dc = MultiMaterialDualContouring(Input=labels)
check(list(dc.LabelArray) == ["POINTS", "labels"], "Label Array of a new filter: %s" % list(dc.LabelArray))
chosen = MultiMaterialDualContouring(Input=labels, LabelArray=["CELLS", "other"])
check(list(chosen.LabelArray) == ["CELLS", "other"], "Label Array set by the caller: %s" % list(chosen.LabelArray))
Delete(chosen)
t1_new = XMLImageDataReader(FileName=[os.path.join(data, "cit168_t1w.vti")])
em_new = ImageEdgeMap(Input=t1_new)
check(list(em_new.ImageArray) == ["POINTS", "T1w"], "Image Array of a new edge map: %s" % list(em_new.ImageArray))
Delete(em_new)
Delete(t1_new)
mesh = sm.Fetch(dc)
check(mesh.GetNumberOfCells() > 50000, "triangles %d" % mesh.GetNumberOfCells())
bl = vtk_to_numpy(mesh.GetCellData().GetArray("BoundaryLabels")).reshape(-1, 2)
check(np.all((bl[:, 1] == 0) | (bl[:, 0] < bl[:, 1])) and np.all(bl[:, 0] != 0), "BoundaryLabels convention")
check(mesh.GetPointData().GetArray("NodeTypes") is not None, "NodeTypes")
b = mesh.GetBounds()
check(-41 <= b[0] and b[1] <= 40 and -42 <= b[2] and b[3] <= 30 and -24 <= b[4] and b[5] <= 31,
      "world bounds %s" % (b,))

rows = table_rows(sm.Fetch(MaterialMeshCheck(Input=dc)))
check(len(rows) == 32, "32 labels, got %d" % len(rows))
check(not bad_labels(rows), "labels not closed/manifold/oriented: %s" % bad_labels(rows))
stn = [r for r in rows if r["Label"] in (31, 32)]
check(len(stn) == 2 and all(200 < r["Volume"] < 260 for r in stn), "STN volumes %s" % [r["Volume"] for r in stn])

# Only the subthalamic nuclei and the globus pallidus interna.
dc2 = MultiMaterialDualContouring(Input=labels, Labels=[31, 32, 11, 12])
rows2 = table_rows(sm.Fetch(MaterialMeshCheck(Input=dc2)))
check([int(r["Label"]) for r in rows2] == [11, 12, 31, 32], "selected labels %s" % [r["Label"] for r in rows2])
check(not bad_labels(rows2), "selected labels not closed")

ex = ExtractMaterialSurfaces(Input=dc2)
mb = sm.Fetch(ex)
names = [mb.GetMetaData(i).Get(mb.NAME()) for i in range(mb.GetNumberOfBlocks())]
check(names == ["Label 11", "Label 12", "Label 31", "Label 32"], "block names %s" % names)

# Iso-value mode on the T1w template, and the QEF / smoothing options.
t1 = XMLImageDataReader(FileName=[os.path.join(data, "cit168_t1w.vti")])
iso = MultiMaterialDualContouring(Input=t1, ContourMode="Iso-Value", IsoValue=120.0)
iso.LabelArray = ["POINTS", "T1w"]
rows3 = table_rows(sm.Fetch(MaterialMeshCheck(Input=iso)))
check(len(rows3) == 1 and not bad_labels(rows3), "iso surface %s" % rows3)
for props in ({"VertexPlacement": "QEF (clamped)"}, {"BoundarySmoothing": 1}, {"PadBoundary": 1},
              {"JoinDiagonalContacts": 0}):
    f = MultiMaterialDualContouring(Input=labels, **props)
    r = table_rows(sm.Fetch(MaterialMeshCheck(Input=f)))
    check(len(r) == 32 and not bad_labels(r), "option %s" % props)

# Image Edge Map on the T1w template: world-unit gradient arrays on the same grid.
em = ImageEdgeMap(Input=t1, KeepDiffused=1)
em.ImageArray = ["POINTS", "T1w"]
emd = sm.Fetch(em)
check(emd.GetNumberOfPoints() == sm.Fetch(t1).GetNumberOfPoints(), "edge map grid")
check(emd.GetPointData().GetArray("EdgeGradient").GetNumberOfComponents() == 3, "EdgeGradient")
mag = vtk_to_numpy(emd.GetPointData().GetArray("EdgeMagnitude"))
check(mag.max() > 0 and np.all(np.isfinite(mag)), "EdgeMagnitude finite, not all zero")
check(emd.GetPointData().GetArray("Diffused") is not None, "Diffused kept")

# Multi-Material Surface Smoothing on the atlas contour: same triangles, every label still
# closed, volumes kept (Input Mesh) or set to the voxel volumes (Label Voxels), no vertex more
# than a voxel from its input position (1 mm voxels, Voxel Distance constraint), smoother than
# the contour (CreaseFraction).
smooth = MultiMaterialSurfaceSmoothing(Input=dc)
sm_mesh = sm.Fetch(smooth)
check(sm_mesh.GetNumberOfCells() == mesh.GetNumberOfCells(), "smoothing keeps the triangles")
rows_s = table_rows(sm.Fetch(MaterialMeshCheck(Input=smooth)))
check(len(rows_s) == 32 and not bad_labels(rows_s), "smoothed labels closed: %s" % bad_labels(rows_s))
vol_before = {r["Label"]: r["Volume"] for r in rows}
worst = max(abs(r["Volume"] / vol_before[r["Label"]] - 1) for r in rows_s)
check(worst < 1e-5, "smoothing keeps volumes (worst %g)" % worst)
move = vtk_to_numpy(sm_mesh.GetPointData().GetArray("SmoothingDisplacement"))
check(0.1 < move.max() <= 1 + 1e-3, "displacement %g" % move.max())
creases = lambda rs: sorted(r["CreaseFraction"] for r in rs)[len(rs) // 2]
check(creases(rows_s) < 0.5 * creases(rows), "creases %g -> %g" % (creases(rows), creases(rows_s)))
smooth_vox = MultiMaterialSurfaceSmoothing(Input=dc, VolumeTarget="Label Voxels")
fd = sm.Fetch(dc).GetFieldData()
counts = dict(zip(vtk_to_numpy(fd.GetArray("LabelVoxelValues")), vtk_to_numpy(fd.GetArray("LabelVoxelCounts"))))
rows_v = table_rows(sm.Fetch(MaterialMeshCheck(Input=smooth_vox)))
worst_v = max(abs(r["Volume"] / counts[r["Label"]] - 1) for r in rows_v)  # 1 mm voxels
check(len(counts) == 32 and worst_v < 1e-5, "Label Voxels volumes (worst %g)" % worst_v)
print("smoothing: worst volume change %.1e, max displacement %.3f mm, Label Voxels worst %.1e"
      % (worst, move.max(), worst_v))

# The smoothed atlas is crossing-free (Material Mesh Check's exact columns) and goes to TetGen
# through SaveData(".smesh"); its tetrahedra come back through OpenDataFile(".1.ele") with
# their labels, each label's tetrahedra adding up to its surface volume.
for r in rows_s:
    for c in ("SelfCrossingPairs", "CrossingPairsWithOthers", "ZeroAreaTriangles", "CoincidentVertices"):
        check(r[c] == 0, "smoothed label %d: %s = %d" % (r["Label"], c, r[c]))
import shutil
import subprocess
import tempfile
out_dir = tempfile.mkdtemp(prefix="mm-tetgen-")
smesh = os.path.join(out_dir, "atlas.smesh")
SaveData(smesh, proxy=smooth)
check(os.path.exists(smesh), "SaveData wrote %s" % smesh)
tetgen = shutil.which("tetgen")
check(tetgen is not None, "tetgen is installed (Testing/setup-debian.sh)")
if tetgen and os.path.exists(smesh):
    rc = subprocess.call([tetgen, "-pq1.4AYQ", smesh])
    check(rc == 0, "tetgen -pq1.4AY returned %d" % rc)
    tets = OpenDataFile(os.path.join(out_dir, "atlas.1.ele"))
    check(tets is not None and tets.GetXMLName() == "TetGenReader", "OpenDataFile picks the TetGen reader")
    grid = sm.Fetch(tets)
    lab = vtk_to_numpy(grid.GetCellData().GetArray("Label"))
    from vtkmodules.vtkFiltersVerdict import vtkCellSizeFilter
    sizes = vtkCellSizeFilter()
    sizes.SetInputData(grid)
    sizes.Update()
    vol = vtk_to_numpy(sizes.GetOutput().GetCellData().GetArray("Volume"))
    surface = {r["Label"]: r["Volume"] for r in rows_s}
    worst_t = max(abs(vol[lab == l].sum() / v - 1) for l, v in surface.items())
    check(worst_t < 1e-8 and vol.min() > 0, "tetrahedra per label (worst %g)" % worst_t)
    print("TetGen: %d tetrahedra, worst label volume difference %.1e" % (len(lab), worst_t))
shutil.rmtree(out_dir, ignore_errors=True)

print("%d passed, %d failed" % (0 if failures else 1, len(failures)))
sys.exit(1 if failures else 0)
