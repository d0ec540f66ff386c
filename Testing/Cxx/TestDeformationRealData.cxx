// SPDX-License-Identifier: BSD-3-Clause
// The deformation with its defaults on real atlases and their own images (CIT168 on its T1w,
// TotalSegmentator on its CT (7 organs and bones; the 30-slice pair: all 41 labels), AAL on
// Colin27 (12 deep structures), the voxelized dragon on its own mask; the frog has no image;
// skipped, exit 77, without ../shared/data):
// - as it is, the atlas stays put: every structure of >= 200 voxels keeps its volume within
//   5 % and moves <= 0.3 voxel on average, none changes by more than 10 %;
// - eroded or dilated by 1 and 2 voxels, it comes back: the median structure's mean distance
//   to the true surface falls by >= 50 %, every visible structure's by >= 30 %, none grows;
// - every run converges (largest displacement < 0.01 voxel) by iteration 100;
// - at every sampled iteration the triangle dual passes the guard's own check (no crossing,
//   radius ratio >= 0.1).
// Asserted: convergence, the guard's check and CGAL's count of crossing pairs (0) at every
// fifth iteration, the centroid dual's radius ratio >= 0.1. Reported against issue 13's
// targets (not yet met by the defaults): the volume and distance tables.
// Usage: TestDeformationRealData <data dir> [dataset|all] [change|all] [--table]
// (default: every dataset, changes 0, +-1 and +-2 voxels, the 30-slice TotalSegmentator pair
// (138k vertices) 0 and +-1 only; "all" runs every change on every dataset; a change alone
// with --table prints the per-structure tables). For tuning, the environment overrides the
// defaults (mmtest::ConfigureFromEnvironment; ctest sets none).
#include "mmTestDeformationCases.h"
#include "mmTestMacros.h"
#include "mmTestReaders.h"

#include <vtksys/SystemTools.hxx>

#include <cmath>
#include <cstdlib>
#include <cstring>

