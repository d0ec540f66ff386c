// SPDX-License-Identifier: BSD-3-Clause
// vtkExtractMaterialSurfaces: for each chosen label L, gather the triangles whose
// BoundaryLabels hold L, flip those where L is component 1, compact the points and write the
// result as block "L" (or the label's name) of a multiblock.
#include "vtkExtractMaterialSurfaces.h"

#include "mmvtkFilterOpening.h"
#include "mmvtkInputChecks.h"
#include "mmvtkLabelTable.h"
#include "mmvtkMPI.h"
#include "mmvtkMeshInput.h"
#include "mmvtkSimplexMeshIO.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCompositeDataSet.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

vtkStandardNewMacro(vtkExtractMaterialSurfaces);

vtkExtractMaterialSurfaces::vtkExtractMaterialSurfaces() = default;
vtkExtractMaterialSurfaces::~vtkExtractMaterialSurfaces() = default;

int vtkExtractMaterialSurfaces::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

namespace
{
std::string InventoryOf(vtkPolyData* input, int64_t bg)
{
  if (!input)
  {
    return std::string();
  }
  const bool simplex = mmvtk::IsSimplexMesh(input);
  vtkDataArray* labels = simplex ? input->GetPointData()->GetArray("BoundaryLabels")
                                 : input->GetCellData()->GetArray("BoundaryLabels");
  if (!labels || labels->GetNumberOfComponents() != 2)
  {
    return std::string();
  }
  std::map<int64_t, int64_t> counts;
  for (vtkIdType i = 0; i < labels->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 2; ++c)
    {
      const int64_t l = static_cast<int64_t>(labels->GetComponent(i, c));
      if (l != bg)
      {
        ++counts[l];
      }
    }
  }
  return mmvtk::LabelInventory(counts, mmvtk::LabelNames(input), mmvtk::LabelColors(input),
    simplex ? "Vertices" : "Triangles");
}
}

