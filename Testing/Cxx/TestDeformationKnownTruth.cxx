// SPDX-License-Identifier: BSD-3-Clause
// The deformation with its defaults where the truth is known: hand-built balls (no data needed)
// and each atlas (CIT168 full grid, TotalSegmentator's 7 organs and bones, AAL's 12 deep
// structures) on an image made from its own labels (mmTestSyntheticImage.h: one intensity per
// label, touching labels 100 apart, +-10 % bias, Gaussian blur sigma 0.6 voxel, noise at
// contrast-to-noise 6), whose edges are exactly the labels' surfaces. Asserted, with the
// defaults (issue 33's targets where they are met):
// - stays: deformed from the true mesh, every structure of >= 200 voxels keeps
//   |dV| / area <= 0.1 voxel and moves <= 0.2 voxel on average;
// - every run at rest (largest displacement <= the tolerance, 0.01 voxel) by iteration 100;
// - an invisible border (two touching labels given one intensity) moves <= 0.3 voxel;
// - 0 crossing pairs (CGAL, centroid dual, every 10 iterations) and the guard's own check;
// - recovers: eroded and dilated by 1 and 2 voxels (dilated structures kept apart where the
//   truth has them apart: a contact the truth lacks is topology no deformation opens), the
//   median structure's mean distance to the true surface falls by at least what the defaults
//   reach (measured less 5 points), and no more structures end farther than measured; issue
//   33's target (median >= 70 %, every visible structure >= 40 %, none farther) is printed as
//   met or NOT MET per case;
// - at contrast-to-noise 3, eroded and dilated by 1: no more structures farther than at 6;
// - RegionUpdate 10 (off by default) on the balls: median reduction >= 80 %, and restarts from
//   checkpoints between two level measurements give the straight run's points bit for bit;
// - RegionSlide 1 (off by default) on the balls eroded by 2: median reduction >= 77 %, and the
//   true balls stay.
// Usage: TestDeformationKnownTruth <data dir> [dataset|all] [change] [--cnr X] [--blur X]
//        [--report] [--table]
// (--report: the robustness table, asserting only the structures farther; --table: per
// structure; the environment overrides the defaults, mmtest::ConfigureFromEnvironment).
#include "mmTestDeformationCases.h"
#include "mmTestMacros.h"
#include "mmTestReaders.h"
#include "mmTestSyntheticImage.h"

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
  std::vector<int> Chosen;       // empty: every label
  std::pair<int, int> Invisible; // two touching labels given one intensity
  /// What the defaults reach (CNR 6, blur 0.6), per change -1, +1, -2, +2: the median
  /// reduction measured less 5 points, and the structures that end farther (a regression bound
  /// beside issue 33's targets, which the output states).
  double MinMedian[4];
  int MaxFarther[4];
};

int Slot(int change)
{
  return change == -1 ? 0 : (change == 1 ? 1 : (change == -2 ? 2 : 3));
}

struct Options
{
  mmtest::SyntheticImageOptions Image;
  bool Report = false, Table = false;
};

/// Hand-built labels: on a 64^3 grid (spacing 1), a ball of radius 14 (label 1) with a box
/// (label 2) pressed into its side, and a smaller ball of radius 7 (label 3) apart.
vtkSmartPointer<vtkImageData> BallLabels()
{
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(64, 64, 64);
  img->AllocateScalars(VTK_INT, 1);
  for (int k = 0; k < 64; ++k)
    for (int j = 0; j < 64; ++j)
      for (int i = 0; i < 64; ++i)
      {
        const double x = i - 26.3, y = j - 31.6, z = k - 30.8;
        int l = 0;
        if (x * x + y * y + z * z < 14 * 14)
          l = 1;
        if (x > 8 && x < 20 && std::fabs(y) < 7 && std::fabs(z) < 6)
          l = 2;
        const double u = i - 51.2, v = j - 48.7, w = k - 47.9;
        if (u * u + v * v + w * w < 7 * 7)
          l = 3;
        img->SetScalarComponentFromDouble(i, j, k, 0, l);
      }
  return img;
}

/// Mean distance moved by the simplex vertices on the interface of labels a and b.
double InterfaceMove(vtkPolyData* before, vtkPolyData* after, int a, int b)
{
  vtkDataArray* bl = before->GetPointData()->GetArray("BoundaryLabels");
  double sum = 0;
  int64_t n = 0;
  for (vtkIdType v = 0; bl && v < before->GetNumberOfPoints(); ++v)
  {
    const int l0 = static_cast<int>(bl->GetComponent(v, 0)),
              l1 = static_cast<int>(bl->GetComponent(v, 1));
    if (std::min(l0, l1) != std::min(a, b) || std::max(l0, l1) != std::max(a, b))
      continue;
    double p[3], q[3];
    before->GetPoint(v, p);
    after->GetPoint(v, q);
    sum += std::sqrt(vtkMath::Distance2BetweenPoints(p, q));
    ++n;
  }
  return n ? sum / n : -1;
}

