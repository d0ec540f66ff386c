// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file mmSimplexDeformation.h
 * @brief Multi-material simplex deformation toward image edges (Delingette's model, per
 * sub-mesh, shared vertices averaged every iteration).
 *
 * For every vertex P and every label m it belongs to, with its 3 neighbours P1, P2, P3 in m's
 * sub-mesh (counter-clockwise seen from outside m), C their centroid, n the unit normal of
 * their plane and r the radius of their circumcircle:
 * - internal force F_int = C + psi* r n - P: the tangential part pulls P to metric parameters
 *   1/3 (over C); the normal part restores the mean normalised height psi* = mean of
 *   psi = (P - C).n / r over P and its neighbours (Rigidity 1: curvature continuity), so a
 *   sphere feels no shrinking force;
 * - external force F_ext = s* n, where s* in [-SearchDistance, +SearchDistance] (world units)
 *   maximises the edge magnitude sampled along the normal (trilinear, world coordinates)
 *   (ImageForce::Edge), or is where the intensity crosses the vertex's threshold between its
 *   inside and outside levels, weighted by their contrast (ImageForce::Region).
 * Update: P(t+1) = P(t) + (1 - Gamma) (P(t) - P(t-1)) + Alpha F_int + Beta F_ext, computed per
 * label; a vertex on two labels (an interface) then gets the average of its two copies, so
 * shared vertices coincide exactly after every iteration.
 */
#ifndef mmSimplexDeformation_h
#define mmSimplexDeformation_h

#include "mmDualGuard.h"
#include "mmSimplexMesh.h"

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <vector>

namespace mm
{
/// A scalar image sampled in world coordinates (point data, x fastest).
struct WorldImage
{
  const double* Values = nullptr;
  int Dims[3] = { 0, 0, 0 };
  double Origin[3] = { 0, 0, 0 };
  double Spacing[3] = { 1, 1, 1 };
  double Direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  /// Trilinear value at world point x; 0 outside the grid.
  double Sample(const double x[3]) const;
};

/// What the image force pulls a vertex to along its normal.
enum class ImageForce
{
  /// The strongest edge of the right direction within SearchDistance (Delingette, ITK).
  Edge = 0,
  /// Where the intensity crosses the midpoint between the vertex's inside and outside levels
  /// (measured once, from the initial surface: medians over D / 2 .. D inside and outside,
  /// D = RegionDepth or half the region's extent along the normal if nearer, averaged over the
  /// neighbourhood), weighted by the local contrast over the structure's noise. Texture and weak
  /// edges do not pull; a surface that sits on its intensity transition stays.
  Region = 1
};

/**
 * The deformation's parameters. The names, defaults and units are those of the Multi-Material
 * Simplex Deformation filter's properties (XML/MultiMaterialSimplexDeformation.xml): the filter
 * holds one of these and passes it on unchanged. Distances marked (voxels) are in units of the
 * edge image's mean spacing (Clearance: its smallest spacing); SimplexDeformer turns them into
 * world units. Without an image a voxel is one world unit.
 */
struct DeformationParameters
{
  // ---- The model -----------------------------------------------------------------------------
  double Alpha = 0.3; ///< internal force weight
  double Beta = 0.5;  ///< image (external) force weight
  double Gamma = 0.5; ///< damping: 1 = no inertia
  /// Size of the neighbourhood (rings) whose mean simplex angle the normal force continues:
  /// 1 (default) the three neighbours; larger is stiffer.
  int Rigidity = 1;
  /// Shape memory (Delingette; Gilles' height-based memory): the internal force pulls each
  /// vertex to its initial metric parameters and normalised height relative to its
  /// neighbours, so the model keeps its initial shape (an atlas's) instead of only smoothing.
  bool ShapeMemory = true;

