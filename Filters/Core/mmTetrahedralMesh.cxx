// SPDX-License-Identifier: BSD-3-Clause
// The labelled tetrahedral mesh through TetGen's library: the complex (facets, region points),
// the switches, the call, and the result read back with its labels (see the header).
#include "mmTetrahedralMesh.h"

#include "mmRegionPoints.h"

#include <tetgen.h>

#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>
#include <limits>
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

/// One label's share of the mesh (MeshByLabel): its Steiner points and its tetrahedra, whose
/// point ids are the input's below numPoints and index Steiner after it.
struct LabelMesh
{
  std::vector<double> Steiner;
  std::vector<int64_t> Tets;
  std::string Error;
};

/// One label's surface alone: its triangles renumbered onto its own points (global: their ids in
/// the whole mesh), its side of each labelled `label` and the other side `other`, and its
/// points followed by the two corners of `box`.
struct SubSurface
{
  std::vector<int64_t> Global, Tris, Pairs;
  std::vector<double> P;
  SubSurface(const double* points, int64_t numPoints, const int64_t* tris, int64_t numTris,
    const int64_t* pairs, int64_t label, int64_t other, const double box[6])
  {
    std::vector<int64_t> local(numPoints, -1);
    for (int64_t t = 0; t < numTris; ++t)
    {
      if (pairs[2 * t] != label && pairs[2 * t + 1] != label)
        continue;
      for (int k = 0; k < 3; ++k)
      {
        int64_t& id = local[tris[3 * t + k]];
        if (id < 0)
        {
          id = static_cast<int64_t>(this->Global.size());
          this->Global.push_back(tris[3 * t + k]);
        }
        this->Tris.push_back(id);
      }
      for (int k = 0; k < 2; ++k)
        this->Pairs.push_back(pairs[2 * t + k] == label ? label : other);
    }
    const int64_t np = static_cast<int64_t>(this->Global.size());
    this->P.resize(3 * np + 6);
    for (int64_t i = 0; i < np; ++i)
      std::copy(points + 3 * this->Global[i], points + 3 * this->Global[i] + 3, &this->P[3 * i]);
    for (int d = 0; d < 3; ++d)
    {
      this->P[3 * np + d] = box[2 * d];
      this->P[3 * np + 3 + d] = box[2 * d + 1];
    }
  }
};

/// The sub-problem of one label: its triangles alone (its points renumbered), the cavities it
/// encloses as holes (the region points of the other side's bounded pieces), and two points just
/// beyond the whole mesh's bounding box, so that every sub-problem spans the same box: TetGen
/// sets its predicates' static error bounds (process-wide) from the input's extent, and sub-
/// problems meshed at once on several threads must all set the same ones. (Its shuffles draw
/// from a sequence per thread: mmTetGenRandom.h.)
void MeshOneLabel(const double* points, int64_t numPoints, const int64_t* tris, int64_t numTris,
  const int64_t* pairs, int64_t label, const double box[6], const std::string& switches,
  LabelMesh& out)
{
  const int64_t other = std::numeric_limits<int64_t>::min();
  const SubSurface sub(points, numPoints, tris, numTris, pairs, label, other, box);
  const std::vector<int64_t>& global = sub.Global;
  const std::vector<double>& P = sub.P;
  const int64_t np = static_cast<int64_t>(global.size());
  const int64_t nt = static_cast<int64_t>(sub.Tris.size() / 3);
  std::vector<RegionPoint> regions;
  out.Error = FindRegionPoints(P.data(), np, sub.Tris.data(), nt, sub.Pairs.data(), other, regions);
  if (!out.Error.empty())
    return;
  tetgenio in, res;
  FillComplex(P.data(), np + 2, sub.Tris.data(), nt, {}, TetMeshParameters(), in);
  std::vector<double> holes;
  for (const RegionPoint& r : regions)
    if (r.Label == other)
      holes.insert(holes.end(), r.X, r.X + 3);
  in.numberofholes = static_cast<int>(holes.size() / 3);
  in.holelist = new REAL[holes.size() + 1];
  std::copy(holes.begin(), holes.end(), in.holelist);
  std::string sw = switches;
  try
  {
    tetrahedralize(&sw[0], &in, &res);
  }
  catch (int code)
  {
    out.Error = "label " + std::to_string(label) + ": " + TetGenFailure(code);
    return;
  }
  catch (const std::bad_alloc&)
  {
    out.Error = "label " + std::to_string(label) + ": " + TetGenFailure(1);
    return;
  }
  // TetGen keeps the label's points first, in order (every one is on a facet); the box corners,
  // which no tetrahedron keeps, may be dropped or kept after them: the Steiner points are the
  // others.
  std::vector<int64_t> steiner(std::max(0, res.numberofpoints - static_cast<int>(np)), -1);
  for (int v = static_cast<int>(np); v < res.numberofpoints; ++v)
  {
    const REAL* x = res.pointlist + 3 * v;
    const bool corner = (x[0] == P[3 * np] && x[1] == P[3 * np + 1] && x[2] == P[3 * np + 2]) ||
      (x[0] == P[3 * np + 3] && x[1] == P[3 * np + 4] && x[2] == P[3 * np + 5]);
    if (corner)
      continue;
    steiner[v - np] = static_cast<int64_t>(out.Steiner.size() / 3);
    out.Steiner.insert(out.Steiner.end(), x, x + 3);
  }
  out.Tets.resize(4 * static_cast<size_t>(res.numberoftetrahedra));
  for (int t = 0; t < res.numberoftetrahedra; ++t)
    for (int k = 0; k < 4; ++k)
    {
      const int64_t v = res.tetrahedronlist[res.numberofcorners * t + k];
      const int64_t id = v < np ? global[v] : steiner[v - np];
      if (id < 0)
      {
        out.Error = "label " + std::to_string(label) + ": a tetrahedron uses a bounding-box point";
        return;
      }
      out.Tets[4 * t + k] = v < np ? id : numPoints + id;
    }
}

