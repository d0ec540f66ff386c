// SPDX-License-Identifier: BSD-3-Clause
// vtkMaterialMeshCheck: reads the labelled triangles, runs mm::AnalyzeLabelSurfaces
// (Core/mmMeshCheck.h) and writes one table row per label.
#include "vtkMaterialMeshCheck.h"

#include "Core/mmIntersections.h"
#include "Core/mmMeshCheck.h"
#include "mmvtkFilterOpening.h"
#include "mmvtkInputChecks.h"
#include "mmvtkMPI.h"
#include "mmvtkMeshInput.h"
#include "mmvtkSimplexMeshIO.h"

#include <vtkFieldData.h>

#include <vtkDoubleArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTypeInt64Array.h>

#include <algorithm>
#include <array>
#include <map>

vtkStandardNewMacro(vtkMaterialMeshCheck);

// Append a column of n values to the table.
template <typename ArrayT>
ArrayT* AddColumn(vtkTable* table, const char* name, size_t n)
{
  vtkNew<ArrayT> a;
  a->SetName(name);
  a->SetNumberOfValues(static_cast<vtkIdType>(n));
  table->AddColumn(a);
  return a.GetPointer();
}

vtkMaterialMeshCheck::vtkMaterialMeshCheck() = default;
vtkMaterialMeshCheck::~vtkMaterialMeshCheck() = default;

int vtkMaterialMeshCheck::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkMaterialMeshCheck::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkTable* output = vtkTable::GetData(outputVector, 0);
  output->Initialize();
  mmvtk::PropertyCheck check;
  check.Label("BackgroundLabel", this->BackgroundLabel);
  // A piece of a distributed mesh is open along its seams: the whole mesh is judged, and
  // reported once, on rank 0.
  const mmvtk::MeshFilterOpening opening(this, check, input);
  if (!opening.Ok())
  {
    return 0;
  }
  input = opening.Input();
  if (mmvtk::IsSimplexMesh(input))
  {
    const int ok = this->CheckSimplexMesh(input, output);
    if (opening.Distributed().Rank() != 0)
    {
      output->Initialize();
    }
    return ok;
  }
  std::vector<int64_t> tris, pairs;
  const std::string error = mmvtk::ReadLabeledTriangles(input, tris, pairs);
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  std::vector<double> coords(3 * input->GetNumberOfPoints());
  for (vtkIdType p = 0; p < input->GetNumberOfPoints(); ++p)
  {
    input->GetPoint(p, coords.data() + 3 * p);
  }
  const bool report = opening.Distributed().Rank() == 0;
  const int64_t numTris = static_cast<int64_t>(tris.size() / 3);
  this->UpdateProgress(0.2);
  std::vector<mm::LabelSurfaceStats> stats;
  if (report)
  {
    stats = mm::AnalyzeLabelSurfaces(coords.data(), static_cast<int64_t>(coords.size() / 3),
      tris.data(), numTris, pairs.data(), static_cast<int64_t>(this->BackgroundLabel));
  }
  const auto names = mmvtk::LabelNames(input);
  std::map<int64_t, std::array<int64_t, 4>>
    faults; // per label: self, others, zero area, coincident
  if (report && this->CheckIntersections)
  {
    if (!this->CountIntersections(coords, tris, pairs, faults, output))
      return 1; // aborted
  }

  auto intColumn = [&](const char* name)
  { return AddColumn<vtkTypeInt64Array>(output, name, stats.size()); };
  auto realColumn = [&](const char* name)
  { return AddColumn<vtkDoubleArray>(output, name, stats.size()); };
  auto* label = intColumn("Label");
  auto* name = AddColumn<vtkStringArray>(output, "Name", stats.size());
  auto* triangles = intColumn("Triangles");
  auto* points = intColumn("Points");
  auto* boundary = intColumn("BoundaryEdges");
  auto* nmEdges = intColumn("NonManifoldEdges");
  auto* nmVerts = intColumn("NonManifoldVertices");
  auto* oriented = intColumn("Oriented");
  auto* components = intColumn("Components");
  auto* euler = intColumn("EulerCharacteristic");
  auto* genus = realColumn("Genus");
  auto* volume = realColumn("Volume");
  auto* area = realColumn("Area");
  auto* minRatio = realColumn("MinRadiusRatio");
  auto* poor = intColumn("PoorTriangles");
  auto* ratioP05 = realColumn("RadiusRatioP05");
  auto* ratioMedian = realColumn("MedianRadiusRatio");
  auto* dihedralMin = realColumn("MinDihedralAngle");
  auto* dihedralP05 = realColumn("DihedralAngleP05");
  auto* dihedralMax = realColumn("MaxDihedralAngle");
  auto* crease = realColumn("CreaseFraction");
  std::array<vtkTypeInt64Array*, 4> faultColumns = { nullptr, nullptr, nullptr, nullptr };
  if (this->CheckIntersections)
  {
    faultColumns = { intColumn("SelfCrossingPairs"), intColumn("CrossingPairsWithOthers"),
      intColumn("ZeroAreaTriangles"), intColumn("CoincidentVertices") };
  }
  for (size_t r = 0; r < stats.size(); ++r)
  {
    const auto& s = stats[r];
    const vtkIdType row = static_cast<vtkIdType>(r);
    label->SetValue(row, s.Label);
    const auto it = names.find(s.Label);
    name->SetValue(row, it != names.end() ? it->second : std::string());
    triangles->SetValue(row, s.Triangles);
    points->SetValue(row, s.Points);
    boundary->SetValue(row, s.BoundaryEdges);
    nmEdges->SetValue(row, s.NonManifoldEdges);
    nmVerts->SetValue(row, s.NonManifoldVertices);
    oriented->SetValue(row, s.Oriented ? 1 : 0);
    components->SetValue(row, s.Components);
    euler->SetValue(row, s.EulerCharacteristic);
    genus->SetValue(row, s.Genus);
    volume->SetValue(row, s.Volume);
    area->SetValue(row, s.Area);
    minRatio->SetValue(row, s.MinRadiusRatio);
    poor->SetValue(row, s.PoorTriangles);
    ratioP05->SetValue(row, s.RadiusRatioP05);
    ratioMedian->SetValue(row, s.MedianRadiusRatio);
    dihedralMin->SetValue(row, s.MinDihedralAngle);
    dihedralP05->SetValue(row, s.DihedralAngleP05);
    dihedralMax->SetValue(row, s.MaxDihedralAngle);
    crease->SetValue(row, s.CreaseFraction);
    for (int c = 0; c < 4 && this->CheckIntersections; ++c)
      faultColumns[c]->SetValue(row, faults[s.Label][c]);
  }
  this->UpdateProgress(1.0);
  return 1;
}

