"""The whole pipeline on the bundled CIT168 crop, on a fit whose answer is known: atlas ->
contour -> smooth; the same nuclei eroded by one voxel -> contour -> simplex -> deformation
toward an image made from the atlas's labels (its edges are exactly the true surfaces) ->
per-iteration files, an animation, the convergence chart, and per structure the distance to the
true surface before and after.

    pvpython Examples/atlas_to_deformation.py <plugin .so> <Testing/Data> <output dir> [options]

Options: --iterations N (default 100: to rest with the defaults), --no-render (skip the
pictures: no X server needed). The pipeline and the views are those of the ParaView state
Examples/atlas_pipeline.py (paraview --state=Examples/atlas_pipeline.py opens them).

Writes into the output folder:
  surfaces.vtp             the contoured and smoothed structures (BoundaryLabels per triangle)
  deform_<k>.vtp           the simplex model after iteration k = 0..N (BoundaryLabels per vertex)
  convergence.csv          per iteration (Time), each structure's mean displacement
  mesh_statistics.csv      per iteration, the whole mesh's mean/max displacement, force norms
  frames/deform.<k>.png    the animation frames (atlas colours over a slice of the image)
  convergence.png          the convergence chart (Line Chart view)
and prints, per structure, the mean distance to the true surface (the atlas's own) at the start
and after the fit, and the volume before and after with the mean distance moved.
The structures: left/right subthalamic nucleus (31, 32), globus pallidus interna (11, 12) and
externa (9, 10); GPi and GPe share an interface, which stays shared through every step. The
image (Examples/mmtruth.py: one intensity per structure, a +-10 % bias field, a 0.6-voxel blur,
noise at contrast-to-noise 6, seeded) is the model the test suite checks the deformation on
(Filters.TestDeformationKnownTruth).
"""
import os
import sys

from paraview.simple import *

plugin, data, out = sys.argv[1], sys.argv[2], sys.argv[3]
args = sys.argv[4:]
iterations = int(args[args.index("--iterations") + 1]) if "--iterations" in args else 100
render = "--no-render" not in args
os.makedirs(out, exist_ok=True)
LoadPlugin(plugin, remote=False, ns=globals())
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from atlas_pipeline import Pipeline, Views
from mmtruth import PrintDistancesToTruth

p = Pipeline(globals(), data, iterations)
deform = p["deform"]
SaveData(os.path.join(out, "surfaces.vtp"), proxy=p["smooth"])
writer = CreateWriter(os.path.join(out, "deform.vtp"), deform)
writer.Writetimestepsasfileseries = 1
writer.UpdatePipeline()
deform.UpdatePipeline(iterations)
deform.UpdatePipelineInformation()
SaveData(os.path.join(out, "convergence.csv"), proxy=OutputPort(deform, 1))
SaveData(os.path.join(out, "mesh_statistics.csv"), proxy=OutputPort(deform, 2))
print("time steps: %d (0..%d)" % (len(deform.TimestepValues), iterations))
# Per structure: distance to the truth at the start and fitted; volume before and after.
PrintDistancesToTruth(p["contour"], p["simplex"], deform)
from mmreport import PrintStructureChanges
PrintStructureChanges(p["simplex"], deform)

if render:
    from mmcolors import HaveDisplay
    if HaveDisplay():
        view, chart, layout = Views(p)
        os.makedirs(os.path.join(out, "frames"), exist_ok=True)
        SaveAnimation(os.path.join(out, "frames", "deform.png"), view, ImageResolution=[800, 600],
                      FrameWindow=[0, iterations])
        SaveScreenshot(os.path.join(out, "convergence.png"), chart, ImageResolution=[800, 400])
        print("frames and chart in", out)
