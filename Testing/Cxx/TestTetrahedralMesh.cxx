// SPDX-License-Identifier: BSD-3-Clause
// Multi-Material Tetrahedral Mesh (TetGen's library, linked) on every label map: the bundled
// CIT168 sample raw and smoothed, and from ../shared/data CIT168, TotalSegmentator (organs and
// split), AAL, the frog and the voxelized dragon, smoothed (the sample, TotalSegmentator and the
// dragon also raw), at the radius-edge
// bound 1.4 and (but for AAL and the frog, 4 and 7 M tetrahedra) the default 2. Asserted per
// surface, exactly:
//  - conformity: every input triangle is a face of the output, of one tetrahedron on each of
//    its sides that is a label, and that tetrahedron carries that label;
//  - the input's points come first, unchanged; every tetrahedron is positively oriented;
//  - every label's tetrahedra add up to the volume its surface encloses (relative 1e-9);
//  - the 95th percentile of the radius-edge ratio is within the bound (printed: the worst, which
//    TetGen cannot improve next to small input angles without splitting the kept surface, and
//    the dihedral angles);
//  - Max Volume and Label Max Volumes bound all but 0.5 % of the tetrahedra they cover, none
//    beyond 4 times the bound (TetGen rejects points that would encroach on the kept surface);
//  - with Background Pockets Labelled, the pockets' tetrahedra fill the pockets exactly;
//  - the labels meshed apart (the default) give the same mesh on 1 and 2 threads, and the whole
//    surface as one complex (Mesh Labels Apart off) holds the same invariants.
// Bad input: an open surface, crossing triangles, mixed winding, no BoundaryLabels and
// out-of-range properties each get an error naming the problem and an empty output.
// With the tetgen program given, the same surface is also meshed by `tetgen -pq1.4AYQ` on the
// .smesh export, and its figures are printed beside ours (the comparison table of issue 36).
#include "mmMeshCheck.h"
#include "mmTestMacros.h"
#include "mmTestReaders.h"
#include "mmTestVTK.h"
#include "mmTetrahedralMesh.h"
#include "mmvtkMeshInput.h"
#include "mmvtkSimplexMeshIO.h"
#include "vtkMultiMaterialDualContouring.h"
#include "vtkMultiMaterialSurfaceSmoothing.h"
#include "vtkMultiMaterialTetrahedralMesh.h"
#include "vtkTetGenReader.h"
#include "vtkTetGenWriter.h"

#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkTimerLog.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLImageDataReader.h>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

namespace
{
std::string tetgen, work;

struct Quality
{
  int64_t Tets = 0;
  double WorstRatio = 0, RatioP95 = 0, MinDihedral = 180, DihedralP05 = 180, MaxDihedral = 0;
  double Seconds = 0;
};

/// The grid's tetrahedra as flat arrays, with their labels.
void ReadGrid(vtkUnstructuredGrid* grid, std::vector<double>& P, std::vector<int64_t>& T,
  std::vector<int64_t>& L)
{
  P.resize(3 * grid->GetNumberOfPoints());
  for (vtkIdType p = 0; p < grid->GetNumberOfPoints(); ++p)
    grid->GetPoint(p, &P[3 * p]);
  vtkDataArray* labels = grid->GetCellData()->GetArray("Label");
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    const vtkIdType* q;
    vtkIdType n;
    grid->GetCellPoints(c, n, q);
    T.insert(T.end(), q, q + 4);
    L.push_back(labels ? static_cast<int64_t>(labels->GetTuple1(c)) : -1);
  }
}

double SignedVolume(const std::vector<double>& P, const int64_t* t)
{
  const double* a = &P[3 * t[0]];
  double e[3][3];
  for (int k = 0; k < 3; ++k)
    for (int d = 0; d < 3; ++d)
      e[k][d] = P[3 * t[k + 1] + d] - a[d];
  return (e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
           e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
           e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0])) /
    6.0;
}

