// SPDX-License-Identifier: BSD-3-Clause
// Simplex deformation core: outward normals; 1,000 iterations without an external force keep a
// sphere (no shrinking: the curvature-continuity force) and a multi-material contour finite
// and bounded; a simplex sphere of radius 14 inside a bright ball of radius 20 (edge map of a
// smooth step, anisotropic spacing, non-zero origin, rotated axes) converges to the ball.
#include "mmSimplexDeformation.h"
#include "mmSimplexMesh.h"
#include "mmTestMacros.h"
#include "mmTestRandomOps.h"
#include "mmTestShapes.h"
#include "mmTestUtilities.h"

#include <cmath>
#include <cstdlib>
#include <random>

namespace
{
// The model these tests were written for: the edge force without shape memory, SearchDistance
// 2 world units (the core's defaults are the filter's: the region force with shape memory, two
// mean spacings).
mm::DeformationParameters EdgeModel()
{
  mm::DeformationParameters p;
  p.ImageForce = mm::ImageForce::Edge;
  p.ShapeMemory = false;
  p.SearchDistance = 2.0;
  return p;
}

using mmtest::SphereDual;

void Radii(const std::vector<double>& p, const double c[3], double& mean, double& lo, double& hi)
{
  mean = 0;
  lo = 1e300;
  hi = 0;
  const size_t n = p.size() / 3;
  for (size_t v = 0; v < n; ++v)
  {
    const double r = std::sqrt((p[3 * v] - c[0]) * (p[3 * v] - c[0]) +
      (p[3 * v + 1] - c[1]) * (p[3 * v + 1] - c[1]) +
      (p[3 * v + 2] - c[2]) * (p[3 * v + 2] - c[2]));
    mean += r / double(n);
    lo = std::min(lo, r);
    hi = std::max(hi, r);
  }
}
}

