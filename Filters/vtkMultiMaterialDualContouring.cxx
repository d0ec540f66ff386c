// SPDX-License-Identifier: BSD-3-Clause
//==============================================================================
// vtkMultiMaterialDualContouring: the VTK face of mm::DualContouring.
//
// The filter only validates, converts and dispatches; the algorithm, its terms and the
// argument for manifoldness are in Core/mmDualContouring.h. RequestData:
//  1. find the label array (point data = voxel centres; cell data = voxels) and validate it;
//  2. lay out a *block*: the input piece (ghosts included) plus one background layer on
//     every side where the piece touches the whole extent, in the smallest integer type
//     that holds every label (uint8, uint16, int32, int64); labels outside a non-empty
//     Labels list become background;
//  3. decide which cubes this piece owns (non-ghost cells) and which may appear in polygons;
//  4. run the core (count, allocate, fill) straight into the output arrays, with positions
//     mapped through the image's index-to-physical matrix (origin, spacing, direction).
//==============================================================================
#include "vtkMultiMaterialDualContouring.h"

#include "Core/mmBoundaryFunction.h"
#include "Core/mmDualContouring.h"
#include "Core/mmMemory.h"
#include "mmvtkArrays.h"
#include "mmvtkBlockOwnership.h"
#include "mmvtkInputChecks.h"
#include "mmvtkLabelTable.h"
#include "mmvtkMPI.h"
#include "mmvtkMeshInput.h"
#include "mmvtkVoxelInventory.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataSetAttributes.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMatrix4x4.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
#include <vtkTypeTraits.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>

vtkStandardNewMacro(vtkMultiMaterialDualContouring);

