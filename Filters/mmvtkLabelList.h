// SPDX-License-Identifier: BSD-3-Clause
// Private helper: a list of label values that ParaView sets element by element
// (set_number_command + an indexed command), shared by the filters with a Labels property.
#ifndef mmvtkLabelList_h
#define mmvtkLabelList_h

#include <cstddef>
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
};
}

#endif
