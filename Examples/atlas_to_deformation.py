"""The whole pipeline on the bundled CIT168 crop, on a fit whose answer is known: atlas ->
contour -> smooth; the same nuclei eroded by one voxel -> contour -> simplex -> deformation
toward an image made from the atlas's labels (its edges are exactly the true surfaces) ->
per-iteration files, an animation, the convergence chart, and per structure the distance to the
true surface before and after.

    pvpython Examples/atlas_to_deformation.py <plugin .so> <Testing/Data> <output dir> [options]

Options: --iterations N (default 100: to rest with the defaults), --no-render (skip the pictures: no X server needed),
--write-state FILE (save the pipeline as a ParaView state, file names relative to the data
folder; Examples/atlas_pipeline.pvsm was written this way).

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
state = args[args.index("--write-state") + 1] if "--write-state" in args else None
os.makedirs(out, exist_ok=True)
LoadPlugin(plugin, remote=False, ns=globals())
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mmcolors import ApplyLabelColors
from mmtruth import ErodedLabels, ImageFromLabels, PrintDistancesToTruth

# 1. The atlas at its world position, with names and colours.
labels = NIfTIWorldReader(registrationName="cit168_labels.nii.gz",
                          FileName=os.path.join(data, "cit168_labels.nii.gz"),
                          LabelNamesFile=os.path.join(data, "cit168_labels_colors.tsv"))
# 2. Surfaces of six nuclei (the truth), 3. staircase removed (volumes kept, interfaces shared).
nuclei = [9, 10, 11, 12, 31, 32]
contour = MultiMaterialDualContouring(registrationName="Contour", Input=labels)
contour.Labels = nuclei
smooth = MultiMaterialSurfaceSmoothing(registrationName="Smooth", Input=contour)
# 4. The known-truth image, 5. the nuclei one voxel too small, their 2-simplex mesh,
# 6. the deformation back toward the image (the defaults).
image = ImageFromLabels(labels, nuclei, registrationName="Image from the labels")
eroded = ErodedLabels(labels, nuclei, 1, registrationName="Eroded by 1 voxel")
start = MultiMaterialDualContouring(registrationName="Start", Input=eroded)
start.Labels = nuclei
simplex = TrianglesToSimplexMesh(registrationName="Simplex", Input=start)
deform = MultiMaterialSimplexDeformation(registrationName="Deform", Input=simplex, Image=image)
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
# Per structure: distance to the truth at the start and fitted; volume before and after.
PrintDistancesToTruth(contour, simplex, deform)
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
    s = Show(image, view)
    s.SetRepresentationType("Slice")
    s.Slice = 16
    ColorBy(s, ("POINTS", "Intensity"))
    GetColorTransferFunction("Intensity").ApplyPreset("Grayscale", True)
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
