// SPDX-License-Identifier: BSD-3-Clause
// The 2-simplex mesh in a vtkPolyData (faces as polygons, per-vertex BoundaryLabels and
// neighbours) read into mm::SimplexMesh and written back.
#include "mmvtkSimplexMeshIO.h"

namespace mmvtk
{
bool IsSimplexMesh(vtkPolyData* mesh)
{
  return mesh && mesh->GetPointData()->GetArray("BoundaryLabels") &&
    !mesh->GetCellData()->GetArray("BoundaryLabels");
}

void ReadPoints(vtkPolyData* mesh, std::vector<double>& coords)
{
  const vtkIdType n = mesh->GetNumberOfPoints();
  coords.resize(3 * n);
  vtkDataArray* data = n ? mesh->GetPoints()->GetData() : nullptr;
  vtkSMPTools::For(0, n, 2048,
    [&](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType p = first; p < last; ++p)
        data->GetTuple(p, coords.data() + 3 * p);
    });
}

std::vector<int64_t> ReadFaceLabels(vtkPolyData* mesh)
{
  std::vector<int64_t> facePairs;
  const vtkIdType nf = mesh->GetNumberOfPolys();
  vtkDataArray* fl = mesh->GetCellData()->GetArray("FaceLabels");
  if (fl && fl->GetNumberOfComponents() == 2 && fl->GetNumberOfTuples() == nf)
  {
    facePairs.resize(2 * nf);
    for (vtkIdType f = 0; f < nf; ++f)
    {
      facePairs[2 * f] = static_cast<int64_t>(fl->GetComponent(f, 0));
      facePairs[2 * f + 1] = static_cast<int64_t>(fl->GetComponent(f, 1));
    }
  }
  return facePairs;
}

namespace
{
/// Step 1: polygons only, some points and polygons, a 2-component per-point BoundaryLabels
/// (or none), finite points and integer labels.
std::string CheckSimplexInput(vtkPolyData* mesh, vtkDataArray* labels)
{
  if (mesh->GetNumberOfVerts() || mesh->GetNumberOfLines() || mesh->GetNumberOfStrips())
    return "The input has vertex, line or strip cells; a simplex mesh has polygons only. "
           "Produce it with Triangles To Simplex Mesh.";
  if (mesh->GetNumberOfPoints() == 0 || mesh->GetNumberOfPolys() == 0)
    return "The input has no points or no polygons; give it a simplex mesh (the output of "
           "Triangles To Simplex Mesh).";
  if (labels && labels->GetNumberOfComponents() != 2)
  {
    std::ostringstream os;
    os << "The point array 'BoundaryLabels' has " << labels->GetNumberOfComponents()
       << " component(s); a multi-material simplex mesh needs 2 (the label pair of each "
          "vertex's dual triangle). Produce the mesh with Triangles To Simplex Mesh.";
    return os.str();
  }
  if (!labels && mesh->GetCellData()->GetArray("BoundaryLabels"))
    return "The input carries BoundaryLabels per cell: it is a labelled triangle mesh, not a "
           "simplex mesh. Apply Triangles To Simplex Mesh first.";
  std::string bad = CheckPointsFinite(mesh->GetPoints());
  if (bad.empty() && labels)
    bad = CheckLabelValues(labels);
  return bad;
}

/// Step 2: the vertices' label pairs (without BoundaryLabels: one material on the background).
void ReadVertexPairs(vtkDataArray* labels, vtkIdType nv, mm::SimplexMesh& out)
{
  out.Pairs.resize(2 * nv);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    out.Pairs[2 * v] =
      labels ? static_cast<int64_t>(labels->GetComponent(v, 0)) : out.Background + 1;
    out.Pairs[2 * v + 1] =
      labels ? static_cast<int64_t>(labels->GetComponent(v, 1)) : out.Background;
  }
}

/// Step 3: the faces' offsets and connectivity straight from the cell array.
std::string ReadFaces(vtkPolyData* mesh, mm::SimplexMesh& out)
{
  const vtkIdType nv = mesh->GetNumberOfPoints(), nf = mesh->GetNumberOfPolys();
  vtkCellArray* polys = mesh->GetPolys();
  if (polys->IsStorage64Bit())
  {
    const auto* o = polys->GetOffsetsArray64()->GetPointer(0);
    const auto* c = polys->GetConnectivityArray64()->GetPointer(0);
    out.FaceOffsets.assign(o, o + nf + 1);
    out.FaceVerts.assign(c, c + o[nf]);
  }
  else
  {
    const auto* o = polys->GetOffsetsArray32()->GetPointer(0);
    const auto* c = polys->GetConnectivityArray32()->GetPointer(0);
    out.FaceOffsets.assign(o, o + nf + 1);
    out.FaceVerts.assign(c, c + o[nf]);
  }
  for (int64_t id : out.FaceVerts)
    if (id < 0 || id >= nv)
      return "A polygon refers to a point that does not exist.";
  return std::string();
}

