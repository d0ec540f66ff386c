// SPDX-License-Identifier: BSD-3-Clause
// Export for volume meshing, end to end with Debian's tetgen (1.5): the bundled CIT168 atlas
// (32 nuclei) contoured, smoothed with the defaults, and deformed to its T1w template with the
// defaults (Simplex Mesh To Triangles, Automatic placement), and from ../shared/data the
// TotalSegmentator organs (61 labels) and the AAL atlas (116 regions) contoured and smoothed,
// and the frog (25 tissues, 1.9 M triangles) smoothed,
// each written by vtkTetGenWriter (.smesh; one case as .poly) and meshed with
// `tetgen -pq1.4AYQ`. Asserted: tetgen exits 0; vtkTetGenReader reads its tetrahedra, every one
// positively oriented and carrying a label of the mesh (or the background, in an enclosed
// pocket); every label's tetrahedra add up to the volume its surface encloses (relative 1e-8);
// the tetrahedra fill exactly the union of the labels. Printed: per case the regions, the
// tetrahedra and the worst relative volume difference.
#include "mmMeshCheck.h"
#include "mmTestMacros.h"
#include "mmTestReaders.h"
#include "mmTestVTK.h"
#include "mmvtkMeshInput.h"
#include "vtkMultiMaterialDualContouring.h"
#include "vtkMultiMaterialSimplexDeformation.h"
#include "vtkMultiMaterialSurfaceSmoothing.h"
#include "mmvtkSimplexMeshIO.h"
#include "vtkSimplexMeshToTriangles.h"
#include "vtkTetGenReader.h"
#include "vtkTetGenWriter.h"
#include "vtkTrianglesToSimplexMesh.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkTimerLog.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLImageDataReader.h>
#include <vtksys/SystemTools.hxx>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

namespace
{
std::string tetgen, work;

void Mesh(const std::string& name, vtkPolyData* surface, const char* ext = ".smesh")
{
  const std::string base = work + "/" + name;
  vtkNew<vtkTetGenWriter> writer;
  writer->SetInputData(surface);
  writer->SetFileName((base + ext).c_str());
  EXPECT(writer->Write() == 1, "%s: the writer failed", name.c_str());
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  const std::string command = tetgen + " -pq1.4AYQ " + base + ext + " > " + base + ".log 2>&1";
  const int rc = std::system(command.c_str());
  timer->StopTimer();
  EXPECT(rc == 0, "%s: '%s' returned %d", name.c_str(), command.c_str(), rc);
  if (rc != 0)
    return;
  vtkNew<vtkTetGenReader> reader;
  reader->SetFileName((base + ".1.ele").c_str());
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  vtkDataArray* labels = grid->GetCellData()->GetArray("Label");
  EXPECT(labels && grid->GetNumberOfCells() > 0, "%s: no labelled tetrahedra", name.c_str());
  if (!labels)
    return;
  // Surface volumes per label.
  std::vector<double> P;
  std::vector<int64_t> T, pairs;
  mmvtk::ReadPoints(surface, P);
  mmvtk::ReadLabeledTriangles(surface, T, pairs);
  const auto stats = mm::AnalyzeLabelSurfaces(P.data(), static_cast<int64_t>(P.size() / 3),
    T.data(), static_cast<int64_t>(T.size() / 3), pairs.data(), 0);
  std::map<int64_t, double> want, got;
  double total = 0;
  for (const auto& s : stats)
  {
    want[s.Label] = s.Volume;
    total += s.Volume;
  }
  int64_t negative = 0, strangers = 0;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    const vtkIdType* q;
    vtkIdType n;
    grid->GetCellPoints(c, n, q);
    double p[4][3];
    for (int k = 0; k < 4; ++k)
      grid->GetPoint(q[k], p[k]);
    double e[3][3];
    for (int k = 0; k < 3; ++k)
      for (int a = 0; a < 3; ++a)
        e[k][a] = p[k + 1][a] - p[0][a];
    const double v = (e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
                       e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
                       e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0])) /
      6.0;
    negative += !(v > 0);
    const int64_t l = static_cast<int64_t>(labels->GetTuple1(c));
    strangers += l != 0 && !want.count(l);
    got[l] += v;
  }
  double worst = 0, pockets = got.count(0) ? got[0] : 0.0, sum = 0;
  for (const auto& w : want)
  {
    const double d = std::fabs(got[w.first] - w.second) / std::fabs(w.second);
    worst = std::max(worst, d);
    EXPECT(d <= 1e-8, "%s, label %lld: tetrahedra %.9g, surface %.9g", name.c_str(),
      (long long)w.first, got[w.first], w.second);
    sum += got[w.first];
  }
  std::printf("| %s | %lld | %lld | %lld | %.1e | %.3g | %.1f s |\n", name.c_str(),
    (long long)(T.size() / 3), (long long)writer->GetNumberOfRegions(),
    (long long)grid->GetNumberOfCells(), worst, pockets, timer->GetElapsedTime());
  std::fflush(stdout);
  EXPECT(negative == 0, "%s: %lld tetrahedra not positive", name.c_str(), (long long)negative);
  EXPECT(strangers == 0, "%s: %lld tetrahedra with a label not in the mesh", name.c_str(),
    (long long)strangers);
  EXPECT(std::fabs(sum - total) <= 1e-8 * total, "%s: the labels' tetrahedra fill %.9g of %.9g",
    name.c_str(), sum, total);
}

