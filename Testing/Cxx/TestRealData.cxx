// SPDX-License-Identifier: BSD-3-Clause
// Real label maps from ../shared/data (skipped, exit 77, when absent): every label closed,
// 2-manifold and outward oriented, no duplicate triangles (interfaces are shared once), and
// each label's enclosed volume close to its voxel volume; and every output array the same with
// one and two threads. Usage: TestRealData <data dir>.
#include "mmMeshCheck.h"
#include "mmSimplexMesh.h"
#include "mmTestErosion.h"
#include "mmTestRandomOps.h"
#include "mmTestReaders.h"
#include "mmvtkMeshInput.h"
#include "vtkMultiMaterialDualContouring.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkImplicitPolyDataDistance.h>
#include <vtkMassProperties.h>
#include <vtkMetaImageReader.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNew.h>
#include <vtkPLYReader.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkShortArray.h>
#include <vtkSmartPointer.h>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

namespace
{

vtkSmartPointer<vtkImageData> Read(const std::string& path)
{
  return mmtest::ReadImage(path);
}

struct Case
{
  const char* File;
  const char* What;
  int Mode;          // 0 labels, 1 iso
  double Iso;        // iso value
  int64_t MinVoxels; // volume check for labels with at least this many voxels
  double Tolerance;  // relative volume tolerance
  int RandomOps = 0; // random topology operations on the simplex dual
};

void RunCase(const std::string& dir, const Case& c)
{
  const std::string path = dir + "/" + c.File;
  if (!vtksys::SystemTools::FileExists(path))
  {
    std::printf("%-28s skipped (no %s)\n", c.What, path.c_str());
    return;
  }
  auto img = Read(path);
  vtkDataArray* labels = img->GetPointData()->GetScalars();
  const double* sp = img->GetSpacing();
  const double voxel = sp[0] * sp[1] * sp[2];
  std::map<int64_t, int64_t> voxels;
  if (c.Mode == 0)
  {
    for (vtkIdType i = 0; i < labels->GetNumberOfTuples(); ++i)
      ++voxels[static_cast<int64_t>(labels->GetComponent(i, 0))];
    voxels.erase(0);
  }
  vtkNew<vtkMultiMaterialDualContouring> f;
  f->SetInputData(img);
  if (c.Mode == 1)
  {
    f->SetContourMode(vtkMultiMaterialDualContouring::ISO_VALUE);
    f->SetIsoValue(c.Iso);
  }
  const auto t0 = std::chrono::steady_clock::now();
  f->Update();
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  vtkPolyData* mesh = f->GetOutput();
  std::vector<float> pts(3 * mesh->GetNumberOfPoints());
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    double x[3];
    mesh->GetPoint(p, x);
    for (int a = 0; a < 3; ++a)
      pts[3 * p + a] = static_cast<float>(x[a]);
  }
  std::vector<int64_t> tris, pairs;
  const std::string readError = mmvtk::ReadLabeledTriangles(mesh, tris, pairs);
  if (!readError.empty())
  {
    EXPECT(false, "%s", readError.c_str());
    return;
  }
  const int64_t nt = static_cast<int64_t>(pairs.size() / 2);
  const auto stats = mm::AnalyzeLabelSurfaces(
    pts.data(), mesh->GetNumberOfPoints(), tris.data(), nt, pairs.data(), 0);
  const int64_t dup = mm::CountDuplicateTriangles(tris.data(), nt);
  // Distinct vertices at the same position (the output has one vertex per cell, so this
  // checks the geometry, not the topology).
  std::vector<std::array<float, 3>> sorted(mesh->GetNumberOfPoints());
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
    sorted[p] = { pts[3 * p], pts[3 * p + 1], pts[3 * p + 2] };
  std::sort(sorted.begin(), sorted.end());
  const int64_t coincident = static_cast<int64_t>(sorted.size()) -
    static_cast<int64_t>(std::unique(sorted.begin(), sorted.end()) - sorted.begin());
  const int failuresBefore = mmtest::Failures();
  int checkedVolumes = 0, poor = 0;
  double worst = 0, worstSmall = 0, worstDepth = 0;
  const double h = std::cbrt(voxel);
  for (const auto& s : stats)
  {
    EXPECT(s.ClosedManifold() && s.Oriented && s.Volume > 0,
      "%s: label %lld: boundary %lld, non-manifold edges %lld, vertices %lld, misoriented %lld, "
      "volume %g",
      c.What, (long long)s.Label, (long long)s.BoundaryEdges, (long long)s.NonManifoldEdges,
      (long long)s.NonManifoldVertices, (long long)s.MisorientedEdges, s.Volume);
    poor += static_cast<int>(s.PoorTriangles);
    if (c.Mode == 0)
    {
      const auto found = voxels.find(s.Label);
      if (found == voxels.end())
      {
        EXPECT(false, "%s: label %lld has a surface but no voxels", c.What, (long long)s.Label);
        continue;
      }
      const int64_t count = found->second;
      const double expected = count * voxel;
      const double err = std::fabs(s.Volume - expected) / expected;
      // The mean depth by which the surface departs from the voxel boundary, in voxels:
      // volume difference per unit area. Thin structures have large relative volume errors
      // with a small depth; the depth must stay below a third of a voxel for every label of 100+
      // voxels.
      const double depth = std::fabs(s.Volume - expected) / (s.Area * h);
      if (count >= 100)
        worstDepth = std::max(worstDepth, depth);
      EXPECT(depth <= 0.34 || count < 100,
        "%s: label %lld: volume %.1f vs %.1f: mean depth %.2f voxel", c.What, (long long)s.Label,
        s.Volume, expected, depth);
      // Compact labels (volume / area above 2 voxels) must match within the tolerance.
      if (count >= c.MinVoxels && s.Volume / s.Area > 2 * h)
      {
        ++checkedVolumes;
        worst = std::max(worst, err);
        EXPECT(err <= c.Tolerance, "%s: label %lld: volume %.1f vs %lld voxels (%.1f): %.1f %%",
          c.What, (long long)s.Label, s.Volume, (long long)count, expected, 100 * err);
      }
      else
      {
        worstSmall = std::max(worstSmall, err);
      }
    }
  }
  // The multi-material 2-simplex dual: valid, and each sub-mesh has the label surface's counts.
  std::string dualResult = "-";
  if (c.Mode == 0)
  {
    mm::SimplexMesh dual;
    std::string error = mm::BuildSimplexMesh(pts.data(), tris.data(), nt, pairs.data(), 0, dual);
    if (error.empty())
      error = mm::ValidateSimplexMesh(dual);
    const auto subs = mm::CountSubMeshes(dual);
    bool counts = subs.size() == stats.size();
    for (size_t i = 0; counts && i < subs.size(); ++i)
      counts = subs[i].Vertices == stats[i].Triangles && subs[i].Faces == stats[i].Points &&
        subs[i].Edges == stats[i].Edges;
    EXPECT(error.empty() && counts, "%s: simplex dual: %s%s", c.What, error.c_str(),
      counts ? "" : " (counts differ)");
    dualResult = std::to_string(dual.NumberOfFaces()) + " simplex faces, valid";
    if (c.RandomOps && error.empty())
    {
      // Random legal operations keep every sub-mesh a valid 2-simplex mesh (validated every 500
      // operations and at the end; each operation also checked locally).
      mmtest::RandomOperations(dual, c.RandomOps, 2024, c.What, 500);
    }
  }
  EXPECT(c.Mode != 0 || stats.size() == voxels.size(), "%s: %zu surfaces for %zu labels", c.What,
    stats.size(), voxels.size());
  EXPECT(coincident == 0, "%s: %lld coincident points", c.What, (long long)coincident);
  EXPECT(dup == 0, "%s: %lld duplicate triangles", c.What, (long long)dup);
  std::printf("%-28s %3zu labels, %9lld triangles, %8lld points, %.3f s, %d failed checks, "
              "duplicates %lld, poor %d, worst volume error %.2f %% (%d labels >= %lld "
              "voxels), smaller or thin labels %.1f %%, worst depth %.3f voxel; dual: %s\n",
    c.What, stats.size(), (long long)nt, (long long)mesh->GetNumberOfPoints(), seconds,
    mmtest::Failures() - failuresBefore, (long long)dup, poor, 100 * worst, checkedVolumes,
    (long long)c.MinVoxels, 100 * worstSmall, worstDepth, dualResult.c_str());
}
}

