// SPDX-License-Identifier: BSD-3-Clause
#include "mmDualGuard.h"

#include "mmMeshCheck.h"

#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace mm
{
namespace
{
struct V3
{
  double X, Y, Z;
};
inline V3 At(const std::vector<double>& Q, int64_t c)
{
  return { Q[3 * c], Q[3 * c + 1], Q[3 * c + 2] };
}
inline V3 operator-(const V3& a, const V3& b)
{
  return { a.X - b.X, a.Y - b.Y, a.Z - b.Z };
}
inline V3 operator+(const V3& a, const V3& b)
{
  return { a.X + b.X, a.Y + b.Y, a.Z + b.Z };
}
inline V3 operator*(double s, const V3& a)
{
  return { s * a.X, s * a.Y, s * a.Z };
}
inline double Dot(const V3& a, const V3& b)
{
  return a.X * b.X + a.Y * b.Y + a.Z * b.Z;
}
inline V3 Cross(const V3& a, const V3& b)
{
  return { a.Y * b.Z - a.Z * b.Y, a.Z * b.X - a.X * b.Z, a.X * b.Y - a.Y * b.X };
}
inline double Norm(const V3& a)
{
  return std::sqrt(Dot(a, a));
}

// Two triangles that share no corner: disjoint with at least `gap` between them along some
// separating axis (face normals, edge-edge cross products, in-plane edge normals).
bool Separated(const V3 p[3], const V3 r[3], double gap)
{
  const V3 ep[3] = { p[1] - p[0], p[2] - p[1], p[0] - p[2] };
  const V3 er[3] = { r[1] - r[0], r[2] - r[1], r[0] - r[2] };
  const V3 np = Cross(ep[0], ep[1]), nr = Cross(er[0], er[1]);
  auto test = [&](const V3& w)
  {
    const double len = Norm(w);
    if (!(len > 0))
      return false;
    double a0 = Dot(w, p[0]), a1 = a0, b0 = Dot(w, r[0]), b1 = b0;
    for (int i = 1; i < 3; ++i)
    {
      const double a = Dot(w, p[i]), b = Dot(w, r[i]);
      a0 = std::min(a0, a);
      a1 = std::max(a1, a);
      b0 = std::min(b0, b);
      b1 = std::max(b1, b);
    }
    return std::max(b0 - a1, a0 - b1) >= gap * len;
  };
  // Neighbours on one smooth sheet are most often apart in the plane: in-plane edge normals
  // before the edge-edge axes (the order does not change the answer).
  if (test(np) || test(nr))
    return true;
  for (int i = 0; i < 3; ++i)
    if (test(Cross(np, ep[i])) || test(Cross(nr, er[i])))
      return true;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (test(Cross(ep[i], er[j])))
        return true;
  return false;
}

// Two triangles sharing the edge (a, b), with third corners c and d: they meet only along the
// edge unless their half-planes around it coincide.
bool EdgeApart(const V3& a, const V3& b, const V3& c, const V3& d)
{
  const V3 e = b - a;
  const double ee = Dot(e, e);
  if (!(ee > 0))
    return false;
  const V3 uc = (c - a) - (Dot(c - a, e) / ee) * e;
  const V3 ud = (d - a) - (Dot(d - a, e) / ee) * e;
  const double lc = Norm(uc), ld = Norm(ud);
  if (!(lc > 0 && ld > 0))
    return false;
  return Dot(uc, ud) < (1 - 5e-7) * lc * ld; // more than 1e-3 rad apart
}

// Two triangles sharing only the corner a (other corners u1, u2 and v1, v2 relative to a):
// they meet only at a iff a plane through a has one wedge on one side and the other wedge
// strictly on the other; the candidates are the face normals, the edge-edge cross products
// and (coplanar wedges) the in-plane edge normals.
bool CornerApart(const V3& u1, const V3& u2, const V3& v1, const V3& v2)
{
  const double lu1 = Norm(u1), lu2 = Norm(u2), lv1 = Norm(v1), lv2 = Norm(v2);
  if (!(lu1 > 0 && lu2 > 0 && lv1 > 0 && lv2 > 0))
    return false;
  // A plane (normal w) through a separates the wedges if one lies on its closed negative
  // side and the other on its closed positive side, and what of them lies on the plane (an
  // edge each, at most) meets only at a.
  auto test = [&](const V3& w)
  {
    const double lw = Norm(w);
    if (!(lw > 0))
      return false;
    const double s[2] = { Dot(w, u1) / (lw * lu1), Dot(w, u2) / (lw * lu2) };
    const double t[2] = { Dot(w, v1) / (lw * lv1), Dot(w, v2) / (lw * lv2) };
    constexpr double on = 1e-12;
    for (int sign = -1; sign <= 1; sign += 2)
    {
      // wedge u on the side of `sign`, wedge v on the other.
      bool ok = true;
      int uOn = -1, vOn = -1, uCount = 0, vCount = 0;
      for (int i = 0; i < 2 && ok; ++i)
      {
        const double su = sign * s[i], tv = -sign * t[i];
        ok = su >= -on && tv >= -on;
        if (su <= on)
        {
          uOn = i;
          ++uCount;
        }
        if (tv <= on)
        {
          vOn = i;
          ++vCount;
        }
      }
      if (!ok)
        continue;
      if (uCount == 0 || vCount == 0)
        return true;
      if (uCount == 1 && vCount == 1)
      {
        const V3& a = uOn ? u2 : u1;
        const V3& b = vOn ? v2 : v1;
        if (Dot(a, b) < (1 - 1e-9) * Norm(a) * Norm(b))
          return true; // two different rays on the plane
      }
    }
    return false;
  };
  const V3 n1 = Cross(u1, u2), n2 = Cross(v1, v2);
  if (test(n1) || test(n2))
    return true;
  const V3 us[2] = { u1, u2 }, vs[2] = { v1, v2 };
  for (const V3& u : us)
    for (const V3& v : vs)
      if (test(Cross(u, v)))
        return true;
  for (int i = 0; i < 2; ++i)
    if (test(Cross(n1, us[i])) || test(Cross(n2, vs[i])))
      return true;
  return false;
}

inline double Ratio(const V3& a, const V3& b, const V3& c)
{
  const double pa[3] = { a.X, a.Y, a.Z }, pb[3] = { b.X, b.Y, b.Z }, pc[3] = { c.X, c.Y, c.Z };
  return RadiusRatio(pa, pb, pc);
}
}

struct DualGuard::Grid
{
  double Origin[3] = { 0, 0, 0 };
  double H = 1;
  int64_t N[3] = { 1, 1, 1 };
  std::vector<int64_t> Offsets, Items; // triangles per cell (CSR)
  std::vector<double> Boxes;           // 6 per triangle: min, max
  std::vector<int32_t> Range;          // 6 per triangle: first and last cell per axis
  std::vector<double> Spheres;         // 4 per triangle: centroid, radius
  std::vector<int64_t> Fill;
  int32_t CellOf(double c, int a) const
  {
    return static_cast<int32_t>(
      std::min<int64_t>(N[a] - 1, std::max<int64_t>(0, static_cast<int64_t>((c - Origin[a]) / H))));
  }
  void Build(const std::vector<double>& Q, const std::vector<int64_t>& tris, int64_t nt, double gap)
  {
    this->Boxes.resize(6 * nt);
    this->Spheres.resize(4 * nt);
    double lo[3] = { 1e300, 1e300, 1e300 }, hi[3] = { -1e300, -1e300, -1e300 }, extent = 0;
    for (int64_t t = 0; t < nt; ++t)
    {
      double* box = &this->Boxes[6 * t];
      for (int a = 0; a < 3; ++a)
      {
        box[a] = std::min(
          { Q[3 * tris[3 * t] + a], Q[3 * tris[3 * t + 1] + a], Q[3 * tris[3 * t + 2] + a] });
        box[3 + a] = std::max(
          { Q[3 * tris[3 * t] + a], Q[3 * tris[3 * t + 1] + a], Q[3 * tris[3 * t + 2] + a] });
        lo[a] = std::min(lo[a], box[a]);
        hi[a] = std::max(hi[a], box[3 + a]);
        extent += box[3 + a] - box[a];
      }
      double* sphere = &this->Spheres[4 * t];
      for (int a = 0; a < 3; ++a)
        sphere[a] =
          (Q[3 * tris[3 * t] + a] + Q[3 * tris[3 * t + 1] + a] + Q[3 * tris[3 * t + 2] + a]) / 3.0;
      double r2 = 0;
      for (int k = 0; k < 3; ++k)
      {
        const double* q = &Q[3 * tris[3 * t + k]];
        r2 = std::max(r2,
          (q[0] - sphere[0]) * (q[0] - sphere[0]) + (q[1] - sphere[1]) * (q[1] - sphere[1]) +
            (q[2] - sphere[2]) * (q[2] - sphere[2]));
      }
      sphere[3] = std::sqrt(r2);
    }
    // Cells of about twice the mean box size; fewer if the surfaces are sparse in their box.
    this->H = 2.0 * extent / (3.0 * double(std::max<int64_t>(1, nt))) + gap;
    if (!(this->H > 0))
      this->H = 1;
    double cells = 1;
    for (int a = 0; a < 3; ++a)
      cells *= (hi[a] - lo[a] + 2 * gap) / this->H + 1;
    if (cells > 4.0 * nt + 1024)
      this->H *= std::cbrt(cells / (4.0 * nt + 1024));
    for (int a = 0; a < 3; ++a)
    {
      this->Origin[a] = lo[a] - gap;
      this->N[a] = static_cast<int64_t>((hi[a] - lo[a] + 2 * gap) / this->H) + 1;
    }
    const int64_t ncell = this->N[0] * this->N[1] * this->N[2];
    this->Range.resize(6 * nt);
    this->Offsets.assign(ncell + 1, 0);
    for (int64_t t = 0; t < nt; ++t)
    {
      const double* box = &this->Boxes[6 * t];
      int32_t* r = &this->Range[6 * t];
      for (int a = 0; a < 3; ++a)
      {
        r[a] = this->CellOf(box[a] - 0.5 * gap, a);
        r[3 + a] = this->CellOf(box[3 + a] + 0.5 * gap, a);
      }
      for (int32_t z = r[2]; z <= r[5]; ++z)
        for (int32_t y = r[1]; y <= r[4]; ++y)
          for (int32_t x = r[0]; x <= r[3]; ++x)
            ++this->Offsets[x + this->N[0] * (y + this->N[1] * int64_t(z)) + 1];
    }
    std::partial_sum(this->Offsets.begin(), this->Offsets.end(), this->Offsets.begin());
    this->Items.resize(this->Offsets.back());
    this->Fill.assign(this->Offsets.begin(), this->Offsets.end() - 1);
    for (int64_t t = 0; t < nt; ++t)
    {
      const int32_t* r = &this->Range[6 * t];
      for (int32_t z = r[2]; z <= r[5]; ++z)
        for (int32_t y = r[1]; y <= r[4]; ++y)
          for (int32_t x = r[0]; x <= r[3]; ++x)
            this->Items[this->Fill[x + this->N[0] * (y + this->N[1] * int64_t(z))]++] = t;
    }
  }
};

DualGuard::~DualGuard() = default;

DualGuard::DualGuard(const SimplexMesh& mesh, const GuardParameters& p)
  : Mesh(mesh)
  , Params(p)
  , Cells(new Grid)
{
  std::vector<double> unused;
  this->Problem = SimplexMeshToTriangles(mesh, -1, unused, this->Tris, SimplexPlacement::Centroid);
  if (!this->Problem.empty())
    return;
  this->NumCorners = static_cast<int64_t>(unused.size() / 3);
  const int64_t nc = this->NumCorners, nv = mesh.NumberOfVertices(), nf = mesh.NumberOfFaces();
  // The simplex vertices that place each corner: the vertices of its faces, faces in index
  // order (the order SimplexMeshToTriangles sums them in, so positions agree bit for bit).
  this->CornerOffsets.assign(nc + 1, 0);
  for (int64_t f = 0; f < nf; ++f)
    this->CornerOffsets[mesh.FaceSource[f] + 1] += mesh.FaceOffsets[f + 1] - mesh.FaceOffsets[f];
  std::partial_sum(
    this->CornerOffsets.begin(), this->CornerOffsets.end(), this->CornerOffsets.begin());
  this->CornerVerts.resize(this->CornerOffsets[nc]);
  {
    std::vector<int64_t> fill(this->CornerOffsets.begin(), this->CornerOffsets.end() - 1);
    for (int64_t f = 0; f < nf; ++f)
      for (int64_t i = mesh.FaceOffsets[f]; i < mesh.FaceOffsets[f + 1]; ++i)
        this->CornerVerts[fill[mesh.FaceSource[f]]++] = mesh.FaceVerts[i];
  }
  // Triangles around each corner.
  this->CornerTriOffsets.assign(nc + 1, 0);
  for (int64_t t = 0; t < nv; ++t)
    for (int k = 0; k < 3; ++k)
      ++this->CornerTriOffsets[this->Tris[3 * t + k] + 1];
  std::partial_sum(
    this->CornerTriOffsets.begin(), this->CornerTriOffsets.end(), this->CornerTriOffsets.begin());
  this->CornerTris.resize(this->CornerTriOffsets[nc]);
  {
    std::vector<int64_t> fill(this->CornerTriOffsets.begin(), this->CornerTriOffsets.end() - 1);
    for (int64_t t = 0; t < nv; ++t)
      for (int k = 0; k < 3; ++k)
        this->CornerTris[fill[this->Tris[3 * t + k]]++] = t;
  }
  // Adjacent pairs in no common face (where sheets of different labels meet): tested one by
  // one; pairs within a face are covered by its fan test.
  std::vector<int64_t> faceStart(nc + 1, 0), faceList(nf);
  for (int64_t f = 0; f < nf; ++f)
    ++faceStart[mesh.FaceSource[f] + 1];
  std::partial_sum(faceStart.begin(), faceStart.end(), faceStart.begin());
  {
    std::vector<int64_t> fill(faceStart.begin(), faceStart.end() - 1);
    for (int64_t f = 0; f < nf; ++f)
      faceList[fill[mesh.FaceSource[f]]++] = f;
  }
  auto inFace = [&](int64_t f, int64_t t)
  {
    for (int64_t i = mesh.FaceOffsets[f]; i < mesh.FaceOffsets[f + 1]; ++i)
      if (mesh.FaceVerts[i] == t)
        return true;
    return false;
  };
  for (int64_t c = 0; c < nc; ++c)
  {
    if (faceStart[c + 1] - faceStart[c] < 2)
      continue; // one face: every triangle around c is in it
    for (int64_t i = this->CornerTriOffsets[c]; i < this->CornerTriOffsets[c + 1]; ++i)
      for (int64_t j = i + 1; j < this->CornerTriOffsets[c + 1]; ++j)
      {
        const int64_t t = this->CornerTris[i], u = this->CornerTris[j];
        bool common = false;
        for (int64_t k = faceStart[c]; k < faceStart[c + 1] && !common; ++k)
          common = inFace(faceList[k], t) && inFace(faceList[k], u);
        if (!common)
        {
          this->CrossPairs.push_back(std::min(t, u));
          this->CrossPairs.push_back(std::max(t, u));
        }
      }
  }
  // A pair sharing an edge is found from both corners: keep it once.
  std::vector<std::pair<int64_t, int64_t>> pairs(this->CrossPairs.size() / 2);
  for (size_t i = 0; i < pairs.size(); ++i)
    pairs[i] = { this->CrossPairs[2 * i], this->CrossPairs[2 * i + 1] };
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  this->CrossPairs.clear();
  for (const auto& q : pairs)
  {
    this->CrossPairs.push_back(q.first);
    this->CrossPairs.push_back(q.second);
  }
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
  V3 sum = { 0, 0, 0 };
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
    sum = sum + area[i];
  }
  const double ls = Norm(sum);
  if (!(ls > 0))
    return false;
  const V3 n = (1.0 / ls) * sum;
  V3 e1 = std::fabs(n.X) < 0.6 ? V3{ 1, 0, 0 } : V3{ 0, 1, 0 };
  e1 = e1 - Dot(e1, n) * n;
  e1 = (1.0 / Norm(e1)) * e1;
  const V3 e2 = Cross(n, e1);
  double turn = 0;
  for (int64_t i = 0; i < k; ++i)
  {
    if (!(Dot(area[i], n) > 1e-3 * Norm(area[i])))
      return false;
    const double x0 = Dot(side[i][0], e1), y0 = Dot(side[i][0], e2);
    const double x1 = Dot(side[i][1], e1), y1 = Dot(side[i][1], e2);
    turn += std::atan2(x0 * y1 - y0 * x1, x0 * x1 + y0 * y1);
  }
  return turn < 3 * M_PI;
}

