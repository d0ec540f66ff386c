// SPDX-License-Identifier: BSD-3-Clause
// Multi-Material Surface Smoothing never folds, checked with CGAL's exact predicates
// (mmTestCGAL.h) on every atlas: the bundled CIT168 crop and, from ../shared/data, CIT168 on its
// T1w grid, TotalSegmentator (61 and 41 labels), AAL (116) and the frog (25). Each is contoured
// and smoothed with the defaults. Asserted on the union of all labels: no pair of triangles
// crosses (other than at a shared vertex or edge), no zero-area triangle (exact collinearity),
// no duplicate triangle, no two vertices at one position; every label's surface closed,
// 2-manifold and oriented as in the input, its volume kept (relative 1e-5: the output points are
// float, as the input's); no triangle's radius ratio below min(0.1, its input ratio). Printed
// beside it: the same smoothing with the guard off (what the guard prevents), the cost of the
// guard. The result does not depend on the thread count (the sample, Sequential against 2 STDThread
// threads, bitwise).
#include "mmMeshCheck.h"
#include "mmTestCGAL.h"
#include "mmTestMacros.h"
#include "mmTestReaders.h"
#include "mmvtkMeshInput.h"
#include "vtkMultiMaterialDualContouring.h"
#include "vtkMultiMaterialSurfaceSmoothing.h"
#include "mmvtkSimplexMeshIO.h"

#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkTimerLog.h>
#include <vtkXMLImageDataReader.h>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
struct Faults
{
  int64_t Crossing = 0, ZeroArea = 0, Duplicate = 0, Coincident = 0, Open = 0, Needles = 0;
  double VolumeError = 0, MinRatio = 1;
  double RatioP05 = 1, DihedralMin = 360, DihedralP05 = 360, DihedralMax = 0;
};

Faults Measure(vtkPolyData* mesh, const std::vector<mm::LabelSurfaceStats>& reference,
  const std::vector<double>& referenceRatio)
{
  Faults f;
  std::vector<double> P;
  std::vector<int64_t> T, pairs;
  mmvtk::ReadPoints(mesh, P);
  mmvtk::ReadLabeledTriangles(mesh, T, pairs);
  const int64_t nt = static_cast<int64_t>(T.size() / 3);
  f.Crossing = mmtest::CrossingPairs(P, T);
  f.ZeroArea = mmtest::ZeroAreaTriangles(P, T);
  f.Duplicate = mm::CountDuplicateTriangles(T.data(), nt);
  f.Coincident = mmtest::CoincidentPoints(P);
  const auto stats = mm::AnalyzeLabelSurfaces(
    P.data(), static_cast<int64_t>(P.size() / 3), T.data(), nt, pairs.data(), 0);
  for (size_t i = 0; i < stats.size(); ++i)
  {
    const auto& s = stats[i];
    f.Open += !s.ClosedManifold() || !s.Oriented ||
      s.EulerCharacteristic != reference[i].EulerCharacteristic;
    f.VolumeError = std::max(
      f.VolumeError, std::fabs(s.Volume - reference[i].Volume) / std::fabs(reference[i].Volume));
    f.MinRatio = std::min(f.MinRatio, s.MinRadiusRatio);
    f.RatioP05 = std::min(f.RatioP05, s.RadiusRatioP05);
    f.DihedralMin = std::min(f.DihedralMin, s.MinDihedralAngle);
    f.DihedralP05 = std::min(f.DihedralP05, s.DihedralAngleP05);
    f.DihedralMax = std::max(f.DihedralMax, s.MaxDihedralAngle);
  }
  for (int64_t t = 0; t < nt && !referenceRatio.empty(); ++t)
  {
    const double q = mm::RadiusRatio(&P[3 * T[3 * t]], &P[3 * T[3 * t + 1]], &P[3 * T[3 * t + 2]]);
    f.Needles += q < std::min(0.1, referenceRatio[t]) - 1e-3; // float output
  }
  return f;
}

std::vector<double> Ratios(vtkPolyData* mesh)
{
  std::vector<double> P, out;
  std::vector<int64_t> T, pairs;
  mmvtk::ReadPoints(mesh, P);
  mmvtk::ReadLabeledTriangles(mesh, T, pairs);
  for (size_t t = 0; t < T.size(); t += 3)
    out.push_back(mm::RadiusRatio(&P[3 * T[t]], &P[3 * T[t + 1]], &P[3 * T[t + 2]]));
  return out;
}

