// SPDX-License-Identifier: BSD-3-Clause
// Per-label analysis of a simplex mesh: sub-mesh counts, Euler characteristic, genus and
// components (AnalyzeSimplexSubMeshes, CountSubMeshes).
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
/// The analysis' inputs, as AnalyzeSimplexSubMeshes receives them.
struct SubMeshInput
{
  const double* Points;
  int64_t NumVerts;
  const int64_t* Pairs;
  const int64_t* FaceOffsets;
  const int64_t* FaceVerts;
  int64_t NumFaces;
  const int64_t* FacePairs;
  int64_t Background;
};

/// Pass 1: the sorted distinct labels named by any vertex's label slots.
std::vector<int64_t> CollectLabels(const SubMeshInput& in)
{
  std::vector<int64_t> labels;
  for (int64_t v = 0; v < in.NumVerts; ++v)
    for (int s = 0; s < 2; ++s)
      if (IsLabelSlot(in.Pairs, v, s, in.Background))
        labels.push_back(in.Pairs[2 * v + s]);
  std::sort(labels.begin(), labels.end());
  labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
  return labels;
}

/// The two labels face f separates: its FacePairs entry, or else the labels its first vertex
/// shares with every other vertex of the face.
void FaceLabels(const SubMeshInput& in, int64_t f, int64_t fl[2])
{
  const int64_t b = in.FaceOffsets[f], e = in.FaceOffsets[f + 1];
  fl[0] = fl[1] = in.Background;
  if (in.FacePairs)
  {
    fl[0] = in.FacePairs[2 * f];
    fl[1] = in.FacePairs[2 * f + 1];
    return;
  }
  if (!(e > b && in.FaceVerts[b] >= 0 && in.FaceVerts[b] < in.NumVerts))
    return;
  int n = 0;
  for (int s = 0; s < 2; ++s)
  {
    const int64_t m = in.Pairs[2 * in.FaceVerts[b] + s];
    if (!IsLabelSlot(in.Pairs, in.FaceVerts[b], s, in.Background))
      continue;
    bool all = true;
    for (int64_t i = b; i < e && all; ++i)
      all = in.FaceVerts[i] >= 0 && in.FaceVerts[i] < in.NumVerts &&
        (in.Pairs[2 * in.FaceVerts[i]] == m || in.Pairs[2 * in.FaceVerts[i] + 1] == m);
    if (all)
      fl[n++] = m;
  }
}

/// Whether face f has at least 3 distinct, valid vertices.
bool IsSimpleFace(const SubMeshInput& in, int64_t f)
{
  const int64_t b = in.FaceOffsets[f], e = in.FaceOffsets[f + 1];
  std::vector<int64_t> sorted(in.FaceVerts + b, in.FaceVerts + e);
  std::sort(sorted.begin(), sorted.end());
  return e - b >= 3 && std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end() &&
    (sorted.empty() || (sorted.front() >= 0 && sorted.back() < in.NumVerts));
}

/// Adds face f's area to `area`, triangle by triangle (a fan from its vertex centroid).
void AddFaceArea(const SubMeshInput& in, int64_t f, double& area)
{
  const int64_t b = in.FaceOffsets[f], e = in.FaceOffsets[f + 1];
  const int64_t* fv = in.FaceVerts;
  double m[3] = { 0, 0, 0 };
  for (int64_t i = b; i < e; ++i)
    for (int d = 0; d < 3; ++d)
      m[d] += in.Points[3 * fv[i] + d] / double(e - b);
  for (int64_t i = b; i < e; ++i)
  {
    double n[3];
    Cross(m, in.Points + 3 * fv[i], in.Points + 3 * fv[i + 1 < e ? i + 1 : b], n);
    area += 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  }
}

/// Pass 2: every face counted for the (one or two) labels it bounds, its edges recorded as
/// (label index, min, max) and its area added; a face not on its label is non-simple.
void CountFaces(const SubMeshInput& in, const std::vector<int64_t>& labels,
  std::vector<SimplexSubMeshStats>& out, std::vector<std::array<int64_t, 3>>& edges)
{
  auto index = [&](int64_t l) -> int64_t
  {
    auto it = std::lower_bound(labels.begin(), labels.end(), l);
    return it != labels.end() && *it == l ? it - labels.begin() : -1;
  };
  for (int64_t f = 0; f < in.NumFaces; ++f)
  {
    const int64_t b = in.FaceOffsets[f], e = in.FaceOffsets[f + 1];
    int64_t fl[2];
    FaceLabels(in, f, fl);
    const bool simple = IsSimpleFace(in, f);
    for (int c = 0; c < 2; ++c)
    {
      const int64_t li = fl[c] == in.Background ? -1 : index(fl[c]);
      if (li < 0)
        continue;
      auto& st = out[li];
      ++st.Faces;
      bool onLabel = simple;
      for (int64_t i = b; i < e && onLabel; ++i)
        onLabel =
          in.Pairs[2 * in.FaceVerts[i]] == fl[c] || in.Pairs[2 * in.FaceVerts[i] + 1] == fl[c];
      if (!onLabel)
      {
        ++st.NonSimpleFaces;
        continue;
      }
      for (int64_t i = b; i < e; ++i)
      {
        const int64_t u = in.FaceVerts[i], w = in.FaceVerts[i + 1 < e ? i + 1 : b];
        edges.push_back({ li, std::min(u, w), std::max(u, w) });
      }
      AddFaceArea(in, f, st.Area);
    }
  }
}

