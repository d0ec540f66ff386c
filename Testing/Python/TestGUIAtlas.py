"""Run inside the ParaView GUI (paraview --dr --script=TestGUIAtlas.py) under Xvfb.

In the real ParaView window:
1. File > Open of a .nii.gz offers the NIfTI World Reader (the reader factory lists it);
2. the atlas and its template, read with it, overlap (the atlas bounds inside the template's);
3. Multi-Material Dual Contouring with a label names file: names and colours reach the output,
   Extract Material Surfaces names its blocks after them, and the view shows the structures in
   their atlas colours (the atlas colours are found in the screenshot);
4. progress: the session's progress handler (what drives the status-bar progress bar) reports
   the contouring and the deformation; abort: a deformation aborted at its first progress report
   returns with an empty output, and gives the full mesh again once the abort is cleared.
Environment: MM_TEST_DATA (Testing/Data), MM_TEST_OUTPUT (PNG path). Exits with 0 on success.
"""
import os
import traceback

rc = 1
try:
    from paraview.simple import *
    from paraview import servermanager as sm
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    import sys
    data, out = os.environ["MM_TEST_DATA"], os.environ["MM_TEST_OUTPUT"]
    # (The GUI runs the script without __file__: the examples are found from the data folder.)
    sys.path.insert(0, os.path.join(data, "..", "..", "Examples"))
    from mmcolors import ApplyLabelColors, LabelTable

    sys.path.insert(0, os.path.join(data, "..", "Python"))
    from mmtesting import check, failures, say

    # 1. The reader factory (File > Open) offers our reader for .nii.gz.
    session = sm.ActiveConnection.Session
    factory = sm.vtkSMProxyManager.GetProxyManager().GetReaderFactory()
    nii = os.path.join(data, "cit168_labels.nii.gz")
    readers = factory.GetPossibleReaders(nii, session)
    offered = [readers.GetString(i) for i in range(readers.GetNumberOfStrings())]
    check("NIfTIWorldReader" in offered, "File > Open does not offer the NIfTI World Reader: %s" % offered)

    # 2. Atlas and template overlap as loaded.
    labels = NIfTIWorldReader(registrationName="cit168_labels.nii.gz", FileName=nii,
                              LabelNamesFile=os.path.join(data, "cit168_labels_itksnap.txt"))
    t1 = NIfTIWorldReader(registrationName="cit168_t1w.nii.gz",
                          FileName=os.path.join(data, "cit168_t1w.nii.gz"), ArrayName="T1w")
    labels.UpdatePipeline()
    t1.UpdatePipeline()
    lb, tb = labels.GetDataInformation().GetBounds(), t1.GetDataInformation().GetBounds()
    check(abs(lb[0] + 41) < 1e-9 and abs(lb[2] + 42) < 1e-9 and abs(lb[4] + 24) < 1e-9,
          "atlas origin %s, expected (-41, -42, -24)" % (lb[::2],))
    check(all(lb[2 * a] >= tb[2 * a] and lb[2 * a + 1] <= tb[2 * a + 1] for a in range(3)),
          "atlas %s not inside template %s" % (lb, tb))

    # 4a. Progress of the contouring, as the status bar sees it.
    handler = session.GetProgressHandler()
    events = []
    handler.AddObserver("ProgressEvent",
                        lambda o, e: events.append((o.GetLastProgressText(), o.GetLastProgress())))
    # The handler drops events that come within ProgressInterval (0.1 s on the client) of the
    # last one it passed on, and the reader's just were: wait, or a contouring that takes a few
    # milliseconds (the sample) would never reach the status bar.
    import time
    time.sleep(2 * handler.GetProgressInterval())

    # 3. Contouring, names, colours, blocks, the view.
    dc = MultiMaterialDualContouring(registrationName="Contour", Input=labels)
    dc.LabelArray = ["POINTS", "Labels"]
    view = GetActiveViewOrCreate("RenderView")
    d = Show(dc, view)
    d.SetRepresentationType("Surface")
    lut = ApplyLabelColors(dc, d)
    d.SetScalarBarVisibility(view, False)
    table = LabelTable(dc)
    # The ITK-SNAP file also names the background (0, "Clear Label").
    names_of = {v: n for v, n, _ in table}
    check(len(table) == 33 and names_of.get(31) == "L Subthalamic Nucleus", "label table %s" % table[:2])
    check(any("MultiMaterialDualContouring" in t for t, p in events), "no contouring progress: %s" % events)
    blocks = ExtractMaterialSurfaces(registrationName="Structures", Input=dc)
    mb = sm.Fetch(blocks)
    names = [mb.GetMetaData(b).Get(mb.NAME()) for b in range(mb.GetNumberOfBlocks())]
    check(len(names) == 32 and names[30] == "L Subthalamic Nucleus", "block names %s" % names[:3])
    s = Show(t1, view)
    s.SetRepresentationType("Slice")
    s.Slice = 16
    ColorBy(s, ("POINTS", "T1w"))
    GetColorTransferFunction("T1w").ApplyPreset("Grayscale", True)
    view.ViewSize = [900, 650]
    view.CameraPosition = [-20, -150, 110]
    view.CameraFocalPoint = [0, -6, 0]
    view.CameraViewUp = [0, 0.5, 1]
    view.ResetCamera()
    Render(view)
    SaveScreenshot(out, view, ImageResolution=[900, 650])
    r = vtkPNGReader()
    r.SetFileName(out)
    r.Update()
    px = vtk_to_numpy(r.GetOutput().GetPointData().GetScalars())[:, :3].astype(int)
    # Atlas colours seen: pixels whose colour is a structure's colour up to shading (the
    # direction of the RGB vector within 3 degrees).
    import numpy as np
    p = px[np.linalg.norm(px, axis=1) > 60].astype(float)
    p /= np.linalg.norm(p, axis=1)[:, None]
    found = 0
    for v, n, rgb in table:
        if v == 0:
            continue
        c = np.array(rgb) / np.linalg.norm(rgb)
        found += int((p @ c > np.cos(np.radians(3))).sum() > 20)
    check(found >= 16, "only %d of 32 atlas colours in the screenshot" % found)

    # 4b. Deformation: progress, then abort at the first report.
    simplex = TrianglesToSimplexMesh(registrationName="Simplex", Input=dc)
    deform = MultiMaterialSimplexDeformation(registrationName="Deform", Input=simplex, Image=t1)
    deform.Iterations = 5
    del events[:]
    deform.UpdatePipeline(5)
    full = deform.GetDataInformation().GetNumberOfCells()
    check(full > 0 and any("Deformation" in t for t, p in events), "deformation progress: %s" % events[:5])
    algorithm = deform.GetClientSideObject()
    state = {"aborted": False}

    def abort(o, e):
        if not state["aborted"] and "Deformation" in o.GetLastProgressText():
            algorithm.AbortExecuteOn()
            state["aborted"] = True

    tag = handler.AddObserver("ProgressEvent", abort)
    deform.Iterations = 6
    deform.UpdatePipeline(6)
    check(state["aborted"] and deform.GetDataInformation().GetNumberOfCells() == 0,
          "aborted deformation output has %d cells" % deform.GetDataInformation().GetNumberOfCells())
    handler.RemoveObserver(tag)
    algorithm.AbortExecuteOff()
    deform.UpdatePipeline(6)
    check(deform.GetDataInformation().GetNumberOfCells() == full,
          "after the abort %d cells, before %d" % (deform.GetDataInformation().GetNumberOfCells(), full))
    # 5. The other filters, each shown in its view.
    smooth = MultiMaterialSurfaceSmoothing(registrationName="Smooth", Input=dc)
    Hide(dc, view)
    Show(smooth, view)
    Render(view)
    sd = sm.Fetch(smooth).GetFieldData()
    before, after = sd.GetArray("SmoothingVolumeBefore"), sd.GetArray("SmoothingVolumeAfter")
    worst = max(abs(after.GetValue(i) / before.GetValue(i) - 1) for i in range(before.GetNumberOfTuples()))
    check(before.GetNumberOfTuples() == 32 and worst < 1e-6, "smoothing volumes: worst %g" % worst)
    edges = ImageEdgeMap(registrationName="Edges", Input=t1)
    edges.ImageArray = ["POINTS", "T1w"]
    e = Show(edges, view)
    e.SetRepresentationType("Slice")
    ColorBy(e, ("POINTS", "EdgeMagnitude"))
    Render(view)
    er = edges.PointData["EdgeMagnitude"].GetRange()
    check(er[1] > 10, "edge magnitude range %s" % (er,))
    finer = SimplexResolutionControl(registrationName="Finer", Input=simplex)
    finer.TargetCellCount = 2 * simplex.GetDataInformation().GetNumberOfCells()
    back = SimplexMeshToTriangles(registrationName="Back", Input=finer)
    Show(back, view)
    Render(view)
    got = finer.GetDataInformation().GetNumberOfCells()
    target = finer.TargetCellCount
    check(abs(got - target) <= 0.01 * target,
          "refined to %d cells for a target of %d" % (got, target))
    check(back.GetDataInformation().GetNumberOfCells() > full, "refined round trip %d cells"
          % back.GetDataInformation().GetNumberOfCells())
    checkt = MaterialMeshCheck(registrationName="Check", Input=back)
    sheet = CreateView("SpreadSheetView")
    Show(checkt, sheet)
    sheet.Update()
    from vtkmodules.vtkCommonDataModel import vtkTable
    t = sm.Fetch(checkt)
    def closed(i):
        v = lambda k: int(t.GetValueByName(i, k).ToDouble())
        return v("BoundaryEdges") == 0 and v("NonManifoldEdges") == 0 and v("NonManifoldVertices") == 0 \
            and v("Oriented") == 1
    rows = {int(t.GetValueByName(i, "Label").ToDouble()): (t.GetValueByName(i, "Name").ToString(), closed(i))
            for i in range(t.GetNumberOfRows())}
    check(len(rows) == 32 and rows[31][0] == "L Subthalamic Nucleus" and all(v for _, v in rows.values()),
          "mesh check rows %s" % list(rows.items())[:3])
    # The table holds the rows up to the time step shown: go to the last one.
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    scene.AnimationTime = 6
    chart = CreateView("XYChartView")
    c = Show(OutputPort(deform, 1), chart)  # the defaults: x = Time, one series per structure
    chart_png = out.replace(".png", "-chart.png")
    SaveScreenshot(chart_png, chart, ImageResolution=[600, 300])
    r.SetFileName(chart_png)
    r.Modified()
    r.Update()
    cp = vtk_to_numpy(r.GetOutput().GetPointData().GetScalars())[:, :3].astype(int)
    reddish = int(((cp[:, 0] > 150) & (cp[:, 1] < 100) & (cp[:, 2] < 100)).sum())
    check(reddish > 50, "the chart shows no series line (%d red pixels)" % reddish)
    say("GUI atlas: reader offered, overlap, 32 names and blocks, %d atlas colours shown, "
          "progress and abort; %d failure(s)" % (found, len(failures)))
    rc = 0 if not failures else 1
except Exception:
    import sys
    traceback.print_exc(file=sys.__stderr__)
    rc = 1
os._exit(rc)