namespace
{
// RequestData's steps (see it for the order).

// The cells (triangles, or the faces of a simplex mesh) with their label pairs, as CSR, and the
// label array the blocks copy (the simplex faces' pairs in the input's label type).
struct LabelledCells
{
  std::vector<int64_t> Offsets, Conn, Pairs;
  vtkSmartPointer<vtkDataArray> Labels;
  vtkIdType Count() const { return static_cast<vtkIdType>(this->Pairs.size() / 2); }
};

bool ReadCells(
  const mmvtk::MeshFilterOpening& opening, int64_t bg, LabelledCells& cells, std::string& error)
{
  vtkPolyData* input = opening.Input();
  if (mmvtk::IsSimplexMesh(input))
  {
    mm::SimplexMesh mesh;
    if (!opening.ReadSimplex(bg, mesh))
      return false;
    cells.Offsets = mesh.FaceOffsets;
    cells.Conn = mesh.FaceVerts;
    cells.Pairs = mesh.FacePairs;
    cells.Labels = mmvtk::NewLabelArray(
      input->GetPointData()->GetArray("BoundaryLabels"), "FaceLabels", mesh.NumberOfFaces());
    for (vtkIdType f = 0; f < mesh.NumberOfFaces(); ++f)
    {
      cells.Labels->SetComponent(f, 0, static_cast<double>(mesh.FacePairs[2 * f]));
      cells.Labels->SetComponent(f, 1, static_cast<double>(mesh.FacePairs[2 * f + 1]));
    }
    return true;
  }
  error = mmvtk::ReadLabeledTriangles(input, cells.Conn, cells.Pairs);
  if (!error.empty())
    return false;
  cells.Offsets.resize(cells.Pairs.size() / 2 + 1);
  for (size_t t = 0; t < cells.Offsets.size(); ++t)
    cells.Offsets[t] = static_cast<int64_t>(3 * t);
  cells.Labels = input->GetCellData()->GetArray("BoundaryLabels");
  return true;
}

// The labels to extract: the chosen ones (sorted, once each, the background left out; `absent`
// those with no cells), or every label present.
std::vector<int64_t> ChosenLabels(const std::vector<double>& chosen, const LabelledCells& cells,
  int64_t bg, std::vector<int64_t>& absent)
{
  std::set<int64_t> present;
  for (int64_t l : cells.Pairs)
    if (l != bg)
      present.insert(l);
  if (chosen.empty())
    return std::vector<int64_t>(present.begin(), present.end());
  std::vector<int64_t> labels;
  for (double l : chosen)
    if (static_cast<int64_t>(l) != bg)
      labels.push_back(static_cast<int64_t>(l));
  std::sort(labels.begin(), labels.end());
  labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
  for (int64_t l : labels)
    if (!present.count(l))
      absent.push_back(l);
  return labels;
}

// Label L's cells wound outward from L (as stored when L is component 0, reversed when it is
// 1), their label pairs reordered to (L, neighbour), the points they use compacted with their
// arrays. `map` is scratch of one entry per input point.
vtkSmartPointer<vtkPolyData> LabelBlock(
  vtkPolyData* input, const LabelledCells& cells, int64_t L, std::vector<vtkIdType>& map)
{
  std::vector<vtkIdType> picked;
  for (vtkIdType t = 0; t < cells.Count(); ++t)
    if (cells.Pairs[2 * t] == L || cells.Pairs[2 * t + 1] == L)
      picked.push_back(t);
  std::fill(map.begin(), map.end(), -1);
  std::vector<vtkIdType> usedPoints;
  vtkNew<vtkIdTypeArray> blockConn, blockOffsets;
  blockOffsets->SetNumberOfValues(static_cast<vtkIdType>(picked.size()) + 1);
  blockOffsets->SetValue(0, 0);
  vtkDataArray* inLabels = cells.Labels;
  vtkSmartPointer<vtkDataArray> blockLabels = vtk::TakeSmartPointer(inLabels->NewInstance());
  blockLabels->SetName(inLabels->GetName());
  blockLabels->SetNumberOfComponents(2);
  blockLabels->SetNumberOfTuples(static_cast<vtkIdType>(picked.size()));
  for (size_t c = 0; c < picked.size(); ++c)
  {
    const vtkIdType t = picked[c];
    const bool flip = cells.Pairs[2 * t] != L;
    const int64_t b0 = cells.Offsets[t], e0 = cells.Offsets[t + 1];
    for (int64_t k = 0; k < e0 - b0; ++k)
    {
      const int64_t p = flip ? cells.Conn[b0 + (k == 0 ? 0 : e0 - b0 - k)] : cells.Conn[b0 + k];
      if (map[p] < 0)
      {
        map[p] = static_cast<vtkIdType>(usedPoints.size());
        usedPoints.push_back(p);
      }
      blockConn->InsertNextValue(map[p]);
    }
    blockOffsets->SetValue(static_cast<vtkIdType>(c) + 1, blockConn->GetNumberOfValues());
    blockLabels->SetComponent(
      static_cast<vtkIdType>(c), 0, inLabels->GetComponent(t, flip ? 1 : 0));
    blockLabels->SetComponent(
      static_cast<vtkIdType>(c), 1, inLabels->GetComponent(t, flip ? 0 : 1));
  }
  auto block = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataType(input->GetPoints() ? input->GetPoints()->GetDataType() : VTK_FLOAT);
  points->SetNumberOfPoints(static_cast<vtkIdType>(usedPoints.size()));
  block->GetPointData()->CopyAllocate(
    input->GetPointData(), static_cast<vtkIdType>(usedPoints.size()));
  for (size_t p = 0; p < usedPoints.size(); ++p)
  {
    points->SetPoint(static_cast<vtkIdType>(p), input->GetPoint(usedPoints[p]));
    block->GetPointData()->CopyData(
      input->GetPointData(), usedPoints[p], static_cast<vtkIdType>(p));
  }
  vtkNew<vtkCellArray> polys;
  polys->SetData(blockOffsets, blockConn);
  block->SetPoints(points);
  block->SetPolys(polys);
  block->GetCellData()->AddArray(blockLabels);
  return block;
}

// The block's field arrays Label and LabelColor (the atlas colour, else the default one of the
// block's place), the label table, and the same colour per cell as RGB bytes (LabelRGB: with
// Map Scalars off ParaView shows each block in its atlas colour without a colour map).
void AddBlockFields(vtkPolyData* block, vtkPolyData* input, int64_t L,
  const std::map<int64_t, std::array<double, 3>>& colors, size_t place)
{
  vtkNew<vtkTypeInt64Array> labelField;
  labelField->SetName("Label");
  labelField->InsertNextValue(L);
  block->GetFieldData()->AddArray(labelField);
  mmvtk::PassLabelTable(input->GetFieldData(), block->GetFieldData());
  const auto color = colors.find(L);
  vtkNew<vtkDoubleArray> colorField;
  colorField->SetName("LabelColor");
  colorField->SetNumberOfComponents(3);
  const auto fallback = mmvtk::DefaultLabelColor(place);
  colorField->InsertNextTuple(color != colors.end() ? color->second.data() : fallback.data());
  block->GetFieldData()->AddArray(colorField);
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetName("LabelRGB");
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(block->GetNumberOfCells());
  unsigned char bytes[3];
  for (int k = 0; k < 3; ++k)
  {
    bytes[k] = static_cast<unsigned char>(
      std::lround(255.0 * std::max(0.0, std::min(1.0, colorField->GetComponent(0, k)))));
  }
  for (vtkIdType t = 0; t < block->GetNumberOfCells(); ++t)
  {
    rgb->SetTypedTuple(t, bytes);
  }
  block->GetCellData()->AddArray(rgb);
}
}