namespace
{
constexpr int GhostLevelsNeeded = 3;

struct PipelineProgress : public mm::ProgressSink
{
  vtkAlgorithm* Algorithm;
  double Lo, Hi;
  PipelineProgress(vtkAlgorithm* a, double lo, double hi)
    : Algorithm(a)
    , Lo(lo)
    , Hi(hi)
  {
  }
  bool Report(double f) override
  {
    this->Algorithm->UpdateProgress(this->Lo + (this->Hi - this->Lo) * f);
    return !this->Algorithm->CheckAbort();
  }
};

// Where the block sits relative to the label array and the global grid.
struct BlockLayout
{
  int ArrayDims[3]; // elements of the label array per axis
  int Pad[3][2];    // background layers added below / above
  int Dims[3];      // block point dimensions
  int Offset[3];    // global grid index of block point 0
  int64_t Size() const { return int64_t(Dims[0]) * Dims[1] * Dims[2]; }
};

// Labels-mode block fill: copy (or map to background) with one-entry caching of the lookup.
struct Selection
{
  std::vector<double> Sorted; // empty = everything selected
  std::vector<std::atomic<unsigned char>>* Seen = nullptr;
  /// The selected labels, sorted, without duplicates and without the background.
  void Choose(std::vector<double> values, double background)
  {
    std::sort(values.begin(), values.end());
    values.erase(std::unique(values.begin(), values.end()), values.end());
    values.erase(std::remove(values.begin(), values.end(), background), values.end());
    this->Sorted = std::move(values);
  }
  /// The selected labels never seen, as "a, b, c"; count gets their number.
  std::string Absent(int& count) const
  {
    std::ostringstream absent;
    count = 0;
    for (size_t n = 0; n < this->Sorted.size(); ++n)
    {
      if (!(*this->Seen)[n])
      {
        absent << (count++ ? ", " : "") << this->Sorted[n];
      }
    }
    return absent.str();
  }
  int Find(double v) const
  {
    auto it = std::lower_bound(this->Sorted.begin(), this->Sorted.end(), v);
    return (it != this->Sorted.end() && *it == v) ? static_cast<int>(it - this->Sorted.begin())
                                                  : -1;
  }
};

// Storage that is written before it is read: no serial zero-fill of a large block.
template <typename V>
struct RawBuffer
{
  std::unique_ptr<V, mm::FreeDeleter> P;
  int64_t N = 0;
  void Allocate(int64_t n)
  {
    this->P.reset(
      static_cast<V*>(mm::AllocateLarge(sizeof(V) * static_cast<size_t>(std::max<int64_t>(n, 1)))));
    if (!this->P)
    {
      throw std::bad_alloc();
    }
    this->N = n;
  }
  V* data() { return this->P.get(); }
  const V* data() const { return this->P.get(); }
  size_t size() const { return static_cast<size_t>(this->N); }
  void Release()
  {
    this->P.reset();
    this->N = 0;
  }
};

template <typename V>
void ReleaseVector(std::vector<V>& v)
{
  std::vector<V>().swap(v);
}

// The range of the values a block fill copied, merged over the threads' chunks.
struct ValueSpan
{
  std::mutex Lock;
  double Lo = std::numeric_limits<double>::max();
  double Hi = std::numeric_limits<double>::lowest();
  template <typename InT>
  void Merge(InT lo, InT hi)
  {
    if (hi < lo)
    {
      return; // nothing copied
    }
    std::lock_guard<std::mutex> guard(this->Lock);
    this->Lo = std::min(this->Lo, static_cast<double>(lo));
    this->Hi = std::max(this->Hi, static_cast<double>(hi));
  }
};

// One row, every label kept, into a narrower (or other) type; lo and hi take the values'
// range. False when a value is not an integer. B may be too narrow for some values (a
// speculative byte fill): those are stored wrapped, and the range tells the caller.
template <typename InT, typename B>
bool CopyLabelRow(const InT* __restrict s, B* __restrict d, int64_t n, InT& lo, InT& hi)
{
  InT l = lo, h = hi;
  if constexpr (std::is_integral<InT>::value)
  {
    for (int64_t i = 0; i < n; ++i) // vectorised: a copy with a min/max
    {
      const InT v = s[i];
      d[i] = static_cast<B>(v);
      l = v < l ? v : l;
      h = v > h ? v : h;
    }
  }
  else
  {
    // Through int32 (vectorised): a value of magnitude below 2^31 is an integer when it
    // survives the round trip. Larger ones are masked to 0 first (their conversion would be
    // undefined), so they, fractions, NaN and infinities fail it and take the exact path.
    using Bits = std::conditional_t<sizeof(InT) == 4, uint32_t, uint64_t>;
    constexpr int Mantissa = sizeof(InT) == 4 ? 23 : 52;
    constexpr Bits Exponent = sizeof(InT) == 4 ? 0xff : 0x7ff, Bias = sizeof(InT) == 4 ? 127 : 1023;
    int failed = 0;
    int32_t ql = std::numeric_limits<int32_t>::max(), qh = std::numeric_limits<int32_t>::min();
    for (int64_t i = 0; i < n; ++i)
    {
      const InT v = s[i];
      Bits bits;
      std::memcpy(&bits, &v, sizeof(v));
      const Bits small = ((bits >> Mantissa) & Exponent) < Bias + 31 ? 1 : 0;
      bits &= Bits(0) - small;
      InT c;
      std::memcpy(&c, &bits, sizeof(c));
      const int32_t q = static_cast<int32_t>(c);
      d[i] = static_cast<B>(q);
      failed |= static_cast<InT>(q) != v ? 1 : 0;
      ql = std::min(ql, q);
      qh = std::max(qh, q);
    }
    if (!failed && n > 0)
    {
      l = std::min(l, static_cast<InT>(ql));
      h = std::max(h, static_cast<InT>(qh));
    }
    for (int64_t i = 0; failed && i < n; ++i)
    {
      const InT v = s[i];
      if (!(std::isfinite(v) && v == std::floor(v)))
      {
        return false;
      }
      const bool fits = v >= static_cast<InT>(std::numeric_limits<B>::lowest()) &&
        v < static_cast<InT>(std::numeric_limits<B>::max()) + InT(1);
      d[i] = fits ? static_cast<B>(v) : B(0);
      l = std::min(l, v);
      h = std::max(h, v);
    }
  }
  lo = l;
  hi = h;
  return true;
}

// One row with a selection: unselected labels become the background (and every selected label
// met is marked seen). False when a value is not an integer.
template <typename InT, typename B>
bool MapLabelRow(const InT* src, B* dst, int64_t n, B background, const Selection& sel)
{
  InT last = src[0];
  B lastOut = background;
  bool haveLast = false;
  for (int64_t i = 0; i < n; ++i)
  {
    const InT v = src[i];
    if (!haveLast || !(v == last))
    {
      const double dv = static_cast<double>(v);
      if (std::is_floating_point<InT>::value && !(dv == std::floor(dv) && std::isfinite(dv)))
      {
        return false;
      }
      const int idx = sel.Find(dv);
      if (idx >= 0)
      {
        (*sel.Seen)[idx].store(1, std::memory_order_relaxed);
      }
      lastOut = idx >= 0 ? static_cast<B>(v) : background;
      last = v;
      haveLast = true;
    }
    dst[i] = lastOut;
  }
  return true;
}

// The padded block of labels; false when the array holds a value that is not an integer.
// With every label kept and InT not B, span gets the values' range.
template <typename InT, typename B>
bool FillLabelBlock(const InT* in, const BlockLayout& L, B background, const Selection& sel,
  RawBuffer<B>& out, ValueSpan& span)
{
  out.Allocate(L.Size());
  std::atomic<bool> fractional(false);
  const int64_t ax = L.ArrayDims[0], axy = int64_t(L.ArrayDims[0]) * L.ArrayDims[1];
  const int64_t bx = L.Dims[0], bxy = int64_t(L.Dims[0]) * L.Dims[1];
  const bool all = sel.Sorted.empty();
  // One pass over the block's slices, in parallel: pad layers get the background, the rest is
  // copied (or mapped) from the array.
  vtkSMPTools::For(0, L.Dims[2],
    [&](int64_t kb, int64_t ke)
    {
      bool integral = true;
      InT lo = std::numeric_limits<InT>::max(), hi = std::numeric_limits<InT>::lowest();
      for (int64_t bk = kb; bk < ke && integral; ++bk)
      {
        const int64_t k = bk - L.Pad[2][0];
        if (k < 0 || k >= L.ArrayDims[2])
        {
          std::fill(out.data() + bxy * bk, out.data() + bxy * (bk + 1), background);
          continue;
        }
        for (int64_t bj = 0; bj < L.Dims[1] && integral; ++bj)
        {
          const int64_t j = bj - L.Pad[1][0];
          B* row = out.data() + bx * bj + bxy * bk;
          if (j < 0 || j >= L.ArrayDims[1])
          {
            std::fill(row, row + bx, background);
            continue;
          }
          std::fill(row, row + L.Pad[0][0], background);
          std::fill(row + L.Pad[0][0] + ax, row + bx, background);
          const InT* src = in + ax * j + axy * k;
          B* dst = row + L.Pad[0][0];
          if (all && std::is_same<InT, B>::value)
          {
            std::memcpy(dst, src, sizeof(B) * static_cast<size_t>(ax)); // every label kept
          }
          else
          {
            integral =
              all ? CopyLabelRow(src, dst, ax, lo, hi) : MapLabelRow(src, dst, ax, background, sel);
          }
        }
      }
      span.Merge(lo, hi);
      if (!integral)
      {
        fractional = true;
      }
    });
  return !fractional;
}

// Iso-value block: binary labels (1 inside, 0 outside), signed values and crossing weights.
template <typename InT>
void FillIsoBlock(const InT* in, const BlockLayout& L, double iso, std::vector<uint8_t>& labels,
  std::vector<float>& signedValues, std::vector<float>& weights)
{
  labels.assign(L.Size(), 0);
  signedValues.assign(L.Size(), -1.0f);
  weights.assign(L.Size(), 1.0f);
  const int64_t ax = L.ArrayDims[0], ay = L.ArrayDims[1], az = L.ArrayDims[2];
  const int64_t bx = L.Dims[0], bxy = int64_t(L.Dims[0]) * L.Dims[1];
  vtkSMPTools::For(0, L.Dims[2],
    [&](int64_t kb, int64_t ke)
    {
      for (int64_t k = kb; k < ke; ++k)
      {
        for (int64_t j = 0; j < L.Dims[1]; ++j)
        {
          for (int64_t i = 0; i < L.Dims[0]; ++i)
          {
            const int64_t si = i - L.Pad[0][0], sj = j - L.Pad[1][0], sk = k - L.Pad[2][0];
            const bool inArray = si >= 0 && sj >= 0 && sk >= 0 && si < ax && sj < ay && sk < az;
            // Pad points copy the weight of the nearest array point, so a crossing into the pad
            // sits half-way; they are always outside.
            const int64_t ci = std::min<int64_t>(std::max<int64_t>(si, 0), ax - 1);
            const int64_t cj = std::min<int64_t>(std::max<int64_t>(sj, 0), ay - 1);
            const int64_t ck = std::min<int64_t>(std::max<int64_t>(sk, 0), az - 1);
            const double v = static_cast<double>(in[ci + ax * (cj + ay * ck)]) - iso;
            const int64_t p = i + bx * j + bxy * k;
            const float w = static_cast<float>(std::max(std::fabs(v), 1e-6));
            weights[p] = w;
            if (inArray && v >= 0)
            {
              labels[p] = 1;
              signedValues[p] = static_cast<float>(v);
            }
            else
            {
              signedValues[p] = inArray ? static_cast<float>(v) : -w;
            }
          }
        }
      }
    });
}

// The values' range (a typed min/max pass; vtkDataArray::GetRange goes through the generic API
// and costs more than the whole contouring on a large label map).
template <typename InT>
void ValueRange(const InT* v, vtkIdType n, double range[2])
{
  ValueSpan span;
  vtkSMPTools::For(0, n,
    [&](vtkIdType b, vtkIdType e)
    {
      InT lo = std::numeric_limits<InT>::max(), hi = std::numeric_limits<InT>::lowest();
      for (vtkIdType i = b; i < e; ++i)
      {
        lo = v[i] < lo ? v[i] : lo;
        hi = v[i] > hi ? v[i] : hi;
      }
      span.Merge(lo, hi);
    });
  range[0] = n > 0 ? span.Lo : 0;
  range[1] = n > 0 ? span.Hi : 0;
}

template <typename OutT, typename B>
void CopyPairs(const std::vector<B>& src, OutT* dst)
{
  vtkSMPTools::For(0, static_cast<vtkIdType>(src.size()),
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType n = b; n < e; ++n)
      {
        dst[n] = static_cast<OutT>(src[n]);
      }
    });
}

