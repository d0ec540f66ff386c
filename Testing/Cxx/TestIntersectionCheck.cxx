// SPDX-License-Identifier: BSD-3-Clause
// The project's exact crossing checker (Core/mmIntersections.h, Material Mesh Check's crossing
// columns) against CGAL's exact predicates (mmTestCGAL.h, Polygon_mesh_processing's rules on a
// soup), pair for pair:
// - hand-built pairs: disjoint, touching at a corner, an edge, a face point, coplanar overlaps,
//   shared edges folded flat onto each other or apart, shared corners with crossing wedges;
// - seeded random soups on a coarse integer lattice (coplanar and collinear cases abound, so
//   the exact paths of the predicates run) and with 1-ulp perturbations of such cases;
// - real meshes: the CIT168 sample contoured (0 pairs), smoothed without the guard (thousands
//   of pairs, zero-area triangles and coincident vertices), and with it (0), and from
//   ../shared/data the frog smoothed without the guard (2 M triangles; the check's time is
//   printed).
// Material Mesh Check's columns: per label, self and other crossings, zero-area triangles and
// coincident vertices add up to the exact totals, and match a per-label CGAL count.
#include "mmIntersections.h"
#include "mmTestCGAL.h"
#include "mmTestMacros.h"
#include "mmTestReaders.h"
#include "mmTestVTK.h"
#include "vtkMaterialMeshCheck.h"
#include "mmvtkMeshInput.h"
#include "vtkMultiMaterialDualContouring.h"
#include "vtkMultiMaterialSurfaceSmoothing.h"
#include "mmvtkSimplexMeshIO.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTable.h>
#include <vtkTimerLog.h>
#include <vtkVariant.h>
#include <vtkXMLImageDataReader.h>
#include <vtksys/SystemTools.hxx>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace
{
// CGAL's count, with zero-area triangles left out (the checker reports them on their own).
int64_t Oracle(const std::vector<double>& P, const std::vector<int64_t>& T)
{
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<unsigned char> keep(T.size() / 3, 1);
  for (size_t t = 0; t < keep.size(); ++t)
  {
    const K::Point_3 a(P[3 * T[3 * t]], P[3 * T[3 * t] + 1], P[3 * T[3 * t] + 2]);
    const K::Point_3 b(P[3 * T[3 * t + 1]], P[3 * T[3 * t + 1] + 1], P[3 * T[3 * t + 1] + 2]);
    const K::Point_3 c(P[3 * T[3 * t + 2]], P[3 * T[3 * t + 2] + 1], P[3 * T[3 * t + 2] + 2]);
    keep[t] = !CGAL::collinear(a, b, c);
  }
  return mmtest::CrossingPairs(P, T, &keep);
}

int64_t Ours(const std::vector<double>& P, const std::vector<int64_t>& T)
{
  return static_cast<int64_t>(mm::FindIntersections(
    P.data(), static_cast<int64_t>(P.size() / 3), T.data(), static_cast<int64_t>(T.size() / 3))
                                .Crossings.size());
}

void HandBuilt()
{
  struct Case
  {
    const char* Name;
    std::vector<double> P;
    std::vector<int64_t> T;
    int64_t Expected;
  };
  const std::vector<Case> cases = {
    { "disjoint", { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 0, 1, 1 }, { 0, 1, 2, 3, 4, 5 },
      0 },
    { "corner on face", { 0, 0, 0, 2, 0, 0, 0, 2, 0, 0.5, 0.5, 0, 1, 1, 1, 0, 1, 2 },
      { 0, 1, 2, 3, 4, 5 }, 1 },
    { "edge through face", { 0, 0, 0, 2, 0, 0, 0, 2, 0, 0.5, 0.5, -1, 0.5, 0.5, 1, 3, 3, 3 },
      { 0, 1, 2, 3, 4, 5 }, 1 },
    { "coplanar overlap", { 0, 0, 0, 2, 0, 0, 0, 2, 0, 0.5, 0.5, 0, 3, 0.5, 0, 0.5, 3, 0 },
      { 0, 1, 2, 3, 4, 5 }, 1 },
    { "coplanar, touching edges", { 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0 },
      { 0, 1, 2, 3, 5, 4 }, 1 },
    { "shared edge, folded flat", { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0.2, 0.5, 0 }, { 0, 1, 2, 0, 1, 3 },
      1 },
    { "shared edge, flat and apart", { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0.5, -1, 0 },
      { 0, 1, 2, 1, 0, 3 }, 0 },
    { "shared edge, bent", { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0.5, 0.5, 1 }, { 0, 1, 2, 1, 0, 3 }, 0 },
    { "shared corner, wedges cross", { 0, 0, 0, 2, 0, 0, 0, 2, 0, 1, 0.2, -1, 0.2, 1, 1 },
      { 0, 1, 2, 0, 3, 4 }, 1 },
    { "shared corner, apart", { 0, 0, 0, 2, 0, 0, 0, 2, 0, 1, 1, 1, 0, 1, 1 }, { 0, 1, 2, 0, 3, 4 },
      0 },
    { "same triangle twice", { 0, 0, 0, 1, 0, 0, 0, 1, 0 }, { 0, 1, 2, 2, 1, 0 }, 1 },
  };
  for (const Case& c : cases)
  {
    const int64_t ours = Ours(c.P, c.T), cgal = Oracle(c.P, c.T);
    EXPECT(ours == c.Expected && cgal == c.Expected, "%s: ours %lld, CGAL %lld, expected %lld",
      c.Name, (long long)ours, (long long)cgal, (long long)c.Expected);
  }
  // Zero-area and coincident points are reported, not paired.
  const std::vector<double> P = { 0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 1, 0, 0, 1, 0 };
  const std::vector<int64_t> T = { 0, 1, 2, 0, 1, 3, 1, 0, 4 };
  const auto r = mm::FindIntersections(P.data(), 5, T.data(), 3);
  EXPECT(r.ZeroArea.size() == 1 && r.ZeroArea[0] == 0, "zero-area: %zu", r.ZeroArea.size());
  EXPECT(r.Coincident.size() == 2 && r.Coincident[0] == 3 && r.Coincident[1] == 4,
    "coincident: %zu", r.Coincident.size());
  std::printf("hand-built: %zu cases agree\n", cases.size());
}

// Random soups of triangles on a lattice of step 1 in [1, 7]^3: many coplanar, collinear and
// touching configurations. In every other soup, half the coordinates then move by one ulp
// (not from 0: a subnormal neighbour of 0 is outside the predicates' range).
void Random()
{
  std::mt19937_64 rng(20261217);
  int64_t total = 0;
  for (int round = 0; round < 60; ++round)
  {
    std::uniform_int_distribution<int> coord(1, 7), pick(0, 39);
    std::vector<double> P;
    for (int i = 0; i < 40; ++i)
      for (int a = 0; a < 3; ++a)
        P.push_back(coord(rng));
    if (round % 2)
    {
      for (double& x : P)
        if (rng() % 2)
          x = std::nextafter(x, rng() % 2 ? 10.0 : -10.0);
    }
    std::vector<int64_t> T;
    for (int t = 0; t < 60; ++t)
    {
      int64_t a = pick(rng), b = pick(rng), c = pick(rng);
      if (a == b || b == c || a == c)
        continue;
      T.insert(T.end(), { a, b, c });
    }
    const int64_t ours = Ours(P, T), cgal = Oracle(P, T);
    EXPECT(ours == cgal, "random soup %d: ours %lld, CGAL %lld", round, (long long)ours,
      (long long)cgal);
    total += ours;
  }
  std::printf("random lattice soups: 60 agree (%lld crossing pairs in all)\n", (long long)total);
}

using Mesh = mmtest::LabeledMesh;

// Material Mesh Check on `pd`: totals equal to the exact search; per label the self crossings
// equal CGAL's count on that label's surface alone.
void CheckTable(vtkPolyData* pd, const Mesh& m, const mm::IntersectionReport& r, const char* what)
{
  vtkNew<vtkMaterialMeshCheck> check;
  check->SetInputData(pd);
  check->Update();
  vtkTable* table = check->GetOutput();
  vtkFieldData* fd = table->GetFieldData();
  EXPECT(fd->GetArray("CrossingPairs") &&
      fd->GetArray("CrossingPairs")->GetTuple1(0) == double(r.Crossings.size()) &&
      fd->GetArray("ZeroAreaTriangles")->GetTuple1(0) == double(r.ZeroArea.size()) &&
      fd->GetArray("CoincidentVertices")->GetTuple1(0) == double(r.Coincident.size()),
    "%s: the table's totals", what);
  vtkDataArray* labels = vtkDataArray::SafeDownCast(table->GetColumnByName("Label"));
  vtkDataArray* self = vtkDataArray::SafeDownCast(table->GetColumnByName("SelfCrossingPairs"));
  int checked = 0;
  for (vtkIdType row = 0; labels && self && row < table->GetNumberOfRows() && checked < 6; ++row)
  {
    const int64_t l = static_cast<int64_t>(labels->GetTuple1(row));
    std::vector<int64_t> T;
    for (size_t t = 0; t < m.T.size() / 3; ++t)
      if (m.Pairs[2 * t] == l || m.Pairs[2 * t + 1] == l)
        T.insert(T.end(), m.T.begin() + 3 * t, m.T.begin() + 3 * t + 3);
    const int64_t cgal = Oracle(m.P, T);
    EXPECT(int64_t(self->GetTuple1(row)) == cgal, "%s, label %lld: self %lld, CGAL %lld", what,
      (long long)l, (long long)self->GetTuple1(row), (long long)cgal);
    checked += cgal > 0 || row < 2;
  }
  EXPECT(labels && self, "%s: no crossing columns", what);
}

void Real(vtkImageData* labels, const char* name, bool table)
{
  vtkNew<vtkMultiMaterialDualContouring> dc;
  dc->SetInputData(labels);
  vtkNew<vtkMultiMaterialSurfaceSmoothing> off, on;
  off->SetInputConnection(dc->GetOutputPort());
  off->PreventIntersectionsOff();
  // The harsher previous settings, so that the unguarded mesh has zero-area triangles as well
  // as crossings for the checker to find (the defaults, unguarded, make crossings only).
  off->SetConstraint(vtkMultiMaterialSurfaceSmoothing::DUAL_CELL);
  off->SetNumberOfIterations(40);
  on->SetInputConnection(dc->GetOutputPort());
  vtkAlgorithm* stages[3] = { dc, off, on };
  const char* what[3] = { "contoured", "smoothed (Dual Cell, 40 iterations), guard off",
    "smoothed (defaults)" };
  for (int i = 0; i < 3; ++i)
  {
    if (!table && i == 2)
      continue;
    stages[i]->Update();
    vtkPolyData* pd = vtkPolyData::SafeDownCast(stages[i]->GetOutputDataObject(0));
    const Mesh m = mmtest::ReadLabeledMesh(pd);
    vtkNew<vtkTimerLog> timer;
    timer->StartTimer();
    const auto r = mm::FindIntersections(m.P.data(), static_cast<int64_t>(m.P.size() / 3),
      m.T.data(), static_cast<int64_t>(m.T.size() / 3));
    timer->StopTimer();
    const double ours = timer->GetElapsedTime();
    timer->StartTimer();
    const int64_t cgal = Oracle(m.P, m.T);
    timer->StopTimer();
    std::printf("| %s, %s | %lld | %zu | %lld | %zu | %zu | %.2f s | %.2f s |\n", name, what[i],
      (long long)(m.T.size() / 3), r.Crossings.size(), (long long)cgal, r.ZeroArea.size(),
      r.Coincident.size(), ours, timer->GetElapsedTime());
    EXPECT(int64_t(r.Crossings.size()) == cgal, "%s, %s", name, what[i]);
    EXPECT(i != 1 || (!r.Crossings.empty() && !r.ZeroArea.empty()), "%s: nothing found", name);
    EXPECT(i == 1 || (r.Crossings.empty() && r.ZeroArea.empty() && r.Coincident.empty()),
      "%s, %s: faults", name, what[i]);
    if (table)
      CheckTable(pd, m, r, what[i]);
  }
}
}

