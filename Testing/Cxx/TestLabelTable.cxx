// SPDX-License-Identifier: BSD-3-Clause
// Label description files: every format on hand-written text and on the bundled CIT168
// samples (the same 32 names and colours in four formats), then bad files, each of which must
// give an error naming its line.
#include "mmLabelTable.h"
#include "mmTestMacros.h"

#include <cmath>
#include <string>
#include <vector>

namespace
{
using mm::LabelEntry;
using mm::LabelTableFormat;

std::vector<LabelEntry> Parse(const std::string& text, LabelTableFormat expected)
{
  std::vector<LabelEntry> out;
  LabelTableFormat f;
  const std::string e = mm::ParseLabelTable(text, out, &f);
  EXPECT(e.empty(), "unexpected error: %s", e.c_str());
  EXPECT(f == expected, "format %s, expected %s", mm::LabelTableFormatName(f),
    mm::LabelTableFormatName(expected));
  return out;
}

bool Color(const LabelEntry& e, double r, double g, double b)
{
  return e.HasColor && std::fabs(e.Color[0] - r) < 1e-12 && std::fabs(e.Color[1] - g) < 1e-12 &&
    std::fabs(e.Color[2] - b) < 1e-12;
}

void TestFormats()
{
  // TSV with a header and colours, CRLF line ends, a comment and rows out of order.
  auto t = Parse("# atlas\r\nvalue\tname\tr\tg\tb\r\n31\tL Subthalamic Nucleus\t255\t0\t0\r\n"
                 "11\tL Globus Pallidus Interna\t0\t128\t255\r\n",
    LabelTableFormat::TSV);
  EXPECT(t.size() == 2 && t[0].Value == 11 && t[1].Value == 31, "TSV order");
  EXPECT(t.size() == 2 && t[1].Name == "L Subthalamic Nucleus" && Color(t[1], 1, 0, 0) &&
      Color(t[0], 0, 128 / 255.0, 1),
    "TSV names and colours");
  // Header in another column order, with an ignored column; no colour columns.
  t = Parse("name\tvoxels\tindex\nthalamus\t1200\t7\n", LabelTableFormat::TSV);
  EXPECT(t.size() == 1 && t[0].Value == 7 && t[0].Name == "thalamus" && !t[0].HasColor,
    "TSV column order");
  // No header, colours in 0..1.
  t = Parse("1\tGPe\t0.5\t0.25\t1\n2\tGPi\t0\t0\t0\n", LabelTableFormat::TSV);
  EXPECT(t.size() == 2 && Color(t[0], 0.5, 0.25, 1), "TSV 0..1 colours");
  // The CIT168 layout: value, name, voxel count (no colours).
  t = Parse("value\tname\tvoxels\n31\tL Subthalamic Nucleus\t242\n", LabelTableFormat::TSV);
  EXPECT(t.size() == 1 && !t[0].HasColor && t[0].Name == "L Subthalamic Nucleus", "TSV counts");

  auto s = Parse("# ITK-SNAP Label Description File\n"
                 "    0     0    0    0        0  0  0    \"Clear Label\"\n"
                 "   31   255    0    0        1  1  1    \"L Subthalamic Nucleus\"\n",
    LabelTableFormat::ITKSnap);
  EXPECT(s.size() == 2 && s[1].Value == 31 && s[1].Name == "L Subthalamic Nucleus" &&
      Color(s[1], 1, 0, 0),
    "ITK-SNAP");

  auto c = Parse("# Color table file x.ctbl\n# 2 values\n0 Background 0 0 0 0\n"
                 "31 L_Subthalamic_Nucleus 255 0 0 255\n",
    LabelTableFormat::ColorTable);
  EXPECT(c.size() == 2 && c[1].Name == "L_Subthalamic_Nucleus" && Color(c[1], 1, 0, 0),
    "Slicer colour table");
  auto fs = Parse("#$Id: FreeSurferColorLUT.txt\n\n#No. Label Name: R G B A\n"
                  "0   Unknown                           0   0   0   0\n"
                  "10  Left-Thalamus                     0   118 14  0\n",
    LabelTableFormat::ColorTable);
  EXPECT(fs.size() == 2 && fs[1].Value == 10 && fs[1].Name == "Left-Thalamus" &&
      Color(fs[1], 0, 118 / 255.0, 14 / 255.0),
    "FreeSurfer LUT");
  // Names only in the whitespace layout.
  auto n = Parse("5 accumbens\n", LabelTableFormat::ColorTable);
  EXPECT(n.size() == 1 && !n[0].HasColor, "names only");
}

void TestBundled(const std::string& dir)
{
  // The four bundled CIT168 files describe the same labels and colours.
  std::vector<LabelEntry> ref;
  std::string e = mm::ReadLabelTable(dir + "/cit168_labels_colors.tsv", ref);
  EXPECT(e.empty() && ref.size() == 32, "TSV sample: %s, %zu entries", e.c_str(), ref.size());
  for (const char* file :
    { "cit168_labels_itksnap.txt", "cit168_labels.ctbl", "cit168_FreeSurferColorLUT.txt" })
  {
    std::vector<LabelEntry> got;
    e = mm::ReadLabelTable(dir + "/" + file, got);
    EXPECT(e.empty() && got.size() == 33, "%s: %s, %zu entries", file, e.c_str(), got.size());
    if (got.size() != 33 || ref.size() != 32)
      continue;
    EXPECT(got[0].Value == 0, "%s: background first", file);
    for (size_t i = 0; i < 32; ++i)
    {
      const LabelEntry &a = ref[i], &b = got[i + 1];
      std::string name = a.Name;
      if (b.Name != name)
      {
        for (char& ch : name)
          if (ch == ' ')
            ch = b.Name.find('_') != std::string::npos ? '_' : '-';
      }
      EXPECT(a.Value == b.Value && name == b.Name && Color(b, a.Color[0], a.Color[1], a.Color[2]),
        "%s: entry %zu differs (%lld %s)", file, i, (long long)b.Value, b.Name.c_str());
    }
  }
  std::vector<LabelEntry> names;
  e = mm::ReadLabelTable(dir + "/cit168_labels.tsv", names);
  EXPECT(e.empty() && names.size() == 32 && names[30].Name == "L Subthalamic Nucleus",
    "cit168_labels.tsv: %s", e.c_str());
}

void ExpectError(const std::string& text, const std::string& part)
{
  std::vector<LabelEntry> out;
  const std::string e = mm::ParseLabelTable(text, out);
  EXPECT(
    e.find(part) != std::string::npos, "error '%s' should contain '%s'", e.c_str(), part.c_str());
}

void TestErrors()
{
  ExpectError("", "no label lines");
  ExpectError("# only\n\n", "no label lines");
  ExpectError("value\tname\n1\tA\n1\tB\n", "line 3: label value 1 is already given on line 2");
  ExpectError("value\tname\nx\tA\n", "line 2: label value 'x' is not an integer");
  ExpectError("value\tname\tr\tg\tb\n1\tA\t300\t0\t0\n", "line 2: colour component '300'");
  ExpectError("value\tname\tr\tg\tb\n1\tA\t0\t0\n", "line 2: expected at least 5");
  ExpectError("foo\tbar\n1\tA\n", "line 1: the header names no value column");
  ExpectError("value\tname\n1\t\n", "line 2: label 1 has an empty name");
  ExpectError("1 A 2 3\n", "line 1: expected 'value name r g b [a]'");
  ExpectError("# c\n1 A 0 0 0 0\n2.5 B 0 0 0 0\n", "line 3: label value '2.5'");
  ExpectError("1 A x 0 0 0\n", "line 1: colour component 'x'");
  ExpectError("   1 255 0 0 1 1 1 \"A\"\n   2 0 0 0 1 1 \"B\"\n", "line 2: expected 7 numbers");
  ExpectError("   1 255 0 0 1 1 1 \"A\n", "line 1: expected IDX R G B A VIS MSH");
  std::vector<LabelEntry> out;
  const std::string e = mm::ReadLabelTable("/nonexistent/labels.tsv", out);
  EXPECT(e.find("cannot open label names file '/nonexistent/labels.tsv'") != std::string::npos,
    "missing file: %s", e.c_str());
}
}

int main(int argc, char* argv[])
{
  TestFormats();
  TestErrors();
  if (argc > 1)
    TestBundled(argv[1]);
  if (mmtest::Failures())
  {
    std::printf("%d failure(s)\n", mmtest::Failures());
    return 1;
  }
  std::printf("label tables: all formats and errors as expected\n");
  return 0;
}
