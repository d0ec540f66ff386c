// SPDX-License-Identifier: BSD-3-Clause
// The simplex filters through VTK's pipeline: conversion of a one-material icosphere and a
// multi-material contour (counts, validity via Material Mesh Check's simplex table), TO3 by
// CellIds then TO4 by a selection of the ring's cells in shuffled order (counts and Euler
// characteristic restored), TO1 by a selection, and bad inputs (a vertex of degree 2, a
// triangle mesh given to the operator, a non-triangle cell, an open mesh), each a clear error
// with the input unchanged and the output as documented.
#include "mmSimplexTopology.h"
#include "mmTestMacros.h"
#include "mmTestShapes.h"
#include "mmTestUtilities.h"
#include "mmTestVTK.h"

#include "vtkMaterialMeshCheck.h"
#include "vtkMultiMaterialDualContouring.h"
#include "mmvtkSimplexMeshIO.h"
#include "vtkSimplexMeshToTriangles.h"
#include "vtkSimplexResolutionControl.h"
#include "vtkSimplexTopologyOperator.h"
#include "vtkTrianglesToSimplexMesh.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSelection.h>
#include <vtkSelectionNode.h>
#include <vtkTable.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

namespace
{
using Errors = mmtest::ErrorText;

using mmtest::ToPolyData;

using mmtest::Check;

vtkSmartPointer<vtkSelection> CellSelection(const std::vector<vtkIdType>& ids)
{
  auto sel = vtkSmartPointer<vtkSelection>::New();
  vtkNew<vtkSelectionNode> node;
  node->SetFieldType(vtkSelectionNode::CELL);
  node->SetContentType(vtkSelectionNode::INDICES);
  vtkNew<vtkIdTypeArray> list;
  for (vtkIdType id : ids)
    list->InsertNextValue(id);
  node->SetSelectionList(list);
  sel->AddNode(node);
  return sel;
}
}