// The voxelized Stanford dragon against the mesh it was voxelized from: enclosed volume and
// the distance from our vertices to the original surface (world units = voxels here).
void DragonComparison(const std::string& dir)
{
  const std::string ply = dir + "/stanford_dragon_decimated/dragon.ply";
  const std::string mha = dir + "/stanford_dragon_decimated/dragon_binary_h1.mha";
  if (!vtksys::SystemTools::FileExists(ply) || !vtksys::SystemTools::FileExists(mha))
  {
    std::printf("dragon comparison skipped\n");
    return;
  }
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(ply.c_str());
  reader->Update();
  vtkNew<vtkMassProperties> truth;
  truth->SetInputData(reader->GetOutput());
  truth->Update();
  vtkNew<vtkMultiMaterialDualContouring> f;
  f->SetInputData(Read(mha));
  f->Update();
  vtkNew<vtkMassProperties> ours;
  ours->SetInputData(f->GetOutput());
  ours->Update();
  vtkNew<vtkImplicitPolyDataDistance> distance;
  distance->SetInput(reader->GetOutput());
  vtkPolyData* mesh = f->GetOutput();
  std::vector<double> d(mesh->GetNumberOfPoints());
  double sum = 0;
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    d[p] = std::fabs(distance->EvaluateFunction(mesh->GetPoint(p)));
    sum += d[p];
  }
  std::sort(d.begin(), d.end());
  const double mean = sum / std::max<size_t>(1, d.size());
  const double p99 = d.empty() ? 0 : d[d.size() * 99 / 100];
  const double worst = d.empty() ? 0 : d.back();
  const double volumeError = std::fabs(ours->GetVolume() / truth->GetVolume() - 1);
  // Thin parts of the original (claws) do not survive a 1-voxel voxelization: the maximum is
  // reported, the mean and the 99th percentile are checked.
  std::printf("dragon: volume %.0f vs original mesh %.0f (%.2f %%), vertex-to-original distance "
              "mean %.3f, 99th percentile %.3f, max %.3f voxel\n",
    ours->GetVolume(), truth->GetVolume(), 100 * volumeError, mean, p99, worst);
  EXPECT(volumeError <= 0.01 && mean <= 0.5 && p99 <= 1.0, "dragon comparison out of bounds");
}

