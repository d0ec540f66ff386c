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

namespace
{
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

/// One table column of a per-label statistic: an integer or a real value of S.
template <typename S>
struct StatColumn
{
  const char* Name;
  vtkTypeInt64 (*Int)(const S&);
  double (*Real)(const S&);
};
#define MM_INT_COLUMN(S, field)                                                                    \
  StatColumn<S>                                                                                    \
  {                                                                                                \
#field, [](const S& s) -> vtkTypeInt64 { return s.field; }, nullptr                            \
  }
#define MM_REAL_COLUMN(S, field)                                                                   \
  StatColumn<S>                                                                                    \
  {                                                                                                \
#field, nullptr, [](const S& s) -> double { return s.field; }                                  \
  }

/// One row per label: the columns Label and Name, then the given columns in order.
template <typename S>
void WriteStatsTable(const std::vector<S>& stats, const std::map<int64_t, std::string>& names,
  const std::vector<StatColumn<S>>& columns, vtkTable* output)
{
  auto* label = AddColumn<vtkTypeInt64Array>(output, "Label", stats.size());
  auto* name = AddColumn<vtkStringArray>(output, "Name", stats.size());
  for (size_t r = 0; r < stats.size(); ++r)
  {
    label->SetValue(static_cast<vtkIdType>(r), stats[r].Label);
    const auto it = names.find(stats[r].Label);
    name->SetValue(static_cast<vtkIdType>(r), it != names.end() ? it->second : std::string());
  }
  for (const auto& c : columns)
  {
    if (c.Int)
    {
      auto* a = AddColumn<vtkTypeInt64Array>(output, c.Name, stats.size());
      for (size_t r = 0; r < stats.size(); ++r)
        a->SetValue(static_cast<vtkIdType>(r), c.Int(stats[r]));
    }
    else
    {
      auto* a = AddColumn<vtkDoubleArray>(output, c.Name, stats.size());
      for (size_t r = 0; r < stats.size(); ++r)
        a->SetValue(static_cast<vtkIdType>(r), c.Real(stats[r]));
    }
  }
}

/// The triangle surfaces' table: topology, volume, area and quality per label.
void WriteSurfaceTable(const std::vector<mm::LabelSurfaceStats>& stats,
  const std::map<int64_t, std::string>& names, vtkTable* output)
{
  using S = mm::LabelSurfaceStats;
  WriteStatsTable<S>(stats, names,
    { MM_INT_COLUMN(S, Triangles), MM_INT_COLUMN(S, Points), MM_INT_COLUMN(S, BoundaryEdges),
      MM_INT_COLUMN(S, NonManifoldEdges), MM_INT_COLUMN(S, NonManifoldVertices),
      MM_INT_COLUMN(S, Oriented), MM_INT_COLUMN(S, Components),
      MM_INT_COLUMN(S, EulerCharacteristic), MM_REAL_COLUMN(S, Genus), MM_REAL_COLUMN(S, Volume),
      MM_REAL_COLUMN(S, Area), MM_REAL_COLUMN(S, MinRadiusRatio), MM_INT_COLUMN(S, PoorTriangles),
      MM_REAL_COLUMN(S, RadiusRatioP05), MM_REAL_COLUMN(S, MedianRadiusRatio),
      MM_REAL_COLUMN(S, MinDihedralAngle), MM_REAL_COLUMN(S, DihedralAngleP05),
      MM_REAL_COLUMN(S, MaxDihedralAngle), MM_REAL_COLUMN(S, CreaseFraction) },
    output);
}

/// The simplex sub-meshes' table: counts, topology, area and validity per label.
void WriteSimplexTable(const std::vector<mm::SimplexSubMeshStats>& stats,
  const std::map<int64_t, std::string>& names, vtkTable* output)
{
  using S = mm::SimplexSubMeshStats;
  WriteStatsTable<S>(stats, names,
    { MM_INT_COLUMN(S, Vertices), MM_INT_COLUMN(S, Edges), MM_INT_COLUMN(S, Faces),
      MM_INT_COLUMN(S, VerticesNotDegree3), MM_INT_COLUMN(S, NonSimpleFaces),
      MM_INT_COLUMN(S, EdgesNotInTwoFaces), MM_INT_COLUMN(S, Components),
      MM_INT_COLUMN(S, EulerCharacteristic), MM_REAL_COLUMN(S, Genus), MM_REAL_COLUMN(S, Area),
      StatColumn<S>{ "Valid",
        [](const S& s) -> vtkTypeInt64
        { return s.VerticesNotDegree3 == 0 && s.NonSimpleFaces == 0 && s.EdgesNotInTwoFaces == 0; },
        nullptr } },
    output);
}
#undef MM_INT_COLUMN
#undef MM_REAL_COLUMN

/// A simplex mesh's faces as offsets and vertex lists, its vertex label pairs and (when the
/// cell array FaceLabels has one pair per face) its face label pairs.
void ReadSimplexFaces(vtkPolyData* input, vtkDataArray* labels, std::vector<int64_t>& pairs,
  std::vector<int64_t>& offsets, std::vector<int64_t>& verts, std::vector<int64_t>& facePairs)
{
  const vtkIdType nv = input->GetNumberOfPoints();
  pairs.resize(2 * nv);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    pairs[2 * v] = static_cast<int64_t>(labels->GetComponent(v, 0));
    pairs[2 * v + 1] = static_cast<int64_t>(labels->GetComponent(v, 1));
  }
  offsets.assign(1, 0);
  vtkIdType npts;
  const vtkIdType* pts;
  vtkCellArray* polys = input->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts);)
  {
    verts.insert(verts.end(), pts, pts + npts);
    offsets.push_back(static_cast<int64_t>(verts.size()));
  }
  facePairs = mmvtk::ReadFaceLabels(input);
}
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

  WriteSurfaceTable(stats, names, output);
  if (this->CheckIntersections)
  {
    const char* faultNames[4] = { "SelfCrossingPairs", "CrossingPairsWithOthers",
      "ZeroAreaTriangles", "CoincidentVertices" };
    for (int c = 0; c < 4; ++c)
    {
      auto* a = AddColumn<vtkTypeInt64Array>(output, faultNames[c], stats.size());
      for (size_t r = 0; r < stats.size(); ++r)
        a->SetValue(static_cast<vtkIdType>(r), faults[stats[r].Label][c]);
    }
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
  std::vector<int64_t> pairs, offsets, verts, facePairs;
  ReadSimplexFaces(input, labels, pairs, offsets, verts, facePairs);
  const int64_t nf = static_cast<int64_t>(offsets.size()) - 1;
  std::vector<double> coords;
  mmvtk::ReadPoints(input, coords);
  this->UpdateProgress(0.3);
  const auto stats = mm::AnalyzeSimplexSubMeshes(coords.data(), nv, pairs.data(), offsets.data(),
    verts.data(), nf, facePairs.empty() ? nullptr : facePairs.data(), bg);
  mm::SimplexMesh mesh;
  const std::string validation = mmvtk::ReadSimplexMesh(input, bg, mesh);
  const auto names = mmvtk::LabelNames(input);
  WriteSimplexTable(stats, names, output);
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
