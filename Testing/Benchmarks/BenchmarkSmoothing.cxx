// SPDX-License-Identifier: BSD-3-Clause
// Multi-Material Surface Smoothing against vtkWindowedSincPolyDataFilter (Slicer's settings:
// 20 iterations, pass band 0.01, non-manifold smoothing, normalized coordinates) on the same
// dual-contouring meshes, in the same process: median of 5 runs after a warm-up.
// Ours runs with its defaults (10 iterations, volume restoration, the 1-voxel constraint, the
// crossing guard), with the previous defaults (40 iterations, Dual Cell) and with the guard off;
// the exact crossing search (Material Mesh Check's columns, mmIntersections) is timed on the
// smoothed mesh. Run it once per SMP backend (VTK_SMP_BACKEND_IN_USE=Sequential / STDThread).
// Usage: BenchmarkSmoothing <Testing/Data> [<../shared/data>]
#include "mmBenchmarkTiming.h"
#include "mmIntersections.h"
#include "mmTestReaders.h"
#include "mmTestSlicer.h"
#include "mmvtkMeshInput.h"
#include "vtkMultiMaterialDualContouring.h"
#include "vtkMultiMaterialSurfaceSmoothing.h"
#include "mmvtkSimplexMeshIO.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>
#include <vtkXMLImageDataReader.h>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace
{
void Run(const char* name, vtkImageData* labels)
{
  vtkNew<vtkMultiMaterialDualContouring> dc;
  dc->SetInputData(labels);
  dc->Update();
  vtkNew<vtkPolyData> mesh;
  mesh->ShallowCopy(dc->GetOutput());
  vtkNew<vtkMultiMaterialSurfaceSmoothing> ours, previous, unguarded;
  ours->SetInputData(mesh);
  previous->SetInputData(mesh);
  previous->SetNumberOfIterations(40);
  previous->SetConstraint(vtkMultiMaterialSurfaceSmoothing::DUAL_CELL);
  unguarded->SetInputData(mesh);
  unguarded->PreventIntersectionsOff();
  vtkNew<vtkWindowedSincPolyDataFilter> ws;
  ws->SetInputData(mesh);
  mmtest::SlicerSmoothing(ws);
  const double to = mmbench::Median(5, nullptr,
    [&]()
    {
      ours->Modified();
      ours->Update();
    });
  const double tp = mmbench::Median(5, nullptr,
    [&]()
    {
      previous->Modified();
      previous->Update();
    });
  const double tw = mmbench::Median(5, nullptr,
    [&]()
    {
      ws->Modified();
      ws->Update();
    });
  const double tu = mmbench::Median(5, nullptr,
    [&]()
    {
      unguarded->Modified();
      unguarded->Update();
    });
  std::vector<double> P;
  std::vector<int64_t> T, pairs;
  mmvtk::ReadPoints(ours->GetOutput(), P);
  mmvtk::ReadLabeledTriangles(ours->GetOutput(), T, pairs);
  const double tc = mmbench::Median(5, nullptr,
    [&]()
    {
      mm::FindIntersections(
        P.data(), static_cast<int64_t>(P.size() / 3), T.data(), static_cast<int64_t>(T.size() / 3));
    });
  const double mtris = 1e-6 * static_cast<double>(mesh->GetNumberOfCells());
  std::printf("| %s | %lld | %.3f | %.2f | %.3f | %.2f | %.3f | %.2f | %.3f | %.2f | %.3f |\n",
    name, (long long)mesh->GetNumberOfCells(), to, to / mtris, tp, to / tp, tw, to / tw, tu,
    to / tu, tc);
}
}

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::printf("usage: BenchmarkSmoothing <Testing/Data> [<shared data>]\n");
    return 1;
  }
  std::printf("SMP backend %s, %d threads; median of 5 runs\n", vtkSMPTools::GetBackend(),
    vtkSMPTools::GetEstimatedNumberOfThreads());
  std::printf("| labels | triangles | ours s | ours s per M triangles | previous defaults s | ours "
              "/ previous | windowed sinc s | ours / windowed sinc | ours, guard off s | guard "
              "cost (on / off) | exact crossing check s |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|\n");
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName((std::string(argv[1]) + "/cit168_labels.vti").c_str());
  reader->Update();
  Run("CIT168 (32)", reader->GetOutput());
  if (argc > 2)
  {
    const std::string dir = argv[2];
    const char* files[][2] = {
      { "ct_abdomen_totalsegmentator/example_seg_fast_force_split.nii.gz",
        "TotalSegmentator (61)" },
      { "brain_colin27_aal/aal.nii.gz", "AAL (116)" },
      { "frog_tissue_labels/frogtissue.mhd", "frog (25)" },
    };
    for (const auto& f : files)
    {
      const std::string path = dir + "/" + f[0];
      if (vtksys::SystemTools::FileExists(path))
        Run(f[1], mmtest::ReadImage(path));
    }
  }
  return 0;
}
