// SPDX-License-Identifier: BSD-3-Clause
// Multi-Material Surface Smoothing through VTK, beside 3D Slicer's smoothing (discrete flying
// edges + windowed sinc, 20 iterations, pass band 0.01): a voxelized sphere of radius 17.3 mm
// at spacing 1 x 0.9 x 1.4 mm (RMS <= 0.10 mm, max <= 0.70 mm, volume error <= 0.5 %), also
// on a rotated grid; voxelized cylinders of radius 1.2, 1.6 and 2.5 voxels (volume within 10,
// 5, 5 % of the unsmoothed mesh); the bundled CIT168 atlas (32 labels closed, manifold,
// oriented, topology unchanged, volumes kept); bad input; the input left untouched.
#include "mmTestMacros.h"
#include "mmTestSlicer.h"
#include "mmTestVTK.h"
#include "vtkMaterialMeshCheck.h"
#include "vtkMultiMaterialDualContouring.h"
#include "vtkMultiMaterialSurfaceSmoothing.h"
#include "vtkTrianglesToSimplexMesh.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDiscreteFlyingEdges3D.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkMassProperties.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTable.h>
#include <vtkTimerLog.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLImageDataReader.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace
{
constexpr double Pi = 3.14159265358979323846;

using Distance = std::function<double(const double*)>;

vtkSmartPointer<vtkImageData> Voxelize(const int dims[3], const double spacing[3],
  const double origin[3], const double* direction, const std::function<bool(const double*)>& in)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims);
  image->SetSpacing(spacing);
  image->SetOrigin(origin);
  if (direction)
    image->SetDirectionMatrix(direction);
  vtkNew<vtkUnsignedCharArray> labels;
  labels->SetName("labels");
  labels->SetNumberOfValues(vtkIdType(dims[0]) * dims[1] * dims[2]);
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
      {
        double x[3];
        image->TransformContinuousIndexToPhysicalPoint(i, j, k, x);
        labels->SetValue(i + dims[0] * (j + vtkIdType(dims[1]) * k), in(x) ? 1 : 0);
      }
  image->GetPointData()->SetScalars(labels);
  return image;
}

struct Measure
{
  double Rms = 0, Max = 0, Volume = 0, Seconds = 0;
};

Measure Measured(vtkPolyData* mesh, const Distance& d, double seconds)
{
  Measure m;
  const vtkIdType n = mesh->GetNumberOfPoints();
  for (vtkIdType p = 0; p < n; ++p)
  {
    double x[3];
    mesh->GetPoint(p, x);
    const double e = d(x);
    m.Rms += e * e;
    m.Max = std::max(m.Max, std::fabs(e));
  }
  m.Rms = n ? std::sqrt(m.Rms / n) : 0;
  vtkNew<vtkMassProperties> mass;
  mass->SetInputData(mesh);
  mass->Update();
  m.Volume = mass->GetVolume();
  m.Seconds = seconds;
  return m;
}

// Ours: contouring + smoothing (defaults); Slicer: discrete flying edges + windowed sinc.
struct Pair
{
  Measure RawOurs, Ours, RawSlicer, Slicer;
  vtkSmartPointer<vtkPolyData> Contour, Smoothed;
};

Pair Run(vtkImageData* image, const Distance& d, bool slicer = true,
  int target = vtkMultiMaterialSurfaceSmoothing::INPUT_MESH)
{
  Pair r;
  vtkNew<vtkMultiMaterialDualContouring> dc;
  dc->SetInputData(image);
  dc->Update();
  r.Contour = dc->GetOutput();
  vtkNew<vtkMultiMaterialSurfaceSmoothing> smooth;
  smooth->SetInputConnection(dc->GetOutputPort());
  smooth->SetVolumeTarget(target);
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  smooth->Update();
  timer->StopTimer();
  r.Smoothed = smooth->GetOutput();
  r.RawOurs = Measured(r.Contour, d, 0);
  r.Ours = Measured(r.Smoothed, d, timer->GetElapsedTime());
  if (slicer)
  {
    vtkNew<vtkDiscreteFlyingEdges3D> fe;
    fe->SetInputData(image);
    fe->SetValue(0, 1);
    fe->ComputeNormalsOff();
    fe->ComputeGradientsOff();
    fe->ComputeScalarsOff();
    fe->Update();
    vtkNew<vtkWindowedSincPolyDataFilter> ws;
    ws->SetInputConnection(fe->GetOutputPort());
    mmtest::SlicerSmoothing(ws);
    timer->StartTimer();
    ws->Update();
    timer->StopTimer();
    r.RawSlicer = Measured(fe->GetOutput(), d, 0);
    r.Slicer = Measured(ws->GetOutput(), d, timer->GetElapsedTime());
  }
  return r;
}

