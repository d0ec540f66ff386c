"""Bad and edge-case input through every proxy, each case in its own process.

Usage: pvpython TestBadInput.py <plugin .so> <Testing/Data> [--jobs N] [--mpiexec M --pvbatch B]
       pvpython TestBadInput.py <plugin .so> <Testing/Data> --case NAME     (one case, the child)

Each case builds its input, runs one proxy through paraview.simple (which bypasses XML domains,
as SetXxx() from C++ does), and checks, in the child: the output is empty when an error is
expected, or the exact result otherwise; and the input is unchanged (a digest of its arrays,
geometry and cells). The parent runs every case in a fresh process with a timeout (a crash or a
hang fails that case only) and checks the exact error text in what the child printed.
"""
import concurrent.futures
import hashlib
import os
import struct
import subprocess
import sys
import tempfile
import time

CASES = []


def case(proxy, error=None, warning=None, mpi=False, same=False):
    """Register a case: the proxy it exercises, the exact error (or warning) text expected, and
    whether the output on error is the input unchanged (the topology operator's rule) rather
    than empty."""

    def register(fn):
        CASES.append(dict(name=fn.__name__, proxy=proxy, error=error, warning=warning, mpi=mpi,
                          same=same, fn=fn))
        return fn

    return register


# --------------------------------------------------------------------------------------------
# Inputs (the child builds them; numpy and VTK only).

def label_image(dims=(10, 9, 8), spacing=(1, 1, 1), origin=(0, 0, 0), direction=None, dtype="uint8",
                values=(1, 2), apart=False):
    """Two boxes of labels `values` (4x4x3 voxels and 3x4x3 voxels) in background 0, side by side
    (or, `apart`, one voxel apart)."""
    import numpy as np
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonDataModel import vtkImageData
    a = np.zeros(dims[::-1], dtype=dtype)
    a[2:5, 2:6, 2:6] = values[0]
    a[2:5, 2:6, 6:9] = values[1]
    if apart:
        a[2:5, 2:6, 6] = 0
    img = vtkImageData()
    img.SetDimensions(*dims)
    img.SetSpacing(*spacing)
    img.SetOrigin(*origin)
    if direction is not None:
        img.SetDirectionMatrix(*direction)
    arr = numpy_to_vtk(a.ravel(), deep=1)
    arr.SetName("labels")
    img.GetPointData().SetScalars(arr)
    return img


def sphere(reverse=False, labels=False):
    """A closed triangulated sphere (radius 5), optionally wound inward, optionally with
    BoundaryLabels (1, 0)."""
    from vtkmodules.vtkFiltersSources import vtkSphereSource
    s = vtkSphereSource()
    s.SetRadius(5)
    s.SetThetaResolution(24)
    s.SetPhiResolution(16)
    s.Update()
    poly = s.GetOutput()
    poly.GetPointData().Initialize()
    if reverse:
        from vtkmodules.vtkFiltersCore import vtkReverseSense
        r = vtkReverseSense()
        r.SetInputData(poly)
        r.ReverseCellsOn()
        r.ReverseNormalsOff()
        r.Update()
        poly = r.GetOutput()
        poly.GetPointData().Initialize()
    if labels:
        from vtkmodules.vtkCommonCore import vtkIntArray
        a = vtkIntArray()
        a.SetName("BoundaryLabels")
        a.SetNumberOfComponents(2)
        for k in range(poly.GetNumberOfCells()):
            a.InsertNextTuple2(1, 0)
        poly.GetCellData().AddArray(a)
    return poly


def signed_volume(poly):
    """The volume a closed triangle mesh encloses, positive when it is wound outward."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    p = vtk_to_numpy(poly.GetPoints().GetData()).astype(np.float64)
    t = vtk_to_numpy(poly.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    return float(np.einsum("ij,ij->i", p[t[:, 0]], np.cross(p[t[:, 1]], p[t[:, 2]])).sum() / 6)


def same_shape(a, b):
    """Same points (as sets) and the same number of cells."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    pa = np.sort(vtk_to_numpy(a.GetPoints().GetData()).astype(np.float64).round(9), axis=0)
    pb = np.sort(vtk_to_numpy(b.GetPoints().GetData()).astype(np.float64).round(9), axis=0)
    return a.GetNumberOfCells() == b.GetNumberOfCells() and pa.shape == pb.shape and np.array_equal(pa, pb)


def digest(obj):
    """A digest of a data object's geometry, cells and arrays (to see whether a filter changed it)."""
    from vtkmodules.vtkCommonDataModel import vtkDataSet, vtkImageData, vtkPolyData
    h = hashlib.sha1()

    def arrays(attrs):
        for i in range(attrs.GetNumberOfArrays()):
            a = attrs.GetAbstractArray(i)
            h.update(str((a.GetName(), a.GetDataType(), a.GetNumberOfTuples(), a.GetNumberOfComponents())).encode())
            if hasattr(a, "GetTuple") and a.GetNumberOfComponents() > 0:
                from vtkmodules.util.numpy_support import vtk_to_numpy
                h.update(vtk_to_numpy(a).tobytes())
            elif a.IsA("vtkStringArray"):
                h.update("|".join(a.GetValue(k) for k in range(a.GetNumberOfValues())).encode())

    if isinstance(obj, vtkImageData):
        h.update(str((obj.GetExtent(), obj.GetSpacing(), obj.GetOrigin(),
                      [obj.GetDirectionMatrix().GetElement(r, c) for r in range(3) for c in range(3)])).encode())
    if isinstance(obj, vtkPolyData):
        from vtkmodules.util.numpy_support import vtk_to_numpy
        if obj.GetPoints():
            h.update(vtk_to_numpy(obj.GetPoints().GetData()).tobytes())
        for cells in (obj.GetVerts(), obj.GetLines(), obj.GetPolys(), obj.GetStrips()):
            h.update(vtk_to_numpy(cells.GetOffsetsArray()).tobytes())
            h.update(vtk_to_numpy(cells.GetConnectivityArray()).tobytes())
    if isinstance(obj, vtkDataSet):
        arrays(obj.GetPointData())
        arrays(obj.GetCellData())
    arrays(obj.GetFieldData())
    return h.hexdigest()


