// SPDX-License-Identifier: BSD-3-Clause
// vtkMultiMaterialSurfaceSmoothing: validates the labelled triangles, maps labels to dense
// material indices, runs mm::SmoothMaterialSurface (Core/mmSurfaceSmoothing.h) and writes
// the new positions into a shallow copy of the input.
#include "vtkMultiMaterialSurfaceSmoothing.h"

#include "Core/mmSurfaceSmoothing.h"
#include "mmvtkFilterOpening.h"
#include "mmvtkInputChecks.h"
#include "mmvtkMPI.h"
#include "mmvtkMeshInput.h"
#include "mmvtkSimplexMeshIO.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <map>

vtkStandardNewMacro(vtkMultiMaterialSurfaceSmoothing);

vtkMultiMaterialSurfaceSmoothing::vtkMultiMaterialSurfaceSmoothing() = default;
vtkMultiMaterialSurfaceSmoothing::~vtkMultiMaterialSurfaceSmoothing() = default;

namespace
{
// RequestData's steps (see it for the order).

// Dense material indices of the label pairs (the background -1), and the labels in their order.
void DenseMaterials(const std::vector<int64_t>& pairs, int64_t bg, std::vector<int64_t>& values,
  std::vector<int32_t>& mats)
{
  values = pairs;
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  values.erase(std::remove(values.begin(), values.end(), bg), values.end());
  mats.resize(pairs.size());
  for (size_t i = 0; i < pairs.size(); ++i)
  {
    mats[i] = pairs[i] == bg
      ? -1
      : static_cast<int32_t>(
          std::lower_bound(values.begin(), values.end(), pairs[i]) - values.begin());
  }
}

// Label Voxels volume target: each material's voxel count (the contouring's LabelVoxelValues /
// LabelVoxelCounts) times the voxel volume of the label-sample grid.
std::string LabelVoxelVolumes(
  vtkPolyData* input, bool haveGrid, const std::vector<int64_t>& values, mm::SmoothingParameters& p)
{
  vtkDataArray* lv = input->GetFieldData()->GetArray("LabelVoxelValues");
  vtkDataArray* lc = input->GetFieldData()->GetArray("LabelVoxelCounts");
  if (!haveGrid || !lv || !lc || lv->GetNumberOfTuples() != lc->GetNumberOfTuples())
    return "Volume Target is Label Voxels but the input lacks the field arrays DualCellGrid, "
           "LabelVoxelValues and LabelVoxelCounts (written by Multi-Material Dual Contouring). "
           "Smooth the contouring's output directly, or set Volume Target to Input Mesh.";
  const double* g = p.IndexToWorld;
  const double voxel = std::fabs(g[0] * (g[5] * g[10] - g[6] * g[9]) -
    g[1] * (g[4] * g[10] - g[6] * g[8]) + g[2] * (g[4] * g[9] - g[5] * g[8]));
  std::map<int64_t, double> volumes;
  for (vtkIdType i = 0; i < lv->GetNumberOfTuples(); ++i)
  {
    volumes[static_cast<int64_t>(lv->GetTuple1(i))] = voxel * lc->GetTuple1(i);
  }
  p.TargetVolumes.resize(values.size());
  for (size_t m = 0; m < values.size(); ++m)
  {
    auto it = volumes.find(values[m]);
    if (it == volumes.end() || !(it->second > 0))
      return "Label " + std::to_string(values[m]) +
        " has no voxel count in LabelVoxelCounts; set Volume Target to Input Mesh.";
    p.TargetVolumes[m] = it->second;
  }
  return std::string();
}

// The output: the input with the smoothed points (and the outward triangles when they were
// reversed), SmoothingDisplacement per point, and the per-material volumes before and after
// and the held-back vertex count as field arrays.
void WriteSmoothed(vtkPolyData* input, const std::vector<int64_t>& tris, bool reversed,
  const std::vector<double>& in, const std::vector<double>& out, const std::vector<int64_t>& values,
  const mm::SmoothingResult& result, vtkPolyData* output)
{
  output->ShallowCopy(input);
  if (reversed)
  {
    output->SetPolys(mmvtk::TrianglesAsCells(tris));
  }
  vtkNew<vtkPoints> points;
  points->SetDataType(input->GetPoints()->GetDataType());
  points->SetNumberOfPoints(input->GetNumberOfPoints());
  vtkNew<vtkFloatArray> moved;
  moved->SetName("SmoothingDisplacement");
  moved->SetNumberOfValues(input->GetNumberOfPoints());
  for (vtkIdType v = 0; v < input->GetNumberOfPoints(); ++v)
  {
    points->SetPoint(v, out.data() + 3 * v);
    const double d[3] = { out[3 * v] - in[3 * v], out[3 * v + 1] - in[3 * v + 1],
      out[3 * v + 2] - in[3 * v + 2] };
    moved->SetValue(v, static_cast<float>(std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2])));
  }
  output->SetPoints(points);
  output->GetPointData()->AddArray(moved);
  vtkNew<vtkDoubleArray> labels, before, after;
  labels->SetName("SmoothingLabels");
  before->SetName("SmoothingVolumeBefore");
  after->SetName("SmoothingVolumeAfter");
  for (size_t m = 0; m < values.size(); ++m)
  {
    labels->InsertNextValue(static_cast<double>(values[m]));
    before->InsertNextValue(result.VolumeBefore[m]);
    after->InsertNextValue(result.VolumeAfter[m]);
  }
  output->GetFieldData()->AddArray(labels);
  output->GetFieldData()->AddArray(before);
  output->GetFieldData()->AddArray(after);
  vtkNew<vtkIdTypeArray> held;
  held->SetName("SmoothingHeldBackVertices");
  held->InsertNextValue(static_cast<vtkIdType>(result.HeldBackVertices));
  output->GetFieldData()->AddArray(held);
}
}