void Run(const std::string& name, vtkImageData* labels)
{
  vtkNew<vtkMultiMaterialDualContouring> dc;
  dc->SetInputData(labels);
  dc->Update();
  vtkNew<vtkPolyData> raw;
  raw->ShallowCopy(dc->GetOutput());
  std::vector<double> P;
  std::vector<int64_t> T, pairs;
  mmvtk::ReadPoints(raw, P);
  mmvtk::ReadLabeledTriangles(raw, T, pairs);
  const auto reference = mm::AnalyzeLabelSurfaces(P.data(), static_cast<int64_t>(P.size() / 3),
    T.data(), static_cast<int64_t>(T.size() / 3), pairs.data(), 0);
  const auto ratios = Ratios(raw);
  const Faults r = Measure(raw, reference, {});
  double seconds[2];
  Faults s[2];
  int64_t held = 0;
  for (int guard = 1; guard >= 0; --guard)
  {
    vtkNew<vtkMultiMaterialSurfaceSmoothing> sm;
    sm->SetInputData(raw);
    sm->SetPreventIntersections(guard);
    vtkNew<vtkTimerLog> timer;
    timer->StartTimer();
    sm->Update();
    timer->StopTimer();
    seconds[guard] = timer->GetElapsedTime();
    s[guard] = Measure(sm->GetOutput(), reference, ratios);
    if (guard)
      held = sm->GetOutput()->GetFieldData()->GetArray("SmoothingHeldBackVertices")->GetTuple1(0);
  }
  std::printf(
    "| %s | %lld | raw %lld/%lld/%lld/%lld | off %lld/%lld/%lld/%lld, open %lld, needles "
    "%lld | on %lld/%lld/%lld/%lld, open %lld, needles %lld, vol %.1e (off %.1e), min ratio %.3f "
    "| held %lld | %.2f s / %.2f s |\n",
    name.c_str(), (long long)(T.size() / 3), (long long)r.Crossing, (long long)r.ZeroArea,
    (long long)r.Duplicate, (long long)r.Coincident, (long long)s[0].Crossing,
    (long long)s[0].ZeroArea, (long long)s[0].Duplicate, (long long)s[0].Coincident,
    (long long)s[0].Open, (long long)s[0].Needles, (long long)s[1].Crossing,
    (long long)s[1].ZeroArea, (long long)s[1].Duplicate, (long long)s[1].Coincident,
    (long long)s[1].Open, (long long)s[1].Needles, s[1].VolumeError, s[0].VolumeError,
    s[1].MinRatio, (long long)held, seconds[1], seconds[0]);
  std::printf("| %s quality, raw / smoothed | radius ratio min %.3f / %.3f, worst label's 5th "
              "percentile %.3f / %.3f | dihedral min %.1f / %.1f, worst label's 5th percentile "
              "%.1f / %.1f, max %.1f / %.1f degrees |\n",
    name.c_str(), r.MinRatio, s[1].MinRatio, r.RatioP05, s[1].RatioP05, r.DihedralMin,
    s[1].DihedralMin, r.DihedralP05, s[1].DihedralP05, r.DihedralMax, s[1].DihedralMax);
  std::fflush(stdout);
  EXPECT(r.Crossing == 0 && r.ZeroArea == 0 && r.Duplicate == 0 && r.Coincident == 0, "%s",
    name.c_str());
  EXPECT(s[1].Crossing == 0, "%s", name.c_str());
  EXPECT(s[1].ZeroArea == 0, "%s", name.c_str());
  EXPECT(s[1].Duplicate == 0, "%s", name.c_str());
  EXPECT(s[1].Coincident == 0, "%s", name.c_str());
  EXPECT(s[1].Open == 0, "%s", name.c_str());
  EXPECT(s[1].Needles == 0, "%s", name.c_str());
  EXPECT(s[1].MinRatio >= 0.1 - 1e-3, "%s: min radius ratio %g", name.c_str(), s[1].MinRatio);
  EXPECT(s[1].VolumeError <= 1e-5, "%s", name.c_str());
}

