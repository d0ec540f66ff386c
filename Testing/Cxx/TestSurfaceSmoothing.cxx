// SPDX-License-Identifier: BSD-3-Clause
// Surface smoothing core: the filter's coefficients; a voxelized sphere (anisotropic, rotated
// grid, far from the origin) gets close to the true sphere (RMS <= 0.10) with its volume kept and
// every vertex within a voxel of its input (the default Voxel Distance constraint), or in its dual
// cell (Dual Cell); two hemispheres keep their junction circle a circle in its plane and make it
// rounder; seeded random multi-label volumes keep every volume and the constraints exactly, and
// with junction curves off their junction points stay fixed; translation and thread count do not
// change the result; bad parameters and bad meshes give messages.
#include "mmSurfaceSmoothing.h"
#include "mmTestMacros.h"
#include "mmTestUtilities.h"

#include <vtkSMPTools.h>

#include <cmath>
#include <random>

namespace
{
struct World
{
  std::vector<double> Points;
  std::vector<int64_t> Tris;
  std::vector<int32_t> Mats;
  int NumMaterials = 0;
  double Grid[12];
  int64_t NumPoints() const { return static_cast<int64_t>(Points.size() / 3); }
  int64_t NumTris() const { return static_cast<int64_t>(Tris.size() / 3); }
};

// Contour `v` (padded) and map index space to world with `grid` (3 rows of 4).
World Build(const mmtest::Volume& v, const double grid[12], int numLabels)
{
  const auto padded = mmtest::Pad(v);
  const auto mesh = mmtest::Contour(mmtest::Grid(padded));
  World w;
  std::copy(grid, grid + 12, w.Grid);
  w.Points.resize(mesh.Points.size());
  for (int64_t p = 0; p < mesh.NumPoints(); ++p)
  {
    for (int r = 0; r < 3; ++r)
    {
      w.Points[3 * p + r] = grid[4 * r] * mesh.Points[3 * p] +
        grid[4 * r + 1] * mesh.Points[3 * p + 1] + grid[4 * r + 2] * mesh.Points[3 * p + 2] +
        grid[4 * r + 3];
    }
  }
  w.Tris = mesh.Tris;
  w.Mats.resize(mesh.Pairs.size());
  for (size_t i = 0; i < mesh.Pairs.size(); ++i)
  {
    w.Mats[i] = mesh.Pairs[i] == 0 ? -1 : mesh.Pairs[i] - 1;
  }
  w.NumMaterials = numLabels;
  return w;
}

// A grid with spacing s, rotated about z by `angle`, origin o.
void MakeGrid(const double s[3], double angle, const double o[3], double g[12])
{
  const double c = std::cos(angle), sn = std::sin(angle);
  const double R[9] = { c, -sn, 0, sn, c, 0, 0, 0, 1 };
  for (int r = 0; r < 3; ++r)
  {
    for (int k = 0; k < 3; ++k)
      g[4 * r + k] = R[3 * r + k] * s[k];
    g[4 * r + 3] = o[r];
  }
}

void ToWorld(const double g[12], const double u[3], double x[3])
{
  for (int r = 0; r < 3; ++r)
    x[r] = g[4 * r] * u[0] + g[4 * r + 1] * u[1] + g[4 * r + 2] * u[2] + g[4 * r + 3];
}

// Index coordinates of world point x (inverse of a rotation times a diagonal scale).
void ToIndex(const double g[12], const double x[3], double u[3])
{
  const double d[3] = { x[0] - g[3], x[1] - g[7], x[2] - g[11] };
  for (int k = 0; k < 3; ++k)
  {
    const double len2 = g[k] * g[k] + g[4 + k] * g[4 + k] + g[8 + k] * g[8 + k];
    u[k] = (g[k] * d[0] + g[4 + k] * d[1] + g[8 + k] * d[2]) / len2;
  }
}

// Vertices farther than `voxels` (index space) from their input position.
int64_t OutsideVoxelBall(const World& w, const std::vector<double>& out, double voxels)
{
  int64_t bad = 0;
  for (int64_t p = 0; p < w.NumPoints(); ++p)
  {
    double u0[3], u[3];
    ToIndex(w.Grid, w.Points.data() + 3 * p, u0);
    ToIndex(w.Grid, out.data() + 3 * p, u);
    const double d = std::sqrt((u[0] - u0[0]) * (u[0] - u0[0]) + (u[1] - u0[1]) * (u[1] - u0[1]) +
      (u[2] - u0[2]) * (u[2] - u0[2]));
    bad += d > voxels;
  }
  return bad;
}

int64_t OutsideDualCell(const World& w, const std::vector<double>& out, double tol)
{
  int64_t bad = 0;
  for (int64_t p = 0; p < w.NumPoints(); ++p)
  {
    double u0[3], u[3];
    ToIndex(w.Grid, w.Points.data() + 3 * p, u0);
    ToIndex(w.Grid, out.data() + 3 * p, u);
    for (int a = 0; a < 3; ++a)
    {
      // A vertex on a cube face may use both cubes of the face.
      const double k = std::round(u0[a]);
      const bool face = std::fabs(u0[a] - k) <= 1e-6;
      const double lo = face ? k - 1 : std::floor(u0[a]), hi = face ? k + 1 : lo + 1;
      if (u[a] < lo - tol || u[a] > hi + tol)
      {
        if (bad < 3)
          std::printf(
            "vertex %lld axis %d: input %.9f output %.9f\n", (long long)p, a, u0[a], u[a]);
        ++bad;
        break;
      }
    }
  }
  return bad;
}

mm::SmoothingResult Smooth(
  const World& w, std::vector<double>& out, mm::SmoothingParameters p = mm::SmoothingParameters())
{
  std::copy(w.Grid, w.Grid + 12, p.IndexToWorld);
  out.assign(w.Points.size(), 0.0);
  mm::SmoothingResult r;
  const std::string e = mm::SmoothMaterialSurface(w.NumPoints(), w.Points.data(), w.NumTris(),
    w.Tris.data(), w.Mats.data(), w.NumMaterials, p, out.data(), &r);
  EXPECT(e.empty(), "smoothing failed: %s", e.c_str());
  return r;
}

double RelVolumeError(const mm::SmoothingResult& r)
{
  double worst = 0;
  for (size_t m = 0; m < r.VolumeBefore.size(); ++m)
  {
    if (r.Closed[m])
      worst = std::max(worst, std::fabs(r.VolumeAfter[m] / r.VolumeBefore[m] - 1));
  }
  return worst;
}

void Coefficients()
{
  for (int n : { 10, 20, 30, 50 })
  {
    for (double pb : { 0.005, 0.01, 0.05, 0.1 })
    {
      std::vector<double> c;
      const double sigma = mm::WindowedSincCoefficients(n, pb, c);
      EXPECT(static_cast<int>(c.size()) == n + 1, "coefficient count");
      auto f = [&](double k)
      {
        const double th = std::acos(1 - 0.5 * k);
        double s = 0;
        for (int i = 0; i <= n; ++i)
          s += c[i] * std::cos(i * th);
        return s;
      };
      EXPECT(sigma > 0 && std::fabs(f(pb) - 1) < 1e-9, "n %d pb %g: f(k_pb) = %.12f sigma %g", n,
        pb, f(pb), sigma);
      EXPECT(std::fabs(f(0) - 1) < 0.03, "n %d pb %g: f(0) = %g", n, pb, f(0));
      double stop = 0;
      for (double k = 0.5; k <= 2.0; k += 0.01)
        stop = std::max(stop, std::fabs(f(k)));
      double peak = 0;
      for (double k = 0; k <= 2.0; k += 0.001)
        peak = std::max(peak, std::fabs(f(k)));
      EXPECT(peak < 1.1, "n %d pb %g: response peaks at %g", n, pb, peak);
      if (n >= 20 && pb <= 0.05)
        EXPECT(stop < 0.05, "n %d pb %g: stop band %g", n, pb, stop);
    }
  }
}

void Sphere()
{
  // Radius 17.3 world units, spacing 1 x 0.9 x 1.4, rotated 30 degrees, far from the origin.
  const double s[3] = { 1.0, 0.9, 1.4 }, o[3] = { 1000.5, -2000.25, 300.0 };
  double g[12];
  MakeGrid(s, 0.5235987755982988, o, g);
  const double R = 17.3;
  const double cu[3] = { 21.13, 22.41, 15.27 }; // centre, index space
  double cw[3];
  ToWorld(g, cu, cw);
  mmtest::Volume v;
  v.Dims[0] = 43;
  v.Dims[1] = 46;
  v.Dims[2] = 31;
  v.Labels.assign(size_t(43) * 46 * 31, 0);
  double voxels = 0;
  for (int k = 0; k < v.Dims[2]; ++k)
    for (int j = 0; j < v.Dims[1]; ++j)
      for (int i = 0; i < v.Dims[0]; ++i)
      {
        // padded index = i + 1
        const double u[3] = { i + 1.0, j + 1.0, k + 1.0 };
        double x[3];
        ToWorld(g, u, x);
        const double d = std::sqrt((x[0] - cw[0]) * (x[0] - cw[0]) +
          (x[1] - cw[1]) * (x[1] - cw[1]) + (x[2] - cw[2]) * (x[2] - cw[2]));
        if (d <= R)
        {
          v.At(i, j, k) = 1;
          voxels += 1;
        }
      }
  const World w = Build(v, g, 1);
  auto dist = [&](const std::vector<double>& x, double& rms, double& mx)
  {
    rms = mx = 0;
    for (int64_t p = 0; p < w.NumPoints(); ++p)
    {
      const double* q = x.data() + 3 * p;
      const double d = std::sqrt((q[0] - cw[0]) * (q[0] - cw[0]) + (q[1] - cw[1]) * (q[1] - cw[1]) +
                         (q[2] - cw[2]) * (q[2] - cw[2])) -
        R;
      rms += d * d;
      mx = std::max(mx, std::fabs(d));
    }
    rms = std::sqrt(rms / w.NumPoints());
  };
  std::vector<double> out;
  const auto r = Smooth(w, out);
  double rms0, max0, rms, mx;
  dist(w.Points, rms0, max0);
  dist(out, rms, mx);
  const double trueVolume = 4.0 / 3.0 * 3.14159265358979323846 * R * R * R;
  const double volErr = std::fabs(r.VolumeAfter[0] / trueVolume - 1);
  std::printf("sphere R 17.3, spacing 1 x 0.9 x 1.4: rms %.3f -> %.3f, max %.3f -> %.3f, "
              "volume error %.3f %%, constrained %lld, flipped %lld\n",
    rms0, rms, max0, mx, 100 * volErr, (long long)r.ConstrainedVertices,
    (long long)r.FlippedTriangles);
  // Degree 10 (the default, chosen for the creases of real atlases) leaves the worst vertex
  // 0.53 off the sphere; degree 20 leaves 0.23 (checked below).
  EXPECT(rms <= 0.10 && mx <= 0.55, "sphere rms %g max %g", rms, mx);
  EXPECT(volErr <= 0.005, "sphere volume error %g", volErr);
  EXPECT(RelVolumeError(r) < 1e-9, "volume not kept: %g", RelVolumeError(r));
  EXPECT(OutsideVoxelBall(w, out, 1 + 1e-9) == 0, "vertices farther than a voxel");
  {
    mm::SmoothingParameters q;
    q.Iterations = 20;
    std::vector<double> out20;
    Smooth(w, out20, q);
    double rms20, mx20;
    dist(out20, rms20, mx20);
    std::printf("sphere, degree 20: rms %.3f, max %.3f\n", rms20, mx20);
    EXPECT(rms20 <= 0.06 && mx20 <= 0.25, "sphere (degree 20) rms %g max %g", rms20, mx20);
    q.Constraint = mm::SmoothingParameters::DualCell;
    const auto rd = Smooth(w, out20, q);
    EXPECT(OutsideDualCell(w, out20, 1e-9) == 0, "Dual Cell: vertices outside their dual cell");
    EXPECT(RelVolumeError(rd) < 1e-9, "Dual Cell: volume not kept: %g", RelVolumeError(rd));
  }
  EXPECT(r.FlippedTriangles == 0 && r.FixedVertices == 0, "flipped %lld fixed %lld",
    (long long)r.FlippedTriangles, (long long)r.FixedVertices);

  // Translation invariance (the grid moves with the mesh).
  World moved = w;
  for (int64_t p = 0; p < w.NumPoints(); ++p)
  {
    moved.Points[3 * p] += 12345.0;
    moved.Points[3 * p + 2] -= 678.0;
  }
  moved.Grid[3] += 12345.0;
  moved.Grid[11] -= 678.0;
  std::vector<double> out2;
  Smooth(moved, out2);
  double diff = 0;
  for (int64_t p = 0; p < w.NumPoints(); ++p)
  {
    diff = std::max(diff, std::fabs(out2[3 * p] - 12345.0 - out[3 * p]));
    diff = std::max(diff, std::fabs(out2[3 * p + 1] - out[3 * p + 1]));
    diff = std::max(diff, std::fabs(out2[3 * p + 2] + 678.0 - out[3 * p + 2]));
  }
  EXPECT(diff < 1e-8, "translation changes the result by %g", diff);

  // Distance constraint.
  mm::SmoothingParameters p;
  p.Constraint = mm::SmoothingParameters::Distance;
  p.MaxDistance = 0.2;
  std::vector<double> out3;
  const auto r3 = Smooth(w, out3, p);
  double far = 0;
  for (int64_t q = 0; q < w.NumPoints(); ++q)
  {
    double d2 = 0;
    for (int a = 0; a < 3; ++a)
      d2 += (out3[3 * q + a] - w.Points[3 * q + a]) * (out3[3 * q + a] - w.Points[3 * q + a]);
    far = std::max(far, std::sqrt(d2));
  }
  EXPECT(far <= 0.2 + 1e-12 && r3.ConstrainedVertices > 0, "distance constraint: %g (%lld held)",
    far, (long long)r3.ConstrainedVertices);

  // Without volume restoration the filter alone is close but not exact.
  p = mm::SmoothingParameters();
  p.PreserveVolume = false;
  std::vector<double> out4;
  const auto r4 = Smooth(w, out4, p);
  EXPECT(RelVolumeError(r4) > 1e-6, "plain filter keeps the volume exactly?");
}

void Hemispheres()
{
  // A ball of radius 8 voxels split by the plane z = 10.5 (between layers): labels 1 below, 2
  // above. The junction curve is the circle of radius sqrt(64 - dz^2) in that plane.
  mmtest::Volume v;
  v.Dims[0] = v.Dims[1] = v.Dims[2] = 21;
  v.Labels.assign(21 * 21 * 21, 0);
  const double c[3] = { 11.0, 11.0, 10.5 }, R = 8.0; // padded index space
  for (int k = 0; k < 21; ++k)
    for (int j = 0; j < 21; ++j)
      for (int i = 0; i < 21; ++i)
      {
        const double x = i + 1 - c[0], y = j + 1 - c[1], z = k + 1 - c[2];
        if (x * x + y * y + z * z <= R * R)
          v.At(i, j, k) = z < 0 ? 1 : 2;
      }
  const double s[3] = { 1, 1, 1 }, o[3] = { 0, 0, 0 };
  double g[12];
  MakeGrid(s, 0, o, g);
  const World w = Build(v, g, 2);
  std::vector<std::set<int>> around(w.NumPoints());
  for (int64_t t = 0; t < w.NumTris(); ++t)
    for (int k = 0; k < 3; ++k)
      for (int m = 0; m < 2; ++m)
        around[w.Tris[3 * t + k]].insert(w.Mats[2 * t + m]);
  for (int constraint : { 0, 1, 3 })
  {
    mm::SmoothingParameters sp;
    sp.Constraint = constraint;
    std::vector<double> out;
    const auto r = Smooth(w, out, sp);
    // Junction-curve vertices: those the mesh marks as on three labels.
    double meanRho = 0, meanRho0 = 0;
    double zErr = 0, rhoRms = 0, rhoMax = 0, rhoRms0 = 0, planeErr = 0;
    int64_t curve = 0;
    for (int64_t p = 0; p < w.NumPoints(); ++p)
    {
      const double* q = out.data() + 3 * p;
      const double* q0 = w.Points.data() + 3 * p;
      if (around[p].size() == 3)
      {
        ++curve;
        zErr = std::max(zErr, std::fabs(q[2] - c[2]));
        const double rho = std::hypot(q[0] - c[0], q[1] - c[1]) - R;
        const double rho0 = std::hypot(q0[0] - c[0], q0[1] - c[1]) - R;
        rhoRms += rho * rho;
        meanRho += rho;
        meanRho0 += rho0;
        rhoRms0 += rho0 * rho0;
        rhoMax = std::max(rhoMax, std::fabs(rho));
      }
      else if (!around[p].count(-1)) // on the flat interface between 1 and 2
      {
        planeErr = std::max(planeErr, std::fabs(q[2] - c[2]));
      }
    }
    rhoRms = std::sqrt(rhoRms / curve);
    meanRho /= curve;
    meanRho0 /= curve;
    // Roughness: spread of the radius about its mean (the mean itself is the input's: mass-point
    // junction vertices sit inside the disc, and smoothing restores volume, not radius).
    double spread = 0, spread0 = 0;
    for (int64_t p = 0; p < w.NumPoints(); ++p)
    {
      if (around[p].size() == 3)
      {
        const double* q = out.data() + 3 * p;
        const double* q0 = w.Points.data() + 3 * p;
        const double rho = std::hypot(q[0] - c[0], q[1] - c[1]) - R;
        const double rho0 = std::hypot(q0[0] - c[0], q0[1] - c[1]) - R;
        spread = std::max(spread, std::fabs(rho - meanRho));
        spread0 = std::max(spread0, std::fabs(rho0 - meanRho0));
      }
    }
    std::printf("junction circle: mean radius error %.3f -> %.3f, spread %.3f -> %.3f\n", meanRho0,
      meanRho, spread0, spread);
    std::printf("constraint %d: ", constraint);
    EXPECT(spread < 0.75 * spread0 && std::fabs(meanRho - meanRho0) < 0.1, "circle spread %g -> %g",
      spread0, spread);
    rhoRms0 = std::sqrt(rhoRms0 / curve);
    std::printf("hemispheres: %lld curve vertices (core: %lld), circle rms %.3f -> %.3f, max %.3f, "
                "off-plane curve %.2e, interface %.2e, volume error %.2e\n",
      (long long)curve, (long long)r.CurveVertices, rhoRms0, rhoRms, rhoMax, zErr, planeErr,
      RelVolumeError(r));
    EXPECT(curve > 40 && r.CurveVertices == curve, "curve vertices %lld vs %lld", (long long)curve,
      (long long)r.CurveVertices);
    EXPECT(zErr < 0.02 && planeErr < 0.02, "junction curve / interface left the plane: %g %g", zErr,
      planeErr);
    EXPECT(RelVolumeError(r) < 1e-9, "volumes %g", RelVolumeError(r));
    EXPECT(r.FlippedTriangles == 0, "flipped %lld", (long long)r.FlippedTriangles);
  }

  // Curves off: every curve vertex stays exactly where it was.
  mm::SmoothingParameters p;
  p.SmoothJunctionCurves = false;
  std::vector<double> fixedOut;
  const auto rf = Smooth(w, fixedOut, p);
  int64_t movedCurve = 0;
  for (int64_t q = 0; q < w.NumPoints(); ++q)
  {
    if (around[q].size() == 3)
      for (int a = 0; a < 3; ++a)
        movedCurve += fixedOut[3 * q + a] != w.Points[3 * q + a];
  }
  EXPECT(
    movedCurve == 0 && rf.CurveVertices == 0, "fixed curves moved: %lld", (long long)movedCurve);
}

void Random()
{
  std::mt19937 rng(20261213);
  int64_t fixedChecked = 0;
  for (int trial = 0; trial < 30; ++trial)
  {
    mmtest::Volume v;
    v.Dims[0] = 6 + trial % 5;
    v.Dims[1] = 7;
    v.Dims[2] = 5 + trial % 3;
    v.Labels.resize(size_t(v.Dims[0]) * v.Dims[1] * v.Dims[2]);
    const int labels = 1 + trial % 4;
    // Blobs: random labels smoothed by majority, so there are curves, points and thin parts.
    std::uniform_int_distribution<int> pick(0, labels);
    for (auto& l : v.Labels)
      l = pick(rng);
    const double s[3] = { 0.8 + 0.1 * (trial % 3), 1.1, 0.7 }, o[3] = { -5.0 * trial, 3.0, 0.5 };
    double g[12];
    MakeGrid(s, 0.1 * trial, o, g);
    const World w = Build(v, g, labels);
    std::vector<double> out;
    const auto r = Smooth(w, out);
    EXPECT(RelVolumeError(r) < 1e-8, "trial %d: volume error %g", trial, RelVolumeError(r));
    EXPECT(OutsideVoxelBall(w, out, 1 + 1e-9) == 0, "trial %d: farther than a voxel", trial);
    for (double x : out)
      EXPECT(std::isfinite(x), "trial %d: non-finite output", trial);
    mm::SmoothingParameters dual;
    dual.Constraint = mm::SmoothingParameters::DualCell;
    std::vector<double> inCell;
    const auto rd = Smooth(w, inCell, dual);
    EXPECT(
      RelVolumeError(rd) < 1e-8, "trial %d: Dual Cell volume error %g", trial, RelVolumeError(rd));
    EXPECT(OutsideDualCell(w, inCell, 1e-9) == 0, "trial %d: outside dual cell", trial);
    // With junction curves off, the junction points (4+ labels) do not move.
    mm::SmoothingParameters still;
    still.SmoothJunctionCurves = false;
    std::vector<double> fixedOut;
    Smooth(w, fixedOut, still);
    std::vector<std::set<int>> around(w.NumPoints());
    for (int64_t t = 0; t < w.NumTris(); ++t)
      for (int k = 0; k < 3; ++k)
        for (int m = 0; m < 2; ++m)
          around[w.Tris[3 * t + k]].insert(w.Mats[2 * t + m]);
    for (int64_t p = 0; p < w.NumPoints(); ++p)
    {
      if (around[p].size() >= 4)
      {
        ++fixedChecked;
        for (int a = 0; a < 3; ++a)
          EXPECT(fixedOut[3 * p + a] == w.Points[3 * p + a], "trial %d: junction point %lld moved",
            trial, (long long)p);
      }
    }
    EXPECT(r.InterfaceVertices + r.CurveVertices + r.FixedVertices == w.NumPoints(),
      "trial %d: classes", trial);
    if (trial == 7)
    {
      // Same result with every thread count.
      vtkSMPTools::SetBackend("STDThread");
      vtkSMPTools::Initialize(2);
      std::vector<double> threaded;
      Smooth(w, threaded);
      vtkSMPTools::SetBackend("Sequential");
      EXPECT(threaded == out, "thread count changes the result");
    }
  }
  EXPECT(fixedChecked > 20, "only %lld junction points checked", (long long)fixedChecked);
}

void BadInput()
{
  const double pts[9] = { 0, 0, 0, 1, 0, 0, 0, 1, 0 };
  const int64_t tri[3] = { 0, 1, 2 };
  const int32_t same[2] = { 0, 0 }, ok[2] = { 0, -1 };
  const int64_t badTri[3] = { 0, 1, 7 };
  double out[9];
  mm::SmoothingParameters p;
  p.Constraint = mm::SmoothingParameters::NoConstraint;
  auto run = [&](const double* x, const int64_t* t, const int32_t* m, mm::SmoothingParameters q)
  { return mm::SmoothMaterialSurface(3, x, 1, t, m, 1, q, out, nullptr); };
  EXPECT(run(pts, tri, ok, p).empty(), "a single open triangle is accepted (all fixed)");
  EXPECT(out[3] == 1 && out[7] == 1, "open-boundary vertices stay");
  EXPECT(!run(pts, tri, same, p).empty(), "same label on both sides");
  EXPECT(!run(pts, badTri, ok, p).empty(), "point id out of range");
  auto q = p;
  q.Iterations = 0;
  EXPECT(run(pts, tri, ok, q).find("iterations") != std::string::npos, "iterations");
  q = p;
  q.PassBand = 2.5;
  EXPECT(run(pts, tri, ok, q).find("pass band") != std::string::npos, "pass band");
  const double nan[9] = { 0, 0, 0, 1, 0, 0, 0, std::nan(""), 0 };
  EXPECT(run(nan, tri, ok, p).find("NaN") != std::string::npos, "NaN");
  q = mm::SmoothingParameters();
  for (double& e : q.IndexToWorld)
    e = 0;
  EXPECT(run(pts, tri, ok, q).find("degenerate") != std::string::npos, "degenerate grid");
  // Abort.
  const std::string aborted =
    mm::SmoothMaterialSurface(3, pts, 1, tri, ok, 1, p, out, nullptr, [](double) { return false; });
  EXPECT(aborted == "aborted", "abort: %s", aborted.c_str());
}
}

int main()
{
  Coefficients();
  Sphere();
  Hemispheres();
  Random();
  BadInput();
  if (mmtest::Failures())
  {
    std::printf("%d failure(s)\n", mmtest::Failures());
    return 1;
  }
  std::printf("all passed\n");
  return 0;
}