bool AllClosed(vtkPolyData* mesh, int expectedLabels)
{
  vtkNew<vtkMaterialMeshCheck> check;
  check->SetInputData(mesh);
  check->Update();
  vtkTable* t = check->GetOutput();
  bool ok = t->GetNumberOfRows() == expectedLabels;
  for (vtkIdType r = 0; r < t->GetNumberOfRows(); ++r)
  {
    ok = ok && t->GetValueByName(r, "BoundaryEdges").ToInt() == 0 &&
      t->GetValueByName(r, "NonManifoldEdges").ToInt() == 0 &&
      t->GetValueByName(r, "NonManifoldVertices").ToInt() == 0 &&
      t->GetValueByName(r, "Oriented").ToInt() == 1 &&
      t->GetValueByName(r, "Volume").ToDouble() > 0;
  }
  return ok;
}

bool SameTopology(vtkPolyData* a, vtkPolyData* b)
{
  vtkDataArray* ca = a->GetPolys()->GetConnectivityArray();
  vtkDataArray* cb = b->GetPolys()->GetConnectivityArray();
  if (ca->GetNumberOfValues() != cb->GetNumberOfValues() ||
    a->GetNumberOfPoints() != b->GetNumberOfPoints())
    return false;
  for (vtkIdType i = 0; i < ca->GetNumberOfValues(); ++i)
    if (ca->GetComponent(i, 0) != cb->GetComponent(i, 0))
      return false;
  return true;
}

void Sphere()
{
  // 16 seeded positions of the centre relative to the voxels: the staircase, and the
  // contour's volume bias, depend on it.
  const double R = 17.3, spacing[3] = { 1.0, 0.9, 1.4 }, origin[3] = { -21.7, 13.2, 101.9 };
  const int dims[3] = { 41, 45, 30 };
  const double V = 4.0 / 3.0 * Pi * R * R * R;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> jitter(-0.5, 0.5);
  std::vector<std::vector<double>> rms(5), mx(5), vol(5), secs(5);
  for (int trial = 0; trial < 16; ++trial)
  {
    const double c[3] = { origin[0] + 20.0 + jitter(rng) * spacing[0],
      origin[1] + 19.8 + jitter(rng) * spacing[1], origin[2] + 20.3 + jitter(rng) * spacing[2] };
    auto inBall = [&](const double* x)
    { return std::hypot(x[0] - c[0], x[1] - c[1], x[2] - c[2]) <= R; };
    Distance d = [&](const double* x)
    { return std::hypot(x[0] - c[0], x[1] - c[1], x[2] - c[2]) - R; };
    auto image = Voxelize(dims, spacing, origin, nullptr, inBall);
    const Pair p = Run(image, d);
    const Pair q = Run(image, d, false, vtkMultiMaterialSurfaceSmoothing::LABEL_VOXELS);
    const Measure* m[5] = { &p.RawOurs, &p.Ours, &q.Ours, &p.RawSlicer, &p.Slicer };
    for (int k = 0; k < 5; ++k)
    {
      rms[k].push_back(m[k]->Rms);
      mx[k].push_back(m[k]->Max);
      vol[k].push_back(100 * (m[k]->Volume / V - 1));
      secs[k].push_back(m[k]->Seconds);
    }
    EXPECT(AllClosed(p.Smoothed, 1) && SameTopology(p.Contour, p.Smoothed), "sphere topology");
    // 1e-6: the points are stored in float, as the contour gives them.
    EXPECT(std::fabs(p.Ours.Volume / p.RawOurs.Volume - 1) < 1e-6, "Input Mesh target missed by %g",
      p.Ours.Volume / p.RawOurs.Volume - 1);
  }
  auto median = [](std::vector<double> v)
  {
    std::sort(v.begin(), v.end());
    return 0.5 * (v[v.size() / 2] + v[(v.size() - 1) / 2]);
  };
  auto worst = [](const std::vector<double>& v)
  {
    double w = 0;
    for (double x : v)
      w = std::fabs(x) > std::fabs(w) ? x : w;
    return w;
  };
  std::printf("| voxelized sphere R 17.3 mm, 1 x 0.9 x 1.4 mm, 16 centres | RMS mm median / "
              "worst | max mm median / worst | volume error median / worst | time s |\n"
              "|---|---|---|---|---|\n");
  const char* names[5] = { "dual contouring (unsmoothed)",
    "+ Multi-Material Surface Smoothing (defaults)", "+ same, Volume Target = Label Voxels",
    "discrete flying edges (unsmoothed)", "+ windowed sinc 20 / 0.01 (Slicer)" };
  for (int k = 0; k < 5; ++k)
  {
    std::printf("| %s | %.3f / %.3f | %.3f / %.3f | %+.2f %% / %+.2f %% | %.3f |\n", names[k],
      median(rms[k]), worst(rms[k]), median(mx[k]), worst(mx[k]), median(vol[k]), worst(vol[k]),
      median(secs[k]));
  }
  // The default degree (10) is set by the creases of real atlases: the worst vertex of a lone
  // sphere ends up to 0.64 mm off (degree 20: 0.23 mm in Core.TestSurfaceSmoothing).
  for (int k : { 1, 2 })
  {
    EXPECT(worst(rms[k]) <= 0.10 && worst(mx[k]) <= 0.70, "%s: rms %g max %g", names[k],
      worst(rms[k]), worst(mx[k]));
  }
  // The defaults keep the contour's volume, whose bias is the contour's; Label Voxels meets
  // the 0.5 % target at every centre.
  EXPECT(std::fabs(worst(vol[2])) <= 0.5, "Label Voxels volume error %g %%", worst(vol[2]));
  EXPECT(std::fabs(median(vol[1])) <= 0.5, "default volume error median %g %%", median(vol[1]));

  // The same on a rotated grid (ParaView's direction matrix; Slicer's filters ignore it).
  const double a = 0.4,
               direction[9] = { std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0,
                 1 };
  auto rotated = Voxelize(dims, spacing, origin, direction,
    [&](const double* x)
    {
      return std::hypot(x[0] - (origin[0] + 12.3), x[1] - (origin[1] + 27.8),
               x[2] - (origin[2] + 20.31)) <= R;
    });
  Distance dr = [&](const double* x)
  {
    return std::hypot(
             x[0] - (origin[0] + 12.3), x[1] - (origin[1] + 27.8), x[2] - (origin[2] + 20.31)) -
      R;
  };
  const Pair q = Run(rotated, dr, false, vtkMultiMaterialSurfaceSmoothing::LABEL_VOXELS);
  std::printf("rotated grid (Label Voxels): RMS %.3f max %.3f volume error %+.2f %%\n", q.Ours.Rms,
    q.Ours.Max, 100 * (q.Ours.Volume / V - 1));
  EXPECT(q.Ours.Rms <= 0.10 && q.Ours.Max <= 0.70 && std::fabs(q.Ours.Volume / V - 1) <= 0.005,
    "rotated sphere rms %g max %g volume %g", q.Ours.Rms, q.Ours.Max, q.Ours.Volume);
}

