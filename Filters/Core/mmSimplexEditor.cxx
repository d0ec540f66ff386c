// SPDX-License-Identifier: BSD-3-Clause
// The simplex editor's state and its transaction: the per-label face lists built from a
// SimplexMesh, the queries the operators ask (labels, twins, edge stars), the save / roll back /
// commit of one operation, and the compacted SimplexMesh it hands back. The operators are in
// mmSimplexOperators.cxx, the crossing guard in mmSimplexEditorGuard.cxx; mmSimplexTopology.h
// explains them.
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

SimplexEditor::SimplexEditor(const SimplexMesh& mesh)
{
  this->Background = mesh.Background;
  this->P = mesh.Points;
  this->Pair = mesh.Pairs;
  const int64_t nv = mesh.NumberOfVertices();
  this->VAlive.assign(nv, 1);
  this->VF.assign(6 * nv, -1);
  int64_t maxSource = -1;
  for (int64_t f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    std::vector<int64_t> verts(mesh.FaceVerts.begin() + mesh.FaceOffsets[f],
      mesh.FaceVerts.begin() + mesh.FaceOffsets[f + 1]);
    this->MeshToEditor.push_back(static_cast<int64_t>(this->FV.size()));
    for (int c = 0; c < 2; ++c)
    {
      const int64_t m = mesh.FacePairs[2 * f + c];
      if (m == this->Background)
        continue;
      this->FV.push_back(verts);
      this->FL.push_back(m);
      this->FS.push_back(mesh.FaceSource[f]);
      this->FAlive.push_back(1);
      std::reverse(verts.begin(), verts.end());
    }
    maxSource = std::max(maxSource, mesh.FaceSource[f]);
  }
  this->SourceFaces.resize(maxSource + 1);
  std::vector<unsigned char> fill(2 * nv, 0);
  for (int64_t f = 0; f < static_cast<int64_t>(this->FV.size()); ++f)
  {
    this->SourceFaces[this->FS[f]].push_back(f);
    for (int64_t v : this->FV[f])
    {
      const int s = this->Slot(v, this->FL[f]);
      if (s >= 0 && fill[2 * v + s] < 3)
        this->VF[6 * v + 3 * s + fill[2 * v + s]++] = f;
    }
  }
  this->FaceSaved.assign(this->FV.size(), 0);
  this->VertSaved.assign(nv, 0);
  this->SourceSaved.assign(this->SourceFaces.size(), 0);
}

int SimplexEditor::Slot(int64_t v, int64_t m) const
{
  if (m == this->Background)
    return -1;
  if (this->Pair[2 * v] == m)
    return 0;
  if (this->Pair[2 * v + 1] == m)
    return 1;
  return -1;
}

int SimplexEditor::Labels(int64_t v, int64_t out[2]) const
{
  int n = 0;
  for (int s = 0; s < 2; ++s)
  {
    const int64_t m = this->Pair[2 * v + s];
    if (m != this->Background && !(s == 1 && m == this->Pair[2 * v]))
      out[n++] = m;
  }
  return n;
}

std::vector<int64_t> SimplexEditor::LabelSet(int64_t v) const
{
  int64_t l[2];
  const int n = this->Labels(v, l);
  std::vector<int64_t> out(l, l + n);
  std::sort(out.begin(), out.end());
  return out;
}

int64_t SimplexEditor::Twin(int64_t f) const
{
  const auto& verts = this->FV[f];
  const int64_t m = this->FL[f];
  int64_t l[2];
  const int n = this->Labels(verts[0], l);
  for (int i = 0; i < n; ++i)
  {
    if (l[i] == m)
      continue;
    const int s = this->Slot(verts[0], l[i]);
    for (int j = 0; j < 3; ++j)
    {
      const int64_t g = this->VF[6 * verts[0] + 3 * s + j];
      if (g < 0 || this->FV[g].size() != verts.size())
        continue;
      bool same = true;
      for (int64_t v : verts)
        same = same && Position(this->FV[g], v) >= 0;
      if (same)
        return g;
    }
  }
  return -1;
}

std::vector<int64_t> SimplexEditor::FaceLabelSet(int64_t f, std::vector<int64_t>& faces) const
{
  faces.assign(1, f);
  std::vector<int64_t> labels(1, this->FL[f]);
  const int64_t t = this->Twin(f);
  if (t >= 0)
  {
    faces.push_back(t);
    labels.push_back(this->FL[t]);
  }
  return labels;
}

