// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file mmTriangleGuard.h
 * @brief Keeps a moving multi-material triangle mesh free of crossings, of degenerate and of
 * needle triangles, and of coincident vertices (fixed connectivity, moving points).
 *
 * A state X passes, against a reference state X0 that passes, where
 * - every triangle keeps a radius ratio (2 r_in / r_circ) of at least
 *   min(MinRadiusRatio, its ratio in X0);
 * - no two triangles that share no corner come closer than the clearance (a separating axis
 *   with that gap: conservative, so a pair it accepts is disjoint, and two distinct vertices
 *   never coincide);
 * - two triangles that share a corner meet only there, and two that share an edge only along
 *   it. Around each vertex, each label's closed fan of triangles (oriented out of the label)
 *   is first tested as a whole: if it projects one-to-one onto the plane of its mean normal,
 *   none of its pairs cross. Other pairs around the vertex are tested one by one.
 *
 * `Limit` moves each vertex from a passing state toward a proposed one as far as this allows:
 * a vertex of a failing triangle goes back half way, then a quarter, an eighth, and finally to
 * its passing position, and only what changed is tested again, until nothing fails. The result
 * is deterministic (the set of failing triangles does not depend on the thread count).
 */
#ifndef mmTriangleGuard_h
#define mmTriangleGuard_h

#include <cstdint>
#include <memory>
#include <vector>

namespace mm
{
struct TriangleGuardParameters
{
  double MinRadiusRatio = 0.1; ///< of every triangle (1: equilateral); 0 disables
  /// World units between triangles that share no corner; <= 0: 1e-6 of the mean edge length.
  double Clearance = 0;
};

struct TriangleGuardCounts
{
  int64_t Quality = 0;   ///< triangles below the radius-ratio bound
  int64_t Adjacent = 0;  ///< pairs sharing a corner or an edge that meet elsewhere
  int64_t Separated = 0; ///< pairs sharing no corner closer than the clearance
  int64_t HeldBack = 0;  ///< vertices not moved all the way (Limit only)
  int Rounds = 0;        ///< test rounds (Limit only)
  int64_t Total() const { return this->Quality + this->Adjacent + this->Separated; }
};

class TriangleGuard
{
public:
  /// `tris`: 3 point ids per triangle; `mats`: the two labels of each triangle (normal from
  /// mats[0] into mats[1]; any int32 values, e.g. -1 for the background). Both are referenced,
  /// not copied: they must outlive the guard.
  TriangleGuard(int64_t numPts, int64_t numTris, const int64_t* tris, const int32_t* mats,
    const TriangleGuardParameters& p);
  ~TriangleGuard();
  /// Every test on a whole state, quality against MinRadiusRatio itself.
  TriangleGuardCounts Check(const double* X);
  /**
   * Write into `x` the positions between `from` (which must pass) and `to` that pass (see the
   * file comment). Vertices that `to` does not move stay bitwise at `from`. `fraction`, if
   * given, receives per vertex how far it went (0..1).
   */
  TriangleGuardCounts Limit(
    const double* from, const double* to, double* x, std::vector<double>* fraction = nullptr);

private:
  struct Impl;
  std::unique_ptr<Impl> P;
};
}

#endif