// The exact search (Core/mmIntersections.h), attributed to labels: a crossing pair counts for
// each label on a side of both triangles as a self crossing, for each label on a side of only
// one of them as a crossing with others; a zero-area triangle counts for both its labels, a
// coincident vertex for every label whose surface uses it. Totals go to field arrays.
bool vtkMaterialMeshCheck::CountIntersections(const std::vector<double>& coords,
  const std::vector<int64_t>& tris, const std::vector<int64_t>& pairs,
  std::map<int64_t, std::array<int64_t, 4>>& faults, vtkTable* output)
{
  const int64_t numTris = static_cast<int64_t>(tris.size() / 3);
  const int64_t bg = static_cast<int64_t>(this->BackgroundLabel);
  const mm::IntersectionReport found = mm::FindIntersections(coords.data(),
    static_cast<int64_t>(coords.size() / 3), tris.data(), numTris,
    [this](double f)
    {
      this->UpdateProgress(0.3 + 0.6 * f);
      return !this->CheckAbort();
    });
  if (this->CheckAbort())
    return false;
  auto has = [&](int64_t t, int64_t l) { return pairs[2 * t] == l || pairs[2 * t + 1] == l; };
  for (const auto& c : found.Crossings)
  {
    for (int side = 0; side < 2; ++side)
    {
      const int64_t t = side ? c.second : c.first, u = side ? c.first : c.second;
      for (int k = 0; k < 2; ++k)
      {
        const int64_t l = pairs[2 * t + k];
        if (l == bg || (side && has(u, l)))
          continue; // a label on both sides is counted once, from the first
        ++faults[l][has(u, l) ? 0 : 1];
      }
    }
  }
  for (int64_t t : found.ZeroArea)
    for (int k = 0; k < 2; ++k)
      ++faults[pairs[2 * t + k]][2];
  if (!found.Coincident.empty())
  {
    std::vector<std::vector<int64_t>> labelsAt(coords.size() / 3);
    std::vector<unsigned char> flagged(coords.size() / 3, 0);
    for (int64_t p : found.Coincident)
      flagged[p] = 1;
    for (int64_t t = 0; t < numTris; ++t)
      for (int i = 0; i < 3; ++i)
        if (flagged[tris[3 * t + i]])
          for (int k = 0; k < 2; ++k)
            labelsAt[tris[3 * t + i]].push_back(pairs[2 * t + k]);
    for (int64_t p : found.Coincident)
    {
      auto& l = labelsAt[p];
      std::sort(l.begin(), l.end());
      l.erase(std::unique(l.begin(), l.end()), l.end());
      for (int64_t label : l)
        ++faults[label][3];
    }
  }
  const char* names[3] = { "CrossingPairs", "ZeroAreaTriangles", "CoincidentVertices" };
  const size_t totals[3] = { found.Crossings.size(), found.ZeroArea.size(),
    found.Coincident.size() };
  for (int i = 0; i < 3; ++i)
  {
    vtkNew<vtkTypeInt64Array> a;
    a->SetName(names[i]);
    a->InsertNextValue(static_cast<vtkTypeInt64>(totals[i]));
    output->GetFieldData()->AddArray(a);
  }
  return true;
}

