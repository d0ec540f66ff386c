// SPDX-License-Identifier: BSD-3-Clause
// The VTK filters: bad input (clear error, empty output, input untouched), label types,
// world placement (origin, spacing, direction), cell labels, iso-value mode, padding,
// progress and abort, Material Mesh Check and Extract Material Surfaces.
#include "mmMeshCheck.h"
#include "mmTestMacros.h"
#include "vtkExtractMaterialSurfaces.h"
#include "vtkMaterialMeshCheck.h"
#include "mmvtkMeshInput.h"
#include "vtkMultiMaterialDualContouring.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkCompositeDataSet.h>
#include <vtkDoubleArray.h>
#include <vtkExecutive.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkIntArray.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkShortArray.h>
#include <vtkSignedCharArray.h>
#include <vtkTable.h>
#include <vtkTypeInt64Array.h>
#include <vtkTypeUInt32Array.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace
{

// Records errors and warnings instead of printing them.
class Messages : public vtkCommand
{
public:
  static Messages* New() { return new Messages; }
  std::string Errors, Warnings;
  int Progress = 0;
  double LastProgress = -1;
  double MaxBelowOne = -1;
  bool Monotone = true;
  double AbortAt = 2;
  void Execute(vtkObject* caller, unsigned long event, void* data) override
  {
    if (event == vtkCommand::ErrorEvent)
      Errors += static_cast<const char*>(data);
    else if (event == vtkCommand::WarningEvent)
      Warnings += static_cast<const char*>(data);
    else if (event == vtkCommand::ProgressEvent)
    {
      const double p = *static_cast<double*>(data);
      Monotone = Monotone && p >= LastProgress;
      LastProgress = p;
      if (p < 1.0)
        MaxBelowOne = std::max(MaxBelowOne, p);
      ++Progress;
      if (p >= AbortAt)
        static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
    }
  }
  void Clear()
  {
    Errors.clear();
    Warnings.clear();
    Progress = 0;
    LastProgress = -1;
    MaxBelowOne = -1;
    Monotone = true;
  }
};

template <typename ArrayT>
vtkSmartPointer<vtkImageData> Image(int nx, int ny, int nz, bool cells = false)
{
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(nx + (cells ? 1 : 0), ny + (cells ? 1 : 0), nz + (cells ? 1 : 0));
  vtkNew<ArrayT> a;
  a->SetName("labels");
  a->SetNumberOfValues(vtkIdType(nx) * ny * nz);
  a->Fill(0);
  if (cells)
    img->GetCellData()->SetScalars(a);
  else
    img->GetPointData()->SetScalars(a);
  return img;
}

vtkDataArray* Labels(vtkImageData* img)
{
  return img->GetPointData()->GetScalars() ? img->GetPointData()->GetScalars()
                                           : img->GetCellData()->GetScalars();
}

void Box(vtkImageData* img, int i0, int i1, int j0, int j1, int k0, int k1, double value)
{
  int d[3];
  img->GetDimensions(d);
  const bool cells = img->GetCellData()->GetScalars() != nullptr;
  const int nx = d[0] - cells, ny = d[1] - cells;
  for (int k = k0; k <= k1; ++k)
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        Labels(img)->SetComponent(i + nx * (j + ny * k), 0, value);
}

struct Result
{
  vtkSmartPointer<vtkPolyData> Mesh;
  std::vector<mm::LabelSurfaceStats> Stats;
};

Result Analyze(vtkPolyData* mesh)
{
  Result r;
  r.Mesh = mesh;
  std::vector<double> pts(3 * mesh->GetNumberOfPoints());
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
    mesh->GetPoint(p, &pts[3 * p]);
  std::vector<int64_t> tris, pairs;
  mmvtk::ReadLabeledTriangles(mesh, tris, pairs);
  r.Stats = mm::AnalyzeLabelSurfaces(pts.data(), mesh->GetNumberOfPoints(), tris.data(),
    static_cast<int64_t>(pairs.size() / 2), pairs.data(), 0);
  return r;
}

bool AllClosed(const Result& r)
{
  bool ok = !r.Stats.empty();
  for (const auto& s : r.Stats)
    ok = ok && s.ClosedManifold() && s.Oriented && s.Volume > 0;
  return ok;
}

Result Run(vtkDataObject* input, Messages* msgs, vtkMultiMaterialDualContouring* f = nullptr)
{
  vtkNew<vtkMultiMaterialDualContouring> local;
  if (!f)
    f = local;
  f->AddObserver(vtkCommand::ErrorEvent, msgs);
  f->AddObserver(vtkCommand::WarningEvent, msgs);
  f->AddObserver(vtkCommand::ProgressEvent, msgs);
  f->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, msgs);
  f->SetInputDataObject(input);
  f->Update();
  return Analyze(f->GetOutput());
}

