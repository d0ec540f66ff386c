// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTetGenReader.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtksys/SystemTools.hxx>

#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkTetGenReader);

vtkTetGenReader::vtkTetGenReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkTetGenReader::~vtkTetGenReader()
{
  this->SetFileName(nullptr);
}

std::string vtkTetGenReader::Stem() const
{
  std::string name = this->FileName ? this->FileName : "";
  for (const char* ext : { ".ele", ".node" })
  {
    const std::string e(ext);
    if (name.size() > e.size() &&
      vtksys::SystemTools::LowerCase(name.substr(name.size() - e.size())) == e)
      return name.substr(0, name.size() - e.size());
  }
  return name;
}

int vtkTetGenReader::CanReadFile(const char* name)
{
  vtkNew<vtkTetGenReader> r;
  r->SetFileName(name);
  const std::string stem = r->Stem();
  return vtksys::SystemTools::FileExists(stem + ".ele") &&
    vtksys::SystemTools::FileExists(stem + ".node");
}

namespace
{
// The next line that is not empty or a comment, with the comment cut off.
bool NextLine(std::ifstream& in, std::istringstream& line)
{
  std::string text;
  while (std::getline(in, text))
  {
    const size_t hash = text.find('#');
    if (hash != std::string::npos)
      text.resize(hash);
    if (text.find_first_not_of(" \t\r") == std::string::npos)
      continue;
    line.clear();
    line.str(text);
    return true;
  }
  return false;
}

// The points of a .node file (after its header): consecutive ids from `first`, finite
// coordinates. A count the file cannot hold (at least 8 bytes per point) is refused before
// anything is allocated.
std::string ReadNodes(std::ifstream& nodes, const std::string& stem, vtkPoints* points,
  long long& numNodes, long long& first)
{
  std::istringstream line;
  long long dim = 0;
  if (!NextLine(nodes, line) || !(line >> numNodes >> dim) || numNodes < 0 || dim != 3)
    return stem + ".node does not start with '<points> 3 ...'.";
  const unsigned long long nodeBytes = vtksys::SystemTools::FileLength(stem + ".node");
  if (static_cast<unsigned long long>(numNodes) > nodeBytes / 8 + 1)
    return stem + ".node: the header announces " + std::to_string(numNodes) +
      " points, but the file has " + std::to_string(nodeBytes) +
      " bytes (at least 8 per point): it is truncated or corrupt.";
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(numNodes);
  first = -1;
  for (long long i = 0; i < numNodes; ++i)
  {
    long long id;
    double x[3];
    if (!NextLine(nodes, line) || !(line >> id >> x[0] >> x[1] >> x[2]))
      return stem + ".node ends early or is malformed at point " + std::to_string(i) + ".";
    if (!(std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2])))
      return stem + ".node: point " + std::to_string(id) + " is not finite.";
    if (i == 0)
      first = id;
    if (id - first != i)
      return stem + ".node: point ids must be consecutive (found " + std::to_string(id) + ").";
    points->SetPoint(i, x);
  }
  return std::string();
}

// The .ele header: the count (refused when the file cannot hold it), 4 or 10 nodes per
// tetrahedron, the number of attributes.
std::string ReadEleHeader(std::ifstream& eles, const std::string& stem, long long& numTets,
  long long& perTet, long long& tetAttrs)
{
  std::istringstream line;
  if (!NextLine(eles, line) || !(line >> numTets >> perTet) || numTets < 0 ||
    (perTet != 4 && perTet != 10))
    return stem + ".ele does not start with '<tetrahedra> 4|10 <attributes>'.";
  line >> tetAttrs;
  const unsigned long long eleBytes = vtksys::SystemTools::FileLength(stem + ".ele");
  if (static_cast<unsigned long long>(numTets) > eleBytes / (2 * (perTet + 1)) + 1)
    return stem + ".ele: the header announces " + std::to_string(numTets) +
      " tetrahedra, but the file has " + std::to_string(eleBytes) + " bytes (at least " +
      std::to_string(2 * (perTet + 1)) + " per tetrahedron): it is truncated or corrupt.";
  return std::string();
}

