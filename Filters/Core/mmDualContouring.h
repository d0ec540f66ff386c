// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file mmDualContouring.h
 * @brief Watertight, per-label 2-manifold multi-material dual contouring of a label grid.
 *
 * This is the pure algorithmic core of vtkMultiMaterialDualContouring (no pipeline code;
 * threads through vtkSMPTools only). It follows Rashid, Sultana and Audette, "Watertight and
 * 2-Manifold Surface Meshes Using Dual Contouring With Tetrahedral Decomposition of Grid
 * Cubes" (IMR 2016), re-implemented from the description of the method.
 *
 * Terms. Grid points carry labels; a *cube* spans 2x2x2 grid points. A grid edge, a face
 * diagonal or a cube-centre-to-corner edge is a *crossing edge* when its two end labels
 * differ. Every crossing edge gets one closed dual polygon, made of the dual vertices of the
 * cells around it, and that polygon separates the two labels. The union of the polygons
 * whose label pair holds L is the surface of L.
 *
 * Why it is 2-manifold per label. A cube whose corners of label L are edge-connected, whose
 * other corners are edge-connected too, and none of whose faces holds L on one diagonal
 * only (a *simple* cube for L, see SimpleMaskTable) is cut by a single disk of L's surface,
 * so one dual vertex represents that disk. Every active cube that is not simple for some
 * foreground label is *decomposed* into 12 tetrahedra (its centre joined to the two
 * half-triangles of each face); a tetrahedron is always simple. Both cubes sharing a face
 * pick the same face diagonal, so the complex of simple cubes and tetrahedra is conforming
 * and every dual edge is shared by exactly two polygons of each label: the surfaces are
 * closed, and their vertex links are single cycles. Which diagonal or centre label is
 * chosen only decides *which* voxels connect, never manifoldness:
 *  - Face diagonal: a face whose corners hold one foreground label on one diagonal and
 *    other labels on the other ("ambiguous") joins that label's pair (with JoinDiagonals off:
 *    the other pair). When both diagonals
 *    hold a foreground pair, the label occurring more often among the 8 points next to the
 *    face (4 on each side) is joined; then the smaller label. Other faces use the default
 *    diagonal from the lowest to the highest corner index. In iso-value mode the bilinear
 *    saddle value decides (asymptotic decider). The rule reads only data around the face,
 *    so both cubes agree.
 *  - Cube centre label: the most frequent corner label; ties go to a foreground label over
 *    the background (with JoinDiagonals off: the background over a foreground label), then to
 *    the smaller label. In iso-value mode the mean of the 8 values.
 *
 * Passes (each parallel over cube rows; allocations sized by prefix sums):
 *  0. every point row as runs of one label (start and label of each run; the one pass that
 *     reads every voxel, 32 samples per test). Runs also give the label histogram (ForEachRun).
 *     The samples may be the caller's own array, read in place, with the background layers
 *     around it virtual (LabelGrid::Inner): later passes read labels only at active cubes,
 *     through per-row pointers, and check the pad only in the first and last cube of a row;
 *  1. per cube row: the active cubes (corners not all equal) are where the four point rows'
 *     runs do not agree, found by merging their run starts, so the work is proportional to the
 *     runs, not the voxels; each is classified (simple or decomposed, with face diagonals and
 *     active tetrahedra) into the buffer of its fixed block of rows, and the blocks are
 *     concatenated;
 *  2. a prefix sum over the rows of their dual vertices (counted in pass 1, while the cubes
 *     are hot) gives each row its first vertex;
 *  3. per cube row: number its cubes' vertices from there, place every dual vertex (mass
 *     point of its crossings, or clamped QEF), and count the triangles and extra points of
 *     the crossing edges its cubes own (their corner-0 edges along +x,+y,+z, 8 interior edges,
 *     the diagonals of their three low faces): two per crossing grid edge unless a decomposed
 *     cube is near, else the size of each ring; prefix sums give each fixed block of cube rows
 *     its first triangle and extra point;
 *  4. Fill(): per block, those triangles written straight into the caller's arrays, with
 *     their labels, ids and cell-array offsets.
 * Polygons of 3 or 4 cells are written as 1 or 2 triangles (the shorter diagonal); larger
 * ones (next to decomposed cubes) are fanned around an extra point on the crossing edge.
 * Output order depends on the data only, never on the thread count.
 */
