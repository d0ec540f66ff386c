"""Every ```python snippet of README.md, run as written, each in a fresh pvpython from the clone.

Usage: pvpython TestReadme.py <README.md> <plugin .so> <pvpython>

The snippets load the plugin from build/ (where both README commands build it); when the build
tree is elsewhere, that one path is replaced by the real plugin. Each snippet must exit 0 and print
what it promises; the files it writes (under output/) must exist.
"""
import os
import re
import subprocess
import sys
import textwrap

readme, plugin, pvpython = sys.argv[1], sys.argv[2], sys.argv[3]
root = os.path.dirname(os.path.abspath(readme))
text = open(readme).read()
snippets = [textwrap.dedent(m.group(2)) for m in re.finditer(r"^( *)```python\n(.*?)^\1```", text, re.S | re.M)]
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


check(len(snippets) >= 2, "README has %d python snippets, expected the pvpython and TetGen ones" % len(snippets))
default_plugin = "build/lib/paraview-5.11/plugins/MultiMaterialMeshing/MultiMaterialMeshing.so"
env = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "OPAL_"))}
for n, code in enumerate(snippets):
    check(default_plugin in code, "snippet %d does not load the plugin from build/" % n)
    code = code.replace(default_plugin, plugin)
    written = re.findall(r'"(output/[^"]+)"', code)
    for path in written:
        if os.path.exists(os.path.join(root, path)):
            os.remove(os.path.join(root, path))
    p = subprocess.run([pvpython, "--force-offscreen-rendering", "-"], input=code, cwd=root, env=env,
                       capture_output=True, text=True, timeout=600)
    out = p.stdout + p.stderr
    print("---- snippet %d: exit %d\n%s" % (n, p.returncode, p.stdout))
    check(p.returncode == 0, "snippet %d exits %d:\n%s" % (n, p.returncode, out[-3000:]))
    errors = [l for l in out.splitlines() if "ERR|" in l or "Traceback" in l]
    check(not errors, "snippet %d reports errors: %s" % (n, errors[:3]))
    for path in written:
        if not path.endswith(".smesh"):
            check(os.path.exists(os.path.join(root, path)), "snippet %d did not write %s" % (n, path))
    if "MaterialMeshCheck" in code:
        rows = [l for l in p.stdout.splitlines() if " mm3 " in l]
        check(len(rows) == 4 and all("holes 0  outward 1  crossings 0" in r for r in rows),
              "snippet %d: the structure table is not 4 closed, outward, crossing-free rows: %s" % (n, rows))
        check("coarse " in p.stdout and "back " in p.stdout, "snippet %d: the simplex filters did not report" % n)
    if "PrintDistancesToTruth" in code:
        # The known-truth fit: every nucleus ends at least half-way back to the atlas's surface.
        fits = re.findall(r"^(.+?)\s+(\d+\.\d+)\s+(\d+\.\d+)\s+-?\d+%$", p.stdout, re.M)
        print("snippet %d: known-truth fit %s" % (n, fits))
        check(len(fits) == 4 and all(float(a) <= 0.5 * float(b) for _, b, a in fits),
              "snippet %d: the fit is not 4 structures each >= 50 %% closer to the truth: %s" % (n, fits))
    if "tetgen" in code:
        check(re.search(r"^\d+ tetrahedra$", p.stdout, re.M) is not None, "snippet %d: no tetrahedra count" % n)

print("README snippets:", len(snippets), "run;", "FAILED" if failures else "all passed")
sys.exit(1 if failures else 0)