  // ---- The image force -----------------------------------------------------------------------
  mm::ImageForce ImageForce = mm::ImageForce::Region;
  /// World units along the normal, each way; 0: two mean spacings.
  double SearchDistance = 0;
  int SearchSamples = 20; ///< samples each way
  /// Gradient-direction test: accept only edges whose intensity falls (or rises) outward as it
  /// does for the material overall (needs the intensity image).
  bool EdgePolarity = true;
  /// If > 0: edges are looked for only within this distance (world units, along the normal)
  /// of the vertex's initial position, so the surface cannot walk from edge to edge.
  double CaptureRange = 0;
  /// Width (voxels, one standard deviation) of the prior on an edge's offset from the vertex's
  /// initial position; 0: none.
  double EdgePrior = 0;
  /// Edges weaker than this many times the typical edge level near the surfaces are ignored;
  /// 0: all count.
  double EdgeContrast = 0;
  /// Edges nearer than this (voxels) along the normal do not pull.
  double DeadBand = 0;
  /// Passes of neighbour averaging of the image force (Gilles).
  int ForceSmoothing = 0;
  /// Region force: depth (voxels) of the inside and outside level windows.
  double RegionDepth = 2;
  /// Region force: contrasts below this many times the structure's noise pull with weight 0,
  /// twice as high with weight 1.
  double RegionContrast = 1;
  /// Region force: a transition found nearer than this (voxels) to a vertex still at its start
  /// confirms the surface there (no pull); 0: off.
  double ConfirmBand = 0.7;
  /// Region force: every this many iterations before cooling starts, the levels of the vertices
  /// that have left their start by more than RegionMoved (voxels) are measured again where
  /// they are, and kept where they show more contrast than those in force (a window placed
  /// from a start that is off the edge straddles it: its level is biased toward the other side,
  /// its contrast lower); 0: measured once.
  int RegionUpdate = 0;
  /// Region force: how far (voxels) the level windows may slide along the normal, each way,
  /// when the levels are measured. A start off the edge places the windows across it (one level
  /// biased toward the other side, the surface stopping short); slid to where they show the
  /// most contrast, they see the edge whole. Slid levels replace the vertex's own only where
  /// those show more contrast than the structure's noise and the slid ones more still by twice
  /// the noise, so a start on the edge, or a border with no contrast, keeps its own. 0: off.
  double RegionSlide = 0;

  // ---- Time stepping -------------------------------------------------------------------------
  /// Step bound of the image force: its share of a vertex's move is at most this fraction of
  /// the smaller of the vertex's mean distance to its neighbours and the mesh's typical one
  /// (so the model advances evenly and no setting can make it explode). The internal force is
  /// bounded only by the whole step's bound: 0.8 x the vertex's mean neighbour distance.
  double StepLimit = 0.3;
  /// Cooling: from this iteration on (0: never) the step bound shrinks by CoolingRate per
  /// iteration, so every run comes to rest (an annealing schedule, as Gilles' alpha scheduling).
  int CoolingStart = 40;

  // ---- Collisions ----------------------------------------------------------------------------
  /// Collision and quality guard on the triangle dual (mmDualGuard.h): moves that would make
  /// two triangles cross, or a triangle's radius ratio fall below MinRadiusRatio, are undone.
  bool CollisionGuard = true;
  double MinRadiusRatio = 0.1;