// Two triangles sharing one corner or an edge meet only there.
bool AdjacentApart(
  const std::vector<int64_t>& tris, const std::vector<double>& Q, int64_t t, int64_t u)
{
  const int64_t* a = &tris[3 * t];
  const int64_t* b = &tris[3 * u];
  int shared = 0, ia[3], ib[3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (a[i] == b[j])
      {
        ia[shared] = i;
        ib[shared] = j;
        ++shared;
      }
  if (shared == 0)
  {
    const V3 p[3] = { At(Q, a[0]), At(Q, a[1]), At(Q, a[2]) };
    const V3 r[3] = { At(Q, b[0]), At(Q, b[1]), At(Q, b[2]) };
    return Separated(p, r, 0);
  }
  if (shared == 3)
    return false;
  if (shared == 2)
  {
    const int ca = 3 - ia[0] - ia[1], cb = 3 - ib[0] - ib[1];
    return EdgeApart(At(Q, a[ia[0]]), At(Q, a[ia[1]]), At(Q, a[ca]), At(Q, b[cb]));
  }
  const V3 o = At(Q, a[ia[0]]);
  return CornerApart(At(Q, a[(ia[0] + 1) % 3]) - o, At(Q, a[(ia[0] + 2) % 3]) - o,
    At(Q, b[(ib[0] + 1) % 3]) - o, At(Q, b[(ib[0] + 2) % 3]) - o);
}
}

