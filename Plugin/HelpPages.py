"""Write the plugin's Help pages from its server-manager XML (run at build time).

Usage: pvpython HelpPages.py <output dir> <picture dir> <xml>...

ParaView's own converter prints a proxy's Documentation as one block and its domains in
XML terms ("a field array (any-except-field) with 1 component(s)"). This writes, for every
proxy, the page ParaView's Help button opens (<group>.<name>.html, which replaces the
generated one when the Help is compiled) and an index.html:
- the Documentation's paragraphs (separated by blank lines in the XML) as paragraphs, a
  paragraph that starts with "Heading:" under that heading, lines that start with "- " as a list;
- the properties in their panel groups, each with its description, default and its
  restrictions in words;
- the picture named by the proxy's <Hints><HelpPicture file="..."/></Hints>, copied beside
  the page (no link leaves the Help).
"""
import html
import os
import re
import shutil
import sys
import xml.etree.ElementTree as ET

GROUP_TITLES = {"sources": "Readers", "filters": "Filters", "writers": "Writers"}
DATA_TYPES = {"vtkImageData": "an image (vtkImageData)", "vtkPolyData": "a mesh (vtkPolyData)",
              "vtkTable": "a table", "vtkMultiBlockDataSet": "a multiblock dataset",
              "vtkDataSet": "any dataset", "vtkUnstructuredGrid": "an unstructured grid",
              "vtkSelection": "a selection"}
ATTRIBUTES = {"point": "a point array", "cell": "a cell array", "field": "a field array",
              "any": "a point, cell or field array", "any-except-field": "a point or cell array",
              None: "a point or cell array"}


def esc(text):
    return html.escape(text, quote=True)


def label_of(prop):
    if prop.get("label"):
        return prop.get("label")
    return re.sub(r"(?<=[a-z0-9])(?=[A-Z])", " ", prop.get("name"))


def paragraphs(doc):
    """The Documentation text as (heading, paragraph or list) blocks."""
    text = (doc.text or "") if doc is not None else ""
    blocks = []
    for chunk in re.split(r"\n\s*\n", text.strip()):
        lines = [l.strip() for l in chunk.strip().splitlines() if l.strip()]
        if not lines:
            continue
        heading = None
        m = re.match(r"^([A-Z][A-Za-z ,/()-]{0,50}):\s*(.*)$", lines[0])
        if m:
            heading, rest = m.group(1), m.group(2)
            lines[0] = rest[:1].upper() + rest[1:]
            lines = [l for l in lines if l]
        items, para = [], []
        for line in lines:
            if line.startswith("- "):
                items.append(line[2:])
            elif items:
                items[-1] += " " + line
            else:
                para.append(line)
        blocks.append((heading, " ".join(para), items))
    return blocks


def render_blocks(blocks):
    out = []
    for heading, para, items in blocks:
        if heading:
            out.append("<h3>%s</h3>" % esc(heading))
        if para:
            out.append("<p>%s</p>" % esc(para))
        if items:
            out.append("<ul>%s</ul>" % "".join("<li>%s</li>" % esc(i) for i in items))
    return "\n".join(out)


def number(text):
    try:
        v = float(text)
        return ("%d" % v) if v == int(v) and abs(v) < 1e15 else ("%g" % v)
    except ValueError:
        return text


