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
void DualContouring<T>::FindRuns()
{
  const int64_t rows = this->Ny * this->Nz, nx = this->Nx, lo = this->InLo[0], hi = this->InHi[0];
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
        GrowBuffer<int32_t>& x = xs[c];
        GrowBuffer<T>& v = vs[c];
        const int64_t re = std::min(rows, (c + 1) * RowsPerChunk);
        for (int64_t r = c * RowsPerChunk; r < re; ++r)
        {
          const size_t before = x.size();
          x.Reserve(static_cast<size_t>(nx)); // at most one run per point
          v.Reserve(static_cast<size_t>(nx));
          // The runs of samples seg[0, n), which are points x0.. of the row; a first run that
          // continues the row's last one (across a virtual pad's edge) extends it.
          auto scan = [&](const T* seg, int64_t x0, int64_t n)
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
          };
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
            scan(row, lo, hi - lo + 1);
            if (hi + 1 < nx && v[v.size() - 1] != bg)
            {
              x.Put(static_cast<int32_t>(hi + 1)); // the pad after them
              v.Put(bg);
            }
          }
          this->RowRuns[r + 1] = static_cast<int64_t>(x.size() - before);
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
bool DualContouring<T>::Build(const LabelGrid<T>& grid, Placement placement,
  const double indexToWorld[12], ProgressSink* progress, PointStorage* storage)
{
  this->G = grid;
  this->Place = placement;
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
  if (this->Nx < 2 || this->Ny < 2 || this->Nz < 2)
  {
    this->RowStart.assign(1, 0);
    return true;
  }
  this->CubeRowsY = this->Ny - 1;
  this->NumRows = (this->Ny - 1) * (this->Nz - 1);

  // Pass 0: every point row as runs of one label.
  FindRuns();

  // Pass 1: the active cubes of each row, classified, into the buffer of its fixed block of
  // rows (so the order does not depend on the thread count), then concatenated.
  constexpr int64_t RowsPerPart = 64;
  const int64_t numParts = (this->NumRows + RowsPerPart - 1) / RowsPerPart;
  std::vector<GrowBuffer<Cube>> parts(numParts);
  std::vector<int64_t> counts(this->NumRows + 1, 0);
  // Per row, while its cubes are hot: dual vertices, decomposed cubes, tetrahedron vertices.
  std::vector<std::array<int64_t, 3>> rowSums(this->NumRows + 1);
  this->RowDecomposed.assign(this->NumRows, 0);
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
              this->RowDecomposed[r] = sum[1] > 0 ? 1 : 0;
              buffer.Size += static_cast<size_t>(counts[r]);
            }
          }
        }))
  {
    return false;
  }
  this->RowStart.assign(this->NumRows + 1, 0);
  for (int64_t r = 0; r < this->NumRows; ++r)
  {
    this->RowStart[r + 1] = this->RowStart[r] + counts[r];
  }
  const int64_t numCubes = this->RowStart[this->NumRows];
  this->Cubes.Allocate(numCubes);
  vtkSMPTools::For(0, numParts,
    [&](int64_t b, int64_t e)
    {
      for (int64_t part = b; part < e; ++part)
      {
        std::copy(parts[part].begin(), parts[part].end(),
          this->Cubes.data() + this->RowStart[part * RowsPerPart]);
      }
    });
  parts.clear();

  // Pass 2: a prefix sum of the rows' dual vertices (counted during pass 1) numbers them; each
  // row's cubes are numbered from there in pass 3, while they are hot.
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
  // Passes 3 and 4: vertex positions, then triangles.
  if (!PlaceVertices(indexToWorld, progress, storage) || !EmitTriangles(indexToWorld, progress))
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
  const Cube& cube = this->Cubes[c];
  int n = 0;
  for (int t = 0; t < 12; ++t)
  {
    int tc[3];
    TetCorners(t, (cube.Diag >> (t >> 1)) & 1, tc);
    n += (tc[0] == corner || tc[1] == corner || tc[2] == corner) ? 1 : 0;
  }
  if (!ring)
  {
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
template <typename T>
bool DualContouring<T>::PlaceVertices(
  const double m[12], ProgressSink* progress, PointStorage* storage)
{
  const int64_t ox = this->G.Offset[0], oy = this->G.Offset[1], oz = this->G.Offset[2];
  if (storage)
  {
    // Every extra point lies on a crossing edge whose ring holds a decomposed cube: at most
    // its 12 grid edges and 8 interior edges each (face diagonals give no fan).
    this->MaxPoints = this->NumCubeVerts + 20 * this->Stats.DecomposedCubes;
    if (!storage->Allocate(this->MaxPoints, this->Positions, this->VertTypes))
    {
      return false;
    }
  }
  else
  {
    this->OwnPositions.Allocate(3 * this->NumCubeVerts);
    this->OwnVertTypes.Allocate(this->NumCubeVerts);
    this->MaxPoints = this->NumCubeVerts;
    this->Positions = this->OwnPositions.data();
    this->VertTypes = this->OwnVertTypes.data();
  }
  // Pass 3a: dual vertex positions and node types.
  // The simple cubes' mass points with mid-point crossings from a 12-bit crossing mask: per
  // axis, the edges whose mid-point is at offset 1/2 (one end at 1) or 1 (both ends at 1).
  unsigned half[3], full[3];
  MidPointMasks(half, full);
  const bool midPoints = !this->G.Weights && this->Place == Placement::MassPoint;
  auto placeRows = [&](int64_t rb, int64_t re)
  {
    for (int64_t r = rb; r < re; ++r)
    {
      const int j = static_cast<int>(r % this->CubeRowsY),
                k = static_cast<int>(r / this->CubeRowsY);
      const T* rows[4];
      this->CubeRows(j, k, rows);
      int64_t first = this->RowVertStart[r]; // numbers the row's cubes' vertices on the way
      for (int64_t c = this->RowStart[r]; c < this->RowStart[r + 1]; ++c)
      {
        const Cube& cube = this->Cubes[c];
        this->VertOffset[c] = first;
        first += VertexCount(cube);
        const int i = cube.X;
        const int64_t x = i - this->InLo[0];
        if (cube.Kind == 1 && midPoints && i >= this->InLo[0] && i < this->InHi[0])
        {
          int count, sum[3];
          MidPointSums(rows, x, half, full, count, sum);
          const double v[3] = { double(i + ox) + sum[0] / (2.0 * count),
            double(j + oy) + sum[1] / (2.0 * count), double(k + oz) + sum[2] / (2.0 * count) };
          const int64_t id = this->VertOffset[c];
          dc_detail::ToWorld(m, v, this->Positions + 3 * id);
          this->VertTypes[id] = static_cast<uint8_t>(cube.TetMask >> 12);
          continue;
        }
        T lab[8];
        this->Corners(rows, i, lab);
        int64_t pid[8];
        double pos[8][3];
        for (int n = 0; n < 8; ++n)
        {
          pid[n] =
            PointIndex(i + CornerOffset[n][0], j + CornerOffset[n][1], k + CornerOffset[n][2]);
          pos[n][0] = double(i + CornerOffset[n][0] + ox);
          pos[n][1] = double(j + CornerOffset[n][1] + oy);
          pos[n][2] = double(k + CornerOffset[n][2] + oz);
        }
        if (cube.Kind == 1 && !this->G.Weights && this->Place == Placement::MassPoint)
        {
          // Mid-point crossings: the mass point is the mean of the crossing edges' mid-points.
          int sum[3] = { 0, 0, 0 }, count = 0;
          for (int e = 0; e < 12; ++e)
          {
            const int a = CubeEdges[e][0], b = CubeEdges[e][1];
            if (lab[a] != lab[b])
            {
              for (int d = 0; d < 3; ++d)
              {
                sum[d] += CornerOffset[a][d] + CornerOffset[b][d];
              }
              ++count;
            }
          }
          const double v[3] = { pos[0][0] + sum[0] / (2.0 * count),
            pos[0][1] + sum[1] / (2.0 * count), pos[0][2] + sum[2] / (2.0 * count) };
          const int64_t id = this->VertOffset[c];
          dc_detail::ToWorld(m, v, this->Positions + 3 * id);
          this->VertTypes[id] = static_cast<uint8_t>(cube.TetMask >> 12);
        }
        else if (cube.Kind == 1)
        {
          double sum[3] = { 0, 0, 0 }, x[3];
          int count = 0;
          double A[9] = { 0, 0, 0, 0, 0, 0, 0, 0, 0 }, rhs[3] = { 0, 0, 0 };
          double cross[12][3];
          int crossEdge[12];
          for (int e = 0; e < 12; ++e)
          {
            const int a = CubeEdges[e][0], b = CubeEdges[e][1];
            if (lab[a] == lab[b])
            {
              continue;
            }
            Crossing(pos[a], Weight(pid[a]), pos[b], Weight(pid[b]), x);
            for (int d = 0; d < 3; ++d)
            {
              sum[d] += x[d];
              cross[count][d] = x[d];
            }
            crossEdge[count++] = e;
          }
          double mass[3] = { sum[0] / count, sum[1] / count, sum[2] / count };
          double v[3] = { mass[0], mass[1], mass[2] };
          if (this->Place == Placement::QEF)
          {
            for (int n = 0; n < count; ++n)
            {
              const int a = CubeEdges[crossEdge[n]][0], b = CubeEdges[crossEdge[n]][1];
              double val[8];
              for (int q = 0; q < 8; ++q)
              {
                if (this->G.Signed)
                {
                  val[q] = this->G.Signed[pid[q]];
                }
                else
                {
                  val[q] =
                    lab[q] == lab[a] ? Weight(pid[q]) : (lab[q] == lab[b] ? -Weight(pid[q]) : 0.0);
                }
              }
              const double lx = cross[n][0] - pos[0][0], ly = cross[n][1] - pos[0][1],
                           lz = cross[n][2] - pos[0][2];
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
                continue;
              }
              double nn[3] = { g[0] / gn, g[1] / gn, g[2] / gn };
              const double dist = nn[0] * (cross[n][0] - mass[0]) +
                nn[1] * (cross[n][1] - mass[1]) + nn[2] * (cross[n][2] - mass[2]);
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
              double y[3] = { mass[0] + z[0], mass[1] + z[1], mass[2] + z[2] };
              if (y[0] >= pos[0][0] && y[0] <= pos[7][0] && y[1] >= pos[0][1] &&
                y[1] <= pos[7][1] && y[2] >= pos[0][2] && y[2] <= pos[7][2])
              {
                std::copy(y, y + 3, v);
              }
            }
          }
          const int64_t id = this->VertOffset[c];
          dc_detail::ToWorld(m, v, this->Positions + 3 * id);
          this->VertTypes[id] = static_cast<uint8_t>(cube.TetMask >> 12);
        }
        else
        {
          const T lc = CentreLabel(this->G, lab, i, j, k);
          const double wc = CentreWeight(i, j, k);
          const double pc[3] = { pos[0][0] + 0.5, pos[0][1] + 0.5, pos[0][2] + 0.5 };
          int64_t id = this->VertOffset[c];
          for (int t = 0; t < 12; ++t)
          {
            if (!(cube.TetMask & (1u << t)))
            {
              continue;
            }
            int tc[3];
            TetCorners(t, (cube.Diag >> (t >> 1)) & 1, tc);
            const T tl[4] = { lc, lab[tc[0]], lab[tc[1]], lab[tc[2]] };
            const double* tp[4] = { pc, pos[tc[0]], pos[tc[1]], pos[tc[2]] };
            const double tw[4] = { wc, Weight(pid[tc[0]]), Weight(pid[tc[1]]), Weight(pid[tc[2]]) };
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
            dc_detail::ToWorld(m, v, this->Positions + 3 * id);
            this->VertTypes[id] = static_cast<uint8_t>(dc_detail::DistinctCount(tl, 4));
            ++id;
          }
        }
      }
    }
  };
  return RunChunked(this->NumRows, 1, 0.35, 0.6, progress, placeRows);
}

