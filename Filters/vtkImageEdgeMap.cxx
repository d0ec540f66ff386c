// SPDX-License-Identifier: BSD-3-Clause
// vtkImageEdgeMap: the chosen array as double scalars, vtkImageAnisotropicDiffusion3D,
// vtkImageGradient, then the gradient rotated into world coordinates and its magnitude.
#include "vtkImageEdgeMap.h"

#include "mmvtkInputChecks.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkImageAnisotropicDiffusion3D.h>
#include <vtkImageData.h>
#include <vtkImageGradient.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkSMPTools.h>

#include <atomic>
#include <cmath>

vtkStandardNewMacro(vtkImageEdgeMap);

vtkImageEdgeMap::vtkImageEdgeMap()
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkImageEdgeMap::~vtkImageEdgeMap() = default;

namespace
{
// A double copy of the values ("Diffused" until the diffusion replaces it); `firstNaN` the
// smallest index of a NaN (whatever the threads' order), or -1.
vtkSmartPointer<vtkDoubleArray> DoubleCopy(vtkDataArray* values, vtkIdType n, vtkIdType& firstNaN)
{
  auto scalars = vtkSmartPointer<vtkDoubleArray>::New();
  scalars->SetName("Diffused");
  scalars->SetNumberOfValues(n);
  std::atomic<vtkIdType> nan(-1);
  vtkSMPTools::For(0, n, 65536,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType i = b; i < e; ++i)
      {
        const double v = values->GetComponent(i, 0);
        if (std::isnan(v))
        {
          vtkIdType seen = nan.load();
          while ((seen < 0 || i < seen) && !nan.compare_exchange_weak(seen, i))
          {
          }
        }
        scalars->SetValue(i, v);
      }
    });
  firstNaN = nan.load();
  return scalars;
}

// The index-axis gradient g (per world unit along each axis) in world coordinates, g_w = D g,
// and its magnitude.
void WorldGradient(
  vtkImageData* input, vtkDataArray* g, vtkDoubleArray* world, vtkDoubleArray* magnitude)
{
  const vtkIdType n = input->GetNumberOfPoints();
  double d[9];
  vtkMatrix3x3* dir = input->GetDirectionMatrix();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      d[3 * r + c] = dir->GetElement(r, c);
  world->SetName("EdgeGradient");
  world->SetNumberOfComponents(3);
  world->SetNumberOfTuples(n);
  magnitude->SetName("EdgeMagnitude");
  magnitude->SetNumberOfValues(n);
  vtkSMPTools::For(0, n, 65536,
    [&](vtkIdType b, vtkIdType e)
    {
      double l[3], w[3];
      for (vtkIdType i = b; i < e; ++i)
      {
        g->GetTuple(i, l);
        for (int r = 0; r < 3; ++r)
          w[r] = d[3 * r] * l[0] + d[3 * r + 1] * l[1] + d[3 * r + 2] * l[2];
        world->SetTypedTuple(i, w);
        magnitude->SetValue(i, std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]));
      }
    });
}
}

// The steps: CheckInput (properties, the array, the geometry); DoubleCopy (NaN refused);
// Diffuse; vtkImageGradient; WorldGradient; the output (the input's arrays, EdgeGradient,
// EdgeMagnitude as scalars, and Diffused when kept).
int vtkImageEdgeMap::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  output->Initialize();
  vtkDataArray* values = this->CheckInput(inputVector, input);
  if (!values)
  {
    return 0;
  }
  vtkIdType firstNaN = -1;
  vtkSmartPointer<vtkDoubleArray> scalars =
    DoubleCopy(values, input->GetNumberOfPoints(), firstNaN);
  if (firstNaN >= 0)
  {
    vtkErrorMacro(<< "The image holds NaN (first at point " << firstNaN
                  << "). Replace NaN values (e.g. with the Calculator or Threshold) first.");
    return 0;
  }
  this->UpdateProgress(0.1);
  vtkSmartPointer<vtkImageData> smoothed = this->Diffuse(input, scalars);
  if (this->CheckAbort())
  {
    return 1;
  }
  this->UpdateProgress(0.6);
  vtkNew<vtkImageGradient> gradient;
  gradient->SetInputData(smoothed);
  gradient->SetDimensionality(3);
  gradient->HandleBoundariesOn();
  gradient->Update();
  if (this->CheckAbort())
  {
    return 1;
  }
  this->UpdateProgress(0.9);
  vtkNew<vtkDoubleArray> world, magnitude;
  WorldGradient(input, gradient->GetOutput()->GetPointData()->GetScalars(), world, magnitude);
  output->CopyStructure(input);
  output->GetPointData()->PassData(input->GetPointData());
  output->GetPointData()->AddArray(world);
  output->GetPointData()->SetScalars(magnitude);
  if (this->KeepDiffused)
  {
    vtkDataArray* diffused = smoothed->GetPointData()->GetScalars();
    diffused->SetName("Diffused");
    output->GetPointData()->AddArray(diffused);
  }
  this->UpdateProgress(1.0);
  return 1;
}

