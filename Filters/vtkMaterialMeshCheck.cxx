// SPDX-License-Identifier: BSD-3-Clause
// vtkMaterialMeshCheck: reads the labelled triangles, runs mm::AnalyzeLabelSurfaces
// (Core/mmMeshCheck.h) and writes one table row per label.
#include "vtkMaterialMeshCheck.h"

#include "Core/mmMeshCheck.h"
#include "vtkMaterialMeshInput.h"

#include <vtkDoubleArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTypeInt64Array.h>

vtkStandardNewMacro(vtkMaterialMeshCheck);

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
  std::vector<int64_t> tris, pairs;
  const std::string error = mmvtk::ReadLabeledTriangles(input, tris, pairs);
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  const int64_t numTris = static_cast<int64_t>(tris.size() / 3);
  std::vector<double> coords(3 * input->GetNumberOfPoints());
  for (vtkIdType p = 0; p < input->GetNumberOfPoints(); ++p)
  {
    input->GetPoint(p, coords.data() + 3 * p);
  }
  this->UpdateProgress(0.2);
  const auto stats = mm::AnalyzeLabelSurfaces(coords.data(), input->GetNumberOfPoints(),
    tris.data(), numTris, pairs.data(), static_cast<int64_t>(this->BackgroundLabel));
  const auto names = mmvtk::LabelNames(input);

  auto intColumn = [&](const char* name)
  {
    vtkNew<vtkTypeInt64Array> a;
    a->SetName(name);
    a->SetNumberOfValues(static_cast<vtkIdType>(stats.size()));
    output->AddColumn(a);
    return a.GetPointer();
  };
  auto realColumn = [&](const char* name)
  {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->SetNumberOfValues(static_cast<vtkIdType>(stats.size()));
    output->AddColumn(a);
    return a.GetPointer();
  };
  auto* label = intColumn("Label");
  vtkNew<vtkStringArray> name;
  name->SetName("Name");
  name->SetNumberOfValues(static_cast<vtkIdType>(stats.size()));
  output->AddColumn(name);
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
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMaterialMeshCheck::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BackgroundLabel: " << this->BackgroundLabel << "\n";
}
