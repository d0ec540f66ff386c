// SPDX-License-Identifier: BSD-3-Clause
// vtkTrianglesToSimplexMesh: reads the labelled triangles, runs mm::BuildSimplexMesh
// (Core/mmSimplexMesh.h) and writes the dual as polygons (mmvtkSimplexMeshIO.h).
#include "vtkTrianglesToSimplexMesh.h"

#include "mmvtkFilterOpening.h"
#include "mmvtkMPI.h"
#include "mmvtkMeshInput.h"
#include "mmvtkSimplexMeshIO.h"

#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkTrianglesToSimplexMesh);

vtkTrianglesToSimplexMesh::vtkTrianglesToSimplexMesh() = default;
vtkTrianglesToSimplexMesh::~vtkTrianglesToSimplexMesh() = default;

int vtkTrianglesToSimplexMesh::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  mmvtk::PropertyCheck check;
  check.Choice("VertexPlacement", this->VertexPlacement, { "Centroid", "Shape Preserving" })
    .Label("BackgroundLabel", this->BackgroundLabel);
  const mmvtk::MeshFilterOpening opening(this, check, input,
    "Give it a closed triangle mesh, e.g. the output of Multi-Material Dual Contouring.");
  if (!opening.Ok())
  {
    return 0;
  }
  input = opening.Input();
  const int64_t bg = static_cast<int64_t>(this->BackgroundLabel);
  vtkDataArray* labelArray = input->GetCellData()->GetArray("BoundaryLabels");
  std::vector<int64_t> tris, pairs;
  bool reversed = false;
  if (!opening.ReadTriangles(bg, tris, pairs, &reversed))
  {
    return 0;
  }
  this->UpdateProgress(0.1);
  std::vector<double> coords;
  mmvtk::ReadPoints(input, coords);
  for (int64_t id : tris)
  {
    if (id < 0 || id >= input->GetNumberOfPoints())
    {
      vtkErrorMacro(<< "A triangle refers to point " << id << " of " << input->GetNumberOfPoints()
                    << ".");
      return 0;
    }
  }
  mm::SimplexMesh mesh;
  std::string error = mm::BuildSimplexMesh(coords.data(), tris.data(),
    static_cast<int64_t>(pairs.size() / 2), pairs.data(), bg, mesh,
    this->VertexPlacement == CENTROID ? mm::SimplexPlacement::Centroid
                                      : mm::SimplexPlacement::ShapePreserving);
  if (!error.empty())
  {
    vtkErrorMacro(<< error
                  << (labelArray ? " Every label's surface must be closed and 2-manifold "
                                   "(check it with Material Mesh Check)."
                                 : " Without the cell array BoundaryLabels the mesh is taken "
                                   "as one material, which must be closed and 2-manifold; a "
                                   "multi-material mesh needs its BoundaryLabels."));
    return 0;
  }
  this->UpdateProgress(0.8);
  if (this->CheckAbort())
  {
    return 1;
  }
  mmvtk::WriteSimplexMesh(mesh, labelArray, output);
  output->GetFieldData()->PassData(input->GetFieldData());
  opening.Distributed().Share(output);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkTrianglesToSimplexMesh::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "VertexPlacement: " << this->VertexPlacement << "\n";
  os << indent << "BackgroundLabel: " << this->BackgroundLabel << "\n";
}
