// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkImageEdgeMap
 * @brief edge-preserving smoothing then gradient magnitude and gradient vector, in world units
 *
 * The image force of simplex deformation follows the strongest edge. This filter prepares it:
 * vtkImageAnisotropicDiffusion3D (DiffusionFactor, DiffusionThreshold, DiffusionIterations;
 * 26-neighbourhood; ParaView 5.11 has no proxy for it) smooths within regions and not across
 * edges whose intensity step exceeds the threshold, then central differences
 * (vtkImageGradient, one-sided at the image border) give the gradient, turned into world
 * coordinates with the image's spacing and direction matrix.
 *
 * Input: vtkImageData with one scalar component (the array to process; any numeric type; NaN
 * is refused). Output: the same grid with point arrays "EdgeMagnitude" (|gradient|, intensity
 * per world unit; the active scalars), "EdgeGradient" (3 components, world coordinates) and,
 * with KeepDiffused, "Diffused" (the smoothed image).
 */
#ifndef vtkImageEdgeMap_h
#define vtkImageEdgeMap_h

#include "MultiMaterialMeshingFiltersModule.h"
#include "vtkImageAlgorithm.h"

#include <vtkSmartPointer.h>

class MULTIMATERIALMESHINGFILTERS_EXPORT vtkImageEdgeMap : public vtkImageAlgorithm
{
public:
  static vtkImageEdgeMap* New();
  vtkTypeMacro(vtkImageEdgeMap, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Diffusion factor (default 0.2): the fraction of each neighbour difference applied per step.
  vtkSetMacro(DiffusionFactor, double);
  vtkGetMacro(DiffusionFactor, double);
  ///@}
  ///@{
  /// Intensity step above which no diffusion happens across a neighbour pair (default 50).
  vtkSetMacro(DiffusionThreshold, double);
  vtkGetMacro(DiffusionThreshold, double);
  ///@}
  ///@{
  /// Diffusion iterations (default 4; 0 = gradient of the raw image).
  vtkSetMacro(DiffusionIterations, int);
  vtkGetMacro(DiffusionIterations, int);
  ///@}
  ///@{
  /// Also output the diffused image as "Diffused" (default off).
  vtkSetMacro(KeepDiffused, bool);
  vtkGetMacro(KeepDiffused, bool);
  vtkBooleanMacro(KeepDiffused, bool);
  ///@}

protected:
  vtkImageEdgeMap();
  ~vtkImageEdgeMap() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double DiffusionFactor = 0.2;
  double DiffusionThreshold = 50.0;
  int DiffusionIterations = 4;
  bool KeepDiffused = false;

private:
  vtkImageEdgeMap(const vtkImageEdgeMap&) = delete;
  void operator=(const vtkImageEdgeMap&) = delete;
  vtkDataArray* CheckInput(vtkInformationVector** inputVector, vtkImageData* input);
  vtkSmartPointer<vtkImageData> Diffuse(vtkImageData* input, vtkDataArray* scalars);
};

#endif