// The steps: the opening (checks, gather, no triangles); the outward labelled triangles and
// DenseMaterials; CoreParameters (with LabelVoxelVolumes); mm::SmoothMaterialSurface;
// WriteSmoothed; distributed, this rank's share.
int vtkMultiMaterialSurfaceSmoothing::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  mmvtk::PropertyCheck check;
  check.Range("NumberOfIterations", this->NumberOfIterations, 1, 200)
    .Range("PassBand", this->PassBand, 0.001, 1)
    .Choice("VolumeTarget", this->VolumeTarget, { "Input Mesh", "Label Voxels" })
    .Choice("Constraint", this->Constraint, { "None", "Dual Cell", "Distance", "Voxel Distance" })
    .AtLeast("MaxDistance", this->MaxDistance, 0)
    .AtLeast("MaxVoxelDistance", this->MaxVoxelDistance, 0)
    .Range("MinRadiusRatio", this->MinRadiusRatio, 0, 0.5)
    .Label("BackgroundLabel", this->BackgroundLabel);
  const mmvtk::MeshFilterOpening opening(this, check, input,
    "Give it the output of Multi-Material Dual Contouring (or any closed triangle mesh).");
  if (!opening.Ok())
  {
    return 0;
  }
  input = opening.Input();
  if (mmvtk::IsSimplexMesh(input))
  {
    vtkErrorMacro(<< "The input is a 2-simplex mesh; this filter smooths triangle meshes. "
                     "Apply Simplex Mesh To Triangles first, or deform the simplex mesh with "
                     "Multi-Material Simplex Deformation.");
    return 0;
  }
  std::vector<int64_t> tris, pairs, values;
  std::vector<int32_t> mats;
  const int64_t bg = static_cast<int64_t>(this->BackgroundLabel);
  bool reversed = false;
  mm::SmoothingParameters p;
  if (!opening.ReadTriangles(bg, tris, pairs, &reversed))
  {
    return 0;
  }
  DenseMaterials(pairs, bg, values, mats);
  if (!this->CoreParameters(input, values, p))
  {
    return 0;
  }
  std::vector<double> in, out;
  mmvtk::ReadPoints(input, in);
  out.resize(in.size());
  mm::SmoothingResult result;
  std::string error = mm::SmoothMaterialSurface(input->GetNumberOfPoints(), in.data(),
    static_cast<int64_t>(tris.size() / 3), tris.data(), mats.data(),
    static_cast<int>(values.size()), p, out.data(), &result,
    [this](double f)
    {
      this->UpdateProgress(f);
      return !this->CheckAbort();
    });
  if (error == "aborted")
  {
    return 1;
  }
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  WriteSmoothed(input, tris, reversed, in, out, values, result, output);
  vtkDebugMacro(<< "interface " << result.InterfaceVertices << ", curve " << result.CurveVertices
                << ", fixed " << result.FixedVertices << ", constrained "
                << result.ConstrainedVertices << ", flipped " << result.FlippedTriangles
                << ", guard faults " << result.GuardFaults << ", held back "
                << result.HeldBackVertices);
  opening.Distributed().Share(output);
  this->UpdateProgress(1.0);
  return 1;
}

