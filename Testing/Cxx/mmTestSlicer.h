// SPDX-License-Identifier: BSD-3-Clause
// 3D Slicer's surface smoothing, the baseline the smoothing tests and benchmark compare with.
#ifndef mmTestSlicer_h
#define mmTestSlicer_h

#include <vtkWindowedSincPolyDataFilter.h>

namespace mmtest
{
/// Slicer's settings for a segmentation's closed surface: 20 iterations, pass band 0.01
/// (smoothing factor 0.5), non-manifold smoothing and normalised coordinates, no feature or
/// boundary smoothing.
inline void SlicerSmoothing(vtkWindowedSincPolyDataFilter* ws)
{
  ws->SetNumberOfIterations(20);
  ws->SetPassBand(0.01);
  ws->NonManifoldSmoothingOn();
  ws->NormalizeCoordinatesOn();
  ws->FeatureEdgeSmoothingOff();
  ws->BoundarySmoothingOff();
}
}

#endif
