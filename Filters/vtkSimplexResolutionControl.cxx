// SPDX-License-Identifier: BSD-3-Clause
// vtkSimplexResolutionControl: reads the simplex mesh, runs mm::ControlResolution
// (Core/mmResolutionControl.h) and writes the mesh and a before/after table.
#include "vtkSimplexResolutionControl.h"

#include "Core/mmResolutionControl.h"
#include "mmvtkSimplexMeshIO.h"

#include "mmvtkFilterOpening.h"
#include "mmvtkMPI.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkTable.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

vtkStandardNewMacro(vtkSimplexResolutionControl);

vtkSimplexResolutionControl::vtkSimplexResolutionControl()
{
  this->SetNumberOfOutputPorts(2);
}

vtkSimplexResolutionControl::~vtkSimplexResolutionControl() = default;

int vtkSimplexResolutionControl::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkPolyData" : "vtkTable");
  return 1;
}

namespace
{
// The target as a cell count and a cell area (Cell Area mode: the count the area implies, so
// that both modes are trimmed to their count). An empty string, or why the target is refused.
std::string ChooseTarget(const mm::SimplexEditor& editor, int mode, vtkIdType targetCount,
  double targetArea, int64_t& count, double& area)
{
  const auto before = mm::ComputeCellStatistics(editor);
  const double limit = vtkSimplexResolutionControl::MaximumRefinement * double(before.Faces);
  std::ostringstream os;
  if (mode == vtkSimplexResolutionControl::CELL_COUNT)
  {
    count = targetCount > 0 ? static_cast<int64_t>(targetCount) : before.Faces;
    area = 0;
    if (count <= limit)
      return std::string();
    os << "TargetCellCount is " << targetCount << "; it must be in [0, " << mmvtk::Num(limit)
       << "] (at most " << vtkSimplexResolutionControl::MaximumRefinement << " times the input's "
       << before.Faces << " cells; 0 keeps the input's count).";
    return os.str();
  }
  area = targetArea > 0 ? targetArea : before.MeanArea;
  const double cells = area > 0 ? before.TotalArea / area : 0;
  count = std::max<int64_t>(1, std::llround(cells));
  if (cells <= limit)
    return std::string();
  os << "TargetCellArea is " << mmvtk::Num(targetArea) << "; it asks for about "
     << mmvtk::Num(std::round(cells)) << " cells, more than "
     << vtkSimplexResolutionControl::MaximumRefinement << " times the input's " << before.Faces
     << ": give at least " << mmvtk::Num(before.TotalArea / limit) << ".";
  return os.str();
}

// Why the count ended more than 2 % from the target: the count reached and the operators'
// most frequent refusals. Empty when the target was reached.
std::string ExplainMiss(const mm::ResolutionResult& r, int64_t target, bool areaMode)
{
  const int64_t got = r.After.Faces;
  if (std::llabs(got - target) * 50 <= target)
    return std::string();
  std::vector<std::pair<int64_t, std::string>> reasons;
  for (const auto& kv : r.Refusals)
    reasons.emplace_back(kv.second, kv.first);
  std::sort(reasons.rbegin(), reasons.rend());
  std::ostringstream os;
  os << "The mesh has " << got << " cells, " << std::fixed << std::setprecision(1)
     << 100.0 * double(got - target) / double(target) << " % from the target of " << target
     << (areaMode ? " (the count TargetCellArea implies)" : "") << ". " << r.Refused
     << " merges, splits and exchanges were refused (the operators never break a junction, "
        "where three or more materials meet, and never leave a sub-mesh invalid)";
  for (size_t i = 0; i < reasons.size() && i < 3; ++i)
    os << (i ? "; " : ". Most often: ") << reasons[i].second << " (" << reasons[i].first
       << " times)";
  os << ". Every sub-mesh is valid. More MaximumPasses, or a target nearer the input's "
     << r.Before.Faces << " cells, may come closer.";
  return os.str();
}

void FillTable(const mm::ResolutionResult& r, vtkTable* table)
{
  vtkNew<vtkStringArray> stage;
  stage->SetName("Stage");
  stage->InsertNextValue("Before");
  stage->InsertNextValue("After");
  table->AddColumn(stage);
  auto column = [&](const char* name, double before, double after)
  {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->InsertNextValue(before);
    a->InsertNextValue(after);
    table->AddColumn(a);
  };
  const auto& b = r.Before;
  const auto& a = r.After;
  column("Cells", double(b.Faces), double(a.Faces));
  column("Vertices", double(b.Vertices), double(a.Vertices));
  column("TotalArea", b.TotalArea, a.TotalArea);
  column("MeanCellArea", b.MeanArea, a.MeanArea);
  column("CellAreaCV", b.AreaCV, a.AreaCV);
  column("HexagonFraction", b.HexagonFraction, a.HexagonFraction);
  column("MeanSides", b.MeanSides, a.MeanSides);
  column("MinSides", double(b.MinSides), double(a.MinSides));
  column("MaxSides", double(b.MaxSides), double(a.MaxSides));
  column("TO1", 0, double(r.Merges));
  column("TO2", 0, double(r.Splits));
  column("Exchanges", 0, double(r.Exchanges));
  column("Refused", 0, double(r.Refused));
  column("Passes", 0, double(r.Passes));
  column("TargetCellArea", r.TargetArea, r.TargetArea);
}
}

