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
namespace
{
// A point or cell of a piece, with its global id (Key) when it has one.
struct Source
{
  vtkIdType Key;
  int Piece;
  vtkIdType Index;
};

// What every rank sent: its piece, its global ids (raw int64 values: data-object marshalling
// writes vtkIdType arrays in the legacy format, as 32-bit values), and for the non-empty
// pieces where their ids start; whether every such piece has both kinds of ids.
struct Gathered
{
  vtkNew<vtkTypeInt64Array> MyCellIds, AllIds, AllCellIds;
  std::vector<vtkSmartPointer<vtkDataObject>> All;
  std::vector<vtkPolyData*> Pieces;
  std::vector<vtkIdType> IdOffset, CellIdOffset;
  bool ById = true, CellsById = true;
};

// Pass 1 (collective): every rank's piece and ids to every rank.
void ExchangePieces(vtkPolyData* mine, vtkMultiProcessController* c, Gathered& g)
{
  vtkNew<vtkTypeInt64Array> myIds, myCount, allCounts;
  const vtkIdType np = mine->GetNumberOfPoints(), nc = mine->GetNumberOfPolys();
  const bool pointIds = detail::TakeGlobalIds(mine->GetPointData(), "GlobalPointIds", myIds) &&
    myIds->GetNumberOfValues() == np;
  const bool cellIds = mine->GetNumberOfCells() == nc &&
    detail::TakeGlobalIds(mine->GetCellData(), "GlobalCellIds", g.MyCellIds) &&
    g.MyCellIds->GetNumberOfValues() == nc;
  myCount->InsertNextValue(pointIds ? np : -1);
  myCount->InsertNextValue(cellIds ? nc : -1);
  if (!pointIds)
  {
    myIds->SetNumberOfValues(0);
  }
  if (!cellIds)
  {
    g.MyCellIds->SetNumberOfValues(0);
  }
  c->AllGather(myCount, allCounts);
  c->AllGatherV(myIds, g.AllIds);
  c->AllGatherV(g.MyCellIds, g.AllCellIds);
  c->AllGather(mine, g.All);
  vtkIdType offset = 0, cellOffset = 0;
  for (size_t r = 0; r < g.All.size(); ++r)
  {
    auto* pd = vtkPolyData::SafeDownCast(g.All[r]);
    const vtkIdType count = allCounts->GetValue(2 * static_cast<vtkIdType>(r));
    const vtkIdType cellCount = allCounts->GetValue(2 * static_cast<vtkIdType>(r) + 1);
    if (pd && pd->GetNumberOfPoints() > 0)
    {
      g.Pieces.push_back(pd);
      g.IdOffset.push_back(offset);
      g.CellIdOffset.push_back(cellOffset);
      g.ById = g.ById && count == pd->GetNumberOfPoints();
      g.CellsById = g.CellsById && cellCount == pd->GetNumberOfPolys();
    }
    offset += std::max<vtkIdType>(count, 0);
    cellOffset += std::max<vtkIdType>(cellCount, 0);
  }
}

// The keys of this rank's own cells: their global ids, or their place in rank order.
void PieceKeys(vtkPolyData* mine, vtkMultiProcessController* c, const Gathered& g, GatherKeys* keys)
{
  keys->Whole.clear();
  const vtkIdType nc = mine->GetNumberOfPolys();
  keys->Piece.resize(static_cast<size_t>(mine->GetNumberOfPoints() > 0 ? nc : 0));
  vtkIdType before = 0; // cells of the ranks before this one
  for (int r = 0; r < c->GetLocalProcessId(); ++r)
  {
    auto* pd = vtkPolyData::SafeDownCast(g.All[r]);
    before += pd && pd->GetNumberOfPoints() > 0 ? pd->GetNumberOfPolys() : 0;
  }
  for (size_t t = 0; t < keys->Piece.size(); ++t)
  {
    keys->Piece[t] = g.CellsById ? g.MyCellIds->GetValue(static_cast<vtkIdType>(t))
                                 : before + static_cast<vtkIdType>(t);
  }
}

// Pass 2: where each point goes (pointMap, per piece) and the whole mesh's points in order
// (the first copy of each). With ids the first copy of an id is the lowest rank's (a stable
// sort) and the points come in ascending id order; without, points merge by exact
// coordinates in rank order.
std::vector<Source> MergePoints(const Gathered& g, std::vector<std::vector<vtkIdType>>& pointMap)
{
  const int n = static_cast<int>(g.Pieces.size());
  pointMap.assign(n, std::vector<vtkIdType>());
  std::vector<Source> firstPoints;
  if (g.ById)
  {
    std::vector<Source> byKey;
    for (int i = 0; i < n; ++i)
    {
      pointMap[i].resize(g.Pieces[i]->GetNumberOfPoints());
      for (vtkIdType q = 0; q < g.Pieces[i]->GetNumberOfPoints(); ++q)
      {
        byKey.push_back({ g.AllIds->GetValue(g.IdOffset[i] + q), i, q });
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
    return firstPoints;
  }
  std::map<std::array<double, 3>, vtkIdType> coords;
  for (int i = 0; i < n; ++i)
  {
    pointMap[i].resize(g.Pieces[i]->GetNumberOfPoints());
    for (vtkIdType q = 0; q < g.Pieces[i]->GetNumberOfPoints(); ++q)
    {
      std::array<double, 3> x;
      g.Pieces[i]->GetPoint(q, x.data());
      auto it = coords.emplace(x, static_cast<vtkIdType>(firstPoints.size()));
      if (it.second)
      {
        firstPoints.push_back({ 0, i, q });
      }
      pointMap[i][q] = it.first->second;
    }
  }
  return firstPoints;
}

// Pass 3: the cells in ascending id order (stable, so a piece's own order breaks no tie), one
// copy of each id; else the pieces' cells in rank order.
std::vector<Source> CellOrder(const Gathered& g)
{
  std::vector<Source> cellOrder;
  for (int i = 0; i < static_cast<int>(g.Pieces.size()); ++i)
  {
    for (vtkIdType t = 0; t < g.Pieces[i]->GetNumberOfPolys(); ++t)
    {
      cellOrder.push_back(
        { g.CellsById ? g.AllCellIds->GetValue(g.CellIdOffset[i] + t) : 0, i, t });
    }
  }
  if (g.CellsById)
  {
    std::stable_sort(cellOrder.begin(), cellOrder.end(),
      [](const Source& a, const Source& b) { return a.Key < b.Key; });
    cellOrder.erase(std::unique(cellOrder.begin(), cellOrder.end(),
                      [](const Source& a, const Source& b) { return a.Key == b.Key; }),
      cellOrder.end());
  }
  return cellOrder;
}

// Pass 4: the whole mesh's points with their arrays.
void CopyPoints(const Gathered& g, const std::vector<Source>& firstPoints,
  vtkDataSetAttributes::FieldList& fields, vtkPolyData* whole)
{
  vtkNew<vtkPoints> pts;
  pts->SetDataType(g.Pieces[0]->GetPoints()->GetDataType());
  pts->SetNumberOfPoints(static_cast<vtkIdType>(firstPoints.size()));
  whole->GetPointData()->CopyAllOn();
  whole->GetPointData()->CopyAllocate(fields, static_cast<vtkIdType>(firstPoints.size()));
  for (size_t u = 0; u < firstPoints.size(); ++u)
  {
    const Source& s = firstPoints[u];
    pts->SetPoint(static_cast<vtkIdType>(u), g.Pieces[s.Piece]->GetPoint(s.Index));
    whole->GetPointData()->CopyData(
      fields, g.Pieces[s.Piece]->GetPointData(), s.Piece, s.Index, static_cast<vtkIdType>(u));
  }
  whole->SetPoints(pts);
}

// Pass 5: the whole mesh's polygons, renumbered, with their arrays.
void CopyCells(const Gathered& g, const std::vector<Source>& cellOrder,
  const std::vector<std::vector<vtkIdType>>& pointMap, vtkDataSetAttributes::FieldList& fields,
  vtkPolyData* whole)
{
  whole->GetCellData()->CopyAllocate(fields, static_cast<vtkIdType>(cellOrder.size()));
  vtkNew<vtkCellArray> polys;
  polys->AllocateEstimate(static_cast<vtkIdType>(cellOrder.size()), 3);
  vtkNew<vtkIdList> cell;
  for (size_t u = 0; u < cellOrder.size(); ++u)
  {
    const Source& s = cellOrder[u];
    g.Pieces[s.Piece]->GetPolys()->GetCellAtId(s.Index, cell);
    for (vtkIdType k = 0; k < cell->GetNumberOfIds(); ++k)
    {
      cell->SetId(k, pointMap[s.Piece][cell->GetId(k)]);
    }
    polys->InsertNextCell(cell);
    whole->GetCellData()->CopyData(
      fields, g.Pieces[s.Piece]->GetCellData(), s.Piece, s.Index, static_cast<vtkIdType>(u));
  }
  whole->SetPolys(polys);
}
}

// The passes: ExchangePieces (collective), PieceKeys, MergePoints, CellOrder, CopyPoints and
// CopyCells (with the arrays every non-empty piece has), then the first piece's field data.
vtkSmartPointer<vtkPolyData> GatherMesh(
  vtkPolyData* piece, vtkMultiProcessController* c, GatherKeys* keys)
{
  vtkNew<vtkPolyData> mine;
  if (piece)
  {
    mine->ShallowCopy(piece); // own attribute objects: removing the ids leaves the input alone
  }
  Gathered g;
  ExchangePieces(mine, c, g);
  if (keys)
  {
    PieceKeys(mine, c, g, keys);
  }
  auto whole = vtkSmartPointer<vtkPolyData>::New();
  if (g.Pieces.empty())
  {
    return whole;
  }
  const int n = static_cast<int>(g.Pieces.size());
  vtkDataSetAttributes::FieldList pointFields(n), cellFields(n);
  for (int i = 0; i < n; ++i)
  {
    pointFields.IntersectFieldList(g.Pieces[i]->GetPointData());
    cellFields.IntersectFieldList(g.Pieces[i]->GetCellData());
  }
  std::vector<std::vector<vtkIdType>> pointMap;
  CopyPoints(g, MergePoints(g, pointMap), pointFields, whole);
  const std::vector<Source> cellOrder = CellOrder(g);
  if (keys)
  {
    keys->Whole.resize(cellOrder.size());
    for (size_t u = 0; u < cellOrder.size(); ++u)
    {
      keys->Whole[u] = g.CellsById ? cellOrder[u].Key : static_cast<vtkIdType>(u);
    }
  }
  CopyCells(g, cellOrder, pointMap, cellFields, whole);
  whole->GetFieldData()->ShallowCopy(g.Pieces[0]->GetFieldData());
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
