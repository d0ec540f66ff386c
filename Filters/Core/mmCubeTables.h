// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file mmCubeTables.h
 * @brief Fixed tables of the 2x2x2 grid cube and its 12-tetrahedron decomposition.
 *
 * Corner k of a cube sits at offset (k&1, (k>>1)&1, (k>>2)&1): x varies fastest.
 * Faces are listed with their four corners in cyclic order (a,b,c,d); diagonal 0 of
 * a face joins (a,c), which is always the corner with the smallest index to the one
 * with the largest (the globally consistent default), diagonal 1 joins (b,d).
 * Face 2*axis is the face at the cube's low side along axis, face 2*axis+1 the high side.
 */
#ifndef mmCubeTables_h
#define mmCubeTables_h

#include <array>
#include <cstdint>

namespace mm
{
constexpr int CornerOffset[8][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 1, 1, 0 },
  { 0, 0, 1 }, { 1, 0, 1 }, { 0, 1, 1 }, { 1, 1, 1 } };

constexpr int FaceCorners[6][4] = { { 0, 2, 6, 4 }, { 1, 3, 7, 5 }, { 0, 1, 5, 4 }, { 2, 3, 7, 6 },
  { 0, 1, 3, 2 }, { 4, 5, 7, 6 } };

constexpr int CubeEdges[12][2] = { { 0, 1 }, { 2, 3 }, { 4, 5 }, { 6, 7 }, { 0, 2 }, { 1, 3 },
  { 4, 6 }, { 5, 7 }, { 0, 4 }, { 1, 5 }, { 2, 6 }, { 3, 7 } };

/**
 * The three cube corners (besides the cube centre) of tetrahedron `tet` (0..11) given the
 * diagonal choice of its face (tet / 2). Tetrahedron 2f uses the first half-triangle of
 * face f, 2f+1 the second. With diagonal 0: (a,b,c) and (a,c,d); with 1: (b,c,d), (b,d,a).
 */
inline void TetCorners(int tet, int diag, int out[3])
{
  const int* f = FaceCorners[tet >> 1];
  const int s = tet & 1;
  if (diag == 0)
  {
    out[0] = f[0];
    out[1] = s ? f[2] : f[1];
    out[2] = s ? f[3] : f[2];
  }
  else
  {
    out[0] = f[1];
    out[1] = s ? f[3] : f[2];
    out[2] = s ? f[0] : f[3];
  }
}

/**
 * SimpleMask[m] is true when the set of cube corners m (bit k = corner k) is bounded
 * inside the cube by exactly one disk-like sheet, so that one dual vertex represents it
 * manifoldly: m and its complement are both non-empty and connected through cube edges,
 * and no face holds m on one diagonal and the complement on the other.
 */
const std::array<bool, 256>& SimpleMaskTable();
}

#endif
