// SPDX-License-Identifier: BSD-3-Clause
#include "mmLabelTable.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

namespace mm
{
namespace
{
std::string Trim(const std::string& s)
{
  size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b])))
    ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1])))
    --e;
  return s.substr(b, e - b);
}

std::string Lower(std::string s)
{
  for (char& c : s)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool ToInteger(const std::string& s, int64_t& v)
{
  const std::string t = Trim(s);
  if (t.empty())
    return false;
  char* end = nullptr;
  errno = 0;
  const long long x = std::strtoll(t.c_str(), &end, 10);
  if (errno || *end)
    return false;
  v = x;
  return true;
}

bool ToNumber(const std::string& s, double& v)
{
  const std::string t = Trim(s);
  if (t.empty())
    return false;
  char* end = nullptr;
  v = std::strtod(t.c_str(), &end);
  return !*end && std::isfinite(v);
}

std::vector<std::string> Split(const std::string& line, char sep)
{
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(line);
  while (std::getline(in, cur, sep))
    out.push_back(Trim(cur));
  if (!line.empty() && line.back() == sep)
    out.emplace_back();
  return out;
}

std::vector<std::string> Words(const std::string& line)
{
  std::vector<std::string> out;
  std::istringstream in(line);
  std::string w;
  while (in >> w)
    out.push_back(w);
  return out;
}

std::string At(size_t line)
{
  return "line " + std::to_string(line) + ": ";
}

// Colour components 0..255 (or 0..1 when allowed); false with a message otherwise.
bool ReadColor(
  const std::vector<std::string>& f, size_t r, size_t g, size_t b, double c[3], std::string& error)
{
  const size_t idx[3] = { r, g, b };
  for (int k = 0; k < 3; ++k)
  {
    if (!ToNumber(f[idx[k]], c[k]) || c[k] < 0 || c[k] > 255)
    {
      error = "colour component '" + f[idx[k]] + "' is not a number in 0..255";
      return false;
    }
  }
  return true;
}
}

const char* LabelTableFormatName(LabelTableFormat f)
{
  switch (f)
  {
    case LabelTableFormat::TSV:
      return "TSV";
    case LabelTableFormat::ITKSnap:
      return "ITK-SNAP label description";
    case LabelTableFormat::ColorTable:
      return "3D Slicer colour table / FreeSurfer LUT";
  }
  return "";
}

namespace
{
// ParseLabelTable's steps (see it for the order).
using Lines = std::vector<std::pair<size_t, std::string>>; // (line number, text)

// The lines that are neither empty nor # comments, with their numbers (a UTF-8 byte order mark
// and CR line ends dropped).
Lines LabelLines(const std::string& text)
{
  Lines lines;
  std::istringstream in(text);
  std::string line;
  size_t n = 0;
  while (std::getline(in, line))
  {
    ++n;
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    if (n == 1 && line.size() >= 3 && line.compare(0, 3, "\xEF\xBB\xBF") == 0)
      line.erase(0, 3); // UTF-8 byte order mark
    const std::string t = Trim(line);
    if (t.empty() || t[0] == '#')
      continue;
    lines.emplace_back(n, line);
  }
  return lines;
}

// A double quote anywhere: ITK-SNAP; else a tab anywhere: TSV; else a colour table.
LabelTableFormat DetectFormat(const Lines& lines)
{
  LabelTableFormat format = LabelTableFormat::ColorTable;
  for (const auto& l : lines)
  {
    if (l.second.find('"') != std::string::npos)
      return LabelTableFormat::ITKSnap;
    if (l.second.find('\t') != std::string::npos)
      format = LabelTableFormat::TSV;
  }
  return format;
}

// The entries as read: each value once, each with a name; whether the colours look like 0..1
// fractions (fractional, none above 1) or 0..255.
struct Entries
{
  std::vector<LabelEntry>& Out;
  std::map<int64_t, size_t> Seen; // value -> line
  bool Fractional = false, Above1 = false;

