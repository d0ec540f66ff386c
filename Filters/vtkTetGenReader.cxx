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
}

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
  std::istringstream line;
  long long numNodes = -1, dim = 0, nodeAttrs = 0, nodeMarkers = 0;
  if (!NextLine(nodes, line) || !(line >> numNodes >> dim) || numNodes < 0 || dim != 3)
  {
    vtkErrorMacro(<< stem << ".node does not start with '<points> 3 ...'.");
    return 0;
  }
  line >> nodeAttrs >> nodeMarkers;
  // Each point line holds at least 4 numbers ("1 0 0 0\n", 8 bytes): a count the file cannot
  // hold is refused before anything is allocated.
  const unsigned long long nodeBytes = vtksys::SystemTools::FileLength(stem + ".node");
  if (static_cast<unsigned long long>(numNodes) > nodeBytes / 8 + 1)
  {
    vtkErrorMacro(<< stem << ".node: the header announces " << numNodes
                  << " points, but the file has " << nodeBytes
                  << " bytes (at least 8 per point): it is truncated or corrupt.");
    return 0;
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(numNodes);
  long long first = -1;
  for (long long i = 0; i < numNodes; ++i)
  {
    long long id;
    double x[3];
    if (!NextLine(nodes, line) || !(line >> id >> x[0] >> x[1] >> x[2]))
    {
      vtkErrorMacro(<< stem << ".node ends early or is malformed at point " << i << ".");
      return 0;
    }
    if (!(std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2])))
    {
      vtkErrorMacro(<< stem << ".node: point " << id << " is not finite.");
      return 0;
    }
    if (i == 0)
      first = id;
    if (id - first != i)
    {
      vtkErrorMacro(<< stem << ".node: point ids must be consecutive (found " << id << ").");
      return 0;
    }
    points->SetPoint(i, x);
  }
  long long numTets = -1, perTet = 0, tetAttrs = 0;
  if (!NextLine(eles, line) || !(line >> numTets >> perTet) || numTets < 0 ||
    (perTet != 4 && perTet != 10))
  {
    vtkErrorMacro(<< stem << ".ele does not start with '<tetrahedra> 4|10 <attributes>'.");
    return 0;
  }
  line >> tetAttrs;
  const unsigned long long eleBytes = vtksys::SystemTools::FileLength(stem + ".ele");
  if (static_cast<unsigned long long>(numTets) > eleBytes / (2 * (perTet + 1)) + 1)
  {
    vtkErrorMacro(<< stem << ".ele: the header announces " << numTets
                  << " tetrahedra, but the file has " << eleBytes << " bytes (at least "
                  << 2 * (perTet + 1) << " per tetrahedron): it is truncated or corrupt.");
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
    long long id, n[10];
    if (!NextLine(eles, line) || !(line >> id))
    {
      vtkErrorMacro(<< stem << ".ele ends early at tetrahedron " << t << ".");
      return 0;
    }
    for (long long k = 0; k < perTet; ++k)
    {
      if (!(line >> n[k]) || n[k] - first < 0 || n[k] - first >= numNodes)
      {
        vtkErrorMacro(<< stem << ".ele: tetrahedron " << id << " refers to a missing point.");
        return 0;
      }
    }
    vtkIdType q[4] = { n[0] - first, n[1] - first, n[2] - first, n[3] - first };
    // VTK's orientation: the fourth point on the positive side of the first three.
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
    cells->InsertNextCell(4, q);
    if (tetAttrs >= 1)
    {
      double a = 0;
      line >> a;
      labels->SetValue(t, static_cast<int>(std::lround(a)));
    }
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