// The core's parameters from the properties, with the label-sample grid (index -> world) the
// Dual Cell and Voxel Distance constraints and the Label Voxels volume target need. False
// after an error.
bool vtkMultiMaterialSurfaceSmoothing::CoreParameters(
  vtkPolyData* input, const std::vector<int64_t>& values, mm::SmoothingParameters& p)
{
  p.Iterations = this->NumberOfIterations;
  p.PassBand = this->PassBand;
  p.PreserveVolume = this->PreserveVolume;
  p.Constraint = this->Constraint;
  p.MaxDistance = this->MaxDistance;
  p.MaxVoxels = this->MaxVoxelDistance;
  p.SmoothJunctionCurves = this->SmoothJunctionCurves;
  p.Guard = this->PreventIntersections;
  p.MinRadiusRatio = this->MinRadiusRatio;
  vtkDataArray* grid = input->GetFieldData()->GetArray("DualCellGrid");
  const bool haveGrid = grid && grid->GetNumberOfValues() == 12;
  for (int i = 0; haveGrid && i < 12; ++i)
  {
    p.IndexToWorld[i] =
      grid->GetComponent(i / grid->GetNumberOfComponents(), i % grid->GetNumberOfComponents());
  }
  if ((this->Constraint == DUAL_CELL || this->Constraint == VOXEL_DISTANCE) && !haveGrid)
  {
    vtkErrorMacro(<< "Constraint is "
                  << (this->Constraint == DUAL_CELL ? "Dual Cell" : "Voxel Distance")
                  << " but the input has no field array 'DualCellGrid' (12 values, written by "
                     "Multi-Material Dual Contouring). Smooth the contouring's output directly, "
                     "or set Constraint to Distance (with MaxDistance in world units) or None.");
    return false;
  }
  if (this->PreserveVolume && this->VolumeTarget == LABEL_VOXELS)
  {
    const std::string error = LabelVoxelVolumes(input, haveGrid, values, p);
    if (!error.empty())
    {
      vtkErrorMacro(<< error);
      return false;
    }
  }
  return true;
}

void vtkMultiMaterialSurfaceSmoothing::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfIterations: " << this->NumberOfIterations << "\n";
  os << indent << "PassBand: " << this->PassBand << "\n";
  os << indent << "PreserveVolume: " << this->PreserveVolume << "\n";
  os << indent << "VolumeTarget: " << this->VolumeTarget << "\n";
  os << indent << "Constraint: " << this->Constraint << "\n";
  os << indent << "MaxDistance: " << this->MaxDistance << "\n";
  os << indent << "MaxVoxelDistance: " << this->MaxVoxelDistance << "\n";
  os << indent << "SmoothJunctionCurves: " << this->SmoothJunctionCurves << "\n";
  os << indent << "BackgroundLabel: " << this->BackgroundLabel << "\n";
  os << indent << "PreventIntersections: " << this->PreventIntersections << "\n";
  os << indent << "MinRadiusRatio: " << this->MinRadiusRatio << "\n";
}
