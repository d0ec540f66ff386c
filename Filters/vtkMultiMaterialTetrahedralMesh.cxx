// SPDX-License-Identifier: BSD-3-Clause
// vtkMultiMaterialTetrahedralMesh: reads the outward labelled triangles, checks that TetGen can
// mesh them (closed, 2-manifold, nothing crossing), runs mm::MeshLabelVolumes
// (Core/mmTetrahedralMesh.h) and writes the labelled tetrahedra.
#include "vtkMultiMaterialTetrahedralMesh.h"

#include "Core/mmIntersections.h"
#include "Core/mmMeshCheck.h"
#include "Core/mmTetrahedralMesh.h"
#include "mmvtkFilterOpening.h"
#include "mmvtkLabelTable.h"
#include "mmvtkMPI.h"
#include "mmvtkSimplexMeshIO.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

vtkStandardNewMacro(vtkMultiMaterialTetrahedralMesh);

vtkMultiMaterialTetrahedralMesh::vtkMultiMaterialTetrahedralMesh() = default;
vtkMultiMaterialTetrahedralMesh::~vtkMultiMaterialTetrahedralMesh() = default;

int vtkMultiMaterialTetrahedralMesh::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

void vtkMultiMaterialTetrahedralMesh::AddLabelMaxVolume(double label, double volume)
{
  this->LabelMaxVolumes.emplace_back(label, volume);
  this->Modified();
}

void vtkMultiMaterialTetrahedralMesh::RemoveAllLabelMaxVolumes()
{
  if (!this->LabelMaxVolumes.empty())
  {
    this->LabelMaxVolumes.clear();
    this->Modified();
  }
}

// Closed and 2-manifold per label (TetGen needs every region bounded), and no crossing or
// zero-area triangles or coincident vertices (TetGen refuses them, or splits the surface).
bool vtkMultiMaterialTetrahedralMesh::CheckSurface(const std::vector<double>& points,
  const std::vector<int64_t>& tris, const std::vector<int64_t>& pairs)
{
  const int64_t np = static_cast<int64_t>(points.size() / 3),
                nt = static_cast<int64_t>(tris.size() / 3);
  const auto stats = mm::AnalyzeLabelSurfaces(
    points.data(), np, tris.data(), nt, pairs.data(), static_cast<int64_t>(this->BackgroundLabel));
  for (const auto& s : stats)
  {
    if (!s.ClosedManifold())
    {
      vtkErrorMacro(<< "Label " << s.Label << "'s surface is not closed and 2-manifold ("
                    << s.BoundaryEdges << " boundary edges, " << s.NonManifoldEdges
                    << " non-manifold edges, " << s.NonManifoldVertices
                    << " non-manifold vertices): a volume mesh needs every label enclosed. Give "
                       "the output of Multi-Material Dual Contouring (or of a filter after it), "
                       "not a clipped or extracted part.");
      return false;
    }
    if (!s.Oriented)
    {
      vtkErrorMacro(<< "Label " << s.Label << "'s surface is not consistently wound ("
                    << s.MisorientedEdges
                    << " edges traversed twice the same way): its triangles must all point out "
                       "of the label in BoundaryLabels component 0.");
      return false;
    }
  }
  const mm::IntersectionReport found = mm::FindIntersections(points.data(), np, tris.data(), nt,
    [this](double f)
    {
      this->UpdateProgress(0.05 + 0.15 * f);
      return !this->CheckAbort();
    });
  if (!found.Crossings.empty() || !found.ZeroArea.empty() || !found.Coincident.empty())
  {
    vtkErrorMacro(<< "The surface has " << found.Crossings.size() << " crossing triangle pairs, "
                  << found.ZeroArea.size() << " zero-area triangles and " << found.Coincident.size()
                  << " coincident vertices: TetGen cannot mesh it. Smooth with Prevent "
                     "Intersections on, or mesh the raw contour (Material Mesh Check with Check "
                     "Intersections shows where).");
    return false;
  }
  return !this->CheckAbort();
}

