// SPDX-License-Identifier: BSD-3-Clause
// Private helpers: the checks every filter makes where its properties and data enter.
#ifndef vtkInputChecks_h
#define vtkInputChecks_h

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
inline std::string Num(double v)
{
  std::ostringstream os;
  if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 1e18)
  {
    os << static_cast<long long>(v);
    return os.str();
  }
  for (int digits = 6; digits <= 17; ++digits)
  {
    std::ostringstream t;
    t.precision(digits);
    t << v;
    if (!std::isfinite(v) || digits == 17 || std::stod(t.str()) == v)
    {
      return t.str();
    }
  }
  return os.str();
}

/// Labels travel through ParaView as doubles: integers of magnitude below 2^53 are exact.
constexpr double LabelLimit = 9007199254740992.0;

inline bool IsLabel(double v)
{
  return std::isfinite(v) && v == std::floor(v) && std::fabs(v) < LabelLimit;
}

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
inline std::string CheckImageGeometry(vtkImageData* image)
{
  std::ostringstream os;
  const double* s = image->GetSpacing();
  const double* o = image->GetOrigin();
  if (!(std::isfinite(s[0]) && std::isfinite(s[1]) && std::isfinite(s[2]) && s[0] != 0 &&
        s[1] != 0 && s[2] != 0))
  {
    os << "The image's spacing is (" << Num(s[0]) << ", " << Num(s[1]) << ", " << Num(s[2])
       << "): every spacing must be a finite, non-zero number. Fix it with Change Image "
          "Information (or the reader's header) first.";
    return os.str();
  }
  if (!(std::isfinite(o[0]) && std::isfinite(o[1]) && std::isfinite(o[2])))
  {
    os << "The image's origin is (" << Num(o[0]) << ", " << Num(o[1]) << ", " << Num(o[2])
       << "): it must be finite. Fix it with Change Image Information first.";
    return os.str();
  }
  vtkMatrix3x3* d = image->GetDirectionMatrix();
  double worst = 0;
  for (int a = 0; a < 3; ++a)
  {
    for (int b = 0; b < 3; ++b)
    {
      double dot = 0;
      for (int r = 0; r < 3; ++r)
      {
        dot += d->GetElement(r, a) * d->GetElement(r, b);
      }
      const double err = std::fabs(dot - (a == b ? 1.0 : 0.0));
      worst = std::isfinite(err) ? std::max(worst, err) : 1e300;
    }
  }
  if (!(worst <= 1e-4))
  {
    os << "The image's direction matrix is not orthonormal (its columns' dot products are off "
          "by up to "
       << Num(worst)
       << "); it must be a rotation or a reflection, with the voxel size in the spacing. "
          "Resample the image onto a grid first.";
    return os.str();
  }
  return std::string();
}

/// Whether the image's index-to-world map mirrors (a negative spacing or a reflection).
inline bool ImageMirrors(vtkImageData* image)
{
  const double* s = image->GetSpacing();
  const double det = image->GetDirectionMatrix()->Determinant() * s[0] * s[1] * s[2];
  return det < 0;
}

/// The first non-finite point, as a message; empty when all are finite.
inline std::string CheckPointsFinite(vtkPoints* points)
{
  if (!points)
  {
    return std::string();
  }
  const vtkIdType n = points->GetNumberOfPoints();
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    if (!(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])))
    {
      std::ostringstream os;
      os << "Point " << i << " is (" << Num(p[0]) << ", " << Num(p[1]) << ", " << Num(p[2])
         << "): every point must be finite. Remove or repair it first (e.g. with a Calculator "
            "or Threshold on the coordinates).";
      return os.str();
    }
  }
  return std::string();
}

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
inline std::string CheckLabelValues(vtkDataArray* a)
{
  const char* name = a->GetName() ? a->GetName() : "";
  void* p = a->GetVoidPointer(0);
  const vtkIdType n = a->GetNumberOfValues();
  switch (a->GetDataType())
  {
    case VTK_FLOAT:
      return detail::FirstBadLabel(static_cast<const float*>(p), n, name);
    case VTK_DOUBLE:
      return detail::FirstBadLabel(static_cast<const double*>(p), n, name);
    case VTK_LONG:
      return detail::FirstBadLabel(static_cast<const long*>(p), n, name);
    case VTK_UNSIGNED_LONG:
      return detail::FirstBadLabel(static_cast<const unsigned long*>(p), n, name);
    case VTK_LONG_LONG:
      return detail::FirstBadLabel(static_cast<const long long*>(p), n, name);
    case VTK_UNSIGNED_LONG_LONG:
      return detail::FirstBadLabel(static_cast<const unsigned long long*>(p), n, name);
    case VTK_ID_TYPE:
      return detail::FirstBadLabel(static_cast<const vtkIdType*>(p), n, name);
    default:
      return std::string();
  }
}
}

#endif