/// Appends tetrahedron v with its label, positively oriented (two corners swapped if not).
void AddTet(TetMesh& mesh, int64_t v[4], int64_t label)
{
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
    AddTet(mesh, v, label);
  }
  return std::string();
}
/// The labels one by one (each its own complex, MeshOneLabel), on the SMP threads, merged in
/// label order: the input's points, then each label's Steiner points; the result does not
/// depend on the number of threads.
std::string MeshByLabel(const double* points, int64_t numPoints, const int64_t* tris,
  int64_t numTris, const int64_t* pairs, const TetMeshParameters& params, TetMesh& mesh)
{
  std::vector<int64_t> labels(pairs, pairs + 2 * numTris);
  std::sort(labels.begin(), labels.end());
  labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
  if (!params.MeshPockets)
    labels.erase(std::remove(labels.begin(), labels.end(), params.Background), labels.end());
  double box[6] = { HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL };
  for (int64_t p = 0; p < numPoints; ++p)
    for (int d = 0; d < 3; ++d)
    {
      box[2 * d] = std::min(box[2 * d], points[3 * p + d]);
      box[2 * d + 1] = std::max(box[2 * d + 1], points[3 * p + d]);
    }
  const double margin = 0.01 *
      std::sqrt((box[1] - box[0]) * (box[1] - box[0]) + (box[3] - box[2]) * (box[3] - box[2]) +
        (box[5] - box[4]) * (box[5] - box[4])) +
    1e-3;
  for (int d = 0; d < 3; ++d)
  {
    box[2 * d] -= margin;
    box[2 * d + 1] += margin;
  }
  std::map<int64_t, double> bound(params.LabelMaxVolumes.begin(), params.LabelMaxVolumes.end());
  std::vector<LabelMesh> parts(labels.size());
  vtkSMPTools::For(0, static_cast<int64_t>(labels.size()), 1,
    [&](int64_t first, int64_t last)
    {
      for (int64_t i = first; i < last; ++i)
      {
        TetMeshParameters one = params;
        one.LabelMaxVolumes.clear();
        const auto it = bound.find(labels[i]);
        if (it != bound.end() && (one.MaxVolume <= 0 || it->second < one.MaxVolume))
          one.MaxVolume = it->second;
        std::string sw = TetGenSwitches(one);
        sw.erase(sw.find('A'), 1); // one region: no attributes
        MeshOneLabel(points, numPoints, tris, numTris, pairs, labels[i], box, sw, parts[i]);
      }
    });
  mesh.Points.assign(points, points + 3 * numPoints);
  for (size_t i = 0; i < parts.size(); ++i)
    if (!parts[i].Error.empty())
      return parts[i].Error;
  for (size_t i = 0; i < parts.size(); ++i)
  {
    const int64_t offset = static_cast<int64_t>(mesh.Points.size() / 3);
    mesh.Points.insert(mesh.Points.end(), parts[i].Steiner.begin(), parts[i].Steiner.end());
    for (size_t t = 0; t < parts[i].Tets.size() / 4; ++t)
    {
      int64_t v[4];
      for (int k = 0; k < 4; ++k)
      {
        const int64_t id = parts[i].Tets[4 * t + k];
        v[k] = id < numPoints ? id : offset + (id - numPoints);
      }
      AddTet(mesh, v, labels[i]);
    }
    parts[i] = LabelMesh(); // freed as it is merged
  }
  mesh.Regions = static_cast<int64_t>(labels.size());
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
  // Apart, each label would split its surface triangles its own way (Steiner points), and the
  // background's pockets are found only in the whole complex.
  if (params.ByLabel && !params.SurfaceSteinerPoints && !params.MeshPockets)
    return MeshByLabel(points, numPoints, tris, numTris, pairs, params, mesh);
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
