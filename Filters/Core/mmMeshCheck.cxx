// SPDX-License-Identifier: BSD-3-Clause
#include "mmMeshCheck.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>

namespace mm
{
namespace
{
struct DisjointSets
{
  std::vector<int64_t> Parent;
  explicit DisjointSets(int64_t n)
    : Parent(n)
  {
    std::iota(Parent.begin(), Parent.end(), int64_t(0));
  }
  int64_t Find(int64_t x)
  {
    while (Parent[x] != x)
    {
      Parent[x] = Parent[Parent[x]];
      x = Parent[x];
    }
    return x;
  }
  void Union(int64_t a, int64_t b)
  {
    a = Find(a);
    b = Find(b);
    if (a != b)
    {
      Parent[std::max(a, b)] = std::min(a, b);
    }
  }
};

// Is the link of a vertex (its opposite edges) a single cycle or a single path?
bool LinkIsDiskOrHalfDisk(std::vector<std::array<int64_t, 2>>& link)
{
  std::vector<int64_t> verts;
  verts.reserve(2 * link.size());
  for (const auto& e : link)
  {
    verts.push_back(e[0]);
    verts.push_back(e[1]);
  }
  std::sort(verts.begin(), verts.end());
  // degrees
  int64_t nv = 0, ends = 0;
  for (size_t a = 0; a < verts.size();)
  {
    size_t b = a;
    while (b < verts.size() && verts[b] == verts[a])
    {
      ++b;
    }
    const size_t deg = b - a;
    if (deg > 2)
    {
      return false;
    }
    ends += deg == 1 ? 1 : 0;
    ++nv;
    a = b;
  }
  if (!(ends == 0 || ends == 2))
  {
    return false;
  }
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  DisjointSets ds(static_cast<int64_t>(verts.size()));
  for (const auto& e : link)
  {
    const int64_t a = std::lower_bound(verts.begin(), verts.end(), e[0]) - verts.begin();
    const int64_t b = std::lower_bound(verts.begin(), verts.end(), e[1]) - verts.begin();
    ds.Union(a, b);
  }
  for (int64_t v = 0; v < nv; ++v)
  {
    if (ds.Find(v) != 0)
    {
      return false;
    }
  }
  return true;
}

// The q-quantile (nearest rank) of v, or `empty` for none; reorders v.
double Quantile(std::vector<double>& v, double q, double empty)
{
  if (v.empty())
    return empty;
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(q * double(v.size())));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

// Interior dihedral angle in degrees between two consistently oriented (outward) triangles
// sharing an edge: 180 flat, below 180 at a convex edge, above at a concave one.
template <typename PointT>
double DihedralAngle(
  const PointT* points, const std::array<int64_t, 3>& t1, const std::array<int64_t, 3>& t2)
{
  double p[2][3][3];
  const std::array<int64_t, 3>* tt[2] = { &t1, &t2 };
  double n[2][3];
  for (int k = 0; k < 2; ++k)
  {
    for (int c = 0; c < 3; ++c)
      for (int d = 0; d < 3; ++d)
        p[k][c][d] = static_cast<double>(points[3 * (*tt[k])[c] + d]);
    const double u[3] = { p[k][1][0] - p[k][0][0], p[k][1][1] - p[k][0][1],
      p[k][1][2] - p[k][0][2] };
    const double v[3] = { p[k][2][0] - p[k][0][0], p[k][2][1] - p[k][0][1],
      p[k][2][2] - p[k][0][2] };
    n[k][0] = u[1] * v[2] - u[2] * v[1];
    n[k][1] = u[2] * v[0] - u[0] * v[2];
    n[k][2] = u[0] * v[1] - u[1] * v[0];
    const double len = std::sqrt(n[k][0] * n[k][0] + n[k][1] * n[k][1] + n[k][2] * n[k][2]);
    if (!(len > 0))
      return 0;
    for (int d = 0; d < 3; ++d)
      n[k][d] /= len;
  }
  const double c =
    std::max(-1.0, std::min(1.0, n[0][0] * n[1][0] + n[0][1] * n[1][1] + n[0][2] * n[1][2]));
  // The second triangle's corner off the shared edge, against the first one's plane.
  int64_t off = t2[0];
  for (int k = 0; k < 3; ++k)
    if (t2[k] != t1[0] && t2[k] != t1[1] && t2[k] != t1[2])
      off = t2[k];
  double h = 0;
  for (int d = 0; d < 3; ++d)
    h += n[0][d] * (static_cast<double>(points[3 * off + d]) - p[0][0][d]);
  const double turn = std::acos(c) * 180.0 / 3.14159265358979323846;
  return h <= 0 ? 180.0 - turn : 180.0 + turn;
}

// AnalyzeOne's steps (see it for the order).
using Triangles = std::vector<std::array<int64_t, 3>>;

// The label's distinct points, ascending.
std::vector<int64_t> SurfacePoints(const Triangles& t)
{
  std::vector<int64_t> verts;
  verts.reserve(3 * t.size());
  for (const auto& tri : t)
    verts.insert(verts.end(), tri.begin(), tri.end());
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  return verts;
}

// Edges by use: boundary (1 use), non-manifold (3+), misoriented (2 in the same direction), and
// for the others the dihedral angle and, inside one interface patch (both triangles with the
// same other label), whether it is a crease. Degenerate triangles counted on the way.
template <typename PointT, typename OtherLabel>
void EdgeCounts(const PointT* points, const Triangles& t, const OtherLabel& other,
  LabelSurfaceStats& s, std::vector<double>& dihedral, int64_t& patchEdges)
{
  struct E
  {
    int64_t A, B;
    int Dir;
    int64_t Tri;
  };
  std::vector<E> edges;
  edges.reserve(3 * t.size());
  for (int64_t n = 0; n < static_cast<int64_t>(t.size()); ++n)
  {
    const auto& tri = t[n];
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2])
      ++s.DegenerateTriangles;
    for (int c = 0; c < 3; ++c)
    {
      const int64_t a = tri[c], b = tri[(c + 1) % 3];
      edges.push_back(a < b ? E{ a, b, 1, n } : E{ b, a, -1, n });
    }
  }
  std::sort(edges.begin(), edges.end(),
    [](const E& x, const E& y) { return x.A < y.A || (x.A == y.A && x.B < y.B); });
  for (size_t a = 0; a < edges.size();)
  {
    size_t b = a;
    int dirSum = 0;
    while (b < edges.size() && edges[b].A == edges[a].A && edges[b].B == edges[a].B)
      dirSum += edges[b++].Dir;
    const size_t uses = b - a;
    ++s.Edges;
    if (uses == 1)
      ++s.BoundaryEdges;
    else if (uses > 2)
      ++s.NonManifoldEdges;
    else if (dirSum != 0)
      ++s.MisorientedEdges;
    else
    {
      dihedral.push_back(DihedralAngle(points, t[edges[a].Tri], t[edges[a + 1].Tri]));
      if (other(edges[a].Tri) == other(edges[a + 1].Tri))
      {
        ++patchEdges;
        s.CreaseEdges += std::fabs(180.0 - dihedral.back()) > CreaseAngle ? 1 : 0;
      }
    }
    a = b;
  }
}

