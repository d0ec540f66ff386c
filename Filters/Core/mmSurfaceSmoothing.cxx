// SPDX-License-Identifier: BSD-3-Clause
#include "mmSurfaceSmoothing.h"

#include "mmTriangleGuard.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

namespace mm
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

double Response(const std::vector<double>& w, double theta, double sigma, std::vector<double>& c)
{
  const int n = static_cast<int>(w.size()) - 1;
  c.resize(n + 1);
  double r = 0;
  for (int k = 0; k <= n; ++k)
  {
    c[k] = w[k] * (k == 0 ? (theta + sigma) / Pi : 2 * std::sin(k * (theta + sigma)) / (k * Pi));
    r += c[k] * std::cos(k * theta);
  }
  return r;
}

struct Stencils
{
  std::vector<int64_t> Offsets, Ids;     // the vertices each vertex averages (empty: fixed)
  std::vector<int64_t> TriOffsets, Tris; // triangles around each vertex
  std::vector<char> Kind;                // 0 fixed, 1 interface, 2 curve
};

// BuildStencils' steps (see it for the order).

// Every point id valid, every material index in range, every triangle between two labels.
std::string CheckTriangles(
  int64_t numPts, int64_t numTris, const int64_t* tris, const int32_t* mats, int numMaterials)
{
  for (int64_t i = 0; i < 3 * numTris; ++i)
  {
    if (tris[i] < 0 || tris[i] >= numPts)
    {
      std::ostringstream os;
      os << "Triangle " << i / 3 << " refers to point " << tris[i] << "; the mesh has " << numPts
         << " points.";
      return os.str();
    }
  }
  for (int64_t t = 0; t < numTris; ++t)
  {
    for (int k = 0; k < 2; ++k)
      if (mats[2 * t + k] < -1 || mats[2 * t + k] >= numMaterials)
        return "A triangle's material index is out of range.";
    if (mats[2 * t] == mats[2 * t + 1])
    {
      std::ostringstream os;
      os << "Triangle " << t << " has the same label on both sides; every triangle must separate "
         << "two different labels.";
      return os.str();
    }
  }
  return std::string();
}

// Triangles per vertex (counting sort) into s.TriOffsets / s.Tris.
void TrianglesByVertex(int64_t numPts, int64_t numTris, const int64_t* tris, Stencils& s)
{
  s.TriOffsets.assign(numPts + 1, 0);
  for (int64_t i = 0; i < 3 * numTris; ++i)
    ++s.TriOffsets[tris[i] + 1];
  for (int64_t v = 0; v < numPts; ++v)
    s.TriOffsets[v + 1] += s.TriOffsets[v];
  s.Tris.resize(3 * numTris);
  std::vector<int64_t> fill(s.TriOffsets.begin(), s.TriOffsets.end() - 1);
  for (int64_t t = 0; t < numTris; ++t)
    for (int k = 0; k < 3; ++k)
      s.Tris[fill[tris[3 * t + k]]++] = t;
}

// Per thread: vertex v's half-edges (neighbour, triangle), its junction-curve and all
// neighbours, and per material a parity count.
struct VertexScratch
{
  std::vector<std::pair<int64_t, int64_t>> Half;
  std::vector<int64_t> Junction, All;
  std::vector<int> Count;
};

// Vertex v's class and stencil: an interface vertex (two labels, every edge in two triangles)
// averages all its neighbours; with curves, a junction-curve vertex averages its neighbours
// along the curves (so a curve is smoothed as a curve), and a vertex where a curve ends or
// labels touch only at it averages all (a fixed vertex there would stay a spike of the
// staircase); the others stay fixed. The stencil goes to `ids`; an edge seen an odd number of
// times by a material marks that material open.
void ClassifyVertex(int64_t v, Stencils& s, const int64_t* tris, const int32_t* mats, bool curves,
  VertexScratch& w, std::vector<int64_t>& ids, std::vector<char>& open)
{
  w.Half.clear();
  w.Junction.clear();
  w.All.clear();
  int32_t labels[3] = { -2, -2, -2 };
  int numLabels = 0;
  for (int64_t i = s.TriOffsets[v]; i < s.TriOffsets[v + 1]; ++i)
  {
    const int64_t t = s.Tris[i];
    for (int k = 0; k < 3; ++k)
      if (tris[3 * t + k] != v)
        w.Half.emplace_back(tris[3 * t + k], t);
    for (int k = 0; k < 2; ++k)
    {
      const int32_t m = mats[2 * t + k];
      int j = 0;
      while (j < std::min(numLabels, 3) && labels[j] != m)
        ++j;
      if (j == std::min(numLabels, 3))
      {
        if (numLabels < 3)
          labels[numLabels] = m;
        ++numLabels;
      }
    }
  }
  std::sort(w.Half.begin(), w.Half.end());
  bool boundary = false;
  for (size_t a = 0; a < w.Half.size();)
  {
    size_t b = a;
    while (b < w.Half.size() && w.Half[b].first == w.Half[a].first)
      ++b;
    const size_t mult = b - a;
    w.All.push_back(w.Half[a].first);
    if (mult == 1)
      boundary = true;
    else if (mult >= 3)
      w.Junction.push_back(w.Half[a].first);
    if (w.Half[a].first > v) // each edge once: which materials see it an odd number of times
    {
      for (size_t e = a; e < b; ++e)
        for (int k = 0; k < 2; ++k)
          ++w.Count[mats[2 * w.Half[e].second + k] + 1];
      for (size_t e = a; e < b; ++e)
        for (int k = 0; k < 2; ++k)
        {
          int& n = w.Count[mats[2 * w.Half[e].second + k] + 1];
          if (n % 2 && mats[2 * w.Half[e].second + k] >= 0)
            open[mats[2 * w.Half[e].second + k]] = 1;
          n = 0;
        }
    }
    a = b;
  }
  char kind = 0;
  const std::vector<int64_t>* stencil = nullptr;
  if (!boundary && w.Junction.empty() && numLabels == 2 && !w.All.empty())
    kind = 1, stencil = &w.All;
  else if (!boundary && w.Junction.size() >= 2 && curves)
    kind = 2, stencil = &w.Junction;
  else if (!boundary && curves && !w.All.empty())
    kind = 2, stencil = &w.All;
  s.Kind[v] = kind;
  s.Offsets[v + 1] = stencil ? static_cast<int64_t>(stencil->size()) : 0;
  if (stencil)
    ids.insert(ids.end(), stencil->begin(), stencil->end());
}

