// SPDX-License-Identifier: BSD-3-Clause
// Hand-built cases with exact expectations, seeded random volumes, thread-count invariance
// and piece (ghost/owned) decomposition equal to the serial result.
#include "mmTestMacros.h"
#include "mmTestUtilities.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <random>

namespace
{

mmtest::Volume Make(int nx, int ny, int nz, int value = 0)
{
  mmtest::Volume v;
  v.Dims[0] = nx;
  v.Dims[1] = ny;
  v.Dims[2] = nz;
  v.Labels.assign(size_t(nx) * ny * nz, value);
  return v;
}

std::map<int64_t, mm::LabelSurfaceStats> Stats(const mmtest::Mesh& m)
{
  std::map<int64_t, mm::LabelSurfaceStats> out;
  for (const auto& s : mmtest::Analyze(m))
    out[s.Label] = s;
  return out;
}

// Contour a padded volume, check the generic invariants, return per-label stats.
std::map<int64_t, mm::LabelSurfaceStats> Run(
  const mmtest::Volume& v, const char* what, mmtest::Mesh* meshOut = nullptr)
{
  const auto padded = mmtest::Pad(v);
  EXPECT(mmtest::CheckBlock(padded, what) == 0, "%s: generic invariants", what);
  const auto mesh = mmtest::Contour(mmtest::Grid(padded));
  if (meshOut)
    *meshOut = mesh;
  return Stats(mesh);
}

void HandBuilt()
{
  {
    // One voxel: 8 simple cubes, each vertex at (+-1/6)^3: a cube of side 1/3.
    auto v = Make(1, 1, 1, 1);
    mmtest::Mesh m;
    auto s = Run(v, "one voxel", &m);
    EXPECT(m.NumTris() == 12 && m.NumPoints() == 8, "tris %lld points %lld", (long long)m.NumTris(),
      (long long)m.NumPoints());
    EXPECT(std::fabs(s[1].Volume - 1.0 / 27.0) < 1e-6, "volume %g", s[1].Volume);
    EXPECT(s[1].EulerCharacteristic == 2 && s[1].Components == 1, "chi %lld",
      (long long)s[1].EulerCharacteristic);
  }
  {
    // Face checkerboard, foreground vs background: the diagonal joins the foreground pair.
    auto v = Make(2, 2, 1, 0);
    v.At(0, 0, 0) = v.At(1, 1, 0) = 1;
    auto s = Run(v, "face checkerboard 1/0");
    EXPECT(s[1].Components == 1 && s[1].EulerCharacteristic == 2, "components %lld chi %lld",
      (long long)s[1].Components, (long long)s[1].EulerCharacteristic);
  }
  {
    // Two foreground pairs on one face: a tie on both sides, so the smaller label joins.
    auto v = Make(2, 2, 1, 0);
    v.At(0, 0, 0) = v.At(1, 1, 0) = 1;
    v.At(1, 0, 0) = v.At(0, 1, 0) = 2;
    auto s = Run(v, "face checkerboard 1/2");
    EXPECT(s[1].Components == 1 && s[1].EulerCharacteristic == 2, "label 1 components %lld",
      (long long)s[1].Components);
    EXPECT(s[2].Components == 2 && s[2].EulerCharacteristic == 4, "label 2 components %lld",
      (long long)s[2].Components);
    // Label 2 present on the layer beside the face outvotes label 1.
    auto w = Make(2, 2, 2, 0);
    w.At(0, 0, 0) = w.At(1, 1, 0) = 1;
    w.At(1, 0, 0) = w.At(0, 1, 0) = 2;
    w.At(1, 0, 1) = 2;
    auto t = Run(w, "face checkerboard 1/2 + vote");
    EXPECT(t[2].Components == 1, "label 2 components %lld", (long long)t[2].Components);
    EXPECT(t[1].Components == 2, "label 1 components %lld", (long long)t[1].Components);
  }
  {
    // Face contacts only: the same face checkerboard stays two pieces; four voxels touching
    // pairwise along edges (MC case 13-like) form one piece when joined, four when not.
    auto v = Make(2, 2, 1, 0);
    v.At(0, 0, 0) = v.At(1, 1, 0) = 1;
    auto padded = mmtest::Pad(v);
    EXPECT(mmtest::CheckBlock(
             padded, "checkerboard, face contacts", nullptr, mm::Placement::MassPoint, false) == 0,
      "face contacts only: invariants");
    auto s = Stats(mmtest::Contour(mmtest::Grid(padded, 0, false)));
    EXPECT(s[1].Components == 2 && s[1].EulerCharacteristic == 4, "face contacts: components %lld",
      (long long)s[1].Components);
    auto t = Make(2, 2, 2, 0);
    t.At(0, 0, 0) = t.At(1, 1, 0) = t.At(1, 0, 1) = t.At(0, 1, 1) = 1;
    auto tp = mmtest::Pad(t);
    auto joined = Stats(mmtest::Contour(mmtest::Grid(tp, 0, true)));
    auto apart = Stats(mmtest::Contour(mmtest::Grid(tp, 0, false)));
    EXPECT(joined[1].Components == 1 && joined[1].EulerCharacteristic == 2, "tetra joined %lld",
      (long long)joined[1].Components);
    EXPECT(apart[1].Components == 4 && apart[1].EulerCharacteristic == 8, "tetra apart %lld",
      (long long)apart[1].Components);
  }
  {
    // Body diagonal (MC case 4): the centre takes the majority (background): two pieces.
    auto v = Make(2, 2, 2, 0);
    v.At(0, 0, 0) = v.At(1, 1, 1) = 1;
    auto s = Run(v, "body diagonal");
    EXPECT(s[1].Components == 2 && s[1].EulerCharacteristic == 4, "components %lld",
      (long long)s[1].Components);
    // Its complement: the centre is foreground, one piece of genus 0.
    auto c = Make(2, 2, 2, 1);
    c.At(0, 0, 0) = c.At(1, 1, 1) = 0;
    auto t = Run(c, "body diagonal complement");
    EXPECT(t[1].Components == 1 && t[1].EulerCharacteristic == 2, "components %lld chi %lld",
      (long long)t[1].Components, (long long)t[1].EulerCharacteristic);
  }
  {
    // 2x2 boxes of four materials (3x3x3 voxels each): a quadruple junction line whose ends
    // meet the background (5 labels).
    auto v = Make(6, 6, 3, 0);
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 6; ++j)
        for (int i = 0; i < 6; ++i)
          v.At(i, j, k) = 1 + (i >= 3 ? 1 : 0) + (j >= 3 ? 2 : 0);
    mmtest::Mesh m;
    auto s = Run(v, "four boxes", &m);
    for (int L = 1; L <= 4; ++L)
      EXPECT(s[L].Components == 1 && s[L].EulerCharacteristic == 2 && s[L].Oriented, "label %d", L);
    int maxType = 0;
    std::set<int> types(m.NodeTypes.begin(), m.NodeTypes.end());
    for (int t : types)
      maxType = std::max(maxType, t);
    EXPECT(types.count(2) && types.count(3) && maxType >= 4, "node types up to %d", maxType);
    // Interfaces are shared: every (1,2) triangle appears once, in both labels' surfaces.
    int64_t t12 = 0;
    for (int64_t t = 0; t < m.NumTris(); ++t)
      t12 += (m.Pairs[2 * t] == 1 && m.Pairs[2 * t + 1] == 2) ? 1 : 0;
    EXPECT(t12 > 0, "no 1|2 interface triangles");
    // BoundaryLabels convention: background second, else ascending.
    bool conv = true;
    for (int64_t t = 0; t < m.NumTris(); ++t)
      conv = conv && (m.Pairs[2 * t + 1] == 0 || m.Pairs[2 * t] < m.Pairs[2 * t + 1]) &&
        m.Pairs[2 * t] != 0;
    EXPECT(conv, "label pair convention");
  }
  {
    // Eight octants of eight materials.
    auto v = Make(4, 4, 4, 0);
    for (int k = 0; k < 4; ++k)
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
          v.At(i, j, k) = 1 + (i >= 2) + 2 * (j >= 2) + 4 * (k >= 2);
    auto s = Run(v, "octants");
    for (int L = 1; L <= 8; ++L)
      EXPECT(s[L].Components == 1 && s[L].EulerCharacteristic == 2, "octant %d", L);
  }
  {
    // Hollow shell: outer and inner surface, chi 4, genus 0 each.
    auto v = Make(5, 5, 5, 1);
    for (int k = 1; k < 4; ++k)
      for (int j = 1; j < 4; ++j)
        for (int i = 1; i < 4; ++i)
          v.At(i, j, k) = 0;
    auto s = Run(v, "hollow shell");
    EXPECT(s[1].Components == 2 && s[1].EulerCharacteristic == 4, "components %lld chi %lld",
      (long long)s[1].Components, (long long)s[1].EulerCharacteristic);
  }
  {
    // Torus: a square ring of 8 voxels; genus 1.
    auto v = Make(3, 3, 1, 1);
    v.At(1, 1, 0) = 0;
    auto s = Run(v, "torus");
    EXPECT(s[1].Components == 1 && s[1].EulerCharacteristic == 0 && s[1].Genus == 1, "chi %lld",
      (long long)s[1].EulerCharacteristic);
    // A double torus.
    auto d = Make(5, 3, 1, 1);
    d.At(1, 1, 0) = d.At(3, 1, 0) = 0;
    auto t = Run(d, "double torus");
    EXPECT(t[1].EulerCharacteristic == -2 && t[1].Genus == 2, "chi %lld",
      (long long)t[1].EulerCharacteristic);
  }
  {
    // Nested: label 2 inside label 1; label 1 has an outer surface and the interface.
    auto v = Make(5, 5, 5, 1);
    v.At(2, 2, 2) = 2;
    mmtest::Mesh m;
    auto s = Run(v, "nested", &m);
    EXPECT(s[1].Components == 2 && s[2].Components == 1, "components %lld %lld",
      (long long)s[1].Components, (long long)s[2].Components);
    int64_t t12 = 0;
    for (int64_t t = 0; t < m.NumTris(); ++t)
      t12 += (m.Pairs[2 * t] == 1 && m.Pairs[2 * t + 1] == 2) ? 1 : 0;
    EXPECT(t12 == s[2].Triangles, "interface %lld vs label 2 %lld", (long long)t12,
      (long long)s[2].Triangles);
  }
  {
    // Touching the border: the whole image is label 1. Padded: one closed cube. Without the
    // pad layer in the valid range nothing is emitted; half an image gives an open surface.
    auto v = Make(3, 3, 3, 1);
    auto s = Run(v, "full image");
    EXPECT(s[1].Components == 1 && s[1].EulerCharacteristic == 2, "full image chi");
    auto padded = mmtest::Pad(v);
    auto g = mmtest::Grid(padded);
    for (int a = 0; a < 3; ++a)
    {
      g.Valid[2 * a] = 1;
      g.Valid[2 * a + 1] = padded.Dims[a] - 3;
    }
    auto m = mmtest::Contour(g);
    EXPECT(m.NumTris() == 0 && m.NumPoints() == 0, "unpadded full image: %lld triangles",
      (long long)m.NumTris());
    auto h = Make(4, 3, 3, 0);
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 2; ++i)
          h.At(i, j, k) = 1;
    auto hp = mmtest::Pad(h);
    auto hg = mmtest::Grid(hp);
    for (int a = 0; a < 3; ++a)
    {
      hg.Valid[2 * a] = 1;
      hg.Valid[2 * a + 1] = hp.Dims[a] - 3;
    }
    auto hm = mmtest::Contour(hg);
    auto hs = Stats(hm);
    EXPECT(hm.NumTris() > 0 && hs[1].BoundaryEdges > 0 && hs[1].NonManifoldEdges == 0,
      "unpadded half image: boundary %lld", (long long)hs[1].BoundaryEdges);
  }
}