def restrictions(prop):
    """The property's domains in words, as a list of sentences."""
    out = []
    for d in prop:
        tag = d.tag
        if tag == "DataTypeDomain":
            kinds = [DATA_TYPES.get(t.get("value"), t.get("value")) for t in d.findall("DataType")]
            out.append("Accepts %s." % " or ".join(kinds))
        elif tag == "InputArrayDomain":
            what = ATTRIBUTES.get(d.get("attribute_type"), "an array")
            n = d.get("number_of_components")
            comps = "" if not n else (" with one component" if n == "1" else " with %s components" % n)
            needed = "Needs" if d.get("optional") != "1" else "Uses, when present,"
            out.append("%s %s%s." % (needed, what, comps))
        elif tag == "ArrayListDomain":
            what = ATTRIBUTES.get(d.get("attribute_type"), "a point or cell array")
            if d.get("attribute_type") == "Scalars":
                what = "a point or cell array"
            out.append("One of the input's arrays (%s), chosen from the list." % what[2:])
        elif tag in ("IntRangeDomain", "DoubleRangeDomain"):
            lo, hi = d.get("min"), d.get("max")
            if lo is not None and hi is not None:
                out.append("From %s to %s." % (number(lo), number(hi)))
            elif lo is not None:
                out.append("At least %s." % number(lo))
            elif hi is not None:
                out.append("At most %s." % number(hi))
        elif tag == "BooleanDomain":
            out.append("On or off.")
        elif tag == "EnumerationDomain":
            out.append("One of: %s." % "; ".join(e.get("text") for e in d.findall("Entry")))
        elif tag == "ArrayRangeDomain":
            out.append("Any value; the slider spans the selected array's range.")
        elif tag == "FileListDomain":
            out.append("A file name.")
        elif tag == "ArraySelectionDomain":
            out.append("Any of the listed arrays.")
    return out


def default_of(prop):
    values = prop.get("default_values")
    if values is None or prop.tag == "InputProperty":
        return ""
    enum = prop.find("EnumerationDomain")
    if enum is not None:
        names = {e.get("value"): e.get("text") for e in enum.findall("Entry")}
        return ", ".join(names.get(v, v) for v in values.split())
    if prop.find("BooleanDomain") is not None:
        return "on" if values.strip() == "1" else "off"
    if prop.tag == "StringVectorProperty":
        return values
    return " ".join(number(v) for v in values.split())


def visible_properties(proxy):
    props = [p for p in proxy if p.tag.endswith("Property") and p.tag != "PropertyGroup"]
    return [p for p in props if p.get("panel_visibility") != "never"
            and p.get("information_only") != "1"]


def property_rows(proxy):
    """(group title, [properties]) in the panel's order: inputs, then each group."""
    props = visible_properties(proxy)
    by_name = {p.get("name"): p for p in props}
    sections, placed = [], set()
    inputs = [p for p in props if p.tag == "InputProperty"]
    if inputs:
        sections.append(("Inputs", inputs))
        placed.update(p.get("name") for p in inputs)
    for g in proxy.findall("PropertyGroup"):
        members = [by_name[q.get("name")] for q in g.findall("Property") if q.get("name") in by_name]
        members = [p for p in members if p.get("name") not in placed]
        if members:
            sections.append((g.get("label") or "Properties", members))
            placed.update(p.get("name") for p in members)
    rest = [p for p in props if p.get("name") not in placed]
    if rest:
        sections.append(("Properties", rest))
    return sections


def property_table(proxy):
    out = []
    for title, members in property_rows(proxy):
        out.append("<h3>%s</h3>" % esc(title))
        out.append('<table class="properties" width="100%" border="1" cellpadding="4">')
        out.append("<tr><th>Property</th><th>What it does</th><th>Default</th><th>Allowed</th></tr>")
        for p in members:
            doc = " ".join("".join(p.find("Documentation").itertext()).split()) \
                if p.find("Documentation") is not None else ""
            label = esc(label_of(p))
            if p.get("panel_visibility") == "advanced":
                label += " <small>(advanced)</small>"
            allowed = "<br/>".join(esc(r) for r in restrictions(p))
            out.append("<tr><td><b>%s</b></td><td>%s</td><td>%s</td><td>%s</td></tr>"
                       % (label, esc(doc), esc(default_of(p)), allowed))
        out.append("</table>")
    return "\n".join(out)


STYLE = """<style>
body { font-family: sans-serif; max-width: 60em; }
p, li { line-height: 1.35; }
table.properties th { background: #dde6f0; text-align: left; }
td { vertical-align: top; }
img { max-width: 100%; }
</style>"""


