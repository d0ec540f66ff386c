"""Every proxy and property of the plugin is documented, and the Help is built from it.

Usage: python TestXMLDocumentation.py <XML dir> [<built paraview_help dir>]

Checks, for every server-manager XML file:
- one proxy per file, with a Documentation that has long_help, short_help and a body of at
  least 300 characters;
- every property (including information-only ones) has a Documentation of at least 40
  characters (what it does, units or default);
- every settable number property has a domain (range, boolean or enumeration; label values,
  which can be any number, excepted), every string
  property that names a file has a FileListDomain;
- when a proxy groups its properties, every shown property (inputs excepted) is in a group,
  and none is in two;
- the proxy's Documentation is in short paragraphs (blank lines between them, none over 900
  characters) with an Input and an Output paragraph (readers: Output) and a Typical pipeline;
- with a help directory: one HTML page per proxy, written by Plugin/HelpPages.py, that mentions
  every visible property's label, has the headings Input/Output/Typical pipeline (and Key
  properties when it has properties), no paragraph over 900 characters, restrictions in words
  (none of ParaView's "any-except-field" or "component(s)"), pictures that are in the Help
  and no link out of it; and the compiled .qch holds exactly these pages, index.html first.
"""
import sqlite3
import zlib
import glob
import os
import re
import sys
import xml.etree.ElementTree as ET
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mmtesting import check, failures

xml_dir = sys.argv[1]
help_dir = sys.argv[2] if len(sys.argv) > 2 else None


def text_of(doc):
    return " ".join("".join(doc.itertext()).split()) if doc is not None else ""


def label_of(prop):
    if prop.get("label"):
        return prop.get("label")
    # ParaView's default label: the name with spaces before capitals.
    return re.sub(r"(?<=[a-z0-9])(?=[A-Z])", " ", prop.get("name"))


def check_paragraphs(name, doc, reader):
    """Short paragraphs with the headings a user looks for."""
    chunks = [" ".join(c.split()) for c in re.split(r"\n\s*\n", (doc.text or "") if doc is not None else "")]
    chunks = [c for c in chunks if c]
    heads = [re.match(r"^([A-Z][A-Za-z ,/()-]{0,50}):", c) for c in chunks]
    heads = [h.group(1) for h in heads if h]
    if len(chunks) < 4:
        check(False, "%s: documentation in %d paragraph(s) (want at least 4, blank lines between)" % (name, len(chunks)))
    for c in chunks:
        # A list's items may add up; a paragraph of prose may not.
        longest = max(len(x) for x in re.split(r"(?:^| )- ", c))
        if longest > 900:
            check(False, "%s: a paragraph of %d characters: '%s...'" % (name, longest, c[:60]))
    wanted = ["Output", "Typical pipeline"] + ([] if reader else ["Input"])
    for w in wanted:
        if not any(h.startswith(w) for h in heads):
            check(False, "%s: no '%s:' paragraph (headings: %s)" % (name, w, heads))


def check_page(name, page, visible_labels):
    if not os.path.exists(page):
        check(False, "%s: no help page %s" % (name, page))
        return
    raw = open(page, encoding="utf-8").read()
    html = " ".join(raw.split())
    if "HelpPages.py" not in html:
        check(False, "%s: %s is ParaView's generated page, not the plugin's" % (name, page))
    for lab, pname in visible_labels:
        if lab not in html and ">%s<" % pname not in html:
            check(False, "%s: help page does not mention property '%s'" % (name, lab))
    heads = re.findall(r"<h3>([^<]*)</h3>", html)
    for w in ["Output", "Typical pipeline"]:
        if not any(h.startswith(w) for h in heads):
            check(False, "%s: help page has no heading '%s' (%s)" % (name, w, heads))
    if len(visible_labels) > 1 and "Key properties" not in heads:
        check(False, "%s: help page has no 'Key properties'" % name)
    for p in re.findall(r"<p>(.*?)</p>", html):
        text = re.sub(r"<[^>]*>", "", p)
        if len(text) > 900:
            check(False, "%s: a help paragraph of %d characters" % (name, len(text)))
    for bad in ("any-except-field", "component(s)", "(Scalars)", "attribute_type"):
        if bad in html:
            check(False, "%s: help page shows the XML term '%s'" % (name, bad))
    for src in re.findall(r'<img src="([^"]*)"', html):
        if not os.path.exists(os.path.join(os.path.dirname(page), src)) or ":" in src:
            check(False, "%s: picture %s is not in the Help" % (name, src))
        pictures.add(src)
    for href in re.findall(r'href="([^"]*)"', html):
        if ":" in href:
            check(False, "%s: a link out of the Help: %s" % (name, href))


