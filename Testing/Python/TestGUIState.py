"""Run inside the ParaView GUI (paraview --dr --script=TestGUIState.py) under Xvfb.

Loads Examples/atlas_pipeline.pvsm as a user would (files searched under Testing/Data) and checks
that it opens into a visible layout: one tab holding a render view (the structures in their atlas
colours over the T1w slice) and a line chart (x = Time, one series per structure); the layout's
screenshot shows both: atlas colours in the render view's part, several distinct line colours in
the chart's. Environment: MM_TEST_DATA, MM_TEST_STATE, MM_TEST_OUTPUT (png). Exits 0 on success.
"""
import os
import sys
import traceback


def say(text):
    sys.__stdout__.write(text + "\n")
    sys.__stdout__.flush()


rc = 1
try:
    from paraview.simple import *
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    import numpy as np

    data, state, out = os.environ["MM_TEST_DATA"], os.environ["MM_TEST_STATE"], os.environ["MM_TEST_OUTPUT"]
    LoadState(state, data_directory=data)
    layouts = list(GetLayouts().values())
    views = GetViews()
    kinds = sorted(v.GetXMLName() for v in views)
    say("GUI state: %d layout(s), views %s" % (len(layouts), kinds))
    ok = len(layouts) >= 1 and "RenderView" in kinds and "XYChartView" in kinds
    layout = layouts[0]
    shown = [v for v in views if layout.GetViewLocation(v) >= 0]
    ok = ok and len(shown) == 2
    chart = [v for v in views if v.GetXMLName() == "XYChartView"][0]
    rep = [r for r in chart.Representations if r.GetProperty("XArrayName") is not None][0]
    series = sorted(rep.SeriesVisibility)
    say("GUI state: chart x %s (index %d), series %s" % (rep.XArrayName, rep.UseIndexForXAxis, series))
    ok = ok and rep.XArrayName == "Time" and rep.UseIndexForXAxis == 0 and len(series) == 6
    scene = GetAnimationScene()
    scene.AnimationTime = scene.EndTime
    SaveScreenshot(out, layout, ImageResolution=[800, 900])
    r = vtkPNGReader()
    r.SetFileName(out)
    r.Update()
    img = r.GetOutput()
    w, h, _ = img.GetDimensions()
    px = vtk_to_numpy(img.GetPointData().GetScalars())[:, :3].reshape(h, w, 3).astype(int)
    # PNG rows run bottom-up in VTK: the top view (render) is the upper rows of the image.
    top, bottom = px[h // 2:], px[: h // 3]
    saturated = lambda a: (a.max(axis=2) - a.min(axis=2)) > 60
    colours = lambda a: len({tuple(c // 32) for c in a[saturated(a)].reshape(-1, 3)})
    say("GUI state: render part %d saturated pixels (%d colour bins), chart part %d (%d bins)"
        % (saturated(top).sum(), colours(top), saturated(bottom).sum(), colours(bottom)))
    ok = ok and saturated(top).sum() > 2000 and colours(top) >= 4 and colours(bottom) >= 4
    rc = 0 if ok else 1
except Exception:
    traceback.print_exc()
    rc = 1
os._exit(rc)
