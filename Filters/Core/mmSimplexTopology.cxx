// SPDX-License-Identifier: BSD-3-Clause
#include "mmSimplexTopology.h"

#include "mmExactPredicates.h"
#include "mmIntersections.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace mm
{
namespace
{
template <typename T>
std::string Str(const T& x)
{
  std::ostringstream os;
  os << x;
  return os.str();
}

std::string SetStr(const std::vector<int64_t>& s)
{
  std::string out = "{";
  for (size_t i = 0; i < s.size(); ++i)
    out += (i ? ", " : "") + Str(s[i]);
  return out + "}";
}

// Position of the unordered edge {a, b} in the cycle f (edge i runs from f[i] to f[i+1]), -1.
int EdgePosition(const std::vector<int64_t>& f, int64_t a, int64_t b)
{
  const int k = static_cast<int>(f.size());
  for (int i = 0; i < k; ++i)
  {
    const int64_t x = f[i], y = f[(i + 1) % k];
    if ((x == a && y == b) || (x == b && y == a))
      return i;
  }
  return -1;
}

int Position(const std::vector<int64_t>& f, int64_t v)
{
  for (size_t i = 0; i < f.size(); ++i)
    if (f[i] == v)
      return static_cast<int>(i);
  return -1;
}

// f[from], f[from+1], ..., f[to] (cyclic, inclusive).
std::vector<int64_t> Chain(const std::vector<int64_t>& f, int from, int to)
{
  const int k = static_cast<int>(f.size());
  std::vector<int64_t> out;
  for (int i = from;; i = (i + 1) % k)
  {
    out.push_back(f[i]);
    if (i == to)
      break;
  }
  return out;
}

double Dist(const double* a, const double* b)
{
  return std::sqrt(
    (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}
}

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

std::string SimplexEditor::Commit()
{
  auto& tv = this->Tx.TouchedVerts;
  std::sort(tv.begin(), tv.end());
  tv.erase(std::unique(tv.begin(), tv.end()), tv.end());
  auto& tf = this->Tx.TouchedFaces;
  std::sort(tf.begin(), tf.end());
  tf.erase(std::unique(tf.begin(), tf.end()), tf.end());
  std::string error;
  // Refresh each touched vertex's faces: its old faces and the touched ones that hold it.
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
  // Check locally: faces simple with >= 3 vertices; each live touched vertex has 3 faces per
  // label, 3 distinct neighbours each in exactly 2 of them (once each way); sources distinct
  // per label and the same on both labels of a vertex.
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
    // Two faces meeting at a vertex share exactly that vertex's edge (2 vertices): otherwise
    // the dual triangle mesh would have a double edge.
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

// ---- The local crossing guard ----------------------------------------------------------------
// The centroid of source s's faces' vertices, summed as SimplexMeshToTriangles sums them (the
// compacted mesh's faces in editor order, a shared face once, its vertices in order), so that
// the converted mesh has these very coordinates.
void SimplexEditor::SourceCentroid(int64_t s, double out[3]) const
{
  std::vector<int64_t> faces;
  for (int64_t f : this->SourceFaces[s])
  {
    if (!this->FAlive[f])
      continue;
    const int64_t twin = this->Twin(f);
    if (!(twin >= 0 && this->FL[twin] < this->FL[f]))
      faces.push_back(f);
  }
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  double c[3] = { 0, 0, 0 };
  int k = 0;
  for (int64_t f : faces)
    for (int64_t v : this->FV[f])
    {
      for (int d = 0; d < 3; ++d)
        c[d] += this->P[3 * v + d];
      ++k;
    }
  for (int d = 0; d < 3; ++d)
    out[d] = k ? c[d] / k : 0.0;
}

// The sources of vertex v's three faces in its first label (its triangle), or false.
bool SimplexEditor::DualTriangle(int64_t v, int64_t out[3]) const
{
  if (!this->VAlive[v])
    return false;
  const int64_t* pair = &this->Pair[2 * v];
  const int s = pair[0] != this->Background ? 0 : 1;
  for (int j = 0; j < 3; ++j)
  {
    const int64_t f = this->VF[6 * v + 3 * s + j];
    if (f < 0 || !this->FAlive[f])
      return false;
    out[j] = this->FS[f];
  }
  return true;
}

void SimplexEditor::CellRange(const double* box, int64_t lo[3], int64_t hi[3]) const
{
  for (int a = 0; a < 3; ++a)
  {
    lo[a] = static_cast<int64_t>(std::floor(box[2 * a] / this->CellSize));
    hi[a] = static_cast<int64_t>(std::floor(box[2 * a + 1] / this->CellSize));
  }
}

// File triangle v under the cells its box overlaps (first taking it out of its old ones).
void SimplexEditor::InsertTriangle(int64_t v, const double* box)
{
  if (static_cast<size_t>(v) >= this->Filed.size())
  {
    this->Filed.resize(v + 1, 0);
    this->TriangleBoxes.resize(v + 1);
  }
  int64_t lo[3], hi[3];
  if (this->Filed[v])
  {
    this->CellRange(this->TriangleBoxes[v].data(), lo, hi);
    for (int64_t i = lo[0]; i <= hi[0]; ++i)
      for (int64_t j = lo[1]; j <= hi[1]; ++j)
        for (int64_t k = lo[2]; k <= hi[2]; ++k)
        {
          auto& cell = this->TriangleCells[this->CellKey(i, j, k)];
          cell.erase(std::remove(cell.begin(), cell.end(), v), cell.end());
        }
  }
  std::copy(box, box + 6, this->TriangleBoxes[v].begin());
  this->Filed[v] = 1;
  this->CellRange(box, lo, hi);
  for (int64_t i = lo[0]; i <= hi[0]; ++i)
    for (int64_t j = lo[1]; j <= hi[1]; ++j)
      for (int64_t k = lo[2]; k <= hi[2]; ++k)
        this->TriangleCells[this->CellKey(i, j, k)].push_back(v);
}

void SimplexEditor::SetGuardCrossings(bool on)
{
  this->GuardCrossings = on;
  this->TriangleCells.clear();
  this->TriangleBoxes.clear();
  this->Filed.clear();
  this->SourcePoints.clear();
  if (!on)
    return;
  const int64_t ns = static_cast<int64_t>(this->SourceFaces.size());
  this->SourcePoints.assign(3 * ns, 0.0);
  for (int64_t s = 0; s < ns; ++s)
    this->SourceCentroid(s, &this->SourcePoints[3 * s]);
  // Cells of about twice the mean triangle extent.
  double extent = 0;
  int64_t n = 0;
  std::vector<std::array<double, 6>> boxes(this->VAlive.size());
  for (int64_t v = 0; v < static_cast<int64_t>(this->VAlive.size()); ++v)
  {
    int64_t t[3];
    if (!this->DualTriangle(v, t))
      continue;
    auto& b = boxes[v];
    for (int a = 0; a < 3; ++a)
    {
      b[2 * a] = b[2 * a + 1] = this->SourcePoints[3 * t[0] + a];
      for (int c = 1; c < 3; ++c)
      {
        b[2 * a] = std::min(b[2 * a], this->SourcePoints[3 * t[c] + a]);
        b[2 * a + 1] = std::max(b[2 * a + 1], this->SourcePoints[3 * t[c] + a]);
      }
      extent += b[2 * a + 1] - b[2 * a];
    }
    ++n;
  }
  this->CellSize = n && extent > 0 ? 2 * extent / (3 * n) : 1.0;
  for (int64_t v = 0; v < static_cast<int64_t>(this->VAlive.size()); ++v)
  {
    int64_t t[3];
    if (this->DualTriangle(v, t))
      this->InsertTriangle(v, boxes[v].data());
  }
}

// The triangles the transaction changed (those of its touched vertices and of every vertex of
// a face whose source moved), with the new source positions, tested exactly against every
// triangle sharing a grid cell: a crossing (mm::TrianglesCross, shared corners and edges as
// Material Mesh Check counts them), a degenerate triangle, or a new position equal to another
// corner's. On success the positions and the grid are updated.
std::string SimplexEditor::CheckDualCrossings()
{
  const size_t nv = this->VAlive.size();
  if (this->Stamp.size() < nv)
    this->Stamp.resize(nv, 0);
  if (this->SourcePoints.size() < 3 * this->SourceFaces.size())
    this->SourcePoints.resize(3 * this->SourceFaces.size(), 0.0);
  // Sources whose faces changed get their new positions in place (the old ones kept, to put
  // back if the operation is refused).
  std::vector<std::pair<int64_t, std::array<double, 3>>> old;
  auto addSource = [&](int64_t src)
  {
    if (src < 0)
      return;
    for (const auto& o : old)
      if (o.first == src)
        return;
    double* x = &this->SourcePoints[3 * src];
    old.push_back({ src, { x[0], x[1], x[2] } });
    this->SourceCentroid(src, x);
  };
  for (int64_t f : this->Tx.TouchedFaces)
    addSource(this->FS[f]);
  for (const auto& rec : this->Tx.Sources)
    addSource(rec.first);
  for (const auto& rec : this->Tx.FaceMeta)
    addSource(rec[2]);
  // The triangles that changed, marked with this check's stamp.
  const int64_t changedMark = ++this->StampCount;
  std::vector<int64_t> changed;
  auto mark = [&](int64_t v)
  {
    if (this->Stamp[v] != changedMark)
    {
      this->Stamp[v] = changedMark;
      changed.push_back(v);
    }
  };
  for (int64_t v : this->Tx.TouchedVerts)
    mark(v);
  for (const auto& o : old)
    for (int64_t f : this->SourceFaces[o.first])
      if (this->FAlive[f])
        for (int64_t v : this->FV[f])
          mark(v);
  std::vector<std::pair<int64_t, std::array<double, 6>>> accepted;
  const std::string fault = this->TestChanged(changed, changedMark, accepted);
  if (!fault.empty())
  {
    for (const auto& o : old)
      std::copy(o.second.begin(), o.second.end(), this->SourcePoints.begin() + 3 * o.first);
    return fault;
  }
  for (const auto& a : accepted)
    this->InsertTriangle(a.first, a.second.data());
  return std::string();
}

// Each changed triangle against the triangles filed in its cells and the other changed ones.
std::string SimplexEditor::TestChanged(const std::vector<int64_t>& changed, int64_t changedMark,
  std::vector<std::pair<int64_t, std::array<double, 6>>>& accepted)
{
  const std::string fault = "it would make triangles of the triangle dual cross or degenerate";
  auto at = [&](int64_t src) { return &this->SourcePoints[3 * src]; };
  auto boxOf = [&](const int64_t t[3], std::array<double, 6>& box)
  {
    for (int a = 0; a < 3; ++a)
    {
      box[2 * a] = std::min(at(t[0])[a], std::min(at(t[1])[a], at(t[2])[a]));
      box[2 * a + 1] = std::max(at(t[0])[a], std::max(at(t[1])[a], at(t[2])[a]));
    }
  };
  double local[18];
  for (int64_t v : changed)
  {
    int64_t t[3];
    if (!this->DualTriangle(v, t))
      continue;
    if (exact::Degenerate(at(t[0]), at(t[1]), at(t[2])))
      return fault;
    std::array<double, 6> box;
    boxOf(t, box);
    int64_t lo[3], hi[3];
    this->CellRange(box.data(), lo, hi);
    const int64_t seen = ++this->StampCount;
    auto test = [&](int64_t u)
    {
      if (u == v || this->Stamp[u] == seen)
        return true;
      const bool isChanged = this->Stamp[u] == changedMark;
      if (!isChanged)
        this->Stamp[u] = seen; // (changed ones keep their mark; they are few)
      int64_t w[3];
      if (!this->DualTriangle(u, w))
        return true;
      std::array<double, 6> ub;
      if (isChanged)
        boxOf(w, ub);
      else
        ub = this->TriangleBoxes[u];
      for (int a = 0; a < 3; ++a)
        if (ub[2 * a + 1] < box[2 * a] || ub[2 * a] > box[2 * a + 1])
          return true;
      // The pair's corners, a shared source sharing an id.
      int64_t ids[6], n = 0;
      auto id = [&](int64_t src)
      {
        for (int64_t i = 0; i < n; ++i)
          if (ids[i] == src)
            return i;
        ids[n] = src;
        std::copy(at(src), at(src) + 3, local + 3 * n);
        return n++;
      };
      const int64_t a3[3] = { id(t[0]), id(t[1]), id(t[2]) };
      const int64_t b3[3] = { id(w[0]), id(w[1]), id(w[2]) };
      if (TrianglesCross(local, a3, b3))
        return false;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          if (t[i] != w[j] && at(t[i])[0] == at(w[j])[0] && at(t[i])[1] == at(w[j])[1] &&
            at(t[i])[2] == at(w[j])[2])
            return false;
      return true;
    };
    for (int64_t i = lo[0]; i <= hi[0]; ++i)
      for (int64_t j = lo[1]; j <= hi[1]; ++j)
        for (int64_t k = lo[2]; k <= hi[2]; ++k)
        {
          const auto it = this->TriangleCells.find(this->CellKey(i, j, k));
          if (it == this->TriangleCells.end())
            continue;
          for (int64_t u : it->second)
            if (!test(u))
              return fault;
        }
    for (int64_t u : changed)
      if (!test(u))
        return fault;
    accepted.emplace_back(v, box);
  }
  return std::string();
}

void SimplexEditor::SetCheckEveryOperation(bool on)
{
  this->CheckEvery = on;
  this->Faults = on ? RoundTripFaults(*this) : 0;
}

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

CellStatistics ComputeCellStatistics(const SimplexEditor& e)
{
  CellStatistics st;
  std::vector<double> areas;
  int64_t hexagons = 0, sides = 0;
  st.MinSides = std::numeric_limits<int64_t>::max();
  for (int64_t f = 0; f < e.NumberOfEditorFaces(); ++f)
  {
    if (!e.FaceAlive(f))
      continue;
    const int64_t twin = e.Twin(f);
    if (twin >= 0 && e.FaceLabel(twin) < e.FaceLabel(f))
      continue;
    areas.push_back(e.FaceArea(f));
    const int64_t k = static_cast<int64_t>(e.FaceVertices(f).size());
    hexagons += k == 6;
    sides += k;
    st.MinSides = std::min(st.MinSides, k);
    st.MaxSides = std::max(st.MaxSides, k);
  }
  for (int64_t v = 0; v < e.NumberOfEditorVertices(); ++v)
    st.Vertices += e.VertexAlive(v);
  st.Faces = static_cast<int64_t>(areas.size());
  if (areas.empty())
  {
    st.MinSides = 0;
    return st;
  }
  for (double a : areas)
    st.TotalArea += a;
  st.MeanArea = st.TotalArea / double(areas.size());
  double var = 0;
  for (double a : areas)
    var += (a - st.MeanArea) * (a - st.MeanArea);
  st.AreaCV = st.MeanArea > 0 ? std::sqrt(var / double(areas.size())) / st.MeanArea : 0;
  st.HexagonFraction = double(hexagons) / double(areas.size());
  st.MeanSides = double(sides) / double(areas.size());
  return st;
}

namespace
{
/**
 * An operator's message as a reason to count: numbers become N (the digits of a name such as
 * TO1 or 2-simplex are kept) and parentheses that list label sets ({...}) are left out.
 */
std::string Reason(const std::string& error)
{
  std::string out;
  for (size_t i = 0; i < error.size(); ++i)
  {
    const char c = error[i];
    const size_t close = c == '(' ? error.find(')', i) : std::string::npos;
    if (close != std::string::npos && error.find('{', i) < close)
    {
      i = close;
      while (!out.empty() && out.back() == ' ')
        out.pop_back();
      continue;
    }
    const bool digit = std::isdigit(static_cast<unsigned char>(c)) != 0;
    const bool named = i > 0 && std::isalpha(static_cast<unsigned char>(error[i - 1])) != 0;
    if (!digit || named || (i + 1 < error.size() && error[i + 1] == '-'))
      out += c;
    else if (out.empty() || out.back() != 'N')
      out += 'N';
  }
  return out;
}

/**
 * Counts an operator's outcome: accepted (error empty) in `accepted`, refused in r.Refused and
 * under its reason in r.Refusals.
 */
bool Accept(const std::string& error, int64_t& accepted, ResolutionResult& r)
{
  if (error.empty())
  {
    ++accepted;
    return true;
  }
  ++r.Refused;
  ++r.Refusals[Reason(error)];
  return false;
}

/**
 * The area band of ControlResolution leaves the count a few percent off its target: merge the
 * pairs with the smallest merged area (too many cells) or split the largest cells (too few),
 * as many as the difference, until the count is within 1 % (or no operator is accepted).
 */
template <typename Unique>
void TrimToCount(SimplexEditor& e, int64_t target, const Unique& unique, ResolutionResult& r)
{
  for (int round = 0; round < 32; ++round)
  {
    const int64_t diff = ComputeCellStatistics(e).Faces - target;
    if (std::llabs(diff) * 100 <= target)
      break;
    int64_t done = 0;
    if (diff < 0)
    {
      std::vector<std::pair<double, int64_t>> large;
      for (int64_t f = 0; f < e.NumberOfEditorFaces(); ++f)
        if (unique(f))
          large.emplace_back(-e.FaceArea(f), f);
      std::sort(large.begin(), large.end());
      for (size_t i = 0; i < large.size() && done < -diff; ++i)
      {
        if (!e.FaceAlive(large[i].second))
          continue;
        const bool ok = Accept(e.TO2(large[i].second), r.Splits, r);
        done += ok ? 1 : 0;
      }
    }
    else
    {
      struct Pair
      {
        double Area;
        int64_t U, W, F, G;
      };
      std::vector<Pair> pairs;
      for (int64_t f = 0; f < e.NumberOfEditorFaces(); ++f)
      {
        if (!unique(f))
          continue;
        const auto& c = e.FaceVertices(f);
        for (size_t i = 0; i < c.size(); ++i)
        {
          const int64_t u = c[i], w = c[(i + 1) % c.size()];
          const int64_t g = e.FaceAcross(f, u, w);
          if (g > f && e.FaceAlive(g))
            pairs.push_back({ e.FaceArea(f) + e.FaceArea(g), u, w, f, g });
        }
      }
      std::sort(
        pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.Area < b.Area; });
      for (size_t i = 0; i < pairs.size() && done < diff; ++i)
      {
        const Pair& c = pairs[i];
        if (!e.FaceAlive(c.F) || !e.FaceAlive(c.G) || !e.VertexAlive(c.U) || !e.VertexAlive(c.W))
          continue;
        const bool ok = Accept(e.TO1Edge(c.U, c.W), r.Merges, r);
        done += ok ? 1 : 0;
      }
    }
    if (!done)
      break;
  }
}

// One pass of ControlResolution's operators; each returns how many operations it accepted, or
// -1 when progress() asked to abort. The band: split faces above 1.5x the target area, merge
// pairs below 1.2x it, exchange toward 6-sided faces.
template <typename Unique>
int64_t SplitPass(SimplexEditor& e, double targetArea, const Unique& unique, ResolutionResult& r,
  const std::function<bool(double)>& progress, int pass, int maxPasses)
{
  int64_t changed = 0;
  // Splits, largest first.
  std::vector<std::pair<double, int64_t>> large;
  for (int64_t f = 0; f < e.NumberOfEditorFaces(); ++f)
    if (unique(f))
    {
      const double a = e.FaceArea(f);
      if (a > 1.5 * targetArea)
        large.emplace_back(-a, f);
    }
  std::sort(large.begin(), large.end());
  for (size_t i = 0; i < large.size(); ++i)
  {
    const int64_t f = large[i].second;
    if (!e.FaceAlive(f) || e.FaceArea(f) <= 1.5 * targetArea)
      continue;
    changed += Accept(e.TO2(f), r.Splits, r);
    if (progress && i % 256 == 0 &&
      !progress((pass + 0.5 * double(i) / double(large.size())) / maxPasses))
      return -1;
  }
  return changed;
}

template <typename Unique>
int64_t MergePass(SimplexEditor& e, double targetArea, const Unique& unique, ResolutionResult& r,
  const std::function<bool(double)>& progress, int pass, int maxPasses)
{
  int64_t changed = 0;
  // Merges, smallest merged area first, preferring merged faces near 6 sides.
  struct Candidate
  {
    double Key;
    int64_t U, W, F, G;
  };
  // Nothing changes while the candidates are listed: each face's area is worked out once.
  std::vector<double> areas(e.NumberOfEditorFaces(), -1.0);
  auto area = [&](int64_t f)
  {
    if (areas[f] < 0)
      areas[f] = e.FaceArea(f);
    return areas[f];
  };
  std::vector<Candidate> small;
  for (int64_t f = 0; f < e.NumberOfEditorFaces(); ++f)
  {
    if (!unique(f))
      continue;
    const double af = area(f);
    if (af >= 1.2 * targetArea)
      continue;
    const auto& c = e.FaceVertices(f);
    for (size_t i = 0; i < c.size(); ++i)
    {
      const int64_t u = c[i], w = c[(i + 1) % c.size()];
      small.push_back({ af, u, w, f, -1 });
    }
  }
  std::vector<Candidate> merges;
  for (const auto& c : small)
  {
    const int64_t g = e.FaceAcross(c.F, c.U, c.W);
    if (g < 0 || !e.FaceAlive(g))
      continue;
    const double sum = c.Key + area(g);
    if (sum >= 1.2 * targetArea)
      continue;
    const double sides = double(e.FaceVertices(c.F).size() + e.FaceVertices(g).size()) - 4.0;
    merges.push_back({ sum * (1.0 + 0.1 * std::fabs(sides - 6.0)), c.U, c.W, c.F, g });
  }
  std::sort(merges.begin(), merges.end(),
    [](const Candidate& a, const Candidate& b) { return a.Key < b.Key; });
  for (size_t i = 0; i < merges.size(); ++i)
  {
    const auto& c = merges[i];
    if (!e.FaceAlive(c.F) || !e.FaceAlive(c.G) || !e.VertexAlive(c.U) || !e.VertexAlive(c.W) ||
      e.FaceArea(c.F) + e.FaceArea(c.G) >= 1.2 * targetArea)
      continue;
    changed += Accept(e.TO1Edge(c.U, c.W), r.Merges, r);
    if (progress && i % 256 == 0 &&
      !progress((pass + 0.5 + 0.5 * double(i) / double(merges.size())) / maxPasses))
      return -1;
  }
  return changed;
}

template <typename Unique>
int64_t ExchangePass(SimplexEditor& e, const Unique& unique, ResolutionResult& r)
{
  int64_t changed = 0;
  // Exchanges toward 6-sided faces: sum over the four faces of (sides - 6)^2 must drop.
  for (int64_t f = 0; f < e.NumberOfEditorFaces(); ++f)
  {
    if (!unique(f))
      continue;
    const auto c = e.FaceVertices(f);
    if (c.size() <= 6)
      continue;
    for (size_t i = 0; i < c.size(); ++i)
    {
      const int64_t u = c[i], w = c[(i + 1) % c.size()];
      if (!e.FaceAlive(f) || !e.VertexAlive(u) || !e.VertexAlive(w))
        break;
      const int64_t g = e.FaceAcross(f, u, w);
      if (g < 0)
        continue;
      // The faces at the ends: u's and w's third faces.
      int64_t ends[2] = { -1, -1 };
      for (int x = 0; x < 2; ++x)
      {
        const int64_t v = x == 0 ? u : w;
        const auto& fv = e.FaceVertices(f);
        const int64_t prevOrNext = fv[(Position(fv, v) + (x == 0 ? fv.size() - 1 : 1)) % fv.size()];
        const int64_t across = e.FaceAcross(f, v, prevOrNext);
        ends[x] = across;
      }
      if (ends[0] < 0 || ends[1] < 0)
        continue;
      auto dev = [&](int64_t h, int d)
      {
        const double k = double(e.FaceVertices(h).size()) + d - 6.0;
        return k * k;
      };
      const double before = dev(f, 0) + dev(g, 0) + dev(ends[0], 0) + dev(ends[1], 0);
      const double after = dev(f, -1) + dev(g, -1) + dev(ends[0], 1) + dev(ends[1], 1);
      if (after >= before)
        continue;
      changed += Accept(e.Exchange(u, w), r.Exchanges, r);
      break;
    }
  }
  return changed;
}
}

int64_t RoundTripFaults(const SimplexEditor& editor, std::vector<std::array<double, 3>>* where,
  SimplexPlacement placement)
{
  const SimplexMesh mesh = editor.Mesh();
  std::vector<double> points;
  std::vector<int64_t> tris;
  if (!SimplexMeshToTriangles(mesh, -1, points, tris, placement).empty())
    return std::numeric_limits<int64_t>::max(); // not a triangle mesh: as bad as can be
  const int64_t nt = static_cast<int64_t>(tris.size() / 3);
  const IntersectionReport report =
    FindIntersections(points.data(), static_cast<int64_t>(points.size() / 3), tris.data(), nt);
  if (where)
  {
    where->clear();
    auto add = [&](int64_t t)
    {
      std::array<double, 3> c = { 0, 0, 0 };
      for (int k = 0; k < 3; ++k)
        for (int a = 0; a < 3; ++a)
          c[a] += points[3 * tris[3 * t + k] + a] / 3;
      where->push_back(c);
    };
    for (const auto& pair : report.Crossings)
    {
      add(pair.first);
      add(pair.second);
    }
    for (int64_t t : report.ZeroArea)
      add(t);
    for (int64_t p : report.Coincident)
      where->push_back({ points[3 * p], points[3 * p + 1], points[3 * p + 2] });
  }
  return static_cast<int64_t>(
    report.Crossings.size() + report.ZeroArea.size() + report.Coincident.size());
}

std::string ControlResolution(SimplexEditor& e, double targetArea, int64_t targetCount,
  int maxPasses, ResolutionResult& r, const std::function<bool(double)>& progress)
{
  r = ResolutionResult();
  r.Before = ComputeCellStatistics(e);
  if (targetArea <= 0 && targetCount > 0)
    targetArea = r.Before.TotalArea / double(targetCount);
  if (!(targetArea > 0))
    return "the target cell area or count must be positive";
  r.TargetArea = targetArea;
  auto unique = [&](int64_t f)
  {
    if (!e.FaceAlive(f))
      return false;
    const int64_t twin = e.Twin(f);
    return !(twin >= 0 && e.FaceLabel(twin) < e.FaceLabel(f));
  };
  // Every operation is checked against the centroid triangle dual before it commits; the
  // result is meant to be converted with Centroid placement (GuardedPlacement = 0).
  e.SetGuardCrossings(true);
  for (int pass = 0; pass < maxPasses; ++pass)
  {
    const int64_t splits = SplitPass(e, targetArea, unique, r, progress, pass, maxPasses);
    const int64_t merges =
      splits < 0 ? -1 : MergePass(e, targetArea, unique, r, progress, pass, maxPasses);
    if (splits < 0 || merges < 0)
      return "aborted";
    const int64_t exchanges = ExchangePass(e, unique, r);
    r.Passes = pass + 1;
    if (splits + merges + exchanges == 0)
      break;
  }
  if (targetCount > 0)
    TrimToCount(e, targetCount, unique, r);
  e.SetGuardCrossings(false);
  r.After = ComputeCellStatistics(e);
  return std::string();
}
}