  std::string Add(size_t line, const LabelEntry& e)
  {
    const auto it = this->Seen.find(e.Value);
    if (it != this->Seen.end())
      return At(line) + "label value " + std::to_string(e.Value) + " is already given on line " +
        std::to_string(it->second);
    if (e.Name.empty())
      return At(line) + "label " + std::to_string(e.Value) + " has an empty name";
    this->Seen[e.Value] = line;
    for (double c : e.Color)
    {
      this->Fractional = this->Fractional || (e.HasColor && c != std::floor(c));
      this->Above1 = this->Above1 || (e.HasColor && c > 1);
    }
    this->Out.push_back(e);
    return std::string();
  }
};

// The TSV's columns: from a header row (its first field not an integer), else value, name and
// r g b when the first row has five fields.
struct TsvColumns
{
  size_t Value = 0, Name = 1, R = 2, G = 3, B = 4;
  bool Color = false, Header = false;
};

std::string TsvHeader(const Lines& lines, TsvColumns& col)
{
  const auto f = Split(lines[0].second, '\t');
  int64_t v;
  if (ToInteger(f[0], v))
  {
    col.Color = f.size() >= 5;
    return std::string();
  }
  col.Header = true;
  bool haveValue = false, haveName = false;
  int rgb = 0;
  auto is = [](const std::string& h, std::initializer_list<const char*> names)
  { return std::any_of(names.begin(), names.end(), [&](const char* n) { return h == n; }); };
  for (size_t c = 0; c < f.size(); ++c)
  {
    const std::string h = Lower(f[c]);
    if (!haveValue &&
      is(h, { "value", "index", "label", "id", "idx", "labelvalue", "label_value" }))
    {
      col.Value = c;
      haveValue = true;
    }
    else if (!haveName && is(h, { "name", "label_name", "labelname", "structure", "description" }))
    {
      col.Name = c;
      haveName = true;
    }
    else if (is(h, { "r", "red", "color_r" }))
      col.R = c, rgb |= 1;
    else if (is(h, { "g", "green", "color_g" }))
      col.G = c, rgb |= 2;
    else if (is(h, { "b", "blue", "color_b" }))
      col.B = c, rgb |= 4;
  }
  if (!haveValue || !haveName)
    return At(lines[0].first) +
      "the header names no value column and name column (expected e.g. "
      "'value<TAB>name<TAB>r<TAB>g<TAB>b')";
  col.Color = rgb == 7;
  return std::string();
}

std::string ParseTSV(const Lines& lines, Entries& entries)
{
  TsvColumns col;
  std::string error = TsvHeader(lines, col);
  if (!error.empty())
    return error;
  const size_t need =
    std::max({ col.Value, col.Name, col.Color ? std::max({ col.R, col.G, col.B }) : 0 }) + 1;
  for (size_t i = col.Header ? 1 : 0; i < lines.size(); ++i)
  {
    const auto f = Split(lines[i].second, '\t');
    if (f.size() < need)
      return At(lines[i].first) + "expected at least " + std::to_string(need) +
        " tab-separated columns, found " + std::to_string(f.size());
    LabelEntry e;
    if (!ToInteger(f[col.Value], e.Value))
      return At(lines[i].first) + "label value '" + f[col.Value] + "' is not an integer";
    e.Name = f[col.Name];
    if (col.Color)
    {
      std::string why;
      if (!ReadColor(f, col.R, col.G, col.B, e.Color, why))
        return At(lines[i].first) + why;
      e.HasColor = true;
    }
    if (!(error = entries.Add(lines[i].first, e)).empty())
      return error;
  }
  return std::string();
}

// IDX R G B A VIS MSH "LABEL", the colours 0..255.
std::string ParseITKSnap(const Lines& lines, Entries& entries)
{
  for (const auto& l : lines)
  {
    const size_t q = l.second.find('"');
    const size_t q2 = q == std::string::npos ? q : l.second.rfind('"');
    if (q == std::string::npos || q2 == q || !Trim(l.second.substr(q2 + 1)).empty())
      return At(l.first) + "expected IDX R G B A VIS MSH \"LABEL\" (the label in double quotes)";
    const auto f = Words(l.second.substr(0, q));
    if (f.size() != 7)
      return At(l.first) +
        "expected 7 numbers (IDX R G B A VIS MSH) before the quoted label, found " +
        std::to_string(f.size());
    LabelEntry e;
    if (!ToInteger(f[0], e.Value))
      return At(l.first) + "label value '" + f[0] + "' is not an integer";
    std::string why;
    if (!ReadColor(f, 1, 2, 3, e.Color, why))
      return At(l.first) + why;
    for (size_t k = 4; k < 7; ++k)
    {
      double x;
      if (!ToNumber(f[k], x))
        return At(l.first) + "'" + f[k] + "' is not a number (A, VIS and MSH are numbers)";
    }
    e.HasColor = true;
    e.Name = l.second.substr(q + 1, q2 - q - 1);
    const std::string error = entries.Add(l.first, e);
    if (!error.empty())
      return error;
  }
  entries.Above1 = true; // always 0..255
  return std::string();
}

// value name [r g b [a]], whitespace-separated (3D Slicer, FreeSurfer), the colours 0..255.
std::string ParseColorTable(const Lines& lines, Entries& entries)
{
  for (const auto& l : lines)
  {
    const auto f = Words(l.second);
    if (f.size() < 2 || f.size() == 3 || f.size() == 4)
      return At(l.first) + "expected 'value name r g b [a]' (whitespace-separated), found " +
        std::to_string(f.size()) + " fields";
    LabelEntry e;
    if (!ToInteger(f[0], e.Value))
      return At(l.first) + "label value '" + f[0] + "' is not an integer";
    e.Name = f[1];
    if (f.size() >= 5)
    {
      std::string why;
      if (!ReadColor(f, 2, 3, 4, e.Color, why))
        return At(l.first) + why;
      e.HasColor = true;
    }
    const std::string error = entries.Add(l.first, e);
    if (!error.empty())
      return error;
  }
  entries.Above1 = true;
  return std::string();
}
}

