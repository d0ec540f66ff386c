// SPDX-License-Identifier: BSD-3-Clause
// vtkMultiMaterialSimplexDeformation: reads the simplex mesh and the edge map, runs
// mm::SimplexDeformer (Core/mmSimplexDeformation.h) up to the requested time step from the
// nearest cached state, and writes the mesh and the per-iteration table.
#include "vtkMultiMaterialSimplexDeformation.h"

#include "Core/mmSimplexDeformation.h"
#include "mmvtkInputChecks.h"
#include "mmvtkMPI.h"
#include "mmvtkMeshInput.h"
#include "mmvtkSimplexMeshIO.h"
#include "vtkImageEdgeMap.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkMatrix3x3.h>
#include <vtkObjectFactory.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkTable.h>

#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <string>

vtkStandardNewMacro(vtkMultiMaterialSimplexDeformation);

struct vtkMultiMaterialSimplexDeformation::Cache
{
  vtkMTimeType Key[3] = { 0, 0, 0 };
  bool Valid = false;
  mm::SimplexMesh Mesh;
  vtkSmartPointer<vtkPolyData> Whole; // distributed runs: the gathered input mesh
  std::vector<double> Edges, Diffused;
  mm::WorldImage Image, Intensity;
  std::unique_ptr<mm::SimplexDeformer> Deformer;
  int Current = 0;    // iteration the deformer holds
  int Converged = -1; // first iteration below the tolerance
  std::map<int, std::pair<std::vector<double>, std::vector<double>>> Checkpoints;
  std::vector<mm::IterationStatistics> Stats;  // index k-1: iteration k
  std::vector<std::vector<double>> LabelMeans; // per iteration, per label
  std::vector<int64_t> Labels;
  double Voxel = 1; // the image's smallest spacing
};

vtkMultiMaterialSimplexDeformation::vtkMultiMaterialSimplexDeformation()
  : State(new Cache)
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(3);
}

vtkMultiMaterialSimplexDeformation::~vtkMultiMaterialSimplexDeformation() = default;

int vtkMultiMaterialSimplexDeformation::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkPolyData" : "vtkImageData");
  return 1;
}

int vtkMultiMaterialSimplexDeformation::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkPolyData" : "vtkTable");
  return 1;
}

int vtkMultiMaterialSimplexDeformation::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // Out of range (RequestData says so): one time step, not billions.
  const int n =
    this->Iterations >= 1 && this->Iterations <= MaximumIterations ? this->Iterations : 0;
  std::vector<double> steps(n + 1);
  for (int k = 0; k <= n; ++k)
    steps[k] = k;
  const double range[2] = { 0.0, double(n) };
  for (int port = 0; port < 3; ++port)
  {
    vtkInformation* outInfo = outputVector->GetInformationObject(port);
    outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), steps.data(), n + 1);
    outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  }
  return 1;
}

int vtkMultiMaterialSimplexDeformation::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The time is the iteration number: not passed upstream to the static inputs.
  for (int port = 0; port < 2; ++port)
    if (vtkInformation* inInfo = inputVector[port]->GetInformationObject(0))
      inInfo->Remove(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  // The surfaces may lie anywhere in the image (and every rank samples it anywhere along
  // them): ask for the whole image, whatever the Input's extent or an earlier request.
  if (vtkInformation* imageInfo = inputVector[1]->GetInformationObject(0))
  {
    if (imageInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    {
      int whole[6];
      imageInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
      imageInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), whole, 6);
      imageInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
      imageInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
      imageInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
    }
  }
  return 1;
}

