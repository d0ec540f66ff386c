// SPDX-License-Identifier: BSD-3-Clause
#include "mmSimplexMesh.h"

#include <algorithm>
#include <array>
#include <sstream>

namespace mm
{
namespace
{
// A triangle as seen from label slot s: flipped for the second label so that every label's
// triangles are oriented outward from it.
// Slot s (0 or 1) of pair t holds a label with a surface: not the background, and not a
// repeat of slot 0.
inline bool IsLabelSlot(const int64_t* pairs, int64_t t, int s, int64_t background)
{
  const int64_t m = pairs[2 * t + s];
  return m != background && !(s == 1 && m == pairs[2 * t]);
}

inline std::array<int64_t, 3> Oriented(const int64_t* tris, int64_t t, int s)
{
  const int64_t* v = tris + 3 * t;
  return s == 0 ? std::array<int64_t, 3>{ v[0], v[1], v[2] }
                : std::array<int64_t, 3>{ v[0], v[2], v[1] };
}
}

template <typename PointT>
std::string BuildSimplexMesh(const PointT* points, const int64_t* tris, int64_t numTris,
  const int64_t* pairs, int64_t background, SimplexMesh& out)
{
  out = SimplexMesh();
  out.Background = background;
  out.Pairs.assign(pairs, pairs + 2 * numTris);
  out.Neighbors.assign(6 * numTris, -1);
  out.Points.resize(3 * numTris);
  for (int64_t t = 0; t < numTris; ++t)
  {
    for (int d = 0; d < 3; ++d)
    {
      out.Points[3 * t + d] =
        (double(points[3 * tris[3 * t] + d]) + double(points[3 * tris[3 * t + 1] + d]) +
          double(points[3 * tris[3 * t + 2] + d])) /
        3.0;
    }
  }
  // Edges of every label's oriented surface: (label, min, max, triangle, slot, edge).
  struct EdgeUse
  {
    int64_t Label, A, B, T;
    int S, K;
  };
  std::vector<EdgeUse> edges;
  edges.reserve(6 * numTris);
  for (int64_t t = 0; t < numTris; ++t)
  {
    for (int s = 0; s < 2; ++s)
    {
      if (!IsLabelSlot(pairs, t, s, background))
      {
        continue;
      }
      const int64_t m = pairs[2 * t + s];
      const auto v = Oriented(tris, t, s);
      for (int k = 0; k < 3; ++k)
      {
        const int64_t a = v[k], b = v[(k + 1) % 3];
        edges.push_back({ m, std::min(a, b), std::max(a, b), t, s, k });
      }
    }
  }
  std::sort(edges.begin(), edges.end(),
    [](const EdgeUse& x, const EdgeUse& y) {
      return x.Label != y.Label ? x.Label < y.Label : x.A != y.A ? x.A < y.A : x.B < y.B;
    });
  for (size_t a = 0; a < edges.size();)
  {
    size_t b = a;
    while (b < edges.size() && edges[b].Label == edges[a].Label && edges[b].A == edges[a].A &&
      edges[b].B == edges[a].B)
    {
      ++b;
    }
    if (b - a != 2)
    {
      std::ostringstream os;
      os << "The surface of label " << edges[a].Label << " is not closed and 2-manifold: edge ("
         << edges[a].A << ", " << edges[a].B << ") is used by " << (b - a)
         << " of its triangles instead of 2.";
      return os.str();
    }
    const EdgeUse& x = edges[a];
    const EdgeUse& y = edges[a + 1];
    out.Neighbors[6 * x.T + 3 * x.S + x.K] = y.T;
    out.Neighbors[6 * y.T + 3 * y.S + y.K] = x.T;
    a = b;
  }
  // Faces: per (label, triangle-mesh vertex), the fan of the label's triangles around it.
  struct Corner
  {
    int64_t Label, V, T;
    int S;
  };
  std::vector<Corner> corners;
  corners.reserve(6 * numTris);
  for (int64_t t = 0; t < numTris; ++t)
  {
    for (int s = 0; s < 2; ++s)
    {
      if (!IsLabelSlot(pairs, t, s, background))
      {
        continue;
      }
      const int64_t m = pairs[2 * t + s];
      for (int c = 0; c < 3; ++c)
      {
        corners.push_back({ m, tris[3 * t + c], t, s });
      }
    }
  }
  std::sort(corners.begin(), corners.end(),
    [](const Corner& x, const Corner& y) {
      return x.Label != y.Label ? x.Label < y.Label : x.V != y.V ? x.V < y.V : x.T < y.T;
    });
  out.FaceOffsets.push_back(0);
  std::vector<int64_t> cycle;
  for (size_t a = 0; a < corners.size();)
  {
    size_t b = a;
    while (
      b < corners.size() && corners[b].Label == corners[a].Label && corners[b].V == corners[a].V)
    {
      ++b;
    }
    const int64_t m = corners[a].Label, v = corners[a].V;
    // Shared interface face: every triangle around v separates m from the same foreground n.
    int64_t other = -1;
    bool shared = true;
    for (size_t c = a; c < b && shared; ++c)
    {
      const int64_t t = corners[c].T;
      const int64_t n = pairs[2 * t] == m ? pairs[2 * t + 1] : pairs[2 * t];
      shared = n != background && (c == a || n == other);
      other = n;
    }
    if (shared && m > other)
    {
      a = b; // emitted from the other label's side
      continue;
    }
    // Walk the fan counter-clockwise (seen from outside m): across the edge (next vertex -> v).
    cycle.clear();
    int64_t t = corners[a].T;
    int s = corners[a].S;
    for (size_t step = 0; step <= b - a; ++step)
    {
      cycle.push_back(t);
      const auto tv = Oriented(tris, t, s);
      const int c = tv[0] == v ? 0 : (tv[1] == v ? 1 : 2);
      const int k = (c + 2) % 3; // edge (tv[c+2], tv[c]) ends at v
      const int64_t next = out.Neighbors[6 * t + 3 * s + k];
      if (next == corners[a].T)
      {
        break;
      }
      t = next;
      s = pairs[2 * t] == m ? 0 : 1;
    }
    if (cycle.size() != b - a)
    {
      std::ostringstream os;
      os << "The surface of label " << m << " is not 2-manifold at vertex " << v << ": its "
         << (b - a) << " triangles there form more than one fan.";
      return os.str();
    }
    out.FaceVerts.insert(out.FaceVerts.end(), cycle.begin(), cycle.end());
    out.FaceOffsets.push_back(static_cast<int64_t>(out.FaceVerts.size()));
    out.FacePairs.push_back(m);
    out.FacePairs.push_back(shared ? other : background);
    out.FaceSource.push_back(v);
    a = b;
  }
  return std::string();
}

template std::string BuildSimplexMesh<float>(
  const float*, const int64_t*, int64_t, const int64_t*, int64_t, SimplexMesh&);
template std::string BuildSimplexMesh<double>(
  const double*, const int64_t*, int64_t, const int64_t*, int64_t, SimplexMesh&);

std::string ValidateSimplexMesh(const SimplexMesh& mesh)
{
  std::ostringstream os;
  const int64_t nv = mesh.NumberOfVertices();
  for (int64_t v = 0; v < nv; ++v)
  {
    for (int s = 0; s < 2; ++s)
    {
      if (!IsLabelSlot(mesh.Pairs.data(), v, s, mesh.Background))
      {
        continue;
      }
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
  }
  // Faces: simple cycles of neighbours; each sub-mesh edge in exactly two faces of it.
  std::vector<std::array<int64_t, 3>> uses; // (label, min, max)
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
      {
        continue;
      }
      for (int64_t i = b; i < e; ++i)
      {
        const int64_t u = mesh.FaceVerts[i], w = mesh.FaceVerts[i + 1 < e ? i + 1 : b];
        const int64_t* n = mesh.NeighborsIn(u, m);
        if (!n || (n[0] != w && n[1] != w && n[2] != w))
        {
          os << "face " << f << ": consecutive vertices " << u << ", " << w
             << " are not neighbours in label " << m;
          return os.str();
        }
        uses.push_back({ m, std::min(u, w), std::max(u, w) });
      }
    }
  }
  std::sort(uses.begin(), uses.end());
  for (size_t a = 0; a < uses.size();)
  {
    size_t b = a;
    while (b < uses.size() && uses[b] == uses[a])
    {
      ++b;
    }
    if (b - a != 2)
    {
      os << "edge (" << uses[a][1] << ", " << uses[a][2] << ") of label " << uses[a][0] << " is in "
         << (b - a) << " faces instead of 2";
      return os.str();
    }
    a = b;
  }
  return std::string();
}

