// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkSimplexMeshToTriangles
 * @brief the labelled triangle mesh dual to a multi-material 2-simplex mesh
 *
 * Input: a simplex mesh as written by vtkTrianglesToSimplexMesh (polygons; point data
 * "BoundaryLabels"; cell data "FaceLabels" and "SourcePointIds", derived when missing).
 * Output: one triangle per simplex vertex (same index), with cell data "BoundaryLabels" (the
 * vertex's pair; the triangle wound counter-clockwise seen from the region of component 0's
 * outside, i.e. its normal points from component 0 into component 1); one point per
 * triangle-mesh vertex (SourcePointIds), so converting back the unmodified output of
 * vtkTrianglesToSimplexMesh gives the original triangles with the original point ids. Point
 * ids no face refers to any more (after topology operators) are dropped, keeping the order.
 *
 * VertexPlacement: ShapePreserving (the average of the face centroid and the tangent-plane
 * optimum of the face's vertices, then two refinements so that converting the triangles again
 * reproduces the simplex vertices), Centroid (the face centroid), or Automatic (default):
 * Centroid for a mesh whose field data says that geometry was guarded against crossings
 * ("GuardedPlacement" = 0, written by vtkMultiMaterialSimplexDeformation), else
 * ShapePreserving.
 *
 * @sa vtkTrianglesToSimplexMesh
 */
#ifndef vtkSimplexMeshToTriangles_h
#define vtkSimplexMeshToTriangles_h

#include "MultiMaterialMeshingFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

class MULTIMATERIALMESHINGFILTERS_EXPORT vtkSimplexMeshToTriangles : public vtkPolyDataAlgorithm
{
public:
  static vtkSimplexMeshToTriangles* New();
  vtkTypeMacro(vtkSimplexMeshToTriangles, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// 0 centroid, 1 shape-preserving, 2 automatic (default).
  vtkSetMacro(VertexPlacement, int);
  vtkGetMacro(VertexPlacement, int);
  ///@}

  ///@{
  /// The background label (default 0).
  vtkSetMacro(BackgroundLabel, double);
  vtkGetMacro(BackgroundLabel, double);
  ///@}

protected:
  vtkSimplexMeshToTriangles();
  ~vtkSimplexMeshToTriangles() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int VertexPlacement = 2;
  double BackgroundLabel = 0;

private:
  vtkSimplexMeshToTriangles(const vtkSimplexMeshToTriangles&) = delete;
  void operator=(const vtkSimplexMeshToTriangles&) = delete;
};

#endif