// The steps: LabelLines, DetectFormat, the format's parser (ParseTSV, ParseITKSnap,
// ParseColorTable), the colours scaled to 0..1 (unless they are fractions already), sorted by
// value.
std::string ParseLabelTable(
  const std::string& text, std::vector<LabelEntry>& out, LabelTableFormat* formatOut)
{
  out.clear();
  const Lines lines = LabelLines(text);
  if (lines.empty())
    return "no label lines (every line is empty or a # comment)";
  const LabelTableFormat format = DetectFormat(lines);
  if (formatOut)
    *formatOut = format;
  Entries entries{ out };
  const std::string error = format == LabelTableFormat::TSV ? ParseTSV(lines, entries)
    : format == LabelTableFormat::ITKSnap                   ? ParseITKSnap(lines, entries)
                                                            : ParseColorTable(lines, entries);
  if (!error.empty())
    return error;
  const double scale = (!entries.Above1 && entries.Fractional) ? 1.0 : 1.0 / 255.0;
  for (auto& e : out)
    for (double& c : e.Color)
      c *= scale;
  std::sort(out.begin(), out.end(),
    [](const LabelEntry& a, const LabelEntry& b) { return a.Value < b.Value; });
  return "";
}

std::string ReadLabelTable(
  const std::string& path, std::vector<LabelEntry>& out, LabelTableFormat* format)
{
  out.clear();
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return "cannot open label names file '" + path + "'";
  std::ostringstream text;
  text << in.rdbuf();
  const std::string e = ParseLabelTable(text.str(), out, format);
  return e.empty() ? e : path + ", " + e;
}
}
