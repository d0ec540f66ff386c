"""pvpython test of the simplex filters through paraview.simple on the bundled CIT168 sample:
conversion both ways (counts, exact round-trip topology), Material Mesh Check and Extract
Material Surfaces on simplex meshes, TO1 and TO2 with their exact count changes, refused
targets (output = input; also a TO3 whose handle would cross the nucleus), resolution control,
and bad inputs.

Usage: pvpython TestSimplexPvpython.py <plugin .so> <Testing/Data>
"""
import os
import sys

from paraview.simple import *
from paraview import servermanager as sm
import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkIntArray
from vtkmodules.vtkCommonDataModel import vtkPolyData

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mmtesting import bad_labels, check, failures, table_rows

plugin, data = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, remote=False, ns=globals())


def polys(pd):
    """Faces as lists of point ids."""
    conn = vtk_to_numpy(pd.GetPolys().GetConnectivityArray())
    off = vtk_to_numpy(pd.GetPolys().GetOffsetsArray())
    return [list(conn[off[i]:off[i + 1]]) for i in range(len(off) - 1)]


def counts(rows):
    return {int(r["Label"]): (int(r["Vertices"]), int(r["Edges"]), int(r["Faces"])) for r in rows}


labels = XMLImageDataReader(FileName=[os.path.join(data, "cit168_labels.vti")])
dc = MultiMaterialDualContouring(Input=labels, Labels=[31, 32, 11, 12, 13, 14])
dc.LabelArray = ["POINTS", "labels"]
tri = sm.Fetch(dc)
tri_rows = {int(r["Label"]): r for r in table_rows(sm.Fetch(MaterialMeshCheck(Input=dc)))}

simplex = TrianglesToSimplexMesh(Input=dc)
sx = sm.Fetch(simplex)
check(sx.GetNumberOfPoints() == tri.GetNumberOfCells(), "one simplex vertex per triangle")
check(sx.GetPointData().GetArray("BoundaryLabels").GetNumberOfComponents() == 2, "point BoundaryLabels")
check(sx.GetCellData().GetArray("FaceLabels") is not None and
      sx.GetCellData().GetArray("SourcePointIds") is not None, "FaceLabels / SourcePointIds")
rows = table_rows(sm.Fetch(MaterialMeshCheck(Input=simplex)))
c0 = counts(rows)
for r in rows:
    t = tri_rows[int(r["Label"])]
    check(r["Vertices"] == t["Triangles"] and r["Faces"] == t["Points"] and
          r["EulerCharacteristic"] == t["EulerCharacteristic"] and r["Valid"] == 1 and
          r["VerticesNotDegree3"] == 0,
          "label %d: simplex V %d F %d chi %d vs triangles %d points %d chi %d" %
          (r["Label"], r["Vertices"], r["Faces"], r["EulerCharacteristic"], t["Triangles"],
           t["Points"], t["EulerCharacteristic"]))

# Round trip: the same triangles (same point ids, each from the same first corner).
back = sm.Fetch(SimplexMeshToTriangles(Input=simplex))
def rotated(faces):
    return [tuple(f[f.index(min(f)):] + f[:f.index(min(f))]) for f in faces]


check(rotated(polys(back)) == rotated(polys(tri)), "round trip gives the source triangles back (same ids and winding)")
bl0 = vtk_to_numpy(tri.GetCellData().GetArray("BoundaryLabels"))
bl1 = vtk_to_numpy(back.GetCellData().GetArray("BoundaryLabels"))
check(np.array_equal(bl0, bl1), "round trip BoundaryLabels")
p0 = vtk_to_numpy(tri.GetPoints().GetData()).astype(float)
p1 = vtk_to_numpy(back.GetPoints().GetData())
edge = np.mean([np.linalg.norm(p0[f[0]] - p0[f[1]]) for f in polys(tri)])
shift = np.linalg.norm(p0 - p1, axis=1)
cent = sm.Fetch(SimplexMeshToTriangles(Input=TrianglesToSimplexMesh(Input=dc, VertexPlacement="Centroid"),
                                       VertexPlacement="Centroid"))
