// SPDX-License-Identifier: BSD-3-Clause
#include "mmSimplexDeformation.h"
#include "mmDualGuard.h"

#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace mm
{
double WorldImage::Sample(const double x[3]) const
{
  // Continuous index: D^T (x - origin) / spacing.
  double d[3] = { x[0] - this->Origin[0], x[1] - this->Origin[1], x[2] - this->Origin[2] };
  double c[3];
  for (int a = 0; a < 3; ++a)
  {
    c[a] =
      (this->Direction[a] * d[0] + this->Direction[3 + a] * d[1] + this->Direction[6 + a] * d[2]) /
      this->Spacing[a];
  }
  int i0[3];
  double f[3];
  for (int a = 0; a < 3; ++a)
  {
    if (!(c[a] >= 0) || c[a] > this->Dims[a] - 1)
      return 0.0;
    i0[a] = std::min(static_cast<int>(c[a]), std::max(0, this->Dims[a] - 2));
    f[a] = c[a] - i0[a];
  }
  const int64_t sx = 1, sy = this->Dims[0], sz = int64_t(this->Dims[0]) * this->Dims[1];
  const int64_t base = i0[0] + sy * i0[1] + sz * i0[2];
  double v = 0;
  for (int corner = 0; corner < 8; ++corner)
  {
    const int dx = corner & 1, dy = (corner >> 1) & 1, dz = (corner >> 2) & 1;
    if ((dx && this->Dims[0] == 1) || (dy && this->Dims[1] == 1) || (dz && this->Dims[2] == 1))
      continue;
    const double w = (dx ? f[0] : 1 - f[0]) * (dy ? f[1] : 1 - f[1]) * (dz ? f[2] : 1 - f[2]);
    v += w * this->Values[base + dx * sx + dy * sy + dz * sz];
  }
  return v;
}

namespace
{
// The three neighbours of v in slot s, counter-clockwise seen from outside the label: the
// successors of v in its faces taken in the faces' cyclic order.
void OrderNeighbours(
  const SimplexMesh& mesh, const std::vector<int64_t>& vf, int64_t v, int s, int64_t out[3])
{
  const int64_t m = mesh.Pairs[2 * v + s];
  int64_t pred[3], succ[3];
  for (int j = 0; j < 3; ++j)
  {
    const int64_t f = vf[6 * v + 3 * s + j];
    const int64_t b = mesh.FaceOffsets[f], e = mesh.FaceOffsets[f + 1];
    for (int64_t i = b; i < e; ++i)
    {
      if (mesh.FaceVerts[i] != v)
        continue;
      pred[j] = mesh.FaceVerts[i > b ? i - 1 : e - 1];
      succ[j] = mesh.FaceVerts[i + 1 < e ? i + 1 : b];
      if (mesh.FacePairs[2 * f] != m)
        std::swap(pred[j], succ[j]);
    }
  }
  // Face order: the face after F is the one whose successor is F's predecessor.
  int cur = 0;
  for (int c = 0; c < 3; ++c)
  {
    out[c] = succ[cur];
    int next = 0;
    for (int j = 0; j < 3; ++j)
      if (succ[j] == pred[cur])
        next = j;
    cur = next;
  }
}

// Trilinear samples of an interleaved float field (C components, 1 or 2) at a continuous
// index; 0 outside the grid. Strides are 0 along axes of size 1.
template <int C>
struct FieldSampler
{
  const float* F;
  double Max[3];
  int Last[3];
  int64_t Step[3], Stride[3];
  FieldSampler(const float* f, const int dims[3])
    : F(f)
  {
    const int64_t step[3] = { C, int64_t(C) * dims[0], int64_t(C) * dims[0] * dims[1] };
    for (int a = 0; a < 3; ++a)
    {
      Max[a] = dims[a] - 1;
      Last[a] = std::max(0, dims[a] - 2);
      Step[a] = step[a];
      Stride[a] = dims[a] > 1 ? step[a] : 0;
    }
  }
  /// Whether every point of the segment a..b lies in the cells below Last (no checks needed).
  bool Interior(const double a[3], const double b[3]) const
  {
    for (int d = 0; d < 3; ++d)
    {
      if (!(a[d] >= 0 && b[d] >= 0 && a[d] < Last[d] + 1 && b[d] < Last[d] + 1) || Stride[d] == 0)
        return false;
    }
    return true;
  }
  inline void operator()(const double c[3], double out[2]) const
  {
    out[0] = out[1] = 0.0;
    if (!(c[0] >= 0 && c[1] >= 0 && c[2] >= 0 && c[0] <= Max[0] && c[1] <= Max[1] &&
          c[2] <= Max[2]))
      return;
    const int i = std::min(static_cast<int>(c[0]), Last[0]);
    const int j = std::min(static_cast<int>(c[1]), Last[1]);
    const int k = std::min(static_cast<int>(c[2]), Last[2]);
    this->Corners(c, i, j, k, out);
  }
  /// The sample at c inside a cell known to be in the grid (Interior).
  inline void Unchecked(const double c[3], double out[2]) const
  {
    this->Corners(c, static_cast<int>(c[0]), static_cast<int>(c[1]), static_cast<int>(c[2]), out);
  }
  inline void Corners(const double c[3], int i, int j, int k, double out[2]) const
  {
    // Single precision: the field is stored as floats, and the weights need no more.
    const float fx = static_cast<float>(c[0] - i), fy = static_cast<float>(c[1] - j),
                fz = static_cast<float>(c[2] - k);
    const float* p = F + i * Step[0] + j * Step[1] + k * Step[2];
    const int64_t sx = Stride[0], sy = Stride[1], sz = Stride[2];
    const float w00 = (1 - fy) * (1 - fz), w10 = fy * (1 - fz), w01 = (1 - fy) * fz, w11 = fy * fz;
    for (int m = 0; m < C; ++m)
    {
      const float* q = p + m;
      const float a = q[0] + fx * (q[sx] - q[0]);
      const float b = q[sy] + fx * (q[sy + sx] - q[sy]);
      const float c2 = q[sz] + fx * (q[sz + sx] - q[sz]);
      const float d = q[sz + sy] + fx * (q[sz + sy + sx] - q[sz + sy]);
      out[m] = w00 * a + w10 * b + w01 * c2 + w11 * d;
    }
  }
};

struct Frame
{
  double C[3], N[3], R, Psi;
};

// Centroid, unit normal (counter-clockwise order), circumradius and normalised height.
inline Frame FrameOf(const double* p, const double* a, const double* b, const double* c)
{
  Frame fr;
  for (int d = 0; d < 3; ++d)
    fr.C[d] = (a[d] + b[d] + c[d]) / 3.0;
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double w[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  double n[3] = { u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0] };
  const double twiceArea = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  for (int d = 0; d < 3; ++d)
    fr.N[d] = twiceArea > 0 ? n[d] / twiceArea : 0.0;
  const double la = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  const double lb = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  const double v[3] = { c[0] - b[0], c[1] - b[1], c[2] - b[2] };
  const double lc = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  fr.R = twiceArea > 0 ? la * lb * lc / (2.0 * twiceArea) : 0.0;
  const double h =
    (p[0] - fr.C[0]) * fr.N[0] + (p[1] - fr.C[1]) * fr.N[1] + (p[2] - fr.C[2]) * fr.N[2];
  fr.Psi = fr.R > 0 ? h / fr.R : 0.0;
  return fr;
}

// Barycentric coordinates of the projection of x on the plane of (a, b, c); the centroid's
// (1/3 each) when the triangle is degenerate.
inline void BarycentricOf(
  const double* x, const double* a, const double* b, const double* c, double eps[3])
{
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double w[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double r[3] = { x[0] - a[0], x[1] - a[1], x[2] - a[2] };
  const double uu = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
  const double uw = u[0] * w[0] + u[1] * w[1] + u[2] * w[2];
  const double ww = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
  const double ru = r[0] * u[0] + r[1] * u[1] + r[2] * u[2];
  const double rw = r[0] * w[0] + r[1] * w[1] + r[2] * w[2];
  const double det = uu * ww - uw * uw;
  if (!(det > 1e-12 * uu * ww))
  {
    eps[0] = eps[1] = eps[2] = 1.0 / 3.0;
    return;
  }
  const double e2 = (ru * ww - rw * uw) / det, e3 = (rw * uu - ru * uw) / det;
  eps[0] = 1 - e2 - e3;
  eps[1] = e2;
  eps[2] = e3;
}
// The frame of vertex v in label slot s from positions P; false if v has no such slot.
inline bool FrameAt(
  const std::vector<int64_t>& ordered, const std::vector<double>& P, int64_t v, int s, Frame& fr)
{
  const int64_t* nb = &ordered[6 * v + 3 * s];
  if (nb[0] < 0)
    return false;
  fr = FrameOf(&P[3 * v], &P[3 * nb[0]], &P[3 * nb[1]], &P[3 * nb[2]]);
  return true;
}

// The vertices of a mesh in a uniform grid of cells of side H over their box (CSR lists).
struct VertexGrid
{
  double Lo[3] = { 0, 0, 0 };
  double H = 1;
  int64_t N[3] = { 1, 1, 1 };
  std::vector<int64_t> Offsets, Items;
  int64_t CellOf(double x, int a) const
  {
    return std::min<int64_t>(N[a] - 1, std::max<int64_t>(0, static_cast<int64_t>((x - Lo[a]) / H)));
  }
  int64_t IdOf(const double* x) const
  {
    return CellOf(x[0], 0) + N[0] * (CellOf(x[1], 1) + N[1] * CellOf(x[2], 2));
  }
  void Build(const std::vector<double>& P, int64_t nv, double h)
  {
    double hi[3] = { -1e300, -1e300, -1e300 };
    for (int a = 0; a < 3; ++a)
      Lo[a] = 1e300;
    for (int64_t v = 0; v < nv; ++v)
      for (int a = 0; a < 3; ++a)
      {
        Lo[a] = std::min(Lo[a], P[3 * v + a]);
        hi[a] = std::max(hi[a], P[3 * v + a]);
      }
    H = h;
    for (int a = 0; a < 3; ++a)
      N[a] = nv ? std::max<int64_t>(1, static_cast<int64_t>((hi[a] - Lo[a]) / h) + 1) : 1;
    Offsets.assign(N[0] * N[1] * N[2] + 1, 0);
    Items.resize(nv);
    for (int64_t v = 0; v < nv; ++v)
      ++Offsets[IdOf(&P[3 * v]) + 1];
    for (size_t c = 1; c < Offsets.size(); ++c)
      Offsets[c] += Offsets[c - 1];
    std::vector<int64_t> fill(Offsets.begin(), Offsets.end() - 1);
    for (int64_t v = 0; v < nv; ++v)
      Items[fill[IdOf(&P[3 * v])]++] = v;
  }
  /// Calls f(u) for every vertex u in the cells that meet the box [lo, hi].
  template <typename F>
  void ForBox(const double lo[3], const double hi[3], F&& f) const
  {
    for (int64_t z = CellOf(lo[2], 2); z <= CellOf(hi[2], 2); ++z)
      for (int64_t y = CellOf(lo[1], 1); y <= CellOf(hi[1], 1); ++y)
        for (int64_t x = CellOf(lo[0], 0); x <= CellOf(hi[0], 0); ++x)
        {
          const int64_t id = x + N[0] * (y + N[1] * z);
          for (int64_t k = Offsets[id]; k < Offsets[id + 1]; ++k)
            f(Items[k]);
        }
  }
};

// How far the region `region` extends from x along the unit direction d, up to `reach`: the
// nearest vertex within `radius` of the ray that has a slot of that label whose outward normal
// points along d (where the ray leaves the region).
double ExtentAlong(const VertexGrid& grid, const std::vector<double>& P,
  const std::vector<double>& normals, const std::vector<unsigned char>& has, const int64_t* pairs,
  int64_t v, const double d[3], int64_t region, double reach, double radius)
{
  const double* x = &P[3 * v];
  double lo[3], hi[3];
  for (int a = 0; a < 3; ++a)
  {
    lo[a] = std::min(x[a], x[a] + reach * d[a]) - radius;
    hi[a] = std::max(x[a], x[a] + reach * d[a]) + radius;
  }
  double best = reach;
  grid.ForBox(lo, hi,
    [&](int64_t u)
    {
      const double w[3] = { P[3 * u] - x[0], P[3 * u + 1] - x[1], P[3 * u + 2] - x[2] };
      const double t = w[0] * d[0] + w[1] * d[1] + w[2] * d[2];
      if (u == v || t <= 0 || t >= best ||
        w[0] * w[0] + w[1] * w[1] + w[2] * w[2] - t * t > radius * radius)
        return;
      for (int su = 0; su < 2; ++su)
      {
        const double* m = &normals[6 * u + 3 * su];
        if (has[2 * u + su] && pairs[2 * u + su] == region &&
          m[0] * d[0] + m[1] * d[1] + m[2] * d[2] > 0)
          best = t;
      }
    });
  return best;
}

// Per (vertex, slot): how far the region on each side extends along the normal, up to `reach`
// (world units): inward its own label's, outward the other label's (ExtentAlong).
// With `background`, a slot with no faces of its own (the background's) takes the other slot's
// normal reversed, so that where a ray leaves the background is found too (a thin gap between
// two structures ends where the next one begins).
void RegionExtents(const std::vector<int64_t>& ordered, const std::vector<double>& P,
  const int64_t* pairs, int64_t nv, double reach, double radius, std::vector<double>& inward,
  std::vector<double>& outward, bool background)
{
  std::vector<double> normals(6 * nv, 0.0);
  std::vector<unsigned char> has(2 * nv, 0), known(2 * nv, 0);
  for (int64_t v = 0; v < nv; ++v)
    for (int s = 0; s < 2; ++s)
    {
      Frame fr;
      if (!FrameAt(ordered, P, v, s, fr))
        continue;
      has[2 * v + s] = known[2 * v + s] = 1;
      for (int a = 0; a < 3; ++a)
        normals[6 * v + 3 * s + a] = fr.N[a];
    }
  for (int64_t v = 0; v < nv && background; ++v)
    for (int s = 0; s < 2; ++s)
      if (!has[2 * v + s] && has[2 * v + 1 - s])
      {
        known[2 * v + s] = 1;
        for (int a = 0; a < 3; ++a)
          normals[6 * v + 3 * s + a] = -normals[6 * v + 3 * (1 - s) + a];
      }
  inward.assign(2 * nv, reach);
  outward.assign(2 * nv, reach);
  VertexGrid grid;
  grid.Build(P, nv, 0.5 * reach);
  vtkSMPTools::For(0, nv, 1024,
    [&](int64_t b, int64_t e)
    {
      for (int64_t v = b; v < e; ++v)
        for (int s = 0; s < 2; ++s)
        {
          if (!has[2 * v + s])
            continue;
          const double* n = &normals[6 * v + 3 * s];
          const double in[3] = { -n[0], -n[1], -n[2] };
          inward[2 * v + s] =
            ExtentAlong(grid, P, normals, known, pairs, v, in, pairs[2 * v + s], reach, radius);
          outward[2 * v + s] =
            ExtentAlong(grid, P, normals, known, pairs, v, n, pairs[2 * v + 1 - s], reach, radius);
        }
    });
}

// Depth of a level window that starts t from the vertex, away from its region's far side (t < 0:
// toward it): RegionDepth, or as deep as keeps the window within half of a region that ends
// within the reach (within the reach otherwise).
inline double WindowDepth(double depth, double extent, double reach, double t)
{
  return std::min(depth, (extent < reach ? 0.5 * extent : extent) + t);
}

constexpr int LevelSamples = 5; ///< samples per level window
}

// Grain of the light per-step passes (frames, reference heights; ~30 ns per vertex). VTK 9.2's
// STDThread backend builds a new thread pool for every parallel For, about 110 us on a 2-core
// machine, so these passes run in one chunk unless the mesh is large.
constexpr int64_t LightGrain = 16384;
// No vertex moves farther than this fraction of its mean distance to its neighbours in one
// iteration (the image force's share is bounded by StepLimit, more tightly).
constexpr double MaxStep = 0.8;

struct SimplexDeformer::Buffers
{
  std::vector<Frame> Frames;
  std::vector<double> PsiRef, Cur, Next, Fint, Fext, Shared, Intern, External, Smooth, Reach;
};

SimplexDeformer::~SimplexDeformer() = default;

namespace
{
// The parameters with their distances in world units: those given in voxels times the edge
// image's mean spacing, the clearance times its smallest spacing, SearchDistance 0 as two mean
// spacings. Without an image a voxel is one world unit.
DeformationParameters InWorldUnits(const DeformationParameters& given, const WorldImage* edges)
{
  const double unit[3] = { 1, 1, 1 };
  const double* s = edges ? edges->Spacing : unit;
  const double mean = (s[0] + s[1] + s[2]) / 3.0;
  const double smallest = std::min(s[0], std::min(s[1], s[2]));
  DeformationParameters p = given;
  p.SearchDistance = given.SearchDistance > 0 ? given.SearchDistance : 2.0 * mean;
  p.EdgePrior = given.EdgePrior * mean;
  p.DeadBand = given.DeadBand * mean;
  p.RegionDepth = given.RegionDepth * mean;
  p.ConfirmBand = given.ConfirmBand * mean;
  p.RegionSlide = given.RegionSlide * mean;
  p.RegionMoved = given.RegionMoved * mean;
  p.Clearance = given.Clearance * smallest;
  return p;
}
}

// The set-up, in order: SetUpGuard, OrderAllNeighbours, MeasureTypicalEdge, RememberShape
// (shape memory), SampleField (with an image), MeasureNoise (EdgeContrast), MeasurePolarity,
// and for the region force the levels (MeasureLevels).
SimplexDeformer::SimplexDeformer(const SimplexMesh& mesh, const WorldImage* edges,
  const DeformationParameters& given, const WorldImage* intensity)
  : Mesh(mesh)
  , Edges(edges)
  , Intensity(given.EdgePolarity || given.ImageForce == ImageForce::Region ? intensity : nullptr)
  , Params(InWorldUnits(given, edges))
  , Work(new Buffers)
  , P(mesh.Points)
  , Prev(mesh.Points)
{
  const DeformationParameters& p = this->Params;
  this->SetUpGuard();
  this->OrderAllNeighbours();
  this->MeasureTypicalEdge();
  this->RememberShape();
  this->SampleField();
  this->MeasureNoise();
  this->MeasurePolarity();
  if (p.ImageForce == ImageForce::Region && this->FieldComponents == 2)
  {
    this->MeasureLevels();
    this->LevelHistory[0] = { this->Threshold, this->RegionWeight, this->Contrast,
      this->RegionSign };
  }
}

// The collision and quality guard of the triangle dual (when on).
void SimplexDeformer::SetUpGuard()
{
  const DeformationParameters& p = this->Params;
  const SimplexMesh& mesh = this->Mesh;
  const int64_t nv = mesh.NumberOfVertices();
  if (p.CollisionGuard && nv > 0)
  {
    GuardParameters gp;
    gp.MinRadiusRatio = p.MinRadiusRatio;
    gp.Clearance = p.Clearance;
    this->Guarding.reset(new DualGuard(mesh, gp));
    if (!this->Guarding->Error().empty())
      this->Guarding.reset();
  }
}

// Each (vertex, label)'s three neighbours, counter-clockwise seen from outside.
void SimplexDeformer::OrderAllNeighbours()
{
  const SimplexMesh& mesh = this->Mesh;
  const int64_t nv = mesh.NumberOfVertices();
  this->Ordered.assign(6 * nv, -1);
  const std::vector<int64_t> vf = VertexFaceTable(mesh);
  vtkSMPTools::For(0, nv, 2048,
    [&](int64_t b, int64_t e)
    {
      for (int64_t v = b; v < e; ++v)
        for (int s = 0; s < 2; ++s)
          if (vf[6 * v + 3 * s] >= 0)
            OrderNeighbours(mesh, vf, v, s, &this->Ordered[6 * v + 3 * s]);
    });
}

// The typical edge length: the mean initial distance of a vertex to its neighbours.
void SimplexDeformer::MeasureTypicalEdge()
{
  const SimplexMesh& mesh = this->Mesh;
  const int64_t nv = mesh.NumberOfVertices();
  {
    double sum = 0;
    int64_t count = 0;
    for (int64_t v = 0; v < nv; ++v)
      for (int s = 0; s < 2; ++s)
        for (int k = 0; k < 3 && this->Ordered[6 * v + 3 * s] >= 0; ++k)
        {
          const double* a = &mesh.Points[3 * v];
          const double* b = &mesh.Points[3 * this->Ordered[6 * v + 3 * s + k]];
          sum += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
            (a[2] - b[2]) * (a[2] - b[2]));
          ++count;
        }
    this->TypicalEdge = count ? sum / double(count) : 0.0;
  }
}

// Shape memory: the initial metric parameters (barycentric coordinates of the vertex's
// projection on its neighbours' plane) and normalised height.
void SimplexDeformer::RememberShape()
{
  const DeformationParameters& p = this->Params;
  const SimplexMesh& mesh = this->Mesh;
  const int64_t nv = mesh.NumberOfVertices();
  if (p.ShapeMemory)
  {
    this->Memory.assign(8 * nv, 0.0);
    vtkSMPTools::For(0, nv, 2048,
      [&](int64_t b, int64_t e)
      {
        for (int64_t v = b; v < e; ++v)
          for (int s = 0; s < 2; ++s)
          {
            const int64_t* nb = &this->Ordered[6 * v + 3 * s];
            if (nb[0] < 0)
              continue;
            const double* x = &this->P[3 * v];
            const double* a = &this->P[3 * nb[0]];
            const double* b2 = &this->P[3 * nb[1]];
            const double* c = &this->P[3 * nb[2]];
            const Frame fr = FrameOf(x, a, b2, c);
            double* mem = &this->Memory[8 * v + 4 * s];
            BarycentricOf(x, a, b2, c, mem);
            mem[3] = fr.Psi;
          }
      });
  }
}

// The sampled field: the edge map, interleaved with the intensity when the test is on (the
// two must share their grid); the coarse search stride; world to index.
void SimplexDeformer::SampleField()
{
  const DeformationParameters& p = this->Params;
  const WorldImage* edges = this->Edges;
  if (edges)
  {
    bool same = this->Intensity != nullptr;
    for (int a = 0; same && a < 3; ++a)
    {
      same = this->Intensity->Dims[a] == edges->Dims[a] &&
        this->Intensity->Origin[a] == edges->Origin[a] &&
        this->Intensity->Spacing[a] == edges->Spacing[a];
    }
    for (int a = 0; same && a < 9; ++a)
      same = this->Intensity->Direction[a] == edges->Direction[a];
    if (!same)
      this->Intensity = nullptr;
    this->FieldComponents = this->Intensity ? 2 : 1;
    const int64_t n = int64_t(edges->Dims[0]) * edges->Dims[1] * edges->Dims[2];
    this->Field.resize(n * this->FieldComponents);
    const int comps = this->FieldComponents;
    vtkSMPTools::For(0, n, 65536,
      [&](int64_t b, int64_t e)
      {
        for (int64_t i = b; i < e; ++i)
        {
          this->Field[comps * i] = static_cast<float>(edges->Values[i]);
          if (comps == 2)
            this->Field[comps * i + 1] = static_cast<float>(this->Intensity->Values[i]);
        }
      });
    // Coarse search stride: at most 0.4 of the smallest voxel size.
    if (p.SearchSamples > 0 && p.SearchDistance > 0)
    {
      const double h = p.SearchDistance / p.SearchSamples;
      const double voxel =
        std::min(edges->Spacing[0], std::min(edges->Spacing[1], edges->Spacing[2]));
      this->Stride = std::max(1, std::min(p.SearchSamples, static_cast<int>(0.4 * voxel / h)));
    }
    // Index of world x: D^T (x - origin) / spacing.
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        this->ToIndex[3 * a + b] = edges->Direction[3 * b + a] / edges->Spacing[a];
  }
}

// The typical edge level near the surfaces (for EdgeContrast): the median of the edge map
// along the search lines (every 7th vertex, every other sample).
void SimplexDeformer::MeasureNoise()
{
  const DeformationParameters& p = this->Params;
  const SimplexMesh& mesh = this->Mesh;
  const int64_t nv = mesh.NumberOfVertices();
  const WorldImage* edges = this->Edges;
  if (edges && p.EdgeContrast > 0 && p.SearchSamples > 0 && p.SearchDistance > 0)
  {
    std::vector<double> samples;
    for (int64_t v = 0; v < nv; v += 7)
    {
      const int64_t* nb = &this->Ordered[6 * v + (this->Ordered[6 * v] < 0 ? 3 : 0)];
      if (nb[0] < 0)
        continue;
      const Frame fr =
        FrameOf(&this->P[3 * v], &this->P[3 * nb[0]], &this->P[3 * nb[1]], &this->P[3 * nb[2]]);
      for (int k = -p.SearchSamples; k <= p.SearchSamples; k += 2)
      {
        const double d = p.SearchDistance * k / p.SearchSamples;
        const double x[3] = { this->P[3 * v] + d * fr.N[0], this->P[3 * v + 1] + d * fr.N[1],
          this->P[3 * v + 2] + d * fr.N[2] };
        samples.push_back(edges->Sample(x));
      }
    }
    if (!samples.empty())
    {
      std::nth_element(samples.begin(), samples.begin() + samples.size() / 2, samples.end());
      this->Noise = samples[samples.size() / 2];
    }
  }
}

// Polarity per material: the sign of (inside - outside) intensity across the initial
// surface, summed over the material's vertices and the search window.
void SimplexDeformer::MeasurePolarity()
{
  const DeformationParameters& p = this->Params;
  const SimplexMesh& mesh = this->Mesh;
  const int64_t nv = mesh.NumberOfVertices();
  this->Polarity.assign(2 * nv, 0);
  if (this->Intensity && p.SearchSamples > 0 && p.SearchDistance > 0)
  {
    std::map<int64_t, double> contrast;
    for (int64_t v = 0; v < nv; ++v)
      for (int s = 0; s < 2; ++s)
      {
        Frame fr;
        if (!FrameAt(this->Ordered, this->P, v, s, fr))
          continue;
        double sum = 0;
        for (int k = 1; k <= 4; ++k)
        {
          const double d = 0.25 * k * p.SearchDistance;
          const double in[3] = { this->P[3 * v] - d * fr.N[0], this->P[3 * v + 1] - d * fr.N[1],
            this->P[3 * v + 2] - d * fr.N[2] };
          const double out[3] = { this->P[3 * v] + d * fr.N[0], this->P[3 * v + 1] + d * fr.N[1],
            this->P[3 * v + 2] + d * fr.N[2] };
          sum += this->Intensity->Sample(in) - this->Intensity->Sample(out);
        }
        contrast[mesh.Pairs[2 * v + s]] += sum;
      }

    for (int64_t v = 0; v < nv; ++v)
      for (int s = 0; s < 2; ++s)
      {
        if (this->Ordered[6 * v + 3 * s] < 0)
          continue;
        const double c = contrast[mesh.Pairs[2 * v + s]];
        this->Polarity[2 * v + s] = c > 0 ? 1 : (c < 0 ? -1 : 0);
      }
  }
}

void SimplexDeformer::UpdateLevels()
{
  // Measure every vertex where it is now; a vertex keeps its old levels if it has not left its
  // start (where the start confirmed the surface, it still does) or if the new window shows
  // less contrast (it straddles the edge the old one saw whole).
  Levels old{ this->Threshold, this->RegionWeight, this->Contrast, this->RegionSign };
  this->MeasureLevels();
  const int64_t nv = this->Mesh.NumberOfVertices();
  const double moved2 = this->Params.RegionMoved * this->Params.RegionMoved;
  for (int64_t v = 0; v < nv; ++v)
  {
    const double* p = &this->P[3 * v];
    const double* p0 = &this->Mesh.Points[3 * v];
    const double d2 = (p[0] - p0[0]) * (p[0] - p0[0]) + (p[1] - p0[1]) * (p[1] - p0[1]) +
      (p[2] - p0[2]) * (p[2] - p0[2]);
    for (int s = 0; s < 2; ++s)
    {
      const int64_t i = 2 * v + s;
      if (d2 > moved2 && this->Contrast[i] > old.Contrast[i])
        continue;
      this->Threshold[i] = old.Threshold[i];
      this->RegionWeight[i] = old.Weight[i];
      this->Contrast[i] = old.Contrast[i];
      this->RegionSign[i] = old.Sign[i];
    }
  }
  this->LevelHistory[this->Done] = { this->Threshold, this->RegionWeight, this->Contrast,
    this->RegionSign };
}

namespace
{
/// Per label the noise: the robust spread (1.4826 x median absolute deviation) of the inside
/// samples, at least 1e-4 of the typical level (a noise-free image: contrasts below rounding
/// do not count). The samples are reordered.
std::map<int64_t, double> LabelNoise(std::map<int64_t, std::vector<double>>& inside)
{
  std::map<int64_t, double> noise;
  for (auto& kv : inside)
  {
    std::vector<double>& x = kv.second;
    std::nth_element(x.begin(), x.begin() + x.size() / 2, x.end());
    const double med = x[x.size() / 2];
    for (double& y : x)
      y = std::fabs(y - med);
    std::nth_element(x.begin(), x.begin() + x.size() / 2, x.end());
    noise[kv.first] = std::max({ 1.4826 * x[x.size() / 2], 1e-4 * std::fabs(med), 1e-12 });
  }
  return noise;
}
}

void SimplexDeformer::MeasureLevels()
{
  // Per (vertex, slot) at the initial positions: the median intensity over D / 2 .. D inside
  // and outside along the normal (D: RegionDepth, or half the region's extent if nearer),
  // replaced by the slid windows' where those see clearly more contrast (RegionSlide), then
  // neighbourhood means; per label the noise.
  const int64_t nv = this->Mesh.NumberOfVertices();
  const auto& p = this->Params;
  const double voxel =
    std::min(this->Edges->Spacing[0], std::min(this->Edges->Spacing[1], this->Edges->Spacing[2]));
  this->RegionSteps = std::max(1, static_cast<int>(std::ceil(4.0 * p.SearchDistance / voxel)));
  InitialLevels levels = this->SampleInitialLevels();
  std::map<int64_t, double> noise = LabelNoise(levels.Inside);
  // Slid windows replace the vertex's own where those already see part of an edge (a contrast
  // above the noise: not across a border with none, whose slid windows would find another
  // edge) and the slid ones see more by twice the noise.
  std::vector<double>&in = levels.In, &out = levels.Out;
  const std::vector<double>& slid = levels.Slid;
  for (int64_t i = 0; p.RegionSlide > 0 && i < 2 * nv; ++i)
    if (levels.Has[i] && std::fabs(in[i] - out[i]) > noise[this->Mesh.Pairs[i]] &&
      slid[3 * i + 2] > std::fabs(in[i] - out[i]) + 2 * noise[this->Mesh.Pairs[i]])
    {
      in[i] = slid[3 * i];
      out[i] = slid[3 * i + 1];
    }
  std::vector<double> tmp(2 * nv, 0.0);
  for (int pass = 0; pass < p.RegionSmoothing; ++pass)
  {
    this->RingMean(in, tmp, 0, nv);
    in.swap(tmp);
    this->RingMean(out, tmp, 0, nv);
    out.swap(tmp);
  }
  this->SetLevels(levels, noise);
}

SimplexDeformer::InitialLevels SimplexDeformer::SampleInitialLevels() const
{
  const int64_t nv = this->Mesh.NumberOfVertices();
  const auto& p = this->Params;
  const double voxel =
    std::min(this->Edges->Spacing[0], std::min(this->Edges->Spacing[1], this->Edges->Spacing[2]));
  constexpr int W = LevelSamples;
  InitialLevels levels;
  levels.In.assign(2 * nv, 0.0);
  levels.Out.assign(2 * nv, 0.0);
  levels.Has.assign(2 * nv, 0);
  // How far each side's region extends along the normal (up to 2 RegionDepth): a window
  // ends half way through it, so that a thin structure's level is its own. The slid windows
  // also stop half way through a background gap.
  const double reach = 2 * p.RegionDepth;
  const bool slide = p.RegionSlide > 0;
  levels.Slid.assign(slide ? 6 * nv : 0, -1.0);
  std::vector<double> inward, outward, inwardAll, outwardAll;
  std::vector<double> scratch;
  RegionExtents(this->Ordered, this->P, this->Mesh.Pairs.data(), nv, reach, 0.75 * voxel, inward,
    outward, false);
  if (slide)
    RegionExtents(this->Ordered, this->P, this->Mesh.Pairs.data(), nv, reach, 0.75 * voxel,
      inwardAll, outwardAll, true);
  for (int64_t v = 0; v < nv; ++v)
    for (int s = 0; s < 2; ++s)
    {
      const int64_t i = 2 * v + s;
      Frame fr;
      if (!FrameAt(this->Ordered, this->P, v, s, fr))
        continue;
      double a[W], b[W];
      const double own =
        this->WindowLevels(v, fr.N, 0, WindowDepth(p.RegionDepth, inward[i], reach, 0),
          WindowDepth(p.RegionDepth, outward[i], reach, 0), a, b);
      levels.In[i] = a[W / 2];
      levels.Out[i] = b[W / 2];
      levels.Has[i] = 1;
      auto& inside = levels.Inside[this->Mesh.Pairs[i]];
      inside.insert(inside.end(), a, a + W);
      if (slide)
        this->SlideLevels(v, fr.N, inwardAll[i], outwardAll[i], own, scratch, &levels.Slid[3 * i]);
    }
  return levels;
}

void SimplexDeformer::SetLevels(const InitialLevels& levels, const std::map<int64_t, double>& noise)
{
  const int64_t nv = this->Mesh.NumberOfVertices();
  const double k = this->Params.RegionContrast;
  this->Threshold.assign(2 * nv, 0.0);
  this->RegionWeight.assign(2 * nv, 0.0);
  this->Contrast.assign(2 * nv, 0.0);
  this->RegionSign.assign(2 * nv, 0);
  for (int64_t i = 0; i < 2 * nv; ++i)
  {
    if (!levels.Has[i])
      continue;
    const double in = levels.In[i], out = levels.Out[i];
    const double c = in - out;
    const double n = noise.at(this->Mesh.Pairs[i]);
    this->Threshold[i] = 0.5 * (in + out);
    this->Contrast[i] = std::fabs(c);
    this->RegionSign[i] = c > 0 ? 1 : (c < 0 ? -1 : 0);
    this->RegionWeight[i] = k > 0 ? std::max(0.0, std::min(1.0, (std::fabs(c) / n - k) / k))
                                  : (std::fabs(c) > n ? 1.0 : 0.0);
  }
}

double SimplexDeformer::WindowLevels(
  int64_t v, const double n[3], double t, double da, double db, double* a, double* b) const
{
  constexpr int W = LevelSamples;
  if (t != 0 && (da <= 0 || db <= 0))
    return -1.0;
  const FieldSampler<2> sample(this->Field.data(), this->Edges->Dims);
  for (int k = 0; k < W; ++k)
  {
    const double f = 0.5 + 0.5 * k / (W - 1);
    double xa[3], xb[3], ca[3], cb[3], va[2], vb[2];
    for (int c = 0; c < 3; ++c)
    {
      xa[c] = this->P[3 * v + c] + (t - f * da) * n[c];
      xb[c] = this->P[3 * v + c] + (t + f * db) * n[c];
    }
    this->IndexOf(xa, ca);
    this->IndexOf(xb, cb);
    sample(ca, va);
    sample(cb, vb);
    a[k] = va[1];
    b[k] = vb[1];
  }
  std::nth_element(a, a + W / 2, a + W);
  std::nth_element(b, b + W / 2, b + W);
  return std::fabs(a[W / 2] - b[W / 2]);
}

void SimplexDeformer::SlideLevels(int64_t v, const double n[3], double inward, double outward,
  double own, std::vector<double>& contrast, double levels[3]) const
{
  // Shifts in quarter voxels up to RegionSlide each way; the one nearest to 0 whose contrast
  // is within 90 % of the most (the windows of any shift in that plateau see the edge whole).
  constexpr int W = LevelSamples;
  const auto& p = this->Params;
  const double q = 0.25 *
    std::min(this->Edges->Spacing[0], std::min(this->Edges->Spacing[1], this->Edges->Spacing[2]));
  const double reach = 2 * p.RegionDepth;
  const int steps = static_cast<int>(std::floor(p.RegionSlide / q));
  double a[W], b[W];
  auto at = [&](double t)
  {
    return this->WindowLevels(v, n, t, WindowDepth(p.RegionDepth, inward, reach, t),
      WindowDepth(p.RegionDepth, outward, reach, -t), a, b);
  };
  contrast.resize(2 * steps + 1);
  double best = own;
  for (int k = -steps; k <= steps; ++k)
    best = std::max(best, contrast[steps + k] = k ? at(q * k) : own);
  int shift = 0;
  for (int r = 0; r <= steps; ++r)
    if (contrast[steps + r] >= 0.9 * best || contrast[steps - r] >= 0.9 * best)
    {
      shift = contrast[steps + r] >= 0.9 * best ? r : -r;
      break;
    }
  if (shift == 0)
  {
    levels[2] = -1; // the vertex's own windows
    return;
  }
  levels[2] = at(q * shift);
  levels[0] = a[W / 2];
  levels[1] = b[W / 2];
}

double SimplexDeformer::RegionOffset(
  int64_t v, int s, const double x[3], const double n[3], double& w) const
{
  // March from x along +-n in RegionSteps steps (at most 0.25 voxel each) to where the
  // intensity crosses the threshold (linear between the samples); none within SearchDistance:
  // the whole distance.
  const int64_t i = 2 * v + s;
  w = this->RegionWeight[i];
  if (w <= 0 || this->RegionSign[i] == 0)
    return 0.0;
  const FieldSampler<2> sample(this->Field.data(), this->Edges->Dims);
  const int steps = this->RegionSteps;
  const double h = this->Params.SearchDistance / steps;
  double c0[3], dc[3];
  this->IndexLine(x, n, h, c0, dc);
  const double T = this->Threshold[i];
  const int sign = this->RegionSign[i];
  auto g = [&](int k)
  {
    const double c[3] = { c0[0] + k * dc[0], c0[1] + k * dc[1], c0[2] + k * dc[2] };
    double val[2];
    sample(c, val);
    return sign * (val[1] - T);
  };
  const double g0 = g(0);
  const int dir = g0 >= 0 ? 1 : -1; // inside-like: the transition is outward
  double prev = g0;
  for (int k = 1; k <= steps; ++k)
  {
    const double gk = g(dir * k);
    if ((dir > 0 && gk < 0) || (dir < 0 && gk >= 0))
    {
      const double f = prev != gk ? prev / (prev - gk) : 0.5;
      return dir * h * (k - 1 + f);
    }
    prev = gk;
  }
  return dir * h * steps;
}

void SimplexDeformer::IndexOf(const double x[3], double c[3]) const
{
  const double* O = this->Edges->Origin;
  const double rel[3] = { x[0] - O[0], x[1] - O[1], x[2] - O[2] };
  for (int a = 0; a < 3; ++a)
  {
    const double* M = this->ToIndex + 3 * a;
    c[a] = M[0] * rel[0] + M[1] * rel[1] + M[2] * rel[2];
  }
}

void SimplexDeformer::IndexLine(
  const double x[3], const double n[3], double h, double c0[3], double dc[3]) const
{
  this->IndexOf(x, c0);
  for (int a = 0; a < 3; ++a)
  {
    const double* M = this->ToIndex + 3 * a;
    dc[a] = h * (M[0] * n[0] + M[1] * n[1] + M[2] * n[2]);
  }
}

void SimplexDeformer::SetState(
  const std::vector<double>& current, const std::vector<double>& previous, int iteration)
{
  this->P = current;
  this->Prev = previous;
  this->Done = iteration;
  // The levels in force at that iteration: the last set measured at or before it (the state
  // given was reached before, so that set is kept).
  auto it = this->LevelHistory.upper_bound(iteration);
  if (it != this->LevelHistory.begin())
  {
    --it;
    this->Threshold = it->second.Threshold;
    this->RegionWeight = it->second.Weight;
    this->Contrast = it->second.Contrast;
    this->RegionSign = it->second.Sign;
    this->LevelHistory.erase(std::next(it), this->LevelHistory.end());
  }
}

void SimplexDeformer::Normal(int64_t v, int s, double n[3]) const
{
  const int64_t* nb = &this->Ordered[6 * v + 3 * s];
  const Frame fr =
    FrameOf(&this->P[3 * v], &this->P[3 * nb[0]], &this->P[3 * nb[1]], &this->P[3 * nb[2]]);
  std::copy(fr.N, fr.N + 3, n);
}

void SimplexDeformer::RingMean(
  const std::vector<double>& in, std::vector<double>& out, int64_t first, int64_t last) const
{
  // Per (vertex, label slot): the mean of its own value and its three neighbours' in the same
  // label.
  vtkSMPTools::For(first, last, LightGrain,
    [&](int64_t b, int64_t e)
    {
      for (int64_t v = b; v < e; ++v)
        for (int s = 0; s < 2; ++s)
        {
          const int64_t* nb = &this->Ordered[6 * v + 3 * s];
          if (nb[0] < 0)
            continue;
          const int64_t m = this->Mesh.Pairs[2 * v + s];
          double sum = in[2 * v + s];
          for (int k = 0; k < 3; ++k)
            sum += in[2 * nb[k] + (this->Mesh.Pairs[2 * nb[k]] == m ? 0 : 1)];
          out[2 * v + s] = sum / 4.0;
        }
    });
}

void SimplexDeformer::SetPartition(int64_t begin, int64_t end, Exchange exchange)
{
  this->Begin = begin;
  this->End = end;
  this->Share = std::move(exchange);
}

namespace
{
// Per thread: one search line's samples (edge values, then intensity values) and which of them
// the current search has taken (Stamps[k] == Stamp).
struct SearchScratch
{
  std::vector<double> Values;
  std::vector<uint32_t> Stamps;
  uint32_t Stamp = 0;
};

/**
 * The image offset of one (vertex, label) from the edge map: the strongest edge of the right
 * direction along the normal, searched coarse to fine over SearchSamples samples each way,
 * located to a fraction of a sample, weighted by its contrast and confidence, less the dead
 * band. Each sample is taken at most once (lazily); the caller sets the search line (C0, Dc)
 * in index space.
 */
class EdgeSearch
{
public:
  double C0[3], Dc[3]; ///< the line in index space: c(k) = C0 + k Dc

  EdgeSearch(const DeformationParameters& prm, double offset, int polarity, SearchScratch& scratch,
    const FieldSampler<1>& sample1, const FieldSampler<2>& sample2, int components)
    : Prm(prm)
    , Ns(prm.SearchSamples)
    , H(prm.SearchDistance / prm.SearchSamples)
    , Pol(polarity)
    , Offset(offset)
    , Prior(prm.EdgePrior > 0 ? 0.5 / (prm.EdgePrior * prm.EdgePrior) : 0)
    , Sample1(sample1)
    , Sample2(sample2)
    , Components(components)
  {
    scratch.Values.resize(2 * (2 * this->Ns + 1));
    this->Vals = scratch.Values.data();
    this->IVals = this->Vals + 2 * this->Ns + 1;
    if (scratch.Stamps.size() != size_t(2 * this->Ns + 1) || ++scratch.Stamp == 0)
    {
      scratch.Stamps.assign(2 * this->Ns + 1, 0);
      scratch.Stamp = 1;
    }
    this->Stamps = scratch.Stamps.data();
    this->Stamp = scratch.Stamp;
  }
  /// The step between samples (world units).
  double Step() const { return this->H; }

  /// The offset along the normal the image asks for (0: none).
  double Run(int stride, double noise)
  {
    const int ns = this->Ns;
    // A line wholly inside the grid needs no bounds checks per sample.
    const double a[3] = { C0[0] - ns * Dc[0], C0[1] - ns * Dc[1], C0[2] - ns * Dc[2] };
    const double b[3] = { C0[0] + ns * Dc[0], C0[1] + ns * Dc[1], C0[2] + ns * Dc[2] };
    this->Interior = this->Sample2.Interior(a, b);
    const int bestK = this->Strongest(stride);
    this->Take(0);
    this->Take(std::max(-1, -ns));
    this->Take(std::min(1, ns));
    const double bestS = this->Peak(bestK);
    const double weight = this->Weight(bestK, noise);
    // Dead band: an edge within DeadBand of the vertex is where it belongs (the voxel
    // staircase itself departs from a smooth edge by half a voxel).
    const double reach = std::max(0.0, std::fabs(bestS) - this->Prm.DeadBand);
    return weight * (bestS < 0 ? -reach : reach);
  }

private:
  const DeformationParameters& Prm;
  const int Ns;
  const double H;
  const int Pol;
  const double Offset, Prior;
  const FieldSampler<1>& Sample1;
  const FieldSampler<2>& Sample2;
  const int Components;
  bool Interior = false;
  double *Vals, *IVals;
  uint32_t* Stamps;
  uint32_t Stamp;

  inline __attribute__((always_inline)) void Take(int k)
  {
    const int ns = this->Ns;
    if (this->Stamps[k + ns] == this->Stamp)
      return;
    const double c[3] = { C0[0] + k * Dc[0], C0[1] + k * Dc[1], C0[2] + k * Dc[2] };
    double out[2];
    if (this->Components == 2)
      this->Interior ? this->Sample2.Unchecked(c, out) : this->Sample2(c, out);
    else
      this->Interior ? this->Sample1.Unchecked(c, out) : this->Sample1(c, out);
    this->Vals[k + ns] = out[0];
    this->IVals[k + ns] = out[1];
    this->Stamps[k + ns] = this->Stamp;
  }
  /// Does the intensity fall outward (polarity +1) or rise (-1) between samples a < b?
  bool RightWay(int a, int b) const
  {
    return !this->Pol || (this->IVals[a + this->Ns] - this->IVals[b + this->Ns]) * this->Pol > 0;
  }
  /// Edges far from the start count less (a Gaussian prior on the offset from the initial
  /// position), so a surface that the image confirms is not pulled to a stronger edge nearby.
  double Score(int k) const
  {
    const double o = this->Offset + this->H * k;
    return this->Vals[k + this->Ns] * std::exp(-this->Prior * o * o);
  }
  /// The higher score wins, the nearer on ties (best > Ns: none yet).
  bool Better(int k, int best) const
  {
    if (best > this->Ns)
      return true;
    const double a = this->Score(k), b = this->Score(best);
    return a > b || (a == b && std::abs(k) < std::abs(best));
  }
  bool InRange(int k) const
  {
    return this->Prm.CaptureRange <= 0 ||
      std::fabs(this->Offset + this->H * k) <= this->Prm.CaptureRange;
  }
  /**
   * Coarse to fine: every stride-th sample (stride * h at most 0.4 voxel, so no edge of the
   * edge map, at least a voxel wide, falls between them), then every sample around the best
   * coarse one. The strongest edge of the right direction, the nearest on ties; 0 if none (no
   * image force: its weight is 0).
   */
  int Strongest(int stride)
  {
    const int ns = this->Ns;
    const int first = -(ns / stride) * stride;
    for (int k = first; k <= ns; k += stride)
      this->Take(k);
    this->Take(-ns);
    this->Take(ns);
    int coarse = ns + 1;
    for (int k = first; k <= ns; k += stride)
    {
      // The direction from the neighbouring coarse samples.
      if (this->InRange(k) && this->RightWay(std::max(k - stride, -ns), std::min(k + stride, ns)) &&
        this->Better(k, coarse))
        coarse = k;
    }
    int bestK = ns + 1;
    if (coarse <= ns)
    {
      const int lo = std::max(-ns, coarse - stride), hi = std::min(ns, coarse + stride);
      for (int k = lo; k <= hi; ++k)
        this->Take(k);
      for (int k = lo; k <= hi; ++k)
      {
        if (this->InRange(k) && this->RightWay(std::max(k - 1, lo), std::min(k + 1, hi)) &&
          this->Better(k, bestK))
          bestK = k;
      }
    }
    return bestK > ns ? 0 : bestK;
  }
  /// Sub-sample peak: the vertex of the parabola through the best sample and its neighbours.
  double Peak(int bestK)
  {
    const int ns = this->Ns;
    double bestS = this->H * bestK;
    if (bestK > -ns && bestK < ns)
    {
      this->Take(bestK - 1);
      this->Take(bestK + 1);
      const double a = this->Vals[bestK + ns - 1], b = this->Vals[bestK + ns],
                   c = this->Vals[bestK + ns + 1];
      const double den = a - 2 * b + c;
      if (den < 0 && b >= a && b >= c) // a local maximum: offset within half a step
        bestS += this->H * 0.5 * (a - c) / den;
    }
    return bestS;
  }
  /**
   * Weighted by the edge's contrast over the value here, so that a vertex already on the
   * strongest edge, or in a region without a clear edge, is not pushed around. Where the value
   * here belongs to an edge of the wrong direction, the contrast is taken over the mean of the
   * samples taken instead. Confidence: an edge no stronger than EdgeContrast x the typical edge
   * level near the surfaces (noise, texture) pulls with weight 0, one twice as strong fully.
   */
  double Weight(int bestK, double noise) const
  {
    const int ns = this->Ns;
    const double top = this->Vals[bestK + ns];
    double here = this->Vals[ns];
    if (!this->RightWay(std::max(-1, -ns), std::min(1, ns)))
    {
      double sumv = 0, count = 0;
      for (int k = 0; k <= 2 * ns; ++k)
      {
        if (this->Stamps[k] == this->Stamp)
        {
          sumv += this->Vals[k];
          count += 1;
        }
      }
      here = sumv / count;
    }
    double weight = top > 0 && bestK != 0 ? std::max(0.0, std::min(1.0, (top - here) / top)) : 0.0;
    if (this->Prm.EdgeContrast > 0 && noise > 0)
    {
      const double c = this->Prm.EdgeContrast * noise;
      weight *= std::max(0.0, std::min(1.0, (top - c) / c));
    }
    return weight;
  }
};
}

//------------------------------------------------------------------------------
// One iteration, a time step. Its passes, in order:
//  1. RefreshLevels     the region force's levels, every RegionUpdate iterations;
//  2. ComputeFrames     each (vertex, label)'s local frame: centroid, normal, height;
//  3. ReferenceHeights  the height each should keep (Rigidity rings' mean, or shape memory);
//  4. ComputeForces     each (vertex, label)'s internal force and image offset;
//  5. SmoothImageForce  the image offsets averaged over the surface (Gilles);
//  6. UpdatePositions   the Newtonian step, averaged over the vertex's labels, then bounded;
//  7. ShareUpdate       the other processes' vertices (distributed runs only);
//  8. Finish            the collision guard undoes crossing moves; statistics; new positions.
IterationStatistics SimplexDeformer::Step()
{
  const int64_t nv = this->Mesh.NumberOfVertices();
  const bool partitioned = static_cast<bool>(this->Share);
  const int64_t first = partitioned ? std::max<int64_t>(0, this->Begin) : 0;
  const int64_t last = std::max(first, partitioned ? std::min(nv, this->End) : nv);
  const auto& prm = this->Params;
  const double cooling = prm.CoolingStart > 0 && this->Done >= prm.CoolingStart
    ? std::pow(prm.CoolingRate, this->Done - prm.CoolingStart + 1)
    : 1.0;
  this->RefreshLevels();
  this->ComputeFrames();
  this->ReferenceHeights();
  this->ComputeForces(first, last);
  this->SmoothImageForce(first, last);
  this->UpdatePositions(first, last, cooling);
  this->ShareUpdate(first, last);
  return this->Finish();
}

void SimplexDeformer::RefreshLevels()
{
  const int update = this->Params.RegionUpdate;
  if (update > 0 && this->Done > 0 && this->Done % update == 0 && !this->RegionWeight.empty() &&
    (this->Params.CoolingStart <= 0 || this->Done < this->Params.CoolingStart))
    this->UpdateLevels();
}

// Local frames (and normalised heights) per (vertex, slot).
void SimplexDeformer::ComputeFrames()
{
  const int64_t nv = this->Mesh.NumberOfVertices();
  const auto& P = this->P;
  std::vector<Frame>& frames = this->Work->Frames;
  frames.resize(2 * nv);
  vtkSMPTools::For(0, nv, LightGrain,
    [&](int64_t b, int64_t e)
    {
      for (int64_t v = b; v < e; ++v)
        for (int s = 0; s < 2; ++s)
        {
          const int64_t* nb = &this->Ordered[6 * v + 3 * s];
          if (nb[0] < 0)
            continue;
          frames[2 * v + s] = FrameOf(&P[3 * v], &P[3 * nb[0]], &P[3 * nb[1]], &P[3 * nb[2]]);
        }
    });
}

// Reference heights: the mean psi over Rigidity rings (each ring one averaging pass over v and
// its three neighbours in the same label), or the initial psi (shape memory: nothing to do).
void SimplexDeformer::ReferenceHeights()
{
  if (this->Params.ShapeMemory)
    return;
  const int64_t nv = this->Mesh.NumberOfVertices();
  const std::vector<Frame>& frames = this->Work->Frames;
  std::vector<double>& psiRef = this->Work->PsiRef;
  std::vector<double>& cur = this->Work->Cur;
  cur.assign(2 * nv, 0.0);
  psiRef.resize(2 * nv);
  for (int64_t i = 0; i < 2 * nv; ++i)
    psiRef[i] = frames[i].Psi;
  for (int ring = 0; ring < std::max(1, this->Params.Rigidity); ++ring)
  {
    cur.swap(psiRef);
    this->RingMean(cur, psiRef, 0, nv);
  }
}

// The internal force f of (v, s): toward the tangential target at the reference height, which
// continues the neighbours' curvature, bounded by the local edge length (with nearly collinear
// neighbours R is huge and target * R meaningless). Returns that mean edge length.
double SimplexDeformer::InternalForce(int64_t v, int s, double f[3]) const
{
  const auto& P = this->P;
  const int64_t* nb = &this->Ordered[6 * v + 3 * s];
  const Frame& fr = this->Work->Frames[2 * v + s];
  // Reference height and tangential target: the neighbourhood's mean psi and the centroid, or
  // the initial psi and metric parameters (shape memory).
  const double* mem = this->Params.ShapeMemory ? &this->Memory[8 * v + 4 * s] : nullptr;
  const double target = mem ? mem[3] : this->Work->PsiRef[2 * v + s];
  double tangent[3] = { fr.C[0], fr.C[1], fr.C[2] };
  if (mem)
    for (int d = 0; d < 3; ++d)
      tangent[d] =
        mem[0] * P[3 * nb[0] + d] + mem[1] * P[3 * nb[1] + d] + mem[2] * P[3 * nb[2] + d];
  double edge = 0;
  for (int k = 0; k < 3; ++k)
  {
    const double* q = &P[3 * nb[k]];
    edge += std::sqrt((q[0] - P[3 * v]) * (q[0] - P[3 * v]) +
              (q[1] - P[3 * v + 1]) * (q[1] - P[3 * v + 1]) +
              (q[2] - P[3 * v + 2]) * (q[2] - P[3 * v + 2])) /
      3.0;
  }
  const double height = std::max(-edge, std::min(edge, target * fr.R));
  for (int d = 0; d < 3; ++d)
    f[d] = tangent[d] + height * fr.N[d] - P[3 * v + d];
  return edge;
}

// The region force's offset of (v, s): where the transition lies within ConfirmBand of a vertex
// that has not left its start, the image confirms the surface: no pull (hysteresis, so that a
// vertex that moves goes all the way). `offset`: v's offset from its start along the normal.
double SimplexDeformer::RegionPull(int64_t v, int s, const double n[3], double offset) const
{
  double w = 0;
  const double target = this->RegionOffset(v, s, &this->P[3 * v], n, w);
  const bool confirmed = std::fabs(target) < this->Params.ConfirmBand &&
    std::fabs(offset) < 0.25 * this->Params.ConfirmBand;
  return confirmed ? 0.0 : w * target;
}

// Per (vertex, label): the internal force (Intern), the image offset along the normal
// (External) and the mean distance to the neighbours (Reach); per vertex the mean internal
// force (Fint).
void SimplexDeformer::ComputeForces(int64_t first, int64_t last)
{
  const int64_t nv = this->Mesh.NumberOfVertices();
  Buffers& w = *this->Work;
  w.Next.resize(3 * nv);
  w.Fint.assign(nv, 0.0);
  w.Fext.assign(nv, 0.0);
  w.Intern.assign(6 * nv, 0.0);
  w.External.assign(2 * nv, 0.0);
  w.Reach.assign(nv, 0.0);
  const int noDims[3] = { 1, 1, 1 };
  const int* dims = this->Edges ? this->Edges->Dims : noDims;
  const FieldSampler<1> sample1(this->Field.data(), dims);
  const FieldSampler<2> sample2(this->Field.data(), dims);
  const auto& prm = this->Params;
  vtkSMPThreadLocal<SearchScratch> scratch;
  vtkSMPTools::For(first, last, 1024, // at least ~0.3 ms of work per chunk
    [&](int64_t b, int64_t e)
    {
      SearchScratch& local = scratch.Local();
      for (int64_t v = b; v < e; ++v)
      {
        int copies = 0;
        double fi = 0;
        for (int s = 0; s < 2; ++s)
        {
          if (this->Ordered[6 * v + 3 * s] < 0)
            continue;
          const Frame& fr = w.Frames[2 * v + s];
          double* f = &w.Intern[6 * v + 3 * s];
          w.Reach[v] += this->InternalForce(v, s, f);
          // The current offset from the initial position along the normal (capture range,
          // confirmation).
          const double* p0 = &this->Mesh.Points[3 * v];
          const double* p = &this->P[3 * v];
          const double offset =
            (p[0] - p0[0]) * fr.N[0] + (p[1] - p0[1]) * fr.N[1] + (p[2] - p0[2]) * fr.N[2];
          double gs = 0;
          if (!this->RegionWeight.empty() && prm.Beta != 0)
            gs = this->RegionPull(v, s, fr.N, offset);
          else if (this->Edges && prm.Beta != 0 && prm.SearchSamples > 0)
          {
            EdgeSearch search(prm, offset, this->Polarity[2 * v + s], local, sample1, sample2,
              this->FieldComponents);
            this->IndexLine(p, fr.N, search.Step(), search.C0, search.Dc);
            gs = search.Run(this->Stride, this->Noise);
          }
          w.External[2 * v + s] = gs;
          fi += std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
          ++copies;
        }
        w.Fint[v] = copies ? fi / copies : 0;
        w.Reach[v] = copies ? w.Reach[v] / copies : 0;
      }
    });
}

// The image force smoothed over the surface (Gilles): each (vertex, label) takes the mean of its
// own and its three neighbours' offsets, ExternalSmoothing times (distributed: with the other
// processes' offsets first).
void SimplexDeformer::SmoothImageForce(int64_t first, int64_t last)
{
  const int64_t nv = this->Mesh.NumberOfVertices();
  std::vector<double>& external = this->Work->External;
  std::vector<double>& smooth = this->Work->Smooth;
  for (int pass = 0; pass < this->Params.ForceSmoothing; ++pass)
  {
    if (this->Share)
    {
      std::vector<double>& values = this->Work->Shared;
      values.assign(5 * nv, 0.0);
      for (int64_t v = first; v < last; ++v)
      {
        values[5 * v] = external[2 * v];
        values[5 * v + 1] = external[2 * v + 1];
      }
      this->Share(values);
      for (int64_t v = 0; v < nv; ++v)
      {
        external[2 * v] = values[5 * v];
        external[2 * v + 1] = values[5 * v + 1];
      }
    }
    smooth.assign(2 * nv, 0.0);
    this->RingMean(external, smooth, first, last);
    external.swap(smooth);
  }
}

// The new positions (Next): per label x + (1 - gamma)(x - x_prev) + alpha f_int + beta g n,
// averaged over the vertex's labels. The image force's step is bounded by a fraction of the
// typical edge length, so that the model advances evenly (the internal force keeps the cells
// even), and the whole step by a fraction of the mean distance to the neighbours, both
// shrinking geometrically once cooling has started. Fext: the mean image offset.
void SimplexDeformer::UpdatePositions(int64_t first, int64_t last, double cooling)
{
  const auto& P = this->P;
  const auto& prm = this->Params;
  Buffers& w = *this->Work;
  vtkSMPTools::For(first, last, LightGrain,
    [&](int64_t b, int64_t e)
    {
      for (int64_t v = b; v < e; ++v)
      {
        double sum[3] = { 0, 0, 0 };
        int copies = 0;
        double fe = 0;
        const double extLimit = prm.StepLimit > 0
          ? prm.StepLimit * std::min(w.Reach[v], this->TypicalEdge) * cooling
          : -1;
        for (int s = 0; s < 2; ++s)
        {
          if (this->Ordered[6 * v + 3 * s] < 0)
            continue;
          const double* n = w.Frames[2 * v + s].N;
          const double* f = &w.Intern[6 * v + 3 * s];
          const double g = w.External[2 * v + s];
          const double gs = extLimit < 0 || prm.Beta == 0
            ? g
            : std::max(-extLimit / prm.Beta, std::min(extLimit / prm.Beta, g));
          for (int d = 0; d < 3; ++d)
            sum[d] += P[3 * v + d] + (1.0 - prm.Gamma) * (P[3 * v + d] - this->Prev[3 * v + d]) +
              prm.Alpha * f[d] + prm.Beta * gs * n[d];
          fe += std::fabs(gs);
          ++copies;
        }
        double* next = &w.Next[3 * v];
        for (int d = 0; d < 3; ++d)
          next[d] = copies ? sum[d] / copies : P[3 * v + d];
        if (copies && prm.StepLimit > 0)
        {
          const double limit = MaxStep * w.Reach[v] * cooling;
          const double dx = next[0] - P[3 * v], dy = next[1] - P[3 * v + 1],
                       dz = next[2] - P[3 * v + 2];
          const double len = std::sqrt(dx * dx + dy * dy + dz * dz);
          if (len > limit)
          {
            const double f = limit / len;
            next[0] = P[3 * v] + f * dx;
            next[1] = P[3 * v + 1] + f * dy;
            next[2] = P[3 * v + 2] + f * dz;
          }
        }
        w.Fext[v] = copies ? fe / copies : 0;
      }
    });
}

// Distributed runs: the other processes' vertices, 5 values per vertex (the new position, the
// mean internal and image forces) through the exchange.
void SimplexDeformer::ShareUpdate(int64_t first, int64_t last)
{
  if (!this->Share)
    return;
  const int64_t nv = this->Mesh.NumberOfVertices();
  Buffers& w = *this->Work;
  std::vector<double>& values = w.Shared;
  values.resize(5 * nv);
  for (int64_t v = first; v < last; ++v)
  {
    std::copy(&w.Next[3 * v], &w.Next[3 * v] + 3, &values[5 * v]);
    values[5 * v + 3] = w.Fint[v];
    values[5 * v + 4] = w.Fext[v];
  }
  this->Share(values);
  for (int64_t v = 0; v < nv; ++v)
  {
    std::copy(&values[5 * v], &values[5 * v] + 3, &w.Next[3 * v]);
    w.Fint[v] = values[5 * v + 3];
    w.Fext[v] = values[5 * v + 4];
  }
}

// Collisions and quality: moves that would cross or degrade the triangle dual are undone. Then
// the iteration's statistics, and Next becomes the current positions.
IterationStatistics SimplexDeformer::Finish()
{
  const int64_t nv = this->Mesh.NumberOfVertices();
  const auto& P = this->P;
  Buffers& w = *this->Work;
  std::vector<double>& next = w.Next;
  IterationStatistics st;
  if (this->Guarding)
  {
    const GuardCounts g = this->Guarding->Apply(P, next);
    st.PutBack = g.PutBack;
    st.Collisions = g.Total();
  }
  for (int64_t v = 0; v < nv; ++v)
  {
    const double dx = next[3 * v] - P[3 * v], dy = next[3 * v + 1] - P[3 * v + 1],
                 dz = next[3 * v + 2] - P[3 * v + 2];
    const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
    st.MeanDisplacement += d;
    st.MaxDisplacement = std::max(st.MaxDisplacement, d);
    st.MeanInternal += w.Fint[v];
    st.MeanExternal += w.Fext[v];
  }
  if (nv)
  {
    st.MeanDisplacement /= double(nv);
    st.MeanInternal /= double(nv);
    st.MeanExternal /= double(nv);
  }
  this->Prev.swap(this->P);
  this->P.swap(next);
  ++this->Done;
  return st;
}
}