// The tetrahedra this rank keeps (all of them in one process; a contiguous share of the whole
// mesh's cells otherwise) with the points they use, the cell array Label, the label table, and
// distributed, point and cell GlobalIds numbering the whole mesh.
void vtkMultiMaterialTetrahedralMesh::WriteGrid(
  vtkPolyData* input, const mm::TetMesh& mesh, int rank, int ranks, vtkUnstructuredGrid* output)
{
  const int64_t nt = static_cast<int64_t>(mesh.Labels.size());
  const int64_t first = nt * rank / ranks, last = nt * (rank + 1) / ranks;
  const int64_t np = static_cast<int64_t>(mesh.Points.size() / 3);
  std::vector<int64_t> local(ranks > 1 ? np : 0, -1), global;
  auto id = [&](int64_t p) -> vtkIdType
  {
    if (ranks == 1)
      return static_cast<vtkIdType>(p);
    if (local[p] < 0)
    {
      local[p] = static_cast<int64_t>(global.size());
      global.push_back(p);
    }
    return static_cast<vtkIdType>(local[p]);
  };
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(last - first, 4 * (last - first));
  int64_t lo = 0, hi = 0;
  for (int64_t t = first; t < last; ++t)
  {
    const vtkIdType q[4] = { id(mesh.Tets[4 * t]), id(mesh.Tets[4 * t + 1]),
      id(mesh.Tets[4 * t + 2]), id(mesh.Tets[4 * t + 3]) };
    cells->InsertNextCell(4, q);
    lo = std::min(lo, mesh.Labels[t]);
    hi = std::max(hi, mesh.Labels[t]);
  }
  vtkNew<vtkDoubleArray> coords;
  coords->SetNumberOfComponents(3);
  if (ranks == 1)
  {
    coords->SetNumberOfTuples(np);
    std::copy(mesh.Points.begin(), mesh.Points.end(), coords->GetPointer(0));
  }
  else
  {
    coords->SetNumberOfTuples(static_cast<vtkIdType>(global.size()));
    for (size_t i = 0; i < global.size(); ++i)
      coords->SetTuple(static_cast<vtkIdType>(i), &mesh.Points[3 * global[i]]);
  }
  vtkNew<vtkPoints> points;
  points->SetData(coords);
  output->SetPoints(points);
  output->SetCells(VTK_TETRA, cells);
  // The labels as int when they fit (as the TetGen Mesh Reader gives them), else 64-bit.
  const bool narrow =
    lo >= std::numeric_limits<int>::min() && hi <= std::numeric_limits<int>::max();
  vtkSmartPointer<vtkDataArray> labels = narrow
    ? vtkSmartPointer<vtkDataArray>(vtkSmartPointer<vtkIntArray>::New())
    : vtkSmartPointer<vtkDataArray>(vtkSmartPointer<vtkTypeInt64Array>::New());
  labels->SetName("Label");
  labels->SetNumberOfTuples(last - first);
  for (int64_t t = first; t < last; ++t)
    labels->SetTuple1(t - first, static_cast<double>(mesh.Labels[t]));
  output->GetCellData()->AddArray(labels);
  output->GetCellData()->SetActiveScalars("Label");
  if (ranks > 1)
  {
    vtkNew<vtkIdTypeArray> pointIds, cellIds;
    pointIds->SetName("GlobalIds");
    cellIds->SetName("GlobalIds");
    for (int64_t p : global)
      pointIds->InsertNextValue(static_cast<vtkIdType>(p));
    for (int64_t t = first; t < last; ++t)
      cellIds->InsertNextValue(static_cast<vtkIdType>(t));
    output->GetPointData()->SetGlobalIds(pointIds);
    output->GetCellData()->SetGlobalIds(cellIds);
  }
  mmvtk::PassLabelTable(input->GetFieldData(), output->GetFieldData());
}

