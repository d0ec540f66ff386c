// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkMultiMaterialDualContouring
 * @brief watertight, per-label 2-manifold multi-material surfaces of a label image
 *
 * vtkMultiMaterialDualContouring turns a label image (vtkImageData with an integer label
 * array, as point data on voxel centres or as cell data) into one triangle mesh in world
 * coordinates in which every label's surface is closed, 2-manifold and consistently
 * oriented, and the interface between two labels is a single set of shared triangles.
 *
 * Output arrays:
 * - cell array "BoundaryLabels" (2 components, the input label type): the two labels a
 *   triangle separates, in vtkSurfaceNets3D's convention: the background label is always
 *   component 1, otherwise the smaller label is component 0. The triangle's winding gives a
 *   normal pointing from region [0] into region [1], i.e. outward for component 0. The
 *   triangles whose BoundaryLabels hold L, flipped where L is component 1, form L's closed
 *   outward surface (vtkExtractMaterialSurfaces extracts exactly that).
 * - point array "NodeTypes" (uint8): how many labels meet at the vertex: 2 on an interface,
 *   3 on a junction curve, 4 or more at a junction point.
 *
 * Method: dual contouring with tetrahedral decomposition of ambiguous cubes (Rashid,
 * Sultana, Audette, IMR 2016); see Filters/Core/mmDualContouring.h for the rules, the
 * passes and why the output is manifold. A scalar image can be contoured instead
 * (ContourMode = iso-value): inside is value >= IsoValue, crossings are interpolated, and
 * the output is the same kind of closed, manifold, oriented surface with labels (1, 0).
 *
 * Distributed input (pvbatch under MPI): the filter asks for 3 ghost levels and emits only
 * the triangles of the cubes its piece owns, with positions computed from global indices,
 * so the pieces are seam-free and together equal the serial output.
 *
 * @warning Threads come from vtkSMPTools; ParaView 5.11 on Debian defaults to the Sequential
 * backend. Set VTK_SMP_BACKEND_IN_USE=STDThread to use every core; the output is identical.
 *
 * @sa vtkMaterialMeshCheck vtkExtractMaterialSurfaces vtkDiscreteFlyingEdges3D
 */
#ifndef vtkMultiMaterialDualContouring_h
#define vtkMultiMaterialDualContouring_h

#include "MultiMaterialMeshingFiltersModule.h"
#include "mmvtkLabelList.h"
#include "vtkPolyDataAlgorithm.h"

#include <map>
#include <string>

#include <vector>

class vtkDataArray;
class vtkImageData;
namespace mm
{
struct LabelEntry;
}