// Neighbours, edge multiplicities, vertex classes, and which materials are closed. The steps:
// CheckTriangles, TrianglesByVertex, ClassifyVertex per chunk of 4,096 vertices in parallel,
// then the chunks' stencils concatenated and their open materials merged.
std::string BuildStencils(int64_t numPts, int64_t numTris, const int64_t* tris, const int32_t* mats,
  int numMaterials, bool curves, Stencils& s, std::vector<char>& closed)
{
  const std::string error = CheckTriangles(numPts, numTris, tris, mats, numMaterials);
  if (!error.empty())
    return error;
  TrianglesByVertex(numPts, numTris, tris, s);
  s.Kind.assign(numPts, 0);
  s.Offsets.assign(numPts + 1, 0);
  const int64_t chunk = 4096;
  const int64_t numChunks = (numPts + chunk - 1) / chunk;
  std::vector<std::vector<int64_t>> chunkIds(numChunks);
  std::vector<std::vector<char>> chunkOpen(numChunks, std::vector<char>(numMaterials, 0));
  vtkSMPTools::For(0, numChunks, 1,
    [&](int64_t cb, int64_t ce)
    {
      VertexScratch w;
      w.Count.assign(numMaterials + 1, 0);
      for (int64_t c = cb; c < ce; ++c)
        for (int64_t v = c * chunk; v < std::min(numPts, (c + 1) * chunk); ++v)
          ClassifyVertex(v, s, tris, mats, curves, w, chunkIds[c], chunkOpen[c]);
    });
  for (int64_t v = 0; v < numPts; ++v)
    s.Offsets[v + 1] += s.Offsets[v];
  s.Ids.resize(s.Offsets[numPts]);
  for (int64_t c = 0; c < numChunks; ++c)
    std::copy(chunkIds[c].begin(), chunkIds[c].end(), s.Ids.begin() + s.Offsets[c * chunk]);
  closed.assign(numMaterials, 1);
  for (const auto& o : chunkOpen)
    for (int m = 0; m < numMaterials; ++m)
      if (o[m])
        closed[m] = 0;
  return std::string();
}

// Per-material enclosed volumes; partial sums over fixed chunks added in chunk order, so the
// result does not depend on the thread count.
void Volumes(const double* x, int64_t numTris, const int64_t* tris, const int32_t* mats,
  int numMaterials, std::vector<double>& vol)
{
  const int64_t chunk = 32768;
  const int64_t numChunks = (numTris + chunk - 1) / chunk;
  std::vector<double> partial(size_t(numChunks) * numMaterials, 0.0);
  vtkSMPTools::For(0, numChunks, 1,
    [&](int64_t cb, int64_t ce)
    {
      for (int64_t c = cb; c < ce; ++c)
      {
        double* out = partial.data() + c * numMaterials;
        for (int64_t t = c * chunk; t < std::min(numTris, (c + 1) * chunk); ++t)
        {
          const double* a = x + 3 * tris[3 * t];
          const double* b = x + 3 * tris[3 * t + 1];
          const double* cc = x + 3 * tris[3 * t + 2];
          const double det = a[0] * (b[1] * cc[2] - b[2] * cc[1]) -
            a[1] * (b[0] * cc[2] - b[2] * cc[0]) + a[2] * (b[0] * cc[1] - b[1] * cc[0]);
          if (mats[2 * t] >= 0)
            out[mats[2 * t]] += det / 6;
          if (mats[2 * t + 1] >= 0)
            out[mats[2 * t + 1]] -= det / 6;
        }
      }
    });
  vol.assign(numMaterials, 0.0);
  for (int64_t c = 0; c < numChunks; ++c)
    for (int m = 0; m < numMaterials; ++m)
      vol[m] += partial[c * numMaterials + m];
}