void BadInput()
{
  vtkNew<Messages> m;
  {
    vtkNew<vtkPolyData> notImage;
    auto r = Run(notImage, m);
    EXPECT(m->Errors.find("needs a vtkImageData") != std::string::npos, "%s", m->Errors.c_str());
    EXPECT(r.Mesh->GetNumberOfCells() == 0, "not an image: output not empty");
  }
  {
    m->Clear();
    vtkNew<vtkImageData> img;
    img->SetDimensions(4, 4, 4);
    auto r = Run(img, m);
    EXPECT(m->Errors.find("no label array") != std::string::npos, "%s", m->Errors.c_str());
    EXPECT(r.Mesh->GetNumberOfCells() == 0, "no scalars: output not empty");
  }
  {
    m->Clear();
    auto img = Image<vtkFloatArray>(4, 4, 4);
    Box(img, 1, 2, 1, 2, 1, 2, 2.5);
    const vtkMTimeType before = Labels(img)->GetMTime();
    auto r = Run(img, m);
    EXPECT(m->Errors.find("fractional") != std::string::npos, "%s", m->Errors.c_str());
    EXPECT(r.Mesh->GetNumberOfCells() == 0, "fractional: output not empty");
    EXPECT(Labels(img)->GetMTime() == before && Labels(img)->GetComponent(21, 0) == 2.5,
      "input modified");
  }
  {
    m->Clear();
    vtkNew<vtkImageData> img;
    img->SetExtent(0, -1, 0, -1, 0, -1);
    vtkNew<vtkIntArray> a;
    img->GetPointData()->SetScalars(a);
    auto r = Run(img, m);
    EXPECT(m->Errors.find("empty extent") != std::string::npos, "%s", m->Errors.c_str());
  }
  {
    m->Clear();
    auto img = Image<vtkIntArray>(6, 6, 1);
    Box(img, 1, 3, 1, 3, 0, 0, 1);
    auto r = Run(img, m);
    EXPECT(m->Errors.find("one voxel thick along Z") != std::string::npos, "%s", m->Errors.c_str());
    EXPECT(r.Mesh->GetNumberOfCells() == 0, "thin: output not empty");
  }
  {
    m->Clear();
    auto img = Image<vtkIntArray>(5, 5, 5);
    Box(img, 1, 3, 1, 3, 1, 3, 3);
    vtkNew<vtkMultiMaterialDualContouring> f;
    f->AddLabel(3);
    f->AddLabel(99);
    auto r = Run(img, m, f);
    EXPECT(m->Warnings.find("99 does not occur") != std::string::npos, "%s", m->Warnings.c_str());
    EXPECT(m->Errors.empty() && AllClosed(r), "absent label: %s", m->Errors.c_str());
  }
  {
    m->Clear();
    auto img = Image<vtkIntArray>(5, 5, 5);
    auto r = Run(img, m);
    EXPECT(m->Errors.empty() && m->Warnings.empty(), "all background: %s", m->Errors.c_str());
    EXPECT(r.Mesh->GetNumberOfCells() == 0 && r.Mesh->GetNumberOfPoints() == 0, "not empty");
    EXPECT(r.Mesh->GetCellData()->GetArray("BoundaryLabels") != nullptr, "no BoundaryLabels");
  }
  {
    m->Clear();
    vtkNew<vtkImageData> img;
    img->SetDimensions(4, 4, 4);
    vtkNew<vtkDoubleArray> a;
    a->SetNumberOfComponents(3);
    a->SetNumberOfTuples(64);
    a->Fill(0);
    img->GetPointData()->SetScalars(a);
    Run(img, m);
    EXPECT(m->Errors.find("3 components") != std::string::npos, "%s", m->Errors.c_str());
  }
}

