// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTetGenReader
 * @brief Reads TetGen's tetrahedral mesh (name.node and name.ele, e.g. mesh.1.node and
 * mesh.1.ele from `tetgen -pq1.4AY mesh.smesh`) as a vtkUnstructuredGrid of tetrahedra with the
 * region attribute of `-A` (the label, for a .smesh written by vtkTetGenWriter) as the integer
 * cell array "Label".
 *
 * FileName may name either file or the common stem. Node numbering from 0 or 1, as TetGen
 * writes it; comments (#) are skipped. Save the result as .vtu for a finite-element program.
 */
#ifndef vtkTetGenReader_h
#define vtkTetGenReader_h

#include "MultiMaterialMeshingFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

#include <string>

class MULTIMATERIALMESHINGFILTERS_EXPORT vtkTetGenReader : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkTetGenReader* New();
  vtkTypeMacro(vtkTetGenReader, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// name.ele, name.node, or name.
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}
  /// Whether the file is TetGen output this reader can read (ParaView's reader factory).
  static int CanReadFile(const char* name);

protected:
  vtkTetGenReader();
  ~vtkTetGenReader() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// The stem of FileName (without .ele or .node).
  std::string Stem() const;

  char* FileName = nullptr;

private:
  vtkTetGenReader(const vtkTetGenReader&) = delete;
  void operator=(const vtkTetGenReader&) = delete;
};

#endif
