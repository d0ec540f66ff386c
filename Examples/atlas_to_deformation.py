"""The whole pipeline on the bundled CIT168 crop: atlas -> contour -> smooth -> simplex -> deform
over the template -> per-iteration files, an animation and the convergence chart.

    pvpython Examples/atlas_to_deformation.py <plugin .so> <Testing/Data> <output dir> [options]

Options: --iterations N (default 100: to rest with the defaults), --no-render (skip the pictures: no X server needed),
--write-state FILE (save the pipeline as a ParaView state, file names relative to the data
folder; Examples/atlas_pipeline.pvsm was written this way).

Writes into the output folder:
  surfaces.vtp             the contoured and smoothed structures (BoundaryLabels per triangle)
  deform_<k>.vtp           the simplex model after iteration k = 0..N (BoundaryLabels per vertex)
  convergence.csv          per iteration (Time), each structure's mean displacement
  mesh_statistics.csv      per iteration, the whole mesh's mean/max displacement, force norms
  frames/deform.<k>.png    the animation frames (atlas colours over a T1w slice)
  convergence.png          the convergence chart (Line Chart view)
and prints, per structure, the volume before and after and the mean distance moved.
The structures: left/right subthalamic nucleus (31, 32), globus pallidus interna (11, 12) and
externa (9, 10); GPi and GPe share an interface, which stays shared through every step.
"""
import os
import sys

from paraview.simple import *

plugin, data, out = sys.argv[1], sys.argv[2], sys.argv[3]
args = sys.argv[4:]
iterations = int(args[args.index("--iterations") + 1]) if "--iterations" in args else 100
render = "--no-render" not in args
state = args[args.index("--write-state") + 1] if "--write-state" in args else None
os.makedirs(out, exist_ok=True)
LoadPlugin(plugin, remote=False, ns=globals())
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mmcolors import ApplyLabelColors

# 1. The atlas and its template, at their world positions, with names and colours.
labels = NIfTIWorldReader(registrationName="cit168_labels.nii.gz",
                          FileName=os.path.join(data, "cit168_labels.nii.gz"),
                          LabelNamesFile=os.path.join(data, "cit168_labels_colors.tsv"))
t1 = NIfTIWorldReader(registrationName="cit168_t1w.nii.gz",
                      FileName=os.path.join(data, "cit168_t1w.nii.gz"), ArrayName="T1w")
# 2. Surfaces of six nuclei, 3. staircase removed (volumes kept, interfaces shared).
contour = MultiMaterialDualContouring(registrationName="Contour", Input=labels)
contour.Labels = [9, 10, 11, 12, 31, 32]
smooth = MultiMaterialSurfaceSmoothing(registrationName="Smooth", Input=contour)
# 4. The dual 2-simplex mesh, 5. the edges of the template, 6. the deformation.
simplex = TrianglesToSimplexMesh(registrationName="Simplex", Input=smooth)
edges = ImageEdgeMap(registrationName="Edges", Input=t1, KeepDiffused=1)
deform = MultiMaterialSimplexDeformation(registrationName="Deform", Input=simplex, Image=edges)
deform.Iterations = iterations  # the other settings: the defaults

SaveData(os.path.join(out, "surfaces.vtp"), proxy=smooth)
writer = CreateWriter(os.path.join(out, "deform.vtp"), deform)
writer.Writetimestepsasfileseries = 1
writer.UpdatePipeline()
deform.UpdatePipeline(iterations)
deform.UpdatePipelineInformation()
SaveData(os.path.join(out, "convergence.csv"), proxy=OutputPort(deform, 1))
SaveData(os.path.join(out, "mesh_statistics.csv"), proxy=OutputPort(deform, 2))
print("time steps: %d (0..%d)" % (len(deform.TimestepValues), iterations))
# Per structure: volume before and after, mean distance moved.
from mmreport import PrintStructureChanges
PrintStructureChanges(simplex, deform)

if render:
    view = CreateView("RenderView")
    view.ViewSize = [800, 600]
    view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    view.OrientationAxesVisibility = 0
    d = Show(deform, view)
    lut = ApplyLabelColors(deform, d, present=[9, 10, 11, 12, 31, 32])
    d.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(lut, view)
    bar.Title = "Structure"
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    bar.WindowLocation = "Upper Left Corner"
    s = Show(t1, view)
    s.SetRepresentationType("Slice")
    s.Slice = 16
    ColorBy(s, ("POINTS", "T1w"))
    GetColorTransferFunction("T1w").ApplyPreset("Grayscale", True)
    s.SetScalarBarVisibility(view, False)
    view.CameraPosition = [0, -120, 90]
    view.CameraFocalPoint = [0, -8, -4]
    view.CameraViewUp = [0, 0.6, 0.8]
    view.ResetCamera()
    GetActiveCamera().Zoom(1.5)
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    os.makedirs(os.path.join(out, "frames"), exist_ok=True)
    SaveAnimation(os.path.join(out, "frames", "deform.png"), view, ImageResolution=[800, 600],
                  FrameWindow=[0, iterations])
    chart = CreateView("XYChartView")
    chart.ViewSize = [800, 400]
    chart.LeftAxisTitle = "displacement (mm)"
    chart.BottomAxisTitle = "iteration"
    Show(OutputPort(deform, 1), chart)  # the defaults: x = Time, one series per structure
    SaveScreenshot(os.path.join(out, "convergence.png"), chart, ImageResolution=[800, 400])
    # One layout with both views, so that the state opens into them in the GUI.
    layout = CreateLayout("Atlas pipeline")
    layout.SplitVertical(0, 0.62)
    layout.AssignView(1, view)
    layout.AssignView(2, chart)
    print("frames and chart in", out)

if state:
    SaveState(state)
    # File names relative to the data folder: LoadState(state, data_directory=<Testing/Data>)
    # or, in the GUI, File > Load State > "Search files under specified directory".
    text = open(state).read().replace(os.path.abspath(data) + os.sep, "").replace(data + os.sep, "")
    open(state, "w").write(text)
    print("state:", state)
