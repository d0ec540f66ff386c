"""Strong and weak scaling of the distributed filters under mpirun pvbatch.

    mpirun --allow-run-as-root -np N pvbatch Testing/Benchmarks/BenchmarkMPI.py <plugin .so> <work dir> [shared data dir]

Prints, for the contouring, the median wall time of 3 runs (reader output already in memory,
so only the filter is timed) on: the VTK frog (500 x 470 x 136, 15 tissues; converted once to
.vti so that the XML reader splits it), AAL (181 x 217 x 181, 116 regions, read with the NIfTI
World Reader, which reads sub-extents) and a 256^3 synthetic label volume (the Wavelet source,
which every rank computes its own piece of, cut into 12 labels). Then the deformation of the
bundled CIT168 simplex mesh: the set-up (the mesh gathered on every rank), the time per
iteration (each rank updates its share of the vertices, then an all-gather of 5 doubles per
vertex) and the bytes each rank receives per iteration.
Run once with -np 1 and once with -np 2 (3, 4 with --oversubscribe) and compare the lines.
With --weak: only the contouring of a 256 x 256 x (96 R) synthetic volume (weak scaling).
"""
import os
import statistics
import sys
import time

from paraview.simple import *
from paraview import servermanager as sm

if "--weak" in sys.argv:
    # Weak scaling: a synthetic volume of 256 x 256 x (96 R) for R ranks (96 slices per rank).
    sys.argv.remove("--weak")
    WEAK = True
else:
    WEAK = False
plugin, work = sys.argv[1], sys.argv[2]
shared = sys.argv[3] if len(sys.argv) > 3 else os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared", "data")
data = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Data")
LoadPlugin(plugin, remote=False, ns=globals())
ranks = sm.vtkProcessModule.GetProcessModule().GetGlobalController().GetNumberOfProcesses()
os.makedirs(work, exist_ok=True)


def timed(filter_proxy, repeats=3):
    """Median wall time of re-executing filter_proxy (its input already computed)."""
    filter_proxy.UpdatePipeline()
    times = []
    for r in range(repeats):
        filter_proxy.IsoValue = 0.5 + 0.25 * (r % 2)  # unused in label mode: forces a re-run
        t = time.perf_counter()
        filter_proxy.UpdatePipeline()
        times.append(time.perf_counter() - t)
    return statistics.median(times)


if WEAK:
    wave = Wavelet(WholeExtent=[0, 255, 0, 255, 0, 96 * ranks - 1])
    src = Calculator(Input=wave, ResultArrayName="labels", Function="floor(RTData/25)",
                     ResultArrayType="Int")
    src.UpdatePipeline()
    dc = MultiMaterialDualContouring(Input=src)
    t = timed(dc)
    n = dc.GetDataInformation().GetNumberOfCells()
    print("| weak %d ranks | 256x256x%d | %.3f s | %d triangles | %.0f k triangles per rank-second |"
          % (ranks, 96 * ranks, t, n, n / t / ranks / 1000))
    sys.exit(0)
rows = []
frog_mhd = os.path.join(shared, "frog_tissue_labels", "frogtissue.mhd")
frog_vti = os.path.join(work, "frog.vti")
if os.path.exists(frog_mhd) and not os.path.exists(frog_vti) and ranks == 1:
    SaveData(frog_vti, proxy=OpenDataFile(frog_mhd))
inputs = []
if os.path.exists(frog_vti):
    inputs.append(("frog 500x470x136", XMLImageDataReader(FileName=[frog_vti])))
aal = os.path.join(shared, "brain_colin27_aal", "aal.nii.gz")
if os.path.exists(aal):
    inputs.append(("AAL 181x217x181", NIfTIWorldReader(FileName=aal)))
wave = Wavelet(WholeExtent=[0, 255, 0, 255, 0, 255])
inputs.append(("synthetic 256^3", Calculator(Input=wave, ResultArrayName="labels",
                                            Function="floor(RTData/25)", ResultArrayType="Int")))
for name, src in inputs:
    src.UpdatePipeline()
    dc = MultiMaterialDualContouring(Input=src)
    t = timed(dc)
    rows.append((name, t, dc.GetDataInformation().GetNumberOfCells()))
    Delete(dc)
print("ranks %d" % ranks)
print("| input | contouring s (median of 3) | triangles |")
for name, t, n in rows:
    print("| %s | %.3f | %d |" % (name, t, n))

# Deformation: per-iteration time (the mesh is gathered once; every rank iterates the whole
# mesh) and the data each rank receives in that gather.
labels = XMLImageDataReader(FileName=[os.path.join(data, "cit168_labels.vti")])
t1 = XMLImageDataReader(FileName=[os.path.join(data, "cit168_t1w.vti")])
contour = MultiMaterialDualContouring(Input=labels)
simplex = TrianglesToSimplexMesh(Input=contour)
edges = ImageEdgeMap(Input=t1)
simplex.UpdatePipeline()
edges.UpdatePipeline()
deform = MultiMaterialSimplexDeformation(Input=simplex, Image=edges, Iterations=40)
t = time.perf_counter()
deform.UpdatePipeline(0)  # the gather of the mesh and the set-up
setup = time.perf_counter() - t
t = time.perf_counter()
deform.UpdatePipeline(40)
per = (time.perf_counter() - t) / 40
nv = contour.GetDataInformation().GetNumberOfCells()  # one simplex vertex per triangle
print("| deformation, CIT168 simplex mesh (%d vertices) | set-up incl. gather %.3f s | %.4f s per iteration | "
      "all-gather per iteration: %.2f MB received per rank |"
      % (nv, setup, per, 5 * 8 * nv * (ranks - 1) / ranks / 1e6))
