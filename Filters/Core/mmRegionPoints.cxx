// SPDX-License-Identifier: BSD-3-Clause
#include "mmRegionPoints.h"

#include "mmTriangleTests.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mm
{
namespace
{
using namespace detail;

// Distance from p to the triangle a b c (closest point by regions, Ericson 2005, 5.1.5).
double PointTriangleDistance(const V3& p, const V3& a, const V3& b, const V3& c)
{
  const V3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = Dot(ab, ap), d2 = Dot(ac, ap);
  if (d1 <= 0 && d2 <= 0)
    return Norm(p - a);
  const V3 bp = p - b;
  const double d3 = Dot(ab, bp), d4 = Dot(ac, bp);
  if (d3 >= 0 && d4 <= d3)
    return Norm(p - b);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
    return Norm(p - (a + (d1 / (d1 - d3)) * ab));
  const V3 cp = p - c;
  const double d5 = Dot(ab, cp), d6 = Dot(ac, cp);
  if (d6 >= 0 && d5 <= d6)
    return Norm(p - c);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
    return Norm(p - (a + (d2 / (d2 - d6)) * ac));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return Norm(p - (b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b)));
  const double denom = 1.0 / (va + vb + vc);
  return Norm(p - (a + (vb * denom) * ab + (vc * denom) * ac));
}

struct Finder
{
  const double* P;
  const int64_t* Tris;
  int64_t NumTris;
  TriangleGrid Grid;

  // No triangle but t within `reach` of x.
  bool Clear(const V3& x, double reach, int64_t t) const
  {
    const TriangleGrid& g = this->Grid;
    int32_t lo[3], hi[3];
    const double xs[3] = { x.X, x.Y, x.Z };
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = g.CellOf(xs[a] - reach, a);
      hi[a] = g.CellOf(xs[a] + reach, a);
    }
    for (int32_t z = lo[2]; z <= hi[2]; ++z)
      for (int32_t y = lo[1]; y <= hi[1]; ++y)
        for (int32_t w = lo[0]; w <= hi[0]; ++w)
        {
          const int64_t id = w + g.N[0] * (y + g.N[1] * int64_t(z));
          for (int64_t k = g.Offsets[id]; k < g.Offsets[id + 1]; ++k)
          {
            const int64_t u = g.Items[k];
            if (u == t)
              continue;
            const double* b = &g.Boxes[6 * u];
            bool far = false;
            for (int a = 0; a < 3 && !far; ++a)
              far = xs[a] < b[a] - reach || xs[a] > b[3 + a] + reach;
            if (far)
              continue;
            const int64_t* c = this->Tris + 3 * u;
            if (PointTriangleDistance(x, At(this->P, c[0]), At(this->P, c[1]), At(this->P, c[2])) <=
              reach)
              return false;
          }
        }
    return true;
  }

  // A point inside the label off triangle t (`inward`: +1 along its normal, -1 against).
  bool PointOff(int64_t t, double inward, double out[3]) const
  {
    const int64_t* c = this->Tris + 3 * t;
    const V3 a = At(this->P, c[0]), b = At(this->P, c[1]), cc = At(this->P, c[2]);
    const V3 n = Cross(b - a, cc - a);
    const double twiceArea = Norm(n);
    const double perimeter = Norm(b - a) + Norm(cc - b) + Norm(a - cc);
    if (!(twiceArea > 0) || !(perimeter > 0))
      return false;
    const V3 centre = (1.0 / 3.0) * (a + b + cc);
    const V3 dir = (inward / twiceArea) * n;
    double d = 0.5 * twiceArea / perimeter; // half the inradius
    for (int i = 0; i < 30; ++i, d *= 0.5)
    {
      if (this->Clear(centre, 2 * d, t))
      {
        const V3 x = centre + d * dir;
        out[0] = x.X;
        out[1] = x.Y;
        out[2] = x.Z;
        return true;
      }
    }
    return false;
  }
};
}

std::string FindRegionPoints(const double* P, int64_t numPoints, const int64_t* tris,
  int64_t numTris, const int64_t* pairs, int64_t background, std::vector<RegionPoint>& out)
{
  (void)numPoints;
  out.clear();
  Finder finder{ P, tris, numTris, {} };
  if (numTris == 0)
    return std::string();
  finder.Grid.Build(P, tris, numTris, 0.0);
  SurfacePieces pieces;
  pieces.Build(tris, numTris, pairs);
  for (int64_t piece = 0; piece < pieces.Size(); ++piece)
  {
    // Items: 2 t + the side the label is on; the label is out of the normal on side 0.
    const int64_t lo = pieces.Offsets[piece], hi = pieces.Offsets[piece + 1];
    const int64_t label = pairs[pieces.Items[lo]];
    std::vector<std::pair<double, int64_t>> candidates; // (-inradius-like, item)
    for (int64_t i = lo; i < hi; ++i)
    {
      const int64_t* c = tris + 3 * (pieces.Items[i] / 2);
      const V3 a = At(P, c[0]), b = At(P, c[1]), cc = At(P, c[2]);
      const double perimeter = Norm(b - a) + Norm(cc - b) + Norm(a - cc);
      const double twiceArea = Norm(Cross(b - a, cc - a));
      candidates.emplace_back(perimeter > 0 ? -twiceArea / perimeter : 0.0, pieces.Items[i]);
    }
    // A piece of the background's surface bounds a pocket (its point gives the pocket the
    // background's label) or the outside, which gets no point (TetGen removes the outside's
    // tetrahedra itself, and a point there can crash TetGen 1.5's hole carving).
    std::sort(candidates.begin(), candidates.end());
    RegionPoint r{ { 0, 0, 0 }, label, hi - lo, 0.0 };
    for (int64_t i = lo; i < hi; ++i)
    {
      const int64_t* c = tris + 3 * (pieces.Items[i] / 2);
      const V3 a = At(P, c[0]), b = At(P, c[1]), cc = At(P, c[2]);
      const double v = Dot(a, Cross(b, cc)) / 6.0;
      r.Volume += pieces.Items[i] % 2 ? -v : v;
    }
    bool found = false;
    for (size_t j = 0; j < candidates.size() && j < 16 && !found; ++j)
    {
      const int64_t item = candidates[j].second;
      found = finder.PointOff(item / 2, item % 2 ? 1.0 : -1.0, r.X);
    }
    if (!found)
    {
      std::ostringstream os;
      os << "No point inside a piece of label " << label << " (" << hi - lo
         << " triangles) is clear of the other surfaces; the mesh is degenerate there.";
      return os.str();
    }
    if (label == background && r.Volume < 0)
      continue; // the outside
    out.push_back(r);
  }
  return std::string();
}
}
