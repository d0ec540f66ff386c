// SPDX-License-Identifier: BSD-3-Clause
// Simplex deformation against ITK's DeformableSimplexMesh3DFilter on ITK's kind of problem: a
// 100^3 image (spacing 1, origin 0) holding a bright ball of radius 20, a simplex sphere of
// radius 14 from itk::RegularSphereMeshSource at 512 to 131,072 vertices.
//
// ITK: gradient-anisotropic diffusion, gradient magnitude (sigma 1) rescaled to [0, 1] (ITK's
// own test applies a sigmoid whose parameters zero a 0..1 image, so it is replaced by the
// rescale), gradient (sigma 1); Alpha 0.2, Beta 0.1, Gamma 0.05, Rigidity 1.
// Ours: the same ball through vtkImageEdgeMap (defaults, diffused image kept for the
// gradient-direction test) and mm::SimplexDeformer with ITK's model: the edge force, no shape
// memory (EdgeModel(); the core's defaults are the filter's, the region force with shape memory).
// Prints: cost per vertex-iteration (median of 5 runs of 10 iterations after a warm-up run),
// ours on 1 and 2 threads (collision guard on, the default) and on 1 thread with the guard off;
// the mean |r - 20| after 25..400 iterations at 8,192 vertices.
// Usage: BenchmarkDeformation [max resolution, default 7]; --ours <resolution> (ours alone, for
// profiling); --trace [iterations] [StepLimit] [CoolingStart] [guard] (the ball run per
// iteration); --known-truth <shared data dir> [runs] (the filter with its defaults to rest on
// the CIT168 known-truth image, Filters.TestDeformationKnownTruth's case, from the true labels
// and from the labels eroded by one voxel: iterations to rest, seconds, cost per
// vertex-iteration; Sequential and STDThread, median of runs).
#include "mmBenchmarkTiming.h"
#include "mmSimplexDeformation.h"
#include "mmSimplexMesh.h"
#include "mmTestErosion.h"
#include "mmTestReaders.h"
#include "mmTestSyntheticImage.h"
#include "vtkImageEdgeMap.h"

#include <itkDefaultDynamicMeshTraits.h>
#include <itkDeformableSimplexMesh3DFilter.h>
#include <itkGradientAnisotropicDiffusionImageFilter.h>
#include <itkGradientMagnitudeRecursiveGaussianImageFilter.h>
#include <itkGradientRecursiveGaussianImageFilter.h>
#include <itkImage.h>
#include <itkMesh.h>
#include <itkRegularSphereMeshSource.h>
#include <itkRescaleIntensityImageFilter.h>
#include <itkSimplexMesh.h>
#include <itkTriangleMeshToSimplexMeshFilter.h>