Quality Measure(const std::vector<double>& P, const std::vector<int64_t>& T)
{
  Quality q;
  q.Tets = static_cast<int64_t>(T.size() / 4);
  std::vector<double> ratios, dihedrals;
  for (int64_t t = 0; t < q.Tets; ++t)
  {
    double m[3];
    if (!mm::TetQuality(
          &P[3 * T[4 * t]], &P[3 * T[4 * t + 1]], &P[3 * T[4 * t + 2]], &P[3 * T[4 * t + 3]], m))
      continue;
    ratios.push_back(m[0]);
    dihedrals.push_back(m[1]);
    q.MaxDihedral = std::max(q.MaxDihedral, m[2]);
  }
  if (ratios.empty())
    return q;
  std::sort(ratios.begin(), ratios.end());
  std::sort(dihedrals.begin(), dihedrals.end());
  q.WorstRatio = ratios.back();
  q.RatioP95 = ratios[ratios.size() * 95 / 100];
  q.MinDihedral = dihedrals.front();
  q.DihedralP05 = dihedrals[dihedrals.size() * 5 / 100];
  return q;
}

/// The invariants of a tetrahedral mesh of `surface` (see the file's opening).
void CheckMesh(const std::string& name, vtkPolyData* surface, vtkUnstructuredGrid* grid,
  bool pockets, double maxVolume, int64_t finerLabel, double finerVolume)
{
  const mmtest::LabeledMesh s = mmtest::ReadLabeledMesh(surface);
  const int64_t np = static_cast<int64_t>(s.P.size() / 3),
                nt = static_cast<int64_t>(s.T.size() / 3);
  std::vector<double> P;
  std::vector<int64_t> T, L;
  ReadGrid(grid, P, T, L);
  EXPECT(static_cast<int64_t>(P.size() / 3) >= np && std::equal(s.P.begin(), s.P.end(), P.begin()),
    "%s: the input's points do not come first", name.c_str());
  // Faces of the output on input points only, with the tetrahedra's labels.
  std::map<std::array<int64_t, 3>, std::vector<int64_t>> faces;
  int64_t negative = 0, tooBig = 0;
  double worstOver = 1;
  std::map<int64_t, double> volume;
  for (size_t t = 0; t < L.size(); ++t)
  {
    const int64_t* q = &T[4 * t];
    const double v = SignedVolume(P, q);
    negative += !(v > 0);
    volume[L[t]] += v;
    const double bound =
      std::min(maxVolume > 0 ? maxVolume : HUGE_VAL, L[t] == finerLabel ? finerVolume : HUGE_VAL);
    if (v > bound * (1 + 1e-9))
    {
      ++tooBig;
      worstOver = std::max(worstOver, v / bound);
    }
    const int f[4][3] = { { 0, 1, 2 }, { 0, 1, 3 }, { 0, 2, 3 }, { 1, 2, 3 } };
    for (const auto& k : f)
    {
      std::array<int64_t, 3> key = { q[k[0]], q[k[1]], q[k[2]] };
      if (key[0] >= np || key[1] >= np || key[2] >= np)
        continue;
      std::sort(key.begin(), key.end());
      faces[key].push_back(L[t]);
    }
  }
  int64_t missing = 0;
  for (int64_t t = 0; t < nt; ++t)
  {
    std::array<int64_t, 3> key = { s.T[3 * t], s.T[3 * t + 1], s.T[3 * t + 2] };
    std::sort(key.begin(), key.end());
    std::vector<int64_t> want;
    for (int k = 0; k < 2; ++k)
      if (s.Pairs[2 * t + k] != 0 || pockets)
        want.push_back(s.Pairs[2 * t + k]);
    std::vector<int64_t> got = faces.count(key) ? faces[key] : std::vector<int64_t>();
    std::sort(want.begin(), want.end());
    std::sort(got.begin(), got.end());
    // Outside (background not enclosed) there is no tetrahedron even with pockets meshed.
    const bool ok = got == want ||
      (pockets && got.size() + 1 == want.size() &&
        std::includes(want.begin(), want.end(), got.begin(), got.end()));
    missing += !ok;
  }
  EXPECT(missing == 0,
    "%s: %lld of %lld input triangles are not faces of tetrahedra of their labels", name.c_str(),
    (long long)missing, (long long)nt);
  EXPECT(negative == 0, "%s: %lld tetrahedra not positive", name.c_str(), (long long)negative);
  // TetGen meets a volume bound except where the point that would split a tetrahedron is
  // rejected for encroaching on the kept surface (-Y): measured on the sample 0.08 % of the
  // tetrahedra, at most 2.7 times the bound (the labels apart; 0.09 % and 1.64 times as one
  // complex).
  EXPECT(tooBig <= static_cast<int64_t>(L.size()) / 200 && worstOver <= 4.0,
    "%s: %lld of %lld tetrahedra above their volume bound, the worst %.3g times", name.c_str(),
    (long long)tooBig, (long long)L.size(), worstOver);
  if (maxVolume > 0 || finerLabel >= 0)
    std::printf("%s: %lld of %lld tetrahedra above their volume bound, the worst %.3g times\n",
      name.c_str(), (long long)tooBig, (long long)L.size(), worstOver);
  const auto stats = mm::AnalyzeLabelSurfaces(s.P.data(), np, s.T.data(), nt, s.Pairs.data(), 0);
  for (const auto& st : stats)
    EXPECT(std::fabs(volume[st.Label] - st.Volume) <= 1e-9 * std::fabs(st.Volume),
      "%s, label %lld: tetrahedra %.12g, surface %.12g", name.c_str(), (long long)st.Label,
      volume[st.Label], st.Volume);
  EXPECT(pockets || !volume.count(0), "%s: background tetrahedra with pockets empty", name.c_str());
}