// Solve the SPD system G p = r in place (Cholesky); rows with a zero diagonal give p = 0.
void SolveSPD(std::vector<double>& G, std::vector<double>& r, int n)
{
  double maxDiag = 0;
  for (int i = 0; i < n; ++i)
    maxDiag = std::max(maxDiag, G[i * n + i]);
  for (int i = 0; i < n; ++i)
  {
    if (G[i * n + i] <= 0)
    {
      for (int j = 0; j < n; ++j)
        G[i * n + j] = G[j * n + i] = 0;
      G[i * n + i] = 1;
      r[i] = 0;
    }
    G[i * n + i] += 1e-12 * maxDiag;
  }
  for (int j = 0; j < n; ++j)
  {
    double d = G[j * n + j];
    for (int k = 0; k < j; ++k)
      d -= G[j * n + k] * G[j * n + k];
    d = std::sqrt(std::max(d, 1e-300));
    G[j * n + j] = d;
    for (int i = j + 1; i < n; ++i)
    {
      double s = G[i * n + j];
      for (int k = 0; k < j; ++k)
        s -= G[i * n + k] * G[j * n + k];
      G[i * n + j] = s / d;
    }
  }
  for (int i = 0; i < n; ++i)
  {
    double s = r[i];
    for (int k = 0; k < i; ++k)
      s -= G[i * n + k] * r[k];
    r[i] = s / G[i * n + i];
  }
  for (int i = n - 1; i >= 0; --i)
  {
    double s = r[i];
    for (int k = i + 1; k < n; ++k)
      s -= G[k * n + i] * r[k];
    r[i] = s / G[i * n + i];
  }
}

struct Clamp
{
  const SmoothingParameters& P;
  const double* Origin; // input positions (shifted)
  double M[9], Minv[9], T[3];
  std::vector<double> Cube; // index-space range per axis (lo, hi), per vertex

  Clamp(const SmoothingParameters& p, const double* x0, int64_t n, const double shift[3])
    : P(p)
    , Origin(x0)
  {
    if (p.Constraint != SmoothingParameters::DualCell &&
      p.Constraint != SmoothingParameters::VoxelDistance)
      return;
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
        M[3 * r + c] = p.IndexToWorld[4 * r + c];
      T[r] = p.IndexToWorld[4 * r + 3] - shift[r];
    }
    const double det = M[0] * (M[4] * M[8] - M[5] * M[7]) - M[1] * (M[3] * M[8] - M[5] * M[6]) +
      M[2] * (M[3] * M[7] - M[4] * M[6]);
    Minv[0] = (M[4] * M[8] - M[5] * M[7]) / det;
    Minv[1] = (M[2] * M[7] - M[1] * M[8]) / det;
    Minv[2] = (M[1] * M[5] - M[2] * M[4]) / det;
    Minv[3] = (M[5] * M[6] - M[3] * M[8]) / det;
    Minv[4] = (M[0] * M[8] - M[2] * M[6]) / det;
    Minv[5] = (M[2] * M[3] - M[0] * M[5]) / det;
    Minv[6] = (M[3] * M[7] - M[4] * M[6]) / det;
    Minv[7] = (M[1] * M[6] - M[0] * M[7]) / det;
    Minv[8] = (M[0] * M[4] - M[1] * M[3]) / det;
    if (p.Constraint == SmoothingParameters::VoxelDistance)
      return;
    Cube.resize(6 * n);
    for (int64_t v = 0; v < n; ++v)
    {
      double u[3];
      this->ToIndex(x0 + 3 * v, u);
      for (int a = 0; a < 3; ++a)
      {
        // A vertex on a cube face (thin structures) belongs to both cubes: allow either.
        const double k = std::round(u[a]);
        const bool onFace = std::fabs(u[a] - k) <= 1e-6;
        Cube[6 * v + 2 * a] = onFace ? k - 1 : std::floor(u[a]);
        Cube[6 * v + 2 * a + 1] = onFace ? k + 1 : std::floor(u[a]) + 1;
      }
    }
  }
  void ToIndex(const double* x, double u[3]) const
  {
    const double d[3] = { x[0] - T[0], x[1] - T[1], x[2] - T[2] };
    for (int r = 0; r < 3; ++r)
      u[r] = Minv[3 * r] * d[0] + Minv[3 * r + 1] * d[1] + Minv[3 * r + 2] * d[2];
  }
  /// Clamp x (vertex v) in place; returns whether it moved.
  bool Apply(int64_t v, double* x) const
  {
    if (P.Constraint == SmoothingParameters::DualCell)
    {
      double u[3];
      this->ToIndex(x, u);
      bool moved = false;
      for (int a = 0; a < 3; ++a)
      {
        const double lo = Cube[6 * v + 2 * a], hi = Cube[6 * v + 2 * a + 1];
        if (u[a] < lo || u[a] > hi)
        {
          u[a] = std::min(std::max(u[a], lo), hi);
          moved = true;
        }
      }
      if (moved)
      {
        for (int r = 0; r < 3; ++r)
          x[r] = M[3 * r] * u[0] + M[3 * r + 1] * u[1] + M[3 * r + 2] * u[2] + T[r];
      }
      return moved;
    }
    const bool voxels = P.Constraint == SmoothingParameters::VoxelDistance;
    if (voxels || P.Constraint == SmoothingParameters::Distance)
    {
      // A ball around the input position: in index space (voxels) or in world units.
      const double* o = Origin + 3 * v;
      const double d[3] = { x[0] - o[0], x[1] - o[1], x[2] - o[2] };
      double u[3] = { d[0], d[1], d[2] };
      for (int r = 0; r < 3 && voxels; ++r)
        u[r] = Minv[3 * r] * d[0] + Minv[3 * r + 1] * d[1] + Minv[3 * r + 2] * d[2];
      const double len = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
      const double radius = voxels ? P.MaxVoxels : P.MaxDistance;
      if (len > radius)
      {
        const double f = radius / len;
        for (int a = 0; a < 3; ++a)
          x[a] = o[a] + f * d[a];
        return true;
      }
    }
    return false;
  }
};
// Newton steps toward the target volumes: every movable vertex (not frozen) moves by
// d_v = sum_m p_m g_v^m / A_v, the pressures p solving G p = V_target - V (file comment).
struct VolumeRestoration
{
  int64_t NumPts, NumTris;
  const int64_t* Tris;
  const int32_t* Mats;
  int NumMaterials;
  const Stencils& S;
  const std::vector<double>& Target;
  const Clamp& Constraint;
  std::vector<int> Slot;
  int NumSlots = 0;
  // Per movable vertex the closed materials it lies on (CSR, fixed); gradients and areas are
  // refilled every step.
  std::vector<int64_t> GOff;
  std::vector<int> GSlot;
  std::vector<double> GVec, Mass, Vol, G, Rhs, Partial, D, DNext;
  std::vector<double> Reach; // the most a vertex moves per step: half its mean input edge
  static constexpr int64_t Chunk = 16384;
  static constexpr int SmoothSweeps = 5;

