// SPDX-License-Identifier: BSD-3-Clause
// Distributed execution: the whole labelled mesh gathered from every rank (duplicates of the
// ghost and seam cells merged by global id), one rank's share of the result, and the
// controller the filters use.
#include "mmvtkMPI.h"

namespace mmvtk
{
vtkMultiProcessController* DistributedController()
{
  vtkMultiProcessController* c = vtkMultiProcessController::GetGlobalController();
  return c && c->GetNumberOfProcesses() > 1 ? c : nullptr;
}

}

namespace mmvtk
{
namespace detail
{
bool TakeGlobalIds(vtkDataSetAttributes* attributes, const char* name, vtkTypeInt64Array* to)
{
  vtkDataArray* a = attributes->GetGlobalIds();
  if (!a)
  {
    a = attributes->GetArray(name);
  }
  auto* ids = vtkIdTypeArray::SafeDownCast(a);
  if (!ids)
  {
    return false;
  }
  to->SetNumberOfValues(ids->GetNumberOfValues());
  for (vtkIdType q = 0; q < ids->GetNumberOfValues(); ++q)
  {
    to->SetValue(q, ids->GetValue(q));
  }
  attributes->RemoveArray(ids->GetName());
  return true;
}

}
}

namespace mmvtk
{
vtkSmartPointer<vtkPolyData> GatherMesh(
  vtkPolyData* piece, vtkMultiProcessController* c, GatherKeys* keys)
{
  vtkNew<vtkPolyData> mine;
  if (piece)
  {
    mine->ShallowCopy(piece); // own attribute objects: removing the ids leaves the input alone
  }
  // The ids travel as raw int64 values: data-object marshalling writes vtkIdType arrays in the
  // legacy format, as 32-bit values.
  vtkNew<vtkTypeInt64Array> myIds, allIds, myCellIds, allCellIds, myCount, allCounts;
  const vtkIdType np = mine->GetNumberOfPoints(), nc = mine->GetNumberOfPolys();
  const bool pointIds = detail::TakeGlobalIds(mine->GetPointData(), "GlobalPointIds", myIds) &&
    myIds->GetNumberOfValues() == np;
  const bool cellIds = mine->GetNumberOfCells() == nc &&
    detail::TakeGlobalIds(mine->GetCellData(), "GlobalCellIds", myCellIds) &&
    myCellIds->GetNumberOfValues() == nc;
  myCount->InsertNextValue(pointIds ? np : -1);
  myCount->InsertNextValue(cellIds ? nc : -1);
  if (!pointIds)
  {
    myIds->SetNumberOfValues(0);
  }
  if (!cellIds)
  {
    myCellIds->SetNumberOfValues(0);
  }
  c->AllGather(myCount, allCounts);
  c->AllGatherV(myIds, allIds);
  c->AllGatherV(myCellIds, allCellIds);
  std::vector<vtkSmartPointer<vtkDataObject>> all;
  c->AllGather(mine, all);
  std::vector<vtkPolyData*> pieces;
  std::vector<vtkIdType> idOffset, cellIdOffset; // where each kept piece's ids start
  bool byId = true, cellsById = true;
  vtkIdType offset = 0, cellOffset = 0;
  for (size_t r = 0; r < all.size(); ++r)
  {
    auto* pd = vtkPolyData::SafeDownCast(all[r]);
    const vtkIdType count = allCounts->GetValue(2 * static_cast<vtkIdType>(r));
    const vtkIdType cellCount = allCounts->GetValue(2 * static_cast<vtkIdType>(r) + 1);
    if (pd && pd->GetNumberOfPoints() > 0)
    {
      pieces.push_back(pd);
      idOffset.push_back(offset);
      cellIdOffset.push_back(cellOffset);
      byId = byId && count == pd->GetNumberOfPoints();
      cellsById = cellsById && cellCount == pd->GetNumberOfPolys();
    }
    offset += std::max<vtkIdType>(count, 0);
    cellOffset += std::max<vtkIdType>(cellCount, 0);
  }
  if (keys)
  {
    keys->Whole.clear();
    keys->Piece.resize(static_cast<size_t>(mine->GetNumberOfPoints() > 0 ? nc : 0));
    vtkIdType before = 0; // cells of the ranks before this one
    for (int r = 0; r < c->GetLocalProcessId(); ++r)
    {
      auto* pd = vtkPolyData::SafeDownCast(all[r]);
      before += pd && pd->GetNumberOfPoints() > 0 ? pd->GetNumberOfPolys() : 0;
    }
    for (size_t t = 0; t < keys->Piece.size(); ++t)
    {
      keys->Piece[t] = cellsById ? myCellIds->GetValue(static_cast<vtkIdType>(t))
                                 : before + static_cast<vtkIdType>(t);
    }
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
  // Where each point goes: first occurrence of its id (or coordinates) wins; with ids the
  // whole mesh lists the points in ascending id order.
  std::vector<std::vector<vtkIdType>> pointMap(n);
  struct Source
  {
    vtkIdType Key;
    int Piece;
    vtkIdType Index;
  };
  std::vector<Source> firstPoints; // the whole mesh's points, in order
  if (byId)
  {
    // Every piece's points by id (stable: the first copy of an id is the lowest rank's).
    std::vector<Source> byKey;
    byKey.reserve(static_cast<size_t>(points));
    for (int i = 0; i < n; ++i)
    {
      pointMap[i].resize(pieces[i]->GetNumberOfPoints());
      for (vtkIdType q = 0; q < pieces[i]->GetNumberOfPoints(); ++q)
      {
        byKey.push_back({ allIds->GetValue(idOffset[i] + q), i, q });
      }
    }
    std::stable_sort(
      byKey.begin(), byKey.end(), [](const Source& a, const Source& b) { return a.Key < b.Key; });
    for (const Source& s : byKey)
    {
      if (firstPoints.empty() || firstPoints.back().Key != s.Key)
      {
        firstPoints.push_back(s);
      }
      pointMap[s.Piece][s.Index] = static_cast<vtkIdType>(firstPoints.size()) - 1;
    }
  }
  else
  {
    std::map<std::array<double, 3>, vtkIdType> coords;
    for (int i = 0; i < n; ++i)
    {
      pointMap[i].resize(pieces[i]->GetNumberOfPoints());
      for (vtkIdType q = 0; q < pieces[i]->GetNumberOfPoints(); ++q)
      {
        std::array<double, 3> x;
        pieces[i]->GetPoint(q, x.data());
        auto it = coords.emplace(x, static_cast<vtkIdType>(firstPoints.size()));
        if (it.second)
        {
          firstPoints.push_back({ 0, i, q });
        }
        pointMap[i][q] = it.first->second;
      }
    }
  }
  vtkNew<vtkPoints> pts;
  pts->SetDataType(pieces[0]->GetPoints()->GetDataType());
  pts->SetNumberOfPoints(static_cast<vtkIdType>(firstPoints.size()));
  whole->GetPointData()->CopyAllOn();
  whole->GetPointData()->CopyAllocate(pointFields, static_cast<vtkIdType>(firstPoints.size()));
  for (size_t u = 0; u < firstPoints.size(); ++u)
  {
    const Source& s = firstPoints[u];
    pts->SetPoint(static_cast<vtkIdType>(u), pieces[s.Piece]->GetPoint(s.Index));
    whole->GetPointData()->CopyData(
      pointFields, pieces[s.Piece]->GetPointData(), s.Piece, s.Index, static_cast<vtkIdType>(u));
  }
  // The cells: ascending id order (stable, so a piece's own order breaks no tie), one copy of
  // each id; else pieces in rank order.
  std::vector<Source> cellOrder;
  cellOrder.reserve(static_cast<size_t>(cells));
  for (int i = 0; i < n; ++i)
  {
    for (vtkIdType t = 0; t < pieces[i]->GetNumberOfPolys(); ++t)
    {
      cellOrder.push_back({ cellsById ? allCellIds->GetValue(cellIdOffset[i] + t) : 0, i, t });
    }
  }
  if (cellsById)
  {
    std::stable_sort(cellOrder.begin(), cellOrder.end(),
      [](const Source& a, const Source& b) { return a.Key < b.Key; });
    cellOrder.erase(std::unique(cellOrder.begin(), cellOrder.end(),
                      [](const Source& a, const Source& b) { return a.Key == b.Key; }),
      cellOrder.end());
  }
  if (keys)
  {
    keys->Whole.resize(cellOrder.size());
    for (size_t u = 0; u < cellOrder.size(); ++u)
    {
      keys->Whole[u] = cellsById ? cellOrder[u].Key : static_cast<vtkIdType>(u);
    }
  }
  whole->GetCellData()->CopyAllocate(cellFields, static_cast<vtkIdType>(cellOrder.size()));
  vtkNew<vtkCellArray> polys;
  polys->AllocateEstimate(static_cast<vtkIdType>(cellOrder.size()), 3);
  vtkNew<vtkIdList> cell;
  for (size_t u = 0; u < cellOrder.size(); ++u)
  {
    const Source& s = cellOrder[u];
    pieces[s.Piece]->GetPolys()->GetCellAtId(s.Index, cell);
    for (vtkIdType k = 0; k < cell->GetNumberOfIds(); ++k)
    {
      cell->SetId(k, pointMap[s.Piece][cell->GetId(k)]);
    }
    polys->InsertNextCell(cell);
    whole->GetCellData()->CopyData(
      cellFields, pieces[s.Piece]->GetCellData(), s.Piece, s.Index, static_cast<vtkIdType>(u));
  }
  whole->SetPoints(pts);
  whole->SetPolys(polys);
  whole->GetFieldData()->ShallowCopy(pieces[0]->GetFieldData());
  return whole;
}

void ShareOf(vtkPolyData* whole, int rank, int ranks, vtkPolyData* out)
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
  vtkNew<vtkIdTypeArray> cellIds;
  cellIds->SetName("GlobalCellIds");
  cellIds->SetNumberOfValues(e - b);
  for (vtkIdType t = b; t < e; ++t)
  {
    out->GetCellData()->CopyData(whole->GetCellData(), t, t - b);
    cellIds->SetValue(t - b, t);
  }
  out->SetPoints(pts);
  out->SetPolys(polys);
  out->GetPointData()->SetGlobalIds(gids);
  out->GetCellData()->SetGlobalIds(cellIds);
  out->GetFieldData()->ShallowCopy(whole->GetFieldData());
}

}