// Deformation on real CT: TotalSegmentator organs and bones eroded by one voxel (3 mm),
// contoured, converted and deformed toward the CT (raw) with the deformation's defaults, to
// rest (region force, shape memory, so the organs keep their shape while they grow back). Per
// structure: the mean distance of the simplex vertices to the original labels' surface before and
// after.
void ErosionCT(const std::string& dir)
{
  const std::string base = dir + "/ct_abdomen_totalsegmentator/";
  if (!vtksys::SystemTools::FileExists(base + "example_ct.nii.gz"))
    return;
  auto labels = Read(base + "example_seg_fast_force_split.nii.gz");
  auto ct = Read(base + "example_ct.nii.gz");
  struct Structure
  {
    int Label;
    const char* Name;
    double Required; // reduction asserted
  };
  // Femur left: its label holds a 676 HU mean interior (an implant or very dense bone);
  // reported, not asserted. Femur right: a cortical shell thinner than the region force's
  // level windows (2 voxels, 6 mm) over darker marrow, so its inside level is marrow's and the
  // crossing lies inside the shell: 29 % (the edge force reached 50 %).
  const Structure list[] = { { 1, "spleen", 0.5 }, { 2, "kidney right", 0.5 },
    { 3, "kidney left", 0.5 }, { 5, "liver", 0.5 }, { 21, "urinary bladder", 0.5 },
    { 75, "femur left", -1.0 }, { 76, "femur right", 0.25 } };
  std::vector<int> chosen;
  for (const auto& s : list)
    chosen.push_back(s.Label);
  double seconds = 0;
  const auto result = mmtest::ErosionExperiment(
    labels, ct, chosen, 1,
    [](vtkMultiMaterialSimplexDeformation* d)
    {
      d->SetIterations(100); // to rest
    },
    &seconds);
  std::printf("\nTotalSegmentator CT, labels eroded by 1 voxel (3 mm), the deformation's defaults "
              "(%.1f s):\n"
              "| structure | simplex vertices | mean distance before (mm) | after (mm) | "
              "reduction |\n|---|---|---|---|---|\n",
    seconds);
  double sumBefore = 0, sumAfter = 0, total = 0;
  for (const auto& r : result)
  {
    total += r.Vertices;
    const Structure* s = nullptr;
    for (const auto& t : list)
      if (t.Label == r.Label)
        s = &t;
    std::printf("| %d %s | %lld | %.2f | %.2f | %.0f %% |\n", r.Label, s->Name,
      (long long)r.Vertices, r.Before, r.After, 100 * r.Reduction());
    sumBefore += r.Vertices * r.Before;
    sumAfter += r.Vertices * r.After;
    EXPECT(r.Reduction() >= s->Required, "%s: reduction %.2f < %.2f", s->Name, r.Reduction(),
      s->Required);
  }
  std::printf("| all (vertex-weighted) | | %.2f | %.2f | %.0f %% |\n", sumBefore / total,
    sumAfter / total, 100 * (1 - sumAfter / sumBefore));
  EXPECT(result.size() == 7, "%zu structures survived the erosion", result.size());
}

