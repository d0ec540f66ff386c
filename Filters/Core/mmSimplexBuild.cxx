// SPDX-License-Identifier: BSD-3-Clause
// The 2-simplex mesh built as the dual of a multi-material triangle mesh (BuildSimplexMesh),
// its vertex-face table, and the placement of its vertices (PlaceSimplexVertices). The
// construction is explained in mmSimplexMesh.h.
#include "mmSimplexMesh.h"
#include "mmSimplexMeshDetail.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numeric>
#include <sstream>

namespace mm
{
using namespace detail;

namespace
{
// BuildSimplexMesh's steps (see it for the order).

// Corners by vertex (a counting sort): for vertex v, Corners[Offsets[v] .. Offsets[v + 1]) hold
// 2 * (3 * t + c) + s for every triangle t with v at corner c and every label slot s of t.
struct CornerTable
{
  int64_t NumPoints = 0;
  std::vector<int64_t> Offsets, Corners;
};

std::string CornersByVertex(const int64_t* tris, int64_t numTris, const int64_t* pairs,
  int64_t background, CornerTable& table)
{
  int64_t numPoints = 0;
  for (int64_t i = 0; i < 3 * numTris; ++i)
  {
    if (tris[i] < 0)
      return "a triangle refers to a negative point id";
    numPoints = std::max(numPoints, tris[i] + 1);
  }
  table.NumPoints = numPoints;
  std::vector<int64_t>& offsets = table.Offsets;
  offsets.assign(numPoints + 1, 0);
  for (int64_t t = 0; t < numTris; ++t)
    for (int s = 0; s < 2; ++s)
      if (IsLabelSlot(pairs, t, s, background))
        for (int c = 0; c < 3; ++c)
          ++offsets[tris[3 * t + c] + 1];
  std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
  table.Corners.resize(offsets[numPoints]);
  std::vector<int64_t> fill(offsets.begin(), offsets.end() - 1);
  for (int64_t t = 0; t < numTris; ++t)
    for (int s = 0; s < 2; ++s)
      if (IsLabelSlot(pairs, t, s, background))
        for (int c = 0; c < 3; ++c)
          table.Corners[fill[tris[3 * t + c]]++] = 2 * (3 * t + c) + s;
  return std::string();
}

// One of label Label's triangles T (slot S) around a vertex at its oriented corner K, with the
// corners after (Next) and before (Prev) the vertex.
struct FanItem
{
  int64_t Label, T, Next, Prev;
  int S, K;
};

// The faces one chunk of vertices makes, in vertex order, and its first error.
struct ChunkFaces
{
  std::vector<int64_t> Verts, Offsets{ 0 }, Pairs, Source;
  std::string Error;
  std::vector<FanItem> Items; // scratch
  std::vector<int64_t> Cycle;
  std::vector<size_t> Succ;
};

// The fan of label m around v (items[a, b)): for each triangle, the neighbour across the edge
// leaving v (the triangle whose Prev is its Next), written to out.Neighbors once, from the
// edge's first vertex; and its successor counter-clockwise seen from outside m (the triangle
// whose Next is its Prev), in Succ. An edge not in exactly two of m's triangles is an error.
std::string LinkFan(int64_t v, size_t a, size_t b, ChunkFaces& chunk, SimplexMesh& out)
{
  const std::vector<FanItem>& items = chunk.Items;
  const int64_t m = items[a].Label;
  chunk.Succ.assign(b - a, SIZE_MAX);
  for (size_t i = a; i < b; ++i)
  {
    size_t across = SIZE_MAX, after = SIZE_MAX;
    int nAcross = 0, nAfter = 0;
    for (size_t j = a; j < b; ++j)
    {
      if (j == i)
        continue;
      if (items[j].Prev == items[i].Next)
      {
        across = j;
        ++nAcross;
      }
      if (items[j].Next == items[i].Prev)
      {
        after = j;
        ++nAfter;
      }
    }
    if (nAcross != 1 || nAfter != 1)
    {
      std::ostringstream os;
      const int64_t w = nAcross != 1 ? items[i].Next : items[i].Prev;
      os << "The surface of label " << m << " is not closed and 2-manifold: edge ("
         << std::min(v, w) << ", " << std::max(v, w) << ") is used by "
         << (1 + (nAcross != 1 ? nAcross : nAfter)) << " of its triangles instead of 2.";
      return os.str();
    }
    out.Neighbors[6 * items[i].T + 3 * items[i].S + items[i].K] = items[across].T;
    chunk.Succ[i - a] = after - a;
  }
  return std::string();
}

// The face of label m at v: the fan's triangles in order (one cycle, else an error), stored
// unless it is a shared interface face (every triangle around v separating m from the same
// label n) and m is the larger label (n stores it).
std::string FanFace(
  int64_t v, size_t a, size_t b, const int64_t* pairs, int64_t background, ChunkFaces& chunk)
{
  const std::vector<FanItem>& items = chunk.Items;
  const int64_t m = items[a].Label;
  int64_t other = -1;
  bool shared = true;
  for (size_t i = a; i < b && shared; ++i)
  {
    const int64_t n = pairs[2 * items[i].T + 1 - items[i].S];
    shared = n != background && n != m && (i == a || n == other);
    other = n;
  }
  chunk.Cycle.clear();
  size_t cur = 0;
  for (size_t step = 0; step < b - a; ++step)
  {
    chunk.Cycle.push_back(items[a + cur].T);
    cur = chunk.Succ[cur];
    if (cur == 0)
      break;
  }
  if (chunk.Cycle.size() != b - a || cur != 0)
  {
    std::ostringstream os;
    os << "The surface of label " << m << " is not 2-manifold at vertex " << v << ": its "
       << (b - a) << " triangles there form more than one fan.";
    return os.str();
  }
  if (!(shared && m > other))
  {
    chunk.Verts.insert(chunk.Verts.end(), chunk.Cycle.begin(), chunk.Cycle.end());
    chunk.Offsets.push_back(static_cast<int64_t>(chunk.Verts.size()));
    chunk.Pairs.push_back(m);
    chunk.Pairs.push_back(shared ? other : background);
    chunk.Source.push_back(v);
  }
  return std::string();
}

// Vertex v's faces, one per label of the triangles around it (LinkFan, then FanFace).
void VertexFaces(int64_t v, const CornerTable& table, const int64_t* tris, const int64_t* pairs,
  int64_t background, ChunkFaces& chunk, SimplexMesh& out)
{
  std::vector<FanItem>& items = chunk.Items;
  items.clear();
  for (int64_t i = table.Offsets[v]; i < table.Offsets[v + 1]; ++i)
  {
    const int64_t e = table.Corners[i];
    const int s = static_cast<int>(e & 1);
    const int64_t t = (e >> 1) / 3;
    const auto tv = Oriented(tris, t, s);
    const int k = tv[0] == v ? 0 : (tv[1] == v ? 1 : 2);
    items.push_back({ pairs[2 * t + s], t, tv[(k + 1) % 3], tv[(k + 2) % 3], s, k });
  }
  std::sort(items.begin(), items.end(),
    [](const FanItem& x, const FanItem& y)
    { return x.Label != y.Label ? x.Label < y.Label : x.T < y.T; });
  for (size_t a = 0; a < items.size() && chunk.Error.empty();)
  {
    size_t b = a;
    while (b < items.size() && items[b].Label == items[a].Label)
      ++b;
    chunk.Error = LinkFan(v, a, b, chunk, out);
    if (chunk.Error.empty())
      chunk.Error = FanFace(v, a, b, pairs, background, chunk);
    a = b;
  }
}

// The chunks' faces concatenated in vertex order.
void ConcatenateFaces(const std::vector<ChunkFaces>& chunks, SimplexMesh& out)
{
  int64_t nf = 0, nfv = 0;
  for (const ChunkFaces& c : chunks)
  {
    nf += static_cast<int64_t>(c.Source.size());
    nfv += static_cast<int64_t>(c.Verts.size());
  }
  out.FaceOffsets.reserve(nf + 1);
  out.FaceVerts.reserve(nfv);
  out.FacePairs.reserve(2 * nf);
  out.FaceSource.reserve(nf);
  out.FaceOffsets.push_back(0);
  for (const ChunkFaces& c : chunks)
  {
    const int64_t base = static_cast<int64_t>(out.FaceVerts.size());
    out.FaceVerts.insert(out.FaceVerts.end(), c.Verts.begin(), c.Verts.end());
    for (size_t i = 1; i < c.Offsets.size(); ++i)
      out.FaceOffsets.push_back(base + c.Offsets[i]);
    out.FacePairs.insert(out.FacePairs.end(), c.Pairs.begin(), c.Pairs.end());
    out.FaceSource.insert(out.FaceSource.end(), c.Source.begin(), c.Source.end());
  }
}
}

// The steps: CornersByVertex; per chunk of 4,096 vertices in parallel, each vertex's faces
// (VertexFaces: one fan per label, LinkFan and FanFace; each (triangle, slot, edge) is written
// once, from the edge's first vertex, so vertices can be processed in parallel);
// ConcatenateFaces; then the vertices placed (PlaceSimplexVertices).
template <typename PointT>
std::string BuildSimplexMesh(const PointT* points, const int64_t* tris, int64_t numTris,
  const int64_t* pairs, int64_t background, SimplexMesh& out, SimplexPlacement placement)
{
  out = SimplexMesh();
  out.Background = background;
  out.Pairs.assign(pairs, pairs + 2 * numTris);
  out.Neighbors.assign(6 * numTris, -1);
  out.Points.resize(3 * numTris);
  CornerTable table;
  std::string error = CornersByVertex(tris, numTris, pairs, background, table);
  if (!error.empty())
    return error;
  const int64_t numPoints = table.NumPoints;
  const int64_t grain = 4096;
  std::vector<ChunkFaces> chunks((numPoints + grain - 1) / grain);
  vtkSMPTools::For(0, static_cast<int64_t>(chunks.size()), 1,
    [&](int64_t cb, int64_t ce)
    {
      for (int64_t c = cb; c < ce; ++c)
      {
        const int64_t vb = c * grain, ve = std::min(numPoints, vb + grain);
        for (int64_t v = vb; v < ve && chunks[c].Error.empty(); ++v)
          VertexFaces(v, table, tris, pairs, background, chunks[c], out);
      }
    });
  for (const ChunkFaces& c : chunks)
    if (!c.Error.empty())
      return c.Error;
  ConcatenateFaces(chunks, out);
  std::vector<double> p(3 * numPoints);
  for (int64_t i = 0; i < 3 * numPoints; ++i)
    p[i] = double(points[i]);
  PlaceSimplexVertices(out, p.data(), tris, placement);
  return std::string();
}

template std::string BuildSimplexMesh<float>(
  const float*, const int64_t*, int64_t, const int64_t*, int64_t, SimplexMesh&, SimplexPlacement);
template std::string BuildSimplexMesh<double>(
  const double*, const int64_t*, int64_t, const int64_t*, int64_t, SimplexMesh&, SimplexPlacement);

std::vector<int64_t> VertexFaceTable(const SimplexMesh& mesh)
{
  const int64_t nv = mesh.NumberOfVertices();
  std::vector<int64_t> vf(6 * nv, -1);
  std::vector<unsigned char> fill(2 * nv, 0);
  for (int64_t f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    for (int c = 0; c < 2; ++c)
    {
      const int64_t m = mesh.FacePairs[2 * f + c];
      if (m == mesh.Background)
        continue;
      for (int64_t i = mesh.FaceOffsets[f]; i < mesh.FaceOffsets[f + 1]; ++i)
      {
        const int64_t t = mesh.FaceVerts[i];
        const int s = mesh.Pairs[2 * t] == m ? 0 : 1;
        if (mesh.Pairs[2 * t + s] != m || fill[2 * t + s] >= 3)
          continue; // reported by ValidateSimplexMesh
        vf[6 * t + 3 * s + fill[2 * t + s]++] = f;
      }
    }
  }
  return vf;
}

namespace detail
{
void PlaceVertices(const SimplexMesh& mesh, const double* points, const int64_t* tris,
  SimplexPlacement placement, double* outPoints, const std::vector<int64_t>* table)
{
  const int64_t nv = mesh.NumberOfVertices();
  const int64_t nf = mesh.NumberOfFaces();
  if (placement == SimplexPlacement::Centroid)
  {
    vtkSMPTools::For(0, nv, 2048,
      [&](int64_t first, int64_t last)
      {
        for (int64_t t = first; t < last; ++t)
          for (int d = 0; d < 3; ++d)
            outPoints[3 * t + d] = (points[3 * tris[3 * t] + d] + points[3 * tris[3 * t + 1] + d] +
                                     points[3 * tris[3 * t + 2] + d]) /
              3.0;
      });
    return;
  }
  // The normal of each face's source vertex in the face's label: the sum of the area normals
  // of the label's triangles around it (wound outward from the label), i.e. of the face's
  // vertices' triangles. A shared face's normal serves both labels (sign is irrelevant).
  std::vector<double> faceNormal(3 * nf, 0.0);
  vtkSMPTools::For(0, nf, 2048,
    [&](int64_t first, int64_t last)
    {
      for (int64_t f = first; f < last; ++f)
      {
        const int64_t m = mesh.FacePairs[2 * f];
        double n[3] = { 0, 0, 0 };
        for (int64_t i = mesh.FaceOffsets[f]; i < mesh.FaceOffsets[f + 1]; ++i)
        {
          const int64_t t = mesh.FaceVerts[i];
          double a[3];
          Cross(points + 3 * tris[3 * t], points + 3 * tris[3 * t + 1],
            points + 3 * tris[3 * t + 2], a);
          const double sign = mesh.Pairs[2 * t] == m ? 1.0 : -1.0;
          for (int d = 0; d < 3; ++d)
            n[d] += sign * a[d];
        }
        for (int d = 0; d < 3; ++d)
          faceNormal[3 * f + d] = n[d];
      }
    });
  std::vector<int64_t> own;
  if (!table)
    own = VertexFaceTable(mesh);
  const std::vector<int64_t>& vf = table ? *table : own;
  vtkSMPTools::For(0, nv, 2048,
    [&](int64_t first, int64_t last)
    {
      for (int64_t t = first; t < last; ++t)
      {
        const int s = IsLabelSlot(mesh.Pairs.data(), t, 0, mesh.Background) ? 0 : 1;
        PlaneFit fit;
        for (int k = 0; k < 3; ++k)
          fit.AddPoint(points + 3 * tris[3 * t + k]);
        double c[3];
        fit.Centre(c);
        for (int k = 0; k < 3; ++k)
        {
          const int64_t src = tris[3 * t + k];
          fit.AddSpread(points + 3 * src, c);
          for (int j = 0; j < 3; ++j)
          {
            const int64_t f = vf[6 * t + 3 * s + j];
            if (f >= 0 && mesh.FaceSource[f] == src)
            {
              fit.AddPlane(points + 3 * src, &faceNormal[3 * f]);
              break;
            }
          }
        }
        fit.Solve(c, outPoints + 3 * t);
      }
    });
}
}

void PlaceSimplexVertices(
  SimplexMesh& mesh, const double* points, const int64_t* tris, SimplexPlacement placement)
{
  PlaceVertices(mesh, points, tris, placement, mesh.Points.data(), nullptr);
}
}
