// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file mmMeshCheck.h
 * @brief Per-label topology and quality of a multi-material triangle mesh.
 *
 * Input: triangles with a label pair each (the BoundaryLabels convention: the triangle's
 * normal points from region [0] into region [1]). The surface of label L is every triangle
 * whose pair holds L, flipped where L is the second component, so that a correct mesh gives
 * every label a closed, 2-manifold, outward-oriented surface.
 *
 * Checks per label: boundary edges (used once), non-manifold edges (used 3+ times),
 * non-manifold vertices (link not a single cycle or path), orientation (every 2-use edge
 * traversed once each way), vertex-connected components, Euler characteristic V - E + F,
 * genus (2C - chi) / 2, enclosed volume (divergence theorem), area, the radius ratio
 * 2 r_in / r_circ (1 for equilateral; "poor" below 0.2; minimum, 5th percentile, median) and
 * the interior dihedral angle at the edges (minimum, 5th percentile, maximum) and the share of
 * crease edges (normals more than CreaseAngle apart).
 */
#ifndef mmMeshCheck_h
#define mmMeshCheck_h

#include <cstdint>
#include <vector>

namespace mm
{
/// The normal angle (degrees) above which an edge counts as a crease (LabelSurfaceStats):
/// a dual contour's staircase has 90 degree steps, a smooth surface of a few voxels' radius
/// sampled at one vertex per voxel stays below 30 degrees.
constexpr double CreaseAngle = 40.0;

struct LabelSurfaceStats
{
  int64_t Label = 0;
  int64_t Triangles = 0;
  int64_t Points = 0;
  int64_t Edges = 0;
  int64_t BoundaryEdges = 0;
  int64_t NonManifoldEdges = 0;
  int64_t NonManifoldVertices = 0;
  int64_t MisorientedEdges = 0; ///< 2-use edges traversed twice in the same direction
  bool Oriented = true;
  int64_t Components = 0;
  int64_t EulerCharacteristic = 0;
  double Genus = 0;
  double Volume = 0;
  double Area = 0;
  double MinRadiusRatio = 1;
  int64_t PoorTriangles = 0;
  int64_t DegenerateTriangles = 0; ///< triangles using a vertex twice
  /// Distributions for simulation meshing: the radius ratio's 5th percentile and median, and
  /// the interior dihedral angle (degrees, 180 flat, below at convex and above at concave
  /// edges) at the 2-use oriented edges: its minimum, 5th percentile and maximum.
  double RadiusRatioP05 = 1, MedianRadiusRatio = 1;
  double MinDihedralAngle = 180, DihedralAngleP05 = 180, MaxDihedralAngle = 180;
  /// Creases: the edges inside one interface patch (2-use oriented edges whose two triangles
  /// have the same label on their other side; junction-curve edges, where a crease belongs,
  /// are left out) whose two triangles' normals differ by more than CreaseAngle degrees
  /// (|180 - dihedral| > CreaseAngle), and their share of the patch edges.
  int64_t CreaseEdges = 0;
  double CreaseFraction = 0;

  bool ClosedManifold() const
  {
    return BoundaryEdges == 0 && NonManifoldEdges == 0 && NonManifoldVertices == 0 &&
      DegenerateTriangles == 0;
  }
};

/**
 * Analyse every label found in `pairs` except `background`. `points` holds 3 coordinates per
 * point (PointT float or double), `tris` 3 point ids per triangle, `pairs` 2 labels per
 * triangle. Labels come back sorted ascending. Threads through vtkSMPTools over labels.
 */
template <typename PointT>
std::vector<LabelSurfaceStats> AnalyzeLabelSurfaces(const PointT* points, int64_t numPoints,
  const int64_t* tris, int64_t numTris, const int64_t* pairs, int64_t background);

/// Radius ratio 2 r_in / r_circ of a triangle; 0 for a degenerate one.
double RadiusRatio(const double a[3], const double b[3], const double c[3]);

/// The enclosed volume of one label's surface (positive when outward) and whether it is closed
/// (every edge used an even number of times by the label's triangles).
struct LabelWinding
{
  int64_t Label;
  double Volume;
  bool Closed;
};

/**
 * The winding of every label but `background`: triangle t (corners tris[3t..3t+2], points
 * x,y,z) separates pairs[2t] (the side its normal leaves) from pairs[2t+1]. Sorted by label.
 */
std::vector<LabelWinding> LabelWindings(const double* points, int64_t numTris, const int64_t* tris,
  const int64_t* pairs, int64_t background);

/// Number of triangles that appear more than once (same vertex set, any order).
int64_t CountDuplicateTriangles(const int64_t* tris, int64_t numTris);
}

#endif