bool SimplexEditor::EdgeFaces(int64_t u, int64_t w, int64_t m, int64_t& uw, int64_t& wu) const
{
  uw = wu = -1;
  const int s = this->Slot(u, m);
  if (s < 0 || this->Slot(w, m) < 0)
    return false;
  for (int j = 0; j < 3; ++j)
  {
    const int64_t f = this->VF[6 * u + 3 * s + j];
    if (f < 0)
      continue;
    const auto& c = this->FV[f];
    const int i = Position(c, u), k = static_cast<int>(c.size());
    if (c[(i + 1) % k] == w)
      uw = f;
    if (c[(i + k - 1) % k] == w)
      wu = f;
  }
  return uw >= 0 && wu >= 0 && uw != wu;
}

bool SimplexEditor::EdgeStar(int64_t u, int64_t w, int64_t m, int64_t star[4]) const
{
  // star = { A (runs u -> w), B (runs w -> u), C (u's third face), D (w's third face) }
  star[0] = star[1] = star[2] = star[3] = -1;
  if (!this->EdgeFaces(u, w, m, star[0], star[1]))
    return false;
  for (int j = 0; j < 3; ++j)
  {
    const int64_t fu = this->VF[6 * u + 3 * this->Slot(u, m) + j];
    const int64_t fw = this->VF[6 * w + 3 * this->Slot(w, m) + j];
    if (fu != star[0] && fu != star[1])
      star[2] = fu;
    if (fw != star[0] && fw != star[1])
      star[3] = fw;
  }
  return true;
}

bool SimplexEditor::Adjacent(int64_t u, int64_t w, int64_t m) const
{
  int64_t a, b;
  return this->EdgeFaces(u, w, m, a, b);
}

std::vector<int64_t> SimplexEditor::OutsideLabels(
  int64_t source, const std::vector<int64_t>& labels) const
{
  std::vector<int64_t> out;
  for (int64_t f : this->SourceFaces[source])
    if (this->FAlive[f] && std::find(labels.begin(), labels.end(), this->FL[f]) == labels.end())
      out.push_back(this->FL[f]);
  return out;
}

int64_t SimplexEditor::FaceAcross(int64_t f, int64_t u, int64_t w) const
{
  int64_t a, b;
  if (!this->EdgeFaces(u, w, this->FL[f], a, b))
    return -1;
  return a == f ? b : (b == f ? a : -1);
}

double SimplexEditor::FaceArea(int64_t f, double centre[3]) const
{
  const auto& c = this->FV[f];
  double m[3] = { 0, 0, 0 };
  for (int64_t v : c)
    for (int d = 0; d < 3; ++d)
      m[d] += this->P[3 * v + d] / double(c.size());
  double area = 0;
  for (size_t i = 0; i < c.size(); ++i)
  {
    const double* a = &this->P[3 * c[i]];
    const double* b = &this->P[3 * c[(i + 1) % c.size()]];
    const double u[3] = { a[0] - m[0], a[1] - m[1], a[2] - m[2] };
    const double v[3] = { b[0] - m[0], b[1] - m[1], b[2] - m[2] };
    const double x = u[1] * v[2] - u[2] * v[1], y = u[2] * v[0] - u[0] * v[2],
                 z = u[0] * v[1] - u[1] * v[0];
    area += 0.5 * std::sqrt(x * x + y * y + z * z);
  }
  if (centre)
    std::copy(m, m + 3, centre);
  return area;
}

// ---- transactions ---------------------------------------------------------------------------
void SimplexEditor::Begin()
{
  this->Tx = Saved();
  this->Tx.NumVerts = this->VAlive.size();
  this->Tx.NumFaces = this->FV.size();
  this->Tx.NumSources = this->SourceFaces.size();
}

void SimplexEditor::SaveFace(int64_t f)
{
  this->Tx.TouchedFaces.push_back(f);
  if (f >= static_cast<int64_t>(this->Tx.NumFaces) || this->FaceSaved[f])
    return;
  this->FaceSaved[f] = 1;
  this->Tx.Faces.emplace_back(f, this->FV[f]);
  this->Tx.FaceMeta.push_back({ f, this->FL[f], this->FS[f], this->FAlive[f] });
  for (int64_t v : this->FV[f])
    this->SaveVertex(v);
}

