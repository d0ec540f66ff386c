// SPDX-License-Identifier: BSD-3-Clause
// The labelled tetrahedral mesh through TetGen's library: the complex (facets, region points),
// the switches, the call, and the result read back with its labels (see the header).
#include "mmTetrahedralMesh.h"

#include "mmRegionPoints.h"

#include <tetgen.h>

#include <algorithm>
#include <cmath>
#include <locale>
#include <map>
#include <sstream>

namespace mm
{
namespace
{
/// Step 1: the points, one facet per triangle, and the region points with their label (and the
/// label's volume bound, -1 for none) as TetGen's input. tetgenio frees them with delete[].
void FillComplex(const double* points, int64_t numPoints, const int64_t* tris, int64_t numTris,
  const std::vector<RegionPoint>& regions, const TetMeshParameters& params, tetgenio& in)
{
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(numPoints);
  in.pointlist = new REAL[3 * numPoints];
  std::copy(points, points + 3 * numPoints, in.pointlist);
  in.numberoffacets = static_cast<int>(numTris);
  in.facetlist = new tetgenio::facet[numTris];
  for (int64_t t = 0; t < numTris; ++t)
  {
    tetgenio::facet& f = in.facetlist[t];
    tetgenio::init(&f);
    f.numberofpolygons = 1;
    f.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&f.polygonlist[0]);
    f.polygonlist[0].numberofvertices = 3;
    f.polygonlist[0].vertexlist = new int[3];
    for (int k = 0; k < 3; ++k)
      f.polygonlist[0].vertexlist[k] = static_cast<int>(tris[3 * t + k]);
  }
  std::map<int64_t, double> bound(params.LabelMaxVolumes.begin(), params.LabelMaxVolumes.end());
  in.numberofregions = static_cast<int>(regions.size());
  in.regionlist = new REAL[5 * regions.size()];
  for (size_t r = 0; r < regions.size(); ++r)
  {
    REAL* x = in.regionlist + 5 * r;
    std::copy(regions[r].X, regions[r].X + 3, x);
    x[3] = static_cast<REAL>(regions[r].Label);
    const auto it = bound.find(regions[r].Label);
    x[4] = it != bound.end() ? it->second : -1.0;
  }
}

/// TetGen's message for the code it throws (tetgen.h, terminatetetgen).
std::string TetGenFailure(int code)
{
  switch (code)
  {
    case 1:
      return "TetGen ran out of memory; raise Max Volume or the radius-edge ratio";
    case 3:
      return "TetGen found a self-intersection in the surface (check it with Material Mesh "
             "Check, Check Intersections on)";
    case 4:
      return "TetGen found an input feature too small for its precision (near-coincident "
             "points or a needle triangle)";
    case 5:
      return "TetGen found two input facets too close to each other";
    case 10:
      return "TetGen found an input error in the surface";
    default:
      return "TetGen stopped with internal error " + std::to_string(code);
  }
}

/// Step 3: the tetrahedra read back, positively oriented, with the label of their region;
/// the background's pockets dropped unless meshed.
std::string ReadResult(const tetgenio& out, const TetMeshParameters& params,
  const std::vector<RegionPoint>& regions, TetMesh& mesh)
{
  mesh.Points.assign(out.pointlist, out.pointlist + 3 * out.numberofpoints);
  std::vector<int64_t> known;
  for (const RegionPoint& r : regions)
    known.push_back(r.Label);
  std::sort(known.begin(), known.end());
  mesh.Tets.clear();
  mesh.Labels.clear();
  for (int t = 0; t < out.numberoftetrahedra; ++t)
  {
    const REAL a = out.numberoftetrahedronattributes > 0
      ? out.tetrahedronattributelist[t * out.numberoftetrahedronattributes]
      : std::nan("");
    const int64_t label = static_cast<int64_t>(std::llround(a));
    if (!(a == a) || !std::binary_search(known.begin(), known.end(), label))
      return "a region of the mesh got no region point (tetrahedron " + std::to_string(t) +
        " has attribute " + std::to_string(a) + ")";
    if (label == params.Background && !params.MeshPockets)
      continue;
    int64_t v[4];
    for (int k = 0; k < 4; ++k)
      v[k] = out.tetrahedronlist[out.numberofcorners * t + k];
    const double* p[4];
    for (int k = 0; k < 4; ++k)
      p[k] = &mesh.Points[3 * v[k]];
    double e[3][3];
    for (int i = 0; i < 3; ++i)
      for (int d = 0; d < 3; ++d)
        e[i][d] = p[i + 1][d] - p[0][d];
    const double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
      e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
      e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
    if (det < 0)
      std::swap(v[2], v[3]);
    mesh.Tets.insert(mesh.Tets.end(), v, v + 4);
    mesh.Labels.push_back(label);
  }
  return std::string();
}
}

