// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file mmDualGuard.h
 * @brief Keeps a moving multi-material simplex mesh's triangle dual free of crossings and of
 * degenerate triangles (collision detection and response between and within the sub-meshes).
 *
 * The geometry guarded is the triangle dual with centroid placement (SimplexPlacement::
 * Centroid): one triangle per simplex vertex, its corners at the centroids of the simplex
 * faces dual to the triangle-mesh vertices. A proposed move (old, valid positions -> new
 * positions) is accepted where, at the new positions,
 * - every triangle whose corners moved keeps a radius ratio of at least
 *   min(MinRadiusRatio, its ratio before);
 * - no two triangles that share no corner come closer than Clearance (proved by a separating
 *   axis with that gap: conservative, so a pair it accepts is disjoint);
 * - two triangles that share one corner meet only there and two that share an edge only along
 *   it (separating planes through the shared corner; the two half-planes at the edge apart by
 *   more than a small angle). Around each triangle-mesh vertex, each label's fan of triangles
 *   is first tested as a whole: if it projects one-to-one onto the plane of its mean normal,
 *   no two of its triangles cross and its pairs need no test.
 * - no triangle turns by 90 degrees or more, and no closed piece of a label's surface changes
 *   the sign of its volume (a step that point-reflects a small pocket keeps every normal and
 *   crosses nothing at its end).
 * Where a test fails, the simplex vertices that place the offending triangles' moved corners
 * are put back at their old positions, and the test is repeated on what changed, until none
 * fails (at worst everything is put back: the old state). The old state must pass the same
 * tests (a contouring output and its dual do).
 */
#ifndef mmDualGuard_h
#define mmDualGuard_h

#include "mmSimplexMesh.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace mm
{
namespace detail
{
struct SurfacePieces;
}
struct GuardParameters
{
  double MinRadiusRatio = 0.1; ///< 2 r_in / r_circ of every dual triangle (1: equilateral)
  double Clearance = 1e-3;     ///< world units between triangles that share no corner
};

struct GuardCounts
{
  int64_t Quality = 0;   ///< triangles below the radius ratio
  int64_t Fans = 0;      ///< adjacent pairs (one shared corner or edge) that cross
  int64_t Separated = 0; ///< pairs sharing no corner closer than the clearance (or crossing)
  int64_t PutBack = 0;   ///< simplex vertices put back (Apply only)
  int Rounds = 0;        ///< test rounds (Apply only)
  int64_t Total() const { return Quality + Fans + Separated; }
};

class DualGuard
{
public:
  DualGuard(const SimplexMesh& mesh, const GuardParameters& p);
  ~DualGuard();
  /// An empty string, or why the mesh has no triangle dual to guard.
  const std::string& Error() const { return this->Problem; }
  /// The dual's corner positions (3 per triangle-mesh vertex) for simplex positions P.
  void Place(const std::vector<double>& P, std::vector<double>& Q) const;
  /**
   * Accept as much of the move from `previous` (which must pass) to `proposed` as passes:
   * simplex vertices whose move fails are reset in `proposed` to `previous`.
   */
  GuardCounts Apply(const std::vector<double>& previous, std::vector<double>& proposed);
  /// Every test on a whole state (all triangles treated as moved); for checks and tests.
  GuardCounts Check(const std::vector<double>& P);
  /// The dual's triangles: 3 triangle-mesh vertex ids per simplex vertex (slot 0 outward).
  const std::vector<int64_t>& Triangles() const { return this->Tris; }
  int64_t NumberOfCorners() const { return this->NumCorners; }
  /// The smallest radius ratio of the dual's triangles per label (sorted labels).
  std::vector<std::pair<int64_t, double>> MinRadiusRatios(const std::vector<double>& P) const;

private:
  struct Grid;
  /// Tests the triangles marked in `test` (against all) and marks in `bad` (per triangle) the
  /// moved triangles (`moved` per triangle) of the failing tests.
  GuardCounts Test(const std::vector<double>& Qold, const std::vector<double>& Qnew,
    const std::vector<unsigned char>& moved, const std::vector<unsigned char>& test,
    std::vector<unsigned char>& bad);

  const SimplexMesh& Mesh;
  GuardParameters Params;
  std::string Problem;
  int64_t NumCorners = 0;
  std::vector<int64_t> Tris;
  std::vector<int64_t> CornerOffsets, CornerVerts;   ///< simplex vertices that place a corner
  std::vector<int64_t> CornerTriOffsets, CornerTris; ///< triangles around a corner
  std::vector<int64_t> CrossPairs; ///< adjacent triangle pairs in no common face (junctions)
  std::vector<double> Qold, Qnew;
  std::unique_ptr<Grid> Cells; ///< the broad phase, kept between calls (its buffers)
  std::unique_ptr<detail::SurfacePieces> Pieces; ///< closed pieces of every label's dual
};
}

#endif
