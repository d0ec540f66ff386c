// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file mmTetrahedralMesh.h
 * @brief Labelled tetrahedra inside a closed, intersection-free multi-material triangle mesh,
 * conforming to it: every input triangle is a face of the output, every tetrahedron lies in one
 * label, and each label's tetrahedra fill exactly the volume its surface encloses.
 *
 * The mesher is TetGen 1.5 (Hang Si, WIAS Berlin; AGPL v3), linked as a library and compiled
 * from its published source (Testing/fetch-tetgen.sh). The whole multi-material surface is one
 * piecewise linear complex: each interface triangle is one facet, so the two labels it
 * separates share it; every connected piece of every label (and every enclosed pocket of the
 * background) gets one region point inside it (mm::FindRegionPoints), whose label TetGen gives
 * to the tetrahedra of that region (-A). Without surface Steiner points (-Y, the default) the
 * boundary is kept exactly: TetGen adds points only in the interior, for the radius-edge bound
 * (-q) and the volume bounds (-a, global and per label).
 *
 * Method: H. Si, "TetGen, a Delaunay-based quality tetrahedral mesh generator", ACM TOMS 41(2),
 * 2015. This file is the project's own code; only the tetgen library is TetGen's.
 */
#ifndef mmTetrahedralMesh_h
#define mmTetrahedralMesh_h

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace mm
{
struct TetMeshParameters
{
  /// TetGen's -q: the largest circumradius / shortest edge ratio a refined tetrahedron may have
  /// (0: no quality refinement, only the constrained Delaunay tetrahedralization).
  double RadiusEdgeRatio = 2.0;
  /// The largest tetrahedron volume (0: none), in the mesh's units cubed.
  double MaxVolume = 0;
  /// Per label, a largest tetrahedron volume (smaller than MaxVolume to refine that label).
  std::vector<std::pair<int64_t, double>> LabelMaxVolumes;
  /// Whether TetGen may split surface triangles (off: every input triangle is kept).
  bool SurfaceSteinerPoints = false;
  /// Whether the enclosed pockets of the background are meshed too (labelled Background);
  /// otherwise they are left empty.
  bool MeshPockets = false;
  int64_t Background = 0;
  /// Each label meshed as its own complex (its triangles, the cavities it encloses as holes),
  /// the labels on the SMP threads at once, instead of the whole surface as one complex with a
  /// region point per piece. Both keep every input triangle; the interior points differ. Used
  /// only without SurfaceSteinerPoints (each label would split the shared triangles its own
  /// way) and MeshPockets (pockets are regions of the whole complex).
  bool ByLabel = true;
};

struct TetMesh
{
  std::vector<double> Points;  ///< 3 per point: the input's points first, in their order
  std::vector<int64_t> Tets;   ///< 4 per tetrahedron, positively oriented
  std::vector<int64_t> Labels; ///< 1 per tetrahedron
  int64_t Regions = 0;         ///< region points given to TetGen
};

/**
 * Mesh the labels of `tris` (3 ids each, wound out of pairs[0] into pairs[1]; pairs: 2 labels
 * per triangle) over `points` (3 doubles each). The surface must be closed, 2-manifold per
 * label and free of crossing triangles (the caller checks: TetGen refuses such input). Returns
 * an empty string, or what went wrong.
 */
std::string MeshLabelVolumes(const double* points, int64_t numPoints, const int64_t* tris,
  int64_t numTris, const int64_t* pairs, const TetMeshParameters& params, TetMesh& out);

/// TetGen's switches for these parameters (for the documentation and the comparison with the
/// tetgen program: the same string).
std::string TetGenSwitches(const TetMeshParameters& params);

/// Quality of one tetrahedron: circumradius / shortest edge, and its smallest and largest
/// dihedral angles in degrees; false when it is degenerate (zero volume).
bool TetQuality(
  const double a[3], const double b[3], const double c[3], const double d[3], double q[3]);
}

#endif