// Random volumes: speckle, blobs and checkerboards of 2..6 labels, several sizes.
void Random()
{
  std::mt19937 rng(20261213);
  int count = 0;
  int64_t tris = 0;
  for (int n = 0; n < 1200; ++n)
  {
    const int nx = 2 + rng() % 9, ny = 2 + rng() % 9, nz = 2 + rng() % 9;
    const int labels = 2 + rng() % 5;
    auto v = Make(nx, ny, nz);
    const int kind = n % 4;
    const int cell = 1 + rng() % 3;
    std::vector<std::array<double, 4>> seeds(6);
    for (auto& s : seeds)
      s = { double(rng() % 100) / 100.0 * nx, double(rng() % 100) / 100.0 * ny,
        double(rng() % 100) / 100.0 * nz, double(rng() % labels) };
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
        {
          int l = 0;
          if (kind == 0) // speckle
            l = static_cast<int>(rng() % labels);
          else if (kind == 1) // checkerboard of blocks
            l = ((i / cell + j / cell + k / cell) % 2) ? 1 + (i / cell) % (labels - 1) : 0;
          else if (kind == 2) // Voronoi blobs
          {
            double best = 1e30;
            for (const auto& s : seeds)
            {
              const double d =
                (i - s[0]) * (i - s[0]) + (j - s[1]) * (j - s[1]) + (k - s[2]) * (k - s[2]);
              if (d < best)
              {
                best = d;
                l = static_cast<int>(s[3]);
              }
            }
          }
          else // sparse speckle: mostly background
            l = (rng() % 3 == 0) ? 1 + static_cast<int>(rng() % (labels - 1)) : 0;
          v.At(i, j, k) = l;
        }
    const int f = mmtest::CheckBlock(mmtest::Pad(v), "random " + std::to_string(n), &tris,
      n % 5 == 0 ? mm::Placement::QEF : mm::Placement::MassPoint);
    EXPECT(f == 0, "random volume %d (%dx%dx%d, %d labels, kind %d)", n, nx, ny, nz, labels, kind);
    ++count;
    if (mmtest::Failures() > 20)
      break;
  }
  std::printf("random: %d volumes, %lld triangles\n", count, (long long)tris);
}