/// One case; returns its summary row.
void RunCase(const Dataset& d, vtkImageData* labels, const std::vector<int>& chosen,
  vtkImageData* image, int change, const Options& o)
{
  const double* sp = labels->GetSpacing();
  const double voxel = std::min(sp[0], std::min(sp[1], sp[2]));
  const auto r = mmtest::DeformationCase(labels, image, chosen, change, 100, 10,
    mmtest::ConfigureFromEnvironment, false, mmtest::CrossingOracle(), true);
  std::vector<double> reductions;
  int worse = 0, weak = 0, offside = 0;
  double worstOffset = 0, worstMove = 0, worstVisible = 1;
  for (const auto& s : r.Structures)
  {
    const double offset = std::fabs(s.VolumeEnd - s.VolumeStart) / s.AreaStart / voxel;
    const double red = s.TrueBefore > 0 ? 1 - s.TrueAfter / s.TrueBefore : 0;
    const bool visible = s.Voxels >= 200 && s.Visibility >= 2.0;
    if (o.Table)
      std::printf("| %s | %d | %lld | %.1f | %+.1f %% | %.3f | %.2f | %.2f | %.2f | %.0f %% |\n",
        d.Name, s.Label, (long long)s.Voxels, s.Visibility, 100 * (s.VolumeEnd / s.VolumeStart - 1),
        offset, s.Moved / voxel, s.TrueBefore / voxel, s.TrueAfter / voxel, 100 * red);
    if (change == 0)
    {
      if (s.Voxels < 200)
        continue;
      worstOffset = std::max(worstOffset, offset);
      worstMove = std::max(worstMove, s.Moved / voxel);
      offside += offset > 0.1 || s.Moved / voxel > 0.2;
      continue;
    }
    reductions.push_back(red);
    worse += s.TrueAfter > s.TrueBefore;
    if (visible)
    {
      worstVisible = std::min(worstVisible, red);
      weak += red < 0.4;
    }
  }
  const double median = mmtest::UpperMedian(reductions);
  std::printf("| %s | %+d | CNR %.0f, blur %.1f | %lld vertices | converged at %d | %.1f s | ",
    d.Name, change, o.Image.CNR, o.Image.Blur, (long long)r.Vertices, r.Converged, r.Seconds);
  if (change == 0)
    std::printf("worst |dV|/area %.3f voxel, worst mean move %.3f voxel, %d outside |\n",
      worstOffset, worstMove, offside);
  else
    std::printf(
      "median reduction %.0f %%, worst visible %.0f %%, %d visible < 40 %%, %d farther |\n",
      100 * median, 100 * worstVisible, weak, worse);
  std::fflush(stdout);
  const bool atRest = r.Converged >= 0 && r.Converged <= 100;
  EXPECT(r.Crossings == 0, "%s %+d: %lld crossing pairs", d.Name, change, (long long)r.Crossings);
  EXPECT(r.GuardFailures == 0, "%s %+d: the guard's check failed", d.Name, change);
  if (o.Report)
  {
    // The robustness table asserts only that no more structures end farther than measured.
    EXPECT(change == 0 || worse <= d.MaxFarther[Slot(change)], "%s %+d: %d structures farther",
      d.Name, change, worse);
    return;
  }
  EXPECT(atRest, "%s %+d: not at rest by iteration 100", d.Name, change);
  if (change == 0)
  {
    EXPECT(offside == 0, "%s: %d structures beyond 0.1 voxel |dV|/area or 0.2 voxel moved", d.Name,
      offside);
    return;
  }
  const bool met = median >= 0.7 && weak == 0 && worse == 0;
  std::printf("issue 33 target (median >= 70 %%, visible >= 40 %%, none farther): %s\n",
    met ? "met" : "NOT MET");
  EXPECT(
    median >= d.MinMedian[Slot(change)], "%s %+d: median reduction %.2f", d.Name, change, median);
  EXPECT(
    worse <= d.MaxFarther[Slot(change)], "%s %+d: %d structures farther", d.Name, change, worse);
}

