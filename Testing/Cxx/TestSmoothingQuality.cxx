// SPDX-License-Identifier: BSD-3-Clause
// How smooth Multi-Material Surface Smoothing's result is, on every label map (the bundled
// CIT168 crop and, from ../shared/data, CIT168 on its T1w grid, TotalSegmentator 61 and 41, AAL
// and the frog), against the raw contour and against VTK's windowed sinc (3D Slicer's default:
// 20 iterations, pass band 0.01, normalised coordinates, non-manifold smoothing) run two ways:
// on the whole shared mesh (the interfaces stay shared, the junction curves are VTK's
// non-manifold edges; its crossing pairs printed) and on each label's closed surface on its own
// (Slicer's way: smoother, but the labels overlap and lose volume, printed). The figure is the
// crease fraction (mm::LabelSurfaceStats::CreaseFraction: the share of a label's edges inside
// one interface patch whose two triangles' normals differ by more than 40 degrees), median over
// the labels of >= 200 voxels.
// Asserted with the defaults: median <= half the raw contour's, <= 2x windowed sinc's on the
// shared mesh, and <= this atlas's measured figure + 0.1 to 0.2 points; no vertex farther than
// 1 voxel (index space) from its raw position, which bounds the distance to the raw contour (the
// one-sided Hausdorff distance, printed in units of the smallest spacing); and, exactly (CGAL),
// no crossing pair, no zero-area triangle, no coincident vertices, every label closed,
// 2-manifold, outward with the raw Euler characteristic and its raw volume (relative 1e-5, float
// points). With a 4th argument the previous defaults and other settings are printed too.
// Usage: TestSmoothingQuality <Testing/Data> [<shared data>] [name] [variant...]
#include "mmMeshCheck.h"
#include "mmTestCGAL.h"
#include "mmTestMacros.h"
#include "mmTestReaders.h"
#include "mmTestVTK.h"
#include "mmvtkMeshInput.h"
#include "vtkMultiMaterialDualContouring.h"
#include "vtkMultiMaterialSurfaceSmoothing.h"
#include "mmvtkSimplexMeshIO.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkImplicitPolyDataDistance.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTimerLog.h>
#include <vtkWindowedSincPolyDataFilter.h>
#include <vtkXMLImageDataReader.h>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace
{
using Mesh = mmtest::LabeledMesh;

double Median(std::vector<double> v)
{
  if (v.empty())
    return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Per label with at least 200 voxels: the crease fraction.
std::map<int64_t, double> Creases(const Mesh& m, const std::map<int64_t, int64_t>& voxels)
{
  const auto stats = mm::AnalyzeLabelSurfaces(m.P.data(), static_cast<int64_t>(m.P.size() / 3),
    m.T.data(), static_cast<int64_t>(m.T.size() / 3), m.Pairs.data(), 0);
  std::map<int64_t, double> out;
  for (const auto& s : stats)
  {
    const auto it = voxels.find(s.Label);
    if (it != voxels.end() && it->second >= 200)
      out[s.Label] = s.CreaseFraction;
  }
  return out;
}

double MedianOf(const std::map<int64_t, double>& m)
{
  std::vector<double> v;
  for (const auto& kv : m)
    v.push_back(kv.second);
  return Median(v);
}

// VTK's windowed sinc with 3D Slicer's default settings on points P and triangles `cells`.
vtkSmartPointer<vtkPolyData> WindowedSinc(const std::vector<double>& P, vtkCellArray* cells)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(P.size() / 3));
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
    points->SetPoint(i, &P[3 * i]);
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(points);
  pd->SetPolys(cells);
  vtkNew<vtkWindowedSincPolyDataFilter> ws;
  ws->SetInputData(pd);
  ws->SetNumberOfIterations(20);
  ws->SetPassBand(0.01);
  ws->BoundarySmoothingOff();
  ws->FeatureEdgeSmoothingOff();
  ws->SetFeatureAngle(120);
  ws->NonManifoldSmoothingOn();
  ws->NormalizeCoordinatesOn();
  ws->Update();
  return ws->GetOutput();
}

