// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTetGenWriter.h"

#include "Core/mmIntersections.h"
#include "Core/mmRegionPoints.h"
#include "mmvtkMeshInput.h"
#include "mmvtkSimplexMeshIO.h"

#include <vtkErrorCode.h>
#include <vtkInformation.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkTetGenWriter);

vtkTetGenWriter::vtkTetGenWriter() = default;

vtkTetGenWriter::~vtkTetGenWriter()
{
  this->SetFileName(nullptr);
}

int vtkTetGenWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

namespace
{
struct FileCloser
{
  void operator()(FILE* f) const
  {
    if (f)
      std::fclose(f);
  }
};

// The complex to write: the used points numbered from 1 (Node, 0 for unused points) and the
// label pairs numbered from 1 as facet markers.
struct Numbering
{
  std::vector<int64_t> Node;
  int64_t Used = 0;
  std::map<std::pair<int64_t, int64_t>, int> Marker;
  Numbering(int64_t np, const std::vector<int64_t>& tris, const std::vector<int64_t>& pairs)
    : Node(np, 0)
  {
    for (int64_t id : tris)
      if (!this->Node[id])
        this->Node[id] = 1;
    for (int64_t p = 0; p < np; ++p)
      if (this->Node[p])
        this->Node[p] = ++this->Used;
    for (size_t t = 0; t < pairs.size() / 2; ++t)
      this->Marker.emplace(std::minmax(pairs[2 * t], pairs[2 * t + 1]), 0);
    int next = 0;
    for (auto& m : this->Marker)
      m.second = ++next;
  }
};

// TetGen's .smesh or .poly: nodes, facets (marker = label pair), no holes, one region point per
// piece (attribute = label).
void WriteComplex(FILE* out, bool poly, const std::vector<double>& P,
  const std::vector<int64_t>& tris, const std::vector<int64_t>& pairs, const Numbering& n,
  const std::vector<mm::RegionPoint>& regions)
{
  const int64_t nt = static_cast<int64_t>(tris.size() / 3), np = static_cast<int64_t>(P.size() / 3);
  std::fprintf(out, "# TetGen piecewise linear complex written by MultiMaterialMeshing\n");
  std::fprintf(out, "# %lld triangles; facet markers (label pairs):\n", (long long)nt);
  for (const auto& m : n.Marker)
    std::fprintf(
      out, "#   %d: %lld | %lld\n", m.second, (long long)m.first.first, (long long)m.first.second);
  std::fprintf(out, "# Part 1 - nodes\n%lld 3 0 0\n", (long long)n.Used);
  for (int64_t p = 0; p < np; ++p)
    if (n.Node[p])
      std::fprintf(out, "%lld %.17g %.17g %.17g\n", (long long)n.Node[p], P[3 * p], P[3 * p + 1],
        P[3 * p + 2]);
  std::fprintf(out, "# Part 2 - facets\n%lld 1\n", (long long)nt);
  for (int64_t t = 0; t < nt; ++t)
  {
    const int m = n.Marker.at(std::minmax(pairs[2 * t], pairs[2 * t + 1]));
    const long long a = n.Node[tris[3 * t]], b = n.Node[tris[3 * t + 1]],
                    c = n.Node[tris[3 * t + 2]];
    if (poly)
      std::fprintf(out, "1 0 %d\n3 %lld %lld %lld\n", m, a, b, c);
    else
      std::fprintf(out, "3 %lld %lld %lld %d\n", a, b, c, m);
  }
  std::fprintf(
    out, "# Part 3 - holes\n0\n# Part 4 - regions (point, label)\n%zu\n", regions.size());
  for (size_t i = 0; i < regions.size(); ++i)
    std::fprintf(out, "%zu %.17g %.17g %.17g %lld\n", i + 1, regions[i].X[0], regions[i].X[1],
      regions[i].X[2], (long long)regions[i].Label);
}
}

