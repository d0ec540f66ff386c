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

std::vector<SimplexSubMeshStats> AnalyzeSimplexSubMeshes(const double* points, int64_t numVerts,
  const int64_t* pairs, const int64_t* faceOffsets, const int64_t* faceVerts, int64_t numFaces,
  const int64_t* facePairs, int64_t background)
{
  std::vector<int64_t> labels;
  for (int64_t v = 0; v < numVerts; ++v)
    for (int s = 0; s < 2; ++s)
      if (IsLabelSlot(pairs, v, s, background))
        labels.push_back(pairs[2 * v + s]);
  std::sort(labels.begin(), labels.end());
  labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
  auto index = [&](int64_t l) -> int64_t
  {
    auto it = std::lower_bound(labels.begin(), labels.end(), l);
    return it != labels.end() && *it == l ? it - labels.begin() : -1;
  };
  std::vector<SimplexSubMeshStats> out(labels.size());
  for (size_t i = 0; i < labels.size(); ++i)
    out[i].Label = labels[i];
  // (label index, vertex) -> membership; edges as (label index, min, max).
  std::vector<std::array<int64_t, 3>> edges;
  for (int64_t f = 0; f < numFaces; ++f)
  {
    const int64_t b = faceOffsets[f], e = faceOffsets[f + 1];
    int64_t fl[2] = { background, background };
    if (facePairs)
    {
      fl[0] = facePairs[2 * f];
      fl[1] = facePairs[2 * f + 1];
    }
    else if (e > b && faceVerts[b] >= 0 && faceVerts[b] < numVerts)
    {
      int n = 0;
      for (int s = 0; s < 2; ++s)
      {
        const int64_t m = pairs[2 * faceVerts[b] + s];
        if (!IsLabelSlot(pairs, faceVerts[b], s, background))
          continue;
        bool all = true;
        for (int64_t i = b; i < e && all; ++i)
          all = faceVerts[i] >= 0 && faceVerts[i] < numVerts &&
            (pairs[2 * faceVerts[i]] == m || pairs[2 * faceVerts[i] + 1] == m);
        if (all)
          fl[n++] = m;
      }
    }
    std::vector<int64_t> sorted(faceVerts + b, faceVerts + e);
    std::sort(sorted.begin(), sorted.end());
    bool simple = e - b >= 3 && std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end() &&
      (sorted.empty() || (sorted.front() >= 0 && sorted.back() < numVerts));
    for (int c = 0; c < 2; ++c)
    {
      const int64_t li = fl[c] == background ? -1 : index(fl[c]);
      if (li < 0)
        continue;
      auto& st = out[li];
      ++st.Faces;
      bool onLabel = simple;
      for (int64_t i = b; i < e && onLabel; ++i)
        onLabel = pairs[2 * faceVerts[i]] == fl[c] || pairs[2 * faceVerts[i] + 1] == fl[c];
      if (!onLabel)
      {
        ++st.NonSimpleFaces;
        continue;
      }
      for (int64_t i = b; i < e; ++i)
      {
        const int64_t u = faceVerts[i], w = faceVerts[i + 1 < e ? i + 1 : b];
        edges.push_back({ li, std::min(u, w), std::max(u, w) });
      }
      // Area: fan from the vertex centroid.
      double m[3] = { 0, 0, 0 };
      for (int64_t i = b; i < e; ++i)
        for (int d = 0; d < 3; ++d)
          m[d] += points[3 * faceVerts[i] + d] / double(e - b);
      for (int64_t i = b; i < e; ++i)
      {
        double n[3];
        Cross(m, points + 3 * faceVerts[i], points + 3 * faceVerts[i + 1 < e ? i + 1 : b], n);
        st.Area += 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      }
    }
  }
  std::sort(edges.begin(), edges.end());
  // Per (label, vertex): distinct neighbours; union-find for components.
  std::vector<std::array<int64_t, 3>> nb; // (label index, vertex, neighbour)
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
  for (size_t li = 0; li < labels.size(); ++li)
  {
    auto& st = out[li];
    std::vector<int64_t> verts;
    for (int64_t v = 0; v < numVerts; ++v)
      if (IsLabelSlot(pairs, v, 0, background) && pairs[2 * v] == labels[li])
        verts.push_back(v);
      else if (IsLabelSlot(pairs, v, 1, background) && pairs[2 * v + 1] == labels[li])
        verts.push_back(v);
    st.Vertices = static_cast<int64_t>(verts.size());
    std::vector<int64_t> uf(verts.size());
    std::iota(uf.begin(), uf.end(), 0);
    std::function<int64_t(int64_t)> root = [&](int64_t x)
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
    auto lo = std::lower_bound(nb.begin(), nb.end(), std::array<int64_t, 3>{ int64_t(li), -1, -1 });
    std::vector<int64_t> degree(verts.size(), 0);
    for (auto it = lo; it != nb.end() && (*it)[0] == int64_t(li); ++it)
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
