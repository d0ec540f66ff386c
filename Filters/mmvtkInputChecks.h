// SPDX-License-Identifier: BSD-3-Clause
// Private helpers: the checks every filter makes where its properties and data enter.
#ifndef mmvtkInputChecks_h
#define mmvtkInputChecks_h

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkPoints.h>
#include <vtkType.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace mmvtk
{
/// `v` as short as it reads back exactly (1000000000, 0.7, nan, inf).
std::string Num(double v);

/// Labels travel through ParaView as doubles: integers of magnitude below 2^53 are exact.
constexpr double LabelLimit = 9007199254740992.0;

bool IsLabel(double v);

/**
 * The ranges of a filter's properties (paraview.simple and SetXxx() bypass the XML domains).
 * Each check records the first failure only: "Alpha is nan; it must be in [0, 1]."
 */
class PropertyCheck
{
public:
  PropertyCheck& Range(const char* name, double v, double lo, double hi)
  {
    return this->Check(
      v >= lo && v <= hi, name, v, "it must be in [" + Num(lo) + ", " + Num(hi) + "].");
  }
  PropertyCheck& AtLeast(const char* name, double v, double lo)
  {
    return this->Check(
      v >= lo && !std::isinf(v), name, v, "it must be at least " + Num(lo) + " (and finite).");
  }
  PropertyCheck& Finite(const char* name, double v)
  {
    return this->Check(std::isfinite(v), name, v, "it must be a finite number.");
  }
  /// An enumeration: `v` must be 0 .. names.size() - 1.
  PropertyCheck& Choice(const char* name, int v, std::initializer_list<const char*> names)
  {
    const int n = static_cast<int>(names.size());
    std::ostringstream os;
    os << "it must be 0 (" << *names.begin() << ")" << (n > 2 ? " to " : " or ") << n - 1 << " ("
       << *(names.end() - 1) << ").";
    return this->Check(v >= 0 && v < n, name, v, os.str());
  }
  PropertyCheck& Label(const char* name, double v)
  {
    return this->Check(IsLabel(v), name, v, "it must be an integer between -2^53 and 2^53.");
  }
  PropertyCheck& Labels(const char* name, const std::vector<double>& values)
  {
    for (double v : values)
    {
      if (!IsLabel(v))
      {
        return this->Require(false,
          std::string(name) + " holds " + Num(v) +
            "; every label must be an integer between -2^53 and 2^53.");
      }
    }
    return *this;
  }
  /// Any other condition, with its own message.
  PropertyCheck& Require(bool ok, const std::string& message)
  {
    if (!ok && this->Message.empty())
    {
      this->Message = message;
    }
    return *this;
  }
  bool Failed() const { return !this->Message.empty(); }
  const std::string& GetMessage() const { return this->Message; }

private:
  PropertyCheck& Check(bool ok, const char* name, double v, const std::string& rule)
  {
    return this->Require(ok, std::string(name) + " is " + Num(v) + "; " + rule);
  }

  std::string Message;
};

/**
 * The placement of an image: spacing finite and non-zero (a negative one mirrors the axis),
 * origin finite, direction a rotation or a reflection. Empty string when it is valid.
 */
std::string CheckImageGeometry(vtkImageData* image);

/// Whether the image's index-to-world map mirrors (a negative spacing or a reflection).
bool ImageMirrors(vtkImageData* image);

/// The first non-finite point, as a message; empty when all are finite.
std::string CheckPointsFinite(vtkPoints* points);

namespace detail
{
template <typename T>
std::string FirstBadLabel(const T* v, vtkIdType n, const char* name)
{
  for (vtkIdType i = 0; i < n; ++i)
  {
    const T x = v[i];
    std::ostringstream os;
    if (std::is_floating_point<T>::value)
    {
      const double d = static_cast<double>(x);
      if (!std::isfinite(d) || d != std::floor(d))
      {
        os << "The array '" << name << "' holds the fractional (or non-finite) label " << Num(d)
           << "; labels must be integers. Round them first (e.g. with a Calculator).";
        return os.str();
      }
      if (std::fabs(d) >= LabelLimit)
      {
        os << "The array '" << name << "' holds the label " << Num(d);
      }
    }
    else if (std::is_signed<T>::value
        ? (static_cast<long double>(x) <= -LabelLimit || static_cast<long double>(x) >= LabelLimit)
        : static_cast<long double>(x) >= LabelLimit)
    {
      os << "The array '" << name << "' holds the label " << x;
    }
    if (!os.str().empty())
    {
      os << ", beyond 2^53 (9007199254740992): labels reach ParaView as doubles, which hold "
            "integers exactly only below 2^53. Relabel (e.g. with consecutive values) first.";
      return os.str();
    }
  }
  return std::string();
}
}

/**
 * Whether every value of a label array is an integer that a double holds exactly (|v| < 2^53);
 * else a message naming the first value that is not. 8-to-32-bit integer arrays always pass.
 */
std::string CheckLabelValues(vtkDataArray* a);
}

#endif