void LabelTypes()
{
  vtkNew<Messages> m;
  {
    // Negative labels; short array type kept.
    auto img = Image<vtkShortArray>(8, 8, 8);
    Box(img, 1, 3, 1, 6, 1, 6, -5);
    Box(img, 4, 6, 1, 6, 1, 6, 7);
    auto r = Run(img, m);
    EXPECT(AllClosed(r) && r.Stats.size() == 2 && r.Stats[0].Label == -5 && r.Stats[1].Label == 7,
      "negative labels");
    EXPECT(r.Mesh->GetCellData()->GetArray("BoundaryLabels")->GetDataType() == VTK_SHORT, "type");
  }
  {
    // 64-bit labels above 2^32 survive exactly.
    const int64_t big = (int64_t(1) << 40) + 3;
    auto img = Image<vtkTypeInt64Array>(8, 8, 8);
    Box(img, 1, 3, 1, 6, 1, 6, static_cast<double>(big));
    Box(img, 4, 6, 1, 6, 1, 6, static_cast<double>(big + 2));
    auto r = Run(img, m);
    auto* bl = vtkTypeInt64Array::SafeDownCast(r.Mesh->GetCellData()->GetArray("BoundaryLabels"));
    bool exact = bl != nullptr;
    for (vtkIdType t = 0; bl && t < bl->GetNumberOfTuples(); ++t)
      exact = exact && (bl->GetValue(2 * t) == big || bl->GetValue(2 * t) == big + 2);
    EXPECT(AllClosed(r) && exact, "64-bit labels");
  }
  {
    // Float labels holding whole numbers are labels; output as int64.
    auto img = Image<vtkFloatArray>(6, 6, 6);
    Box(img, 1, 4, 1, 4, 1, 4, 4);
    auto r = Run(img, m);
    EXPECT(m->Errors.empty() && AllClosed(r), "float labels");
    EXPECT(
      r.Mesh->GetCellData()->GetArray("BoundaryLabels")->GetDataType() == VTK_TYPE_INT64, "type");
  }
}

// Points, triangles and label pairs of a mesh, for exact comparisons.
struct Flat
{
  std::vector<float> Points;
  std::vector<vtkIdType> Tris;
  std::vector<double> Labels;
};

Flat Flatten(vtkPolyData* mesh)
{
  Flat f;
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    double x[3];
    mesh->GetPoint(p, x);
    f.Points.insert(f.Points.end(), { float(x[0]), float(x[1]), float(x[2]) });
  }
  vtkIdType n;
  const vtkIdType* ids;
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    it->GetCurrentCell(n, ids);
    f.Tris.insert(f.Tris.end(), ids, ids + n);
  }
  vtkDataArray* bl = mesh->GetCellData()->GetArray("BoundaryLabels");
  for (vtkIdType t = 0; bl && t < bl->GetNumberOfTuples(); ++t)
    f.Labels.insert(f.Labels.end(), { bl->GetComponent(t, 0), bl->GetComponent(t, 1) });
  return f;
}

