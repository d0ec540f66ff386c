// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file mmSimplexTopology.h
 * @brief Delingette's topology operators TO1-TO4 on multi-material 2-simplex meshes.
 *
 * The editor holds one face list per label (a shared interface face is two twin faces, one per
 * label, with the same vertices in opposite order) and applies every operator in each
 * sub-mesh that holds its target, so shared faces and edges stay shared.
 *
 * - TO1 (edge removal): the edge's two vertices are deleted, each one's other two neighbours
 *   joined; the edge's two faces merge, the two faces at its ends lose a vertex.
 *   V-2, E-3, F-1 per sub-mesh.
 * - TO2 (face split, the inverse): a new vertex on each of two edges of a face, joined by a new
 *   edge; the face splits in two, the faces across the cut edges gain a vertex. V+2, E+3, F+1.
 * - TO3 (handle or bridge): two faces of k vertices are deleted with their vertices; their k
 *   outer neighbours are joined pairwise (the second ring in the opposite sense, the rotation
 *   with the shortest new edges); the faces around them merge pairwise. V-2k, E-3k, F-(k+2):
 *   genus +1, or two components joined.
 * - TO4 (cut, the inverse): a ring of k faces around a tube, consecutive ones sharing one edge,
 *   those k edges vertex-disjoint; the edges are deleted and each side capped with a new
 *   k-sided face. V+2k, E+3k, F+(k+2): genus -1, or a component split.
 *
 * New vertices: TO2 A = (p1 + p2 + (p3 + p4)/2) / 3 on cut edge p1p2 (B likewise); TO4 one
 * third along each cut edge from its end. Every face keeps the triangle-mesh vertex it is dual
 * to (FaceSource); merged faces keep one, split halves and caps get new ones, so the triangle
 * inverse stays a valid multi-material mesh.
 *
 * An illegal target is refused with the reason and nothing changed: not adjacent; a face
 * would fall below 3 sides; the target's vertices, edges or faces do not belong to the same
 * materials (a junction the operation would break); unequal sizes for TO3; not a valid ring
 * for TO4; or any other result that would not be a valid 2-simplex mesh (each operation is
 * checked locally and rolled back if it is not); or, with SetCheckEveryOperation, a result
 * whose triangle dual would cross or degenerate.
 */
#ifndef mmSimplexTopology_h
#define mmSimplexTopology_h

#include "mmSimplexMesh.h"

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

namespace mm
{
class SimplexEditor
{
public:
  explicit SimplexEditor(const SimplexMesh& mesh);

  /// The edited mesh, compacted: live vertices in order (new ones last), shared faces once.
  SimplexMesh Mesh() const;

  /// Editor face of a face of the mesh given to the constructor (its first label's face).
  int64_t EditorFace(int64_t meshFace) const { return this->MeshToEditor[meshFace]; }
  int64_t NumberOfEditorFaces() const { return static_cast<int64_t>(this->FV.size()); }
  int64_t NumberOfEditorVertices() const { return static_cast<int64_t>(this->VAlive.size()); }
  bool FaceAlive(int64_t f) const { return this->FAlive[f] != 0; }
  bool VertexAlive(int64_t v) const { return this->VAlive[v] != 0; }
  const std::vector<int64_t>& FaceVertices(int64_t f) const { return this->FV[f]; }
  int64_t FaceLabel(int64_t f) const { return this->FL[f]; }
  /// The foreground labels of vertex v, sorted.
  std::vector<int64_t> LabelSet(int64_t v) const;
  /// The twin of a shared face (the other label's face on the same vertices), or -1.
  int64_t Twin(int64_t f) const;
  /// The other face of f's label across its edge (u, w), or -1.
  int64_t FaceAcross(int64_t f, int64_t u, int64_t w) const;
  /// Face area (fan from the vertex centroid) and centre.
  double FaceArea(int64_t f, double centre[3] = nullptr) const;

  /// TO1 on the edge (u, w) (editor vertex ids), or on the one edge two faces share.
  std::string TO1Edge(int64_t u, int64_t w);
  std::string TO1(int64_t faceA, int64_t faceB);
  /// TO2 on a face; edges are indices i (edge from vertex i to i+1 of the face's cycle); -1, -1
  /// chooses the cut that halves the face most evenly (vertex counts, then shortest cut).
  std::string TO2(int64_t face, int edge1 = -1, int edge2 = -1);
  /// ring (optional) receives the merged faces around the new tube, in cyclic order: a valid
  /// TO4 ring that undoes the operation.
  std::string TO3(int64_t faceA, int64_t faceB, std::vector<int64_t>* ring = nullptr);
  std::string TO4(const std::vector<int64_t>& ring);
  /**
   * Exchange (the dual of an edge flip; equivalent to TO1 then TO2 with another cut): the
   * edge (u, w) between faces A and B turns to lie between the faces C and D at its ends, so A
   * and B lose a side and C and D gain one; counts and topology unchanged. Used by resolution
   * control to make cells more uniform (toward 6 sides).
   */
  std::string Exchange(int64_t u, int64_t w);

