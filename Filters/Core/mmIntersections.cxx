// SPDX-License-Identifier: BSD-3-Clause
#include "mmIntersections.h"

#include "mmExactPredicates.h"
#include "mmTriangleTests.h"

#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <array>

namespace mm
{
namespace
{
const double* Corner(const double* points, int64_t id)
{
  return points + 3 * id;
}

// The closed edge (p, q) of one triangle meets the other triangle (a, b, c), non-degenerate.
bool EdgeMeets(const double* P, int64_t p, int64_t q, const int64_t* tri)
{
  return exact::SegmentTriangle(
    Corner(P, p), Corner(P, q), Corner(P, tri[0]), Corner(P, tri[1]), Corner(P, tri[2]));
}
}

bool TrianglesCross(const double* P, const int64_t* t, const int64_t* u)
{
  int shared = 0, it[3], iu[3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (t[i] == u[j])
      {
        it[shared] = i;
        iu[shared] = j;
        ++shared;
      }
  if (shared == 3)
    return true; // the same triangle twice
  if (shared == 2)
  {
    // Coplanar, and the third corners on the same side of the shared edge.
    const double *a = Corner(P, t[it[0]]), *b = Corner(P, t[it[1]]);
    const double *c = Corner(P, t[3 - it[0] - it[1]]), *d = Corner(P, u[3 - iu[0] - iu[1]]);
    if (exact::Orient3D(a, b, c, d) != 0)
      return false;
    int s = 0;
    const int k = exact::Projection(a, b, c, s);
    if (k < 0)
      return false;
    double A[2], B[2], D[2];
    exact::detail::Project(a, k, A);
    exact::detail::Project(b, k, B);
    exact::detail::Project(d, k, D);
    return exact::Orient2D(A, B, D) == s;
  }
  if (shared == 1)
  {
    return EdgeMeets(P, t[(it[0] + 1) % 3], t[(it[0] + 2) % 3], u) ||
      EdgeMeets(P, u[(iu[0] + 1) % 3], u[(iu[0] + 2) % 3], t);
  }
  // Apart if either triangle lies strictly on one side of the other's plane; else they meet iff
  // an edge of one meets the other.
  const double* ct[3] = { Corner(P, t[0]), Corner(P, t[1]), Corner(P, t[2]) };
  const double* cu[3] = { Corner(P, u[0]), Corner(P, u[1]), Corner(P, u[2]) };
  if (exact::StrictlyOneSide(ct[0], ct[1], ct[2], cu) ||
    exact::StrictlyOneSide(cu[0], cu[1], cu[2], ct))
    return false;
  for (int i = 0; i < 3; ++i)
    if (EdgeMeets(P, t[i], t[(i + 1) % 3], u) || EdgeMeets(P, u[i], u[(i + 1) % 3], t))
      return true;
  return false;
}

IntersectionReport FindIntersections(const double* P, int64_t numPoints, const int64_t* tris,
  int64_t numTris, const std::function<bool(double)>& progress)
{
  IntersectionReport report;
  auto go = [&](double f) { return !progress || progress(f); };
  // Zero-area triangles, which take part in no pair.
  std::vector<unsigned char> degenerate(numTris, 0);
  vtkSMPTools::For(0, numTris, 8192,
    [&](int64_t b, int64_t e)
    {
      for (int64_t t = b; t < e; ++t)
        degenerate[t] = exact::Degenerate(
          Corner(P, tris[3 * t]), Corner(P, tris[3 * t + 1]), Corner(P, tris[3 * t + 2]));
    });
  for (int64_t t = 0; t < numTris; ++t)
    if (degenerate[t])
      report.ZeroArea.push_back(t);
  // Coincident points (among those a triangle uses).
  {
    std::vector<unsigned char> used(numPoints, 0);
    for (int64_t i = 0; i < 3 * numTris; ++i)
      used[tris[i]] = 1;
    std::vector<std::pair<std::array<double, 3>, int64_t>> sorted;
    for (int64_t p = 0; p < numPoints; ++p)
      if (used[p])
        sorted.push_back({ { P[3 * p], P[3 * p + 1], P[3 * p + 2] }, p });
    std::sort(sorted.begin(), sorted.end());
    for (size_t i = 0; i < sorted.size(); ++i)
      if ((i > 0 && sorted[i].first == sorted[i - 1].first) ||
        (i + 1 < sorted.size() && sorted[i].first == sorted[i + 1].first))
        report.Coincident.push_back(sorted[i].second);
    std::sort(report.Coincident.begin(), report.Coincident.end());
  }
  if (!go(0.1) || numTris == 0)
    return report;
  // Pairs whose closed bounding boxes meet, each tested in the first grid cell both overlap.
  detail::TriangleGrid g;
  g.Build(P, tris, numTris, 0.0);
  vtkSMPThreadLocal<std::vector<std::pair<int64_t, int64_t>>> found;
  const int64_t block = 4096;
  for (int64_t start = 0; start < numTris; start += 64 * block)
  {
    const int64_t stop = std::min(numTris, start + 64 * block);
    vtkSMPTools::For(start, stop, block,
      [&](int64_t b, int64_t e)
      {
        auto& out = found.Local();
        for (int64_t t = b; t < e; ++t)
        {
          if (degenerate[t])
            continue;
          g.ForCandidates(t,
            [&](int64_t u)
            {
              if (u > t && !degenerate[u] && g.BoxesMeet(t, u, 0.0) &&
                TrianglesCross(P, tris + 3 * t, tris + 3 * u))
                out.emplace_back(t, u);
            });
        }
      });
    if (!go(0.1 + 0.9 * double(stop) / double(numTris)))
      break;
  }
  for (auto it = found.begin(); it != found.end(); ++it)
    report.Crossings.insert(report.Crossings.end(), it->begin(), it->end());
  std::sort(report.Crossings.begin(), report.Crossings.end());
  return report;
}
}
