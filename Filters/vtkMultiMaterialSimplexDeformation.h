// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkMultiMaterialSimplexDeformation
 * @brief deform a multi-material 2-simplex mesh toward image edges; iteration k = time step k
 *
 * Input 0: a simplex mesh (vtkTrianglesToSimplexMesh). Input 1 ("Image"): an edge map
 * (vtkImageEdgeMap's output: its point array "EdgeMagnitude" is used) or a raw image (its
 * active point scalars go through vtkImageEdgeMap with default settings first). Any origin,
 * spacing and direction.
 *
 * Each iteration deforms every material's sub-mesh (mm::SimplexDeformer: Delingette's internal
 * force toward metric parameters 1/3 and curvature continuity, an external force toward the
 * strongest edge within SearchDistance along the normal) with
 * P(t+1) = P(t) + (1 - Gamma)(P(t) - P(t-1)) + Alpha F_int + Beta F_ext, then sets every
 * shared vertex to the average of its copies. It stops after Iterations, or at the first
 * iteration whose mean displacement is below Tolerance (later time steps then show that
 * state).
 *
 * Time: the output has time steps 0..Iterations; step k is the mesh after k iterations. Step k
 * is computed from the nearest cached step at or below k: a checkpoint is kept every
 * CheckpointInterval iterations (and the latest state), so memory is about
 * (Iterations / CheckpointInterval + 2) x 2 x 24 bytes per vertex.
 *
 * Output 0: the mesh at the requested step (topology and arrays of the input; point array
 * "Displacement" from the start). Outputs 1 and 2: tables with one row per iteration up to
 * the requested step. 1 (Convergence): "Time" (the iteration) and the mean displacement of each
 * structure, in a column named by its label name ("Label <value>" without names). 2 (Mesh
 * Statistics): "Time", MeanDisplacement, MaxDisplacement, MeanInternalForce, MeanExternalForce.
 * ParaView's line chart takes a column "Time" as x and does not plot it.
 */
#ifndef vtkMultiMaterialSimplexDeformation_h
#define vtkMultiMaterialSimplexDeformation_h

#include "MultiMaterialMeshingFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

#include "Core/mmSimplexDeformation.h"

#include <vtkSmartPointer.h>

#include <memory>
#include <vector>

/**
 * A property that is a field of Parameters (mm::DeformationParameters): one name, one type and
 * one default from the XML to the core.
 */
#define mmvtkParameterMacro(name, type)                                                            \
  virtual void Set##name(type value)                                                               \
  {                                                                                                \
    if (this->Parameters.name != value)                                                            \
    {                                                                                              \
      this->Parameters.name = value;                                                               \
      this->Modified();                                                                            \
    }                                                                                              \
  }                                                                                                \
  virtual type Get##name()                                                                         \
  {                                                                                                \
    return this->Parameters.name;                                                                  \
  }

class vtkImageData;
class vtkMultiProcessController;
class vtkTable;

