// SPDX-License-Identifier: BSD-3-Clause
// Private helper: a list of label values that ParaView sets element by element
// (set_number_command + an indexed command), shared by the filters with a Labels property.
#ifndef mmvtkLabelList_h
#define mmvtkLabelList_h

#include <vtkIndent.h>

#include <cstddef>
#include <ostream>
#include <vector>

namespace mmvtk
{
struct LabelList
{
  std::vector<double> Values;

  /// Each returns true when the list changed (the caller then calls Modified()).
  bool Resize(int n)
  {
    if (n < 0 || static_cast<size_t>(n) == this->Values.size())
    {
      return false;
    }
    this->Values.resize(n, 0.0);
    return true;
  }
  bool Set(int i, double value)
  {
    if (i < 0)
    {
      return false;
    }
    if (static_cast<size_t>(i) >= this->Values.size())
    {
      this->Values.resize(i + 1, 0.0);
    }
    else if (this->Values[i] == value)
    {
      return false;
    }
    this->Values[i] = value;
    return true;
  }
  bool Clear()
  {
    const bool changed = !this->Values.empty();
    this->Values.clear();
    return changed;
  }
  /// "Labels: 1 2 3" or "Labels: (all)", for PrintSelf.
  void Print(std::ostream& os, vtkIndent indent) const
  {
    os << indent << "Labels:";
    for (double l : this->Values)
    {
      os << " " << l;
    }
    os << (this->Values.empty() ? " (all)\n" : "\n");
  }
};
}

/**
 * The Labels property's methods, for a class with a member `mmvtk::LabelList Labels`:
 * SetNumberOfLabels, SetLabel, AddLabel, RemoveAllLabels (each calls Modified() when the list
 * changes), GetNumberOfLabels and GetLabel.
 */
#define mmvtkLabelListMethods()                                                                    \
  void SetNumberOfLabels(int n)                                                                    \
  {                                                                                                \
    if (this->Labels.Resize(n))                                                                    \
      this->Modified();                                                                            \
  }                                                                                                \
  void SetLabel(int i, double value)                                                               \
  {                                                                                                \
    if (this->Labels.Set(i, value))                                                                \
      this->Modified();                                                                            \
  }                                                                                                \
  void AddLabel(double value)                                                                      \
  {                                                                                                \
    this->SetLabel(this->GetNumberOfLabels(), value);                                              \
  }                                                                                                \
  void RemoveAllLabels()                                                                           \
  {                                                                                                \
    if (this->Labels.Clear())                                                                      \
      this->Modified();                                                                            \
  }                                                                                                \
  int GetNumberOfLabels() const                                                                    \
  {                                                                                                \
    return static_cast<int>(this->Labels.Values.size());                                           \
  }                                                                                                \
  double GetLabel(int i) const                                                                     \
  {                                                                                                \
    return this->Labels.Values[i];                                                                 \
  }

#endif