// The steps: the properties; the whole surface (gathered when distributed), wound outward;
// CheckSurface; the mesh (mm::MeshLabelVolumes); WriteGrid.
int vtkMultiMaterialTetrahedralMesh::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  output->Initialize();
  mmvtk::PropertyCheck check;
  check
    .Require(this->RadiusEdgeRatio == 0 || this->RadiusEdgeRatio >= 1.1,
      "RadiusEdgeRatio is " + mmvtk::Num(this->RadiusEdgeRatio) +
        "; it must be 0 (no quality refinement) or at least 1.1 (TetGen may not finish "
        "below).")
    .Range("RadiusEdgeRatio", this->RadiusEdgeRatio, 0, 1e6)
    .AtLeast("MaxVolume", this->MaxVolume, 0)
    .Finite("MaxVolume", this->MaxVolume)
    .Choice("BackgroundPockets", this->BackgroundPockets, { "Empty", "Labelled" })
    .Label("BackgroundLabel", this->BackgroundLabel);
  for (const auto& lv : this->LabelMaxVolumes)
    check.Label("LabelMaxVolumes (label)", lv.first)
      .Require(lv.second > 0 && std::isfinite(lv.second),
        "LabelMaxVolumes gives label " + mmvtk::Num(lv.first) + " the volume " +
          mmvtk::Num(lv.second) + "; it must be a positive volume.");
  const mmvtk::MeshFilterOpening opening(this, check, input,
    "Give it a closed multi-material surface (Multi-Material Dual Contouring's output).");
  const int64_t bg = static_cast<int64_t>(this->BackgroundLabel);
  std::vector<int64_t> tris, pairs;
  if (!opening.Ok() || !opening.ReadTriangles(bg, tris, pairs))
    return 0;
  input = opening.Input();
  std::vector<double> points;
  mmvtk::ReadPoints(input, points);
  this->UpdateProgress(0.05);
  if (!this->CheckSurface(points, tris, pairs))
    return this->CheckAbort() ? 1 : 0;
  mm::TetMeshParameters params;
  params.RadiusEdgeRatio = this->RadiusEdgeRatio;
  params.MaxVolume = this->MaxVolume;
  for (const auto& lv : this->LabelMaxVolumes)
    params.LabelMaxVolumes.emplace_back(static_cast<int64_t>(lv.first), lv.second);
  params.SurfaceSteinerPoints = this->SurfaceSteinerPoints;
  params.ByLabel = this->MeshLabelsApart;
  params.MeshPockets = this->BackgroundPockets == LABELLED;
  params.Background = bg;
  this->UpdateProgress(0.2);
  mm::TetMesh mesh;
  const std::string error =
    mm::MeshLabelVolumes(points.data(), static_cast<int64_t>(points.size() / 3), tris.data(),
      static_cast<int64_t>(tris.size() / 3), pairs.data(), params, mesh);
  if (!error.empty())
  {
    vtkErrorMacro(<< "Tetrahedral mesh (TetGen -" << mm::TetGenSwitches(params) << "): " << error
                  << ".");
    return 0;
  }
  this->UpdateProgress(0.9);
  if (this->CheckAbort())
    return 1;
  vtkMultiProcessController* controller = mmvtk::DistributedController();
  const int ranks = controller ? controller->GetNumberOfProcesses() : 1;
  const int rank = controller ? controller->GetLocalProcessId() : 0;
  this->WriteGrid(input, mesh, rank, ranks, output);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMultiMaterialTetrahedralMesh::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RadiusEdgeRatio: " << this->RadiusEdgeRatio << "\n";
  os << indent << "MaxVolume: " << this->MaxVolume << "\n";
  os << indent << "LabelMaxVolumes:";
  for (const auto& lv : this->LabelMaxVolumes)
    os << " (" << lv.first << ", " << lv.second << ")";
  os << "\n" << indent << "SurfaceSteinerPoints: " << this->SurfaceSteinerPoints << "\n";
  os << indent << "MeshLabelsApart: " << this->MeshLabelsApart << "\n";
  os << indent
     << "BackgroundPockets: " << (this->BackgroundPockets == LABELLED ? "Labelled" : "Empty")
     << "\n";
  os << indent << "BackgroundLabel: " << this->BackgroundLabel << "\n";
}
