"""Atlas colours for MultiMaterialMeshing outputs in paraview.simple.

    import sys; sys.path.insert(0, "<repo>/Examples")
    from mmcolors import ApplyLabelColors
    display = Show(contour, view)
    ApplyLabelColors(contour, display)

The filters carry each structure's name and colour as field arrays (LabelValues, LabelNames,
LabelColors; from a label names file given to the NIfTI World Reader or to Multi-Material Dual
Contouring). ApplyLabelColors turns them into a categorical colour map on the structure
component (0) of BoundaryLabels, or on any other label array: each structure in its atlas
colour, the legend annotated with the names. Works for triangle surfaces (cell BoundaryLabels),
simplex meshes (point BoundaryLabels) and the blocks of Extract Material Surfaces.

HaveDisplay() tells whether this process can render (ParaView's Debian build draws through X,
even with --force-offscreen-rendering, and crashes at the first render without one): it says
so in one line when it cannot, so that a script can skip its pictures instead of crashing.
"""
import ctypes
import ctypes.util
import os

import numpy
from paraview import servermanager as sm
from vtkmodules.util.numpy_support import vtk_to_numpy
from paraview.simple import ColorBy, GetColorTransferFunction, GetScalarBar


def HaveDisplay():
    """True if an X display can be opened (DISPLAY set and the server answering); otherwise
    prints one line saying how to get one and returns False."""
    name = os.environ.get("DISPLAY", "")
    ok = False
    if name:
        try:
            x11 = ctypes.CDLL(ctypes.util.find_library("X11") or "libX11.so.6")
            x11.XOpenDisplay.restype = ctypes.c_void_p
            x11.XOpenDisplay.argtypes = [ctypes.c_char_p]
            x11.XCloseDisplay.argtypes = [ctypes.c_void_p]
            handle = x11.XOpenDisplay(name.encode())
            ok = bool(handle)
            if ok:
                x11.XCloseDisplay(handle)
        except OSError:
            ok = False
    if not ok:
        print("No X display%s: skipping the picture. Rendering needs one: run the script as "
              "'xvfb-run -a pvpython script.py' (apt-get install xvfb)."
              % (" (DISPLAY=%s does not answer)" % name if name else " (DISPLAY is not set)"))
    return ok


def _blocks(data):
    """The data sets of data (itself, or the leaves of a multiblock)."""
    if data is None or not data.IsA("vtkMultiBlockDataSet"):
        return [data] if data is not None else []
    return [b for i in range(data.GetNumberOfBlocks()) for b in _blocks(data.GetBlock(i))]


def LabelTable(source, array=None, component=0):
    """[(value, name, (r, g, b)), ...] from the source's field arrays (empty if none); with
    array, only the labels that its component holds in the data (the structures present)."""
    blocks = _blocks(sm.Fetch(source))
    fd = blocks[0].GetFieldData() if blocks else None
    if fd is None:
        return []
    values, names, colors = (fd.GetAbstractArray(n) for n in ("LabelValues", "LabelNames", "LabelColors"))
    if values is None or names is None or colors is None:
        return []
    present = None
    if array is not None:
        present = set()
        for b in blocks:
            for attributes in (b.GetCellData(), b.GetPointData()):
                a = attributes.GetArray(array)
                if a is not None:
                    v = vtk_to_numpy(a).reshape(a.GetNumberOfTuples(), -1)[:, component]
                    present.update(int(x) for x in numpy.unique(v))
    return [(int(values.GetTuple1(i)), names.GetValue(i), colors.GetTuple3(i))
            for i in range(values.GetNumberOfTuples())
            if present is None or int(values.GetTuple1(i)) in present]


def ApplyLabelColors(source, display, view=None, array="BoundaryLabels", component=0,
                     association=None, present=None):
    """Colours display by the labels of array (component) in their atlas colours.

    view: if given, the legend (the structure names in their colours) is shown in it.
    present: the label values to put in the legend (default: those the data holds).
    Returns the colour transfer function.
    """
    table = LabelTable(source, array if present is None else None, component)
    if not table:
        raise RuntimeError("%s carries no LabelValues/LabelNames/LabelColors field arrays: give "
                           "the reader or the contouring filter a label names file"
                           % source.GetXMLLabel())
    if association is None:
        association = "POINTS" if source.PointData.GetArray(array) is not None else "CELLS"
    ColorBy(display, (association, array, str(component)))
    lut = GetColorTransferFunction(array)
    lut.VectorMode = "Component"
    lut.VectorComponent = component
    lut.InterpretValuesAsCategories = 1
    lut.AnnotationsInitialized = 1
    keep = [t for t in table if present is None or t[0] in present]
    lut.Annotations = [x for v, n, _ in keep for x in (str(v), n)]
    lut.IndexedColors = [c for _, _, rgb in keep for c in rgb]
    if view is not None:
        display.SetScalarBarVisibility(view, True)
        bar = GetScalarBar(lut, view)
        bar.Title = "Structure"
        bar.ComponentTitle = ""
    return lut