int main()
{
  // One material: an icosphere (1,280 triangles) without BoundaryLabels.
  auto sphere = ToPolyData(mmtest::Icosphere(3));
  vtkNew<vtkTrianglesToSimplexMesh> toSimplex;
  toSimplex->SetInputData(sphere);
  toSimplex->Update();
  vtkPolyData* sx = toSimplex->GetOutput();
  EXPECT(sx->GetNumberOfPoints() == 1280 && sx->GetNumberOfCells() == 642,
    "icosphere dual: %lld vertices, %lld faces", (long long)sx->GetNumberOfPoints(),
    (long long)sx->GetNumberOfCells());
  auto c0 = Check(sx);
  EXPECT(c0.size() == 1 && c0[1] == (std::array<int64_t, 5>{ 1280, 1920, 642, 2, 1 }),
    "icosphere dual check");
  EXPECT(sphere->GetCellData()->GetNumberOfArrays() == 0, "the input was modified");

  // TO3 on two opposite hexagons by CellIds (mm::SimplexEditor finds the same faces: the
  // editor's face ids equal the mesh's for one material), then TO4 on the ring via a selection.
  mm::SimplexMesh core;
  EXPECT(mmvtk::ReadSimplexMesh(sx, 0, core).empty(), "read back");
  int64_t a = -1, b = -1;
  double far = 0;
  for (int64_t f = 0; f < core.NumberOfFaces(); ++f)
  {
    if (core.FaceOffsets[f + 1] - core.FaceOffsets[f] != 6)
      continue;
    if (a < 0)
    {
      a = f;
      continue;
    }
    const double* p = &core.Points[3 * core.FaceVerts[core.FaceOffsets[a]]];
    const double* q = &core.Points[3 * core.FaceVerts[core.FaceOffsets[f]]];
    const double d =
      (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]);
    if (d > far)
    {
      far = d;
      b = f;
    }
  }
  vtkNew<vtkSimplexTopologyOperator> to3;
  to3->SetInputData(sx);
  to3->SetOperator(vtkSimplexTopologyOperator::TO3);
  to3->SetCellIds({ a, b });
  to3->Update();
  auto c3 = Check(to3->GetOutput());
  EXPECT(
    c3[1] == (std::array<int64_t, 5>{ 1280 - 12, 1920 - 18, 642 - 8, 0, 1 }), "TO3 via CellIds");
  mm::SimplexEditor editor(core);
  std::vector<int64_t> ring;
  EXPECT(editor.TO3(a, b, &ring).empty(), "editor TO3");
  // Output face ids: the rank of each live editor face.
  std::vector<vtkIdType> outIds;
  for (int64_t f : ring)
  {
    vtkIdType rank = 0;
    for (int64_t g = 0; g < f; ++g)
      rank += editor.FaceAlive(g);
    outIds.push_back(rank);
  }
  std::mt19937 rng(3);
  std::shuffle(outIds.begin(), outIds.end(), rng);
  vtkNew<vtkSimplexTopologyOperator> to4;
  to4->SetInputConnection(to3->GetOutputPort());
  to4->SetOperator(vtkSimplexTopologyOperator::TO4);
  to4->SetInputData(1, CellSelection(outIds));
  to4->Update();
  auto c4 = Check(to4->GetOutput());
  EXPECT(c4[1] == c0[1], "TO4 via a shuffled selection restores the counts (%lld faces)",
    (long long)c4[1][2]);
  // Back to triangles: a closed sphere again (V - E + F = 2).
  vtkNew<vtkSimplexMeshToTriangles> back;
  back->SetInputConnection(to4->GetOutputPort());
  back->Update();
  EXPECT(back->GetOutput()->GetNumberOfCells() == 1280, "inverse after TO3 + TO4");

  // TO1 by a selection of two adjacent cells.
  vtkIdType f0 = 0, f1 = -1;
  {
    std::vector<std::pair<int64_t, int64_t>> e0;
    for (int64_t i = core.FaceOffsets[0]; i < core.FaceOffsets[1]; ++i)
      e0.push_back({ core.FaceVerts[i],
        core.FaceVerts[i + 1 < core.FaceOffsets[1] ? i + 1 : core.FaceOffsets[0]] });
    for (int64_t f = 1; f < core.NumberOfFaces() && f1 < 0; ++f)
      for (int64_t i = core.FaceOffsets[f]; i < core.FaceOffsets[f + 1]; ++i)
      {
        const int64_t u = core.FaceVerts[i];
        const int64_t w =
          core.FaceVerts[i + 1 < core.FaceOffsets[f + 1] ? i + 1 : core.FaceOffsets[f]];
        if (std::find(e0.begin(), e0.end(), std::make_pair(w, u)) != e0.end())
          f1 = f;
      }
  }
  vtkNew<vtkSimplexTopologyOperator> to1;
  to1->SetInputData(sx);
  to1->SetInputData(1, CellSelection({ f0, f1 }));
  to1->Update();
  auto c1 = Check(to1->GetOutput());
  EXPECT(c1[1] == (std::array<int64_t, 5>{ 1278, 1917, 641, 2, 1 }), "TO1 via a selection");

  // Bad inputs.
  {
    // A vertex of degree 2: drop one face.
    vtkNew<vtkPolyData> broken;
    broken->DeepCopy(sx);
    vtkNew<vtkCellArray> polys;
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 1; c < sx->GetNumberOfCells(); ++c)
    {
      sx->GetCellPoints(c, ids);
      polys->InsertNextCell(ids);
    }
    broken->SetPolys(polys);
    broken->GetCellData()->Initialize();
    vtkNew<vtkSimplexTopologyOperator> op;
    vtkNew<Errors> err;
    op->AddObserver(vtkCommand::ErrorEvent, err);
    op->SetInputData(broken);
    op->SetOperator(vtkSimplexTopologyOperator::TO2);
    op->SetCellIds({ 3 });
    op->Update();
    EXPECT(err.GetPointer()->Text.find("not a valid 2-simplex mesh") != std::string::npos &&
        op->GetOutput()->GetNumberOfCells() == broken->GetNumberOfCells(),
      "degree-2 vertex: '%s'", err.GetPointer()->Text.c_str());
    // A triangle mesh given to the operator.
    vtkNew<vtkMultiMaterialDualContouring> dc;
    mmtest::Volume v{ { 4, 4, 4 }, std::vector<int>(64, 1) };
    v.At(1, 1, 1) = 2;
    vtkNew<vtkImageData> img;
    img->SetDimensions(6, 6, 6);
    vtkNew<vtkIntArray> lab;
    lab->SetName("labels");
    lab->SetNumberOfValues(216);
    const auto padded = mmtest::Pad(v);
    for (vtkIdType i = 0; i < 216; ++i)
      lab->SetValue(i, padded.Labels[i]);
    img->GetPointData()->SetScalars(lab);
    dc->SetInputData(img);
    dc->Update();
    vtkNew<Errors> err2;
    vtkNew<vtkSimplexTopologyOperator> op2;
    op2->AddObserver(vtkCommand::ErrorEvent, err2);
    op2->SetInputConnection(dc->GetOutputPort());
    op2->SetCellIds({ 0, 1 });
    op2->Update();
    EXPECT(err2.GetPointer()->Text.find("labelled triangle mesh") != std::string::npos,
      "triangles to the operator: '%s'", err2.GetPointer()->Text.c_str());
    // The multi-material contour converts, every sub-mesh valid, interface faces shared.
    vtkNew<vtkTrianglesToSimplexMesh> mm2s;
    mm2s->SetInputConnection(dc->GetOutputPort());
    mm2s->Update();
    auto cm = Check(mm2s->GetOutput());
    EXPECT(cm.size() == 2 && cm[1][4] == 1 && cm[2][4] == 1 && cm[2][3] == 2 && cm[1][3] == 4,
      "nested contour: chi %lld %lld", (long long)cm[1][3], (long long)cm[2][3]);
    // Two touching boxes (labels 1 and 2) without their BoundaryLabels: taken as one material,
    // the junction curve where three surfaces meet is non-manifold; the error says a
    // multi-material mesh needs them.
    vtkNew<vtkImageData> two;
    two->SetDimensions(8, 6, 6);
    vtkNew<vtkIntArray> twoLabels;
    twoLabels->SetName("labels");
    twoLabels->SetNumberOfValues(288);
    for (int k = 0; k < 6; ++k)
      for (int j = 0; j < 6; ++j)
        for (int i = 0; i < 8; ++i)
        {
          const bool inside = i > 0 && i < 7 && j > 0 && j < 5 && k > 0 && k < 5;
          twoLabels->SetValue(i + 8 * (j + 6 * k), inside ? (i < 4 ? 1 : 2) : 0);
        }
    two->GetPointData()->SetScalars(twoLabels);
    vtkNew<vtkMultiMaterialDualContouring> dc2;
    dc2->SetInputData(two);
    dc2->Update();
    vtkNew<vtkPolyData> unlabeled;
    unlabeled->DeepCopy(dc2->GetOutput());
    unlabeled->GetCellData()->RemoveArray("BoundaryLabels");
    vtkNew<Errors> err5;
    vtkNew<vtkTrianglesToSimplexMesh> t5;
    t5->AddObserver(vtkCommand::ErrorEvent, err5);
    t5->SetInputData(unlabeled);
    t5->Update();
    EXPECT(err5.GetPointer()->Text.find("needs its BoundaryLabels") != std::string::npos &&
        t5->GetOutput()->GetNumberOfCells() == 0 && dc2->GetOutput()->GetNumberOfCells() > 0,
      "unlabeled multi-material: '%s'", err5.GetPointer()->Text.c_str());
    // A non-triangle cell and an open mesh: errors, empty output.
    vtkNew<vtkPolyData> quad;
    quad->DeepCopy(sphere);
    vtkNew<vtkCellArray> qp;
    const vtkIdType q[4] = { 0, 1, 2, 3 };
    qp->InsertNextCell(4, q);
    for (vtkIdType c = 0; c < sphere->GetNumberOfCells(); ++c)
    {
      sphere->GetCellPoints(c, ids);
      qp->InsertNextCell(ids);
    }
    quad->SetPolys(qp);
    vtkNew<Errors> err3;
    vtkNew<vtkTrianglesToSimplexMesh> t3;
    t3->AddObserver(vtkCommand::ErrorEvent, err3);
    t3->SetInputData(quad);
    t3->Update();
    EXPECT(err3.GetPointer()->Text.find("only triangles") != std::string::npos &&
        t3->GetOutput()->GetNumberOfCells() == 0,
      "quad: '%s'", err3.GetPointer()->Text.c_str());
    vtkNew<vtkPolyData> open;
    open->DeepCopy(sphere);
    vtkNew<vtkCellArray> op3;
    for (vtkIdType c = 1; c < sphere->GetNumberOfCells(); ++c)
    {
      sphere->GetCellPoints(c, ids);
      op3->InsertNextCell(ids);
    }
    open->SetPolys(op3);
    vtkNew<Errors> err4;
    vtkNew<vtkTrianglesToSimplexMesh> t4;
    t4->AddObserver(vtkCommand::ErrorEvent, err4);
    t4->SetInputData(open);
    t4->Update();
    EXPECT(err4.GetPointer()->Text.find("not closed and 2-manifold") != std::string::npos &&
        t4->GetOutput()->GetNumberOfCells() == 0,
      "open: '%s'", err4.GetPointer()->Text.c_str());
  }
  // Resolution control through the filter: coarser, same topology, a two-row table; Cell
  // Count is the default mode, so TargetCellCount alone reaches its count (within 1 %).
  {
    vtkNew<vtkSimplexResolutionControl> rc;
    rc->SetInputData(sx);
    rc->SetTargetCellCount(300);
    vtkNew<Errors> warn;
    rc->AddObserver(vtkCommand::WarningEvent, warn);
    rc->Update();
    auto cr = Check(rc->GetOutput(0));
    vtkTable* t = vtkTable::SafeDownCast(rc->GetOutputDataObject(1));
    EXPECT(cr[1][3] == 2 && cr[1][4] == 1 && cr[1][2] >= 297 && cr[1][2] <= 303 && t &&
        t->GetNumberOfRows() == 2 && warn->Text.empty(),
      "resolution control: %lld faces, chi %lld, warning '%s'", (long long)cr[1][2],
      (long long)cr[1][3], warn->Text.c_str());
    // Cell Area mode: the count the area implies (total area over the area), within 1 %.
    const double total = t->GetValueByName(0, "TotalArea").ToDouble();
    const double mean = t->GetValueByName(0, "MeanCellArea").ToDouble();
    rc->SetTargetMode(vtkSimplexResolutionControl::CELL_AREA);
    rc->SetTargetCellArea(3 * mean);
    rc->Update();
    const double implied = total / (3 * mean);
    const double got = double(rc->GetOutput()->GetNumberOfCells());
    EXPECT(std::fabs(got - implied) <= 0.01 * implied + 0.5 && warn->Text.empty(),
      "Cell Area mode: %g cells for the %g the area implies", got, implied);
    // A TargetCellArea in Cell Count mode is ignored, and the filter says so.
    rc->SetTargetMode(vtkSimplexResolutionControl::CELL_COUNT);
    rc->Update();
    EXPECT(warn->Text.find("TargetCellArea (") != std::string::npos &&
        warn->Text.find("is ignored: TargetMode is Cell Count") != std::string::npos &&
        std::llabs(rc->GetOutput()->GetNumberOfCells() - 300) <= 3,
      "Cell Count mode with an area: '%s', %lld cells", warn->Text.c_str(),
      (long long)rc->GetOutput()->GetNumberOfCells());
    // An unreachable target (one cell): the smallest valid mesh, and a warning with the count
    // reached, how far it is and why.
    warn->Text.clear();
    rc->SetTargetCellArea(0);
    rc->SetTargetCellCount(1);
    rc->Update();
    const vtkIdType least = rc->GetOutput()->GetNumberOfCells();
    EXPECT(least == 4 && Check(rc->GetOutput(0))[1][4] == 1 &&
        warn->Text.find("The mesh has 4 cells, 300.0 % from the target of 1.") !=
          std::string::npos &&
        warn->Text.find("Most often: TO1 would leave a face below N sides") != std::string::npos,
      "unreachable target: %lld cells, warning '%s'", (long long)least, warn->Text.c_str());
  }
  std::printf("%d failures\n", mmtest::Failures());
  return mmtest::Failures() ? EXIT_FAILURE : EXIT_SUCCESS;
}