#ifndef mmDualContouring_h
#define mmDualContouring_h

#include "mmCubeTables.h"
#include "mmMemory.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <memory>
#include <new>
#include <type_traits>
#include <vector>

namespace mm
{
/// Progress sink; Report() is only ever called from the thread that runs the algorithm.
struct ProgressSink
{
  virtual ~ProgressSink() = default;
  /// Return false to abort.
  virtual bool Report(double fraction) = 0;
};

/**
 * Where Build() writes the vertices, so that they are written once into the caller's output:
 * Allocate(maxPoints) returns room for maxPoints points (3 floats each) and their node types;
 * Build() writes the cube vertices first and Fill() the extra points after them, and at most
 * maxPoints in all. Fill() must then be given the same two pointers.
 */
struct PointStorage
{
  virtual ~PointStorage() = default;
  /// false: out of memory (Build() fails).
  virtual bool Allocate(int64_t maxPoints, float*& points, uint8_t*& nodeTypes) = 0;
};

enum class Placement
{
  MassPoint = 0, ///< mean of the crossing points of the cell's edges
  QEF = 1        ///< QEF minimiser of the crossing tangent planes, clamped to the cube
};

/**
 * A block of labelled grid points (x fastest). Cube (i,j,k) has corner 0 at point (i,j,k).
 * Ranges are inclusive cube index ranges, block-local: {ilo, ihi, jlo, jhi, klo, khi}.
 */
template <typename T>
struct LabelGrid
{
  /// The samples: the whole block (x fastest), unless Inner is set (see there).
  const T* Labels = nullptr;
  int Dims[3] = { 0, 0, 0 };   ///< point dimensions of the block
  int Offset[3] = { 0, 0, 0 }; ///< global index of the block's first point
  T Background{};
  /**
   * A virtual padding: when Inner (block-local inclusive point box {ilo, ihi, jlo, jhi, klo,
   * khi}) is set, Labels holds only the points of that box, x fastest, RowStride elements from
   * one row to the next and SliceStride from one slice to the next, and every other point of
   * the block is Background. The caller's array is then read in place instead of being copied
   * into a padded block. Weights and Signed need the whole block and are ignored with it.
   */
  int Inner[6] = { 0, -1, 0, -1, 0, -1 };
  int64_t RowStride = 0, SliceStride = 0;
  bool IsVirtual() const { return this->Inner[1] >= this->Inner[0]; }
  /// The label of block-local point (i, j, k).
  T At(int64_t i, int64_t j, int64_t k) const
  {
    if (!this->IsVirtual())
    {
      return this->Labels[i + this->Dims[0] * (j + int64_t(this->Dims[1]) * k)];
    }
    if (i < this->Inner[0] || i > this->Inner[1] || j < this->Inner[2] || j > this->Inner[3] ||
      k < this->Inner[4] || k > this->Inner[5])
    {
      return this->Background;
    }
    return this->Labels[(i - this->Inner[0]) + this->RowStride * (j - this->Inner[2]) +
      this->SliceStride * (k - this->Inner[4])];
  }
  /// Optional per-point crossing weights w: an edge (p,q) is cut at t = w_p / (w_p + w_q).
  const float* Weights = nullptr;
  /// Optional signed values (value - iso) for iso-value mode: decide diagonals and centres.
  const float* Signed = nullptr;
  /// Labels mode: true joins voxels of one label that touch only along an edge or at a
  /// corner where the rules allow (the default); false keeps such contacts apart whenever the
  /// other labels of the face or cube allow it ("face contacts only").
  bool JoinDiagonals = true;
  int Valid[6] = { 0, -1, 0, -1, 0, -1 }; ///< cubes allowed in output polygons
  int Owned[6] = { 0, -1, 0, -1, 0, -1 }; ///< cubes whose own crossing edges are emitted
};

/**
 * Global ids (Fill), the same for a vertex or triangle in every piece that holds it, whatever
 * the split, and ascending in the one-piece output's order:
 * - a vertex of cube (i, j, k) (global grid indices) in slot s (< 16) of that cube gets
 *   16 cube + s, cube = (i - Lo0) + D0 ((j - Lo1) + D1 (k - Lo2));
 * - an extra point (a fan centre, made by the piece that owns its crossing edge), the x-th
 *   made by its cube (x < 16), gets 16 (D0 D1 D2 + cube) + x;
 * - a triangle, the t-th emitted by its cube (t < 1024), gets 1024 cube + t.
 */
struct GlobalIdSpace
{
  int64_t Lo[3] = { 0, 0, 0 };   ///< lowest global cube index (-1 with padding)
  int64_t Dims[3] = { 0, 0, 0 }; ///< number of cube indices per axis
};

struct ContourStats
{
  int64_t ActiveCubes = 0;
  int64_t DecomposedCubes = 0;
  int64_t ActiveTets = 0;
  int64_t Points = 0;
  int64_t Triangles = 0;
};

template <typename T>
class DualContouring
{
public:
  /**
   * Classify, place the vertices (indexToWorld: row-major 3x4 matrix applied to global grid
   * indices) and count the triangles and extra points. Returns false when aborted. With a
   * storage, the vertices go straight into it; without, into the core's own buffers, which
   * Fill() copies. The grid's samples must stay readable until Fill() returns.
   */
  bool Build(const LabelGrid<T>& grid, Placement placement, const double indexToWorld[12],
    ProgressSink* progress, PointStorage* storage = nullptr);
  int64_t GetNumberOfPoints() const { return this->NumCubeVerts + this->NumExtra; }
  int64_t GetNumberOfTriangles() const { return this->NumTris; }
  /**
   * Write the triangles (once, in place) and copy the rest out, reporting progress from 0.6
   * on (Build() reports up to 0.6). points: 3 per point; tris: 3 per triangle; labels: 2 per
   * triangle (the label pair in the BoundaryLabels convention); nodeTypes: per point, the number of
   * labels meeting there. Points that no owned triangle uses (piece mode) are removed; returns the
   * final number of points, or -1 when aborted (or GetMiscounted()). I is int32_t or int64_t
   * (point ids).
   * With a space, globalIds (per point, before removal) and cellIds (per triangle) receive
   * the GlobalIdSpace ids; either may be null. reverse writes every triangle the other way
   * round (an index-to-world map that mirrors turns the outward winding in). offsets, when
   * given, receives the vtkCellArray offsets of the triangles (3 t, numTris + 1 of them).
   */
  template <typename I>
  int64_t Fill(float* points, I* tris, T* labels, uint8_t* nodeTypes, ProgressSink* progress,
    int64_t* globalIds = nullptr, const GlobalIdSpace* space = nullptr, int64_t* cellIds = nullptr,
    bool reverse = false, I* offsets = nullptr);
  const ContourStats& GetStats() const { return this->Stats; }
  /// True when Fill() returned -1 because a block emitted other than Build() counted (a defect).
  bool GetMiscounted() const { return this->Miscounted; }
  /**
   * After Build(): f(label, count) for every run of equal labels of the grid's point rows
   * within the block-local box of points {ilo, ihi, jlo, jhi, klo, khi} (inclusive), row by
   * row: the label histogram without another pass over the volume.
   */
  template <typename F>
  void ForEachRun(const int box[6], F&& f) const;
  /**
   * ForEachRun() does not read the grid's samples: after Fill() the caller may free them. This
   * forgets the pointers, so a later read would fail loudly rather than read freed memory.
   */
  void ForgetSamples()
  {
    this->G.Labels = nullptr;
    this->G.Weights = nullptr;
    this->G.Signed = nullptr;
  }

