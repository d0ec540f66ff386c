"""Run inside the ParaView GUI (paraview --dr --script=TestGUI.py) under Xvfb.

Loads the bundled sample, applies Multi-Material Dual Contouring, shows the structures coloured by
label over a T1w slice, and saves a screenshot. Environment: MM_TEST_DATA (Testing/Data),
MM_TEST_OUTPUT (PNG path). The GUI exits with 0 on success (os._exit: an exception would leave the
event loop running).
"""
import os
import traceback

rc = 1
try:
    from paraview.simple import *
    from paraview import servermanager as sm
    data, out = os.environ["MM_TEST_DATA"], os.environ["MM_TEST_OUTPUT"]
    labels = XMLImageDataReader(registrationName="cit168_labels.vti", FileName=[os.path.join(data, "cit168_labels.vti")])
    t1 = XMLImageDataReader(registrationName="cit168_t1w.vti", FileName=[os.path.join(data, "cit168_t1w.vti")])
    dc = MultiMaterialDualContouring(registrationName="MultiMaterialDualContouring1", Input=labels)
    dc.LabelArray = ["POINTS", "labels"]
    view = GetActiveViewOrCreate("RenderView")
    d = Show(dc, view)
    ColorBy(d, ("CELLS", "BoundaryLabels", "0"))
    lut = GetColorTransferFunction("BoundaryLabels")
    lut.ApplyPreset("Rainbow Uniform", True)
    lut.RescaleTransferFunction(1.0, 32.0)
    s = Show(t1, view)
    s.SetRepresentationType("Slice")
    s.Slice = 20
    ColorBy(s, ("POINTS", "T1w"))
    view.CameraPosition = [0, -160, 60]
    view.CameraFocalPoint = [0, -6, 2]
    view.CameraViewUp = [0, 0, 1]
    view.ViewSize = [900, 650]
    Render(view)
    SaveScreenshot(out, view, ImageResolution=[900, 650])
    n = dc.GetDataInformation().GetNumberOfCells()
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    r = vtkPNGReader()
    r.SetFileName(out)
    r.Update()
    px = vtk_to_numpy(r.GetOutput().GetPointData().GetScalars())
    colours = len({tuple(p) for p in px[:: max(1, len(px) // 20000)]})
    print("GUI: %d triangles shown, screenshot %s with %d colours" % (n, out, colours))
    rc = 0 if n > 50000 and colours > 50 else 1
except Exception:
    traceback.print_exc()
    rc = 1
os._exit(rc)
