// SPDX-License-Identifier: BSD-3-Clause
// Implementation of mm::DualContouring<T>; included by mmDualContouring.h only.

#include <cstring>
#include <functional>

namespace mm
{
namespace dc_detail
{
// Bit counts of 12-bit masks (edges, tetrahedra) by table: the portable x86-64 build has no
// popcount instruction, and libgcc's replacement is a call.
struct PopcountTable
{
  uint8_t N[4096];
  constexpr PopcountTable()
    : N()
  {
    for (int v = 1; v < 4096; ++v)
    {
      N[v] = static_cast<uint8_t>(N[v >> 1] + (v & 1));
    }
  }
};
constexpr PopcountTable Popcounts{};

inline int Popcount16(unsigned v)
{
  return Popcounts.N[v & 0xfffu] + Popcounts.N[(v >> 12) & 0xfu];
}

/// A number in [-2, 2] that orders directions as std::atan2(y, x) does (from -pi
/// to pi), without a transcendental call: the "diamond angle".
inline double PseudoAngle(double y, double x)
{
  if (x == 0 && y == 0)
  {
    return std::atan2(y, x) * (2.0 / 3.141592653589793); // signed zeros: atan2's own rules
  }
  const double ax = std::fabs(x), ay = std::fabs(y);
  if (!std::signbit(y))
  {
    return x >= 0 ? ay / (ax + ay) : 2.0 - ay / (ax + ay); // [0, 2]: from +x through +y
  }
  return x >= 0 ? -ay / (ax + ay) : -2.0 + ay / (ax + ay); // [-2, 0): from -x through -y
}

// The two axes other than `axis`, ascending; face corner cycle is (0,0),(1,0),(1,1),(0,1).
inline void OtherAxes(int axis, int& b, int& c)
{
  b = axis == 0 ? 1 : 0;
  c = axis == 2 ? 1 : 2;
}

inline void Normalize(double v[3])
{
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (n > 0)
  {
    v[0] /= n;
    v[1] /= n;
    v[2] /= n;
  }
}

inline void Cross(const double a[3], const double b[3], double out[3])
{
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

inline void ToWorld(const double m[12], const double p[3], float* out)
{
  for (int r = 0; r < 3; ++r)
  {
    out[r] = static_cast<float>(
      m[4 * r] * p[0] + m[4 * r + 1] * p[1] + m[4 * r + 2] * p[2] + m[4 * r + 3]);
  }
}

template <typename T>
int DistinctCount(const T* v, int n)
{
  int distinct = 0;
  for (int a = 0; a < n; ++a)
  {
    bool seen = false;
    for (int b = 0; b < a && !seen; ++b)
    {
      seen = v[b] == v[a];
    }
    distinct += seen ? 0 : 1;
  }
  return distinct;
}

// Solve the 3x3 symmetric system A x = b by Cramer's rule; false if singular.
inline bool Solve3(const double A[9], const double b[3], double x[3])
{
  const double det = A[0] * (A[4] * A[8] - A[5] * A[7]) - A[1] * (A[3] * A[8] - A[5] * A[6]) +
    A[2] * (A[3] * A[7] - A[4] * A[6]);
  if (std::fabs(det) < 1e-14)
  {
    return false;
  }
  for (int c = 0; c < 3; ++c)
  {
    double M[9];
    std::copy(A, A + 9, M);
    for (int r = 0; r < 3; ++r)
    {
      M[3 * r + c] = b[r];
    }
    x[c] = (M[0] * (M[4] * M[8] - M[5] * M[7]) - M[1] * (M[3] * M[8] - M[5] * M[6]) +
             M[2] * (M[3] * M[7] - M[4] * M[6])) /
      det;
  }
  return true;
}
}

//------------------------------------------------------------------------------
template <typename T>
bool DualContouring<T>::NeedsDecomposition(const T c[8], T background)
{
  int distinct;
  return Partition(c, background, SimpleMaskTable().data(), distinct);
}

template <typename T>
int64_t DualContouring<T>::VertexCount(const Cube& cube)
{
  return cube.Kind == 1 ? 1 : dc_detail::Popcount16(cube.TetMask & 0xfffu);
}

template <typename T>
bool DualContouring<T>::Partition(const T c[8], T background, const bool* simple, int& distinct)
{
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  if constexpr (sizeof(T) == 1)
  {
    // Byte labels (byte b of the packed word is corner b on a little-endian machine): the
    // corners equal to corner a, all eight at once (SWAR): a byte of
    // x = corners ^ c[a] is zero exactly where (x & 0x7f..) + 0x7f.. | x has its top bit clear.
    uint64_t packed;
    std::memcpy(&packed, c, 8);
    constexpr uint64_t ones = 0x0101010101010101ull, low7 = 0x7f7f7f7f7f7f7f7full;
    unsigned done = 0;
    bool decompose = false;
    distinct = 0;
    for (int a = 0; a < 8; ++a)
    {
      if (done & (1u << a))
      {
        continue;
      }
      const uint64_t x = packed ^ (ones * static_cast<uint8_t>(c[a]));
      const uint64_t zero = ~(((x & low7) + low7) | x | low7); // top bit of each equal byte
      const unsigned mask = static_cast<unsigned>(((zero >> 7) * 0x0102040810204080ull) >> 56);
      done |= mask;
      ++distinct;
      decompose = decompose || (c[a] != background && mask != 0xffu && !simple[mask]);
    }
    return decompose;
  }
#endif
  unsigned done = 0;
  bool decompose = false;
  distinct = 0;
  for (int a = 0; a < 8; ++a)
  {
    if (done & (1u << a))
    {
      continue;
    }
    unsigned mask = 0;
    for (int b = a; b < 8; ++b)
    {
      mask |= (c[b] == c[a]) ? (1u << b) : 0u;
    }
    done |= mask;
    ++distinct;
    decompose = decompose || (c[a] != background && mask != 0xffu && !simple[mask]);
  }
  return decompose;
}

//------------------------------------------------------------------------------
template <typename T>
int DualContouring<T>::FaceDiagonal(const LabelGrid<T>& g, int i, int j, int k, int face)
{
  T c[8];
  for (int n = 0; n < 8; ++n)
  {
    c[n] = g.At(i + CornerOffset[n][0], j + CornerOffset[n][1], k + CornerOffset[n][2]);
  }
  return FaceDiagonal(g, c, i, j, k, face);
}

template <typename T>
int DualContouring<T>::FaceDiagonal(
  const LabelGrid<T>& g, const T c[8], int i, int j, int k, int face)
{
  const int axis = face >> 1;
  const int* fc = FaceCorners[face]; // the face's corners: base, +b, +b+c, +c
  const T la = c[fc[0]], lb = c[fc[1]], lc = c[fc[2]], ld = c[fc[3]];
  const T bg = g.Background;
  const bool acAmb = la == lc && la != bg && la != lb && la != ld;
  const bool bdAmb = lb == ld && lb != bg && lb != la && lb != lc;
  if (!acAmb && !bdAmb)
  {
    return 0;
  }
  const int cube[3] = { i, j, k };
  auto point = [&](int n, int d) { return cube[d] + CornerOffset[fc[n]][d]; };
  if (g.Signed)
  {
    float s[4];
    for (int n = 0; n < 4; ++n)
    {
      s[n] = g.Signed[point(n, 0) +
        int64_t(g.Dims[0]) * (point(n, 1) + int64_t(g.Dims[1]) * point(n, 2))];
    }
    const double denom = double(s[0]) + s[2] - s[1] - s[3];
    const double saddle = denom != 0 ? (double(s[0]) * s[2] - double(s[1]) * s[3]) / denom : 0.0;
    const bool insideIsAC = s[0] >= 0;
    return (saddle >= 0) == insideIsAC ? 0 : 1;
  }
  if (acAmb != bdAmb)
  {
    return (acAmb == g.JoinDiagonals) ? 0 : 1;
  }
  // Both diagonals hold a foreground pair: count them on the two point layers beside the face.
  int ca = 0, cb = 0;
  for (int side = -1; side <= 1; side += 2)
  {
    const int plane = point(0, axis) + side;
    if (plane < 0 || plane >= g.Dims[axis])
    {
      continue;
    }
    for (int n = 0; n < 4; ++n)
    {
      int q[3] = { point(n, 0), point(n, 1), point(n, 2) };
      q[axis] = plane;
      const T v = g.At(q[0], q[1], q[2]);
      ca += v == la ? 1 : 0;
      cb += v == lb ? 1 : 0;
    }
  }
  if (ca != cb)
  {
    return ca > cb ? 0 : 1;
  }
  return la < lb ? 0 : 1;
}

//------------------------------------------------------------------------------
template <typename T>
T DualContouring<T>::CentreLabel(const LabelGrid<T>& g, int i, int j, int k)
{
  T c[8];
  for (int n = 0; n < 8; ++n)
  {
    c[n] = g.At(i + CornerOffset[n][0], j + CornerOffset[n][1], k + CornerOffset[n][2]);
  }
  return CentreLabel(g, c, i, j, k);
}

template <typename T>
T DualContouring<T>::CentreLabel(const LabelGrid<T>& g, const T c[8], int i, int j, int k)
{
  if (g.Signed)
  {
    const int64_t nx = g.Dims[0], nxy = int64_t(g.Dims[0]) * g.Dims[1];
    float s[8];
    double sum = 0;
    for (int n = 0; n < 8; ++n)
    {
      s[n] = g.Signed[(i + CornerOffset[n][0]) + nx * (j + CornerOffset[n][1]) +
        nxy * (k + CornerOffset[n][2])];
      sum += s[n];
    }
    const bool inside = sum >= 0;
    for (int n = 0; n < 8; ++n)
    {
      if ((s[n] >= 0) == inside)
      {
        return c[n];
      }
    }
    return c[0];
  }
  const T bg = g.Background;
  T best = c[0];
  int bestCount = 0;
  for (int a = 0; a < 8; ++a)
  {
    int count = 0;
    for (int b = 0; b < 8; ++b)
    {
      count += c[b] == c[a] ? 1 : 0;
    }
    bool better = count > bestCount;
    if (count == bestCount && c[a] != best)
    {
      if (best == bg || c[a] == bg)
      {
        better = (best == bg) == g.JoinDiagonals; // foreground first when joining
      }
      else
      {
        better = c[a] < best;
      }
    }
    if (better)
    {
      best = c[a];
      bestCount = count;
    }
  }
  return best;
}

//------------------------------------------------------------------------------
template <typename T>
typename DualContouring<T>::Neighbours DualContouring<T>::RowNeighbours(
  int64_t row, int64_t j, int64_t k) const
{
  Neighbours nb;
  nb.Base = this->Cubes.data();
  nb.RowBegin = this->RowStart[row];
  for (int q = 0; q < 3; ++q)
  {
    const int64_t jj = j - ((q + 1) & 1), kk = k - ((q + 1) >> 1);
    if (jj < 0 || kk < 0)
    {
      nb.P[q] = nb.E[q] = nb.Base;
      continue;
    }
    const int64_t r = jj + this->CubeRowsY * kk;
    nb.P[q] = nb.Base + this->RowStart[r];
    nb.E[q] = nb.Base + this->RowStart[r + 1];
  }
  nb.OutJK = (j - 1 < this->G.Valid[2] ? 2 : 0) | (k - 1 < this->G.Valid[4] ? 4 : 0);
  return nb;
}

//------------------------------------------------------------------------------
template <typename T>
bool DualContouring<T>::RunChunked(int64_t n, int64_t rowsPerItem, double p0, double p1,
  ProgressSink* progress, const std::function<void(int64_t, int64_t)>& fn)
{
  // Chunks exist for progress and abort: one per 8,192 cube rows, at most 16. Small inputs get
  // one, since each chunk is an SMP dispatch (VTK 9.2's STDThread builds a thread pool each).
  const int64_t chunks = std::max<int64_t>(1, std::min<int64_t>(n * rowsPerItem / 8192, 16));
  for (int64_t c = 0; c < chunks; ++c)
  {
    const int64_t b = n * c / chunks, e = n * (c + 1) / chunks;
    vtkSMPTools::For(b, e, [&](int64_t first, int64_t last) { fn(first, last); });
    if (progress && !progress->Report(p0 + (p1 - p0) * double(c + 1) / double(chunks)))
    {
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
template <typename T>
void DualContouring<T>::ScanRuns(
  const T* seg, int64_t x0, int64_t n, size_t before, GrowBuffer<int32_t>& x, GrowBuffer<T>& v)
{
  bool extend = n > 0 && x.size() > before && v[v.size() - 1] == seg[0];
  for (int64_t i = 0; i < n;)
  {
    const T value = seg[i];
    if (!extend)
    {
      x.Put(static_cast<int32_t>(x0 + i));
      v.Put(value);
    }
    extend = false;
    int64_t e = i + 1;
    // Long runs (most of a label map): 32 samples per test, vectorised.
    while (e + 32 <= n)
    {
      unsigned differ = 0;
      for (int u = 0; u < 32; ++u)
      {
        differ |= seg[e + u] != value ? 1u : 0u;
      }
      if (differ)
      {
        break;
      }
      e += 32;
    }
    while (e < n && seg[e] == value)
    {
      ++e;
    }
    i = e;
  }
}

template <typename T>
void DualContouring<T>::RowRunsOf(int64_t r, GrowBuffer<int32_t>& x, GrowBuffer<T>& v) const
{
  const int64_t nx = this->Nx, lo = this->InLo[0], hi = this->InHi[0];
  const size_t before = x.size();
  x.Reserve(static_cast<size_t>(nx)); // at most one run per point
  v.Reserve(static_cast<size_t>(nx));
  const int64_t j = r % this->Ny, k = r / this->Ny;
  const T* row = this->RowAt(j, k);
  const T bg = this->G.Background;
  const bool padRow = row == this->BgRow.data() + lo;
  if (padRow || lo > 0)
  {
    x.Put(0); // a pad row, or the pad before the row's samples
    v.Put(bg);
  }
  if (!padRow)
  {
    ScanRuns(row, lo, hi - lo + 1, before, x, v);
    if (hi + 1 < nx && v[v.size() - 1] != bg)
    {
      x.Put(static_cast<int32_t>(hi + 1)); // the pad after them
      v.Put(bg);
    }
  }
}

template <typename T>
void DualContouring<T>::FindRuns()
{
  const int64_t rows = this->Ny * this->Nz;
  // Fixed chunks of rows, each with its own buffers, concatenated in row order: the runs do
  // not depend on the thread count.
  constexpr int64_t RowsPerChunk = 256;
  const int64_t chunks = (rows + RowsPerChunk - 1) / RowsPerChunk;
  std::vector<GrowBuffer<int32_t>> xs(chunks);
  std::vector<GrowBuffer<T>> vs(chunks);
  this->RowRuns.assign(rows + 1, 0);
  vtkSMPTools::For(0, chunks,
    [&](int64_t cb, int64_t ce)
    {
      for (int64_t c = cb; c < ce; ++c)
      {
        const int64_t re = std::min(rows, (c + 1) * RowsPerChunk);
        for (int64_t r = c * RowsPerChunk; r < re; ++r)
        {
          const size_t before = xs[c].size();
          this->RowRunsOf(r, xs[c], vs[c]);
          this->RowRuns[r + 1] = static_cast<int64_t>(xs[c].size() - before);
        }
      }
    });
  for (int64_t r = 0; r < rows; ++r)
  {
    this->RowRuns[r + 1] += this->RowRuns[r];
  }
  this->RunX.resize(static_cast<size_t>(this->RowRuns[rows]));
  this->RunV.resize(static_cast<size_t>(this->RowRuns[rows]));
  vtkSMPTools::For(0, chunks,
    [&](int64_t cb, int64_t ce)
    {
      for (int64_t c = cb; c < ce; ++c)
      {
        const int64_t at = this->RowRuns[c * RowsPerChunk];
        std::copy(xs[c].begin(), xs[c].end(), this->RunX.begin() + at);
        std::copy(vs[c].begin(), vs[c].end(), this->RunV.begin() + at);
      }
    });
}

//------------------------------------------------------------------------------
template <typename T>
template <typename F>
int64_t DualContouring<T>::ForEachActiveCube(int64_t j, int64_t k, F&& f) const
{
  // Between consecutive run starts of the four point rows around the cube row, each row holds
  // one label. Where the four agree, the cubes inside are uniform; where they do not, every
  // cube is active; the cube across each run start is active.
  const int32_t* x[4];
  const int32_t* xe[4];
  const T* v[4];
  const int64_t rows[4] = { j + this->Ny * k, j + 1 + this->Ny * k, j + this->Ny * (k + 1),
    j + 1 + this->Ny * (k + 1) };
  for (int q = 0; q < 4; ++q)
  {
    x[q] = this->RunX.data() + this->RowRuns[rows[q]];
    xe[q] = this->RunX.data() + this->RowRuns[rows[q] + 1];
    v[q] = this->RunV.data() + this->RowRuns[rows[q]];
  }
  const int64_t nx = this->Nx, cubes = this->Nx - 1;
  int64_t count = 0;
  for (int64_t x0 = 0; x0 < nx;)
  {
    int64_t x1 = nx;
    for (int q = 0; q < 4; ++q)
    {
      if (x[q] + 1 < xe[q])
      {
        x1 = std::min<int64_t>(x1, x[q][1]);
      }
    }
    const T a = *v[0];
    if (!(*v[1] == a && *v[2] == a && *v[3] == a))
    {
      const int64_t hi = std::min(x1, cubes);
      for (int64_t i = x0; i < hi; ++i)
      {
        f(i);
      }
      count += hi - x0;
    }
    else if (x1 < nx)
    {
      f(x1 - 1);
      ++count;
    }
    for (int q = 0; q < 4; ++q)
    {
      if (x[q] + 1 < xe[q] && x[q][1] == x1)
      {
        ++x[q];
        ++v[q];
      }
    }
    x0 = x1;
  }
  return count;
}

//------------------------------------------------------------------------------
template <typename T>
template <typename F>
void DualContouring<T>::ForEachRun(const int box[6], F&& f) const
{
  for (int64_t k = box[4]; k <= box[5]; ++k)
  {
    for (int64_t j = box[2]; j <= box[3]; ++j)
    {
      const int64_t r = j + this->Ny * k, b = this->RowRuns[r], e = this->RowRuns[r + 1];
      for (int64_t n = b; n < e; ++n)
      {
        const int64_t x0 = std::max<int64_t>(this->RunX[n], box[0]);
        const int64_t x1 = std::min<int64_t>(n + 1 < e ? this->RunX[n + 1] : this->Nx, box[1] + 1);
        if (x1 > x0)
        {
          f(this->RunV[n], x1 - x0);
        }
      }
    }
  }
}

//------------------------------------------------------------------------------
template <typename T>
int64_t DualContouring<T>::ClassifyRow(int64_t row, Cube* out) const
{
  const int64_t j = row % this->CubeRowsY, k = row / this->CubeRowsY;
  const T* rows[4];
  this->CubeRows(j, k, rows);
  const bool* simple = SimpleMaskTable().data();
  return ForEachActiveCube(j, k,
    [&](int64_t i)
    {
      T c[8];
      this->Corners(rows, i, c);
      Cube& cube = *out++;
      int distinct;
      cube.X = static_cast<int32_t>(i);
      cube.Diag = 0;
      cube.Kind = Partition(c, this->G.Background, simple, distinct) ? 2 : 1;
      cube.TetMask = static_cast<uint16_t>(distinct << 12); // the corner labels' count
      if (cube.Kind == 2)
      {
        const int ii = static_cast<int>(i), jj = static_cast<int>(j), kk = static_cast<int>(k);
        for (int f = 0; f < 6; ++f)
        {
          cube.Diag |= static_cast<uint8_t>(FaceDiagonal(this->G, c, ii, jj, kk, f) << f);
        }
        const T lc = CentreLabel(this->G, c, ii, jj, kk);
        for (int t = 0; t < 12; ++t)
        {
          int tc[3];
          TetCorners(t, (cube.Diag >> (t >> 1)) & 1, tc);
          if (c[tc[0]] != lc || c[tc[1]] != lc || c[tc[2]] != lc)
          {
            cube.TetMask |= static_cast<uint16_t>(1u << t);
          }
        }
      }
    });
}

//------------------------------------------------------------------------------
template <typename T>
void DualContouring<T>::Reset(
  const LabelGrid<T>& grid, Placement placement, const double indexToWorld[12])
{
  this->G = grid;
  this->Place = placement;
  std::copy(indexToWorld, indexToWorld + 12, this->World);
  this->Miscounted = false;
  this->Nx = grid.Dims[0];
  this->Ny = grid.Dims[1];
  this->Nz = grid.Dims[2];
  for (int a = 0; a < 3; ++a)
  {
    this->InLo[a] = grid.IsVirtual() ? grid.Inner[2 * a] : 0;
    this->InHi[a] = grid.IsVirtual() ? grid.Inner[2 * a + 1] : grid.Dims[a] - 1;
  }
  this->RowStride = grid.IsVirtual() ? grid.RowStride : this->Nx;
  this->SliceStride = grid.IsVirtual() ? grid.SliceStride : this->Nx * this->Ny;
  if (grid.IsVirtual())
  {
    this->G.Weights = nullptr; // both need the whole block
    this->G.Signed = nullptr;
  }
  this->BgRow.assign(static_cast<size_t>(std::max<int64_t>(this->Nx, 1)), grid.Background);
  this->Stats = ContourStats();
  this->Cubes.Allocate(0);
  this->NumCubeVerts = this->NumExtra = this->NumTris = 0;
}

template <typename T>
bool DualContouring<T>::ClassifyCubes(
  ProgressSink* progress, std::vector<std::array<int64_t, 3>>& rowSums)
{
  // Pass 1: the active cubes of each row, classified, into the buffer of its fixed block of
  // rows (so the order does not depend on the thread count), then concatenated.
  constexpr int64_t RowsPerPart = 64;
  const int64_t numParts = (this->NumRows + RowsPerPart - 1) / RowsPerPart;
  std::vector<GrowBuffer<Cube>> parts(numParts);
  std::vector<int64_t> counts(this->NumRows + 1, 0);
  // Per row, while its cubes are hot: dual vertices, decomposed cubes, tetrahedron vertices.
  rowSums.assign(this->NumRows + 1, {});
  if (!RunChunked(numParts, RowsPerPart, 0.0, 0.35, progress,
        [&](int64_t b, int64_t e)
        {
          for (int64_t part = b; part < e; ++part)
          {
            GrowBuffer<Cube>& buffer = parts[part];
            const int64_t re = std::min(this->NumRows, (part + 1) * RowsPerPart);
            for (int64_t r = part * RowsPerPart; r < re; ++r)
            {
              buffer.Reserve(static_cast<size_t>(this->Nx - 1));
              counts[r] = ClassifyRow(r, buffer.Data + buffer.Size);
              std::array<int64_t, 3> sum = { 0, 0, 0 };
              for (int64_t c = 0; c < counts[r]; ++c)
              {
                const Cube& cube = buffer.Data[buffer.Size + c];
                const int64_t nv = VertexCount(cube);
                sum[0] += nv;
                sum[1] += cube.Kind == 2 ? 1 : 0;
                sum[2] += cube.Kind == 2 ? nv : 0;
              }
              rowSums[r] = sum;
              buffer.Size += static_cast<size_t>(counts[r]);
            }
          }
        }))
  {
    return false;
  }
  this->RowStart.assign(this->NumRows + 1, 0);
  this->RowDecStart.assign(this->NumRows + 1, 0);
  for (int64_t r = 0; r < this->NumRows; ++r)
  {
    this->RowStart[r + 1] = this->RowStart[r] + counts[r];
    this->RowDecStart[r + 1] = this->RowDecStart[r] + rowSums[r][1];
  }
  const int64_t numCubes = this->RowStart[this->NumRows];
  this->Cubes.Allocate(numCubes);
  this->DecX.resize(static_cast<size_t>(this->RowDecStart[this->NumRows]));
  vtkSMPTools::For(0, numParts,
    [&](int64_t b, int64_t e)
    {
      for (int64_t part = b; part < e; ++part)
      {
        // The cubes, and on the way the x of the decomposed ones.
        Cube* out = this->Cubes.data() + this->RowStart[part * RowsPerPart];
        int32_t* dec = this->DecX.data() + this->RowDecStart[part * RowsPerPart];
        for (const Cube& cube : parts[part])
        {
          *out++ = cube;
          if (cube.Kind == 2)
          {
            *dec++ = cube.X;
          }
        }
      }
    });
  return true;
}

template <typename T>
void DualContouring<T>::NumberCubeVertices(const std::vector<std::array<int64_t, 3>>& rowSums)
{
  // Pass 2: a prefix sum of the rows' dual vertices (counted during pass 1) numbers them; each
  // row's cubes are numbered from there in pass 3, while they are hot.
  const int64_t numCubes = this->RowStart[this->NumRows];
  this->VertOffset.Allocate(numCubes + 1);
  this->RowVertStart.resize(static_cast<size_t>(this->NumRows + 1));
  std::array<int64_t, 3> total = { 0, 0, 0 };
  for (int64_t r = 0; r < this->NumRows; ++r)
  {
    this->RowVertStart[r] = total[0];
    for (int a = 0; a < 3; ++a)
    {
      total[a] += rowSums[r][a];
    }
  }
  this->RowVertStart[this->NumRows] = total[0];
  this->VertOffset[numCubes] = total[0];
  this->NumCubeVerts = total[0];
  this->Stats.DecomposedCubes = total[1];
  this->Stats.ActiveTets = total[2];
  this->Stats.ActiveCubes = numCubes;
}

template <typename T>
bool DualContouring<T>::Build(const LabelGrid<T>& grid, Placement placement,
  const double indexToWorld[12], ProgressSink* progress, PointStorage* storage)
{
  this->Reset(grid, placement, indexToWorld);
  if (this->Nx < 2 || this->Ny < 2 || this->Nz < 2)
  {
    this->RowStart.assign(1, 0);
    return true;
  }
  this->CubeRowsY = this->Ny - 1;
  this->NumRows = (this->Ny - 1) * (this->Nz - 1);
  // Pass 0: every point row as runs of one label.
  FindRuns();
  // Pass 1: the active cubes of each row, classified; per row, while its cubes are hot: dual
  // vertices, decomposed cubes, tetrahedron vertices.
  std::vector<std::array<int64_t, 3>> rowSums;
  if (!this->ClassifyCubes(progress, rowSums))
  {
    return false;
  }
  // Pass 2: the cubes' dual vertices numbered.
  this->NumberCubeVertices(rowSums);
  // Passes 3 and 4: vertex positions, then triangles.
  if (!PlaceVertices(indexToWorld, progress, storage) || !CountBlocks())
  {
    return false;
  }
  this->Stats.Points = this->NumCubeVerts + this->NumExtra;
  this->Stats.Triangles = this->NumTris;
  return true;
}

//------------------------------------------------------------------------------
template <typename T>
double DualContouring<T>::CentreWeight(int i, int j, int k) const
{
  double sum = 0;
  for (int n = 0; n < 8; ++n)
  {
    const int64_t p =
      PointIndex(i + CornerOffset[n][0], j + CornerOffset[n][1], k + CornerOffset[n][2]);
    sum += this->G.Signed ? this->G.Signed[p] : Weight(p);
  }
  return this->G.Signed ? std::fabs(sum / 8.0) : sum / 8.0;
}

template <typename T>
void DualContouring<T>::Crossing(
  const double p[3], double wp, const double q[3], double wq, double out[3]) const
{
  double t = (wp + wq) > 1e-20 ? wp / (wp + wq) : 0.5;
  t = std::min(0.99, std::max(0.01, t));
  for (int a = 0; a < 3; ++a)
  {
    out[a] = p[a] + t * (q[a] - p[a]);
  }
}

//------------------------------------------------------------------------------
template <typename T>
void DualContouring<T>::AddCubeCells(int64_t c, int i, int j, int k, const int* corners,
  int nCorners, const double P[3], const double U[3], const double W[3], Ring* ring) const
{
  const Cube& cube = this->Cubes[c];
  const double o[3] = { double(i) + this->G.Offset[0], double(j) + this->G.Offset[1],
    double(k) + this->G.Offset[2] };
  auto angleOf = [&](const double ref[3])
  {
    const double r[3] = { ref[0] - P[0], ref[1] - P[1], ref[2] - P[2] };
    return dc_detail::PseudoAngle(
      r[0] * W[0] + r[1] * W[1] + r[2] * W[2], r[0] * U[0] + r[1] * U[1] + r[2] * U[2]);
  };
  if (cube.Kind == 1)
  {
    const double ref[3] = { o[0] + 0.5, o[1] + 0.5, o[2] + 0.5 };
    ring->Ids[ring->N] = this->VertOffset[c];
    ring->Angle[ring->N++] = angleOf(ref);
    return;
  }
  int local = 0;
  for (int t = 0; t < 12; ++t)
  {
    if (!(cube.TetMask & (1u << t)))
    {
      continue;
    }
    int tc[3];
    TetCorners(t, (cube.Diag >> (t >> 1)) & 1, tc);
    bool all = true;
    for (int n = 0; n < nCorners && all; ++n)
    {
      all = tc[0] == corners[n] || tc[1] == corners[n] || tc[2] == corners[n];
    }
    if (all)
    {
      double ref[3];
      for (int a = 0; a < 3; ++a)
      {
        ref[a] = o[a] +
          (0.5 + CornerOffset[tc[0]][a] + CornerOffset[tc[1]][a] + CornerOffset[tc[2]][a]) / 4.0;
      }
      ring->Ids[ring->N] = this->VertOffset[c] + local;
      ring->Angle[ring->N++] = angleOf(ref);
    }
    ++local;
  }
}

namespace dc_detail
{
inline void SortRing(int n, int64_t* ids, double* angle)
{
  for (int a = 1; a < n; ++a)
  {
    for (int b = a; b > 0 && angle[b] < angle[b - 1]; --b)
    {
      std::swap(angle[b], angle[b - 1]);
      std::swap(ids[b], ids[b - 1]);
    }
  }
}
}

//------------------------------------------------------------------------------
template <typename T>
int DualContouring<T>::GridEdgeRing(
  const int64_t around[8], int i, int j, int k, int axis, Ring* ring) const
{
  // The edge from corner 0 of cube (i, j, k) along +axis is inside the grid; the caller has
  // checked that it crosses. Its four cubes, in the order of a right-handed turn about +axis,
  // as indices into `around`.
  static const uint8_t cellOf[3][4] = { { 0, 2, 6, 4 }, { 0, 4, 5, 1 }, { 0, 1, 3, 2 } };
  int64_t cells[4];
  bool allSimple = true;
  for (int q = 0; q < 4; ++q)
  {
    cells[q] = around[cellOf[axis][q]];
    if (cells[q] < 0)
    {
      return 0; // outside the valid cubes (an inactive cube cannot hold a crossing edge)
    }
    allSimple = allSimple && this->Cubes[cells[q]].Kind == 1;
  }
  if (allSimple)
  {
    for (int q = 0; q < 4; ++q)
    {
      ring->Ids[q] = this->VertOffset[cells[q]];
    }
    ring->N = 4;
    return 4;
  }
  static const int next[3][2] = { { 1, 2 }, { 2, 0 }, { 0, 1 } };
  const int b = next[axis][0], c = next[axis][1]; // right-handed (axis, b, c)
  ring->N = 0;
  const double P[3] = { double(i) + this->G.Offset[0], double(j) + this->G.Offset[1],
    double(k) + this->G.Offset[2] };
  double U[3] = { 0, 0, 0 }, W[3] = { 0, 0, 0 };
  U[b] = 1;
  W[c] = 1;
  for (int q = 0; q < 4; ++q)
  {
    // Cube q's offsets from (i, j, k), and the local corner indices of the edge's two end
    // points in it.
    const int n = cellOf[axis][q];
    const int d[3] = { n & 1, (n >> 1) & 1, n >> 2 };
    const int c0 = d[0] | (d[1] << 1) | (d[2] << 2);
    const int corners[2] = { c0, c0 | (1 << axis) };
    AddCubeCells(cells[q], i - d[0], j - d[1], k - d[2], corners, 2, P, U, W, ring);
  }
  dc_detail::SortRing(ring->N, ring->Ids, ring->Angle);
  return ring->N;
}

//------------------------------------------------------------------------------
template <typename T>
int DualContouring<T>::InteriorEdgeRing(
  int64_t c, int i, int j, int k, int corner, Ring* ring) const
{
  if (!ring)
  {
    // The tetrahedra at the corner: two on each of its three faces whose diagonal holds it,
    // one on the others.
    int n = 0;
    for (int a = 0; a < 3; ++a)
    {
      const int face = 2 * a + ((corner >> a) & 1), diag = (this->Cubes[c].Diag >> face) & 1;
      n += FaceCorners[face][diag] == corner || FaceCorners[face][diag + 2] == corner ? 2 : 1;
    }
    return n;
  }
  ring->N = 0;
  const double P[3] = { double(i) + this->G.Offset[0] + 0.5, double(j) + this->G.Offset[1] + 0.5,
    double(k) + this->G.Offset[2] + 0.5 };
  const double d[3] = { CornerOffset[corner][0] - 0.5, CornerOffset[corner][1] - 0.5,
    CornerOffset[corner][2] - 0.5 };
  double U[3] = { d[1], -d[0], 0.0 }, W[3];
  dc_detail::Normalize(U);
  double dn[3] = { d[0], d[1], d[2] };
  dc_detail::Normalize(dn);
  dc_detail::Cross(dn, U, W);
  AddCubeCells(c, i, j, k, &corner, 1, P, U, W, ring);
  dc_detail::SortRing(ring->N, ring->Ids, ring->Angle);
  return ring->N;
}

//------------------------------------------------------------------------------
template <typename T>
int DualContouring<T>::DiagonalRing(
  int64_t c, int64_t rc, int i, int j, int k, int axis, int diagA, int diagB, Ring* ring) const
{
  int r[3] = { i, j, k };
  r[axis] -= 1;
  if (rc < 0 || !InRange(this->G.Valid, r[0], r[1], r[2]))
  {
    return 0;
  }
  const bool qDec = this->Cubes[c].Kind == 2, rDec = this->Cubes[rc].Kind == 2;
  const int n = (qDec ? 2 : 1) + (rDec ? 2 : 1);
  if (!ring)
  {
    return n;
  }
  ring->N = 0;
  const double P[3] = { double(i + CornerOffset[diagA][0]) + this->G.Offset[0],
    double(j + CornerOffset[diagA][1]) + this->G.Offset[1],
    double(k + CornerOffset[diagA][2]) + this->G.Offset[2] };
  double d[3], U[3] = { 0, 0, 0 }, W[3];
  for (int a = 0; a < 3; ++a)
  {
    d[a] = CornerOffset[diagB][a] - CornerOffset[diagA][a];
  }
  dc_detail::Normalize(d);
  U[axis] = 1;
  dc_detail::Cross(d, U, W);
  const int qCorners[2] = { diagA, diagB };
  const int rCorners[2] = { diagA | (1 << axis), diagB | (1 << axis) };
  AddCubeCells(c, i, j, k, qCorners, 2, P, U, W, ring);
  AddCubeCells(rc, r[0], r[1], r[2], rCorners, 2, P, U, W, ring);
  dc_detail::SortRing(ring->N, ring->Ids, ring->Angle);
  return ring->N;
}

//------------------------------------------------------------------------------
template <typename T>
void DualContouring<T>::MidPointMasks(unsigned half[3], unsigned full[3])
{
  for (int d = 0; d < 3; ++d)
  {
    half[d] = full[d] = 0;
  }
  for (int e = 0; e < 12; ++e)
  {
    for (int d = 0; d < 3; ++d)
    {
      const int o = CornerOffset[CubeEdges[e][0]][d] + CornerOffset[CubeEdges[e][1]][d];
      half[d] |= o == 1 ? 1u << e : 0u;
      full[d] |= o == 2 ? 1u << e : 0u;
    }
  }
}

template <typename T>
void DualContouring<T>::MidPointSums(const T* const rows[4], int64_t x, const unsigned half[3],
  const unsigned full[3], int& count, int sum[3])
{
  // A simple cube's crossing edges (inner corner x of its rows): their number, and per axis
  // the sum of their mid-points' offsets from corner 0, in half voxels.
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  if constexpr (sizeof(T) == 1)
  {
    // The eight corners as the bytes of one word (byte n is corner n); an edge along x, y or
    // z joins bytes 1, 2 or 4 apart. A byte of (w ^ w >> s) is non-zero where that edge
    // crosses; the sums add each crossing edge's end offsets byte-wise.
    uint16_t r[4];
    for (int q = 0; q < 4; ++q)
    {
      std::memcpy(&r[q], rows[q] + x, 2);
    }
    const uint64_t w =
      uint64_t(r[0]) | uint64_t(r[1]) << 16 | uint64_t(r[2]) << 32 | uint64_t(r[3]) << 48;
    constexpr uint64_t low7 = 0x7f7f7f7f7f7f7f7full, ones = 0x0101010101010101ull;
    auto crossing = [&](int shift, uint64_t bytes) // 1 in each byte of `bytes` that crosses
    {
      const uint64_t d = w ^ (w >> shift);
      return ((((d & low7) + low7) | d) >> 7) & bytes;
    };
    const uint64_t X = crossing(8, 0x0001000100010001ull);  // edges from corners 0, 2, 4, 6
    const uint64_t Y = crossing(16, 0x0000010100000101ull); // from corners 0, 1, 4, 5
    const uint64_t Z = crossing(32, 0x0000000001010101ull); // from corners 0, 1, 2, 3
    auto total = [&](uint64_t v) { return static_cast<int>((v * ones) >> 56); };
    count = total(X + Y + Z);
    sum[0] = total(X + 2 * ((Y & 0x0000010000000100ull) + (Z & 0x0000000001000100ull)));
    sum[1] = total(Y + 2 * ((X & 0x0001000000010000ull) + (Z & 0x0000000001010000ull)));
    sum[2] = total(Z + 2 * ((X & 0x0001000100000000ull) + (Y & 0x0000010100000000ull)));
    return;
  }
#endif
  const T cl[8] = { rows[0][x], rows[0][x + 1], rows[1][x], rows[1][x + 1], rows[2][x],
    rows[2][x + 1], rows[3][x], rows[3][x + 1] };
  unsigned mask = 0;
  for (int e = 0; e < 12; ++e)
  {
    mask |= cl[CubeEdges[e][0]] != cl[CubeEdges[e][1]] ? 1u << e : 0u;
  }
  count = dc_detail::Popcount16(mask);
  for (int d = 0; d < 3; ++d)
  {
    sum[d] = dc_detail::Popcount16(mask & half[d]) + 2 * dc_detail::Popcount16(mask & full[d]);
  }
}

//------------------------------------------------------------------------------
// Pass 3a: dual vertex positions and node types, row by row; on the way, each row's triangles
// and extra points are counted, for Fill() to write them in place. Its steps: AllocateVertices,
// then per row PlaceRow (a simple cube's one vertex: MidPointMass or CrossingPoint, with
// QEFPoint; a decomposed cube's one per tetrahedron: PlaceTetVertices).
template <typename T>
bool DualContouring<T>::PlaceVertices(
  const double m[12], ProgressSink* progress, PointStorage* storage)
{
  if (!this->AllocateVertices(storage))
  {
    return false;
  }
  // The simple cubes' mass points with mid-point crossings from a 12-bit crossing mask: per
  // axis, the edges whose mid-point is at offset 1/2 (one end at 1) or 1 (both ends at 1).
  unsigned half[3], full[3];
  MidPointMasks(half, full);
  const bool midPoints = !this->G.Weights && this->Place == Placement::MassPoint;
  this->RowTris.assign(static_cast<size_t>(this->NumRows), 0);
  this->RowExtras.assign(static_cast<size_t>(this->NumRows), 0);
  auto placeRows = [&](int64_t rb, int64_t re)
  {
    for (int64_t r = rb; r < re; ++r)
    {
      this->PlaceRow(r, m, half, full, midPoints);
    }
  };
  return RunChunked(this->NumRows, 1, 0.35, 0.6, progress, placeRows);
}

//------------------------------------------------------------------------------
template <typename T>
bool DualContouring<T>::AllocateVertices(PointStorage* storage)
{
  if (storage)
  {
    // Every extra point lies on a crossing edge whose ring holds a decomposed cube: at most
    // its 12 grid edges and 8 interior edges each (face diagonals give no fan).
    this->MaxPoints = this->NumCubeVerts + 20 * this->Stats.DecomposedCubes;
    return storage->Allocate(this->MaxPoints, this->Positions, this->VertTypes);
  }
  this->OwnPositions.Allocate(3 * this->NumCubeVerts);
  this->OwnVertTypes.Allocate(this->NumCubeVerts);
  this->MaxPoints = this->NumCubeVerts;
  this->Positions = this->OwnPositions.data();
  this->VertTypes = this->OwnVertTypes.data();
  return true;
}

//------------------------------------------------------------------------------
// The vertices of row r's cubes (numbered on the way), then the row's triangle and extra-point
// counts.
template <typename T>
void DualContouring<T>::PlaceRow(
  int64_t r, const double m[12], const unsigned half[3], const unsigned full[3], bool midPoints)
{
  const int64_t ox = this->G.Offset[0], oy = this->G.Offset[1], oz = this->G.Offset[2];
  const int j = static_cast<int>(r % this->CubeRowsY), k = static_cast<int>(r / this->CubeRowsY);
  const T* rows[4];
  this->CubeRows(j, k, rows);
  int64_t first = this->RowVertStart[r];
  for (int64_t c = this->RowStart[r]; c < this->RowStart[r + 1]; ++c)
  {
    const Cube& cube = this->Cubes[c];
    this->VertOffset[c] = first;
    first += VertexCount(cube);
    const int i = cube.X;
    const int64_t id = this->VertOffset[c];
    const uint8_t simpleType = static_cast<uint8_t>(cube.TetMask >> 12);
    if (cube.Kind == 1 && midPoints && i >= this->InLo[0] && i < this->InHi[0])
    {
      // The fast path: the crossing sums straight from the rows.
      int count, sum[3];
      MidPointSums(rows, i - this->InLo[0], half, full, count, sum);
      const double v[3] = { double(i + ox) + sum[0] / (2.0 * count),
        double(j + oy) + sum[1] / (2.0 * count), double(k + oz) + sum[2] / (2.0 * count) };
      this->SetVertex(id, m, v, simpleType);
      continue;
    }
    CubeCorners cc;
    this->Corners(rows, i, cc.Lab);
    for (int n = 0; n < 8; ++n)
    {
      cc.Pid[n] =
        PointIndex(i + CornerOffset[n][0], j + CornerOffset[n][1], k + CornerOffset[n][2]);
      cc.Pos[n][0] = double(i + CornerOffset[n][0] + ox);
      cc.Pos[n][1] = double(j + CornerOffset[n][1] + oy);
      cc.Pos[n][2] = double(k + CornerOffset[n][2] + oz);
    }
    if (cube.Kind != 1)
    {
      this->PlaceTetVertices(cube, cc, i, j, k, id, m);
      continue;
    }
    double v[3];
    if (midPoints)
      this->MidPointMass(cc, v);
    else
      this->CrossingPoint(cc, v);
    this->SetVertex(id, m, v, simpleType);
  }
  int64_t tris = 0, extras = 0;
  this->CountRow(r, tris, extras);
  this->RowTris[r] = static_cast<int32_t>(tris);
  this->RowExtras[r] = static_cast<int32_t>(extras);
}

//------------------------------------------------------------------------------
template <typename T>
void DualContouring<T>::SetVertex(int64_t id, const double m[12], const double v[3], uint8_t type)
{
  dc_detail::ToWorld(m, v, this->Positions + 3 * id);
  this->VertTypes[id] = type;
}

//------------------------------------------------------------------------------
// Mid-point crossings: the mass point is the mean of the crossing edges' mid-points.
template <typename T>
void DualContouring<T>::MidPointMass(const CubeCorners& cc, double v[3]) const
{
  int sum[3] = { 0, 0, 0 }, count = 0;
  for (int e = 0; e < 12; ++e)
  {
    const int a = CubeEdges[e][0], b = CubeEdges[e][1];
    if (cc.Lab[a] != cc.Lab[b])
    {
      for (int d = 0; d < 3; ++d)
      {
        sum[d] += CornerOffset[a][d] + CornerOffset[b][d];
      }
      ++count;
    }
  }
  for (int d = 0; d < 3; ++d)
  {
    v[d] = cc.Pos[0][d] + sum[d] / (2.0 * count);
  }
}

//------------------------------------------------------------------------------
// Weighted crossings: the mass point of the crossing points, or (QEF placement) the point
// nearest their tangent planes when it stays inside the cube.
template <typename T>
void DualContouring<T>::CrossingPoint(const CubeCorners& cc, double v[3]) const
{
  double sum[3] = { 0, 0, 0 }, x[3];
  int count = 0;
  double cross[12][3];
  int crossEdge[12];
  for (int e = 0; e < 12; ++e)
  {
    const int a = CubeEdges[e][0], b = CubeEdges[e][1];
    if (cc.Lab[a] == cc.Lab[b])
    {
      continue;
    }
    Crossing(cc.Pos[a], Weight(cc.Pid[a]), cc.Pos[b], Weight(cc.Pid[b]), x);
    for (int d = 0; d < 3; ++d)
    {
      sum[d] += x[d];
      cross[count][d] = x[d];
    }
    crossEdge[count++] = e;
  }
  const double mass[3] = { sum[0] / count, sum[1] / count, sum[2] / count };
  std::copy(mass, mass + 3, v);
  if (this->Place == Placement::QEF)
  {
    this->QEFPoint(cc, cross, crossEdge, count, mass, v);
  }
}

//------------------------------------------------------------------------------
// The regularised least-squares point of the crossings' tangent planes (normals from the
// trilinear gradient of the signed field, or of the two labels' weights), kept only inside
// the cube.
template <typename T>
void DualContouring<T>::QEFPoint(const CubeCorners& cc, const double cross[12][3],
  const int crossEdge[12], int count, const double mass[3], double v[3]) const
{
  double A[9] = { 0, 0, 0, 0, 0, 0, 0, 0, 0 }, rhs[3] = { 0, 0, 0 };
  for (int n = 0; n < count; ++n)
  {
    double nn[3];
    if (!this->CrossingNormal(cc, crossEdge[n], cross[n], nn))
    {
      continue;
    }
    const double dist = nn[0] * (cross[n][0] - mass[0]) + nn[1] * (cross[n][1] - mass[1]) +
      nn[2] * (cross[n][2] - mass[2]);
    for (int r0 = 0; r0 < 3; ++r0)
    {
      for (int c0 = 0; c0 < 3; ++c0)
      {
        A[3 * r0 + c0] += nn[r0] * nn[c0];
      }
      rhs[r0] += nn[r0] * dist;
    }
  }
  const double eps = 0.05 * count;
  A[0] += eps;
  A[4] += eps;
  A[8] += eps;
  double z[3];
  if (dc_detail::Solve3(A, rhs, z))
  {
    const double y[3] = { mass[0] + z[0], mass[1] + z[1], mass[2] + z[2] };
    const double(&pos)[8][3] = cc.Pos;
    if (y[0] >= pos[0][0] && y[0] <= pos[7][0] && y[1] >= pos[0][1] && y[1] <= pos[7][1] &&
      y[2] >= pos[0][2] && y[2] <= pos[7][2])
    {
      std::copy(y, y + 3, v);
    }
  }
}

//------------------------------------------------------------------------------
// The unit normal at crossing x of cube edge e: the trilinear gradient of the signed field, or
// of +weight on the first label's corners and -weight on the second's. False when it vanishes.
template <typename T>
bool DualContouring<T>::CrossingNormal(
  const CubeCorners& cc, int e, const double x[3], double nn[3]) const
{
  const int a = CubeEdges[e][0], b = CubeEdges[e][1];
  double val[8];
  for (int q = 0; q < 8; ++q)
  {
    if (this->G.Signed)
    {
      val[q] = this->G.Signed[cc.Pid[q]];
    }
    else
    {
      val[q] = cc.Lab[q] == cc.Lab[a] ? Weight(cc.Pid[q])
                                      : (cc.Lab[q] == cc.Lab[b] ? -Weight(cc.Pid[q]) : 0.0);
    }
  }
  const double lx = x[0] - cc.Pos[0][0], ly = x[1] - cc.Pos[0][1], lz = x[2] - cc.Pos[0][2];
  double g[3] = { 0, 0, 0 };
  for (int q = 0; q < 8; ++q)
  {
    const int qx = CornerOffset[q][0], qy = CornerOffset[q][1], qz = CornerOffset[q][2];
    const double wx = qx ? lx : 1 - lx, wy = qy ? ly : 1 - ly, wz = qz ? lz : 1 - lz;
    g[0] += val[q] * (qx ? 1 : -1) * wy * wz;
    g[1] += val[q] * (qy ? 1 : -1) * wx * wz;
    g[2] += val[q] * (qz ? 1 : -1) * wx * wy;
  }
  const double gn = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  if (gn < 1e-12)
  {
    return false;
  }
  for (int d = 0; d < 3; ++d)
  {
    nn[d] = g[d] / gn;
  }
  return true;
}

//------------------------------------------------------------------------------
// A decomposed cube: one vertex per tetrahedron of its 12 (those in TetMask), at the mean of
// the tetrahedron's crossing points, numbered from `id`.
template <typename T>
void DualContouring<T>::PlaceTetVertices(
  const Cube& cube, const CubeCorners& cc, int i, int j, int k, int64_t id, const double m[12])
{
  const T lc = CentreLabel(this->G, cc.Lab, i, j, k);
  const double wc = CentreWeight(i, j, k);
  const double pc[3] = { cc.Pos[0][0] + 0.5, cc.Pos[0][1] + 0.5, cc.Pos[0][2] + 0.5 };
  for (int t = 0; t < 12; ++t)
  {
    if (!(cube.TetMask & (1u << t)))
    {
      continue;
    }
    int tc[3];
    TetCorners(t, (cube.Diag >> (t >> 1)) & 1, tc);
    const T tl[4] = { lc, cc.Lab[tc[0]], cc.Lab[tc[1]], cc.Lab[tc[2]] };
    const double* tp[4] = { pc, cc.Pos[tc[0]], cc.Pos[tc[1]], cc.Pos[tc[2]] };
    const double tw[4] = { wc, Weight(cc.Pid[tc[0]]), Weight(cc.Pid[tc[1]]),
      Weight(cc.Pid[tc[2]]) };
    double sum[3] = { 0, 0, 0 }, x[3];
    int count = 0;
    for (int a = 0; a < 4; ++a)
    {
      for (int b = a + 1; b < 4; ++b)
      {
        if (tl[a] != tl[b])
        {
          Crossing(tp[a], tw[a], tp[b], tw[b], x);
          sum[0] += x[0];
          sum[1] += x[1];
          sum[2] += x[2];
          ++count;
        }
      }
    }
    const double v[3] = { sum[0] / count, sum[1] / count, sum[2] / count };
    this->SetVertex(id, m, v, static_cast<uint8_t>(dc_detail::DistinctCount(tl, 4)));
    ++id;
  }
}

template <typename T>
bool DualContouring<T>::CountBlocks()
{
  // Each block's first triangle and extra point: prefix sums of the rows' counts.
  const int64_t numBlocks = (this->NumRows + RowsPerBlock - 1) / RowsPerBlock;
  this->BlockTri.assign(static_cast<size_t>(numBlocks + 1), 0);
  this->BlockExtra.assign(static_cast<size_t>(numBlocks + 1), 0);
  int64_t tris = 0, extras = 0;
  for (int64_t r = 0; r < this->NumRows; ++r)
  {
    if (r % RowsPerBlock == 0)
    {
      this->BlockTri[r / RowsPerBlock] = tris;
      this->BlockExtra[r / RowsPerBlock] = extras;
    }
    tris += this->RowTris[r];
    extras += this->RowExtras[r];
  }
  this->BlockTri[numBlocks] = this->NumTris = tris;
  this->BlockExtra[numBlocks] = this->NumExtra = extras;
  this->RowTris = std::vector<int32_t>();
  this->RowExtras = std::vector<int32_t>();
  // The room a PointStorage gave holds every extra point by construction (PlaceVertices).
  return this->Positions == this->OwnPositions.data() ||
    this->NumCubeVerts + this->NumExtra <= this->MaxPoints;
}

namespace dc_detail
{
/// The triangles and extra points of a polygon of n cells (EmitPolygon).
inline void CountPolygon(int n, int64_t& tris, int64_t& extras)
{
  tris += n == 3 ? 1 : n == 4 ? 2 : n;
  extras += n > 4 ? 1 : 0;
}
}

template <typename T>
typename DualContouring<T>::DecomposedNear DualContouring<T>::DecomposedAround(
  int64_t r, int j, int k) const
{
  // Rows (j, k), (j - 1, k), (j, k - 1), (j - 1, k - 1).
  const int64_t cy = this->CubeRowsY;
  const int64_t rows[4] = { r, j > 0 ? r - 1 : -1, k > 0 ? r - cy : -1,
    j > 0 && k > 0 ? r - cy - 1 : -1 };
  DecomposedNear near;
  for (int q = 0; q < 4; ++q)
  {
    near.X[q] = near.E[q] = this->DecX.data();
    if (rows[q] >= 0)
    {
      near.X[q] += this->RowDecStart[rows[q]];
      near.E[q] += this->RowDecStart[rows[q] + 1];
    }
  }
  near.Advance();
  return near;
}

template <typename T>
void DualContouring<T>::CountRow(int64_t r, int64_t& tris, int64_t& extras) const
{
  // What EmitRow() will write, without its rings. A grid edge's ring holds one cell per simple
  // cube around it and two per decomposed one (the tetrahedra on its two faces): a quad unless
  // a decomposed cube is among the four. Only cubes with a decomposed cube at x - 1 or x in
  // this row or the rows below look further: interior edges, face diagonals.
  const int* own = this->G.Owned;
  const int* val = this->G.Valid;
  const int j = static_cast<int>(r % this->CubeRowsY), k = static_cast<int>(r / this->CubeRowsY);
  if (this->RowStart[r] == this->RowStart[r + 1] || j < std::max(own[2], val[2]) ||
    j > std::min(own[3], val[3]) || k < std::max(own[4], val[4]) || k > std::min(own[5], val[5]))
  {
    return;
  }
  DecomposedNear near = this->DecomposedAround(r, j, k);
  const int ilo = std::max(own[0], val[0]), ihi = std::min(own[1], val[1]);
  const bool jIn = j - 1 >= val[2], kIn = k - 1 >= val[4];
  const T* rows[4];
  this->CubeRows(j, k, rows);
  int64_t quads = 0;
  for (int64_t c = this->RowStart[r]; c < this->RowStart[r + 1]; ++c)
  {
    const int i = this->Cubes[c].X;
    if (i < ilo || i > ihi)
    {
      continue;
    }
    T low[4];
    this->LowCorners(rows, i, low);
    const bool iIn = i - 1 >= val[0];
    const bool e[3] = { low[0] != low[1] && jIn && kIn, low[0] != low[2] && iIn && kIn,
      low[0] != low[3] && iIn && jIn };
    bool dec[4][2];
    if (!near.At(i, dec))
    {
      quads += int(e[0]) + int(e[1]) + int(e[2]);
      continue;
    }
    // The four cubes around the edges along x, y and z (cellOf in GridEdgeRing).
    const int d[3] = { dec[0][1] + dec[1][1] + dec[2][1] + dec[3][1],
      dec[0][1] + dec[2][1] + dec[2][0] + dec[0][0],
      dec[0][1] + dec[0][0] + dec[1][0] + dec[1][1] };
    for (int a = 0; a < 3; ++a)
    {
      if (e[a])
      {
        dc_detail::CountPolygon(4 + d[a], tris, extras);
      }
    }
    this->CountCubeExtras(c, i, j, k, rows, dec[0][1], { dec[0][0], dec[1][1], dec[2][1] },
      { iIn, jIn, kIn }, tris, extras);
  }
  tris += 2 * quads;
}

template <typename T>
void DualContouring<T>::CountCubeExtras(int64_t c, int i, int j, int k, const T* const rows[4],
  bool self, std::array<bool, 3> lower, std::array<bool, 3> lowerValid, int64_t& tris,
  int64_t& extras) const
{
  // A decomposed cube's interior edges (to every corner of another label than its centre's;
  // every tetrahedron there is active), and the face diagonals of its three low faces where
  // it or the cube below is decomposed (EmitDiagonals).
  if (!self && !lower[0] && !lower[1] && !lower[2])
  {
    return;
  }
  T L[8];
  this->Corners(rows, i, L);
  if (self)
  {
    const T lc = CentreLabel(this->G, L, i, j, k);
    for (int u = 0; u < 8; ++u)
    {
      if (L[u] != lc)
      {
        dc_detail::CountPolygon(this->InteriorEdgeRing(c, i, j, k, u, nullptr), tris, extras);
      }
    }
  }
  for (int axis = 0; axis < 3; ++axis)
  {
    if ((!self && !lower[axis]) || !lowerValid[axis])
    {
      continue;
    }
    const int face = 2 * axis;
    const int diag = FaceDiagonal(this->G, L, i, j, k, face);
    if (L[FaceCorners[face][diag]] != L[FaceCorners[face][diag + 2]])
    {
      dc_detail::CountPolygon((self ? 2 : 1) + (lower[axis] ? 2 : 1), tris, extras);
    }
  }
}

template <typename T>
template <typename I>
bool DualContouring<T>::EmitCube(
  Writer<I>& out, CubeAt& at, Neighbours& nb, bool diagonals, const double m[12], Ring& ring) const
{
  this->LowCorners(at.Rows, at.I, at.Low);
  // The neighbours serve the cube's own grid edges and face diagonals only; a cube without
  // either (most of them own no crossing edge) skips the lookup, and the cursors catch up.
  const bool ownEdges = at.Low[0] != at.Low[1] || at.Low[0] != at.Low[2] || at.Low[0] != at.Low[3];
  const bool decomposed = this->Cubes[at.C].Kind == 2;
  if (!ownEdges && !diagonals && !decomposed)
  {
    return false;
  }
  if (ownEdges || diagonals)
  {
    nb.Around(at.C, at.I, this->G.Valid[0], at.Around);
  }
  if (ownEdges)
  {
    this->EmitGridEdges(out, at, m, ring);
  }
  if (decomposed)
  {
    this->EmitInteriorEdges(out, at, m, ring);
  }
  if (diagonals)
  {
    this->EmitDiagonals(out, at, m, ring);
  }
  return true;
}

template <typename T>
template <typename I>
void DualContouring<T>::EmitRow(int64_t r, const double m[12], Ring& ring, Writer<I>& out) const
{
  const int* own = this->G.Owned;
  const int* val = this->G.Valid;
  const int j = static_cast<int>(r % this->CubeRowsY), k = static_cast<int>(r / this->CubeRowsY);
  if (this->RowStart[r] == this->RowStart[r + 1] || j < std::max(own[2], val[2]) ||
    j > std::min(own[3], val[3]) || k < std::max(own[4], val[4]) || k > std::min(own[5], val[5]))
  {
    return; // no cube, or the row is outside what this piece emits
  }
  // Face diagonals cross only where this row or a row below holds a decomposed cube.
  const int64_t cy = this->CubeRowsY;
  const bool diagonals = this->RowDecomposed(r) || (j > 0 && this->RowDecomposed(r - 1)) ||
    (k > 0 && this->RowDecomposed(r - cy));
  const int ilo = std::max(own[0], val[0]), ihi = std::min(own[1], val[1]);
  Neighbours nb = RowNeighbours(r, j, k);
  const T* rows[4];
  this->CubeRows(j, k, rows);
  // A cube's triangles are 1024 * its index in the id space + 0..1023, its extra points
  // 16 * (the space's cubes + its index) + 0..15.
  const GlobalIdSpace* space = out.Space;
  const int64_t rowBase = !space ? 0
                                 : this->G.Offset[0] - space->Lo[0] +
      space->Dims[0] *
        (j + this->G.Offset[1] - space->Lo[1] +
          space->Dims[1] * (k + this->G.Offset[2] - space->Lo[2]));
  const int64_t extraIds = space ? 16 * space->Dims[0] * space->Dims[1] * space->Dims[2] : 0;
  for (int64_t c = this->RowStart[r]; c < this->RowStart[r + 1]; ++c)
  {
    const int i = this->Cubes[c].X;
    if (i < ilo || i > ihi)
    {
      continue;
    }
    const int64_t trisBefore = out.Tri, extrasBefore = out.Extra;
    CubeAt at; // Low and Around are filled by EmitCube (zeroing them cost 2 %)
    at.Set(c, r, i, j, k, rows);
    if (!this->EmitCube(out, at, nb, diagonals, m, ring) || !space)
    {
      continue;
    }
    const int64_t cube = rowBase + i;
    for (int64_t t = trisBefore; out.CellIds && t < out.Tri; ++t)
    {
      out.CellIds[t] = 1024 * cube + (t - trisBefore);
    }
    for (int64_t x = extrasBefore; out.GlobalIds && x < out.Extra; ++x)
    {
      out.GlobalIds[x] = extraIds + 16 * cube + (x - extrasBefore);
    }
  }
}

template <typename T>
template <typename I>
void DualContouring<T>::EmitGridEdges(
  Writer<I>& out, const CubeAt& at, const double m[12], Ring& ring) const
{
  // The cube's own grid edges: from its lowest corner along +x, +y, +z.
  const int i = at.I, j = at.J, k = at.K;
  for (int axis = 0; axis < 3; ++axis)
  {
    const T l0 = at.Low[0], lq = at.Low[axis + 1];
    if (l0 == lq || GridEdgeRing(at.Around, i, j, k, axis, &ring) == 0)
    {
      continue;
    }
    auto crossing = [&](double x[3])
    {
      const int64_t strides[3] = { 1, this->Nx, this->Nx * this->Ny };
      const int64_t p0 = PointIndex(i, j, k);
      const double P[3] = { double(i + this->G.Offset[0]), double(j + this->G.Offset[1]),
        double(k + this->G.Offset[2]) };
      const double Q[3] = { P[0] + (axis == 0), P[1] + (axis == 1), P[2] + (axis == 2) };
      Crossing(P, Weight(p0), Q, Weight(p0 + strides[axis]), x);
    };
    this->EmitPolygon(out, ring, l0, lq, crossing, m);
  }
}

template <typename T>
template <typename I>
void DualContouring<T>::EmitInteriorEdges(
  Writer<I>& out, const CubeAt& at, const double m[12], Ring& ring) const
{
  // A decomposed cube's edges from its centre to every corner of another label.
  const int i = at.I, j = at.J, k = at.K;
  T c[8];
  this->Corners(at.Rows, i, c);
  const T lc = CentreLabel(this->G, c, i, j, k);
  for (int u = 0; u < 8; ++u)
  {
    if (c[u] == lc)
    {
      continue;
    }
    InteriorEdgeRing(at.C, i, j, k, u, &ring);
    auto crossing = [&](double x[3])
    {
      const double P[3] = { double(i + this->G.Offset[0]) + 0.5,
        double(j + this->G.Offset[1]) + 0.5, double(k + this->G.Offset[2]) + 0.5 };
      const double Q[3] = { double(i + CornerOffset[u][0] + this->G.Offset[0]),
        double(j + CornerOffset[u][1] + this->G.Offset[1]),
        double(k + CornerOffset[u][2] + this->G.Offset[2]) };
      const int64_t qq =
        PointIndex(i + CornerOffset[u][0], j + CornerOffset[u][1], k + CornerOffset[u][2]);
      Crossing(P, CentreWeight(i, j, k), Q, Weight(qq), x);
    };
    this->EmitPolygon(out, ring, lc, c[u], crossing, m);
  }
}

template <typename T>
template <typename I>
void DualContouring<T>::EmitDiagonals(
  Writer<I>& out, const CubeAt& at, const double m[12], Ring& ring) const
{
  // A face diagonal crossing is emitted where a cube or the one below it is decomposed; a
  // simple cube whose row below holds no decomposed cube has none there.
  const int i = at.I, j = at.J, k = at.K;
  const int64_t c = at.C, r = at.Row;
  const Cube& cube = this->Cubes[c];
  const bool below[3] = { cube.Kind == 2 || (c > this->RowStart[r] && this->Cubes[c - 1].Kind == 2),
    cube.Kind == 2 || (j > 0 && this->RowDecomposed(r - 1)),
    cube.Kind == 2 || (k > 0 && this->RowDecomposed(r - this->CubeRowsY)) };
  T L[8];
  bool haveCorners = false;
  for (int axis = 0; axis < 3; ++axis)
  {
    if (!below[axis])
    {
      continue;
    }
    const int64_t rc = at.Around[1 << axis];
    if (rc < 0 || (cube.Kind == 1 && this->Cubes[rc].Kind == 1))
    {
      continue;
    }
    if (!haveCorners)
    {
      this->Corners(at.Rows, i, L);
      haveCorners = true;
    }
    const int face = 2 * axis;
    const int diag = FaceDiagonal(this->G, L, i, j, k, face);
    const int a = FaceCorners[face][diag], b = FaceCorners[face][diag + 2];
    if (L[a] == L[b] || DiagonalRing(c, rc, i, j, k, axis, a, b, &ring) == 0)
    {
      continue;
    }
    auto crossing = [&](double x[3])
    {
      double P[3], Q[3];
      for (int d = 0; d < 3; ++d)
      {
        P[d] = double(CornerOffset[a][d] + this->G.Offset[d]) + (d == 0 ? i : d == 1 ? j : k);
        Q[d] = double(CornerOffset[b][d] + this->G.Offset[d]) + (d == 0 ? i : d == 1 ? j : k);
      }
      const int64_t pa =
        PointIndex(i + CornerOffset[a][0], j + CornerOffset[a][1], k + CornerOffset[a][2]);
      const int64_t pb =
        PointIndex(i + CornerOffset[b][0], j + CornerOffset[b][1], k + CornerOffset[b][2]);
      Crossing(P, Weight(pa), Q, Weight(pb), x);
    };
    this->EmitPolygon(out, ring, L[a], L[b], crossing, m);
  }
}

template <typename T>
template <typename C, typename I>
void DualContouring<T>::EmitPolygon(
  Writer<I>& out, Ring& ring, T lP, T lQ, const C& crossing, const double m[12]) const
{
  // The polygon `ring` dual to the crossing edge P->Q (global index coordinates), oriented
  // by the label pair's order: a triangle, a quad cut along its shorter diagonal, or a fan
  // around an extra point on the crossing edge.
  T l0, l1;
  OrderPair(lP, lQ, this->G.Background, l0, l1);
  const int n = ring.N;
  const int nt = n == 3 ? 1 : n == 4 ? 2 : n;
  if (out.Tri + nt > out.TriEnd || (n > 4 && out.Extra >= out.ExtraEnd))
  {
    out.Overflow = true; // the count missed this polygon
    return;
  }
  if (lP != l0)
  {
    std::reverse(ring.Ids, ring.Ids + n);
  }
  // Stored through local pointers: with byte labels every store may alias the writer's own
  // members, which would reload them after each element.
  I* tri = out.Tris + 3 * out.Tri;
  T* lab = out.Labels + 2 * out.Tri;
  int t = 0;
  auto put = [&](int64_t a, int64_t b, int64_t cc)
  {
    tri[3 * t] = static_cast<I>(a);
    tri[3 * t + 1] = static_cast<I>(b);
    tri[3 * t + 2] = static_cast<I>(cc);
    ++t;
  };
  const int64_t* v = ring.Ids;
  if (n == 3)
  {
    put(v[0], v[1], v[2]);
  }
  else if (n == 4)
  {
    const float* pos = this->Positions;
    auto d2 = [&](int64_t a, int64_t b)
    {
      double s = 0;
      for (int d = 0; d < 3; ++d)
      {
        const double e = double(pos[3 * a + d]) - double(pos[3 * b + d]);
        s += e * e;
      }
      return s;
    };
    if (d2(v[0], v[2]) <= d2(v[1], v[3]))
    {
      put(v[0], v[1], v[2]);
      put(v[0], v[2], v[3]);
    }
    else
    {
      put(v[1], v[2], v[3]);
      put(v[1], v[3], v[0]);
    }
  }
  else
  {
    // An extra point on the crossing edge, after the cube vertices.
    double x[3];
    crossing(x);
    const int64_t extra = out.Extra++;
    dc_detail::ToWorld(m, x, out.Points + 3 * extra);
    out.NodeTypes[extra] = 2;
    for (int a = 0; a < n; ++a)
    {
      put(extra, v[a], v[(a + 1) % n]);
    }
  }
  for (int u = 0; u < nt; ++u)
  {
    lab[2 * u] = l0;
    lab[2 * u + 1] = l1;
  }
  out.Tri += nt;
}

template <typename T>
void DualContouring<T>::FillBlockIds(
  int64_t r0, int64_t r1, const GlobalIdSpace& space, int64_t* globalIds) const
{
  // A cube's vertices are 16 * (its index in the id space) + 0..15.
  const int64_t ox = this->G.Offset[0], oy = this->G.Offset[1], oz = this->G.Offset[2];
  // Through local pointers: every int64_t id stored may alias the members' own int64_t data,
  // which would reload them after each store.
  const int64_t* rowStart = this->RowStart.data();
  const int64_t* vertOffset = this->VertOffset.data();
  const Cube* cubes = this->Cubes.data();
  for (int64_t r = r0; r < r1; ++r)
  {
    const int64_t j = r % this->CubeRowsY + oy - space.Lo[1];
    const int64_t k = r / this->CubeRowsY + oz - space.Lo[2];
    const int64_t base = ox - space.Lo[0] + space.Dims[0] * (j + space.Dims[1] * k);
    const int64_t ce = rowStart[r + 1];
    int64_t v = vertOffset[rowStart[r]];
    for (int64_t c = rowStart[r]; c < ce; ++c)
    {
      const int64_t first = 16 * (base + cubes[c].X) - v, ve = vertOffset[c + 1];
      for (; v < ve; ++v)
      {
        globalIds[v] = first + v;
      }
    }
  }
}

template <typename T>
template <typename I>
bool DualContouring<T>::FillBlockTriangles(int64_t b, int64_t r0, int64_t r1, const double m[12],
  Writer<I> out, bool reverse, I* offsets) const
{
  // The block's triangles, labels, extra points and their ids, then its cell-array offsets;
  // false when its count was wrong.
  out.Tri = this->BlockTri[b];
  out.TriEnd = this->BlockTri[b + 1];
  out.Extra = this->NumCubeVerts + this->BlockExtra[b];
  out.ExtraEnd = this->NumCubeVerts + this->BlockExtra[b + 1];
  Ring ring;
  for (int64_t r = r0; r < r1 && !out.Overflow; ++r)
  {
    this->EmitRow(r, m, ring, out);
  }
  for (int64_t t = this->BlockTri[b]; reverse && t < out.Tri; ++t)
  {
    std::swap(out.Tris[3 * t + 1], out.Tris[3 * t + 2]);
  }
  for (int64_t t = this->BlockTri[b]; offsets && t < out.Tri; ++t)
  {
    offsets[t] = static_cast<I>(3 * t);
  }
  return !out.Overflow && out.Tri == out.TriEnd && out.Extra == out.ExtraEnd;
}

template <typename T>
template <typename I>
int64_t DualContouring<T>::Fill(float* points, I* tris, T* labels, uint8_t* nodeTypes,
  ProgressSink* progress, int64_t* globalIds, const GlobalIdSpace* space, int64_t* cellIds,
  bool reverse, I* offsets)
{
  // Pass 4: per block of cube rows, its vertices (unless they were placed in the output) and
  // their global ids, then its triangles written in place.
  const bool ids = space && (globalIds || cellIds);
  const bool copyVerts = points != this->Positions || nodeTypes != this->VertTypes;
  const int64_t numBlocks = static_cast<int64_t>(this->BlockTri.size()) - 1;
  Writer<I> writer;
  writer.Tris = tris;
  writer.Labels = labels;
  writer.Points = points;
  writer.NodeTypes = nodeTypes;
  writer.Space = ids ? space : nullptr;
  writer.GlobalIds = ids ? globalIds : nullptr;
  writer.CellIds = ids ? cellIds : nullptr;
  std::atomic<bool> wrong(false);
  auto fillBlocks = [&](int64_t bb, int64_t be)
  {
    for (int64_t b = bb; b < be; ++b)
    {
      const int64_t r0 = b * RowsPerBlock, r1 = std::min(this->NumRows, r0 + RowsPerBlock);
      if (copyVerts)
      {
        const int64_t v0 = this->VertOffset[this->RowStart[r0]];
        const int64_t v1 = this->VertOffset[this->RowStart[r1]];
        std::copy(this->Positions + 3 * v0, this->Positions + 3 * v1, points + 3 * v0);
        std::copy(this->VertTypes + v0, this->VertTypes + v1, nodeTypes + v0);
      }
      if (ids && globalIds)
      {
        this->FillBlockIds(r0, r1, *space, globalIds);
      }
      if (!this->FillBlockTriangles(b, r0, r1, this->World, writer, reverse, offsets))
      {
        wrong = true;
      }
    }
  };
  if (numBlocks > 0 && !RunChunked(numBlocks, RowsPerBlock, 0.6, 0.9, progress, fillBlocks))
  {
    return -1;
  }
  if (wrong)
  {
    this->Miscounted = true;
    return -1;
  }
  if (offsets)
  {
    offsets[this->NumTris] = static_cast<I>(3 * this->NumTris);
  }
  if (progress && !progress->Report(0.95))
  {
    return -1;
  }

  // Drop points that no emitted triangle uses (piece mode, or no padding).
  const int64_t numPts = this->OwnsWholeGrid()
    ? this->NumCubeVerts + this->NumExtra
    : this->DropUnusedPoints(points, tris, nodeTypes, globalIds, space);
  if (progress)
  {
    progress->Report(1.0);
  }
  return numPts;
}

template <typename T>
bool DualContouring<T>::OwnsWholeGrid() const
{
  bool full = true;
  for (int a = 0; a < 3; ++a)
  {
    const int hi = this->G.Dims[a] - 2;
    full = full && this->G.Owned[2 * a] <= 0 && this->G.Owned[2 * a + 1] >= hi &&
      this->G.Valid[2 * a] <= 0 && this->G.Valid[2 * a + 1] >= hi;
  }
  return full;
}

template <typename T>
template <typename I>
int64_t DualContouring<T>::DropUnusedPoints(
  float* points, I* tris, uint8_t* nodeTypes, int64_t* globalIds, const GlobalIdSpace* space) const
{
  const int64_t numPts = this->NumCubeVerts + this->NumExtra;
  std::vector<int64_t> map(numPts, -1);
  for (int64_t t = 0; t < 3 * this->NumTris; ++t)
  {
    map[tris[t]] = 0;
  }
  int64_t used = 0;
  for (int64_t p = 0; p < numPts; ++p)
  {
    if (map[p] == 0)
    {
      map[p] = used++;
    }
  }
  if (used == numPts)
  {
    return used;
  }
  for (int64_t p = 0; p < numPts; ++p)
  {
    if (map[p] >= 0 && map[p] != p)
    {
      std::copy(points + 3 * p, points + 3 * p + 3, points + 3 * map[p]);
      nodeTypes[map[p]] = nodeTypes[p];
      if (globalIds && space)
      {
        globalIds[map[p]] = globalIds[p];
      }
    }
  }
  for (int64_t t = 0; t < 3 * this->NumTris; ++t)
  {
    tris[t] = static_cast<I>(map[tris[t]]);
  }
  return used;
}
}