// The steps, in order:
//  1. CheckProperties  every property in its range, an Image connected with a valid geometry;
//  2. GatherIfStale    whether the inputs or properties changed (distributed: all ranks agree,
//                      and the whole mesh is gathered on every rank);
//  3. Prepare          (when stale) the simplex mesh, the edge map, the deformer;
//  4. RequestedStep    the time step asked for;
//  5. Advance          iterate from the nearest checkpoint to that step (progress, Abort);
//  6. WriteMesh        the mesh at that step with its Displacement, the tables;
//  7. ShareOutputs     (distributed) this rank's share of the mesh, the tables on rank 0.
int vtkMultiMaterialSimplexDeformation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkImageData* image = vtkImageData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkTable* table = vtkTable::GetData(outputVector, 1);
  vtkTable* meshTable = vtkTable::GetData(outputVector, 2);
  output->Initialize();
  table->Initialize();
  meshTable->Initialize();
  if (!this->CheckProperties(image))
  {
    return 0;
  }
  vtkMultiProcessController* controller = mmvtk::DistributedController();
  if (this->GatherIfStale(input, image, controller) && !this->Prepare(input, image, controller))
  {
    return 0;
  }
  if (!this->Advance(this->RequestedStep(request, outputVector), controller))
  {
    this->State->Valid = false; // aborted: the partial run is not kept
    output->Initialize();
    return 1;
  }
  this->WriteMesh(input, output);
  this->WriteTables(input, table, meshTable);
  if (controller)
  {
    this->ShareOutputs(controller, output, table, meshTable);
  }
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
bool vtkMultiMaterialSimplexDeformation::CheckProperties(vtkImageData* image)
{
  std::ostringstream bad;
  if (this->Iterations < 1 || this->Iterations > MaximumIterations)
    bad << "Iterations must be at least 1 and at most " << MaximumIterations << " (it is "
        << this->Iterations << "); each is a time step, and the defaults come to rest within 100.";
  else if (!image)
    bad << "No Image input: connect an image (raw, or the output of Image Edge Map).";
  mmvtk::PropertyCheck check;
  check.Require(bad.str().empty(), bad.str())
    .Range("Alpha", this->Parameters.Alpha, 0, 1)
    .Range("Beta", this->Parameters.Beta, 0, 1)
    .Range("Gamma", this->Parameters.Gamma, 0, 1)
    .Range("Rigidity", this->Parameters.Rigidity, 1, 100)
    .AtLeast("SearchDistance", this->Parameters.SearchDistance, 0)
    .Range("SearchSamples", this->Parameters.SearchSamples, 1, 1000)
    .AtLeast("CaptureRange", this->Parameters.CaptureRange, 0)
    .Range("EdgePrior", this->Parameters.EdgePrior, 0, 100)
    .Choice("ImageForce", this->GetImageForce(), { "Edge", "Region" })
    .Range("RegionDepth", this->Parameters.RegionDepth, 0.5, 20)
    .Range("RegionContrast", this->Parameters.RegionContrast, 0, 100)
    .Range("ConfirmBand", this->Parameters.ConfirmBand, 0, 10)
    .Range("RegionUpdate", this->Parameters.RegionUpdate, 0, MaximumIterations)
    .Range("RegionSlide", this->Parameters.RegionSlide, 0, 10)
    .Range("EdgeContrast", this->Parameters.EdgeContrast, 0, 100)
    .Range("DeadBand", this->Parameters.DeadBand, 0, 10)
    .Range("ForceSmoothing", this->Parameters.ForceSmoothing, 0, 100)
    .AtLeast("Tolerance", this->Tolerance, 0)
    .Range("StepLimit", this->Parameters.StepLimit, 0.001, 1)
    .Range("CoolingStart", this->Parameters.CoolingStart, 0, MaximumIterations)
    .Range("MinRadiusRatio", this->Parameters.MinRadiusRatio, 0, 0.99)
    .Range("CheckpointInterval", this->CheckpointInterval, 1, MaximumIterations)
    .Label("BackgroundLabel", this->BackgroundLabel);
  if (image && !check.Failed())
  {
    const std::string geometry = mmvtk::CheckImageGeometry(image);
    check.Require(geometry.empty(), geometry);
  }
  if (check.Failed())
  {
    vtkErrorMacro(<< check.GetMessage());
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
// Distributed: the ranks agree on recomputing (MTimes are per process), then the whole input
// mesh is gathered on every rank (collective) and the serial algorithm runs on it; `input`
// becomes the gathered mesh. Returns whether the run must be prepared again.
bool vtkMultiMaterialSimplexDeformation::GatherIfStale(
  vtkPolyData*& input, vtkImageData* image, vtkMultiProcessController* controller)
{
  Cache& c = *this->State;
  const vtkMTimeType key[3] = { input->GetMTime(), image->GetMTime(), this->GetMTime() };
  bool stale = !c.Valid || key[0] != c.Key[0] || key[1] != c.Key[1] || key[2] != c.Key[2];
  vtkSmartPointer<vtkPolyData> whole = c.Whole;
  if (controller)
  {
    int mine = stale ? 1 : 0, any = 0;
    controller->AllReduce(&mine, &any, 1, vtkCommunicator::MAX_OP);
    stale = any != 0;
    if (stale)
    {
      whole = mmvtk::GatherMesh(input, controller);
    }
    input = whole;
  }
  if (stale)
  {
    c = Cache();
    c.Whole = whole;
    std::copy(key, key + 3, c.Key);
    this->IterationsComputed = 0;
  }
  return stale;
}

//------------------------------------------------------------------------------
// A new run: the simplex mesh, the edge map (and the diffused intensity), the deformer at
// iteration 0 and the labels the tables report.
bool vtkMultiMaterialSimplexDeformation::Prepare(
  vtkPolyData* input, vtkImageData* image, vtkMultiProcessController* controller)
{
  Cache& c = *this->State;
  const std::string error =
    mmvtk::ReadSimplexMesh(input, static_cast<int64_t>(this->BackgroundLabel), c.Mesh);
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return false;
  }
  vtkSmartPointer<vtkImageData> edgeImage = this->EdgeImage(image);
  if (!edgeImage || !this->ReadEdgeImage(edgeImage) || !this->CheckOverlap(input, edgeImage))
  {
    return false;
  }
  this->MakeDeformer(controller);
  c.Checkpoints[0] = { c.Mesh.Points, c.Mesh.Points };
  for (int64_t l : c.Mesh.Pairs)
    if (l != c.Mesh.Background)
      c.Labels.push_back(l);
  std::sort(c.Labels.begin(), c.Labels.end());
  c.Labels.erase(std::unique(c.Labels.begin(), c.Labels.end()), c.Labels.end());
  c.Valid = true;
  return true;
}

//------------------------------------------------------------------------------
// The edge magnitude: the Image itself when it has EdgeMagnitude, else Image Edge Map of it
// (keeping the diffused intensity when the polarity test or the region force needs it). Null
// after an error.
vtkSmartPointer<vtkImageData> vtkMultiMaterialSimplexDeformation::EdgeImage(vtkImageData* image)
{
  if (image->GetPointData()->GetArray("EdgeMagnitude"))
  {
    return image;
  }
  vtkDataArray* raw = image->GetPointData()->GetScalars();
  for (vtkIdType p = 0; raw && p < raw->GetNumberOfTuples(); ++p)
    if (std::isnan(raw->GetComponent(p, 0)))
    {
      vtkErrorMacro(<< "The image holds NaN (point " << p << "); replace NaN values first.");
      return nullptr;
    }
  vtkNew<vtkImageEdgeMap> edges;
  edges->SetInputData(image);
  edges->SetKeepDiffused(
    this->Parameters.EdgePolarity || this->Parameters.ImageForce == mm::ImageForce::Region);
  edges->Update();
  vtkSmartPointer<vtkImageData> edgeImage = edges->GetOutput();
  if (!edgeImage->GetPointData()->GetArray("EdgeMagnitude"))
  {
    vtkErrorMacro(<< "The Image has no point scalars to compute an edge map from; give it "
                     "an intensity image or the output of Image Edge Map.");
    return nullptr;
  }
  return edgeImage;
}

//------------------------------------------------------------------------------
// The edge values (and the diffused intensity) and the grid's world geometry into the cache.
bool vtkMultiMaterialSimplexDeformation::ReadEdgeImage(vtkImageData* edgeImage)
{
  Cache& c = *this->State;
  vtkDataArray* mag = edgeImage->GetPointData()->GetArray("EdgeMagnitude");
  const vtkIdType np = edgeImage->GetNumberOfPoints();
  c.Edges.resize(np);
  for (vtkIdType p = 0; p < np; ++p)
  {
    c.Edges[p] = mag->GetComponent(p, 0);
    if (std::isnan(c.Edges[p]))
    {
      vtkErrorMacro(<< "The edge map holds NaN (point " << p << "); replace NaN values first.");
      return false;
    }
  }
  vtkDataArray* diffused =
    this->Parameters.EdgePolarity || this->Parameters.ImageForce == mm::ImageForce::Region
    ? edgeImage->GetPointData()->GetArray("Diffused")
    : nullptr;
  if (diffused)
  {
    c.Diffused.resize(np);
    for (vtkIdType p = 0; p < np; ++p)
      c.Diffused[p] = diffused->GetComponent(p, 0);
  }
  int dims[3];
  edgeImage->GetDimensions(dims);
  for (int a = 0; a < 3; ++a)
  {
    c.Image.Dims[a] = dims[a];
    c.Image.Origin[a] = edgeImage->GetOrigin()[a];
    c.Image.Spacing[a] = edgeImage->GetSpacing()[a];
    for (int b = 0; b < 3; ++b)
      c.Image.Direction[3 * a + b] = edgeImage->GetDirectionMatrix()->GetElement(a, b);
  }
  // The grid's origin is its first point (index (0,0,0) of the extent).
  int ext[6];
  edgeImage->GetExtent(ext);
  double first[3];
  edgeImage->TransformIndexToPhysicalPoint(ext[0], ext[2], ext[4], first);
  std::copy(first, first + 3, c.Image.Origin);
  c.Image.Values = c.Edges.data();
  c.Intensity = c.Image;
  c.Intensity.Values = c.Diffused.data();
  return true;
}

//------------------------------------------------------------------------------
bool vtkMultiMaterialSimplexDeformation::CheckOverlap(vtkPolyData* input, vtkImageData* edgeImage)
{
  double mb[6], ib[6];
  input->GetBounds(mb);
  edgeImage->GetBounds(ib);
  if (mb[1] < ib[0] || mb[0] > ib[1] || mb[3] < ib[2] || mb[2] > ib[3] || mb[5] < ib[4] ||
    mb[4] > ib[5])
  {
    vtkErrorMacro(<< "The mesh and the image do not overlap: mesh bounds [" << mb[0] << ", "
                  << mb[1] << "] x [" << mb[2] << ", " << mb[3] << "] x [" << mb[4] << ", " << mb[5]
                  << "], image bounds [" << ib[0] << ", " << ib[1] << "] x [" << ib[2] << ", "
                  << ib[3] << "] x [" << ib[4] << ", " << ib[5]
                  << "]. Check that both are in the same world coordinates.");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
// The core's parameters are the properties (SimplexDeformer turns voxel distances into world
// units), and the deformer; distributed, each rank updates an equal range of vertices per
// iteration and an all-gather gives every rank all the new positions (5 doubles per vertex:
// position and force norms).
void vtkMultiMaterialSimplexDeformation::MakeDeformer(vtkMultiProcessController* controller)
{
  Cache& c = *this->State;
  // Without the intensity there is no gradient-direction test and no region force.
  mm::DeformationParameters prm = this->Parameters;
  prm.EdgePolarity = prm.EdgePolarity && !c.Diffused.empty();
  if (prm.ImageForce == mm::ImageForce::Region && c.Diffused.empty())
  {
    vtkWarningMacro(<< "ImageForce Region needs the image's intensity, and the Image is an "
                       "edge map without it: the Edge force is used. Connect the raw image, or "
                       "Image Edge Map with KeepDiffused on.");
    prm.ImageForce = mm::ImageForce::Edge;
  }
  c.Voxel = std::min(c.Image.Spacing[0], std::min(c.Image.Spacing[1], c.Image.Spacing[2]));
  c.Deformer.reset(
    new mm::SimplexDeformer(c.Mesh, &c.Image, prm, c.Diffused.empty() ? nullptr : &c.Intensity));
  if (!controller)
  {
    return;
  }
  const int ranks = controller->GetNumberOfProcesses(), me = controller->GetLocalProcessId();
  const int64_t nv = c.Mesh.NumberOfVertices();
  auto lo = [nv, ranks](int r) { return nv * r / ranks; };
  c.Deformer->SetPartition(lo(me), lo(me + 1),
    [controller, ranks, me, lo](std::vector<double>& values)
    {
      std::vector<vtkIdType> lengths(ranks), offsets(ranks);
      for (int r = 0; r < ranks; ++r)
      {
        offsets[r] = 5 * lo(r);
        lengths[r] = 5 * (lo(r + 1) - lo(r));
      }
      std::vector<double> mine(
        values.begin() + offsets[me], values.begin() + offsets[me] + lengths[me]);
      controller->AllGatherV(
        mine.data(), values.data(), lengths[me], lengths.data(), offsets.data());
    });
}

//------------------------------------------------------------------------------
// The time step asked for on the port being updated (the table's port may be asked alone),
// within 0..Iterations and not past convergence.
int vtkMultiMaterialSimplexDeformation::RequestedStep(
  vtkInformation* request, vtkInformationVector* outputVector)
{
  int port = request->Has(vtkDemandDrivenPipeline::FROM_OUTPUT_PORT())
    ? request->Get(vtkDemandDrivenPipeline::FROM_OUTPUT_PORT())
    : 0;
  if (port < 0 || port >= outputVector->GetNumberOfInformationObjects() ||
    !outputVector->GetInformationObject(port)->Has(
      vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
    port = 0;
  vtkInformation* outInfo = outputVector->GetInformationObject(port);
  int k = 0;
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
    k = static_cast<int>(
      std::lround(outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())));
  k = std::max(0, std::min(k, this->Iterations));
  const int converged = this->State->Converged;
  return converged >= 0 ? std::min(k, converged) : k;
}

//------------------------------------------------------------------------------
// From the nearest state at or below k (the current one or a checkpoint) to step k, or to
// convergence. Each new iteration's statistics and per-label mean moves are kept. Returns false
// when aborted (distributed: every rank stops together, the next iteration's gather being
// collective).
bool vtkMultiMaterialSimplexDeformation::Advance(int k, vtkMultiProcessController* controller)
{
  Cache& c = *this->State;
  auto it = c.Checkpoints.upper_bound(k);
  --it; // step 0 is always there
  if (c.Current > k || it->first > c.Current)
  {
    c.Deformer->SetState(it->second.first, it->second.second, it->first);
    c.Current = it->first;
  }
  std::vector<double> before;
  const int start = c.Current;
  while (c.Current < k)
  {
    before = c.Deformer->Points();
    const mm::IterationStatistics st = c.Deformer->Step();
    ++c.Current;
    ++this->IterationsComputed;
    if (static_cast<int>(c.Stats.size()) < c.Current)
    {
      c.Stats.push_back(st);
      this->RecordLabelMeans(before);
    }
    if (c.Current % this->CheckpointInterval == 0)
      c.Checkpoints[c.Current] = { c.Deformer->Points(), c.Deformer->Previous() };
    if (this->Tolerance > 0 && c.Stats[c.Current - 1].MaxDisplacement < this->Tolerance * c.Voxel &&
      c.Converged < 0)
    {
      c.Converged = c.Current;
      break;
    }
    this->UpdateProgress(double(c.Current - start) / double(std::max(1, k - start)));
    int stop = this->CheckAbort() ? 1 : 0;
    if (controller)
    {
      int any = 0;
      controller->AllReduce(&stop, &any, 1, vtkCommunicator::MAX_OP);
      stop = any;
    }
    if (stop)
    {
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
// The last iteration's mean move of each label's vertices (the convergence table's columns).
void vtkMultiMaterialSimplexDeformation::RecordLabelMeans(const std::vector<double>& before)
{
  Cache& c = *this->State;
  const int64_t nv = c.Mesh.NumberOfVertices();
  std::vector<double> sums(c.Labels.size(), 0.0), counts(c.Labels.size(), 0.0);
  const auto& now = c.Deformer->Points();
  for (int64_t v = 0; v < nv; ++v)
  {
    const double d = std::sqrt((now[3 * v] - before[3 * v]) * (now[3 * v] - before[3 * v]) +
      (now[3 * v + 1] - before[3 * v + 1]) * (now[3 * v + 1] - before[3 * v + 1]) +
      (now[3 * v + 2] - before[3 * v + 2]) * (now[3 * v + 2] - before[3 * v + 2]));
    for (int s = 0; s < 2; ++s)
    {
      const int64_t l = c.Mesh.Pairs[2 * v + s];
      auto it = std::lower_bound(c.Labels.begin(), c.Labels.end(), l);
      if (l != c.Mesh.Background && it != c.Labels.end() && *it == l &&
        !(s == 1 && l == c.Mesh.Pairs[2 * v]))
      {
        sums[it - c.Labels.begin()] += d;
        counts[it - c.Labels.begin()] += 1;
      }
    }
  }
  for (size_t i = 0; i < sums.size(); ++i)
    sums[i] = counts[i] > 0 ? sums[i] / counts[i] : 0.0;
  c.LabelMeans.push_back(sums);
}

//------------------------------------------------------------------------------
// Output 0: the input mesh at the deformer's step, with the Displacement from the start and,
// when the guard ran, GuardedPlacement (Simplex Mesh To Triangles' Automatic placement follows
// it; a field data of the output's own, the input's is shared).
void vtkMultiMaterialSimplexDeformation::WriteMesh(vtkPolyData* input, vtkPolyData* output)
{
  Cache& c = *this->State;
  const int64_t nv = c.Mesh.NumberOfVertices();
  output->ShallowCopy(input);
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(nv);
  const auto& now = c.Deformer->Points();
  vtkNew<vtkDoubleArray> disp;
  disp->SetName("Displacement");
  disp->SetNumberOfComponents(3);
  disp->SetNumberOfTuples(nv);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    pts->SetPoint(v, &now[3 * v]);
    for (int d = 0; d < 3; ++d)
      disp->SetComponent(v, d, now[3 * v + d] - c.Mesh.Points[3 * v + d]);
  }
  output->SetPoints(pts);
  output->GetPointData()->AddArray(disp);
  if (this->Parameters.CollisionGuard && c.Deformer->Guard())
  {
    vtkNew<vtkFieldData> fd;
    fd->ShallowCopy(input->GetFieldData());
    vtkNew<vtkIntArray> placement;
    placement->SetName("GuardedPlacement");
    placement->InsertNextValue(0);
    fd->AddArray(placement);
    output->SetFieldData(fd);
  }
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), double(c.Current));
}

//------------------------------------------------------------------------------
// Distributed: this rank's share of the mesh; the tables (of the whole mesh) once, on rank 0.
void vtkMultiMaterialSimplexDeformation::ShareOutputs(
  vtkMultiProcessController* controller, vtkPolyData* output, vtkTable* table, vtkTable* meshTable)
{
  const double step = double(this->State->Current);
  vtkNew<vtkPolyData> all;
  all->ShallowCopy(output);
  mmvtk::ShareOf(all, controller->GetLocalProcessId(), controller->GetNumberOfProcesses(), output);
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), step);
  if (controller->GetLocalProcessId() != 0)
  {
    for (vtkTable* t : { table, meshTable })
    {
      t->Initialize();
      t->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), step);
    }
  }
}