  /**
   * Check every operation's result exactly before it commits (off by default): the mesh is
   * converted to triangles (RoundTripFaults) and an operation that adds a crossing pair, a
   * zero-area triangle or coincident vertices is refused and rolled back ("it would make
   * triangles of the triangle dual cross or degenerate"). Costs a whole conversion and check
   * per operation: for interactive edits (Simplex Topology Operator) and tests, not for
   * ControlResolution's thousands of operations.
   */
  void SetCheckEveryOperation(bool on);
  /**
   * Keep the triangle dual with Centroid placement (each triangle vertex at the centroid of its
   * faces' vertices, as Simplex Mesh To Triangles places them for a mesh marked
   * GuardedPlacement = 0) and refuse an operation that would make one of the triangles it
   * changes cross another triangle, degenerate, or put a vertex where another one is (exact
   * tests against the nearby triangles of a grid; "it would make triangles of the triangle dual
   * cross or degenerate"). Local, so resolution control can afford it. Off by default.
   */
  void SetGuardCrossings(bool on);

private:
  struct Saved
  {
    std::vector<std::pair<int64_t, std::vector<int64_t>>> Faces;   // id, old vertices
    std::vector<std::array<int64_t, 4>> FaceMeta;                  // id, label, source, alive
    std::vector<std::pair<int64_t, std::array<int64_t, 7>>> Verts; // id, VF[6], alive
    std::vector<std::pair<int64_t, std::vector<int64_t>>> Sources;
    size_t NumVerts = 0, NumFaces = 0, NumSources = 0;
    std::vector<int64_t> TouchedFaces, TouchedVerts;
  };
  int Slot(int64_t v, int64_t m) const;
  int Labels(int64_t v, int64_t out[2]) const;
  std::vector<int64_t> FaceLabelSet(int64_t f, std::vector<int64_t>& faces) const;
  bool Adjacent(int64_t u, int64_t w, int64_t m) const;
  bool EdgeStar(int64_t u, int64_t w, int64_t m, int64_t star[4]) const;
  bool EdgeFaces(int64_t u, int64_t w, int64_t m, int64_t& uw, int64_t& wu) const;
  std::vector<int64_t> OutsideLabels(int64_t source, const std::vector<int64_t>& labels) const;

  // Each operator TOk is "can TOk here?" (CanTOk: the refusal reason, empty when it can, and
  // the plan of the edit) followed by the edit in one transaction (ApplyTOk).
  struct TO2Plan
  {
    std::vector<int64_t> Faces, Labels, C; // the face in each material, their labels, its cycle
    int Edge1 = 0;                         // the first cut edge's position in C
    int64_t E[2][2];                       // the cut edges
    int KeepSide = 0;                      // the half that keeps the face's triangle vertex
    int64_t Pairs[2][2];                   // the new vertices' label pairs
  };
  std::string CanTO2(int64_t face, int edge1, int edge2, TO2Plan& plan) const;
  void EvenestCut(const std::vector<int64_t>& C, int& edge1, int& edge2) const;
  std::string ApplyTO2(const TO2Plan& plan);
  struct TO3Merge
  {
    int64_t G, H;               // G keeps the merged cycle Verts, H goes
    std::vector<int64_t> Verts; //
    int64_t Source;             // the merged face's triangle vertex
  };
  struct TO3Plan
  {
    std::vector<int64_t> FacesA, FacesB, Labels, A, B;
    int Best = 0; // the rotation pairing A's vertices with B's
    std::vector<TO3Merge> Merges;
  };
  std::string CanTO3(int64_t faceA, int64_t faceB, TO3Plan& plan) const;
  int64_t OuterNeighbour(int64_t v, const std::vector<int64_t>& ring, int64_t m) const;
  std::string TO3Rotation(int64_t m0, TO3Plan& plan) const;
  int64_t TO3Partner(const TO3Plan& plan, int64_t a) const;
  std::string TO3Merges(int64_t faceB, TO3Plan& plan) const;
  std::string ApplyTO3(const TO3Plan& plan, std::vector<int64_t>* ring);
  struct TO4Plan
  {
    std::vector<int64_t> Ring, Labels, S, T;     // cut edge i runs S[i] -> T[i]
    std::vector<std::vector<int64_t>> RingFaces; // per ring face, its face in each material
    std::vector<int> KeepSide;
  };
  struct TO4Cut
  {
    std::vector<int64_t> X, Y, HalfSource; // per cut edge: new vertices, new halves' source
    int64_t CapSource[2];
  };
  std::string CanTO4(const std::vector<int64_t>& ring, TO4Plan& plan) const;
  std::string TO4CutEdges(TO4Plan& plan) const;
  int TO4SideOf(const TO4Plan& plan, int64_t v) const;
  std::string TO4Sides(TO4Plan& plan) const;
  bool TO4Pair(const TO4Plan& plan, int64_t v, int64_t out[2]) const;
  std::string ApplyTO4(const TO4Plan& plan);
  std::string TO4CutMaterial(const TO4Plan& plan, const TO4Cut& cut, int64_t m);

