// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file mmExactPredicates.h
 * @brief Exact signs of the 2D and 3D orientation determinants of double coordinates, and the
 * exact closed intersection tests built on them (segment-triangle, triangle-triangle).
 *
 * Each orientation is first evaluated in floating point and accepted when its magnitude exceeds
 * a bound on the rounding error (Shewchuk 1997, "Adaptive precision floating-point arithmetic
 * and fast robust geometric predicates": the bounds (3 + 16 eps) eps and (7 + 56 eps) eps times
 * the permanent). Otherwise it is computed exactly with floating-point expansions (sums of
 * non-overlapping doubles; TwoSum, and TwoProduct through fma), whose sign is the sign of the
 * largest component. Coordinates are assumed far from overflow and underflow (|x| < 1e100 and
 * differences either 0 or above 1e-100), which holds for meshes in world units.
 */
#ifndef mmExactPredicates_h
#define mmExactPredicates_h

#include <cmath>
#include <vector>

namespace mm
{
namespace exact
{
/// An exact sum of doubles, non-overlapping, by increasing magnitude (zeros allowed).
using Expansion = std::vector<double>;

inline void TwoSum(double a, double b, double& x, double& y)
{
  x = a + b;
  const double bv = x - a;
  const double av = x - bv;
  y = (a - av) + (b - bv);
}

inline void TwoProduct(double a, double b, double& x, double& y)
{
  x = a * b;
  y = std::fma(a, b, -x);
}

/// e + b.
inline Expansion Grow(const Expansion& e, double b)
{
  Expansion h;
  h.reserve(e.size() + 1);
  double q = b;
  for (double c : e)
  {
    double s, t;
    TwoSum(q, c, s, t);
    if (t != 0)
      h.push_back(t);
    q = s;
  }
  h.push_back(q);
  return h;
}

/// e + f.
inline Expansion Sum(Expansion e, const Expansion& f)
{
  for (double c : f)
    e = Grow(e, c);
  return e;
}

/// e * b.
inline Expansion Scale(const Expansion& e, double b)
{
  Expansion h;
  for (double c : e)
  {
    double p, q;
    TwoProduct(c, b, p, q);
    h = Grow(Grow(h, q), p);
  }
  return h;
}

/// e * f.
inline Expansion Product(const Expansion& e, const Expansion& f)
{
  Expansion h;
  for (double c : f)
    h = Sum(h, Scale(e, c));
  return h;
}

inline Expansion Difference(double a, double b)
{
  double x, y;
  TwoSum(a, -b, x, y);
  return y != 0 ? Expansion{ y, x } : Expansion{ x };
}

inline Expansion Negate(Expansion e)
{
  for (double& c : e)
    c = -c;
  return e;
}

inline int Sign(const Expansion& e)
{
  for (auto it = e.rbegin(); it != e.rend(); ++it)
    if (*it != 0)
      return *it > 0 ? 1 : -1;
  return 0;
}

/// Sign of (ax - cx)(by - cy) - (ay - cy)(bx - cx): > 0 if a, b, c turn counter-clockwise.
inline int Orient2D(const double a[2], const double b[2], const double c[2])
{
  const double l = (a[0] - c[0]) * (b[1] - c[1]), r = (a[1] - c[1]) * (b[0] - c[0]);
  const double det = l - r;
  const double bound = 3.3306690738754716e-16 * (std::fabs(l) + std::fabs(r));
  if (det > bound || -det > bound)
    return det > 0 ? 1 : -1;
  const Expansion e = Sum(Product(Difference(a[0], c[0]), Difference(b[1], c[1])),
    Negate(Product(Difference(a[1], c[1]), Difference(b[0], c[0]))));
  return Sign(e);
}

/// Whether the plain floating-point evaluation of Orient3D's determinant has no rounding
/// error at all (every difference, product and sum exact), so its sign is exact.
inline bool ExactInDouble(
  const double a[3], const double b[3], const double c[3], const double d[3])
{
  double e = 0, x, y;
  double D[9];
  for (int i = 0; i < 3; ++i)
  {
    const double* p = i == 0 ? a : (i == 1 ? b : c);
    for (int k = 0; k < 3; ++k)
    {
      TwoSum(p[k], -d[k], x, y);
      D[3 * i + k] = x;
      e = std::fabs(y) > e ? std::fabs(y) : e;
    }
  }
  if (e != 0)
    return false;
  // Minors (by cz - bz cy), (cy az - cz ay), (ay bz - az by), then the sum of the products.
  const int m[3][4] = { { 4, 8, 5, 7 }, { 7, 2, 8, 1 }, { 1, 5, 2, 4 } };
  double sum = 0;
  for (int r = 0; r < 3; ++r)
  {
    double p1, q1, p2, q2, minor, q3, p4, q4, s, q5;
    TwoProduct(D[m[r][0]], D[m[r][1]], p1, q1);
    TwoProduct(D[m[r][2]], D[m[r][3]], p2, q2);
    TwoSum(p1, -p2, minor, q3);
    TwoProduct(D[3 * r], minor, p4, q4);
    TwoSum(sum, p4, s, q5);
    if (q1 != 0 || q2 != 0 || q3 != 0 || q4 != 0 || q5 != 0)
      return false;
    sum = s;
  }
  return true;
}

/// Sign of the determinant of (a - d, b - d, c - d): > 0 if d lies below the plane of a, b, c
/// (a, b, c counter-clockwise seen from above), as Shewchuk's orient3d.
inline int Orient3D(const double a[3], const double b[3], const double c[3], const double d[3])
{
  const double adx = a[0] - d[0], ady = a[1] - d[1], adz = a[2] - d[2];
  const double bdx = b[0] - d[0], bdy = b[1] - d[1], bdz = b[2] - d[2];
  const double cdx = c[0] - d[0], cdy = c[1] - d[1], cdz = c[2] - d[2];
  const double det =
    adx * (bdy * cdz - bdz * cdy) + bdx * (cdy * adz - cdz * ady) + cdx * (ady * bdz - adz * bdy);
  const double permanent = std::fabs(adx) * (std::fabs(bdy * cdz) + std::fabs(bdz * cdy)) +
    std::fabs(bdx) * (std::fabs(cdy * adz) + std::fabs(cdz * ady)) +
    std::fabs(cdx) * (std::fabs(ady * bdz) + std::fabs(adz * bdy));
  const double bound = 7.7715611723761027e-16 * permanent;
  if (det > bound || -det > bound)
    return det > 0 ? 1 : -1;
  // Often (coplanar corners of a staircase) every operation above was exact: then so is det.
  if (ExactInDouble(a, b, c, d))
    return det > 0 ? 1 : (det < 0 ? -1 : 0);
  const Expansion ax = Difference(a[0], d[0]), ay = Difference(a[1], d[1]),
                  az = Difference(a[2], d[2]);
  const Expansion bx = Difference(b[0], d[0]), by = Difference(b[1], d[1]),
                  bz = Difference(b[2], d[2]);
  const Expansion cx = Difference(c[0], d[0]), cy = Difference(c[1], d[1]),
                  cz = Difference(c[2], d[2]);
  const Expansion m1 = Sum(Product(by, cz), Negate(Product(bz, cy)));
  const Expansion m2 = Sum(Product(cy, az), Negate(Product(cz, ay)));
  const Expansion m3 = Sum(Product(ay, bz), Negate(Product(az, by)));
  return Sign(Sum(Sum(Product(ax, m1), Product(bx, m2)), Product(cx, m3)));
}

/// The projection (dropped axis 0, 1 or 2) in which the triangle a, b, c is not degenerate,
/// and its 2D orientation there; -1 if the triangle is degenerate (collinear corners).
inline int Projection(const double a[3], const double b[3], const double c[3], int& orientation)
{
  for (int k = 0; k < 3; ++k)
  {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    const double pa[2] = { a[i], a[j] }, pb[2] = { b[i], b[j] }, pc[2] = { c[i], c[j] };
    orientation = Orient2D(pa, pb, pc);
    if (orientation != 0)
      return k;
  }
  return -1;
}

/// The triangle a, b, c is degenerate (its corners collinear, or two equal).
inline bool Degenerate(const double a[3], const double b[3], const double c[3])
{
  int o;
  return Projection(a, b, c, o) < 0;
}

namespace detail
{
inline void Project(const double p[3], int k, double out[2])
{
  out[0] = p[(k + 1) % 3];
  out[1] = p[(k + 2) % 3];
}

/// c on the closed segment a b, given a, b, c collinear.
inline bool Between(const double a[2], const double b[2], const double c[2])
{
  for (int i = 0; i < 2; ++i)
    if (c[i] < std::fmin(a[i], b[i]) || c[i] > std::fmax(a[i], b[i]))
      return false;
  return true;
}

/// The closed segments p q and a b meet (2D).
inline bool Segments(const double p[2], const double q[2], const double a[2], const double b[2])
{
  const int d1 = Orient2D(p, q, a), d2 = Orient2D(p, q, b);
  const int d3 = Orient2D(a, b, p), d4 = Orient2D(a, b, q);
  if (d1 * d2 < 0 && d3 * d4 < 0)
    return true;
  return (d1 == 0 && Between(p, q, a)) || (d2 == 0 && Between(p, q, b)) ||
    (d3 == 0 && Between(a, b, p)) || (d4 == 0 && Between(a, b, q));
}

/// p in the closed triangle a b c of orientation s (2D).
inline bool Inside(
  const double p[2], const double a[2], const double b[2], const double c[2], int s)
{
  return s * Orient2D(a, b, p) >= 0 && s * Orient2D(b, c, p) >= 0 && s * Orient2D(c, a, p) >= 0;
}
}

/**
 * The closed segment p q meets the closed, non-degenerate triangle a b c (its corners'
 * projection is found only when p, q and the triangle are coplanar).
 */
inline bool SegmentTriangle(
  const double p[3], const double q[3], const double a[3], const double b[3], const double c[3])
{
  const int o1 = Orient3D(a, b, c, p), o2 = Orient3D(a, b, c, q);
  if (o1 * o2 > 0)
    return false;
  if (o1 == 0 && o2 == 0)
  {
    int s = 0;
    const int k = Projection(a, b, c, s);
    if (k < 0)
      return false;
    double P[2], Q[2], A[2], B[2], C[2];
    detail::Project(p, k, P);
    detail::Project(q, k, Q);
    detail::Project(a, k, A);
    detail::Project(b, k, B);
    detail::Project(c, k, C);
    return detail::Inside(P, A, B, C, s) || detail::Inside(Q, A, B, C, s) ||
      detail::Segments(P, Q, A, B) || detail::Segments(P, Q, B, C) || detail::Segments(P, Q, C, A);
  }
  // The segment reaches the plane: the line through it passes through the closed triangle.
  const int s1 = Orient3D(p, q, a, b), s2 = Orient3D(p, q, b, c), s3 = Orient3D(p, q, c, a);
  return !((s1 > 0 || s2 > 0 || s3 > 0) && (s1 < 0 || s2 < 0 || s3 < 0));
}

/// The corners r of one triangle lie strictly on one side of the plane of a, b, c.
inline bool StrictlyOneSide(
  const double a[3], const double b[3], const double c[3], const double* const r[3])
{
  const int s0 = Orient3D(a, b, c, r[0]);
  return s0 != 0 && Orient3D(a, b, c, r[1]) == s0 && Orient3D(a, b, c, r[2]) == s0;
}
}
}

#endif