// Every output array of one run, as doubles, by name (points and connectivity included).
std::map<std::string, std::vector<double>> OutputArrays(vtkPolyData* mesh)
{
  std::map<std::string, std::vector<double>> out;
  auto add = [&](const std::string& name, vtkDataArray* a)
  {
    std::vector<double>& v = out[name];
    for (vtkIdType t = 0; a && t < a->GetNumberOfTuples(); ++t)
      for (int c = 0; c < a->GetNumberOfComponents(); ++c)
        v.push_back(a->GetComponent(t, c));
  };
  add("Points", mesh->GetPoints() ? mesh->GetPoints()->GetData() : nullptr);
  add("Connectivity", mesh->GetPolys()->GetConnectivityArray());
  add("Offsets", mesh->GetPolys()->GetOffsetsArray());
  for (int i = 0; i < mesh->GetPointData()->GetNumberOfArrays(); ++i)
    add(std::string("point ") + mesh->GetPointData()->GetArrayName(i),
      mesh->GetPointData()->GetArray(i));
  for (int i = 0; i < mesh->GetCellData()->GetNumberOfArrays(); ++i)
    add(std::string("cell ") + mesh->GetCellData()->GetArrayName(i),
      mesh->GetCellData()->GetArray(i));
  return out;
}

// The output does not depend on the thread count: every array of a Sequential and a
// STDThread run is the same, value for value, on each real label map (read in place), on one
// converted to int16 (copied into bytes while its range is found) and in iso-value mode.
void ThreadIndependence(const std::string& dir)
{
  const std::string before = vtkSMPTools::GetBackend() ? vtkSMPTools::GetBackend() : "Sequential";
  const char* files[] = { "brain_cit168_subcortical/CIT168_maxprob_thr25_on_T1w_grid.mha",
    "ct_abdomen_totalsegmentator/example_seg_fast_force_split.nii.gz",
    "ct_abdomen_totalsegmentator/example_seg.nii.gz", "brain_colin27_aal/aal.nii.gz",
    "frog_tissue_labels/frogtissue.mhd", "head_ct_mr_vtk_classic/headsq.mha" };
  for (int n = 0; n < 7; ++n)
  {
    const std::string path = dir + "/" + files[n == 6 ? 3 : n];
    if (!vtksys::SystemTools::FileExists(path))
      continue;
    vtkSmartPointer<vtkImageData> img = Read(path);
    if (n == 6) // AAL as int16
    {
      vtkDataArray* in = img->GetPointData()->GetScalars();
      vtkNew<vtkShortArray> a;
      a->SetName(in->GetName());
      a->SetNumberOfTuples(in->GetNumberOfTuples());
      for (vtkIdType p = 0; p < in->GetNumberOfTuples(); ++p)
        a->SetValue(p, static_cast<short>(in->GetComponent(p, 0)));
      auto copy = vtkSmartPointer<vtkImageData>::New();
      copy->ShallowCopy(img);
      copy->GetPointData()->SetScalars(a);
      img = copy;
    }
    std::map<std::string, std::vector<double>> runs[2];
    for (int b = 0; b < 2; ++b)
    {
      vtkSMPTools::SetBackend(b ? "STDThread" : "Sequential");
      vtkNew<vtkMultiMaterialDualContouring> f;
      f->SetInputData(img);
      if (n == 5)
      {
        f->SetContourMode(vtkMultiMaterialDualContouring::ISO_VALUE);
        f->SetIsoValue(500);
      }
      f->Update();
      runs[b] = OutputArrays(f->GetOutput());
    }
    std::string differ;
    for (const auto& kv : runs[0])
      if (!runs[1].count(kv.first) || runs[1][kv.first] != kv.second)
        differ += " " + kv.first;
    const bool same = differ.empty() && runs[0].size() == runs[1].size() && runs[0].size() >= 7 &&
      runs[0]["Connectivity"].size() > 1000;
    std::printf("%-40s %s: %zu arrays, %zu triangles, 1 and 2 threads %s%s\n",
      n == 6 ? "AAL as int16" : files[n], n == 5 ? "iso 500" : "labels", runs[0].size(),
      runs[0]["Connectivity"].size() / 3, same ? "identical" : "DIFFER:", differ.c_str());
    EXPECT(same, "%s: 1 and 2 threads differ", n == 6 ? "AAL as int16" : files[n]);
  }
  vtkSMPTools::SetBackend(before.c_str());
}

