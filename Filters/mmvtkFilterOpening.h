// SPDX-License-Identifier: BSD-3-Clause
// The opening every labelled-mesh filter's RequestData shares: the property checks, the
// distributed gather, the empty-input error.
#ifndef mmvtkFilterOpening_h
#define mmvtkFilterOpening_h

#include "mmvtkInputChecks.h"
#include "mmvtkMPI.h"

#include <cstdint>
#include <memory>
#include <vector>

class vtkAlgorithm;
class vtkPolyData;

namespace mm
{
struct SimplexMesh;
}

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
 * Ok() is false after an error: RequestData then returns 0. The readers that follow report
 * on `self` too.
 */
class MeshFilterOpening
{
public:
  MeshFilterOpening(vtkAlgorithm* self, const PropertyCheck& check, vtkPolyData* piece,
    const char* noTriangles = nullptr);
  bool Ok() const { return this->Passed; }
  vtkPolyData* Input() const { return this->Mesh; }
  const DistributedMesh& Distributed() const { return *this->Gather; }

  /**
   * Input()'s labelled triangles (mmvtk::ReadLabeledTrianglesOrOne: without "BoundaryLabels"
   * one material), wound outward (mmvtk::OrientOutward; reversed with a warning when every
   * closed surface was inward; `reversed` then says so). False after an error.
   */
  bool ReadTriangles(int64_t background, std::vector<int64_t>& tris, std::vector<int64_t>& pairs,
    bool* reversed = nullptr) const;
  /// Input() as a 2-simplex mesh (mmvtk::ReadSimplexMesh). False after an error.
  bool ReadSimplex(int64_t background, mm::SimplexMesh& mesh) const;

private:
  vtkAlgorithm* Self;
  bool Passed = false;
  std::unique_ptr<DistributedMesh> Gather;
  vtkPolyData* Mesh = nullptr;
};
}

#endif
