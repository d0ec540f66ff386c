// SPDX-License-Identifier: BSD-3-Clause
// Helpers for the tests of the VTK filters: an observer that collects error messages, a test
// triangle mesh as vtkPolyData, and Material Mesh Check's per-label simplex counts.
#ifndef mmTestVTK_h
#define mmTestVTK_h

#include "mmTestShapes.h"

#include "vtkMaterialMeshCheck.h"
#include "mmvtkMeshInput.h"
#include "mmvtkSimplexMeshIO.h"

#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace mmtest
{
/// Collects the text of the error (or warning) events it observes.
class ErrorText : public vtkCommand
{
public:
  static ErrorText* New() { return new ErrorText; }
  std::string Text;
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    this->Text += static_cast<const char*>(data);
  }
};

/// A labelled triangle mesh's points, triangles and label pairs as flat arrays.
struct LabeledMesh
{
  std::vector<double> P;
  std::vector<int64_t> T, Pairs;
};

inline LabeledMesh ReadLabeledMesh(vtkPolyData* pd)
{
  LabeledMesh m;
  mmvtk::ReadPoints(pd, m.P);
  mmvtk::ReadLabeledTriangles(pd, m.T, m.Pairs);
  return m;
}

inline vtkSmartPointer<vtkPolyData> ToPolyData(const TriMesh& m)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  for (int64_t p = 0; p < m.NumPoints(); ++p)
    pts->InsertNextPoint(&m.Points[3 * p]);
  vtkNew<vtkCellArray> polys;
  for (int64_t t = 0; t < m.NumTris(); ++t)
  {
    const vtkIdType ids[3] = { m.Tris[3 * t], m.Tris[3 * t + 1], m.Tris[3 * t + 2] };
    polys->InsertNextCell(3, ids);
  }
  pd->SetPoints(pts);
  pd->SetPolys(polys);
  return pd;
}

// Per label (V, E, F, chi, valid) from Material Mesh Check's simplex table.
inline std::map<int64_t, std::array<int64_t, 5>> Check(vtkPolyData* mesh)
{
  vtkNew<vtkMaterialMeshCheck> check;
  check->SetInputData(mesh);
  check->Update();
  vtkTable* t = check->GetOutput();
  std::map<int64_t, std::array<int64_t, 5>> out;
  for (vtkIdType r = 0; r < t->GetNumberOfRows(); ++r)
    out[t->GetValueByName(r, "Label").ToTypeInt64()] = {
      t->GetValueByName(r, "Vertices").ToTypeInt64(), t->GetValueByName(r, "Edges").ToTypeInt64(),
      t->GetValueByName(r, "Faces").ToTypeInt64(),
      t->GetValueByName(r, "EulerCharacteristic").ToTypeInt64(),
      t->GetValueByName(r, "Valid").ToTypeInt64()
    };
  return out;
}
}

#endif
