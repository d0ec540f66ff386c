// SPDX-License-Identifier: BSD-3-Clause
// vtkSimplexResolutionControl: reads the simplex mesh, runs mm::ControlResolution
// (Core/mmSimplexTopology.h) and writes the mesh and a before/after table.
#include "vtkSimplexResolutionControl.h"

#include "Core/mmSimplexTopology.h"
#include "vtkSimplexMeshIO.h"

#include "vtkMaterialMeshMPI.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkTable.h>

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

int vtkSimplexResolutionControl::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkTable* table = vtkTable::GetData(outputVector, 1);
  output->Initialize();
  table->Initialize();
  mmvtk::PropertyCheck check; // the same on every rank: returning here is not collective
  check.Choice("TargetMode", this->TargetMode, { "Cell Count", "Cell Area" })
    .AtLeast("TargetCellArea", this->TargetCellArea, 0)
    .Range("MaximumPasses", this->MaximumPasses, 1, 1000)
    .Label("BackgroundLabel", this->BackgroundLabel);
  if (check.Failed())
  {
    vtkErrorMacro(<< check.GetMessage());
    return 0;
  }
  // Distributed: the whole mesh on every rank (collective, so before any early return).
  const mmvtk::DistributedMesh distributed(input);
  input = distributed.Input(input);
  mm::SimplexMesh mesh;
  std::string error =
    mmvtk::ReadSimplexMesh(input, static_cast<int64_t>(this->BackgroundLabel), mesh);
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  // Bounded work and memory: at most MaximumRefinement times the input's cells.
  const double limit = MaximumRefinement * static_cast<double>(mesh.NumberOfFaces());
  if (this->TargetMode == CELL_COUNT)
  {
    std::ostringstream os;
    os << "TargetCellCount is " << this->TargetCellCount << "; it must be in [1, "
       << mmvtk::Num(limit) << "] (at most " << MaximumRefinement << " times the input's "
       << mesh.NumberOfFaces() << " cells).";
    check.Require(this->TargetCellCount >= 1 && this->TargetCellCount <= limit, os.str());
  }
  mm::SimplexEditor editor(mesh);
  mm::ResolutionResult r;
  double area = this->TargetMode == CELL_AREA ? this->TargetCellArea : 0.0;
  if (this->TargetMode == CELL_AREA && area <= 0)
    area = mm::ComputeCellStatistics(editor).MeanArea;
  if (this->TargetMode == CELL_AREA)
  {
    const double total = mm::ComputeCellStatistics(editor).TotalArea;
    std::ostringstream os;
    os << "TargetCellArea is " << mmvtk::Num(this->TargetCellArea) << "; it asks for about "
       << mmvtk::Num(std::round(total / area)) << " cells, more than " << MaximumRefinement
       << " times the input's " << mesh.NumberOfFaces() << ": give at least "
       << mmvtk::Num(total / limit) << ".";
    check.Require(total / area <= limit, os.str());
  }
  if (check.Failed())
  {
    vtkErrorMacro(<< check.GetMessage());
    return 0;
  }
  error = mm::ControlResolution(editor, area,
    this->TargetMode == CELL_COUNT ? static_cast<int64_t>(this->TargetCellCount) : 0,
    this->MaximumPasses, r,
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
  mmvtk::WriteSimplexMesh(editor.Mesh(), input->GetPointData()->GetArray("BoundaryLabels"), output);
  output->GetFieldData()->PassData(input->GetFieldData());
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
  distributed.Share(output);
  if (distributed.Rank() != 0)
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