  VolumeRestoration(int64_t np, int64_t nt, const int64_t* tris, const int32_t* mats, int nm,
    const Stencils& s, const std::vector<char>& closed, const std::vector<double>& target,
    const Clamp& clamp, const double* x0)
    : NumPts(np)
    , NumTris(nt)
    , Tris(tris)
    , Mats(mats)
    , NumMaterials(nm)
    , S(s)
    , Target(target)
    , Constraint(clamp)
    , Slot(nm, -1)
  {
    for (int m = 0; m < nm; ++m)
      if (closed[m])
        this->Slot[m] = this->NumSlots++;
    this->GOff.assign(np + 1, 0);
    for (int64_t v = 0; v < np; ++v)
    {
      const size_t start = this->GSlot.size();
      if (s.Kind[v] != 0)
      {
        for (int64_t i = s.TriOffsets[v]; i < s.TriOffsets[v + 1]; ++i)
          for (int k = 0; k < 2; ++k)
          {
            const int32_t m = mats[2 * s.Tris[i] + k];
            if (m >= 0 && this->Slot[m] >= 0 &&
              std::find(this->GSlot.begin() + start, this->GSlot.end(), this->Slot[m]) ==
                this->GSlot.end())
              this->GSlot.push_back(this->Slot[m]);
          }
      }
      this->GOff[v + 1] = static_cast<int64_t>(this->GSlot.size());
    }
    this->GVec.resize(3 * this->GSlot.size());
    this->Mass.resize(np);
    this->Reach.assign(np, 0.0);
    for (int64_t v = 0; v < np; ++v)
    {
      double sum = 0;
      for (int64_t i = s.Offsets[v]; i < s.Offsets[v + 1]; ++i)
      {
        const double* a = x0 + 3 * v;
        const double* b = x0 + 3 * s.Ids[i];
        sum += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
          (a[2] - b[2]) * (a[2] - b[2]));
      }
      const int64_t k = s.Offsets[v + 1] - s.Offsets[v];
      this->Reach[v] = k ? 0.5 * sum / double(k) : 0.0;
    }
    const int64_t numChunks = (np + Chunk - 1) / Chunk;
    this->Partial.resize(size_t(numChunks) * this->NumSlots * this->NumSlots);
  }

  /// One step on x; returns the worst relative volume error before it (no step below 1e-12).
  /// `smooth`: the step's displacement field is first low-pass filtered over the stencils
  /// (SmoothSweeps Jacobi sweeps of d_v = (d_v + mean of its stencil's d) / 2), so that a surface
  /// is inflated evenly rather than vertex by vertex (the gradients of the vertices next to a
  /// junction curve differ from their neighbours'); the step is then only approximately Newton's,
  /// and the exact steps that follow restore the volumes to 1e-12.
  double Step(std::vector<double>& x, const std::vector<char>* frozen, bool smooth = false)
  {
    const int numSlots = this->NumSlots;
    Volumes(x.data(), this->NumTris, this->Tris, this->Mats, this->NumMaterials, this->Vol);
    double worst = 0;
    this->Rhs.assign(numSlots, 0);
    for (int m = 0; m < this->NumMaterials; ++m)
    {
      if (this->Slot[m] >= 0)
      {
        this->Rhs[this->Slot[m]] = this->Target[m] - this->Vol[m];
        worst = std::max(worst,
          std::fabs(this->Rhs[this->Slot[m]]) / std::max(std::fabs(this->Target[m]), 1e-300));
      }
    }
    if (worst < 1e-12)
      return worst;
    this->Gradients(x, frozen);
    const int64_t numChunks = (this->NumPts + Chunk - 1) / Chunk;
    this->G.assign(size_t(numSlots) * numSlots, 0);
    for (int64_t c = 0; c < numChunks; ++c)
      for (size_t k = 0; k < this->G.size(); ++k)
        this->G[k] += this->Partial[size_t(c) * this->G.size() + k];
    SolveSPD(this->G, this->Rhs, numSlots);
    this->Displacements();
    for (int sweep = 0; smooth && sweep < SmoothSweeps; ++sweep)
      this->SmoothDisplacements();
    vtkSMPTools::For(0, this->NumPts, 4096,
      [&](int64_t b, int64_t e)
      {
        for (int64_t v = b; v < e; ++v)
        {
          if (this->Mass[v] > 0)
          {
            for (int a = 0; a < 3; ++a)
              x[3 * v + a] += this->D[3 * v + a];
          }
          if (this->Mass[v] > 0 || !frozen)
            this->Constraint.Apply(v, x.data() + 3 * v);
        }
      });
    return worst;
  }

  // d_v = sum_m p_m g_v^m / A_v for every movable vertex, shortened to the vertex's reach.
  void Displacements()
  {
    this->D.assign(3 * this->NumPts, 0.0);
    vtkSMPTools::For(0, this->NumPts, 4096,
      [&](int64_t b, int64_t e)
      {
        for (int64_t v = b; v < e; ++v)
        {
          if (!(this->Mass[v] > 0))
            continue;
          double d[3] = { 0, 0, 0 };
          for (int64_t i = this->GOff[v]; i < this->GOff[v + 1]; ++i)
          {
            const double f = this->Rhs[this->GSlot[i]] / this->Mass[v];
            for (int a = 0; a < 3; ++a)
              d[a] += f * this->GVec[3 * i + a];
          }
          // A step longer than the vertex's reach (only where a material has nearly
          // vanished, without a constraint) is shortened: the restoration cannot explode.
          const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
          const double f = len > this->Reach[v] ? this->Reach[v] / len : 1.0;
          for (int a = 0; a < 3; ++a)
            this->D[3 * v + a] = f * d[a];
        }
      });
  }

  // One Jacobi sweep over the stencils (movable neighbours only); reads D, writes D.
  void SmoothDisplacements()
  {
    this->DNext.resize(this->D.size());
    vtkSMPTools::For(0, this->NumPts, 4096,
      [&](int64_t b, int64_t e)
      {
        for (int64_t v = b; v < e; ++v)
        {
          double* out = this->DNext.data() + 3 * v;
          const double* d = this->D.data() + 3 * v;
          out[0] = d[0];
          out[1] = d[1];
          out[2] = d[2];
          if (!(this->Mass[v] > 0))
            continue;
          double acc[3] = { 0, 0, 0 };
          int n = 0;
          for (int64_t j = this->S.Offsets[v]; j < this->S.Offsets[v + 1]; ++j)
          {
            const int64_t w = this->S.Ids[j];
            if (!(this->Mass[w] > 0))
              continue;
            for (int a = 0; a < 3; ++a)
              acc[a] += this->D[3 * w + a];
            ++n;
          }
          if (n)
            for (int a = 0; a < 3; ++a)
              out[a] = 0.5 * (d[a] + acc[a] / n);
        }
      });
    this->D.swap(this->DNext);
  }

  // Gradients dV_m/dx_v = (1/3) sum of m's outward area vectors at v, areas (0 for frozen
  // vertices), and the chunks' partial Gram matrices.
  void Gradients(const std::vector<double>& x, const std::vector<char>* frozen)
  {
    const int numSlots = this->NumSlots;
    const int64_t numChunks = (this->NumPts + Chunk - 1) / Chunk;
    std::fill(this->Partial.begin(), this->Partial.end(), 0.0);
    vtkSMPTools::For(0, numChunks, 1,
      [&](int64_t cb, int64_t ce)
      {
        for (int64_t c = cb; c < ce; ++c)
        {
          double* Gc = this->Partial.data() + size_t(c) * numSlots * numSlots;
          for (int64_t v = c * Chunk; v < std::min(this->NumPts, (c + 1) * Chunk); ++v)
          {
            const int64_t g0 = this->GOff[v], g1 = this->GOff[v + 1];
            this->Mass[v] = 0;
            if (g0 == g1 || (frozen && (*frozen)[v]))
              continue;
            std::fill(this->GVec.begin() + 3 * g0, this->GVec.begin() + 3 * g1, 0.0);
            double area = 0;
            for (int64_t i = this->S.TriOffsets[v]; i < this->S.TriOffsets[v + 1]; ++i)
            {
              const int64_t t = this->S.Tris[i];
              const double* a = x.data() + 3 * this->Tris[3 * t];
              const double* b = x.data() + 3 * this->Tris[3 * t + 1];
              const double* cc = x.data() + 3 * this->Tris[3 * t + 2];
              const double e1[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
              const double e2[3] = { cc[0] - a[0], cc[1] - a[1], cc[2] - a[2] };
              const double A[3] = { 0.5 * (e1[1] * e2[2] - e1[2] * e2[1]),
                0.5 * (e1[2] * e2[0] - e1[0] * e2[2]), 0.5 * (e1[0] * e2[1] - e1[1] * e2[0]) };
              area += std::sqrt(A[0] * A[0] + A[1] * A[1] + A[2] * A[2]) / 3;
              for (int k = 0; k < 2; ++k)
              {
                const int32_t m = this->Mats[2 * t + k];
                if (m < 0 || this->Slot[m] < 0)
                  continue;
                int64_t j = g0;
                while (this->GSlot[j] != this->Slot[m])
                  ++j;
                const double sign = k == 0 ? 1.0 / 3 : -1.0 / 3;
                for (int a2 = 0; a2 < 3; ++a2)
                  this->GVec[3 * j + a2] += sign * A[a2];
              }
            }
            this->Mass[v] = area;
            if (!(area > 0))
              continue;
            for (int64_t i = g0; i < g1; ++i)
              for (int64_t j = g0; j < g1; ++j)
              {
                const double* gi = this->GVec.data() + 3 * i;
                const double* gj = this->GVec.data() + 3 * j;
                Gc[size_t(this->GSlot[i]) * numSlots + this->GSlot[j]] +=
                  (gi[0] * gj[0] + gi[1] * gj[1] + gi[2] * gj[2]) / area;
              }
          }
        }
      });
  }
};
}