// The steps: the file name and the properties checked; the outward labelled triangles; the
// exact crossing check (a warning: TetGen would refuse the mesh); the region points
// (mm::FindRegionPoints); the Numbering; WriteComplex.
void vtkTetGenWriter::WriteData()
{
  this->NumberOfRegions = 0;
  vtkPolyData* input = vtkPolyData::SafeDownCast(this->GetInput());
  const std::string name = this->FileName ? this->FileName : "";
  const std::string ext =
    vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(name));
  if (ext != ".smesh" && ext != ".poly")
  {
    vtkErrorMacro(<< "The file name '" << name
                  << "' must end in .smesh or .poly (TetGen's piecewise linear complex).");
    return;
  }
  std::vector<int64_t> tris, pairs;
  if (!this->ReadInput(input, tris, pairs))
  {
    return;
  }
  std::vector<double> P;
  mmvtk::ReadPoints(input, P);
  const int64_t nt = static_cast<int64_t>(tris.size() / 3);
  const int64_t np = static_cast<int64_t>(P.size() / 3);
  this->UpdateProgress(0.05);
  if (this->CheckIntersections && !this->WarnCrossings(P, tris))
  {
    return; // aborted: nothing written
  }
  this->UpdateProgress(0.5);
  std::vector<mm::RegionPoint> regions;
  const std::string regionError = mm::FindRegionPoints(P.data(), np, tris.data(), nt, pairs.data(),
    static_cast<int64_t>(this->BackgroundLabel), regions);
  if (!regionError.empty())
  {
    vtkErrorMacro(<< regionError);
    return;
  }
  const Numbering numbering(np, tris, pairs);
  std::unique_ptr<FILE, FileCloser> f(std::fopen(name.c_str(), "w"));
  if (!f)
  {
    vtkErrorMacro(<< "Cannot open '" << name << "' for writing.");
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return;
  }
  WriteComplex(f.get(), ext == ".poly", P, tris, pairs, numbering, regions);
  if (std::ferror(f.get()))
  {
    vtkErrorMacro(<< "Writing '" << name << "' failed (disk full?).");
    this->SetErrorCode(vtkErrorCode::OutOfDiskSpaceError);
    return;
  }
  this->NumberOfRegions = static_cast<vtkIdType>(regions.size());
  this->UpdateProgress(1.0);
}

// The properties, then the labelled triangles wound outward (reversed with a warning when every
// closed surface was inward). False after an error.
bool vtkTetGenWriter::ReadInput(
  vtkPolyData* input, std::vector<int64_t>& tris, std::vector<int64_t>& pairs)
{
  mmvtk::PropertyCheck check;
  check.Label("BackgroundLabel", this->BackgroundLabel);
  if (check.Failed())
  {
    vtkErrorMacro(<< check.GetMessage());
    return false;
  }
  std::string warning;
  std::string error = mmvtk::ReadLabeledTriangles(input, tris, pairs);
  if (error.empty())
  {
    error = mmvtk::OrientOutward(
      input, static_cast<int64_t>(this->BackgroundLabel), tris, pairs, warning);
  }
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return false;
  }
  if (!warning.empty())
  {
    vtkWarningMacro(<< warning);
  }
  return true;
}

// The exact crossing search; its faults are a warning (TetGen refuses such a mesh). False when
// aborted.
bool vtkTetGenWriter::WarnCrossings(const std::vector<double>& P, const std::vector<int64_t>& tris)
{
  const mm::IntersectionReport r = mm::FindIntersections(P.data(),
    static_cast<int64_t>(P.size() / 3), tris.data(), static_cast<int64_t>(tris.size() / 3),
    [this](double f)
    {
      this->UpdateProgress(0.05 + 0.45 * f);
      return !this->CheckAbort();
    });
  if (this->CheckAbort())
  {
    return false;
  }
  if (!r.Crossings.empty() || !r.ZeroArea.empty() || !r.Coincident.empty())
  {
    vtkWarningMacro(<< "The mesh has " << r.Crossings.size() << " crossing triangle pairs, "
                    << r.ZeroArea.size() << " zero-area triangles and " << r.Coincident.size()
                    << " coincident vertices; TetGen will refuse it. Smooth with Prevent "
                       "Intersections on, or check it with Material Mesh Check.");
  }
  return true;
}

void vtkTetGenWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "BackgroundLabel: " << this->BackgroundLabel << "\n";
  os << indent << "CheckIntersections: " << this->CheckIntersections << "\n";
}