//------------------------------------------------------------------------------
void vtkMultiMaterialSimplexDeformation::WriteTables(
  vtkPolyData* input, vtkTable* table, vtkTable* meshTable)
{
  // One row per iteration up to the shown step. The column "Time" (the iteration, which is the
  // time step) is what ParaView's line chart takes as x and does not plot; Convergence has one
  // series per structure, named by it, and Mesh Statistics the whole mesh's.
  const Cache& c = *this->State;
  auto column = [&](vtkTable* t, const std::string& name)
  {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name.c_str());
    a->SetNumberOfValues(c.Current);
    t->AddColumn(a);
    return a.GetPointer();
  };
  vtkDoubleArray* time[2] = { column(table, "Time"), column(meshTable, "Time") };
  const std::map<int64_t, std::string> names = mmvtk::LabelNames(input);
  std::vector<vtkDoubleArray*> perLabel;
  std::set<std::string> used;
  for (int64_t l : c.Labels)
  {
    auto it = names.find(l);
    std::string name =
      it != names.end() && !it->second.empty() ? it->second : "Label " + std::to_string(l);
    if (!used.insert(name).second)
    {
      name += " (" + std::to_string(l) + ")";
    }
    perLabel.push_back(column(table, name));
  }
  auto* mean = column(meshTable, "MeanDisplacement");
  auto* max = column(meshTable, "MaxDisplacement");
  auto* fi = column(meshTable, "MeanInternalForce");
  auto* fe = column(meshTable, "MeanExternalForce");
  for (int r = 0; r < c.Current; ++r)
  {
    time[0]->SetValue(r, r + 1);
    time[1]->SetValue(r, r + 1);
    mean->SetValue(r, c.Stats[r].MeanDisplacement);
    max->SetValue(r, c.Stats[r].MaxDisplacement);
    fi->SetValue(r, c.Stats[r].MeanInternal);
    fe->SetValue(r, c.Stats[r].MeanExternal);
    for (size_t i = 0; i < perLabel.size(); ++i)
      perLabel[i]->SetValue(r, c.LabelMeans[r][i]);
  }
  for (vtkTable* t : { table, meshTable })
  {
    t->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), double(c.Current));
  }
}

