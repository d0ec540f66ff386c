// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkMultiMaterialSurfaceSmoothing
 * @brief removes the staircase of a multi-material contour while keeping interfaces,
 * junction curves, every material's volume and every vertex within a voxel of its input
 *
 * Input: a labelled triangle mesh (cell array "BoundaryLabels", e.g. the output of
 * vtkMultiMaterialDualContouring) or a single-material triangle mesh (no BoundaryLabels).
 * Output: the same triangles and arrays with new point positions, plus the point array
 * "SmoothingDisplacement" (distance moved) and the field arrays "SmoothingLabels",
 * "SmoothingVolumeBefore", "SmoothingVolumeAfter" (per label).
 *
 * Only positions change, so every material's surface stays closed, 2-manifold and
 * oriented as it was, and interfaces stay shared (one vertex serves every material). The
 * method (Filters/Core/mmSurfaceSmoothing.h): a windowed-sinc low-pass filter of degree
 * NumberOfIterations and pass band PassBand (Taubin, Zhang and Golub 1996; Slicer's
 * settings are 20 and 0.01) whose stencils respect the label structure (interface vertices
 * average their neighbours, junction-curve vertices their neighbours along the curves, the
 * ends of curves and the points where labels touch all their neighbours); then, with
 * PreserveVolume on, every material's enclosed volume restored exactly by a pressure per
 * material; and after each step every vertex clamped to a ball of MaxVoxelDistance voxels
 * around its input position (Constraint VOXEL_DISTANCE, the default, measured in the label
 * grid's index space, read from the field array "DualCellGrid" that
 * vtkMultiMaterialDualContouring writes), to its dual cell (DUAL_CELL: the grid cube between
 * 8 label samples that holds its input position) or to a ball of MaxDistance world units
 * (DISTANCE).
 *
 * @sa vtkMultiMaterialDualContouring vtkWindowedSincPolyDataFilter
 */
#ifndef vtkMultiMaterialSurfaceSmoothing_h
#define vtkMultiMaterialSurfaceSmoothing_h

#include "MultiMaterialMeshingFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <cstdint>
#include <vector>

namespace mm
{
struct SmoothingParameters;
}

class MULTIMATERIALMESHINGFILTERS_EXPORT vtkMultiMaterialSurfaceSmoothing
  : public vtkPolyDataAlgorithm
{
public:
  static vtkMultiMaterialSurfaceSmoothing* New();
  vtkTypeMacro(vtkMultiMaterialSurfaceSmoothing, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Constraints
  {
    NONE = 0,
    DUAL_CELL = 1,
    DISTANCE = 2,
    VOXEL_DISTANCE = 3
  };

  ///@{
  /// Degree of the low-pass filter (default 10, at least 1).
  vtkSetMacro(NumberOfIterations, int);
  vtkGetMacro(NumberOfIterations, int);
  ///@}
  ///@{
  /// Pass band k_pb in (0, 2) (default 0.01; larger keeps more detail).
  vtkSetMacro(PassBand, double);
  vtkGetMacro(PassBand, double);
  ///@}
  ///@{
  /// Restore every closed material's volume exactly (default on).
  vtkSetMacro(PreserveVolume, bool);
  vtkGetMacro(PreserveVolume, bool);
  vtkBooleanMacro(PreserveVolume, bool);
  ///@}
  enum VolumeTargets
  {
    INPUT_MESH = 0,
    LABEL_VOXELS = 1
  };
  ///@{
  /**
   * The volume each material is restored to (with PreserveVolume): INPUT_MESH (default, the
   * input surface's own volume: smoothing neither shrinks nor grows anything) or LABEL_VOXELS
   * (voxel count x voxel volume, from the field arrays LabelVoxelValues / LabelVoxelCounts /
   * DualCellGrid of vtkMultiMaterialDualContouring: corrects the contour's corner cutting, an
   * unbiased estimate for large smooth structures, but grows thin ones).
   */
  vtkSetMacro(VolumeTarget, int);
  vtkGetMacro(VolumeTarget, int);
  ///@}
  ///@{
  /// Where a vertex may go (default VOXEL_DISTANCE).
  vtkSetMacro(Constraint, int);
  vtkGetMacro(Constraint, int);
  ///@}
  ///@{
  /// Radius of the DISTANCE constraint in world units (default 0.5).
  vtkSetMacro(MaxDistance, double);
  vtkGetMacro(MaxDistance, double);
  ///@}
  ///@{
  /// Radius of the VOXEL_DISTANCE constraint in voxels (index space; default 1).
  vtkSetMacro(MaxVoxelDistance, double);
  vtkGetMacro(MaxVoxelDistance, double);
  ///@}
  ///@{
  /// Smooth junction curves along themselves (default on); off keeps them fixed.
  vtkSetMacro(SmoothJunctionCurves, bool);
  vtkGetMacro(SmoothJunctionCurves, bool);
  vtkBooleanMacro(SmoothJunctionCurves, bool);
  ///@}
  ///@{
  /**
   * Hold vertices back where their move would make two triangles cross, two vertices
   * coincide or a triangle's radius ratio fall below min(MinRadiusRatio, its input ratio)
   * (default on): an input without crossings gives an output without crossings.
   */
  vtkSetMacro(PreventIntersections, bool);
  vtkGetMacro(PreventIntersections, bool);
  vtkBooleanMacro(PreventIntersections, bool);
  ///@}
  ///@{
  /// The radius ratio (2 r_in / r_circ) no triangle falls below (default 0.1; 0 to 0.5).
  vtkSetMacro(MinRadiusRatio, double);
  vtkGetMacro(MinRadiusRatio, double);
  ///@}
  ///@{
  /// The background label (default 0): its volume is not constrained.
  vtkSetMacro(BackgroundLabel, double);
  vtkGetMacro(BackgroundLabel, double);
  ///@}

protected:
  vtkMultiMaterialSurfaceSmoothing();
  ~vtkMultiMaterialSurfaceSmoothing() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfIterations = 10;
  double PassBand = 0.01;
  bool PreserveVolume = true;
  int VolumeTarget = INPUT_MESH;
  int Constraint = VOXEL_DISTANCE;
  double MaxDistance = 0.5;
  double MaxVoxelDistance = 1.0;
  bool SmoothJunctionCurves = true;
  double BackgroundLabel = 0;
  bool PreventIntersections = true;
  double MinRadiusRatio = 0.1;

private:
  vtkMultiMaterialSurfaceSmoothing(const vtkMultiMaterialSurfaceSmoothing&) = delete;
  void operator=(const vtkMultiMaterialSurfaceSmoothing&) = delete;
  bool CoreParameters(
    vtkPolyData* input, const std::vector<int64_t>& values, mm::SmoothingParameters& p);
};

#endif
