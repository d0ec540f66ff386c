// SPDX-License-Identifier: BSD-3-Clause
// Multi-Material Simplex Deformation through VTK's pipeline: a simplex sphere of radius 14
// inside a bright ball of radius 20 on an anisotropic, shifted, rotated grid (raw image: the
// filter makes the edge map) converges to the ball (every vertex within half a voxel); time
// steps requested in random order equal straight runs, bit for bit, and restart from the
// nearest checkpoint; the convergence table has one row per iteration; a two-material mesh
// stays a valid multi-material simplex mesh; bad inputs are refused with clear errors; the
// bundled CIT168 atlas, smoothed and deformed on its T1w with the defaults for 100 iterations,
// stays smooth (median crease fraction every 10 iterations; at iteration 100 at most the smoothed
// input's + 1 point).
#include "mmMeshCheck.h"
#include "mmTestErosion.h"
#include "mmTestMacros.h"
#include "mmTestShapes.h"
#include "mmTestVTK.h"

#include "vtkMaterialMeshCheck.h"
#include "mmvtkMeshInput.h"
#include "vtkMultiMaterialDualContouring.h"
#include "vtkMultiMaterialSimplexDeformation.h"
#include "vtkMultiMaterialSurfaceSmoothing.h"
#include "mmvtkSimplexMeshIO.h"
#include "vtkSimplexMeshToTriangles.h"
#include "vtkTrianglesToSimplexMesh.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkIntArray.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkTable.h>
#include <vtkXMLImageDataReader.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

namespace
{
using Errors = mmtest::ErrorText;

const double Centre[3] = { 4, -3, 12 };

vtkSmartPointer<vtkImageData> Ball()
{
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(60, 66, 44);
  img->SetSpacing(1.0, 0.9, 1.4);
  const double a = 0.4;
  img->SetDirectionMatrix(std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1);
  // Origin so that the grid centre is at Centre.
  const double half[3] = { 29.5, 0.5 * 65 * 0.9, 0.5 * 43 * 1.4 };
  const double o[3] = { Centre[0] - (std::cos(a) * half[0] - std::sin(a) * half[1]),
    Centre[1] - (std::sin(a) * half[0] + std::cos(a) * half[1]), Centre[2] - half[2] };
  img->SetOrigin(o);
  vtkNew<vtkFloatArray> v;
  v->SetName("intensity");
  v->SetNumberOfValues(img->GetNumberOfPoints());
  for (vtkIdType p = 0; p < img->GetNumberOfPoints(); ++p)
  {
    double x[3];
    img->GetPoint(p, x);
    const double r = std::sqrt(vtkMath::Distance2BetweenPoints(x, Centre));
    v->SetValue(p, static_cast<float>(100.0 / (1.0 + std::exp((r - 20.0) / 0.6))));
  }
  img->GetPointData()->SetScalars(v);
  return img;
}

vtkSmartPointer<vtkPolyData> Sphere(double radius)
{
  auto pd = mmtest::ToPolyData(mmtest::Icosphere(3, radius, Centre));
  vtkNew<vtkTrianglesToSimplexMesh> ts;
  ts->SetInputData(pd);
  ts->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(ts->GetOutput());
  return out;
}

std::vector<double> PointsOf(vtkPolyData* pd)
{
  std::vector<double> p(3 * pd->GetNumberOfPoints());
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
    pd->GetPoint(i, &p[3 * i]);
  return p;
}
}