using TriKey = std::array<float, 11>;
std::vector<TriKey> Canonical(const mmtest::Mesh& m)
{
  std::vector<TriKey> keys;
  for (int64_t t = 0; t < m.NumTris(); ++t)
  {
    std::array<std::array<float, 3>, 3> p;
    for (int c = 0; c < 3; ++c)
      for (int d = 0; d < 3; ++d)
        p[c][d] = m.Points[3 * m.Tris[3 * t + c] + d];
    const int first = int(std::min_element(p.begin(), p.end()) - p.begin()); // keep winding
    TriKey k;
    for (int c = 0; c < 3; ++c)
      for (int d = 0; d < 3; ++d)
        k[3 * c + d] = p[(first + c) % 3][d];
    k[9] = float(m.Pairs[2 * t]);
    k[10] = float(m.Pairs[2 * t + 1]);
    keys.push_back(k);
  }
  std::sort(keys.begin(), keys.end());
  return keys;
}

// The pieces merged the way the distributed filters gather them: points by global id in
// ascending order, cells by global id in ascending order.
mmtest::Mesh MergeById(const std::vector<mmtest::Mesh>& pieces, int64_t* duplicateCells)
{
  std::map<int64_t, std::pair<size_t, int64_t>> points; // id -> (piece, index)
  std::map<int64_t, std::pair<size_t, int64_t>> cells;
  *duplicateCells = 0;
  for (size_t p = 0; p < pieces.size(); ++p)
  {
    for (int64_t q = 0; q < pieces[p].NumPoints(); ++q)
      points.emplace(pieces[p].PointIds[q], std::make_pair(p, q));
    for (int64_t t = 0; t < pieces[p].NumTris(); ++t)
      *duplicateCells += !cells.emplace(pieces[p].CellIds[t], std::make_pair(p, t)).second;
  }
  mmtest::Mesh m;
  std::map<int64_t, int64_t> index; // id -> merged index
  for (const auto& pt : points)
  {
    const auto& src = pieces[pt.second.first];
    const int64_t q = pt.second.second;
    index[pt.first] = m.NumPoints();
    m.Points.insert(m.Points.end(), &src.Points[3 * q], &src.Points[3 * q] + 3);
    m.NodeTypes.push_back(src.NodeTypes[q]);
    m.PointIds.push_back(pt.first);
  }
  for (const auto& c : cells)
  {
    const auto& src = pieces[c.second.first];
    const int64_t t = c.second.second;
    for (int v = 0; v < 3; ++v)
      m.Tris.push_back(index[src.PointIds[src.Tris[3 * t + v]]]);
    m.Pairs.push_back(src.Pairs[2 * t]);
    m.Pairs.push_back(src.Pairs[2 * t + 1]);
    m.CellIds.push_back(c.first);
  }
  return m;
}

