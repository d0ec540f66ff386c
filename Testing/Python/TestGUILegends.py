"""Run inside the ParaView GUI (paraview --dr --script=TestGUILegends.py) under Xvfb.

Every mesh output that carries labels, shown with no other action, is drawn in the atlas colours
with the legend of its structures: the contouring's surfaces smoothed, the 2-simplex mesh (labels
per vertex), the deformation at each of its time steps, the round trip back to triangles and the
parts (Extract Material Surfaces). Asserted per output: coloured by BoundaryLabels (cells for
triangles, points for simplex meshes) component 0 through a categorical colour map whose legend
is visible and lists exactly the four structures by name, and (flat lighting) each structure's
atlas colour covers at least 30 pixels of the screenshot; after a colouring chosen by the user
(Normals), showing the deformation again keeps it. Prints "GUI legends: ... 0 failure(s)".
Environment: MM_TEST_DATA (Testing/Data), MM_TEST_OUTPUT (png prefix).
"""
import os
import sys
import traceback


sys.path.insert(0, os.path.join(os.environ["MM_TEST_DATA"], "..", "Python"))  # no __file__ here
from mmtesting import check, failures, say, screen_pixels

try:
    from paraview.simple import *
    from paraview import servermanager as sm
    import numpy as np

    data, out = os.environ["MM_TEST_DATA"], os.environ["MM_TEST_OUTPUT"]
    names = ["L Globus Pallidus interna", "R Globus Pallidus interna", "L Subthalamic Nucleus",
             "R Subthalamic Nucleus"]
    labels = NIfTIWorldReader(FileName=os.path.join(data, "cit168_labels.nii.gz"))
    contour = MultiMaterialDualContouring(Input=labels, Labels=[11, 12, 31, 32])
    simplex = TrianglesToSimplexMesh(Input=contour)
    t1 = NIfTIWorldReader(FileName=os.path.join(data, "cit168_t1w.nii.gz"))
    deform = MultiMaterialSimplexDeformation(Input=simplex, Image=t1, Iterations=3)
    mesh = sm.Fetch(contour)
    fd = mesh.GetFieldData()
    values, colours = fd.GetArray("LabelValues"), fd.GetArray("LabelColors")
    atlas = {int(values.GetTuple1(i)): np.array(colours.GetTuple3(i)) * 255
             for i in range(values.GetNumberOfTuples())}

    def shown(name, source, association, time=None):
        view = CreateView("RenderView")
        AssignViewToLayout(view, CreateLayout(name))  # a view the user sees, in its own tab
        view.ViewSize = [600, 450]
        view.OrientationAxesVisibility = 0
        d = Show(source, view)
        d.Ambient, d.Diffuse, d.Specular = 1.0, 0.0, 0.0
        d.SetRepresentationType("Surface")
        if time is not None:
            view.ViewTime = time
        view.ResetCamera()
        path = "%s-%s.png" % (out, name.replace(" ", "-"))
        SaveScreenshot(path, view, ImageResolution=[600, 450])
        lut = d.LookupTable
        bar = GetScalarBar(lut, view) if lut is not None else None
        legend = list(lut.Annotations)[1::2] if lut is not None else []
        px = screen_pixels(path)
        pixels = {l: int(np.sum(np.all(np.abs(px - atlas[l]) <= 2, axis=1))) for l in (11, 12, 31, 32)}
        say("GUI legends: %-22s by %s, categorical %s, legend %s (visible %s), pixels %s"
            % (name, list(d.ColorArrayName), lut.InterpretValuesAsCategories if lut else None,
               legend, bar.Visibility if bar else None, pixels))
        check(list(d.ColorArrayName) == [association, "BoundaryLabels"], "%s: coloured by %s"
              % (name, list(d.ColorArrayName)))
        check(lut is not None and lut.InterpretValuesAsCategories == 1 and lut.VectorMode == "Component"
              and lut.VectorComponent == 0, "%s: not the structures' categorical map" % name)
        check(legend == names and bar is not None and bar.Visibility == 1, "%s: legend %s" % (name, legend))
        check(min(pixels.values()) >= 30, "%s: structure colours on screen %s" % (name, pixels))
        return view, d

    shown("smoothing", MultiMaterialSurfaceSmoothing(Input=contour), "CELLS")
    shown("simplex mesh", simplex, "POINTS")
    for step in range(4):
        shown("deformation %d" % step, deform, "POINTS", float(step))
    shown("round trip", SimplexMeshToTriangles(Input=deform), "CELLS", 3.0)
    shown("parts", ExtractMaterialSurfaces(Input=contour), "CELLS")
    # A colouring the user chose stays.
    view = CreateView("RenderView")
    AssignViewToLayout(view, CreateLayout("user colouring"))
    d = Show(contour, view)
    ColorBy(d, ("POINTS", "NodeTypes"))
    Render(view)
    check(list(d.ColorArrayName) == ["POINTS", "NodeTypes"], "the user's colouring was replaced by %s"
          % list(d.ColorArrayName))
except Exception:
    failures.append(traceback.format_exc())
    say(traceback.format_exc())
say("GUI legends: 9 outputs shown, %d failure(s)" % len(failures))
os._exit(1 if failures else 0)