int vtkMaterialMeshCheck::CheckSimplexMesh(vtkPolyData* input, vtkTable* output)
{
  const int64_t bg = static_cast<int64_t>(this->BackgroundLabel);
  vtkDataArray* labels = input->GetPointData()->GetArray("BoundaryLabels");
  if (labels->GetNumberOfComponents() != 2)
  {
    vtkErrorMacro(<< "The point array 'BoundaryLabels' has " << labels->GetNumberOfComponents()
                  << " component(s); a multi-material simplex mesh needs 2.");
    return 0;
  }
  if (input->GetNumberOfVerts() || input->GetNumberOfLines() || input->GetNumberOfStrips())
  {
    vtkErrorMacro(
      << "The input has vertex, line or strip cells; a simplex mesh has polygons only.");
    return 0;
  }
  std::string bad = mmvtk::CheckPointsFinite(input->GetPoints());
  if (bad.empty())
  {
    bad = mmvtk::CheckLabelValues(labels);
  }
  if (!bad.empty())
  {
    vtkErrorMacro(<< bad);
    return 0;
  }
  const vtkIdType nv = input->GetNumberOfPoints();
  std::vector<int64_t> pairs(2 * nv);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    pairs[2 * v] = static_cast<int64_t>(labels->GetComponent(v, 0));
    pairs[2 * v + 1] = static_cast<int64_t>(labels->GetComponent(v, 1));
  }
  std::vector<int64_t> offsets(1, 0), verts, facePairs;
  vtkIdType npts;
  const vtkIdType* pts;
  vtkCellArray* polys = input->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts);)
  {
    verts.insert(verts.end(), pts, pts + npts);
    offsets.push_back(static_cast<int64_t>(verts.size()));
  }
  const int64_t nf = static_cast<int64_t>(offsets.size()) - 1;
  vtkDataArray* fl = input->GetCellData()->GetArray("FaceLabels");
  if (fl && fl->GetNumberOfComponents() == 2 && fl->GetNumberOfTuples() == nf)
  {
    facePairs.resize(2 * nf);
    for (int64_t f = 0; f < nf; ++f)
    {
      facePairs[2 * f] = static_cast<int64_t>(fl->GetComponent(f, 0));
      facePairs[2 * f + 1] = static_cast<int64_t>(fl->GetComponent(f, 1));
    }
  }
  std::vector<double> coords;
  mmvtk::ReadPoints(input, coords);
  this->UpdateProgress(0.3);
  const auto stats = mm::AnalyzeSimplexSubMeshes(coords.data(), nv, pairs.data(), offsets.data(),
    verts.data(), nf, facePairs.empty() ? nullptr : facePairs.data(), bg);
  mm::SimplexMesh mesh;
  const std::string validation = mmvtk::ReadSimplexMesh(input, bg, mesh);
  const auto names = mmvtk::LabelNames(input);
  auto intColumn = [&](const char* name)
  { return AddColumn<vtkTypeInt64Array>(output, name, stats.size()); };
  auto* label = intColumn("Label");
  auto* name = AddColumn<vtkStringArray>(output, "Name", stats.size());
  auto* vertices = intColumn("Vertices");
  auto* edges = intColumn("Edges");
  auto* faces = intColumn("Faces");
  auto* degree = intColumn("VerticesNotDegree3");
  auto* nonSimple = intColumn("NonSimpleFaces");
  auto* badEdges = intColumn("EdgesNotInTwoFaces");
  auto* components = intColumn("Components");
  auto* euler = intColumn("EulerCharacteristic");
  auto* genus = AddColumn<vtkDoubleArray>(output, "Genus", stats.size());
  auto* area = AddColumn<vtkDoubleArray>(output, "Area", stats.size());
  auto* valid = intColumn("Valid");
  for (size_t r = 0; r < stats.size(); ++r)
  {
    const auto& s = stats[r];
    const vtkIdType row = static_cast<vtkIdType>(r);
    label->SetValue(row, s.Label);
    const auto it = names.find(s.Label);
    name->SetValue(row, it != names.end() ? it->second : std::string());
    vertices->SetValue(row, s.Vertices);
    edges->SetValue(row, s.Edges);
    faces->SetValue(row, s.Faces);
    degree->SetValue(row, s.VerticesNotDegree3);
    nonSimple->SetValue(row, s.NonSimpleFaces);
    badEdges->SetValue(row, s.EdgesNotInTwoFaces);
    components->SetValue(row, s.Components);
    euler->SetValue(row, s.EulerCharacteristic);
    genus->SetValue(row, s.Genus);
    area->SetValue(row, s.Area);
    valid->SetValue(
      row, s.VerticesNotDegree3 == 0 && s.NonSimpleFaces == 0 && s.EdgesNotInTwoFaces == 0);
  }
  vtkNew<vtkStringArray> report;
  report->SetName("SimplexMeshValidation");
  report->InsertNextValue(validation.empty() ? "valid multi-material 2-simplex mesh" : validation);
  output->GetFieldData()->AddArray(report);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMaterialMeshCheck::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BackgroundLabel: " << this->BackgroundLabel << "\n";
  os << indent << "CheckIntersections: " << this->CheckIntersections << "\n";
}
