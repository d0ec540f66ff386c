// SPDX-License-Identifier: BSD-3-Clause
// Label names and colours in VTK field data: the label table read from a file or passed on,
// the per-triangle LabelRGB colours and the label inventory ParaView's panels read.
#include "mmvtkLabelTable.h"

namespace mmvtk
{
std::array<double, 3> DefaultLabelColor(size_t i)
{
  const double h = std::fmod(0.1 + 0.618033988749895 * static_cast<double>(i), 1.0) * 6.0;
  const double s = 0.6, v = 0.95;
  const int sector = static_cast<int>(h) % 6;
  const double f = h - std::floor(h);
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  switch (sector)
  {
    case 0:
      return { v, t, p };
    case 1:
      return { q, v, p };
    case 2:
      return { p, v, t };
    case 3:
      return { p, q, v };
    case 4:
      return { t, p, v };
    default:
      return { v, p, q };
  }
}

void SetLabelTable(const std::vector<mm::LabelEntry>& entries, vtkFieldData* fd)
{
  vtkNew<vtkTypeInt64Array> values;
  values->SetName("LabelValues");
  vtkNew<vtkStringArray> names;
  names->SetName("LabelNames");
  vtkNew<vtkDoubleArray> colors;
  colors->SetName("LabelColors");
  colors->SetNumberOfComponents(3);
  for (size_t i = 0; i < entries.size(); ++i)
  {
    values->InsertNextValue(entries[i].Value);
    names->InsertNextValue(entries[i].Name);
    const auto c = DefaultLabelColor(i);
    colors->InsertNextTuple(entries[i].HasColor ? entries[i].Color : c.data());
  }
  fd->AddArray(values);
  fd->AddArray(names);
  fd->AddArray(colors);
}

std::string AttachLabelTable(const std::string& file, vtkFieldData* fd)
{
  std::vector<mm::LabelEntry> entries;
  const std::string e = mm::ReadLabelTable(file, entries);
  if (e.empty())
  {
    SetLabelTable(entries, fd);
  }
  return e;
}

void PassLabelTable(vtkFieldData* from, vtkFieldData* to)
{
  if (!from || !to)
  {
    return;
  }
  for (const char* name : { "LabelValues", "LabelNames", "LabelColors" })
  {
    if (vtkAbstractArray* a = from->GetAbstractArray(name))
    {
      to->AddArray(a);
    }
  }
}

std::map<int64_t, std::array<double, 3>> LabelColors(vtkDataObject* obj)
{
  std::map<int64_t, std::array<double, 3>> out;
  vtkFieldData* fd = obj ? obj->GetFieldData() : nullptr;
  vtkDataArray* values = fd ? fd->GetArray("LabelValues") : nullptr;
  vtkDataArray* colors = fd ? fd->GetArray("LabelColors") : nullptr;
  if (values && colors && colors->GetNumberOfComponents() == 3 &&
    colors->GetNumberOfTuples() == values->GetNumberOfTuples())
  {
    for (vtkIdType i = 0; i < values->GetNumberOfTuples(); ++i)
    {
      std::array<double, 3> c;
      colors->GetTuple(i, c.data());
      out[static_cast<int64_t>(values->GetComponent(i, 0))] = c;
    }
  }
  return out;
}

void AddLabelRGB(vtkPolyData* mesh)
{
  vtkDataArray* pairs = mesh->GetCellData()->GetArray("BoundaryLabels");
  if (!pairs || pairs->GetNumberOfComponents() != 2)
  {
    return;
  }
  const std::map<int64_t, std::array<double, 3>> colors = LabelColors(mesh);
  auto colourOf = [&colors](int64_t label, unsigned char bytes[3])
  {
    const auto it = colors.find(label);
    const std::array<double, 3> c = it != colors.end()
      ? it->second
      : DefaultLabelColor(static_cast<size_t>(label < 0 ? -label : label));
    for (int k = 0; k < 3; ++k)
    {
      bytes[k] = static_cast<unsigned char>(std::lround(255 * std::max(0.0, std::min(1.0, c[k]))));
    }
  };
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetName("LabelRGB");
  rgb->SetNumberOfComponents(3);
  AllocateTuples(rgb.Get(), pairs->GetNumberOfTuples());
  switch (pairs->GetDataType())
  {
    vtkTemplateMacro(detail::FillLabelRGB(static_cast<const VTK_TT*>(pairs->GetVoidPointer(0)),
      pairs->GetNumberOfTuples(), colourOf, rgb->GetPointer(0)));
  }
  mesh->GetCellData()->SetScalars(rgb);
  GlobalIdsLast(mesh);
}
void LabelMaps(const std::vector<mm::LabelEntry>& entries, std::map<int64_t, std::string>& names,
  std::map<int64_t, std::array<double, 3>>& colors)
{
  for (size_t i = 0; i < entries.size(); ++i)
  {
    names[entries[i].Value] = entries[i].Name;
    const auto c = DefaultLabelColor(i);
    colors[entries[i].Value] = entries[i].HasColor
      ? std::array<double, 3>{ entries[i].Color[0], entries[i].Color[1], entries[i].Color[2] }
      : c;
  }
}
std::string LabelInventory(const std::map<int64_t, int64_t>& counts,
  const std::map<int64_t, std::string>& names,
  const std::map<int64_t, std::array<double, 3>>& colors, const char* counted)
{
  std::ostringstream out;
  if (counted)
  {
    out << "#" << counted << "\n";
  }
  size_t index = 0;
  for (const auto& kv : counts)
  {
    const auto n = names.find(kv.first);
    const auto c = colors.find(kv.first);
    const std::array<double, 3> rgb = c != colors.end() ? c->second : DefaultLabelColor(index);
    ++index;
    out << kv.first << "\t" << kv.second << "\t"
        << (n != names.end() ? n->second : "Label " + std::to_string(kv.first)) << "\t" << rgb[0]
        << " " << rgb[1] << " " << rgb[2] << "\n";
  }
  return out.str();
}
}
