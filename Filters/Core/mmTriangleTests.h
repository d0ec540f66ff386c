// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file mmTriangleTests.h
 * @brief Internal geometric tests shared by the guards (mmDualGuard, mmTriangleGuard): small
 * vectors, the separating-axis test of two triangles with a clearance, the tests of two
 * triangles that share an edge or a corner, the radius ratio, and a uniform grid of triangle
 * boxes (the broad phase). Floating point, conservative where it matters: a pair these call
 * apart is apart.
 */
#ifndef mmTriangleTests_h
#define mmTriangleTests_h

#include "mmMeshCheck.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

namespace mm
{
namespace detail
{
struct V3
{
  double X, Y, Z;
};
inline V3 At(const double* Q, int64_t c)
{
  return { Q[3 * c], Q[3 * c + 1], Q[3 * c + 2] };
}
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
inline bool Separated(const V3 p[3], const V3 r[3], double gap)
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
inline bool EdgeApart(const V3& a, const V3& b, const V3& c, const V3& d)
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
inline bool CornerApart(const V3& u1, const V3& u2, const V3& v1, const V3& v2)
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

// Two triangles sharing one corner or an edge meet only there.
inline bool AdjacentApart(const int64_t* tris, const double* Q, int64_t t, int64_t u)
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

/// The triangle a b c keeps its side: its normal turned by less than 90 degrees from the one
/// of A B C (a move that turns a whole small closed surface inside out passes every other
/// test).
inline bool KeepsSide(const V3& A, const V3& B, const V3& C, const V3& a, const V3& b, const V3& c)
{
  return Dot(Cross(B - A, C - A), Cross(b - a, c - a)) > 0;
}

/// Wedges around a common corner (side[i][0], side[i][1] relative to it, area[i] their cross
/// product), given in any order, project one-to-one onto the plane of their mean normal: each
/// faces that side, and their angles add up to one turn (less than 1.5 turns).
inline bool WedgesOneToOne(const V3 (*side)[2], const V3* area, int64_t k)
{
  V3 sum = { 0, 0, 0 };
  for (int64_t i = 0; i < k; ++i)
    sum = sum + area[i];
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

struct TriangleGrid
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
  /// Calls f(u) for every triangle u listed in a cell of t's range, once per pair: in the first
  /// cell both ranges share (u == t included; the caller filters further).
  template <typename F>
  void ForCandidates(int64_t t, F&& f) const
  {
    const int32_t* rt = &this->Range[6 * t];
    for (int32_t z = rt[2]; z <= rt[5]; ++z)
      for (int32_t y = rt[1]; y <= rt[4]; ++y)
        for (int32_t x = rt[0]; x <= rt[3]; ++x)
        {
          const int64_t id = x + this->N[0] * (y + this->N[1] * int64_t(z));
          for (int64_t k = this->Offsets[id]; k < this->Offsets[id + 1]; ++k)
          {
            const int64_t u = this->Items[k];
            const int32_t* ru = &this->Range[6 * u];
            if (std::max(rt[0], ru[0]) == x && std::max(rt[1], ru[1]) == y &&
              std::max(rt[2], ru[2]) == z)
              f(u);
          }
        }
  }
  /// The closed boxes of t and u, grown by gap, meet.
  bool BoxesMeet(int64_t t, int64_t u, double gap) const
  {
    const double* bt = &this->Boxes[6 * t];
    const double* bu = &this->Boxes[6 * u];
    return !(bu[0] > bt[3] + gap || bt[0] > bu[3] + gap || bu[1] > bt[4] + gap ||
      bt[1] > bu[4] + gap || bu[2] > bt[5] + gap || bt[2] > bu[5] + gap);
  }
  void Build(const double* Q, const int64_t* tris, int64_t nt, double gap)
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

/// For triangle t of the grid's mesh at positions X: calls fail(u) for every triangle u that
/// shares no corner with t, is not skip(u), and comes closer than gap (Separated fails).
template <typename Skip, typename Fail>
void SeparationFailures(const TriangleGrid& g, const double* X, const int64_t* tris, int64_t t,
  double gap, Skip&& skip, Fail&& fail)
{
  const double* st = &g.Spheres[4 * t];
  const int64_t* ct = tris + 3 * t;
  const V3 p[3] = { At(X, ct[0]), At(X, ct[1]), At(X, ct[2]) };
  g.ForCandidates(t,
    [&](int64_t u)
    {
      if (u == t || skip(u) || !g.BoxesMeet(t, u, gap))
        return;
      // Bounding spheres apart by more than the gap: apart (a margin far above rounding).
      const double* su = &g.Spheres[4 * u];
      const double reach = st[3] + su[3] + gap;
      const double d2 = (st[0] - su[0]) * (st[0] - su[0]) + (st[1] - su[1]) * (st[1] - su[1]) +
        (st[2] - su[2]) * (st[2] - su[2]);
      if (d2 > reach * reach * (1 + 1e-9))
        return;
      const int64_t* cu = tris + 3 * u;
      for (int r = 0; r < 3; ++r)
        if (ct[r] == cu[0] || ct[r] == cu[1] || ct[r] == cu[2])
          return;
      const V3 r[3] = { At(X, cu[0]), At(X, cu[1]), At(X, cu[2]) };
      if (!Separated(p, r, gap))
        fail(u);
    });
}

/// The closed pieces of every label's surface (a label's triangles joined across the edges two
/// of them share), each triangle with its orientation relative to the label. A move that keeps
/// every triangle valid and apart can still turn a whole small piece inside out in one step (a
/// point reflection keeps every normal): the sign of each piece's volume must not change.
struct SurfacePieces
{
  std::vector<int64_t> Offsets{ 0 }, Items;        // per piece: 2 * triangle + (1 if flipped)
  std::vector<int64_t> TriPieceOffsets, TriPieces; // pieces of each triangle
  std::vector<unsigned char> Closed;               // per piece: every edge in two triangles

  /// `labels`: 2 per triangle. Per label: its triangles' edges, the pieces (triangles joined
  /// across edges two of them share), which pieces are open, and the pieces appended.
  void Build(const int64_t* tris, int64_t nt, const int64_t* labels)
  {
    std::vector<std::pair<int64_t, int64_t>> inc; // (label, 2 t + side)
    inc.reserve(2 * nt);
    for (int64_t t = 0; t < nt; ++t)
      for (int k = 0; k < 2; ++k)
        inc.emplace_back(labels[2 * t + k], 2 * t + k);
    std::sort(inc.begin(), inc.end());
    std::vector<int64_t> triPiece(2 * nt, -1);
    std::vector<std::array<int64_t, 3>> edges;
    for (size_t lo = 0; lo < inc.size();)
    {
      size_t hi = lo;
      while (hi < inc.size() && inc[hi].first == inc[lo].first)
        ++hi;
      const int64_t n = static_cast<int64_t>(hi - lo);
      const std::vector<int64_t> root = LabelRoots(tris, inc.data() + lo, n, edges);
      const std::vector<unsigned char> open = OpenRoots(edges, root);
      this->AppendPieces(inc.data() + lo, root, open, triPiece);
      lo = hi;
    }
    this->TriPieceOffsets.assign(nt + 1, 0);
    this->TriPieces.clear();
    for (int64_t t = 0; t < nt; ++t)
    {
      for (int k = 0; k < 2; ++k)
        this->TriPieces.push_back(triPiece[2 * t + k]);
      this->TriPieceOffsets[t + 1] = static_cast<int64_t>(this->TriPieces.size());
    }
  }

  /// The n triangle sides inc of one label: their edges (min, max, side index), sorted, and
  /// each side's piece root (union-find across edges used by exactly two sides).
  static std::vector<int64_t> LabelRoots(const int64_t* tris,
    const std::pair<int64_t, int64_t>* inc, int64_t n, std::vector<std::array<int64_t, 3>>& edges)
  {
    std::vector<int64_t> parent(n);
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](int64_t i)
    {
      while (parent[i] != i)
        i = parent[i] = parent[parent[i]];
      return i;
    };
    edges.clear();
    for (int64_t i = 0; i < n; ++i)
    {
      const int64_t* c = tris + 3 * (inc[i].second / 2);
      for (int k = 0; k < 3; ++k)
        edges.push_back({ std::min(c[k], c[(k + 1) % 3]), std::max(c[k], c[(k + 1) % 3]), i });
    }
    std::sort(edges.begin(), edges.end());
    for (size_t a = 0; a < edges.size();)
    {
      size_t b = a;
      while (b < edges.size() && edges[b][0] == edges[a][0] && edges[b][1] == edges[a][1])
        ++b;
      if (b - a == 2)
        parent[find(edges[a][2])] = find(edges[a + 1][2]);
      a = b;
    }
    std::vector<int64_t> root(n);
    for (int64_t i = 0; i < n; ++i)
      root[i] = find(i);
    return root;
  }

  /// Per root: 1 when an edge is used an odd number of times by the piece's own triangles (not
  /// closed; a pocket touching the outside along a non-manifold edge still is).
  static std::vector<unsigned char> OpenRoots(
    const std::vector<std::array<int64_t, 3>>& edges, const std::vector<int64_t>& root)
  {
    std::vector<unsigned char> open(root.size(), 0);
    std::vector<int64_t> roots;
    for (size_t a = 0; a < edges.size();)
    {
      size_t b = a;
      while (b < edges.size() && edges[b][0] == edges[a][0] && edges[b][1] == edges[a][1])
        ++b;
      roots.clear();
      for (size_t e = a; e < b; ++e)
        roots.push_back(root[edges[e][2]]);
      std::sort(roots.begin(), roots.end());
      for (size_t i = 0; i < roots.size();)
      {
        size_t j = i;
        while (j < roots.size() && roots[j] == roots[i])
          ++j;
        if ((j - i) % 2)
          open[roots[i]] = 1;
        i = j;
      }
      a = b;
    }
    return open;
  }

  /// Appends one label's pieces (numbered in order of their first side) with their sides and
  /// closedness; triPiece[side] = its piece.
  void AppendPieces(const std::pair<int64_t, int64_t>* inc, const std::vector<int64_t>& root,
    const std::vector<unsigned char>& open, std::vector<int64_t>& triPiece)
  {
    const int64_t n = static_cast<int64_t>(root.size());
    std::vector<int64_t> piece(n, -1);
    const int64_t first = static_cast<int64_t>(this->Offsets.size()) - 1;
    int64_t count = 0;
    for (int64_t i = 0; i < n; ++i)
      if (piece[root[i]] < 0)
        piece[root[i]] = first + count++;
    std::vector<int64_t> sizes(count, 0);
    for (int64_t i = 0; i < n; ++i)
      ++sizes[piece[root[i]] - first];
    for (int64_t c = 0; c < count; ++c)
      this->Offsets.push_back(this->Offsets.back() + sizes[c]);
    this->Closed.resize(first + count, 1);
    for (int64_t i = 0; i < n; ++i)
      if (open[root[i]])
        this->Closed[piece[root[i]]] = 0;
    this->Items.resize(this->Offsets.back());
    std::vector<int64_t> fill(this->Offsets.begin() + first, this->Offsets.end() - 1);
    for (int64_t i = 0; i < n; ++i)
    {
      const int64_t p = piece[root[i]];
      const int64_t ts = inc[i].second;
      this->Items[fill[p - first]++] = 2 * (ts / 2) + (ts % 2);
      triPiece[ts] = p;
    }
  }

  int64_t Size() const { return static_cast<int64_t>(this->Offsets.size()) - 1; }
  /// The piece's volume at X (relative to its first corner, so exact for a translation).
  double Volume(const double* X, const int64_t* tris, int64_t piece) const
  {
    const int64_t first = this->Items[this->Offsets[piece]] / 2;
    const V3 r = At(X, tris[3 * first]);
    double v = 0;
    for (int64_t i = this->Offsets[piece]; i < this->Offsets[piece + 1]; ++i)
    {
      const int64_t* c = tris + 3 * (this->Items[i] / 2);
      const double d = Dot(At(X, c[0]) - r, Cross(At(X, c[1]) - r, At(X, c[2]) - r));
      v += this->Items[i] % 2 ? -d : d;
    }
    return v / 6;
  }
};

/// The closed pieces with a tested triangle whose volume changes sign (or vanishes) from Xo to
/// Xn: calls fail(t) for each of their triangles. (An open piece has no volume to keep.)
template <typename Fail>
void InvertedPieces(const SurfacePieces& pieces, const int64_t* tris, const double* Xo,
  const double* Xn, const std::vector<int64_t>& tested, Fail&& fail)
{
  std::vector<unsigned char> seen(pieces.Size(), 0);
  std::vector<int64_t> touched;
  for (int64_t t : tested)
    for (int64_t i = pieces.TriPieceOffsets[t]; i < pieces.TriPieceOffsets[t + 1]; ++i)
      if (!seen[pieces.TriPieces[i]] && pieces.Closed[pieces.TriPieces[i]])
      {
        seen[pieces.TriPieces[i]] = 1;
        touched.push_back(pieces.TriPieces[i]);
      }
  for (int64_t p : touched)
  {
    const double vo = pieces.Volume(Xo, tris, p), vn = pieces.Volume(Xn, tris, p);
    if (!(vn != 0) || (vo > 0) != (vn > 0))
      for (int64_t i = pieces.Offsets[p]; i < pieces.Offsets[p + 1]; ++i)
        fail(pieces.Items[i] / 2);
  }
}
}
}

#endif