def nifti1(path, dims=(6, 5, 4), datatype=2, bitpix=8, pixdim=(1, 1, 1, 1), sform=None, qform=None,
           quatern=(0, 0, 0, 0, 0, 0), vox_offset=352.0, data=None, dim0=3, magic=b"n+1\0", gz=False):
    """Write a NIfTI-1 file; `data` defaults to the bytes the header announces (zeros + a box of 1s)."""
    hdr = bytearray(348)
    struct.pack_into("<i", hdr, 0, 348)
    d = [dim0] + list(dims) + [1] * (7 - len(dims))
    struct.pack_into("<8h", hdr, 40, *d)
    struct.pack_into("<hh", hdr, 70, datatype, bitpix)
    struct.pack_into("<8f", hdr, 76, *(list(pixdim) + [0] * (8 - len(pixdim))))
    struct.pack_into("<f", hdr, 108, vox_offset)
    struct.pack_into("<f", hdr, 112, 1.0)  # scl_slope
    struct.pack_into("<hh", hdr, 252, 1 if qform else 0, 1 if sform is not None else 0)
    struct.pack_into("<6f", hdr, 256, *quatern)
    if sform is not None:
        struct.pack_into("<12f", hdr, 280, *sform)
    hdr[344:348] = magic
    if data is None:
        n = 1
        for v in dims:
            n *= v
        vals = bytearray(n * (bitpix // 8))
        if datatype == 2 and n > 60:
            for i in range(40, 60):
                vals[i] = 1
        data = bytes(vals)
    blob = bytes(hdr) + b"\0" * 4 + data
    with open(path, "wb") as f:
        f.write(gzip_bytes(blob) if gz else blob)
    return path


def gzip_bytes(blob):
    import gzip
    return gzip.compress(blob)


class Child:
    """What a case uses: the plugin's proxies, tracked inputs, a scratch folder."""

    def __init__(self, plugin, data, tmp):
        import paraview.simple as ps
        from paraview import servermanager as sm
        self.ps, self.sm, self.data, self.tmp = ps, sm, data, tmp
        ps.LoadPlugin(plugin, remote=False, ns=vars(ps))
        self.tracked = []
        self.ranks = sm.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()

    def source(self, obj):
        """A producer of `obj`, whose digest is checked after the case. Under MPI (the script runs
        on rank 0 only) `obj` goes through a file and an XML reader, which gives every rank a piece."""
        self.tracked.append((obj, digest(obj)))
        if self.ranks > 1:
            from vtkmodules.vtkIOXML import vtkXMLImageDataWriter, vtkXMLPolyDataWriter
            image = obj.IsA("vtkImageData")
            path = os.path.join(self.tmp, "input%d.%s" % (len(self.tracked), "vti" if image else "vtp"))
            w = vtkXMLImageDataWriter() if image else vtkXMLPolyDataWriter()
            w.SetFileName(path)
            w.SetInputData(obj)
            w.Write()
            return (self.ps.XMLImageDataReader if image else self.ps.XMLPolyDataReader)(FileName=[path])
        p = self.ps.TrivialProducer()
        p.GetClientSideObject().SetOutput(obj)
        return p

    def run(self, proxy, **props):
        """Create `proxy` with `props`, update it, return its (client-side) output."""
        f = getattr(self.ps, proxy)(**props)
        f.UpdatePipeline()
        return f.GetClientSideObject().GetOutputDataObject(0), f

    def mesh(self, img=None):
        """The dual contouring of `img` (the default label image), as a fresh vtkPolyData."""
        f = self.ps.MultiMaterialDualContouring(Input=self.source(img or label_image()))
        m = self.sm.Fetch(f)
        self.ps.Delete(f)
        return m

    def simplex(self):
        t = self.ps.TrianglesToSimplexMesh(Input=self.source(self.mesh()))
        m = self.sm.Fetch(t)
        self.ps.Delete(t)
        return m

    def check_unchanged(self):
        for obj, before in self.tracked:
            assert digest(obj) == before, "the input was modified"


def empty(obj):
    from vtkmodules.vtkCommonDataModel import vtkDataSet, vtkTable, vtkMultiBlockDataSet
    if obj is None:
        return True
    if isinstance(obj, vtkTable):
        return obj.GetNumberOfRows() == 0
    if isinstance(obj, vtkMultiBlockDataSet):
        return obj.GetNumberOfBlocks() == 0
    if isinstance(obj, vtkDataSet):
        return obj.GetNumberOfPoints() == 0 and obj.GetNumberOfCells() == 0
    return False


def rows_of(table):
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from mmtesting import table_rows
    return table_rows(table)


def check_rows(c, mesh_source, **expect):
    """Material Mesh Check of a source; returns its rows."""
    out, _ = c.run("MaterialMeshCheck", Input=mesh_source)
    return rows_of(out)


# --------------------------------------------------------------------------------------------
# The cases. Messages are quoted exactly (the parent looks for them in the child's output).
DC = "MultiMaterialDualContouring"


def contour(c, img, **props):
    return c.run(DC, Input=c.source(img), **props)[0]


def volumes(c, poly):
    rows = check_rows(c, c.source(poly))
    return {int(r["Label"]): (r["Volume"], r["Oriented"], r["BoundaryEdges"], r["NonManifoldEdges"]) for r in rows}


def reference_volumes(c):
    return volumes(c, contour(c, label_image()))


# NIfTI World Reader ------------------------------------------------------------------------
def nifti_case(c, **kw):
    path = nifti1(os.path.join(c.tmp, kw.pop("name", "x.nii")), **kw)
    return c.run("NIfTIWorldReader", FileName=path)[0]


@case("NIfTIWorldReader", error="voxels (27000000000000 bytes from offset 352), but the file is 416 bytes: "
      "it is truncated or its header is corrupt.")
def nifti_huge_dims(c):
    return nifti_case(c, dims=(30000, 30000, 30000), data=b"\0" * 64)


@case("NIfTIWorldReader", error="of gzip, which cannot hold them: it is truncated or its header is corrupt.")
def nifti_huge_dims_gz(c):
    return nifti_case(c, name="x.nii.gz", dims=(30000, 30000, 30000), data=b"\0" * 64, gz=True)


@case("NIfTIWorldReader", error="The datatype code 77 is not a NIfTI datatype: the header is corrupt")
def nifti_unknown_datatype(c):
    return nifti_case(c, datatype=77, bitpix=8)


@case("NIfTIWorldReader", error="The datatype is 32 (complex64), which cannot be read as image values")
def nifti_complex(c):
    return nifti_case(c, datatype=32, bitpix=64)


@case("NIfTIWorldReader", error="pixdim[1] (the voxel size) is nan; it must be a finite, non-zero number")
def nifti_zero_sform_nan_pixdim(c):
    return nifti_case(c, pixdim=(1, float("nan"), float("nan"), float("nan")), sform=[0.0] * 12)


@case("NIfTIWorldReader", error="but the sform's 3x3 part is singular (determinant 0)")
def nifti_zero_sform(c):
    return nifti_case(c, sform=[0.0] * 12)


@case("NIfTIWorldReader", error="pixdim[2] (the voxel size) is 0; it must be a finite, non-zero number")
def nifti_zero_pixdim(c):
    return nifti_case(c, pixdim=(1, 1, 0, 1))


@case("NIfTIWorldReader", error="dim[0] (the number of dimensions) is 0; it must be 1 to 7")
def nifti_dim0_zero(c):
    return nifti_case(c, dim0=0)


@case("NIfTIWorldReader", error="dim[2] is -5; each of dim[1..3] must be 1 to 2147483647")
def nifti_negative_dim(c):
    return nifti_case(c, dims=(6, -5, 4), data=b"\0" * 64)


@case("NIfTIWorldReader", error="bitpix is 16 but datatype 2 has 8 bits per voxel")
def nifti_bitpix_mismatch(c):
    return nifti_case(c, bitpix=16, data=b"\0" * 240)


@case("NIfTIWorldReader", error="vox_offset (where the voxels start) is nan; it must be at least 348")
def nifti_nan_offset(c):
    return nifti_case(c, vox_offset=float("nan"))


@case("NIfTIWorldReader", error="above 1: it is not a rotation")
def nifti_bad_quaternion(c):
    return nifti_case(c, qform=True, quatern=(0.9, 0.9, 0.9, 0, 0, 0))


@case("NIfTIWorldReader", error="none.nii' does not exist")
def nifti_missing_file(c):
    return c.run("NIfTIWorldReader", FileName=os.path.join(c.tmp, "none.nii"))[0]


@case("NIfTIWorldReader", error="The header has no image file beside it")
def nifti_hdr_without_img(c):
    path = os.path.join(c.tmp, "pair.hdr")
    nifti1(path, magic=b"ni1\0", vox_offset=0.0, data=b"")
    return c.run("NIfTIWorldReader", FileName=path)[0]


@case("NIfTIWorldReader")
def nifti_reflected_sform_outward(c):
    """A left-right flipped sform (det < 0): read, contoured outward, volumes as unflipped."""
    flip = [-1, 0, 0, 5, 0, 1, 0, 0, 0, 0, 1, 0]
    same = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0]
    out = {}
    for tag, s in (("flip", flip), ("same", same)):
        path = nifti1(os.path.join(c.tmp, tag + ".nii"), dims=(8, 8, 8), sform=s)
        r = c.ps.NIfTIWorldReader(FileName=path)
        dc = c.ps.MultiMaterialDualContouring(Input=r)
        out[tag] = {int(x["Label"]): (x["Volume"], x["Oriented"]) for x in rows_of(
            c.ps.servermanager.Fetch(c.ps.MaterialMeshCheck(Input=dc)))}
    f, r = out["flip"][1], out["same"][1]
    assert abs(f[0] - r[0]) < 1e-6 * r[0] and r[0] > 0 and f[1] == r[1] == 1, out
    return None


# Multi-Material Dual Contouring --------------------------------------------------------------
@case(DC, error="The image's spacing is (0, 1, 1): every spacing must be a finite, non-zero number")
def dc_spacing_zero(c):
    return contour(c, label_image(spacing=(0, 1, 1)))


@case(DC, error="The image's spacing is (1, nan, 1): every spacing must be a finite, non-zero number")
def dc_spacing_nan(c):
    return contour(c, label_image(spacing=(1, float("nan"), 1)))


@case(DC, error="The image's origin is (inf, 0, 0): it must be finite")
def dc_origin_inf(c):
    return contour(c, label_image(origin=(float("inf"), 0, 0)))


@case(DC, error="The image's direction matrix is not orthonormal")
def dc_direction_singular(c):
    return contour(c, label_image(direction=(1, 0, 0, 1, 0, 0, 0, 0, 1)))


@case(DC, error="The image's direction matrix is not orthonormal")
def dc_direction_scaled(c):
    return contour(c, label_image(direction=(2, 0, 0, 0, 1, 0, 0, 0, 1)))


@case(DC)
def dc_negative_spacing_outward(c):
    """Negative spacing mirrors the image: the surfaces stay outward, volumes as positive spacing."""
    ref = reference_volumes(c)
    got = volumes(c, contour(c, label_image(spacing=(-1, 1, 1))))
    assert got == ref and ref[1][0] > 0 and ref[1][1] == 1, (got, ref)


@case(DC)
def dc_reflection_outward(c):
    """A reflecting direction matrix (det -1): outward surfaces, the volumes of the unreflected image."""
    ref = reference_volumes(c)
    got = volumes(c, contour(c, label_image(direction=(1, 0, 0, 0, 0, 1, 0, 1, 0))))
    assert got == ref, (got, ref)


@case(DC, error="IsoValue is nan; it must be a finite number")
def dc_isovalue_nan(c):
    return contour(c, label_image(), ContourMode="Iso-Value", IsoValue=float("nan"))


@case(DC, error="Labels holds nan; every label must be an integer between -2^53 and 2^53")
def dc_labels_nan(c):
    return contour(c, label_image(), Labels=[1, float("nan")])


@case(DC, error="BackgroundLabel is 0.5; it must be an integer between -2^53 and 2^53")
def dc_background_fraction(c):
    return contour(c, label_image(), BackgroundLabel=0.5)


@case(DC, error="ContourMode is 7; it must be 0 (Labels) or 1 (Iso-Value)")
def dc_contour_mode(c):
    f = c.ps.MultiMaterialDualContouring(Input=c.source(label_image()))
    f.GetProperty("ContourMode").SetData(7)
    f.UpdatePipeline()
    return f.GetClientSideObject().GetOutputDataObject(0)


@case(DC, error="VertexPlacement is -1; it must be 0 (Mass Point) or 1 (QEF)")
def dc_vertex_placement(c):
    f = c.ps.MultiMaterialDualContouring(Input=c.source(label_image()))
    f.GetProperty("VertexPlacement").SetData(-1)
    f.UpdatePipeline()
    return f.GetClientSideObject().GetOutputDataObject(0)


@case(DC, error="holds the label 9223372036854775808, beyond 2^53 (9007199254740992)")
def dc_uint64_huge(c):
    return contour(c, label_image(dtype="uint64", values=(2 ** 63, 2 ** 63 + 2)))


@case(DC, error="holds the label -9007199254740993, beyond 2^53 (9007199254740992)")
def dc_int64_huge(c):
    return contour(c, label_image(dtype="int64", values=(1, -2 ** 53 - 1)))


@case(DC)
def dc_uint64_exact(c):
    """Large uint64 labels that doubles hold exactly: the same surfaces as 1 and 2."""
    big = (2 ** 52 + 1, 2 ** 52 + 3)
    got = volumes(c, contour(c, label_image(dtype="uint64", values=big)))
    ref = reference_volumes(c)
    assert sorted(got) == list(big) and got[big[0]] == ref[1] and got[big[1]] == ref[2], (got, ref)


@case(DC)
def dc_every_integer_type(c):
    """Every VTK integer type (and float, double) gives the same surfaces."""
    ref = contour(c, label_image())
    for t in ("int8", "int16", "uint16", "int32", "uint32", "int64", "uint64", "float32", "float64"):
        out = contour(c, label_image(dtype=t))
        assert out.GetNumberOfCells() == ref.GetNumberOfCells() and volumes(c, out) == volumes(c, ref), t


@case(DC, error="The input image has an empty extent")
def dc_empty_image(c):
    from vtkmodules.vtkCommonDataModel import vtkImageData
    return contour(c, vtkImageData())


@case(DC, error="The image is only one voxel thick along Z")
def dc_one_slice(c):
    return contour(c, label_image(dims=(10, 9, 1)))


@case(DC, error="holds fractional (or non-finite) values, so it is not a label map")
def dc_nan_labels_in_image(c):
    img = label_image(dtype="float32")
    img.GetPointData().GetScalars().SetValue(7, float("nan"))
    return contour(c, img)


# Extract Material Surfaces ------------------------------------------------------------------
@case("ExtractMaterialSurfaces", error="Labels holds nan; every label must be an integer between -2^53 and 2^53")
def extract_labels_nan(c):
    return c.run("ExtractMaterialSurfaces", Input=c.source(c.mesh()), Labels=[float("nan")])[0]


@case("ExtractMaterialSurfaces", error="The input has no cell array 'BoundaryLabels'.")
def extract_no_labels(c):
    return c.run("ExtractMaterialSurfaces", Input=c.source(sphere()))[0]


@case("ExtractMaterialSurfaces", error="holds the label 9223372036854775808, beyond 2^53 (9007199254740992)")
def extract_uint64_huge(c):
    m = relabel(c.mesh(), "uint64", {1: 2 ** 63, 2: 2 ** 63 + 2})
    return c.run("ExtractMaterialSurfaces", Input=c.source(m))[0]


def relabel(mesh, dtype, mapping):
    """`mesh` with its BoundaryLabels mapped through `mapping` into an array of numpy type `dtype`."""
    import numpy as np
    from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
    bl = vtk_to_numpy(mesh.GetCellData().GetArray("BoundaryLabels")).astype(np.int64)
    out = np.zeros(bl.shape, dtype=dtype)
    for k in range(bl.shape[0]):
        for j in range(2):
            out[k, j] = mapping.get(int(bl[k, j]), int(bl[k, j]))
    arr = numpy_to_vtk(out, deep=1)
    arr.SetName("BoundaryLabels")
    mesh.GetCellData().RemoveArray("BoundaryLabels")
    mesh.GetCellData().AddArray(arr)
    return mesh


def nan_point(mesh, i=3):
    p = list(mesh.GetPoint(i))
    p[1] = float("nan")
    mesh.GetPoints().SetPoint(i, p)
    return mesh


# Image Edge Map -----------------------------------------------------------------------------
@case("ImageEdgeMap", error="DiffusionFactor is 2; it must be in [0, 1]")
def edge_factor(c):
    return c.run("ImageEdgeMap", Input=c.source(label_image(dtype="float32")), DiffusionFactor=2)[0]


@case("ImageEdgeMap", error="DiffusionIterations is 1000000; it must be in [0, 100]")
def edge_iterations(c):
    return c.run("ImageEdgeMap", Input=c.source(label_image(dtype="float32")), DiffusionIterations=1000000)[0]


@case("ImageEdgeMap", error="DiffusionThreshold is nan; it must be at least 0")
def edge_threshold(c):
    return c.run("ImageEdgeMap", Input=c.source(label_image(dtype="float32")), DiffusionThreshold=float("nan"))[0]


@case("ImageEdgeMap", error="The image's spacing is (1, 1, 0): every spacing must be a finite, non-zero number")
def edge_spacing(c):
    return c.run("ImageEdgeMap", Input=c.source(label_image(dtype="float32", spacing=(1, 1, 0))))[0]


@case("ImageEdgeMap", error="The image holds NaN (first at point 7)")
def edge_nan_value(c):
    img = label_image(dtype="float32")
    img.GetPointData().GetScalars().SetValue(7, float("nan"))
    return c.run("ImageEdgeMap", Input=c.source(img))[0]


# Material Mesh Check ------------------------------------------------------------------------
@case("MaterialMeshCheck", error="holds the label 9223372036854775808, beyond 2^53 (9007199254740992)")
def check_uint64_huge(c):
    m = relabel(c.mesh(), "uint64", {1: 2 ** 63, 2: 2 ** 63 + 2})
    return c.run("MaterialMeshCheck", Input=c.source(m))[0]


@case("MaterialMeshCheck")
def check_uint64_exact(c):
    big = {1: 2 ** 52 + 1, 2: 2 ** 52 + 3}
    ref = volumes(c, c.mesh())
    got = volumes(c, relabel(c.mesh(), "uint64", big))
    assert got == {big[k]: v for k, v in ref.items()}, (got, ref)


@case("MaterialMeshCheck", error="Point 3 is (")
def check_nan_point(c):
    return c.run("MaterialMeshCheck", Input=c.source(nan_point(c.mesh())))[0]


@case("MaterialMeshCheck")
def check_inward_not_oriented(c):
    """An inward-wound closed mesh: Oriented 0 (it means outward), negative volume."""
    rows = check_rows(c, c.source(sphere(reverse=True, labels=True)))
    assert len(rows) == 1 and rows[0]["Oriented"] == 0 and rows[0]["Volume"] < 0, rows
    rows = check_rows(c, c.source(sphere(labels=True)))
    assert rows[0]["Oriented"] == 1 and rows[0]["Volume"] > 0, rows


@case("MaterialMeshCheck", error="BackgroundLabel is nan; it must be an integer between -2^53 and 2^53")
def check_background_nan(c):
    return c.run("MaterialMeshCheck", Input=c.source(c.mesh()), BackgroundLabel=float("nan"))[0]


@case("MaterialMeshCheck", error="The cell array 'BoundaryLabels' has 3 component(s)")
def check_three_components(c):
    import numpy as np
    m = c.mesh()
    from vtkmodules.util.numpy_support import numpy_to_vtk
    arr = numpy_to_vtk(np.zeros((m.GetNumberOfCells(), 3), dtype=np.int32), deep=1)
    arr.SetName("BoundaryLabels")
    m.GetCellData().RemoveArray("BoundaryLabels")
    m.GetCellData().AddArray(arr)
    return c.run("MaterialMeshCheck", Input=c.source(m))[0]


@case("MaterialMeshCheck", error="The array 'BoundaryLabels' holds the fractional (or non-finite) label 1.5; labels must be integers.")
def check_fractional_labels(c):
    m = relabel(c.mesh(), "float64", {1: 1.5})
    return c.run("MaterialMeshCheck", Input=c.source(m))[0]


# Multi-Material Surface Smoothing ------------------------------------------------------------
SM = "MultiMaterialSurfaceSmoothing"


@case(SM, error="NumberOfIterations is 1000000000; it must be in [1, 200]")
def smooth_iterations(c):
    return c.run(SM, Input=c.source(c.mesh()), NumberOfIterations=1000000000)[0]


@case(SM, error="PassBand is nan; it must be in [0.001, 1]")
def smooth_passband(c):
    return c.run(SM, Input=c.source(c.mesh()), PassBand=float("nan"))[0]


@case(SM, error="MaxDistance is -1; it must be at least 0")
def smooth_maxdistance(c):
    return c.run(SM, Input=c.source(c.mesh()), MaxDistance=-1)[0]


@case(SM, error="MinRadiusRatio is 0.7; it must be in [0, 0.5]")
def smooth_ratio(c):
    return c.run(SM, Input=c.source(c.mesh()), MinRadiusRatio=0.7)[0]


@case(SM, error="Point 3 is (")
def smooth_nan_point(c):
    return c.run(SM, Input=c.source(nan_point(c.mesh())))[0]


@case(SM, warning="is wound inward (negative volume); its triangles were reversed")
def smooth_inward_corrected(c):
    out = c.run(SM, Input=c.source(sphere(reverse=True)), Constraint="Distance")[0]
    ref = c.run(SM, Input=c.source(sphere()), Constraint="Distance")[0]
    v, r = signed_volume(out), signed_volume(ref)
    assert v > 0 and abs(v - r) < 1e-9 * r and same_shape(out, ref), (v, r)


@case(SM, error="The surfaces of labels 2 are wound inward while labels 1 are wound outward")
def smooth_mixed_orientation(c):
    """Two separate boxes, label 2's triangles reversed: neither correction is right."""
    m = c.mesh(label_image(apart=True))
    from vtkmodules.util.numpy_support import vtk_to_numpy
    bl = vtk_to_numpy(m.GetCellData().GetArray("BoundaryLabels")).reshape(-1, 2)
    for k in range(m.GetNumberOfCells()):
        if 2 in bl[k]:
            m.ReverseCell(k)
    return c.run(SM, Input=c.source(m))[0]


@case(SM, error="VolumeTarget is 5; it must be 0 (Input Mesh) or 1 (Label Voxels)")
def smooth_volume_target(c):
    f = c.ps.MultiMaterialSurfaceSmoothing(Input=c.source(c.mesh()))
    f.GetProperty("VolumeTarget").SetData(5)
    f.UpdatePipeline()
    return f.GetClientSideObject().GetOutputDataObject(0)


# Triangles To Simplex Mesh -------------------------------------------------------------------
@case("TrianglesToSimplexMesh", error="Point 3 is (")
def t2s_nan_point(c):
    return c.run("TrianglesToSimplexMesh", Input=c.source(nan_point(c.mesh())))[0]


@case("TrianglesToSimplexMesh", warning="is wound inward (negative volume); its triangles were reversed")
def t2s_inward_corrected(c):
    out = c.run("TrianglesToSimplexMesh", Input=c.source(sphere(reverse=True)))[0]
    ref = c.run("TrianglesToSimplexMesh", Input=c.source(sphere()))[0]
    assert same_shape(out, ref), "the corrected mesh differs from the outward one"


@case("TrianglesToSimplexMesh", error="VertexPlacement is 7; it must be 0 (Centroid) or 1 (Shape Preserving).")
def t2s_placement(c):
    f = c.ps.TrianglesToSimplexMesh(Input=c.source(c.mesh()))
    f.GetProperty("VertexPlacement").SetData(7)
    f.UpdatePipeline()
    return f.GetClientSideObject().GetOutputDataObject(0)


@case("TrianglesToSimplexMesh", error="BackgroundLabel is inf; it must be an integer between -2^53 and 2^53")
def t2s_background_inf(c):
    return c.run("TrianglesToSimplexMesh", Input=c.source(c.mesh()), BackgroundLabel=float("inf"))[0]


# Simplex Mesh To Triangles -------------------------------------------------------------------
@case("SimplexMeshToTriangles", error="Point 3 is (")
def s2t_nan_point(c):
    return c.run("SimplexMeshToTriangles", Input=c.source(nan_point(c.simplex())))[0]


@case("SimplexMeshToTriangles", error="VertexPlacement is 3; it must be 0 (Centroid) to 2 (Automatic).")
def s2t_placement(c):
    f = c.ps.SimplexMeshToTriangles(Input=c.source(c.simplex()))
    f.GetProperty("VertexPlacement").SetData(3)
    f.UpdatePipeline()
    return f.GetClientSideObject().GetOutputDataObject(0)


@case("SimplexMeshToTriangles", error="holds the label 9223372036854775808, beyond 2^53 (9007199254740992)")
def s2t_uint64_huge(c):
    import numpy as np
    from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
    m = c.simplex()
    bl = vtk_to_numpy(m.GetPointData().GetArray("BoundaryLabels")).astype(np.uint64)
    bl[bl == 2] = 2 ** 63
    arr = numpy_to_vtk(bl, deep=1)
    arr.SetName("BoundaryLabels")
    m.GetPointData().RemoveArray("BoundaryLabels")
    m.GetPointData().AddArray(arr)
    return c.run("SimplexMeshToTriangles", Input=c.source(m))[0]


# Simplex Topology Operator -------------------------------------------------------------------
TO = "SimplexTopologyOperator"


@case(TO, error="Operator is 9; it must be 0 (TO1) to 3 (TO4). The output is the input unchanged.", same=True)
def to_operator(c):
    f = c.ps.SimplexTopologyOperator(Input=c.source(c.simplex()))
    f.GetProperty("Operator").SetData(9)
    f.UpdatePipeline()
    return f.GetClientSideObject().GetOutputDataObject(0)


@case(TO, error="cell 99999999 does not exist", same=True)
def to_cell_id(c):
    return c.run(TO, Input=c.source(c.simplex()), CellIds=[99999999])[0]


@case(TO, error="Point 3 is (", same=True)
def to_nan_point(c):
    return c.run(TO, Input=c.source(nan_point(c.simplex())), CellIds=[0])[0]


# Simplex Resolution Control ------------------------------------------------------------------
RC = "SimplexResolutionControl"


@case(RC, error="TargetCellCount is 1000000000; it must be in [0, ")
def rc_target_huge(c):
    return c.run(RC, Input=c.source(c.simplex()), TargetCellCount=1000000000)[0]


@case(RC, error="TargetCellCount is -5; it must be at least 0")
def rc_target_negative(c):
    return c.run(RC, Input=c.source(c.simplex()), TargetCellCount=-5)[0]


@case(RC, error="TargetCellArea is nan; it must be at least 0")
def rc_area_nan(c):
    return c.run(RC, Input=c.source(c.simplex()), TargetMode="Cell Area", TargetCellArea=float("nan"))[0]


@case(RC, error="MaximumPasses is 0; it must be in [1, 1000]")
def rc_passes(c):
    return c.run(RC, Input=c.source(c.simplex()), MaximumPasses=0)[0]


@case(RC, error="TargetMode is 4; it must be 0 (Cell Count) or 1 (Cell Area)")
def rc_mode(c):
    f = c.ps.SimplexResolutionControl(Input=c.source(c.simplex()))
    f.GetProperty("TargetMode").SetData(4)
    f.UpdatePipeline()
    return f.GetClientSideObject().GetOutputDataObject(0)


# Multi-Material Simplex Deformation ----------------------------------------------------------
DF = "MultiMaterialSimplexDeformation"


def deform(c, mesh=None, image=None, **props):
    img = image or label_image(dtype="float32")
    return c.run(DF, Input=c.source(mesh or c.simplex()), Image=c.source(img), **props)[0]


@case(DF, error="Iterations must be at least 1 and at most 10000 (it is 2147483647)")
def deform_iterations_max(c):
    return deform(c, Iterations=2147483647)


@case(DF, error="Iterations must be at least 1 and at most 10000 (it is 100000000)")
def deform_iterations_huge(c):
    return deform(c, Iterations=100000000)


@case(DF, error="Alpha is nan; it must be in [0, 1]")
def deform_alpha(c):
    return deform(c, Alpha=float("nan"))


@case(DF, error="Rigidity is 0; it must be in [1, 100]")
def deform_rigidity(c):
    return deform(c, Rigidity=0)


@case(DF, error="SearchSamples is 1000000; it must be in [1, 1000]")
def deform_samples(c):
    return deform(c, SearchSamples=1000000)


@case(DF, error="CheckpointInterval is 1000000; it must be in [1, 10000]")
def deform_checkpoint(c):
    return deform(c, CheckpointInterval=1000000)


@case(DF, error="SearchDistance is inf; it must be at least 0 (and finite).")
def deform_search_inf(c):
    return deform(c, SearchDistance=float("inf"))


@case(DF, error="CaptureRange is nan; it must be at least 0")
def deform_capture(c):
    return deform(c, CaptureRange=float("nan"))


@case(DF, error="The image's spacing is (0, 1, 1): every spacing must be a finite, non-zero number")
def deform_image_spacing(c):
    return deform(c, image=label_image(dtype="float32", spacing=(0, 1, 1)))


@case(DF, error="Point 3 is (")
def deform_nan_point(c):
    return deform(c, mesh=nan_point(c.simplex()))


# Multi-Material Tetrahedral Mesh and the Gmsh writer (registered when the plugin has them: CMake
# sets MM_HAVE_TETRAHEDRA where TetGen's library was built) --------------------------------------
if os.environ.get("MM_HAVE_TETRAHEDRA") == "1":
    @case("MultiMaterialTetrahedralMesh", error="Point 3 is (")
    def tetrahedra_nan_point(c):
        return c.run("MultiMaterialTetrahedralMesh", Input=c.source(nan_point(c.mesh())))[0]

    @case("MultiMaterialTetrahedralMesh", error="surface is not closed and 2-manifold")
    def tetrahedra_open(c):
        m = c.mesh()
        m.BuildCells()
        for cell in range(5):
            m.DeleteCell(cell)
        m.RemoveDeletedCells()
        return c.run("MultiMaterialTetrahedralMesh", Input=c.source(m))[0]

    @case("MultiMaterialTetrahedralMesh", error="RadiusEdgeRatio is 1.05; it must be 0 (no quality refinement) or at least 1.1")
    def tetrahedra_ratio(c):
        return c.run("MultiMaterialTetrahedralMesh", Input=c.source(c.mesh()), RadiusEdgeRatio=1.05)[0]

    @case("MultiMaterialTetrahedralMesh", error="MaxVolume is nan; it must be at least 0 (and finite).", mpi=True)
    def tetrahedra_volume_nan(c):
        return c.run("MultiMaterialTetrahedralMesh", Input=c.source(c.mesh()), MaxVolume=float("nan"))[0]

    @case("GmshMeshWriter", error="must end in .msh (a Gmsh mesh)")
    def gmsh_extension(c):
        path = os.path.join(c.tmp, "x.txt")
        t = c.ps.MultiMaterialTetrahedralMesh(Input=c.source(c.mesh()))
        w = c.ps.GmshMeshWriter(Input=t, FileName=path)
        w.UpdatePipeline()
        assert not os.path.exists(path), "a file was written"

    @case("GmshMeshWriter", error="has no 1-component cell array 'Label'")
    def gmsh_no_labels(c):
        from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid
        t = c.sm.Fetch(c.ps.MultiMaterialTetrahedralMesh(Input=c.source(c.mesh())))
        bare = vtkUnstructuredGrid()
        bare.ShallowCopy(t)
        bare.GetCellData().RemoveArray("Label")
        path = os.path.join(c.tmp, "x.msh")
        w = c.ps.GmshMeshWriter(Input=c.source(bare), FileName=path)
        w.UpdatePipeline()
        assert not os.path.exists(path), "a file was written"


# TetGen writer and reader --------------------------------------------------------------------
@case("TetGenWriter", error="Point 3 is (")
def tetgen_nan_point(c):
    path = os.path.join(c.tmp, "x.smesh")
    w = c.ps.TetGenPLCWriter(Input=c.source(nan_point(c.mesh())), FileName=path)
    w.UpdatePipeline()
    assert not os.path.exists(path), "a file was written"


@case("TetGenWriter", error="BackgroundLabel is nan; it must be an integer between -2^53 and 2^53")
def tetgen_background_nan(c):
    path = os.path.join(c.tmp, "x.smesh")
    w = c.ps.TetGenPLCWriter(Input=c.source(c.mesh()), FileName=path, BackgroundLabel=float("nan"))
    w.UpdatePipeline()
    assert not os.path.exists(path), "a file was written"


@case("TetGenReader", error="x.1.node: the header announces 1000000000000 points, but the file has 28 bytes (at least 8 per point): it is truncated or corrupt.")
def tetgen_reader_huge_count(c):
    stem = os.path.join(c.tmp, "x.1")
    with open(stem + ".node", "w") as f:
        f.write("1000000000000 3 0 0\n1 0 0 0\n")
    with open(stem + ".ele", "w") as f:
        f.write("1 4 1\n1 1 1 1 1 1\n")
    return c.run("TetGenMeshReader", FileName=stem + ".ele")[0]


@case("TetGenReader", error="x.1.node ends early or is malformed at point 1.")
def tetgen_reader_nan(c):
    stem = os.path.join(c.tmp, "x.1")
    with open(stem + ".node", "w") as f:
        f.write("4 3 0 0\n1 0 0 0\n2 nan 0 0\n3 0 1 0\n4 0 0 1\n")
    with open(stem + ".ele", "w") as f:
        f.write("1 4 1\n1 1 2 3 4 1\n")
    return c.run("TetGenMeshReader", FileName=stem + ".ele")[0]


@case("TetGenReader", error="refers to a missing point")
def tetgen_reader_missing_point(c):
    stem = os.path.join(c.tmp, "x.1")
    with open(stem + ".node", "w") as f:
        f.write("4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n")
    with open(stem + ".ele", "w") as f:
        f.write("1 4 1\n1 1 2 3 9 1\n")
    return c.run("TetGenMeshReader", FileName=stem + ".ele")[0]


# Under mpirun -np 2 (pvbatch): every rank reports, none waits for the other forever ----------
@case(DC, error="The image's spacing is (0, 1, 1): every spacing must be a finite, non-zero number", mpi=True)
def mpi_dc_spacing_zero(c):
    return contour(c, label_image(spacing=(0, 1, 1)))


@case(DF, error="Alpha is nan; it must be in [0, 1]", mpi=True)
def mpi_deform_alpha(c):
    return deform(c, Alpha=float("nan"))


@case(SM, error="): every point must be finite. Remove or repair it first", mpi=True)
def mpi_smooth_nan_point(c):
    return c.run(SM, Input=c.source(nan_point(c.mesh())))[0]


# --------------------------------------------------------------------------------------------
def run_child(plugin, data, name):
    spec = next(s for s in CASES if s["name"] == name)
    with tempfile.TemporaryDirectory() as tmp:
        c = Child(plugin, data, tmp)
        out = spec["fn"](c)
        if spec["error"] is not None and spec["same"]:
            assert digest(out) == c.tracked[-1][1], "the output is not the input unchanged"
        elif spec["error"] is not None:
            assert empty(out), "an error is expected, but the output is not empty"
        c.check_unchanged()
    print("CASE OK", name)


def run_parent(argv):
    plugin, data = argv[1], argv[2]
    jobs = int(argv[argv.index("--jobs") + 1]) if "--jobs" in argv else 2
    mpiexec = argv[argv.index("--mpiexec") + 1] if "--mpiexec" in argv else None
    pvbatch = argv[argv.index("--pvbatch") + 1] if "--pvbatch" in argv else None
    pvpython = argv[argv.index("--pvpython") + 1] if "--pvpython" in argv else "pvpython"
    me = os.path.abspath(__file__)
    # pvpython initialised MPI as a singleton: its variables would make mpirun fail at once.
    env = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "OPAL_"))}

    def one(spec):
        if spec["mpi"]:
            if not (mpiexec and pvbatch):
                return spec, "skipped (no mpiexec)", 0.0
            cmd = [mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", "2", pvbatch, me, plugin, data,
                   "--case", spec["name"]]
        else:
            cmd = [pvpython, me, plugin, data, "--case", spec["name"]]
        t0 = time.time()
        try:
            p = subprocess.run(cmd, capture_output=True, text=True, timeout=120, env=env)
        except subprocess.TimeoutExpired:
            return spec, "HANG (no return within 120 s)", 120.0
        dt = time.time() - t0
        text = p.stdout + p.stderr
        ok_lines = text.count("CASE OK " + spec["name"])
        need = 2 if spec["mpi"] else 1  # under MPI, the script runs on rank 0; both ranks report
        if p.returncode != 0 or ok_lines < 1:
            tail = "\n".join(text.strip().splitlines()[-12:])
            return spec, "FAILED (exit %d):\n%s" % (p.returncode, tail), dt
        if spec["error"] is not None:
            hits = text.count(spec["error"])
            if hits < need:
                return spec, "wrong message (%d of %d ranks): expected\n  %s\ngot:\n%s" % (
                    hits, need, spec["error"], "\n".join(l for l in text.splitlines() if "ERR" in l or "rror" in l)[:2000]), dt
        else:
            errors = [l for l in text.splitlines() if "ERR|" in l or "ERROR:" in l]
            if errors:
                return spec, "unexpected error:\n" + "\n".join(errors[:5]), dt
        if spec["warning"] is not None and spec["warning"] not in text:
            return spec, "missing warning: " + spec["warning"] + "\n" + text[-1500:], dt
        return spec, "ok", dt

    names = [s["name"] for s in CASES]
    assert len(set(names)) == len(names), "duplicate case names"
    only = argv[argv.index("--only") + 1].split(",") if "--only" in argv else None
    failures = []
    with concurrent.futures.ThreadPoolExecutor(jobs) as pool:
        for spec, status, dt in pool.map(one, [s for s in CASES if not only or s["name"] in only]):
            kind = "error" if spec["error"] is not None else "result"
            print("%-28s %-34s %-6s %5.1fs  %s" % (spec["proxy"], spec["name"], kind, dt, status))
            if status != "ok" and not status.startswith("skipped"):
                failures.append(spec["name"])
    proxies = sorted(set(s["proxy"] for s in CASES))
    print("%d cases over %d proxies (%s), %d under mpirun -np 2; %d failed: %s"
          % (len(CASES), len(proxies), ", ".join(proxies), sum(s["mpi"] for s in CASES), len(failures),
             " ".join(failures)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    if "--case" in sys.argv:
        run_child(sys.argv[1], sys.argv[2], sys.argv[sys.argv.index("--case") + 1])
    else:
        sys.exit(run_parent(sys.argv))
