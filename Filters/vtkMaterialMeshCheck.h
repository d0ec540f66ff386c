// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkMaterialMeshCheck
 * @brief per-label topology and quality table of a multi-material triangle mesh
 *
 * Input: a vtkPolyData of triangles with a 2-component cell array "BoundaryLabels" (the
 * output of vtkMultiMaterialDualContouring, or any mesh in vtkSurfaceNets3D's convention).
 * Output: a vtkTable with one row per label other than the background: Label, Name (from the
 * field arrays "LabelValues"/"LabelNames" when present), Triangles, Points, BoundaryEdges,
 * NonManifoldEdges, NonManifoldVertices, Oriented, Components, EulerCharacteristic, Genus,
 * Volume, Area, MinRadiusRatio and PoorTriangles (radius ratio 2 r_in / r_circ < 0.2).
 * A label's surface is every triangle whose BoundaryLabels hold it, flipped where it is
 * component 1; a correct multi-material mesh has 0 boundary and non-manifold counts, Oriented
 * 1 and a positive Volume for every label.
 *
 * @sa vtkMultiMaterialDualContouring vtkExtractMaterialSurfaces
 */
#ifndef vtkMaterialMeshCheck_h
#define vtkMaterialMeshCheck_h

#include "MultiMaterialMeshingFiltersModule.h"
#include "vtkTableAlgorithm.h"

class MULTIMATERIALMESHINGFILTERS_EXPORT vtkMaterialMeshCheck : public vtkTableAlgorithm
{
public:
  static vtkMaterialMeshCheck* New();
  vtkTypeMacro(vtkMaterialMeshCheck, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The background label (default 0), which gets no row.
  vtkSetMacro(BackgroundLabel, double);
  vtkGetMacro(BackgroundLabel, double);
  ///@}

protected:
  vtkMaterialMeshCheck();
  ~vtkMaterialMeshCheck() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double BackgroundLabel = 0;

private:
  vtkMaterialMeshCheck(const vtkMaterialMeshCheck&) = delete;
  void operator=(const vtkMaterialMeshCheck&) = delete;
};

#endif
