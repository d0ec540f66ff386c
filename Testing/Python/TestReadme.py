"""Every ```python snippet of README.md, run as written, each in a fresh pvpython from the clone.

Usage: pvpython TestReadme.py <README.md> <plugin .so> <pvpython>

The snippets load the plugin from build/ (where both README commands build it); when the build
tree is elsewhere, that one path is replaced by the real plugin. Each snippet runs twice:
- as a file (pvpython file.py) with the X display of the test, and
- pasted into interactive pvpython (its lines fed one by one to code.InteractiveConsole, as a
  terminal would: a block left open at the end, a SyntaxError or a traceback fails) with no
  display at all (DISPLAY unset).
Each run must exit 0 and print what it promises; the files it writes (under output/) must exist,
except the pictures without a display, where the snippet must say in one line that it skips them.
"""
import os
import re
import subprocess
import sys
import tempfile
import textwrap
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mmtesting import check, failures

readme, plugin, pvpython = sys.argv[1], sys.argv[2], sys.argv[3]
root = os.path.dirname(os.path.abspath(readme))
text = open(readme).read()
snippets = [textwrap.dedent(m.group(2)) for m in re.finditer(r"^( *)```python\n(.*?)^\1```", text, re.S | re.M)]


check(len(snippets) >= 2, "README has %d python snippets, expected the pvpython and TetGen ones" % len(snippets))
default_plugin = "build/lib/paraview-5.11/plugins/MultiMaterialMeshing/MultiMaterialMeshing.so"
env = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "OPAL_"))}
headless = {k: v for k, v in env.items() if k != "DISPLAY"}
work = tempfile.mkdtemp(prefix="readme-")
PASTE = """import code, sys
console = code.InteractiveConsole()
more = False
for line in open(sys.argv[1]).read().splitlines():
    more = console.push(line)
if more:
    print("PASTE LEFT OPEN: the last block needs a blank line after it")
"""
with open(os.path.join(work, "paste.py"), "w") as f:
    f.write(PASTE)


def run(n, code, pasted):
    """Runs snippet n as a file with a display, or pasted without one; returns its stdout."""
    how = "pasted, no display" if pasted else "as a file"
    path = os.path.join(work, "snippet%d.py" % n)
    with open(path, "w") as f:
        f.write(code)
    written = re.findall(r'"(output/[^"]+)"', code)
    for w in written:
        if os.path.exists(os.path.join(root, w)):
            os.remove(os.path.join(root, w))
    command = [pvpython, os.path.join(work, "paste.py"), path] if pasted else [pvpython, path]
    p = subprocess.run(command, cwd=root, env=headless if pasted else env, capture_output=True,
                       text=True, timeout=600)
    out = p.stdout + p.stderr
    print("---- snippet %d (%s): exit %d\n%s" % (n, how, p.returncode, p.stdout))
    check(p.returncode == 0, "snippet %d (%s) exits %d:\n%s" % (n, how, p.returncode, out[-3000:]))
    errors = [l for l in out.splitlines()
              if "ERR|" in l or "Traceback" in l or "Error:" in l or "PASTE LEFT OPEN" in l]
    check(not errors, "snippet %d (%s) reports errors: %s" % (n, how, errors[:3]))
    renders = "SaveScreenshot" in code
    for w in written:
        picture = w.endswith(".png")
        if w.endswith(".smesh") or (picture and pasted):
            continue
        check(os.path.exists(os.path.join(root, w)), "snippet %d (%s) did not write %s" % (n, how, w))
    if renders and pasted:
        said = [l for l in p.stdout.splitlines() if l.startswith("No X display")]
        check(len(said) == 1 and "xvfb-run -a pvpython" in said[0],
              "snippet %d (%s) does not say in one line that it skips the picture" % (n, how))
        check(not any(os.path.exists(os.path.join(root, w)) for w in written if w.endswith(".png")),
              "snippet %d (%s) wrote a picture without a display" % (n, how))
    return p.stdout


def check_output(n, code, stdout):
    """What snippet n promises to print."""
    if "MaterialMeshCheck" in code:
        rows = [l for l in stdout.splitlines() if " mm3 " in l]
        check(len(rows) == 4 and all("holes 0  outward 1  crossings 0" in r for r in rows),
              "snippet %d: the structure table is not 4 closed, outward, crossing-free rows: %s" % (n, rows))
        check("coarse " in stdout and "back " in stdout, "snippet %d: the simplex filters did not report" % n)
    if "PrintDistancesToTruth" in code:
        # The known-truth fit: every nucleus ends at least half-way back to the atlas's surface.
        fits = re.findall(r"^(.+?)\s+(\d+\.\d+)\s+(\d+\.\d+)\s+-?\d+%$", stdout, re.M)
        print("snippet %d: known-truth fit %s" % (n, fits))
        check(len(fits) == 4 and all(float(a) <= 0.5 * float(b) for _, b, a in fits),
              "snippet %d: the fit is not 4 structures each >= 50 %% closer to the truth: %s" % (n, fits))
    if "tetgen" in code:
        check(re.search(r"^\d+ tetrahedra$", stdout, re.M) is not None, "snippet %d: no tetrahedra count" % n)

for n, code in enumerate(snippets):
    check(default_plugin in code, "snippet %d does not load the plugin from build/" % n)
    code = code.replace(default_plugin, plugin)
    for pasted in (True, False):
        check_output(n, code, run(n, code, pasted))

print("README snippets:", len(snippets), "run;", "FAILED" if failures else "all passed")
sys.exit(1 if failures else 0)
