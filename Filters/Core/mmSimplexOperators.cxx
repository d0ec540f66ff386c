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
// Can TO2 cut `face` across its edges edge1 and edge2 (both < 0: the most even cut)? The cut
// edges must belong to exactly the face's materials, the vertices of other materials lie on
// one side only (that side keeps the face's triangle vertex), and each new vertex copies the
// label pair of an end of its edge that belongs to exactly the face's materials.
std::string SimplexEditor::CanTO2(int64_t face, int edge1, int edge2, TO2Plan& plan) const
{
  if (face < 0 || face >= this->NumberOfEditorFaces() || !this->FAlive[face])
    return "TO2 needs an existing face";
  plan.Labels = this->FaceLabelSet(face, plan.Faces);
  std::sort(plan.Labels.begin(), plan.Labels.end());
  plan.C = this->FV[face];
  const std::vector<int64_t>& C = plan.C;
  const int k = static_cast<int>(C.size());
  if (edge1 < 0 && edge2 < 0)
    this->EvenestCut(C, edge1, edge2);
  if (edge1 < 0 || edge2 < 0 || edge1 >= k || edge2 >= k || edge1 == edge2)
    return "TO2 needs two different edges of the face (indices 0.." + Str(k - 1) + ")";
  plan.Edge1 = edge1;
  const int64_t e[2][2] = { { C[edge1], C[(edge1 + 1) % k] }, { C[edge2], C[(edge2 + 1) % k] } };
  std::copy(&e[0][0], &e[0][0] + 4, &plan.E[0][0]);
  for (const auto& ed : e)
  {
    std::vector<int64_t> edgeLabels;
    int64_t l[2];
    const int n = this->Labels(ed[0], l);
    for (int i = 0; i < n; ++i)
      if (this->Adjacent(ed[0], ed[1], l[i]))
        edgeLabels.push_back(l[i]);
    std::sort(edgeLabels.begin(), edgeLabels.end());
    if (edgeLabels != plan.Labels)
      return "TO2 would break a junction: the cut edge (" + Str(ed[0]) + ", " + Str(ed[1]) +
        ") belongs to materials " + SetStr(edgeLabels) + ", the face to " + SetStr(plan.Labels);
  }
  // Sides: side 1 = C[edge1+1 .. edge2], side 2 the rest.
  int junction[2] = { 0, 0 };
  for (int i = 0; i < k; ++i)
  {
    const bool side1 = ((i - edge1 - 1 + k) % k) <= ((edge2 - edge1 - 1 + k) % k);
    if (this->LabelSet(C[i]) != plan.Labels)
      ++junction[side1 ? 0 : 1];
  }
  if (junction[0] && junction[1])
    return "TO2 would break a junction: vertices on both sides of the cut also belong to "
           "other materials";
  plan.KeepSide = junction[1] ? 1 : 0;
  for (int c = 0; c < 2; ++c)
  {
    int64_t src = -1;
    for (int x = 0; x < 2 && src < 0; ++x)
      if (this->LabelSet(e[c][x]) == plan.Labels)
        src = e[c][x];
    if (src < 0)
      return "TO2 would break a junction: both ends of the cut edge (" + Str(e[c][0]) + ", " +
        Str(e[c][1]) + ") also belong to other materials";
    plan.Pairs[c][0] = this->Pair[2 * src];
    plan.Pairs[c][1] = this->Pair[2 * src + 1];
  }
  for (int64_t f : plan.Faces)
  {
    for (const auto& ed : e)
    {
      int64_t x, y;
      this->EdgeFaces(ed[0], ed[1], this->FL[f], x, y);
      if (x != f && y != f)
        return "TO2: the cut edge (" + Str(ed[0]) + ", " + Str(ed[1]) + ") is not on the face";
    }
  }
  return std::string();
}