// Bad input: a clear error, nothing written or read.
void BadInput(vtkPolyData* surface)
{
  auto errorsOf = [](vtkObject* o, vtkSmartPointer<mmtest::ErrorText>& text)
  {
    text = vtkSmartPointer<mmtest::ErrorText>::New();
    o->AddObserver(vtkCommand::ErrorEvent, text);
  };
  vtkSmartPointer<mmtest::ErrorText> text;
  {
    vtkNew<vtkTetGenWriter> w;
    errorsOf(w, text);
    w->SetInputData(surface);
    w->SetFileName((work + "/wrong.txt").c_str());
    w->Write();
    EXPECT(text->Text.find("must end in .smesh or .poly") != std::string::npos &&
        !vtksys::SystemTools::FileExists(work + "/wrong.txt"),
      "wrong extension: '%s'", text->Text.c_str());
  }
  {
    vtkNew<vtkPolyData> bare;
    bare->SetPoints(surface->GetPoints());
    bare->SetPolys(surface->GetPolys());
    vtkNew<vtkTetGenWriter> w;
    errorsOf(w, text);
    w->SetInputData(bare);
    w->SetFileName((work + "/bare.smesh").c_str());
    w->Write();
    EXPECT(text->Text.find("BoundaryLabels") != std::string::npos &&
        !vtksys::SystemTools::FileExists(work + "/bare.smesh"),
      "no labels: '%s'", text->Text.c_str());
  }
  {
    vtkNew<vtkTetGenReader> r;
    errorsOf(r, text);
    r->SetFileName((work + "/missing.1.ele").c_str());
    r->Update();
    EXPECT(text->Text.find("Cannot open") != std::string::npos &&
        r->GetOutput()->GetNumberOfCells() == 0,
      "missing file: '%s'", text->Text.c_str());
  }
  std::printf("bad input: 3 cases refused with a clear error\n");
}

vtkSmartPointer<vtkPolyData> Copy(vtkAlgorithm* a)
{
  a->Update();
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->ShallowCopy(vtkPolyData::SafeDownCast(a->GetOutputDataObject(0)));
  return pd;
}

void Atlas(const std::string& name, vtkImageData* labels, bool raw)
{
  vtkNew<vtkMultiMaterialDualContouring> dc;
  dc->SetInputData(labels);
  vtkNew<vtkMultiMaterialSurfaceSmoothing> sm;
  sm->SetInputConnection(dc->GetOutputPort());
  if (raw)
    Mesh(name + "-raw", Copy(dc));
  Mesh(name + "-smoothed", Copy(sm));
}
}

int main(int argc, char* argv[])
{
  if (argc < 4)
  {
    std::printf("usage: TestTetGen <Testing/Data> <tetgen> <work dir> [<shared data>]\n");
    return 1;
  }
  const std::string data = argv[1];
  tetgen = argv[2];
  work = argv[3];
  vtksys::SystemTools::MakeDirectory(work);
  std::printf("| surface | triangles | region points | tetrahedra | worst label volume "
              "difference | pocket volume | tetgen |\n|---|---|---|---|---|---|---|\n");
  vtkNew<vtkXMLImageDataReader> labels, t1;
  labels->SetFileName((data + "/cit168_labels.vti").c_str());
  t1->SetFileName((data + "/cit168_t1w.vti").c_str());
  vtkNew<vtkMultiMaterialDualContouring> dc;
  dc->SetInputConnection(labels->GetOutputPort());
  vtkNew<vtkMultiMaterialSurfaceSmoothing> sm;
  sm->SetInputConnection(dc->GetOutputPort());
  BadInput(Copy(dc));
  Mesh("cit168-raw", Copy(dc));
  Mesh("cit168-smoothed", Copy(sm));
  Mesh("cit168-smoothed-poly", Copy(sm), ".poly");
  vtkNew<vtkTrianglesToSimplexMesh> simplex;
  simplex->SetInputConnection(dc->GetOutputPort());
  vtkNew<vtkMultiMaterialSimplexDeformation> deform;
  deform->SetInputConnection(simplex->GetOutputPort());
  deform->SetInputConnection(1, t1->GetOutputPort());
  vtkNew<vtkSimplexMeshToTriangles> back;
  back->SetInputConnection(deform->GetOutputPort());
  back->UpdateTimeStep(100);
  auto deformed = vtkSmartPointer<vtkPolyData>::New();
  deformed->ShallowCopy(back->GetOutput());
  Mesh("cit168-deformed", deformed);
  if (argc > 4)
  {
    const std::string dir = argv[4];
    const char* files[][2] = {
      { "ct_abdomen_totalsegmentator/example_seg_fast_force_split.nii.gz", "totalseg" },
      { "brain_colin27_aal/aal.nii.gz", "aal" },
      { "frog_tissue_labels/frogtissue.mhd", "frog" },
    };
    for (const auto& f : files)
    {
      const std::string path = dir + "/" + f[0];
      if (vtksys::SystemTools::FileExists(path))
        Atlas(f[1], mmtest::ReadImage(path), std::string(f[1]) != "frog");
      else
        std::printf("| %s | (not found) |\n", f[1]);
    }
  }
  return mmtest::Failures() ? 1 : 0;
}
