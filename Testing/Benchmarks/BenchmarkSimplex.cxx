// SPDX-License-Identifier: BSD-3-Clause
// Benchmark (not a test): triangle <-> simplex conversion throughput against ITK's
// TriangleMeshToSimplexMeshFilter / SimplexMeshToTriangleMeshFilter on the same one-material
// spheres (ITK's RegularSphereMeshSource, 512 to 131,072 triangles), in one process; median of
// N runs; triangles per second and the ratio ours / ITK. Ours is timed as the core call
// (mm::BuildSimplexMesh / mm::SimplexMeshToTriangles, shape-preserving placement) and as the
// VTK filter (vtkTrianglesToSimplexMesh / vtkSimplexMeshToTriangles, including vtkPolyData
// input and output). ITK modifies its input mesh (it adds cells), so each ITK run gets a fresh
// copy, made outside the timed region. Also: topology operations per second (TO2 + TO1 pairs
// on the largest sphere's dual; resolution control on it). Every timing is preceded by one
// untimed warm-up run.
//
// Then the same for the bundled CIT168 contour (64,497 triangles, 32 labels; ours only).
//
// Usage: BenchmarkSimplex [runs=7] [Testing/Data]
#include "mmBenchmarkTiming.h"
#include "mmSimplexMesh.h"
#include "mmResolutionControl.h"
#include "mmSimplexTopology.h"
#include "vtkMultiMaterialDualContouring.h"
#include "vtkSimplexMeshToTriangles.h"
#include "vtkTrianglesToSimplexMesh.h"

#include <vtkCellData.h>
#include <vtkXMLImageDataReader.h>

#include <itkDefaultDynamicMeshTraits.h>
#include <itkMesh.h>
#include <itkRegularSphereMeshSource.h>
#include <itkSimplexMesh.h>
#include <itkSimplexMeshToTriangleMeshFilter.h>
#include <itkTriangleCell.h>
#include <itkTriangleMeshToSimplexMeshFilter.h>

#include <vtkCellArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace
{
using Traits = itk::DefaultDynamicMeshTraits<double, 3, 3, double, double>;
using TriangleMesh = itk::Mesh<double, 3, Traits>;
using SimplexMeshT = itk::SimplexMesh<double, 3, Traits>;

using mmbench::Median;

TriangleMesh::Pointer Sphere(unsigned resolution)
{
  using Source = itk::RegularSphereMeshSource<TriangleMesh>;
  auto source = Source::New();
  TriangleMesh::PointType centre;
  centre.Fill(0);
  Source::VectorType scale;
  scale.Fill(10);
  source->SetCenter(centre);
  source->SetScale(scale);
  source->SetResolution(resolution);
  source->Update();
  TriangleMesh::Pointer m = source->GetOutput();
  m->DisconnectPipeline();
  return m;
}

TriangleMesh::Pointer Copy(const std::vector<double>& pts, const std::vector<int64_t>& tris)
{
  auto m = TriangleMesh::New();
  for (size_t p = 0; p < pts.size() / 3; ++p)
  {
    TriangleMesh::PointType x;
    x[0] = pts[3 * p];
    x[1] = pts[3 * p + 1];
    x[2] = pts[3 * p + 2];
    m->SetPoint(p, x);
  }
  using CellAutoPointer = TriangleMesh::CellType::CellAutoPointer;
  using Triangle = itk::TriangleCell<TriangleMesh::CellType>;
  for (size_t t = 0; t < tris.size() / 3; ++t)
  {
    CellAutoPointer cell;
    cell.TakeOwnership(new Triangle);
    for (int k = 0; k < 3; ++k)
      cell->SetPointId(k, tris[3 * t + k]);
    m->SetCell(t, cell);
  }
  return m;
}
}

// One conversion each way per method at one sphere resolution, for callgrind:
// valgrind --tool=callgrind --toggle-collect='*ConvertOnce*' BenchmarkSimplex --once 5
void ITKConvertOnce(TriangleMesh::Pointer input)
{
  auto f = itk::TriangleMeshToSimplexMeshFilter<TriangleMesh, SimplexMeshT>::New();
  f->SetInput(input);
  f->Update();
  SimplexMeshT::Pointer simplex = f->GetOutput();
  simplex->DisconnectPipeline();
  auto g = itk::SimplexMeshToTriangleMeshFilter<SimplexMeshT, TriangleMesh>::New();
  g->SetInput(simplex);
  g->Update();
}

void OursConvertOnce(vtkPolyData* pd)
{
  vtkNew<vtkTrianglesToSimplexMesh> a;
  a->SetInputData(pd);
  vtkNew<vtkSimplexMeshToTriangles> b;
  b->SetInputConnection(a->GetOutputPort());
  b->Update();
}

