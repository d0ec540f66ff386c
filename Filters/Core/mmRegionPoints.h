// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file mmRegionPoints.h
 * @brief One point strictly inside every connected piece of every label of a closed
 * multi-material triangle mesh, and inside every enclosed pocket of the background: the region
 * points a volume mesher (TetGen's .smesh/.poly region list) needs to give each tetrahedron its
 * label.
 *
 * The pieces are the components of each label's surface (its triangles, oriented out of the
 * label as in mmMeshCheck.h) joined across the edges two of them share (not across the
 * non-manifold edges where pockets of the background touch the outside). Every piece gets a
 * point, the background's too: in a pocket it labels the pocket; outside, TetGen removes the
 * tetrahedra and ignores the point. For each piece
 * the point is found off the triangle of largest inradius: its centroid c moved into the label
 * by a distance d along the triangle's normal, where no other triangle comes within 2 d of c
 * (d starts at half the inradius and halves until that holds; other triangles are tried if it
 * never does), so the short segment from c to the point crosses no surface.
 */
#ifndef mmRegionPoints_h
#define mmRegionPoints_h

#include <cstdint>
#include <string>
#include <vector>

namespace mm
{
struct RegionPoint
{
  double X[3];
  int64_t Label;     ///< the label value (the background's for a pocket)
  int64_t Triangles; ///< the size of the piece's surface
};

/**
 * `points` (3 doubles each), `tris` (3 ids each), `pairs` (2 labels each, normal from [0] into
 * [1]). Returns an empty string, or why a piece got no point (e.g. every triangle degenerate).
 */
std::string FindRegionPoints(const double* points, int64_t numPoints, const int64_t* tris,
  int64_t numTris, const int64_t* pairs, int64_t background, std::vector<RegionPoint>& out);
}

#endif