// Split along a random axis into 2 or 3 pieces with 3 ghost layers each, as the VTK filter does
// under MPI: the pieces' triangles are the serial ones, and merged by their global ids they are
// the serial mesh in the serial order (points, triangles, labels, node types, ids).
void Pieces()
{
  std::mt19937 rng(7);
  int64_t splitTris = 0;
  for (int n = 0; n < 60; ++n)
  {
    const int axis = static_cast<int>(rng() % 3), numPieces = 2 + static_cast<int>(rng() % 2);
    int dims[3] = { 6 + static_cast<int>(rng() % 8), 6 + static_cast<int>(rng() % 8),
      6 + static_cast<int>(rng() % 8) };
    dims[axis] = 12 + static_cast<int>(rng() % 10);
    const int labels = 2 + static_cast<int>(rng() % 4);
    auto v = Make(dims[0], dims[1], dims[2]);
    for (auto& l : v.Labels)
      l = (rng() % 3 == 0) ? 0 : static_cast<int>(rng() % labels);
    mm::GlobalIdSpace space;
    for (int a = 0; a < 3; ++a)
    {
      space.Lo[a] = -1;
      space.Dims[a] = dims[a] + 2;
    }
    auto padded = mmtest::Pad(v);
    auto sg = mmtest::Grid(padded);
    sg.Offset[0] = sg.Offset[1] = sg.Offset[2] = -1; // global index = image index
    const mmtest::Mesh serialMesh = mmtest::Contour(sg, mm::Placement::MassPoint, &space);
    const auto serial = Canonical(serialMesh);
    // Cut points: piece p owns image cells [cut[p], cut[p + 1] - 1] along the axis.
    const int cellsAlong = dims[axis] - 1;
    std::vector<int> cut = { 0 };
    for (int p = 1; p < numPieces; ++p)
      cut.push_back(cut.back() + 2 + static_cast<int>(rng() % (cellsAlong / numPieces - 1)));
    cut.push_back(cellsAlong);
    std::vector<TriKey> merged;
    std::vector<mmtest::Mesh> pieces;
    for (int piece = 0; piece < numPieces; ++piece)
    {
      const int clo = cut[piece], chi = cut[piece + 1] - 1;
      const int plo = std::max(0, clo - 3), phi = std::min(dims[axis] - 1, chi + 1 + 3);
      // Pad only where the piece touches the whole image (always across the axis).
      const int padLo = plo == 0 ? 1 : 0, padHi = phi == dims[axis] - 1 ? 1 : 0;
      int bd[3] = { dims[0] + 2, dims[1] + 2, dims[2] + 2 };
      bd[axis] = phi - plo + 1 + padLo + padHi;
      mmtest::Volume pb = Make(bd[0], bd[1], bd[2]);
      for (int k = 0; k < bd[2]; ++k)
        for (int j = 0; j < bd[1]; ++j)
          for (int i = 0; i < bd[0]; ++i)
          {
            int g[3] = { i - 1, j - 1, k - 1 }; // image index
            const int local[3] = { i, j, k };
            g[axis] = local[axis] - padLo + plo;
            const bool inside = g[0] >= 0 && g[0] < dims[0] && g[1] >= 0 && g[1] < dims[1] &&
              g[2] >= 0 && g[2] < dims[2];
            pb.At(i, j, k) = inside ? v.Get(g[0], g[1], g[2]) : 0;
          }
      auto g = mmtest::Grid(pb);
      g.Offset[0] = g.Offset[1] = g.Offset[2] = -1;
      g.Offset[axis] = plo - padLo;
      const int glo = clo == 0 ? -1 : clo, ghi = chi == cellsAlong - 1 ? dims[axis] - 1 : chi;
      g.Owned[2 * axis] = glo - g.Offset[axis];
      g.Owned[2 * axis + 1] = ghi - g.Offset[axis];
      pieces.push_back(mmtest::Contour(g, mm::Placement::MassPoint, &space));
      auto keys = Canonical(pieces.back());
      merged.insert(merged.end(), keys.begin(), keys.end());
    }
    std::sort(merged.begin(), merged.end());
    EXPECT(merged == serial, "pieces %d (axis %d, %d pieces): %zu merged vs %zu serial triangles",
      n, axis, numPieces, merged.size(), serial.size());
    EXPECT(std::is_sorted(serialMesh.PointIds.begin(), serialMesh.PointIds.end()) &&
        std::adjacent_find(serialMesh.PointIds.begin(), serialMesh.PointIds.end()) ==
          serialMesh.PointIds.end(),
      "pieces %d: serial point ids not strictly ascending", n);
    EXPECT(std::is_sorted(serialMesh.CellIds.begin(), serialMesh.CellIds.end()) &&
        std::adjacent_find(serialMesh.CellIds.begin(), serialMesh.CellIds.end()) ==
          serialMesh.CellIds.end(),
      "pieces %d: serial cell ids not strictly ascending", n);
    int64_t duplicates = 0;
    const mmtest::Mesh byId = MergeById(pieces, &duplicates);
    EXPECT(
      duplicates == 0, "pieces %d: %lld triangles emitted by two pieces", n, (long long)duplicates);
    EXPECT(byId.Points == serialMesh.Points && byId.Tris == serialMesh.Tris &&
        byId.Pairs == serialMesh.Pairs && byId.NodeTypes == serialMesh.NodeTypes &&
        byId.PointIds == serialMesh.PointIds && byId.CellIds == serialMesh.CellIds,
      "pieces %d (axis %d, %d pieces): merged by id (%lld points, %lld triangles) is not the "
      "serial mesh in order (%lld points, %lld triangles)",
      n, axis, numPieces, (long long)byId.NumPoints(), (long long)byId.NumTris(),
      (long long)serialMesh.NumPoints(), (long long)serialMesh.NumTris());
    splitTris += serialMesh.NumTris();
  }
  std::printf("pieces: 60 splits (x, y, z; 2-3 pieces), %lld triangles, merged by id = serial\n",
    (long long)splitTris);
}

