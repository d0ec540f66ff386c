// SPDX-License-Identifier: BSD-3-Clause
// Distributed meshes (mpirun pvbatch, pvserver with several ranks) for the mesh filters: every
// rank's piece is gathered into the whole mesh on every rank (points merged by their
// "GlobalPointIds", which the contouring writes, else by exact coordinates), the filter's serial
// algorithm runs on it, and each rank keeps an equal, contiguous share of the result's cells
// (points compacted, "GlobalPointIds" = the whole result's point index).
// The merged shares are the serial result; memory per rank is the whole mesh.
#ifndef vtkMaterialMeshMPI_h
#define vtkMaterialMeshMPI_h

#include <vtkCellArray.h>
#include <vtkCellData.h>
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
#include <unordered_map>
#include <vector>

namespace mmvtk
{
/// The global controller when more than one process runs the pipeline, else null.
inline vtkMultiProcessController* DistributedController()
{
  vtkMultiProcessController* c = vtkMultiProcessController::GetGlobalController();
  return c && c->GetNumberOfProcesses() > 1 ? c : nullptr;
}

/// Every rank's piece (polygons) merged into the whole mesh, the same on every rank: pieces
/// in rank order, points merged by "GlobalPointIds" (else exact coordinates), the point and
/// cell arrays every non-empty piece has, the field data of the first non-empty piece.
inline vtkSmartPointer<vtkPolyData> GatherMesh(vtkPolyData* piece, vtkMultiProcessController* c)
{
  vtkNew<vtkPolyData> mine;
  if (piece)
  {
    mine->ShallowCopy(piece);
  }
  // The ids travel as raw int64 values: data-object marshalling writes vtkIdType arrays in the
  // legacy format, as 32-bit values.
  vtkNew<vtkTypeInt64Array> myIds, allIds, myCount, allCounts;
  const auto* pieceIds =
    vtkIdTypeArray::SafeDownCast(mine->GetPointData()->GetArray("GlobalPointIds"));
  const vtkIdType np = mine->GetNumberOfPoints();
  myCount->InsertNextValue(pieceIds ? np : -1);
  if (pieceIds)
  {
    myIds->SetNumberOfValues(np);
    for (vtkIdType q = 0; q < np; ++q)
    {
      myIds->SetValue(q, pieceIds->GetValue(q));
    }
    mine->GetPointData()->RemoveArray("GlobalPointIds");
  }
  c->AllGather(myCount, allCounts);
  c->AllGatherV(myIds, allIds);
  std::vector<vtkSmartPointer<vtkDataObject>> all;
  c->AllGather(mine, all);
  std::vector<vtkPolyData*> pieces;
  std::vector<vtkIdType> idOffset; // where each kept piece's ids start in allIds
  bool byId = true;
  vtkIdType offset = 0;
  for (size_t r = 0; r < all.size(); ++r)
  {
    auto* pd = vtkPolyData::SafeDownCast(all[r]);
    const vtkIdType count = allCounts->GetValue(static_cast<vtkIdType>(r));
    if (pd && pd->GetNumberOfPoints() > 0)
    {
      pieces.push_back(pd);
      idOffset.push_back(offset);
      byId = byId && count == pd->GetNumberOfPoints();
    }
    offset += std::max<vtkIdType>(count, 0);
  }
  auto whole = vtkSmartPointer<vtkPolyData>::New();
  if (pieces.empty())
  {
    return whole;
  }
  const int n = static_cast<int>(pieces.size());
  vtkDataSetAttributes::FieldList pointFields(n), cellFields(n);
  vtkIdType cells = 0, points = 0;
  for (int i = 0; i < n; ++i)
  {
    pointFields.IntersectFieldList(pieces[i]->GetPointData());
    cellFields.IntersectFieldList(pieces[i]->GetCellData());
    cells += pieces[i]->GetNumberOfPolys();
    points += pieces[i]->GetNumberOfPoints();
  }
  vtkNew<vtkPoints> pts;
  pts->SetDataType(pieces[0]->GetPoints()->GetDataType());
  whole->GetPointData()->CopyAllOn();
  whole->GetPointData()->CopyGlobalIdsOn();
  whole->GetPointData()->CopyAllocate(pointFields, points);
  whole->GetCellData()->CopyAllocate(cellFields, cells);
  std::unordered_map<vtkIdType, vtkIdType> ids;
  std::map<std::array<double, 3>, vtkIdType> coords;
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIdList> cell;
  vtkIdType nextCell = 0;
  for (int i = 0; i < n; ++i)
  {
    vtkPolyData* p = pieces[i];
    std::vector<vtkIdType> map(p->GetNumberOfPoints());
    for (vtkIdType q = 0; q < p->GetNumberOfPoints(); ++q)
    {
      std::array<double, 3> x;
      p->GetPoint(q, x.data());
      bool fresh;
      vtkIdType id;
      if (byId)
      {
        auto it = ids.emplace(allIds->GetValue(idOffset[i] + q), pts->GetNumberOfPoints());
        fresh = it.second;
        id = it.first->second;
      }
      else
      {
        auto it = coords.emplace(x, pts->GetNumberOfPoints());
        fresh = it.second;
        id = it.first->second;
      }
      if (fresh)
      {
        pts->InsertNextPoint(x.data());
        whole->GetPointData()->CopyData(pointFields, p->GetPointData(), i, q, id);
      }
      map[q] = id;
    }
    vtkCellArray* src = p->GetPolys();
    for (vtkIdType t = 0; t < src->GetNumberOfCells(); ++t)
    {
      src->GetCellAtId(t, cell);
      for (vtkIdType k = 0; k < cell->GetNumberOfIds(); ++k)
      {
        cell->SetId(k, map[cell->GetId(k)]);
      }
      polys->InsertNextCell(cell);
      whole->GetCellData()->CopyData(cellFields, p->GetCellData(), i, t, nextCell++);
    }
  }
  whole->SetPoints(pts);
  whole->SetPolys(polys);
  whole->GetFieldData()->ShallowCopy(pieces[0]->GetFieldData());
  return whole;
}

/// This rank's share of a whole mesh: its cells [r n / R, (r + 1) n / R) with the points they
/// use (first-use order), point and cell data and field data; "GlobalPointIds" = the whole
/// mesh's point index (the same on every rank, since every rank holds the same whole mesh).
inline void ShareOf(vtkPolyData* whole, int rank, int ranks, vtkPolyData* out)
{
  out->Initialize();
  const vtkIdType n = whole->GetNumberOfPolys();
  const vtkIdType b = n * rank / ranks, e = n * (rank + 1) / ranks;
  std::vector<vtkIdType> map(whole->GetNumberOfPoints(), -1);
  std::vector<vtkIdType> used;
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIdList> cell;
  vtkCellArray* src = whole->GetPolys();
  for (vtkIdType t = b; t < e; ++t)
  {
    src->GetCellAtId(t, cell);
    for (vtkIdType k = 0; k < cell->GetNumberOfIds(); ++k)
    {
      vtkIdType& m = map[cell->GetId(k)];
      if (m < 0)
      {
        m = static_cast<vtkIdType>(used.size());
        used.push_back(cell->GetId(k));
      }
      cell->SetId(k, m);
    }
    polys->InsertNextCell(cell);
  }
  vtkNew<vtkPoints> pts;
  pts->SetDataType(whole->GetPoints() ? whole->GetPoints()->GetDataType() : VTK_FLOAT);
  pts->SetNumberOfPoints(static_cast<vtkIdType>(used.size()));
  out->GetPointData()->CopyAllOn();
  out->GetPointData()->CopyGlobalIdsOn();
  out->GetPointData()->CopyAllocate(whole->GetPointData(), static_cast<vtkIdType>(used.size()));
  vtkNew<vtkIdTypeArray> gids;
  gids->SetName("GlobalPointIds");
  gids->SetNumberOfValues(static_cast<vtkIdType>(used.size()));
  for (size_t q = 0; q < used.size(); ++q)
  {
    pts->SetPoint(static_cast<vtkIdType>(q), whole->GetPoint(used[q]));
    out->GetPointData()->CopyData(whole->GetPointData(), used[q], static_cast<vtkIdType>(q));
    gids->SetValue(static_cast<vtkIdType>(q), used[q]);
  }
  out->GetCellData()->CopyAllocate(whole->GetCellData(), e - b);
  for (vtkIdType t = b; t < e; ++t)
  {
    out->GetCellData()->CopyData(whole->GetCellData(), t, t - b);
  }
  out->SetPoints(pts);
  out->SetPolys(polys);
  out->GetPointData()->SetGlobalIds(gids);
  out->GetFieldData()->ShallowCopy(whole->GetFieldData());
}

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
      this->Whole = GatherMesh(piece, this->Controller);
    }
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
};
}

#endif