void SimplexEditor::SaveVertex(int64_t v)
{
  this->Tx.TouchedVerts.push_back(v);
  if (v >= static_cast<int64_t>(this->Tx.NumVerts) || this->VertSaved[v])
    return;
  this->VertSaved[v] = 1;
  std::array<int64_t, 7> rec;
  std::copy(&this->VF[6 * v], &this->VF[6 * v] + 6, rec.begin());
  rec[6] = this->VAlive[v];
  this->Tx.Verts.emplace_back(v, rec);
}

void SimplexEditor::SaveSource(int64_t s)
{
  if (s >= static_cast<int64_t>(this->Tx.NumSources) || this->SourceSaved[s])
    return;
  this->SourceSaved[s] = 1;
  this->Tx.Sources.emplace_back(s, this->SourceFaces[s]);
}

void SimplexEditor::SetFace(int64_t f, std::vector<int64_t> verts)
{
  this->SaveFace(f);
  for (int64_t v : verts)
    this->SaveVertex(v);
  this->FV[f] = std::move(verts);
}

void SimplexEditor::KillFace(int64_t f)
{
  this->SaveFace(f);
  this->SaveSource(this->FS[f]);
  auto& list = this->SourceFaces[this->FS[f]];
  list.erase(std::remove(list.begin(), list.end(), f), list.end());
  this->FAlive[f] = 0;
}

int64_t SimplexEditor::NewFace(std::vector<int64_t> verts, int64_t label, int64_t source)
{
  const int64_t f = static_cast<int64_t>(this->FV.size());
  for (int64_t v : verts)
    this->SaveVertex(v);
  this->FV.push_back(std::move(verts));
  this->FL.push_back(label);
  this->FS.push_back(source);
  this->FAlive.push_back(1);
  this->FaceSaved.push_back(0);
  this->SaveSource(source);
  this->SourceFaces[source].push_back(f);
  this->Tx.TouchedFaces.push_back(f);
  return f;
}

void SimplexEditor::SetSource(int64_t f, int64_t source)
{
  if (this->FS[f] == source)
    return;
  this->SaveFace(f);
  this->SaveSource(this->FS[f]);
  this->SaveSource(source);
  auto& list = this->SourceFaces[this->FS[f]];
  list.erase(std::remove(list.begin(), list.end(), f), list.end());
  this->FS[f] = source;
  this->SourceFaces[source].push_back(f);
}

int64_t SimplexEditor::NewSource()
{
  this->SourceFaces.emplace_back();
  this->SourceSaved.push_back(0);
  return static_cast<int64_t>(this->SourceFaces.size() - 1);
}

int64_t SimplexEditor::NewVertex(const double p[3], const int64_t pair[2])
{
  const int64_t v = static_cast<int64_t>(this->VAlive.size());
  this->P.insert(this->P.end(), p, p + 3);
  this->Pair.insert(this->Pair.end(), pair, pair + 2);
  this->VF.insert(this->VF.end(), 6, -1);
  this->VAlive.push_back(1);
  this->VertSaved.push_back(0);
  this->Tx.TouchedVerts.push_back(v);
  return v;
}

void SimplexEditor::KillVertex(int64_t v)
{
  this->SaveVertex(v);
  this->VAlive[v] = 0;
}

void SimplexEditor::EndTransaction()
{
  for (const auto& f : this->Tx.Faces)
    this->FaceSaved[f.first] = 0;
  for (const auto& v : this->Tx.Verts)
    this->VertSaved[v.first] = 0;
  for (const auto& s : this->Tx.Sources)
    this->SourceSaved[s.first] = 0;
  this->Tx = Saved();
}

void SimplexEditor::Rollback()
{
  for (auto it = this->Tx.Faces.rbegin(); it != this->Tx.Faces.rend(); ++it)
    this->FV[it->first] = it->second;
  for (const auto& m : this->Tx.FaceMeta)
  {
    this->FL[m[0]] = m[1];
    this->FS[m[0]] = m[2];
    this->FAlive[m[0]] = static_cast<char>(m[3]);
  }
  for (const auto& v : this->Tx.Verts)
  {
    std::copy(v.second.begin(), v.second.begin() + 6, &this->VF[6 * v.first]);
    this->VAlive[v.first] = static_cast<char>(v.second[6]);
  }
  for (const auto& s : this->Tx.Sources)
    this->SourceFaces[s.first] = s.second;
  this->FV.resize(this->Tx.NumFaces);
  this->FL.resize(this->Tx.NumFaces);
  this->FS.resize(this->Tx.NumFaces);
  this->FAlive.resize(this->Tx.NumFaces);
  this->FaceSaved.resize(this->Tx.NumFaces);
  this->VAlive.resize(this->Tx.NumVerts);
  this->VertSaved.resize(this->Tx.NumVerts);
  this->P.resize(3 * this->Tx.NumVerts);
  this->Pair.resize(2 * this->Tx.NumVerts);
  this->VF.resize(6 * this->Tx.NumVerts);
  this->SourceFaces.resize(this->Tx.NumSources);
  this->SourceSaved.resize(this->Tx.NumSources);
  this->EndTransaction();
}