def write_page(path, title, body):
    with open(path, "w", encoding="utf-8") as f:
        f.write("<html><head><meta charset=\"utf-8\"/><title>%s</title>\n"
                "<meta name=\"generator\" content=\"MultiMaterialMeshing HelpPages.py\"/>\n%s"
                "</head><body>\n%s\n</body></html>\n" % (esc(title), STYLE, body))


def proxy_page(group, proxy, pictures, out_dir):
    doc = proxy.find("Documentation")
    label = proxy.get("label") or proxy.get("name")
    body = ["<h2>%s</h2>" % esc(label)]
    if doc is not None and doc.get("long_help"):
        body.append("<p><i>%s</i></p>" % esc(doc.get("long_help")))
    hint = proxy.find("Hints/HelpPicture")
    if hint is not None:
        name = hint.get("file")
        shutil.copy(os.path.join(pictures, name), os.path.join(out_dir, name))
        body.append('<p><img src="%s" alt="%s"/><br/><small>%s</small></p>'
                    % (esc(name), esc(hint.get("caption", "")), esc(hint.get("caption", ""))))
    body.append(render_blocks(paragraphs(doc)))
    body.append("<h2>Properties</h2>")
    body.append(property_table(proxy))
    write_page(os.path.join(out_dir, "%s.%s.html" % (group, proxy.get("name"))), label,
               "\n".join(body))
    return label, doc.get("short_help", "") if doc is not None else ""


INDEX_TEXT = """<p>Multi-Material Meshing turns a labelled image (a brain atlas, organ labels) into one
triangle mesh in which every structure's surface is closed, 2-manifold and outward, and every
interface between two structures is one set of shared triangles. The mesh can be smoothed,
converted to a 2-simplex mesh and deformed toward an image, checked, and written for TetGen.</p>
<h3>Typical pipeline</h3>
<ol>
<li>NIfTI World Reader: the label map (with its Label Names File) and the template image.</li>
<li>Multi-Material Dual Contouring: the surfaces of the chosen labels.</li>
<li>Multi-Material Surface Smoothing: smooth surfaces that keep volumes and never cross.</li>
<li>Triangles To Simplex Mesh, then Multi-Material Simplex Deformation with the template as Image;
play the time toolbar to watch it converge; Simplex Mesh To Triangles for a triangle mesh again.</li>
<li>Material Mesh Check: one row per structure (closed, manifold, oriented, crossings, volume).</li>
<li>TetGen PLC Writer, tetgen -pq1.4AY, TetGen Mesh Reader: a tetrahedral mesh per structure.</li>
</ol>
<p>Every mesh carries the cell array BoundaryLabels (2 components: the two labels a triangle
separates) or, for a simplex mesh, the point array BoundaryLabels.</p>"""


def main():
    out_dir, pictures, xmls = sys.argv[1], sys.argv[2], sys.argv[3:]
    os.makedirs(out_dir, exist_ok=True)
    index = {}
    for path in xmls:
        root = ET.parse(path).getroot()
        for g in root.iter("ProxyGroup"):
            for proxy in g:
                if proxy.tag.endswith("Proxy"):
                    label, brief = proxy_page(g.get("name"), proxy, pictures, out_dir)
                    index.setdefault(g.get("name"), []).append((label, g.get("name"), proxy, brief))
    body = ["<h2>Multi-Material Meshing</h2>", INDEX_TEXT]
    for group in ("sources", "filters", "writers"):
        body.append("<h3>%s</h3><ul>" % GROUP_TITLES[group])
        for label, g, proxy, brief in sorted(index.get(group, []), key=lambda t: t[0]):
            body.append('<li><a href="%s.%s.html">%s</a>: %s</li>'
                        % (g, proxy.get("name"), esc(label), esc(brief)))
        body.append("</ul>")
    write_page(os.path.join(out_dir, "index.html"), "Multi-Material Meshing", "\n".join(body))


if __name__ == "__main__":
    main()
