// SPDX-License-Identifier: BSD-3-Clause
// Reading a labelled triangle mesh from a vtkPolyData into the core's flat arrays, with its
// checks, the outward winding and the label names.
#include "mmvtkMeshInput.h"

namespace mmvtk
{
std::string ReadLabeledTriangles(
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
  std::string bad = CheckPointsFinite(mesh->GetPoints());
  if (bad.empty())
  {
    bad = CheckLabelValues(labels);
  }
  if (!bad.empty())
  {
    return bad;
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
    for (int c = 0; c < 3; ++c)
    {
      if (pts[c] < 0 || pts[c] >= mesh->GetNumberOfPoints())
      {
        std::ostringstream os;
        os << "Cell " << cell << " refers to point " << pts[c] << ", but the mesh has "
           << mesh->GetNumberOfPoints() << " points.";
        return os.str();
      }
    }
    tris.insert(tris.end(), pts, pts + 3);
    pairs[2 * cell] = static_cast<int64_t>(labels->GetComponent(cell, 0));
    pairs[2 * cell + 1] = static_cast<int64_t>(labels->GetComponent(cell, 1));
  }
  return std::string();
}

std::string ReadLabeledTrianglesOrOne(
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

std::string OrientOutward(vtkPolyData* mesh, int64_t bg, std::vector<int64_t>& tris,
  const std::vector<int64_t>& pairs, std::string& warning)
{
  warning.clear();
  const vtkIdType np = mesh->GetNumberOfPoints();
  std::vector<double> xyz(3 * np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    mesh->GetPoint(i, xyz.data() + 3 * i);
  }
  const int64_t nt = static_cast<int64_t>(pairs.size() / 2);
  std::ostringstream inward, outward;
  int numIn = 0, numOut = 0;
  for (const mm::LabelWinding& w : mm::LabelWindings(xyz.data(), nt, tris.data(), pairs.data(), bg))
  {
    if (w.Closed && w.Volume < 0)
    {
      inward << (numIn++ ? ", " : "") << w.Label;
    }
    else if (w.Closed && w.Volume > 0)
    {
      outward << (numOut++ ? ", " : "") << w.Label;
    }
  }
  if (numIn && numOut)
  {
    return "The surfaces of labels " + inward.str() + " are wound inward while labels " +
      outward.str() +
      " are wound outward: the winding and BoundaryLabels disagree. Each triangle's normal "
      "must leave the label in component 0; reverse those labels' triangles (or swap their "
      "label pairs) first.";
  }
  if (numIn)
  {
    for (int64_t t = 0; t < nt; ++t)
    {
      std::swap(tris[3 * t + 1], tris[3 * t + 2]);
    }
    warning = "The input is wound inward (negative volume); its triangles were reversed, so "
              "that the normals point out of the label in BoundaryLabels component 0 (labels " +
      inward.str() + "). Reverse them in the input (e.g. Reverse Cells) to silence this.";
  }
  return std::string();
}

vtkSmartPointer<vtkCellArray> TrianglesAsCells(const std::vector<int64_t>& tris)
{
  vtkNew<vtkTypeInt64Array> conn, offsets;
  conn->SetNumberOfValues(static_cast<vtkIdType>(tris.size()));
  std::copy(tris.begin(), tris.end(), conn->GetPointer(0));
  const vtkIdType nt = static_cast<vtkIdType>(tris.size() / 3);
  offsets->SetNumberOfValues(nt + 1);
  for (vtkIdType t = 0; t <= nt; ++t)
  {
    offsets->SetValue(t, 3 * t);
  }
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(offsets, conn);
  return cells;
}

std::map<int64_t, std::string> LabelNames(vtkDataObject* obj)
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
