// SPDX-License-Identifier: BSD-3-Clause
#include "mmDualGuard.h"

#include "mmMeshCheck.h"
#include "mmTriangleTests.h"

#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace mm
{
namespace
{
using namespace detail;

/// Items grouped by key, in the order given (a counting sort): emit(add) calls add(key, item)
/// for every item, the same way twice (once to count, once to fill).
template <typename Emit>
void GroupByKey(
  int64_t numKeys, Emit emit, std::vector<int64_t>& offsets, std::vector<int64_t>& items)
{
  offsets.assign(numKeys + 1, 0);
  emit([&](int64_t key, int64_t) { ++offsets[key + 1]; });
  std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
  items.resize(offsets[numKeys]);
  std::vector<int64_t> fill(offsets.begin(), offsets.end() - 1);
  emit([&](int64_t key, int64_t item) { items[fill[key]++] = item; });
}

/// Pairs of triangles around a corner that lie in no common face (where sheets of different
/// labels meet), each once, as (min, max); pairs within a face are covered by its fan test.
std::vector<int64_t> CrossPairsOf(const SimplexMesh& mesh, int64_t nc,
  const std::vector<int64_t>& cornerTriOffsets, const std::vector<int64_t>& cornerTris)
{
  std::vector<int64_t> faceStart, faceList;
  GroupByKey(
    nc,
    [&](auto add)
    {
      for (int64_t f = 0; f < mesh.NumberOfFaces(); ++f)
        add(mesh.FaceSource[f], f);
    },
    faceStart, faceList);
  auto inFace = [&](int64_t f, int64_t t)
  {
    for (int64_t i = mesh.FaceOffsets[f]; i < mesh.FaceOffsets[f + 1]; ++i)
      if (mesh.FaceVerts[i] == t)
        return true;
    return false;
  };
  std::vector<std::pair<int64_t, int64_t>> pairs;
  for (int64_t c = 0; c < nc; ++c)
  {
    if (faceStart[c + 1] - faceStart[c] < 2)
      continue; // one face: every triangle around c is in it
    for (int64_t i = cornerTriOffsets[c]; i < cornerTriOffsets[c + 1]; ++i)
      for (int64_t j = i + 1; j < cornerTriOffsets[c + 1]; ++j)
      {
        const int64_t t = cornerTris[i], u = cornerTris[j];
        bool common = false;
        for (int64_t k = faceStart[c]; k < faceStart[c + 1] && !common; ++k)
          common = inFace(faceList[k], t) && inFace(faceList[k], u);
        if (!common)
          pairs.emplace_back(std::min(t, u), std::max(t, u));
      }
  }
  // A pair sharing an edge is found from both corners: keep it once.
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  std::vector<int64_t> out;
  for (const auto& q : pairs)
  {
    out.push_back(q.first);
    out.push_back(q.second);
  }
  return out;
}
}

struct DualGuard::Grid : TriangleGrid
{
};

DualGuard::~DualGuard() = default;

DualGuard::DualGuard(const SimplexMesh& mesh, const GuardParameters& p)
  : Mesh(mesh)
  , Params(p)
  , Cells(new Grid)
  , Pieces(new SurfacePieces)
{
  std::vector<double> unused;
  this->Problem = SimplexMeshToTriangles(mesh, -1, unused, this->Tris, SimplexPlacement::Centroid);
  if (!this->Problem.empty())
    return;
  this->NumCorners = static_cast<int64_t>(unused.size() / 3);
  this->Pieces->Build(this->Tris.data(), mesh.NumberOfVertices(), mesh.Pairs.data());
  const int64_t nc = this->NumCorners, nv = mesh.NumberOfVertices(), nf = mesh.NumberOfFaces();
  // The simplex vertices that place each corner: the vertices of its faces, faces in index
  // order (the order SimplexMeshToTriangles sums them in, so positions agree bit for bit).
  GroupByKey(
    nc,
    [&](auto add)
    {
      for (int64_t f = 0; f < nf; ++f)
        for (int64_t i = mesh.FaceOffsets[f]; i < mesh.FaceOffsets[f + 1]; ++i)
          add(mesh.FaceSource[f], mesh.FaceVerts[i]);
    },
    this->CornerOffsets, this->CornerVerts);
  // Triangles around each corner.
  GroupByKey(
    nc,
    [&](auto add)
    {
      for (int64_t t = 0; t < nv; ++t)
        for (int k = 0; k < 3; ++k)
          add(this->Tris[3 * t + k], t);
    },
    this->CornerTriOffsets, this->CornerTris);
  this->CrossPairs = CrossPairsOf(mesh, nc, this->CornerTriOffsets, this->CornerTris);
}

void DualGuard::Place(const std::vector<double>& P, std::vector<double>& Q) const
{
  Q.resize(3 * this->NumCorners);
  vtkSMPTools::For(0, this->NumCorners, 16384,
    [&](int64_t b, int64_t e)
    {
      for (int64_t c = b; c < e; ++c)
      {
        double s[3] = { 0, 0, 0 };
        const int64_t lo = this->CornerOffsets[c], hi = this->CornerOffsets[c + 1];
        for (int64_t i = lo; i < hi; ++i)
          for (int d = 0; d < 3; ++d)
            s[d] += P[3 * this->CornerVerts[i] + d];
        for (int d = 0; d < 3; ++d)
          Q[3 * c + d] = hi > lo ? s[d] / double(hi - lo) : 0.0;
      }
    });
}

namespace
{
// The fan of face f (its label's triangles around the face's corner) projects one-to-one on
// the plane of its mean normal: every triangle faces the same side and the angles at the
// corner add up to one turn.
bool FanInjective(const SimplexMesh& mesh, const std::vector<int64_t>& tris,
  const std::vector<double>& Q, int64_t f)
{
  const int64_t m = mesh.FacePairs[2 * f], c = mesh.FaceSource[f];
  const int64_t lo = mesh.FaceOffsets[f], hi = mesh.FaceOffsets[f + 1];
  const V3 a = At(Q, c);
  V3 area[64], side[64][2];
  const int64_t k = hi - lo;
  if (k > 64 || k < 3)
    return false;
  for (int64_t i = 0; i < k; ++i)
  {
    const int64_t t = mesh.FaceVerts[lo + i];
    int64_t o[3] = { tris[3 * t], tris[3 * t + 1], tris[3 * t + 2] };
    if (mesh.Pairs[2 * t] != m)
      std::swap(o[1], o[2]);
    const int at = o[0] == c ? 0 : (o[1] == c ? 1 : 2);
    side[i][0] = At(Q, o[(at + 1) % 3]) - a;
    side[i][1] = At(Q, o[(at + 2) % 3]) - a;
    area[i] = Cross(side[i][0], side[i][1]);
  }
  return WedgesOneToOne(side, area, k);
}

}

namespace
{
/// One DualGuard::Test: its inputs, the moved triangles, and per thread the triangles that go
/// back and the failures counted. Each pass is a member, run in order.
struct GuardTest
{
  const SimplexMesh& Mesh;
  const std::vector<int64_t>& Tris;
  const std::vector<double>&Qo, &Qn;
  const std::vector<unsigned char>&Moved, &Tested;
  bool Absolute; // Check(): quality against the bound itself
  std::vector<int64_t> MovedList;
  struct Local
  {
    std::vector<int64_t> Bad;
    GuardCounts Counts;
  };
  vtkSMPThreadLocal<Local> Locals;

  void ListMoved()
  {
    for (int64_t t = 0; t < this->Mesh.NumberOfVertices(); ++t)
      if (this->Tested[t])
        this->MovedList.push_back(t);
  }

  /// 1. Quality of the moved triangles: the radius ratio at least the bound (or what it was, if
  /// less), and the same side of their old plane.
  void Quality(double minRatio)
  {
    vtkSMPTools::For(0, static_cast<int64_t>(this->MovedList.size()), 4096,
      [&](int64_t b, int64_t e)
      {
        Local& l = this->Locals.Local();
        const auto &Qo = this->Qo, &Qn = this->Qn;
        for (int64_t i = b; i < e; ++i)
        {
          const int64_t t = this->MovedList[i];
          const int64_t* c = &this->Tris[3 * t];
          const double q = Ratio(At(Qn, c[0]), At(Qn, c[1]), At(Qn, c[2]));
          const double bound = this->Absolute
            ? minRatio
            : std::min(minRatio, Ratio(At(Qo, c[0]), At(Qo, c[1]), At(Qo, c[2])));
          if (!(q >= bound) ||
            (!this->Absolute &&
              !KeepsSide(At(Qo, c[0]), At(Qo, c[1]), At(Qo, c[2]), At(Qn, c[0]), At(Qn, c[1]),
                At(Qn, c[2]))))
          {
            l.Bad.push_back(t);
            ++l.Counts.Quality;
          }
        }
      });
  }

  /// 2. Fans of the faces with a moved triangle; the pairs of a fan that is not one-to-one.
  void Fans()
  {
    const SimplexMesh& mesh = this->Mesh;
    std::vector<int64_t> faces;
    for (int64_t f = 0; f < mesh.NumberOfFaces(); ++f)
      for (int64_t i = mesh.FaceOffsets[f]; i < mesh.FaceOffsets[f + 1]; ++i)
        if (this->Tested[mesh.FaceVerts[i]])
        {
          faces.push_back(f);
          break;
        }
    vtkSMPTools::For(0, static_cast<int64_t>(faces.size()), 2048,
      [&](int64_t b, int64_t e)
      {
        Local& l = this->Locals.Local();
        for (int64_t i = b; i < e; ++i)
        {
          const int64_t f = faces[i];
          if (FanInjective(mesh, this->Tris, this->Qn, f))
            continue;
          // A face is valid if its fan is one-to-one or all its pairs are apart; where not,
          // its moved triangles go back (the face was valid before).
          const int64_t lo = mesh.FaceOffsets[f], hi = mesh.FaceOffsets[f + 1];
          int64_t failing = 0;
          for (int64_t x = lo; x < hi; ++x)
            for (int64_t y = x + 1; y < hi; ++y)
              failing += !AdjacentApart(
                this->Tris.data(), this->Qn.data(), mesh.FaceVerts[x], mesh.FaceVerts[y]);
          if (failing)
          {
            l.Counts.Fans += failing;
            for (int64_t x = lo; x < hi; ++x)
              if (this->Moved[mesh.FaceVerts[x]])
                l.Bad.push_back(mesh.FaceVerts[x]);
          }
        }
      });
  }

  /// 3. Adjacent pairs of different sheets (junctions).
  void Junctions(const std::vector<int64_t>& crossPairs)
  {
    vtkSMPTools::For(0, static_cast<int64_t>(crossPairs.size() / 2), 4096,
      [&](int64_t b, int64_t e)
      {
        Local& l = this->Locals.Local();
        for (int64_t i = b; i < e; ++i)
        {
          const int64_t t = crossPairs[2 * i], u = crossPairs[2 * i + 1];
          if ((this->Tested[t] || this->Tested[u]) &&
            !AdjacentApart(this->Tris.data(), this->Qn.data(), t, u))
          {
            ++l.Counts.Fans;
            if (this->Moved[t])
              l.Bad.push_back(t);
            if (this->Moved[u])
              l.Bad.push_back(u);
          }
        }
      });
  }

  /// 4. Pairs sharing no corner: a uniform grid of the triangles' boxes (grown by the
  /// clearance), each box listed in every cell it overlaps; a pair is tested in the first cell
  /// both boxes overlap only.
  void Separation(TriangleGrid& g, double gap)
  {
    const int64_t nv = this->Mesh.NumberOfVertices();
    const int64_t nm = static_cast<int64_t>(this->MovedList.size());
    if (nv == 0 || nm == 0)
      return;
    g.Build(this->Qn.data(), this->Tris.data(), nv, gap);
    vtkSMPTools::For(0, nm, 1024,
      [&](int64_t b, int64_t e)
      {
        Local& l = this->Locals.Local();
        for (int64_t i = b; i < e; ++i)
        {
          const int64_t t = this->MovedList[i];
          SeparationFailures(
            g, this->Qn.data(), this->Tris.data(), t, gap,
            [&](int64_t u) { return this->Tested[u] && u < t; },
            [&](int64_t u)
            {
              ++l.Counts.Separated;
              l.Bad.push_back(t);
              if (this->Moved[u])
                l.Bad.push_back(u);
            });
        }
      });
  }

  /// 5. Closed pieces that would turn inside out.
  void Pieces(const SurfacePieces& pieces)
  {
    if (this->Absolute)
      return;
    Local& l = this->Locals.Local();
    InvertedPieces(pieces, this->Tris.data(), this->Qo.data(), this->Qn.data(), this->MovedList,
      [&](int64_t t)
      {
        ++l.Counts.Quality;
        if (this->Moved[t])
          l.Bad.push_back(t);
      });
  }

  /// The threads' results: `bad` per triangle, and the counts summed.
  GuardCounts Collect(std::vector<unsigned char>& bad)
  {
    GuardCounts total;
    bad.assign(this->Mesh.NumberOfVertices(), 0);
    for (auto it = this->Locals.begin(); it != this->Locals.end(); ++it)
    {
      for (int64_t t : it->Bad)
        bad[t] = 1;
      total.Quality += it->Counts.Quality;
      total.Fans += it->Counts.Fans;
      total.Separated += it->Counts.Separated;
    }
    return total;
  }
};
}

GuardCounts DualGuard::Test(const std::vector<double>& Qo, const std::vector<double>& Qn,
  const std::vector<unsigned char>& moved, const std::vector<unsigned char>& test,
  std::vector<unsigned char>& bad)
{
  GuardTest pass{ this->Mesh, this->Tris, Qo, Qn, moved, test, &Qo == &Qn, {}, {} };
  pass.ListMoved();
  pass.Quality(this->Params.MinRadiusRatio);
  pass.Fans();
  pass.Junctions(this->CrossPairs);
  pass.Separation(*this->Cells, this->Params.Clearance);
  pass.Pieces(*this->Pieces);
  return pass.Collect(bad);
}

GuardCounts DualGuard::Check(const std::vector<double>& P)
{
  this->Place(P, this->Qnew);
  std::vector<unsigned char> moved(this->Mesh.NumberOfVertices(), 1), bad;
  return this->Test(this->Qnew, this->Qnew, moved, moved, bad);
}

GuardCounts DualGuard::Apply(const std::vector<double>& previous, std::vector<double>& proposed)
{
  const int64_t nv = this->Mesh.NumberOfVertices();
  this->Place(previous, this->Qold);
  this->Place(proposed, this->Qnew);
  std::vector<unsigned char> cornerMoved(this->NumCorners), moved(nv), test(nv), bad;
  std::vector<double> before;
  GuardCounts result;
  auto differ = [](const std::vector<double>& a, const std::vector<double>& b, int64_t c)
  { return a[3 * c] != b[3 * c] || a[3 * c + 1] != b[3 * c + 1] || a[3 * c + 2] != b[3 * c + 2]; };
  auto touches = [this](const std::vector<unsigned char>& corners, int64_t t)
  {
    return corners[this->Tris[3 * t]] || corners[this->Tris[3 * t + 1]] ||
      corners[this->Tris[3 * t + 2]];
  };
  for (int64_t c = 0; c < this->NumCorners; ++c)
    cornerMoved[c] = differ(this->Qold, this->Qnew, c);
  for (int64_t t = 0; t < nv; ++t)
    test[t] = moved[t] = touches(cornerMoved, t);
  for (;;)
  {
    // Round 1 tests every moved triangle; later rounds only those that a put-back changed (the
    // others' pairs passed and are as they were).
    const GuardCounts found = this->Test(this->Qold, this->Qnew, moved, test, bad);
    if (result.Rounds == 0)
    {
      result.Quality = found.Quality;
      result.Fans = found.Fans;
      result.Separated = found.Separated;
    }
    ++result.Rounds;
    if (found.Total() == 0)
      break;
    // Put back the simplex vertices that place the failing triangles' moved corners.
    for (int64_t t = 0; t < nv; ++t)
    {
      if (!bad[t])
        continue;
      for (int k = 0; k < 3; ++k)
      {
        const int64_t c = this->Tris[3 * t + k];
        if (!cornerMoved[c])
          continue;
        for (int64_t i = this->CornerOffsets[c]; i < this->CornerOffsets[c + 1]; ++i)
        {
          const int64_t v = this->CornerVerts[i];
          if (proposed[3 * v] != previous[3 * v] || proposed[3 * v + 1] != previous[3 * v + 1] ||
            proposed[3 * v + 2] != previous[3 * v + 2])
          {
            std::copy(&previous[3 * v], &previous[3 * v] + 3, &proposed[3 * v]);
            ++result.PutBack;
          }
        }
      }
    }
    before.swap(this->Qnew);
    this->Place(proposed, this->Qnew);
    std::vector<unsigned char> changed(this->NumCorners);
    for (int64_t c = 0; c < this->NumCorners; ++c)
    {
      changed[c] = differ(before, this->Qnew, c);
      cornerMoved[c] = cornerMoved[c] && differ(this->Qold, this->Qnew, c);
    }
    for (int64_t t = 0; t < nv; ++t)
    {
      test[t] = touches(changed, t);
      moved[t] = touches(cornerMoved, t);
    }
  }
  return result;
}

std::vector<std::pair<int64_t, double>> DualGuard::MinRadiusRatios(
  const std::vector<double>& P) const
{
  std::vector<double> Q;
  this->Place(P, Q);
  std::vector<std::pair<int64_t, double>> out;
  for (int64_t t = 0; t < this->Mesh.NumberOfVertices(); ++t)
  {
    const int64_t* c = &this->Tris[3 * t];
    const double q = Ratio(At(Q, c[0]), At(Q, c[1]), At(Q, c[2]));
    for (int s = 0; s < 2; ++s)
    {
      const int64_t l = this->Mesh.Pairs[2 * t + s];
      if (l == this->Mesh.Background)
        continue;
      auto it = std::lower_bound(out.begin(), out.end(), std::make_pair(l, -1e300));
      if (it == out.end() || it->first != l)
        out.insert(it, { l, q });
      else
        it->second = std::min(it->second, q);
    }
  }
  return out;
}
}
