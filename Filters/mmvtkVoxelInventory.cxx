// SPDX-License-Identifier: BSD-3-Clause
// The voxel inventory of a label image (see the header).
#include "mmvtkVoxelInventory.h"

#include "Core/mmLabelTable.h"
#include "mmvtkLabelTable.h"
#include "mmvtkMeshInput.h"

#include <vtkDataArray.h>
#include <vtkDataSetAttributes.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkTypeInt64Array.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

namespace mmvtk
{
namespace
{
// Voxel counts per output label (value -> count), ghost samples skipped; labels outside a
// non-empty selection count as background and are not reported. Iso mode: value >= iso is 1.
template <typename T>
void RawCounts(const T* v, const int dims[3], const int box[6], bool iso, double isoValue,
  std::map<double, int64_t>& raw)
{
  raw.clear();
  T last = T();
  int64_t* slot = nullptr;
  for (int k = box[4]; k <= box[5]; ++k)
  {
    for (int j = box[2]; j <= box[3]; ++j)
    {
      const T* row = v + dims[0] * (j + int64_t(dims[1]) * k);
      for (int i = box[0]; i <= box[1]; ++i)
      {
        // Runs of one label (most of a label map): 16 samples per test, vectorised.
        if (!iso && slot)
        {
          while (i + 16 <= box[1] + 1)
          {
            bool same = true;
            for (int u = 0; u < 16; ++u)
            {
              same &= row[i + u] == last;
            }
            if (!same)
            {
              break;
            }
            *slot += 16;
            i += 16;
          }
          if (i > box[1])
          {
            break;
          }
        }
        if (iso)
        {
          raw[static_cast<double>(row[i]) >= isoValue ? 1.0 : 0.0]++;
          continue;
        }
        if (!slot || row[i] != last)
        {
          last = row[i];
          slot = &raw[static_cast<double>(row[i])];
        }
        ++*slot;
      }
    }
  }
}

// The same over a whole array, samples marked as ghosts left out.
template <typename T>
void RawCounts(const T* v, vtkIdType n, const unsigned char* ghosts, std::map<double, int64_t>& raw)
{
  raw.clear();
  for (vtkIdType b = 0; b < n;)
  {
    if (ghosts && (ghosts[b] & (vtkDataSetAttributes::DUPLICATEPOINT)))
    {
      ++b;
      continue;
    }
    vtkIdType e = b + 1; // a run of one value
    while (e < n && v[e] == v[b] && !(ghosts && (ghosts[e] & vtkDataSetAttributes::DUPLICATEPOINT)))
    {
      ++e;
    }
    raw[static_cast<double>(v[b])] += e - b;
    b = e;
  }
}
}

void RawVoxelCounts(vtkDataArray* array, const int dims[3], const int box[6], bool iso,
  double isoValue, std::map<double, int64_t>& raw)
{
  switch (array->GetDataType())
  {
    vtkTemplateMacro(RawCounts(
      static_cast<const VTK_TT*>(array->GetVoidPointer(0)), dims, box, iso, isoValue, raw));
  }
}

void RawVoxelCounts(
  vtkDataArray* array, const unsigned char* ghosts, std::map<double, int64_t>& raw)
{
  switch (array->GetDataType())
  {
    vtkTemplateMacro(RawCounts(static_cast<const VTK_TT*>(array->GetVoidPointer(0)),
      array->GetNumberOfTuples(), ghosts, raw));
  }
}

std::map<double, int64_t> ContouredCounts(
  const std::map<double, int64_t>& raw, bool iso, double bg, const std::vector<double>& selected)
{
  std::map<double, int64_t> counts;
  for (const auto& kv : raw)
  {
    const double value = kv.first;
    if ((iso && value == 0.0) || (!iso && value == bg))
    {
      continue;
    }
    if (!iso && !selected.empty() && !std::binary_search(selected.begin(), selected.end(), value))
    {
      continue;
    }
    counts[value] += kv.second;
  }
  return counts;
}

void SetVoxelCountArrays(vtkFieldData* fd, const std::map<double, int64_t>& counts)
{
  vtkNew<vtkDoubleArray> values;
  values->SetName("LabelVoxelValues");
  vtkNew<vtkTypeInt64Array> numbers;
  numbers->SetName("LabelVoxelCounts");
  for (const auto& kv : counts)
  {
    values->InsertNextValue(kv.first);
    numbers->InsertNextValue(kv.second);
  }
  fd->RemoveArray("LabelVoxelValues");
  fd->RemoveArray("LabelVoxelCounts");
  fd->AddArray(values);
  fd->AddArray(numbers);
}

std::string VoxelInventory(
  vtkImageData* input, const std::map<double, int64_t>& counts, const std::string& labelNamesFile)
{
  std::map<int64_t, std::string> names;
  std::map<int64_t, std::array<double, 3>> colors;
  std::vector<mm::LabelEntry> table;
  if (!labelNamesFile.empty() && mm::ReadLabelTable(labelNamesFile, table).empty())
  {
    LabelMaps(table, names, colors);
  }
  else
  {
    names = LabelNames(input);
    colors = LabelColors(input);
  }
  std::map<int64_t, int64_t> voxels;
  for (const auto& kv : counts)
  {
    voxels[static_cast<int64_t>(kv.first)] += kv.second;
  }
  // The volume of one voxel (the direction matrix is orthonormal): the picker shows mm^3.
  const double* sp = input->GetSpacing();
  std::ostringstream head;
  head.precision(17);
  head << "Voxels\t" << std::fabs(sp[0] * sp[1] * sp[2]);
  return LabelInventory(voxels, names, colors, head.str().c_str());
}
}
