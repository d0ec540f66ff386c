// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file mmIntersections.h
 * @brief Exact search for crossing triangles, zero-area triangles and coincident vertices of a
 * triangle soup (shared vertex ids, any topology: e.g. the union of a multi-material mesh).
 *
 * Two triangles cross when they meet other than at what they share, with the rules of CGAL's
 * Polygon_mesh_processing::self_intersections on a soup: a pair sharing an edge crosses iff its
 * four corners are coplanar and the third corners lie on the same side of the edge; a pair
 * sharing one vertex iff the edge opposite it in either triangle meets the other triangle;
 * otherwise iff the closed triangles meet. All tests use the exact predicates of
 * mmExactPredicates.h, so the answer does not depend on rounding (nor on the thread count).
 * A zero-area triangle (collinear corners) takes part in no pair; it is reported on its own.
 * Candidates come from a uniform grid of the triangles' bounding boxes.
 */
#ifndef mmIntersections_h
#define mmIntersections_h

#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

namespace mm
{
struct IntersectionReport
{
  std::vector<std::pair<int64_t, int64_t>> Crossings; ///< triangle pairs (t < u), sorted
  std::vector<int64_t> ZeroArea;                      ///< triangles with collinear corners
  /// Points used by a triangle that lie exactly where another such point lies.
  std::vector<int64_t> Coincident;
};

/**
 * Check `numTris` triangles `tris` (3 point ids each) over `points` (3 doubles each).
 * `progress(f)` (f in [0, 1]) returning false stops early (the report is then partial).
 */
IntersectionReport FindIntersections(const double* points, int64_t numPoints, const int64_t* tris,
  int64_t numTris, const std::function<bool(double)>& progress = {});

/// Whether triangles t and u (3 point ids each) cross under the rules above.
bool TrianglesCross(const double* points, const int64_t* t, const int64_t* u);
}

#endif