#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace
{
using Traits = itk::DefaultDynamicMeshTraits<double, 3, 3, double, double>;
using TriangleMesh = itk::Mesh<double, 3, Traits>;
using SimplexMeshT = itk::SimplexMesh<double, 3, Traits>;
using Image = itk::Image<float, 3>;
using Deform = itk::DeformableSimplexMesh3DFilter<SimplexMeshT, SimplexMeshT>;

constexpr int N = 100;
constexpr double C = 50.0, R = 20.0, R0 = 14.0;
// Gaussian scale of ITK's edge and gradient images: 1 (its test) cannot reach the ball from r = 14.
double kSigma = 3.0;

bool Inside(int i, int j, int k)
{
  return (i - C) * (i - C) + (j - C) * (j - C) + (k - C) * (k - C) <= R * R;
}

using mmbench::Median;
using mmbench::Seconds;

TriangleMesh::Pointer Sphere(unsigned resolution)
{
  using Source = itk::RegularSphereMeshSource<TriangleMesh>;
  auto source = Source::New();
  TriangleMesh::PointType centre;
  centre.Fill(C);
  Source::VectorType scale;
  scale.Fill(R0);
  source->SetCenter(centre);
  source->SetScale(scale);
  source->SetResolution(resolution);
  source->Update();
  TriangleMesh::Pointer m = source->GetOutput();
  m->DisconnectPipeline();
  return m;
}

Deform::GradientImageType::Pointer ITKGradient()
{
  auto img = Image::New();
  Image::SizeType size;
  size.Fill(N);
  img->SetRegions(size);
  img->Allocate();
  for (int k = 0; k < N; ++k)
    for (int j = 0; j < N; ++j)
      for (int i = 0; i < N; ++i)
      {
        Image::IndexType idx = { { i, j, k } };
        img->SetPixel(idx, Inside(i, j, k) ? 1.0f : 0.0f);
      }
  auto diffusion = itk::GradientAnisotropicDiffusionImageFilter<Image, Image>::New();
  diffusion->SetInput(img);
  diffusion->SetNumberOfIterations(5);
  diffusion->SetTimeStep(0.0625);
  diffusion->SetConductanceParameter(3);
  auto magnitude = itk::GradientMagnitudeRecursiveGaussianImageFilter<Image, Image>::New();
  magnitude->SetInput(diffusion->GetOutput());
  magnitude->SetSigma(kSigma);
  auto rescale = itk::RescaleIntensityImageFilter<Image, Image>::New();
  rescale->SetInput(magnitude->GetOutput());
  rescale->SetOutputMinimum(0);
  rescale->SetOutputMaximum(1);
  auto gradient =
    itk::GradientRecursiveGaussianImageFilter<Image, Deform::GradientImageType>::New();
  gradient->SetInput(rescale->GetOutput());
  gradient->SetSigma(kSigma);
  gradient->Update();
  Deform::GradientImageType::Pointer g = gradient->GetOutput();
  g->DisconnectPipeline();
  return g;
}

SimplexMeshT::Pointer ITKSimplex(TriangleMesh::Pointer tri)
{
  auto f = itk::TriangleMeshToSimplexMeshFilter<TriangleMesh, SimplexMeshT>::New();
  f->SetInput(tri);
  f->Update();
  SimplexMeshT::Pointer s = f->GetOutput();
  s->DisconnectPipeline();
  return s;
}

SimplexMeshT::Pointer ITKRun(SimplexMeshT::Pointer input, Deform::GradientImageType* gradient,
  unsigned iterations, double beta = 0.1)
{
  auto d = Deform::New();
  d->SetInput(input);
  d->SetGradient(gradient);
  d->SetAlpha(0.2);
  d->SetBeta(beta);
  d->SetGamma(0.05);
  d->SetRigidity(1);
  d->SetIterations(iterations);
  d->Update();
  SimplexMeshT::Pointer out = d->GetOutput();
  out->DisconnectPipeline();
  return out;
}

double ITKDeviation(SimplexMeshT* m)
{
  double dev = 0;
  const auto n = m->GetNumberOfPoints();
  for (auto it = m->GetPoints()->Begin(); it != m->GetPoints()->End(); ++it)
  {
    const auto& p = it.Value();
    dev += std::fabs(
      std::sqrt((p[0] - C) * (p[0] - C) + (p[1] - C) * (p[1] - C) + (p[2] - C) * (p[2] - C)) - R);
  }
  return dev / n;
}

// Our inputs: the ball as a VTK image through Image Edge Map.
struct OurImage
{
  std::vector<double> Edges, Diffused;
  mm::WorldImage E, I;
};

void OurEdges(OurImage& o)
{
  vtkNew<vtkImageData> img;
  img->SetDimensions(N, N, N);
  vtkNew<vtkFloatArray> v;
  v->SetName("ball");
  v->SetNumberOfValues(vtkIdType(N) * N * N);
  for (int k = 0; k < N; ++k)
    for (int j = 0; j < N; ++j)
      for (int i = 0; i < N; ++i)
        v->SetValue(i + N * (j + vtkIdType(N) * k), Inside(i, j, k) ? 1.0f : 0.0f);
  img->GetPointData()->SetScalars(v);
  vtkNew<vtkImageEdgeMap> edges;
  edges->SetInputData(img);
  edges->SetKeepDiffused(true);
  edges->Update();
  vtkDataArray* mag = edges->GetOutput()->GetPointData()->GetArray("EdgeMagnitude");
  vtkDataArray* dif = edges->GetOutput()->GetPointData()->GetArray("Diffused");
  o.Edges.resize(mag->GetNumberOfTuples());
  o.Diffused.resize(mag->GetNumberOfTuples());
  for (vtkIdType p = 0; p < mag->GetNumberOfTuples(); ++p)
  {
    o.Edges[p] = mag->GetComponent(p, 0);
    o.Diffused[p] = dif->GetComponent(p, 0);
  }
  for (int a = 0; a < 3; ++a)
    o.E.Dims[a] = N;
  o.E.Values = o.Edges.data();
  o.I = o.E;
  o.I.Values = o.Diffused.data();
}

mm::SimplexMesh OurSimplex(TriangleMesh::Pointer tri)
{
  std::vector<double> pts;
  for (auto it = tri->GetPoints()->Begin(); it != tri->GetPoints()->End(); ++it)
    for (int a = 0; a < 3; ++a)
      pts.push_back(it.Value()[a]);
  std::vector<int64_t> tris, pairs;
  for (auto it = tri->GetCells()->Begin(); it != tri->GetCells()->End(); ++it)
  {
    if (it.Value()->GetNumberOfPoints() != 3)
      continue; // the source also stores the edges as line cells
    for (auto p = it.Value()->PointIdsBegin(); p != it.Value()->PointIdsEnd(); ++p)
      tris.push_back(static_cast<int64_t>(*p));
    pairs.push_back(1);
    pairs.push_back(0);
  }
  mm::SimplexMesh m;
  const std::string e = mm::BuildSimplexMesh(
    pts.data(), tris.data(), static_cast<int64_t>(pairs.size() / 2), pairs.data(), 0, m);
  if (!e.empty())
  {
    std::printf("conversion failed: %s\n", e.c_str());
    std::exit(1);
  }
  return m;
}

double OurDeviation(const std::vector<double>& p)
{
  double dev = 0;
  const size_t n = p.size() / 3;
  for (size_t v = 0; v < n; ++v)
    dev += std::fabs(
      std::sqrt((p[3 * v] - C) * (p[3 * v] - C) + (p[3 * v + 1] - C) * (p[3 * v + 1] - C) +
        (p[3 * v + 2] - C) * (p[3 * v + 2] - C)) -
      R);
  return dev / n;
}

// ITK's model: the edge force without shape memory, the rest our defaults.
mm::DeformationParameters EdgeModel()
{
  mm::DeformationParameters p;
  p.ImageForce = mm::ImageForce::Edge;
  p.ShapeMemory = false;
  return p;
}

double OurPerVertexIteration(const mm::SimplexMesh& mesh, const OurImage& img, int iterations,
  const mm::DeformationParameters& prm = EdgeModel())
{
  std::unique_ptr<mm::SimplexDeformer> d;
  const double t = Median(
    5, [&]() { d.reset(new mm::SimplexDeformer(mesh, &img.E, prm, &img.I)); },
    [&]()
    {
      for (int i = 0; i < iterations; ++i)
        d->Step();
    });
  return t / (double(iterations) * mesh.NumberOfVertices());
}
}

