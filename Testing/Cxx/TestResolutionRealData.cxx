// SPDX-License-Identifier: BSD-3-Clause
// Simplex Resolution Control on every multi-label volume of ../shared/data, as a user runs it:
// contouring (all labels) -> Triangles To Simplex Mesh -> Simplex Resolution Control with only
// TargetCellCount set. Checked per volume and target:
// - the count is within 1 % of the target, or else the filter warns (and then says the count
//   it reached); it warns exactly when the count is more than 2 % off;
// - every material's sub-mesh is still a valid 2-simplex mesh with its Euler characteristic;
// - the plain round trip (Simplex Mesh To Triangles of the unchanged simplex mesh) and every
//   result's round trip (Automatic placement: Centroid, as the result is marked) have no crossing
//   triangle pair, no zero-area triangle and no coincident vertices, with CGAL's exact predicates
//   as the oracle (when CGAL is found), halving, doubling and at 5 %.
#include "mmTestMacros.h"
#include "mmTestReaders.h"
#include "mmTestVTK.h"

#include "vtkMaterialMeshCheck.h"
#include "mmvtkMeshInput.h"
#include "vtkMultiMaterialDualContouring.h"
#include "mmvtkSimplexMeshIO.h"
#include "vtkSimplexMeshToTriangles.h"
#include "vtkSimplexResolutionControl.h"
#include "vtkTrianglesToSimplexMesh.h"
#ifdef MM_HAVE_CGAL
#include "mmTestCGAL.h"
#endif

#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>
#include <vtkTimerLog.h>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