vtkSmartPointer<vtkUnstructuredGrid> Ours(
  vtkPolyData* surface, double ratio, Quality& q, vtkMultiMaterialTetrahedralMesh* filter = nullptr)
{
  vtkNew<vtkMultiMaterialTetrahedralMesh> own;
  vtkMultiMaterialTetrahedralMesh* f = filter ? filter : own.Get();
  f->SetInputData(surface);
  f->SetRadiusEdgeRatio(ratio);
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  f->Update();
  timer->StopTimer();
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->ShallowCopy(f->GetOutput());
  std::vector<double> P;
  std::vector<int64_t> T, L;
  ReadGrid(grid, P, T, L);
  q = Measure(P, T);
  q.Seconds = timer->GetElapsedTime();
  return grid;
}

/// The tetgen program on the .smesh export, with the same bound.
bool Program(const std::string& name, vtkPolyData* surface, double ratio, Quality& q)
{
  if (tetgen.empty())
    return false;
  const std::string base = work + "/" + name;
  vtkNew<vtkTetGenWriter> writer;
  writer->SetInputData(surface);
  writer->SetFileName((base + ".smesh").c_str());
  writer->SetCheckIntersections(false);
  writer->Write();
  char command[2048];
  std::snprintf(command, sizeof(command), "%s -pq%gAYQ %s.smesh > %s.log 2>&1", tetgen.c_str(),
    ratio, base.c_str(), base.c_str());
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  const int rc = std::system(command);
  timer->StopTimer();
  EXPECT(rc == 0, "%s: '%s' returned %d", name.c_str(), command, rc);
  if (rc != 0)
    return false;
  vtkNew<vtkTetGenReader> reader;
  reader->SetFileName((base + ".1.ele").c_str());
  reader->Update();
  std::vector<double> P;
  std::vector<int64_t> T, L;
  ReadGrid(reader->GetOutput(), P, T, L);
  q = Measure(P, T);
  q.Seconds = timer->GetElapsedTime();
  return true;
}

void Row(const std::string& who, const Quality& q)
{
  std::printf("| %s | %lld | %.2f s | %.3f | %.3f | %.2f | %.2f | %.2f |\n", who.c_str(),
    (long long)q.Tets, q.Seconds, q.WorstRatio, q.RatioP95, q.MinDihedral, q.DihedralP05,
    q.MaxDihedral);
  std::fflush(stdout);
}

/// The comparison bound 1.4, with the tetgen program at 1.4, and (unless `large`) the default
/// bound 2.
void Case(const std::string& name, vtkPolyData* surface, bool large = false)
{
  Quality q;
  auto grid = Ours(surface, 1.4, q);
  CheckMesh(name + " q1.4", surface, grid, false, 0, -1, 0);
  EXPECT(
    q.RatioP95 <= 1.4, "%s: radius-edge P95 %.3f above the bound 1.4", name.c_str(), q.RatioP95);
  Row(name + ": ours, q1.4", q);
  Quality p;
  if (Program(name, surface, 1.4, p))
    Row(name + ": tetgen program, -pq1.4AY", p);
  if (large)
    return;
  grid = Ours(surface, 2.0, q);
  CheckMesh(name + " q2", surface, grid, false, 0, -1, 0);
  EXPECT(q.RatioP95 <= 2.0, "%s: radius-edge P95 %.3f above the bound 2", name.c_str(), q.RatioP95);
  Row(name + ": ours, q2 (default)", q);
}

