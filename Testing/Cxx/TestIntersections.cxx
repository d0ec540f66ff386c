// SPDX-License-Identifier: BSD-3-Clause
// Core unit test (runs under the sanitizers) of the exact predicates, the crossing search and
// the region points:
// - Orient2D near the line y = x on a 256 x 256 grid of 1-ulp offsets, where plain floating
//   point is wrong for many: the exact sign is sign(j - i); Orient3D of a point 2^-60 above or
//   below a plane;
// - TrianglesCross on hand-built pairs with known answers;
// - FindIntersections (grid broad phase) against all pairs by TrianglesCross on seeded random
//   soups: the same pairs;
// - FindRegionPoints on nested cubes (a shell of label 1 around a cube of label 2 holding a
//   pocket of the background): one point per piece, each strictly inside its label, the pocket's
//   with its volume, and none outside.
#include "mmExactPredicates.h"
#include "mmIntersections.h"
#include "mmRegionPoints.h"
#include "mmTestMacros.h"

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace
{

void Predicates()
{
  const double u = std::ldexp(1.0, -53);
  int wrongNaive = 0;
  for (int i = -128; i < 128; ++i)
    for (int j = -128; j < 128; ++j)
    {
      const double p[2] = { 0.5 + i * u, 0.5 + j * u }, q[2] = { 12, 12 }, r[2] = { 24, 24 };
      const int expected = (j > i) - (j < i);
      EXPECT(mm::exact::Orient2D(p, q, r) == expected, "orient2d %d %d", i, j);
      const double naive = (p[0] - r[0]) * (q[1] - r[1]) - (p[1] - r[1]) * (q[0] - r[0]);
      wrongNaive += ((naive > 0) - (naive < 0)) != expected;
    }
  const double a[3] = { 0, 0, 0 }, b[3] = { 1, 0, 0 }, c[3] = { 0, 1, 0 };
  const double up[3] = { 0.3, 0.3, std::ldexp(1.0, -60) }, down[3] = { 0.3, 0.3, -up[2] };
  const double on[3] = { 0.3, 0.3, 0 };
  EXPECT(mm::exact::Orient3D(a, b, c, up) == -1 && mm::exact::Orient3D(a, b, c, down) == 1 &&
      mm::exact::Orient3D(a, b, c, on) == 0,
    "orient3d above/below/on");
  std::printf("predicates: 65,536 near-degenerate orientations exact (plain doubles wrong on %d)\n",
    wrongNaive);
}

void Pairs()
{
  struct Case
  {
    const char* Name;
    std::vector<double> P;
    int64_t T[6];
    bool Expected;
  };
  const Case cases[] = {
    { "disjoint", { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 0, 1, 1 }, { 0, 1, 2, 3, 4, 5 },
      false },
    { "corner on face", { 0, 0, 0, 2, 0, 0, 0, 2, 0, 0.5, 0.5, 0, 1, 1, 1, 0, 1, 2 },
      { 0, 1, 2, 3, 4, 5 }, true },
    { "coplanar overlap", { 0, 0, 0, 2, 0, 0, 0, 2, 0, 0.5, 0.5, 0, 3, 0.5, 0, 0.5, 3, 0 },
      { 0, 1, 2, 3, 4, 5 }, true },
    { "shared edge folded flat", { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0.2, 0.5, 0 }, { 0, 1, 2, 0, 1, 3 },
      true },
    { "shared edge bent", { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0.5, 0.5, 1 }, { 0, 1, 2, 1, 0, 3 }, false },
    { "shared corner, crossing wedges", { 0, 0, 0, 2, 0, 0, 0, 2, 0, 1, 0.2, -1, 0.2, 1, 1 },
      { 0, 1, 2, 0, 3, 4 }, true },
    { "shared corner, apart", { 0, 0, 0, 2, 0, 0, 0, 2, 0, 1, 1, 1, 0, 1, 1 }, { 0, 1, 2, 0, 3, 4 },
      false },
  };
  for (const Case& c : cases)
    EXPECT(mm::TrianglesCross(c.P.data(), c.T, c.T + 3) == c.Expected, "%s", c.Name);
  // The grid finds exactly the pairs that all-pairs testing finds.
  std::mt19937_64 rng(17);
  int64_t total = 0;
  for (int round = 0; round < 20; ++round)
  {
    std::uniform_real_distribution<double> x(0, 10), d(-1, 1);
    std::vector<double> P;
    std::vector<int64_t> T;
    for (int t = 0; t < 150; ++t)
    {
      const double c[3] = { x(rng), x(rng), x(rng) };
      for (int k = 0; k < 3; ++k)
        for (int a = 0; a < 3; ++a)
          P.push_back(c[a] + d(rng));
      T.insert(T.end(), { 3 * t, 3 * t + 1, 3 * t + 2 });
    }
    // Some shared corners: every tenth triangle reuses a corner of the one before.
    for (size_t t = 10; t < T.size() / 3; t += 10)
      T[3 * t] = T[3 * (t - 1)];
    const auto r = mm::FindIntersections(
      P.data(), static_cast<int64_t>(P.size() / 3), T.data(), static_cast<int64_t>(T.size() / 3));
    std::vector<std::pair<int64_t, int64_t>> brute;
    for (int64_t t = 0; t < static_cast<int64_t>(T.size() / 3); ++t)
      for (int64_t v = t + 1; v < static_cast<int64_t>(T.size() / 3); ++v)
        if (mm::TrianglesCross(P.data(), &T[3 * t], &T[3 * v]))
          brute.emplace_back(t, v);
    EXPECT(r.Crossings == brute, "soup %d: grid %zu pairs, all pairs %zu", round,
      r.Crossings.size(), brute.size());
    total += static_cast<int64_t>(brute.size());
  }
  std::printf("pairs: hand-built cases right; 20 random soups, grid = all pairs (%lld pairs)\n",
    (long long)total);
}

// An axis-aligned cube [lo, hi]^3 as 12 triangles, normals outward, labels (inside, outside).
void Cube(double lo, double hi, int64_t inside, int64_t outside, std::vector<double>& P,
  std::vector<int64_t>& T, std::vector<int64_t>& L)
{
  const int64_t base = static_cast<int64_t>(P.size() / 3);
  for (int k = 0; k < 8; ++k)
    P.insert(P.end(), { k & 1 ? hi : lo, k & 2 ? hi : lo, k & 4 ? hi : lo });
  const int64_t f[12][3] = { { 0, 2, 1 }, { 1, 2, 3 }, { 4, 5, 6 }, { 5, 7, 6 }, { 0, 1, 4 },
    { 1, 5, 4 }, { 2, 6, 3 }, { 3, 6, 7 }, { 0, 4, 2 }, { 2, 4, 6 }, { 1, 3, 5 }, { 3, 7, 5 } };
  for (const auto& t : f)
  {
    T.insert(T.end(), { base + t[0], base + t[1], base + t[2] });
    L.insert(L.end(), { inside, outside });
  }
}

void Regions()
{
  std::vector<double> P;
  std::vector<int64_t> T, L;
  Cube(0, 3, 1, 0, P, T, L);       // shell of label 1, background outside
  Cube(1, 2, 2, 1, P, T, L);       // cube of label 2 inside it
  Cube(1.25, 1.75, 0, 2, P, T, L); // a pocket of the background inside label 2
  std::vector<mm::RegionPoint> out;
  const std::string error = mm::FindRegionPoints(P.data(), static_cast<int64_t>(P.size() / 3),
    T.data(), static_cast<int64_t>(T.size() / 3), L.data(), 0, out);
  EXPECT(error.empty(), "%s", error.c_str());
  auto inCube = [](const double* x, double lo, double hi)
  { return x[0] > lo && x[0] < hi && x[1] > lo && x[1] < hi && x[2] > lo && x[2] < hi; };
  int ones = 0, twos = 0, zeros = 0;
  for (const auto& r : out)
  {
    if (r.Label == 1)
    {
      ++ones;
      EXPECT(inCube(r.X, 0, 3) && !inCube(r.X, 1 - 1e-12, 2 + 1e-12), "label 1 point misplaced");
    }
    else if (r.Label == 2)
    {
      ++twos;
      EXPECT(
        inCube(r.X, 1, 2) && !inCube(r.X, 1.25 - 1e-12, 1.75 + 1e-12), "label 2 point misplaced");
    }
    else
    {
      ++zeros;
      EXPECT(r.Label == 0 && inCube(r.X, 1.25, 1.75) && std::fabs(r.Volume - 0.125) < 1e-12,
        "pocket point misplaced (volume %g)", r.Volume);
    }
  }
  // The outside gets no point (TetGen 1.5 can crash on one); the pocket does.
  EXPECT(ones == 2 && twos == 2 && zeros == 1, "pieces: %d of label 1, %d of 2, %d background",
    ones, twos, zeros);
  std::printf("regions: nested cubes, %zu points, each strictly inside its label\n", out.size());
}
}

int main()
{
  Predicates();
  Pairs();
  Regions();
  std::printf(mmtest::Failures() ? "%d failures\n" : "all passed\n", mmtest::Failures());
  return mmtest::Failures() ? 1 : 0;
}
