"""mpirun -np N pvbatch: every filter on distributed pieces equals its serial result.

Usage: pvbatch TestMPIFilters.py <plugin .so> <Testing/Data> <serial reference dir> <work dir>
The reference comes from MPIReference.py (one process). Two inputs: the XML image reader, which
splits the image into pieces with ghost cells, and the MetaImage reader, which gives rank 0
everything and the other ranks empty pieces. Each filter's merged output is compared with the
reference independently of point and cell order (mpifilters.canonical): the contouring exactly,
the others within 1e-9, resolution control and the topology operator (which depend on the cell
order) included. The deformation is written at its last time step by the parallel writer
(pieces per rank) and read back; its time steps and convergence table are compared too.
"""
import csv
import os
import sys

from paraview.simple import *
from paraview import servermanager as sm
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLMultiBlockDataReader, vtkXMLPPolyDataReader
import numpy as np

plugin, data, ref, work = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mpifilters import pipeline, canonical, close, share_start, DEFORM_STEPS
from mmtesting import check, failures, table_rows

LoadPlugin(plugin, remote=False, ns=globals())
controller = sm.vtkProcessModule.GetProcessModule().GetGlobalController()
rank, ranks = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()


def report(msg):
    if rank == 0:
        print(msg)
        sys.stdout.flush()


def read_vtp(path):
    r = vtkXMLPPolyDataReader() if path.endswith(".pvtp") else vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


def number_or_text(x):
    try:
        return float(x)
    except ValueError:
        return x


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], [[number_or_text(x) for x in r] for r in rows[1:]]


def compare_mesh(name, a, b, tol):
    ca, pa = canonical(a)
    cb, pb = canonical(b)
    d = max(close(ca, cb, tol), close(pa, pb, tol))
    report("  %s: %d cells, largest difference %g" % (name, a.GetNumberOfCells(), d))
    check(d <= tol, "%s: differs from serial by %g (cells %d vs %d, points %d vs %d)"
          % (name, d, a.GetNumberOfCells(), b.GetNumberOfCells(), a.GetNumberOfPoints(), b.GetNumberOfPoints()))
    return d


def compare_rows(name, ra, rb, tol):
    """ra, rb: lists of dicts (column -> value); compared on rb's columns, by name."""
    ok = len(ra) == len(rb)
    worst, where = 0.0, ""
    for x, y in zip(ra, rb):
        for k, v in y.items():
            u = x.get(k)
            if isinstance(u, float) and isinstance(v, float):
                d = abs(u - v) / max(1.0, abs(v))
                if d > worst:
                    worst, where = d, k
            elif str(u) != str(v):
                ok, where = False, k
    check(ok and worst <= tol, "%s: table differs (rows %d vs %d, worst %g in %s)" % (name, len(ra), len(rb), worst, where))
    return worst


def csv_rows(path):
    head, rows = read_csv(path)
    return [dict(zip(head, r)) for r in rows]


