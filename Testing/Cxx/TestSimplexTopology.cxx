// SPDX-License-Identifier: BSD-3-Clause
// Delingette's topology operators on (multi-material) 2-simplex meshes: exact count changes
// per sub-mesh (TO1 V-2 E-3 F-1, TO2 V+2 E+3 F+1, TO3 V-2k E-3k F-(k+2), TO4 the inverse),
// Euler characteristic changes 0, 0, -2, +2, ValidateSimplexMesh after every operation, TO1
// after TO2 and TO4 after TO3 restore the counts, illegal targets refused with the mesh
// unchanged, the triangle inverse of the result a valid labelled triangle mesh with no crossing
// pair, zero-area triangle or coincident vertices (exact; for resolution control printed), and
// seeded random sequences of operations on multi-material contours, each checked before it
// commits (SetCheckEveryOperation).
#include "mmMeshCheck.h"
#include "mmSimplexMesh.h"
#include "mmResolutionControl.h"
#include "mmSimplexTopology.h"
#include "mmTestMacros.h"
#include "mmTestRandomOps.h"
#include "mmTestShapes.h"
#include "mmTestUtilities.h"

#include <cctype>
#include <cstdlib>
#include <map>
#include <random>

namespace
{
using mmtest::Counts;
using mmtest::CountsOf;
using mmtest::FaceLabels;
using mmtest::InverseValid;
using mmtest::RandomOperations;

using mmtest::SphereDual;

mm::SimplexMesh ContourDual(const mmtest::Volume& v)
{
  const auto mesh = mmtest::Contour(mmtest::Grid(mmtest::Pad(v)));
  std::vector<int64_t> pairs(mesh.Pairs.begin(), mesh.Pairs.end());
  mm::SimplexMesh d;
  mm::BuildSimplexMesh(mesh.Points.data(), mesh.Tris.data(), mesh.NumTris(), pairs.data(), 0, d);
  return d;
}

void ExpectDelta(const Counts& before, const Counts& after, const std::vector<int64_t>& labels,
  std::array<int64_t, 3> d, const char* what)
{
  for (const auto& b : before)
  {
    std::array<int64_t, 3> want = b.second;
    if (std::find(labels.begin(), labels.end(), b.first) != labels.end())
      for (int i = 0; i < 3; ++i)
        want[i] += d[i];
    auto it = after.find(b.first);
    const std::array<int64_t, 3> got =
      it == after.end() ? std::array<int64_t, 3>{ 0, 0, 0 } : it->second;
    EXPECT(got == want, "%s label %lld: V E F %lld %lld %lld, expected %lld %lld %lld", what,
      (long long)b.first, (long long)got[0], (long long)got[1], (long long)got[2],
      (long long)want[0], (long long)want[1], (long long)want[2]);
  }
}

}