// The mass point's crossing-edge sums: the byte-label fast path (eight corners in one word)
// and the generic path agree with a direct count, on every cube of up to three labels and on
// random bytes (also at the row ends: x + 1 is the last sample of each row).
template <typename T>
void ReferenceSums(const T c[8], int& count, int sum[3])
{
  count = sum[0] = sum[1] = sum[2] = 0;
  for (int e = 0; e < 12; ++e)
  {
    const int a = mm::CubeEdges[e][0], b = mm::CubeEdges[e][1];
    if (c[a] != c[b])
    {
      ++count;
      for (int d = 0; d < 3; ++d)
      {
        sum[d] += mm::CornerOffset[a][d] + mm::CornerOffset[b][d];
      }
    }
  }
}

template <typename T>
int CheckMidPointSums(const T c[8], int64_t x)
{
  unsigned half[3], full[3];
  mm::DualContouring<T>::MidPointMasks(half, full);
  std::vector<T> storage(4 * static_cast<size_t>(x + 2));
  const T* rows[4];
  for (int q = 0; q < 4; ++q)
  {
    T* row = storage.data() + q * (x + 2);
    row[x] = c[2 * q];
    row[x + 1] = c[2 * q + 1];
    rows[q] = row;
  }
  int count, sum[3], refCount, refSum[3];
  mm::DualContouring<T>::MidPointSums(rows, x, half, full, count, sum);
  ReferenceSums(c, refCount, refSum);
  return count == refCount && sum[0] == refSum[0] && sum[1] == refSum[1] && sum[2] == refSum[2] ? 0
                                                                                                : 1;
}