// The most even cut of face C (halves of d + 2 and k - d + 2 vertices), the shortest on ties.
void SimplexEditor::EvenestCut(const std::vector<int64_t>& C, int& edge1, int& edge2) const
{
  const int k = static_cast<int>(C.size());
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

std::string SimplexEditor::TO2(int64_t face, int edge1, int edge2)
{
  TO2Plan plan;
  const std::string refused = this->CanTO2(face, edge1, edge2, plan);
  return refused.empty() ? this->ApplyTO2(plan) : refused;
}

// The cut in every material of the face: A and B on the cut edges, the face split into its
// two halves (one keeps the face, one is new), the faces across the cut edges gain A or B.
std::string SimplexEditor::ApplyTO2(const TO2Plan& plan)
{
  const auto& e = plan.E;
  double pa[3], pb[3];
  for (int c = 0; c < 3; ++c)
  {
    const double p1 = this->P[3 * e[0][0] + c], p2 = this->P[3 * e[0][1] + c];
    const double p3 = this->P[3 * e[1][0] + c], p4 = this->P[3 * e[1][1] + c];
    pa[c] = (p1 + p2 + 0.5 * (p3 + p4)) / 3.0;
    pb[c] = (p3 + p4 + 0.5 * (p1 + p2)) / 3.0;
  }
  this->Begin();
  const int64_t A = this->NewVertex(pa, plan.Pairs[0]);
  const int64_t B = this->NewVertex(pb, plan.Pairs[1]);
  const int64_t newSource = this->NewSource();
  const int64_t side1Vertex = plan.C[(plan.Edge1 + 1) % plan.C.size()];
  for (int64_t f : plan.Faces)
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
    int64_t across[2];
    for (int c = 0; c < 2; ++c)
    {
      int64_t x, y;
      this->EdgeFaces(e[c][0], e[c][1], m, x, y);
      across[c] = x == f ? y : x;
    }
    if (across[0] == across[1])
    {
      this->Rollback();
      return "TO2: the same face lies across both cut edges";
    }
    for (int c = 0; c < 2; ++c)
    {
      auto E = this->FV[across[c]];
      const int pe = EdgePosition(E, e[c][0], e[c][1]);
      E.insert(E.begin() + pe + 1, c == 0 ? A : B);
      this->SetFace(across[c], E);
    }
    this->SetFace(f, plan.KeepSide == 0 ? c1 : c2);
    this->NewFace(plan.KeepSide == 0 ? c2 : c1, m, newSource);
  }
  return this->Commit();
}

// ---- TO3 ------------------------------------------------------------------------------------
// Can TO3 join faces A and B by a handle or bridge? Same materials and size, no common vertex,
// not adjacent, every vertex of exactly their materials; then the pairing of their outer
// neighbours (TO3Rotation) and the merges of the faces around them (TO3Merges).
std::string SimplexEditor::CanTO3(int64_t faceA, int64_t faceB, TO3Plan& plan) const
{
  const int64_t nf = this->NumberOfEditorFaces();
  if (faceA < 0 || faceB < 0 || faceA >= nf || faceB >= nf || !this->FAlive[faceA] ||
    !this->FAlive[faceB])
    return "TO3 needs two existing faces";
  plan.Labels = this->FaceLabelSet(faceA, plan.FacesA);
  auto labelsB = this->FaceLabelSet(faceB, plan.FacesB);
  std::sort(plan.Labels.begin(), plan.Labels.end());
  std::sort(labelsB.begin(), labelsB.end());
  if (faceA == faceB || this->Twin(faceA) == faceB)
    return "TO3 needs two different faces";
  if (plan.Labels != labelsB)
    return "TO3 needs two faces of the same materials (" + SetStr(plan.Labels) + " and " +
      SetStr(labelsB) + ")";
  plan.A = this->FV[faceA];
  plan.B = this->FV[faceB];
  const auto& A = plan.A;
  const auto& B = plan.B;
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
      if (this->LabelSet(v) != plan.Labels)
        return "TO3 would break a junction: vertex " + Str(v) + " also belongs to materials " +
          SetStr(this->LabelSet(v)) + " other than the faces' " + SetStr(plan.Labels);
  std::string refused = this->TO3Rotation(this->FL[faceA], plan);
  if (refused.empty())
    refused = this->TO3Merges(faceB, plan);
  return refused;
}

