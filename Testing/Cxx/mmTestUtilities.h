// SPDX-License-Identifier: BSD-3-Clause
// Shared helpers of the core's unit tests: run the contouring on a small label block,
// check every label's surface, and predict its Euler characteristic independently.
#ifndef mmTestUtilities_h
#define mmTestUtilities_h

#include "mmDualContouring.h"
#include "mmMeshCheck.h"
#include "mmTestMacros.h"

#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace mmtest
{
struct Volume
{
  int Dims[3];
  std::vector<int> Labels;
  int& At(int i, int j, int k) { return Labels[i + Dims[0] * (j + Dims[1] * k)]; }
  int Get(int i, int j, int k) const { return Labels[i + Dims[0] * (j + Dims[1] * k)]; }
};

/// Copy `v` into a block with one background layer on every side.
inline Volume Pad(const Volume& v, int bg = 0)
{
  Volume p;
  for (int a = 0; a < 3; ++a)
  {
    p.Dims[a] = v.Dims[a] + 2;
  }
  p.Labels.assign(size_t(p.Dims[0]) * p.Dims[1] * p.Dims[2], bg);
  for (int k = 0; k < v.Dims[2]; ++k)
    for (int j = 0; j < v.Dims[1]; ++j)
      for (int i = 0; i < v.Dims[0]; ++i)
        p.At(i + 1, j + 1, k + 1) = v.Get(i, j, k);
  return p;
}

inline mm::LabelGrid<int> Grid(const Volume& v, int bg = 0, bool joinDiagonals = true)
{
  mm::LabelGrid<int> g;
  g.JoinDiagonals = joinDiagonals;
  g.Labels = v.Labels.data();
  for (int a = 0; a < 3; ++a)
  {
    g.Dims[a] = v.Dims[a];
    g.Valid[2 * a] = g.Owned[2 * a] = 0;
    g.Valid[2 * a + 1] = g.Owned[2 * a + 1] = v.Dims[a] - 2;
  }
  g.Background = bg;
  return g;
}

struct Mesh
{
  std::vector<float> Points;
  std::vector<int64_t> Tris;
  std::vector<int> Pairs;
  std::vector<uint8_t> NodeTypes;
  std::vector<int64_t> PointIds, CellIds; ///< global ids, when contoured with a space
  mm::ContourStats Stats;
  int64_t NumPoints() const { return static_cast<int64_t>(NodeTypes.size()); }
  int64_t NumTris() const { return static_cast<int64_t>(Tris.size() / 3); }
};

inline Mesh Contour(const mm::LabelGrid<int>& g, mm::Placement pl = mm::Placement::MassPoint,
  const mm::GlobalIdSpace* space = nullptr)
{
  Mesh m;
  mm::DualContouring<int> dc;
  const double identity[12] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0 };
  dc.Build(g, pl, identity, nullptr);
  const int64_t np = dc.GetNumberOfPoints(), nt = dc.GetNumberOfTriangles();
  m.Points.resize(3 * np);
  m.Tris.resize(3 * nt);
  m.Pairs.resize(2 * nt);
  m.NodeTypes.resize(np);
  if (space)
  {
    m.PointIds.resize(np);
    m.CellIds.resize(nt);
  }
  const int64_t used = dc.Fill(m.Points.data(), m.Tris.data(), m.Pairs.data(), m.NodeTypes.data(),
    nullptr, space ? m.PointIds.data() : nullptr, space, space ? m.CellIds.data() : nullptr);
  // Fill writes exactly the triangles and extra points Build counted, or fails.
  EXPECT(used >= 0 && !dc.GetMiscounted(), "Fill failed (miscounted: %d)", dc.GetMiscounted());
  if (used < 0)
  {
    m = Mesh();
    return m;
  }
  m.Points.resize(3 * used);
  m.NodeTypes.resize(used);
  if (space)
  {
    m.PointIds.resize(used);
  }
  m.Stats = dc.GetStats();
  return m;
}

inline std::vector<mm::LabelSurfaceStats> Analyze(const Mesh& m, int bg = 0)
{
  std::vector<int64_t> pairs(m.Pairs.begin(), m.Pairs.end());
  return mm::AnalyzeLabelSurfaces(
    m.Points.data(), m.NumPoints(), m.Tris.data(), m.NumTris(), pairs.data(), bg);
}

