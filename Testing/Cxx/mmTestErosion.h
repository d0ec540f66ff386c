// SPDX-License-Identifier: BSD-3-Clause
// The real-data deformation experiment: erode chosen labels of a label map by n voxels,
// contour and convert them, deform the simplex mesh toward the intensity image, and compare
// each structure's mean vertex distance to the original labels' surface before and after.
#ifndef mmTestErosion_h
#define mmTestErosion_h

#include "vtkMultiMaterialDualContouring.h"
#include "vtkMultiMaterialSimplexDeformation.h"
#include "vtkTrianglesToSimplexMesh.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkGenericCell.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStaticCellLocator.h>
#include <vtkTimerLog.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <vector>

namespace mmtest
{
/// The chosen labels of `labels` (others background 0) as an int image, each eroded by `n`
/// voxels (a voxel keeps its label only if its 6 neighbours share it), on the same grid.
inline vtkSmartPointer<vtkImageData> ErodedLabels(
  vtkImageData* labels, const std::vector<int>& chosen, int n)
{
  int d[3];
  labels->GetDimensions(d);
  const vtkIdType count = vtkIdType(d[0]) * d[1] * d[2];
  vtkDataArray* in = labels->GetPointData()->GetScalars();
  const std::set<int> keep(chosen.begin(), chosen.end());
  std::vector<int> cur(count), next(count);
  for (vtkIdType i = 0; i < count; ++i)
  {
    const int v = static_cast<int>(in->GetComponent(i, 0));
    cur[i] = keep.count(v) ? v : 0;
  }
  for (int pass = 0; pass < n; ++pass)
  {
    next = cur;
    for (int k = 0; k < d[2]; ++k)
      for (int j = 0; j < d[1]; ++j)
        for (int i = 0; i < d[0]; ++i)
        {
          const vtkIdType p = i + vtkIdType(d[0]) * (j + vtkIdType(d[1]) * k);
          if (!cur[p])
            continue;
          const int nb[6][3] = { { i - 1, j, k }, { i + 1, j, k }, { i, j - 1, k }, { i, j + 1, k },
            { i, j, k - 1 }, { i, j, k + 1 } };
          for (const auto& q : nb)
          {
            const bool inside =
              q[0] >= 0 && q[0] < d[0] && q[1] >= 0 && q[1] < d[1] && q[2] >= 0 && q[2] < d[2];
            if (!inside || cur[q[0] + vtkIdType(d[0]) * (q[1] + vtkIdType(d[1]) * q[2])] != cur[p])
            {
              next[p] = 0;
              break;
            }
          }
        }
    cur.swap(next);
  }
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->CopyStructure(labels);
  vtkNew<vtkIntArray> a;
  a->SetName("labels");
  a->SetNumberOfValues(count);
  for (vtkIdType i = 0; i < count; ++i)
    a->SetValue(i, cur[i]);
  out->GetPointData()->SetScalars(a);
  return out;
}

struct StructureDistance
{
  int Label = 0;
  vtkIdType Vertices = 0;
  double Before = 0, After = 0;
  double Reduction() const { return Before > 0 ? 1 - After / Before : 0; }
};

/// Mean distance of each label's simplex vertices (point BoundaryLabels) to that label's
/// triangles in `reference` (cell BoundaryLabels).
inline std::map<int, double> MeanDistances(
  vtkPolyData* simplex, vtkPolyData* reference, const std::vector<int>& chosen)
{
  std::map<int, double> out;
  vtkDataArray* rl = reference->GetCellData()->GetArray("BoundaryLabels");
  vtkDataArray* sl = simplex->GetPointData()->GetArray("BoundaryLabels");
  for (int L : chosen)
  {
    vtkNew<vtkPolyData> surface;
    surface->SetPoints(reference->GetPoints());
    vtkNew<vtkCellArray> tris;
    for (vtkIdType c = 0; c < reference->GetNumberOfCells(); ++c)
    {
      if (rl->GetComponent(c, 0) == L || rl->GetComponent(c, 1) == L)
      {
        vtkIdType npts;
        const vtkIdType* pts;
        reference->GetCellPoints(c, npts, pts);
        tris->InsertNextCell(npts, pts);
      }
    }
    surface->SetPolys(tris);
    if (tris->GetNumberOfCells() == 0)
      continue;
    vtkNew<vtkStaticCellLocator> locator;
    locator->SetDataSet(surface);
    locator->BuildLocator();
    vtkNew<vtkGenericCell> cell;
    double sum = 0;
    vtkIdType n = 0;
    for (vtkIdType v = 0; v < simplex->GetNumberOfPoints(); ++v)
    {
      if (sl->GetComponent(v, 0) != L && sl->GetComponent(v, 1) != L)
        continue;
      double x[3], closest[3], d2;
      vtkIdType cellId;
      int subId;
      simplex->GetPoint(v, x);
      locator->FindClosestPoint(x, closest, cell, cellId, subId, d2);
      sum += std::sqrt(d2);
      ++n;
    }
    if (n)
      out[L] = sum / n;
  }
  return out;
}

/// Erode, contour, convert, deform (`configure` sets the deformation's parameters), measure.
inline std::vector<StructureDistance> ErosionExperiment(vtkImageData* labels, vtkImageData* image,
  const std::vector<int>& chosen, int erosion,
  const std::function<void(vtkMultiMaterialSimplexDeformation*)>& configure, double* seconds)
{
  vtkNew<vtkMultiMaterialDualContouring> original, eroded;
  original->SetInputData(ErodedLabels(labels, chosen, 0));
  original->Update();
  eroded->SetInputData(ErodedLabels(labels, chosen, erosion));
  vtkNew<vtkTrianglesToSimplexMesh> simplex;
  simplex->SetInputConnection(eroded->GetOutputPort());
  simplex->Update();
  vtkNew<vtkMultiMaterialSimplexDeformation> deform;
  deform->SetInputConnection(simplex->GetOutputPort());
  deform->SetInputData(1, image);
  configure(deform);
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  deform->UpdateTimeStep(deform->GetIterations());
  timer->StopTimer();
  if (seconds)
    *seconds = timer->GetElapsedTime();
  const auto before = MeanDistances(simplex->GetOutput(), original->GetOutput(), chosen);
  const auto after = MeanDistances(
    vtkPolyData::SafeDownCast(deform->GetOutputDataObject(0)), original->GetOutput(), chosen);
  std::vector<StructureDistance> out;
  vtkDataArray* sl = simplex->GetOutput()->GetPointData()->GetArray("BoundaryLabels");
  for (int L : chosen)
  {
    auto b = before.find(L), a = after.find(L);
    if (b == before.end() || a == after.end())
      continue; // eroded away
    StructureDistance s;
    s.Label = L;
    for (vtkIdType v = 0; v < sl->GetNumberOfTuples(); ++v)
      s.Vertices += sl->GetComponent(v, 0) == L || sl->GetComponent(v, 1) == L;
    s.Before = b->second;
    s.After = a->second;
    out.push_back(s);
  }
  return out;
}
}

#endif
