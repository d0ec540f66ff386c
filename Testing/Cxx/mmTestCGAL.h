// SPDX-License-Identifier: BSD-3-Clause
// Test-only oracles: pairs of triangles of a soup (shared vertex ids, any topology, e.g. the
// union of a multi-material mesh) that intersect other than at a shared vertex or along a
// shared edge, with CGAL's exact predicates (Exact_predicates_inexact_constructions_kernel).
// The rules are Polygon_mesh_processing::self_intersections' on a soup: a pair sharing an
// edge intersects iff the four points are coplanar and the third corners lie on the same side
// of the edge; a pair sharing one vertex iff the edge opposite it in either triangle meets the
// other triangle; otherwise iff the triangles meet. Candidate pairs: box_self_intersection_d.
#ifndef mmTestCGAL_h
#define mmTestCGAL_h

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace mmtest
{
inline int64_t CrossingPairs(const std::vector<double>& points, const std::vector<int64_t>& tris,
  const std::vector<unsigned char>* keep = nullptr)
{
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Point = K::Point_3;
  using Box = CGAL::Box_intersection_d::Box_with_handle_d<double, 3, const int64_t*,
    CGAL::Box_intersection_d::ID_EXPLICIT>;
  const int64_t nt = static_cast<int64_t>(tris.size() / 3);
  auto P = [&](int64_t v) { return Point(points[3 * v], points[3 * v + 1], points[3 * v + 2]); };
  std::vector<Box> boxes;
  boxes.reserve(nt);
  for (int64_t t = 0; t < nt; ++t)
  {
    if (keep && !(*keep)[t])
      continue;
    const int64_t* c = &tris[3 * t];
    boxes.emplace_back(P(c[0]).bbox() + P(c[1]).bbox() + P(c[2]).bbox(), c);
  }
  int64_t count = 0;
  auto test = [&](const Box& a, const Box& b)
  {
    const int64_t* u = a.handle();
    const int64_t* w = b.handle();
    int shared = 0, iu[3], iw[3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (u[i] == w[j])
        {
          iu[shared] = i;
          iw[shared] = j;
          ++shared;
        }
    bool hit = false;
    if (shared == 3)
      hit = true; // the same triangle twice
    else if (shared == 2)
    {
      const Point pa = P(u[iu[0]]), pb = P(u[iu[1]]);
      const Point pc = P(u[3 - iu[0] - iu[1]]), pd = P(w[3 - iw[0] - iw[1]]);
      hit = CGAL::coplanar(pa, pb, pc, pd) &&
        CGAL::coplanar_orientation(pa, pb, pc, pd) == CGAL::POSITIVE;
    }
    else if (shared == 1)
    {
      const K::Triangle_3 tu(P(u[0]), P(u[1]), P(u[2])), tw(P(w[0]), P(w[1]), P(w[2]));
      const K::Segment_3 su(P(u[(iu[0] + 1) % 3]), P(u[(iu[0] + 2) % 3]));
      const K::Segment_3 sw(P(w[(iw[0] + 1) % 3]), P(w[(iw[0] + 2) % 3]));
      hit = CGAL::do_intersect(tu, sw) || CGAL::do_intersect(tw, su);
    }
    else
    {
      hit = CGAL::do_intersect(
        K::Triangle_3(P(u[0]), P(u[1]), P(u[2])), K::Triangle_3(P(w[0]), P(w[1]), P(w[2])));
    }
    count += hit;
  };
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), test);
  return count;
}

/// Triangles whose corners are collinear (exact).
inline int64_t ZeroAreaTriangles(
  const std::vector<double>& points, const std::vector<int64_t>& tris)
{
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  int64_t n = 0;
  for (size_t t = 0; t + 2 < tris.size(); t += 3)
  {
    auto at = [&](int k)
    {
      const double* x = &points[3 * tris[t + k]];
      return K::Point_3(x[0], x[1], x[2]);
    };
    n += CGAL::collinear(at(0), at(1), at(2));
  }
  return n;
}

/// Points (of those `tris` uses, or all when tris is null) at exactly the place of another one.
inline int64_t CoincidentPoints(
  const std::vector<double>& points, const std::vector<int64_t>* tris = nullptr)
{
  std::vector<char> used(points.size() / 3, tris ? 0 : 1);
  if (tris)
    for (int64_t v : *tris)
      used[v] = 1;
  std::vector<std::array<double, 3>> q;
  for (size_t v = 0; v < used.size(); ++v)
    if (used[v])
      q.push_back({ points[3 * v], points[3 * v + 1], points[3 * v + 2] });
  std::sort(q.begin(), q.end());
  int64_t n = 0;
  for (size_t i = 1; i < q.size(); ++i)
    n += q[i] == q[i - 1];
  return n;
}
}

#endif