// v's neighbour in material m that is not on `ring` (-1 if none).
int64_t SimplexEditor::OuterNeighbour(int64_t v, const std::vector<int64_t>& ring, int64_t m) const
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
}

// Outer neighbours in material m0, the rotation with the shortest new edges: the B vertex of
// A vertex i is B[(Best - i) mod k] (the opposite sense).
std::string SimplexEditor::TO3Rotation(int64_t m0, TO3Plan& plan) const
{
  const int k = static_cast<int>(plan.A.size());
  std::vector<int64_t> oa(k), ob(k);
  for (int i = 0; i < k; ++i)
  {
    oa[i] = this->OuterNeighbour(plan.A[i], plan.A, m0);
    ob[i] = this->OuterNeighbour(plan.B[i], plan.B, m0);
    if (Position(plan.B, oa[i]) >= 0 || Position(plan.A, ob[i]) >= 0)
      return "TO3 needs two faces that are not adjacent";
  }
  plan.Best = 0;
  double bestLen = std::numeric_limits<double>::max();
  for (int c = 0; c < k; ++c)
  {
    double len = 0;
    for (int i = 0; i < k; ++i)
      len += Dist(&this->P[3 * oa[i]], &this->P[3 * ob[((c - i) % k + k) % k]]);
    if (len < bestLen)
    {
      bestLen = len;
      plan.Best = c;
    }
  }
  return std::string();
}

// The B vertex paired with A vertex a.
int64_t SimplexEditor::TO3Partner(const TO3Plan& plan, int64_t a) const
{
  const int k = static_cast<int>(plan.A.size());
  const int i = Position(plan.A, a);
  return plan.B[((plan.Best - i) % k + k) % k];
}

// Per material: the faces G around A and H around B across each edge, merged pairwise (G
// keeps the merged cycle, H goes). A merged face keeps the triangle vertex of the one that
// meets other materials, if either does.
std::string SimplexEditor::TO3Merges(int64_t faceB, TO3Plan& plan) const
{
  const int k = static_cast<int>(plan.A.size());
  for (int64_t fa : plan.FacesA)
  {
    const int64_t m = this->FL[fa];
    int64_t fb = -1;
    for (int64_t f : plan.FacesB)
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
      const int64_t b1 = this->TO3Partner(plan, a1), b2 = this->TO3Partner(plan, a2);
      this->EdgeFaces(b1, b2, m, x, y);
      const int64_t H = x == fb ? y : x;
      if (G < 0 || H < 0 || G == H || G == fb || H == fa)
        return "TO3 needs two faces with no face adjacent to both";
      // G = (g0..gr, a', a''), H = (h0..hs, b', b''): join gr-partner(a') and g0-partner(a'').
      const auto& g = this->FV[G];
      const auto& h = this->FV[H];
      const int kg = static_cast<int>(g.size()), kh = static_cast<int>(h.size());
      const int pg = EdgePosition(g, a1, a2), ph = EdgePosition(h, b1, b2);
      // chainG ends next to g[pg]; its partner must be H's second ring vertex.
      if (this->TO3Partner(plan, g[pg]) != h[(ph + 1) % kh] ||
        this->TO3Partner(plan, g[(pg + 1) % kg]) != h[ph])
        return "TO3: the faces' orientations do not allow a consistent bridge";
      TO3Merge mg{ G, H, Chain(g, (pg + 2) % kg, (pg + kg - 1) % kg), -1 };
      const std::vector<int64_t> chainH = Chain(h, (ph + 2) % kh, (ph + kh - 1) % kh);
      mg.Verts.insert(mg.Verts.end(), chainH.begin(), chainH.end());
      const auto outG = this->OutsideLabels(this->FS[G], plan.Labels);
      const auto outH = this->OutsideLabels(this->FS[H], plan.Labels);
      if (!outG.empty() && !outH.empty())
        return "TO3 would break a junction: two merged faces both meet material " + Str(outG[0]);
      mg.Source = outH.empty() ? this->FS[G] : this->FS[H];
      plan.Merges.push_back(std::move(mg));
    }
  }
  return std::string();
}

