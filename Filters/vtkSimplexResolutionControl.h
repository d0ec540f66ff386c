// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkSimplexResolutionControl
 * @brief automatic TO1/TO2 toward a target cell size or count, with uniform, mostly
 * hexagonal cells
 *
 * Input: a (multi-material) simplex mesh. Each pass splits cells larger than 1.5x the target
 * area (TO2, the most even cut), merges adjacent cells whose areas sum to less than 1.2x the
 * target (TO1, smallest first, preferring merged cells near 6 sides), and exchanges edges
 * where that brings the four cells around them closer to 6 sides; it stops when a pass changes
 * nothing or after MaximumPasses. The operators keep the topology (every sub-mesh's Euler
 * characteristic) and every sub-mesh a valid 2-simplex mesh, shared cells shared.
 *
 * TargetMode: CELL_COUNT (default: TargetCellCount cells, each shared interface cell counted
 * once; 0, the default, keeps the input's count, i.e. makes the cells uniform at the current
 * resolution) or CELL_AREA (TargetCellArea in world units squared; 0 means the input's mean
 * cell area). Either way the count is then trimmed to within 1 % of the target (the count the
 * area implies); when the operators refuse too much to come within 2 %, a warning gives the
 * count reached and the most frequent reasons. TargetCellArea set in Cell Count mode is
 * ignored, with a warning.
 *
 * Output 0: the mesh. Output 1: a table with rows "Before" and "After" and columns Cells,
 * Vertices, TotalArea, MeanCellArea, CellAreaCV (std/mean), HexagonFraction, MeanSides,
 * MinSides, MaxSides, and the operation counts TO1, TO2, Exchanges, Refused, Passes and the
 * TargetCellArea used.
 */
#ifndef vtkSimplexResolutionControl_h
#define vtkSimplexResolutionControl_h

#include "MultiMaterialMeshingFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

class MULTIMATERIALMESHINGFILTERS_EXPORT vtkSimplexResolutionControl : public vtkPolyDataAlgorithm
{
public:
  static vtkSimplexResolutionControl* New();
  vtkTypeMacro(vtkSimplexResolutionControl, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum TargetModes
  {
    CELL_COUNT = 0,
    CELL_AREA = 1
  };
  /// The most cells a target may ask for, as a multiple of the input's (bounded time and
  /// memory: TargetCellCount, and the count TargetCellArea implies, must stay within it).
  static constexpr int MaximumRefinement = 64;

  vtkSetMacro(TargetMode, int);
  vtkGetMacro(TargetMode, int);
  vtkSetMacro(TargetCellCount, vtkIdType);
  vtkGetMacro(TargetCellCount, vtkIdType);
  vtkSetMacro(TargetCellArea, double);
  vtkGetMacro(TargetCellArea, double);
  vtkSetMacro(MaximumPasses, int);
  vtkGetMacro(MaximumPasses, int);
  vtkSetMacro(BackgroundLabel, double);
  vtkGetMacro(BackgroundLabel, double);

protected:
  vtkSimplexResolutionControl();
  ~vtkSimplexResolutionControl() override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int TargetMode = CELL_COUNT;
  vtkIdType TargetCellCount = 0;
  double TargetCellArea = 0;
  int MaximumPasses = 10;
  double BackgroundLabel = 0;

private:
  vtkSimplexResolutionControl(const vtkSimplexResolutionControl&) = delete;
  void operator=(const vtkSimplexResolutionControl&) = delete;
};

#endif
