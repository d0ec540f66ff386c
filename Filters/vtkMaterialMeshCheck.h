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
 * A simplex mesh (point-data BoundaryLabels, as from vtkTrianglesToSimplexMesh) gets one row
 * per label's sub-mesh instead: Label, Name, Vertices, Edges, Faces, VerticesNotDegree3 (not
 * exactly 3 neighbours in the sub-mesh), NonSimpleFaces, EdgesNotInTwoFaces, Components,
 * EulerCharacteristic, Genus, Area and Valid (1 when the sub-mesh is a pure 2-simplex mesh);
 * the field array SimplexMeshValidation names the first broken invariant of the whole mesh.
 *
 * @sa vtkMultiMaterialDualContouring vtkExtractMaterialSurfaces
 */
#ifndef vtkMaterialMeshCheck_h
#define vtkMaterialMeshCheck_h

#include "MultiMaterialMeshingFiltersModule.h"
#include "vtkTableAlgorithm.h"

#include <array>
#include <cstdint>
#include <map>
#include <vector>

class vtkPolyData;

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
  ///@{
  /**
   * Search the whole mesh for crossing triangle pairs, zero-area triangles and coincident
   * vertices with exact predicates (default on): adds the columns SelfCrossingPairs,
   * CrossingPairsWithOthers, ZeroAreaTriangles, CoincidentVertices and the field arrays
   * CrossingPairs, ZeroAreaTriangles, CoincidentVertices (whole-mesh totals).
   */
  vtkSetMacro(CheckIntersections, bool);
  vtkGetMacro(CheckIntersections, bool);
  vtkBooleanMacro(CheckIntersections, bool);
  ///@}

protected:
  vtkMaterialMeshCheck();
  ~vtkMaterialMeshCheck() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int CheckSimplexMesh(vtkPolyData* input, vtkTable* output);
  bool CountIntersections(const std::vector<double>& coords, const std::vector<int64_t>& tris,
    const std::vector<int64_t>& pairs, std::map<int64_t, std::array<int64_t, 4>>& faults,
    vtkTable* output);

  double BackgroundLabel = 0;
  bool CheckIntersections = true;

private:
  vtkMaterialMeshCheck(const vtkMaterialMeshCheck&) = delete;
  void operator=(const vtkMaterialMeshCheck&) = delete;
};

#endif