// x = sum_k c_k T_k(Y) x0 (the file comment), Y = (I + W) / 2 with W the stencil average;
// progress(fraction of the degree) returning false aborts (returns false).
static bool LowPass(const Stencils& s, const std::vector<double>& c, const std::vector<double>& x0,
  std::vector<double>& x, const std::function<bool(double)>& progress)
{
  const int64_t numPts = static_cast<int64_t>(s.Kind.size());
  const int n = static_cast<int>(c.size()) - 1;
  std::vector<double> tPrev(x0), tCur(3 * numPts), tNext(3 * numPts);
  x.resize(3 * numPts);
  auto applyY =
    [&](const std::vector<double>& src, const std::vector<double>* prev, std::vector<double>& dst)
  {
    // dst = Y src (prev == nullptr) or 2 Y src - prev.
    vtkSMPTools::For(0, numPts, 2048,
      [&](int64_t b, int64_t e)
      {
        for (int64_t v = b; v < e; ++v)
        {
          double y[3] = { src[3 * v], src[3 * v + 1], src[3 * v + 2] };
          const int64_t nb = s.Offsets[v], ne = s.Offsets[v + 1];
          if (ne > nb)
          {
            double acc[3] = { 0, 0, 0 };
            for (int64_t i = nb; i < ne; ++i)
            {
              const double* q = src.data() + 3 * s.Ids[i];
              acc[0] += q[0];
              acc[1] += q[1];
              acc[2] += q[2];
            }
            const double inv = 1.0 / static_cast<double>(ne - nb);
            for (int a = 0; a < 3; ++a)
              y[a] = 0.5 * (y[a] + acc[a] * inv);
          }
          for (int a = 0; a < 3; ++a)
            dst[3 * v + a] = prev ? 2 * y[a] - (*prev)[3 * v + a] : y[a];
        }
      });
  };
  applyY(tPrev, nullptr, tCur);
  for (int64_t i = 0; i < 3 * numPts; ++i)
    x[i] = c[0] * tPrev[i] + c[1] * tCur[i];
  for (int k = 2; k <= n; ++k)
  {
    applyY(tCur, &tPrev, tNext);
    const double ck = c[k];
    vtkSMPTools::For(0, 3 * numPts, 8192,
      [&](int64_t b, int64_t e)
      {
        for (int64_t i = b; i < e; ++i)
          x[i] += ck * tNext[i];
      });
    std::swap(tPrev, tCur);
    std::swap(tCur, tNext);
    if (progress && !progress(double(k) / n))
      return false;
  }
  // Fixed vertices stay exactly where they were.
  for (int64_t v = 0; v < numPts; ++v)
  {
    if (s.Kind[v] == 0)
      std::copy(x0.begin() + 3 * v, x0.begin() + 3 * v + 3, x.begin() + 3 * v);
  }
  return true;
}