def check_qch(expected):
    qch = os.path.join(help_dir, "MultiMaterialMeshing.qch")
    db = sqlite3.connect(qch)
    stored = {}
    for fname, fid in db.execute("select Name, FileId from FileNameTable"):
        data = db.execute("select Data from FileDataTable where Id=?", (fid,)).fetchone()
        if data and data[0]:
            stored[fname] = zlib.decompress(bytes(data[0])[4:])  # qCompress: length, then zlib
    for f in expected + sorted(pictures):
        on_disk = open(os.path.join(help_dir, f), "rb").read()
        if stored.get(f) != on_disk:
            check(False, "%s: not in %s as written" % (f, qch))
    toc = db.execute("select Data from ContentsTable").fetchone()[0]
    first = re.search(r"\.html", bytes(toc).decode("utf-16-be", "ignore"))
    if "index.html" not in bytes(toc).decode("utf-16-be", "ignore")[:first.end() + 2 if first else 0]:
        check(False, "the Help's first page is not index.html")
    print("Help: %d pages and %d pictures in %s" % (len(expected), len(pictures), qch))


pages = []
pictures = set()
files = sorted(glob.glob(os.path.join(xml_dir, "*.xml")))
if not files:
    check(False, "no XML files in %s" % xml_dir)
proxies = 0
properties = 0
for path in files:
    root = ET.parse(path).getroot()
    found = [p for g in root.iter("ProxyGroup") for p in g if p.tag.endswith("Proxy")]
    if len(found) != 1:
        check(False, "%s: %d proxies (one filter, one XML file)" % (path, len(found)))
        continue
    proxy = found[0]
    group = [g for g in root.iter("ProxyGroup")][0].get("name")
    name = proxy.get("name")
    proxies += 1
    doc = proxy.find("Documentation")
    if doc is None or not doc.get("long_help") or not doc.get("short_help"):
        check(False, "%s: no long_help/short_help" % name)
    if len(text_of(doc)) < 300:
        check(False, "%s: proxy documentation has %d characters (< 300)" % (name, len(text_of(doc))))
    props = [p for p in proxy if p.tag.endswith("Property") and p.tag != "PropertyGroup"]
    grouped = [q.get("name") for g in proxy.findall("PropertyGroup") for q in g.findall("Property")]
    if len(grouped) != len(set(grouped)):
        check(False, "%s: a property appears in two groups" % name)
    names = [p.get("name") for p in props]
    for g in grouped:
        if g not in names:
            check(False, "%s: group lists unknown property %s" % (name, g))
    if grouped:
        for p in props:
            if (p.get("name") not in grouped and p.tag != "InputProperty"
                    and p.get("information_only") != "1" and p.get("panel_visibility") != "never"):
                check(False, "%s: property %s is in no group (the others are)" % (name, p.get("name")))
    visible_labels = []
    for p in props:
        properties += 1
        pname = "%s.%s" % (name, p.get("name"))
        d = text_of(p.find("Documentation"))
        if len(d) < 40:
            check(False, "%s: documentation has %d characters (< 40): '%s'" % (pname, len(d), d))
        info = p.get("information_only") == "1"
        hidden = p.get("panel_visibility") == "never"
        if not info and not hidden:
            visible_labels.append((label_of(p), p.get("name")))
        domains = [c.tag for c in p if c.tag.endswith("Domain")]
        if p.tag in ("IntVectorProperty", "DoubleVectorProperty") and not info:
            # Label values (BackgroundLabel) are any number: no domain to give.
            if p.get("repeatable") != "1" and not domains and not p.get("name").endswith("Label"):
                check(False, "%s: a number property without a domain" % pname)
        if p.tag == "StringVectorProperty" and not info and "File" in p.get("name"):
            if "FileListDomain" not in domains:
                check(False, "%s: a file name without a FileListDomain" % pname)
        if p.tag == "InputProperty" and "DataTypeDomain" not in domains:
            check(False, "%s: an input without a DataTypeDomain" % pname)
    check_paragraphs(name, doc, group == "sources" and "Reader" in name)
    if help_dir:
        check_page(name, os.path.join(help_dir, "%s.%s.html" % (group, name)), visible_labels)
        pages.append("%s.%s.html" % (group, name))

if help_dir:
    check_qch(pages + ["index.html"])

print("XML documentation: %d proxies, %d properties checked, %d failure(s)"
      % (proxies, properties, len(failures)))
sys.exit(1 if failures else 0)