void MidPointSums()
{
  int bad8 = 0, bad16 = 0, cases = 0;
  for (int code = 0; code < 6561; ++code) // 3^8
  {
    uint8_t c8[8];
    uint16_t c16[8];
    for (int n = 0, v = code; n < 8; ++n, v /= 3)
    {
      c8[n] = static_cast<uint8_t>(v % 3 == 2 ? 255 : v % 3);
      c16[n] = static_cast<uint16_t>(v % 3 == 2 ? 40000 : v % 3);
    }
    bad8 += CheckMidPointSums(c8, code % 5);
    bad16 += CheckMidPointSums(c16, code % 5);
    ++cases;
  }
  std::mt19937 rng(20261218);
  for (int t = 0; t < 100000; ++t, ++cases)
  {
    uint8_t c8[8];
    for (auto& v : c8)
    {
      v = static_cast<uint8_t>(rng() % 4 == 0 ? rng() : rng() % 3 + 127);
    }
    bad8 += CheckMidPointSums(c8, t % 7);
  }
  EXPECT(bad8 == 0 && bad16 == 0,
    "mid-point sums differ from a direct count: %d (bytes), %d "
    "(16-bit) of %d cubes",
    bad8, bad16, cases);
  std::printf(
    "mid-point sums: %d byte cubes and 6561 16-bit cubes compared with a direct count\n", cases);
}

