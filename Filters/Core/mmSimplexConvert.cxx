// SPDX-License-Identifier: BSD-3-Clause
// The two conversions of an existing simplex mesh: from its faces as stored in a vtkPolyData
// (SimplexMeshFromFaces) and back to triangles (SimplexMeshToTriangles, the dual's dual).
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

std::string SimplexMeshFromFaces(const double* points, int64_t numVerts, const int64_t* pairs,
  const int64_t* faceOffsets, const int64_t* faceVerts, int64_t numFaces, const int64_t* facePairs,
  const int64_t* faceSource, int64_t background, SimplexMesh& out)
{
  out = SimplexMesh();
  out.Background = background;
  out.Points.assign(points, points + 3 * numVerts);
  out.Pairs.assign(pairs, pairs + 2 * numVerts);
  out.FaceOffsets.assign(faceOffsets, faceOffsets + numFaces + 1);
  out.FaceVerts.assign(faceVerts, faceVerts + faceOffsets[numFaces]);
  return SimplexMeshFromFaces(out, facePairs, faceSource);
}

namespace
{
// SimplexMeshFromFaces' steps (see it for the order). The faces are counted by their offsets:
// FaceSource, which NumberOfFaces() counts, is filled last.
int64_t FaceCount(const SimplexMesh& m)
{
  return static_cast<int64_t>(m.FaceOffsets.size()) - 1;
}

// Every vertex has a label other than the background.
std::string CheckVertexLabels(const SimplexMesh& out)
{
  std::ostringstream os;
  const int64_t* pairs = out.Pairs.data();
  for (int64_t v = 0; v < out.NumberOfVertices(); ++v)
  {
    if (!IsLabelSlot(pairs, v, 0, out.Background) && !IsLabelSlot(pairs, v, 1, out.Background))
    {
      os << "vertex " << v << " has no label other than the background (" << pairs[2 * v] << ", "
         << pairs[2 * v + 1] << ")";
      return os.str();
    }
  }
  return std::string();
}

// Each face: at least 3 valid vertices, and its labels: given (facePairs, the background
// second), else the labels common to all its vertices in the first vertex's slot order.
std::string FaceLabels(SimplexMesh& out, const int64_t* facePairs)
{
  std::ostringstream os;
  const int64_t background = out.Background, numVerts = out.NumberOfVertices();
  const int64_t* pairs = out.Pairs.data();
  const int64_t* faceVerts = out.FaceVerts.data();
  for (int64_t f = 0; f < FaceCount(out); ++f)
  {
    const int64_t b = out.FaceOffsets[f], e = out.FaceOffsets[f + 1];
    if (e - b < 3)
    {
      os << "face " << f << " has " << (e - b) << " vertices (a simplex face needs at least 3)";
      return os.str();
    }
    for (int64_t i = b; i < e; ++i)
    {
      if (faceVerts[i] < 0 || faceVerts[i] >= numVerts)
      {
        os << "face " << f << " refers to vertex " << faceVerts[i] << " of " << numVerts;
        return os.str();
      }
    }
    if (facePairs)
    {
      out.FacePairs[2 * f] = facePairs[2 * f];
      out.FacePairs[2 * f + 1] = facePairs[2 * f + 1];
      if (out.FacePairs[2 * f] == background)
        std::swap(out.FacePairs[2 * f], out.FacePairs[2 * f + 1]);
      continue;
    }
    int64_t common[2] = { background, background };
    int nc = 0;
    for (int s = 0; s < 2; ++s)
    {
      const int64_t m = pairs[2 * faceVerts[b] + s];
      if (!IsLabelSlot(pairs, faceVerts[b], s, background))
        continue;
      bool all = true;
      for (int64_t i = b + 1; i < e && all; ++i)
        all = pairs[2 * faceVerts[i]] == m || pairs[2 * faceVerts[i] + 1] == m;
      if (all)
        common[nc++] = m;
    }
    if (nc == 0)
    {
      os << "the vertices of face " << f << " have no label in common";
      return os.str();
    }
    out.FacePairs[2 * f] = common[0];
    out.FacePairs[2 * f + 1] = common[1];
  }
  return std::string();
}

// Neighbours: in label m, v's successors in its 3 faces of m (ValidateSimplexMesh then checks
// that they are also its predecessors, i.e. every edge is in 2 faces).
std::string FaceNeighbours(SimplexMesh& out)
{
  std::ostringstream os;
  const int64_t background = out.Background, numVerts = out.NumberOfVertices();
  const int64_t* pairs = out.Pairs.data();
  const int64_t* faceVerts = out.FaceVerts.data();
  std::vector<unsigned char> count(2 * numVerts, 0);
  for (int64_t f = 0; f < FaceCount(out); ++f)
  {
    const int64_t b = out.FaceOffsets[f], e = out.FaceOffsets[f + 1];
    for (int c = 0; c < 2; ++c)
    {
      const int64_t m = out.FacePairs[2 * f + c];
      if (m == background)
        continue;
      for (int64_t i = b; i < e; ++i)
      {
        const int64_t u = faceVerts[i];
        // Successor in m's orientation (a shared face is stored in its first label's).
        const int64_t w =
          c == 0 ? faceVerts[i + 1 < e ? i + 1 : b] : faceVerts[i > b ? i - 1 : e - 1];
        const int su = pairs[2 * u] == m ? 0 : (pairs[2 * u + 1] == m ? 1 : -1);
        if (su < 0)
        {
          os << "face " << f << " of label " << m << " holds vertex " << u
             << ", which is not on label " << m;
          return os.str();
        }
        if (count[2 * u + su] >= 3)
        {
          os << "vertex " << u << " is in more than 3 faces of label " << m
             << " (a 2-simplex mesh needs exactly 3 neighbours)";
          return os.str();
        }
        out.Neighbors[6 * u + 3 * su + count[2 * u + su]++] = w;
      }
    }
  }
  for (int64_t v = 0; v < numVerts; ++v)
    for (int s = 0; s < 2; ++s)
      if (IsLabelSlot(pairs, v, s, background) && count[2 * v + s] != 3)
      {
        os << "vertex " << v << " has " << int(count[2 * v + s]) << " neighbours in label "
           << pairs[2 * v + s] << " (a 2-simplex mesh needs exactly 3)";
        return os.str();
      }
  return std::string();
}

// Union-find over the faces (path halving).
struct FaceSets
{
  std::vector<int64_t> Parent;
  explicit FaceSets(int64_t n)
    : Parent(n)
  {
    std::iota(this->Parent.begin(), this->Parent.end(), 0);
  }
  int64_t Root(int64_t x)
  {
    while (this->Parent[x] != x)
      x = this->Parent[x] = this->Parent[this->Parent[x]];
    return x;
  }
};

// Faces of two labels that traverse an edge of both labels in opposite directions are dual to
// the same triangle-mesh vertex.
void JoinAcrossEdges(const SimplexMesh& out, FaceSets& sets)
{
  const int64_t background = out.Background;
  const int64_t* pairs = out.Pairs.data();
  const int64_t* faceVerts = out.FaceVerts.data();
  std::vector<std::array<int64_t, 4>> dir; // (u, w, label, face): u -> w in label's orientation
  for (int64_t f = 0; f < FaceCount(out); ++f)
  {
    if (out.FacePairs[2 * f + 1] != background)
      continue; // a shared face is one face already
    const int64_t b = out.FaceOffsets[f], e = out.FaceOffsets[f + 1];
    for (int64_t i = b; i < e; ++i)
    {
      const int64_t u = faceVerts[i], w = faceVerts[i + 1 < e ? i + 1 : b];
      const bool twoLabels = IsLabelSlot(pairs, u, 0, background) &&
        IsLabelSlot(pairs, u, 1, background) && IsLabelSlot(pairs, w, 0, background) &&
        IsLabelSlot(pairs, w, 1, background);
      if (twoLabels)
        dir.push_back({ u, w, out.FacePairs[2 * f], f });
    }
  }
  std::sort(dir.begin(), dir.end());
  for (const auto& d : dir)
  {
    // The other label's face traversing w -> u.
    auto it = std::lower_bound(dir.begin(), dir.end(), std::array<int64_t, 4>{ d[1], d[0], 0, 0 },
      [](const std::array<int64_t, 4>& x, const std::array<int64_t, 4>& y)
      { return x[0] != y[0] ? x[0] < y[0] : x[1] < y[1]; });
    for (; it != dir.end() && (*it)[0] == d[1] && (*it)[1] == d[0]; ++it)
      if ((*it)[2] != d[2])
        sets.Parent[sets.Root((*it)[3])] = sets.Root(d[3]);
  }
}

// The faces of label slot s around vertex t in cyclic order (false if they do not close).
bool FaceCycle(
  const SimplexMesh& out, const std::vector<int64_t>& vf, int64_t t, int s, int64_t f[3])
{
  const int64_t m = out.Pairs[2 * t + s];
  int64_t pred[3], succ[3];
  for (int j = 0; j < 3; ++j)
    if (vf[6 * t + 3 * s + j] < 0 || !PredSucc(out, vf[6 * t + 3 * s + j], t, m, pred[j], succ[j]))
      return false;
  f[0] = vf[6 * t + 3 * s];
  int cur = 0;
  for (int c = 1; c < 3; ++c)
  {
    int next = -1;
    for (int j = 0; j < 3; ++j)
      if (succ[j] == pred[cur])
        next = j;
    if (next < 0)
      return false;
    f[c] = vf[6 * t + 3 * s + next];
    cur = next;
  }
  return true;
}

// At a vertex on two labels, the two sub-meshes' faces are the same three triangle corners in
// opposite cyclic order: one known pair fixes the others (until nothing changes).
void JoinAtVertices(const SimplexMesh& out, FaceSets& sets)
{
  const int64_t background = out.Background;
  const int64_t* pairs = out.Pairs.data();
  const std::vector<int64_t> vf = VertexFaceTable(out);
  for (bool changed = true; changed;)
  {
    changed = false;
    for (int64_t t = 0; t < out.NumberOfVertices(); ++t)
    {
      int64_t a[3], b[3];
      if (!IsLabelSlot(pairs, t, 0, background) || !IsLabelSlot(pairs, t, 1, background) ||
        !FaceCycle(out, vf, t, 0, a) || !FaceCycle(out, vf, t, 1, b))
        continue;
      for (int r = 0; r < 3; ++r)
      {
        // a[i] ~ b[(r - i) mod 3] (reversed order)
        bool known = false;
        for (int i = 0; i < 3 && !known; ++i)
          known = sets.Root(a[i]) == sets.Root(b[(r - i + 3) % 3]);
        if (!known)
          continue;
        for (int i = 0; i < 3; ++i)
          if (sets.Root(a[i]) != sets.Root(b[(r - i + 3) % 3]))
          {
            sets.Parent[sets.Root(b[(r - i + 3) % 3])] = sets.Root(a[i]);
            changed = true;
          }
        break;
      }
    }
  }
}

// The faces' sources (the triangle-mesh vertex each is dual to), derived when not given: the
// faces joined across edges and at two-label vertices, numbered in the order of first faces.
void DeriveFaceSources(SimplexMesh& out)
{
  const int64_t numFaces = FaceCount(out);
  FaceSets sets(numFaces);
  JoinAcrossEdges(out, sets);
  out.FaceSource.assign(numFaces, 0);
  JoinAtVertices(out, sets);
  std::vector<int64_t> id(numFaces, -1);
  int64_t next = 0;
  for (int64_t f = 0; f < numFaces; ++f)
  {
    const int64_t r = sets.Root(f);
    if (id[r] < 0)
      id[r] = next++;
    out.FaceSource[f] = id[r];
  }
}
}

