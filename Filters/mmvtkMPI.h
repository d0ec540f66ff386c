// SPDX-License-Identifier: BSD-3-Clause
// Distributed meshes (mpirun pvbatch, pvserver with several ranks) for the mesh filters: every
// rank's piece is gathered into the whole mesh on every rank (points merged by their
// "GlobalPointIds", which the contouring writes, else by exact coordinates; points and cells
// in global id order, the one-process order), the filter's serial
// algorithm runs on it, and each rank keeps an equal, contiguous share of the result's cells
// (points compacted, "GlobalPointIds" = the whole result's point index).
// The merged shares are the serial result; memory per rank is the whole mesh.
#ifndef mmvtkMPI_h
#define mmvtkMPI_h

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommunicator.h>
#include <vtkDataSetAttributes.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt64Array.h>

#include <algorithm>
#include <array>
#include <map>
#include <vector>

namespace mmvtk
{
/// The global controller when more than one process runs the pipeline, else null.
vtkMultiProcessController* DistributedController();

namespace detail
{
/// A piece's global ids (point or cell data, by the attribute, else by name) as raw int64
/// values, removed from the piece; empty when it has none.
bool TakeGlobalIds(vtkDataSetAttributes* attributes, const char* name, vtkTypeInt64Array* to);
}

/// Cell keys of a gather, for mapping a rank's cells to the whole mesh's: the key of each
/// whole cell (ascending) and of each of this rank's cells (its global id, else its position
/// with the pieces in rank order).
struct GatherKeys
{
  std::vector<vtkIdType> Whole, Piece;
};

/// Every rank's piece (polygons) merged into the whole mesh, the same on every rank, with the
/// point and cell arrays every non-empty piece has and the field data of the first non-empty
/// piece. Points are merged by "GlobalPointIds" (else by exact coordinates, in rank order) and
/// come in ascending id order; cells with global ids ("GlobalCellIds") come in ascending id
/// order, once each (a ghost copy is dropped), else in rank order. The contouring's ids and
/// those a share carries ascend in the one-process order, so the whole mesh is the
/// one-process mesh, point for point and cell for cell, whatever the split.
vtkSmartPointer<vtkPolyData> GatherMesh(
  vtkPolyData* piece, vtkMultiProcessController* c, GatherKeys* keys = nullptr);

/// This rank's share of a whole mesh: its cells [r n / R, (r + 1) n / R) with the points they
/// use (first-use order), point and cell data and field data; "GlobalPointIds" and
/// "GlobalCellIds" = the whole mesh's point and cell index (the same on every rank, since
/// every rank holds the same whole mesh).
void ShareOf(vtkPolyData* whole, int rank, int ranks, vtkPolyData* out);

/// A mesh filter's view of a distributed input: constructed first thing in RequestData (the
/// gather is collective, so every rank must get here), Input() is the whole mesh when
/// distributed, and Share() cuts the finished output down to this rank's share.
class DistributedMesh
{
public:
  explicit DistributedMesh(vtkPolyData* piece)
    : Controller(DistributedController())
  {
    if (this->Controller)
    {
      this->Whole = GatherMesh(piece, this->Controller, &this->Keys);
    }
  }
  /**
   * Collective: the whole mesh's indices (ascending, once each) of the cells every rank names
   * by its own piece's indices (a selection applied to the piece), and whether any rank named
   * a cell or asked (had a selection).
   */
  std::vector<vtkIdType> WholeCells(
    const std::vector<vtkIdType>& pieceCells, bool asked, bool* anyAsked) const
  {
    vtkNew<vtkTypeInt64Array> mine, all;
    for (vtkIdType t : pieceCells)
    {
      if (t >= 0 && t < static_cast<vtkIdType>(this->Keys.Piece.size()))
      {
        mine->InsertNextValue(this->Keys.Piece[t]);
      }
    }
    int flag = asked ? 1 : 0, any = 0;
    this->Controller->AllReduce(&flag, &any, 1, vtkCommunicator::MAX_OP);
    this->Controller->AllGatherV(mine, all);
    *anyAsked = any != 0;
    std::vector<vtkIdType> cells;
    for (vtkIdType u = 0; u < all->GetNumberOfValues(); ++u)
    {
      const auto it =
        std::lower_bound(this->Keys.Whole.begin(), this->Keys.Whole.end(), all->GetValue(u));
      if (it != this->Keys.Whole.end() && *it == all->GetValue(u))
      {
        cells.push_back(static_cast<vtkIdType>(it - this->Keys.Whole.begin()));
      }
    }
    std::sort(cells.begin(), cells.end());
    cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
    return cells;
  }
  vtkPolyData* Input(vtkPolyData* piece) const
  {
    return this->Controller ? this->Whole.Get() : piece;
  }
  bool IsDistributed() const { return this->Controller != nullptr; }
  int Rank() const { return this->Controller ? this->Controller->GetLocalProcessId() : 0; }
  void Share(vtkPolyData* output) const
  {
    if (this->Controller && output->GetNumberOfPoints() > 0)
    {
      vtkNew<vtkPolyData> all;
      all->ShallowCopy(output);
      ShareOf(all, this->Controller->GetLocalProcessId(), this->Controller->GetNumberOfProcesses(),
        output);
    }
  }

private:
  vtkMultiProcessController* Controller;
  vtkSmartPointer<vtkPolyData> Whole;
  GatherKeys Keys;
};
}

#endif