// A virtual padding (the core reads the unpadded volume in place, inside a larger array whose
// other values must never be read) gives the same mesh, in the same order, and the same runs as
// the padded copy: random pads per side, both diagonal rules, both placements.
void VirtualPadding()
{
  std::mt19937 rng(20261218);
  int64_t tris = 0;
  for (int n = 0; n < 400; ++n)
  {
    const int dims[3] = { 2 + static_cast<int>(rng() % 10), 2 + static_cast<int>(rng() % 10),
      2 + static_cast<int>(rng() % 10) };
    const int labels = 2 + static_cast<int>(rng() % 4);
    const int kind = n % 3; // speckle, mostly background, mostly one foreground label
    auto v = Make(dims[0], dims[1], dims[2]);
    for (auto& l : v.Labels)
    {
      const int r = static_cast<int>(rng() % 6);
      l = kind == 0 ? static_cast<int>(rng() % labels)
                    : (kind == 1 ? (r == 0 ? 1 + static_cast<int>(rng() % (labels - 1)) : 0)
                                 : (r == 0 ? static_cast<int>(rng() % labels) : 1));
    }
    int pad[3][2], bd[3];
    for (int a = 0; a < 3; ++a)
    {
      pad[a][0] = static_cast<int>(rng() % 2);
      pad[a][1] = static_cast<int>(rng() % 2);
      bd[a] = dims[a] + pad[a][0] + pad[a][1];
    }
    // The dense block the filter would have copied.
    auto dense = Make(bd[0], bd[1], bd[2]);
    for (int k = 0; k < dims[2]; ++k)
      for (int j = 0; j < dims[1]; ++j)
        for (int i = 0; i < dims[0]; ++i)
          dense.At(i + pad[0][0], j + pad[1][0], k + pad[2][0]) = v.Get(i, j, k);
    // The volume inside a wider array: 3 extra values per row, 2 extra rows per slice.
    const int64_t rowStride = dims[0] + 3, sliceStride = rowStride * (dims[1] + 2);
    std::vector<int> wide(static_cast<size_t>(sliceStride * dims[2]), 99);
    for (int k = 0; k < dims[2]; ++k)
      for (int j = 0; j < dims[1]; ++j)
        for (int i = 0; i < dims[0]; ++i)
          wide[i + rowStride * j + sliceStride * k] = v.Get(i, j, k);
    const bool join = rng() % 2 == 0;
    auto dg = mmtest::Grid(dense, 0, join);
    auto vg = dg;
    vg.Labels = wide.data();
    vg.RowStride = rowStride;
    vg.SliceStride = sliceStride;
    for (int a = 0; a < 3; ++a)
    {
      vg.Inner[2 * a] = pad[a][0];
      vg.Inner[2 * a + 1] = pad[a][0] + dims[a] - 1;
    }
    const mm::Placement pl = n % 4 == 3 ? mm::Placement::QEF : mm::Placement::MassPoint;
    const auto a = mmtest::Contour(dg, pl), b = mmtest::Contour(vg, pl);
    EXPECT(a.NumTris() > 0 || n % 3 != 0, "virtual padding %d: no triangles", n);
    EXPECT(
      a.Points == b.Points && a.Tris == b.Tris && a.Pairs == b.Pairs && a.NodeTypes == b.NodeTypes,
      "virtual padding %d (%dx%dx%d, pads %d%d %d%d %d%d): %lld vs %lld triangles", n, dims[0],
      dims[1], dims[2], pad[0][0], pad[0][1], pad[1][0], pad[1][1], pad[2][0], pad[2][1],
      (long long)a.NumTris(), (long long)b.NumTris());
    for (int i = 0; i < bd[0]; ++i)
      for (int j = 0; j < bd[1]; ++j)
        for (int k = 0; k < bd[2]; ++k)
          EXPECT(
            vg.At(i, j, k) == dense.Get(i, j, k), "virtual padding %d: At(%d, %d, %d)", n, i, j, k);
    mm::DualContouring<int> da, db;
    const double identity[12] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0 };
    da.Build(dg, pl, identity, nullptr);
    db.Build(vg, pl, identity, nullptr);
    const int box[6] = { 0, bd[0] - 1, 0, bd[1] - 1, 0, bd[2] - 1 };
    std::vector<std::pair<int, int64_t>> ra, rb;
    da.ForEachRun(box, [&](int l, int64_t c) { ra.emplace_back(l, c); });
    db.ForEachRun(box, [&](int l, int64_t c) { rb.emplace_back(l, c); });
    EXPECT(ra == rb, "virtual padding %d: runs differ (%zu vs %zu)", n, ra.size(), rb.size());
    tris += a.NumTris();
    if (mmtest::Failures() > 20)
      break;
  }
  std::printf("virtual padding: 400 volumes, %lld triangles compared with the padded copy\n",
    (long long)tris);
}

