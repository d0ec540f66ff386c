// SPDX-License-Identifier: BSD-3-Clause
// ValidateSimplexMesh: every invariant of a multi-material 2-simplex mesh (listed in
// mmSimplexMesh.h), each violation reported with the vertex or face that breaks it.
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
// ValidateSimplexMesh's checks, in order; each returns the first violation.

// Each (vertex, label) has 3 distinct neighbours that name it back.
std::string CheckNeighbours(const SimplexMesh& mesh)
{
  std::ostringstream os;
  const int64_t nv = mesh.NumberOfVertices();
  for (int64_t v = 0; v < nv; ++v)
    for (int s = 0; s < 2; ++s)
    {
      if (!IsLabelSlot(mesh.Pairs.data(), v, s, mesh.Background))
        continue;
      const int64_t m = mesh.Pairs[2 * v + s];
      const int64_t* n = &mesh.Neighbors[6 * v + 3 * s];
      for (int k = 0; k < 3; ++k)
      {
        if (n[k] < 0 || n[k] >= nv || n[k] == v || n[k] == n[(k + 1) % 3])
        {
          os << "vertex " << v << " does not have 3 distinct neighbours in the sub-mesh of label "
             << m;
          return os.str();
        }
        const int64_t* back = mesh.NeighborsIn(n[k], m);
        if (!back || (back[0] != v && back[1] != v && back[2] != v))
        {
          os << "vertex " << v << " and its neighbour " << n[k] << " disagree in label " << m;
          return os.str();
        }
      }
    }
  return std::string();
}

// Faces are cycles of at least 3 neighbours; `memberships` counts each (vertex, label)'s faces.
std::string CheckFaceCycles(const SimplexMesh& mesh, std::vector<unsigned char>& memberships)
{
  std::ostringstream os;
  const int64_t nv = mesh.NumberOfVertices();
  memberships.assign(2 * nv, 0);
  for (int64_t f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    const int64_t b = mesh.FaceOffsets[f], e = mesh.FaceOffsets[f + 1];
    if (e - b < 3)
    {
      os << "face " << f << " has " << (e - b) << " vertices";
      return os.str();
    }
    for (int c = 0; c < 2; ++c)
    {
      const int64_t m = mesh.FacePairs[2 * f + c];
      if (m == mesh.Background)
        continue;
      for (int64_t i = b; i < e; ++i)
      {
        const int64_t u = mesh.FaceVerts[i], w = mesh.FaceVerts[i + 1 < e ? i + 1 : b];
        const int64_t* n = (u >= 0 && u < nv) ? mesh.NeighborsIn(u, m) : nullptr;
        if (!n || (n[0] != w && n[1] != w && n[2] != w))
        {
          os << "face " << f << ": consecutive vertices " << u << ", " << w
             << " are not neighbours in label " << m;
          return os.str();
        }
        const int s = mesh.Pairs[2 * u] == m ? 0 : 1;
        if (memberships[2 * u + s] < 255)
          ++memberships[2 * u + s];
      }
    }
  }
  return std::string();
}

// Each vertex in exactly 3 faces per label, whose successors and predecessors of it are its 3
// neighbours: then every sub-mesh edge lies in exactly 2 faces, traversed once each way.
std::string CheckVertexFaces(const SimplexMesh& mesh, const std::vector<unsigned char>& memberships,
  const std::vector<int64_t>& vf)
{
  std::ostringstream os;
  for (int64_t v = 0; v < mesh.NumberOfVertices(); ++v)
    for (int s = 0; s < 2; ++s)
    {
      if (!IsLabelSlot(mesh.Pairs.data(), v, s, mesh.Background))
        continue;
      const int64_t m = mesh.Pairs[2 * v + s];
      if (memberships[2 * v + s] != 3)
      {
        os << "vertex " << v << " is in " << int(memberships[2 * v + s]) << " faces of label " << m
           << " instead of 3";
        return os.str();
      }
      int64_t pred[3], succ[3], nb[3];
      for (int j = 0; j < 3; ++j)
      {
        PredSucc(mesh, vf[6 * v + 3 * s + j], v, m, pred[j], succ[j]);
        nb[j] = mesh.Neighbors[6 * v + 3 * s + j];
      }
      std::sort(pred, pred + 3);
      std::sort(succ, succ + 3);
      std::sort(nb, nb + 3);
      if (!std::equal(pred, pred + 3, nb) || !std::equal(succ, succ + 3, nb))
      {
        os << "the faces of label " << m << " around vertex " << v
           << " do not each hold one of its edges in each direction (an edge of label " << m
           << " is not in exactly 2 consistently oriented faces)";
        return os.str();
      }
    }
  return std::string();
}

