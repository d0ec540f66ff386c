"""The main job on the bundled sample (README command a).

Reads the CIT168 deep-brain nuclei (32 labels, including the subthalamic nucleus and the globus
pallidus interna/externa) with the NIfTI World Reader at their world position, with their names
and colours, contours them, smooths the staircase away (interfaces, junctions and volumes kept,
nothing crossing), checks every structure, and writes:
  <out>/cit168_surfaces.vtp    the multi-material mesh as contoured (BoundaryLabels, NodeTypes)
  <out>/cit168_smoothed.vtp    the same mesh smoothed (the one shown and checked)
  <out>/cit168_structures.vtm  one closed outward smoothed surface per structure (named blocks)
  <out>/cit168_check.csv       the Material Mesh Check table of the smoothed mesh
  <out>/cit168.png             a screenshot of the smoothed mesh in the atlas colours (needs an X
                               server, e.g. Xvfb)
Usage: pvpython RunSample.py <plugin .so> <Testing/Data> <output dir> [--no-screenshot]
"""
import csv
import os
import sys

from paraview.simple import *
from paraview import servermanager as sm

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
sys.path.insert(0, os.path.join(here, "..", "..", "Examples"))
from mmtesting import table_rows, bad_labels
from mmcolors import ApplyLabelColors

plugin, data, out = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(out, exist_ok=True)
LoadPlugin(plugin, remote=False, ns=globals())
labels = NIfTIWorldReader(FileName=os.path.join(data, "cit168_labels.nii.gz"),
                          LabelNamesFile=os.path.join(data, "cit168_labels_colors.tsv"))
raw = MultiMaterialDualContouring(Input=labels)
SaveData(os.path.join(out, "cit168_surfaces.vtp"), proxy=raw)
dc = MultiMaterialSurfaceSmoothing(Input=raw)
SaveData(os.path.join(out, "cit168_smoothed.vtp"), proxy=dc)
SaveData(os.path.join(out, "cit168_structures.vtm"), proxy=ExtractMaterialSurfaces(Input=dc))
rows = table_rows(sm.Fetch(MaterialMeshCheck(Input=dc)))
with open(os.path.join(out, "cit168_check.csv"), "w", newline="") as f:
    w = csv.writer(f)
    keys = list(rows[0])
    w.writerow(keys)
    for r in rows:
        w.writerow([int(r["Label"]) if k == "Label" else r[k] for k in keys])
info = dc.GetDataInformation()
print("%d structures, %d triangles, %d points, contoured and smoothed"
      % (len(rows), info.GetNumberOfCells(), info.GetNumberOfPoints()))
print("%-4s %-36s %8s %8s %6s %6s %9s %9s" % ("", "structure", "tris", "volume", "holes", "nonman", "outward", "crossings"))
crossing = 0
for r in rows:
    crossing += r["SelfCrossingPairs"] + r["CrossingPairsWithOthers"]
    print("%-4d %-36s %8d %8.1f %6d %6d %9s %9d" % (r["Label"], r["Name"], r["Triangles"],
          r["Volume"], r["BoundaryEdges"], r["NonManifoldEdges"] + r["NonManifoldVertices"],
          "yes" if r["Oriented"] == 1 else "NO", r["SelfCrossingPairs"] + r["CrossingPairsWithOthers"]))

if "--no-screenshot" not in sys.argv:
    view = CreateView("RenderView")
    view.ViewSize = [1000, 700]
    view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    view.OrientationAxesVisibility = 0
    d = Show(dc, view)
    d.SetRepresentationType("Surface")
    ApplyLabelColors(dc, d)
    d.SetScalarBarVisibility(view, False)
    t1 = NIfTIWorldReader(FileName=os.path.join(data, "cit168_t1w.nii.gz"), ArrayName="T1w")
    s = Show(t1, view)
    s.SetRepresentationType("Slice")
    s.Slice = 16
    ColorBy(s, ("POINTS", "T1w"))
    GetColorTransferFunction("T1w").ApplyPreset("Grayscale", True)
    s.SetScalarBarVisibility(view, False)
    view.CameraPosition = [-20, -150, 110]
    view.CameraFocalPoint = [0, -6, 0]
    view.CameraViewUp = [0, 0.5, 1]
    view.CameraParallelProjection = 0
    Render(view)
    view.ResetCamera()
    GetActiveCamera().Zoom(1.6)
    SaveScreenshot(os.path.join(out, "cit168.png"), view, ImageResolution=[1000, 700])
    print("screenshot of the smoothed mesh:", os.path.join(out, "cit168.png"))
bad = bad_labels(rows)
print("%d structures closed, 2-manifold and outward; %d not; %d crossing triangle pairs"
      % (len(rows) - len(bad), len(bad), crossing))
sys.stdout.flush()
# os._exit: tearing the render window down under Xvfb can raise a GLX error after the work is done.
os._exit(1 if bad or crossing or len(rows) != 32 else 0)