// The steps: CheckVertexLabels, FaceLabels, FaceNeighbours, the faces' sources (given, or
// DeriveFaceSources), then ValidateSimplexMesh.
std::string SimplexMeshFromFaces(
  SimplexMesh& out, const int64_t* facePairs, const int64_t* faceSource)
{
  const int64_t numVerts = static_cast<int64_t>(out.Pairs.size() / 2);
  const int64_t numFaces = static_cast<int64_t>(out.FaceOffsets.size()) - 1;
  out.FacePairs.assign(2 * numFaces, out.Background);
  out.FaceSource.clear();
  out.Neighbors.assign(6 * numVerts, -1);
  std::string error = CheckVertexLabels(out);
  if (error.empty())
    error = FaceLabels(out, facePairs);
  if (error.empty())
    error = FaceNeighbours(out);
  if (!error.empty())
    return error;
  if (faceSource)
    out.FaceSource.assign(faceSource, faceSource + numFaces);
  else
    DeriveFaceSources(out);
  return ValidateSimplexMesh(out);
}

namespace
{
// SimplexMeshToTriangles' steps (see it for the order).

// Triangle t: the sources of the three faces around simplex vertex t in its first label, in
// cyclic order (the face after F is the one whose successor of t is F's predecessor), starting
// with the face whose successor is the neighbour across the triangle's edge 2, so that a round
// trip keeps each triangle's first corner. False if they are not three consistently ordered
// faces.
bool DualTriangle(const SimplexMesh& mesh, const std::vector<int64_t>& vf, int64_t t, int64_t* tri)
{
  const int s = IsLabelSlot(mesh.Pairs.data(), t, 0, mesh.Background) ? 0 : 1;
  const int64_t m = mesh.Pairs[2 * t + s];
  int64_t pred[3], succ[3], face[3];
  bool ok = m != mesh.Background;
  for (int j = 0; j < 3 && ok; ++j)
  {
    face[j] = vf[6 * t + 3 * s + j];
    ok = face[j] >= 0 && PredSucc(mesh, face[j], t, m, pred[j], succ[j]);
  }
  if (!ok)
    return false;
  int order[3] = { 0, -1, -1 };
  for (int j = 0; j < 3; ++j)
    if (succ[j] == mesh.Neighbors[6 * t + 3 * s + 2])
      order[0] = j;
  for (int c = 1; c < 3 && ok; ++c)
  {
    int next = -1;
    for (int j = 0; j < 3; ++j)
      if (succ[j] == pred[order[c - 1]])
        next = j;
    ok = next >= 0 && next != order[0];
    order[c] = next;
  }
  if (!(ok && order[1] != order[2] && succ[order[0]] == pred[order[2]]))
    return false;
  const int64_t o[3] = { mesh.FaceSource[face[order[0]]], mesh.FaceSource[face[order[1]]],
    mesh.FaceSource[face[order[2]]] };
  tri[0] = o[0];
  tri[1] = s == 0 ? o[1] : o[2];
  tri[2] = s == 0 ? o[2] : o[1];
  return true;
}

std::string DualTopology(
  const SimplexMesh& mesh, const std::vector<int64_t>& vf, std::vector<int64_t>& tris)
{
  const int64_t nv = mesh.NumberOfVertices();
  std::vector<unsigned char> bad(nv, 0);
  vtkSMPTools::For(0, nv, 2048,
    [&](int64_t first, int64_t last)
    {
      for (int64_t t = first; t < last; ++t)
        bad[t] = DualTriangle(mesh, vf, t, &tris[3 * t]) ? 0 : 1;
    });
  for (int64_t t = 0; t < nv; ++t)
  {
    if (bad[t])
    {
      std::ostringstream os;
      os << "simplex vertex " << t << " is not in three consistently ordered faces of its label "
         << mesh.Pairs[2 * t];
      return os.str();
    }
  }
  return std::string();
}

// The faces by source vertex (CSR).
struct SourceFaces
{
  std::vector<int64_t> Offsets, Faces;
  SourceFaces(const SimplexMesh& mesh, int64_t numSourcePoints)
    : Offsets(numSourcePoints + 1, 0)
    , Faces(mesh.NumberOfFaces())
  {
    const int64_t nf = mesh.NumberOfFaces();
    for (int64_t f = 0; f < nf; ++f)
      ++this->Offsets[mesh.FaceSource[f] + 1];
    std::partial_sum(this->Offsets.begin(), this->Offsets.end(), this->Offsets.begin());
    std::vector<int64_t> fill(this->Offsets.begin(), this->Offsets.end() - 1);
    for (int64_t f = 0; f < nf; ++f)
      this->Faces[fill[mesh.FaceSource[f]]++] = f;
  }
};

// Simplex normal of each vertex per label slot: the normal of the plane through its three
// neighbours (Delingette).
std::vector<double> SimplexNormals(const SimplexMesh& mesh)
{
  const int64_t nv = mesh.NumberOfVertices();
  std::vector<double> vn(6 * nv, 0.0);
  vtkSMPTools::For(0, nv, 2048,
    [&](int64_t first, int64_t last)
    {
      for (int64_t t = first; t < last; ++t)
        for (int s = 0; s < 2; ++s)
          if (IsLabelSlot(mesh.Pairs.data(), t, s, mesh.Background))
          {
            const int64_t* n = &mesh.Neighbors[6 * t + 3 * s];
            Cross(&mesh.Points[3 * n[0]], &mesh.Points[3 * n[1]], &mesh.Points[3 * n[2]],
              &vn[6 * t + 3 * s]);
          }
    });
  return vn;
}

// Each triangle-mesh point: the centroid of its faces' vertices, or (shape preserving) the
// tangent-plane fit of those vertices and their simplex normals.
void PlacePoints(const SimplexMesh& mesh, const SourceFaces& sf, const std::vector<double>& vn,
  SimplexPlacement placement, std::vector<double>& points)
{
  const int64_t numSourcePoints = static_cast<int64_t>(sf.Offsets.size()) - 1;
  auto slotOf = [&](int64_t t, int64_t m) { return mesh.Pairs[2 * t] == m ? 0 : 1; };
  vtkSMPTools::For(0, numSourcePoints, 2048,
    [&](int64_t first, int64_t last)
    {
      for (int64_t p = first; p < last; ++p)
      {
        PlaneFit fit;
        for (int64_t k = sf.Offsets[p]; k < sf.Offsets[p + 1]; ++k)
        {
          const int64_t f = sf.Faces[k];
          for (int64_t i = mesh.FaceOffsets[f]; i < mesh.FaceOffsets[f + 1]; ++i)
            fit.AddPoint(&mesh.Points[3 * mesh.FaceVerts[i]]);
        }
        double c[3];
        fit.Centre(c);
        if (placement == SimplexPlacement::Centroid || fit.K == 0)
        {
          std::copy(c, c + 3, &points[3 * p]);
          continue;
        }
        for (int64_t k = sf.Offsets[p]; k < sf.Offsets[p + 1]; ++k)
        {
          const int64_t f = sf.Faces[k];
          const int64_t m = mesh.FacePairs[2 * f];
          for (int64_t i = mesh.FaceOffsets[f]; i < mesh.FaceOffsets[f + 1]; ++i)
          {
            const int64_t t = mesh.FaceVerts[i];
            fit.AddSpread(&mesh.Points[3 * t], c);
            fit.AddPlane(&mesh.Points[3 * t], &vn[6 * t + 3 * slotOf(t, m)]);
          }
        }
        fit.Solve(c, &points[3 * p]);
      }
    });
}

// Refine (shape preserving): move each triangle vertex by the mean residual (simplex position
// minus the position the forward conversion gives from the current triangles) of its faces'
// vertices, so that the triangles convert back to the simplex mesh (a damped fixed-point
// iteration of the inverse problem), twice.
void RefineInverse(const SimplexMesh& mesh, const SourceFaces& sf, const std::vector<int64_t>& vf,
  const std::vector<int64_t>& tris, SimplexPlacement placement, std::vector<double>& points)
{
  const int64_t numSourcePoints = static_cast<int64_t>(sf.Offsets.size()) - 1;
  std::vector<double> forward(mesh.Points.size());
  for (int iteration = 0; iteration < 2; ++iteration)
  {
    PlaceVertices(mesh, points.data(), tris.data(), placement, forward.data(), &vf);
    vtkSMPTools::For(0, numSourcePoints, 2048,
      [&](int64_t first, int64_t last)
      {
        for (int64_t p = first; p < last; ++p)
        {
          double r[3] = { 0, 0, 0 };
          int64_t count = 0;
          for (int64_t k = sf.Offsets[p]; k < sf.Offsets[p + 1]; ++k)
          {
            const int64_t f = sf.Faces[k];
            for (int64_t i = mesh.FaceOffsets[f]; i < mesh.FaceOffsets[f + 1]; ++i)
            {
              const int64_t t = mesh.FaceVerts[i];
              for (int d = 0; d < 3; ++d)
                r[d] += mesh.Points[3 * t + d] - forward[3 * t + d];
              ++count;
            }
          }
          for (int d = 0; d < 3 && count; ++d)
            points[3 * p + d] += r[d] / double(count);
        }
      });
  }
}
}

