"""Run inside the ParaView GUI (paraview --dr --script=TestGUIState.py) under Xvfb.

Opens the state Examples/atlas_pipeline.py as File > Load State does (the file run with __file__
set; the state finds its data beside itself) and checks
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
    data, state, out = os.environ["MM_TEST_DATA"], os.environ["MM_TEST_STATE"], os.environ["MM_TEST_OUTPUT"]
    sys.path.insert(0, os.path.join(data, "..", "Python"))  # no __file__ under --script
    from mmtesting import layout_colours
    exec(compile(open(state).read(), state, "exec"), {"__file__": state, "__name__": "__vtkconsole__"})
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
    top, top_bins, bottom, bottom_bins = layout_colours(out)
    say("GUI state: render part %d saturated pixels (%d colour bins), chart part %d (%d bins)"
        % (top, top_bins, bottom, bottom_bins))
    ok = ok and top > 2000 and top_bins >= 4 and bottom_bins >= 4
    rc = 0 if ok else 1
except Exception:
    traceback.print_exc()
    rc = 1
os._exit(rc)
