// SPDX-License-Identifier: BSD-3-Clause
// vtkSimplexTopologyOperator: reads the simplex mesh, finds the target cells (CellIds or the
// selection on port 1, via vtkExtractSelection's vtkOriginalCellIds), runs the operator of
// mm::SimplexEditor (Core/mmSimplexTopology.h) and writes the result.
#include "vtkSimplexTopologyOperator.h"

#include "Core/mmSimplexTopology.h"
#include "mmvtkSimplexMeshIO.h"

#include "mmvtkMPI.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkExtractSelection.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkSelection.h>
#include <vtkSelectionNode.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <set>
#include <sstream>

vtkStandardNewMacro(vtkSimplexTopologyOperator);

vtkSimplexTopologyOperator::vtkSimplexTopologyOperator()
{
  this->SetNumberOfInputPorts(2);
}

vtkSimplexTopologyOperator::~vtkSimplexTopologyOperator() = default;

void vtkSimplexTopologyOperator::AddCellId(vtkIdType id)
{
  this->CellIds.push_back(id);
  this->Modified();
}

void vtkSimplexTopologyOperator::RemoveAllCellIds()
{
  if (!this->CellIds.empty())
  {
    this->CellIds.clear();
    this->Modified();
  }
}

void vtkSimplexTopologyOperator::SetCellIds(const std::vector<vtkIdType>& ids)
{
  if (ids != this->CellIds)
  {
    this->CellIds = ids;
    this->Modified();
  }
}

int vtkSimplexTopologyOperator::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkSelection");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

namespace
{
// Order a set of faces cyclically by shared edges (each must touch exactly two others).
bool OrderRing(const mm::SimplexMesh& mesh, std::vector<int64_t>& ring)
{
  const size_t k = ring.size();
  auto shareEdge = [&](int64_t a, int64_t b)
  {
    std::set<std::pair<int64_t, int64_t>> edges;
    for (int64_t i = mesh.FaceOffsets[a]; i < mesh.FaceOffsets[a + 1]; ++i)
    {
      const int64_t u = mesh.FaceVerts[i];
      const int64_t w =
        mesh.FaceVerts[i + 1 < mesh.FaceOffsets[a + 1] ? i + 1 : mesh.FaceOffsets[a]];
      edges.insert({ std::min(u, w), std::max(u, w) });
    }
    for (int64_t i = mesh.FaceOffsets[b]; i < mesh.FaceOffsets[b + 1]; ++i)
    {
      const int64_t u = mesh.FaceVerts[i];
      const int64_t w =
        mesh.FaceVerts[i + 1 < mesh.FaceOffsets[b + 1] ? i + 1 : mesh.FaceOffsets[b]];
      if (edges.count({ std::min(u, w), std::max(u, w) }))
        return true;
    }
    return false;
  };
  std::vector<std::vector<size_t>> adj(k);
  for (size_t i = 0; i < k; ++i)
    for (size_t j = i + 1; j < k; ++j)
      if (shareEdge(ring[i], ring[j]))
      {
        adj[i].push_back(j);
        adj[j].push_back(i);
      }
  for (const auto& a : adj)
    if (a.size() != 2)
      return false;
  std::vector<int64_t> out{ ring[0] };
  size_t prev = 0, cur = adj[0][0];
  while (cur != 0 && out.size() <= k)
  {
    out.push_back(ring[cur]);
    const size_t next = adj[cur][0] == prev ? adj[cur][1] : adj[cur][0];
    prev = cur;
    cur = next;
  }
  if (out.size() != k)
    return false;
  ring = out;
  return true;
}
}

namespace
{
// The cells of `mesh` a selection picks (ascending). rank >= 0: nodes meant for another
// process (PROCESS_ID set, not -1, not rank) are left out.
std::vector<vtkIdType> SelectedCells(vtkPolyData* mesh, vtkSelection* selection, int rank)
{
  std::vector<vtkIdType> ids;
  if (!mesh || mesh->GetNumberOfCells() == 0 || !selection || selection->GetNumberOfNodes() == 0)
    return ids;
  vtkNew<vtkSelection> mine;
  for (unsigned int n = 0; n < selection->GetNumberOfNodes(); ++n)
  {
    vtkSelectionNode* node = selection->GetNode(n);
    vtkInformation* props = node->GetProperties();
    const int pid =
      props->Has(vtkSelectionNode::PROCESS_ID()) ? props->Get(vtkSelectionNode::PROCESS_ID()) : -1;
    if (rank < 0 || pid == -1 || pid == rank)
      mine->AddNode(node);
  }
  if (mine->GetNumberOfNodes() == 0)
    return ids;
  vtkNew<vtkExtractSelection> extract;
  extract->SetInputData(0, mesh);
  extract->SetInputData(1, mine);
  extract->Update();
  vtkDataSet* picked = vtkDataSet::SafeDownCast(extract->GetOutputDataObject(0));
  vtkDataArray* original = picked ? picked->GetCellData()->GetArray("vtkOriginalCellIds") : nullptr;
  for (vtkIdType i = 0; original && i < original->GetNumberOfTuples(); ++i)
    ids.push_back(static_cast<vtkIdType>(original->GetComponent(i, 0)));
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}
}