class MULTIMATERIALMESHINGFILTERS_EXPORT vtkMultiMaterialSimplexDeformation
  : public vtkPolyDataAlgorithm
{
public:
  static vtkMultiMaterialSimplexDeformation* New();
  vtkTypeMacro(vtkMultiMaterialSimplexDeformation, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetImageConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  /// The largest Iterations accepted (each iteration is a time step of the output).
  static constexpr int MaximumIterations = 10000;
  vtkSetMacro(Iterations, int);
  vtkGetMacro(Iterations, int);
  mmvtkParameterMacro(Alpha, double);
  mmvtkParameterMacro(Beta, double);
  mmvtkParameterMacro(Gamma, double);
  /// World units each way along the normal; 0 (default) = 2 x the image's mean spacing.
  mmvtkParameterMacro(SearchDistance, double);
  mmvtkParameterMacro(SearchSamples, int);
  ///@}
  ///@{
  /**
   * Gradient-direction test (default on): a vertex is pulled only to edges across which the
   * intensity changes as it does across its material's surface overall (a bright organ: the
   * intensity falls outward), so that a bone's inner cortex or a neighbour's edge of the
   * opposite contrast does not capture it. Uses the diffused image: a raw Image, or an Image
   * Edge Map output with Keep Diffused on (without its Diffused array the test is off).
   */
  mmvtkParameterMacro(EdgePolarity, bool);
  vtkBooleanMacro(EdgePolarity, bool);
  ///@}
  ///@{
  /**
   * Capture range in world units (default 0: unlimited): edges are looked for only within
   * this distance of each vertex's initial position along its normal, so a surface that
   * starts near its structure cannot walk on to a neighbour's edge.
   */
  mmvtkParameterMacro(CaptureRange, double);
  ///@}
  ///@{
  /**
   * Rigidity (default 1, at least 1): the normal internal force continues the mean simplex
   * angle over this many rings of neighbours; larger is stiffer (smoother at a larger scale).
   */
  mmvtkParameterMacro(Rigidity, int);
  ///@}
  ///@{
  /**
   * Shape memory (default on): the internal force pulls each vertex back to its initial
   * metric parameters and height relative to its neighbours (Delingette; Gilles), so the model
   * keeps the input's shape (an atlas's) while it moves, instead of only being smoothed.
   */
  mmvtkParameterMacro(ShapeMemory, bool);
  vtkBooleanMacro(ShapeMemory, bool);
  ///@}
  ///@{

  ///@{
  /**
   * Edge prior (default 0: off; e.g. 0.8 voxel): the strength of an edge found along the normal is
   * weighted by a Gaussian of this width (in voxels of the image) centred on the vertex's
   * initial position, so that an atlas surface the image confirms is not pulled to a stronger
   * edge nearby; 0 = no prior.
   */
  mmvtkParameterMacro(EdgePrior, double);
  ///@}
  ///@{
  /**
   * Image force: Edge (0), the strongest edge of the right direction within SearchDistance;
   * Region (1, default), where the intensity crosses the midpoint between the levels
   * measured inside and outside the initial surface (RegionDepth), weighted by the local
   * contrast over the structure's noise (RegionContrast). Region needs the intensity (a raw
   * image, or Image Edge Map with KeepDiffused; given an edge map without it, the filter
   * warns and uses Edge).
   */
  virtual void SetImageForce(int value)
  {
    if (this->GetImageForce() != value)
    {
      this->Parameters.ImageForce = static_cast<mm::ImageForce>(value);
      this->Modified();
    }
  }
  virtual int GetImageForce() { return static_cast<int>(this->Parameters.ImageForce); }
  /// Region force: depth of the level windows, in voxels (default 2).
  mmvtkParameterMacro(RegionDepth, double);
  /// Region force: contrast over noise below which the image does not pull (default 1).
  mmvtkParameterMacro(RegionContrast, double);
  /// Region force: a transition within this many voxels of a vertex still at its start
  /// confirms the surface there, which then stays (default 0.7).
  mmvtkParameterMacro(ConfirmBand, double);
  /// Region force: every this many iterations before cooling (default 0: measured once; e.g.
  /// 10), the levels of the vertices that have moved more than half a voxel are measured again
  /// where they are, and kept where they show more contrast.
  mmvtkParameterMacro(RegionUpdate, int);
  /// Region force: how far, in voxels, the level windows may slide along the normal to see
  /// the edge whole when the start is off it (default 0: off; e.g. 1).
  mmvtkParameterMacro(RegionSlide, double);
  ///@}
  ///@{
  /**
   * Edge contrast (default 0: off; e.g. 2): an edge pulls only where it is stronger than this many
   * times the typical edge level around the initial surfaces (the median of the edge map along the
   * search lines: texture and noise), fully from twice that; 0 = every edge pulls.
   */
  mmvtkParameterMacro(EdgeContrast, double);
  ///@}
  ///@{
  /**
   * Dead band (default 0: off; e.g. 0.4 voxel): an edge found nearer than this along the normal
   * does not pull (a voxel staircase departs from a smooth edge by up to half a voxel).
   */
  mmvtkParameterMacro(DeadBand, double);
  ///@}
  ///@{
  /// Passes of neighbour averaging of the image force (default 0; Gilles' force smoothing).
  mmvtkParameterMacro(ForceSmoothing, int);
  ///@}
  ///@{
  /**
   * Step bound of the image force (default 0.3): per iteration the image moves a vertex by at
   * most this fraction of its mean distance to its neighbours (or the mesh's typical one, if
   * smaller). The whole step is at most 0.8 times the vertex's mean neighbour distance.
   */
  mmvtkParameterMacro(StepLimit, double);
  ///@}
  ///@{
  /**
   * Cooling (default 40): from this iteration on the step bound shrinks by 10 % per iteration,
   * so that every run comes to rest; 0 = never.
   */
  mmvtkParameterMacro(CoolingStart, int);
  ///@}
  ///@{
  /**
   * Collision and quality guard (default on): a move that would make two triangles of the
   * mesh's triangle dual cross (within a structure or between structures), or a triangle's
   * radius ratio fall below MinRadiusRatio, is undone (mmDualGuard.h).
   */
  mmvtkParameterMacro(CollisionGuard, bool);
  vtkBooleanMacro(CollisionGuard, bool);
  mmvtkParameterMacro(MinRadiusRatio, double);
  ///@}
  ///@{
  /**
   * Convergence (default 0.01): the run stops at the first iteration whose largest vertex
   * displacement is below this many voxels (the image's smallest spacing); 0 = run all
   * Iterations. Time steps after the stop repeat the converged mesh.
   */
  vtkSetMacro(Tolerance, double);
  vtkGetMacro(Tolerance, double);
  ///@}
  /// The iteration at which the run converged (-1: not, or not yet).
  int GetConvergedIteration();
  vtkSetMacro(CheckpointInterval, int);
  vtkGetMacro(CheckpointInterval, int);
  vtkSetMacro(BackgroundLabel, double);
  vtkGetMacro(BackgroundLabel, double);

  /// Iterations actually run since the cache was last cleared (for tests).
  vtkGetMacro(IterationsComputed, int);

protected:
  vtkMultiMaterialSimplexDeformation();
  ~vtkMultiMaterialSimplexDeformation() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Iterations = 100;
  double Tolerance = 0.01;
  int CheckpointInterval = 10;
  double BackgroundLabel = 0;
  int IterationsComputed = 0;
  /// Every parameter of the deformation, with its default (mmSimplexDeformation.h).
  mm::DeformationParameters Parameters;

private:
  vtkMultiMaterialSimplexDeformation(const vtkMultiMaterialSimplexDeformation&) = delete;
  void operator=(const vtkMultiMaterialSimplexDeformation&) = delete;
  struct Cache;
  std::unique_ptr<Cache> State;
  /// Output 1 (Convergence: per structure) and 2 (Mesh Statistics) up to the current step.
  // The steps of RequestData, in order (RequestData lists what each does).
  bool CheckProperties(vtkImageData* image);
  bool GatherIfStale(
    vtkPolyData*& input, vtkImageData* image, vtkMultiProcessController* controller);
  bool Prepare(vtkPolyData* input, vtkImageData* image, vtkMultiProcessController* controller);
  vtkSmartPointer<vtkImageData> EdgeImage(vtkImageData* image);
  bool ReadEdgeImage(vtkImageData* edgeImage);
  bool CheckOverlap(vtkPolyData* input, vtkImageData* edgeImage);
  void MakeDeformer(vtkMultiProcessController* controller);
  int RequestedStep(vtkInformation* request, vtkInformationVector* outputVector);
  bool Advance(int k, vtkMultiProcessController* controller);
  void RecordLabelMeans(const std::vector<double>& before);
  void WriteMesh(vtkPolyData* input, vtkPolyData* output);
  void WriteTables(vtkPolyData* input, vtkTable* table, vtkTable* meshTable);
  void ShareOutputs(vtkMultiProcessController* controller, vtkPolyData* output, vtkTable* table,
    vtkTable* meshTable);
};

#endif