shift_c = np.linalg.norm(p0 - vtk_to_numpy(cent.GetPoints().GetData()), axis=1)
print("round trip / mean edge: shape-preserving mean %.4f, centroid mean %.4f" %
      (shift.mean() / edge, shift_c.mean() / edge))
check(shift.mean() < 0.7 * shift_c.mean(), "shape-preserving round trip not better than centroid")

# Extract Material Surfaces on the simplex mesh: one pure 2-simplex block per label.
mb = sm.Fetch(ExtractMaterialSurfaces(Input=simplex))
check(mb.GetNumberOfBlocks() == 6, "6 simplex blocks")
for i in range(mb.GetNumberOfBlocks()):
    blk = mb.GetBlock(i)
    L = int(mb.GetMetaData(i).Get(mb.NAME()).split()[-1])
    check(blk.GetNumberOfCells() == c0[L][2], "block %d has the sub-mesh's faces" % L)

# Topology operators: exact changes per label; illegal targets leave the output = input.
def face_of(pd, label, size=None, shared=False):
    fl = vtk_to_numpy(pd.GetCellData().GetArray("FaceLabels")).reshape(-1, 2)
    faces = polys(pd)
    for i in range(len(faces)):
        if fl[i, 0] == label and (fl[i, 1] != 0) == shared and (size is None or len(faces[i]) == size):
            return i
    return None


def pure(pd, face, label):
    vl = vtk_to_numpy(pd.GetPointData().GetArray("BoundaryLabels")).reshape(-1, 2)
    return all(vl[v, 0] == label and vl[v, 1] == 0 for v in face)


def adjacent_pair(pd, label):
    faces = polys(pd)
    fl = vtk_to_numpy(pd.GetCellData().GetArray("FaceLabels")).reshape(-1, 2)
    edges = {}
    for i, f in enumerate(faces):
        if fl[i, 0] != label or fl[i, 1] != 0 or not pure(pd, f, label):
            continue
        for k in range(len(f)):
            e = tuple(sorted((f[k], f[(k + 1) % len(f)])))
            edges.setdefault(e, []).append(i)
    for e, fs in edges.items():
        if len(fs) == 2 and min(len(faces[fs[0]]), len(faces[fs[1]])) >= 5:
            return fs
    return None


a = face_of(sx, 31)
to2 = SimplexTopologyOperator(Input=simplex, Operator="TO2 split a cell", CellIds=[a])
c2 = counts(table_rows(sm.Fetch(MaterialMeshCheck(Input=to2))))
check(c2[31] == (c0[31][0] + 2, c0[31][1] + 3, c0[31][2] + 1) and c2[32] == c0[32], "TO2 counts %s vs %s" % (c2[31], c0[31]))
pair = adjacent_pair(sx, 31)
to1 = SimplexTopologyOperator(Input=simplex, Operator="TO1 merge two cells", CellIds=pair)
c1 = counts(table_rows(sm.Fetch(MaterialMeshCheck(Input=to1))))
check(c1[31] == (c0[31][0] - 2, c0[31][1] - 3, c0[31][2] - 1), "TO1 counts %s vs %s" % (c1[31], c0[31]))
# TO3 on two faces of label 31 with the same size, far apart: the handle's triangle dual would
# pass through the nucleus (every one of the 40 farthest pairs does), so the operator refuses it
# and the output is the input (TO3's counts and TO4 are tested on meshes where the handle does
# not cross: Core.TestSimplexTopology, Filters.TestSimplexFilters).
faces = polys(sx)
fl = vtk_to_numpy(sx.GetCellData().GetArray("FaceLabels")).reshape(-1, 2)
pts = vtk_to_numpy(sx.GetPoints().GetData())
cand = [i for i in range(len(faces)) if fl[i, 0] == 31 and fl[i, 1] == 0 and len(faces[i]) == 6 and pure(sx, faces[i], 31)]
cen = {i: pts[faces[i]].mean(axis=0) for i in cand}
fa = cand[0]
fb = max(cand, key=lambda i: np.linalg.norm(cen[i] - cen[fa]))
to3 = SimplexTopologyOperator(Input=simplex, Operator="TO3 handle or bridge", CellIds=[fa, fb])
check(polys(sm.Fetch(to3)) == polys(sx), "a TO3 whose handle would cross the nucleus: output = input")
# Illegal targets: not adjacent (TO1), unequal sizes (TO3): error, output = input.
bad = SimplexTopologyOperator(Input=simplex, Operator="TO1 merge two cells", CellIds=[fa, fb])
out = sm.Fetch(bad)
check(out.GetNumberOfCells() == sx.GetNumberOfCells() and polys(out) == polys(sx), "refused TO1: output = input")
small = [i for i in range(len(faces)) if fl[i, 0] == 31 and len(faces[i]) != 6][0]
bad3 = SimplexTopologyOperator(Input=simplex, Operator="TO3 handle or bridge", CellIds=[fa, small])
check(polys(sm.Fetch(bad3)) == polys(sx), "refused TO3: output = input")