  ///@{
  /// The documented rules, exposed for tests. (i,j,k) is a block-local cube index.
  static bool NeedsDecomposition(const T c[8], T background);
  static int FaceDiagonal(const LabelGrid<T>& g, int i, int j, int k, int face);
  static T CentreLabel(const LabelGrid<T>& g, int i, int j, int k);
  /// The same rules given the labels of the cube's corners c (CornerOffset order).
  static int FaceDiagonal(const LabelGrid<T>& g, const T c[8], int i, int j, int k, int face);
  static T CentreLabel(const LabelGrid<T>& g, const T c[8], int i, int j, int k);
  /// A cube's crossing edges (labels differ at its ends): their number, and per axis the sum
  /// of their mid-points' offsets from corner 0 in half voxels. rows are its four point rows
  /// (corners 0-1, 2-3, 4-5, 6-7 at x and x + 1); half and full from MidPointMasks().
  static void MidPointSums(const T* const rows[4], int64_t x, const unsigned half[3],
    const unsigned full[3], int& count, int sum[3]);
  /// Per axis, the 12-bit masks of the cube edges whose mid-point is at offset 1/2 or 1.
  static void MidPointMasks(unsigned half[3], unsigned full[3]);
  /// Canonical BoundaryLabels order: background second, else ascending.
  static void OrderPair(T a, T b, T background, T& l0, T& l1)
  {
    if (b == background || (a != background && a < b))
    {
      l0 = a;
      l1 = b;
    }
    else
    {
      l0 = b;
      l1 = a;
    }
  }
  ///@}

private:
  struct Cube
  {
    int32_t X;
    uint8_t Kind;     // 1 simple, 2 decomposed
    uint8_t Diag;     // bit f: diagonal of face f (decomposed only)
    uint16_t TetMask; // bits 0-11: active tetrahedra (decomposed); bits 12-15: corner labels
  };
  /// The number of dual vertices of a classified cube: one, or one per active tetrahedron.
  static int64_t VertexCount(const Cube& cube);
  /// NeedsDecomposition, and the number of distinct corner labels; simple: SimpleMaskTable().
  static bool Partition(const T c[8], T background, const bool* simple, int& distinct);
  struct Ring
  {
    int N = 0;
    int64_t Ids[8];
    double Angle[8];
  };

