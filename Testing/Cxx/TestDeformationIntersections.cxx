// SPDX-License-Identifier: BSD-3-Clause
// The deformation never makes its surfaces cross, checked with CGAL's exact predicates
// (mmTestCGAL.h): the bundled CIT168 crop (32 nuclei, junctions between touching nuclei) on its
// T1w template, the deformation's defaults, every 5 iterations up to 50. Asserted: the union
// of the triangle dual with centroid placement (the guarded geometry) has no crossing pair, the
// guard's own check agrees, and Simplex Mesh To Triangles with its defaults (Automatic
// placement: centroid for a guarded mesh) gives that geometry. Printed: the crossings of the
// shape-preserving dual and of the simplex polygons (fans around their centroids), which the
// guard does not cover. With the guard off the same run crosses (the oracle sees what the
// guard prevents).
#include "mmDualGuard.h"
#include "mmTestCGAL.h"
#include "mmTestMacros.h"
#include "vtkMultiMaterialDualContouring.h"
#include "vtkMultiMaterialSimplexDeformation.h"
#include "mmvtkSimplexMeshIO.h"
#include "vtkSimplexMeshToTriangles.h"
#include "vtkTrianglesToSimplexMesh.h"

#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLImageDataReader.h>

#include <cstdlib>
#include <string>

namespace
{
struct Crossings
{
  int64_t Centroid = 0, Shaped = 0, Polygons = 0, Guard = 0;
};

Crossings Count(const mm::SimplexMesh& mesh, const std::vector<double>& P)
{
  Crossings c;
  mm::SimplexMesh now = mesh;
  now.Points = P;
  std::vector<double> pts;
  std::vector<int64_t> tris;
  mm::SimplexMeshToTriangles(now, -1, pts, tris, mm::SimplexPlacement::Centroid);
  c.Centroid = mmtest::CrossingPairs(pts, tris);
  mm::SimplexMeshToTriangles(now, -1, pts, tris, mm::SimplexPlacement::ShapePreserving);
  c.Shaped = mmtest::CrossingPairs(pts, tris);
  // Simplex polygons: each face as a fan of triangles around its centroid (a new point).
  std::vector<double> fp = P;
  std::vector<int64_t> ft;
  for (int64_t f = 0; f < now.NumberOfFaces(); ++f)
  {
    const int64_t lo = now.FaceOffsets[f], hi = now.FaceOffsets[f + 1];
    double m[3] = { 0, 0, 0 };
    for (int64_t i = lo; i < hi; ++i)
      for (int a = 0; a < 3; ++a)
        m[a] += P[3 * now.FaceVerts[i] + a] / double(hi - lo);
    const int64_t centre = static_cast<int64_t>(fp.size() / 3);
    fp.insert(fp.end(), m, m + 3);
    for (int64_t i = lo; i < hi; ++i)
      ft.insert(ft.end(), { centre, now.FaceVerts[i], now.FaceVerts[i + 1 < hi ? i + 1 : lo] });
  }
  c.Polygons = mmtest::CrossingPairs(fp, ft);
  mm::DualGuard guard(mesh, mm::GuardParameters());
  c.Guard = guard.Check(P).Total();
  return c;
}
}

int main(int argc, char* argv[])
{
  const std::string data = argc > 1 ? argv[1] : "Testing/Data";
  vtkNew<vtkXMLImageDataReader> labels, t1;
  labels->SetFileName((data + "/cit168_labels.vti").c_str());
  t1->SetFileName((data + "/cit168_t1w.vti").c_str());
  vtkNew<vtkMultiMaterialDualContouring> contour;
  contour->SetInputConnection(labels->GetOutputPort());
  vtkNew<vtkTrianglesToSimplexMesh> simplex;
  simplex->SetInputConnection(contour->GetOutputPort());
  simplex->Update();
  mm::SimplexMesh mesh;
  EXPECT(mmvtk::ReadSimplexMesh(simplex->GetOutput(), 0, mesh).empty(), "simplex mesh");
  for (bool guard : { true, false })
  {
    vtkNew<vtkMultiMaterialSimplexDeformation> deform;
    deform->SetInputConnection(simplex->GetOutputPort());
    deform->SetInputConnection(1, t1->GetOutputPort());
    deform->SetIterations(50);
    deform->SetTolerance(0);
    deform->SetCollisionGuard(guard);
    if (!guard)
    {
      deform->SetStepLimit(1.0); // the old behaviour: no guard, larger steps
      deform->SetCoolingStart(0);
    }
    std::printf("\nguard %s: crossing pairs (CGAL) per sampled iteration\n| iteration | centroid "
                "dual | shape-preserving dual | simplex polygons | guard's check |\n|---|---|---|"
                "---|---|\n",
      guard ? "on" : "off");
    Crossings worst;
    for (int k = 0; k <= 50; k += 5)
    {
      deform->UpdateTimeStep(k);
      auto* out = vtkPolyData::SafeDownCast(deform->GetOutputDataObject(0));
      std::vector<double> P(3 * out->GetNumberOfPoints());
      for (vtkIdType v = 0; v < out->GetNumberOfPoints(); ++v)
        out->GetPoint(v, &P[3 * v]);
      const Crossings c = Count(mesh, P);
      std::printf("| %d | %lld | %lld | %lld | %lld |\n", k, (long long)c.Centroid,
        (long long)c.Shaped, (long long)c.Polygons, (long long)c.Guard);
      worst.Centroid = std::max(worst.Centroid, c.Centroid);
      worst.Shaped = std::max(worst.Shaped, c.Shaped);
      worst.Polygons = std::max(worst.Polygons, c.Polygons);
      worst.Guard = std::max(worst.Guard, c.Guard);
      if (guard)
        EXPECT(c.Centroid == 0 && c.Guard == 0,
          "iteration %d: %lld crossing pairs (CGAL), %lld "
          "failing tests of the guard",
          k, (long long)c.Centroid, (long long)c.Guard);
    }
    if (guard)
    {
      // Simplex Mesh To Triangles with its defaults (Automatic placement) on the deformed
      // mesh gives the guarded geometry: no crossing pair.
      vtkNew<vtkSimplexMeshToTriangles> back;
      back->SetInputConnection(deform->GetOutputPort());
      back->UpdateTimeStep(50);
      vtkPolyData* tri = back->GetOutput();
      std::vector<double> pts(3 * tri->GetNumberOfPoints());
      for (vtkIdType v = 0; v < tri->GetNumberOfPoints(); ++v)
        tri->GetPoint(v, &pts[3 * v]);
      std::vector<int64_t> tris;
      vtkNew<vtkIdList> ids;
      for (vtkIdType t = 0; t < tri->GetNumberOfCells(); ++t)
      {
        tri->GetCellPoints(t, ids);
        for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
          tris.push_back(ids->GetId(k));
      }
      const int64_t crossing = mmtest::CrossingPairs(pts, tris);
      std::printf("Simplex Mesh To Triangles (defaults) after 50 iterations: %lld triangles, "
                  "%lld crossing pairs\n",
        (long long)(tris.size() / 3), (long long)crossing);
      EXPECT(
        tri->GetNumberOfCells() == static_cast<vtkIdType>(mesh.NumberOfVertices()) && crossing == 0,
        "the default conversion of the deformed mesh: %lld crossing pairs", (long long)crossing);
    }
    if (!guard)
      EXPECT(worst.Centroid > 0, "without the guard the run should cross (oracle sanity)");
  }
  std::printf("%d failures\n", mmtest::Failures());
  return mmtest::Failures() ? EXIT_FAILURE : EXIT_SUCCESS;
}