vtkSmartPointer<vtkPolyData> Copy(vtkAlgorithm* a)
{
  a->Update();
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->ShallowCopy(vtkPolyData::SafeDownCast(a->GetOutputDataObject(0)));
  return pd;
}

/// Max Volume, Label Max Volumes, Surface Steiner Points and Background Pockets on one surface.
void Properties(vtkPolyData* surface)
{
  Quality q;
  vtkNew<vtkMultiMaterialTetrahedralMesh> f;
  const double maxVolume = 2.0; // mm^3 on the sample's 1 mm grid
  f->SetMaxVolume(maxVolume);
  f->AddLabelMaxVolume(1, 0.25);
  auto grid = Ours(surface, 2.0, q, f);
  CheckMesh("sample, Max Volume 2, label 1 at 0.25", surface, grid, false, maxVolume, 1, 0.25);
  Row("sample: Max Volume 2, label 1 at 0.25", q);
  vtkNew<vtkMultiMaterialTetrahedralMesh> pockets;
  pockets->SetBackgroundPockets(vtkMultiMaterialTetrahedralMesh::LABELLED);
  grid = Ours(surface, 2.0, q, pockets);
  CheckMesh("sample, pockets labelled", surface, grid, true, 0, -1, 0);
  // The labels apart: the same mesh on 1 and 2 threads; and the whole surface as one complex.
  const std::string backend = vtkSMPTools::GetBackend();
  std::vector<double> P[2];
  std::vector<int64_t> T[2], L[2];
  const char* backends[2] = { "Sequential", "STDThread" };
  for (int b = 0; b < 2; ++b)
  {
    vtkSMPTools::SetBackend(backends[b]);
    grid = Ours(surface, 1.4, q);
    ReadGrid(grid, P[b], T[b], L[b]);
    Row(std::string("sample: labels apart, ") + backends[b], q);
  }
  vtkSMPTools::SetBackend(backend.c_str());
  EXPECT(P[0] == P[1] && T[0] == T[1] && L[0] == L[1],
    "labels apart: Sequential and STDThread give different meshes");
  vtkNew<vtkMultiMaterialTetrahedralMesh> whole;
  whole->SetMeshLabelsApart(false);
  grid = Ours(surface, 1.4, q, whole);
  CheckMesh("sample, one complex", surface, grid, false, 0, -1, 0);
  Row("sample: one complex", q);
  vtkNew<vtkMultiMaterialTetrahedralMesh> steiner;
  steiner->SetSurfaceSteinerPoints(true);
  grid = Ours(surface, 2.0, q, steiner);
  EXPECT(grid->GetNumberOfCells() > 0, "Surface Steiner Points: no tetrahedra");
  Row("sample: Surface Steiner Points on", q);
}

/// Each bad input: an error containing `expected`, no cells.
void Refused(const char* what, vtkPolyData* input, const char* expected,
  void (*set)(vtkMultiMaterialTetrahedralMesh*) = nullptr)
{
  vtkNew<vtkMultiMaterialTetrahedralMesh> f;
  auto text = vtkSmartPointer<mmtest::ErrorText>::New();
  f->AddObserver(vtkCommand::ErrorEvent, text);
  f->SetInputData(input);
  if (set)
    set(f);
  f->Update();
  EXPECT(!text->Text.empty() && text->Text.find(expected) != std::string::npos &&
      f->GetOutput()->GetNumberOfCells() == 0,
    "%s: '%s'", what, text->Text.c_str());
}