int main(int argc, char* argv[])
{
  if (argc > 2 && std::string(argv[1]) == "--once")
  {
    TriangleMesh::Pointer sphere = Sphere(static_cast<unsigned>(std::atoi(argv[2])));
    std::vector<double> pts;
    std::vector<int64_t> tris;
    for (auto it = sphere->GetPoints()->Begin(); it != sphere->GetPoints()->End(); ++it)
      for (int d = 0; d < 3; ++d)
        pts.push_back(it.Value()[d]);
    vtkNew<vtkPolyData> pd;
    vtkNew<vtkPoints> vp;
    vtkNew<vtkCellArray> polys;
    for (size_t p = 0; p < pts.size() / 3; ++p)
      vp->InsertNextPoint(&pts[3 * p]);
    for (auto it = sphere->GetCells()->Begin(); it != sphere->GetCells()->End(); ++it)
    {
      if (it.Value()->GetNumberOfPoints() != 3)
        continue;
      std::vector<vtkIdType> ids;
      for (auto p = it.Value()->PointIdsBegin(); p != it.Value()->PointIdsEnd(); ++p)
      {
        ids.push_back(static_cast<vtkIdType>(*p));
        tris.push_back(static_cast<int64_t>(*p));
      }
      polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    }
    pd->SetPoints(vp);
    pd->SetPolys(polys);
    ITKConvertOnce(Copy(pts, tris));
    OursConvertOnce(pd);
    std::printf("%lld triangles converted both ways once by ITK and by ours\n",
      (long long)pd->GetNumberOfCells());
    return EXIT_SUCCESS;
  }
  const int runs = argc > 1 ? std::atoi(argv[1]) : 7;
  std::printf("SMP backend %s, %d threads, median of %d runs\n", vtkSMPTools::GetBackend(),
    vtkSMPTools::GetEstimatedNumberOfThreads(), runs);
  std::printf("%9s | %12s %12s %12s %8s | %12s %12s %12s %8s\n", "triangles", "ITK fwd/s",
    "core fwd/s", "filter fwd/s", "ratio", "ITK back/s", "core back/s", "filter back/s", "ratio");
  mm::SimplexMesh largest;
  for (unsigned res = 3; res <= 7; ++res)
  {
    TriangleMesh::Pointer itkSphere = Sphere(res);
    // Our arrays from the same mesh.
    std::vector<double> pts;
    std::vector<int64_t> tris;
    for (auto it = itkSphere->GetPoints()->Begin(); it != itkSphere->GetPoints()->End(); ++it)
      for (int d = 0; d < 3; ++d)
        pts.push_back(it.Value()[d]);
    for (auto it = itkSphere->GetCells()->Begin(); it != itkSphere->GetCells()->End(); ++it)
    {
      if (it.Value()->GetNumberOfPoints() != 3)
        continue;
      for (auto p = it.Value()->PointIdsBegin(); p != it.Value()->PointIdsEnd(); ++p)
        tris.push_back(static_cast<int64_t>(*p));
    }
    const int64_t nt = static_cast<int64_t>(tris.size() / 3);
    std::vector<int64_t> pairs(2 * nt);
    for (int64_t t = 0; t < nt; ++t)
    {
      pairs[2 * t] = 1;
      pairs[2 * t + 1] = 0;
    }
    // ITK forward (fresh input each run: the filter modifies it) and back.
    TriangleMesh::Pointer input;
    SimplexMeshT::Pointer itkSimplex;
    using ToSimplex = itk::TriangleMeshToSimplexMeshFilter<TriangleMesh, SimplexMeshT>;
    using ToTriangles = itk::SimplexMeshToTriangleMeshFilter<SimplexMeshT, TriangleMesh>;
    const double itkFwd = Median(
      runs, [&]() { input = Copy(pts, tris); },
      [&]()
      {
        auto f = ToSimplex::New();
        f->SetInput(input);
        f->Update();
        itkSimplex = f->GetOutput();
        itkSimplex->DisconnectPipeline();
      });
    const double itkBack = Median(runs, nullptr,
      [&]()
      {
        auto f = ToTriangles::New();
        f->SetInput(itkSimplex);
        f->Update();
      });
    // Core.
    mm::SimplexMesh dual;
    const double coreFwd = Median(runs, nullptr,
      [&]() { mm::BuildSimplexMesh(pts.data(), tris.data(), nt, pairs.data(), 0, dual); });
    {
      const std::string e =
        mm::BuildSimplexMesh(pts.data(), tris.data(), nt, pairs.data(), 0, dual);
      if (!e.empty() || !mm::ValidateSimplexMesh(dual).empty())
      {
        std::printf("conversion failed: %s\n", e.c_str());
        return EXIT_FAILURE;
      }
    }
    std::vector<double> backPts;
    std::vector<int64_t> backTris;
    const double coreBack = Median(runs, nullptr,
      [&]() {
        mm::SimplexMeshToTriangles(dual, static_cast<int64_t>(pts.size() / 3), backPts, backTris);
      });
    // VTK filters.
    vtkNew<vtkPolyData> pd;
    vtkNew<vtkPoints> vp;
    vp->SetDataTypeToDouble();
    for (size_t p = 0; p < pts.size() / 3; ++p)
      vp->InsertNextPoint(&pts[3 * p]);
    vtkNew<vtkCellArray> polys;
    for (int64_t t = 0; t < nt; ++t)
    {
      const vtkIdType ids[3] = { tris[3 * t], tris[3 * t + 1], tris[3 * t + 2] };
      polys->InsertNextCell(3, ids);
    }
    pd->SetPoints(vp);
    pd->SetPolys(polys);
    vtkNew<vtkTrianglesToSimplexMesh> toSimplex;
    toSimplex->SetInputData(pd);
    const double filterFwd = Median(runs, nullptr,
      [&]()
      {
        toSimplex->Modified();
        toSimplex->Update();
      });
    vtkNew<vtkSimplexMeshToTriangles> toTriangles;
    toTriangles->SetInputConnection(toSimplex->GetOutputPort());
    const double filterBack = Median(runs, nullptr,
      [&]()
      {
        toTriangles->Modified();
        toTriangles->Update();
      });
    std::printf("%9lld | %12.0f %12.0f %12.0f %8.1f | %12.0f %12.0f %12.0f %8.1f\n", (long long)nt,
      nt / itkFwd, nt / coreFwd, nt / filterFwd, itkFwd / filterFwd, nt / itkBack, nt / coreBack,
      nt / filterBack, itkBack / filterBack);
    if (res == 7)
      largest = dual;
  }
  // A real multi-material contour (row-ordered, coherent memory access).
  if (argc > 2)
  {
    vtkNew<vtkXMLImageDataReader> reader;
    const std::string file = std::string(argv[2]) + "/cit168_labels.vti";
    reader->SetFileName(file.c_str());
    vtkNew<vtkMultiMaterialDualContouring> dc;
    dc->SetInputConnection(reader->GetOutputPort());
    dc->Update();
    vtkPolyData* contour = dc->GetOutput();
    const double nt = double(contour->GetNumberOfCells());
    vtkNew<vtkTrianglesToSimplexMesh> toSimplex;
    toSimplex->SetInputData(contour);
    const double fwd = Median(runs, nullptr,
      [&]()
      {
        toSimplex->Modified();
        toSimplex->Update();
      });
    vtkNew<vtkSimplexMeshToTriangles> toTriangles;
    toTriangles->SetInputConnection(toSimplex->GetOutputPort());
    const double back = Median(runs, nullptr,
      [&]()
      {
        toTriangles->Modified();
        toTriangles->Update();
      });
    std::printf("CIT168 contour, %.0f triangles, 32 labels: filter forward %.0f/s, back %.0f/s\n",
      nt, nt / fwd, nt / back);
  }
  // Topology operations per second on the 131k-triangle sphere's dual: TO2 on random cells,
  // then TO1 on each new edge (undoing it); and resolution control to half the cells.
  {
    mm::SimplexEditor editor(largest);
    std::mt19937 rng(1);
    const int n = 20000;
    int applied = 0;
    const auto a = std::chrono::steady_clock::now();
    for (int i = 0; i < n; ++i)
    {
      const int64_t f = rng() % editor.NumberOfEditorFaces();
      if (!editor.FaceAlive(f))
        continue;
      const int64_t v = editor.NumberOfEditorVertices();
      if (editor.TO2(f).empty())
      {
        ++applied;
        applied += editor.TO1Edge(v, v + 1).empty();
      }
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
    std::printf("TO2 + TO1 on a %lld-cell mesh: %d operations in %.3f s: %.0f operations/s\n",
      (long long)largest.NumberOfFaces(), applied, s, applied / s);
    mm::SimplexEditor editor2(largest);
    mm::ResolutionResult r;
    const auto b = std::chrono::steady_clock::now();
    mm::ControlResolution(editor2, 0, largest.NumberOfFaces() / 2, 10, r);
    const double s2 = std::chrono::duration<double>(std::chrono::steady_clock::now() - b).count();
    const int64_t ops = r.Merges + r.Splits + r.Exchanges;
    std::printf("resolution control %lld -> %lld cells: %lld operations (%lld refused) in %.3f s: "
                "%.0f operations/s; hexagons %.2f -> %.2f\n",
      (long long)r.Before.Faces, (long long)r.After.Faces, (long long)ops, (long long)r.Refused, s2,
      ops / s2, r.Before.HexagonFraction, r.After.HexagonFraction);
  }
  return EXIT_SUCCESS;
}
