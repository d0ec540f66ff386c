// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file mmSimplexMeshDetail.h
 * @brief Private helpers shared by the simplex-mesh files (build, validate, convert, analyse):
 * which label slots of a vertex have a surface, the tangent-plane fit of the shape-preserving
 * placement, a face's predecessor/successor of a vertex, and the vertex placement itself.
 * Not part of the core's interface.
 */
#ifndef mmSimplexMeshDetail_h
#define mmSimplexMeshDetail_h

#include "mmSimplexMesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace mm
{
namespace detail
{
// A triangle as seen from label slot s: flipped for the second label so that every label's
// triangles are oriented outward from it.
// Slot s (0 or 1) of pair t holds a label with a surface: not the background, and not a
// repeat of slot 0.
inline bool IsLabelSlot(const int64_t* pairs, int64_t t, int s, int64_t background)
{
  const int64_t m = pairs[2 * t + s];
  return m != background && !(s == 1 && m == pairs[2 * t]);
}

// Regularisation of the tangent-plane least squares, relative to the number of planes: with
// all normals parallel (a flat region) the tangential position stays at the centroid.
constexpr double TangentPlaneLambda = 0.05;

/**
 * The shape-preserving position from k points with (unnormalised) normals: the least-squares
 * nearest point to their tangent planes, regularised toward the centroid c, averaged with c.
 * The move is clamped to the points' spread around c (an ill-conditioned system cannot throw
 * the vertex away).
 */
struct PlaneFit
{
  double A[6] = { 0, 0, 0, 0, 0, 0 }; // xx xy xz yy yz zz
  double B[3] = { 0, 0, 0 };
  double C[3] = { 0, 0, 0 };
  double Spread2 = 0;
  int K = 0;
  void AddPoint(const double p[3])
  {
    for (int d = 0; d < 3; ++d)
      this->C[d] += p[d];
    ++this->K;
  }
  void AddPlane(const double p[3], const double nIn[3])
  {
    const double len = std::sqrt(nIn[0] * nIn[0] + nIn[1] * nIn[1] + nIn[2] * nIn[2]);
    if (!(len > 0))
      return;
    const double n[3] = { nIn[0] / len, nIn[1] / len, nIn[2] / len };
    const double d = n[0] * p[0] + n[1] * p[1] + n[2] * p[2];
    this->A[0] += n[0] * n[0];
    this->A[1] += n[0] * n[1];
    this->A[2] += n[0] * n[2];
    this->A[3] += n[1] * n[1];
    this->A[4] += n[1] * n[2];
    this->A[5] += n[2] * n[2];
    for (int a = 0; a < 3; ++a)
      this->B[a] += n[a] * d;
  }
  void AddSpread(const double p[3], const double c[3])
  {
    const double d2 =
      (p[0] - c[0]) * (p[0] - c[0]) + (p[1] - c[1]) * (p[1] - c[1]) + (p[2] - c[2]) * (p[2] - c[2]);
    this->Spread2 = std::max(this->Spread2, d2);
  }
  void Centre(double c[3]) const
  {
    for (int d = 0; d < 3; ++d)
      c[d] = this->K ? this->C[d] / this->K : 0.0;
  }
  void Solve(const double c[3], double out[3]) const
  {
    const double lam = TangentPlaneLambda * std::max(1, this->K);
    const double a = this->A[0] + lam, b = this->A[1], cc = this->A[2], d = this->A[3] + lam,
                 e = this->A[4], f = this->A[5] + lam;
    // Right-hand side relative to c: A (x - c) = B - A c (regularisation term vanishes).
    const double r[3] = { this->B[0] - (this->A[0] * c[0] + b * c[1] + cc * c[2]),
      this->B[1] - (b * c[0] + this->A[3] * c[1] + e * c[2]),
      this->B[2] - (cc * c[0] + e * c[1] + this->A[5] * c[2]) };
    const double det = a * (d * f - e * e) - b * (b * f - e * cc) + cc * (b * e - d * cc);
    double x[3] = { 0, 0, 0 };
    if (det > 0)
    {
      x[0] =
        (r[0] * (d * f - e * e) - b * (r[1] * f - e * r[2]) + cc * (r[1] * e - d * r[2])) / det;
      x[1] =
        (a * (r[1] * f - e * r[2]) - r[0] * (b * f - e * cc) + cc * (b * r[2] - r[1] * cc)) / det;
      x[2] =
        (a * (d * r[2] - r[1] * e) - b * (b * r[2] - r[1] * cc) + r[0] * (b * e - d * cc)) / det;
    }
    double len2 = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
    // Average with the centroid, clamp to the spread.
    double s = 0.5;
    if (0.25 * len2 > this->Spread2 && len2 > 0)
    {
      s = std::sqrt(this->Spread2 / len2);
    }
    for (int k = 0; k < 3; ++k)
      out[k] = c[k] + s * x[k];
  }
};

inline void Cross(const double a[3], const double b[3], const double c[3], double n[3])
{
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  n[0] = u[1] * v[2] - u[2] * v[1];
  n[1] = u[2] * v[0] - u[0] * v[2];
  n[2] = u[0] * v[1] - u[1] * v[0];
}

inline std::array<int64_t, 3> Oriented(const int64_t* tris, int64_t t, int s)
{
  const int64_t* v = tris + 3 * t;
  return s == 0 ? std::array<int64_t, 3>{ v[0], v[1], v[2] }
                : std::array<int64_t, 3>{ v[0], v[2], v[1] };
}

// Predecessor and successor of t in face f, in the orientation of label m (counter-clockwise
// seen from outside m; a shared face is stored in its first label's orientation).
inline bool PredSucc(
  const SimplexMesh& mesh, int64_t f, int64_t t, int64_t m, int64_t& pred, int64_t& succ)
{
  const int64_t b = mesh.FaceOffsets[f], e = mesh.FaceOffsets[f + 1];
  for (int64_t i = b; i < e; ++i)
  {
    if (mesh.FaceVerts[i] == t)
    {
      pred = mesh.FaceVerts[i > b ? i - 1 : e - 1];
      succ = mesh.FaceVerts[i + 1 < e ? i + 1 : b];
      if (mesh.FacePairs[2 * f] != m)
        std::swap(pred, succ);
      return true;
    }
  }
  return false;
}

/**
 * Every simplex vertex's position from the triangles around it (the placement of
 * PlaceSimplexVertices), written to outPoints. `table` is the mesh's VertexFaceTable, or null
 * to build it here. Defined in mmSimplexBuild.cxx.
 */
void PlaceVertices(const SimplexMesh& mesh, const double* points, const int64_t* tris,
  SimplexPlacement placement, double* outPoints, const std::vector<int64_t>* table);
}
}

#endif