namespace
{

struct Dataset
{
  const char* Name;
  const char* Labels;
  const char* Image;
  std::vector<int> Chosen; // empty: every label
  int MaxChange = 2;       // largest erosion/dilation run by default (CI time)
};

void Run(const std::string& dir, const Dataset& d, int change, bool table)
{
  const std::string lp = dir + "/" + d.Labels, ip = dir + "/" + d.Image;
  if (!vtksys::SystemTools::FileExists(lp) || !vtksys::SystemTools::FileExists(ip))
  {
    std::printf("%s: skipped (no data)\n", d.Name);
    return;
  }
  auto labels = mmtest::ReadImage(lp);
  auto image = mmtest::ReadImage(ip);
  const std::vector<int> chosen = d.Chosen.empty() ? mmtest::LabelsOf(labels) : d.Chosen;
  const double* sp = image->GetSpacing();
  const double voxel = std::min(sp[0], std::min(sp[1], sp[2]));
  const double voxelVolume =
    labels->GetSpacing()[0] * labels->GetSpacing()[1] * labels->GetSpacing()[2];
  const int iterations = 100;
  const auto configure = mmtest::ConfigureFromEnvironment;
  const auto oracle = mmtest::CrossingOracle();
  const auto r =
    mmtest::DeformationCase(labels, image, chosen, change, iterations, 5, configure, false, oracle);
  std::printf("\n%s, %s %d voxel: %lld vertices, %zu structures, converged at iteration %d, "
              "%.1f s, guard check failures over the samples: %lld\n",
    d.Name, change < 0 ? "eroded by" : (change > 0 ? "dilated by" : "as it is, change"),
    std::abs(change), (long long)r.Vertices, r.Structures.size(), r.Converged, r.Seconds,
    (long long)r.GuardFailures);
  std::printf("crossing triangle pairs (CGAL, centroid dual, every 5 iterations): %s\n",
    oracle ? std::to_string(r.Crossings).c_str() : "not checked (no CGAL)");
  EXPECT(r.Crossings == 0, "%lld crossing triangle pairs", (long long)r.Crossings);
  EXPECT(
    r.Converged >= 0 && r.Converged <= iterations, "no convergence by iteration %d", iterations);
  EXPECT(r.GuardFailures == 0, "the triangle dual fails the guard's check");
  if (table)
    std::printf("| label | voxels | visibility | volume start (mm3) | end | change | moved "
                "(voxel) | to truth before (voxel) | after | reduction | min radius ratio "
                "(centroid dual) | (shape-preserving dual) |\n"
                "|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::vector<double> reductions;
  int worse = 0, weak = 0, drift = 0, minor = 0;
  double worstVolume = 0, worstMove = 0, lowRatio = 1;
  for (const auto& s : r.Structures)
  {
    const double dv = s.VolumeEnd / s.VolumeStart - 1;
    const double red = s.TrueBefore > 0 ? 1 - s.TrueAfter / s.TrueBefore : 0;
    lowRatio = std::min(lowRatio, s.MinRatio);
    if (table)
      std::printf("| %d | %lld | %.1f | %.0f | %.0f | %+.1f %% | %.2f | %.2f | %.2f | %.0f %% | "
                  "%.2f | %.2f |\n",
        s.Label, (long long)s.Voxels, s.Visibility, s.VolumeStart, s.VolumeEnd, 100 * dv,
        s.Moved / voxel, s.TrueBefore / voxel, s.TrueAfter / voxel, 100 * red, s.MinRatio,
        s.MinRatioShaped);
    EXPECT(s.MinRatio >= 0.1, "label %d: radius ratio %.3f < 0.1", s.Label, s.MinRatio);
    if (change == 0)
    {
      if (std::fabs(dv) > 0.10)
        ++drift;
      if (s.Voxels >= 200)
      {
        worstVolume = std::max(worstVolume, std::fabs(dv));
        worstMove = std::max(worstMove, s.Moved / voxel);
        if (std::fabs(dv) > 0.05 || s.Moved / voxel > 0.3)
          ++minor;
      }
      continue;
    }
    reductions.push_back(red);
    if (s.TrueAfter > s.TrueBefore)
      ++worse;
    if (s.Voxels >= 200 && s.Visibility >= 2.0 && red < 0.3)
      ++weak;
  }
  if (change == 0)
  {
    std::printf("stays put: worst volume change %.1f %%, worst mean move %.2f voxel (structures "
                ">= 200 voxels); %d outside 5 %% / 0.3 voxel, %d beyond 10 %%, min radius ratio "
                "%.2f\n",
      100 * worstVolume, worstMove, minor, drift, lowRatio);
    std::printf("issue 13 target (all within 5 %% / 0.3 voxel, none beyond 10 %%): %s\n",
      minor + drift ? "NOT MET" : "met");
  }
  else
  {
    std::printf("fixes: median reduction %.0f %%, %d visible structures below 30 %%, %d farther "
                "than before, min radius ratio %.2f\n",
      100 * mmtest::UpperMedian(reductions), weak, worse, lowRatio);
    std::printf("issue 13 target (median >= 50 %%, visible >= 30 %%, none farther): %s\n",
      (mmtest::UpperMedian(reductions) < 0.5) + weak + worse ? "NOT MET" : "met");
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
  const std::string only = argc > 2 ? argv[2] : "all";
  const bool oneChange = argc > 3 && std::strcmp(argv[3], "all") != 0;
  const int change = oneChange ? std::atoi(argv[3]) : 0;
  bool table = false;
  for (int i = 1; i < argc; ++i)
    table = table || std::strcmp(argv[i], "--table") == 0;
  const Dataset sets[] = {
    { "cit168", "brain_cit168_subcortical/CIT168_maxprob_thr25_on_T1w_grid.mha",
      "brain_cit168_subcortical/CIT168toMNI152-2009c_T1w_brain.mha", {} },
    { "totalseg", "ct_abdomen_totalsegmentator/example_seg_fast_force_split.nii.gz",
      "ct_abdomen_totalsegmentator/example_ct.nii.gz", { 1, 2, 3, 5, 21, 75, 76 } },
    { "aal", "brain_colin27_aal/aal.nii.gz", "brain_colin27_aal/ch2.nii.gz",
      { 37, 38, 41, 42, 71, 72, 73, 74, 75, 76, 77, 78 } },
    { "totalseg-slab", "ct_abdomen_totalsegmentator/example_seg.nii.gz",
      "ct_abdomen_totalsegmentator/example_ct_sm.nii.gz", {}, 1 },
    // The voxelized dragon toward its own mask (the only image it has).
    { "dragon", "stanford_dragon_decimated/dragon_binary_h1.mha",
      "stanford_dragon_decimated/dragon_binary_h1.mha", { 1 } },
  };
  for (const auto& d : sets)
  {
    if (only != "all" && only != d.Name)
      continue;
    for (int c : { 0, -1, 1, -2, 2 })
      if ((!oneChange && std::abs(c) <= d.MaxChange) || (oneChange && c == change) ||
        (argc > 3 && std::strcmp(argv[3], "all") == 0))
        Run(dir, d, c, table);
  }
  std::printf("\n%d failures\n", mmtest::Failures());
  return mmtest::Failures() ? EXIT_FAILURE : EXIT_SUCCESS;
}
