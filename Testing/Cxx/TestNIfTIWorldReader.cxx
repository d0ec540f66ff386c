// SPDX-License-Identifier: BSD-3-Clause
// NIfTI World Reader: synthetic files with a known sform / qform (rotated, anisotropic,
// offset, left-handed, rescaled): every voxel value sits at the world point the header gives
// it. Real atlases (when ../shared/data exists): the cropped CIT168 atlas and its labels on the
// template grid agree voxel for voxel at the same world points. Label names: from the reader and
// from the contouring filter's LabelNamesFile they travel through every filter. Bad input: a
// clear error and an empty output.
// Arguments: <Testing/Data> [<shared data dir>].
#include "mmLabelTable.h"
#include "mmTestMacros.h"
#include "mmTestVTK.h"

#include "vtkExtractMaterialSurfaces.h"
#include "vtkMaterialMeshCheck.h"
#include "vtkMultiMaterialDualContouring.h"
#include "vtkMultiMaterialSimplexDeformation.h"
#include "vtkMultiMaterialSurfaceSmoothing.h"
#include "vtkNIfTIWorldReader.h"
#include "vtkSimplexMeshToTriangles.h"
#include "vtkTrianglesToSimplexMesh.h"

#include <vtkCellData.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkIntArray.h>
#include <vtkMatrix3x3.h>
#include <vtkMatrix4x4.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNIFTIImageWriter.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkXMLImageDataReader.h>
#include <vtksys/SystemTools.hxx>

#include <cmath>
#include <fstream>
#include <string>

namespace
{
void PutFile(const char* name, const char* text)
{
  std::ofstream(name) << text;
}

const int Dims[3] = { 7, 6, 5 };
const double Spacing[3] = { 0.9, 1.1, 1.4 };

int ValueOf(int i, int j, int k)
{
  return i + 100 * j + 10000 * k;
}

vtkSmartPointer<vtkImageData> Indexed()
{
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(Dims[0], Dims[1], Dims[2]);
  img->SetSpacing(Spacing[0], Spacing[1], Spacing[2]);
  vtkNew<vtkIntArray> v;
  v->SetName("v");
  v->SetNumberOfValues(img->GetNumberOfPoints());
  for (int k = 0; k < Dims[2]; ++k)
    for (int j = 0; j < Dims[1]; ++j)
      for (int i = 0; i < Dims[0]; ++i)
        v->SetValue(i + Dims[0] * (j + Dims[1] * k), ValueOf(i, j, k));
  img->GetPointData()->SetScalars(v);
  return img;
}

// Rotation (about z by 30 degrees, then about x by 10) with a translation; optionally the
// third axis flipped (a left-handed sform).
vtkSmartPointer<vtkMatrix4x4> Placement(bool flip)
{
  const double a = vtkMath::RadiansFromDegrees(30.0), b = vtkMath::RadiansFromDegrees(10.0);
  const double rz[3][3] = { { std::cos(a), -std::sin(a), 0 }, { std::sin(a), std::cos(a), 0 },
    { 0, 0, 1 } };
  const double rx[3][3] = { { 1, 0, 0 }, { 0, std::cos(b), -std::sin(b) },
    { 0, std::sin(b), std::cos(b) } };
  auto m = vtkSmartPointer<vtkMatrix4x4>::New();
  const double t[3] = { -12.5, 30.0, 7.25 };
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      double s = 0;
      for (int k = 0; k < 3; ++k)
        s += rx[r][k] * rz[k][c];
      m->SetElement(r, c, (flip && c == 2) ? -s : s);
    }
    m->SetElement(r, 3, t[r]);
  }
  return m;
}

// The world point the writer's contract gives index ijk: M (spacing * ijk).
void Expected(vtkMatrix4x4* m, const int ijk[3], double w[3])
{
  for (int r = 0; r < 3; ++r)
  {
    w[r] = m->GetElement(r, 3);
    for (int c = 0; c < 3; ++c)
      w[r] += m->GetElement(r, c) * Spacing[c] * ijk[c];
  }
}