GuardCounts DualGuard::Test(const std::vector<double>& Qo, const std::vector<double>& Qn,
  const std::vector<unsigned char>& moved, const std::vector<unsigned char>& test,
  std::vector<unsigned char>& bad)
{
  const SimplexMesh& mesh = this->Mesh;
  const int64_t nv = mesh.NumberOfVertices(), nf = mesh.NumberOfFaces();
  const bool absolute = &Qo == &Qn; // Check(): quality against the bound itself
  const std::vector<int64_t>& tris = this->Tris;
  std::vector<int64_t> movedList;
  for (int64_t t = 0; t < nv; ++t)
    if (test[t])
      movedList.push_back(t);
  struct Local
  {
    std::vector<int64_t> Bad;
    GuardCounts Counts;
  };
  vtkSMPThreadLocal<Local> local;
  const int64_t nm = static_cast<int64_t>(movedList.size());
  const double minRatio = this->Params.MinRadiusRatio;
  // 1. Quality of the moved triangles.
  vtkSMPTools::For(0, nm, 4096,
    [&](int64_t b, int64_t e)
    {
      Local& l = local.Local();
      for (int64_t i = b; i < e; ++i)
      {
        const int64_t t = movedList[i];
        const int64_t* c = &tris[3 * t];
        const double q = Ratio(At(Qn, c[0]), At(Qn, c[1]), At(Qn, c[2]));
        const double bound =
          absolute ? minRatio : std::min(minRatio, Ratio(At(Qo, c[0]), At(Qo, c[1]), At(Qo, c[2])));
        if (!(q >= bound))
        {
          l.Bad.push_back(t);
          ++l.Counts.Quality;
        }
      }
    });
  // 2. Fans of the faces with a moved triangle; the pairs of a fan that is not one-to-one.
  std::vector<int64_t> faces;
  for (int64_t f = 0; f < nf; ++f)
    for (int64_t i = mesh.FaceOffsets[f]; i < mesh.FaceOffsets[f + 1]; ++i)
      if (test[mesh.FaceVerts[i]])
      {
        faces.push_back(f);
        break;
      }
  vtkSMPTools::For(0, static_cast<int64_t>(faces.size()), 2048,
    [&](int64_t b, int64_t e)
    {
      Local& l = local.Local();
      for (int64_t i = b; i < e; ++i)
      {
        const int64_t f = faces[i];
        if (FanInjective(mesh, tris, Qn, f))
          continue;
        // A face is valid if its fan is one-to-one or all its pairs are apart; where not,
        // its moved triangles go back (the face was valid before).
        const int64_t lo = mesh.FaceOffsets[f], hi = mesh.FaceOffsets[f + 1];
        int64_t failing = 0;
        for (int64_t x = lo; x < hi; ++x)
          for (int64_t y = x + 1; y < hi; ++y)
            failing += !AdjacentApart(tris, Qn, mesh.FaceVerts[x], mesh.FaceVerts[y]);
        if (failing)
        {
          l.Counts.Fans += failing;
          for (int64_t x = lo; x < hi; ++x)
            if (moved[mesh.FaceVerts[x]])
              l.Bad.push_back(mesh.FaceVerts[x]);
        }
      }
    });
  // 3. Adjacent pairs of different sheets (junctions).
  vtkSMPTools::For(0, static_cast<int64_t>(this->CrossPairs.size() / 2), 4096,
    [&](int64_t b, int64_t e)
    {
      Local& l = local.Local();
      for (int64_t i = b; i < e; ++i)
      {
        const int64_t t = this->CrossPairs[2 * i], u = this->CrossPairs[2 * i + 1];
        if ((test[t] || test[u]) && !AdjacentApart(tris, Qn, t, u))
        {
          ++l.Counts.Fans;
          if (moved[t])
            l.Bad.push_back(t);
          if (moved[u])
            l.Bad.push_back(u);
        }
      }
    });
  // 4. Pairs sharing no corner: a uniform grid of the triangles' boxes (grown by the clearance),
  // each box listed in every cell it overlaps; a pair is tested in the first cell both boxes
  // overlap only.
  const double gap = this->Params.Clearance;
  if (nv > 0 && nm > 0)
  {
    Grid& g = *this->Cells;
    g.Build(Qn, tris, nv, gap);
    vtkSMPTools::For(0, nm, 1024,
      [&](int64_t b, int64_t e)
      {
        Local& l = local.Local();
        for (int64_t i = b; i < e; ++i)
        {
          const int64_t t = movedList[i];
          const double* bt = &g.Boxes[6 * t];
          const double* st = &g.Spheres[4 * t];
          const int32_t* rt = &g.Range[6 * t];
          const int64_t* ct = &tris[3 * t];
          const V3 p[3] = { At(Qn, ct[0]), At(Qn, ct[1]), At(Qn, ct[2]) };
          for (int32_t z = rt[2]; z <= rt[5]; ++z)
            for (int32_t y = rt[1]; y <= rt[4]; ++y)
              for (int32_t x = rt[0]; x <= rt[3]; ++x)
              {
                const int64_t id = x + g.N[0] * (y + g.N[1] * int64_t(z));
                for (int64_t k = g.Offsets[id]; k < g.Offsets[id + 1]; ++k)
                {
                  const int64_t u = g.Items[k];
                  if (u == t || (test[u] && u < t))
                    continue;
                  const int32_t* ru = &g.Range[6 * u];
                  // The first common cell only.
                  if (std::max(rt[0], ru[0]) != x || std::max(rt[1], ru[1]) != y ||
                    std::max(rt[2], ru[2]) != z)
                    continue;
                  const double* bu = &g.Boxes[6 * u];
                  if (bu[0] > bt[3] + gap || bt[0] > bu[3] + gap || bu[1] > bt[4] + gap ||
                    bt[1] > bu[4] + gap || bu[2] > bt[5] + gap || bt[2] > bu[5] + gap)
                    continue;
                  // Bounding spheres apart by more than the clearance: apart (with a margin
                  // far above rounding).
                  const double* su = &g.Spheres[4 * u];
                  const double reach = st[3] + su[3] + gap;
                  const double d2 = (st[0] - su[0]) * (st[0] - su[0]) +
                    (st[1] - su[1]) * (st[1] - su[1]) + (st[2] - su[2]) * (st[2] - su[2]);
                  if (d2 > reach * reach * (1 + 1e-9))
                    continue;
                  const int64_t* cu = &tris[3 * u];
                  bool adjacent = false;
                  for (int r = 0; r < 3 && !adjacent; ++r)
                    adjacent = ct[r] == cu[0] || ct[r] == cu[1] || ct[r] == cu[2];
                  if (adjacent)
                    continue;
                  const V3 r[3] = { At(Qn, cu[0]), At(Qn, cu[1]), At(Qn, cu[2]) };
                  if (!Separated(p, r, gap))
                  {
                    ++l.Counts.Separated;
                    l.Bad.push_back(t);
                    if (moved[u])
                      l.Bad.push_back(u);
                  }
                }
              }
        }
      });
  }
  GuardCounts total;
  bad.assign(nv, 0);
  for (auto it = local.begin(); it != local.end(); ++it)
  {
    for (int64_t t : it->Bad)
      bad[t] = 1;
    total.Quality += it->Counts.Quality;
    total.Fans += it->Counts.Fans;
    total.Separated += it->Counts.Separated;
  }
  return total;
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