/// Pass 3: distinct edges per label (and those not in exactly two faces); returns the sorted
/// (label index, vertex, neighbour) adjacency.
std::vector<std::array<int64_t, 3>> CountEdges(
  std::vector<std::array<int64_t, 3>>& edges, std::vector<SimplexSubMeshStats>& out)
{
  std::sort(edges.begin(), edges.end());
  std::vector<std::array<int64_t, 3>> nb;
  for (size_t a = 0; a < edges.size();)
  {
    size_t b = a;
    while (b < edges.size() && edges[b] == edges[a])
      ++b;
    auto& st = out[edges[a][0]];
    ++st.Edges;
    if (b - a != 2)
      ++st.EdgesNotInTwoFaces;
    nb.push_back({ edges[a][0], edges[a][1], edges[a][2] });
    nb.push_back({ edges[a][0], edges[a][2], edges[a][1] });
    a = b;
  }
  std::sort(nb.begin(), nb.end());
  return nb;
}

/// Pass 4, per label: its vertices, their degrees (on the label's sub-mesh) and components
/// (union-find over the adjacency), then the Euler characteristic and genus.
void CountVertices(const SubMeshInput& in, int64_t li, int64_t label,
  const std::vector<std::array<int64_t, 3>>& nb, SimplexSubMeshStats& st)
{
  std::vector<int64_t> verts;
  for (int64_t v = 0; v < in.NumVerts; ++v)
    if (IsLabelSlot(in.Pairs, v, 0, in.Background) && in.Pairs[2 * v] == label)
      verts.push_back(v);
    else if (IsLabelSlot(in.Pairs, v, 1, in.Background) && in.Pairs[2 * v + 1] == label)
      verts.push_back(v);
  st.Vertices = static_cast<int64_t>(verts.size());
  std::vector<int64_t> uf(verts.size());
  std::iota(uf.begin(), uf.end(), 0);
  auto root = [&](int64_t x)
  {
    while (uf[x] != x)
      x = uf[x] = uf[uf[x]];
    return x;
  };
  auto local = [&](int64_t v)
  {
    auto it = std::lower_bound(verts.begin(), verts.end(), v);
    return it != verts.end() && *it == v ? it - verts.begin() : -1;
  };
  auto lo = std::lower_bound(nb.begin(), nb.end(), std::array<int64_t, 3>{ li, -1, -1 });
  std::vector<int64_t> degree(verts.size(), 0);
  for (auto it = lo; it != nb.end() && (*it)[0] == li; ++it)
  {
    const int64_t a = local((*it)[1]), b = local((*it)[2]);
    if (a < 0 || b < 0)
      continue;
    ++degree[a];
    uf[root(a)] = root(b);
  }
  for (size_t i = 0; i < verts.size(); ++i)
  {
    st.VerticesNotDegree3 += degree[i] != 3;
    st.Components += root(static_cast<int64_t>(i)) == static_cast<int64_t>(i);
  }
  st.EulerCharacteristic = st.Vertices - st.Edges + st.Faces;
  st.Genus = 0.5 * double(2 * st.Components - st.EulerCharacteristic);
}
} // namespace

std::vector<SimplexSubMeshStats> AnalyzeSimplexSubMeshes(const double* points, int64_t numVerts,
  const int64_t* pairs, const int64_t* faceOffsets, const int64_t* faceVerts, int64_t numFaces,
  const int64_t* facePairs, int64_t background)
{
  const SubMeshInput in{ points, numVerts, pairs, faceOffsets, faceVerts, numFaces, facePairs,
    background };
  const std::vector<int64_t> labels = CollectLabels(in);
  std::vector<SimplexSubMeshStats> out(labels.size());
  for (size_t i = 0; i < labels.size(); ++i)
    out[i].Label = labels[i];
  std::vector<std::array<int64_t, 3>> edges;
  CountFaces(in, labels, out, edges);
  const auto nb = CountEdges(edges, out);
  for (size_t li = 0; li < labels.size(); ++li)
    CountVertices(in, static_cast<int64_t>(li), labels[li], nb, out[li]);
  return out;
}

std::vector<SubMeshCounts> CountSubMeshes(const SimplexMesh& mesh)
{
  std::vector<int64_t> labels;
  for (int64_t l : mesh.Pairs)
  {
    if (l != mesh.Background)
    {
      labels.push_back(l);
    }
  }
  std::sort(labels.begin(), labels.end());
  labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
  std::vector<SubMeshCounts> out(labels.size());
  auto index = [&](int64_t l) {
    return static_cast<size_t>(std::lower_bound(labels.begin(), labels.end(), l) - labels.begin());
  };
  for (size_t i = 0; i < labels.size(); ++i)
  {
    out[i].Label = labels[i];
  }
  for (int64_t v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    for (int s = 0; s < 2; ++s)
    {
      const int64_t m = mesh.Pairs[2 * v + s];
      if (IsLabelSlot(mesh.Pairs.data(), v, s, mesh.Background))
      {
        out[index(m)].Vertices += 1;
        out[index(m)].Edges += 3; // halved below: each edge is seen from both ends
      }
    }
  }
  for (int64_t f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    for (int c = 0; c < 2; ++c)
    {
      const int64_t m = mesh.FacePairs[2 * f + c];
      if (m != mesh.Background)
      {
        out[index(m)].Faces += 1;
      }
    }
  }
  for (auto& s : out)
  {
    s.Edges /= 2;
  }
  return out;
}
}