// The value of the output voxel at world point w (its nearest grid point must be within tol).
bool ValueAt(vtkImageData* img, const double w[3], double& value, double tol = 1e-3)
{
  double c[3];
  img->TransformPhysicalPointToContinuousIndex(w, c);
  int ijk[3];
  int ext[6];
  img->GetExtent(ext);
  for (int a = 0; a < 3; ++a)
  {
    ijk[a] = static_cast<int>(std::lround(c[a]));
    if (std::fabs(c[a] - ijk[a]) > tol || ijk[a] < ext[2 * a] || ijk[a] > ext[2 * a + 1])
      return false;
  }
  value = img->GetPointData()->GetScalars()->GetComponent(img->ComputePointId(ijk), 0);
  return true;
}

std::string Write(const std::string& name, vtkImageData* img, vtkMatrix4x4* sform,
  vtkMatrix4x4* qform, double slope = 1, double inter = 0)
{
  vtkNew<vtkNIFTIImageWriter> w;
  w->SetInputData(img);
  w->SetFileName(name.c_str());
  if (sform)
    w->SetSFormMatrix(sform);
  if (qform)
    w->SetQFormMatrix(qform);
  w->SetRescaleSlope(slope);
  w->SetRescaleIntercept(inter);
  w->Write();
  return name;
}

void TestSynthetic()
{
  auto img = Indexed();
  struct Case
  {
    const char* name;
    bool flip, sform, qform;
    const char* placement;
  } cases[] = {
    { "TestNIfTIWorldReader_sform.nii.gz", false, true, false, "sform" },
    { "TestNIfTIWorldReader_qform.nii", false, false, true, "qform" },
    { "TestNIfTIWorldReader_lefthanded.nii.gz", true, true, false, "sform" },
  };
  for (const Case& c : cases)
  {
    auto m = Placement(c.flip);
    Write(c.name, img, c.sform ? m.Get() : nullptr, c.qform ? m.Get() : nullptr);
    vtkNew<vtkNIfTIWorldReader> r;
    r->SetFileName(c.name);
    r->Update();
    vtkImageData* out = r->GetOutput();
    EXPECT(
      std::string(r->GetPlacement()) == c.placement, "%s: placement %s", c.name, r->GetPlacement());
    EXPECT(out->GetNumberOfPoints() == img->GetNumberOfPoints(), "%s: %lld points", c.name,
      (long long)out->GetNumberOfPoints());
    for (int a = 0; a < 3; ++a)
      EXPECT(std::fabs(out->GetSpacing()[a] - Spacing[a]) < 1e-5, "%s: spacing %d = %g", c.name, a,
        out->GetSpacing()[a]);
    // A left-handed header is read with its slices reversed (vtkNIFTIImageReader's qfac
    // convention), so the grid is always right-handed; the values below prove the placement.
    EXPECT(std::fabs(out->GetDirectionMatrix()->Determinant() - 1) < 1e-5,
      "%s: direction determinant %g", c.name, out->GetDirectionMatrix()->Determinant());
    // Every voxel's value at the world point the header gives it.
    int bad = 0;
    for (int k = 0; k < Dims[2]; ++k)
      for (int j = 0; j < Dims[1]; ++j)
        for (int i = 0; i < Dims[0]; ++i)
        {
          const int ijk[3] = { i, j, k };
          double w[3], v = -1;
          Expected(m, ijk, w);
          if (!ValueAt(out, w, v) || v != ValueOf(i, j, k))
            ++bad;
        }
    EXPECT(bad == 0, "%s: %d of %lld voxels not at their header position", c.name, bad,
      (long long)img->GetNumberOfPoints());
  }
  // Rescale: slope 0.5, intercept -10 give float values; off keeps the stored integers.
  {
    Write("TestNIfTIWorldReader_rescale.nii.gz", img, Placement(false), nullptr, 0.5, -10);
    vtkNew<vtkNIfTIWorldReader> r;
    r->SetFileName("TestNIfTIWorldReader_rescale.nii.gz");
    r->Update();
    vtkDataArray* v = r->GetOutput()->GetPointData()->GetScalars();
    EXPECT(v && v->GetDataType() == VTK_FLOAT && std::string(v->GetName()) == "Intensity",
      "rescaled type and name");
    EXPECT(v && v->GetComponent(3 + 7 * (2 + 6 * 1), 0) == 0.5 * ValueOf(3, 2, 1) - 10,
      "rescaled value %g", v ? v->GetComponent(3 + 7 * (2 + 6 * 1), 0) : 0.0);
    r->ApplyRescaleOff();
    r->Update();
    v = r->GetOutput()->GetPointData()->GetScalars();
    EXPECT(v && v->GetDataType() == VTK_INT &&
        v->GetComponent(3 + 7 * (2 + 6 * 1), 0) == ValueOf(3, 2, 1),
      "stored value without rescale");
  }
  // A sub-extent (what a parallel run asks each rank for) holds the same voxels.
  {
    vtkNew<vtkNIfTIWorldReader> r;
    r->SetFileName("TestNIfTIWorldReader_sform.nii.gz");
    r->UpdateInformation();
    const int sub[6] = { 1, 4, 0, 5, 2, 3 };
    r->UpdateExtent(sub);
    int got[6];
    r->GetOutput()->GetExtent(got);
    EXPECT(std::equal(got, got + 6, sub), "sub-extent %d %d %d %d %d %d", got[0], got[1], got[2],
      got[3], got[4], got[5]);
    int ijk[3] = { 2, 3, 3 };
    EXPECT(r->GetOutput()->GetPointData()->GetScalars()->GetComponent(
             r->GetOutput()->ComputePointId(ijk), 0) == ValueOf(2, 3, 3),
      "sub-extent value");
  }
}

