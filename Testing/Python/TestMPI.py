"""mpirun -np N pvbatch: the distributed contouring equals the serial one, triangle for triangle.

The MetaImage reader gives rank 0 the whole image (the serial reference); the XML image reader
splits the image into pieces with ghost cells. Usage: pvbatch TestMPI.py <plugin .so> <Testing/Data>
"""
import os
import sys

from paraview.simple import *
from paraview import servermanager as sm
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mmtesting import canonical_triangles, table_rows, bad_labels

plugin, data = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, remote=False, ns=globals())
ranks = sm.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()

serial = MultiMaterialDualContouring(Input=OpenDataFile(os.path.join(data, "cit168_labels.mha")))
parallel = MultiMaterialDualContouring(Input=XMLImageDataReader(FileName=[os.path.join(data, "cit168_labels.vti")]))
parallel.LabelArray = ["POINTS", "labels"]
a = canonical_triangles(sm.Fetch(serial))
b = canonical_triangles(sm.Fetch(parallel))
ok = a.shape == b.shape and np.array_equal(a, b)
piece1 = sm.Fetch(parallel, 1).GetNumberOfCells() if ranks > 1 else 0
rows = table_rows(sm.Fetch(MaterialMeshCheck(Input=parallel)))
closed = len(rows) == 32 and not bad_labels(rows)
print("ranks %d: serial %d triangles, merged pieces %d, rank 1 piece %d, equal %s, closed %s"
      % (ranks, len(a), len(b), piece1, ok, closed))
if ok and closed and (ranks == 1 or 0 < piece1 < len(a)):
    print("MPI PASS")
else:
    print("MPI FAIL")
