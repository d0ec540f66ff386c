// SPDX-License-Identifier: BSD-3-Clause
#include "mmTriangleGuard.h"

#include "mmTriangleTests.h"

#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace mm
{
using namespace detail;

struct TriangleGuard::Impl
{
  int64_t NumPts, NumTris;
  const int64_t* Tris;
  const int32_t* Mats;
  TriangleGuardParameters Params;
  std::vector<int64_t> VertOffsets, VertTris; // triangles around each vertex
  TriangleGrid Grid;
  SurfacePieces Pieces;

  Impl(int64_t np, int64_t nt, const int64_t* tris, const int32_t* mats,
    const TriangleGuardParameters& p)
    : NumPts(np)
    , NumTris(nt)
    , Tris(tris)
    , Mats(mats)
    , Params(p)
  {
    this->VertOffsets.assign(np + 1, 0);
    for (int64_t i = 0; i < 3 * nt; ++i)
      ++this->VertOffsets[tris[i] + 1];
    std::partial_sum(this->VertOffsets.begin(), this->VertOffsets.end(), this->VertOffsets.begin());
    this->VertTris.resize(3 * nt);
    std::vector<int64_t> fill(this->VertOffsets.begin(), this->VertOffsets.end() - 1);
    for (int64_t t = 0; t < nt; ++t)
      for (int k = 0; k < 3; ++k)
        this->VertTris[fill[tris[3 * t + k]]++] = t;
    std::vector<int64_t> labels(mats, mats + 2 * nt);
    this->Pieces.Build(tris, nt, labels.data());
  }

  double Gap(const double* X) const
  {
    if (this->Params.Clearance > 0)
      return this->Params.Clearance;
    double sum = 0;
    for (int64_t t = 0; t < this->NumTris; ++t)
      for (int k = 0; k < 3; ++k)
        sum += Norm(At(X, this->Tris[3 * t + k]) - At(X, this->Tris[3 * t + (k + 1) % 3]));
    return this->NumTris ? 1e-6 * sum / (3.0 * this->NumTris) : 0.0;
  }

  /// The fan of label m around v (its triangles there, oriented out of m) is closed and
  /// projects one-to-one on the plane of its mean normal.
  bool FanInjective(const double* X, int64_t v, int32_t m, const std::vector<int64_t>& fan) const
  {
    const int64_t k = static_cast<int64_t>(fan.size());
    if (k < 3 || k > 64)
      return false;
    V3 side[64][2], area[64];
    int64_t rim[128];
    const V3 a = At(X, v);
    for (int64_t i = 0; i < k; ++i)
    {
      const int64_t t = fan[i];
      int64_t o[3] = { this->Tris[3 * t], this->Tris[3 * t + 1], this->Tris[3 * t + 2] };
      if (this->Mats[2 * t] != m)
        std::swap(o[1], o[2]);
      const int at = o[0] == v ? 0 : (o[1] == v ? 1 : 2);
      rim[2 * i] = o[(at + 1) % 3];
      rim[2 * i + 1] = o[(at + 2) % 3];
      side[i][0] = At(X, rim[2 * i]) - a;
      side[i][1] = At(X, rim[2 * i + 1]) - a;
      area[i] = Cross(side[i][0], side[i][1]);
    }
    // Closed: every rim vertex ends one wedge and starts another.
    for (int64_t i = 0; i < k; ++i)
    {
      int starts = 0, ends = 0;
      for (int64_t j = 0; j < k; ++j)
      {
        starts += rim[2 * j] == rim[2 * i + 1];
        ends += rim[2 * j + 1] == rim[2 * i + 1];
      }
      if (starts != 1 || ends != 1)
        return false;
    }
    return WedgesOneToOne(side, area, k);
  }

  bool Moved(const double* from, const double* X, int64_t v) const
  {
    return from[3 * v] != X[3 * v] || from[3 * v + 1] != X[3 * v + 1] ||
      from[3 * v + 2] != X[3 * v + 2];
  }

  struct Local
  {
    std::vector<int64_t> Bad; // failing triangles
    TriangleGuardCounts Counts;
    std::vector<int64_t> Fan;
    std::vector<int32_t> Labels;
  };

  void TestQuality(const double* X0, const double* X, bool absolute,
    const std::vector<int64_t>& tested, vtkSMPThreadLocal<Local>& local) const
  {
    const double minRatio = this->Params.MinRadiusRatio;
    vtkSMPTools::For(0, static_cast<int64_t>(tested.size()), 4096,
      [&](int64_t b, int64_t e)
      {
        Local& l = local.Local();
        for (int64_t i = b; i < e; ++i)
        {
          const int64_t* c = this->Tris + 3 * tested[i];
          const double q = Ratio(At(X, c[0]), At(X, c[1]), At(X, c[2]));
          const double bound = absolute
            ? minRatio
            : std::min(minRatio, Ratio(At(X0, c[0]), At(X0, c[1]), At(X0, c[2])));
          if (!(q >= bound) || !(q > 0) ||
            (!absolute &&
              !KeepsSide(
                At(X0, c[0]), At(X0, c[1]), At(X0, c[2]), At(X, c[0]), At(X, c[1]), At(X, c[2]))))
          {
            l.Bad.push_back(tested[i]);
            ++l.Counts.Quality;
          }
        }
      });
  }

  /// Around every vertex of a tested triangle: each label's fan, then the pairs that share no
  /// label.
  void TestFans(const double* X, const std::vector<unsigned char>& testTri,
    const std::vector<int64_t>& verts, vtkSMPThreadLocal<Local>& local) const
  {
    vtkSMPTools::For(0, static_cast<int64_t>(verts.size()), 1024,
      [&](int64_t b, int64_t e)
      {
        Local& l = local.Local();
        for (int64_t i = b; i < e; ++i)
        {
          const int64_t v = verts[i];
          const int64_t lo = this->VertOffsets[v], hi = this->VertOffsets[v + 1];
          l.Labels.clear();
          for (int64_t j = lo; j < hi; ++j)
            for (int s = 0; s < 2; ++s)
              l.Labels.push_back(this->Mats[2 * this->VertTris[j] + s]);
          std::sort(l.Labels.begin(), l.Labels.end());
          l.Labels.erase(std::unique(l.Labels.begin(), l.Labels.end()), l.Labels.end());
          auto has = [&](int64_t t, int32_t m)
          { return this->Mats[2 * t] == m || this->Mats[2 * t + 1] == m; };
          auto pair = [&](int64_t t, int64_t u)
          {
            if ((testTri[t] || testTri[u]) && !AdjacentApart(this->Tris, X, t, u))
            {
              ++l.Counts.Adjacent;
              l.Bad.push_back(t);
              l.Bad.push_back(u);
            }
          };
          for (int32_t m : l.Labels)
          {
            l.Fan.clear();
            for (int64_t j = lo; j < hi; ++j)
              if (has(this->VertTris[j], m))
                l.Fan.push_back(this->VertTris[j]);
            if (this->FanInjective(X, v, m, l.Fan))
              continue;
            for (size_t x = 0; x < l.Fan.size(); ++x)
              for (size_t y = x + 1; y < l.Fan.size(); ++y)
                pair(l.Fan[x], l.Fan[y]);
          }
          for (int64_t x = lo; x < hi; ++x)
            for (int64_t y = x + 1; y < hi; ++y)
            {
              const int64_t t = this->VertTris[x], u = this->VertTris[y];
              if (!has(u, this->Mats[2 * t]) && !has(u, this->Mats[2 * t + 1]))
                pair(t, u);
            }
        }
      });
  }

  /// Tested triangles against every triangle that shares no corner with them.
  void TestSeparation(const double* X, double gap, const std::vector<unsigned char>& testTri,
    const std::vector<int64_t>& tested, vtkSMPThreadLocal<Local>& local)
  {
    TriangleGrid& g = this->Grid;
    g.Build(X, this->Tris, this->NumTris, gap);
    vtkSMPTools::For(0, static_cast<int64_t>(tested.size()), 1024,
      [&](int64_t b, int64_t e)
      {
        Local& l = local.Local();
        for (int64_t i = b; i < e; ++i)
        {
          const int64_t t = tested[i];
          SeparationFailures(
            g, X, this->Tris, t, gap, [&](int64_t u) { return testTri[u] && u < t; },
            [&](int64_t u)
            {
              ++l.Counts.Separated;
              l.Bad.push_back(t);
              l.Bad.push_back(u);
            });
        }
      });
  }

  /// Tests the triangles around the vertices marked in `changed`; marks in `badVerts` the
  /// vertices of failing triangles that X moved away from X0.
  TriangleGuardCounts Test(const double* X0, const double* X, bool absolute, double gap,
    const std::vector<unsigned char>& changed, std::vector<unsigned char>& badVerts)
  {
    std::vector<unsigned char> testTri(this->NumTris, 0), near(this->NumPts, 0);
    std::vector<int64_t> tested, verts;
    for (int64_t t = 0; t < this->NumTris; ++t)
    {
      const int64_t* c = this->Tris + 3 * t;
      if (changed[c[0]] || changed[c[1]] || changed[c[2]])
      {
        testTri[t] = 1;
        tested.push_back(t);
        near[c[0]] = near[c[1]] = near[c[2]] = 1;
      }
    }
    for (int64_t v = 0; v < this->NumPts; ++v)
      if (near[v])
        verts.push_back(v);
    vtkSMPThreadLocal<Local> local;
    this->TestQuality(X0, X, absolute, tested, local);
    this->TestFans(X, testTri, verts, local);
    if (!tested.empty())
      this->TestSeparation(X, gap, testTri, tested, local);
    if (!absolute)
    {
      Local& l = local.Local();
      InvertedPieces(this->Pieces, this->Tris, X0, X, tested,
        [&](int64_t t)
        {
          ++l.Counts.Quality;
          l.Bad.push_back(t);
        });
    }
    TriangleGuardCounts total;
    badVerts.assign(this->NumPts, 0);
    for (auto it = local.begin(); it != local.end(); ++it)
    {
      for (int64_t t : it->Bad)
        for (int k = 0; k < 3; ++k)
        {
          const int64_t v = this->Tris[3 * t + k];
          if (absolute || this->Moved(X0, X, v))
            badVerts[v] = 1;
        }
      total.Quality += it->Counts.Quality;
      total.Adjacent += it->Counts.Adjacent;
      total.Separated += it->Counts.Separated;
    }
    return total;
  }
};

TriangleGuard::TriangleGuard(int64_t numPts, int64_t numTris, const int64_t* tris,
  const int32_t* mats, const TriangleGuardParameters& p)
  : P(new Impl(numPts, numTris, tris, mats, p))
{
}

TriangleGuard::~TriangleGuard() = default;

TriangleGuardCounts TriangleGuard::Check(const double* X)
{
  std::vector<unsigned char> all(this->P->NumPts, 1), bad;
  return this->P->Test(X, X, true, this->P->Gap(X), all, bad);
}

TriangleGuardCounts TriangleGuard::Limit(
  const double* from, const double* to, double* x, std::vector<double>* fraction)
{
  Impl& g = *this->P;
  const int64_t np = g.NumPts;
  const double gap = g.Gap(from);
  std::vector<double> alpha(np, 0.0);
  std::vector<unsigned char> changed(np, 0), bad;
  for (int64_t v = 0; v < np; ++v)
  {
    const bool moved = g.Moved(from, to, v);
    alpha[v] = moved ? 1.0 : 0.0;
    changed[v] = moved;
    std::copy(to + 3 * v, to + 3 * v + 3, x + 3 * v);
  }
  TriangleGuardCounts result;
  for (;;)
  {
    const TriangleGuardCounts found = g.Test(from, x, false, gap, changed, bad);
    if (result.Rounds++ == 0)
    {
      result.Quality = found.Quality;
      result.Adjacent = found.Adjacent;
      result.Separated = found.Separated;
    }
    bool any = false;
    for (int64_t v = 0; v < np; ++v)
    {
      changed[v] = bad[v];
      if (!bad[v])
        continue;
      any = true;
      alpha[v] = alpha[v] > 0.125 ? 0.5 * alpha[v] : 0.0;
      for (int a = 0; a < 3; ++a)
        x[3 * v + a] = alpha[v] > 0 ? from[3 * v + a] + alpha[v] * (to[3 * v + a] - from[3 * v + a])
                                    : from[3 * v + a];
    }
    if (!any)
      break;
  }
  for (int64_t v = 0; v < np; ++v)
    result.HeldBack += alpha[v] < 1 && g.Moved(from, to, v);
  if (fraction)
    *fraction = alpha;
  return result;
}
}