class MULTIMATERIALMESHINGFILTERS_EXPORT vtkMultiMaterialDualContouring
  : public vtkPolyDataAlgorithm
{
public:
  static vtkMultiMaterialDualContouring* New();
  vtkTypeMacro(vtkMultiMaterialDualContouring, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Names of the output arrays.
  static const char* BoundaryLabelsArrayName() { return "BoundaryLabels"; }
  static const char* NodeTypesArrayName() { return "NodeTypes"; }

  ///@{
  /**
   * The labels to extract. Empty (the default) extracts every label other than the
   * background. Labels not in a non-empty list are treated as background. Values are
   * exact up to 2^53.
   */
  mmvtkLabelListMethods();
  ///@}

  ///@{
  /// The background label (default 0): it gets no surface of its own.
  vtkSetMacro(BackgroundLabel, double);
  vtkGetMacro(BackgroundLabel, double);
  ///@}

  enum ContourModes
  {
    LABELS = 0,
    ISO_VALUE = 1
  };
  ///@{
  /// LABELS (default): the array holds labels. ISO_VALUE: contour value >= IsoValue.
  vtkSetMacro(ContourMode, int);
  vtkGetMacro(ContourMode, int);
  vtkSetMacro(IsoValue, double);
  vtkGetMacro(IsoValue, double);
  ///@}

  enum VertexPlacements
  {
    MASS_POINT = 0,
    QEF = 1
  };
  ///@{
  /// Where a cube's dual vertex goes: mean of its edge crossings (default) or the QEF
  /// minimiser of the crossing tangent planes, clamped to the cube.
  vtkSetMacro(VertexPlacement, int);
  vtkGetMacro(VertexPlacement, int);
  ///@}

  ///@{
  /**
   * When on (default), the image is surrounded by one layer of background so that surfaces
   * touching the image border close. When off, nothing is emitted on the border and such
   * surfaces stay open there.
   */
  vtkSetMacro(PadBoundary, bool);
  vtkGetMacro(PadBoundary, bool);
  vtkBooleanMacro(PadBoundary, bool);
  ///@}

  ///@{
  /**
   * Labels mode: when on (default), voxels of one label that touch only along an edge or at
   * a corner are joined wherever the rules allow (the surface stays 2-manifold either way);
   * when off, such contacts are kept apart wherever the other labels allow ("face contacts
   * only", 6-connectivity-like). See Core/mmDualContouring.h for the exact rules.
   */
  vtkSetMacro(JoinDiagonals, bool);
  vtkGetMacro(JoinDiagonals, bool);
  vtkBooleanMacro(JoinDiagonals, bool);
  ///@}

  ///@{
  /**
   * Boundary-function smoothing (Feng's Gaussian rule, method-notes 5.1): edge crossings move
   * off the voxel mid-points according to a 3x3x3-blurred per-label indicator. Only
   * positions change; topology and manifoldness do not. Off by default.
   */
  vtkSetMacro(BoundarySmoothing, bool);
  vtkGetMacro(BoundarySmoothing, bool);
  vtkBooleanMacro(BoundarySmoothing, bool);
  ///@}

  ///@{
  /**
   * Optional label names file: a TSV (value, name[, r, g, b]), an ITK-SNAP label description,
   * a 3D Slicer colour table or a FreeSurfer LUT (see Core/mmLabelTable.h). Its names and
   * colours become the output's field arrays LabelValues / LabelNames / LabelColors, which
   * every filter of the plugin passes on. Empty (the default): the input's own label arrays
   * (e.g. from the NIfTI World Reader) are passed on, if any. A file that cannot be read or
   * parsed is an error naming the line.
   */
  vtkSetStdStringFromCharMacro(LabelNamesFile);
  vtkGetCharFromStdStringMacro(LabelNamesFile);
  ///@}

  /**
   * The labels of the current input, one line each: "value<TAB>voxels<TAB>name<TAB>r g b"
   * (colour 0..1; name and colour from LabelNamesFile, else the input's label arrays, else
   * "Label <value>" and a default colour). Background excluded; ghost samples not counted.
   * Computed from the input data already present (the upstream pipeline is not updated), so
   * it is empty before the input has been computed. For the label picker of the Labels
   * property (information property LabelInventory). After an execution, the counts it made
   * (distributed over several server ranks: the whole image's); before one, this process's
   * piece is counted.
   */
  const char* GetLabelInventory();

protected:
  vtkMultiMaterialDualContouring();
  ~vtkMultiMaterialDualContouring() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// This process's piece; rawCounts: its voxel count per value (ghosts left out), counted:
  /// whether the output got count arrays.
  int ContourPiece(vtkInformationVector** inputVector, vtkInformationVector* outputVector,
    std::map<double, int64_t>& rawCounts, bool& counted);
  std::vector<double> SelectedLabels() const;

  ///@{
  /// The steps of ContourPiece, in order (see the .cxx). Each reports its own errors.
  struct PieceSetup;
  bool CheckProperties(std::vector<mm::LabelEntry>& labelTable);
  vtkDataArray* FindLabelArray(vtkImageData* input, bool& cellLabels);
  bool LayOutBlock(vtkInformation* inInfo, vtkDataArray* array, PieceSetup& piece);
  bool DecideOwnership(vtkImageData* input, PieceSetup& piece);
  bool RunIsoValue(
    const PieceSetup& piece, vtkPolyData* output, std::map<double, int64_t>& rawCounts);
  bool RunLabels(vtkInformation* inInfo, const PieceSetup& piece, vtkPolyData* output,
    std::map<double, int64_t>& rawCounts, bool& counted);
  void AddPieceArrays(vtkImageData* input, const PieceSetup& piece,
    const std::vector<mm::LabelEntry>& labelTable, std::map<double, int64_t>& rawCounts,
    bool counted, vtkPolyData* output);
  ///@}

  mmvtk::LabelList Labels;
  double BackgroundLabel = 0;
  int ContourMode = LABELS;
  double IsoValue = 0;
  int VertexPlacement = MASS_POINT;
  bool PadBoundary = true;
  bool BoundarySmoothing = false;
  bool JoinDiagonals = true;
  std::string LabelNamesFile;
  std::string Inventory;
  /// The (whole image's) voxel counts of the last execution, background left out, for
  /// GetLabelInventory, valid while the input and the filter are unchanged since then.
  std::map<double, int64_t> InventoryCounts;
  vtkMTimeType InventoryInputTime = 0, InventoryFilterTime = 0;

private:
  vtkMultiMaterialDualContouring(const vtkMultiMaterialDualContouring&) = delete;
  void operator=(const vtkMultiMaterialDualContouring&) = delete;
};

#endif