  void Begin();
  void SaveFace(int64_t f);
  void SaveVertex(int64_t v);
  void SaveSource(int64_t s);
  void SetFace(int64_t f, std::vector<int64_t> verts);
  void KillFace(int64_t f);
  int64_t NewFace(std::vector<int64_t> verts, int64_t label, int64_t source);
  void SetSource(int64_t f, int64_t source);
  int64_t NewSource();
  int64_t NewVertex(const double p[3], const int64_t pair[2]);
  void KillVertex(int64_t v);
  std::string Commit(); // refresh vertex faces, check locally; roll back on failure
  std::string RefreshVertexFaces();
  std::string CheckTouchedFaces();
  std::string CheckTouchedVertices();
  void Rollback();
  void EndTransaction(); // forget the saved state

  int64_t Background = 0;
  std::vector<double> P;
  std::vector<int64_t> Pair, VF;
  std::vector<char> VAlive;
  std::vector<std::vector<int64_t>> FV;
  std::vector<int64_t> FL, FS;
  std::vector<char> FAlive;
  std::vector<std::vector<int64_t>> SourceFaces;
  std::vector<int64_t> MeshToEditor;
  Saved Tx;
  std::vector<char> FaceSaved, VertSaved, SourceSaved;
  bool CheckEvery = false;
  int64_t Faults = 0; // the round trip's faults of the last committed state (CheckEvery)
  // The local guard (SetGuardCrossings): the centroid of every source, and a grid of the
  // triangles (simplex vertices) by their bounding boxes (stale entries are skipped).
  bool GuardCrossings = false;
  std::vector<double> SourcePoints;
  double CellSize = 1;
  std::unordered_map<int64_t, std::vector<int64_t>> TriangleCells;
  std::vector<std::array<double, 6>> TriangleBoxes; // per simplex vertex, where it is filed
  std::vector<char> Filed;
  int64_t CellKey(int64_t i, int64_t j, int64_t k) const
  {
    return ((i + (int64_t(1) << 20)) << 42) | ((j + (int64_t(1) << 20)) << 21) |
      (k + (int64_t(1) << 20));
  }
  void CellRange(const double* box, int64_t lo[3], int64_t hi[3]) const;
  void SourceCentroid(int64_t s, double out[3]) const;
  bool DualTriangle(int64_t v, int64_t out[3]) const;
  void InsertTriangle(int64_t v, const double* box);
  std::string CheckDualCrossings();
  std::string TestChanged(const std::vector<int64_t>& changed, int64_t changedMark,
    std::vector<std::pair<int64_t, std::array<double, 6>>>& accepted);
  std::vector<int64_t> Stamp; // per simplex vertex: the last check that visited it
  int64_t StampCount = 0;
};

/**
 * The faults of the editor's mesh converted to triangles (SimplexMeshToTriangles, shape
 * preserving, as Simplex Mesh To Triangles converts an edited mesh): crossing triangle pairs,
 * zero-area triangles and coincident vertices, found exactly (mmIntersections.h). `where`, if
 * given, receives the centroids of the triangles involved.
 */
int64_t RoundTripFaults(const SimplexEditor& editor,
  std::vector<std::array<double, 3>>* where = nullptr,
  SimplexPlacement placement = SimplexPlacement::ShapePreserving);

}

#endif
