"""Run inside the ParaView GUI (paraview --dr --script=TestGUIChart.py) under Xvfb.

The deformation's convergence chart is readable with no settings, with many structures: the
bundled CIT168 (32 structures) and, when ../shared/data is there, AAL on Colin27 (116). Shown
in a Line Chart view: x is Time (the iteration), the 10 structures that moved most are drawn
(all of them when there are no more), each in its own colour (pairwise distinct), the others
hidden but listed; the axes have titles and, when series are hidden, the chart's title says so.
The screenshot holds every drawn line's colour (at least 20 pixels each).
Prints "GUI chart: ... 0 failure(s)". Environment: MM_TEST_DATA (Testing/Data), MM_TEST_OUTPUT
(png prefix).
"""
import os
import sys
import traceback


sys.path.insert(0, os.path.join(os.environ["MM_TEST_DATA"], "..", "Python"))  # no __file__ here
from mmtesting import check, failures, say, screen_pixels

try:
    from paraview.simple import *
    import numpy as np

    data, out = os.environ["MM_TEST_DATA"], os.environ["MM_TEST_OUTPUT"]
    shared = os.path.join(data, "..", "..", "..", "shared", "data")
    cases = [("cit168", os.path.join(data, "cit168_labels.nii.gz"), "", os.path.join(data, "cit168_t1w.nii.gz"), 32)]
    aal = os.path.join(shared, "brain_colin27_aal")
    if os.path.exists(os.path.join(aal, "aal.nii.gz")):
        cases.append(("aal", os.path.join(aal, "aal.nii.gz"), os.path.join(aal, "labels.tsv"),
                      os.path.join(aal, "ch2.nii.gz"), 116))
    else:
        say("GUI chart: no ../shared/data, AAL skipped")
    steps = 3
    for name, labels_file, names_file, image_file, structures in cases:
        labels = NIfTIWorldReader(FileName=labels_file, LabelNamesFile=names_file)
        image = NIfTIWorldReader(FileName=image_file)
        simplex = TrianglesToSimplexMesh(Input=MultiMaterialDualContouring(Input=labels))
        deform = MultiMaterialSimplexDeformation(Input=simplex, Image=image, Iterations=steps)
        chart = CreateView("XYChartView")
        AssignViewToLayout(chart, CreateLayout(name))
        rep = Show(OutputPort(deform, 1), chart)
        chart.ViewTime = steps
        path = "%s-%s.png" % (out, name)
        SaveScreenshot(path, chart, ImageResolution=[800, 450])
        visible = list(rep.SeriesVisibility)
        flat = list(rep.SeriesColor)
        colour = {flat[i]: tuple(float(x) for x in flat[i + 1:i + 4]) for i in range(0, len(flat), 4)}
        drawn = [colour.get(s) for s in visible]
        say("GUI chart: %s %d structures, x %s (index %d), %d drawn %s, titles %r %r %r"
            % (name, structures, rep.XArrayName, rep.UseIndexForXAxis, len(visible), visible[:3],
               chart.LeftAxisTitle, chart.BottomAxisTitle, chart.ChartTitle))
        check(rep.XArrayName == "Time" and rep.UseIndexForXAxis == 0, "%s: x is not Time" % name)
        check(len(visible) == min(structures, 10), "%s: %d series drawn" % (name, len(visible)))
        check(None not in drawn and len(set(drawn)) == len(drawn), "%s: line colours %s" % (name, drawn))
        check(chart.LeftAxisTitle != "" and chart.BottomAxisTitle == "iteration", "%s: axis titles" % name)
        check((structures > 10) == ("of %d" % structures in chart.ChartTitle), "%s: title %r" % (name, chart.ChartTitle))
        px = screen_pixels(path)
        pixels = [int(np.sum(np.all(np.abs(px - np.array(c) * 255) <= 24, axis=1))) for c in drawn if c]
        say("GUI chart: %s pixels per line colour %s" % (name, pixels))
        check(len(pixels) == len(visible) and min(pixels) >= 20, "%s: lines on screen %s" % (name, pixels))
except Exception:
    failures.append(traceback.format_exc())
    say(traceback.format_exc())
say("GUI chart: %d chart(s), %d failure(s)" % (len(cases) if "cases" in dir() else 0, len(failures)))
os._exit(1 if failures else 0)
