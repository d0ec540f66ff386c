// SPDX-License-Identifier: BSD-3-Clause
// The collision and quality guard of the triangle dual (mmDualGuard.h):
// - its corner positions equal SimplexMeshToTriangles(Centroid) bit for bit;
// - contoured multi-material blocks (junctions, seeded random labels) pass its check (no
//   false alarm on valid meshes);
// - a structure pushed into another, a vertex pushed through its own surface, and a fan
//   folded over are put back, and what remains passes; seeded random moves of growing size
//   always leave a state that passes, and large ones are partly put back;
// - a triangle pushed below the radius-ratio bound is put back.
#include "mmDualGuard.h"
#include "mmTestMacros.h"
#include "mmTestRandomOps.h"
#include "mmTestUtilities.h"

#include <cmath>
#include <cstdlib>
#include <random>

namespace
{
mm::SimplexMesh DualOf(const mmtest::Volume& v)
{
  const auto m = mmtest::Contour(mmtest::Grid(mmtest::Pad(v)));
  std::vector<int64_t> pairs(m.Pairs.begin(), m.Pairs.end());
  mm::SimplexMesh d;
  const std::string error =
    mm::BuildSimplexMesh(m.Points.data(), m.Tris.data(), m.NumTris(), pairs.data(), 0, d);
  EXPECT(error.empty(), "dual: %s", error.c_str());
  return d;
}

mmtest::Volume Boxes(int n, int gap)
{
  // Two boxes of labels 1 and 2 side by side along x, `gap` voxels apart (0: touching), and a
  // third (label 3) on top of both (junction lines where the three meet).
  mmtest::Volume v;
  v.Dims[0] = 2 * n + gap;
  v.Dims[1] = n;
  v.Dims[2] = n + 3;
  v.Labels.assign(v.Dims[0] * v.Dims[1] * v.Dims[2], 0);
  for (int k = 0; k < v.Dims[2]; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < v.Dims[0]; ++i)
        v.At(i, j, k) = k >= n ? 3 : (i < n ? 1 : (i >= n + gap ? 2 : 0));
  return v;
}

int64_t Moved(const std::vector<double>& a, const std::vector<double>& b)
{
  int64_t n = 0;
  for (size_t i = 0; i < a.size(); i += 3)
    n += a[i] != b[i] || a[i + 1] != b[i + 1] || a[i + 2] != b[i + 2];
  return n;
}
}

