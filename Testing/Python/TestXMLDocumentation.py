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
- with a help directory: one HTML page per proxy that mentions every visible property's label.
"""
import glob
import os
import re
import sys
import xml.etree.ElementTree as ET

xml_dir = sys.argv[1]
help_dir = sys.argv[2] if len(sys.argv) > 2 else None
failures = []


def fail(msg):
    failures.append(msg)
    print("FAIL", msg)


def text_of(doc):
    return " ".join("".join(doc.itertext()).split()) if doc is not None else ""


def label_of(prop):
    if prop.get("label"):
        return prop.get("label")
    # ParaView's default label: the name with spaces before capitals.
    return re.sub(r"(?<=[a-z0-9])(?=[A-Z])", " ", prop.get("name"))


files = sorted(glob.glob(os.path.join(xml_dir, "*.xml")))
if not files:
    fail("no XML files in %s" % xml_dir)
proxies = 0
properties = 0
for path in files:
    root = ET.parse(path).getroot()
    found = [p for g in root.iter("ProxyGroup") for p in g if p.tag.endswith("Proxy")]
    if len(found) != 1:
        fail("%s: %d proxies (one filter, one XML file)" % (path, len(found)))
        continue
    proxy = found[0]
    group = [g for g in root.iter("ProxyGroup")][0].get("name")
    name = proxy.get("name")
    proxies += 1
    doc = proxy.find("Documentation")
    if doc is None or not doc.get("long_help") or not doc.get("short_help"):
        fail("%s: no long_help/short_help" % name)
    if len(text_of(doc)) < 300:
        fail("%s: proxy documentation has %d characters (< 300)" % (name, len(text_of(doc))))
    props = [p for p in proxy if p.tag.endswith("Property") and p.tag != "PropertyGroup"]
    grouped = [q.get("name") for g in proxy.findall("PropertyGroup") for q in g.findall("Property")]
    if len(grouped) != len(set(grouped)):
        fail("%s: a property appears in two groups" % name)
    names = [p.get("name") for p in props]
    for g in grouped:
        if g not in names:
            fail("%s: group lists unknown property %s" % (name, g))
    if grouped:
        for p in props:
            if (p.get("name") not in grouped and p.tag != "InputProperty"
                    and p.get("information_only") != "1" and p.get("panel_visibility") != "never"):
                fail("%s: property %s is in no group (the others are)" % (name, p.get("name")))
    visible_labels = []
    for p in props:
        properties += 1
        pname = "%s.%s" % (name, p.get("name"))
        d = text_of(p.find("Documentation"))
        if len(d) < 40:
            fail("%s: documentation has %d characters (< 40): '%s'" % (pname, len(d), d))
        info = p.get("information_only") == "1"
        hidden = p.get("panel_visibility") == "never"
        if not info and not hidden:
            visible_labels.append((label_of(p), p.get("name")))
        domains = [c.tag for c in p if c.tag.endswith("Domain")]
        if p.tag in ("IntVectorProperty", "DoubleVectorProperty") and not info:
            # Label values (BackgroundLabel) are any number: no domain to give.
            if p.get("repeatable") != "1" and not domains and not p.get("name").endswith("Label"):
                fail("%s: a number property without a domain" % pname)
        if p.tag == "StringVectorProperty" and not info and "File" in p.get("name"):
            if "FileListDomain" not in domains:
                fail("%s: a file name without a FileListDomain" % pname)
        if p.tag == "InputProperty" and "DataTypeDomain" not in domains:
            fail("%s: an input without a DataTypeDomain" % pname)
    if help_dir:
        page = os.path.join(help_dir, "%s.%s.html" % (group, name))
        if not os.path.exists(page):
            fail("%s: no help page %s" % (name, page))
        else:
            html = " ".join(open(page, encoding="utf-8").read().split())
            for lab, pname in visible_labels:
                if lab not in html and ">%s<" % pname not in html:
                    fail("%s: help page does not mention property '%s'" % (name, lab))

print("XML documentation: %d proxies, %d properties checked, %d failure(s)"
      % (proxies, properties, len(failures)))
sys.exit(1 if failures else 0)
