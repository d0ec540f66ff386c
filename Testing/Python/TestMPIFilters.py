"""mpirun -np N pvbatch: every filter on distributed pieces equals its serial result.

Usage: pvbatch TestMPIFilters.py <plugin .so> <Testing/Data> <serial reference dir> <work dir>
The reference comes from MPIReference.py (one process). Two inputs: the XML image reader, which
splits the image into pieces with ghost cells, and the MetaImage reader, which gives rank 0
everything and the other ranks empty pieces. Each filter's merged output is compared with the
reference independently of point and cell order (mpifilters.canonical): the contouring exactly,
the others within 1e-9. Resolution control, a greedy method whose ties follow the cell order, is checked for a
valid mesh within 2 % of the serial cell count; the topology operator (its CellIds count the
cells of the gathered mesh, pieces in rank order) against serial where rank 0 holds
everything, and for its cell count otherwise. The deformation is written at its last time step by the parallel writer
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
from mpifilters import pipeline, canonical, close, DEFORM_STEPS
from mmtesting import table_rows

LoadPlugin(plugin, remote=False, ns=globals())
controller = sm.vtkProcessModule.GetProcessModule().GetGlobalController()
rank, ranks = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()
failures = []


def report(msg):
    if rank == 0:
        print(msg)
        sys.stdout.flush()


def check(cond, msg):
    if not cond:
        failures.append(msg)
        report("FAIL " + msg)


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
    for name in ("contour", "smooth", "simplex", "back"):
        merged = sm.Fetch(p[name])
        tol = 0.0 if name == "contour" else 1e-9
        row.append(compare_mesh("%s/%s" % (variant, name), merged, read_vtp(os.path.join(ref, name + ".vtp")), tol))
    # Resolution control is greedy: its ties go by cell order, and the gathered mesh has the
    # cells in rank order. Its result must be a valid multi-material simplex mesh with a cell
    # count within 2 % of the serial one (equal when the pieces come in the serial order).
    coarse = sm.Fetch(p["coarse"])
    serial_cells = read_vtp(os.path.join(ref, "coarse.vtp")).GetNumberOfCells()
    valid = all(int(r_["Valid"]) == 1 for r_ in table_rows(sm.Fetch(p["coarsecheck"])))
    rel = abs(coarse.GetNumberOfCells() - serial_cells) / float(serial_cells)
    check(valid and rel <= 0.02, "%s/coarse: valid %s, %d cells against %d serial"
          % (variant, valid, coarse.GetNumberOfCells(), serial_cells))
    report("  %s/coarse: %d cells (serial %d), valid %s" % (variant, coarse.GetNumberOfCells(), serial_cells, valid))
    row.append(rel)
    # The topology operator: CellIds count the cells of the gathered mesh (pieces in rank
    # order), which is the serial order when rank 0 holds everything.
    if variant == "empty pieces":
        row.append(compare_mesh("%s/TO2 cell 120" % variant, sm.Fetch(p["to2"]),
                                read_vtp(os.path.join(ref, "to2.vtp")), 1e-9))
    else:
        to2 = sm.Fetch(p["to2"])
        row.append(0.0)
        check(to2.GetNumberOfCells() == read_vtp(os.path.join(ref, "to2.vtp")).GetNumberOfCells(),
              "%s/TO2: %d cells" % (variant, to2.GetNumberOfCells()))
    # Blocks: each block's merged pieces against the serial block.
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

report("| ranks %d | contour | smooth | simplex | back | coarse (cell count) | TO2 | blocks | check | deform | convergence | simplex check |" % ranks)
for row in results:
    report("| " + row[0] + " | " + " | ".join("%.1e" % x for x in row[1:]) + " |")
report("MPI FILTERS PASS" if not failures else "MPI FILTERS FAIL (%d)" % len(failures))