void TestErrors(const std::string& data)
{
  auto expectError = [](vtkNIfTIWorldReader* r, const char* part)
  {
    vtkNew<mmtest::ErrorText> errors;
    r->AddObserver(vtkCommand::ErrorEvent, errors);
    r->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
    r->Update();
    EXPECT(errors->Text.find(part) != std::string::npos, "error '%s' should name '%s'",
      errors->Text.c_str(), part);
    EXPECT(r->GetOutput()->GetNumberOfPoints() == 0, "output not empty after '%s'", part);
  };
  {
    vtkNew<vtkNIfTIWorldReader> r;
    expectError(r, "No file name");
  }
  {
    vtkNew<vtkNIfTIWorldReader> r;
    r->SetFileName("/nonexistent/image.nii.gz");
    expectError(r, "'/nonexistent/image.nii.gz' does not exist: give the path");
  }
  {
    vtkNew<vtkNIfTIWorldReader> r;
    r->SetFileName("no_such_folder/image.nii.gz");
    expectError(r, "does not exist (a relative name is looked up from the working folder, /");
  }
  {
    vtkNew<vtkNIfTIWorldReader> r;
    r->SetFileName((data + "/cit168_labels.tsv").c_str());
    expectError(r, "not a readable NIfTI file");
  }
  {
    PutFile("TestNIfTIWorldReader_bad.tsv", "value\tname\n1\tA\nx\tB\n");
    vtkNew<vtkNIfTIWorldReader> r;
    r->SetFileName("TestNIfTIWorldReader_sform.nii.gz");
    r->SetLabelNamesFile("TestNIfTIWorldReader_bad.tsv");
    expectError(r, "line 3: label value 'x' is not an integer");
  }
}

vtkStringArray* Names(vtkDataObject* d)
{
  return d ? vtkStringArray::SafeDownCast(d->GetFieldData()->GetAbstractArray("LabelNames"))
           : nullptr;
}

