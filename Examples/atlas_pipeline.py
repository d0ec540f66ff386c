"""A ParaView state: the atlas pipeline of atlas_to_deformation.py, opened into its layout.

    paraview --state=Examples/atlas_pipeline.py        (from the clone, Examples/ or anywhere)
    File > Load State > Examples/atlas_pipeline.py     (in a running ParaView)

The data is found beside this file (../Testing/Data), whatever the working folder; the plugin is
loaded from ../build when ParaView has not loaded it already (PV_PLUGIN_PATH or Manage Plugins).
One tab: the six nuclei fitted back to the image made from the atlas's labels (atlas colours,
the legend of their names, a slice of the image), and below it their convergence chart (one
line per structure, the time steps of the run). atlas_to_deformation.py builds the same
pipeline with Pipeline() and Views() below, and writes its files and pictures.
With the environment variable MM_STATE_SCREENSHOT set, the state also saves the layout there.
"""
import os
import sys

from paraview.simple import *

HERE = os.path.dirname(os.path.abspath(__file__))
NUCLEI = [9, 10, 11, 12, 31, 32]  # left/right GPe, GPi, STN; GPi and GPe share an interface


def LoadMeshingPlugin(ns):
    """Loads the plugin into ns unless ParaView has it already."""
    if "MultiMaterialDualContouring" in ns:
        return
    plugin = os.path.join(HERE, "..", "build", "lib", "paraview-5.11", "plugins",
                          "MultiMaterialMeshing", "MultiMaterialMeshing.so")
    if not os.path.exists(plugin):
        raise RuntimeError("The MultiMaterialMeshing plugin is not loaded and not built at %s: "
                           "build it (README, command (a)) or load it in Tools > Manage Plugins."
                           % os.path.normpath(plugin))
    LoadPlugin(plugin, remote=False, ns=ns)


def Pipeline(ns, data, iterations=100):
    """The proxies of the known-truth fit, by name: labels, contour, smooth, image, eroded,
    start, simplex, deform (its other settings the defaults)."""
    sys.path.insert(0, HERE)
    from mmtruth import ErodedLabels, ImageFromLabels
    LoadMeshingPlugin(ns)
    p = {}
    # 1. The atlas at its world position, with names and colours.
    p["labels"] = ns["NIfTIWorldReader"](
        registrationName="cit168_labels.nii.gz", FileName=os.path.join(data, "cit168_labels.nii.gz"),
        LabelNamesFile=os.path.join(data, "cit168_labels_colors.tsv"))
    # 2. Surfaces of the nuclei (the truth), 3. staircase removed (volumes kept, interfaces shared).
    p["contour"] = ns["MultiMaterialDualContouring"](registrationName="Contour", Input=p["labels"],
                                                     Labels=NUCLEI)
    p["smooth"] = ns["MultiMaterialSurfaceSmoothing"](registrationName="Smooth", Input=p["contour"])
    # 4. The known-truth image, 5. the nuclei one voxel too small, their 2-simplex mesh,
    # 6. the deformation back toward the image (the defaults).
    p["image"] = ImageFromLabels(p["labels"], NUCLEI, registrationName="Image from the labels")
    p["eroded"] = ErodedLabels(p["labels"], NUCLEI, 1, registrationName="Eroded by 1 voxel")
    p["start"] = ns["MultiMaterialDualContouring"](registrationName="Start", Input=p["eroded"],
                                                   Labels=NUCLEI)
    p["simplex"] = ns["TrianglesToSimplexMesh"](registrationName="Simplex", Input=p["start"])
    p["deform"] = ns["MultiMaterialSimplexDeformation"](registrationName="Deform", Input=p["simplex"],
                                                        Image=p["image"], Iterations=iterations)
    return p


def Views(p):
    """The render view (fit, legend, image slice) and the convergence chart, in one layout.
    Returns (view, chart, layout)."""
    from mmcolors import ApplyLabelColors
    view = CreateView("RenderView")
    view.ViewSize = [800, 600]
    view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    view.OrientationAxesVisibility = 0
    d = Show(p["deform"], view)
    lut = ApplyLabelColors(p["deform"], d, view, present=NUCLEI)
    bar = GetScalarBar(lut, view)
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    bar.TitleFontSize = bar.LabelFontSize = 12
    bar.WindowLocation = "Upper Left Corner"
    s = Show(p["image"], view)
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
    chart = CreateView("XYChartView")
    chart.ViewSize = [800, 400]
    chart.LeftAxisTitle = "displacement (mm)"
    chart.BottomAxisTitle = "iteration"
    chart.LeftAxisTitleFontSize = chart.BottomAxisTitleFontSize = 14
    series = Show(OutputPort(p["deform"], 1), chart)  # one series per structure
    series.UseIndexForXAxis = 0
    series.XArrayName = "Time"  # the iteration
    layout = CreateLayout("Atlas pipeline")
    layout.SplitVertical(0, 0.62)
    layout.AssignView(1, view)
    layout.AssignView(2, chart)
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    return view, chart, layout


def RemoveEmptyLayouts():
    """The GUI starts with a layout holding an empty render view: remove it, so that the state's
    layout is the only tab."""
    for view in list(GetViews()):
        if not any(r.Visibility for r in view.Representations):
            layout = GetLayout(view)
            Delete(view)
            if layout is not None and not [v for v in GetViews() if GetLayout(v) == layout]:
                RemoveLayout(layout)


if __name__ != "atlas_pipeline":  # run as a state ("__vtkconsole__") or a script, not imported
    RemoveEmptyLayouts()
    pipeline = Pipeline(globals(), os.path.join(HERE, "..", "Testing", "Data"))
    render, chart, layout = Views(pipeline)
    scene = GetAnimationScene()
    scene.AnimationTime = scene.EndTime  # the fit at rest
    SetActiveView(render)
    if os.environ.get("MM_STATE_SCREENSHOT"):
        SaveScreenshot(os.environ["MM_STATE_SCREENSHOT"], layout, ImageResolution=[800, 900])
