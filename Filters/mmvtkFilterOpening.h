// SPDX-License-Identifier: BSD-3-Clause
// The opening every labelled-mesh filter's RequestData shares: the property checks, the
// distributed gather, the empty-input error.
#ifndef mmvtkFilterOpening_h
#define mmvtkFilterOpening_h

#include "mmvtkInputChecks.h"
#include "mmvtkMPI.h"

#include <memory>

class vtkAlgorithm;
class vtkPolyData;

namespace mmvtk
{
/**
 * In order:
 *  1. the properties: a failed PropertyCheck is `self`'s error (the checks come out the same
 *     on every rank, so returning after them is not collective);
 *  2. distributed, the whole mesh on every rank (the gather is collective, so it comes before
 *     any other early return): Input() is the mesh to work on, Distributed() the gather (its
 *     Share, Rank, WholeCells);
 *  3. with `noTriangles`, an input without polygons is `self`'s error "The input has no
 *     triangles. " followed by `noTriangles` (what to give it instead).
 * Ok() is false after an error: RequestData then returns 0.
 */
class MeshFilterOpening
{
public:
  MeshFilterOpening(vtkAlgorithm* self, const PropertyCheck& check, vtkPolyData* piece,
    const char* noTriangles = nullptr);
  bool Ok() const { return this->Passed; }
  vtkPolyData* Input() const { return this->Mesh; }
  const DistributedMesh& Distributed() const { return *this->Gather; }

private:
  bool Passed = false;
  std::unique_ptr<DistributedMesh> Gather;
  vtkPolyData* Mesh = nullptr;
};
}

#endif
