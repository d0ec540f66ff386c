// SPDX-License-Identifier: BSD-3-Clause
// Progress and Abort in every long filter, on the bundled CIT168 crop: a full run reports
// progress rising from 0 to 1; a run aborted at its first intermediate progress event returns
// after at most two more events with an empty output (never a partial one), and the next
// update after the abort is cleared gives the full result again.
// Argument: <Testing/Data>.
#include "mmTestMacros.h"

#include "vtkExtractMaterialSurfaces.h"
#include "vtkImageEdgeMap.h"
#include "vtkMaterialMeshCheck.h"
#include "vtkMultiMaterialDualContouring.h"
#include "vtkMultiMaterialSimplexDeformation.h"
#include "vtkMultiMaterialSurfaceSmoothing.h"
#include "vtkNIfTIWorldReader.h"
#include "vtkSimplexMeshToTriangles.h"
#include "vtkSimplexResolutionControl.h"
#include "vtkTrianglesToSimplexMesh.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataSet.h>
#include <vtkImageData.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNIFTIImageWriter.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkTable.h>
#include <vtkXMLImageDataReader.h>

#include <functional>
#include <string>
#include <vector>

namespace
{
struct Watch
{
  vtkAlgorithm* Filter = nullptr;
  std::vector<double> Values;
  bool AbortAtFirst = false;
  int AfterAbort = -1; // events seen after the abort was requested
};

void OnProgress(vtkObject*, unsigned long, void* client, void* call)
{
  auto* w = static_cast<Watch*>(client);
  const double p = *static_cast<double*>(call);
  w->Values.push_back(p);
  if (w->AfterAbort >= 0)
  {
    ++w->AfterAbort;
  }
  else if (w->AbortAtFirst && p > 0 && p < 1)
  {
    w->Filter->AbortExecuteOn();
    w->AfterAbort = 0;
  }
}

vtkIdType Size(vtkDataObject* d)
{
  if (auto* ds = vtkDataSet::SafeDownCast(d))
    return ds->GetNumberOfPoints() + ds->GetNumberOfCells();
  if (auto* t = vtkTable::SafeDownCast(d))
    return t->GetNumberOfRows() * t->GetNumberOfColumns();
  if (auto* mb = vtkMultiBlockDataSet::SafeDownCast(d))
  {
    vtkIdType n = 0;
    for (unsigned b = 0; b < mb->GetNumberOfBlocks(); ++b)
      n += Size(mb->GetBlock(b));
    return n;
  }
  return 0;
}

// Runs `filter` (its inputs already up to date) fully, then aborted, then fully again.
void Check(const char* name, vtkAlgorithm* filter, const std::function<void()>& update)
{
  Watch w;
  w.Filter = filter;
  vtkNew<vtkCallbackCommand> cb;
  cb->SetCallback(OnProgress);
  cb->SetClientData(&w);
  const unsigned long tag = filter->AddObserver(vtkCommand::ProgressEvent, cb);
  filter->Modified();
  update();
  const size_t fullEvents = w.Values.size();
  const vtkIdType full = Size(filter->GetOutputDataObject(0));
  bool monotone = true;
  for (size_t i = 1; i < w.Values.size(); ++i)
    monotone = monotone && w.Values[i] >= w.Values[i - 1];
  size_t intermediate = 0;
  for (double v : w.Values)
    intermediate += v > 0 && v < 1;
  EXPECT(full > 0, "%s: empty full output", name);
  EXPECT(w.Values.size() >= 3 && intermediate >= 1 && monotone && w.Values.back() == 1.0,
    "%s: progress %zu events (%zu intermediate), monotone %d, last %g", name, w.Values.size(),
    intermediate, monotone, w.Values.empty() ? -1.0 : w.Values.back());

  // Aborted at the first intermediate event.
  w = Watch();
  w.Filter = filter;
  w.AbortAtFirst = true;
  filter->Modified();
  update();
  const vtkIdType aborted = Size(filter->GetOutputDataObject(0));
  const int afterAbort = w.AfterAbort;
  EXPECT(w.AfterAbort >= 0 && w.AfterAbort <= 2, "%s: %d progress events after the abort", name,
    w.AfterAbort);
  EXPECT(aborted == 0, "%s: aborted output has %lld points+cells (must be empty)", name,
    (long long)aborted);

  // The abort cleared: the next update recomputes the full result.
  filter->AbortExecuteOff();
  w = Watch();
  w.Filter = filter;
  update();
  const vtkIdType again = Size(filter->GetOutputDataObject(0));
  EXPECT(again == full, "%s: after the abort %lld, before %lld", name, (long long)again,
    (long long)full);
  filter->RemoveObserver(tag);
  std::printf("%-36s progress events %zu, after the abort %d, output %lld -> %lld -> %lld\n", name,
    fullEvents, afterAbort, (long long)full, (long long)aborted, (long long)again);
}
}

