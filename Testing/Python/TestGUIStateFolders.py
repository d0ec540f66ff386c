"""paraview --state=Examples/atlas_pipeline.py opens into its layout from any working folder.

Usage: pvpython TestGUIStateFolders.py <paraview> <clone root> <work dir>   (DISPLAY set: Xvfb)

Starts the real GUI three times, as a user would, with no PV_PLUGIN_PATH: from the clone root
(--state=Examples/atlas_pipeline.py), from Examples/ (--state=atlas_pipeline.py) and from a
folder outside the clone (a relative path through ..). Each time the state saves its layout
(MM_STATE_SCREENSHOT) and ParaView exits (--exit). Asserted per folder: exit code 0, no error
or traceback in the output, and a layout picture whose upper part (the render view) shows the
structures in at least 4 distinct saturated colours over at least 2000 pixels and whose lower
part (the convergence chart) shows at least 4 distinct line colours.
"""
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mmtesting import check, failures, layout_colours

paraview, root, work = sys.argv[1], os.path.abspath(sys.argv[2]), os.path.abspath(sys.argv[3])
state = os.path.join(root, "Examples", "atlas_pipeline.py")
elsewhere = os.path.join(work, "elsewhere")
os.makedirs(elsewhere, exist_ok=True)
env = {k: v for k, v in os.environ.items() if k != "PV_PLUGIN_PATH" and not k.startswith(("OMPI_", "PMIX_"))}


for name, cwd in (("clone root", root), ("Examples", os.path.join(root, "Examples")),
                  ("elsewhere", elsewhere)):
    picture = os.path.join(work, "state-%s.png" % name.replace(" ", "-"))
    if os.path.exists(picture):
        os.remove(picture)
    relative = os.path.relpath(state, cwd)
    p = subprocess.run([paraview, "--dr", "--state=" + relative, "--exit"], cwd=cwd,
                       env=dict(env, MM_STATE_SCREENSHOT=picture), capture_output=True, text=True,
                       timeout=240)
    out = p.stdout + p.stderr
    errors = [l for l in out.splitlines() if "ERR|" in l or "Traceback" in l or "ERROR" in l]
    check(p.returncode == 0, "%s: paraview exits %d" % (name, p.returncode))
    check(not errors, "%s: errors %s" % (name, errors[:3]))
    check(os.path.exists(picture), "%s: the state did not open into its layout (no picture)" % name)
    if os.path.exists(picture):
        top, top_bins, bottom, bottom_bins = layout_colours(picture)
        print("%-10s --state=%-40s render part %6d saturated pixels (%2d colour bins), chart part %5d (%2d bins)"
              % (name, relative, top, top_bins, bottom, bottom_bins))
        check(top > 2000 and top_bins >= 4 and bottom_bins >= 4, "%s: the layout picture lacks the "
              "structures or the chart lines" % name)
print("STATE FOLDERS %s" % ("FAIL" if failures else "PASS"))
sys.exit(1 if failures else 0)