std::string SimplexMeshToTriangles(const SimplexMesh& mesh, int64_t numSourcePoints,
  std::vector<double>& points, std::vector<int64_t>& tris)
{
  const int64_t nv = mesh.NumberOfVertices();
  tris.assign(3 * nv, -1);
  points.assign(3 * numSourcePoints, 0.0);
  std::vector<int64_t> faceCount(numSourcePoints, 0);
  for (int64_t f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    const int64_t b = mesh.FaceOffsets[f], e = mesh.FaceOffsets[f + 1];
    const int64_t src = mesh.FaceSource[f];
    double c[3] = { 0, 0, 0 };
    for (int64_t i = b; i < e; ++i)
    {
      const int64_t t = mesh.FaceVerts[i], succ = mesh.FaceVerts[i + 1 < e ? i + 1 : b];
      for (int d = 0; d < 3; ++d)
      {
        c[d] += mesh.Points[3 * t + d] / double(e - b);
      }
      if (mesh.FacePairs[2 * f] != mesh.Pairs[2 * t])
      {
        continue; // a face of t's second label: the first label's faces fix the triangle
      }
      // In the face around source vertex a of t = (a, b, c), t is followed by its neighbour
      // across edge (c, a); around b, across (a, b); around c, across (b, c).
      const int64_t* n = &mesh.Neighbors[6 * t];
      const int k = n[0] == succ ? 0 : (n[1] == succ ? 1 : 2);
      tris[3 * t + (k + 1) % 3] = src;
    }
    for (int d = 0; d < 3; ++d)
    {
      points[3 * src + d] += c[d];
    }
    ++faceCount[src];
  }
  for (int64_t p = 0; p < numSourcePoints; ++p)
  {
    for (int d = 0; d < 3 && faceCount[p]; ++d)
    {
      points[3 * p + d] /= double(faceCount[p]);
    }
  }
  for (int64_t t = 0; t < nv; ++t)
  {
    if (tris[3 * t] < 0 || tris[3 * t + 1] < 0 || tris[3 * t + 2] < 0)
    {
      std::ostringstream os;
      os << "simplex vertex " << t << " is not in three faces of its label " << mesh.Pairs[2 * t];
      return os.str();
    }
  }
  return std::string();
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