int main(int argc, char* argv[])
{
  const std::string data = argc > 1 ? argv[1] : "Testing/Data";
  vtkNew<vtkXMLImageDataReader> labels, t1;
  labels->SetFileName((data + "/cit168_labels.vti").c_str());
  t1->SetFileName((data + "/cit168_t1w.vti").c_str());
  labels->Update();
  t1->Update();

  // The reader, on the T1w crop written as NIfTI.
  {
    vtkNew<vtkNIFTIImageWriter> w;
    w->SetInputConnection(t1->GetOutputPort());
    w->SetFileName("TestProgressAbort_t1w.nii.gz");
    w->Write();
    vtkNew<vtkNIfTIWorldReader> r;
    r->SetFileName("TestProgressAbort_t1w.nii.gz");
    Check("NIfTI World Reader", r, [&] { r->Update(); });
  }

  vtkNew<vtkMultiMaterialDualContouring> dc;
  dc->SetInputConnection(labels->GetOutputPort());
  Check("Multi-Material Dual Contouring", dc, [&] { dc->Update(); });

  vtkNew<vtkMultiMaterialSurfaceSmoothing> smooth;
  smooth->SetInputConnection(dc->GetOutputPort());
  smooth->Update();
  Check("Multi-Material Surface Smoothing", smooth, [&] { smooth->Update(); });

  vtkNew<vtkTrianglesToSimplexMesh> ts;
  ts->SetInputConnection(dc->GetOutputPort());
  ts->Update();
  Check("Triangles To Simplex Mesh", ts, [&] { ts->Update(); });

  vtkNew<vtkSimplexMeshToTriangles> st;
  st->SetInputConnection(ts->GetOutputPort());
  st->Update();
  Check("Simplex Mesh To Triangles", st, [&] { st->Update(); });

  vtkNew<vtkSimplexResolutionControl> res;
  res->SetInputConnection(ts->GetOutputPort());
  res->SetTargetMode(vtkSimplexResolutionControl::CELL_COUNT);
  res->SetTargetCellCount(2 * ts->GetOutput()->GetNumberOfCells());
  res->Update();
  Check("Simplex Resolution Control", res, [&] { res->Update(); });

  vtkNew<vtkImageEdgeMap> edges;
  edges->SetInputConnection(t1->GetOutputPort());
  Check("Image Edge Map", edges, [&] { edges->Update(); });

  vtkNew<vtkMultiMaterialSimplexDeformation> def;
  def->SetInputConnection(0, ts->GetOutputPort());
  def->SetInputConnection(1, edges->GetOutputPort());
  def->SetIterations(10);
  def->Update();
  Check("Multi-Material Simplex Deformation", def, [&] { def->UpdateTimeStep(10); });

  vtkNew<vtkMaterialMeshCheck> check; // the exact crossing search is its long part
  check->SetInputConnection(smooth->GetOutputPort());
  check->Update();
  Check("Material Mesh Check", check, [&] { check->Update(); });

  vtkNew<vtkExtractMaterialSurfaces> blocks;
  blocks->SetInputConnection(dc->GetOutputPort());
  blocks->Update();
  Check("Extract Material Surfaces", blocks, [&] { blocks->Update(); });

  if (mmtest::Failures())
  {
    std::printf("%d failure(s)\n", mmtest::Failures());
    return 1;
  }
  std::printf("progress and abort: every filter as expected\n");
  return 0;
}