// The steps: DualTopology (one triangle per simplex vertex); the faces by source
// (SourceFaces); PlacePoints (with the SimplexNormals for shape preserving); RefineInverse
// (shape preserving).
std::string SimplexMeshToTriangles(const SimplexMesh& mesh, int64_t numSourcePoints,
  std::vector<double>& points, std::vector<int64_t>& tris, SimplexPlacement placement)
{
  if (numSourcePoints < 0)
  {
    numSourcePoints = 0;
    for (int64_t src : mesh.FaceSource)
      numSourcePoints = std::max(numSourcePoints, src + 1);
  }
  tris.assign(3 * mesh.NumberOfVertices(), -1);
  points.assign(3 * numSourcePoints, 0.0);
  const std::vector<int64_t> vf = VertexFaceTable(mesh);
  const std::string error = DualTopology(mesh, vf, tris);
  if (!error.empty())
    return error;
  const SourceFaces sf(mesh, numSourcePoints);
  const bool shaped = placement == SimplexPlacement::ShapePreserving;
  PlacePoints(mesh, sf,
    shaped ? SimplexNormals(mesh) : std::vector<double>(6 * mesh.NumberOfVertices(), 0.0),
    placement, points);
  if (shaped)
    RefineInverse(mesh, sf, vf, tris, placement, points);
  return std::string();
}
}
