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
"""
from paraview import servermanager as sm
from paraview.simple import ColorBy, GetColorTransferFunction


def LabelTable(source):
    """[(value, name, (r, g, b)), ...] from the source's field arrays (empty if none)."""
    data = sm.Fetch(source)
    if data.IsA("vtkMultiBlockDataSet"):
        data = data.GetBlock(0) if data.GetNumberOfBlocks() else None
    fd = data.GetFieldData() if data is not None else None
    if fd is None:
        return []
    values, names, colors = (fd.GetAbstractArray(n) for n in ("LabelValues", "LabelNames", "LabelColors"))
    if values is None or names is None or colors is None:
        return []
    return [(int(values.GetTuple1(i)), names.GetValue(i), colors.GetTuple3(i))
            for i in range(values.GetNumberOfTuples())]


def ApplyLabelColors(source, display, array="BoundaryLabels", component=0, association=None,
                     present=None):
    """Colours display by the labels of array (component) in their atlas colours.

    present: the label values to put in the legend (default: every value of the table).
    Returns the colour transfer function.
    """
    table = LabelTable(source)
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
    return lut
