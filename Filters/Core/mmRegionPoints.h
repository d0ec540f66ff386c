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
 * point, the background's pockets too (the point labels the pocket), except the outside: the
 * background pieces whose surface encloses a negative volume on the background's side. TetGen
 * removes the outside's tetrahedra itself, and TetGen 1.5 crashes in its hole carving on some
 * meshes given a point there (seen on a 10 x 9 x 8 label image). For each piece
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
  /// The volume the piece's surface encloses on its label's side (positive for a label's outer
  /// surface and a pocket; negative for a label's inner surface, around a cavity).
  double Volume;
};

/**
 * `points` (3 doubles each), `tris` (3 ids each), `pairs` (2 labels each, normal from [0] into
 * [1]). Returns an empty string, or why a piece got no point (e.g. every triangle degenerate).
 */
std::string FindRegionPoints(const double* points, int64_t numPoints, const int64_t* tris,
  int64_t numTris, const int64_t* pairs, int64_t background, std::vector<RegionPoint>& out);
}

#endif