os.makedirs(work, exist_ok=True)
results = []
for variant, make in (("split pieces", lambda: XMLImageDataReader(FileName=[os.path.join(data, "cit168_labels.vti")])),
                      ("empty pieces", lambda: OpenDataFile(os.path.join(data, "cit168_labels.mha")))):
    labels = make()
    if variant == "empty pieces":
        # The MetaImage reader's array is called MetaImage: the same labels, named "labels".
        labels = Calculator(Input=labels, ResultArrayName="labels", Function="MetaImage",
                            ResultArrayType="Unsigned Char")
    t1 = XMLImageDataReader(FileName=[os.path.join(data, "cit168_t1w.vti")])
    p = pipeline(globals(), labels, t1)
    row = [variant]
    for name in ("contour", "smooth", "smoothvoxels", "simplex", "back"):
        merged = sm.Fetch(p[name])
        tol = 0.0 if name == "contour" else 1e-9
        serial = read_vtp(os.path.join(ref, name + ".vtp"))
        row.append(compare_mesh("%s/%s" % (variant, name), merged, serial, tol))
        if name == "contour":
            # The whole image's voxel counts on every rank's piece (the smoothing's Label
            # Voxels targets), and in the label picker's inventory (the root rank's).
            def counts(poly):
                fd = poly.GetFieldData()
                v, c = fd.GetArray("LabelVoxelValues"), fd.GetArray("LabelVoxelCounts")
                return {v.GetValue(i): c.GetValue(i) for i in range(v.GetNumberOfTuples())} if v and c else None
            want = counts(serial)
            got = counts(merged)
            check(got == want, "%s/contour: voxel counts %s, serial %s" % (variant, got, want))
            p["contour"].UpdatePropertyInformation()
            inventory = {float(line.split("\t")[0]): int(line.split("\t")[1])
                         for line in p["contour"].SMProxy.GetProperty("LabelInventory").GetElement(0).splitlines()
                         if line and not line.startswith("#")}
            check(inventory == want, "%s/contour: label inventory %s, serial %s" % (variant, inventory, want))
            report("  %s/contour: voxel counts of %d labels as serial %s, inventory %s"
                   % (variant, len(want), got == want, inventory == want))
    # Resolution control (greedy: ties go by cell order) and the topology operator (CellIds
    # count the cells of the whole mesh) see the one-process mesh: the gather orders points
    # and cells by their global ids.
    for name in ("coarse", "to2"):
        row.append(compare_mesh("%s/%s" % (variant, name), sm.Fetch(p[name]), read_vtp(os.path.join(ref, name + ".vtp")), 1e-9))
    # Selections on the distributed simplex mesh, as the render view makes them: a cell by
    # process and index within that rank's piece, or by global id (the pieces' GlobalCellIds);
    # the operator maps them to the whole mesh. TO1 picks one cell on each side of a seam.
    with open(os.path.join(ref, "targets_np%d.txt" % ranks)) as f:
        last, a, b = (int(x) for x in f.read().split())
    n = read_vtp(os.path.join(ref, "simplex.vtp")).GetNumberOfCells()
    by_index = IDSelectionSource(FieldType="CELL",
                                 IDs=[ranks - 1, last - share_start(n, ranks - 1, ranks)])
    by_global = GlobalIDSelectionSource(FieldType="CELL", GlobalIDs=[last])
    pair = IDSelectionSource(FieldType="CELL", IDs=[0, a, 1, b - share_start(n, 1, ranks)])
    for name, sel, op, refname in (("TO2 by process and index", by_index, "TO2 split a cell", "to2last"),
                                   ("TO2 by global id", by_global, "TO2 split a cell", "to2last"),
                                   ("TO1 across the seam", pair, "TO1 merge two cells", "to1seam")):
        to = SimplexTopologyOperator(Input=p["simplex"], Operator=op, Selection=sel)
        row.append(compare_mesh("%s/%s" % (variant, name), sm.Fetch(to),
                                read_vtp(os.path.join(ref, "%s_np%d.vtp" % (refname, ranks))), 1e-9))
    valid = all(int(r_["Valid"]) == 1 for r_ in table_rows(sm.Fetch(p["coarsecheck"])))
    check(valid, "%s/coarse: not a valid simplex mesh" % variant)
    # Blocks: each block's merged pieces against the serial block.
    # The label picker's inventory of Extract Material Surfaces (the root rank's): triangles
    # per label of the whole mesh.
    from vtkmodules.util.numpy_support import vtk_to_numpy
    pairs = vtk_to_numpy(read_vtp(os.path.join(ref, "contour.vtp")).GetCellData().GetArray("BoundaryLabels"))
    values, numbers = np.unique(pairs[pairs != 0], return_counts=True)
    want = {float(v): int(c) for v, c in zip(values, numbers)}
    p["blocks"].UpdatePipeline()
    p["blocks"].UpdatePropertyInformation()
    inventory = {float(line.split("\t")[0]): int(line.split("\t")[1])
                 for line in p["blocks"].SMProxy.GetProperty("LabelInventory").GetElement(0).splitlines()
                 if line and not line.startswith("#")}
    check(inventory == want, "%s/blocks: label inventory %s, serial %s" % (variant, inventory, want))
    report("  %s/blocks: inventory of %d labels as serial %s" % (variant, len(want), inventory == want))
    mb = sm.Fetch(p["blocks"])
    if mb.GetNumberOfBlocks() and mb.GetBlock(0) is not None and mb.GetBlock(0).IsA("vtkMultiBlockDataSet"):
        # Fetch gives one multiblock per rank: append block b of every rank.
        from vtkmodules.vtkFiltersCore import vtkAppendPolyData
        from vtkmodules.vtkCommonDataModel import vtkMultiBlockDataSet
        per_rank = [mb.GetBlock(i) for i in range(mb.GetNumberOfBlocks())]
        merged = vtkMultiBlockDataSet()
        n = max(m.GetNumberOfBlocks() for m in per_rank)
        for b in range(n):
            app = vtkAppendPolyData()
            for m in per_rank:
                if b < m.GetNumberOfBlocks() and m.GetBlock(b) is not None and m.GetBlock(b).GetNumberOfCells():
                    app.AddInputData(m.GetBlock(b))
            app.Update()
            merged.SetBlock(b, app.GetOutput())
        mb = merged
    r = vtkXMLMultiBlockDataReader()
    r.SetFileName(os.path.join(ref, "blocks.vtm"))
    r.Update()
    sb = r.GetOutput()
    check(mb.GetNumberOfBlocks() == sb.GetNumberOfBlocks(), "%s/blocks: %d vs %d" % (variant, mb.GetNumberOfBlocks(), sb.GetNumberOfBlocks()))
    worst = 0.0
    for b in range(min(mb.GetNumberOfBlocks(), sb.GetNumberOfBlocks())):
        worst = max(worst, compare_mesh("%s/block %d" % (variant, b), mb.GetBlock(b), sb.GetBlock(b), 0.0))
    row.append(worst)
    # The check table: rows of the whole mesh, once.
    t = [{k: (v if k != "Name" else str(v)) for k, v in r_.items()} for r_ in table_rows(sm.Fetch(p["check"]))]
    row.append(compare_rows("%s/check" % variant, t, csv_rows(os.path.join(ref, "check.csv")), 1e-9))
    # Deformation: time steps, the last step through the parallel writer, the table.
    deform = p["deform"]
    deform.UpdatePipelineInformation()
    check(list(deform.TimestepValues) == list(range(DEFORM_STEPS + 1)), "%s/deform time steps" % variant)
    out = os.path.join(work, "deform_%s.pvtp" % variant.split()[0])
    w = CreateWriter(out, deform)
    w.UpdatePipeline(DEFORM_STEPS)
    row.append(compare_mesh("%s/deform" % variant, read_vtp(out), read_vtp(os.path.join(ref, "deform.vtp")), 1e-9))
    for name, src in (("convergence", OutputPort(deform, 1)), ("simplexcheck", p["simplexcheck"])):
        cw = CreateWriter(os.path.join(work, "%s_%s.csv" % (name, variant.split()[0])), src)
        cw.Precision = 17
        cw.UpdatePipeline(DEFORM_STEPS)
        ra = csv_rows(os.path.join(work, "%s_%s.csv" % (name, variant.split()[0])))
        rb = csv_rows(os.path.join(ref, name + ".csv"))
        row.append(compare_rows("%s/%s" % (variant, name), ra, rb, 1e-9))
    results.append(row)

report("| ranks %d | contour | smooth | smooth (Label Voxels) | simplex | back | coarse | TO2 | TO2 sel. index | TO2 sel. global id | TO1 sel. seam | blocks | check | deform | convergence | simplex check |" % ranks)
for row in results:
    report("| " + row[0] + " | " + " | ".join("%.1e" % x for x in row[1:]) + " |")
report("MPI FILTERS PASS" if not failures else "MPI FILTERS FAIL (%d)" % len(failures))
