// SPDX-License-Identifier: BSD-3-Clause
// The opening every labelled-mesh filter's RequestData shares (see the header).
#include "mmvtkFilterOpening.h"

#include <vtkAlgorithm.h>
#include <vtkPolyData.h>

namespace mmvtk
{
MeshFilterOpening::MeshFilterOpening(
  vtkAlgorithm* self, const PropertyCheck& check, vtkPolyData* piece, const char* noTriangles)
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
}