template <typename T>
bool DualContouring<T>::BlockSpansFit() const
{
  // Block-local ids are 32-bit offsets from the block's first reachable vertex; that span is
  // about one z-slice of vertices, so only a slice with over 2^31 vertices could overflow.
  const int64_t numBlocks = (this->NumRows + RowsPerBlock - 1) / RowsPerBlock;
  for (int64_t blk = 0; blk < numBlocks; ++blk)
  {
    const int64_t firstRow = std::max<int64_t>(0, blk * RowsPerBlock - this->CubeRowsY - 1);
    const int64_t rowEnd = std::min(this->NumRows, (blk + 1) * RowsPerBlock);
    if (this->VertOffset[this->RowStart[rowEnd]] - this->VertOffset[this->RowStart[firstRow]] >=
      int64_t(INT32_MAX))
    {
      return false;
    }
  }
  return true;
}

template <typename T>
bool DualContouring<T>::EmitTriangles(const double m[12], ProgressSink* progress)
{
  if (!this->BlockSpansFit())
  {
    this->TooLarge = true;
    return false;
  }
  // Pass 3b: triangles of the crossing edges each owned cube is responsible for, a block of
  // rows at a time; then each block's offsets in the output.
  this->Blocks.resize((this->NumRows + RowsPerBlock - 1) / RowsPerBlock);
  auto emitBlocks = [&](int64_t bb, int64_t be)
  {
    Ring ring;
    for (int64_t blk = bb; blk < be; ++blk)
    {
      this->EmitRows(blk, m, ring);
    }
  };
  if (!RunChunked(
        static_cast<int64_t>(this->Blocks.size()), RowsPerBlock, 0.6, 0.9, progress, emitBlocks))
  {
    return false;
  }
  this->NumTris = this->NumExtra = 0;
  for (auto& blk : this->Blocks)
  {
    blk.TriOffset = this->NumTris;
    blk.ExtraOffset = this->NumExtra;
    this->NumTris += static_cast<int64_t>(blk.Labels.size() / 2);
    this->NumExtra += static_cast<int64_t>(blk.ExtraPoints.size() / 3);
  }
  // The room a PointStorage gave holds every extra point by construction (PlaceVertices).
  return this->Positions == this->OwnPositions.data() ||
    this->NumCubeVerts + this->NumExtra <= this->MaxPoints;
}