// One tetrahedron line: its first four nodes (as point indices, in VTK's orientation: the
// fourth on the positive side of the first three) and its region attribute.
std::string ReadTetrahedron(std::ifstream& eles, const std::string& stem, long long t,
  long long perTet, long long first, long long numNodes, vtkPoints* points, vtkIdType q[4],
  double& attribute)
{
  std::istringstream line;
  long long id, n[10];
  if (!NextLine(eles, line) || !(line >> id))
    return stem + ".ele ends early at tetrahedron " + std::to_string(t) + ".";
  for (long long k = 0; k < perTet; ++k)
    if (!(line >> n[k]) || n[k] - first < 0 || n[k] - first >= numNodes)
      return stem + ".ele: tetrahedron " + std::to_string(id) + " refers to a missing point.";
  for (int k = 0; k < 4; ++k)
    q[k] = n[k] - first;
  double p[4][3];
  for (int k = 0; k < 4; ++k)
    points->GetPoint(q[k], p[k]);
  double e[3][3];
  for (int k = 0; k < 3; ++k)
    for (int a = 0; a < 3; ++a)
      e[k][a] = p[k + 1][a] - p[0][a];
  const double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
    e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
    e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
  if (det < 0)
    std::swap(q[1], q[2]);
  attribute = 0;
  line >> attribute;
  return std::string();
}
}

// The steps: ReadNodes, ReadEleHeader, ReadTetrahedron per line (progress and Abort every
// 65,536), the cell array Label from the region attribute (tetgen -A).
int vtkTetGenReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* out)
{
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(out, 0);
  output->Initialize();
  const std::string stem = this->Stem();
  std::ifstream nodes(stem + ".node"), eles(stem + ".ele");
  if (!nodes || !eles)
  {
    vtkErrorMacro(<< "Cannot open " << stem << ".node and " << stem
                  << ".ele; run tetgen -pq1.4AY on a .smesh file first (it writes name.1.node "
                     "and name.1.ele).");
    return 0;
  }
  vtkNew<vtkPoints> points;
  long long numNodes = -1, first = -1, numTets = -1, perTet = 0, tetAttrs = 0;
  std::string error = ReadNodes(nodes, stem, points, numNodes, first);
  if (error.empty())
    error = ReadEleHeader(eles, stem, numTets, perTet, tetAttrs);
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  if (tetAttrs < 1)
  {
    vtkWarningMacro(<< stem << ".ele has no region attribute: run tetgen with -A to get each "
                    << "tetrahedron's label.");
  }
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(numTets, 4 * numTets);
  vtkNew<vtkIntArray> labels;
  labels->SetName("Label");
  labels->SetNumberOfValues(tetAttrs >= 1 ? numTets : 0);
  for (long long t = 0; t < numTets; ++t)
  {
    if (t % 65536 == 0)
    {
      this->UpdateProgress(static_cast<double>(t) / static_cast<double>(numTets));
      if (this->CheckAbort())
      {
        output->Initialize();
        return 1;
      }
    }
    vtkIdType q[4];
    double attribute;
    error = ReadTetrahedron(eles, stem, t, perTet, first, numNodes, points, q, attribute);
    if (!error.empty())
    {
      vtkErrorMacro(<< error);
      return 0;
    }
    cells->InsertNextCell(4, q);
    if (tetAttrs >= 1)
      labels->SetValue(t, static_cast<int>(std::lround(attribute)));
  }
  output->SetPoints(points);
  output->SetCells(VTK_TETRA, cells);
  if (tetAttrs >= 1)
  {
    output->GetCellData()->AddArray(labels);
    output->GetCellData()->SetActiveScalars("Label");
  }
  return 1;
}

void vtkTetGenReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
