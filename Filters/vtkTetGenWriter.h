// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTetGenWriter
 * @brief Writes a closed multi-material triangle mesh as TetGen's piecewise linear complex
 * (.smesh or .poly, by the file name's extension) with one region point inside every connected
 * piece of every label, so that `tetgen -pq1.4AY mesh.smesh` meshes all labels as one domain
 * and gives each tetrahedron its label as the region attribute.
 *
 * Nodes: the points the triangles use, numbered from 1, coordinates to 17 digits. Facets: one
 * triangle each, its boundary marker the index (from 1) of its label pair, listed in the file's
 * comments. Holes: none. Regions: one point per piece of each label's surface (and per
 * enclosed pocket of the background), attribute the label value (mmRegionPoints.h). Crossing
 * triangles, which TetGen refuses, are counted beforehand with the exact checker and reported
 * as a warning. Read TetGen's result back with vtkTetGenReader.
 */
#ifndef vtkTetGenWriter_h
#define vtkTetGenWriter_h

#include "MultiMaterialMeshingFiltersModule.h"
#include "vtkWriter.h"

#include <cstdint>
#include <vector>

class vtkPolyData;

class MULTIMATERIALMESHINGFILTERS_EXPORT vtkTetGenWriter : public vtkWriter
{
public:
  static vtkTetGenWriter* New();
  vtkTypeMacro(vtkTetGenWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to write: name.smesh or name.poly.
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}
  ///@{
  /// The background label (default 0): it is not a region, except in enclosed pockets.
  vtkSetMacro(BackgroundLabel, double);
  vtkGetMacro(BackgroundLabel, double);
  ///@}
  ///@{
  /// Check the mesh for crossing triangles first and warn (default on).
  vtkSetMacro(CheckIntersections, bool);
  vtkGetMacro(CheckIntersections, bool);
  vtkBooleanMacro(CheckIntersections, bool);
  ///@}
  /// The number of region points the last write listed.
  vtkGetMacro(NumberOfRegions, vtkIdType);

protected:
  vtkTetGenWriter();
  ~vtkTetGenWriter() override;
  void WriteData() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

  char* FileName = nullptr;
  double BackgroundLabel = 0;
  bool CheckIntersections = true;
  vtkIdType NumberOfRegions = 0;

private:
  vtkTetGenWriter(const vtkTetGenWriter&) = delete;
  void operator=(const vtkTetGenWriter&) = delete;
  bool ReadInput(vtkPolyData* input, std::vector<int64_t>& tris, std::vector<int64_t>& pairs);
  bool WarnCrossings(const std::vector<double>& P, const std::vector<int64_t>& tris);
};

#endif
