// SPDX-License-Identifier: BSD-3-Clause
// The checks every filter makes on its input and properties before it calls the core: finite
// numbers, image geometry, label values, property ranges (see the header for each).
#include "mmvtkInputChecks.h"

namespace mmvtk
{
std::string Num(double v)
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

bool IsLabel(double v)
{
  return std::isfinite(v) && v == std::floor(v) && std::fabs(v) < LabelLimit;
}

std::string CheckImageGeometry(vtkImageData* image)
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

bool ImageMirrors(vtkImageData* image)
{
  const double* s = image->GetSpacing();
  const double det = image->GetDirectionMatrix()->Determinant() * s[0] * s[1] * s[2];
  return det < 0;
}

std::string CheckPointsFinite(vtkPoints* points)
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

std::string CheckLabelValues(vtkDataArray* a)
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
