// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkGmshMeshWriter
 * @brief Writes labelled tetrahedra as a Gmsh mesh file (.msh, format 2.2 ASCII) whose physical
 * groups are the labels, for finite-element programs that read Gmsh meshes (FEniCS/DOLFINx
 * through meshio or gmshio, Elmer's ElmerGrid, GetDP, Gmsh itself).
 *
 * Input: a vtkUnstructuredGrid of tetrahedra with the cell array "Label" (the output of
 * vtkMultiMaterialTetrahedralMesh or vtkTetGenReader). Each tetrahedron is an element of type 4
 * whose physical tag is its label and whose elementary tag is the label too; each label is a
 * physical volume ($PhysicalNames) named from the field arrays LabelValues / LabelNames when
 * present, else "Label <value>". Nodes are numbered from 1 in point order, coordinates to 17
 * digits. Labels must be positive integers (Gmsh's physical tags); cells other than tetrahedra
 * are an error.
 */
#ifndef vtkGmshMeshWriter_h
#define vtkGmshMeshWriter_h

#include "MultiMaterialMeshingFiltersModule.h"
#include "vtkWriter.h"

class MULTIMATERIALMESHINGFILTERS_EXPORT vtkGmshMeshWriter : public vtkWriter
{
public:
  static vtkGmshMeshWriter* New();
  vtkTypeMacro(vtkGmshMeshWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to write: name.msh.
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}

protected:
  vtkGmshMeshWriter();
  ~vtkGmshMeshWriter() override;
  void WriteData() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

  char* FileName = nullptr;

private:
  vtkGmshMeshWriter(const vtkGmshMeshWriter&) = delete;
  void operator=(const vtkGmshMeshWriter&) = delete;
};

#endif
