// SPDX-License-Identifier: BSD-3-Clause
// The opening every labelled-mesh filter's RequestData shares (see the header).
#include "mmvtkFilterOpening.h"

#include "mmvtkMeshInput.h"
#include "mmvtkSimplexMeshIO.h"

#include <vtkAlgorithm.h>
#include <vtkPolyData.h>

namespace mmvtk
{
MeshFilterOpening::MeshFilterOpening(
  vtkAlgorithm* self, const PropertyCheck& check, vtkPolyData* piece, const char* noTriangles)
  : Self(self)
{
  if (check.Failed())
  {
    vtkErrorWithObjectMacro(self, << check.GetMessage());
    return;
  }
  this->Gather.reset(new DistributedMesh(piece));
  this->Mesh = this->Gather->Input(piece);
  if (noTriangles && (!this->Mesh || this->Mesh->GetNumberOfPolys() == 0))
  {
    vtkErrorWithObjectMacro(self, << "The input has no triangles. " << noTriangles);
    return;
  }
  this->Passed = true;
}

bool MeshFilterOpening::ReadTriangles(
  int64_t background, std::vector<int64_t>& tris, std::vector<int64_t>& pairs, bool* reversed) const
{
  std::string error = ReadLabeledTrianglesOrOne(this->Mesh, background, tris, pairs);
  std::string warning;
  if (error.empty())
  {
    error = OrientOutward(this->Mesh, background, tris, pairs, warning);
  }
  if (!error.empty())
  {
    vtkErrorWithObjectMacro(this->Self, << error);
    return false;
  }
  if (!warning.empty())
  {
    vtkWarningWithObjectMacro(this->Self, << warning);
  }
  if (reversed)
  {
    *reversed = !warning.empty();
  }
  return true;
}

bool MeshFilterOpening::ReadSimplex(int64_t background, mm::SimplexMesh& mesh) const
{
  const std::string error = ReadSimplexMesh(this->Mesh, background, mesh);
  if (!error.empty())
  {
    vtkErrorWithObjectMacro(this->Self, << error);
    return false;
  }
  return true;
}
}