/// The filter with its defaults to rest on CIT168's known-truth image, per backend.
int KnownTruth(const std::string& dir, int runs)
{
  const std::string path = dir + "/brain_cit168_subcortical/CIT168_maxprob_thr25_on_T1w_grid.mha";
  if (!vtksys::SystemTools::FileExists(path))
  {
    std::printf("no %s\n", path.c_str());
    return 1;
  }
  auto labels = mmtest::ReadImage(path);
  std::vector<int> chosen;
  for (int l = 1; l <= 32; ++l)
    chosen.push_back(l);
  auto image = mmtest::SyntheticImage(mmtest::ErodedLabels(labels, chosen, 0), {});
  std::printf("CIT168 (32 nuclei, full grid), known-truth image (CNR 6, blur 0.6), the filter's "
              "defaults, median of %d\n| start | backend | vertices | iterations to rest | "
              "seconds | us per vertex-iteration |\n|---|---|---|---|---|---|\n",
    runs);
  for (int change : { 0, -1 })
  {
    vtkNew<vtkMultiMaterialDualContouring> contour;
    contour->SetInputData(mmtest::ErodedLabels(labels, chosen, -change));
    vtkNew<vtkTrianglesToSimplexMesh> simplex;
    simplex->SetInputConnection(contour->GetOutputPort());
    simplex->Update();
    const vtkIdType nv = simplex->GetOutput()->GetNumberOfPoints();
    for (const char* backend : { "Sequential", "STDThread" })
    {
      vtkSMPTools::SetBackend(backend);
      int converged = 0;
      vtkSmartPointer<vtkMultiMaterialSimplexDeformation> deform;
      const double t = mmbench::Median(
        runs,
        [&]()
        {
          deform = vtkSmartPointer<vtkMultiMaterialSimplexDeformation>::New();
          deform->SetInputData(simplex->GetOutput());
          deform->SetInputData(1, image);
        },
        [&]()
        {
          deform->UpdateTimeStep(deform->GetIterations());
          converged = deform->GetConvergedIteration();
        });
      const int ran = converged > 0 ? converged : deform->GetIterations();
      std::printf("| %s | %s | %lld | %d | %.2f | %.3f |\n", change ? "eroded by 1" : "true mesh",
        backend, (long long)nv, converged, t, 1e6 * t / (double(nv) * ran));
      std::fflush(stdout);
    }
  }
  return 0;
}