// The labels of `ref` (0..5, seeded random blobs) as type ArrayT, each nonzero v as map(v).
template <typename ArrayT, typename M>
vtkSmartPointer<vtkImageData> Converted(vtkImageData* ref, M map)
{
  int d[3];
  ref->GetDimensions(d);
  auto img = Image<ArrayT>(d[0], d[1], d[2]);
  vtkDataArray* in = Labels(ref);
  for (vtkIdType p = 0; p < in->GetNumberOfTuples(); ++p)
  {
    const double v = in->GetComponent(p, 0);
    Labels(img)->SetComponent(p, 0, v == 0 ? 0.0 : map(v));
  }
  return img;
}

// Every array type gives the same mesh as the bytes it was made from, whether its labels fit a
// byte (filled as bytes while their range is found), need a wider block (the byte fill is
// dropped and redone), or are floats beyond int32 (the exact path); with a selection too. A
// fraction or NaN anywhere, even after whole rows of good values, is an error.
void LabelTypesAgree()
{
  vtkNew<Messages> m;
  auto ref = Image<vtkUnsignedCharArray>(23, 19, 17);
  std::mt19937 rng(17);
  for (int b = 0; b < 40; ++b)
  {
    std::uniform_int_distribution<int> x(0, 20), y(0, 16), z(0, 14), l(1, 5), s(1, 4);
    const int i = x(rng), j = y(rng), k = z(rng), w = s(rng);
    Box(ref, i, std::min(i + w, 22), j, std::min(j + w, 18), k, std::min(k + w, 16), l(rng));
  }
  const Flat expect = Flatten(Run(ref, m).Mesh);
  EXPECT(expect.Tris.size() > 3000 && m->Errors.empty(), "reference: %zu", expect.Tris.size());
  auto same = [&](vtkImageData* img, double scale, double shift, const char* what,
                vtkMultiMaterialDualContouring* f = nullptr, const Flat* want = nullptr)
  {
    m->Clear();
    const Flat got = Flatten(Run(img, m, f).Mesh);
    const Flat& w = want ? *want : expect;
    bool labels = got.Labels.size() == w.Labels.size();
    for (size_t n = 0; labels && n < w.Labels.size(); ++n)
      labels = got.Labels[n] == (w.Labels[n] == 0 ? 0.0 : w.Labels[n] * scale + shift);
    EXPECT(m->Errors.empty() && got.Points == w.Points && got.Tris == w.Tris && labels,
      "%s: %zu/%zu triangles, labels %d, errors %s", what, got.Tris.size() / 3, w.Tris.size() / 3,
      labels, m->Errors.c_str());
  };
  auto id = [](double v) { return v; };
  same(Converted<vtkSignedCharArray>(ref, id), 1, 0, "int8");
  same(Converted<vtkShortArray>(ref, id), 1, 0, "int16");
  same(Converted<vtkIntArray>(ref, id), 1, 0, "int32");
  same(Converted<vtkTypeUInt32Array>(ref, id), 1, 0, "uint32");
  same(Converted<vtkTypeInt64Array>(ref, id), 1, 0, "int64");
  same(Converted<vtkFloatArray>(ref, id), 1, 0, "float");
  same(Converted<vtkDoubleArray>(ref, id), 1, 0, "double");
  // Wider values, same order: the same triangles.
  auto wide = [](double v) { return 1000 * v + 7; };
  same(Converted<vtkShortArray>(ref, wide), 1000, 7, "int16 x1000");
  same(Converted<vtkIntArray>(ref, wide), 1000, 7, "int32 x1000");
  same(Converted<vtkFloatArray>(ref, wide), 1000, 7, "float x1000");
  auto huge = [](double v) { return v * 4294967296.0; }; // beyond int32, exact in float
  same(Converted<vtkFloatArray>(ref, huge), 4294967296.0, 0, "float x2^32");
  same(Converted<vtkDoubleArray>(ref, huge), 4294967296.0, 0, "double x2^32");
  same(Converted<vtkTypeInt64Array>(ref, huge), 4294967296.0, 0, "int64 x2^32");
  {
    // A selection: the block holds the selected labels only (the others become background).
    vtkNew<vtkMultiMaterialDualContouring> r;
    r->AddLabel(2);
    r->AddLabel(4);
    m->Clear();
    const Flat want = Flatten(Run(ref, m, r).Mesh);
    vtkNew<vtkMultiMaterialDualContouring> f;
    f->AddLabel(2007);
    f->AddLabel(4007);
    same(Converted<vtkIntArray>(ref, wide), 1000, 7, "int32 selection", f, &want);
    vtkNew<vtkMultiMaterialDualContouring> g;
    g->AddLabel(2007);
    g->AddLabel(4007);
    same(Converted<vtkFloatArray>(ref, wide), 1000, 7, "float selection", g, &want);
  }
  const double bad[] = { 2.5, std::nan(""), HUGE_VAL, 1e300 };
  for (int b = 0; b < 4; ++b)
  {
    auto img = Converted<vtkDoubleArray>(ref, id);
    Labels(img)->SetComponent(22 + 23 * (18 + 19 * 16), 0, bad[b]); // the last voxel
    m->Clear();
    auto r = Run(img, m);
    EXPECT(!m->Errors.empty() && r.Mesh->GetNumberOfCells() == 0, "bad value %g: %s", bad[b],
      m->Errors.c_str());
  }
  {
    auto img = Converted<vtkFloatArray>(ref, id);
    Labels(img)->SetComponent(11 + 23 * (9 + 19 * 8), 0, 3.25); // in the middle
    m->Clear();
    auto r = Run(img, m);
    EXPECT(m->Errors.find("fractional") != std::string::npos && r.Mesh->GetNumberOfCells() == 0,
      "float fraction: %s", m->Errors.c_str());
  }
}