/// RegionUpdate 10 on the hand-built balls eroded by 1 voxel: the levels measured again bring
/// the surfaces most of the way back (median reduction >= 80 %, measured 85 %; 72 % measured
/// once), and time steps requested out of order (restarts from checkpoints between two
/// measurements) give the straight run's points bit for bit.
void RegionUpdateRestarts(vtkImageData* labels, const Options& o)
{
  const std::vector<int> chosen = mmtest::LabelsOf(labels);
  auto original = mmtest::ErodedLabels(labels, chosen, 0);
  auto image = mmtest::SyntheticImage(original, o.Image);
  const auto r = mmtest::DeformationCase(
    labels, image, chosen, -1, 100, 100,
    [](vtkMultiMaterialSimplexDeformation* f) { f->SetRegionUpdate(10); }, false);
  std::vector<double> red;
  for (const auto& s : r.Structures)
    red.push_back(1 - s.TrueAfter / s.TrueBefore);
  const double median = mmtest::UpperMedian(red);
  std::printf("| balls | -1 | RegionUpdate 10 | median reduction %.0f %% |\n", 100 * median);
  EXPECT(median >= 0.8, "RegionUpdate 10: median reduction %.2f", median);
  vtkNew<vtkMultiMaterialDualContouring> dc;
  dc->SetInputData(mmtest::ErodedLabels(labels, chosen, 1));
  vtkNew<vtkTrianglesToSimplexMesh> simplex;
  simplex->SetInputConnection(dc->GetOutputPort());
  vtkNew<vtkMultiMaterialSimplexDeformation> straight, jumping;
  for (auto* f : { straight.Get(), jumping.Get() })
  {
    f->SetInputConnection(simplex->GetOutputPort());
    f->SetInputData(1, image);
    f->SetIterations(60);
    f->SetTolerance(0);
    f->SetRegionUpdate(10);
  }
  jumping->SetCheckpointInterval(7);
  straight->UpdateTimeStep(60);
  for (int k : { 45, 25, 33, 60 })
    jumping->UpdateTimeStep(k);
  auto* a = vtkPolyData::SafeDownCast(straight->GetOutputDataObject(0));
  auto* b = vtkPolyData::SafeDownCast(jumping->GetOutputDataObject(0));
  int64_t differ = 0;
  for (vtkIdType v = 0; v < a->GetNumberOfPoints(); ++v)
  {
    double p[3], q[3];
    a->GetPoint(v, p);
    b->GetPoint(v, q);
    differ += p[0] != q[0] || p[1] != q[1] || p[2] != q[2];
  }
  std::printf("| balls | RegionUpdate 10, steps 45, 25, 33, 60 (checkpoints every 7) | %lld points "
              "differ from the straight run |\n",
    (long long)differ);
  EXPECT(differ == 0 && a->GetNumberOfPoints() > 0, "%lld points differ", (long long)differ);
}

/// RegionSlide 1 (off by default) on the hand-built balls: eroded by 2 voxels, the slid level
/// windows bring the surfaces most of the way back (median reduction >= 77 %, measured 82 %;
/// 49 % without), and from the true mesh every ball stays (|dV| / area <= 0.1 voxel, mean move
/// <= 0.2 voxel).
void RegionSlideBalls(vtkImageData* labels, const Options& o)
{
  const std::vector<int> chosen = mmtest::LabelsOf(labels);
  auto image = mmtest::SyntheticImage(mmtest::ErodedLabels(labels, chosen, 0), o.Image);
  auto slide = [](vtkMultiMaterialSimplexDeformation* f) { f->SetRegionSlide(1); };
  const auto eroded = mmtest::DeformationCase(labels, image, chosen, -2, 100, 100, slide, false);
  std::vector<double> red;
  for (const auto& s : eroded.Structures)
    red.push_back(1 - s.TrueAfter / s.TrueBefore);
  const double median = mmtest::UpperMedian(red);
  const auto stays = mmtest::DeformationCase(labels, image, chosen, 0, 100, 100, slide, false);
  double worst = 0;
  for (const auto& s : stays.Structures)
    worst = std::max(
      { worst, std::fabs(s.VolumeEnd - s.VolumeStart) / s.AreaStart / 0.1, s.Moved / 0.2 });
  std::printf("| balls | -2 | RegionSlide 1 | median reduction %.0f %%; from the truth %.2f of the "
              "stay bounds |\n",
    100 * median, worst);
  EXPECT(median >= 0.77, "RegionSlide 1: median reduction %.2f", median);
  EXPECT(worst <= 1, "RegionSlide 1: the true balls move %.2f of the bounds", worst);
}