int main(int argc, char* argv[])
{
  if (argc > 2 && std::string(argv[1]) == "--known-truth")
    return KnownTruth(argv[2], argc > 3 ? std::atoi(argv[3]) : 3);
  if (argc > 2 && std::string(argv[1]) == "--ours")
  {
    // Ours alone at one resolution, for profiling: internal forces only, then everything.
    OurImage img;
    OurEdges(img);
    const auto mesh = OurSimplex(Sphere(static_cast<unsigned>(std::atoi(argv[2]))));
    mm::DeformationParameters internal = EdgeModel();
    internal.Beta = 0;
    std::printf("%lld vertices: internal only %.3f us, all %.3f us per vertex-iteration\n",
      (long long)mesh.NumberOfVertices(), 1e6 * OurPerVertexIteration(mesh, img, 10, internal),
      1e6 * OurPerVertexIteration(mesh, img, 10));
    return 0;
  }
  if (argc > 1 && std::string(argv[1]) == "--trace")
  {
    // Ours at 8,192 vertices, one line per iteration: deviation, displacement, guard.
    // --trace [iterations] [StepLimit] [CoolingStart] [guard 0/1]
    OurImage img;
    OurEdges(img);
    const auto mesh = OurSimplex(Sphere(5));
    mm::DeformationParameters prm = EdgeModel();
    if (argc > 3)
      prm.StepLimit = std::atof(argv[3]);
    if (argc > 4)
      prm.CoolingStart = std::atoi(argv[4]);
    if (argc > 5)
      prm.CollisionGuard = std::atoi(argv[5]) != 0;
    mm::SimplexDeformer d(mesh, &img.E, prm, &img.I);
    std::printf("| iteration | mean abs(r - 20) | max step | put back | failing tests |\n"
                "|---|---|---|---|---|\n");
    for (int it = 1; it <= (argc > 2 ? std::atoi(argv[2]) : 100); ++it)
    {
      const mm::IterationStatistics st = d.Step();
      std::printf("| %d | %.3f | %.4f | %lld | %lld |\n", it, OurDeviation(d.Points()),
        st.MaxDisplacement, (long long)st.PutBack, (long long)st.Collisions);
    }
    return 0;
  }
  const unsigned maxRes = argc > 1 ? static_cast<unsigned>(std::atoi(argv[1])) : 7;
  const double tItk = Seconds([]() { ITKGradient(); });
  auto gradient = ITKGradient();
  OurImage ours;
  const double tOurs = Seconds([&]() { OurEdges(ours); });
  std::printf(
    "image preparation (once): ITK gradient pipeline %.2f s, ours Image Edge Map %.2f s\n", tItk,
    tOurs);
  std::printf("cost per vertex-iteration, median of 5 x 10 iterations (after a warm-up)\n");
  std::printf("| vertices | ITK us | ours 1 thread us | x ITK | ours 2 threads us | x ITK | "
              "guard off, 1 thread us | guard on / off |\n"
              "|---|---|---|---|---|---|---|---|\n");
  for (unsigned res = 3; res <= maxRes; ++res)
  {
    auto tri = Sphere(res);
    auto itkMesh = ITKSimplex(tri);
    const auto ourMesh = OurSimplex(tri);
    const double nv = static_cast<double>(itkMesh->GetNumberOfPoints());
    // The filters keep state in their inputs (geometry data, cells): fresh meshes per run.
    SimplexMeshT::Pointer input;
    const double itk =
      Median(
        5, [&]() { input = ITKSimplex(Sphere(res)); }, [&]() { ITKRun(input, gradient, 10); }) /
      (10 * nv);
    vtkSMPTools::SetBackend("Sequential");
    const double one = OurPerVertexIteration(ourMesh, ours, 10);
    mm::DeformationParameters unguarded = EdgeModel();
    unguarded.CollisionGuard = false;
    const double off = OurPerVertexIteration(ourMesh, ours, 10, unguarded);
    vtkSMPTools::SetBackend("STDThread");
    vtkSMPTools::Initialize(2);
    const double two = OurPerVertexIteration(ourMesh, ours, 10);
    vtkSMPTools::SetBackend("Sequential");
    std::printf("| %.0f | %.3f | %.3f | %.2f | %.3f | %.2f | %.3f | %.2f |\n", nv, 1e6 * itk,
      1e6 * one, itk / one, 1e6 * two, itk / two, 1e6 * off, one / off);
  }
  // Convergence at 8,192 vertices.
  auto tri = Sphere(5);
  const auto ourMesh = OurSimplex(tri);
  std::printf("\nmean |r - 20| (voxels) from r = 14, %lld vertices\n| iterations | ITK Beta 0.1 | "
              "ITK Beta 0.5 | ours (edge model) |\n|---|---|---|---|\n",
    (long long)ourMesh.NumberOfVertices());
  mm::SimplexDeformer d(ourMesh, &ours.E, EdgeModel(), &ours.I);
  int done = 0;
  for (int its : { 25, 50, 100, 200, 400 })
  {
    for (; done < its; ++done)
      d.Step();
    auto out = ITKRun(ITKSimplex(Sphere(5)), gradient, its);
    auto out5 = ITKRun(ITKSimplex(Sphere(5)), gradient, its, 0.5);
    std::printf("| %d | %.3f | %.3f | %.3f |\n", its, ITKDeviation(out), ITKDeviation(out5),
      OurDeviation(d.Points()));
  }
  return 0;
}
