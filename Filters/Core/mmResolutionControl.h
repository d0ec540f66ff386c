// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file mmResolutionControl.h
 * @brief Resolution control of a multi-material 2-simplex mesh: TO1 merges, TO2 splits and edge
 * exchanges (mmSimplexTopology.h) toward a target cell area or count, with the cells'
 * statistics before and after.
 */
#ifndef mmResolutionControl_h
#define mmResolutionControl_h

#include "mmSimplexTopology.h"

#include <cstdint>
#include <functional>
#include <map>
#include <string>

namespace mm
{
/// Statistics of a simplex mesh's cells (each shared face counted once).
struct CellStatistics
{
  int64_t Faces = 0, Vertices = 0;
  double TotalArea = 0, MeanArea = 0, AreaCV = 0; // coefficient of variation std/mean
  double HexagonFraction = 0, MeanSides = 0;
  int64_t MinSides = 0, MaxSides = 0;
};
CellStatistics ComputeCellStatistics(const SimplexEditor& editor);

struct ResolutionResult
{
  CellStatistics Before, After;
  double TargetArea = 0;
  int64_t Merges = 0, Splits = 0, Exchanges = 0, Refused = 0;
  int Passes = 0;
  /// Why operators were refused: the operator's message with its numbers left out, and how
  /// often (for the filter's explanation when the target is not reached).
  std::map<std::string, int64_t> Refusals;
};

/**
 * Automatic TO1/TO2 toward a target cell area (targetArea > 0) or cell count (targetCount > 0;
 * the area is then the total area over the count): faces larger than 1.5x the target are
 * split (TO2, the most even cut), pairs of adjacent faces whose areas sum to less than 1.2x the
 * target merged (TO1, smallest first, preferring merged faces near 6 sides), then exchanges
 * that bring the four faces around an edge closer to 6 sides; until a pass changes nothing or
 * maxPasses. With a target count, the count is then trimmed to within 1 % of it (merging the
 * smallest pairs or splitting the largest cells; ResolutionResult::After says how close it
 * came when the operators refuse). Topology and every sub-mesh stay valid (the operators refuse
 * anything else), and so does the triangle dual with Centroid placement: every operation is
 * checked against it before it commits (SetGuardCrossings), so convert the result with Centroid
 * placement (the filter marks it GuardedPlacement = 0). progress(fraction) returning false
 * aborts between operations.
 */
std::string ControlResolution(SimplexEditor& editor, double targetArea, int64_t targetCount,
  int maxPasses, ResolutionResult& result, const std::function<bool(double)>& progress = nullptr);

}

#endif