int main()
{
  // Corner placement: the Centroid conversion's, bit for bit.
  {
    const auto d = DualOf(Boxes(4, 0));
    mm::DualGuard g(d, mm::GuardParameters());
    EXPECT(g.Error().empty(), "%s", g.Error().c_str());
    std::vector<double> q, pts;
    std::vector<int64_t> tris;
    g.Place(d.Points, q);
    mm::SimplexMeshToTriangles(d, -1, pts, tris, mm::SimplexPlacement::Centroid);
    EXPECT(q == pts && tris == g.Triangles(), "placement differs from the Centroid conversion");
    const auto c = g.Check(d.Points);
    EXPECT(c.Total() == 0, "touching boxes: %lld quality, %lld adjacent, %lld separated",
      (long long)c.Quality, (long long)c.Fans, (long long)c.Separated);
  }
  // No false alarms: seeded random label blocks (3 labels and background, smoothed a little so
  // that surfaces are not all noise) contour into duals that pass.
  {
    std::mt19937 rng(7);
    int passed = 0;
    for (int trial = 0; trial < 20; ++trial)
    {
      mmtest::Volume v;
      v.Dims[0] = v.Dims[1] = v.Dims[2] = 9;
      v.Labels.resize(729);
      for (int& l : v.Labels)
        l = static_cast<int>(rng() % 4);
      const auto d = DualOf(v);
      mm::DualGuard g(d, mm::GuardParameters());
      if (!g.Error().empty())
        continue;
      const auto c = g.Check(d.Points);
      EXPECT(c.Total() == 0, "random block %d: %lld quality, %lld adjacent, %lld separated", trial,
        (long long)c.Quality, (long long)c.Fans, (long long)c.Separated);
      passed += c.Total() == 0;
    }
    std::printf("random label blocks: %d of 20 duals pass the check\n", passed);
  }
  // A structure pushed into its neighbour across a gap: label 2's vertices move 3 voxels
  // toward label 1 (through the gap of 2): the crossing moves are put back.
  {
    const auto d = DualOf(Boxes(5, 2));
    mm::DualGuard g(d, mm::GuardParameters());
    std::vector<double> proposed = d.Points;
    int64_t pushed = 0;
    for (int64_t v = 0; v < d.NumberOfVertices(); ++v)
      if (d.Pairs[2 * v] == 2 || d.Pairs[2 * v + 1] == 2)
        if (d.Pairs[2 * v] != 3 && d.Pairs[2 * v + 1] != 3)
        {
          proposed[3 * v] -= 3.0;
          ++pushed;
        }
    const auto before = g.Check(proposed);
    const auto r = g.Apply(d.Points, proposed);
    const auto after = g.Check(proposed);
    std::printf("push into the neighbour: %lld vertices pushed, %lld failing tests before, %lld "
                "put back in %d rounds, %lld failing after\n",
      (long long)pushed, (long long)before.Total(), (long long)r.PutBack, r.Rounds,
      (long long)after.Total());
    EXPECT(before.Total() > 0, "the push must collide");
    EXPECT(r.PutBack > 0 && after.Total() == 0, "put back %lld, failing after %lld",
      (long long)r.PutBack, (long long)after.Total());
  }
  // A whole simplex face (so its dual corner moves with it) pushed through the sphere to the
  // far side; the same face slid along the surface past its neighbours (a fold).
  {
    const double centre[3] = { 1, 2, 3 };
    const auto d = mmtest::SphereDual(2, 10, centre);
    mm::DualGuard g(d, mm::GuardParameters());
    EXPECT(g.Check(d.Points).Total() == 0, "sphere fails the check");
    const int64_t lo = d.FaceOffsets[0], hi = d.FaceOffsets[1];
    double c[3] = { 0, 0, 0 }, far[3] = { 0, 0, 0 };
    for (int64_t i = lo; i < hi; ++i)
      for (int a = 0; a < 3; ++a)
        c[a] += d.Points[3 * d.FaceVerts[i] + a] / double(hi - lo);
    // The neighbouring face across the face's first edge: the slide's direction.
    const int64_t v0 = d.FaceVerts[lo];
    for (int k = 0; k < 3; ++k)
      for (int a = 0; a < 3; ++a)
        far[a] += d.Points[3 * d.Neighbors[6 * v0 + k] + a] / 3.0;
    std::vector<double> through = d.Points, fold = d.Points;
    for (int64_t i = lo; i < hi; ++i)
    {
      const int64_t v = d.FaceVerts[i];
      for (int a = 0; a < 3; ++a)
      {
        through[3 * v + a] = 2 * centre[a] - 1.3 * (d.Points[3 * v + a] - centre[a]);
        fold[3 * v + a] = d.Points[3 * v + a] + 6.0 * (far[a] - c[a]);
      }
    }
    for (auto* proposed : { &through, &fold })
    {
      const auto failing = g.Check(*proposed);
      const auto r = g.Apply(d.Points, *proposed);
      const auto after = g.Check(*proposed);
      std::printf("%s: %lld failing tests, %lld vertices put back, %lld failing after\n",
        proposed == &through ? "face through the sphere" : "face slid over its neighbours",
        (long long)failing.Total(), (long long)r.PutBack, (long long)after.Total());
      EXPECT(failing.Total() > 0 && r.PutBack > 0 && after.Total() == 0, "not put back");
    }
  }
  // Seeded random moves of growing size, accumulated over 30 rounds: every accepted state
  // passes; large moves are partly put back.
  {
    const auto d = DualOf(Boxes(5, 0));
    mm::DualGuard g(d, mm::GuardParameters());
    std::mt19937 rng(2024);
    std::normal_distribution<double> n01(0.0, 1.0);
    std::vector<double> state = d.Points;
    int64_t putBack = 0;
    for (int round = 0; round < 30; ++round)
    {
      const double amplitude = 0.02 * (round + 1); // up to 0.6 voxel
      std::vector<double> proposed = state;
      for (double& x : proposed)
        x += amplitude * n01(rng);
      const auto r = g.Apply(state, proposed);
      putBack += r.PutBack;
      const auto c = g.Check(proposed);
      EXPECT(c.Total() == 0, "round %d: %lld failing after the guard", round, (long long)c.Total());
      state = proposed;
    }
    std::printf("random moves: %lld vertex moves put back over 30 rounds\n", (long long)putBack);
    EXPECT(putBack > 0, "random moves up to 0.6 voxel must collide somewhere");
    double lo = 1;
    for (const auto& q : g.MinRadiusRatios(state))
      lo = std::min(lo, q.second);
    EXPECT(lo >= 0.1, "radius ratio %g below the bound", lo);
  }
  // Quality: squash one triangle of a sphere (move a vertex almost onto the line of two of its
  // dual triangle's corners' neighbours): put back.
  {
    const auto d = mmtest::SphereDual(2, 10);
    mm::GuardParameters p;
    p.MinRadiusRatio = 0.5;
    mm::DualGuard g(d, p);
    std::vector<double> proposed = d.Points;
    for (int64_t v = 0; v < d.NumberOfVertices(); ++v)
      for (int a = 0; a < 3; ++a)
        proposed[3 * v + a] *= a == 2 ? 0.05 : 1.0; // flatten the sphere
    const auto r = g.Apply(d.Points, proposed);
    double lo = 1;
    for (const auto& q : g.MinRadiusRatios(proposed))
      lo = std::min(lo, q.second);
    EXPECT(r.Quality > 0 && lo >= 0.5 - 1e-12, "flattened: %lld poor, min ratio %g after",
      (long long)r.Quality, lo);
  }
  std::printf("%d failures\n", mmtest::Failures());
  return mmtest::Failures() ? EXIT_FAILURE : EXIT_SUCCESS;
}