// The bundled CIT168 atlas eroded by 2 voxels (2 mm), deformed toward its T1w template
// (search distance and region depth 3 voxels): per nucleus, the mean distance of the vertices
// to the original atlas surface. The atlas is a probabilistic one (max-probability at 25 %),
// not drawn on this image, so not every boundary has an edge; asserted: no nucleus that
// survives the erosion ends farther from its surface, all of them together get closer by 40 %.
void ErosionT1w(const std::string& data)
{
  vtkNew<vtkXMLImageDataReader> lr, ir;
  lr->SetFileName((data + "/cit168_labels.vti").c_str());
  lr->Update();
  ir->SetFileName((data + "/cit168_t1w.vti").c_str());
  ir->Update();
  std::vector<int> chosen;
  for (int L = 1; L <= 32; ++L)
    chosen.push_back(L);
  double seconds = 0;
  const auto result = mmtest::ErosionExperiment(
    lr->GetOutput(), ir->GetOutput(), chosen, 2,
    [](vtkMultiMaterialSimplexDeformation* d)
    {
      d->SetIterations(100); // to convergence (the step bound makes each step short)
      // Set for an error of up to 2 voxels: levels measured 1.5..3 voxels either side.
      d->SetSearchDistance(3.0);
      d->SetRegionDepth(3.0);
    },
    &seconds);
  std::printf("\nCIT168 on its T1w template, nuclei eroded by 2 voxels (2 mm), to convergence "
              "(%.1f s):\n| label | simplex vertices | mean distance before (mm) | after (mm) | "
              "reduction |\n|---|---|---|---|---|\n",
    seconds);
  double sumBefore = 0, sumAfter = 0, total = 0;
  for (const auto& r : result)
  {
    std::printf("| %d | %lld | %.2f | %.2f | %.0f %% |\n", r.Label, (long long)r.Vertices, r.Before,
      r.After, 100 * r.Reduction());
    // The region force (its default) recovers 45 % overall; the weakest nuclei, with little
    // contrast to their neighbours, 4-14 %; none may end farther than it started.
    EXPECT(r.Reduction() > 0, "label %d: reduction %.2f", r.Label, r.Reduction());
    sumBefore += r.Vertices * r.Before;
    sumAfter += r.Vertices * r.After;
    total += r.Vertices;
  }
  const double all = 1 - sumAfter / sumBefore;
  std::printf("| all (vertex-weighted) | %.0f | %.2f | %.2f | %.0f %% |\n", total,
    sumBefore / total, sumAfter / total, 100 * all);
  EXPECT(
    result.size() >= 20 && all >= 0.4, "%zu nuclei, overall reduction %.2f", result.size(), all);
}

// The median crease fraction (mm::LabelSurfaceStats) over the labels with >= 200 voxels.
double MedianCreases(vtkPolyData* mesh, const std::map<int64_t, int64_t>& voxels)
{
  std::vector<double> P;
  std::vector<int64_t> T, pairs;
  mmvtk::ReadPoints(mesh, P);
  mmvtk::ReadLabeledTriangles(mesh, T, pairs);
  std::vector<double> f;
  for (const auto& s : mm::AnalyzeLabelSurfaces(P.data(), static_cast<int64_t>(P.size() / 3),
         T.data(), static_cast<int64_t>(T.size() / 3), pairs.data(), 0))
  {
    const auto it = voxels.find(s.Label);
    if (it != voxels.end() && it->second >= 200)
      f.push_back(s.CreaseFraction);
  }
  std::sort(f.begin(), f.end());
  return f.empty() ? 0 : 0.5 * (f[(f.size() - 1) / 2] + f[f.size() / 2]);
}

// The bundled CIT168 atlas contoured, smoothed (defaults), made a simplex mesh and deformed on
// its T1w template with the defaults: the crease fraction of the triangles back from the simplex
// mesh every 10 iterations, and at iteration 100 within 1 point of the smoothed input's.
void DeformationKeepsSmoothing(const std::string& data)
{
  vtkNew<vtkXMLImageDataReader> lr, ir;
  lr->SetFileName((data + "/cit168_labels.vti").c_str());
  ir->SetFileName((data + "/cit168_t1w.vti").c_str());
  lr->Update();
  std::map<int64_t, int64_t> voxels;
  vtkDataArray* scalars = lr->GetOutput()->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
    ++voxels[static_cast<int64_t>(scalars->GetTuple1(i))];
  vtkNew<vtkMultiMaterialDualContouring> contour;
  contour->SetInputConnection(lr->GetOutputPort());
  vtkNew<vtkMultiMaterialSurfaceSmoothing> smooth;
  smooth->SetInputConnection(contour->GetOutputPort());
  vtkNew<vtkTrianglesToSimplexMesh> simplex;
  simplex->SetInputConnection(smooth->GetOutputPort());
  vtkNew<vtkMultiMaterialSimplexDeformation> def;
  def->SetInputConnection(0, simplex->GetOutputPort());
  def->SetInputConnection(1, ir->GetOutputPort());
  vtkNew<vtkSimplexMeshToTriangles> back;
  back->SetInputConnection(def->GetOutputPort());
  smooth->Update();
  const double input = MedianCreases(smooth->GetOutput(), voxels);
  std::printf("\nCIT168 smoothed (median crease fraction %.2f %%), deformed on its T1w with the "
              "defaults:\n| iteration | median crease fraction |\n|---|---|\n",
    100 * input);
  double last = 0;
  for (int k = 0; k <= 100; k += 10)
  {
    back->UpdateTimeStep(k);
    last = MedianCreases(back->GetOutput(), voxels);
    std::printf("| %d | %.2f %% |\n", k, 100 * last);
  }
  // Measured + 0.82 points (2.01 -> 2.83 %, 4.51 % at iteration 40).
  EXPECT(
    last <= input + 0.01, "the deformation roughens the smoothed atlas: %.4f -> %.4f", input, last);
}