// The label histogram of the block-local box of points, from the core's runs of labels.
template <typename B>
void CountFromRuns(
  const mm::DualContouring<B>& dc, const int box[6], std::map<double, int64_t>& out)
{
  out.clear();
  if (sizeof(B) <= 2 && std::is_unsigned<B>::value)
  {
    std::vector<int64_t> hist(size_t(1) << (8 * sizeof(B)), 0);
    dc.ForEachRun(box, [&](B v, int64_t n) { hist[static_cast<size_t>(v)] += n; });
    for (size_t v = 0; v < hist.size(); ++v)
    {
      if (hist[v])
      {
        out[static_cast<double>(v)] = hist[v];
      }
    }
    return;
  }
  B last = B();
  int64_t* slot = nullptr;
  dc.ForEachRun(box,
    [&](B v, int64_t n)
    {
      if (!slot || v != last)
      {
        last = v;
        slot = &out[static_cast<double>(v)];
      }
      *slot += n;
    });
}

// The output's label pairs, of the type the user chose.
void AllocateLabelTuples(vtkDataArray* labels, vtkIdType numTris)
{
  switch (labels->GetDataType())
  {
    vtkTemplateMacro(if (auto* aos = vtkAOSDataArrayTemplate<VTK_TT>::FastDownCast(labels)) {
      mmvtk::AllocateTuples(aos, numTris);
      return;
    });
  }
  labels->SetNumberOfTuples(numTris);
}

template <typename A>
vtkSmartPointer<A> CellStorage(vtkIdType values)
{
  auto a = vtkSmartPointer<A>::New();
  mmvtk::AllocateTuples(a.Get(), values);
  return a;
}

// The output's points and node types, sized by the core once it knows how many vertices it
// places: the vertices are written once, straight into them.
struct OutputPoints : mm::PointStorage
{
  vtkNew<vtkFloatArray> Coords;
  vtkNew<vtkUnsignedCharArray> NodeTypes;
  bool Allocate(int64_t maxPoints, float*& points, uint8_t*& nodeTypes) override
  {
    this->Coords->SetNumberOfComponents(3);
    mmvtk::AllocateTuples(this->Coords.Get(), maxPoints);
    mmvtk::AllocateTuples(this->NodeTypes.Get(), maxPoints);
    points = this->Coords->GetPointer(0);
    nodeTypes = this->NodeTypes->GetPointer(0);
    return true;
  }
};

// The output's arrays, allocated once the core has counted the points and triangles: the core
// writes them in place (the label pairs and ids through buffers only where their types differ).
template <typename B>
struct CoreOutput
{
  vtkSmartPointer<vtkDataArray> Labels, Conn, Offsets;
  vtkNew<vtkIdTypeArray> GlobalIds, CellIds;
  std::vector<B> Pairs;             // when the output label type is not B
  std::vector<int64_t> Gids, Cids;  // when vtkIdType is not int64_t
  bool Direct = true, Small = true; // labels of type B; 32-bit cell storage

  void Allocate(vtkIdType numPts, vtkIdType numTris, int outLabelType)
  {
    this->Labels = vtk::TakeSmartPointer(vtkDataArray::CreateDataArray(outLabelType));
    this->Labels->SetName(vtkMultiMaterialDualContouring::BoundaryLabelsArrayName());
    this->Labels->SetNumberOfComponents(2);
    AllocateLabelTuples(this->Labels, numTris);
    this->Direct = outLabelType == vtkTypeTraits<B>::VTKTypeID();
    this->Pairs.resize(this->Direct ? 0 : 2 * numTris);
    // Global point and cell ids: the same vertex or triangle has the same id in every piece
    // (merging pieces exactly, in the one-piece order).
    this->GlobalIds->SetName("GlobalPointIds");
    mmvtk::AllocateTuples(this->GlobalIds.Get(), numPts);
    this->CellIds->SetName("GlobalCellIds");
    mmvtk::AllocateTuples(this->CellIds.Get(), numTris);
    this->Gids.resize(Ids64 ? 0 : numPts);
    this->Cids.resize(Ids64 ? 0 : numTris);
    // 32-bit cell storage whenever the ids fit (half the memory); 64-bit otherwise.
    this->Small = 3 * numTris + 1 < VTK_INT_MAX && numPts < VTK_INT_MAX;
    if (this->Small)
    {
      this->Conn = CellStorage<vtkTypeInt32Array>(3 * numTris);
      this->Offsets = CellStorage<vtkTypeInt32Array>(numTris + 1);
    }
    else
    {
      this->Conn = CellStorage<vtkTypeInt64Array>(3 * numTris);
      this->Offsets = CellStorage<vtkTypeInt64Array>(numTris + 1);
    }
  }
  // The core's Fill into these arrays: the number of points kept, or -1.
  int64_t Fill(mm::DualContouring<B>& dc, OutputPoints& storage, mm::ProgressSink* progress,
    const mm::GlobalIdSpace& space, bool reverse)
  {
    B* pairs = this->Direct ? static_cast<B*>(this->Labels->GetVoidPointer(0)) : this->Pairs.data();
    int64_t* gids =
      Ids64 ? reinterpret_cast<int64_t*>(this->GlobalIds->GetPointer(0)) : this->Gids.data();
    int64_t* cids =
      Ids64 ? reinterpret_cast<int64_t*>(this->CellIds->GetPointer(0)) : this->Cids.data();
    float* points = storage.Coords->GetPointer(0);
    uint8_t* nodeTypes = storage.NodeTypes->GetPointer(0);
    if (this->Small)
    {
      return dc.Fill(points, static_cast<int32_t*>(this->Conn->GetVoidPointer(0)), pairs, nodeTypes,
        progress, gids, &space, cids, reverse,
        static_cast<int32_t*>(this->Offsets->GetVoidPointer(0)));
    }
    return dc.Fill(points, static_cast<int64_t*>(this->Conn->GetVoidPointer(0)), pairs, nodeTypes,
      progress, gids, &space, cids, reverse,
      static_cast<int64_t*>(this->Offsets->GetVoidPointer(0)));
  }
  // The arrays, trimmed to the used points, into the output polydata.
  void Assemble(OutputPoints& storage, int64_t used, int outLabelType, vtkPolyData* output)
  {
    storage.Coords->SetNumberOfTuples(used);
    storage.NodeTypes->SetNumberOfValues(used);
    if (!Ids64)
    {
      std::copy(this->Gids.begin(), this->Gids.begin() + used, this->GlobalIds->GetPointer(0));
      std::copy(this->Cids.begin(), this->Cids.end(), this->CellIds->GetPointer(0));
    }
    this->GlobalIds->SetNumberOfValues(used);
    if (!this->Direct)
    {
      switch (outLabelType)
      {
        vtkTemplateMacro(
          CopyPairs(this->Pairs, static_cast<VTK_TT*>(this->Labels->GetVoidPointer(0))));
      }
    }
    vtkNew<vtkPoints> points;
    points->SetData(storage.Coords);
    vtkNew<vtkCellArray> polys;
    if (this->Small)
    {
      polys->SetData(vtkTypeInt32Array::SafeDownCast(this->Offsets),
        vtkTypeInt32Array::SafeDownCast(this->Conn));
    }
    else
    {
      polys->SetData(vtkTypeInt64Array::SafeDownCast(this->Offsets),
        vtkTypeInt64Array::SafeDownCast(this->Conn));
    }
    output->SetPoints(points);
    output->SetPolys(polys);
    output->GetCellData()->AddArray(this->Labels);
    output->GetPointData()->AddArray(storage.NodeTypes);
    output->GetPointData()->SetGlobalIds(this->GlobalIds);
    output->GetCellData()->SetGlobalIds(this->CellIds);
  }
  // vtkIdType is int64_t unless VTK was built with 32-bit ids.
  static constexpr bool Ids64 = sizeof(vtkIdType) == sizeof(int64_t);
};