  LabelGrid<T> G;
  Placement Place = Placement::MassPoint;
  int64_t Nx = 0, Ny = 0, Nz = 0, CubeRowsY = 0, NumRows = 0;
  std::vector<int64_t> RowStart;
  // Runs of point row r = j + Ny k: RunX[RowRuns[r] .. RowRuns[r + 1]) are the x of their
  // first points (ascending, the first is 0), RunV the labels.
  std::vector<int64_t> RowRuns;
  std::vector<int32_t> RunX;
  std::vector<T> RunV;
  // The x of cube row r's decomposed cubes: DecX[RowDecStart[r] .. RowDecStart[r + 1]).
  std::vector<int64_t> RowDecStart;
  std::vector<int32_t> DecX;
  bool RowDecomposed(int64_t r) const { return this->RowDecStart[r + 1] > this->RowDecStart[r]; }
  std::vector<int64_t> RowVertStart; // the first dual vertex of cube row r
  // Large per-cube arrays are written before they are read: no zero-initialisation pass.
  template <typename V>
  struct Buffer
  {
    static_assert(std::is_trivial<V>::value, "the elements are not constructed");
    std::unique_ptr<V, FreeDeleter> Data;
    int64_t Size = 0;
    void Allocate(int64_t n)
    {
      if (n > this->Size || !this->Data)
      {
        this->Data.reset(
          static_cast<V*>(AllocateLarge(sizeof(V) * static_cast<size_t>(std::max<int64_t>(n, 1)))));
        if (!this->Data)
        {
          throw std::bad_alloc();
        }
      }
      this->Size = n;
    }
    V& operator[](int64_t i) { return this->Data.get()[i]; }
    const V& operator[](int64_t i) const { return this->Data.get()[i]; }
    V* data() { return this->Data.get(); }
    const V* data() const { return this->Data.get(); }
    int64_t size() const { return this->Size; }
  };
  /// A growable array whose writers reserve room once per polygon and then store unchecked
  /// (std::vector::push_back checks capacity on every element, a fifth of the emission). It
  /// grows by realloc, which moves a large buffer by remapping its pages rather than copying.
  template <typename V>
  struct GrowBuffer
  {
    static_assert(std::is_trivially_copyable<V>::value, "realloc moves the elements");
    V* Data = nullptr;
    size_t Size = 0, Capacity = 0;
    GrowBuffer() = default;
    GrowBuffer(const GrowBuffer&) = delete;
    GrowBuffer& operator=(const GrowBuffer&) = delete;
    GrowBuffer(GrowBuffer&& o) noexcept
      : Data(o.Data)
      , Size(o.Size)
      , Capacity(o.Capacity)
    {
      o.Data = nullptr;
      o.Size = o.Capacity = 0;
    }
    GrowBuffer& operator=(GrowBuffer&& o) noexcept
    {
      std::swap(this->Data, o.Data);
      std::swap(this->Size, o.Size);
      std::swap(this->Capacity, o.Capacity);
      return *this;
    }
    ~GrowBuffer() { std::free(this->Data); }
    void clear() { this->Size = 0; }
    size_t size() const { return this->Size; }
    const V* begin() const { return this->Data; }
    const V* end() const { return this->Data + this->Size; }
    const V& operator[](size_t i) const { return this->Data[i]; }
    /// Room for k more elements.
    void Reserve(size_t k)
    {
      if (this->Size + k <= this->Capacity)
      {
        return;
      }
      const size_t cap =
        std::max<size_t>(2 * this->Capacity, std::max<size_t>(this->Size + k, 256));
      void* bigger = std::realloc(static_cast<void*>(this->Data), cap * sizeof(V));
      if (!bigger)
      {
        throw std::bad_alloc();
      }
      this->Data = static_cast<V*>(bigger);
      this->Capacity = cap;
    }
    /// Only after Reserve() made room.
    void Put(V v) { this->Data[this->Size++] = v; }
  };
  Buffer<Cube> Cubes;
  Buffer<int64_t> VertOffset;
  // The world coordinates of the cube and tetrahedron vertices and their node types: the
  // caller's PointStorage, else the core's own buffers.
  float* Positions = nullptr;
  uint8_t* VertTypes = nullptr;
  Buffer<float> OwnPositions;
  Buffer<uint8_t> OwnVertTypes;
  int64_t MaxPoints = 0; // the room behind Positions (a PointStorage's: for the extra points)
  // Triangles are written per block of cube rows (a fixed partition, so the output order
  // does not depend on the thread count) straight into Fill()'s arrays, at the offsets of
  // the per-row counts pass 3 takes on the way.
  static constexpr int64_t RowsPerBlock = 64;
  std::vector<int32_t> RowTris, RowExtras;   // per cube row: its triangles and extra points
  std::vector<int64_t> BlockTri, BlockExtra; // per block: its first triangle and extra point
  /// Where the emission writes: into Fill()'s arrays, from triangle Tri and extra point Extra (a
  /// point id) up to TriEnd and ExtraEnd. Overflow: a polygon found no room, the count was short
  /// (a defect; nothing is written past the ends).
  template <typename I>
  struct Writer
  {
    I* Tris = nullptr;
    T* Labels = nullptr;
    float* Points = nullptr;
    uint8_t* NodeTypes = nullptr;
    int64_t* GlobalIds = nullptr; // the extra points' ids, with a GlobalIdSpace
    int64_t* CellIds = nullptr;
    const GlobalIdSpace* Space = nullptr;
    int64_t Tri = 0, TriEnd = 0, Extra = 0, ExtraEnd = 0;
    bool Overflow = false;
  };
  int64_t NumCubeVerts = 0, NumExtra = 0, NumTris = 0;
  double World[12] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0 }; // Build()'s indexToWorld
  bool Miscounted = false;
  ContourStats Stats;