namespace
{
using mmtest::Check; // per label: V, E, F, chi, valid

struct Run
{
  vtkIdType Cells = 0;
  std::string Warning;
  double Seconds = 0;
  bool SameTopology = false;
  int64_t Crossing = -1, ZeroArea = -1, Coincident = -1; // of the round trip; -1: not checked
};

// The round trip's faults, exactly (CGAL): crossing pairs, zero-area triangles, coincident points.
void RoundTrip(vtkPolyData* simplex, Run& run)
{
#ifdef MM_HAVE_CGAL
  vtkNew<vtkSimplexMeshToTriangles> back;
  back->SetInputData(simplex);
  back->Update();
  std::vector<double> P;
  std::vector<int64_t> T, pairs;
  mmvtk::ReadPoints(back->GetOutput(), P);
  mmvtk::ReadLabeledTriangles(back->GetOutput(), T, pairs);
  run.Crossing = mmtest::CrossingPairs(P, T);
  run.ZeroArea = mmtest::ZeroAreaTriangles(P, T);
  run.Coincident = mmtest::CoincidentPoints(P, &T);
#else
  (void)simplex;
  (void)run;
#endif
}

Run Control(vtkPolyData* simplex, const std::map<int64_t, std::array<int64_t, 5>>& before, int mode,
  vtkIdType count, double area)
{
  vtkNew<vtkSimplexResolutionControl> rc;
  if (mode >= 0)
    rc->SetTargetMode(mode);
  rc->SetTargetCellCount(count);
  rc->SetTargetCellArea(area);
  rc->SetInputData(simplex);
  vtkNew<mmtest::ErrorText> warnings, errors;
  rc->AddObserver(vtkCommand::WarningEvent, warnings);
  rc->AddObserver(vtkCommand::ErrorEvent, errors);
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  rc->Update();
  timer->StopTimer();
  Run run;
  run.Seconds = timer->GetElapsedTime();
  run.Cells = rc->GetOutput()->GetNumberOfCells();
  run.Warning = warnings->Text;
  EXPECT(errors->Text.empty(), "resolution control: error '%s'", errors->Text.c_str());
  RoundTrip(rc->GetOutput(), run);
  const auto after = Check(rc->GetOutput());
  run.SameTopology = after.size() == before.size();
  for (const auto& kv : before)
    run.SameTopology = run.SameTopology && after.count(kv.first) &&
      after.at(kv.first)[3] == kv.second[3] && after.at(kv.first)[4] == 1;
  return run;
}

// Every volume is halved; `more` also doubles it and asks for 5 % (the warning path: junction
// lines bound how coarse a multi-material mesh can get). The large volumes only halve, to keep
// the test near two minutes.
void RunVolume(const std::string& path, const char* name, bool more)
{
  vtkNew<vtkMultiMaterialDualContouring> contour;
  contour->SetInputData(mmtest::ReadImage(path));
  vtkNew<vtkTrianglesToSimplexMesh> toSimplex;
  toSimplex->SetInputConnection(contour->GetOutputPort());
  toSimplex->Update();
  vtkPolyData* simplex = toSimplex->GetOutput();
  const vtkIdType n = simplex->GetNumberOfCells();
  const auto before = Check(simplex);
  bool valid = !before.empty();
  for (const auto& kv : before)
    valid = valid && kv.second[4] == 1;
  EXPECT(valid, "%s: the simplex mesh is not valid before resolution control", name);
  Run plain;
  RoundTrip(simplex, plain);
  EXPECT(plain.Crossing <= 0 && plain.ZeroArea <= 0 && plain.Coincident <= 0,
    "%s: the plain round trip has %lld crossing pairs, %lld zero-area triangles, %lld coincident "
    "points",
    name, (long long)plain.Crossing, (long long)plain.ZeroArea, (long long)plain.Coincident);
  // Only TargetCellCount set, as `SimplexResolutionControl(TargetCellCount=...)` does.
  for (const double fraction : { 0.5, 2.0, 0.05 })
  {
    if (fraction != 0.5 && !more)
      continue;
    const vtkIdType target = static_cast<vtkIdType>(fraction * double(n));
    const Run run = Control(simplex, before, -1, target, 0);
    const double off = 100.0 * double(run.Cells - target) / double(target);
    EXPECT(run.Crossing <= 0 && run.ZeroArea <= 0 && run.Coincident <= 0,
      "%s, target %lld: the round trip has %lld crossing pairs, %lld zero-area triangles, %lld "
      "coincident points",
      name, (long long)target, (long long)run.Crossing, (long long)run.ZeroArea,
      (long long)run.Coincident);
    std::printf("| %s | %lld | %lld | %lld | %+.2f %% | %s | %lld / %lld / %lld | %.1f s |\n", name,
      (long long)n, (long long)target, (long long)run.Cells, off,
      run.Warning.empty() ? "none" : "warned", (long long)run.Crossing, (long long)run.ZeroArea,
      (long long)run.Coincident, run.Seconds);
    EXPECT(run.SameTopology, "%s, target %lld: a sub-mesh is invalid or changed topology", name,
      (long long)target);
    const bool far = std::llabs(run.Cells - target) * 50 > target;
    EXPECT(far == !run.Warning.empty(), "%s, target %lld: %lld cells (%+.2f %%), warning '%s'",
      name, (long long)target, (long long)run.Cells, off, run.Warning.c_str());
    if (fraction >= 0.5) // halving and doubling: within the promised 1 %
      EXPECT(std::llabs(run.Cells - target) * 100 <= target,
        "%s, target %lld: %lld cells (%+.2f %%)", name, (long long)target, (long long)run.Cells,
        off);
    if (far)
      EXPECT(run.Warning.find("The mesh has " + std::to_string(run.Cells) + " cells") !=
            std::string::npos &&
          run.Warning.find("Most often") != std::string::npos,
        "%s: the warning does not give the count or the reasons: '%s'", name, run.Warning.c_str());
  }
}
}

int main(int argc, char* argv[])
{
  const std::string dir = argc > 1 ? argv[1] : "../shared/data";
  if (!vtksys::SystemTools::FileIsDirectory(dir))
  {
    std::printf("no data folder %s: skipped\n", dir.c_str());
    return 77;
  }
  std::printf("| volume | cells | target | result | off | warning | round trip crossing / "
              "zero-area / coincident | time |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  RunVolume(dir + "/brain_cit168_subcortical/CIT168_maxprob_thr25_on_T1w_grid.mha", "CIT168", true);
  RunVolume(dir + "/ct_abdomen_totalsegmentator/example_seg.nii.gz", "TotalSegmentator (41)", true);
  RunVolume(dir + "/ct_abdomen_totalsegmentator/example_seg_fast_force_split.nii.gz",
    "TotalSegmentator (61)", false);
  RunVolume(dir + "/brain_colin27_aal/aal.nii.gz", "AAL (116)", false);
  RunVolume(dir + "/frog_tissue_labels/frogtissue.mhd", "frog (25)", false);
  std::printf("%d failures\n", mmtest::Failures());
  return mmtest::Failures() ? EXIT_FAILURE : EXIT_SUCCESS;
}