// Components (vertex-connected) and genus.
void Components(const Triangles& t, const std::vector<int64_t>& verts, LabelSurfaceStats& s)
{
  auto local = [&](int64_t v)
  { return static_cast<int64_t>(std::lower_bound(verts.begin(), verts.end(), v) - verts.begin()); };
  DisjointSets ds(s.Points);
  for (const auto& tri : t)
  {
    const int64_t a = local(tri[0]);
    ds.Union(a, local(tri[1]));
    ds.Union(a, local(tri[2]));
  }
  for (int64_t v = 0; v < s.Points; ++v)
    s.Components += ds.Find(v) == v ? 1 : 0;
  s.Genus = (2.0 * s.Components - s.EulerCharacteristic) / 2.0;
}

// Vertices whose link is neither a disk nor a half disk.
void VertexLinks(const Triangles& t, LabelSurfaceStats& s)
{
  std::vector<std::array<int64_t, 3>> corners; // (vertex, opposite a, opposite b)
  corners.reserve(3 * t.size());
  for (const auto& tri : t)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int64_t a = tri[(c + 1) % 3], b = tri[(c + 2) % 3];
      corners.push_back({ tri[c], std::min(a, b), std::max(a, b) });
    }
  }
  std::sort(corners.begin(), corners.end());
  std::vector<std::array<int64_t, 2>> link;
  for (size_t a = 0; a < corners.size();)
  {
    size_t b = a;
    link.clear();
    while (b < corners.size() && corners[b][0] == corners[a][0])
    {
      link.push_back({ corners[b][1], corners[b][2] });
      ++b;
    }
    if (!LinkIsDiskOrHalfDisk(link))
      ++s.NonManifoldVertices;
    a = b;
  }
}