std::string TetGenSwitches(const TetMeshParameters& params)
{
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s.precision(17);
  s << "pzQA"; // a complex, numbered from 0, quiet, region attributes
  if (params.RadiusEdgeRatio > 0)
  {
    s << "q" << params.RadiusEdgeRatio;
  }
  if (params.MaxVolume > 0)
    s << "a" << params.MaxVolume;
  if (!params.LabelMaxVolumes.empty())
    s << "a"; // the regions' own bounds
  if (!params.SurfaceSteinerPoints)
    s << "Y";
  return s.str();
}

std::string MeshLabelVolumes(const double* points, int64_t numPoints, const int64_t* tris,
  int64_t numTris, const int64_t* pairs, const TetMeshParameters& params, TetMesh& mesh)
{
  mesh = TetMesh();
  if (numPoints > 2147483647 || numTris > 2147483647)
    return "TetGen numbers points and facets with 32-bit integers: the surface is too large";
  std::vector<RegionPoint> regions;
  std::string error =
    FindRegionPoints(points, numPoints, tris, numTris, pairs, params.Background, regions);
  if (!error.empty())
    return error;
  tetgenio in, out;
  FillComplex(points, numPoints, tris, numTris, regions, params, in);
  std::string switches = TetGenSwitches(params);
  try
  {
    tetrahedralize(&switches[0], &in, &out);
  }
  catch (int code)
  {
    return TetGenFailure(code);
  }
  catch (const std::bad_alloc&)
  {
    return TetGenFailure(1);
  }
  mesh.Regions = static_cast<int64_t>(regions.size());
  return ReadResult(out, params, regions, mesh);
}

bool TetQuality(
  const double a[3], const double b[3], const double c[3], const double d[3], double q[3])
{
  const double* p[4] = { a, b, c, d };
  double u[3], v[3], w[3];
  for (int k = 0; k < 3; ++k)
  {
    u[k] = b[k] - a[k];
    v[k] = c[k] - a[k];
    w[k] = d[k] - a[k];
  }
  auto dot = [](const double* x, const double* y)
  { return x[0] * y[0] + x[1] * y[1] + x[2] * y[2]; };
  auto cross = [](const double* x, const double* y, double* z)
  {
    z[0] = x[1] * y[2] - x[2] * y[1];
    z[1] = x[2] * y[0] - x[0] * y[2];
    z[2] = x[0] * y[1] - x[1] * y[0];
  };
  double vw[3], wu[3], uv[3];
  cross(v, w, vw);
  cross(w, u, wu);
  cross(u, v, uv);
  const double det = dot(u, vw);
  if (!(std::fabs(det) > 0))
    return false;
  // Circumcentre offset from a: (|u|^2 (v x w) + |v|^2 (w x u) + |w|^2 (u x v)) / (2 det).
  double r[3];
  for (int k = 0; k < 3; ++k)
    r[k] = (dot(u, u) * vw[k] + dot(v, v) * wu[k] + dot(w, w) * uv[k]) / (2 * det);
  double shortest = HUGE_VAL;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
    {
      double e[3] = { p[j][0] - p[i][0], p[j][1] - p[i][1], p[j][2] - p[i][2] };
      shortest = std::min(shortest, std::sqrt(dot(e, e)));
    }
  q[0] = std::sqrt(dot(r, r)) / shortest;
  // Dihedral angle at edge (i, j): between the normals of the two faces that share it.
  const int faces[4][3] = { { 1, 2, 3 }, { 0, 2, 3 }, { 0, 1, 3 }, { 0, 1, 2 } };
  double n[4][3];
  for (int f = 0; f < 4; ++f)
  {
    const double* x = p[faces[f][0]];
    double s[3], t[3];
    for (int k = 0; k < 3; ++k)
    {
      s[k] = p[faces[f][1]][k] - x[k];
      t[k] = p[faces[f][2]][k] - x[k];
    }
    cross(s, t, n[f]);
    // Outward: away from the opposite vertex f.
    double o[3] = { p[f][0] - x[0], p[f][1] - x[1], p[f][2] - x[2] };
    const double len = std::sqrt(dot(n[f], n[f])) * (dot(n[f], o) > 0 ? -1 : 1);
    for (int k = 0; k < 3; ++k)
      n[f][k] /= len;
  }
  q[1] = 180;
  q[2] = 0;
  for (int f = 0; f < 4; ++f)
    for (int g = f + 1; g < 4; ++g)
    {
      // The faces opposite f and g share the edge of the other two vertices.
      const double cosine = std::max(-1.0, std::min(1.0, -dot(n[f], n[g])));
      const double angle = std::acos(cosine) * 180.0 / 3.14159265358979323846;
      q[1] = std::min(q[1], angle);
      q[2] = std::max(q[2], angle);
    }
  return true;
}
}