// Commit's steps, in order: RefreshVertexFaces, CheckTouchedFaces, CheckTouchedVertices (the
// local validity of the result: faces simple with >= 3 vertices; each live touched vertex with 3
// faces per label, 3 distinct neighbours each in exactly 2 of them, once each way; sources
// distinct per label and the same on both labels of a vertex), then the crossing guard and the
// round-trip check when on. Any failure rolls the transaction back.
std::string SimplexEditor::Commit()
{
  auto& tv = this->Tx.TouchedVerts;
  std::sort(tv.begin(), tv.end());
  tv.erase(std::unique(tv.begin(), tv.end()), tv.end());
  auto& tf = this->Tx.TouchedFaces;
  std::sort(tf.begin(), tf.end());
  tf.erase(std::unique(tf.begin(), tf.end()), tf.end());
  std::string error = this->RefreshVertexFaces();
  if (error.empty())
    error = this->CheckTouchedFaces();
  if (error.empty())
    error = this->CheckTouchedVertices();
  if (!error.empty())
  {
    this->Rollback();
    return "the result would not be a valid 2-simplex mesh (" + error + ")";
  }
  if (this->GuardCrossings)
  {
    const std::string crossing = this->CheckDualCrossings();
    if (!crossing.empty())
    {
      this->Rollback();
      return crossing;
    }
  }
  if (this->CheckEvery)
  {
    const int64_t faults = RoundTripFaults(*this);
    if (faults > this->Faults)
    {
      this->Rollback();
      return "it would make triangles of the triangle dual cross or degenerate";
    }
    this->Faults = faults;
  }
  this->EndTransaction();
  return std::string();
}

// Each touched vertex's faces again: its old faces and the touched ones that hold it.
std::string SimplexEditor::RefreshVertexFaces()
{
  const auto& tv = this->Tx.TouchedVerts;
  const auto& tf = this->Tx.TouchedFaces;
  std::string error;
  for (int64_t v : tv)
  {
    std::vector<int64_t> candidates(&this->VF[6 * v], &this->VF[6 * v] + 6);
    for (const auto& rec : this->Tx.Verts)
      if (rec.first == v)
        candidates.insert(candidates.end(), rec.second.begin(), rec.second.begin() + 6);
    candidates.insert(candidates.end(), tf.begin(), tf.end());
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    int count[2] = { 0, 0 };
    std::fill(&this->VF[6 * v], &this->VF[6 * v] + 6, -1);
    for (int64_t f : candidates)
    {
      if (f < 0 || !this->FAlive[f] || Position(this->FV[f], v) < 0)
        continue;
      if (!this->VAlive[v])
      {
        error = "deleted vertex " + Str(v) + " would remain in face " + Str(f);
        break;
      }
      const int s = this->Slot(v, this->FL[f]);
      if (s < 0 || count[s] >= 3)
      {
        error = "vertex " + Str(v) + " would be in more than 3 faces of label " + Str(this->FL[f]);
        break;
      }
      this->VF[6 * v + 3 * s + count[s]++] = f;
    }
    if (!error.empty())
      break;
  }
  return error;
}

// The touched faces: simple, at least 3 vertices, one per label and source, and sharing exactly
// one edge with each face they meet at a vertex (else the dual would have a double edge).
std::string SimplexEditor::CheckTouchedFaces()
{
  const auto& tf = this->Tx.TouchedFaces;
  std::string error;
  for (size_t i = 0; error.empty() && i < tf.size(); ++i)
  {
    const int64_t f = tf[i];
    if (!this->FAlive[f])
      continue;
    auto c = this->FV[f];
    if (c.size() < 3)
    {
      error = "a face would have " + Str(c.size()) + " sides";
      break;
    }
    std::sort(c.begin(), c.end());
    if (std::adjacent_find(c.begin(), c.end()) != c.end())
    {
      error = "a face would hold a vertex twice";
      break;
    }
    for (int64_t g : this->SourceFaces[this->FS[f]])
      if (g != f && this->FAlive[g] && this->FL[g] == this->FL[f])
        error = "two faces of label " + Str(this->FL[f]) + " would be dual to one triangle vertex";
    for (int64_t v : this->FV[f])
    {
      const int s = this->Slot(v, this->FL[f]);
      for (int j = 0; j < 3 && s >= 0 && error.empty(); ++j)
      {
        const int64_t g = this->VF[6 * v + 3 * s + j];
        if (g < 0 || g == f)
          continue;
        int common = 0;
        for (int64_t x : this->FV[g])
          common += Position(this->FV[f], x) >= 0;
        if (common != 2)
          error = "two faces would share " + Str(common) + " vertices instead of one edge";
      }
    }
  }
  return error;
}