/// The cell array SourcePointIds (one per polygon), else empty.
std::vector<int64_t> ReadFaceSources(vtkPolyData* mesh)
{
  std::vector<int64_t> faceSource;
  const vtkIdType nf = mesh->GetNumberOfPolys();
  vtkDataArray* src = mesh->GetCellData()->GetArray("SourcePointIds");
  if (src && src->GetNumberOfComponents() == 1 && src->GetNumberOfTuples() == nf)
  {
    faceSource.resize(nf);
    for (vtkIdType f = 0; f < nf; ++f)
      faceSource[f] = static_cast<int64_t>(src->GetComponent(f, 0));
  }
  return faceSource;
}
}

std::string ReadSimplexMesh(vtkPolyData* mesh, int64_t background, mm::SimplexMesh& out)
{
  if (!mesh)
    return "No input.";
  if (mesh->GetNumberOfPoints() && mesh->GetNumberOfPolys())
  {
    out = mm::SimplexMesh();
    out.Background = background;
  }
  vtkDataArray* labels = mesh->GetPointData()->GetArray("BoundaryLabels");
  std::string error = CheckSimplexInput(mesh, labels);
  if (!error.empty())
    return error;
  ReadVertexPairs(labels, mesh->GetNumberOfPoints(), out);
  error = ReadFaces(mesh, out);
  if (!error.empty())
    return error;
  const std::vector<int64_t> facePairs = ReadFaceLabels(mesh), faceSource = ReadFaceSources(mesh);
  ReadPoints(mesh, out.Points);
  error = mm::SimplexMeshFromFaces(out, facePairs.empty() ? nullptr : facePairs.data(),
    faceSource.empty() ? nullptr : faceSource.data());
  if (!error.empty())
  {
    std::string fix = "Produce it with Triangles To Simplex Mesh";
    if (faceSource.empty() && error.find("same triangle") != std::string::npos)
      fix = "The cell array SourcePointIds is missing and cannot be derived here; keep it "
            "from Triangles To Simplex Mesh";
    return "The input is not a valid 2-simplex mesh: " + error + ". " + fix + ".";
  }
  return std::string();
}

vtkSmartPointer<vtkDataArray> NewLabelArray(vtkDataArray* prototype, const char* name, vtkIdType n)
{
  vtkSmartPointer<vtkDataArray> a;
  if (prototype)
    a.TakeReference(prototype->NewInstance());
  else
    a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(2);
  a->SetNumberOfTuples(n);
  return a;
}

void WriteSimplexMesh(const mm::SimplexMesh& mesh, vtkDataArray* prototype, vtkPolyData* out)
{
  const vtkIdType nv = mesh.NumberOfVertices();
  const vtkIdType nf = mesh.NumberOfFaces();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nv);
  double* p = vtkDoubleArray::SafeDownCast(points->GetData())->GetPointer(0);
  std::copy(mesh.Points.begin(), mesh.Points.end(), p);
  out->SetPoints(points);
  vtkNew<vtkIdTypeArray> offsets, conn;
  offsets->SetNumberOfValues(nf + 1);
  conn->SetNumberOfValues(static_cast<vtkIdType>(mesh.FaceVerts.size()));
  std::copy(mesh.FaceOffsets.begin(), mesh.FaceOffsets.end(), offsets->GetPointer(0));
  std::copy(mesh.FaceVerts.begin(), mesh.FaceVerts.end(), conn->GetPointer(0));
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, conn);
  out->SetPolys(polys);
  auto labels = NewLabelArray(prototype, "BoundaryLabels", nv);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    labels->SetComponent(v, 0, static_cast<double>(mesh.Pairs[2 * v]));
    labels->SetComponent(v, 1, static_cast<double>(mesh.Pairs[2 * v + 1]));
  }
  out->GetPointData()->AddArray(labels);
  auto faceLabels = NewLabelArray(prototype, "FaceLabels", nf);
  vtkNew<vtkIdTypeArray> source;
  source->SetName("SourcePointIds");
  source->SetNumberOfValues(nf);
  for (vtkIdType f = 0; f < nf; ++f)
  {
    faceLabels->SetComponent(f, 0, static_cast<double>(mesh.FacePairs[2 * f]));
    faceLabels->SetComponent(f, 1, static_cast<double>(mesh.FacePairs[2 * f + 1]));
    source->SetValue(f, static_cast<vtkIdType>(mesh.FaceSource[f]));
  }
  out->GetCellData()->AddArray(faceLabels);
  out->GetCellData()->AddArray(source);
}

}