/**
 * Euler characteristic of the full subcomplex K_L spanned by the vertices of label L in the
 * contouring's cell complex (simple cubes; 12 tetrahedra of decomposed cubes, with the
 * documented diagonal and centre rules). The surface of L bounds a regular neighbourhood of
 * K_L, so its Euler characteristic must be 2 chi(K_L). Computed cell by cell, independently
 * of the contouring code paths (only the three documented rules are shared).
 */
inline int64_t PredictSurfaceEuler(const mm::LabelGrid<int>& g, int L)
{
  using DC = mm::DualContouring<int>;
  const int nx = g.Dims[0], ny = g.Dims[1], nz = g.Dims[2];
  auto lab = [&](int i, int j, int k) { return g.Labels[i + nx * (j + ny * k)]; };
  auto isL = [&](int i, int j, int k) { return lab(i, j, k) == L; };
  // Decomposed cubes.
  std::vector<char> dec(size_t(nx) * ny * nz, 0);
  auto decAt = [&](int i, int j, int k) -> bool
  {
    if (i < 0 || j < 0 || k < 0 || i >= nx - 1 || j >= ny - 1 || k >= nz - 1)
      return false;
    return dec[i + nx * (j + ny * k)] != 0;
  };
  for (int k = 0; k + 1 < nz; ++k)
    for (int j = 0; j + 1 < ny; ++j)
      for (int i = 0; i + 1 < nx; ++i)
      {
        int c[8];
        bool uniform = true;
        for (int n = 0; n < 8; ++n)
        {
          c[n] =
            lab(i + mm::CornerOffset[n][0], j + mm::CornerOffset[n][1], k + mm::CornerOffset[n][2]);
          uniform = uniform && c[n] == c[0];
        }
        dec[i + nx * (j + ny * k)] = (!uniform && DC::NeedsDecomposition(c, g.Background)) ? 1 : 0;
      }
  int64_t V = 0, E = 0, F = 0, C = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
      {
        if (!isL(i, j, k))
          continue;
        ++V;
        if (i + 1 < nx && isL(i + 1, j, k))
          ++E;
        if (j + 1 < ny && isL(i, j + 1, k))
          ++E;
        if (k + 1 < nz && isL(i, j, k + 1))
          ++E;
      }
  // Grid faces: split (a decomposed cube on either side) into two triangles, else a quad.
  for (int axis = 0; axis < 3; ++axis)
  {
    const int b = axis == 0 ? 1 : 0, c = axis == 2 ? 1 : 2;
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
        {
          int p[3] = { i, j, k };
          if (p[b] + 1 >= g.Dims[b] || p[c] + 1 >= g.Dims[c])
            continue;
          int q[4][3];
          for (int n = 0; n < 4; ++n)
          {
            std::copy(p, p + 3, q[n]);
          }
          q[1][b] += 1;
          q[2][b] += 1;
          q[2][c] += 1;
          q[3][c] += 1;
          int lo[3] = { i, j, k }, hi[3] = { i, j, k };
          lo[axis] -= 1; // the cube below the face has corner 0 one step down along axis
          const bool split = decAt(lo[0], lo[1], lo[2]) || decAt(hi[0], hi[1], hi[2]);
          const bool l[4] = { isL(q[0][0], q[0][1], q[0][2]), isL(q[1][0], q[1][1], q[1][2]),
            isL(q[2][0], q[2][1], q[2][2]), isL(q[3][0], q[3][1], q[3][2]) };
          if (!split)
          {
            F += (l[0] && l[1] && l[2] && l[3]) ? 1 : 0;
            continue;
          }
          // Diagonal as the owning cube sees it: use whichever adjacent cube exists.
          int diag;
          if (hi[axis] + 1 < g.Dims[axis] && hi[0] + 1 < nx && hi[1] + 1 < ny && hi[2] + 1 < nz)
            diag = DC::FaceDiagonal(g, hi[0], hi[1], hi[2], 2 * axis);
          else
            diag = DC::FaceDiagonal(g, lo[0], lo[1], lo[2], 2 * axis + 1);
          if (diag == 0)
          {
            E += (l[0] && l[2]) ? 1 : 0;
            F += (l[0] && l[1] && l[2]) ? 1 : 0;
            F += (l[0] && l[2] && l[3]) ? 1 : 0;
          }
          else
          {
            E += (l[1] && l[3]) ? 1 : 0;
            F += (l[1] && l[2] && l[3]) ? 1 : 0;
            F += (l[1] && l[3] && l[0]) ? 1 : 0;
          }
        }
  }
  // Cells.
  for (int k = 0; k + 1 < nz; ++k)
    for (int j = 0; j + 1 < ny; ++j)
      for (int i = 0; i + 1 < nx; ++i)
      {
        bool cl[8];
        bool all = true;
        for (int n = 0; n < 8; ++n)
        {
          cl[n] =
            isL(i + mm::CornerOffset[n][0], j + mm::CornerOffset[n][1], k + mm::CornerOffset[n][2]);
          all = all && cl[n];
        }
        if (!decAt(i, j, k))
        {
          C += all ? 1 : 0;
          continue;
        }
        const bool centre = DC::CentreLabel(g, i, j, k) == L;
        if (!centre)
          continue;
        ++V;
        for (int n = 0; n < 8; ++n)
          E += cl[n] ? 1 : 0;
        for (const auto& e : mm::CubeEdges)
          F += (cl[e[0]] && cl[e[1]]) ? 1 : 0; // triangle (centre, grid edge)
        for (int f = 0; f < 6; ++f)
        {
          const int d = DC::FaceDiagonal(g, i, j, k, f);
          const int a = mm::FaceCorners[f][d], b = mm::FaceCorners[f][d + 2];
          F += (cl[a] && cl[b]) ? 1 : 0; // triangle (centre, diagonal)
          for (int t = 0; t < 2; ++t)
          {
            int tc[3];
            mm::TetCorners(2 * f + t, d, tc);
            C += (cl[tc[0]] && cl[tc[1]] && cl[tc[2]]) ? 1 : 0;
          }
        }
      }
  return 2 * (V - E + F - C);
}