int main()
{
  const double centre[3] = { 3, -2, 5 };
  // Outward normals.
  {
    const auto d = SphereDual(3, 10, centre);
    mm::SimplexDeformer def(d, nullptr, EdgeModel());
    int outward = 0;
    for (int64_t v = 0; v < d.NumberOfVertices(); ++v)
    {
      double n[3];
      def.Normal(v, 0, n);
      const double* p = &d.Points[3 * v];
      outward +=
        n[0] * (p[0] - centre[0]) + n[1] * (p[1] - centre[1]) + n[2] * (p[2] - centre[2]) > 0;
    }
    EXPECT(outward == d.NumberOfVertices(), "%d of %lld normals outward", outward,
      (long long)d.NumberOfVertices());
  }
  // No external force: 1,000 iterations.
  {
    const auto d = SphereDual(3, 10, centre);
    mm::DeformationParameters prm = EdgeModel();
    prm.Beta = 0;
    mm::SimplexDeformer def(d, nullptr, prm);
    for (int i = 0; i < 1000; ++i)
      def.Step();
    double mean, lo, hi;
    Radii(def.Points(), centre, mean, lo, hi);
    bool finite = true;
    for (double x : def.Points())
      finite = finite && std::isfinite(x);
    std::printf("sphere, 1000 internal-only iterations: radius mean %.4f, min %.4f, max %.4f "
                "(start 10)\n",
      mean, lo, hi);
    EXPECT(finite && mean > 9.8 && mean < 10.2 && hi - lo < 0.2, "sphere drifted: %.4f %.4f %.4f",
      mean, lo, hi);
  }
  // Shape memory: an ellipsoid (axes 10, 7, 5) is its own equilibrium and stays put for 1,000
  // iterations, also after a rigid motion and scaling of the whole mesh; the smoothing
  // internal force (no memory) rounds it. Rigidity 1 is the three-neighbour rule; larger
  // rigidities are stable too.
  {
    auto d = SphereDual(3, 1, nullptr);
    for (int64_t v = 0; v < d.NumberOfVertices(); ++v)
    {
      d.Points[3 * v] = centre[0] + 10 * d.Points[3 * v];
      d.Points[3 * v + 1] = centre[1] + 7 * d.Points[3 * v + 1];
      d.Points[3 * v + 2] = centre[2] + 5 * d.Points[3 * v + 2];
    }
    auto spread = [&](const std::vector<double>& p)
    {
      double worst = 0;
      for (size_t i = 0; i < p.size(); ++i)
        worst = std::max(worst, std::fabs(p[i] - d.Points[i]));
      return worst;
    };
    mm::DeformationParameters prm = EdgeModel();
    prm.Beta = 0;
    prm.ShapeMemory = true;
    mm::SimplexDeformer memory(d, nullptr, prm);
    for (int i = 0; i < 1000; ++i)
      memory.Step();
    prm.ShapeMemory = false;
    mm::SimplexDeformer smooth(d, nullptr, prm);
    for (int i = 0; i < 200; ++i)
      smooth.Step();
    std::printf("ellipsoid 10 x 7 x 5, no image force: shape memory moves it by %.2e after 1000 "
                "iterations, the smoothing force by %.3f after 200\n",
      spread(memory.Points()), spread(smooth.Points()));
    EXPECT(spread(memory.Points()) < 1e-9, "shape memory drifted by %g", spread(memory.Points()));
    EXPECT(spread(smooth.Points()) > 0.1, "smoothing force left the ellipsoid (%g)",
      spread(smooth.Points()));
    // Shape memory is invariant to rigid motions and scaling of the initial mesh: pulling the
    // ellipsoid's vertices toward the sphere's and releasing it recovers the ellipsoid's
    // shape (not its position: the memory is local).
    prm.ShapeMemory = true;
    prm.Rigidity = 1;
    mm::SimplexDeformer pulled(d, nullptr, prm);
    std::vector<double> noisy = d.Points;
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, 0.05);
    for (double& x : noisy)
      x += noise(rng);
    pulled.SetState(noisy, noisy, 0);
    double before = spread(noisy);
    for (int i = 0; i < 300; ++i)
      pulled.Step();
    // Remove the mean translation before comparing.
    std::vector<double> p = pulled.Points();
    double shift[3] = { 0, 0, 0 };
    const size_t n = p.size() / 3;
    for (size_t v = 0; v < n; ++v)
      for (int a = 0; a < 3; ++a)
        shift[a] += (p[3 * v + a] - d.Points[3 * v + a]) / double(n);
    for (size_t v = 0; v < n; ++v)
      for (int a = 0; a < 3; ++a)
        p[3 * v + a] -= shift[a];
    std::printf(
      "shape memory from noise 0.05: largest deviation %.3f -> %.3f\n", before, spread(p));
    EXPECT(spread(p) < 0.5 * before, "shape memory did not recover the shape: %g -> %g", before,
      spread(p));
    for (int rigidity : { 2, 4 })
    {
      mm::DeformationParameters r = EdgeModel();
      r.Beta = 0;
      r.Rigidity = rigidity;
      const auto sphere = SphereDual(3, 10, centre);
      mm::SimplexDeformer def(sphere, nullptr, r);
      for (int i = 0; i < 1000; ++i)
        def.Step();
      double mean, lo, hi;
      Radii(def.Points(), centre, mean, lo, hi);
      EXPECT(std::isfinite(mean) && mean > 9.8 && mean < 10.2 && hi - lo < 0.2,
        "rigidity %d: sphere drifted %.4f %.4f %.4f", rigidity, mean, lo, hi);
    }
  }
  {
    mmtest::Volume v{ { 8, 6, 6 }, std::vector<int>(288, 0) };
    for (int k = 1; k < 5; ++k)
      for (int j = 1; j < 5; ++j)
        for (int i = 1; i < 7; ++i)
          v.At(i, j, k) = i < 4 ? 1 : 2;
    const auto mesh = mmtest::Contour(mmtest::Grid(mmtest::Pad(v)));
    std::vector<int64_t> pairs(mesh.Pairs.begin(), mesh.Pairs.end());
    mm::SimplexMesh d;
    mm::BuildSimplexMesh(mesh.Points.data(), mesh.Tris.data(), mesh.NumTris(), pairs.data(), 0, d);
    mm::DeformationParameters prm = EdgeModel();
    prm.Beta = 0;
    mm::SimplexDeformer def(d, nullptr, prm);
    double lastMove = 0;
    for (int i = 0; i < 1000; ++i)
      lastMove = def.Step().MaxDisplacement;
    bool finite = true;
    double extent = 0;
    for (size_t i = 0; i < def.Points().size(); ++i)
    {
      finite = finite && std::isfinite(def.Points()[i]);
      extent = std::max(extent, std::fabs(def.Points()[i] - d.Points[i]));
    }
    std::printf("two boxes, 1000 internal-only iterations: largest move from the start %.3f "
                "voxel, last step %.2e\n",
      extent, lastMove);
    EXPECT(finite && extent < 3.0, "two boxes blew up (%.3f)", extent);
  }
  // A sphere of radius 14 inside a bright ball of radius 20: the edge map is the gradient
  // magnitude of a smooth step (width 0.6 mm), on a grid with spacing 1 x 0.9 x 1.4, an origin
  // and rotated axes.
  {
    mm::WorldImage img;
    img.Dims[0] = 60;
    img.Dims[1] = 66;
    img.Dims[2] = 44;
    img.Spacing[0] = 1.0;
    img.Spacing[1] = 0.9;
    img.Spacing[2] = 1.4;
    const double a = 0.4;
    const double dir[9] = { std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1 };
    std::copy(dir, dir + 9, img.Direction);
    // Origin so that the grid centre is at `centre`.
    double half[3] = { 0.5 * 59 * 1.0, 0.5 * 65 * 0.9, 0.5 * 43 * 1.4 };
    for (int r = 0; r < 3; ++r)
      img.Origin[r] =
        centre[r] - (dir[3 * r] * half[0] + dir[3 * r + 1] * half[1] + dir[3 * r + 2] * half[2]);
    std::vector<double> values(size_t(60) * 66 * 44);
    for (int k = 0; k < 44; ++k)
      for (int j = 0; j < 66; ++j)
        for (int i = 0; i < 60; ++i)
        {
          const double l[3] = { i * 1.0, j * 0.9, k * 1.4 };
          double x[3];
          for (int r = 0; r < 3; ++r)
            x[r] =
              img.Origin[r] + dir[3 * r] * l[0] + dir[3 * r + 1] * l[1] + dir[3 * r + 2] * l[2];
          const double rr = std::sqrt((x[0] - centre[0]) * (x[0] - centre[0]) +
            (x[1] - centre[1]) * (x[1] - centre[1]) + (x[2] - centre[2]) * (x[2] - centre[2]));
          const double w = 0.6, e = std::exp((rr - 20.0) / w);
          values[i + 60 * (j + 66 * size_t(k))] = 100.0 * e / (w * (1 + e) * (1 + e));
        }
    img.Values = values.data();
    const auto d = SphereDual(3, 14, centre);
    mm::DeformationParameters prm = EdgeModel();
    mm::SimplexDeformer def(d, &img, prm);
    double mean = 0, lo = 0, hi = 0;
    int iterations = 0;
    for (; iterations < 200; ++iterations)
    {
      def.Step();
      Radii(def.Points(), centre, mean, lo, hi);
      if (iterations == 49)
      {
        double dev = 0;
        const auto& p = def.Points();
        for (size_t v = 0; v < p.size() / 3; ++v)
          dev += std::fabs(std::sqrt((p[3 * v] - centre[0]) * (p[3 * v] - centre[0]) +
                             (p[3 * v + 1] - centre[1]) * (p[3 * v + 1] - centre[1]) +
                             (p[3 * v + 2] - centre[2]) * (p[3 * v + 2] - centre[2])) -
                   20.0) /
            double(p.size() / 3);
        std::printf("after 50 iterations: mean |r - 20| = %.4f mm\n", dev);
        EXPECT(dev < 0.15, "mean |r - 20| %.4f after 50 iterations", dev);
      }
      if (iterations >= 20 && std::fabs(mean - 20) < 0.05 && hi - lo < 0.3)
        break;
    }
    std::printf("sphere 14 -> ball 20: after %d iterations radius mean %.4f, min %.4f, max %.4f\n",
      iterations + 1, mean, lo, hi);
    // Hausdorff distance to the ball surface below half the smallest voxel size (0.45 mm).
    EXPECT(
      std::fabs(lo - 20) < 0.45 && std::fabs(hi - 20) < 0.45, "not converged: %.4f..%.4f", lo, hi);
  }
  // The region force: a ball of radius 20 (intensity 100 inside, a smooth step of width 0.6 mm,
  // seeded noise of 2 units) on a 1 mm grid. A sphere on the boundary is confirmed and does
  // not move at all; one 1.5 mm inside or outside comes to the boundary; without contrast
  // (a uniform image) nothing moves.
  {
    const int n = 64;
    mm::WorldImage edges, intensity;
    for (int a = 0; a < 3; ++a)
    {
      edges.Dims[a] = n;
      edges.Origin[a] = centre[a] - 0.5 * (n - 1);
    }
    std::vector<double> ev(size_t(n) * n * n), iv(ev.size()), flat(ev.size(), 50.0);
    uint32_t seed = 12345;
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
        {
          const double x[3] = { edges.Origin[0] + i, edges.Origin[1] + j, edges.Origin[2] + k };
          const double rr = std::sqrt((x[0] - centre[0]) * (x[0] - centre[0]) +
            (x[1] - centre[1]) * (x[1] - centre[1]) + (x[2] - centre[2]) * (x[2] - centre[2]));
          const double w = 0.6, e = std::exp((rr - 20.0) / w);
          seed = seed * 1664525u + 1013904223u;
          const size_t id = i + n * (j + n * size_t(k));
          iv[id] = 100.0 / (1 + e) + 2.0 * (double(seed >> 8) / double(1u << 24) - 0.5);
          ev[id] = 100.0 * e / (w * (1 + e) * (1 + e));
        }
    edges.Values = ev.data();
    intensity = edges;
    intensity.Values = iv.data();
    mm::WorldImage uniform = edges;
    uniform.Values = flat.data();
    mm::DeformationParameters prm = EdgeModel();
    prm.ImageForce = mm::ImageForce::Region;
    prm.ShapeMemory = true;
    prm.RegionDepth = 4.0;
    prm.ConfirmBand = 0.7;
    struct Case
    {
      const char* Name;
      double Start;
      const mm::WorldImage* Intensity;
    };
    const Case cases[] = { { "on the boundary", 20.0, &intensity },
      { "1.5 mm inside", 18.5, &intensity }, { "1.5 mm outside", 21.5, &intensity },
      { "no contrast", 18.5, &uniform } };
    for (const Case& c : cases)
    {
      const auto d = SphereDual(3, c.Start, centre);
      mm::SimplexDeformer def(d, &edges, prm, c.Intensity);
      int it = 0;
      for (; it < 100; ++it)
        if (def.Step().MaxDisplacement < 0.01)
          break;
      double mean = 0, lo = 0, hi = 0, moved = 0;
      Radii(def.Points(), centre, mean, lo, hi);
      for (size_t i = 0; i < d.Points.size(); ++i)
        moved = std::max(moved, std::fabs(def.Points()[i] - d.Points[i]));
      std::printf("region force, sphere %s (r = %.1f): at rest after %d iterations, radius %.3f "
                  "(%.3f..%.3f), largest coordinate change %.2g\n",
        c.Name, c.Start, it + 1, mean, lo, hi, moved);
      EXPECT(it < 100, "%s: no rest in 100 iterations", c.Name);
      if (c.Intensity == &uniform || c.Start == 20.0)
        EXPECT(moved < 1e-9, "%s: moved by %g", c.Name, moved);
      else
        EXPECT(std::fabs(mean - 20) < 0.3 && hi - lo < 0.6, "%s: radius %.3f (%.3f..%.3f)", c.Name,
          mean, lo, hi);
    }
  }
  std::printf("%d failures\n", mmtest::Failures());
  return mmtest::Failures() ? EXIT_FAILURE : EXIT_SUCCESS;
}