// The quality columns on a unit cube (12 right isosceles triangles, outward) and on the same
// cube with one corner pushed in (three concave edges). CreaseFraction: the cube's 12 edges turn
// the normal by 90 degrees, its 6 face diagonals are flat: 12 / 18; with the top face an
// interface to label 2, the top's 4 edges lie where two patches meet and are left out: 8 / 14.
void QualityColumns()
{
  const double P[8][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
    { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 } };
  const vtkIdType T[12][3] = { { 0, 2, 1 }, { 0, 3, 2 }, { 4, 5, 6 }, { 4, 6, 7 }, { 0, 1, 5 },
    { 0, 5, 4 }, { 1, 2, 6 }, { 1, 6, 5 }, { 2, 3, 7 }, { 2, 7, 6 }, { 3, 0, 4 }, { 3, 4, 7 } };
  for (int dent = 0; dent < 3; ++dent)
  {
    vtkNew<vtkPoints> points;
    for (const auto& p : P)
      points->InsertNextPoint(p);
    if (dent == 1)
      points->SetPoint(6, 0.6, 0.6, 0.6); // corner (1,1,1) pushed inside
    vtkNew<vtkCellArray> cells;
    vtkNew<vtkIntArray> labels;
    labels->SetName("BoundaryLabels");
    labels->SetNumberOfComponents(2);
    for (const auto& t : T)
    {
      cells->InsertNextCell(3, t);
      const bool top = dent == 2 && t[0] == 4; // the two triangles of the face z = 1
      labels->InsertNextTuple2(1, top ? 2 : 0);
    }
    vtkNew<vtkPolyData> cube;
    cube->SetPoints(points);
    cube->SetPolys(cells);
    cube->GetCellData()->AddArray(labels);
    vtkNew<vtkMaterialMeshCheck> check;
    check->SetInputData(cube);
    check->Update();
    vtkTable* table = check->GetOutput();
    auto value = [&](const char* c) { return table->GetValueByName(0, c).ToDouble(); };
    const double ratio = 2 * (2 - std::sqrt(2.0)) / 2 / (std::sqrt(2.0) / 2); // 0.828
    if (dent == 2)
    {
      EXPECT(value("Label") == 1 && std::fabs(value("CreaseFraction") - 8.0 / 14) < 1e-15,
        "cube with an interface: crease fraction %g, expected 8/14", value("CreaseFraction"));
      continue;
    }
    if (!dent)
    {
      EXPECT(std::fabs(value("CreaseFraction") - 12.0 / 18) < 1e-15,
        "cube: crease fraction %g, expected 12/18", value("CreaseFraction"));
      EXPECT(std::fabs(value("MedianRadiusRatio") - ratio) < 1e-12 &&
          std::fabs(value("RadiusRatioP05") - ratio) < 1e-12,
        "cube: radius ratio median %g, 5th percentile %g, expected %g", value("MedianRadiusRatio"),
        value("RadiusRatioP05"), ratio);
      EXPECT(std::fabs(value("MinDihedralAngle") - 90) < 1e-9 &&
          std::fabs(value("MaxDihedralAngle") - 180) < 1e-9,
        "cube: dihedral %g..%g, expected 90..180", value("MinDihedralAngle"),
        value("MaxDihedralAngle"));
    }
    else
      EXPECT(value("MaxDihedralAngle") > 180 + 1 && value("Volume") < 1 && value("Volume") > 0.5,
        "dented cube: max dihedral %g (concave: above 180), volume %g", value("MaxDihedralAngle"),
        value("Volume"));
    EXPECT(
      value("SelfCrossingPairs") == 0 && value("ZeroAreaTriangles") == 0, "cube %d: faults", dent);
  }
  std::printf("quality columns: cube, dented cube and cube with an interface as expected\n");
}

int main(int argc, char* argv[])
{
  QualityColumns();
  if (argc < 2)
  {
    std::printf("usage: TestIntersectionCheck <Testing/Data> [<shared data>]\n");
    return 1;
  }
  HandBuilt();
  Random();
  std::printf("| mesh | triangles | crossing pairs (ours) | CGAL | zero-area | coincident | ours | "
              "CGAL |\n|---|---|---|---|---|---|---|---|\n");
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName((std::string(argv[1]) + "/cit168_labels.vti").c_str());
  reader->Update();
  Real(reader->GetOutput(), "CIT168 sample", true);
  const std::string frog =
    argc > 2 ? std::string(argv[2]) + "/frog_tissue_labels/frogtissue.mhd" : std::string();
  if (!frog.empty() && vtksys::SystemTools::FileExists(frog))
    Real(mmtest::ReadImage(frog), "frog", false);
  return mmtest::Failures() ? 1 : 0;
}