int vtkSimplexResolutionControl::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkTable* table = vtkTable::GetData(outputVector, 1);
  output->Initialize();
  table->Initialize();
  mmvtk::PropertyCheck check;
  check.Choice("TargetMode", this->TargetMode, { "Cell Count", "Cell Area" })
    .AtLeast("TargetCellCount", static_cast<double>(this->TargetCellCount), 0)
    .AtLeast("TargetCellArea", this->TargetCellArea, 0)
    .Range("MaximumPasses", this->MaximumPasses, 1, 1000)
    .Label("BackgroundLabel", this->BackgroundLabel);
  const mmvtk::MeshFilterOpening opening(this, check, input);
  mm::SimplexMesh mesh;
  if (!opening.Ok() || !opening.ReadSimplex(static_cast<int64_t>(this->BackgroundLabel), mesh))
  {
    return 0;
  }
  input = opening.Input();
  std::string error;
  mm::SimplexEditor editor(mesh);
  int64_t count = 0;
  double area = 0;
  error = ChooseTarget(
    editor, this->TargetMode, this->TargetCellCount, this->TargetCellArea, count, area);
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  const bool report = opening.Distributed().Rank() == 0;
  if (report && this->TargetMode == CELL_COUNT && this->TargetCellArea > 0)
    vtkWarningMacro(<< "TargetCellArea (" << this->TargetCellArea
                    << ") is ignored: TargetMode is Cell Count. Set TargetMode to Cell Area to "
                       "aim at a cell area.");
  mm::ResolutionResult r;
  error = mm::ControlResolution(editor, area, count, this->MaximumPasses, r,
    [this](double f)
    {
      this->UpdateProgress(0.1 + 0.8 * f);
      return !this->CheckAbort();
    });
  if (error == "aborted")
  {
    output->Initialize();
    return 1;
  }
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  const std::string miss = ExplainMiss(r, count, this->TargetMode == CELL_AREA);
  if (report && !miss.empty())
    vtkWarningMacro(<< miss);
  mmvtk::WriteSimplexMesh(editor.Mesh(), input->GetPointData()->GetArray("BoundaryLabels"), output);
  output->GetFieldData()->PassData(input->GetFieldData());
  // The operators were checked against the centroid triangle dual: Simplex Mesh To Triangles'
  // Automatic placement converts with it.
  vtkNew<vtkIntArray> placement;
  placement->SetName("GuardedPlacement");
  placement->InsertNextValue(0);
  output->GetFieldData()->AddArray(placement);
  FillTable(r, table);
  opening.Distributed().Share(output);
  if (opening.Distributed().Rank() != 0)
  {
    table->Initialize(); // the statistics of the whole mesh, once
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkSimplexResolutionControl::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetMode: " << this->TargetMode << "\n";
  os << indent << "TargetCellCount: " << this->TargetCellCount << "\n";
  os << indent << "TargetCellArea: " << this->TargetCellArea << "\n";
  os << indent << "MaximumPasses: " << this->MaximumPasses << "\n";
}