  // ---- The core's own (no property) ----------------------------------------------------------
  int RegionSmoothing = 3;  ///< region force: neighbourhood averaging passes of the levels
  double RegionMoved = 0.5; ///< region force: see RegionUpdate (voxels)
  double CoolingRate = 0.9; ///< see CoolingStart
  double Clearance = 1e-3;  ///< between triangles that share no corner (smallest spacings)
};

struct IterationStatistics
{
  double MeanDisplacement = 0, MaxDisplacement = 0, MeanInternal = 0, MeanExternal = 0;
  int64_t PutBack = 0;    ///< vertices whose move the guard undid
  int64_t Collisions = 0; ///< failing tests the guard found before undoing them
};

class SimplexDeformer
{
public:
  /// `intensity` (optional): the (diffused) image whose gradient direction the edge test uses.
  SimplexDeformer(const SimplexMesh& mesh, const WorldImage* edges, const DeformationParameters& p,
    const WorldImage* intensity = nullptr);
  ~SimplexDeformer();
  /// Per label slot of each vertex: +1 if its material is brighter than its outside, -1 if
  /// darker, 0 if the test is off (2 per vertex).
  const std::vector<signed char>& Polarities() const { return this->Polarity; }
  /// One iteration; returns its statistics.
  IterationStatistics Step();
  /**
   * Distributed iterations: Step() computes the new positions (and force norms) of vertices
   * [begin, end) only, then calls exchange(values), where values holds 5 doubles per vertex
   * (x, y, z, |F_int|, |F_ext|) of which [5 begin, 5 end) are this process's; exchange must
   * fill in the rest (every process's range), e.g. with an all-gather. Every process then holds
   * the same state, bit for bit what one process computes alone. Empty exchange: all vertices.
   */
  using Exchange = std::function<void(std::vector<double>& values)>;
  void SetPartition(int64_t begin, int64_t end, Exchange exchange);
  const std::vector<double>& Points() const { return this->P; }
  /// Restart from given current and previous positions after `iteration` iterations (e.g. a
  /// cached time step).
  void SetState(
    const std::vector<double>& current, const std::vector<double>& previous, int iteration);
  /// Iterations done (0 at the start).
  int Iteration() const { return this->Done; }
  /// The guard (nullptr when off or when the mesh has no triangle dual).
  DualGuard* Guard() const { return this->Guarding.get(); }
  const std::vector<double>& Previous() const { return this->Prev; }
  /// Outward unit normal of vertex v in the sub-mesh of its label slot s.
  void Normal(int64_t v, int s, double n[3]) const;

private:
  const SimplexMesh& Mesh;
  const WorldImage* Edges;
  const WorldImage* Intensity;
  DeformationParameters Params; ///< as given, with every distance in world units
  std::vector<signed char> Polarity;
  /// Shape memory per (vertex, slot): initial metric parameters eps1..3 and height psi.
  std::vector<double> Memory;
  /// Per-iteration buffers, kept between iterations (fresh pages cost a fault each).
  struct Buffers;
  std::unique_ptr<Buffers> Work;
  /// The edge map (and intensity) as floats, interleaved, sampled along lines in index space.
  std::vector<float> Field;
  int FieldComponents = 0;
  int Stride = 1; ///< coarse search stride (samples)
  double ToIndex[9];
  std::vector<double> P, Prev;
  std::vector<int64_t> Ordered; ///< 6 per vertex: neighbours per slot, counter-clockwise outside
  int64_t Begin = 0, End = -1;  ///< the vertices this process updates (End < 0: all)
  Exchange Share;
  std::unique_ptr<DualGuard> Guarding;
  int Done = 0;
  double TypicalEdge = 0; ///< mean initial distance of a vertex to its neighbours
  /// Region force per (vertex, slot): the intensity threshold, the sign of inside - outside
  /// and the contrast weight in [0, 1].
  std::vector<double> Threshold, RegionWeight, Contrast;
  std::vector<signed char> RegionSign;
  int RegionSteps = 1; ///< samples each way of the region force's march
  void MeasureLevels();
  /// MeasureLevels' samples: per (vertex, slot) the inside and outside levels, whether measured,
  /// the slid windows' levels and contrast (3 each), and per label every inside sample.
  struct InitialLevels
  {
    std::vector<double> In, Out, Slid;
    std::vector<unsigned char> Has;
    std::map<int64_t, std::vector<double>> Inside;
  };
  InitialLevels SampleInitialLevels() const;
  /// The levels' thresholds, contrasts, signs and weights from the measured levels and the
  /// labels' noise.
  void SetLevels(const InitialLevels& levels, const std::map<int64_t, double>& noise);
  /// Medians of the level windows of vertex v shifted by t along its normal n, inside
  /// (t - da .. t - da / 2) and outside (t + db / 2 .. t + db), into a and b (LevelSamples
  /// each); their contrast, or -1 if a window is empty.
  double WindowLevels(
    int64_t v, const double n[3], double t, double da, double db, double* a, double* b) const;
  /// The inside and outside levels and their contrast (levels[0..2]) of the windows of vertex v
  /// slid by up to RegionSlide: the shift nearest to 0 whose contrast is within 90 % of the
  /// most (own: the contrast of the vertex's own windows; a contrast of -1 if they win);
  /// inward / outward: the extents of the regions on either side.
  void SlideLevels(int64_t v, const double n[3], double inward, double outward, double own,
    std::vector<double>& contrast, double levels[3]) const;
  /// The levels measured again at iteration Done for the vertices that moved (RegionUpdate);
  /// each set is kept by iteration, so that SetState restarts with the levels then in force.
  void UpdateLevels();
  struct Levels
  {
    std::vector<double> Threshold, Weight, Contrast;
    std::vector<signed char> Sign;
  };
  std::map<int, Levels> LevelHistory;
  /// Index-space coordinates of world point x, and the line x + k h n as c0 + k dc.
  void IndexOf(const double x[3], double c[3]) const;
  void IndexLine(const double x[3], const double n[3], double h, double c0[3], double dc[3]) const;
  /// The region force's offset along the normal n from position x (world units) and its
  /// weight w.
  double RegionOffset(int64_t v, int s, const double x[3], const double n[3], double& w) const;
  double Noise = 0; ///< median edge value along the initial search lines
  /// Neighbourhood mean per (vertex, label slot) over vertices [first, last).
  void RingMean(
    const std::vector<double>& in, std::vector<double>& out, int64_t first, int64_t last) const;
  // The set-up steps of the constructor, in order.
  void SetUpGuard();
  void OrderAllNeighbours();
  void MeasureTypicalEdge();
  void RememberShape();
  void SampleField();
  void MeasureNoise();
  void MeasurePolarity();
  // The passes of Step, in order (Step lists what each does).
  void RefreshLevels();
  void ComputeFrames();
  void ReferenceHeights();
  void ComputeForces(int64_t first, int64_t last);
  double InternalForce(int64_t v, int s, double f[3]) const;
  double RegionPull(int64_t v, int s, const double n[3], double offset) const;
  void SmoothImageForce(int64_t first, int64_t last);
  void UpdatePositions(int64_t first, int64_t last, double cooling);
  void ShareUpdate(int64_t first, int64_t last);
  IterationStatistics Finish();
};
}

#endif