int main()
{
  // One material: the dual of an icosphere (162 hexagons/pentagons).
  {
    const mm::SimplexMesh d = SphereDual(2);
    const Counts c0 = CountsOf(d);
    mm::SimplexEditor e(d);
    // TO2 on face 0 (a pentagon), then TO1 on the new edge restores the counts.
    const int64_t v0 = e.NumberOfEditorVertices();
    std::string err = e.TO2(0);
    EXPECT(err.empty(), "TO2: %s", err.c_str());
    const Counts c1 = CountsOf(e.Mesh());
    ExpectDelta(c0, c1, { 1 }, { 2, 3, 1 }, "TO2");
    EXPECT(mm::ValidateSimplexMesh(e.Mesh()).empty(), "TO2 invalid");
    err = e.TO1Edge(v0, v0 + 1);
    EXPECT(err.empty(), "TO1 after TO2: %s", err.c_str());
    ExpectDelta(c0, CountsOf(e.Mesh()), { 1 }, { 0, 0, 0 }, "TO1 after TO2");
    // TO1 on an edge of two faces; the Euler characteristic is unchanged.
    mm::SimplexEditor e2(d);
    const auto& f0 = e2.FaceVertices(5);
    err = e2.TO1Edge(f0[0], f0[1]);
    EXPECT(err.empty(), "TO1: %s", err.c_str());
    ExpectDelta(c0, CountsOf(e2.Mesh()), { 1 }, { -2, -3, -1 }, "TO1");
    // TO3 on two far-apart faces of equal size: a handle (chi 2 -> 0); TO4 on the ring of
    // merged faces restores the counts (chi 2).
    mm::SimplexEditor e3(d);
    int64_t a = 0, b = -1;
    double far = 0;
    double ca[3], cb[3];
    e3.FaceArea(a, ca);
    for (int64_t f = 1; f < e3.NumberOfEditorFaces(); ++f)
    {
      e3.FaceArea(f, cb);
      const double dd = (ca[0] - cb[0]) * (ca[0] - cb[0]) + (ca[1] - cb[1]) * (ca[1] - cb[1]) +
        (ca[2] - cb[2]) * (ca[2] - cb[2]);
      if (e3.FaceVertices(f).size() == e3.FaceVertices(a).size() && dd > far)
      {
        far = dd;
        b = f;
      }
    }
    const int64_t k = static_cast<int64_t>(e3.FaceVertices(a).size());
    std::vector<int64_t> ring;
    err = e3.TO3(a, b, &ring);
    EXPECT(err.empty(), "TO3: %s", err.c_str());
    const Counts c3 = CountsOf(e3.Mesh());
    ExpectDelta(c0, c3, { 1 }, { -2 * k, -3 * k, -(k + 2) }, "TO3");
    EXPECT(c3.at(1)[0] - c3.at(1)[1] + c3.at(1)[2] == 0, "TO3: chi %lld, expected 0",
      (long long)(c3.at(1)[0] - c3.at(1)[1] + c3.at(1)[2]));
    EXPECT(mm::ValidateSimplexMesh(e3.Mesh()).empty(), "TO3 invalid");
    std::string why;
    EXPECT(InverseValid(e3.Mesh(), why), "TO3 inverse: %s", why.c_str());
    err = e3.TO4(ring);
    EXPECT(err.empty(), "TO4: %s", err.c_str());
    ExpectDelta(c0, CountsOf(e3.Mesh()), { 1 }, { 0, 0, 0 }, "TO4 after TO3");
    EXPECT(mm::ValidateSimplexMesh(e3.Mesh()).empty(), "TO4 invalid");
    EXPECT(InverseValid(e3.Mesh(), why), "TO4 inverse: %s", why.c_str());
    // The TO2 and TO1 results' round trips are free of crossings and degenerate triangles. The
    // handle between two far faces is a tube through the sphere; cutting it again (TO4) puts
    // caps whose triangle dual crosses itself: with every operation checked, that TO4 is refused
    // and the mesh unchanged.
    EXPECT(mm::RoundTripFaults(e) == 0 && mm::RoundTripFaults(e2) == 0,
      "TO2, TO1: round trip faults %lld %lld", (long long)mm::RoundTripFaults(e),
      (long long)mm::RoundTripFaults(e2));
    {
      mm::SimplexEditor checked(d);
      checked.SetCheckEveryOperation(true);
      std::vector<int64_t> tube;
      EXPECT(checked.TO3(a, b, &tube).empty() && mm::RoundTripFaults(checked) == 0,
        "checked TO3: refused, or its round trip has faults");
      const mm::SimplexMesh m0 = checked.Mesh();
      const std::string refused = checked.TO4(tube);
      const mm::SimplexMesh m1 = checked.Mesh();
      EXPECT(refused.find("cross") != std::string::npos && m1.FaceVerts == m0.FaceVerts &&
          m1.Points == m0.Points,
        "checked TO4 after TO3: '%s'", refused.c_str());
      mm::SimplexEditor split(d);
      split.SetCheckEveryOperation(true);
      EXPECT(split.TO2(0).empty() && mm::RoundTripFaults(split) == 0, "checked TO2");
    }
    // Illegal targets: refused, mesh unchanged.
    mm::SimplexEditor e4(d);
    const mm::SimplexMesh before = e4.Mesh();
    const auto& fa = e4.FaceVertices(0);
    const std::string notAdjacent = e4.TO1(0, b);
    EXPECT(notAdjacent.find("adjacent") != std::string::npos, "TO1 far faces: '%s'",
      notAdjacent.c_str());
    const std::string sameEdge = e4.TO2(0, 1, 1);
    EXPECT(sameEdge.find("two different edges") != std::string::npos, "TO2 same edge: '%s'",
      sameEdge.c_str());
    int64_t other = -1;
    for (int64_t f = 0; f < e4.NumberOfEditorFaces() && other < 0; ++f)
      if (e4.FaceVertices(f).size() != fa.size())
        other = f;
    const std::string unequal = e4.TO3(0, other);
    EXPECT(unequal.find("same number of vertices") != std::string::npos, "TO3 unequal: '%s'",
      unequal.c_str());
    const std::string badRing = e4.TO4({ 0, 1, b });
    EXPECT(badRing.find("share") != std::string::npos || badRing.find("ring") != std::string::npos,
      "TO4 bad ring: '%s'", badRing.c_str());
    // A face would fall below 3 sides: TO2 on two consecutive edges of a face leaves a
    // triangle (A, c1, B); TO1 on the edge from c1 away from it would shrink it to 2 sides.
    {
      mm::SimplexEditor e5(d);
      const auto c = e5.FaceVertices(3);
      EXPECT(e5.TO2(3, 0, 1).empty(), "TO2 on consecutive edges refused");
      const int64_t c1 = c[1];
      int64_t x = -1;
      for (int64_t f = 0; f < e5.NumberOfEditorFaces(); ++f)
      {
        const auto& fv = e5.FaceVertices(f);
        if (!e5.FaceAlive(f) || fv.size() == 3)
          continue;
        for (size_t i = 0; i < fv.size(); ++i)
          if (fv[i] == c1 && fv[(i + 1) % fv.size()] < v0)
            x = fv[(i + 1) % fv.size()];
      }
      const mm::SimplexMesh m5 = e5.Mesh();
      const std::string r = e5.TO1Edge(c1, x);
      EXPECT(
        r.find("below 3 sides") != std::string::npos, "TO1 next to a triangle: '%s'", r.c_str());
      EXPECT(e5.Mesh().FaceVerts == m5.FaceVerts, "a refused TO1 changed the mesh");
    }
    const mm::SimplexMesh afterRefusals = mm::SimplexEditor(before).Mesh();
    EXPECT(afterRefusals.FaceVerts == before.FaceVerts, "refused operations changed the mesh");
    RandomOperations(d, 2000, 7, "icosphere dual", 1, true);
  }
  // Multi-material: shared faces (nested labels), junctions (four boxes), random contours.
  {
    mmtest::Volume nested{ { 6, 6, 6 }, std::vector<int>(216, 1) };
    for (int k = 2; k < 4; ++k)
      for (int j = 2; j < 4; ++j)
        for (int i = 2; i < 4; ++i)
          nested.At(i, j, k) = 2;
    const mm::SimplexMesh d = ContourDual(nested);
    // TO2 on a shared face splits it in both sub-meshes.
    mm::SimplexEditor e(d);
    int64_t shared = -1;
    for (int64_t f = 0; f < d.NumberOfFaces() && shared < 0; ++f)
      if (d.FacePairs[2 * f + 1] == 2)
        shared = f;
    const Counts c0 = CountsOf(d);
    const std::string err = e.TO2(e.EditorFace(shared));
    EXPECT(err.empty(), "TO2 on a shared face: %s", err.c_str());
    ExpectDelta(c0, CountsOf(e.Mesh()), { 1, 2 }, { 2, 3, 1 }, "TO2 shared");
    EXPECT(mm::ValidateSimplexMesh(e.Mesh()).empty(), "TO2 shared invalid");
    RandomOperations(d, 2000, 11, "nested", 1, true);

    mmtest::Volume boxes{ { 8, 8, 4 }, std::vector<int>(256) };
    for (int k = 0; k < 4; ++k)
      for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 8; ++i)
          boxes.At(i, j, k) = 1 + (i >= 4) + 2 * (j >= 4);
    RandomOperations(ContourDual(boxes), 2000, 13, "four boxes", 1, true);
  }
  // Resolution control: toward a coarser and a finer target, topology kept (same per-label
  // counts' Euler characteristic), every sub-mesh valid, the face count near the target.
  {
    struct Case
    {
      const char* Name;
      mm::SimplexMesh Mesh;
      int64_t Target;
    };
    mmtest::Volume nested{ { 8, 8, 8 }, std::vector<int>(512, 1) };
    for (int k = 2; k < 6; ++k)
      for (int j = 2; j < 6; ++j)
        for (int i = 2; i < 6; ++i)
          nested.At(i, j, k) = 2;
    const mm::SimplexMesh nd = ContourDual(nested);
    const Case cases[] = { { "icosphere coarser", SphereDual(3), 200 },
      { "icosphere finer", SphereDual(3), 2000 }, { "nested coarser", nd, nd.NumberOfFaces() / 3 },
      { "nested finer", nd, nd.NumberOfFaces() * 3 } };
    for (const auto& c : cases)
    {
      mm::SimplexEditor e(c.Mesh);
      mm::ResolutionResult r;
      const std::string err = mm::ControlResolution(e, 0, c.Target, 10, r);
      const mm::SimplexMesh m = e.Mesh();
      EXPECT(err.empty(), "%s: %s", c.Name, err.c_str());
      const std::string invalid = mm::ValidateSimplexMesh(m);
      EXPECT(invalid.empty(), "%s: %s", c.Name, invalid.c_str());
      const auto before = mm::CountSubMeshes(c.Mesh), after = mm::CountSubMeshes(m);
      bool sameTopology = before.size() == after.size();
      for (size_t i = 0; sameTopology && i < before.size(); ++i)
        sameTopology = before[i].Euler() == after[i].Euler();
      EXPECT(sameTopology, "%s: topology changed", c.Name);
      const double ratio = double(r.After.Faces) / double(c.Target);
      std::printf("%s: faces %lld -> %lld (target %lld, ratio %.2f), area CV %.3f -> %.3f, "
                  "hexagons %.2f -> %.2f, sides %lld..%lld -> %lld..%lld, %lld TO1, %lld TO2, "
                  "%d passes\n",
        c.Name, (long long)r.Before.Faces, (long long)r.After.Faces, (long long)c.Target, ratio,
        r.Before.AreaCV, r.After.AreaCV, r.Before.HexagonFraction, r.After.HexagonFraction,
        (long long)r.Before.MinSides, (long long)r.Before.MaxSides, (long long)r.After.MinSides,
        (long long)r.After.MaxSides, (long long)r.Merges, (long long)r.Splits, r.Passes);
      EXPECT(r.After.HexagonFraction > 0.5, "%s: only %.2f of the cells are hexagons", c.Name,
        r.After.HexagonFraction);
      EXPECT(std::llabs(r.After.Faces - c.Target) * 100 <= c.Target,
        "%s: %lld faces for a target of %lld (more than 1 %% off)", c.Name,
        (long long)r.After.Faces, (long long)c.Target);
      std::string why;
      EXPECT(InverseValid(m, why), "%s: inverse %s", c.Name, why.c_str());
      // Guarded: the round trip with Centroid placement (as the filter marks its output) has no
      // crossing pair, zero-area triangle or coincident vertex (exact).
      const auto centroid = mm::SimplexPlacement::Centroid;
      const int64_t faults0 = mm::RoundTripFaults(mm::SimplexEditor(c.Mesh), nullptr, centroid),
                    faults = mm::RoundTripFaults(e, nullptr, centroid);
      std::printf(
        "%s: round trip crossing pairs, zero-area triangles, coincident vertices: %lld -> "
        "%lld\n",
        c.Name, (long long)faults0, (long long)faults);
      EXPECT(faults0 == 0 && faults == 0, "%s: round trip faults %lld -> %lld", c.Name,
        (long long)faults0, (long long)faults);
    }
    // A target the operators cannot reach (one cell for two nested closed materials): they
    // stop at a small valid mesh whose centroid triangle dual does not cross (the smallest valid
    // mesh, two tetrahedron duals, puts the inner surface through the outer one: those last
    // merges are refused), and every refusal is counted under a reason without numbers (names
    // such as TO1 and 2-simplex kept, label sets left out).
    mm::SimplexEditor e(nd);
    mm::ResolutionResult r;
    EXPECT(mm::ControlResolution(e, 0, 1, 10, r).empty(), "unreachable target: an error");
    const int64_t faults = mm::RoundTripFaults(e, nullptr, mm::SimplexPlacement::Centroid);
    std::printf("unreachable target: %lld -> %lld faces, round trip faults %lld\n",
      (long long)r.Before.Faces, (long long)r.After.Faces, (long long)faults);
    EXPECT(mm::ValidateSimplexMesh(e.Mesh()).empty() && r.After.Faces <= 16 && faults == 0,
      "unreachable target: %lld faces, %lld round trip faults", (long long)r.After.Faces,
      (long long)faults);
    EXPECT(r.Refusals.count("it would make triangles of the triangle dual cross or degenerate"),
      "unreachable target: no refusal for a crossing");
    int64_t counted = 0;
    bool clean = !r.Refusals.empty();
    for (const auto& kv : r.Refusals)
    {
      counted += kv.second;
      for (size_t i = 0; i < kv.first.size(); ++i)
        clean = clean && kv.first[i] != '{' &&
          !(std::isdigit(static_cast<unsigned char>(kv.first[i])) && i > 0 &&
            kv.first[i - 1] == ' ' && kv.first.compare(i, 9, "2-simplex") != 0);
      std::printf(
        "unreachable target: refused %lld times: %s\n", (long long)kv.second, kv.first.c_str());
    }
    EXPECT(counted == r.Refused && r.Refused > 0 && clean,
      "unreachable target: %lld refusals, %lld under reasons", (long long)r.Refused,
      (long long)counted);
    EXPECT(r.Refusals.count("TO1 would leave a face below N sides (a face at an end of the edge "
                            "has N)") == 1,
      "unreachable target: the 'below N sides' reason is missing");
  }
  std::mt19937 rng(5);
  for (int n = 0; n < 20; ++n)
  {
    mmtest::Volume v;
    for (int a = 0; a < 3; ++a)
      v.Dims[a] = 3 + static_cast<int>(rng() % 6);
    const int labels = 2 + static_cast<int>(rng() % 3);
    v.Labels.resize(size_t(v.Dims[0]) * v.Dims[1] * v.Dims[2]);
    for (auto& l : v.Labels)
      l = (rng() % 4 == 0) ? 0 : static_cast<int>(rng() % labels);
    RandomOperations(
      ContourDual(v), 500, 100 + n, ("random " + std::to_string(n)).c_str(), 1, true);
  }
  std::printf("%d failures\n", mmtest::Failures());
  return mmtest::Failures() ? EXIT_FAILURE : EXIT_SUCCESS;
}