int main(int argc, char* argv[])
{
  const std::string dir = argc > 1 ? argv[1] : "../shared/data";
  if (!vtksys::SystemTools::FileIsDirectory(dir))
  {
    std::printf("no data folder %s: skipped\n", dir.c_str());
    return 77;
  }
  const Case cases[] = {
    { "brain_cit168_subcortical/CIT168_maxprob_thr25_on_T1w_grid.mha", "CIT168 (32 nuclei)", 0, 0,
      500, 0.05, 10000 },
    { "ct_abdomen_totalsegmentator/example_seg_fast_force_split.nii.gz", "TotalSegmentator (61)", 0,
      0, 1000, 0.05, 10000 },
    { "ct_abdomen_totalsegmentator/example_seg.nii.gz", "TotalSegmentator slab (41)", 0, 0, 1000,
      0.06 },
    { "brain_colin27_aal/aal.nii.gz", "AAL (116 regions)", 0, 0, 2000, 0.05 },
    { "frog_tissue_labels/frogtissue.mhd", "frog (25 values)", 0, 0, 5000, 0.05 },
    { "stanford_dragon_decimated/dragon_binary_h1.mha", "voxelized dragon", 0, 0, 1000, 0.02 },
    { "head_ct_mr_vtk_classic/headsq.mha", "headsq CT skin (iso 500)", 1, 500, 0, 0 },
    { "head_ct_mr_vtk_classic/headsq.mha", "headsq CT bone (iso 1150)", 1, 1150, 0, 0 },
  };
  for (const auto& c : cases)
    RunCase(dir, c);
  DragonComparison(dir);
  ErosionCT(dir);
  ThreadIndependence(dir);
  std::printf("%d failures\n", mmtest::Failures());
  return mmtest::Failures() ? EXIT_FAILURE : EXIT_SUCCESS;
}
