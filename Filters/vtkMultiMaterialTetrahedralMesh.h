// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkMultiMaterialTetrahedralMesh
 * @brief labelled tetrahedra that conform to a closed multi-material triangle mesh
 *
 * Input: a closed, 2-manifold (per label), intersection-free triangle mesh with the cell array
 * BoundaryLabels (Multi-Material Dual Contouring, Multi-Material Surface Smoothing, Simplex Mesh
 * To Triangles). Output: a vtkUnstructuredGrid of positively oriented tetrahedra with the cell
 * array "Label"; every input triangle is a face of the output (unless SurfaceSteinerPoints),
 * every tetrahedron lies inside one label, and the labels' volumes are those of their surfaces.
 * The input's points come first, in their order; the label names and colours pass through.
 *
 * The mesher is TetGen 1.5's library (mm::MeshLabelVolumes, Core/mmTetrahedralMesh.h). An open
 * surface, crossing triangles, zero-area triangles or coincident vertices are an error (no
 * output). TetGen itself cannot be interrupted: Abort is honoured before and after it.
 *
 * Distributed (mpirun pvbatch): the pieces are gathered, every rank meshes the whole surface
 * (the result is the same everywhere) and keeps its share of the tetrahedra, with point and cell
 * GlobalIds numbering the whole mesh.
 *
 * @sa vtkTetGenWriter vtkTetGenReader vtkMultiMaterialDualContouring
 */
#ifndef vtkMultiMaterialTetrahedralMesh_h
#define vtkMultiMaterialTetrahedralMesh_h

#include "MultiMaterialMeshingFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

#include <cstdint>
#include <utility>
#include <vector>

class vtkPolyData;
class vtkUnstructuredGrid;

namespace mm
{
struct TetMesh;
}

class MULTIMATERIALMESHINGFILTERS_EXPORT vtkMultiMaterialTetrahedralMesh
  : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkMultiMaterialTetrahedralMesh* New();
  vtkTypeMacro(vtkMultiMaterialTetrahedralMesh, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The largest circumradius / shortest edge ratio of a refined tetrahedron (TetGen's -q;
  /// default 2, TetGen's own). 0 turns quality refinement off; otherwise at least 1.1.
  vtkSetMacro(RadiusEdgeRatio, double);
  vtkGetMacro(RadiusEdgeRatio, double);
  ///@}
  ///@{
  /// The largest tetrahedron volume, in the input's units cubed (default 0: no bound).
  vtkSetMacro(MaxVolume, double);
  vtkGetMacro(MaxVolume, double);
  ///@}
  ///@{
  /// Per label, a largest tetrahedron volume (label, volume > 0), e.g. to refine one nucleus.
  void AddLabelMaxVolume(double label, double volume);
  void RemoveAllLabelMaxVolumes();
  const std::vector<std::pair<double, double>>& GetLabelMaxVolumes() const
  {
    return this->LabelMaxVolumes;
  }
  ///@}
  ///@{
  /// Whether TetGen may add points on the surface, splitting input triangles (default off: the
  /// surfaces and interfaces are kept exactly).
  vtkSetMacro(SurfaceSteinerPoints, bool);
  vtkGetMacro(SurfaceSteinerPoints, bool);
  vtkBooleanMacro(SurfaceSteinerPoints, bool);
  ///@}
  ///@{
  /// Mesh each label apart, the labels on the SMP threads at once (default on), or the whole
  /// surface as one complex (off; as the tetgen program meshes the .smesh export). Both keep
  /// every surface triangle; only the interior points differ. With SurfaceSteinerPoints or
  /// Labelled pockets the surface is always one complex.
  vtkSetMacro(MeshLabelsApart, bool);
  vtkGetMacro(MeshLabelsApart, bool);
  vtkBooleanMacro(MeshLabelsApart, bool);
  ///@}
  enum PocketModes
  {
    EMPTY = 0,
    LABELLED = 1
  };
  ///@{
  /// The enclosed pockets of the background: left empty (EMPTY, default) or meshed with the
  /// background label (LABELLED).
  vtkSetMacro(BackgroundPockets, int);
  vtkGetMacro(BackgroundPockets, int);
  ///@}
  ///@{
  /// The background label (default 0): the outside, and the pockets.
  vtkSetMacro(BackgroundLabel, double);
  vtkGetMacro(BackgroundLabel, double);
  ///@}

protected:
  vtkMultiMaterialTetrahedralMesh();
  ~vtkMultiMaterialTetrahedralMesh() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  // RequestData's steps.
  bool CheckSurface(const std::vector<double>& points, const std::vector<int64_t>& tris,
    const std::vector<int64_t>& pairs);
  void WriteGrid(
    vtkPolyData* input, const mm::TetMesh& mesh, int rank, int ranks, vtkUnstructuredGrid* output);

  double RadiusEdgeRatio = 2.0;
  double MaxVolume = 0;
  std::vector<std::pair<double, double>> LabelMaxVolumes;
  bool SurfaceSteinerPoints = false;
  bool MeshLabelsApart = true;
  int BackgroundPockets = EMPTY;
  double BackgroundLabel = 0;

private:
  vtkMultiMaterialTetrahedralMesh(const vtkMultiMaterialTetrahedralMesh&) = delete;
  void operator=(const vtkMultiMaterialTetrahedralMesh&) = delete;
};

#endif