// The properties in range, and the array to process: a 1-component point array of a non-empty
// image with a valid geometry (the point scalars when none is chosen, or a name the input lacks:
// a proxy made before its input was computed). Null after an error.
vtkDataArray* vtkImageEdgeMap::CheckInput(vtkInformationVector** inputVector, vtkImageData* input)
{
  mmvtk::PropertyCheck check;
  check.Range("DiffusionFactor", this->DiffusionFactor, 0, 1)
    .AtLeast("DiffusionThreshold", this->DiffusionThreshold, 0)
    .Range("DiffusionIterations", this->DiffusionIterations, 0, 100);
  if (check.Failed())
  {
    vtkErrorMacro(<< check.GetMessage());
    return nullptr;
  }
  vtkDataArray* values = this->GetInputArrayToProcess(0, inputVector);
  vtkInformation* arrayInfo = this->GetInputArrayInformation(0);
  const char* requested = arrayInfo && arrayInfo->Has(vtkDataObject::FIELD_NAME())
    ? arrayInfo->Get(vtkDataObject::FIELD_NAME())
    : nullptr;
  if (!values && input && input->GetPointData()->GetScalars())
  {
    values = input->GetPointData()->GetScalars();
    if (requested && *requested)
    {
      vtkWarningMacro(<< "The input image has no point array named '" << requested
                      << "'; using its point scalars '"
                      << (values->GetName() ? values->GetName() : "") << "' instead.");
    }
  }
  if (!input || !values || input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro(<< "The input image has no point array to process. Give it an image with "
                     "point scalars (for example a T1w or CT volume).");
    return nullptr;
  }
  if (values->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro(<< "The array '" << (values->GetName() ? values->GetName() : "") << "' has "
                  << values->GetNumberOfComponents()
                  << " components; the edge map needs a scalar (1-component) image.");
    return nullptr;
  }
  if (values->GetNumberOfTuples() != input->GetNumberOfPoints())
  {
    vtkErrorMacro(<< "The array to process must be point data (one value per voxel).");
    return nullptr;
  }
  const std::string geometryError = mmvtk::CheckImageGeometry(input);
  if (!geometryError.empty())
  {
    vtkErrorMacro(<< geometryError);
    return nullptr;
  }
  return values;
}

// Edge-preserving anisotropic diffusion (faces, edges and corners; the threshold on the value
// difference), or the copy itself with 0 iterations.
vtkSmartPointer<vtkImageData> vtkImageEdgeMap::Diffuse(vtkImageData* input, vtkDataArray* scalars)
{
  vtkNew<vtkImageData> work;
  work->CopyStructure(input);
  work->GetPointData()->SetScalars(scalars);
  if (this->DiffusionIterations <= 0)
  {
    return vtkSmartPointer<vtkImageData>(work.GetPointer());
  }
  vtkNew<vtkImageAnisotropicDiffusion3D> diffusion;
  diffusion->SetInputData(work);
  diffusion->SetDiffusionFactor(this->DiffusionFactor);
  diffusion->SetDiffusionThreshold(this->DiffusionThreshold);
  diffusion->SetNumberOfIterations(this->DiffusionIterations);
  diffusion->FacesOn();
  diffusion->EdgesOn();
  diffusion->CornersOn();
  diffusion->GradientMagnitudeThresholdOff();
  diffusion->Update();
  return vtkSmartPointer<vtkImageData>(diffusion->GetOutput());
}

void vtkImageEdgeMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DiffusionFactor: " << this->DiffusionFactor << "\n";
  os << indent << "DiffusionThreshold: " << this->DiffusionThreshold << "\n";
  os << indent << "DiffusionIterations: " << this->DiffusionIterations << "\n";
  os << indent << "KeepDiffused: " << this->KeepDiffused << "\n";
}