// The touched live vertices: 3 faces per label, 3 distinct neighbours, each once each way, and
// the same sources on both labels.
std::string SimplexEditor::CheckTouchedVertices()
{
  const auto& tv = this->Tx.TouchedVerts;
  std::string error;
  for (size_t i = 0; error.empty() && i < tv.size(); ++i)
  {
    const int64_t v = tv[i];
    if (!this->VAlive[v])
      continue;
    int64_t l[2];
    const int n = this->Labels(v, l);
    std::vector<int64_t> sources[2];
    for (int a = 0; a < n && error.empty(); ++a)
    {
      const int s = this->Slot(v, l[a]);
      int64_t succ[3], pred[3];
      for (int j = 0; j < 3; ++j)
      {
        const int64_t f = this->VF[6 * v + 3 * s + j];
        if (f < 0)
        {
          error = "vertex " + Str(v) + " would not be in 3 faces of label " + Str(l[a]);
          break;
        }
        const auto& c = this->FV[f];
        const int p = Position(c, v), k = static_cast<int>(c.size());
        succ[j] = c[(p + 1) % k];
        pred[j] = c[(p + k - 1) % k];
        sources[a].push_back(this->FS[f]);
      }
      if (!error.empty())
        break;
      std::sort(succ, succ + 3);
      std::sort(pred, pred + 3);
      if (succ[0] == succ[1] || succ[1] == succ[2] || !std::equal(succ, succ + 3, pred))
        error = "vertex " + Str(v) + " would not have 3 distinct neighbours in label " + Str(l[a]);
      std::sort(sources[a].begin(), sources[a].end());
    }
    if (error.empty() && n == 2 && sources[0] != sources[1])
      error = "vertex " + Str(v) + " would not be the same triangle in labels " + Str(l[0]) +
        " and " + Str(l[1]);
  }
  return error;
}

SimplexMesh SimplexEditor::Mesh() const
{
  SimplexMesh out;
  out.Background = this->Background;
  const int64_t nv = this->NumberOfEditorVertices();
  std::vector<int64_t> id(nv, -1);
  int64_t n = 0;
  for (int64_t v = 0; v < nv; ++v)
  {
    if (!this->VAlive[v])
      continue;
    id[v] = n++;
    out.Points.insert(out.Points.end(), &this->P[3 * v], &this->P[3 * v] + 3);
    out.Pairs.insert(out.Pairs.end(), &this->Pair[2 * v], &this->Pair[2 * v] + 2);
  }
  out.Neighbors.assign(6 * n, -1);
  out.FaceOffsets.push_back(0);
  for (int64_t f = 0; f < this->NumberOfEditorFaces(); ++f)
  {
    if (!this->FAlive[f])
      continue;
    const int64_t twin = this->Twin(f);
    if (twin >= 0 && this->FL[twin] < this->FL[f])
      continue;
    for (int64_t v : this->FV[f])
      out.FaceVerts.push_back(id[v]);
    out.FaceOffsets.push_back(static_cast<int64_t>(out.FaceVerts.size()));
    out.FacePairs.push_back(this->FL[f]);
    out.FacePairs.push_back(twin >= 0 ? this->FL[twin] : this->Background);
    out.FaceSource.push_back(this->FS[f]);
  }
  for (int64_t v = 0; v < nv; ++v)
  {
    if (!this->VAlive[v])
      continue;
    for (int s = 0; s < 2; ++s)
      for (int j = 0; j < 3; ++j)
      {
        const int64_t f = this->VF[6 * v + 3 * s + j];
        if (f < 0)
          continue;
        const auto& c = this->FV[f];
        const int p = Position(c, v);
        out.Neighbors[6 * id[v] + 3 * s + j] = id[c[(p + 1) % c.size()]];
      }
  }
  return out;
}
}
