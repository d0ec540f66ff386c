// SPDX-License-Identifier: BSD-3-Clause
// The real-data deformation cases: an atlas on its own image, as it is (it must stay put) and
// eroded or dilated by n voxels (it must come back to the true surface); per structure the
// volume, the distance moved, the distance to the true surface, the dual's quality, and the
// guard's own check, per sampled iteration.
#ifndef mmTestDeformationCases_h
#define mmTestDeformationCases_h

#include "mmDualGuard.h"
#include "mmMeshCheck.h"
#include "mmSimplexDeformation.h"
#include "mmTestErosion.h"
#include "vtkImageEdgeMap.h"
#include "mmvtkMeshInput.h"
#include "mmvtkSimplexMeshIO.h"
#include "vtkSimplexMeshToTriangles.h"
#ifdef MM_HAVE_CGAL
#include "mmTestCGAL.h"
#endif

#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace mmtest
{
/// The chosen labels (others 0), each dilated by n voxels into the background (a background
/// voxel takes the smallest chosen label among its 6 neighbours). With `apart`, a background
/// voxel that has two different labels among its 26 neighbours stays background, so that
/// structures apart in the truth stay apart (a contact the truth does not have cannot be opened
/// by a deformation, which keeps the mesh's topology).
inline vtkSmartPointer<vtkImageData> DilatedLabels(
  vtkImageData* labels, const std::vector<int>& chosen, int n, bool apart = false)
{
  auto out = ErodedLabels(labels, chosen, 0);
  int d[3];
  out->GetDimensions(d);
  vtkDataArray* a = out->GetPointData()->GetScalars();
  const vtkIdType count = vtkIdType(d[0]) * d[1] * d[2];
  std::vector<int> cur(count);
  for (vtkIdType i = 0; i < count; ++i)
    cur[i] = static_cast<int>(a->GetComponent(i, 0));
  for (int pass = 0; pass < n; ++pass)
  {
    std::vector<int> next = cur;
    for (int k = 0; k < d[2]; ++k)
      for (int j = 0; j < d[1]; ++j)
        for (int i = 0; i < d[0]; ++i)
        {
          const vtkIdType p = i + vtkIdType(d[0]) * (j + vtkIdType(d[1]) * k);
          if (cur[p])
            continue;
          const int nb[6][3] = { { i - 1, j, k }, { i + 1, j, k }, { i, j - 1, k }, { i, j + 1, k },
            { i, j, k - 1 }, { i, j, k + 1 } };
          if (apart)
          {
            int seen = 0;
            bool two = false;
            for (int dz = -1; dz <= 1; ++dz)
              for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                {
                  const int q[3] = { i + dx, j + dy, k + dz };
                  if (q[0] < 0 || q[0] >= d[0] || q[1] < 0 || q[1] >= d[1] || q[2] < 0 ||
                    q[2] >= d[2])
                    continue;
                  const int l = cur[q[0] + vtkIdType(d[0]) * (q[1] + vtkIdType(d[1]) * q[2])];
                  two = two || (l && seen && l != seen);
                  seen = l ? l : seen;
                }
            if (two)
              continue;
          }
          int best = 0;
          for (const auto& q : nb)
          {
            if (q[0] < 0 || q[0] >= d[0] || q[1] < 0 || q[1] >= d[1] || q[2] < 0 || q[2] >= d[2])
              continue;
            const int l = cur[q[0] + vtkIdType(d[0]) * (q[1] + vtkIdType(d[1]) * q[2])];
            if (l && (!best || l < best))
              best = l;
          }
          next[p] = best;
        }
    cur.swap(next);
  }
  for (vtkIdType i = 0; i < count; ++i)
    a->SetComponent(i, 0, cur[i]);
  return out;
}

struct StructureResult
{
  int Label = 0;
  int64_t Voxels = 0;
  double VolumeStart = 0, VolumeEnd = 0; ///< enclosed by the triangle dual
  double AreaStart = 0;                  ///< the triangle dual's area at the start
  double Moved = 0;                      ///< mean distance of the final vertices to the start
  double TrueBefore = 0, TrueAfter = 0;  ///< mean distance to the true surface
  double MinRatio = 1;       ///< smallest radius ratio of the centroid dual over the samples
  double MinRatioShaped = 1; ///< the same, shape-preserving dual (not guarded)
  double Visibility = 0;     ///< edge map on the true surface / inside
};

struct CaseResult
{
  std::vector<StructureResult> Structures;
  int Converged = -1;
  int64_t GuardFailures = 0; ///< the guard's own check, summed over the samples
  int64_t Crossings = 0;     ///< CGAL's count on the centroid dual, summed over the samples
  int64_t Vertices = 0;
  double Seconds = 0;
  std::vector<int> Sampled;
  std::vector<vtkSmartPointer<vtkPolyData>> Samples; ///< the mesh at the sampled iterations
};

struct DualFigures
{
  double Volume = 0, Area = 0, MinRatio = 1;
};

/// Per-label volume, area and smallest radius ratio of a simplex mesh's triangle dual (default
/// placement: what a user gets back from Simplex Mesh To Triangles).
inline std::map<int, DualFigures> DualVolumes(vtkPolyData* simplex)
{
  vtkNew<vtkSimplexMeshToTriangles> back;
  back->SetInputData(simplex);
  back->Update();
  std::vector<int64_t> tris, pairs;
  std::map<int, DualFigures> out;
  if (!mmvtk::ReadLabeledTriangles(back->GetOutput(), tris, pairs).empty())
    return out;
  std::vector<double> pts(3 * back->GetOutput()->GetNumberOfPoints());
  for (vtkIdType p = 0; p < back->GetOutput()->GetNumberOfPoints(); ++p)
    back->GetOutput()->GetPoint(p, &pts[3 * p]);
  const auto stats = mm::AnalyzeLabelSurfaces(pts.data(), back->GetOutput()->GetNumberOfPoints(),
    tris.data(), static_cast<int64_t>(pairs.size() / 2), pairs.data(), 0);
  for (const auto& s : stats)
    out[static_cast<int>(s.Label)] = { s.Volume, s.Area, s.MinRadiusRatio };
  return out;
}

/// The edge map's mean on each label's true surface over its median inside the label.
inline std::map<int, double> Visibility(
  vtkImageData* labels, vtkImageData* image, vtkPolyData* truth, const std::vector<int>& chosen)
{
  vtkNew<vtkImageEdgeMap> edges;
  edges->SetInputData(image);
  edges->Update();
  vtkImageData* e = edges->GetOutput();
  vtkDataArray* mag = e->GetPointData()->GetArray("EdgeMagnitude");
  vtkDataArray* lab = labels->GetPointData()->GetScalars();
  std::map<int, std::vector<double>> inside;
  const std::set<int> keep(chosen.begin(), chosen.end());
  for (vtkIdType i = 0; i < lab->GetNumberOfTuples() && i < mag->GetNumberOfTuples(); ++i)
  {
    const int l = static_cast<int>(lab->GetComponent(i, 0));
    if (keep.count(l))
      inside[l].push_back(mag->GetComponent(i, 0));
  }
  mm::WorldImage w;
  std::vector<double> values(mag->GetNumberOfTuples());
  for (vtkIdType i = 0; i < mag->GetNumberOfTuples(); ++i)
    values[i] = mag->GetComponent(i, 0);
  w.Values = values.data();
  e->GetDimensions(w.Dims);
  for (int a = 0; a < 3; ++a)
  {
    w.Origin[a] = e->GetOrigin()[a];
    w.Spacing[a] = e->GetSpacing()[a];
    for (int b = 0; b < 3; ++b)
      w.Direction[3 * a + b] = e->GetDirectionMatrix()->GetElement(a, b);
  }
  std::map<int, double> sum, count;
  vtkDataArray* bl = truth->GetCellData()->GetArray("BoundaryLabels");
  for (vtkIdType c = 0; c < truth->GetNumberOfCells(); ++c)
  {
    double x[3] = { 0, 0, 0 };
    vtkIdType npts;
    const vtkIdType* ids;
    truth->GetCellPoints(c, npts, ids);
    for (vtkIdType k = 0; k < npts; ++k)
      for (int a = 0; a < 3; ++a)
        x[a] += truth->GetPoint(ids[k])[a] / double(npts);
    const double v = w.Sample(x);
    for (int s = 0; s < 2; ++s)
    {
      const int l = static_cast<int>(bl->GetComponent(c, s));
      sum[l] += v;
      count[l] += 1;
    }
  }
  std::map<int, double> out;
  for (auto& in : inside)
  {
    auto& v = in.second;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    const double median = v[v.size() / 2];
    if (count[in.first] > 0)
      out[in.first] = sum[in.first] / count[in.first] / std::max(median, 1e-12);
  }
  return out;
}

/// The labels present in a label image, background 0 left out.
inline std::vector<int> LabelsOf(vtkImageData* img)
{
  std::set<int> s;
  vtkDataArray* a = img->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    s.insert(static_cast<int>(a->GetComponent(i, 0)));
  s.erase(0);
  return std::vector<int>(s.begin(), s.end());
}

/// The upper median (0 for none).
inline double UpperMedian(std::vector<double> v)
{
  if (v.empty())
    return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

/// CGAL's count of crossing pairs on a simplex mesh's centroid dual at positions P (nullptr
/// without CGAL).
inline std::function<int64_t(const mm::SimplexMesh&, const std::vector<double>&)> CrossingOracle()
{
#ifdef MM_HAVE_CGAL
  return [](const mm::SimplexMesh& mesh, const std::vector<double>& P)
  {
    mm::SimplexMesh now = mesh;
    now.Points = P;
    std::vector<double> pts;
    std::vector<int64_t> tris;
    mm::SimplexMeshToTriangles(now, -1, pts, tris, mm::SimplexPlacement::Centroid);
    return mmtest::CrossingPairs(pts, tris);
  };
#else
  return nullptr;
#endif
}

inline void EnvironmentValue(const char* name, double& value)
{
  if (const char* v = std::getenv(name))
    value = std::atof(v);
}

/// For tuning: MM_ALPHA, MM_BETA, MM_GAMMA, MM_PRIOR, MM_CONTRAST, MM_CAPTURE, MM_SEARCH,
/// MM_STEP, MM_FORCE, MM_RDEPTH, MM_RCONTRAST, MM_BAND, MM_DEADBAND, MM_COOL, MM_RIGIDITY,
/// MM_FSMOOTH, MM_UPDATE, MM_SLIDE and MM_MEMORY in the environment override the defaults
/// (ctest sets none).
inline void ConfigureFromEnvironment(vtkMultiMaterialSimplexDeformation* f)
{
#define MM_FROM_ENVIRONMENT(name, variable)                                                        \
  do                                                                                               \
  {                                                                                                \
    double v = f->Get##name();                                                                     \
    EnvironmentValue(variable, v);                                                                 \
    f->Set##name(static_cast<decltype(f->Get##name())>(v));                                        \
  } while (false)
  MM_FROM_ENVIRONMENT(Alpha, "MM_ALPHA");
  MM_FROM_ENVIRONMENT(Beta, "MM_BETA");
  MM_FROM_ENVIRONMENT(Gamma, "MM_GAMMA");
  MM_FROM_ENVIRONMENT(EdgePrior, "MM_PRIOR");
  MM_FROM_ENVIRONMENT(EdgeContrast, "MM_CONTRAST");
  MM_FROM_ENVIRONMENT(CaptureRange, "MM_CAPTURE");
  MM_FROM_ENVIRONMENT(SearchDistance, "MM_SEARCH");
  MM_FROM_ENVIRONMENT(StepLimit, "MM_STEP");
  MM_FROM_ENVIRONMENT(ImageForce, "MM_FORCE");
  MM_FROM_ENVIRONMENT(RegionDepth, "MM_RDEPTH");
  MM_FROM_ENVIRONMENT(RegionContrast, "MM_RCONTRAST");
  MM_FROM_ENVIRONMENT(ConfirmBand, "MM_BAND");
  MM_FROM_ENVIRONMENT(DeadBand, "MM_DEADBAND");
  MM_FROM_ENVIRONMENT(CoolingStart, "MM_COOL");
  MM_FROM_ENVIRONMENT(Rigidity, "MM_RIGIDITY");
  MM_FROM_ENVIRONMENT(ForceSmoothing, "MM_FSMOOTH");
  MM_FROM_ENVIRONMENT(RegionUpdate, "MM_UPDATE");
  MM_FROM_ENVIRONMENT(RegionSlide, "MM_SLIDE");
  MM_FROM_ENVIRONMENT(ShapeMemory, "MM_MEMORY");
#undef MM_FROM_ENVIRONMENT
}

/// Modify the chosen labels (erosion < 0, dilation > 0 voxels), contour, convert, deform for
/// `iterations` toward `image` (`configure` sets parameters), sample every `every` iterations.
inline CaseResult DeformationCase(vtkImageData* labels, vtkImageData* image,
  const std::vector<int>& chosen, int change, int iterations, int every,
  const std::function<void(vtkMultiMaterialSimplexDeformation*)>& configure, bool keepSamples,
  const std::function<int64_t(const mm::SimplexMesh&, const std::vector<double>&)>& crossings =
    nullptr,
  bool apart = false)
{
  CaseResult r;
  vtkNew<vtkMultiMaterialDualContouring> truth, start;
  auto original = ErodedLabels(labels, chosen, 0);
  truth->SetInputData(original);
  truth->Update();
  start->SetInputData(change < 0 ? ErodedLabels(labels, chosen, -change)
                                 : DilatedLabels(labels, chosen, change, apart));
  vtkNew<vtkTrianglesToSimplexMesh> simplex;
  simplex->SetInputConnection(start->GetOutputPort());
  simplex->Update();
  vtkPolyData* s0 = simplex->GetOutput();
  r.Vertices = s0->GetNumberOfPoints();
  vtkNew<vtkMultiMaterialSimplexDeformation> deform;
  deform->SetInputConnection(simplex->GetOutputPort());
  deform->SetInputData(1, image);
  deform->SetIterations(iterations);
  if (configure)
    configure(deform);
  mm::SimplexMesh mesh;
  mmvtk::ReadSimplexMesh(s0, 0, mesh);
  mm::GuardParameters gp;
  gp.Clearance = 1e-3 *
    std::min(image->GetSpacing()[0], std::min(image->GetSpacing()[1], image->GetSpacing()[2]));
  mm::DualGuard guard(mesh, gp);
  std::map<int, double> minRatio, shaped;
  vtkNew<vtkTimerLog> timer;
  double seconds = 0;
  for (int k = 0; k <= iterations; ++k)
  {
    timer->StartTimer();
    deform->UpdateTimeStep(k);
    timer->StopTimer();
    seconds += timer->GetElapsedTime();
    if (k % every && k != iterations)
      continue;
    auto* out = vtkPolyData::SafeDownCast(deform->GetOutputDataObject(0));
    std::vector<double> P(3 * out->GetNumberOfPoints());
    for (vtkIdType v = 0; v < out->GetNumberOfPoints(); ++v)
      out->GetPoint(v, &P[3 * v]);
    const mm::GuardCounts g = guard.Check(P);
    if (g.Total())
      std::printf("  iteration %d: guard check: %lld quality, %lld adjacent, %lld separated\n", k,
        (long long)g.Quality, (long long)g.Fans, (long long)g.Separated);
    r.GuardFailures += g.Total();
    for (const auto& q : DualVolumes(out))
      shaped[q.first] =
        shaped.count(q.first) ? std::min(shaped[q.first], q.second.MinRatio) : q.second.MinRatio;
    for (const auto& q : guard.MinRadiusRatios(P))
      minRatio[q.first] =
        minRatio.count(q.first) ? std::min(minRatio[q.first], q.second) : q.second;
    if (crossings)
      r.Crossings += crossings(mesh, P);
    r.Sampled.push_back(k);
    if (keepSamples)
    {
      auto copy = vtkSmartPointer<vtkPolyData>::New();
      copy->DeepCopy(out);
      r.Samples.push_back(copy);
    }
  }
  r.Seconds = seconds;
  r.Converged = deform->GetConvergedIteration();
  auto* last = vtkPolyData::SafeDownCast(deform->GetOutputDataObject(0));
  const auto v0 = DualVolumes(s0), v1 = DualVolumes(last);
  const auto before = MeanDistances(s0, truth->GetOutput(), chosen);
  const auto after = MeanDistances(last, truth->GetOutput(), chosen);
  const auto moved = MeanDistances(last, start->GetOutput(), chosen);
  const auto seen = Visibility(original, image, truth->GetOutput(), chosen);
  std::map<int, int64_t> voxels;
  vtkDataArray* a = original->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    ++voxels[static_cast<int>(a->GetComponent(i, 0))];
  for (int L : chosen)
  {
    if (!before.count(L) || !after.count(L) || !v0.count(L) || !v1.count(L))
      continue;
    StructureResult s;
    s.Label = L;
    s.Voxels = voxels[L];
    s.VolumeStart = v0.at(L).Volume;
    s.VolumeEnd = v1.at(L).Volume;
    s.AreaStart = v0.at(L).Area;
    s.Moved = moved.count(L) ? moved.at(L) : 0;
    s.TrueBefore = before.at(L);
    s.TrueAfter = after.at(L);
    s.MinRatio = minRatio.count(L) ? minRatio[L] : 0;
    s.MinRatioShaped = shaped.count(L) ? shaped[L] : 0;
    s.Visibility = seen.count(L) ? seen.at(L) : 0;
    r.Structures.push_back(s);
  }
  return r;
}
}

#endif