namespace
{
const char* const OperatorNames[] = { "TO1 (merge two cells)", "TO2 (split a cell)",
  "TO3 (handle or bridge)", "TO4 (cut a tube)" };

/// Why the target cells cannot be used with operator op (empty if they can): a cell that does
/// not exist, or the wrong number of cells.
std::string CheckTargets(int op, const std::vector<int64_t>& ids, int64_t numFaces)
{
  std::ostringstream os;
  for (int64_t id : ids)
  {
    if (id < 0 || id >= numFaces)
    {
      os << OperatorNames[op] << ": cell " << id << " does not exist (the mesh has " << numFaces
         << " cells)";
      return os.str();
    }
  }
  const size_t needed[] = { 2, 1, 2, 0 };
  const bool isTO4 = op == vtkSimplexTopologyOperator::TO4;
  if ((!isTO4 && ids.size() != needed[op]) || (isTO4 && ids.size() < 3))
  {
    os << OperatorNames[op] << " needs ";
    if (isTO4)
      os << "at least 3 cells (the ring around the tube)";
    else
      os << needed[op] << (needed[op] == 1 ? " cell" : " cells");
    os << "; " << ids.size() << " given (CellIds or the selection)";
  }
  return os.str();
}

/// The placement Simplex Mesh To Triangles' Automatic mode will convert the output with: the
/// input's GuardedPlacement, which the output keeps.
mm::SimplexPlacement DualPlacement(vtkPolyData* input)
{
  vtkDataArray* guarded = input->GetFieldData()->GetArray("GuardedPlacement");
  return guarded && guarded->GetNumberOfTuples() == 1 && guarded->GetTuple1(0) == 0
    ? mm::SimplexPlacement::Centroid
    : mm::SimplexPlacement::ShapePreserving;
}

/// Runs operator op on the cells ids (mesh cell ids) in the editor; the refusal reason or "".
std::string ApplyOperator(int op, const int edgeIndices[2], const mm::SimplexMesh& mesh,
  const std::vector<int64_t>& ids, mm::SimplexEditor& editor)
{
  std::vector<int64_t> targets;
  for (int64_t id : ids)
    targets.push_back(editor.EditorFace(id));
  switch (op)
  {
    case vtkSimplexTopologyOperator::TO1:
      return editor.TO1(targets[0], targets[1]);
    case vtkSimplexTopologyOperator::TO2:
      return editor.TO2(targets[0], edgeIndices[0], edgeIndices[1]);
    case vtkSimplexTopologyOperator::TO3:
      return editor.TO3(targets[0], targets[1]);
    default:
    {
      std::vector<int64_t> ring = ids;
      if (!OrderRing(mesh, ring))
        return "TO4: the cells do not form a ring (each must share an edge with exactly two "
               "others)";
      targets.clear();
      for (int64_t id : ring)
        targets.push_back(editor.EditorFace(id));
      return editor.TO4(targets);
    }
  }
}

/// The refusal when the operation made the triangle dual's faults (crossing pairs, zero-area
/// triangles, coincident vertices) more than before, else "".
std::string CheckDualFaults(int op, int64_t before, int64_t after)
{
  if (after <= before)
    return {};
  std::ostringstream os;
  os << OperatorNames[op] << " refused: it would make the triangles of the mesh's "
     << "triangle dual (Simplex Mesh To Triangles) cross or degenerate (" << after
     << " crossing pairs, zero-area triangles and coincident vertices; the input has " << before
     << "). Choose other cells, or apply it to a finer mesh";
  return os.str();
}

/// The edited mesh as the output: the input's field data and a TopologyOperation record.
void WriteEdited(int op, vtkPolyData* input, const mm::SimplexMesh& before,
  const mm::SimplexMesh& after, const std::vector<int64_t>& ids, vtkPolyData* output)
{
  vtkNew<vtkPolyData> edited;
  mmvtk::WriteSimplexMesh(after, input->GetPointData()->GetArray("BoundaryLabels"), edited);
  edited->GetFieldData()->PassData(input->GetFieldData());
  vtkNew<vtkStringArray> record;
  record->SetName("TopologyOperation");
  std::ostringstream os;
  os << OperatorNames[op] << " on cells";
  for (int64_t id : ids)
    os << " " << id;
  os << ": vertices " << before.NumberOfVertices() << " -> " << after.NumberOfVertices()
     << ", cells " << before.NumberOfFaces() << " -> " << after.NumberOfFaces();
  record->InsertNextValue(os.str());
  edited->GetFieldData()->AddArray(record);
  output->ShallowCopy(edited);
}
}