// Sources are non-negative and distinct per label (faces grouped by source, counting sort).
std::string CheckSourcesDistinct(const SimplexMesh& mesh)
{
  std::ostringstream os;
  const int64_t nf = mesh.NumberOfFaces();
  int64_t numSources = 0;
  for (int64_t src : mesh.FaceSource)
  {
    if (src < 0)
    {
      os << "a face has the negative source vertex " << src;
      return os.str();
    }
    numSources = std::max(numSources, src + 1);
  }
  std::vector<int64_t> so(numSources + 1, 0), sf(nf);
  for (int64_t f = 0; f < nf; ++f)
    ++so[mesh.FaceSource[f] + 1];
  std::partial_sum(so.begin(), so.end(), so.begin());
  std::vector<int64_t> fill(so.begin(), so.end() - 1);
  for (int64_t f = 0; f < nf; ++f)
    sf[fill[mesh.FaceSource[f]]++] = f;
  for (int64_t src = 0; src < numSources; ++src)
    for (int64_t i = so[src]; i < so[src + 1]; ++i)
      for (int64_t j = so[src]; j < i; ++j)
        for (int ci = 0; ci < 2; ++ci)
          for (int cj = 0; cj < 2; ++cj)
          {
            const int64_t li = mesh.FacePairs[2 * sf[i] + ci], lj = mesh.FacePairs[2 * sf[j] + cj];
            if (li == lj && li != mesh.Background)
            {
              os << "faces " << sf[j] << " and " << sf[i] << " of label " << li
                 << " are dual to the same triangle-mesh vertex " << src;
              return os.str();
            }
          }
  return std::string();
}

// A vertex on two labels is the same triangle in both sub-meshes: its faces there are dual to
// the same three triangle-mesh vertices.
std::string CheckSharedVertices(const SimplexMesh& mesh, const std::vector<int64_t>& vf)
{
  std::ostringstream os;
  for (int64_t v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    if (!IsLabelSlot(mesh.Pairs.data(), v, 0, mesh.Background) ||
      !IsLabelSlot(mesh.Pairs.data(), v, 1, mesh.Background))
      continue;
    int64_t a[3], b[3];
    for (int j = 0; j < 3; ++j)
    {
      a[j] = mesh.FaceSource[vf[6 * v + j]];
      b[j] = mesh.FaceSource[vf[6 * v + 3 + j]];
    }
    std::sort(a, a + 3);
    std::sort(b, b + 3);
    if (!std::equal(a, a + 3, b))
    {
      os << "vertex " << v << " on labels " << mesh.Pairs[2 * v] << " and " << mesh.Pairs[2 * v + 1]
         << " is not the same triangle in both sub-meshes (their faces are dual to different "
            "triangle-mesh vertices)";
      return os.str();
    }
  }
  return std::string();
}
}

// The checks, in order: CheckNeighbours, CheckFaceCycles, CheckVertexFaces,
// CheckSourcesDistinct, CheckSharedVertices.
std::string ValidateSimplexMesh(const SimplexMesh& mesh)
{
  std::vector<unsigned char> memberships;
  std::string error = CheckNeighbours(mesh);
  if (error.empty())
    error = CheckFaceCycles(mesh, memberships);
  if (!error.empty())
    return error;
  const std::vector<int64_t> vf = VertexFaceTable(mesh);
  error = CheckVertexFaces(mesh, memberships, vf);
  if (error.empty())
    error = CheckSourcesDistinct(mesh);
  if (error.empty())
    error = CheckSharedVertices(mesh, vf);
  return error;
}
}