// Other settings on the sample: the guard holds whatever the filter proposes.
void Settings(vtkPolyData* raw)
{
  std::vector<double> P;
  std::vector<int64_t> T, pairs;
  mmvtk::ReadPoints(raw, P);
  mmvtk::ReadLabeledTriangles(raw, T, pairs);
  const auto reference = mm::AnalyzeLabelSurfaces(P.data(), static_cast<int64_t>(P.size() / 3),
    T.data(), static_cast<int64_t>(T.size() / 3), pairs.data(), 0);
  const auto ratios = Ratios(raw);
  struct Setting
  {
    const char* Name;
    int Constraint, Iterations;
    double PassBand, MaxDistance, MinRatio;
    bool Volume;
  };
  const Setting settings[] = {
    { "no constraint, 200 iterations, pass band 0.001", 0, 200, 0.001, 0, 0.1, true },
    { "no constraint, no volume restoration", 0, 40, 0.01, 0, 0.1, false },
    { "distance 3, pass band 0.1", 2, 40, 0.1, 3.0, 0.1, true },
    { "dual cell, min radius ratio 0.3", 1, 40, 0.01, 0, 0.3, true },
  };
  for (const Setting& c : settings)
  {
    vtkNew<vtkMultiMaterialSurfaceSmoothing> sm;
    sm->SetInputData(raw);
    sm->SetConstraint(c.Constraint);
    sm->SetNumberOfIterations(c.Iterations);
    sm->SetPassBand(c.PassBand);
    sm->SetMaxDistance(c.MaxDistance);
    sm->SetMinRadiusRatio(c.MinRatio);
    sm->SetPreserveVolume(c.Volume);
    vtkNew<vtkTimerLog> timer;
    timer->StartTimer();
    sm->Update();
    timer->StopTimer();
    const Faults f = Measure(sm->GetOutput(), reference, ratios);
    std::printf(
      "| sample, %s | %lld/%lld/%lld/%lld, open %lld, needles %lld, vol %.1e | %.2f s |\n", c.Name,
      (long long)f.Crossing, (long long)f.ZeroArea, (long long)f.Duplicate, (long long)f.Coincident,
      (long long)f.Open, (long long)f.Needles, f.VolumeError, timer->GetElapsedTime());
    EXPECT(f.Crossing == 0 && f.ZeroArea == 0 && f.Duplicate == 0 && f.Coincident == 0 &&
        f.Open == 0 && f.Needles == 0,
      "%s", c.Name);
    EXPECT(!c.Volume || f.VolumeError <= 1e-5, "%s: volume", c.Name);
  }
}
}

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::printf("usage: TestSmoothingIntersections <Testing/Data> [<shared data>] [name]\n");
    return 1;
  }
  const std::string only = argc > 3 ? argv[3] : "";
  std::printf("| atlas | triangles | crossing/zero-area/duplicate/coincident: raw | guard off | "
              "guard on (defaults) | held back | time on / off |\n|---|---|---|---|---|---|---|\n");
  if (only.empty() || only == "sample")
  {
    vtkNew<vtkXMLImageDataReader> reader;
    reader->SetFileName((std::string(argv[1]) + "/cit168_labels.vti").c_str());
    reader->Update();
    Run("CIT168 sample", reader->GetOutput());
    vtkNew<vtkMultiMaterialDualContouring> dc;
    dc->SetInputConnection(reader->GetOutputPort());
    std::vector<double> out[2];
    for (int threads = 0; threads < 2; ++threads)
    {
      vtkSMPTools::SetBackend(threads ? "STDThread" : "Sequential");
      vtkSMPTools::Initialize(threads ? 2 : 1);
      vtkNew<vtkMultiMaterialSurfaceSmoothing> sm;
      sm->SetInputConnection(dc->GetOutputPort());
      sm->Update();
      mmvtk::ReadPoints(sm->GetOutput(), out[threads]);
    }
    vtkSMPTools::SetBackend("Sequential");
    EXPECT(out[0] == out[1], "the smoothing depends on the thread count");
    Settings(dc->GetOutput());
  }
  const std::string dir = argc > 2 ? argv[2] : "";
  const char* files[][2] = {
    { "brain_cit168_subcortical/CIT168_maxprob_thr25_on_T1w_grid.mha", "cit168" },
    { "ct_abdomen_totalsegmentator/example_seg_fast_force_split.nii.gz", "totalseg" },
    { "ct_abdomen_totalsegmentator/example_seg.nii.gz", "totalseg-slab" },
    { "brain_colin27_aal/aal.nii.gz", "aal" },
    { "frog_tissue_labels/frogtissue.mhd", "frog" },
  };
  for (const auto& f : files)
  {
    const std::string path = dir + "/" + f[0];
    if (dir.empty() || !vtksys::SystemTools::FileExists(path))
    {
      std::printf("| %s | (not found: %s) |\n", f[1], path.c_str());
      continue;
    }
    if (only.empty() || only == f[1])
      Run(f[1], mmtest::ReadImage(path));
  }
  return mmtest::Failures() ? 1 : 0;
}