// Names and colours from the contouring filter's file, through every filter.
void TestLabelNamesThroughFilters(const std::string& data)
{
  vtkNew<vtkXMLImageDataReader> labels;
  labels->SetFileName((data + "/cit168_labels.vti").c_str());
  vtkNew<vtkMultiMaterialDualContouring> dc;
  dc->SetInputConnection(labels->GetOutputPort());
  dc->SetLabelNamesFile((data + "/cit168_labels_itksnap.txt").c_str());
  // Four nuclei keep the pipeline small: left/right STN and GPi.
  for (double l : { 11.0, 12.0, 31.0, 32.0 })
    dc->AddLabel(l);
  vtkNew<vtkMultiMaterialSurfaceSmoothing> smooth;
  smooth->SetInputConnection(dc->GetOutputPort());
  vtkNew<vtkTrianglesToSimplexMesh> ts;
  ts->SetInputConnection(smooth->GetOutputPort());
  vtkNew<vtkXMLImageDataReader> t1;
  t1->SetFileName((data + "/cit168_t1w.vti").c_str());
  vtkNew<vtkMultiMaterialSimplexDeformation> def;
  def->SetInputConnection(0, ts->GetOutputPort());
  def->SetInputConnection(1, t1->GetOutputPort());
  def->SetIterations(2);
  vtkNew<vtkSimplexMeshToTriangles> back;
  back->SetInputConnection(def->GetOutputPort());
  vtkNew<vtkExtractMaterialSurfaces> blocks;
  blocks->SetInputConnection(back->GetOutputPort());
  vtkNew<vtkMaterialMeshCheck> check;
  check->SetInputConnection(dc->GetOutputPort());
  blocks->Update();
  check->Update();
  vtkAlgorithm* stages[] = { dc, smooth, ts, def, back };
  const char* stageNames[] = { "contouring", "smoothing", "triangles to simplex", "deformation",
    "simplex to triangles" };
  for (int s = 0; s < 5; ++s)
  {
    vtkStringArray* n = Names(stages[s]->GetOutputDataObject(0));
    EXPECT(n && n->GetNumberOfValues() == 33, "%s: LabelNames %lld", stageNames[s],
      n ? (long long)n->GetNumberOfValues() : -1LL);
    vtkDataArray* colors =
      stages[s]->GetOutputDataObject(0)->GetFieldData()->GetArray("LabelColors");
    EXPECT(colors && colors->GetNumberOfTuples() == 33 && colors->GetNumberOfComponents() == 3,
      "%s: LabelColors", stageNames[s]);
  }
  vtkMultiBlockDataSet* mb = blocks->GetOutput();
  EXPECT(mb->GetNumberOfBlocks() == 4, "%u blocks", mb->GetNumberOfBlocks());
  const char* expected[] = { "L Globus Pallidus interna", "R Globus Pallidus interna",
    "L Subthalamic Nucleus", "R Subthalamic Nucleus" };
  for (unsigned b = 0; b < mb->GetNumberOfBlocks() && b < 4; ++b)
  {
    const char* name = mb->GetMetaData(b)->Get(vtkCompositeDataSet::NAME());
    EXPECT(name && std::string(name) == expected[b], "block %u named '%s'", b, name ? name : "");
    vtkDataArray* c = mb->GetBlock(b)->GetFieldData()->GetArray("LabelColor");
    EXPECT(c && c->GetNumberOfTuples() == 1, "block %u LabelColor", b);
  }
  // The colour of block 2 (label 31) is the ITK-SNAP file's, in 0..1.
  {
    std::vector<mm::LabelEntry> entries;
    mm::ReadLabelTable(data + "/cit168_labels_itksnap.txt", entries);
    const mm::LabelEntry* stn = nullptr;
    for (const auto& e : entries)
      if (e.Value == 31)
        stn = &e;
    vtkDataArray* c = mb->GetBlock(2)->GetFieldData()->GetArray("LabelColor");
    EXPECT(stn && c && c->GetComponent(0, 0) == stn->Color[0] &&
        c->GetComponent(0, 1) == stn->Color[1] && c->GetComponent(0, 2) == stn->Color[2],
      "STN colour");
    vtkDataArray* rgb =
      vtkPolyData::SafeDownCast(mb->GetBlock(2))->GetCellData()->GetArray("LabelRGB");
    bool bytes = rgb && rgb->GetNumberOfComponents() == 3 &&
      rgb->GetNumberOfTuples() == vtkPolyData::SafeDownCast(mb->GetBlock(2))->GetNumberOfCells();
    for (vtkIdType t = 0; bytes && stn && t < rgb->GetNumberOfTuples(); ++t)
      for (int k = 0; k < 3; ++k)
        bytes = bytes && rgb->GetComponent(t, k) == std::lround(255 * stn->Color[k]);
    EXPECT(bytes, "STN LabelRGB cell colours");
  }
  vtkTable* t = check->GetOutput();
  bool named = t->GetNumberOfRows() >= 4;
  for (vtkIdType r = 0; r < t->GetNumberOfRows(); ++r)
  {
    const std::string n = t->GetValueByName(r, "Name").ToString();
    const int label = t->GetValueByName(r, "Label").ToInt();
    if (label == 31)
      named = named && n == "L Subthalamic Nucleus";
    if (label == 12)
      named = named && n == "R Globus Pallidus interna";
  }
  EXPECT(named, "Material Mesh Check names");
  // A bad file: an error naming the line, and an empty output.
  {
    PutFile("TestNIfTIWorldReader_bad.lut", "0 Unknown 0 0 0 0\n11 GPi 0 0\n");
    vtkNew<vtkMultiMaterialDualContouring> bad;
    bad->SetInputConnection(labels->GetOutputPort());
    bad->SetLabelNamesFile("TestNIfTIWorldReader_bad.lut");
    vtkNew<mmtest::ErrorText> errors;
    bad->AddObserver(vtkCommand::ErrorEvent, errors);
    bad->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
    bad->Update();
    EXPECT(errors->Text.find("TestNIfTIWorldReader_bad.lut, line 2: expected 'value name r g b "
                             "[a]'") != std::string::npos,
      "bad LUT error: %s", errors->Text.c_str());
    EXPECT(bad->GetOutput()->GetNumberOfCells() == 0, "bad LUT output not empty");
  }
}

