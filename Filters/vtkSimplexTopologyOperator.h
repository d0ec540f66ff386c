// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkSimplexTopologyOperator
 * @brief apply one of Delingette's topology operators TO1-TO4 to a (multi-material) simplex mesh
 *
 * Input 0: a simplex mesh (vtkTrianglesToSimplexMesh's output, or this filter's). Input 1
 * (optional): a vtkSelection of cells of input 0 (e.g. cells picked in ParaView's render
 * view); when it selects cells they are the targets, else CellIds.
 *
 * Operator and targets (cell = simplex face):
 * - TO1 (merge two cells): two adjacent cells; their common edge is removed (V-2, E-3, F-1).
 * - TO2 (split a cell): one cell; EdgeIndices are the two of its edges to cut (edge i joins the
 *   cell's points i and i+1), default (-1, -1): the cut that halves it most evenly
 *   (V+2, E+3, F+1).
 * - TO3 (handle/bridge): two cells with the same number k of vertices; both are removed and
 *   their surroundings joined by a tube (V-2k, E-3k, F-(k+2); genus +1 or two components
 *   joined).
 * - TO4 (cut a tube): the ring of k cells around a tube (consecutive cells share one edge; the
 *   filter orders a selection cyclically); the tube is cut and both sides capped
 *   (V+2k, E+3k, F+(k+2); genus -1 or a component split).
 * On a multi-material mesh the operation is applied in every sub-mesh that holds the target,
 * so shared faces and edges stay shared. An illegal target (not adjacent, a face would fall
 * below 3 sides, a junction between materials the operation would break, unequal sizes for TO3,
 * not a valid ring for TO4) or an invalid input mesh is reported with vtkErrorMacro naming the
 * reason, and the output is then the input unchanged.
 *
 * Output: the edited simplex mesh (point data BoundaryLabels; cell data FaceLabels and
 * SourcePointIds; other attribute arrays are not carried). Field data "TopologyOperation"
 * records what was done.
 */
#ifndef vtkSimplexTopologyOperator_h
#define vtkSimplexTopologyOperator_h

#include "MultiMaterialMeshingFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <vector>

class vtkSelection;

class MULTIMATERIALMESHINGFILTERS_EXPORT vtkSimplexTopologyOperator : public vtkPolyDataAlgorithm
{
public:
  static vtkSimplexTopologyOperator* New();
  vtkTypeMacro(vtkSimplexTopologyOperator, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Operators
  {
    TO1 = 0,
    TO2 = 1,
    TO3 = 2,
    TO4 = 3
  };
  ///@{
  /// The operator (default TO1).
  vtkSetMacro(Operator, int);
  vtkGetMacro(Operator, int);
  ///@}

  ///@{
  /// The target cells (used when no selection is connected or it selects no cell).
  void AddCellId(vtkIdType id);
  void RemoveAllCellIds();
  void SetCellIds(const std::vector<vtkIdType>& ids);
  const std::vector<vtkIdType>& GetCellIds() const { return this->CellIds; }
  ///@}

  ///@{
  /// TO2's cut edges (default -1 -1: the most even cut).
  vtkSetVector2Macro(EdgeIndices, int);
  vtkGetVector2Macro(EdgeIndices, int);
  ///@}

  ///@{
  /// The background label (default 0).
  vtkSetMacro(BackgroundLabel, double);
  vtkGetMacro(BackgroundLabel, double);
  ///@}

  /// Connect the optional selection (input port 1).
  void SetSelectionConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

protected:
  vtkSimplexTopologyOperator();
  ~vtkSimplexTopologyOperator() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  /// The operator on a whole (serial or gathered) mesh.
  /// picked: the target cells already found (a distributed selection), else null.
  int Operate(vtkPolyData* input, vtkSelection* selection, vtkPolyData* output,
    const std::vector<vtkIdType>* picked);
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Operator = TO1;
  std::vector<vtkIdType> CellIds;
  int EdgeIndices[2] = { -1, -1 };
  double BackgroundLabel = 0;

private:
  vtkSimplexTopologyOperator(const vtkSimplexTopologyOperator&) = delete;
  void operator=(const vtkSimplexTopologyOperator&) = delete;
};

#endif