// The steps: the opening (checks; distributed, the whole mesh on every rank, each block then
// cut to this rank's share, so that a simplex mesh, not valid in pieces, works too and every
// rank has every block); ReadCells; ChosenLabels; per label LabelBlock and AddBlockFields,
// named by the label's name.
int vtkExtractMaterialSurfaces::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(outputVector, 0);
  output->Initialize();
  mmvtk::PropertyCheck check;
  check.Labels("Labels", this->Labels.Values).Label("BackgroundLabel", this->BackgroundLabel);
  const mmvtk::MeshFilterOpening opening(this, check, input);
  if (!opening.Ok())
  {
    return 0;
  }
  const int64_t bg = static_cast<int64_t>(this->BackgroundLabel);
  if (opening.Distributed().IsDistributed())
  {
    // The label picker's inventory on the root rank describes the whole mesh.
    this->WholeInventory = InventoryOf(opening.Input(), bg);
    this->WholeInventoryTime = input ? input->GetMTime() : 0;
    this->WholeInventoryFilterTime = this->GetMTime();
  }
  input = opening.Input();
  LabelledCells cells;
  std::string error;
  if (!ReadCells(opening, bg, cells, error))
  {
    if (!error.empty())
      vtkErrorMacro(<< error);
    return 0;
  }
  std::vector<int64_t> absent;
  const std::vector<int64_t> labels = ChosenLabels(this->Labels.Values, cells, bg, absent);
  for (int64_t l : absent)
    vtkWarningMacro(<< "Label " << l << " has no cells in the input; its block is empty.");
  const auto names = mmvtk::LabelNames(input);
  const auto colors = mmvtk::LabelColors(input);
  mmvtk::PassLabelTable(input->GetFieldData(), output->GetFieldData());
  output->SetNumberOfBlocks(static_cast<unsigned int>(labels.size()));
  std::vector<vtkIdType> map(input->GetNumberOfPoints(), -1);
  for (size_t b = 0; b < labels.size(); ++b)
  {
    const int64_t L = labels[b];
    vtkSmartPointer<vtkPolyData> block = LabelBlock(input, cells, L, map);
    AddBlockFields(block, input, L, colors, b);
    opening.Distributed().Share(block);
    output->SetBlock(static_cast<unsigned int>(b), block);
    const auto it = names.find(L);
    const std::string blockName =
      it != names.end() && !it->second.empty() ? it->second : "Label " + std::to_string(L);
    output->GetMetaData(static_cast<unsigned int>(b))
      ->Set(vtkCompositeDataSet::NAME(), blockName.c_str());
    this->UpdateProgress(double(b + 1) / double(labels.size()));
    if (this->CheckAbort())
    {
      output->Initialize();
      return 1;
    }
  }
  return 1;
}

const char* vtkExtractMaterialSurfaces::GetLabelInventory()
{
  vtkPolyData* input = this->GetNumberOfInputConnections(0) > 0
    ? vtkPolyData::SafeDownCast(this->GetInputDataObject(0, 0))
    : nullptr;
  if (input && mmvtk::DistributedController() && this->WholeInventoryTime == input->GetMTime() &&
    this->WholeInventoryFilterTime == this->GetMTime())
  {
    this->Inventory = this->WholeInventory;
  }
  else
  {
    this->Inventory = InventoryOf(input, static_cast<int64_t>(this->BackgroundLabel));
  }
  return this->Inventory.c_str();
}

void vtkExtractMaterialSurfaces::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  this->Labels.Print(os, indent);
  os << indent << "BackgroundLabel: " << this->BackgroundLabel << "\n";
}