int main(int argc, char* argv[])
{
  if (argc > 1)
  {
    ErosionT1w(argv[1]);
    DeformationKeepsSmoothing(argv[1]);
  }
  auto image = Ball();
  auto mesh = Sphere(14);
  {
    vtkNew<vtkMultiMaterialSimplexDeformation> def;
    def->SetInputData(0, mesh);
    def->SetInputData(1, image);
    def->SetIterations(60);
    // The start is 6 voxels from the boundary, beyond the region force's level windows (it
    // sees no contrast there): the edge force, whose edge map reaches that far.
    def->SetImageForce(0);
    def->UpdateTimeStep(60);
    vtkPolyData* out = def->GetOutput();
    double lo = 1e300, hi = 0, mean = 0;
    for (vtkIdType v = 0; v < out->GetNumberOfPoints(); ++v)
    {
      double x[3];
      out->GetPoint(v, x);
      const double r = std::sqrt(vtkMath::Distance2BetweenPoints(x, Centre));
      lo = std::min(lo, r);
      hi = std::max(hi, r);
      mean += std::fabs(r - 20) / out->GetNumberOfPoints();
    }
    std::printf("filter: sphere 14 -> ball 20 in 60 iterations: radius %.3f..%.3f, mean |r - 20| "
                "%.4f mm\n",
      lo, hi, mean);
    EXPECT(std::fabs(lo - 20) < 0.45 && std::fabs(hi - 20) < 0.45,
      "not within half a voxel: %.3f..%.3f", lo, hi);
    // The default Tolerance (largest displacement below 0.01 voxel) stops the run: the table
    // ends there and later time steps repeat the converged mesh.
    const int conv = def->GetConvergedIteration();
    std::printf("filter: converged at iteration %d\n", conv);
    EXPECT(conv > 0 && conv < 60, "no convergence within 60 iterations (%d)", conv);
    vtkTable* perLabel = vtkTable::SafeDownCast(def->GetOutputDataObject(1));
    vtkTable* t = vtkTable::SafeDownCast(def->GetOutputDataObject(2));
    EXPECT(perLabel && perLabel->GetNumberOfRows() == conv && perLabel->GetColumnByName("Time") &&
        perLabel->GetColumnByName("Label 1") && t && t->GetNumberOfRows() == conv &&
        t->GetColumnByName("Time") && t->GetColumnByName("MeanDisplacement"),
      "convergence tables");
    auto* maxd = t ? vtkDoubleArray::SafeDownCast(t->GetColumnByName("MaxDisplacement")) : nullptr;
    const double voxel =
      std::min(image->GetSpacing()[0], std::min(image->GetSpacing()[1], image->GetSpacing()[2]));
    EXPECT(maxd && maxd->GetValue(conv - 1) < 0.01 * voxel &&
        (conv < 2 || maxd->GetValue(conv - 2) >= 0.01 * voxel),
      "the run stops at the first iteration below 0.01 voxel");
    EXPECT(
      def->GetIterationsComputed() == conv, "%d iterations computed", def->GetIterationsComputed());
    // Random-order time steps equal straight runs; going back restarts from a checkpoint.
    const int order[] = { 17, 33, 5, 60, 41, 0 };
    for (int k : order)
    {
      const int before = def->GetIterationsComputed();
      def->UpdateTimeStep(k);
      const auto got = PointsOf(def->GetOutput());
      vtkNew<vtkMultiMaterialSimplexDeformation> straight;
      straight->SetInputData(0, mesh);
      straight->SetInputData(1, image);
      straight->SetIterations(60);
      straight->SetImageForce(0);
      straight->UpdateTimeStep(k);
      EXPECT(got == PointsOf(straight->GetOutput()), "time step %d differs from a straight run", k);
      const int ran = def->GetIterationsComputed() - before;
      EXPECT(ran <= 10, "time step %d took %d iterations (checkpoints every 10)", k, ran);
      EXPECT(
        vtkTable::SafeDownCast(def->GetOutputDataObject(1))->GetNumberOfRows() == std::min(k, conv),
        "table rows at step %d", k);
    }
    // The table's port asked for alone (a chart, ParaView's Fetch): its own time step counts.
    vtkNew<vtkMultiMaterialSimplexDeformation> alone;
    alone->SetInputData(0, mesh);
    alone->SetInputData(1, image);
    alone->SetIterations(60);
    alone->SetImageForce(0);
    alone->UpdateInformation();
    alone->GetOutputInformation(1)->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), 20.0);
    alone->Update(1);
    auto* rows = vtkTable::SafeDownCast(alone->GetOutputDataObject(1));
    EXPECT(rows && rows->GetNumberOfRows() == std::min(20, conv),
      "table alone at step 20: %lld rows", rows ? (long long)rows->GetNumberOfRows() : -1LL);
  }
  // Two materials (adjacent boxes of intensity 100 and 200): still a valid multi-material
  // simplex mesh after 30 iterations toward their own intensity image.
  {
    vtkNew<vtkImageData> labels;
    labels->SetDimensions(16, 12, 12);
    labels->SetSpacing(1.0, 0.9, 1.4);
    labels->SetOrigin(-5, 2, 1);
    vtkNew<vtkIntArray> l;
    l->SetName("labels");
    l->SetNumberOfValues(labels->GetNumberOfPoints());
    vtkNew<vtkFloatArray> intensity;
    intensity->SetName("intensity");
    intensity->SetNumberOfValues(labels->GetNumberOfPoints());
    for (int k = 0; k < 12; ++k)
      for (int j = 0; j < 12; ++j)
        for (int i = 0; i < 16; ++i)
        {
          const bool in = i > 2 && i < 13 && j > 2 && j < 9 && k > 2 && k < 9;
          const int lab = in ? (i < 8 ? 1 : 2) : 0;
          l->SetValue(i + 16 * (j + 12 * k), lab);
          intensity->SetValue(i + 16 * (j + 12 * k), static_cast<float>(100 * lab));
        }
    labels->GetPointData()->SetScalars(l);
    vtkNew<vtkMultiMaterialDualContouring> dc;
    dc->SetInputData(labels);
    vtkNew<vtkTrianglesToSimplexMesh> ts;
    ts->SetInputConnection(dc->GetOutputPort());
    vtkNew<vtkImageData> img;
    img->CopyStructure(labels);
    img->GetPointData()->SetScalars(intensity);
    vtkNew<vtkMultiMaterialSimplexDeformation> def;
    def->SetInputConnection(0, ts->GetOutputPort());
    def->SetInputData(1, img);
    def->SetIterations(30);
    def->UpdateTimeStep(30);
    vtkNew<vtkMaterialMeshCheck> check;
    check->SetInputConnection(def->GetOutputPort());
    check->Update();
    vtkTable* t = check->GetOutput();
    bool valid = t->GetNumberOfRows() == 2;
    for (vtkIdType r = 0; r < t->GetNumberOfRows(); ++r)
      valid = valid && t->GetValueByName(r, "Valid").ToInt() == 1;
    bool finite = true;
    for (double x : PointsOf(def->GetOutput()))
      finite = finite && std::isfinite(x);
    EXPECT(valid && finite, "two materials after deformation: valid %d finite %d", valid, finite);
  }
  // Bad input: each a clear error and an empty output.
  {
    struct Bad
    {
      const char* What;
      const char* Expect;
    };
    auto run = [&](vtkPolyData* m, vtkImageData* img, int iterations, double alpha)
    {
      vtkNew<Errors> e;
      vtkNew<vtkMultiMaterialSimplexDeformation> def;
      def->AddObserver(vtkCommand::ErrorEvent, e);
      def->SetInputData(0, m);
      def->SetInputData(1, img);
      def->SetIterations(iterations);
      def->SetAlpha(alpha);
      def->Update();
      return std::make_pair(e.GetPointer()->Text, def->GetOutput()->GetNumberOfPoints());
    };
    vtkNew<vtkPolyData> far;
    far->DeepCopy(mesh);
    for (vtkIdType v = 0; v < far->GetNumberOfPoints(); ++v)
    {
      double x[3];
      far->GetPoint(v, x);
      x[0] += 1000;
      far->GetPoints()->SetPoint(v, x);
    }
    auto r1 = run(far, image, 10, 0.3);
    EXPECT(r1.first.find("do not overlap") != std::string::npos && r1.second == 0,
      "no overlap: '%s'", r1.first.c_str());
    auto r2 = run(mesh, image, 0, 0.3);
    EXPECT(r2.first.find("Iterations must be at least 1") != std::string::npos, "iterations: '%s'",
      r2.first.c_str());
    for (int huge : { 10001, 100000000, 2147483647 })
    {
      auto r = run(mesh, image, huge, 0.3);
      EXPECT(r.first.find("at most 10000") != std::string::npos && r.second == 0,
        "iterations %d: '%s'", huge, r.first.c_str());
    }
    auto r3 = run(mesh, image, 10, 2.0);
    EXPECT(r3.first.find("Alpha") != std::string::npos, "alpha: '%s'", r3.first.c_str());
    vtkNew<vtkImageData> nan;
    nan->DeepCopy(image);
    vtkFloatArray::SafeDownCast(nan->GetPointData()->GetScalars())->SetValue(5, NAN);
    auto r4 = run(mesh, nan, 10, 0.3);
    EXPECT(
      r4.first.find("NaN") != std::string::npos && r4.second == 0, "NaN: '%s'", r4.first.c_str());
    vtkNew<vtkPolyData> tri;
    tri->DeepCopy(mesh);
    vtkNew<vtkCellArray> bad;
    for (vtkIdType c = 1; c < mesh->GetNumberOfCells(); ++c)
    {
      vtkNew<vtkIdList> ids;
      mesh->GetCellPoints(c, ids);
      bad->InsertNextCell(ids);
    }
    tri->SetPolys(bad);
    tri->GetCellData()->Initialize();
    auto r5 = run(tri, image, 10, 0.3);
    EXPECT(r5.first.find("not a valid 2-simplex mesh") != std::string::npos && r5.second == 0,
      "not simplex: '%s'", r5.first.c_str());
  }
  // The Image port reads the whole image, whatever was asked of its reader before: a label
  // crop contoured in one reader and the template in another, updated in either order, and
  // after the template's reader was asked for a small piece only.
  if (argc > 1)
  {
    for (int order = 0; order < 3; ++order)
    {
      vtkNew<vtkXMLImageDataReader> lr, ir;
      lr->SetFileName((std::string(argv[1]) + "/cit168_labels.vti").c_str());
      ir->SetFileName((std::string(argv[1]) + "/cit168_t1w.vti").c_str());
      vtkNew<vtkMultiMaterialDualContouring> contour;
      contour->SetInputConnection(lr->GetOutputPort());
      vtkNew<vtkTrianglesToSimplexMesh> simplex;
      simplex->SetInputConnection(contour->GetOutputPort());
      vtkNew<vtkMultiMaterialSimplexDeformation> def;
      def->SetInputConnection(0, simplex->GetOutputPort());
      def->SetInputConnection(1, ir->GetOutputPort());
      def->SetIterations(2);
      if (order == 1)
        simplex->Update();
      if (order == 2)
      {
        ir->UpdateInformation();
        int whole[6];
        ir->GetOutputInformation(0)->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
        const int piece[6] = { whole[0], whole[0] + 3, whole[2], whole[2] + 3, whole[4],
          whole[4] + 3 };
        static_cast<vtkAlgorithm*>(ir.GetPointer())->UpdateExtent(piece);
      }
      def->UpdateTimeStep(2);
      int whole[6], got[6];
      ir->GetOutputInformation(0)->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
      ir->GetOutput()->GetExtent(got);
      EXPECT(std::equal(whole, whole + 6, got) && def->GetOutput()->GetNumberOfPoints() > 0,
        "order %d: the image read is [%d %d %d %d %d %d] of [%d %d %d %d %d %d]", order, got[0],
        got[1], got[2], got[3], got[4], got[5], whole[0], whole[1], whole[2], whole[3], whole[4],
        whole[5]);
    }
  }
  std::printf("%d failures\n", mmtest::Failures());
  return mmtest::Failures() ? EXIT_FAILURE : EXIT_SUCCESS;
}