// Volume, area and the triangles' radius ratios.
template <typename PointT>
void Geometry(
  const PointT* points, const Triangles& t, LabelSurfaceStats& s, std::vector<double>& ratios)
{
  double volume = 0, area = 0;
  ratios.reserve(t.size());
  for (const auto& tri : t)
  {
    double p[3][3];
    for (int c = 0; c < 3; ++c)
      for (int d = 0; d < 3; ++d)
        p[c][d] = static_cast<double>(points[3 * tri[c] + d]);
    const double u[3] = { p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2] };
    const double v[3] = { p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2] };
    const double n[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
      u[0] * v[1] - u[1] * v[0] };
    area += 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    volume += (p[0][0] * (p[1][1] * p[2][2] - p[1][2] * p[2][1]) -
                p[0][1] * (p[1][0] * p[2][2] - p[1][2] * p[2][0]) +
                p[0][2] * (p[1][0] * p[2][1] - p[1][1] * p[2][0])) /
      6.0;
    const double q = RadiusRatio(p[0], p[1], p[2]);
    s.MinRadiusRatio = std::min(s.MinRadiusRatio, q);
    s.PoorTriangles += q < 0.2 ? 1 : 0;
    ratios.push_back(q);
  }
  s.Volume = volume;
  s.Area = area;
}

// One label's surface (its triangles triIds, flipped where `flips` says so, to face outward):
// SurfacePoints, EdgeCounts, the Euler characteristic, Components, VertexLinks, Geometry, and
// the quantiles. Oriented means consistently wound and outward: a closed surface wound
// consistently but inward encloses a negative volume.
template <typename PointT>
void AnalyzeOne(const PointT* points, const int64_t* tris, const int64_t* pairs,
  const std::vector<int64_t>& triIds, const std::vector<int8_t>& flips, LabelSurfaceStats& s)
{
  const int64_t nt = static_cast<int64_t>(triIds.size());
  s.Triangles = nt;
  Triangles t(nt);
  for (int64_t n = 0; n < nt; ++n)
  {
    const int64_t* tri = tris + 3 * triIds[n];
    t[n] = flips[n] ? std::array<int64_t, 3>{ tri[0], tri[2], tri[1] }
                    : std::array<int64_t, 3>{ tri[0], tri[1], tri[2] };
  }
  const std::vector<int64_t> verts = SurfacePoints(t);
  s.Points = static_cast<int64_t>(verts.size());
  std::vector<double> dihedral, ratios;
  int64_t patchEdges = 0; // 2-use edges whose triangles have one label pair: inside a patch
  EdgeCounts(
    points, t, [&](int64_t n) { return pairs[2 * triIds[n] + (flips[n] ? 0 : 1)]; }, s, dihedral,
    patchEdges);
  s.Oriented = s.MisorientedEdges == 0 && s.NonManifoldEdges == 0;
  s.EulerCharacteristic = s.Points - s.Edges + nt;
  Components(t, verts, s);
  VertexLinks(t, s);
  Geometry(points, t, s, ratios);
  s.Oriented = s.Oriented && (s.BoundaryEdges > 0 || s.Volume > 0);
  s.RadiusRatioP05 = Quantile(ratios, 0.05, 1.0);
  s.MedianRadiusRatio = Quantile(ratios, 0.5, 1.0);
  s.DihedralAngleP05 = Quantile(dihedral, 0.05, 180.0);
  if (!dihedral.empty())
  {
    s.MinDihedralAngle = *std::min_element(dihedral.begin(), dihedral.end());
    s.MaxDihedralAngle = *std::max_element(dihedral.begin(), dihedral.end());
  }
  s.CreaseFraction = patchEdges ? double(s.CreaseEdges) / double(patchEdges) : 0.0;
}
}

double RadiusRatio(const double a[3], const double b[3], const double c[3])
{
  auto len = [](const double* p, const double* q)
  {
    return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
      (p[2] - q[2]) * (p[2] - q[2]));
  };
  const double la = len(b, c), lb = len(c, a), lc = len(a, b);
  const double denom = la * lb * lc;
  if (denom <= 0)
  {
    return 0;
  }
  const double r = (lb + lc - la) * (lc + la - lb) * (la + lb - lc) / denom;
  return std::max(0.0, r);
}