int vtkSimplexTopologyOperator::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkSelection* selection = vtkSelection::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  // Distributed: the operator acts on the whole mesh (gathered on every rank in the serial
  // order, so CellIds count cells as in one process), then each rank keeps its share. A
  // selection is applied to each rank's own piece (its cells, as the render view picked them)
  // and the picked cells are mapped to the whole mesh.
  const mmvtk::DistributedMesh distributed(input);
  std::vector<vtkIdType> picked;
  bool anySelection = false;
  if (distributed.IsDistributed())
  {
    const bool asked = selection && selection->GetNumberOfNodes() > 0;
    picked = distributed.WholeCells(
      SelectedCells(input, selection, distributed.Rank()), asked, &anySelection);
  }
  const int result = this->Operate(distributed.Input(input), anySelection ? nullptr : selection,
    output, anySelection ? &picked : nullptr);
  distributed.Share(output);
  return result;
}

int vtkSimplexTopologyOperator::Operate(vtkPolyData* input, vtkSelection* selection,
  vtkPolyData* output, const std::vector<vtkIdType>* picked)
{
  output->ShallowCopy(input); // replaced on success; kept on any error
  mmvtk::PropertyCheck check;
  check.Choice("Operator", this->Operator, { "TO1", "TO2", "TO3", "TO4" })
    .AtLeast("EdgeIndices[0]", this->EdgeIndices[0], -1)
    .AtLeast("EdgeIndices[1]", this->EdgeIndices[1], -1)
    .Label("BackgroundLabel", this->BackgroundLabel);
  if (check.Failed())
  {
    vtkErrorMacro(<< check.GetMessage() << " The output is the input unchanged.");
    return 1;
  }
  mm::SimplexMesh mesh;
  std::string error =
    mmvtk::ReadSimplexMesh(input, static_cast<int64_t>(this->BackgroundLabel), mesh);
  if (!error.empty())
  {
    vtkErrorMacro(<< error << " The output is the input unchanged.");
    return 1;
  }
  this->UpdateProgress(0.2);
  // Targets: the selected cells, else CellIds.
  std::vector<int64_t> ids;
  const std::vector<vtkIdType> selected = picked ? *picked : SelectedCells(input, selection, -1);
  ids.assign(selected.begin(), selected.end());
  if (ids.empty())
    ids.assign(this->CellIds.begin(), this->CellIds.end());
  error = CheckTargets(this->Operator, ids, mesh.NumberOfFaces());
  mm::SimplexEditor editor(mesh);
  if (error.empty())
  {
    // The operation is refused if it adds faults to the triangle dual.
    const auto placement = DualPlacement(input);
    const int64_t faultsBefore = mm::RoundTripFaults(editor, nullptr, placement);
    error = ApplyOperator(this->Operator, this->EdgeIndices, mesh, ids, editor);
    if (error.empty())
      error = CheckDualFaults(
        this->Operator, faultsBefore, mm::RoundTripFaults(editor, nullptr, placement));
  }
  if (!error.empty())
  {
    vtkErrorMacro(<< error << ". The output is the input unchanged.");
    return 1;
  }
  this->UpdateProgress(0.8);
  WriteEdited(this->Operator, input, mesh, editor.Mesh(), ids, output);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkSimplexTopologyOperator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Operator: TO" << (this->Operator + 1) << "\n";
  os << indent << "CellIds:";
  for (vtkIdType id : this->CellIds)
    os << " " << id;
  os << "\n"
     << indent << "EdgeIndices: " << this->EdgeIndices[0] << " " << this->EdgeIndices[1] << "\n";
}
