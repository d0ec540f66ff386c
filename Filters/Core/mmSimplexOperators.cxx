// SPDX-License-Identifier: BSD-3-Clause
// Delingette's topology operators on the multi-material editor: TO1 (edge removal), the edge
// exchange, TO2 (face split), TO3 (handle or bridge) and TO4 (cut). Each checks its target,
// edits every sub-mesh that holds it inside one transaction, and commits or rolls back; the
// operators and their refusals are described in mmSimplexTopology.h.
#include "mmExactPredicates.h"
#include "mmIntersections.h"
#include "mmSimplexEditorDetail.h"
#include "mmSimplexTopology.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace mm
{
using namespace detail;

// ---- TO1 ------------------------------------------------------------------------------------
std::string SimplexEditor::TO1(int64_t faceA, int64_t faceB)
{
  if (faceA < 0 || faceB < 0 || faceA >= this->NumberOfEditorFaces() ||
    faceB >= this->NumberOfEditorFaces() || !this->FAlive[faceA] || !this->FAlive[faceB])
    return "TO1 needs two existing faces";
  if (faceA == faceB || this->Twin(faceA) == faceB)
    return "TO1 needs two different faces";
  const auto& a = this->FV[faceA];
  int64_t u = -1, w = -1;
  int common = 0;
  for (size_t i = 0; i < a.size(); ++i)
  {
    const int64_t x = a[i], y = a[(i + 1) % a.size()];
    if (EdgePosition(this->FV[faceB], x, y) >= 0)
    {
      u = x;
      w = y;
      ++common;
    }
  }
  if (common != 1)
    return "TO1 needs two adjacent faces (they share " + Str(common) + " edges, not 1)";
  return this->TO1Edge(u, w);
}

std::string SimplexEditor::TO1Edge(int64_t u, int64_t w)
{
  const int64_t nv = this->NumberOfEditorVertices();
  if (u < 0 || w < 0 || u >= nv || w >= nv || !this->VAlive[u] || !this->VAlive[w] || u == w)
    return "TO1 needs an edge between two existing vertices";
  const auto labels = this->LabelSet(u);
  if (labels != this->LabelSet(w))
    return "TO1 would break a junction: the edge's vertices belong to different materials (" +
      SetStr(labels) + " and " + SetStr(this->LabelSet(w)) + ")";
  struct Part
  {
    int64_t M, A, B, C, D;
  };
  std::vector<Part> parts;
  for (int64_t m : labels)
  {
    int64_t star[4];
    if (!this->EdgeStar(u, w, m, star))
      return "TO1: vertices " + Str(u) + " and " + Str(w) + " are not adjacent in material " +
        Str(m);
    Part p{ m, star[0], star[1], star[2], star[3] };
    if (p.C == p.D || p.C < 0 || p.D < 0)
      return "TO1: the faces at the two ends of the edge are the same face";
    if (this->FV[p.C].size() < 4 || this->FV[p.D].size() < 4)
      return "TO1 would leave a face below 3 sides (a face at an end of the edge has " +
        Str(std::min(this->FV[p.C].size(), this->FV[p.D].size())) + ")";
    if (this->FV[p.A].size() + this->FV[p.B].size() < 7)
      return "TO1 would merge two faces into one of fewer than 3 sides";
    parts.push_back(p);
  }
  // Merging the faces joins their triangle-mesh vertices: refused when both are also used by
  // other materials (that would pinch them).
  const int64_t sa = this->FS[parts[0].A], sb = this->FS[parts[0].B];
  const auto outA = this->OutsideLabels(sa, labels), outB = this->OutsideLabels(sb, labels);
  if (!outA.empty() && !outB.empty())
    return "TO1 would break a junction: both merged faces meet material " + Str(outA[0]) +
      " (their triangle vertices would be joined)";
  const int64_t keep = outB.empty() ? sa : sb;
  this->Begin();
  for (const Part& p : parts)
  {
    const auto& A = this->FV[p.A];
    const auto& B = this->FV[p.B];
    // A runs u -> w, B runs w -> u: merged = A from after w to before u, then B from after u
    // to before w.
    const int ia = Position(A, w), ib = Position(B, u);
    std::vector<int64_t> merged;
    for (size_t i = 1; i + 1 < A.size(); ++i)
      merged.push_back(A[(ia + i) % A.size()]);
    for (size_t i = 1; i + 1 < B.size(); ++i)
      merged.push_back(B[(ib + i) % B.size()]);
    auto C = this->FV[p.C];
    C.erase(std::remove(C.begin(), C.end(), u), C.end());
    auto D = this->FV[p.D];
    D.erase(std::remove(D.begin(), D.end(), w), D.end());
    this->SetFace(p.A, merged);
    this->SetSource(p.A, keep);
    this->KillFace(p.B);
    this->SetFace(p.C, C);
    this->SetFace(p.D, D);
  }
  this->KillVertex(u);
  this->KillVertex(w);
  return this->Commit();
}

// ---- Exchange -------------------------------------------------------------------------------
std::string SimplexEditor::Exchange(int64_t u, int64_t w)
{
  const int64_t nv = this->NumberOfEditorVertices();
  if (u < 0 || w < 0 || u >= nv || w >= nv || !this->VAlive[u] || !this->VAlive[w] || u == w)
    return "Exchange needs an edge between two existing vertices";
  const auto labels = this->LabelSet(u);
  if (labels != this->LabelSet(w))
    return "Exchange would break a junction: the edge's vertices belong to different materials";
  struct Part
  {
    int64_t A, B, C, D;
  };
  std::vector<Part> parts;
  for (int64_t m : labels)
  {
    int64_t star[4];
    if (!this->EdgeStar(u, w, m, star))
      return "Exchange: the vertices are not adjacent in material " + Str(m);
    Part p{ star[0], star[1], star[2], star[3] };
    if (p.C < 0 || p.D < 0 || p.C == p.D)
      return "Exchange: the faces at the ends of the edge are the same face";
    if (this->FV[p.A].size() < 4 || this->FV[p.B].size() < 4)
      return "Exchange would leave a face below 3 sides";
    parts.push_back(p);
  }
  this->Begin();
  for (const Part& p : parts)
  {
    // A runs u -> w: drop w. B runs w -> u: drop u. C: insert w before u. D: insert u before w.
    auto A = this->FV[p.A];
    A.erase(std::remove(A.begin(), A.end(), w), A.end());
    auto B = this->FV[p.B];
    B.erase(std::remove(B.begin(), B.end(), u), B.end());
    auto C = this->FV[p.C];
    C.insert(C.begin() + Position(C, u), w);
    auto D = this->FV[p.D];
    D.insert(D.begin() + Position(D, w), u);
    this->SetFace(p.A, A);
    this->SetFace(p.B, B);
    this->SetFace(p.C, C);
    this->SetFace(p.D, D);
  }
  return this->Commit();
}

// ---- TO2 ------------------------------------------------------------------------------------
std::string SimplexEditor::TO2(int64_t face, int edge1, int edge2)
{
  if (face < 0 || face >= this->NumberOfEditorFaces() || !this->FAlive[face])
    return "TO2 needs an existing face";
  std::vector<int64_t> faces;
  auto labels = this->FaceLabelSet(face, faces);
  std::sort(labels.begin(), labels.end());
  const std::vector<int64_t> C = this->FV[face];
  const int k = static_cast<int>(C.size());
  if (edge1 < 0 && edge2 < 0)
  {
    // Most even halves (sizes d + 2 and k - d + 2), then the shortest cut.
    double best = std::numeric_limits<double>::max();
    const int d = k / 2;
    for (int i = 0; i < k; ++i)
    {
      const int j = (i + d) % k;
      double mi[3], mj[3];
      for (int c = 0; c < 3; ++c)
      {
        mi[c] = 0.5 * (this->P[3 * C[i] + c] + this->P[3 * C[(i + 1) % k] + c]);
        mj[c] = 0.5 * (this->P[3 * C[j] + c] + this->P[3 * C[(j + 1) % k] + c]);
      }
      const double len = Dist(mi, mj);
      if (len < best)
      {
        best = len;
        edge1 = i;
        edge2 = j;
      }
    }
  }
  if (edge1 < 0 || edge2 < 0 || edge1 >= k || edge2 >= k || edge1 == edge2)
    return "TO2 needs two different edges of the face (indices 0.." + Str(k - 1) + ")";
  const int64_t e[2][2] = { { C[edge1], C[(edge1 + 1) % k] }, { C[edge2], C[(edge2 + 1) % k] } };
  for (const auto& ed : e)
  {
    std::vector<int64_t> edgeLabels;
    int64_t l[2];
    const int n = this->Labels(ed[0], l);
    for (int i = 0; i < n; ++i)
      if (this->Adjacent(ed[0], ed[1], l[i]))
        edgeLabels.push_back(l[i]);
    std::sort(edgeLabels.begin(), edgeLabels.end());
    if (edgeLabels != labels)
      return "TO2 would break a junction: the cut edge (" + Str(ed[0]) + ", " + Str(ed[1]) +
        ") belongs to materials " + SetStr(edgeLabels) + ", the face to " + SetStr(labels);
  }
  // Sides: side 1 = C[edge1+1 .. edge2], side 2 the rest. Vertices that also belong to other
  // materials tie the face's triangle vertex to their side.
  int junction[2] = { 0, 0 };
  for (int i = 0; i < k; ++i)
  {
    const bool side1 = ((i - edge1 - 1 + k) % k) <= ((edge2 - edge1 - 1 + k) % k);
    if (this->LabelSet(C[i]) != labels)
      ++junction[side1 ? 0 : 1];
  }
  if (junction[0] && junction[1])
    return "TO2 would break a junction: vertices on both sides of the cut also belong to "
           "other materials";
  const int keepSide = junction[1] ? 1 : 0;
  // New vertices' label pairs: copied from an end of their edge that belongs to exactly the
  // face's materials.
  int64_t pairs[2][2];
  for (int c = 0; c < 2; ++c)
  {
    int64_t src = -1;
    for (int x = 0; x < 2 && src < 0; ++x)
      if (this->LabelSet(e[c][x]) == labels)
        src = e[c][x];
    if (src < 0)
      return "TO2 would break a junction: both ends of the cut edge (" + Str(e[c][0]) + ", " +
        Str(e[c][1]) + ") also belong to other materials";
    pairs[c][0] = this->Pair[2 * src];
    pairs[c][1] = this->Pair[2 * src + 1];
  }
  for (int64_t f : faces)
  {
    const int64_t m = this->FL[f];
    for (const auto& ed : e)
    {
      int64_t x, y;
      this->EdgeFaces(ed[0], ed[1], m, x, y);
      if (x == f || y == f)
        continue;
      return "TO2: the cut edge (" + Str(ed[0]) + ", " + Str(ed[1]) + ") is not on the face";
    }
  }
  double pa[3], pb[3];
  for (int c = 0; c < 3; ++c)
  {
    const double p1 = this->P[3 * e[0][0] + c], p2 = this->P[3 * e[0][1] + c];
    const double p3 = this->P[3 * e[1][0] + c], p4 = this->P[3 * e[1][1] + c];
    pa[c] = (p1 + p2 + 0.5 * (p3 + p4)) / 3.0;
    pb[c] = (p3 + p4 + 0.5 * (p1 + p2)) / 3.0;
  }
  this->Begin();
  const int64_t A = this->NewVertex(pa, pairs[0]);
  const int64_t B = this->NewVertex(pb, pairs[1]);
  const int64_t newSource = this->NewSource();
  const int64_t side1Vertex = C[(edge1 + 1) % k];
  std::string error;
  for (int64_t f : faces)
  {
    const int64_t m = this->FL[f];
    const auto Cl = this->FV[f];
    const int kl = static_cast<int>(Cl.size());
    const int pA = EdgePosition(Cl, e[0][0], e[0][1]);
    const int pB = EdgePosition(Cl, e[1][0], e[1][1]);
    std::vector<int64_t> c1{ A }, c2{ B };
    for (int64_t v : Chain(Cl, (pA + 1) % kl, pB))
      c1.push_back(v);
    c1.push_back(B);
    for (int64_t v : Chain(Cl, (pB + 1) % kl, pA))
      c2.push_back(v);
    c2.push_back(A);
    if (Position(c1, side1Vertex) < 0)
      std::swap(c1, c2); // c1 is side 1
    // Faces across the cut edges gain the new vertices.
    int64_t across[2];
    for (int c = 0; c < 2; ++c)
    {
      int64_t x, y;
      this->EdgeFaces(e[c][0], e[c][1], m, x, y);
      across[c] = x == f ? y : x;
    }
    if (across[0] == across[1])
    {
      error = "TO2: the same face lies across both cut edges";
      break;
    }
    for (int c = 0; c < 2; ++c)
    {
      auto E = this->FV[across[c]];
      const int pe = EdgePosition(E, e[c][0], e[c][1]);
      E.insert(E.begin() + pe + 1, c == 0 ? A : B);
      this->SetFace(across[c], E);
    }
    this->SetFace(f, keepSide == 0 ? c1 : c2);
    this->NewFace(keepSide == 0 ? c2 : c1, m, newSource);
  }
  if (!error.empty())
  {
    this->Rollback();
    return error;
  }
  return this->Commit();
}

// ---- TO3 ------------------------------------------------------------------------------------
std::string SimplexEditor::TO3(int64_t faceA, int64_t faceB, std::vector<int64_t>* ring)
{
  const int64_t nf = this->NumberOfEditorFaces();
  if (faceA < 0 || faceB < 0 || faceA >= nf || faceB >= nf || !this->FAlive[faceA] ||
    !this->FAlive[faceB])
    return "TO3 needs two existing faces";
  std::vector<int64_t> facesA, facesB;
  auto labels = this->FaceLabelSet(faceA, facesA);
  auto labelsB = this->FaceLabelSet(faceB, facesB);
  std::sort(labels.begin(), labels.end());
  std::sort(labelsB.begin(), labelsB.end());
  if (faceA == faceB || this->Twin(faceA) == faceB)
    return "TO3 needs two different faces";
  if (labels != labelsB)
    return "TO3 needs two faces of the same materials (" + SetStr(labels) + " and " +
      SetStr(labelsB) + ")";
  const auto& A = this->FV[faceA];
  const auto& B = this->FV[faceB];
  const int k = static_cast<int>(A.size());
  if (B.size() != A.size())
    return "TO3 needs two faces with the same number of vertices (" + Str(A.size()) + " and " +
      Str(B.size()) + ")";
  for (int64_t v : A)
  {
    if (Position(B, v) >= 0)
      return "TO3 needs two faces without a common vertex";
  }
  for (const auto* F : { &A, &B })
    for (int64_t v : *F)
      if (this->LabelSet(v) != labels)
        return "TO3 would break a junction: vertex " + Str(v) + " also belongs to materials " +
          SetStr(this->LabelSet(v)) + " other than the faces' " + SetStr(labels);
  // Outer neighbours in the first label, rotation with the shortest new edges; b index of a_i
  // is (c - i) mod k (the opposite sense).
  const int64_t m0 = this->FL[faceA];
  auto outer = [&](int64_t v, const std::vector<int64_t>& ring, int64_t m)
  {
    const int s = this->Slot(v, m);
    for (int j = 0; j < 3; ++j)
    {
      const int64_t f = this->VF[6 * v + 3 * s + j];
      const auto& c = this->FV[f];
      const int p = Position(c, v), kk = static_cast<int>(c.size());
      for (int64_t x : { c[(p + 1) % kk], c[(p + kk - 1) % kk] })
        if (Position(ring, x) < 0)
          return x;
    }
    return int64_t(-1);
  };
  std::vector<int64_t> oa(k), ob(k);
  for (int i = 0; i < k; ++i)
  {
    oa[i] = outer(A[i], A, m0);
    ob[i] = outer(B[i], B, m0);
    if (Position(B, oa[i]) >= 0 || Position(A, ob[i]) >= 0)
      return "TO3 needs two faces that are not adjacent";
  }
  int best = 0;
  double bestLen = std::numeric_limits<double>::max();
  for (int c = 0; c < k; ++c)
  {
    double len = 0;
    for (int i = 0; i < k; ++i)
      len += Dist(&this->P[3 * oa[i]], &this->P[3 * ob[((c - i) % k + k) % k]]);
    if (len < bestLen)
    {
      bestLen = len;
      best = c;
    }
  }
  auto partner = [&](int64_t a) { // the B vertex paired with A vertex a
    const int i = Position(A, a);
    return B[((best - i) % k + k) % k];
  };
  // Per label: the faces around A and B, merged pairwise.
  struct Merge
  {
    int64_t M, G, H;
    std::vector<int64_t> Verts;
  };
  std::vector<Merge> merges;
  std::vector<int64_t> keepSources;
  for (size_t li = 0; li < facesA.size(); ++li)
  {
    const int64_t fa = facesA[li];
    const int64_t m = this->FL[fa];
    int64_t fb = -1;
    for (int64_t f : facesB)
      if (this->FL[f] == m)
        fb = f;
    if (fb < 0)
      return "TO3: face " + Str(faceB) + " has no face in material " + Str(m);
    const auto& Al = this->FV[fa];
    for (int i = 0; i < k; ++i)
    {
      const int64_t a1 = Al[i], a2 = Al[(i + 1) % k];
      int64_t x, y;
      this->EdgeFaces(a1, a2, m, x, y);
      const int64_t G = x == fa ? y : x;
      const int64_t b1 = partner(a1), b2 = partner(a2);
      this->EdgeFaces(b1, b2, m, x, y);
      const int64_t H = x == fb ? y : x;
      if (G < 0 || H < 0 || G == H || G == fb || H == fa)
        return "TO3 needs two faces with no face adjacent to both";
      // G = (g0..gr, a', a''), H = (h0..hs, b', b''): join gr-partner(a') and g0-partner(a'').
      const auto& g = this->FV[G];
      const auto& h = this->FV[H];
      const int kg = static_cast<int>(g.size()), kh = static_cast<int>(h.size());
      int pg = EdgePosition(g, a1, a2), ph = EdgePosition(h, b1, b2);
      const int64_t aFirst = g[pg], bFirst = h[ph];
      // Chains without the ring vertices.
      std::vector<int64_t> chainG = Chain(g, (pg + 2) % kg, (pg + kg - 1) % kg);
      std::vector<int64_t> chainH = Chain(h, (ph + 2) % kh, (ph + kh - 1) % kh);
      // chainG ends next to aFirst; its partner's outer neighbour must start chainH: i.e.
      // partner(aFirst) must be H's second ring vertex.
      if (partner(aFirst) != h[(ph + 1) % kh] || partner(g[(pg + 1) % kg]) != bFirst)
        return "TO3: the faces' orientations do not allow a consistent bridge";
      Merge mg{ m, G, H, chainG };
      mg.Verts.insert(mg.Verts.end(), chainH.begin(), chainH.end());
      const auto outG = this->OutsideLabels(this->FS[G], labels);
      const auto outH = this->OutsideLabels(this->FS[H], labels);
      if (!outG.empty() && !outH.empty())
        return "TO3 would break a junction: two merged faces both meet material " + Str(outG[0]);
      keepSources.push_back(outH.empty() ? this->FS[G] : this->FS[H]);
      merges.push_back(std::move(mg));
    }
  }
  this->Begin();
  for (size_t i = 0; i < merges.size(); ++i)
  {
    this->SetFace(merges[i].G, merges[i].Verts);
    this->SetSource(merges[i].G, keepSources[i]);
    this->KillFace(merges[i].H);
  }
  for (int64_t f : facesA)
    this->KillFace(f);
  for (int64_t f : facesB)
    this->KillFace(f);
  for (int i = 0; i < k; ++i)
  {
    this->KillVertex(A[i]);
    this->KillVertex(B[i]);
  }
  const std::string error = this->Commit();
  if (error.empty() && ring)
  {
    ring->clear();
    for (int i = 0; i < k; ++i)
      ring->push_back(merges[i].G);
  }
  return error;
}

// ---- TO4 ------------------------------------------------------------------------------------
std::string SimplexEditor::TO4(const std::vector<int64_t>& ring)
{
  const int k = static_cast<int>(ring.size());
  if (k < 3)
    return "TO4 needs a ring of at least 3 faces";
  const int64_t nf = this->NumberOfEditorFaces();
  for (int64_t f : ring)
    if (f < 0 || f >= nf || !this->FAlive[f])
      return "TO4 needs existing faces";
  std::vector<std::vector<int64_t>> ringFaces(k);
  std::vector<int64_t> labels;
  for (int i = 0; i < k; ++i)
  {
    auto l = this->FaceLabelSet(ring[i], ringFaces[i]);
    std::sort(l.begin(), l.end());
    if (i == 0)
      labels = l;
    else if (l != labels)
      return "TO4 needs ring faces of the same materials (" + SetStr(labels) + " and " + SetStr(l) +
        ")";
    for (int j = 0; j < i; ++j)
      if (ring[j] == ring[i] || this->Twin(ring[j]) == ring[i])
        return "TO4 needs distinct ring faces";
  }
  // e_i between ring[i] and ring[i+1], run s_i -> t_i in ring[i] (first label's orientation).
  std::vector<int64_t> s(k), t(k);
  for (int i = 0; i < k; ++i)
  {
    const auto& H = this->FV[ring[i]];
    const auto& N = this->FV[ring[(i + 1) % k]];
    int common = 0;
    for (size_t p = 0; p < H.size(); ++p)
    {
      const int64_t x = H[p], y = H[(p + 1) % H.size()];
      if (EdgePosition(N, x, y) >= 0)
      {
        s[i] = x;
        t[i] = y;
        ++common;
      }
    }
    if (common != 1)
      return "TO4: ring faces " + Str(i) + " and " + Str((i + 1) % k) + " share " + Str(common) +
        " edges, not 1 (the faces must be given in cyclic order around the tube)";
    std::vector<int64_t> edgeLabels;
    for (int64_t m : labels)
      if (this->Adjacent(s[i], t[i], m))
        edgeLabels.push_back(m);
    int64_t l[2];
    const int n = this->Labels(s[i], l);
    for (int j = 0; j < n; ++j)
      if (std::find(labels.begin(), labels.end(), l[j]) == labels.end() &&
        this->Adjacent(s[i], t[i], l[j]))
        edgeLabels.push_back(l[j]);
    std::sort(edgeLabels.begin(), edgeLabels.end());
    if (edgeLabels != labels)
      return "TO4 would break a junction: cut edge (" + Str(s[i]) + ", " + Str(t[i]) +
        ") belongs to materials " + SetStr(edgeLabels) + ", the ring to " + SetStr(labels);
  }
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < i; ++j)
      if (s[i] == s[j] || s[i] == t[j] || t[i] == s[j] || t[i] == t[j])
        return "TO4: the cut edges must not share vertices (edges " + Str(j) + " and " + Str(i) +
          " do)";
  auto sideOf = [&](int64_t v) { // 0: s side, 1: t side, -1: not on a cut edge
    for (int i = 0; i < k; ++i)
    {
      if (v == s[i])
        return 0;
      if (v == t[i])
        return 1;
    }
    return -1;
  };
  // Per ring face: which half keeps its triangle vertex (the one holding vertices of other
  // materials, if any).
  std::vector<int> keepSide(k, 0);
  for (int i = 0; i < k; ++i)
  {
    const auto& H = this->FV[ring[i]];
    const int kh = static_cast<int>(H.size());
    const int p = EdgePosition(H, s[(i + k - 1) % k], t[(i + k - 1) % k]);
    const int q = EdgePosition(H, s[i], t[i]);
    int junction[2] = { 0, 0 };
    for (int half = 0; half < 2; ++half)
    {
      const auto chain = half == 0 ? Chain(H, (p + 1) % kh, q) : Chain(H, (q + 1) % kh, p);
      const int side = sideOf(chain.front());
      if (side < 0 || sideOf(chain.back()) != side)
        return "TO4: not a valid ring (face " + Str(i) + " is not cut into two sides)";
      for (int64_t v : chain)
        if (this->LabelSet(v) != labels)
          junction[side] = 1;
    }
    if (junction[0] && junction[1])
      return "TO4 would break a junction: ring face " + Str(i) +
        " has vertices of other materials on both sides of the cut";
    keepSide[i] = junction[1] ? 1 : 0;
  }
  auto pairFor = [&](int64_t v, int64_t out[2])
  {
    if (this->LabelSet(v) == labels)
    {
      out[0] = this->Pair[2 * v];
      out[1] = this->Pair[2 * v + 1];
      return true;
    }
    for (int64_t f : ringFaces[0])
      for (int64_t x : this->FV[f])
        if (this->LabelSet(x) == labels)
        {
          out[0] = this->Pair[2 * x];
          out[1] = this->Pair[2 * x + 1];
          return true;
        }
    return false;
  };
  this->Begin();
  std::vector<int64_t> x(k), y(k), halfSource(k);
  for (int i = 0; i < k; ++i)
  {
    double px[3], py[3];
    for (int c = 0; c < 3; ++c)
    {
      px[c] = (2 * this->P[3 * s[i] + c] + this->P[3 * t[i] + c]) / 3.0;
      py[c] = (this->P[3 * s[i] + c] + 2 * this->P[3 * t[i] + c]) / 3.0;
    }
    int64_t ps[2], pt[2];
    if (!pairFor(s[i], ps) || !pairFor(t[i], pt))
    {
      this->Rollback();
      return "TO4 would break a junction: no vertex of the ring belongs to exactly its materials";
    }
    x[i] = this->NewVertex(px, ps);
    y[i] = this->NewVertex(py, pt);
    halfSource[i] = this->NewSource();
  }
  const int64_t capSource[2] = { this->NewSource(), this->NewSource() };
  auto cap = [&](int side, int edge) { return side == 0 ? x[edge] : y[edge]; };
  for (size_t li = 0; li < ringFaces[0].size(); ++li)
  {
    const int64_t m = this->FL[ringFaces[0][li]];
    std::vector<std::pair<int64_t, int64_t>> capEdges[2]; // directed, as the cap runs them
    for (int i = 0; i < k; ++i)
    {
      int64_t f = -1;
      for (int64_t g : ringFaces[i])
        if (this->FL[g] == m)
          f = g;
      const auto H = this->FV[f];
      const int kh = static_cast<int>(H.size());
      const int prev = (i + k - 1) % k;
      const int p = EdgePosition(H, s[prev], t[prev]);
      const int q = EdgePosition(H, s[i], t[i]);
      std::vector<int64_t> halves[2];
      int sides[2];
      for (int half = 0; half < 2; ++half)
      {
        auto chain = half == 0 ? Chain(H, (p + 1) % kh, q) : Chain(H, (q + 1) % kh, p);
        const int side = sideOf(chain.front());
        const int endEdge = half == 0 ? i : prev, startEdge = half == 0 ? prev : i;
        chain.push_back(cap(side, endEdge));
        chain.push_back(cap(side, startEdge));
        capEdges[side].emplace_back(cap(side, startEdge), cap(side, endEdge));
        halves[half] = std::move(chain);
        sides[half] = side;
      }
      const int keepHalf = sides[0] == keepSide[i] ? 0 : 1;
      this->SetFace(f, halves[keepHalf]);
      this->NewFace(halves[1 - keepHalf], m, halfSource[i]);
    }
    for (int side = 0; side < 2; ++side)
    {
      std::vector<int64_t> c{ capEdges[side][0].first };
      for (int n = 0; n < k && static_cast<int>(c.size()) <= k; ++n)
      {
        for (const auto& ed : capEdges[side])
          if (ed.first == c.back())
          {
            c.push_back(ed.second);
            break;
          }
      }
      if (static_cast<int>(c.size()) != k + 1 || c.back() != c.front())
      {
        this->Rollback();
        return "TO4: not a valid ring (the cut does not close into a cycle)";
      }
      c.pop_back();
      this->NewFace(c, m, capSource[side]);
    }
  }
  return this->Commit();
}
}
