"""Checks what Examples/atlas_to_deformation.py wrote, then opens the state Examples/atlas_pipeline.py.

Usage: pvpython TestExamples.py <plugin .so> <Testing/Data> <example output dir> <iterations> <state>

- deform_0.vtp .. deform_<N>.vtp: N + 1 simplex meshes with the same points and cells, the
  per-vertex BoundaryLabels and the label names; the shape changes from step to step until the
  run is at rest (the last row of the statistics, before N), and not after;
- mesh_statistics.csv: one row per iteration run, the mean displacement finite and smaller at
  the end than at the start, the last row's largest displacement below the tolerance;
- frames/deform.<k>.png: N + 1 frames, the first and the last different; convergence.png;
- the state (run as ParaView runs a Python state: __file__ set) finds its data itself, its
  deformation has time steps
  0..N and a non-empty mesh with label names at the last one, and (the known truth) every
  structure ends at least 50 % closer to the atlas's own surface than it started, and within
  0.35 voxel of it.
"""
import builtins
import csv
import glob
import math
import os
import sys

from paraview.simple import *
from paraview import servermanager as sm
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.util.numpy_support import vtk_to_numpy
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mmtesting import check, failures

plugin, data, out, n, state = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), sys.argv[5]


meshes = []
for k in range(n + 1):
    r = vtkXMLPolyDataReader()
    r.SetFileName(os.path.join(out, "deform_%d.vtp" % k))
    r.Update()
    meshes.append(r.GetOutput())
counts = {(m.GetNumberOfPoints(), m.GetNumberOfCells()) for m in meshes}
check(len(counts) == 1 and meshes[0].GetNumberOfPoints() > 1000, "meshes differ in size: %s" % counts)
check(builtins.all(m.GetPointData().GetArray("BoundaryLabels") is not None for m in meshes), "BoundaryLabels missing")
check(builtins.all(m.GetFieldData().GetAbstractArray("LabelNames") is not None for m in meshes), "LabelNames missing")
check(len(glob.glob(os.path.join(out, "deform_*.vtp"))) == n + 1, "not %d mesh files" % (n + 1))

with open(os.path.join(out, "mesh_statistics.csv")) as f:
    rows = list(csv.DictReader(f))
ran = len(rows)
check(0 < ran < n, "%d statistics rows: not at rest before iteration %d" % (ran, n))
mean = [float(r["MeanDisplacement"]) for r in rows]
check(builtins.all(math.isfinite(x) for x in mean) and mean[-1] < mean[0], "mean displacement %s" % mean)
check(float(rows[-1]["MaxDisplacement"]) < 0.01, "last largest displacement %s" % rows[-1]["MaxDisplacement"])
moved = [float(abs(vtk_to_numpy(meshes[k].GetPoints().GetData()) - vtk_to_numpy(meshes[k - 1].GetPoints().GetData())).max())
         for k in range(1, n + 1)]
check(min(moved[:ran]) > 0, "a step before rest did not move the mesh: %s" % moved[:ran])
check(max(moved[ran:] + [0]) == 0, "the mesh moved after rest: %s" % moved[ran:])

frames = sorted(glob.glob(os.path.join(out, "frames", "deform.*.png")))
check(len(frames) == n + 1, "%d frames" % len(frames))


def pixels(path):
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    return vtk_to_numpy(r.GetOutput().GetPointData().GetScalars())


if len(frames) == n + 1:
    check((pixels(frames[0]) != pixels(frames[-1])).any(), "first and last frames are equal")
check(os.path.exists(os.path.join(out, "convergence.png")), "no convergence chart")

LoadPlugin(plugin, remote=False, ns=globals())
exec(compile(open(state).read(), state, "exec"), {"__file__": state, "__name__": "__vtkconsole__"})
deform = FindSource("Deform")
check(deform is not None, "no Deform in the state")
if deform is not None:
    deform.UpdatePipelineInformation()
    check(list(deform.TimestepValues) == list(range(n + 1)), "state time steps %s" % list(deform.TimestepValues))
    deform.UpdatePipeline(n)
    mesh = sm.Fetch(deform)
    check(mesh.GetNumberOfCells() > 100, "state mesh has %d cells" % mesh.GetNumberOfCells())
    check(mesh.GetFieldData().GetAbstractArray("LabelNames") is not None, "state mesh without names")
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Examples"))
    from mmtruth import DistancesToTruth
    _, rows = DistancesToTruth(FindSource("Contour"), FindSource("Simplex"), deform)
    for r in rows:
        print("%-28s %.3f -> %.3f mm" % (r["name"], r["before"], r["after"]))
    check(len(rows) == 6, "%d structures in the state's fit" % len(rows))
    far = [r for r in rows if r["after"] > 0.5 * r["before"] or r["after"] > 0.35]
    check(not far, "structures that did not come back to the truth: %s" % far)
print("examples: %d meshes, %d frames, state loaded; %d failure(s)" % (len(meshes), len(frames), len(failures)))
sys.stdout.flush()
os._exit(1 if failures else 0)  # no teardown of the state's views (X errors at exit)