void Placement()
{
  vtkNew<Messages> m;
  for (int cells = 0; cells < 2; ++cells)
  {
    auto img = Image<vtkUnsignedCharArray>(7, 8, 9, cells != 0);
    img->SetOrigin(10, -20, 5);
    img->SetSpacing(0.5, 1.0, 2.0);
    img->SetDirectionMatrix(0, -1, 0, 1, 0, 0, 0, 0, 1); // 90 degrees about z
    Box(img, 2, 2, 3, 3, 4, 4, 1);                       // one voxel
    auto r = Run(img, m);
    EXPECT(AllClosed(r) && r.Mesh->GetNumberOfPoints() == 8, "placement %d", cells);
    double c[3] = { 0, 0, 0 }, x[3];
    for (vtkIdType p = 0; p < r.Mesh->GetNumberOfPoints(); ++p)
    {
      r.Mesh->GetPoint(p, x);
      for (int a = 0; a < 3; ++a)
        c[a] += x[a] / 8.0;
    }
    double expected[3];
    const double o = cells ? 0.5 : 0.0; // cell labels sit at cell centres
    img->TransformContinuousIndexToPhysicalPoint(2 + o, 3 + o, 4 + o, expected);
    const double err =
      std::fabs(c[0] - expected[0]) + std::fabs(c[1] - expected[1]) + std::fabs(c[2] - expected[2]);
    EXPECT(err < 1e-5, "centroid (%g %g %g) expected (%g %g %g)", c[0], c[1], c[2], expected[0],
      expected[1], expected[2]);
    // A voxel becomes a box of 1/3 of the spacing: volume 1/27 of a voxel's.
    EXPECT(std::fabs(r.Stats[0].Volume - 1.0 / 27.0) < 1e-5, "volume %g", r.Stats[0].Volume);
  }
}

