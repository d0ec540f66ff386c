// SPDX-License-Identifier: BSD-3-Clause
// vtkSimplexMeshToTriangles: reads the simplex mesh (mmvtkSimplexMeshIO.h), runs
// mm::SimplexMeshToTriangles and writes triangles with cell data BoundaryLabels.
#include "vtkSimplexMeshToTriangles.h"

#include "mmvtkSimplexMeshIO.h"

#include "mmvtkFilterOpening.h"
#include "mmvtkMPI.h"

#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkSimplexMeshToTriangles);

vtkSimplexMeshToTriangles::vtkSimplexMeshToTriangles() = default;
vtkSimplexMeshToTriangles::~vtkSimplexMeshToTriangles() = default;

int vtkSimplexMeshToTriangles::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  mmvtk::PropertyCheck check;
  check
    .Choice(
      "VertexPlacement", this->VertexPlacement, { "Centroid", "Shape Preserving", "Automatic" })
    .Label("BackgroundLabel", this->BackgroundLabel);
  const mmvtk::MeshFilterOpening opening(this, check, input);
  mm::SimplexMesh mesh;
  if (!opening.Ok() || !opening.ReadSimplex(static_cast<int64_t>(this->BackgroundLabel), mesh))
  {
    return 0;
  }
  input = opening.Input();
  std::string error;
  this->UpdateProgress(0.3);
  std::vector<double> points;
  std::vector<int64_t> tris;
  // Automatic: the placement the mesh's geometry was guarded in, if it says so.
  int placement = this->VertexPlacement;
  if (placement == 2)
  {
    vtkDataArray* guarded = input->GetFieldData()->GetArray("GuardedPlacement");
    placement = guarded && guarded->GetNumberOfTuples() == 1 && guarded->GetTuple1(0) == 0 ? 0 : 1;
  }
  error = mm::SimplexMeshToTriangles(mesh, -1, points, tris,
    placement == 0 ? mm::SimplexPlacement::Centroid : mm::SimplexPlacement::ShapePreserving);
  if (!error.empty())
  {
    vtkErrorMacro(<< "The simplex mesh cannot be converted: " << error << ".");
    return 0;
  }
  if (this->CheckAbort())
  {
    return 1;
  }
  this->UpdateProgress(0.8);
  // Drop point ids no face refers to, keeping the order.
  const int64_t numIds = static_cast<int64_t>(points.size() / 3);
  std::vector<int64_t> id(numIds, -1);
  for (int64_t src : mesh.FaceSource)
    id[src] = 0;
  int64_t n = 0;
  for (int64_t p = 0; p < numIds; ++p)
    if (id[p] == 0)
      id[p] = n++;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(n);
  for (int64_t p = 0; p < numIds; ++p)
    if (id[p] >= 0)
      pts->SetPoint(id[p], &points[3 * p]);
  output->SetPoints(pts);
  const vtkIdType nt = static_cast<vtkIdType>(tris.size() / 3);
  vtkNew<vtkIdTypeArray> offsets, conn;
  offsets->SetNumberOfValues(nt + 1);
  conn->SetNumberOfValues(3 * nt);
  for (vtkIdType t = 0; t <= nt; ++t)
    offsets->SetValue(t, 3 * t);
  for (vtkIdType i = 0; i < 3 * nt; ++i)
    conn->SetValue(i, static_cast<vtkIdType>(id[tris[i]]));
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, conn);
  output->SetPolys(polys);
  auto labels =
    mmvtk::NewLabelArray(input->GetPointData()->GetArray("BoundaryLabels"), "BoundaryLabels", nt);
  for (vtkIdType t = 0; t < nt; ++t)
  {
    labels->SetComponent(t, 0, static_cast<double>(mesh.Pairs[2 * t]));
    labels->SetComponent(t, 1, static_cast<double>(mesh.Pairs[2 * t + 1]));
  }
  output->GetCellData()->AddArray(labels);
  output->GetFieldData()->PassData(input->GetFieldData());
  opening.Distributed().Share(output);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkSimplexMeshToTriangles::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "VertexPlacement: " << this->VertexPlacement << "\n";
  os << indent << "BackgroundLabel: " << this->BackgroundLabel << "\n";
}