template <typename T>
void DualContouring<T>::EmitRows(int64_t blk, const double m[12], Ring& ring)
{
  EmitBlock& out = this->Blocks[blk];
  out.Tris.clear();
  out.Labels.clear();
  out.ExtraPoints.clear();
  out.Marks.clear();
  const int64_t rowEnd = std::min(this->NumRows, (blk + 1) * RowsPerBlock);
  // Rings reach back one row and one slice: ids are stored relative to the first vertex there.
  const int64_t firstRow = std::max<int64_t>(0, blk * RowsPerBlock - this->CubeRowsY - 1);
  out.VertBase = this->VertOffset[this->RowStart[firstRow]];
  {
    // Room for what a block usually emits (about two triangles per active cube, the ratio of
    // a closed surface's triangles to its vertices), so most blocks never grow: growing
    // buffers in two threads at once took half the emission's time.
    const size_t cubes =
      static_cast<size_t>(this->RowStart[rowEnd] - this->RowStart[blk * RowsPerBlock]);
    const size_t tris = cubes * 9 / 4 + 16;
    out.Tris.Reserve(3 * tris);
    out.Labels.Reserve(2 * tris);
    out.Marks.reserve(cubes);
  }
  const int* own = this->G.Owned;
  const int* val = this->G.Valid;
  for (int64_t r = blk * RowsPerBlock; r < rowEnd; ++r)
  {
    const int j = static_cast<int>(r % this->CubeRowsY), k = static_cast<int>(r / this->CubeRowsY);
    if (j < std::max(own[2], val[2]) || j > std::min(own[3], val[3]) ||
      k < std::max(own[4], val[4]) || k > std::min(own[5], val[5]))
    {
      continue; // the row is outside what this piece emits
    }
    const int ilo = std::max(own[0], val[0]), ihi = std::min(own[1], val[1]);
    Neighbours nb = RowNeighbours(r, j, k);
    // Face diagonals cross only where this row or a row below holds a decomposed cube.
    const bool diagonals = this->RowDecomposed[r] || (j > 0 && this->RowDecomposed[r - 1]) ||
      (k > 0 && this->RowDecomposed[r - this->CubeRowsY]);
    const T* rows[4];
    this->CubeRows(j, k, rows);
    for (int64_t c = this->RowStart[r]; c < this->RowStart[r + 1]; ++c)
    {
      const int i = this->Cubes[c].X;
      if (i < ilo || i > ihi)
      {
        continue;
      }
      const size_t trisBefore = out.Labels.size() / 2, extrasBefore = out.ExtraPoints.size() / 3;
      CubeAt at; // Low and Around are filled below (zeroing them cost 2 % of the emission)
      at.C = c;
      at.Row = r;
      at.I = i;
      at.J = j;
      at.K = k;
      at.Rows = rows;
      this->LowCorners(rows, i, at.Low);
      // The neighbours serve the cube's own grid edges and face diagonals only; a cube without
      // either (most of them own no crossing edge) skips the lookup, and the cursors catch up.
      const bool ownEdges =
        at.Low[0] != at.Low[1] || at.Low[0] != at.Low[2] || at.Low[0] != at.Low[3];
      if (ownEdges || diagonals)
      {
        nb.Around(c, i, val[0], at.Around);
      }
      if (ownEdges)
      {
        this->EmitGridEdges(out, at, m, ring);
      }
      if (this->Cubes[c].Kind == 2)
      {
        this->EmitInteriorEdges(out, at, m, ring);
      }
      if (diagonals)
      {
        this->EmitDiagonals(out, at, m, ring);
      }
      const size_t tris = out.Labels.size() / 2 - trisBefore;
      if (tris > 0)
      {
        out.Marks.push_back({ static_cast<int32_t>(c - this->RowStart[blk * RowsPerBlock]),
          static_cast<uint16_t>(tris),
          static_cast<uint16_t>(out.ExtraPoints.size() / 3 - extrasBefore) });
      }
    }
  }
}