// VTK's windowed sinc on each label's closed surface alone (Slicer's settings).
std::map<int64_t, double> WindowedSincPerLabel(const Mesh& m,
  const std::map<int64_t, int64_t>& voxels, std::map<int64_t, double>* volumeLoss = nullptr)
{
  std::map<int64_t, double> out;
  for (const auto& kv : voxels)
  {
    if (kv.second < 200)
      continue;
    const int64_t L = kv.first;
    vtkNew<vtkCellArray> cells;
    for (size_t t = 0; 3 * t < m.T.size(); ++t)
    {
      if (m.Pairs[2 * t] != L && m.Pairs[2 * t + 1] != L)
        continue;
      const bool flip = m.Pairs[2 * t + 1] == L;
      const vtkIdType ids[3] = { m.T[3 * t], flip ? m.T[3 * t + 2] : m.T[3 * t + 1],
        flip ? m.T[3 * t + 1] : m.T[3 * t + 2] };
      cells->InsertNextCell(3, ids);
    }
    vtkSmartPointer<vtkPolyData> smoothed = WindowedSinc(m.P, cells);
    Mesh s;
    mmvtk::ReadPoints(smoothed, s.P);
    vtkCellArray* polys = smoothed->GetPolys();
    vtkIdType n;
    const vtkIdType* ids;
    for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
    {
      for (int k = 0; k < 3; ++k)
        s.T.push_back(ids[k]);
      s.Pairs.push_back(L);
      s.Pairs.push_back(0);
    }
    const auto stats = mm::AnalyzeLabelSurfaces(s.P.data(), static_cast<int64_t>(s.P.size() / 3),
      s.T.data(), static_cast<int64_t>(s.T.size() / 3), s.Pairs.data(), 0);
    out[L] = stats.empty() ? 0 : stats[0].CreaseFraction;
    if (volumeLoss)
    {
      double before = 0;
      for (const auto& r :
        mm::AnalyzeLabelSurfaces(m.P.data(), static_cast<int64_t>(m.P.size() / 3), m.T.data(),
          static_cast<int64_t>(m.T.size() / 3), m.Pairs.data(), 0))
        if (r.Label == L)
          before = r.Volume;
      (*volumeLoss)[L] = stats.empty() ? 1 : 1 - stats[0].Volume / before;
    }
  }
  return out;
}

// VTK's windowed sinc (same settings) on the whole shared mesh: the interfaces stay shared and
// the junction curves, VTK's non-manifold edges, are smoothed as curves; no volume restoration.
// The fair comparison for a mesh whose labels must keep meeting.
Mesh WindowedSincShared(const Mesh& m)
{
  vtkNew<vtkCellArray> cells;
  for (size_t t = 0; 3 * t < m.T.size(); ++t)
  {
    const vtkIdType ids[3] = { m.T[3 * t], m.T[3 * t + 1], m.T[3 * t + 2] };
    cells->InsertNextCell(3, ids);
  }
  Mesh s = m;
  mmvtk::ReadPoints(WindowedSinc(m.P, cells), s.P);
  return s;
}

// The largest distance of a vertex of `s` from its raw position, in voxels (index space).
double MaxMoveVoxels(const Mesh& raw, const Mesh& s, vtkImageData* image)
{
  double spacing[3];
  image->GetSpacing(spacing);
  const double* d = image->GetDirectionMatrix()->GetData();
  double worst = 0;
  for (size_t v = 0; 3 * v < raw.P.size(); ++v)
  {
    double w[3], u2 = 0;
    for (int a = 0; a < 3; ++a)
      w[a] = s.P[3 * v + a] - raw.P[3 * v + a];
    for (int a = 0; a < 3; ++a)
    {
      const double u = (d[a] * w[0] + d[3 + a] * w[1] + d[6 + a] * w[2]) / spacing[a];
      u2 += u * u;
    }
    worst = std::max(worst, std::sqrt(u2));
  }
  return worst;
}

// One-sided Hausdorff distance of the smoothed vertices from the raw surface, in units of the
// smallest spacing.
double HausdorffVoxels(vtkPolyData* raw, const Mesh& s, vtkImageData* image)
{
  vtkNew<vtkImplicitPolyDataDistance> dist;
  dist->SetInput(raw);
  double spacing[3];
  image->GetSpacing(spacing);
  double worst = 0;
  for (size_t v = 0; 3 * v < s.P.size(); ++v)
    worst = std::max(worst, std::fabs(dist->EvaluateFunction(const_cast<double*>(&s.P[3 * v]))));
  return worst / std::min(spacing[0], std::min(spacing[1], spacing[2]));
}

