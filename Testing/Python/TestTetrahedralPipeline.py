"""Multi-Material Tetrahedral Mesh in a ParaView pipeline, from the NIfTI reader to FEM files.

Usage: pvpython TestTetrahedralPipeline.py <plugin .so> <Testing/Data> <work dir>
       mpirun -np N pvbatch TestTetrahedralPipeline.py <plugin .so> <Testing/Data> <work dir>
One process: NIfTI World Reader (the CIT168 sample, with its label names) → Multi-Material Dual
Contouring → Multi-Material Tetrahedral Mesh → SaveData as .vtu and as .msh (the writer picked
by the extension). Asserted: the .msh is MSH 2.2 with one physical volume per label, named as
the label table names it, every tetrahedron's physical tag equal to its Label in the .vtu, and
its nodes the .vtu's points; meshio (a common reader of FEM meshes, Debian python3-meshio)
reads it back with the same tetrahedra and labels. The serial .vtu is the reference.
N processes: the pieces (point and cell GlobalIds) together are the serial mesh: every global
cell once, with the serial tetrahedron's points and label.
"""
import os
import subprocess
import sys

from paraview.simple import *
from paraview import servermanager as sm
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader, vtkXMLPUnstructuredGridReader
from vtkmodules.util.numpy_support import vtk_to_numpy
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mmtesting import check, failures

plugin, data, work = sys.argv[1], sys.argv[2], sys.argv[3]
LoadPlugin(plugin, remote=False, ns=globals())
controller = sm.vtkProcessModule.GetProcessModule().GetGlobalController()
rank, ranks = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()
os.makedirs(work, exist_ok=True)


def read_grid(path):
    r = vtkXMLPUnstructuredGridReader() if path.endswith(".pvtu") else vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


def tets_of(grid):
    """Each tetrahedron as its 4 points' coordinates (sorted) and its label."""
    pts = vtk_to_numpy(grid.GetPoints().GetData())
    conn = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 4)
    labels = vtk_to_numpy(grid.GetCellData().GetArray("Label"))
    return pts, conn, labels


def read_msh(path):
    """MSH 2.2 ASCII: physical names, nodes, tetrahedra with their physical tags."""
    with open(path) as f:
        lines = f.read().split("\n")
    check(lines[0] == "$MeshFormat" and lines[1].startswith("2.2 0 8"), "msh header: %s" % lines[:2])
    i = lines.index("$PhysicalNames")
    names = {}
    for line in lines[i + 2:i + 2 + int(lines[i + 1])]:
        dim, tag, name = line.split(" ", 2)
        check(dim == "3", "physical group of dimension %s" % dim)
        names[int(tag)] = name.strip('"')
    i = lines.index("$Nodes")
    nodes = np.array([[float(x) for x in l.split()[1:]] for l in lines[i + 2:i + 2 + int(lines[i + 1])]])
    i = lines.index("$Elements")
    elements = np.array([[int(x) for x in l.split()] for l in lines[i + 2:i + 2 + int(lines[i + 1])]])
    return names, nodes, elements


reader = NIfTIWorldReader(FileName=os.path.join(data, "cit168_labels.nii.gz"))
contour = MultiMaterialDualContouring(Input=reader)
tets = MultiMaterialTetrahedralMesh(Input=contour)

if ranks == 1:
    vtu, msh = os.path.join(work, "sample.vtu"), os.path.join(work, "sample.msh")
    SaveData(vtu, proxy=tets)
    SaveData(msh, proxy=tets)
    grid = read_grid(vtu)
    pts, conn, labels = tets_of(grid)
    check(len(labels) > 10000, "tetrahedra: %d" % len(labels))
    names, nodes, elements = read_msh(msh)
    check(np.array_equal(nodes, pts), "the .msh nodes are the .vtu points")
    check(len(elements) == len(labels) and np.all(elements[:, 1] == 4) and np.all(elements[:, 2] == 2),
          "elements: %d tetrahedra with 2 tags" % len(elements))
    check(np.array_equal(elements[:, 3], labels) and np.array_equal(elements[:, 4], labels),
          "physical and elementary tags are the labels")
    check(np.array_equal(elements[:, 5:] - 1, conn), "the .msh tetrahedra are the .vtu's")
    check(sorted(names) == sorted(set(labels.tolist())), "one physical group per label: %s" % sorted(names))
    table = {}
    with open(os.path.join(data, "cit168_labels.tsv")) as f:
        for line in f:
            parts = line.rstrip("\n").split("\t")
            if len(parts) >= 2 and parts[0].strip().lstrip("-").isdigit():
                table[int(parts[0])] = parts[1]
    check(all(names[k] == table.get(k, names[k]) for k in names) and any(k in table for k in names),
          "physical names from the label table: %s" % list(names.items())[:3])
    # meshio, as a finite-element user would read the file.
    probe = ("import meshio, numpy as np, sys; m = meshio.read(sys.argv[1]); "
             "c = [b for b in m.cells if b.type == 'tetra']; "
             "print(sum(len(b.data) for b in c), int(np.concatenate(m.cell_data['gmsh:physical']).sum()))")
    try:
        out = subprocess.run(["/usr/bin/python3", "-c", probe, msh], capture_output=True, text=True, timeout=300)
        got = out.stdout.split()
        check(out.returncode == 0 and len(got) == 2 and int(got[0]) == len(labels) and int(got[1]) == int(labels.sum()),
              "meshio reads %s: %s %s" % (msh, out.stdout.strip(), out.stderr.strip()[-300:]))
    except FileNotFoundError:
        check(False, "/usr/bin/python3 not found for the meshio check")
    print("serial: %d tetrahedra, %d labels, .vtu and .msh written and read back" % (len(labels), len(names)))
else:
    pvtu = os.path.join(work, "sample-np%d.pvtu" % ranks)
    SaveData(pvtu, proxy=tets)
    if rank == 0:
        ref_pts, ref_conn, ref_labels = tets_of(read_grid(os.path.join(work, "sample.vtu")))
        whole = read_grid(pvtu)
        pts, conn, labels = tets_of(whole)
        gp = vtk_to_numpy(whole.GetPointData().GetArray("GlobalIds"))
        gc = vtk_to_numpy(whole.GetCellData().GetArray("GlobalIds"))
        check(np.array_equal(np.sort(gc), np.arange(len(ref_labels))), "every global cell once")
        check(np.array_equal(pts, ref_pts[gp]), "the points are the serial points of their GlobalIds")
        order = np.argsort(gc)
        check(np.array_equal(gp[conn[order]], ref_conn) and np.array_equal(labels[order], ref_labels),
              "the tetrahedra and labels are the serial ones")
        print("np %d: the pieces make the serial mesh (%d tetrahedra)" % (ranks, len(gc)))

if rank == 0:
    print("TETRAHEDRAL PIPELINE %s" % ("FAIL" if failures else "PASS"))
if ranks == 1:
    sys.exit(1 if failures else 0)  # (under pvbatch the satellites end with the script)
