"""A pvpython client against `mpirun -np 2 pvserver`: the README's client/server set-up.

Usage: pvpython TestClientServer.py <plugin .so> <Testing/Data> <serial reference dir> <work dir> <pvserver>
       <mpiexec> <pvpython>

Starts a 2-rank pvserver on a free port, connects, loads the plugin on the server only (as a user
would, remote=True), builds the pipeline there and checks against the one-process reference of
MPIReference.py: the contouring (exact, fetched to the client), smoothing, the simplex conversion,
TO2 on a cell picked by process and index on rank 1 (as the render view picks it), the label
picker's inventory (the root server rank's information property: the whole image's voxel
counts), and the deformation's time steps and last step (written by the server, pieces per rank).
"""
import os
import socket
import subprocess
import sys
import time

plugin, data, ref, work, pvserver, mpiexec, pvpython = sys.argv[1:8]
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mmtesting import check, failures


def client(port):
    """The checks, in a pvpython of their own: the server exits when it disconnects."""
    from paraview.simple import Connect, LoadPlugin
    from paraview import servermanager as sm
    Connect("localhost", port)
    LoadPlugin(plugin, remote=True, ns=globals())
    from paraview.simple import XMLImageDataReader, IDSelectionSource, CreateWriter
    ranks = sm.ActiveConnection.GetNumberOfDataPartitions()
    check(ranks == 2, "the server has %d ranks, not 2" % ranks)

    def read_vtp(path):
        r = vtkXMLPPolyDataReader() if path.endswith(".pvtp") else vtkXMLPolyDataReader()
        r.SetFileName(path)
        r.Update()
        return r.GetOutput()

    def compare(name, mesh, refname, tol):
        a, pa = canonical(mesh)
        b, pb = canonical(read_vtp(os.path.join(ref, refname)))
        d = max(close(a, b, tol), close(pa, pb, tol))
        print("  %s: %d cells, largest difference %g" % (name, mesh.GetNumberOfCells(), d))
        check(d <= tol, "%s differs from serial by %g" % (name, d))

    labels = XMLImageDataReader(FileName=[os.path.join(data, "cit168_labels.vti")])
    contour = MultiMaterialDualContouring(Input=labels)
    contour.LabelArray = ["POINTS", "labels"]
    compare("contour", sm.Fetch(contour), "contour.vtp", 0.0)
    compare("smooth", sm.Fetch(MultiMaterialSurfaceSmoothing(Input=contour)), "smooth.vtp", 1e-9)
    simplex = TrianglesToSimplexMesh(Input=contour)
    compare("simplex", sm.Fetch(simplex), "simplex.vtp", 1e-9)
    with open(os.path.join(ref, "targets_np2.txt")) as f:
        last = int(f.read().split()[0])
    n = read_vtp(os.path.join(ref, "simplex.vtp")).GetNumberOfCells()
    picked = IDSelectionSource(FieldType="CELL", IDs=[1, last - share_start(n, 1, 2)])
    to2 = SimplexTopologyOperator(Input=simplex, Operator="TO2 split a cell", Selection=picked)
    compare("TO2 on a cell picked on rank 1", sm.Fetch(to2), "to2last_np2.vtp", 1e-9)

    # The label picker's list comes from the root server rank: the whole image's counts.
    serial = read_vtp(os.path.join(ref, "contour.vtp")).GetFieldData()
    v, c = serial.GetArray("LabelVoxelValues"), serial.GetArray("LabelVoxelCounts")
    want = {v.GetValue(i): c.GetValue(i) for i in range(v.GetNumberOfTuples())}
    contour.UpdatePropertyInformation()
    lines = contour.SMProxy.GetProperty("LabelInventory").GetElement(0).splitlines()
    inventory = {float(l.split("\t")[0]): int(l.split("\t")[1]) for l in lines if l and not l.startswith("#")}
    print("  inventory: %d labels, as serial: %s" % (len(inventory), inventory == want))
    check(inventory == want, "inventory %s, serial %s" % (inventory, want))

    t1 = XMLImageDataReader(FileName=[os.path.join(data, "cit168_t1w.vti")])
    edges = ImageEdgeMap(Input=t1)
    edges.ImageArray = ["POINTS", "T1w"]
    deform = MultiMaterialSimplexDeformation(Input=simplex, Image=edges)
    deform.Iterations = DEFORM_STEPS
    deform.UpdatePipelineInformation()
    check(list(deform.TimestepValues) == list(range(DEFORM_STEPS + 1)),
          "deformation time steps %s" % list(deform.TimestepValues))
    out = os.path.join(work, "deform.pvtp")
    w = CreateWriter(out, deform)
    w.UpdatePipeline(DEFORM_STEPS)
    compare("deform (step %d, written by the server)" % DEFORM_STEPS, read_vtp(out), "deform.vtp", 1e-9)


if len(sys.argv) > 9 and sys.argv[8] == "--client":
    from paraview import servermanager as sm
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPPolyDataReader
    from mpifilters import canonical, close, share_start, DEFORM_STEPS
    client(int(sys.argv[9]))
    print("CLIENT CHECKS PASS" if not failures else "CLIENT CHECKS FAIL (%d)" % len(failures))
    sys.exit(0)

# The driver: a 2-rank pvserver on a free port, then the client in its own pvpython.
os.makedirs(work, exist_ok=True)
with socket.socket() as s:
    s.bind(("localhost", 0))
    port = s.getsockname()[1]
log_path = os.path.join(work, "pvserver.log")
# pvpython has initialised MPI as a singleton: its OMPI_/PMIX_ variables would make the
# server's mpiexec think it runs inside this job.
env = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "OPAL_"))}
with open(log_path, "w") as log:
    server = subprocess.Popen([mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", "2", pvserver,
                               "--server-port=%d" % port], stdout=log, stderr=subprocess.STDOUT, env=env)
try:
    deadline = time.time() + 60
    while "Accepting connection" not in open(log_path).read():
        check(server.poll() is None and time.time() < deadline,
              "pvserver did not start: " + open(log_path).read())
        if failures:
            break
        time.sleep(0.2)
    if not failures:
        out = subprocess.run([pvpython, os.path.abspath(sys.argv[0])] + sys.argv[1:8] + ["--client", str(port)], env=env,
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=240).stdout
        print(out)
        check("CLIENT CHECKS PASS" in out, "the client's checks failed")
        # pvserver exits when its client disconnects.
        server.wait(timeout=30)
        check(server.returncode == 0, "pvserver exited with %s" % server.returncode)
finally:
    if server.poll() is None:
        server.terminate()
        server.wait(timeout=20)
print("CLIENT SERVER PASS" if not failures else "CLIENT SERVER FAIL (%d)" % len(failures))
