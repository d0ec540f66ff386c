// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file mmSurfaceSmoothing.h
 * @brief Staircase removal on a multi-material triangle mesh that keeps interfaces, junction
 * curves, every material's volume, and every vertex within a voxel of its input position.
 *
 * Only positions change; the triangles, and so closedness, manifoldness and the shared
 * interfaces, are those of the input. The passes:
 *
 * 1. **Low-pass filter** (Taubin, Zhang, Golub 1996, "Optimal surface smoothing as filter
 *    design"; LowPass): x' = sum_k c_k T_k(Y) x, with Y = (I + W)/2, W the umbrella average over
 *    a vertex's stencil and T_k the Chebyshev polynomials, evaluated by the recurrence
 *    T_{k+1} = 2 Y T_k - T_{k-1}. The coefficients are a Hamming-windowed ideal low-pass in
 *    theta = acos(1 - k/2) with cut-off theta_pb + sigma, sigma the smallest offset >= 0 at
 *    which the response at the pass band k_pb is exactly 1 (so the pass band is not damped).
 *    Stencils (BuildStencils): an interface vertex (two labels around it) averages all its edge
 *    neighbours; a junction vertex (an edge shared by three or more triangles at it) averages its
 *    neighbours along those junction edges, so a curve is smoothed as a curve and never pulled
 *    into a sheet (where curves meet or branch, the point follows all its curves); a vertex with
 *    three or more labels but no curve to follow (a curve's end, labels that touch only there)
 *    averages all its neighbours: a fixed vertex there would stay a spike of the staircase.
 *    Only open-boundary vertices are fixed. The default degree is 10: on real atlases more
 *    degrees shrink the touching structures further, the guard then holds more vertices back
 *    near junction curves, and those leave creases (CIT168's median crease fraction 2.0 % at
 *    degree 10, 2.2 % at 15, 2.7 % at 20, 13.9 % for the previous Dual Cell at 40).
 * 2. **Volume restoration** (VolumeRestoration; to the input mesh's volumes, or to given
 *    targets such as the labels' voxel volumes): with V_m the volume enclosed by material m's
 *    closed surface and g_v^m = dV_m/dx_v = (1/3) * (sum of the outward area vectors of m's
 *    triangles at v), every movable vertex moves by d_v = sum_m p_m g_v^m / A_v (A_v its area),
 *    with the "pressures" p solving G p = V_target - V, G_ab = sum_v g_v^a . g_v^b / A_v (a
 *    small dense SPD system, one unknown per closed non-background material). A shared vertex
 *    feels the pressure difference of the two materials. The first VolumeIterations / 2 steps
 *    low-pass the displacement field d over the stencils (5 Jacobi sweeps) before applying it, so
 *    that a surface inflates evenly (next to a junction curve the vertices' own gradients differ
 *    from their neighbours'); up to VolumeIterations exact Newton steps follow.
 * 3. **Constraint** after the filter and after every restoration step: each vertex clamped to
 *    a ball of MaxVoxels around its input position in the label grid's index space
 *    (VoxelDistance, the default: the output stays within a voxel of the contour), to its dual
 *    cell (the grid cube, between 8 label samples, that holds its input position; exact for any
 *    origin, spacing and direction; a vertex that lies on a cube face, as thin structures give,
 *    may use both cubes of that face), or to a ball of MaxDistance world units.
 * 4. **Guard** (on by default; mmTriangleGuard.h): each vertex goes only as far along its move
 *    as keeps every pair of triangles apart (except at shared corners and edges), distinct
 *    vertices apart and every triangle's radius ratio at least min(MinRadiusRatio, its ratio
 *    in the input). Where it held vertices back, the others restore the volumes again, each
 *    step guarded the same way; when the same vertices are held again, they are frozen and the
 *    rest restore the volumes around them. An input without crossings gives an output without
 *    crossings.
 *
 * Deterministic: every per-vertex update reads fixed inputs; sums across vertices run in
 * index order, so the result does not depend on the thread count.
 */
#ifndef mmSurfaceSmoothing_h
#define mmSurfaceSmoothing_h

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace mm
{
struct SmoothingParameters
{
  enum ConstraintKind
  {
    NoConstraint = 0,
    DualCell = 1,
    Distance = 2,
    VoxelDistance = 3
  };
  int Iterations = 10;    ///< degree of the Chebyshev filter (>= 1)
  double PassBand = 0.01; ///< k_pb in (0, 2)
  bool PreserveVolume = true;
  int Constraint = VoxelDistance;
  double MaxDistance = 0.5; ///< world units, for Distance
  double MaxVoxels = 1.0;   ///< index-space units (voxels), for VoxelDistance
  /// Index -> world of the label samples (3 rows of 4), for DualCell and VoxelDistance.
  double IndexToWorld[12] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0 };
  bool SmoothJunctionCurves = true; ///< else junction-curve vertices are fixed too
  int VolumeIterations = 20;
  /// Per material: the volume to restore; empty, or NaN entries: the input mesh's volume.
  std::vector<double> TargetVolumes;
  /// Hold vertices back where their move would make triangles cross, vertices coincide or a
  /// triangle's radius ratio fall below min(MinRadiusRatio, its input ratio) (mmTriangleGuard).
  bool Guard = true;
  double MinRadiusRatio = 0.1;
};

struct SmoothingResult
{
  int64_t InterfaceVertices = 0, CurveVertices = 0, FixedVertices = 0;
  int64_t ConstrainedVertices = 0; ///< vertices the constraint held back at the end
  int64_t FlippedTriangles = 0;    ///< triangles whose normal turned by 90 degrees or more
  int64_t GuardFaults = 0;         ///< failing tests of the unguarded result (Guard on)
  int64_t HeldBackVertices = 0;    ///< vertices the guard did not let move all the way
  double MaxDisplacement = 0, RmsDisplacement = 0;
  double Sigma = 0; ///< the filter's cut-off offset
  /// Per material (index into the caller's numbering): closed (volume kept) and volumes.
  std::vector<char> Closed;
  std::vector<double> VolumeBefore, VolumeAfter;
};

/// Filter coefficients c_0..c_n and the offset sigma (see the file comment).
double WindowedSincCoefficients(int n, double passBand, std::vector<double>& c);

/**
 * Smooth `numPts` points `in` (xyz) of `numTris` triangles `tris` (3 ids each) whose sides
 * are the materials `mats` (2 per triangle, 0..numMaterials-1, or -1 for the background;
 * the winding's normal points from mats[0] into mats[1]). Writes `out` (may not alias `in`).
 * Returns an empty string, or a message naming the problem. `progress(f)` is called with
 * f in [0, 1]; returning false aborts (the message is then "aborted").
 */
std::string SmoothMaterialSurface(int64_t numPts, const double* in, int64_t numTris,
  const int64_t* tris, const int32_t* mats, int numMaterials, const SmoothingParameters& params,
  double* out, SmoothingResult* result, const std::function<bool(double)>& progress = {});
}

#endif
