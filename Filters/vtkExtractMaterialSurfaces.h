// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkExtractMaterialSurfaces
 * @brief one closed, outward-oriented surface per label, as a multiblock
 *
 * Input: a vtkPolyData of triangles with the 2-component cell array "BoundaryLabels"
 * (normal from region [0] into region [1]). Output: a vtkMultiBlockDataSet with one
 * vtkPolyData block per chosen label, named after the label (its name when the input has
 * the field arrays "LabelValues"/"LabelNames", else "Label <value>"). Block L holds every
 * triangle whose pair contains L, flipped where L is component 1 so all normals point out of
 * L, and its "BoundaryLabels" are reordered to (L, neighbour). Points are compacted; point
 * arrays are carried over. Every block gets the field array "Label".
 *
 * Under MPI, the label list is gathered from every rank so all ranks build the same block
 * structure.
 *
 * @sa vtkMultiMaterialDualContouring vtkMaterialMeshCheck
 */
#ifndef vtkExtractMaterialSurfaces_h
#define vtkExtractMaterialSurfaces_h

#include "MultiMaterialMeshingFiltersModule.h"
#include "mmvtkLabelList.h"
#include "vtkMultiBlockDataSetAlgorithm.h"

#include <string>

#include <vector>

class MULTIMATERIALMESHINGFILTERS_EXPORT vtkExtractMaterialSurfaces
  : public vtkMultiBlockDataSetAlgorithm
{
public:
  static vtkExtractMaterialSurfaces* New();
  vtkTypeMacro(vtkExtractMaterialSurfaces, vtkMultiBlockDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Labels to extract; empty (default) = every label other than the background.
  mmvtkLabelListMethods();
  ///@}

  ///@{
  /// The background label (default 0): it gets no block.
  vtkSetMacro(BackgroundLabel, double);
  vtkGetMacro(BackgroundLabel, double);
  ///@}

  /**
   * The labels of the current input for the label picker, one line each:
   * "value<TAB>count<TAB>name<TAB>r g b" after a first line "#Triangles" (a triangle mesh: the
   * triangles of each label's surface) or "#Vertices" (a simplex mesh). Names and colours from
   * the input's label arrays, else "Label <value>" and a default colour. Computed from the input
   * already present; empty before it has been computed. Distributed (several server ranks):
   * the whole mesh's, as found by the last execution on this input (before that, this
   * process's piece).
   */
  const char* GetLabelInventory();

protected:
  vtkExtractMaterialSurfaces();
  ~vtkExtractMaterialSurfaces() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  mmvtk::LabelList Labels;
  std::string Inventory;
  /// Distributed: the whole mesh's inventory from the last execution, valid while the input
  /// and the filter are unchanged since then.
  std::string WholeInventory;
  vtkMTimeType WholeInventoryTime = 0, WholeInventoryFilterTime = 0;
  double BackgroundLabel = 0;

private:
  vtkExtractMaterialSurfaces(const vtkExtractMaterialSurfaces&) = delete;
  void operator=(const vtkExtractMaterialSurfaces&) = delete;
};

#endif