void BadInput(vtkPolyData* surface)
{
  // Open: the first triangle removed.
  vtkNew<vtkPolyData> open;
  open->DeepCopy(surface);
  open->BuildCells();
  open->DeleteCell(0);
  open->RemoveDeletedCells();
  Refused("open surface", open, "not closed and 2-manifold");
  // Crossing: one vertex moved far through the others.
  vtkNew<vtkPolyData> crossing;
  crossing->DeepCopy(surface);
  double p[3];
  crossing->GetPoint(0, p);
  vtkPoints* pts = crossing->GetPoints();
  double q[3];
  crossing->GetPoint(crossing->GetNumberOfPoints() / 2, q);
  pts->SetPoint(0, q[0] + 0.3, q[1] + 0.2, q[2] + 0.1);
  Refused("crossing triangles", crossing, "crossing triangle pairs");
  // Mixed winding: half the triangles reversed.
  vtkNew<vtkPolyData> mixed;
  mixed->DeepCopy(surface);
  mixed->BuildCells();
  for (vtkIdType c = 0; c < mixed->GetNumberOfCells() / 2; ++c)
    mixed->ReverseCell(c);
  Refused("mixed winding", mixed, "wound");
  // No labels.
  vtkNew<vtkPolyData> bare;
  bare->SetPoints(surface->GetPoints());
  bare->SetPolys(surface->GetPolys());
  Refused("no BoundaryLabels, several closed shells", bare, "2-manifold");
  Refused("Radius-Edge Ratio 0.5", surface, "RadiusEdgeRatio is 0.5",
    [](vtkMultiMaterialTetrahedralMesh* f) { f->SetRadiusEdgeRatio(0.5); });
  Refused("Max Volume -1", surface, "MaxVolume is -1",
    [](vtkMultiMaterialTetrahedralMesh* f) { f->SetMaxVolume(-1); });
  Refused("label volume 0", surface, "must be a positive volume",
    [](vtkMultiMaterialTetrahedralMesh* f) { f->AddLabelMaxVolume(1, 0); });
  Refused("Background Pockets 2", surface, "BackgroundPockets is 2",
    [](vtkMultiMaterialTetrahedralMesh* f) { f->SetBackgroundPockets(2); });
  std::printf("bad input: 8 cases refused with an error and no output\n");
}
}

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::printf("usage: TestTetrahedralMesh <Testing/Data> <work dir> [<shared data> [tetgen]]\n");
    return 1;
  }
  const std::string data = argv[1];
  work = argv[2];
  tetgen = argc > 4 ? argv[4] : "";
  if (tetgen.find("NOTFOUND") != std::string::npos)
    tetgen.clear();
  vtksys::SystemTools::MakeDirectory(work);
  vtkNew<vtkXMLImageDataReader> labels;
  labels->SetFileName((data + "/cit168_labels.vti").c_str());
  vtkNew<vtkMultiMaterialDualContouring> dc;
  dc->SetInputConnection(labels->GetOutputPort());
  vtkNew<vtkMultiMaterialSurfaceSmoothing> sm;
  sm->SetInputConnection(dc->GetOutputPort());
  auto raw = Copy(dc), smoothed = Copy(sm);
  BadInput(raw);
  std::printf("| surface and mesher | tetrahedra | time | worst radius-edge | radius-edge P95 | "
              "min dihedral | dihedral P05 | max dihedral |\n|---|---|---|---|---|---|---|---|\n");
  Properties(smoothed);
  Case("sample-raw", raw);
  Case("sample-smoothed", smoothed);
  if (argc > 3)
  {
    const std::string dir = argv[3];
    const char* files[][3] = {
      { "brain_cit168_subcortical/CIT168_maxprob_thr25_on_T1w_grid.nii.gz", "cit168", "" },
      { "ct_abdomen_totalsegmentator/example_seg.nii.gz", "totalseg", "raw" },
      { "ct_abdomen_totalsegmentator/example_seg_fast_force_split.nii.gz", "totalseg-split", "" },
      { "brain_colin27_aal/aal.nii.gz", "aal", "" },
      { "frog_tissue_labels/frogtissue.mhd", "frog", "" },
      { "stanford_dragon_decimated/dragon_binary_h1.mha", "dragon", "raw" },
    };
    for (const auto& f : files)
    {
      const std::string path = dir + "/" + f[0];
      if (!vtksys::SystemTools::FileExists(path))
      {
        std::printf("| %s | (not found) |\n", f[1]);
        continue;
      }
      vtkNew<vtkMultiMaterialDualContouring> c;
      c->SetInputData(mmtest::ReadImage(path));
      vtkNew<vtkMultiMaterialSurfaceSmoothing> s;
      s->SetInputConnection(c->GetOutputPort());
      if (std::string(f[2]) == "raw")
        Case(std::string(f[1]) + "-raw", Copy(c));
      const std::string atlas = f[1];
      Case(atlas + "-smoothed", Copy(s), atlas == "aal" || atlas == "frog");
    }
  }
  return mmtest::Failures() ? 1 : 0;
}