void Cylinders()
{
  std::printf("\n| cylinder radius (voxels) | unsmoothed volume | ours | change | Slicer "
              "| change |\n|---|---|---|---|---|---|\n");
  const double limits[3] = { 0.10, 0.05, 0.05 };
  const double radii[3] = { 1.2, 1.6, 2.5 };
  for (int i = 0; i < 3; ++i)
  {
    const double r = radii[i], spacing[3] = { 1, 1, 1 }, origin[3] = { 0, 0, 0 };
    const int n = static_cast<int>(2 * r + 8);
    const int dims[3] = { n, n, 40 };
    const double cx = 0.5 * (n - 1) + 0.123, cy = 0.5 * (n - 1) + 0.071;
    auto image = Voxelize(dims, spacing, origin, nullptr,
      [&](const double* x)
      { return std::hypot(x[0] - cx, x[1] - cy) <= r && x[2] >= 4 && x[2] <= 35; });
    Distance d = [&](const double* x) { return std::hypot(x[0] - cx, x[1] - cy) - r; };
    const Pair p = Run(image, d);
    const double ours = p.Ours.Volume / p.RawOurs.Volume - 1;
    const double slicer = p.Slicer.Volume / p.RawSlicer.Volume - 1;
    std::printf("| %.1f | %.1f | %.1f | %+.2f %% | %.1f | %+.1f %% |\n", r, p.RawOurs.Volume,
      p.Ours.Volume, 100 * ours, p.Slicer.Volume, 100 * slicer);
    EXPECT(std::fabs(ours) <= limits[i], "cylinder %.1f: volume change %g", r, ours);
    EXPECT(AllClosed(p.Smoothed, 1), "cylinder %.1f not closed", r);
  }
}

