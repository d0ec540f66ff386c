// SPDX-License-Identifier: BSD-3-Clause
// The editor's checks of its triangle dual: the local crossing guard (SetGuardCrossings: each
// operation's changed dual triangles tested exactly against their neighbours in a uniform grid
// before it commits) and the whole-mesh round-trip check (RoundTripFaults,
// SetCheckEveryOperation).
#include "mmExactPredicates.h"
#include "mmIntersections.h"
#include "mmSimplexEditorDetail.h"
#include "mmSimplexTopology.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace mm
{
using namespace detail;

// ---- The local crossing guard ----------------------------------------------------------------
// The centroid of source s's faces' vertices, summed as SimplexMeshToTriangles sums them (the
// compacted mesh's faces in editor order, a shared face once, its vertices in order), so that
// the converted mesh has these very coordinates.
void SimplexEditor::SourceCentroid(int64_t s, double out[3]) const
{
  std::vector<int64_t> faces;
  for (int64_t f : this->SourceFaces[s])
  {
    if (!this->FAlive[f])
      continue;
    const int64_t twin = this->Twin(f);
    if (!(twin >= 0 && this->FL[twin] < this->FL[f]))
      faces.push_back(f);
  }
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  double c[3] = { 0, 0, 0 };
  int k = 0;
  for (int64_t f : faces)
    for (int64_t v : this->FV[f])
    {
      for (int d = 0; d < 3; ++d)
        c[d] += this->P[3 * v + d];
      ++k;
    }
  for (int d = 0; d < 3; ++d)
    out[d] = k ? c[d] / k : 0.0;
}

// The sources of vertex v's three faces in its first label (its triangle), or false.
bool SimplexEditor::DualTriangle(int64_t v, int64_t out[3]) const
{
  if (!this->VAlive[v])
    return false;
  const int64_t* pair = &this->Pair[2 * v];
  const int s = pair[0] != this->Background ? 0 : 1;
  for (int j = 0; j < 3; ++j)
  {
    const int64_t f = this->VF[6 * v + 3 * s + j];
    if (f < 0 || !this->FAlive[f])
      return false;
    out[j] = this->FS[f];
  }
  return true;
}

void SimplexEditor::CellRange(const double* box, int64_t lo[3], int64_t hi[3]) const
{
  for (int a = 0; a < 3; ++a)
  {
    lo[a] = static_cast<int64_t>(std::floor(box[2 * a] / this->CellSize));
    hi[a] = static_cast<int64_t>(std::floor(box[2 * a + 1] / this->CellSize));
  }
}

// File triangle v under the cells its box overlaps (first taking it out of its old ones).
void SimplexEditor::InsertTriangle(int64_t v, const double* box)
{
  if (static_cast<size_t>(v) >= this->Filed.size())
  {
    this->Filed.resize(v + 1, 0);
    this->TriangleBoxes.resize(v + 1);
  }
  int64_t lo[3], hi[3];
  if (this->Filed[v])
  {
    this->CellRange(this->TriangleBoxes[v].data(), lo, hi);
    for (int64_t i = lo[0]; i <= hi[0]; ++i)
      for (int64_t j = lo[1]; j <= hi[1]; ++j)
        for (int64_t k = lo[2]; k <= hi[2]; ++k)
        {
          auto& cell = this->TriangleCells[this->CellKey(i, j, k)];
          cell.erase(std::remove(cell.begin(), cell.end(), v), cell.end());
        }
  }
  std::copy(box, box + 6, this->TriangleBoxes[v].begin());
  this->Filed[v] = 1;
  this->CellRange(box, lo, hi);
  for (int64_t i = lo[0]; i <= hi[0]; ++i)
    for (int64_t j = lo[1]; j <= hi[1]; ++j)
      for (int64_t k = lo[2]; k <= hi[2]; ++k)
        this->TriangleCells[this->CellKey(i, j, k)].push_back(v);
}

void SimplexEditor::SetGuardCrossings(bool on)
{
  this->GuardCrossings = on;
  this->TriangleCells.clear();
  this->TriangleBoxes.clear();
  this->Filed.clear();
  this->SourcePoints.clear();
  if (!on)
    return;
  const int64_t ns = static_cast<int64_t>(this->SourceFaces.size());
  this->SourcePoints.assign(3 * ns, 0.0);
  for (int64_t s = 0; s < ns; ++s)
    this->SourceCentroid(s, &this->SourcePoints[3 * s]);
  // Cells of about twice the mean triangle extent.
  double extent = 0;
  int64_t n = 0;
  std::vector<std::array<double, 6>> boxes(this->VAlive.size());
  for (int64_t v = 0; v < static_cast<int64_t>(this->VAlive.size()); ++v)
  {
    int64_t t[3];
    if (!this->DualTriangle(v, t))
      continue;
    auto& b = boxes[v];
    for (int a = 0; a < 3; ++a)
    {
      b[2 * a] = b[2 * a + 1] = this->SourcePoints[3 * t[0] + a];
      for (int c = 1; c < 3; ++c)
      {
        b[2 * a] = std::min(b[2 * a], this->SourcePoints[3 * t[c] + a]);
        b[2 * a + 1] = std::max(b[2 * a + 1], this->SourcePoints[3 * t[c] + a]);
      }
      extent += b[2 * a + 1] - b[2 * a];
    }
    ++n;
  }
  this->CellSize = n && extent > 0 ? 2 * extent / (3 * n) : 1.0;
  for (int64_t v = 0; v < static_cast<int64_t>(this->VAlive.size()); ++v)
  {
    int64_t t[3];
    if (this->DualTriangle(v, t))
      this->InsertTriangle(v, boxes[v].data());
  }
}

// The triangles the transaction changed (those of its touched vertices and of every vertex of
// a face whose source moved), with the new source positions, tested exactly against every
// triangle sharing a grid cell: a crossing (mm::TrianglesCross, shared corners and edges as
// Material Mesh Check counts them), a degenerate triangle, or a new position equal to another
// corner's. On success the positions and the grid are updated.
std::string SimplexEditor::CheckDualCrossings()
{
  const size_t nv = this->VAlive.size();
  if (this->Stamp.size() < nv)
    this->Stamp.resize(nv, 0);
  if (this->SourcePoints.size() < 3 * this->SourceFaces.size())
    this->SourcePoints.resize(3 * this->SourceFaces.size(), 0.0);
  // Sources whose faces changed get their new positions in place (the old ones kept, to put
  // back if the operation is refused).
  std::vector<std::pair<int64_t, std::array<double, 3>>> old;
  auto addSource = [&](int64_t src)
  {
    if (src < 0)
      return;
    for (const auto& o : old)
      if (o.first == src)
        return;
    double* x = &this->SourcePoints[3 * src];
    old.push_back({ src, { x[0], x[1], x[2] } });
    this->SourceCentroid(src, x);
  };
  for (int64_t f : this->Tx.TouchedFaces)
    addSource(this->FS[f]);
  for (const auto& rec : this->Tx.Sources)
    addSource(rec.first);
  for (const auto& rec : this->Tx.FaceMeta)
    addSource(rec[2]);
  // The triangles that changed, marked with this check's stamp.
  const int64_t changedMark = ++this->StampCount;
  std::vector<int64_t> changed;
  auto mark = [&](int64_t v)
  {
    if (this->Stamp[v] != changedMark)
    {
      this->Stamp[v] = changedMark;
      changed.push_back(v);
    }
  };
  for (int64_t v : this->Tx.TouchedVerts)
    mark(v);
  for (const auto& o : old)
    for (int64_t f : this->SourceFaces[o.first])
      if (this->FAlive[f])
        for (int64_t v : this->FV[f])
          mark(v);
  std::vector<std::pair<int64_t, std::array<double, 6>>> accepted;
  const std::string fault = this->TestChanged(changed, changedMark, accepted);
  if (!fault.empty())
  {
    for (const auto& o : old)
      std::copy(o.second.begin(), o.second.end(), this->SourcePoints.begin() + 3 * o.first);
    return fault;
  }
  for (const auto& a : accepted)
    this->InsertTriangle(a.first, a.second.data());
  return std::string();
}

namespace
{
/// The bounding box of the triangle t of source points.
void TriangleBox(const std::vector<double>& points, const int64_t t[3], std::array<double, 6>& box)
{
  const double* p[3] = { &points[3 * t[0]], &points[3 * t[1]], &points[3 * t[2]] };
  for (int a = 0; a < 3; ++a)
  {
    box[2 * a] = std::min(p[0][a], std::min(p[1][a], p[2][a]));
    box[2 * a + 1] = std::max(p[0][a], std::max(p[1][a], p[2][a]));
  }
}

bool BoxesApart(const std::array<double, 6>& a, const std::array<double, 6>& b)
{
  for (int d = 0; d < 3; ++d)
    if (b[2 * d + 1] < a[2 * d] || b[2 * d] > a[2 * d + 1])
      return true;
  return false;
}

/// Whether triangles t and w of source points (a shared source is a shared corner) cross
/// exactly, or have two distinct corners at the same position.
bool PairFault(const std::vector<double>& points, const int64_t t[3], const int64_t w[3])
{
  auto at = [&](int64_t src) { return &points[3 * src]; };
  double local[18];
  int64_t ids[6], n = 0;
  auto id = [&](int64_t src)
  {
    for (int64_t i = 0; i < n; ++i)
      if (ids[i] == src)
        return i;
    ids[n] = src;
    std::copy(at(src), at(src) + 3, local + 3 * n);
    return n++;
  };
  const int64_t a3[3] = { id(t[0]), id(t[1]), id(t[2]) };
  const int64_t b3[3] = { id(w[0]), id(w[1]), id(w[2]) };
  if (TrianglesCross(local, a3, b3))
    return true;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (t[i] != w[j] && at(t[i])[0] == at(w[j])[0] && at(t[i])[1] == at(w[j])[1] &&
        at(t[i])[2] == at(w[j])[2])
        return true;
  return false;
}
}

// Each changed triangle against the triangles filed in its cells and the other changed ones.
std::string SimplexEditor::TestChanged(const std::vector<int64_t>& changed, int64_t changedMark,
  std::vector<std::pair<int64_t, std::array<double, 6>>>& accepted)
{
  const std::string fault = "it would make triangles of the triangle dual cross or degenerate";
  const std::vector<double>& pts = this->SourcePoints;
  for (int64_t v : changed)
  {
    int64_t t[3];
    if (!this->DualTriangle(v, t))
      continue;
    if (exact::Degenerate(&pts[3 * t[0]], &pts[3 * t[1]], &pts[3 * t[2]]))
      return fault;
    std::array<double, 6> box;
    TriangleBox(pts, t, box);
    int64_t lo[3], hi[3];
    this->CellRange(box.data(), lo, hi);
    const int64_t seen = ++this->StampCount;
    // Whether v's triangle may stay beside u's.
    auto test = [&](int64_t u)
    {
      if (u == v || this->Stamp[u] == seen)
        return true;
      const bool isChanged = this->Stamp[u] == changedMark;
      if (!isChanged)
        this->Stamp[u] = seen; // (changed ones keep their mark; they are few)
      int64_t w[3];
      if (!this->DualTriangle(u, w))
        return true;
      std::array<double, 6> ub;
      if (isChanged)
        TriangleBox(pts, w, ub);
      else
        ub = this->TriangleBoxes[u];
      return BoxesApart(box, ub) || !PairFault(pts, t, w);
    };
    for (int64_t i = lo[0]; i <= hi[0]; ++i)
      for (int64_t j = lo[1]; j <= hi[1]; ++j)
        for (int64_t k = lo[2]; k <= hi[2]; ++k)
        {
          const auto it = this->TriangleCells.find(this->CellKey(i, j, k));
          if (it == this->TriangleCells.end())
            continue;
          for (int64_t u : it->second)
            if (!test(u))
              return fault;
        }
    for (int64_t u : changed)
      if (!test(u))
        return fault;
    accepted.emplace_back(v, box);
  }
  return std::string();
}

void SimplexEditor::SetCheckEveryOperation(bool on)
{
  this->CheckEvery = on;
  this->Faults = on ? RoundTripFaults(*this) : 0;
}

int64_t RoundTripFaults(const SimplexEditor& editor, std::vector<std::array<double, 3>>* where,
  SimplexPlacement placement)
{
  const SimplexMesh mesh = editor.Mesh();
  std::vector<double> points;
  std::vector<int64_t> tris;
  if (!SimplexMeshToTriangles(mesh, -1, points, tris, placement).empty())
    return std::numeric_limits<int64_t>::max(); // not a triangle mesh: as bad as can be
  const int64_t nt = static_cast<int64_t>(tris.size() / 3);
  const IntersectionReport report =
    FindIntersections(points.data(), static_cast<int64_t>(points.size() / 3), tris.data(), nt);
  if (where)
  {
    where->clear();
    auto add = [&](int64_t t)
    {
      std::array<double, 3> c = { 0, 0, 0 };
      for (int k = 0; k < 3; ++k)
        for (int a = 0; a < 3; ++a)
          c[a] += points[3 * tris[3 * t + k] + a] / 3;
      where->push_back(c);
    };
    for (const auto& pair : report.Crossings)
    {
      add(pair.first);
      add(pair.second);
    }
    for (int64_t t : report.ZeroArea)
      add(t);
    for (int64_t p : report.Coincident)
      where->push_back({ points[3 * p], points[3 * p + 1], points[3 * p + 2] });
  }
  return static_cast<int64_t>(
    report.Crossings.size() + report.ZeroArea.size() + report.Coincident.size());
}
}
