// SPDX-License-Identifier: BSD-3-Clause
// Private helpers shared by the filters that read a labelled triangle mesh.
#ifndef vtkMaterialMeshInput_h
#define vtkMaterialMeshInput_h

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <cstdint>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace mmvtk
{
/**
 * Read the triangles of `mesh` and their "BoundaryLabels" into flat arrays. Returns an empty
 * string on success, else a message naming the problem and the fix.
 */
inline std::string ReadLabeledTriangles(
  vtkPolyData* mesh, std::vector<int64_t>& tris, std::vector<int64_t>& pairs)
{
  tris.clear();
  pairs.clear();
  vtkDataArray* labels = mesh->GetCellData()->GetArray("BoundaryLabels");
  if (!labels)
  {
    return "The input has no cell array 'BoundaryLabels'. Produce it with Multi-Material Dual "
           "Contouring, or add a 2-component cell array of label pairs.";
  }
  if (labels->GetNumberOfComponents() != 2)
  {
    std::ostringstream os;
    os << "The cell array 'BoundaryLabels' has " << labels->GetNumberOfComponents()
       << " component(s); it must hold 2 (the labels on either side of each triangle).";
    return os.str();
  }
  if (mesh->GetNumberOfVerts() || mesh->GetNumberOfLines() || mesh->GetNumberOfStrips())
  {
    return "The input has vertex, line or strip cells; only triangles are accepted. Apply "
           "Triangulate and Extract Surface first.";
  }
  vtkCellArray* polys = mesh->GetPolys();
  const vtkIdType n = polys->GetNumberOfCells();
  tris.reserve(3 * n);
  pairs.resize(2 * n);
  vtkIdType npts;
  const vtkIdType* pts;
  vtkIdType cell = 0;
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts); ++cell)
  {
    if (npts != 3)
    {
      std::ostringstream os;
      os << "Cell " << cell << " has " << npts << " points; only triangles are accepted. Apply "
         << "Triangulate first.";
      return os.str();
    }
    tris.insert(tris.end(), pts, pts + 3);
    pairs[2 * cell] = static_cast<int64_t>(labels->GetComponent(cell, 0));
    pairs[2 * cell + 1] = static_cast<int64_t>(labels->GetComponent(cell, 1));
  }
  return std::string();
}

/**
 * ReadLabeledTriangles, or, when `mesh` has no "BoundaryLabels", the mesh as one material:
 * label bg + 1 inside (the winding's normal side is outside), bg outside.
 */
inline std::string ReadLabeledTrianglesOrOne(
  vtkPolyData* mesh, int64_t bg, std::vector<int64_t>& tris, std::vector<int64_t>& pairs)
{
  if (mesh->GetCellData()->GetArray("BoundaryLabels"))
  {
    return ReadLabeledTriangles(mesh, tris, pairs);
  }
  vtkNew<vtkIntArray> one;
  one->SetName("BoundaryLabels");
  one->SetNumberOfComponents(2);
  one->SetNumberOfTuples(mesh->GetNumberOfCells());
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    one->SetTypedComponent(c, 0, static_cast<int>(bg + 1));
    one->SetTypedComponent(c, 1, static_cast<int>(bg));
  }
  vtkNew<vtkPolyData> copy;
  copy->ShallowCopy(mesh);
  copy->GetCellData()->AddArray(one);
  return ReadLabeledTriangles(copy, tris, pairs);
}

/// Label names from the field arrays "LabelValues" (numeric) and "LabelNames" (strings).
inline std::map<int64_t, std::string> LabelNames(vtkDataObject* obj)
{
  std::map<int64_t, std::string> names;
  vtkFieldData* fd = obj ? obj->GetFieldData() : nullptr;
  if (!fd)
  {
    return names;
  }
  vtkDataArray* values = fd->GetArray("LabelValues");
  auto* strings = vtkStringArray::SafeDownCast(fd->GetAbstractArray("LabelNames"));
  if (values && strings && values->GetNumberOfTuples() == strings->GetNumberOfValues())
  {
    for (vtkIdType i = 0; i < values->GetNumberOfTuples(); ++i)
    {
      names[static_cast<int64_t>(values->GetComponent(i, 0))] = strings->GetValue(i);
    }
  }
  return names;
}
}

#endif
