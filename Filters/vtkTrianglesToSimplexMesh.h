// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTrianglesToSimplexMesh
 * @brief the multi-material 2-simplex mesh dual to a labelled triangle mesh
 *
 * Input: a closed triangle mesh, either multi-material (a 2-component cell array
 * "BoundaryLabels", e.g. the output of vtkMultiMaterialDualContouring; every label's surface
 * closed and 2-manifold) or one material (no BoundaryLabels: the mesh is label 1 against
 * background 0, oriented as given).
 *
 * Output: vtkPolyData of polygons. One vertex per triangle (same index; point data
 * "BoundaryLabels" = the triangle's pair); one face per (triangle-mesh vertex, label): the
 * cycle of the label's triangles around the vertex, counter-clockwise seen from outside the
 * label; a face on an interface between two labels is stored once. Cell data "FaceLabels"
 * ((m, n) shared, (m, background) one label) and "SourcePointIds" (the triangle-mesh vertex
 * each face is dual to). Every label's sub-mesh is a pure 2-simplex mesh (each vertex has
 * exactly 3 neighbours in it) with the vertices, edges and faces of that label's triangle
 * surface counted as faces, edges and vertices (same Euler characteristic).
 *
 * VertexPlacement: ShapePreserving (default; the average of the centroid and the
 * Galdames-Jaillet tangent-plane optimum, so a round trip does not shrink the shape) or
 * Centroid (the triangle centroid, as ITK and the original code do).
 *
 * @sa vtkSimplexMeshToTriangles vtkSimplexTopologyOperator
 */
#ifndef vtkTrianglesToSimplexMesh_h
#define vtkTrianglesToSimplexMesh_h

#include "MultiMaterialMeshingFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

class MULTIMATERIALMESHINGFILTERS_EXPORT vtkTrianglesToSimplexMesh : public vtkPolyDataAlgorithm
{
public:
  static vtkTrianglesToSimplexMesh* New();
  vtkTypeMacro(vtkTrianglesToSimplexMesh, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Placements
  {
    CENTROID = 0,
    SHAPE_PRESERVING = 1
  };
  ///@{
  /// Where the simplex vertices go (default SHAPE_PRESERVING).
  vtkSetMacro(VertexPlacement, int);
  vtkGetMacro(VertexPlacement, int);
  ///@}

  ///@{
  /// The background label (default 0): it has no sub-mesh.
  vtkSetMacro(BackgroundLabel, double);
  vtkGetMacro(BackgroundLabel, double);
  ///@}

protected:
  vtkTrianglesToSimplexMesh();
  ~vtkTrianglesToSimplexMesh() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int VertexPlacement = SHAPE_PRESERVING;
  double BackgroundLabel = 0;

private:
  vtkTrianglesToSimplexMesh(const vtkTrianglesToSimplexMesh&) = delete;
  void operator=(const vtkTrianglesToSimplexMesh&) = delete;
};

#endif
