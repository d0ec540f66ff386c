"""The serial reference for TestMPIFilters: every filter's output on the bundled CIT168.

Usage: pvpython MPIReference.py <plugin .so> <Testing/Data> <output dir>
Writes <name>.vtp (meshes), blocks.vtm, check.csv / simplexcheck.csv (tables), deform.vtp
(iteration DEFORM_STEPS) and convergence.csv (the deformation's table at that step).
"""
import os
import sys

from paraview.simple import *
from paraview import servermanager as sm

plugin, data, out = sys.argv[1], sys.argv[2], sys.argv[3]
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mpifilters import pipeline, selection_targets, DEFORM_STEPS, RANKS

os.makedirs(out, exist_ok=True)
LoadPlugin(plugin, remote=False, ns=globals())
labels = XMLImageDataReader(FileName=[os.path.join(data, "cit168_labels.vti")])
t1 = XMLImageDataReader(FileName=[os.path.join(data, "cit168_t1w.vti")])
p = pipeline(globals(), labels, t1)
for name in ("contour", "smooth", "smoothvoxels", "simplex", "back", "coarse", "to2"):
    SaveData(os.path.join(out, name + ".vtp"), proxy=p[name])
# Targets for the distributed selections: TO2 on a cell of the last rank's share, TO1 on
# two adjacent cells on either side of the seam between ranks 0 and 1 (the first pair it
# accepts); the MPI test selects the same cells by process and index, or by global id.
simplex = sm.Fetch(p["simplex"])
for ranks in RANKS:
    last, pairs = selection_targets(simplex, ranks)
    to2 = SimplexTopologyOperator(Input=p["simplex"], Operator="TO2 split a cell", CellIds=[last])
    SaveData(os.path.join(out, "to2last_np%d.vtp" % ranks), proxy=to2)
    for a, b in pairs[:50]:
        to1 = SimplexTopologyOperator(Input=p["simplex"], Operator="TO1 merge two cells", CellIds=[a, b])
        to1.UpdatePipeline()
        if to1.GetDataInformation().GetNumberOfCells() == simplex.GetNumberOfCells() - 1:
            break
    else:
        raise SystemExit("no pair of cells across the seam that TO1 accepts")
    SaveData(os.path.join(out, "to1seam_np%d.vtp" % ranks), proxy=to1)
    with open(os.path.join(out, "targets_np%d.txt" % ranks), "w") as f:
        f.write("%d %d %d\n" % (last, a, b))
SaveData(os.path.join(out, "blocks.vtm"), proxy=p["blocks"])
SaveData(os.path.join(out, "check.csv"), proxy=p["check"], Precision=17)
w = CreateWriter(os.path.join(out, "deform.vtp"), p["deform"])
w.UpdatePipeline(DEFORM_STEPS)
for name, src in (("convergence", OutputPort(p["deform"], 1)), ("simplexcheck", p["simplexcheck"])):
    c = CreateWriter(os.path.join(out, name + ".csv"), src)
    c.Precision = 17
    c.UpdatePipeline(DEFORM_STEPS)
print("serial reference written to", out)