int64_t CountDuplicateTriangles(const int64_t* tris, int64_t numTris)
{
  std::vector<std::array<int64_t, 3>> t(numTris);
  for (int64_t n = 0; n < numTris; ++n)
  {
    t[n] = { tris[3 * n], tris[3 * n + 1], tris[3 * n + 2] };
    std::sort(t[n].begin(), t[n].end());
  }
  std::sort(t.begin(), t.end());
  int64_t dup = 0;
  for (size_t n = 1; n < t.size(); ++n)
  {
    dup += t[n] == t[n - 1] ? 1 : 0;
  }
  return dup;
}

template <typename PointT>
std::vector<LabelSurfaceStats> AnalyzeLabelSurfaces(const PointT* points, int64_t numPoints,
  const int64_t* tris, int64_t numTris, const int64_t* pairs, int64_t background)
{
  (void)numPoints;
  std::vector<int64_t> labels;
  for (int64_t t = 0; t < 2 * numTris; ++t)
  {
    if (pairs[t] != background)
    {
      labels.push_back(pairs[t]);
    }
  }
  std::sort(labels.begin(), labels.end());
  labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
  const int64_t nl = static_cast<int64_t>(labels.size());
  std::vector<std::vector<int64_t>> triIds(nl);
  std::vector<std::vector<int8_t>> flips(nl);
  for (int64_t t = 0; t < numTris; ++t)
  {
    for (int c = 0; c < 2; ++c)
    {
      const int64_t l = pairs[2 * t + c];
      if (l == background || (c == 1 && l == pairs[2 * t]))
      {
        continue;
      }
      const int64_t idx = std::lower_bound(labels.begin(), labels.end(), l) - labels.begin();
      triIds[idx].push_back(t);
      flips[idx].push_back(static_cast<int8_t>(c));
    }
  }
  std::vector<LabelSurfaceStats> out(nl);
  vtkSMPTools::For(0, nl,
    [&](int64_t b, int64_t e)
    {
      for (int64_t l = b; l < e; ++l)
      {
        out[l].Label = labels[l];
        AnalyzeOne(points, tris, pairs, triIds[l], flips[l], out[l]);
      }
    });
  return out;
}

template std::vector<LabelSurfaceStats> AnalyzeLabelSurfaces<float>(
  const float*, int64_t, const int64_t*, int64_t, const int64_t*, int64_t);
template std::vector<LabelSurfaceStats> AnalyzeLabelSurfaces<double>(
  const double*, int64_t, const int64_t*, int64_t, const int64_t*, int64_t);

std::vector<LabelWinding> LabelWindings(const double* points, int64_t numTris, const int64_t* tris,
  const int64_t* pairs, int64_t background)
{
  // (label, edge a, edge b) for every side of every triangle, and the signed volumes.
  std::vector<std::array<int64_t, 3>> uses;
  uses.reserve(6 * numTris);
  std::map<int64_t, double> volume;
  for (int64_t t = 0; t < numTris; ++t)
  {
    const int64_t* c = tris + 3 * t;
    const double* p0 = points + 3 * c[0];
    const double* p1 = points + 3 * c[1];
    const double* p2 = points + 3 * c[2];
    const double v =
      (p0[0] * (p1[1] * p2[2] - p1[2] * p2[1]) - p0[1] * (p1[0] * p2[2] - p1[2] * p2[0]) +
        p0[2] * (p1[0] * p2[1] - p1[1] * p2[0])) /
      6.0;
    for (int side = 0; side < 2; ++side)
    {
      const int64_t label = pairs[2 * t + side];
      if (label == background || (side == 1 && label == pairs[2 * t]))
      {
        continue;
      }
      volume[label] += side == 0 ? v : -v;
      for (int e = 0; e < 3; ++e)
      {
        const int64_t a = c[e], b = c[(e + 1) % 3];
        uses.push_back({ label, std::min(a, b), std::max(a, b) });
      }
    }
  }
  std::sort(uses.begin(), uses.end());
  std::map<int64_t, bool> closed;
  for (const auto& kv : volume)
  {
    closed[kv.first] = true;
  }
  for (size_t i = 0; i < uses.size();)
  {
    size_t j = i;
    while (j < uses.size() && uses[j] == uses[i])
    {
      ++j;
    }
    if ((j - i) % 2)
    {
      closed[uses[i][0]] = false;
    }
    i = j;
  }
  std::vector<LabelWinding> out;
  for (const auto& kv : volume)
  {
    out.push_back({ kv.first, kv.second, closed[kv.first] });
  }
  return out;
}
}
