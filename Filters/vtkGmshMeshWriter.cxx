// SPDX-License-Identifier: BSD-3-Clause
// vtkGmshMeshWriter: checks the tetrahedra and their labels, then writes the MSH 2.2 sections
// (MeshFormat, PhysicalNames, Nodes, Elements) in that order.
#include "vtkGmshMeshWriter.h"

#include "mmvtkMeshInput.h"

#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkErrorCode.h>
#include <vtkInformation.h>
#include <vtkObjectFactory.h>
#include <vtkUnstructuredGrid.h>
#include <vtksys/SystemTools.hxx>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>

vtkStandardNewMacro(vtkGmshMeshWriter);

vtkGmshMeshWriter::vtkGmshMeshWriter() = default;

vtkGmshMeshWriter::~vtkGmshMeshWriter()
{
  this->SetFileName(nullptr);
}

int vtkGmshMeshWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  return 1;
}

namespace
{
/// Why the grid cannot be written (empty if it can): tetrahedra only, each with a positive
/// integer Label.
std::string CheckGrid(vtkUnstructuredGrid* grid)
{
  if (!grid || grid->GetNumberOfCells() == 0)
    return "The input has no tetrahedra; give it the output of Multi-Material Tetrahedral Mesh.";
  vtkDataArray* labels = grid->GetCellData()->GetArray("Label");
  if (!labels || labels->GetNumberOfComponents() != 1)
    return "The input has no 1-component cell array 'Label' (the physical groups); give it the "
           "output of Multi-Material Tetrahedral Mesh or the TetGen Mesh Reader.";
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    if (grid->GetCellType(c) != VTK_TETRA)
      return "Cell " + std::to_string(c) +
        " is not a tetrahedron; the Gmsh writer writes "
        "tetrahedral meshes only.";
    const double l = labels->GetTuple1(c);
    if (!(l >= 1 && l <= 2147483647 && l == std::floor(l)))
      return "Cell " + std::to_string(c) + " has Label " + std::to_string(l) +
        "; Gmsh's physical tags are positive integers (relabel the background, or leave its "
        "pockets empty).";
  }
  return std::string();
}

struct FileCloser
{
  void operator()(FILE* f) const
  {
    if (f)
      std::fclose(f);
  }
};

void WriteSections(
  FILE* out, vtkUnstructuredGrid* grid, const std::map<int64_t, std::string>& names)
{
  vtkDataArray* labels = grid->GetCellData()->GetArray("Label");
  std::map<int64_t, std::string> groups;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
    groups.emplace(static_cast<int64_t>(labels->GetTuple1(c)), std::string());
  std::fprintf(out, "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n%zu\n", groups.size());
  for (const auto& g : groups)
  {
    const auto it = names.find(g.first);
    std::string name = it != names.end() ? it->second : "Label " + std::to_string(g.first);
    for (char& ch : name)
      if (ch == '"' || ch == '\n' || ch == '\r')
        ch = ' ';
    std::fprintf(out, "3 %lld \"%s\"\n", (long long)g.first, name.c_str());
  }
  std::fprintf(out, "$EndPhysicalNames\n$Nodes\n%lld\n", (long long)grid->GetNumberOfPoints());
  for (vtkIdType p = 0; p < grid->GetNumberOfPoints(); ++p)
  {
    double x[3];
    grid->GetPoint(p, x);
    std::fprintf(out, "%lld %.17g %.17g %.17g\n", (long long)p + 1, x[0], x[1], x[2]);
  }
  std::fprintf(out, "$EndNodes\n$Elements\n%lld\n", (long long)grid->GetNumberOfCells());
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    const vtkIdType* q;
    vtkIdType n;
    grid->GetCellPoints(c, n, q);
    const long long l = static_cast<long long>(labels->GetTuple1(c));
    std::fprintf(out, "%lld 4 2 %lld %lld %lld %lld %lld %lld\n", (long long)c + 1, l, l,
      (long long)q[0] + 1, (long long)q[1] + 1, (long long)q[2] + 1, (long long)q[3] + 1);
  }
  std::fprintf(out, "$EndElements\n");
}
}

void vtkGmshMeshWriter::WriteData()
{
  vtkUnstructuredGrid* grid = vtkUnstructuredGrid::SafeDownCast(this->GetInput());
  const std::string name = this->FileName ? this->FileName : "";
  if (vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(name)) != ".msh")
  {
    vtkErrorMacro(<< "The file name '" << name << "' must end in .msh (a Gmsh mesh).");
    return;
  }
  const std::string problem = CheckGrid(grid);
  if (!problem.empty())
  {
    vtkErrorMacro(<< problem);
    return;
  }
  std::unique_ptr<FILE, FileCloser> f(std::fopen(name.c_str(), "w"));
  if (!f)
  {
    vtkErrorMacro(<< "Cannot open '" << name << "' for writing.");
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return;
  }
  WriteSections(f.get(), grid, mmvtk::LabelNames(grid));
  if (std::ferror(f.get()))
  {
    vtkErrorMacro(<< "Writing '" << name << "' failed (disk full?).");
    this->SetErrorCode(vtkErrorCode::OutOfDiskSpaceError);
  }
}

void vtkGmshMeshWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