void Threads()
{
  std::mt19937 rng(11);
  auto v = Make(48, 40, 36);
  for (auto& l : v.Labels)
    l = (rng() % 4 == 0) ? 0 : static_cast<int>(rng() % 6);
  auto padded = mmtest::Pad(v);
  vtkSMPTools::SetBackend("Sequential");
  const auto a = mmtest::Contour(mmtest::Grid(padded));
  vtkSMPTools::SetBackend("STDThread");
  vtkSMPTools::Initialize(2);
  const auto b = mmtest::Contour(mmtest::Grid(padded));
  EXPECT(
    a.Points == b.Points && a.Tris == b.Tris && a.Pairs == b.Pairs && a.NodeTypes == b.NodeTypes,
    "Sequential and STDThread outputs differ (%lld vs %lld triangles)", (long long)a.NumTris(),
    (long long)b.NumTris());
  std::printf("threads: %s vs Sequential identical on %lld triangles\n", vtkSMPTools::GetBackend(),
    (long long)a.NumTris());
  vtkSMPTools::SetBackend("Sequential");
}
}

int main()
{
  HandBuilt();
  Random();
  Pieces();
  VirtualPadding();
  MidPointSums();
  Threads();
  std::printf("%d failures\n", mmtest::Failures());
  return mmtest::Failures() ? EXIT_FAILURE : EXIT_SUCCESS;
}