std::string SimplexEditor::TO3(int64_t faceA, int64_t faceB, std::vector<int64_t>* ring)
{
  TO3Plan plan;
  const std::string refused = this->CanTO3(faceA, faceB, plan);
  return refused.empty() ? this->ApplyTO3(plan, ring) : refused;
}

// The merges made, the two faces and their vertices removed; `ring` receives the merged faces
// of the first material (TO4's ring to undo it).
std::string SimplexEditor::ApplyTO3(const TO3Plan& plan, std::vector<int64_t>* ring)
{
  const int k = static_cast<int>(plan.A.size());
  this->Begin();
  for (const TO3Merge& mg : plan.Merges)
  {
    this->SetFace(mg.G, mg.Verts);
    this->SetSource(mg.G, mg.Source);
    this->KillFace(mg.H);
  }
  for (int64_t f : plan.FacesA)
    this->KillFace(f);
  for (int64_t f : plan.FacesB)
    this->KillFace(f);
  for (int i = 0; i < k; ++i)
  {
    this->KillVertex(plan.A[i]);
    this->KillVertex(plan.B[i]);
  }
  const std::string error = this->Commit();
  if (error.empty() && ring)
  {
    ring->clear();
    for (int i = 0; i < k; ++i)
      ring->push_back(plan.Merges[i].G);
  }
  return error;
}

// ---- TO4 ------------------------------------------------------------------------------------
// Can TO4 cut the tube along `ring`? At least 3 distinct existing faces of the same materials,
// consecutive ones sharing exactly one edge (TO4CutEdges), those edges vertex-disjoint, and
// each face cut into two sides with other materials' vertices on one side only (TO4Sides).
std::string SimplexEditor::CanTO4(const std::vector<int64_t>& ring, TO4Plan& plan) const
{
  const int k = static_cast<int>(ring.size());
  if (k < 3)
    return "TO4 needs a ring of at least 3 faces";
  const int64_t nf = this->NumberOfEditorFaces();
  for (int64_t f : ring)
    if (f < 0 || f >= nf || !this->FAlive[f])
      return "TO4 needs existing faces";
  plan.Ring = ring;
  plan.RingFaces.resize(k);
  for (int i = 0; i < k; ++i)
  {
    auto l = this->FaceLabelSet(ring[i], plan.RingFaces[i]);
    std::sort(l.begin(), l.end());
    if (i == 0)
      plan.Labels = l;
    else if (l != plan.Labels)
      return "TO4 needs ring faces of the same materials (" + SetStr(plan.Labels) + " and " +
        SetStr(l) + ")";
    for (int j = 0; j < i; ++j)
      if (ring[j] == ring[i] || this->Twin(ring[j]) == ring[i])
        return "TO4 needs distinct ring faces";
  }
  std::string refused = this->TO4CutEdges(plan);
  if (!refused.empty())
    return refused;
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < i; ++j)
      if (plan.S[i] == plan.S[j] || plan.S[i] == plan.T[j] || plan.T[i] == plan.S[j] ||
        plan.T[i] == plan.T[j])
        return "TO4: the cut edges must not share vertices (edges " + Str(j) + " and " + Str(i) +
          " do)";
  return this->TO4Sides(plan);
}