void IsoValue()
{
  vtkNew<Messages> m;
  const int n = 40;
  vtkNew<vtkImageData> img;
  img->SetDimensions(n, n, n);
  img->SetSpacing(0.5, 0.5, 0.5);
  vtkNew<vtkFloatArray> a;
  a->SetName("field");
  a->SetNumberOfValues(n * n * n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        const double x = i - 19.3, y = j - 19.6, z = k - 19.1;
        a->SetValue(
          i + n * (j + n * k), static_cast<float>(20.0 - std::sqrt(x * x + y * y + z * z)));
      }
  img->GetPointData()->SetScalars(a);
  vtkNew<vtkMultiMaterialDualContouring> f;
  f->SetContourMode(vtkMultiMaterialDualContouring::ISO_VALUE);
  f->SetIsoValue(8.0); // radius 12 voxels = 6 world units
  auto r = Run(img, m, f);
  const double expected = 4.0 / 3.0 * M_PI * 216.0;
  EXPECT(AllClosed(r) && r.Stats.size() == 1 && r.Stats[0].EulerCharacteristic == 2, "iso sphere");
  EXPECT(std::fabs(r.Stats[0].Volume / expected - 1) < 0.02, "iso volume %g vs %g",
    r.Stats[0].Volume, expected);
  std::printf("iso sphere: volume %.2f (exact %.2f), %lld triangles\n", r.Stats[0].Volume, expected,
    (long long)r.Stats[0].Triangles);
  // A sphere cut by the image border: padded, it closes.
  f->SetIsoValue(-2.0); // radius 22 voxels > half the image
  r = Run(img, m, f);
  EXPECT(AllClosed(r), "iso sphere cut by the border");
}

void PaddingProgressAbort()
{
  vtkNew<Messages> m;
  auto img = Image<vtkIntArray>(30, 30, 30);
  Box(img, 0, 14, 0, 29, 0, 29, 1);
  Box(img, 15, 29, 0, 29, 0, 14, 2);
  Box(img, 10, 20, 10, 20, 10, 20, 3);
  auto r = Run(img, m);
  EXPECT(AllClosed(r) && r.Stats.size() == 3, "padded");
  EXPECT(m->Progress >= 10 && m->Monotone && m->LastProgress == 1.0, "progress events %d last %g",
    m->Progress, m->LastProgress);
  vtkNew<vtkMultiMaterialDualContouring> f;
  f->SetPadBoundary(false);
  r = Run(img, m, f);
  bool open = false;
  for (const auto& s : r.Stats)
    open = open || s.BoundaryEdges > 0;
  EXPECT(open, "no padding: surfaces touching the border must be open");
  // Abort part-way: empty output, no error.
  m->Clear();
  m->AbortAt = 0.3;
  vtkNew<vtkMultiMaterialDualContouring> g;
  r = Run(img, m, g);
  EXPECT(r.Mesh->GetNumberOfCells() == 0 && m->MaxBelowOne < 0.6, "abort: %lld cells, progress %g",
    (long long)r.Mesh->GetNumberOfCells(), m->MaxBelowOne);
  EXPECT(m->Errors.empty(), "abort: %s", m->Errors.c_str());
  // QEF placement and boundary smoothing keep the topology.
  for (int mode = 0; mode < 2; ++mode)
  {
    vtkNew<Messages> mm2;
    vtkNew<vtkMultiMaterialDualContouring> h;
    h->SetVertexPlacement(
      mode == 0 ? vtkMultiMaterialDualContouring::QEF : vtkMultiMaterialDualContouring::MASS_POINT);
    h->SetBoundarySmoothing(mode == 1);
    auto rr = Run(img, mm2, h);
    EXPECT(AllClosed(rr) && rr.Stats.size() == 3, "mode %d", mode);
  }
}