template <typename T>
void DualContouring<T>::EmitGridEdges(
  EmitBlock& out, const CubeAt& at, const double m[12], Ring& ring) const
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
void DualContouring<T>::EmitInteriorEdges(
  EmitBlock& out, const CubeAt& at, const double m[12], Ring& ring) const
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
void DualContouring<T>::EmitDiagonals(
  EmitBlock& out, const CubeAt& at, const double m[12], Ring& ring) const
{
  // A face diagonal crossing is emitted where a cube or the one below it is decomposed; a
  // simple cube whose row below holds no decomposed cube has none there.
  const int i = at.I, j = at.J, k = at.K;
  const int64_t c = at.C, r = at.Row;
  const Cube& cube = this->Cubes[c];
  const bool below[3] = { cube.Kind == 2 || (c > this->RowStart[r] && this->Cubes[c - 1].Kind == 2),
    cube.Kind == 2 || (j > 0 && this->RowDecomposed[r - 1]),
    cube.Kind == 2 || (k > 0 && this->RowDecomposed[r - this->CubeRowsY]) };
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
template <typename C>
void DualContouring<T>::EmitPolygon(
  EmitBlock& out, Ring& ring, T lP, T lQ, const C& crossing, const double m[12]) const
{
  // The polygon `ring` dual to the crossing edge P->Q (global index coordinates), oriented
  // by the label pair's order: a triangle, a quad cut along its shorter diagonal, or a fan
  // around an extra point on the crossing edge.
  T l0, l1;
  OrderPair(lP, lQ, this->G.Background, l0, l1);
  const int n = ring.N;
  if (lP != l0)
  {
    std::reverse(ring.Ids, ring.Ids + n);
  }
  out.Tris.Reserve(3 * static_cast<size_t>(n));
  out.Labels.Reserve(2 * static_cast<size_t>(n));
  // Stored through local pointers: with byte labels every store may alias the buffers' own
  // sizes, which would reload them after each element.
  int32_t* tri = out.Tris.Data + out.Tris.Size;
  T* lab = out.Labels.Data + out.Labels.Size;
  int nt = 0;
  const int64_t base = out.VertBase;
  auto put = [&](int64_t a, int64_t b, int64_t cc) // a < 0: an extra point's local id
  {
    tri[3 * nt] = static_cast<int32_t>(a < 0 ? a : a - base);
    tri[3 * nt + 1] = static_cast<int32_t>(b - base);
    tri[3 * nt + 2] = static_cast<int32_t>(cc - base);
    ++nt;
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
        const double t = double(pos[3 * a + d]) - double(pos[3 * b + d]);
        s += t * t;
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
    // An extra point on the crossing edge; ids < 0 are block-local until Fill.
    double x[3];
    crossing(x);
    float wx[3];
    dc_detail::ToWorld(m, x, wx);
    out.ExtraPoints.Reserve(3);
    out.ExtraPoints.Put(wx[0]);
    out.ExtraPoints.Put(wx[1]);
    out.ExtraPoints.Put(wx[2]);
    const int64_t extra = -static_cast<int64_t>(out.ExtraPoints.size() / 3);
    for (int a = 0; a < n; ++a)
    {
      put(extra, v[a], v[(a + 1) % n]);
    }
  }
  for (int t = 0; t < nt; ++t)
  {
    lab[2 * t] = l0;
    lab[2 * t + 1] = l1;
  }
  out.Tris.Size += 3 * static_cast<size_t>(nt);
  out.Labels.Size += 2 * static_cast<size_t>(nt);
}

template <typename T>
void DualContouring<T>::FillBlockIds(int64_t b, int64_t r0, int64_t r1, const GlobalIdSpace& space,
  int64_t* globalIds, int64_t* cellIds) const
{
  // A cube's vertices are 16 * (its index in the id space) + 0..15, its triangles 1024 * that
  // index + 0..1023, and the extra points follow every cube's 16 vertex slots.
  const int64_t ox = this->G.Offset[0], oy = this->G.Offset[1], oz = this->G.Offset[2];
  auto rowBase = [&](int64_t r) // the global id space's index of cube (0, j, k) of row r
  {
    const int64_t j = r % this->CubeRowsY + oy - space.Lo[1];
    const int64_t k = r / this->CubeRowsY + oz - space.Lo[2];
    return ox - space.Lo[0] + space.Dims[0] * (j + space.Dims[1] * k);
  };
  // Through local pointers: every int64_t id stored may alias the members' own int64_t data,
  // which would reload them after each store.
  const int64_t* rowStart = this->RowStart.data();
  const int64_t* vertOffset = this->VertOffset.data();
  const Cube* cubes = this->Cubes.data();
  for (int64_t r = r0; globalIds && r < r1; ++r)
  {
    const int64_t base = rowBase(r), ce = rowStart[r + 1];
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
  const int64_t extraIds = 16 * space.Dims[0] * space.Dims[1] * space.Dims[2];
  const EmitBlock& blk = this->Blocks[b];
  int64_t t = blk.TriOffset, x = this->NumCubeVerts + blk.ExtraOffset;
  int64_t row = r0;
  int64_t base = rowBase(row), rowEnd = rowStart[row + 1];
  const int64_t c0 = rowStart[r0];
  for (const auto& mark : blk.Marks)
  {
    const int64_t c = c0 + mark.Cube;
    if (rowEnd <= c)
    {
      while (rowStart[row + 1] <= c)
      {
        ++row;
      }
      base = rowBase(row);
      rowEnd = rowStart[row + 1];
    }
    const int64_t cube = base + cubes[c].X;
    for (int u = 0; cellIds && u < mark.Tris; ++u)
    {
      cellIds[t + u] = 1024 * cube + u;
    }
    for (int u = 0; globalIds && u < mark.Extras; ++u)
    {
      globalIds[x + u] = extraIds + 16 * cube + u;
    }
    t += mark.Tris;
    x += mark.Extras;
  }
}

template <typename T>
template <typename I>
void DualContouring<T>::FillBlockTriangles(
  int64_t b, float* points, I* tris, T* labels, uint8_t* nodeTypes, bool reverse, I* offsets) const
{
  // The block's triangles (resolving its extra points), labels, extra points and offsets.
  const EmitBlock& blk = this->Blocks[b];
  const int64_t extraBase = this->NumCubeVerts + blk.ExtraOffset;
  // In I: every output id fits it (a loop the compiler vectorises).
  I* dst = tris + 3 * blk.TriOffset;
  const int32_t* src = blk.Tris.begin();
  const I vertBase = static_cast<I>(blk.VertBase), extraLast = static_cast<I>(extraBase - 1);
  for (size_t t = 0; t < blk.Tris.size(); ++t)
  {
    const I id = static_cast<I>(src[t]);
    dst[t] = id >= 0 ? vertBase + id : extraLast - id;
  }
  for (size_t t = 0; reverse && t < blk.Tris.size(); t += 3)
  {
    std::swap(dst[t + 1], dst[t + 2]);
  }
  std::copy(blk.Labels.begin(), blk.Labels.end(), labels + 2 * blk.TriOffset);
  std::copy(blk.ExtraPoints.begin(), blk.ExtraPoints.end(), points + 3 * extraBase);
  std::fill(nodeTypes + extraBase, nodeTypes + extraBase + blk.ExtraPoints.size() / 3, 2);
  const int64_t nt = static_cast<int64_t>(blk.Tris.size() / 3);
  for (int64_t t = blk.TriOffset; offsets && t < blk.TriOffset + nt; ++t)
  {
    offsets[t] = static_cast<I>(3 * t);
  }
}

template <typename T>
template <typename I>
int64_t DualContouring<T>::Fill(float* points, I* tris, T* labels, uint8_t* nodeTypes,
  ProgressSink* progress, int64_t* globalIds, const GlobalIdSpace* space, int64_t* cellIds,
  bool reverse, I* offsets)
{
  // One pass over the blocks of rows, each written while hot (and one SMP dispatch: VTK 9.2's
  // STDThread builds a thread pool for each).
  const bool ids = space && (globalIds || cellIds);
  const bool copyVerts = points != this->Positions || nodeTypes != this->VertTypes;
  const int64_t numBlocks = static_cast<int64_t>(this->Blocks.size());
  vtkSMPTools::For(0, numBlocks,
    [&](int64_t bb, int64_t be)
    {
      for (int64_t b = bb; b < be; ++b)
      {
        const int64_t r0 = b * RowsPerBlock, r1 = std::min(this->NumRows, r0 + RowsPerBlock);
        if (copyVerts) // the block's cube vertices (unless they were placed in the output)
        {
          const int64_t v0 = this->VertOffset[this->RowStart[r0]];
          const int64_t v1 = this->VertOffset[this->RowStart[r1]];
          std::copy(this->Positions + 3 * v0, this->Positions + 3 * v1, points + 3 * v0);
          std::copy(this->VertTypes + v0, this->VertTypes + v1, nodeTypes + v0);
        }
        if (ids)
        {
          this->FillBlockIds(b, r0, r1, *space, globalIds, cellIds);
        }
        this->FillBlockTriangles(b, points, tris, labels, nodeTypes, reverse, offsets);
      }
    });
  if (offsets)
  {
    offsets[this->NumTris] = static_cast<I>(3 * this->NumTris);
  }
  if (progress && !progress->Report(0.95))
  {
    return -1;
  }

  // Drop points that no emitted triangle uses (piece mode, or no padding).
  int64_t numPts = this->NumCubeVerts + this->NumExtra;
  bool full = true;
  for (int a = 0; a < 3; ++a)
  {
    const int hi = this->G.Dims[a] - 2;
    full = full && this->G.Owned[2 * a] <= 0 && this->G.Owned[2 * a + 1] >= hi &&
      this->G.Valid[2 * a] <= 0 && this->G.Valid[2 * a + 1] >= hi;
  }
  if (full)
  {
    // Every active cell lies on an owned ring: nothing to compact.
    if (progress)
    {
      progress->Report(1.0);
    }
    return numPts;
  }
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
  if (used != numPts)
  {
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
  }
  if (progress)
  {
    progress->Report(1.0);
  }
  return used;
}
}