// Run the core on a block of type B and write the output polydata. With countBox (block-local
// points, inclusive), counts receives the histogram of the block's labels there. release()
// frees the block's samples once the core no longer reads them (after Fill, which writes the
// triangles straight into the output's arrays).
template <typename B>
bool RunCore(vtkMultiMaterialDualContouring* self, mm::LabelGrid<B>& grid, mm::Placement placement,
  const double world[12], int outLabelType, const mm::GlobalIdSpace& space, vtkPolyData* output,
  const int* countBox, std::map<double, int64_t>* counts, const std::function<void()>& release)
{
  const double det = world[0] * (world[5] * world[10] - world[6] * world[9]) -
    world[1] * (world[4] * world[10] - world[6] * world[8]) +
    world[2] * (world[4] * world[9] - world[5] * world[8]);
  mm::DualContouring<B> dc;
  PipelineProgress progress(self, 0.1, 0.97);
  OutputPoints storage;
  if (!dc.Build(grid, placement, world, &progress, &storage))
  {
    return false;
  }
  if (countBox && counts)
  {
    CountFromRuns(dc, countBox, *counts);
  }
  const vtkIdType numPts = dc.GetNumberOfPoints(), numTris = dc.GetNumberOfTriangles();
  storage.Coords->SetNumberOfTuples(numPts); // within the room the core asked for
  storage.NodeTypes->SetName(vtkMultiMaterialDualContouring::NodeTypesArrayName());
  storage.NodeTypes->SetNumberOfValues(numPts);
  CoreOutput<B> out;
  out.Allocate(numPts, numTris, outLabelType);
  const int64_t used = out.Fill(dc, storage, &progress, space, det < 0);
  dc.ForgetSamples();
  grid.Labels = nullptr;
  grid.Weights = grid.Signed = nullptr;
  release();
  if (used < 0)
  {
    if (dc.GetMiscounted())
    {
      vtkErrorWithObjectMacro(self, << "Internal error: the triangles written differ from the "
                                       "triangles counted. Please report this with the input.");
    }
    return false;
  }
  out.Assemble(storage, used, outLabelType, output);
  vtkDebugWithObjectMacro(self, << "active cubes " << dc.GetStats().ActiveCubes << ", decomposed "
                                << dc.GetStats().DecomposedCubes << ", triangles " << numTris);
  return true;
}

bool IsIntegralType(int t)
{
  switch (t)
  {
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
    case VTK_UNSIGNED_CHAR:
    case VTK_SHORT:
    case VTK_UNSIGNED_SHORT:
    case VTK_INT:
    case VTK_UNSIGNED_INT:
    case VTK_LONG:
    case VTK_UNSIGNED_LONG:
    case VTK_LONG_LONG:
    case VTK_UNSIGNED_LONG_LONG:
    case VTK_ID_TYPE:
      return true;
    default:
      return false;
  }
}
}

//------------------------------------------------------------------------------
vtkMultiMaterialDualContouring::vtkMultiMaterialDualContouring()
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkMultiMaterialDualContouring::~vtkMultiMaterialDualContouring() = default;

//------------------------------------------------------------------------------
int vtkMultiMaterialDualContouring::FillInputPortInformation(int, vtkInformation* info)
{
  // Any data set is accepted so that a wrong type gets a clear message from RequestData.
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  return 1;
}

int vtkMultiMaterialDualContouring::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int ghosts =
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS());
  if (outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) > 1)
  {
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(),
      ghosts + GhostLevelsNeeded);
  }
  return 1;
}

//------------------------------------------------------------------------------
std::vector<double> vtkMultiMaterialDualContouring::SelectedLabels() const
{
  std::vector<double> selected = this->Labels.Values;
  std::sort(selected.begin(), selected.end());
  return selected;
}

int vtkMultiMaterialDualContouring::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  std::map<double, int64_t> raw;
  bool counted = false;
  const int result = this->ContourPiece(inputVector, outputVector, raw, counted);
  const bool isoMode = this->ContourMode == ISO_VALUE;
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkMultiProcessController* c = mmvtk::DistributedController();
  if (c)
  {
    // Distributed (collective: every rank gets here): the voxel counts of the whole image, for
    // the output's count arrays, the label picker (root rank) and the absent-label warning.
    vtkNew<vtkDoubleArray> mine, all;
    for (const auto& kv : raw)
    {
      mine->InsertNextValue(kv.first);
      mine->InsertNextValue(static_cast<double>(kv.second));
    }
    c->AllGatherV(mine, all);
    raw.clear();
    for (vtkIdType i = 0; i + 1 < all->GetNumberOfValues(); i += 2)
    {
      raw[all->GetValue(i)] += static_cast<int64_t>(all->GetValue(i + 1));
    }
    vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
    if (counted && output)
    {
      mmvtk::SetVoxelCountArrays(output->GetFieldData(),
        mmvtk::ContouredCounts(raw, isoMode, this->BackgroundLabel, this->SelectedLabels()));
    }
    if (!isoMode && c->GetLocalProcessId() == 0 && result)
    {
      std::ostringstream absent;
      int numAbsent = 0;
      for (double v : this->SelectedLabels())
      {
        if (v != this->BackgroundLabel && !raw.count(v))
        {
          absent << (numAbsent++ ? ", " : "") << v;
        }
      }
      if (numAbsent)
      {
        vtkWarningMacro(<< "Label" << (numAbsent > 1 ? "s " : " ") << absent.str()
                        << (numAbsent > 1 ? " do" : " does")
                        << " not occur in the input and produce no surface.");
      }
    }
  }
  // The label picker reads these counts instead of counting the image again.
  const bool valid = !isoMode && input && (counted || c);
  this->InventoryCounts = valid ? mmvtk::ContouredCounts(raw, false, this->BackgroundLabel, {})
                                : std::map<double, int64_t>();
  this->InventoryInputTime = valid ? input->GetMTime() : 0;
  this->InventoryFilterTime = valid ? this->GetMTime() : 0;
  return result;
}