void Atlas(const std::string& data)
{
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName((data + "/cit168_labels.vti").c_str());
  reader->Update();
  vtkNew<vtkMultiMaterialDualContouring> dc;
  dc->SetInputConnection(reader->GetOutputPort());
  dc->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "labels");
  dc->Update();
  vtkNew<vtkPolyData> before;
  before->DeepCopy(dc->GetOutput());
  vtkNew<vtkMultiMaterialSurfaceSmoothing> smooth;
  smooth->SetInputConnection(dc->GetOutputPort());
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  smooth->Update();
  timer->StopTimer();
  vtkPolyData* out = smooth->GetOutput();
  EXPECT(AllClosed(out, 32), "CIT168: every label closed, manifold, oriented");
  EXPECT(SameTopology(before, out), "CIT168: topology changed");
  // The input is untouched.
  double worstInput = 0;
  for (vtkIdType p = 0; p < before->GetNumberOfPoints(); ++p)
  {
    double a[3], b[3];
    before->GetPoint(p, a);
    dc->GetOutput()->GetPoint(p, b);
    worstInput = std::max(worstInput, std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]));
  }
  EXPECT(worstInput == 0, "the input was modified");
  vtkDataArray* vb = out->GetFieldData()->GetArray("SmoothingVolumeBefore");
  vtkDataArray* va = out->GetFieldData()->GetArray("SmoothingVolumeAfter");
  EXPECT(vb && va && vb->GetNumberOfTuples() == 32, "volume arrays");
  double worst = 0;
  for (vtkIdType m = 0; vb && m < vb->GetNumberOfTuples(); ++m)
    worst = std::max(worst, std::fabs(va->GetTuple1(m) / vb->GetTuple1(m) - 1));
  vtkDataArray* moved = out->GetPointData()->GetArray("SmoothingDisplacement");
  double maxMove = moved ? moved->GetRange()[1] : -1;
  std::printf("\nCIT168 (32 labels, %lld triangles): smoothing %.3f s, worst volume change %.1e, "
              "max displacement %.3f mm\n",
    (long long)out->GetNumberOfCells(), timer->GetElapsedTime(), worst, maxMove);
  EXPECT(worst < 1e-9, "CIT168 volumes changed by %g", worst);
  // Dual cell: the atlas has 1 mm voxels, so nothing moves by more than a cube's diagonal.
  EXPECT(maxMove > 0.1 && maxMove <= std::sqrt(3.0) + 1e-9, "max displacement %g", maxMove);
}

void BadInput()
{
  vtkNew<mmtest::ErrorText> errors;
  vtkNew<vtkMultiMaterialSurfaceSmoothing> smooth;
  smooth->AddObserver(vtkCommand::ErrorEvent, errors);
  smooth->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  // A mesh without the dual-cell grid (e.g. from another program): Dual Cell is refused with
  // the fix named; Distance works.
  const auto sphere = mmtest::ToPolyData(mmtest::Icosphere(2));
  smooth->SetInputData(sphere);
  smooth->Update();
  EXPECT(errors.GetPointer()->Text.find("DualCellGrid") != std::string::npos &&
      smooth->GetOutput()->GetNumberOfPoints() == 0,
    "no grid: %s", errors.GetPointer()->Text.c_str());
  errors.GetPointer()->Text.clear();
  smooth->SetConstraint(vtkMultiMaterialSurfaceSmoothing::DISTANCE);
  smooth->SetMaxDistance(0.01);
  smooth->Update();
  EXPECT(errors.GetPointer()->Text.empty() &&
      smooth->GetOutput()->GetNumberOfPoints() == sphere->GetNumberOfPoints(),
    "distance constraint: %s", errors.GetPointer()->Text.c_str());
  // A simplex mesh.
  vtkNew<vtkTrianglesToSimplexMesh> simplex;
  simplex->SetInputData(sphere);
  smooth->SetInputConnection(simplex->GetOutputPort());
  smooth->Update();
  EXPECT(errors.GetPointer()->Text.find("Simplex Mesh To Triangles") != std::string::npos &&
      smooth->GetOutput()->GetNumberOfPoints() == 0,
    "simplex input: %s", errors.GetPointer()->Text.c_str());
  errors.GetPointer()->Text.clear();
  // Parameters.
  smooth->SetInputData(sphere);
  smooth->SetPassBand(3);
  smooth->Update();
  EXPECT(errors.GetPointer()->Text.find("PassBand is 3; it must be in [0.001, 1].") !=
        std::string::npos &&
      smooth->GetOutput()->GetNumberOfPoints() == 0,
    "pass band: %s", errors.GetPointer()->Text.c_str());
  errors.GetPointer()->Text.clear();
  smooth->SetPassBand(0.01);
  smooth->SetNumberOfIterations(0);
  smooth->Update();
  EXPECT(errors.GetPointer()->Text.find("NumberOfIterations is 0; it must be in [1, 200].") !=
      std::string::npos,
    "iterations: %s", errors.GetPointer()->Text.c_str());
  errors.GetPointer()->Text.clear();
  // No triangles.
  vtkNew<vtkPolyData> empty;
  smooth->SetNumberOfIterations(30);
  smooth->SetInputData(empty);
  smooth->Update();
  EXPECT(errors.GetPointer()->Text.find("no triangles") != std::string::npos, "empty: %s",
    errors.GetPointer()->Text.c_str());
}
}

int main(int argc, char* argv[])
{
  Sphere();
  Cylinders();
  if (argc > 1)
    Atlas(argv[1]);
  BadInput();
  if (mmtest::Failures())
  {
    std::printf("%d failure(s)\n", mmtest::Failures());
    return 1;
  }
  std::printf("all passed\n");
  return 0;
}