double WindowedSincCoefficients(int n, double passBand, std::vector<double>& c)
{
  n = std::max(n, 1);
  const double theta = std::acos(1 - 0.5 * passBand);
  std::vector<double> w(n + 1);
  for (int k = 0; k <= n; ++k)
  {
    w[k] = 0.54 + 0.46 * std::cos(k * Pi / (n + 1));
  }
  // The smallest sigma >= 0 with response(k_pb) = 1: scan, then bisect.
  const double step = 0.002;
  double lo = 0;
  if (Response(w, theta, 0, c) >= 1)
  {
    return 0;
  }
  while (lo + step < Pi / 2 && Response(w, theta, lo + step, c) < 1)
  {
    lo += step;
  }
  if (lo + step >= Pi / 2)
  {
    Response(w, theta, 0, c);
    return 0; // no offset reaches 1 (very low degree): plain windowed sinc
  }
  double hi = lo + step;
  for (int i = 0; i < 60; ++i)
  {
    const double mid = 0.5 * (lo + hi);
    (Response(w, theta, mid, c) < 1 ? lo : hi) = mid;
  }
  Response(w, theta, 0.5 * (lo + hi), c);
  return 0.5 * (lo + hi);
}

namespace
{
// SmoothMaterialSurface's steps (see it for the order).
std::string CheckSmoothingParameters(
  const SmoothingParameters& p, int64_t numPts, int64_t numTris, int numMaterials)
{
  if (p.Iterations < 1)
    return "The number of iterations must be at least 1.";
  if (!(p.PassBand > 0 && p.PassBand < 2))
    return "The pass band must lie in (0, 2); 0.01 to 0.1 are typical (smaller is smoother).";
  if (p.Constraint == SmoothingParameters::Distance && !(p.MaxDistance >= 0))
    return "The maximum distance must be a non-negative number of world units.";
  if (p.Constraint == SmoothingParameters::VoxelDistance && !(p.MaxVoxels >= 0))
    return "The maximum distance in voxels must be a non-negative number.";
  if (p.Constraint < 0 || p.Constraint > 3)
    return "Unknown constraint.";
  if (!(p.MinRadiusRatio >= 0 && p.MinRadiusRatio <= 0.5))
    return "Min Radius Ratio must lie in [0, 0.5] (default 0.1; 1 is an equilateral triangle).";
  if (numPts < 0 || numTris < 0 || numMaterials < 0)
    return "Negative sizes.";
  return std::string();
}

// The points relative to the bounding-box centre `shift` (the filter is translation invariant;
// this keeps the differences of large world coordinates exact).
std::string CentredPoints(
  int64_t numPts, const double* in, double shift[3], std::vector<double>& x0)
{
  shift[0] = shift[1] = shift[2] = 0;
  if (numPts)
  {
    double lo[3] = { in[0], in[1], in[2] }, hi[3] = { in[0], in[1], in[2] };
    for (int64_t v = 0; v < numPts; ++v)
    {
      for (int a = 0; a < 3; ++a)
      {
        if (!std::isfinite(in[3 * v + a]))
          return "The input has a NaN or infinite point coordinate.";
        lo[a] = std::min(lo[a], in[3 * v + a]);
        hi[a] = std::max(hi[a], in[3 * v + a]);
      }
    }
    for (int a = 0; a < 3; ++a)
      shift[a] = 0.5 * (lo[a] + hi[a]);
  }
  x0.resize(3 * numPts);
  for (int64_t i = 0; i < 3 * numPts; ++i)
    x0[i] = in[i] - shift[i % 3];
  return std::string();
}

// The dual-cell and voxel constraints need an invertible index-to-world grid.
std::string CheckDualCellGrid(const SmoothingParameters& p)
{
  if (p.Constraint != SmoothingParameters::DualCell &&
    p.Constraint != SmoothingParameters::VoxelDistance)
    return std::string();
  const double* m = p.IndexToWorld;
  const double det = m[0] * (m[5] * m[10] - m[6] * m[9]) - m[1] * (m[4] * m[10] - m[6] * m[8]) +
    m[2] * (m[4] * m[9] - m[5] * m[8]);
  if (!(std::fabs(det) > 0) || !std::isfinite(det))
    return "The dual-cell grid is degenerate (zero spacing).";
  return std::string();
}

// The volume each material is restored to: its volume before, or the target given.
std::string TargetVolumes(
  const SmoothingParameters& p, int numMaterials, std::vector<double>& target)
{
  if (p.TargetVolumes.empty())
    return std::string();
  if (static_cast<int>(p.TargetVolumes.size()) != numMaterials)
    return "One target volume per material is needed.";
  for (int m = 0; m < numMaterials; ++m)
  {
    if (!std::isnan(p.TargetVolumes[m]))
    {
      if (!(p.TargetVolumes[m] > 0) || !std::isfinite(p.TargetVolumes[m]))
        return "Target volumes must be positive.";
      target[m] = p.TargetVolumes[m];
    }
  }
  return std::string();
}

/**
 * The guard: every vertex as far along its move as keeps the mesh free of crossings, coincident
 * vertices and needles; where it held vertices back, the volumes are restored again by the
 * others, each step guarded too. Each round restores the volumes unguarded from the guarded
 * state, then guards that move (one whole test per round; the moves, and what the guard holds
 * back, shrink fast). When the same vertices are held again, the rounds go on with those
 * vertices frozen, so that the others restore the volumes around them.
 */
void GuardMoves(const SmoothingParameters& p, int64_t numPts, int64_t numTris, const int64_t* tris,
  const int32_t* mats, const Stencils& s, const std::vector<double>& x0, VolumeRestoration* restore,
  int steps, int smoothSteps, std::vector<double>& x, SmoothingResult& r)
{
  TriangleGuardParameters gp;
  gp.MinRadiusRatio = p.MinRadiusRatio;
  TriangleGuard guard(numPts, numTris, tris, mats, gp);
  std::vector<double> guarded(3 * numPts), previous, fraction;
  TriangleGuardCounts c = guard.Limit(x0.data(), x.data(), guarded.data(), &fraction);
  x.swap(guarded);
  r.GuardFaults = c.Total();
  std::vector<char> held(numPts, 0), stuck(numPts, 0);
  for (int64_t v = 0; v < numPts; ++v)
    held[v] = fraction[v] < 1;
  bool freeze = false;
  for (int round = 0, before = -1; restore && c.HeldBack > 0 && round < 12; ++round)
  {
    if (before >= 0 && c.HeldBack >= before)
    {
      if (freeze)
        break; // the others cannot do better
      freeze = true;
    }
    before = static_cast<int>(c.HeldBack);
    previous = x;
    for (int64_t v = 0; v < numPts; ++v)
      stuck[v] = freeze && fraction[v] < 1;
    int it = 0;
    while (it < steps && restore->Step(x, freeze ? &stuck : nullptr, it < smoothSteps) >= 1e-12)
      ++it;
    if (it == 0)
      break;
    c = guard.Limit(previous.data(), x.data(), guarded.data(), &fraction);
    x.swap(guarded);
  }
  for (int64_t v = 0; v < numPts; ++v)
    r.HeldBackVertices += held[v] && s.Kind[v] != 0;
}

// The output points (in + the move, exact for vertices that did not move), the displacements,
// the vertices on their constraint's boundary and the triangles whose normal turned over.
void WriteResult(const SmoothingParameters& p, int64_t numPts, const double* in, int64_t numTris,
  const int64_t* tris, const Stencils& s, const Clamp& clamp, const std::vector<double>& x0,
  const std::vector<double>& x, double* out, SmoothingResult& r)
{
  double sum2 = 0;
  for (int64_t v = 0; v < numPts; ++v)
  {
    double d2 = 0;
    for (int a = 0; a < 3; ++a)
    {
      const double d = x[3 * v + a] - x0[3 * v + a];
      d2 += d * d;
      out[3 * v + a] = in[3 * v + a] + d;
    }
    sum2 += d2;
    r.MaxDisplacement = std::max(r.MaxDisplacement, std::sqrt(d2));
    // A vertex on its constraint's boundary: nudging it outward would be clamped.
    if (p.Constraint != SmoothingParameters::NoConstraint && s.Kind[v] != 0)
    {
      double moved[3];
      for (int a = 0; a < 3; ++a)
        moved[a] = x[3 * v + a] + 1e-9 * (x[3 * v + a] - x0[3 * v + a]);
      if (clamp.Apply(v, moved))
        ++r.ConstrainedVertices;
    }
  }
  r.RmsDisplacement = numPts ? std::sqrt(sum2 / numPts) : 0;
  for (int64_t t = 0; t < numTris; ++t)
  {
    double n0[3], n1[3];
    for (int w = 0; w < 2; ++w)
    {
      const double* X = w ? x.data() : x0.data();
      const double* a = X + 3 * tris[3 * t];
      const double* b = X + 3 * tris[3 * t + 1];
      const double* cc = X + 3 * tris[3 * t + 2];
      const double e1[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
      const double e2[3] = { cc[0] - a[0], cc[1] - a[1], cc[2] - a[2] };
      double* nn = w ? n1 : n0;
      nn[0] = e1[1] * e2[2] - e1[2] * e2[1];
      nn[1] = e1[2] * e2[0] - e1[0] * e2[2];
      nn[2] = e1[0] * e2[1] - e1[1] * e2[0];
    }
    if (n0[0] * n1[0] + n0[1] * n1[1] + n0[2] * n1[2] <= 0)
      ++r.FlippedTriangles;
  }
}
}

// The steps, in order: check the parameters; centre the points; build the stencils (interface,
// junction-curve and fixed vertices) and measure the volumes; 1. the Chebyshev low-pass filter,
// clamped to the constraint; 2. volume restoration, one pressure per closed non-background
// material; 3. the guard (GuardMoves); the result (WriteResult).
std::string SmoothMaterialSurface(int64_t numPts, const double* in, int64_t numTris,
  const int64_t* tris, const int32_t* mats, int numMaterials, const SmoothingParameters& p,
  double* out, SmoothingResult* result, const std::function<bool(double)>& progress)
{
  SmoothingResult local;
  SmoothingResult& r = result ? *result : local;
  r = SmoothingResult();
  std::string error = CheckSmoothingParameters(p, numPts, numTris, numMaterials);
  if (!error.empty())
    return error;
  auto report = [&](double f) { return !progress || progress(f); };
  double shift[3];
  std::vector<double> x0;
  if (!(error = CentredPoints(numPts, in, shift, x0)).empty())
    return error;
  Stencils s;
  std::vector<char> closed;
  error =
    BuildStencils(numPts, numTris, tris, mats, numMaterials, p.SmoothJunctionCurves, s, closed);
  if (!error.empty())
    return error;
  for (int64_t v = 0; v < numPts; ++v)
    (s.Kind[v] == 1 ? r.InterfaceVertices : s.Kind[v] == 2 ? r.CurveVertices : r.FixedVertices)++;
  r.Closed = closed;
  Volumes(x0.data(), numTris, tris, mats, numMaterials, r.VolumeBefore);
  if (!(error = CheckDualCellGrid(p)).empty())
    return error;
  if (!report(0.05))
    return "aborted";
  // 1.
  std::vector<double> coef, x(3 * numPts);
  r.Sigma = WindowedSincCoefficients(p.Iterations, p.PassBand, coef);
  if (!LowPass(s, coef, x0, x, [&](double f) { return report(0.05 + 0.75 * f); }))
    return "aborted";
  Clamp clamp(p, x0.data(), numPts, shift);
  vtkSMPTools::For(0, numPts, 4096,
    [&](int64_t b, int64_t e)
    {
      for (int64_t v = b; v < e; ++v)
        clamp.Apply(v, x.data() + 3 * v);
    });
  // 2. First VolumeIterations / 2 steps that inflate evenly (smoothed displacements), then up
  // to VolumeIterations exact Newton steps.
  std::vector<double> target(r.VolumeBefore);
  if (!(error = TargetVolumes(p, numMaterials, target)).empty())
    return error;
  VolumeRestoration restore(
    numPts, numTris, tris, mats, numMaterials, s, closed, target, clamp, x0.data());
  const bool restoring = p.PreserveVolume && restore.NumSlots > 0;
  const int smoothSteps = p.VolumeIterations / 2, steps = smoothSteps + p.VolumeIterations;
  for (int it = 0; restoring && it < steps; ++it)
  {
    if (restore.Step(x, nullptr, it < smoothSteps) < 1e-12)
      break;
    if (!report(0.8 + 0.15 * (it + 1) / steps))
      return "aborted";
  }
  // 3.
  if (p.Guard)
    GuardMoves(p, numPts, numTris, tris, mats, s, x0, restoring ? &restore : nullptr, steps,
      smoothSteps, x, r);
  if (!report(0.98))
    return "aborted";
  Volumes(x.data(), numTris, tris, mats, numMaterials, r.VolumeAfter);
  WriteResult(p, numPts, in, numTris, tris, s, clamp, x0, x, out, r);
  report(1.0);
  return std::string();
}
}