// Cut edge i between ring[i] and ring[i+1], run S[i] -> T[i] in ring[i] (the first material's
// orientation), of exactly the ring's materials.
std::string SimplexEditor::TO4CutEdges(TO4Plan& plan) const
{
  const int k = static_cast<int>(plan.Ring.size());
  plan.S.assign(k, 0);
  plan.T.assign(k, 0);
  for (int i = 0; i < k; ++i)
  {
    const auto& H = this->FV[plan.Ring[i]];
    const auto& N = this->FV[plan.Ring[(i + 1) % k]];
    int common = 0;
    for (size_t p = 0; p < H.size(); ++p)
    {
      const int64_t x = H[p], y = H[(p + 1) % H.size()];
      if (EdgePosition(N, x, y) >= 0)
      {
        plan.S[i] = x;
        plan.T[i] = y;
        ++common;
      }
    }
    if (common != 1)
      return "TO4: ring faces " + Str(i) + " and " + Str((i + 1) % k) + " share " + Str(common) +
        " edges, not 1 (the faces must be given in cyclic order around the tube)";
    const int64_t s = plan.S[i], t = plan.T[i];
    std::vector<int64_t> edgeLabels;
    for (int64_t m : plan.Labels)
      if (this->Adjacent(s, t, m))
        edgeLabels.push_back(m);
    int64_t l[2];
    const int n = this->Labels(s, l);
    for (int j = 0; j < n; ++j)
      if (std::find(plan.Labels.begin(), plan.Labels.end(), l[j]) == plan.Labels.end() &&
        this->Adjacent(s, t, l[j]))
        edgeLabels.push_back(l[j]);
    std::sort(edgeLabels.begin(), edgeLabels.end());
    if (edgeLabels != plan.Labels)
      return "TO4 would break a junction: cut edge (" + Str(s) + ", " + Str(t) +
        ") belongs to materials " + SetStr(edgeLabels) + ", the ring to " + SetStr(plan.Labels);
  }
  return std::string();
}

// 0: v is the S end of a cut edge, 1: the T end, -1: on no cut edge.
int SimplexEditor::TO4SideOf(const TO4Plan& plan, int64_t v) const
{
  for (size_t i = 0; i < plan.S.size(); ++i)
  {
    if (v == plan.S[i])
      return 0;
    if (v == plan.T[i])
      return 1;
  }
  return -1;
}

// Per ring face: its two halves between the cut edges, and which half keeps its triangle
// vertex (the one holding vertices of other materials, if any).
std::string SimplexEditor::TO4Sides(TO4Plan& plan) const
{
  const int k = static_cast<int>(plan.Ring.size());
  plan.KeepSide.assign(k, 0);
  for (int i = 0; i < k; ++i)
  {
    const auto& H = this->FV[plan.Ring[i]];
    const int kh = static_cast<int>(H.size());
    const int p = EdgePosition(H, plan.S[(i + k - 1) % k], plan.T[(i + k - 1) % k]);
    const int q = EdgePosition(H, plan.S[i], plan.T[i]);
    int junction[2] = { 0, 0 };
    for (int half = 0; half < 2; ++half)
    {
      const auto chain = half == 0 ? Chain(H, (p + 1) % kh, q) : Chain(H, (q + 1) % kh, p);
      const int side = this->TO4SideOf(plan, chain.front());
      if (side < 0 || this->TO4SideOf(plan, chain.back()) != side)
        return "TO4: not a valid ring (face " + Str(i) + " is not cut into two sides)";
      for (int64_t v : chain)
        if (this->LabelSet(v) != plan.Labels)
          junction[side] = 1;
    }
    if (junction[0] && junction[1])
      return "TO4 would break a junction: ring face " + Str(i) +
        " has vertices of other materials on both sides of the cut";
    plan.KeepSide[i] = junction[1] ? 1 : 0;
  }
  return std::string();
}

// The label pair of a new vertex on a cut edge at v: v's, or any ring vertex's of exactly the
// ring's materials. False if there is none.
bool SimplexEditor::TO4Pair(const TO4Plan& plan, int64_t v, int64_t out[2]) const
{
  if (this->LabelSet(v) == plan.Labels)
  {
    out[0] = this->Pair[2 * v];
    out[1] = this->Pair[2 * v + 1];
    return true;
  }
  for (int64_t f : plan.RingFaces[0])
    for (int64_t x : this->FV[f])
      if (this->LabelSet(x) == plan.Labels)
      {
        out[0] = this->Pair[2 * x];
        out[1] = this->Pair[2 * x + 1];
        return true;
      }
  return false;
}