int vtkMultiMaterialSimplexDeformation::GetConvergedIteration()
{
  return this->State->Valid ? this->State->Converged : -1;
}

void vtkMultiMaterialSimplexDeformation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Iterations: " << this->Iterations << "\n";
  os << indent << "Alpha: " << this->Parameters.Alpha << " Beta: " << this->Parameters.Beta
     << " Gamma: " << this->Parameters.Gamma << "\n";
  os << indent << "EdgePolarity: " << this->Parameters.EdgePolarity << "\n";
  os << indent << "CaptureRange: " << this->Parameters.CaptureRange << "\n";
  os << indent << "Rigidity: " << this->Parameters.Rigidity << "\n";
  os << indent << "ShapeMemory: " << this->Parameters.ShapeMemory << "\n";
  os << indent << "SearchDistance: " << this->Parameters.SearchDistance << " ("
     << this->Parameters.SearchSamples << " samples each way)\n";
  os << indent << "ImageForce: " << this->GetImageForce() << " (RegionDepth "
     << this->Parameters.RegionDepth << ", RegionContrast " << this->Parameters.RegionContrast
     << ", ConfirmBand " << this->Parameters.ConfirmBand << ", RegionUpdate "
     << this->Parameters.RegionUpdate << ", RegionSlide " << this->Parameters.RegionSlide << ")\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "CheckpointInterval: " << this->CheckpointInterval << "\n";
}