  /// Index of a point in the whole block (Weights and Signed, which are never virtual).
  int64_t PointIndex(int64_t i, int64_t j, int64_t k) const
  {
    return i + this->Nx * (j + this->Ny * k);
  }
  float Weight(int64_t p) const { return this->G.Weights ? this->G.Weights[p] : 1.0f; }
  // The samples by point row: RowAt(j, k)[i - InLo[0]] is point (i, j, k) for InLo[0] <= i <=
  // InHi[0]; a row outside the inner box (a virtual pad row) points into BgRow, valid for every
  // i of the block. Without a virtual padding the inner box is the whole block.
  int64_t InLo[3] = { 0, 0, 0 }, InHi[3] = { -1, -1, -1 };
  int64_t RowStride = 0, SliceStride = 0;
  std::vector<T> BgRow;
  const T* RowAt(int64_t j, int64_t k) const
  {
    if (j < this->InLo[1] || j > this->InHi[1] || k < this->InLo[2] || k > this->InHi[2])
    {
      return this->BgRow.data() + this->InLo[0];
    }
    return this->G.Labels + (j - this->InLo[1]) * this->RowStride +
      (k - this->InLo[2]) * this->SliceStride;
  }
  /// The four point rows of cube row (j, k), in corner order: (j, k), (j+1, k), (j, k+1), (j+1,
  /// k+1).
  void CubeRows(int64_t j, int64_t k, const T* rows[4]) const
  {
    rows[0] = RowAt(j, k);
    rows[1] = RowAt(j + 1, k);
    rows[2] = RowAt(j, k + 1);
    rows[3] = RowAt(j + 1, k + 1);
  }
  /// The label of corner n of cube i, given its row's CubeRows.
  T Corner(const T* const rows[4], int64_t i, int n) const
  {
    const int64_t xi = i + CornerOffset[n][0];
    return xi >= this->InLo[0] && xi <= this->InHi[0] ? rows[n >> 1][xi - this->InLo[0]]
                                                      : this->G.Background;
  }
  /// The labels of cube i's corners (CornerOffset order), given its row's CubeRows.
  void Corners(const T* const rows[4], int64_t i, T c[8]) const
  {
    const int64_t x = i - this->InLo[0];
    if (i >= this->InLo[0] && i < this->InHi[0])
    {
      // All loads before any store: c may alias the rows when T is a character type.
      const T* r0 = rows[0];
      const T* r1 = rows[1];
      const T* r2 = rows[2];
      const T* r3 = rows[3];
      const T a = r0[x], b = r0[x + 1], d = r1[x], e = r1[x + 1], f = r2[x], g = r2[x + 1],
              h = r3[x], l = r3[x + 1];
      c[0] = a;
      c[1] = b;
      c[2] = d;
      c[3] = e;
      c[4] = f;
      c[5] = g;
      c[6] = h;
      c[7] = l;
      return;
    }
    for (int n = 0; n < 8; ++n) // a cube of the virtual pad along x
    {
      c[n] = this->Corner(rows, i, n);
    }
  }
  /// The labels of cube i's corners 0, 1, 2 and 4: the ends of its own grid edges.
  void LowCorners(const T* const rows[4], int64_t i, T low[4]) const
  {
    const int64_t x = i - this->InLo[0];
    if (i >= this->InLo[0] && i < this->InHi[0])
    {
      const T l0 = rows[0][x], l1 = rows[0][x + 1], l2 = rows[1][x], l4 = rows[2][x];
      low[0] = l0;
      low[1] = l1;
      low[2] = l2;
      low[3] = l4;
      return;
    }
    for (int n = 0; n < 4; ++n)
    {
      low[n] = this->Corner(rows, i, n == 3 ? 4 : n);
    }
  }
  bool InRange(const int r[6], int i, int j, int k) const
  {
    return i >= r[0] && i <= r[1] && j >= r[2] && j <= r[3] && k >= r[4] && k <= r[5];
  }
  // Cursors over the active cubes of rows (j-1, k), (j, k-1) and (j-1, k-1) while a row is
  // walked in x order: every ring of a cube's own crossing edges uses cubes at offsets in
  // {-1,0}^3 only.
  struct Neighbours
  {
    const Cube* Base = nullptr;
    // P[q], E[q]: the active cubes of row (j - b, k - c), b | c << 1 = q + 1
    const Cube* P[3] = { nullptr, nullptr, nullptr };
    const Cube* E[3] = { nullptr, nullptr, nullptr };
    int64_t RowBegin = 0; // the cube row's first active cube
    int OutJK = 0;        // bits 2, 4: rows j - 1, k - 1 are outside the valid cubes
    /// The active-cube indices of the cubes (i+di, j+dj, k+dk), di,dj,dk in {-1,0}, as
    /// around[-di | -dj << 1 | -dk << 2], for the active cube `self` at i of this row (around[0]
    /// is `self`); -1 where inactive or outside the valid cubes. Calls come in increasing i (cubes
    /// may be skipped).
    void Around(int64_t self, int i, int validI0, int64_t around[8])
    {
      around[0] = self;
      around[1] = self > this->RowBegin && this->Base[self - 1].X == i - 1 ? self - 1 : -1;
      for (int q = 0; q < 3; ++q)
      {
        const Cube* p = this->P[q];
        const Cube* e = this->E[q];
        while (p < e && p->X < i - 1)
        {
          ++p;
        }
        this->P[q] = p;
        int64_t m1 = -1, m0 = -1;
        if (p < e && p->X == i - 1)
        {
          m1 = p - this->Base;
          ++p;
        }
        if (p < e && p->X == i)
        {
          m0 = p - this->Base;
        }
        around[2 * q + 2] = m0;
        around[2 * q + 3] = m1;
      }
      const int out = this->OutJK | (i - 1 < validI0 ? 1 : 0);
      if (out)
      {
        for (int n = 1; n < 8; ++n)
        {
          around[n] = (n & out) ? -1 : around[n];
        }
      }
    }
  };
  Neighbours RowNeighbours(int64_t row, int64_t j, int64_t k) const;
  /// fn over [0, n) in parallel, in chunks between progress reports; an item is rowsPerItem
  /// cube rows.
  bool RunChunked(int64_t n, int64_t rowsPerItem, double p0, double p1, ProgressSink* progress,
    const std::function<void(int64_t, int64_t)>& fn);
  void FindRuns();
  /// FindRuns' step for point row r: its runs (first x, label) appended to x and v.
  void RowRunsOf(int64_t r, GrowBuffer<int32_t>& x, GrowBuffer<T>& v) const;
  /// The runs of the samples seg[0, n) (points x0.. of a row) appended to x and v; a first run
  /// that continues the last one appended since `before` (across a virtual pad's edge)
  /// extends it.
  static void ScanRuns(
    const T* seg, int64_t x0, int64_t n, size_t before, GrowBuffer<int32_t>& x, GrowBuffer<T>& v);
  // Build's steps: the state for a new grid; pass 1 (the rows' active cubes, classified, and
  // per row its dual vertices, decomposed cubes and tetrahedron vertices); pass 2 (numbering).
  void Reset(const LabelGrid<T>& grid, Placement placement, const double indexToWorld[12]);
  bool ClassifyCubes(ProgressSink* progress, std::vector<std::array<int64_t, 3>>& rowSums);
  void NumberCubeVertices(const std::vector<std::array<int64_t, 3>>& rowSums);
  /// Fill's last step: whether every active cell lies on an owned ring (nothing to compact).
  bool OwnsWholeGrid() const;
  /// Fill's last step otherwise: the points no triangle uses dropped; the number kept.
  template <typename I>
  int64_t DropUnusedPoints(float* points, I* tris, uint8_t* nodeTypes, int64_t* globalIds,
    const GlobalIdSpace* space) const;
  /// Calls f(i) for every active cube of cube row (j, k), in increasing i; returns their number.
  template <typename F>
  int64_t ForEachActiveCube(int64_t j, int64_t k, F&& f) const;
  /// Writes the classified active cubes of cube row `row` (at most Nx - 1) to out; their number.
  int64_t ClassifyRow(int64_t row, Cube* out) const;
  bool PlaceVertices(const double indexToWorld[12], ProgressSink* progress, PointStorage* storage);
  // PlaceVertices' steps (see PlaceVertices).
  struct CubeCorners
  {
    T Lab[8];         // corner labels
    int64_t Pid[8];   // corner sample indices
    double Pos[8][3]; // corner positions (grid index space, with the block offset)
  };
  bool AllocateVertices(PointStorage* storage);
  void PlaceRow(int64_t r, const double indexToWorld[12], const unsigned half[3],
    const unsigned full[3], bool midPoints);
  void SetVertex(int64_t id, const double indexToWorld[12], const double v[3], uint8_t type);
  void MidPointMass(const CubeCorners& cc, double v[3]) const;
  void CrossingPoint(const CubeCorners& cc, double v[3]) const;
  void QEFPoint(const CubeCorners& cc, const double cross[12][3], const int crossEdge[12],
    int count, const double mass[3], double v[3]) const;
  bool CrossingNormal(const CubeCorners& cc, int e, const double x[3], double nn[3]) const;
  void PlaceTetVertices(const Cube& cube, const CubeCorners& cc, int i, int j, int k, int64_t id,
    const double indexToWorld[12]);
  /// Pass 3's counts: each block's first triangle and extra point.
  bool CountBlocks();
  // The emission's steps (Fill): one cube row; one cube's crossing edges (its grid edges, a
  // decomposed cube's interior edges, the face diagonals); one polygon, the ring dual to a
  // crossing edge.
  struct CubeAt
  {
    int64_t C, Row;
    int I, J, K;
    const T* const* Rows; // the CubeRows of its row
    T Low[4];             // the labels of corners 0, 1, 2 and 4 (its own grid edges' ends)
    int64_t Around[8];    // the cubes around it that its rings use (Neighbours::Around)
    void Set(int64_t c, int64_t row, int i, int j, int k, const T* const* rows)
    {
      this->C = c;
      this->Row = row;
      this->I = i;
      this->J = j;
      this->K = k;
      this->Rows = rows;
    }
  };
  /// Cursors over the decomposed cubes (their x, ascending) of a cube row and of the three rows
  /// below it whose cubes its rings use: (j, k), (j - 1, k), (j, k - 1), (j - 1, k - 1).
  struct DecomposedNear
  {
    const int32_t* X[4];
    const int32_t* E[4];
    int32_t Next = INT32_MAX; // the lowest x not passed yet
    void Advance()
    {
      this->Next = INT32_MAX;
      for (int q = 0; q < 4; ++q)
      {
        this->Next = this->X[q] < this->E[q] ? std::min(this->Next, *this->X[q]) : this->Next;
      }
    }
    /// Whether one of the rows holds a decomposed cube at x = i - 1 or i; dec[q][s]: row q
    /// holds one at x = i - 1 + s. Calls come in increasing i.
    bool At(int i, bool dec[4][2])
    {
      if (i < this->Next)
      {
        return false;
      }
      bool any = false;
      for (int q = 0; q < 4; ++q)
      {
        const int32_t*& x = this->X[q];
        while (x < this->E[q] && *x < i - 1)
        {
          ++x;
        }
        dec[q][0] = x < this->E[q] && *x == i - 1;
        dec[q][1] = (x < this->E[q] && *x == i) || (dec[q][0] && x + 1 < this->E[q] && x[1] == i);
        any = any || dec[q][0] || dec[q][1];
      }
      this->Advance();
      return any;
    }
  };
  DecomposedNear DecomposedAround(int64_t r, int j, int k) const;
  /// Pass 3's count of cube row r's triangles and extra points (added to tris and extras).
  void CountRow(int64_t r, int64_t& tris, int64_t& extras) const;
  /// CountRow's step for a cube next to a decomposed one: its interior edges (self: it is
  /// decomposed) and face diagonals (lower: the cube below along each axis is decomposed;
  /// lowerValid: it is a valid cube).
  void CountCubeExtras(int64_t c, int i, int j, int k, const T* const rows[4], bool self,
    std::array<bool, 3> lower, std::array<bool, 3> lowerValid, int64_t& tris,
    int64_t& extras) const;
  /// One cube (at: its C, Row, I, J, K and Rows); false when it has nothing to emit.
  template <typename I>
  bool EmitCube(Writer<I>& out, CubeAt& at, Neighbours& nb, bool diagonals, const double m[12],
    Ring& ring) const;
  template <typename I>
  void EmitRow(int64_t r, const double m[12], Ring& ring, Writer<I>& out) const;
  template <typename I>
  void EmitGridEdges(Writer<I>& out, const CubeAt& at, const double m[12], Ring& ring) const;
  template <typename I>
  void EmitInteriorEdges(Writer<I>& out, const CubeAt& at, const double m[12], Ring& ring) const;
  template <typename I>
  void EmitDiagonals(Writer<I>& out, const CubeAt& at, const double m[12], Ring& ring) const;
  /// crossing(x) gives the crossing edge's extra point (index coordinates), needed only when
  /// the ring has more than four cells.
  template <typename C, typename I>
  void EmitPolygon(
    Writer<I>& out, Ring& ring, T lP, T lQ, const C& crossing, const double m[12]) const;
  // Fill()'s steps for block b (cube rows [r0, r1)): its vertices' global ids, its triangles.
  void FillBlockIds(int64_t r0, int64_t r1, const GlobalIdSpace& space, int64_t* globalIds) const;
  template <typename I>
  bool FillBlockTriangles(int64_t b, int64_t r0, int64_t r1, const double m[12], Writer<I> out,
    bool reverse, I* offsets) const;
  // Rings: return the number of cells (0 if the polygon is not emitted here).
  int GridEdgeRing(const int64_t around[8], int i, int j, int k, int axis, Ring* ring) const;
  int InteriorEdgeRing(int64_t c, int i, int j, int k, int corner, Ring* ring) const;
  int DiagonalRing(
    int64_t c, int64_t rc, int i, int j, int k, int axis, int diagA, int diagB, Ring* ring) const;
  void AddCubeCells(int64_t c, int i, int j, int k, const int* corners, int nCorners,
    const double P[3], const double axisU[3], const double axisW[3], Ring* ring) const;
  double CentreWeight(int i, int j, int k) const;
  void Crossing(const double p[3], double wp, const double q[3], double wq, double out[3]) const;
};
}

#include "mmDualContouring.txx"

#endif