std::string SimplexEditor::TO4(const std::vector<int64_t>& ring)
{
  TO4Plan plan;
  const std::string refused = this->CanTO4(ring, plan);
  return refused.empty() ? this->ApplyTO4(plan) : refused;
}

// Two new vertices a third along each cut edge from its ends (X on the S side, Y on the T
// side), then in every material the ring faces split (TO4CutMaterial) and both sides capped.
std::string SimplexEditor::ApplyTO4(const TO4Plan& plan)
{
  const int k = static_cast<int>(plan.Ring.size());
  this->Begin();
  TO4Cut cut;
  cut.X.resize(k);
  cut.Y.resize(k);
  cut.HalfSource.resize(k);
  for (int i = 0; i < k; ++i)
  {
    const int64_t s = plan.S[i], t = plan.T[i];
    double px[3], py[3];
    for (int c = 0; c < 3; ++c)
    {
      px[c] = (2 * this->P[3 * s + c] + this->P[3 * t + c]) / 3.0;
      py[c] = (this->P[3 * s + c] + 2 * this->P[3 * t + c]) / 3.0;
    }
    int64_t ps[2], pt[2];
    if (!this->TO4Pair(plan, s, ps) || !this->TO4Pair(plan, t, pt))
    {
      this->Rollback();
      return "TO4 would break a junction: no vertex of the ring belongs to exactly its materials";
    }
    cut.X[i] = this->NewVertex(px, ps);
    cut.Y[i] = this->NewVertex(py, pt);
    cut.HalfSource[i] = this->NewSource();
  }
  cut.CapSource[0] = this->NewSource();
  cut.CapSource[1] = this->NewSource();
  for (int64_t f0 : plan.RingFaces[0])
  {
    const std::string error = this->TO4CutMaterial(plan, cut, this->FL[f0]);
    if (!error.empty())
    {
      this->Rollback();
      return error;
    }
  }
  return this->Commit();
}

// In material m: each ring face split into its halves, each closed by the new vertices on its
// two cut edges (the half of KeepSide keeps the face); then each side's cap, the cycle of the
// halves' new edges.
std::string SimplexEditor::TO4CutMaterial(const TO4Plan& plan, const TO4Cut& cut, int64_t m)
{
  const int k = static_cast<int>(plan.Ring.size());
  auto cap = [&](int side, int edge) { return side == 0 ? cut.X[edge] : cut.Y[edge]; };
  std::vector<std::pair<int64_t, int64_t>> capEdges[2]; // directed, as the cap runs them
  for (int i = 0; i < k; ++i)
  {
    int64_t f = -1;
    for (int64_t g : plan.RingFaces[i])
      if (this->FL[g] == m)
        f = g;
    const auto H = this->FV[f];
    const int kh = static_cast<int>(H.size());
    const int prev = (i + k - 1) % k;
    const int p = EdgePosition(H, plan.S[prev], plan.T[prev]);
    const int q = EdgePosition(H, plan.S[i], plan.T[i]);
    std::vector<int64_t> halves[2];
    int sides[2];
    for (int half = 0; half < 2; ++half)
    {
      auto chain = half == 0 ? Chain(H, (p + 1) % kh, q) : Chain(H, (q + 1) % kh, p);
      const int side = this->TO4SideOf(plan, chain.front());
      const int endEdge = half == 0 ? i : prev, startEdge = half == 0 ? prev : i;
      chain.push_back(cap(side, endEdge));
      chain.push_back(cap(side, startEdge));
      capEdges[side].emplace_back(cap(side, startEdge), cap(side, endEdge));
      halves[half] = std::move(chain);
      sides[half] = side;
    }
    const int keepHalf = sides[0] == plan.KeepSide[i] ? 0 : 1;
    this->SetFace(f, halves[keepHalf]);
    this->NewFace(halves[1 - keepHalf], m, cut.HalfSource[i]);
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
      return "TO4: not a valid ring (the cut does not close into a cycle)";
    c.pop_back();
    this->NewFace(c, m, cut.CapSource[side]);
  }
  return std::string();
}
}
