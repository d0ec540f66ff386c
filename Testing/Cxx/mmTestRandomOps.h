// SPDX-License-Identifier: BSD-3-Clause
// Seeded random sequences of topology operations on a simplex mesh, each checked for its exact
// count change per sub-mesh and (every checkEvery operations) ValidateSimplexMesh; refused
// operations must leave the mesh unchanged; the final mesh's triangle inverse must be a valid
// labelled mesh; with `exact`, every operation is checked before it commits
// (SimplexEditor::SetCheckEveryOperation) and the final inverse has no more crossing pairs,
// zero-area triangles or coincident vertices than the start's (mmIntersections, exact).
#ifndef mmTestRandomOps_h
#define mmTestRandomOps_h

#include "mmMeshCheck.h"
#include "mmSimplexMesh.h"
#include "mmSimplexTopology.h"
#include "mmTestMacros.h"
#include "mmTestShapes.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace mmtest
{
/// The simplex dual of an icosphere (one material, label 1).
inline mm::SimplexMesh SphereDual(int level, double radius = 1.0, const double centre[3] = nullptr)
{
  const auto s = Icosphere(level, radius, centre);
  std::vector<int64_t> pairs;
  for (int64_t t = 0; t < s.NumTris(); ++t)
    pairs.insert(pairs.end(), { 1, 0 });
  mm::SimplexMesh d;
  mm::BuildSimplexMesh(s.Points.data(), s.Tris.data(), s.NumTris(), pairs.data(), 0, d);
  return d;
}

using Counts = std::map<int64_t, std::array<int64_t, 3>>; // label -> V, E, F

inline Counts CountsOf(const mm::SimplexMesh& m)
{
  Counts c;
  for (const auto& s : mm::CountSubMeshes(m))
    c[s.Label] = { s.Vertices, s.Edges, s.Faces };
  return c;
}

// The triangle inverse of a simplex mesh is a valid labelled mesh: every label closed,
// 2-manifold, oriented, with the sub-mesh's Euler characteristic.
inline bool InverseValid(const mm::SimplexMesh& m, std::string& why)
{
  std::vector<double> pts;
  std::vector<int64_t> tris;
  why = mm::SimplexMeshToTriangles(m, -1, pts, tris);
  if (!why.empty())
    return false;
  const auto stats = mm::AnalyzeLabelSurfaces(
    pts.data(), int64_t(pts.size() / 3), tris.data(), int64_t(tris.size() / 3), m.Pairs.data(), 0);
  const auto subs = mm::CountSubMeshes(m);
  if (stats.size() != subs.size())
  {
    why = "label count differs";
    return false;
  }
  for (size_t i = 0; i < stats.size(); ++i)
  {
    const auto& s = stats[i];
    // Random operators tangle the geometry: the winding must be consistent (the volume's sign
    // says nothing here).
    if (s.BoundaryEdges || s.NonManifoldEdges || s.NonManifoldVertices || s.MisorientedEdges ||
      s.EulerCharacteristic != subs[i].Euler())
    {
      why = "label " + std::to_string(s.Label) + " of the inverse: boundary edges " +
        std::to_string(s.BoundaryEdges) + ", non-manifold edges " +
        std::to_string(s.NonManifoldEdges) + ", vertices " + std::to_string(s.NonManifoldVertices) +
        ", misoriented edges " + std::to_string(s.MisorientedEdges) + ", chi " +
        std::to_string(s.EulerCharacteristic) + " vs " + std::to_string(subs[i].Euler());
      return false;
    }
  }
  return true;
}

inline std::vector<int64_t> FaceLabels(const mm::SimplexEditor& e, int64_t f)
{
  std::vector<int64_t> l{ e.FaceLabel(f) };
  const int64_t t = e.Twin(f);
  if (t >= 0)
    l.push_back(e.FaceLabel(t));
  std::sort(l.begin(), l.end());
  return l;
}

// Random legal operations; every one checked for its exact count change and validity.
inline void RandomOperations(const mm::SimplexMesh& start, int count, unsigned seed,
  const char* what, int checkEvery, bool exact = false)
{
  std::mt19937 rng(seed);
  mm::SimplexEditor e(start);
  const int64_t faults0 = exact ? mm::RoundTripFaults(e) : 0;
  e.SetCheckEveryOperation(exact);
  Counts expected = CountsOf(start);
  int done[5] = { 0, 0, 0, 0, 0 }, refused = 0;
  std::vector<int64_t> lastRing;
  const int failuresBefore = mmtest::Failures();
  for (int n = 0; n < count && mmtest::Failures() < failuresBefore + 5; ++n)
  {
    const int op = static_cast<int>(rng() % 5);
    const bool snapshot = n % (25 * checkEvery) == 0;
    const mm::SimplexMesh before = snapshot ? e.Mesh() : mm::SimplexMesh();
    auto randomFace = [&]()
    {
      for (;;)
      {
        const int64_t f = rng() % e.NumberOfEditorFaces();
        if (e.FaceAlive(f))
          return f;
      }
    };
    std::string error;
    std::vector<int64_t> labels;
    std::array<int64_t, 3> delta{ 0, 0, 0 };
    int64_t k = 0;
    if (op == 0)
    {
      const int64_t f = randomFace();
      const auto& c = e.FaceVertices(f);
      const size_t i = rng() % c.size();
      const int64_t u = c[i], w = c[(i + 1) % c.size()];
      // The edge's labels: those of its vertices (TO1 requires them equal).
      labels = e.LabelSet(u);
      error = e.TO1Edge(u, w);
      delta = { -2, -3, -1 };
    }
    else if (op == 1)
    {
      const int64_t f = randomFace();
      labels = FaceLabels(e, f);
      const int kf = static_cast<int>(e.FaceVertices(f).size());
      if (rng() % 2)
        error = e.TO2(f);
      else
        error = e.TO2(f, static_cast<int>(rng() % kf), static_cast<int>(rng() % kf));
      delta = { 2, 3, 1 };
    }
    else if (op == 2)
    {
      const int64_t a = randomFace();
      labels = FaceLabels(e, a);
      int64_t b = -1;
      for (int tries = 0; tries < 200 && b < 0; ++tries)
      {
        const int64_t c = randomFace();
        if (c != a && e.FaceVertices(c).size() == e.FaceVertices(a).size() &&
          FaceLabels(e, c) == labels)
          b = c;
      }
      if (b < 0)
        continue;
      k = static_cast<int64_t>(e.FaceVertices(a).size());
      error = e.TO3(a, b, &lastRing);
      delta = { -2 * k, -3 * k, -(k + 2) };
    }
    else if (op == 4)
    {
      const int64_t f = randomFace();
      const auto& c = e.FaceVertices(f);
      const size_t i = rng() % c.size();
      error = e.Exchange(c[i], c[(i + 1) % c.size()]);
      delta = { 0, 0, 0 };
    }
    else
    {
      if (lastRing.empty())
        continue;
      bool alive = true;
      for (int64_t f : lastRing)
        alive = alive && e.FaceAlive(f);
      if (!alive)
      {
        lastRing.clear();
        continue;
      }
      labels = FaceLabels(e, lastRing[0]);
      k = static_cast<int64_t>(lastRing.size());
      error = e.TO4(lastRing);
      lastRing.clear();
      delta = { 2 * k, 3 * k, k + 2 };
    }
    if (!error.empty())
    {
      ++refused;
      if (snapshot)
      {
        const mm::SimplexMesh after = e.Mesh();
        EXPECT(after.FaceVerts == before.FaceVerts && after.Points == before.Points &&
            after.Pairs == before.Pairs && after.FaceSource == before.FaceSource,
          "%s: refused operation %d (TO%d: %s) changed the mesh", what, n, op + 1, error.c_str());
      }
      continue;
    }
    ++done[op];
    for (int64_t l : labels)
      for (int i = 0; i < 3; ++i)
        expected[l][i] += delta[i];
    if (n % checkEvery == 0 || n == count - 1)
    {
      const mm::SimplexMesh m = e.Mesh();
      const std::string invalid = mm::ValidateSimplexMesh(m);
      EXPECT(
        invalid.empty(), "%s: after operation %d (TO%d): %s", what, n, op + 1, invalid.c_str());
      Counts now = CountsOf(m);
      EXPECT(now == expected,
        "%s: after operation %d (TO%d) counts differ from the expected change", what, n, op + 1);
      expected = now;
    }
  }
  const mm::SimplexMesh m = e.Mesh();
  EXPECT(mm::ValidateSimplexMesh(m).empty(), "%s: final mesh invalid", what);
  std::string why;
  EXPECT(InverseValid(m, why), "%s: inverse: %s", what, why.c_str());
  const int64_t faults = exact ? mm::RoundTripFaults(e) : 0;
  EXPECT(faults <= faults0,
    "%s: the inverse has %lld crossing pairs, zero-area triangles and "
    "coincident vertices, the start's %lld",
    what, (long long)faults, (long long)faults0);
  std::printf("%s: %d operations: TO1 %d, TO2 %d, TO3 %d, TO4 %d, exchange %d applied, %d "
              "refused%s\n",
    what, count, done[0], done[1], done[2], done[3], done[4], refused,
    exact
      ? (", round trip faults " + std::to_string(faults0) + " -> " + std::to_string(faults)).c_str()
      : "");
  EXPECT(done[0] > 0 && done[1] > 0, "%s: no TO1 or TO2 applied", what);
}
}

#endif
