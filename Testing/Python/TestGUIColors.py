"""Run inside the ParaView GUI (paraview --dr --script=TestGUIColors.py) under Xvfb.

A new user's first hour: open the bundled atlas with the NIfTI World Reader and no label names
file (the description beside the image is found and named in the Output Messages), contour the
subthalamic nuclei and the globus pallidus interna, Show: with no other action the mesh is drawn in
its structures' colours (the cell array LabelRGB, Map Scalars off), and Extract Material Surfaces
names its blocks by the structures. The screenshot (flat lighting, so pixels are the colours)
must hold each structure's colour. Environment: MM_TEST_DATA, MM_TEST_OUTPUT (png).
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
    from paraview import servermanager as sm
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    import numpy as np

    data, out = os.environ["MM_TEST_DATA"], os.environ["MM_TEST_OUTPUT"]
    labels = NIfTIWorldReader(FileName=os.path.join(data, "cit168_labels.nii.gz"))
    dc = MultiMaterialDualContouring(Input=labels, Labels=[11, 12, 31, 32])
    # Made from Python before the reader ran: the Label Array combo is not blank.
    say("GUI colours: Label Array %s" % list(dc.LabelArray))
    label_array_ok = list(dc.LabelArray) == ["POINTS", "Labels"]
    view = GetActiveViewOrCreate("RenderView")
    view.OrientationAxesVisibility = 0
    d = Show(dc, view)
    say("GUI colours: colour by %s, Map Scalars %d" % (list(d.ColorArrayName), d.MapScalars))
    ok = list(d.ColorArrayName) == ["CELLS", "LabelRGB"] and d.MapScalars == 0 and label_array_ok
    d.Ambient, d.Diffuse, d.Specular = 1.0, 0.0, 0.0
    view.ResetCamera()
    SaveScreenshot(out, view, ImageResolution=[600, 450])
    lut = d.LookupTable
    legend = list(lut.Annotations)[1::2] if lut is not None else []
    bar = GetScalarBar(lut, view) if lut is not None else None
    say("GUI colours: shown by %s, categorical %d, legend %s (visible %d)"
        % (list(d.ColorArrayName), lut.InterpretValuesAsCategories if lut else -1, legend,
           bar.Visibility if bar else -1))
    ok = ok and list(d.ColorArrayName) == ["CELLS", "BoundaryLabels"] and lut.InterpretValuesAsCategories == 1
    ok = ok and legend == ["L Globus Pallidus interna", "R Globus Pallidus interna",
                           "L Subthalamic Nucleus", "R Subthalamic Nucleus"] and bar.Visibility == 1
    mesh = sm.Fetch(dc)
    rgb = vtk_to_numpy(mesh.GetCellData().GetArray("LabelRGB")).astype(int)
    first = vtk_to_numpy(mesh.GetCellData().GetArray("BoundaryLabels"))[:, 0].astype(int)
    expected = {int(l): tuple(rgb[np.nonzero(first == l)[0][0]]) for l in np.unique(first)}
    r = vtkPNGReader()
    r.SetFileName(out)
    r.Update()
    px = vtk_to_numpy(r.GetOutput().GetPointData().GetScalars())[:, :3].astype(int)
    counts = {l: int(np.sum(np.all(np.abs(px - np.array(c)) <= 2, axis=1))) for l, c in expected.items()}
    say("GUI colours: pixels per structure colour %s" % counts)
    ok = ok and len(counts) == 4 and all(n > 30 for n in counts.values())
    names = mesh.GetFieldData().GetAbstractArray("LabelNames")
    ok = ok and names is not None
    mb = sm.Fetch(ExtractMaterialSurfaces(Input=dc))
    blocks = [mb.GetMetaData(i).Get(mb.NAME()) for i in range(mb.GetNumberOfBlocks())]
    say("GUI colours: blocks %s" % blocks)
    ok = ok and blocks == ["L Globus Pallidus interna", "R Globus Pallidus interna",
                           "L Subthalamic Nucleus", "R Subthalamic Nucleus"]
    rc = 0 if ok else 1
except Exception:
    traceback.print_exc()
    rc = 1
os._exit(rc)