// The cropped CIT168 atlas (PAQD: component 0 the label, 2 its probability x 255) and the
// derived label map on the T1w template grid agree at the same world points.
int TestRealAtlas(const std::string& shared)
{
  const std::string dir = shared + "/brain_cit168_subcortical/";
  if (!vtksys::SystemTools::FileExists(dir + "CIT168.nii.gz"))
  {
    std::printf("no %s: real-atlas check skipped\n", dir.c_str());
    return 0;
  }
  vtkNew<vtkNIfTIWorldReader> atlas, onGrid, t1;
  atlas->SetFileName((dir + "CIT168.nii.gz").c_str());
  onGrid->SetFileName((dir + "CIT168_maxprob_thr25_on_T1w_grid.nii.gz").c_str());
  onGrid->SetLabelNamesFile((dir + "labels.tsv").c_str());
  t1->SetFileName((dir + "CIT168toMNI152-2009c_T1w_brain.nii.gz").c_str());
  atlas->Update();
  onGrid->Update();
  t1->Update();
  vtkImageData* a = atlas->GetOutput();
  vtkImageData* g = onGrid->GetOutput();
  double ab[6], tb[6];
  a->GetBounds(ab);
  t1->GetOutput()->GetBounds(tb);
  std::printf("CIT168 atlas bounds (%g %g %g %g %g %g), template (%g %g %g %g %g %g)\n", ab[0],
    ab[1], ab[2], ab[3], ab[4], ab[5], tb[0], tb[1], tb[2], tb[3], tb[4], tb[5]);
  EXPECT(ab[0] == -39 && ab[2] == -40 && ab[4] == -23, "atlas origin (header: -39 -40 -23)");
  EXPECT(tb[0] == -81 && tb[2] == -117 && tb[4] == -78, "template origin (-81 -117 -78)");
  for (int d = 0; d < 3; ++d)
    EXPECT(ab[2 * d] >= tb[2 * d] && ab[2 * d + 1] <= tb[2 * d + 1], "atlas inside template");
  vtkDataArray* paqd = a->GetPointData()->GetScalars();
  vtkDataArray* lab = g->GetPointData()->GetScalars();
  EXPECT(paqd && paqd->GetNumberOfComponents() == 4, "PAQD has 4 components");
  int64_t compared = 0, mismatched = 0;
  for (vtkIdType p = 0; paqd && p < a->GetNumberOfPoints(); ++p)
  {
    double w[3], v;
    a->GetPoint(p, w);
    const double expected = paqd->GetComponent(p, 2) >= 64 ? paqd->GetComponent(p, 0) : 0;
    if (!ValueAt(g, w, v))
    {
      ++mismatched;
      continue;
    }
    ++compared;
    mismatched += v != expected;
  }
  std::printf("CIT168: %lld voxels compared at their world points, %lld differ\n",
    (long long)compared, (long long)mismatched);
  EXPECT(compared == a->GetNumberOfPoints() && mismatched == 0, "atlas and its labels differ");
  vtkStringArray* n = Names(g);
  EXPECT(n && n->GetNumberOfValues() == 32, "labels.tsv names");
  return 0;
}
}

int main(int argc, char* argv[])
{
  const std::string data = argc > 1 ? argv[1] : "Testing/Data";
  TestSynthetic();
  TestErrors(data);
  TestLabelNamesThroughFilters(data);
  if (argc > 2)
    TestRealAtlas(argv[2]);
  if (mmtest::Failures())
  {
    std::printf("%d failure(s)\n", mmtest::Failures());
    return 1;
  }
  std::printf("NIfTI World Reader and label names: all checks passed\n");
  return 0;
}