struct Variant
{
  std::string Name;
  int Constraint; // -1: the default
  int Iterations; // 0: the default
  bool Guard;
};

void Run(const std::string& name, vtkImageData* labels, const std::vector<Variant>& variants,
  double maxCrease)
{
  std::map<int64_t, int64_t> voxels;
  vtkDataArray* scalars = labels->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
    ++voxels[static_cast<int64_t>(scalars->GetTuple1(i))];
  voxels.erase(0);
  vtkNew<vtkMultiMaterialDualContouring> dc;
  dc->SetInputData(labels);
  dc->Update();
  vtkNew<vtkPolyData> rawPd;
  rawPd->ShallowCopy(dc->GetOutput());
  const Mesh raw = mmtest::ReadLabeledMesh(rawPd);
  const auto rawStats =
    mm::AnalyzeLabelSurfaces(raw.P.data(), static_cast<int64_t>(raw.P.size() / 3), raw.T.data(),
      static_cast<int64_t>(raw.T.size() / 3), raw.Pairs.data(), 0);
  const double rawCrease = MedianOf(Creases(raw, voxels));
  std::map<int64_t, double> wsLoss;
  const double wsCrease = MedianOf(WindowedSincPerLabel(raw, voxels, &wsLoss));
  double wsWorst = 0;
  for (const auto& kv : wsLoss)
    wsWorst = std::max(wsWorst, kv.second);
  const Mesh wsShared = WindowedSincShared(raw);
  const double wsSharedCrease = MedianOf(Creases(wsShared, voxels));
  std::printf("| %s | raw %.2f %% | windowed sinc per label %.2f %% (volume lost: median %.1f %%, "
              "worst %.1f %%) | windowed sinc of the shared mesh %.2f %% (crossing pairs %lld) |\n",
    name.c_str(), 100 * rawCrease, 100 * wsCrease, 100 * MedianOf(wsLoss), 100 * wsWorst,
    100 * wsSharedCrease, (long long)mmtest::CrossingPairs(wsShared.P, wsShared.T));
  for (const Variant& var : variants)
  {
    vtkNew<vtkMultiMaterialSurfaceSmoothing> sm;
    sm->SetInputData(rawPd);
    if (var.Constraint >= 0)
      sm->SetConstraint(var.Constraint);
    if (var.Iterations > 0)
      sm->SetNumberOfIterations(var.Iterations);
    sm->SetPreventIntersections(var.Guard);
    vtkNew<vtkTimerLog> timer;
    timer->StartTimer();
    sm->Update();
    timer->StopTimer();
    const Mesh s = mmtest::ReadLabeledMesh(sm->GetOutput());
    const double crease = MedianOf(Creases(s, voxels));
    const double move = MaxMoveVoxels(raw, s, labels);
    const double hausdorff = HausdorffVoxels(rawPd, s, labels);
    const int64_t crossing = mmtest::CrossingPairs(s.P, s.T);
    const int64_t zero = mmtest::ZeroAreaTriangles(s.P, s.T),
                  coincident = mmtest::CoincidentPoints(s.P);
    const auto stats = mm::AnalyzeLabelSurfaces(s.P.data(), static_cast<int64_t>(s.P.size() / 3),
      s.T.data(), static_cast<int64_t>(s.T.size() / 3), s.Pairs.data(), 0);
    int64_t open = 0;
    double volumeError = 0;
    for (size_t i = 0; i < stats.size(); ++i)
    {
      open += !stats[i].ClosedManifold() || !stats[i].Oriented ||
        stats[i].EulerCharacteristic != rawStats[i].EulerCharacteristic;
      volumeError = std::max(volumeError,
        std::fabs(stats[i].Volume - rawStats[i].Volume) / std::fabs(rawStats[i].Volume));
    }
    const double held =
      sm->GetOutput()->GetFieldData()->GetArray("SmoothingHeldBackVertices")->GetTuple1(0);
    std::printf(
      "| %s | %s | creases %.2f %% | max move %.3f vx, Hausdorff %.3f vx | crossing %lld, "
      "zero-area %lld, coincident %lld, open %lld, volume %.1e | held %.0f | %.2f s |\n",
      name.c_str(), var.Name.c_str(), 100 * crease, move, hausdorff, (long long)crossing,
      (long long)zero, (long long)coincident, (long long)open, volumeError, held,
      timer->GetElapsedTime());
    std::fflush(stdout);
    if (var.Name != "defaults")
      continue;
    std::printf("| %s | creases: ours / raw %.2f, ours / windowed sinc of the shared mesh %.2f, "
                "ours / windowed sinc per label %.2f |\n",
      name.c_str(), crease / rawCrease, crease / wsSharedCrease, crease / wsCrease);
    EXPECT(
      crease <= 0.5 * rawCrease, "%s: creases %.4f, raw %.4f", name.c_str(), crease, rawCrease);
    // Windowed sinc per label is smoother still (it is reported), but its labels overlap and
    // lose up to 92 % of their volume; on the shared mesh, with the junction curves, VTK's
    // windowed sinc makes triangles cross and is the comparison a mesh that keeps its
    // interfaces can be held to.
    EXPECT(crease <= 2 * wsSharedCrease, "%s: creases %.4f, windowed sinc of the shared mesh %.4f",
      name.c_str(), crease, wsSharedCrease);
    EXPECT(crease <= maxCrease, "%s: creases %.4f, more than this atlas's %.4f", name.c_str(),
      crease, maxCrease);
    // 1e-3: the output points are float.
    EXPECT(move <= 1 + 1e-3, "%s: a vertex moved %.4f voxels", name.c_str(), move);
    EXPECT(crossing == 0 && zero == 0 && coincident == 0 && open == 0, "%s", name.c_str());
    EXPECT(volumeError <= 1e-5, "%s: volume error %g", name.c_str(), volumeError);
  }
}
}

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::printf("usage: TestSmoothingQuality <Testing/Data> [<shared data>] [name] [all]\n");
    return 1;
  }
  const std::string only = argc > 3 ? argv[3] : "";
  std::vector<Variant> variants = { { "defaults", -1, 0, true } };
  if (argc > 4) // the figures of the previous defaults and of other settings, for the record
  {
    variants.push_back({ "previous defaults (Dual Cell, 40 iterations)", 1, 40, true });
    variants.push_back({ "Dual Cell", 1, 0, true });
    variants.push_back({ "no constraint", 0, 0, true });
    variants.push_back({ "no constraint, unguarded", 0, 0, false });
  }
  if (only.empty() || only == "sample")
  {
    vtkNew<vtkXMLImageDataReader> reader;
    reader->SetFileName((std::string(argv[1]) + "/cit168_labels.vti").c_str());
    reader->Update();
    Run("CIT168 sample", reader->GetOutput(), variants, 0.021);
  }
  const std::string dir = argc > 2 ? argv[2] : "";
  // The median crease fraction measured with the defaults, plus 0.1 to 0.2 points: a bound
  // against regressions (the frog was kept out of the tuning).
  struct File
  {
    const char* Path;
    const char* Name;
    double MaxCrease;
  };
  const File files[] = {
    { "brain_cit168_subcortical/CIT168_maxprob_thr25_on_T1w_grid.mha", "cit168", 0.021 },
    { "ct_abdomen_totalsegmentator/example_seg_fast_force_split.nii.gz", "totalseg", 0.034 },
    { "ct_abdomen_totalsegmentator/example_seg.nii.gz", "totalseg-slab", 0.050 },
    { "brain_colin27_aal/aal.nii.gz", "aal", 0.010 },
    { "frog_tissue_labels/frogtissue.mhd", "frog", 0.063 },
  };
  for (const auto& f : files)
  {
    const std::string path = dir + "/" + f.Path;
    if (dir.empty() || !vtksys::SystemTools::FileExists(path))
    {
      std::printf("| %s | (not found: %s) |\n", f.Name, path.c_str());
      continue;
    }
    if (only.empty() || only == f.Name)
      Run(f.Name, mmtest::ReadImage(path), variants, f.MaxCrease);
  }
  return mmtest::Failures() ? 1 : 0;
}