void CheckAndExtract()
{
  auto img = Image<vtkIntArray>(12, 12, 6);
  for (int k = 0; k < 6; ++k)
    for (int j = 0; j < 12; ++j)
      for (int i = 0; i < 12; ++i)
        Labels(img)->SetComponent(i + 12 * (j + 12 * k), 0, 1 + (i >= 6) + 2 * (j >= 6));
  vtkNew<vtkMultiMaterialDualContouring> dc;
  dc->SetInputData(img);
  vtkNew<vtkMaterialMeshCheck> check;
  check->SetInputConnection(dc->GetOutputPort());
  check->Update();
  vtkTable* t = check->GetOutput();
  EXPECT(t->GetNumberOfRows() == 4, "rows %lld", (long long)t->GetNumberOfRows());
  for (vtkIdType r = 0; r < t->GetNumberOfRows(); ++r)
  {
    EXPECT(t->GetValueByName(r, "Label").ToInt() == r + 1, "label");
    EXPECT(t->GetValueByName(r, "BoundaryEdges").ToInt() == 0 &&
        t->GetValueByName(r, "NonManifoldEdges").ToInt() == 0 &&
        t->GetValueByName(r, "NonManifoldVertices").ToInt() == 0 &&
        t->GetValueByName(r, "Oriented").ToInt() == 1 &&
        t->GetValueByName(r, "EulerCharacteristic").ToInt() == 2 &&
        t->GetValueByName(r, "Genus").ToDouble() == 0 &&
        t->GetValueByName(r, "Volume").ToDouble() > 100,
      "row %lld", (long long)r);
  }
  vtkNew<vtkExtractMaterialSurfaces> ex;
  ex->SetInputConnection(dc->GetOutputPort());
  ex->Update();
  vtkMultiBlockDataSet* mb = ex->GetOutput();
  EXPECT(mb->GetNumberOfBlocks() == 4, "blocks %u", mb->GetNumberOfBlocks());
  for (unsigned b = 0; b < mb->GetNumberOfBlocks(); ++b)
  {
    auto* block = vtkPolyData::SafeDownCast(mb->GetBlock(b));
    const char* name = mb->GetMetaData(b)->Get(vtkCompositeDataSet::NAME());
    EXPECT(
      block && name && std::string(name) == "Label " + std::to_string(b + 1), "block %u name", b);
    auto r = Analyze(block);
    bool found = false;
    for (const auto& s : r.Stats)
      if (s.Label == int64_t(b + 1))
        found = s.ClosedManifold() && s.Oriented && s.Volume > 100 &&
          s.Triangles == block->GetNumberOfCells();
    EXPECT(found, "block %u closed outward", b);
    bool first = true;
    auto* bl = block->GetCellData()->GetArray("BoundaryLabels");
    for (vtkIdType c = 0; c < bl->GetNumberOfTuples(); ++c)
      first = first && bl->GetComponent(c, 0) == b + 1;
    EXPECT(first, "block %u labels reordered to (L, neighbour)", b);
  }
  ex->AddLabel(2);
  ex->Update();
  EXPECT(ex->GetOutput()->GetNumberOfBlocks() == 1, "one chosen label");
  // Bad input for the check.
  vtkNew<Messages> m;
  vtkNew<vtkPolyData> bare;
  vtkNew<vtkMaterialMeshCheck> c2;
  c2->AddObserver(vtkCommand::ErrorEvent, m);
  c2->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, m);
  c2->SetInputData(bare);
  c2->Update();
  EXPECT(
    m->Errors.find("no cell array 'BoundaryLabels'") != std::string::npos, "%s", m->Errors.c_str());
  m->Clear();
  vtkNew<vtkPolyData> one;
  vtkNew<vtkIntArray> bl;
  bl->SetName("BoundaryLabels");
  one->GetCellData()->AddArray(bl);
  c2->SetInputData(one);
  c2->Update();
  EXPECT(m->Errors.find("1 component") != std::string::npos, "%s", m->Errors.c_str());
}
}

int main()
{
  BadInput();
  LabelTypes();
  LabelTypesAgree();
  Placement();
  IsoValue();
  PaddingProgressAbort();
  CheckAndExtract();
  std::printf("%d failures\n", mmtest::Failures());
  return mmtest::Failures() ? EXIT_FAILURE : EXIT_SUCCESS;
}