/// Checks every label of a padded block: the number of violations, each printed (a test then
/// EXPECTs 0).
inline int CheckBlock(const Volume& padded, const std::string& what,
  int64_t* trianglesOut = nullptr, mm::Placement pl = mm::Placement::MassPoint,
  bool joinDiagonals = true)
{
  const auto g = Grid(padded, 0, joinDiagonals);
  const Mesh m = Contour(g, pl);
  if (trianglesOut)
    *trianglesOut += m.NumTris();
  int violations = 0;
  const int64_t dup = mm::CountDuplicateTriangles(m.Tris.data(), m.NumTris());
  if (dup)
  {
    std::printf("%s: %lld duplicate triangles\n", what.c_str(), (long long)dup);
    ++violations;
  }
  std::set<int> present(padded.Labels.begin(), padded.Labels.end());
  present.erase(0);
  const auto stats = Analyze(m);
  std::map<int64_t, mm::LabelSurfaceStats> byLabel;
  for (const auto& s : stats)
    byLabel[s.Label] = s;
  for (int L : present)
  {
    const auto it = byLabel.find(L);
    if (it == byLabel.end())
    {
      std::printf("%s: label %d has no surface\n", what.c_str(), L);
      ++violations;
      continue;
    }
    const auto& s = it->second;
    const int64_t expected = PredictSurfaceEuler(g, L);
    if (!s.ClosedManifold() || !s.Oriented || s.EulerCharacteristic != expected || !(s.Volume > 0))
    {
      std::printf("%s: label %d boundary %lld nm-edges %lld nm-verts %lld misoriented %lld "
                  "chi %lld (expected %lld) volume %g\n",
        what.c_str(), L, (long long)s.BoundaryEdges, (long long)s.NonManifoldEdges,
        (long long)s.NonManifoldVertices, (long long)s.MisorientedEdges,
        (long long)s.EulerCharacteristic, (long long)expected, s.Volume);
      ++violations;
    }
  }
  for (const auto& s : stats)
  {
    if (!present.count(static_cast<int>(s.Label)))
    {
      std::printf("%s: surface for absent label %lld\n", what.c_str(), (long long)s.Label);
      ++violations;
    }
  }
  return violations;
}
}

#endif
