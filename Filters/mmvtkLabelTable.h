// SPDX-License-Identifier: BSD-3-Clause
// Label names and colours as field data: "LabelValues" (int64), "LabelNames" (strings) and
// "LabelColors" (3 doubles 0..1, one tuple per value). Every filter passes them on.
#ifndef mmvtkLabelTable_h
#define mmvtkLabelTable_h

#include "Core/mmLabelTable.h"
#include "mmvtkArrays.h"

#include <vtkCellData.h>
#include <vtkDataObject.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkStringArray.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace mmvtk
{
/// A distinct colour for the i-th label without one in its file (golden-angle hues).
std::array<double, 3> DefaultLabelColor(size_t i);

/// Replaces the label arrays of fd by those of the entries.
void SetLabelTable(const std::vector<mm::LabelEntry>& entries, vtkFieldData* fd);

/// Reads a label names file into fd; "" or the error.
std::string AttachLabelTable(const std::string& file, vtkFieldData* fd);

/// Copies the label arrays (when present) from one field data to another.
void PassLabelTable(vtkFieldData* from, vtkFieldData* to);

/// Value -> colour from the field arrays (empty when absent).
std::map<int64_t, std::array<double, 3>> LabelColors(vtkDataObject* obj);

namespace detail
{
/// LabelRGB bytes of triangles whose first label is pairs[2t] (typed: no virtual call per cell).
template <typename T, typename ColourOf>
void FillLabelRGB(const T* pairs, vtkIdType n, const ColourOf& colourOf, unsigned char* rgb)
{
  // Each label's colour is worked out once per chunk (consecutive triangles change label often).
  vtkSMPTools::For(0, n,
    [&](vtkIdType b, vtkIdType e)
    {
      std::map<int64_t, std::array<unsigned char, 3>> memo;
      const bool dense = sizeof(T) <= 2 && std::is_unsigned<T>::value;
      std::vector<std::array<unsigned char, 4>> table(dense ? size_t(1) << (8 * sizeof(T)) : 0);
      T last = T();
      unsigned char bytes[3] = { 0, 0, 0 };
      for (vtkIdType t = b; t < e; ++t)
      {
        const T label = pairs[2 * t];
        if (t == b || label != last)
        {
          if (dense)
          {
            std::array<unsigned char, 4>& c = table[static_cast<size_t>(label)];
            if (!c[3])
            {
              colourOf(static_cast<int64_t>(label), c.data());
              c[3] = 1;
            }
            std::copy(c.begin(), c.begin() + 3, bytes);
          }
          else
          {
            auto it = memo.find(static_cast<int64_t>(label));
            if (it == memo.end())
            {
              std::array<unsigned char, 3> c;
              colourOf(static_cast<int64_t>(label), c.data());
              it = memo.emplace(static_cast<int64_t>(label), c).first;
            }
            std::copy(it->second.begin(), it->second.end(), bytes);
          }
          last = label;
        }
        std::copy(bytes, bytes + 3, rgb + 3 * t);
      }
    });
}
}

/**
 * The cell array "LabelRGB" (bytes) of a labelled triangle mesh: each triangle in the colour of
 * the structure its normal leaves (BoundaryLabels component 0), from "LabelColors", else
 * DefaultLabelColor of the label value (the same in every piece). It becomes the active cell
 * scalars, so that ParaView shows the mesh in the atlas colours (Map Scalars off).
 */
void AddLabelRGB(vtkPolyData* mesh);

/// Names and colours of parsed entries, as SetLabelTable stores them (entries without a colour
/// get DefaultLabelColor of their index).
void LabelMaps(const std::vector<mm::LabelEntry>& entries, std::map<int64_t, std::string>& names,
  std::map<int64_t, std::array<double, 3>>& colors);

/// The label picker's inventory (information property LabelInventory): an optional
/// "#<what is counted>" line, then "value<TAB>count<TAB>name<TAB>r g b" per label; labels
/// without a name are "Label <value>", without a colour DefaultLabelColor of their rank.
std::string LabelInventory(const std::map<int64_t, int64_t>& counts,
  const std::map<int64_t, std::string>& names,
  const std::map<int64_t, std::array<double, 3>>& colors, const char* counted);
}

#endif