// Everything ContourPiece decides about this process's piece before the core runs.
struct vtkMultiMaterialDualContouring::PieceSetup
{
  vtkDataArray* Array = nullptr;
  bool CellLabels = false; // labels per voxel (cell data) rather than per voxel centre
  int Ext[6];              // the piece's extent (ghosts included)
  int ArrayLo[3], WholeLo[3], WholeHi[3];
  BlockLayout Layout;
  int Valid[6], Owned[6]; // block-local cube ranges, inclusive
  int CountBox[6];        // the label samples this piece counts (array indices, inclusive)
  /// CountBox in block point indices (past the pad layers).
  void BlockCountBox(int box[6]) const
  {
    for (int a = 0; a < 3; ++a)
    {
      box[2 * a] = this->CountBox[2 * a] + this->Layout.Pad[a][0];
      box[2 * a + 1] = this->CountBox[2 * a + 1] + this->Layout.Pad[a][0];
    }
  }
  double World[12]; // global grid index -> physical point
  mm::GlobalIdSpace Space;
};

// ContourPiece, like Flying Edges' passes, is a sequence of named steps:
//  1. CheckProperties, FindLabelArray: the properties, the input and its label array;
//  2. LayOutBlock: the block (piece plus pad layers) and the global id space;
//  3. DecideOwnership: the cubes this piece owns (non-ghost cells) and may use;
//  4. RunIsoValue or RunLabels: build the block and run the core into the output;
//  5. AddPieceArrays: the field arrays (dual cell grid, voxel counts, names, colours).
int vtkMultiMaterialDualContouring::ContourPiece(vtkInformationVector** inputVector,
  vtkInformationVector* outputVector, std::map<double, int64_t>& rawCounts, bool& counted)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkDataObject* inObj = inInfo->Get(vtkDataObject::DATA_OBJECT());
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  vtkImageData* input = vtkImageData::SafeDownCast(inObj);
  if (!input)
  {
    vtkErrorMacro(<< "The input is a " << (inObj ? inObj->GetClassName() : "null object")
                  << ", but Multi-Material Dual Contouring needs a vtkImageData label map. "
                     "Resample the data to an image first (e.g. Resample To Image).");
    return 0;
  }
  std::vector<mm::LabelEntry> labelTable;
  if (!this->CheckProperties(labelTable))
  {
    return 0;
  }
  PieceSetup piece;
  input->GetExtent(piece.Ext);
  const int* ext = piece.Ext;
  if (ext[1] < ext[0] || ext[3] < ext[2] || ext[5] < ext[4])
  {
    if (this->GetNumberOfInputConnections(0) > 0 &&
      inInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) > 1)
    {
      return 1; // an empty piece of a distributed image: nothing to do here
    }
    vtkErrorMacro(<< "The input image has an empty extent (" << ext[0] << " " << ext[1] << " "
                  << ext[2] << " " << ext[3] << " " << ext[4] << " " << ext[5]
                  << "): there are no voxels to contour.");
    return 0;
  }
  const std::string geometryError = mmvtk::CheckImageGeometry(input);
  if (!geometryError.empty())
  {
    vtkErrorMacro(<< geometryError);
    return 0;
  }
  piece.Array = this->FindLabelArray(input, piece.CellLabels);
  if (!piece.Array || !this->LayOutBlock(inInfo, piece.Array, piece))
  {
    return 0;
  }
  if (!this->DecideOwnership(input, piece))
  {
    return 1; // every cell is a ghost: this piece owns nothing
  }
  this->UpdateProgress(0.0);
  bool countedOnTheWay = this->ContourMode == ISO_VALUE;
  const bool ok = this->ContourMode == ISO_VALUE
    ? this->RunIsoValue(piece, output, rawCounts)
    : this->RunLabels(inInfo, piece, output, rawCounts, countedOnTheWay);
  if (!ok)
  {
    output->Initialize();
    return this->CheckAbort() ? 1 : 0;
  }
  this->AddPieceArrays(input, piece, labelTable, rawCounts, countedOnTheWay, output);
  counted = true;
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
// Step 1a: every property in range, and the label names file read.
bool vtkMultiMaterialDualContouring::CheckProperties(std::vector<mm::LabelEntry>& labelTable)
{
  mmvtk::PropertyCheck check;
  check.Choice("ContourMode", this->ContourMode, { "Labels", "Iso-Value" })
    .Choice("VertexPlacement", this->VertexPlacement, { "Mass Point", "QEF" })
    .Finite("IsoValue", this->IsoValue)
    .Labels("Labels", this->Labels.Values)
    .Label("BackgroundLabel", this->BackgroundLabel);
  if (check.Failed())
  {
    vtkErrorMacro(<< check.GetMessage());
    return false;
  }
  if (!this->LabelNamesFile.empty())
  {
    const std::string e = mm::ReadLabelTable(this->LabelNamesFile, labelTable);
    if (!e.empty())
    {
      vtkErrorMacro(<< "Label names: " << e
                    << ". Give a TSV (value, name[, r, g, b]), an "
                       "ITK-SNAP label description, a 3D Slicer colour table or a FreeSurfer LUT, "
                       "or clear Label Names File.");
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
// Step 1b: the array to contour (the one named, else the active point, then cell scalars),
// one component of a type that can hold labels.
vtkDataArray* vtkMultiMaterialDualContouring::FindLabelArray(vtkImageData* input, bool& cellLabels)
{
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkInformation* arrayInfo = this->GetInputArrayInformation(0);
  const char* requested = arrayInfo->Has(vtkDataObject::FIELD_NAME())
    ? arrayInfo->Get(vtkDataObject::FIELD_NAME())
    : nullptr;
  const int requestedAssociation = arrayInfo->Has(vtkDataObject::FIELD_ASSOCIATION())
    ? arrayInfo->Get(vtkDataObject::FIELD_ASSOCIATION())
    : vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* array = nullptr;
  if (requestedAssociation == vtkDataObject::FIELD_ASSOCIATION_POINTS ||
    requestedAssociation == vtkDataObject::FIELD_ASSOCIATION_CELLS)
  {
    array = this->GetInputArrayToProcess(0, input, association);
  }
  else
  {
    // A selection an image cannot have (a table column, say, left over from a default that
    // paraview.simple computed against the active source): use the image's scalars.
    requested = nullptr;
  }
  const bool missingNamed = !array && requested && *requested;
  if (!array)
  {
    // Nothing named: fall back to the active point scalars, then the active cell scalars.
    if ((array = input->GetPointData()->GetScalars()))
    {
      association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
    }
    else if ((array = input->GetCellData()->GetScalars()))
    {
      association = vtkDataObject::FIELD_ASSOCIATION_CELLS;
    }
  }
  if (!array)
  {
    if (missingNamed)
    {
      vtkErrorMacro(<< "The input image has no point or cell array named '" << requested
                    << "' and no scalars. Choose one of its arrays as the label array.");
    }
    else
    {
      vtkErrorMacro(<< "The input image has no label array to contour: select a point or cell "
                       "array (the Label Array property), or give the image point scalars.");
    }
    return nullptr;
  }
  if (missingNamed)
  {
    // paraview.simple may pick the default array from another source than the input.
    vtkWarningMacro(<< "The input image has no array named '" << requested << "'; contouring its "
                    << (association == vtkDataObject::FIELD_ASSOCIATION_CELLS ? "cell" : "point")
                    << " scalars '" << (array->GetName() ? array->GetName() : "") << "' instead.");
  }
  if (array->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro(<< "The array '" << (array->GetName() ? array->GetName() : "") << "' has "
                  << array->GetNumberOfComponents()
                  << " components; labels need one. Extract one component first "
                     "(e.g. Extract Component, or Calculator).");
    return nullptr;
  }
  if (this->ContourMode != ISO_VALUE && !IsIntegralType(array->GetDataType()) &&
    array->GetDataType() != VTK_FLOAT && array->GetDataType() != VTK_DOUBLE)
  {
    vtkErrorMacro(<< "The label array '" << array->GetName() << "' has type "
                  << array->GetDataTypeAsString() << ", which cannot hold labels.");
    return nullptr;
  }
  cellLabels = association == vtkDataObject::FIELD_ASSOCIATION_CELLS;
  return array;
}

//------------------------------------------------------------------------------
// Step 2: the block is the piece plus one background layer on every side where the piece
// touches the whole extent; global cube indices run from -1 (that pad) to the top.
bool vtkMultiMaterialDualContouring::LayOutBlock(
  vtkInformation* inInfo, vtkDataArray* array, PieceSetup& piece)
{
  const int* ext = piece.Ext;
  int wext[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), wext);
  if (wext[1] < wext[0])
  {
    std::copy(ext, ext + 6, wext);
  }
  BlockLayout& layout = piece.Layout;
  const bool cellLabels = piece.CellLabels;
  for (int a = 0; a < 3; ++a)
  {
    const int shrink = cellLabels ? 1 : 0;
    piece.ArrayLo[a] = ext[2 * a];
    layout.ArrayDims[a] = std::max(ext[2 * a + 1] - ext[2 * a] + 1 - shrink, cellLabels ? 1 : 0);
    piece.WholeLo[a] = wext[2 * a];
    piece.WholeHi[a] = wext[2 * a + 1] - shrink;
    if (cellLabels && ext[2 * a + 1] == ext[2 * a])
    {
      layout.ArrayDims[a] = 1; // a single layer of voxels
      piece.WholeHi[a] = piece.WholeLo[a];
    }
  }
  const vtkIdType expected =
    vtkIdType(layout.ArrayDims[0]) * layout.ArrayDims[1] * layout.ArrayDims[2];
  if (array->GetNumberOfTuples() != expected)
  {
    vtkErrorMacro(<< "The array '" << array->GetName() << "' has " << array->GetNumberOfTuples()
                  << " values, but the image has " << expected
                  << (cellLabels ? " cells." : " points."));
    return false;
  }
  const char* axisName[3] = { "X", "Y", "Z" };
  for (int a = 0; a < 3; ++a)
  {
    if (piece.WholeHi[a] - piece.WholeLo[a] + 1 < 2)
    {
      vtkErrorMacro(<< "The image is only one voxel thick along " << axisName[a]
                    << "; dual contouring needs a 3D image with at least 2 voxels per axis. "
                       "Pad or resample the image first.");
      return false;
    }
    const int hi = piece.ArrayLo[a] + layout.ArrayDims[a] - 1;
    layout.Pad[a][0] = piece.ArrayLo[a] == piece.WholeLo[a] ? 1 : 0;
    layout.Pad[a][1] = hi == piece.WholeHi[a] ? 1 : 0;
    layout.Dims[a] = layout.ArrayDims[a] + layout.Pad[a][0] + layout.Pad[a][1];
    layout.Offset[a] = piece.ArrayLo[a] - layout.Pad[a][0];
    piece.Space.Lo[a] = piece.WholeLo[a] - 1;
    piece.Space.Dims[a] = int64_t(piece.WholeHi[a]) - piece.WholeLo[a] + 3;
  }
  return true;
}

//------------------------------------------------------------------------------
// Step 3: the cubes this piece emits (its non-ghost cells, plus the pad cubes at the whole
// extent's border) and those its polygons may use; the samples it counts, so that the pieces'
// counts add up to the whole image's. False when every cell is a ghost.
bool vtkMultiMaterialDualContouring::DecideOwnership(vtkImageData* input, PieceSetup& piece)
{
  const BlockLayout& layout = piece.Layout;
  for (int a = 0; a < 3; ++a)
  {
    piece.Valid[2 * a] = this->PadBoundary ? 0 : layout.Pad[a][0];
    piece.Valid[2 * a + 1] = layout.Dims[a] - 2 - (this->PadBoundary ? 0 : layout.Pad[a][1]);
    piece.Owned[2 * a] = 0;
    piece.Owned[2 * a + 1] = layout.Dims[a] - 2;
    piece.CountBox[2 * a] = 0;
    piece.CountBox[2 * a + 1] = layout.ArrayDims[a] - 1;
  }
  mmvtk::WorldPlacement(input, piece.CellLabels, piece.World);
  vtkUnsignedCharArray* ghosts = input->GetCellGhostArray();
  if (!ghosts)
  {
    return true;
  }
  // The cells of an image are exactly the dual-contouring cubes (point labels) or the voxels
  // (cell labels); the non-ghost ones form a box.
  const int* ext = piece.Ext;
  int cdims[3], lo[3], hi[3];
  for (int a = 0; a < 3; ++a)
  {
    cdims[a] = std::max(ext[2 * a + 1] - ext[2 * a], 1);
  }
  mmvtk::OwnedCellBox(ghosts->GetPointer(0), cdims, lo, hi);
  if (hi[0] < 0)
  {
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    int glo = piece.ArrayLo[a] + lo[a], ghi = piece.ArrayLo[a] + hi[a];
    const bool lastCell = !piece.CellLabels && ghi == piece.WholeHi[a] - 1;
    if (ext[2 * a + 1] > ext[2 * a])
    {
      piece.CountBox[2 * a] = lo[a];
      piece.CountBox[2 * a + 1] = hi[a] + (lastCell ? 1 : 0); // the last point, with the last cell
    }
    if (glo == piece.WholeLo[a])
    {
      glo -= 1; // the pad cube below the image
    }
    if (lastCell)
    {
      ghi += 1; // the pad cube above the image
    }
    piece.Owned[2 * a] = std::max(glo - layout.Offset[a], 0);
    piece.Owned[2 * a + 1] = std::min(ghi - layout.Offset[a], layout.Dims[a] - 2);
  }
  return true;
}

//------------------------------------------------------------------------------
namespace
{
template <typename B>
void SetUpGrid(mm::LabelGrid<B>& grid, const B* labels, const BlockLayout& layout,
  const int valid[6], const int owned[6])
{
  grid.Labels = labels;
  for (int a = 0; a < 3; ++a)
  {
    grid.Dims[a] = layout.Dims[a];
    grid.Offset[a] = layout.Offset[a];
  }
  std::copy(valid, valid + 6, grid.Valid);
  std::copy(owned, owned + 6, grid.Owned);
}

// Every label kept, no boundary function, and a block type as wide as the array's (the
// block type holds every value, so the bits are the same): the core reads the array in
// place, and the background layers around it are virtual.
template <typename B>
bool ReadInPlace(vtkDataArray* array, const Selection& sel, bool boundarySmoothing)
{
  const int type = array->GetDataType();
  return sel.Sorted.empty() && !boundarySmoothing && IsIntegralType(type) &&
    vtkDataArray::GetDataTypeSize(type) == static_cast<vtkIdType>(sizeof(B)) &&
    array->GetNumberOfComponents() == 1;
}

template <typename B>
void SetVirtualPadding(mm::LabelGrid<B>& grid, const BlockLayout& layout)
{
  for (int a = 0; a < 3; ++a)
  {
    grid.Inner[2 * a] = layout.Pad[a][0];
    grid.Inner[2 * a + 1] = layout.Pad[a][0] + layout.ArrayDims[a] - 1;
  }
  grid.RowStride = layout.ArrayDims[0];
  grid.SliceStride = int64_t(layout.ArrayDims[0]) * layout.ArrayDims[1];
}

// The padded block, with unselected labels mapped to the background; false (and an error)
// when the array holds fractional values. span: as FillLabelBlock.
template <typename B>
bool FillBlock(vtkAlgorithm* self, vtkDataArray* array, const BlockLayout& layout, B background,
  const Selection& sel, RawBuffer<B>& labels, ValueSpan& span)
{
  bool integral = true;
  switch (array->GetDataType())
  {
    vtkTemplateMacro(integral = FillLabelBlock(static_cast<const VTK_TT*>(array->GetVoidPointer(0)),
                       layout, background, sel, labels, span));
  }
  if (!integral)
  {
    vtkErrorWithObjectMacro(self, << "The label array '" << array->GetName()
                                  << "' holds fractional (or non-finite) values, so it is not a "
                                     "label map. Round it to integers, or contour it by value "
                                     "(ContourMode = Iso-Value).");
  }
  return integral;
}

// Step 4a: the range of the labels the block type must hold (the background aside), found
// without a pass of its own where it can be: with a selection, the selected labels' (the others
// become background); for 8- and 16-bit unsigned arrays, their type's (they are read in place);
// for 1-byte signed arrays, a min/max pass (then they are read in place). Any other array is
// copied into a byte block on the way, which gives the range; bytes keeps that block when every
// label and the background fit a byte (the common case: the array is read once). False, with an
// error, for fractional values or values beyond what a double holds exactly.
bool BlockRange(vtkAlgorithm* self, vtkDataArray* array, const BlockLayout& layout,
  const Selection& sel, double bg, RawBuffer<uint8_t>& bytes, double range[2])
{
  const int type = array->GetDataType();
  if (!sel.Sorted.empty())
  {
    range[0] = sel.Sorted.front();
    range[1] = sel.Sorted.back();
  }
  else if (type == VTK_UNSIGNED_CHAR || type == VTK_UNSIGNED_SHORT)
  {
    range[0] = 0;
    range[1] = type == VTK_UNSIGNED_CHAR ? 255 : 65535;
  }
  else if (vtkDataArray::GetDataTypeSize(type) == 1)
  {
    switch (type)
    {
      vtkTemplateMacro(ValueRange(
        static_cast<const VTK_TT*>(array->GetVoidPointer(0)), array->GetNumberOfValues(), range));
    }
  }
  else
  {
    ValueSpan span;
    const uint8_t pad = bg >= 0 && bg <= 255 ? static_cast<uint8_t>(bg) : 0;
    if (!FillBlock(self, array, layout, pad, sel, bytes, span))
    {
      return false;
    }
    range[0] = span.Lo <= span.Hi ? span.Lo : 0;
    range[1] = span.Lo <= span.Hi ? span.Hi : 0;
    if (!(std::min(range[0], bg) >= 0 && std::max(range[1], bg) <= 255))
    {
      bytes.Release();
    }
  }
  if (!(range[0] > -mmvtk::LabelLimit && range[1] < mmvtk::LabelLimit))
  {
    const std::string labelError = mmvtk::CheckLabelValues(array);
    if (!labelError.empty())
    {
      vtkErrorWithObjectMacro(self, << labelError);
      return false;
    }
  }
  return true;
}
}

//------------------------------------------------------------------------------
// Step 4, Iso-Value mode: binary labels, signed values and crossing weights, then the core;
// rawCounts gets the numbers of inside (1) and outside (0) samples.
bool vtkMultiMaterialDualContouring::RunIsoValue(
  const PieceSetup& piece, vtkPolyData* output, std::map<double, int64_t>& rawCounts)
{
  std::vector<uint8_t> labels;
  std::vector<float> signedValues, weights;
  vtkDataArray* array = piece.Array;
  switch (array->GetDataType())
  {
    vtkTemplateMacro(FillIsoBlock(static_cast<const VTK_TT*>(array->GetVoidPointer(0)),
      piece.Layout, this->IsoValue, labels, signedValues, weights));
    default:
      vtkErrorMacro(<< "Unsupported array type " << array->GetDataTypeAsString());
      return false;
  }
  mm::LabelGrid<uint8_t> grid;
  SetUpGrid(grid, labels.data(), piece.Layout, piece.Valid, piece.Owned);
  grid.Background = 0;
  grid.Weights = weights.data();
  grid.Signed = signedValues.data();
  const mm::Placement placement =
    this->VertexPlacement == QEF ? mm::Placement::QEF : mm::Placement::MassPoint;
  int box[6];
  piece.BlockCountBox(box);
  return RunCore(this, grid, placement, piece.World, VTK_UNSIGNED_CHAR, piece.Space, output, box,
    &rawCounts,
    [&]
    {
      ReleaseVector(labels);
      ReleaseVector(signedValues);
      ReleaseVector(weights);
    });
}

// Step 4a, Labels mode: the label grid of type B over the block: the bytes BlockRange already
// filled, else the array read in place (virtual background layers), else a padded copy.
template <typename B>
bool SetUpLabelGrid(vtkAlgorithm* self, vtkDataArray* array, const BlockLayout& layout,
  const int valid[6], const int owned[6], const Selection& sel, double bg, bool smoothing,
  RawBuffer<uint8_t>& bytes, RawBuffer<B>& labels, mm::LabelGrid<B>& grid)
{
  if constexpr (std::is_same<B, uint8_t>::value)
  {
    labels = std::move(bytes);
  }
  if (labels.data())
  {
    SetUpGrid(grid, labels.data(), layout, valid, owned);
    return true;
  }
  if (ReadInPlace<B>(array, sel, smoothing))
  {
    SetUpGrid(grid, static_cast<const B*>(array->GetVoidPointer(0)), layout, valid, owned);
    SetVirtualPadding(grid, layout);
    return true;
  }
  ValueSpan span;
  if (!FillBlock(self, array, layout, static_cast<B>(bg), sel, labels, span))
  {
    return false;
  }
  SetUpGrid(grid, labels.data(), layout, valid, owned);
  return true;
}

//------------------------------------------------------------------------------
// Step 4, Labels mode: the labels checked, then the core. The core reads the array in place
// (the background layers around it virtual) when every label is kept and the smallest type that
// holds them is as wide as the array's; otherwise they are copied into a padded block of that
// type (unselected labels become background), which BlockRange may already have filled with
// bytes while it found the range. With every label kept, rawCounts gets the voxel
// counts on the way (counted); a selection hides the others' counts.
bool vtkMultiMaterialDualContouring::RunLabels(vtkInformation* inInfo, const PieceSetup& piece,
  vtkPolyData* output, std::map<double, int64_t>& rawCounts, bool& counted)
{
  vtkDataArray* array = piece.Array;
  const double bg = this->BackgroundLabel;
  const int outType = IsIntegralType(array->GetDataType()) ? array->GetDataType() : VTK_TYPE_INT64;
  Selection sel;
  sel.Choose(this->Labels.Values, bg);
  std::vector<std::atomic<unsigned char>> seen(sel.Sorted.size());
  for (auto& s : seen)
  {
    s = 0;
  }
  sel.Seen = &seen;
  RawBuffer<uint8_t> bytes; // the block, when BlockRange filled it
  double range[2] = { 0, 0 };
  if (!BlockRange(this, array, piece.Layout, sel, bg, bytes, range))
  {
    return false;
  }
  const double lo = std::min(range[0], bg), hi = std::max(range[1], bg);
  const mm::Placement placement =
    this->VertexPlacement == QEF ? mm::Placement::QEF : mm::Placement::MassPoint;

  auto runWith = [&](auto tag) -> bool
  {
    using B = decltype(tag);
    RawBuffer<B> labels;
    mm::LabelGrid<B> grid;
    if (!SetUpLabelGrid(this, array, piece.Layout, piece.Valid, piece.Owned, sel, bg,
          this->BoundarySmoothing, bytes, labels, grid))
    {
      return false;
    }
    if (this->CheckAbort())
    {
      return false;
    }
    std::vector<float> weights;
    grid.Background = static_cast<B>(bg);
    grid.JoinDiagonals = this->JoinDiagonals;
    if (this->BoundarySmoothing)
    {
      weights.resize(labels.size());
      mm::ComputeBoundaryFunction(labels.data(), piece.Layout.Dims, weights.data());
      grid.Weights = weights.data();
    }
    this->UpdateProgress(0.1);
    int box[6];
    piece.BlockCountBox(box);
    counted = sel.Sorted.empty();
    return RunCore(this, grid, placement, piece.World, outType, piece.Space, output, box,
      counted ? &rawCounts : nullptr,
      [&]
      {
        labels.Release();
        ReleaseVector(weights);
      });
  };
  bool ok;
  if (lo >= 0 && hi <= 255)
    ok = runWith(uint8_t());
  else if (lo >= 0 && hi <= 65535)
    ok = runWith(uint16_t());
  else if (lo >= std::numeric_limits<int32_t>::min() && hi <= std::numeric_limits<int32_t>::max())
    ok = runWith(int32_t());
  else
    ok = runWith(int64_t());
  if (!ok)
  {
    return false;
  }
  int numAbsent = 0;
  const std::string absent = sel.Absent(numAbsent);
  if (numAbsent && inInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) <= 1)
  {
    vtkWarningMacro(<< "Label" << (numAbsent > 1 ? "s " : " ") << absent
                    << (numAbsent > 1 ? " do" : " does")
                    << " not occur in the input and produce no surface.");
  }
  return true;
}

//------------------------------------------------------------------------------
// Step 5: the label-sample grid (the dual cells Multi-Material Surface Smoothing keeps each
// vertex in), the voxel counts per label (its Label Voxels volume target), label names and
// colours (from the file, else from the input) and LabelRGB.
void vtkMultiMaterialDualContouring::AddPieceArrays(vtkImageData* input, const PieceSetup& piece,
  const std::vector<mm::LabelEntry>& labelTable, std::map<double, int64_t>& rawCounts, bool counted,
  vtkPolyData* output)
{
  vtkNew<vtkDoubleArray> dualCells;
  dualCells->SetName("DualCellGrid");
  dualCells->SetNumberOfValues(12);
  for (int i = 0; i < 12; ++i)
  {
    dualCells->SetValue(i, piece.World[i]);
  }
  output->GetFieldData()->AddArray(dualCells);
  const bool isoMode = this->ContourMode == ISO_VALUE;
  vtkDataArray* array = piece.Array;
  if (!counted) // a selection: count every label of the array, for the label picker
  {
    mmvtk::RawVoxelCounts(
      array, piece.Layout.ArrayDims, piece.CountBox, isoMode, this->IsoValue, rawCounts);
  }
  mmvtk::SetVoxelCountArrays(output->GetFieldData(),
    mmvtk::ContouredCounts(rawCounts, isoMode, this->BackgroundLabel, this->SelectedLabels()));
  if (!this->LabelNamesFile.empty())
  {
    mmvtk::SetLabelTable(labelTable, output->GetFieldData());
  }
  else
  {
    mmvtk::PassLabelTable(input->GetFieldData(), output->GetFieldData());
  }
  if (!isoMode)
  {
    mmvtk::AddLabelRGB(output); // shown in the atlas colours by default
  }
}

//------------------------------------------------------------------------------
const char* vtkMultiMaterialDualContouring::GetLabelInventory()
{
  this->Inventory.clear();
  vtkImageData* input = this->GetNumberOfInputConnections(0) > 0
    ? vtkImageData::SafeDownCast(this->GetInputDataObject(0, 0))
    : nullptr;
  if (!input || input->GetNumberOfPoints() == 0)
  {
    return this->Inventory.c_str();
  }
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* array = this->GetInputArrayToProcess(0, input, association);
  if (!array)
  {
    array = input->GetPointData()->GetScalars() ? input->GetPointData()->GetScalars()
                                                : input->GetCellData()->GetScalars();
    association = input->GetPointData()->GetScalars() ? vtkDataObject::FIELD_ASSOCIATION_POINTS
                                                      : vtkDataObject::FIELD_ASSOCIATION_CELLS;
  }
  if (!array || array->GetNumberOfComponents() != 1)
  {
    return this->Inventory.c_str();
  }
  vtkUnsignedCharArray* ghosts = association == vtkDataObject::FIELD_ASSOCIATION_CELLS
    ? input->GetCellGhostArray()
    : input->GetPointGhostArray();
  std::map<double, int64_t> counts;
  if (this->InventoryInputTime == input->GetMTime() &&
    this->InventoryFilterTime == this->GetMTime())
  {
    counts = this->InventoryCounts; // the last execution's (the whole image's, distributed)
  }
  else
  {
    std::map<double, int64_t> raw;
    mmvtk::RawVoxelCounts(array, ghosts ? ghosts->GetPointer(0) : nullptr, raw);
    counts = mmvtk::ContouredCounts(raw, false, this->BackgroundLabel, std::vector<double>());
  }
  this->Inventory = mmvtk::VoxelInventory(input, counts, this->LabelNamesFile);
  return this->Inventory.c_str();
}

//------------------------------------------------------------------------------
void vtkMultiMaterialDualContouring::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  this->Labels.Print(os, indent);
  os << indent << "BackgroundLabel: " << this->BackgroundLabel << "\n";
  os << indent << "ContourMode: " << (this->ContourMode == ISO_VALUE ? "IsoValue" : "Labels")
     << "\n";
  os << indent << "IsoValue: " << this->IsoValue << "\n";
  os << indent << "VertexPlacement: " << (this->VertexPlacement == QEF ? "QEF" : "MassPoint")
     << "\n";
  os << indent << "PadBoundary: " << this->PadBoundary << "\n";
  os << indent << "BoundarySmoothing: " << this->BoundarySmoothing << "\n";
  os << indent << "JoinDiagonals: " << this->JoinDiagonals << "\n";
}