# Resolution control: coarser, topology kept.
rc = SimplexResolutionControl(Input=simplex, TargetCellCount=sx.GetNumberOfCells() // 2)
rcrows = counts(table_rows(sm.Fetch(MaterialMeshCheck(Input=OutputPort(rc, 0)))))
stats = table_rows(sm.Fetch(rc, idx=1))
check(len(stats) == 2 and stats[0]["Stage"] == "Before" and stats[1]["Cells"] < 0.7 * stats[0]["Cells"],
      "resolution control statistics %s" % stats)
for L in c0:
    check(rcrows[L][0] - rcrows[L][1] + rcrows[L][2] == c0[L][0] - c0[L][1] + c0[L][2], "resolution control keeps chi of %d" % L)
# The count reaches its target within 1 %, coarser and finer, and the triangle inverse is valid
# (Cell Count is the default mode: TargetCellCount alone is enough).
for target in (sx.GetNumberOfCells() // 4, sx.GetNumberOfCells() - 14, 2 * sx.GetNumberOfCells()):
    rc2 = SimplexResolutionControl(Input=simplex, TargetCellCount=target)
    got = sm.Fetch(rc2).GetNumberOfCells()
    back = table_rows(sm.Fetch(MaterialMeshCheck(Input=SimplexMeshToTriangles(Input=rc2))))
    check(abs(got - target) <= 0.01 * target and not bad_labels(back),
          "resolution control to %d cells gave %d (or an invalid inverse)" % (target, got))
    print("resolution control: target %d cells, got %d (%+.2f %%)" % (target, got, 100.0 * (got - target) / target))
print("resolution control: cells %d -> %d, hexagons %.2f -> %.2f" %
      (stats[0]["Cells"], stats[1]["Cells"], stats[0]["HexagonFraction"], stats[1]["HexagonFraction"]))

# Deformation over the T1w template: time steps 0..N, random-order requests equal a straight run.
t1 = XMLImageDataReader(FileName=[os.path.join(data, "cit168_t1w.vti")])
deform = MultiMaterialSimplexDeformation(Input=simplex, Image=t1, Iterations=12)
check(list(deform.TimestepValues) == list(range(13)), "TimestepValues %s" % list(deform.TimestepValues))
frames = {}
for k in (12, 3, 7, 0, 12):
    deform.UpdatePipeline(time=k)
    frames[k] = vtk_to_numpy(sm.Fetch(deform).GetPoints().GetData()).copy()
straight = MultiMaterialSimplexDeformation(Input=simplex, Image=t1, Iterations=12)
for k in (3, 7, 12):
    straight.UpdatePipeline(time=k)
    check(np.array_equal(frames[k], vtk_to_numpy(sm.Fetch(straight).GetPoints().GetData())),
          "time step %d differs from a straight run" % k)
check(np.array_equal(frames[0], vtk_to_numpy(sx.GetPoints().GetData())), "time step 0 is the input")
conv = sm.Fetch(deform, idx=1)
stats = sm.Fetch(deform, idx=2)
structures = [conv.GetColumnName(c) for c in range(1, conv.GetNumberOfColumns())]
check(conv.GetNumberOfRows() == 12 and conv.GetColumnName(0) == "Time" and
      stats.GetNumberOfRows() == 12 and stats.GetColumnByName("MeanDisplacement") is not None,
      "convergence tables rows %d, %d" % (conv.GetNumberOfRows(), stats.GetNumberOfRows()))
check(structures == ["Label %d" % l for l in sorted(c0)],
      "Convergence columns (no label names here) %s, labels %s" % (structures, sorted(c0)))
# The default Line Chart: x = Time (not plotted), one series per structure, distinct colours.
chartview = CreateView("XYChartView")
chartview.ViewTime = 12
cr = Show(OutputPort(deform, 1), chartview)
shown = sorted(cr.SeriesVisibility)
colors = list(cr.SeriesColor)
palette = {tuple(colors[i + 1:i + 4]) for i in range(0, len(colors), 4) if colors[i] in structures}
check(cr.UseIndexForXAxis == 0 and cr.XArrayName == "Time" and shown == sorted(structures) and
      len(palette) == len(structures),
      "default chart: index %d, x %s, series %s, %d colours" % (cr.UseIndexForXAxis, cr.XArrayName, shown, len(palette)))
moved = np.linalg.norm(frames[12] - frames[0], axis=1)
print("deformation over the T1w template: 12 iterations, mean move %.3f mm, max %.3f mm" %
      (moved.mean(), moved.max()))
# Each iteration moves a vertex at most Beta x SearchDistance (1 mm here) by the image force
# plus the internal force and the inertia (at most doubling it with Gamma 0.5).
check(np.all(np.isfinite(frames[12])) and moved.max() < 12 * 2.5, "deformation finite and bounded")
# The options reach the filter and change the result: each variant differs from its
# reference (the defaults, or the variant it refines), and every run stays finite.
variants = {"defaults": frames[12]}
for name, props, ref in (
        ("no memory", {"ShapeMemory": 0}, "defaults"),
        ("rigidity", {"ShapeMemory": 0, "Rigidity": 3}, "no memory"),
        ("region depth", {"RegionDepth": 4}, "defaults"),
        ("confirm band", {"ConfirmBand": 0}, "defaults"),
        ("edge force", {"ImageForce": "Edge"}, "defaults"),
        ("no direction test", {"ImageForce": "Edge", "GradientDirectionTest": 0}, "edge force"),
        ("capture", {"ImageForce": "Edge", "CaptureRange": 0.5}, "edge force")):
    d = MultiMaterialSimplexDeformation(Input=simplex, Image=t1, Iterations=12, **props)
    d.UpdatePipeline(time=12)
    variants[name] = vtk_to_numpy(sm.Fetch(d).GetPoints().GetData()).copy()
    check(np.all(np.isfinite(variants[name])), "%s: finite" % name)
    check(not np.array_equal(variants[name], variants[ref]), "%s: same as %s" % (name, ref))

# Bad input: an open mesh, a one-component BoundaryLabels; the output is empty.
sphere = Sphere()
clip = Clip(Input=sphere)
open_mesh = TrianglesToSimplexMesh(Input=ExtractSurface(Input=clip))
check(sm.Fetch(open_mesh).GetNumberOfCells() == 0, "open mesh refused")
closed = TrianglesToSimplexMesh(Input=sphere)
check(sm.Fetch(closed).GetNumberOfPoints() == sm.Fetch(sphere).GetNumberOfCells(), "one-material sphere converts")
one = ProgrammableFilter(Input=dc, Script="""
out = self.GetOutput()
out.ShallowCopy(self.GetInput())
import vtk
a = vtk.vtkIntArray(); a.SetName('BoundaryLabels'); a.SetNumberOfTuples(out.GetNumberOfCells()); a.Fill(1)
out.GetCellData().AddArray(a)
""")
check(sm.Fetch(TrianglesToSimplexMesh(Input=one)).GetNumberOfCells() == 0, "one-component BoundaryLabels refused")

print("%d failed" % len(failures))
sys.exit(1 if failures else 0)