/// The invisible border: labels a and b one intensity; their interface, deformed from the
/// truth, moves <= 0.3 voxel.
void RunInvisible(
  const Dataset& d, vtkImageData* labels, const std::vector<int>& chosen, const Options& o)
{
  Options inv = o;
  inv.Image.SameIntensity = { d.Invisible };
  auto original = mmtest::ErodedLabels(labels, chosen, 0);
  auto image = mmtest::SyntheticImage(original, inv.Image);
  vtkNew<vtkMultiMaterialDualContouring> dc;
  dc->SetInputData(original);
  vtkNew<vtkTrianglesToSimplexMesh> simplex;
  simplex->SetInputConnection(dc->GetOutputPort());
  vtkNew<vtkMultiMaterialSimplexDeformation> deform;
  deform->SetInputConnection(simplex->GetOutputPort());
  deform->SetInputData(1, image);
  deform->SetIterations(100);
  mmtest::ConfigureFromEnvironment(deform);
  deform->UpdateTimeStep(100);
  const double* sp = labels->GetSpacing();
  const double voxel = std::min(sp[0], std::min(sp[1], sp[2]));
  const double move =
    InterfaceMove(simplex->GetOutput(), vtkPolyData::SafeDownCast(deform->GetOutputDataObject(0)),
      d.Invisible.first, d.Invisible.second) /
    voxel;
  std::printf("| %s | invisible border %d / %d | mean move %.3f voxel |\n", d.Name,
    d.Invisible.first, d.Invisible.second, move);
  EXPECT(move >= 0 && move <= 0.3, "%s: the invisible border moved %.3f voxel", d.Name, move);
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
  const std::string only = argc > 2 && argv[2][0] != '-' ? argv[2] : "all";
  const bool oneChange = argc > 3 && std::strchr("+-0123456789", argv[3][0]) &&
    std::strlen(argv[3]) <= 2 && std::strcmp(argv[3], "--") != 0;
  Options o;
  for (int i = 1; i < argc; ++i)
  {
    o.Report = o.Report || std::strcmp(argv[i], "--report") == 0;
    o.Table = o.Table || std::strcmp(argv[i], "--table") == 0;
    if (i + 1 < argc && std::strcmp(argv[i], "--cnr") == 0)
      o.Image.CNR = std::atof(argv[i + 1]);
    if (i + 1 < argc && std::strcmp(argv[i], "--blur") == 0)
      o.Image.Blur = std::atof(argv[i + 1]);
  }
  const Dataset sets[] = {
    { "balls", nullptr, {}, { 1, 2 }, { 0.68, 0.69, 0.44, 0.48 }, { 0, 0, 0, 0 } },
    { "cit168", "brain_cit168_subcortical/CIT168_maxprob_thr25_on_T1w_grid.mha", {}, { 2, 10 },
      { 0.58, 0.43, 0.47, 0.12 }, { 0, 5, 0, 6 } },
    { "totalseg", "ct_abdomen_totalsegmentator/example_seg_fast_force_split.nii.gz",
      { 1, 2, 3, 5, 21, 75, 76 }, { 2, 5 }, { 0.58, 0.60, 0.44, 0.43 }, { 0, 0, 0, 0 } },
    { "aal", "brain_colin27_aal/aal.nii.gz", { 37, 38, 41, 42, 71, 72, 73, 74, 75, 76, 77, 78 },
      { 73, 75 }, { 0.66, 0.58, 0.47, 0.27 }, { 0, 0, 0, 1 } },
  };
  if (o.Table)
    std::printf(
      "| atlas | label | voxels | visibility | volume change | abs(dV)/area (voxel) | moved "
      "(voxel) | to truth before | after | reduction |\n|---|---|---|---|---|---|---|---|"
      "---|---|\n");
  for (const auto& d : sets)
  {
    if (only != "all" && only != d.Name)
      continue;
    const std::string lp = d.Labels ? dir + "/" + d.Labels : "";
    if (d.Labels && !vtksys::SystemTools::FileExists(lp))
    {
      std::printf("%s: skipped (no data)\n", d.Name);
      continue;
    }
    auto labels = d.Labels ? mmtest::ReadImage(lp) : BallLabels();
    const std::vector<int> chosen = d.Chosen.empty() ? mmtest::LabelsOf(labels) : d.Chosen;
    auto image = mmtest::SyntheticImage(mmtest::ErodedLabels(labels, chosen, 0), o.Image);
    for (int c : { 0, -1, 1, -2, 2 })
      if (!oneChange || c == std::atoi(argv[3]))
        RunCase(d, labels, chosen, image, c, o);
    if (!oneChange && !o.Report)
      RunInvisible(d, labels, chosen, o);
    if (!d.Labels && !oneChange && !o.Report)
    {
      RegionUpdateRestarts(labels, o);
      RegionSlideBalls(labels, o);
    }
    if (!oneChange && !o.Report)
    {
      // Robust to noise: at contrast-to-noise 3, eroded and dilated by 1, no more structures
      // end farther than at 6.
      Options noisy = o;
      noisy.Report = true;
      noisy.Image.CNR = 3;
      auto image3 = mmtest::SyntheticImage(mmtest::ErodedLabels(labels, chosen, 0), noisy.Image);
      for (int c : { -1, 1 })
        RunCase(d, labels, chosen, image3, c, noisy);
    }
  }
  std::printf("\n%d failures\n", mmtest::Failures());
  return mmtest::Failures() ? EXIT_FAILURE : EXIT_SUCCESS;
}
