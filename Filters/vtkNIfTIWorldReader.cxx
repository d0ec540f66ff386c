// SPDX-License-Identifier: BSD-3-Clause
// vtkNIfTIWorldReader: vtkNIFTIImageReader for the voxels, its sform/qform for the placement.
#include "vtkNIfTIWorldReader.h"

#include "Core/mmNiftiHeader.h"
#include "mmvtkLabelTable.h"

#include <vtkCallbackCommand.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMatrix4x4.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkPointData.h>
#include <vtkSMPTools.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtk_zlib.h>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unistd.h>
#include <vector>

namespace
{
bool EndsWith(const std::string& s, const char* tail)
{
  const std::size_t n = std::strlen(tail);
  return s.size() >= n && vtksys::SystemTools::LowerCase(s.substr(s.size() - n)) == tail;
}

/// The first bytes of a file, through gzip when it is compressed (zlib reads plain files too).
std::size_t ReadHead(const std::string& name, unsigned char* bytes, std::size_t n)
{
  gzFile f = gzopen(name.c_str(), "rb");
  if (!f)
  {
    return 0;
  }
  const int got = gzread(f, bytes, static_cast<unsigned>(n));
  gzclose(f);
  return got > 0 ? static_cast<std::size_t>(got) : 0;
}

/// The file that holds the voxels: the .nii itself, or the .img (.img.gz) of a .hdr.
std::string DataFileOf(const std::string& name)
{
  for (const char* ext : { ".hdr", ".hdr.gz" })
  {
    if (EndsWith(name, ext))
    {
      const std::string stem = name.substr(0, name.size() - std::strlen(ext));
      for (const char* img : { ".img", ".img.gz", ".IMG", ".IMG.gz" })
      {
        if (vtksys::SystemTools::FileExists(stem + img, true))
        {
          return stem + img;
        }
      }
      return stem + ".img";
    }
  }
  return name;
}

uint64_t PhysicalMemory()
{
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<uint64_t>(pages) * static_cast<uint64_t>(page) : 0;
}

/// The placement matrix m applied to VTK's grid (origin o0, spacing s0): the world origin, the
/// axes (column a of m times s0[a]) and their lengths. Returns the first axis of zero or invalid
/// length, else -1.
int PlacedAxes(vtkMatrix4x4* m, const double o0[3], const double s0[3], double origin[3],
  double axis[3][3], double length[3])
{
  for (int r = 0; r < 3; ++r)
  {
    origin[r] = m->GetElement(r, 3);
    for (int c = 0; c < 3; ++c)
      origin[r] += m->GetElement(r, c) * o0[c];
  }
  for (int a = 0; a < 3; ++a)
  {
    for (int r = 0; r < 3; ++r)
      axis[a][r] = m->GetElement(r, a) * s0[a];
    length[a] =
      std::sqrt(axis[a][0] * axis[a][0] + axis[a][1] * axis[a][1] + axis[a][2] * axis[a][2]);
    if (!(length[a] > 0) || !std::isfinite(length[a]))
      return a;
  }
  return -1;
}

/// Orthonormal axes from the placement's axes (Gram-Schmidt, in axis order); returns the
/// largest axis cosine removed (the shear).
double Orthonormalize(const double axis[3][3], const double length[3], double u[3][3])
{
  for (int a = 0; a < 3; ++a)
    for (int r = 0; r < 3; ++r)
      u[a][r] = axis[a][r] / length[a];
  double shear = 0;
  for (int a = 1; a < 3; ++a)
  {
    for (int b = 0; b < a; ++b)
    {
      const double d = u[a][0] * u[b][0] + u[a][1] * u[b][1] + u[a][2] * u[b][2];
      shear = std::max(shear, std::fabs(d));
      for (int r = 0; r < 3; ++r)
        u[a][r] -= d * u[b][r];
    }
    const double n = std::sqrt(u[a][0] * u[a][0] + u[a][1] * u[a][1] + u[a][2] * u[a][2]);
    for (int r = 0; r < 3; ++r)
      u[a][r] /= n;
  }
  return shear;
}

/// The sub-extent ext of image's scalars (when the reader gave more than was asked for).
vtkSmartPointer<vtkDataArray> CopyExtent(
  vtkImageData* image, vtkDataArray* stored, const int ext[6], vtkIdType count)
{
  vtkSmartPointer<vtkDataArray> part = vtk::TakeSmartPointer(stored->NewInstance());
  part->SetNumberOfComponents(stored->GetNumberOfComponents());
  part->SetNumberOfTuples(count);
  vtkIdType n = 0;
  for (int k = ext[4]; k <= ext[5]; ++k)
    for (int j = ext[2]; j <= ext[3]; ++j)
      for (int i = ext[0]; i <= ext[1]; ++i)
      {
        int ijk[3] = { i, j, k };
        part->SetTuple(n++, image->ComputePointId(ijk), stored);
      }
  return part;
}

/// slope * value + intercept, as float (double stays double).
vtkSmartPointer<vtkDataArray> Rescaled(vtkDataArray* values, double slope, double inter)
{
  vtkSmartPointer<vtkDataArray> scaled = values->GetDataType() == VTK_DOUBLE
    ? vtk::TakeSmartPointer(values->NewInstance())
    : vtkSmartPointer<vtkDataArray>(vtkSmartPointer<vtkFloatArray>::New());
  const int comps = values->GetNumberOfComponents();
  scaled->SetNumberOfComponents(comps);
  scaled->SetNumberOfTuples(values->GetNumberOfTuples());
  vtkSMPTools::For(0, values->GetNumberOfTuples(), 65536,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType i = b; i < e; ++i)
        for (int c = 0; c < comps; ++c)
          scaled->SetComponent(i, c, slope * values->GetComponent(i, c) + inter);
    });
  return scaled;
}
}

vtkStandardNewMacro(vtkNIfTIWorldReader);

vtkNIfTIWorldReader::vtkNIfTIWorldReader()
  : Reader(vtkNIFTIImageReader::New())
{
  this->SetNumberOfInputPorts(0);
  // The inner reader's progress, as ours.
  vtkNew<vtkCallbackCommand> progress;
  progress->SetClientData(this);
  progress->SetCallback(
    [](vtkObject* caller, unsigned long, void* self, void*)
    {
      static_cast<vtkNIfTIWorldReader*>(self)->UpdateProgress(
        0.95 * static_cast<vtkAlgorithm*>(caller)->GetProgress());
    });
  this->Reader->AddObserver(vtkCommand::ProgressEvent, progress);
}

vtkNIfTIWorldReader::~vtkNIfTIWorldReader()
{
  this->Reader->Delete();
}

int vtkNIfTIWorldReader::CanReadFile(const char* fname)
{
  if (!fname || !*fname)
  {
    return 0;
  }
  vtkNew<vtkNIFTIImageReader> r;
  return r->CanReadFile(fname) ? 1 : 0;
}

bool vtkNIfTIWorldReader::Placed(double origin[3], double spacing[3], double direction[9])
{
  // The VTK reader's grid: index * spacing + origin (origin 0), before the placement matrix.
  vtkInformation* rinfo = this->Reader->GetOutputInformation(0);
  double s0[3] = { 1, 1, 1 }, o0[3] = { 0, 0, 0 };
  if (rinfo->Has(vtkDataObject::SPACING()))
  {
    rinfo->Get(vtkDataObject::SPACING(), s0);
  }
  if (rinfo->Has(vtkDataObject::ORIGIN()))
  {
    rinfo->Get(vtkDataObject::ORIGIN(), o0);
  }
  vtkMatrix4x4* m = this->Reader->GetSFormMatrix();
  this->Placement = "sform";
  if (!m)
  {
    m = this->Reader->GetQFormMatrix();
    this->Placement = "qform";
  }
  if (!m)
  {
    this->Placement = "pixdim";
    std::copy(o0, o0 + 3, origin);
    std::copy(s0, s0 + 3, spacing);
    const double id[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
    std::copy(id, id + 9, direction);
    return true;
  }
  // World of index ijk: M (o0 + s0 * ijk). Axis a of the grid is column a of M times s0[a].
  double axis[3][3];
  const int bad = PlacedAxes(m, o0, s0, origin, axis, spacing);
  if (bad >= 0)
  {
    vtkErrorMacro(<< "The " << this->Placement << " of '" << this->FileName << "' gives axis "
                  << bad
                  << " zero or invalid length: the header is corrupt (check it with fslhd or "
                     "nibabel).");
    return false;
  }
  // Orthonormal axes; shear is reported with the largest position error it causes.
  double u[3][3];
  const double shear = Orthonormalize(axis, spacing, u);
  if (shear > 1e-4)
  {
    int ext[6];
    rinfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), ext);
    double extent = 0;
    for (int a = 0; a < 3; ++a)
    {
      extent = std::max(extent, (ext[2 * a + 1] - ext[2 * a]) * spacing[a]);
    }
    vtkWarningMacro(<< "The " << this->Placement << " of '" << this->FileName
                    << "' has shear (axis cosine " << shear
                    << "); an image grid cannot represent it, so its axes were made orthogonal. "
                       "World positions may be off by up to about "
                    << shear * extent
                    << " units; resample the image in a tool that applies "
                       "the full affine if that matters.");
  }
  for (int r = 0; r < 3; ++r)
  {
    for (int a = 0; a < 3; ++a)
    {
      direction[3 * r + a] = u[a][r];
    }
  }
  return true;
}

bool vtkNIfTIWorldReader::HeaderChecked()
{
  // VTK's reader trusts the header: it allocates what the dimensions say, and it does not
  // return from some corrupt placements. Check it here first.
  unsigned char head[mm::NiftiHeaderBytes];
  const std::size_t got = ReadHead(this->FileName, head, sizeof(head));
  mm::NiftiHeader header;
  std::string error = mm::CheckNiftiHeader(head, got, header);
  if (error.empty())
  {
    const std::string data = DataFileOf(this->FileName);
    const bool separate = data != this->FileName;
    if (separate && !vtksys::SystemTools::FileExists(data, true))
    {
      error = "The header has no image file beside it (" + data + ").";
    }
    else
    {
      error = mm::CheckNiftiSize(header, vtksys::SystemTools::FileLength(data),
        EndsWith(data, ".gz"), separate, PhysicalMemory());
    }
  }
  if (!error.empty())
  {
    vtkErrorMacro(<< "'" << this->FileName << "': " << error);
    return false;
  }
  return true;
}

std::string vtkNIfTIWorldReader::LabelNamesBeside()
{
  // The image's stem (x.nii.gz -> x) with a label description's extension, then a FreeSurfer
  // LUT in the same folder. The first that parses is used, and the reader says which.
  std::string stem = this->FileName;
  for (const char* ext : { ".nii.gz", ".nii", ".hdr.gz", ".hdr" })
  {
    if (EndsWith(stem, ext))
    {
      stem = stem.substr(0, stem.size() - std::strlen(ext));
      break;
    }
  }
  const std::string folder = vtksys::SystemTools::GetFilenamePath(this->FileName);
  std::vector<std::string> candidates;
  for (const char* ext : { ".tsv", ".txt", ".ctbl", ".label", ".lut" })
  {
    candidates.push_back(stem + ext);
  }
  candidates.push_back((folder.empty() ? "" : folder + "/") + "FreeSurferColorLUT.txt");
  for (const std::string& c : candidates)
  {
    std::vector<mm::LabelEntry> entries;
    if (vtksys::SystemTools::FileExists(c, true) && mm::ReadLabelTable(c, entries).empty() &&
      !entries.empty())
    {
      if (c != this->FoundLabelNames)
      {
        this->FoundLabelNames = c;
        vtkOutputWindowDisplayText(("NIfTI World Reader: label names from " + c +
          " (beside the image; set Label Names File to use another).\n")
                                     .c_str());
      }
      return c;
    }
  }
  this->FoundLabelNames.clear();
  return std::string();
}

std::string vtkNIfTIWorldReader::OutputArrayName()
{
  if (!this->ArrayName.empty())
  {
    return this->ArrayName;
  }
  const bool named = !this->LabelNamesFile.empty() || !this->LabelNamesBeside().empty();
  return named ? "Labels" : "Intensity";
}

bool vtkNIfTIWorldReader::Readable()
{
  if (!vtksys::SystemTools::FileExists(this->FileName, true))
  {
    vtkErrorMacro(<< "'" << this->FileName << "' does not exist"
                  << (vtksys::SystemTools::FileIsFullPath(this->FileName)
                         ? std::string()
                         : " (a relative name is looked up from the working folder, " +
                           vtksys::SystemTools::GetCurrentWorkingDirectory() + ")")
                  << ": give the path of a .nii or .nii.gz file.");
    return false;
  }
  if (!vtkNIfTIWorldReader::CanReadFile(this->FileName.c_str()))
  {
    vtkErrorMacro(<< "'" << this->FileName
                  << "' is not a readable NIfTI file (no NIfTI-1/NIfTI-2 header). "
                     "Give a .nii or .nii.gz file.");
    return false;
  }
  return true;
}

int vtkNIfTIWorldReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (this->FileName.empty())
  {
    vtkErrorMacro(<< "No file name: set FileName to a .nii or .nii.gz file.");
    return 0;
  }
  if (!this->Readable())
  {
    return 0;
  }
  if (!this->HeaderChecked())
  {
    return 0;
  }
  this->Reader->SetFileName(this->FileName.c_str());
  this->Reader->UpdateInformation();
  if (this->Reader->GetErrorCode())
  {
    vtkErrorMacro(<< "Reading the header of '" << this->FileName << "' failed.");
    return 0;
  }
  if (!this->Placed(this->Origin, this->Spacing, this->Direction))
  {
    return 0;
  }
  vtkInformation* rinfo = this->Reader->GetOutputInformation(0);
  int ext[6];
  rinfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), ext);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), ext, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), this->Origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), this->Spacing, 3);
  outInfo->Set(vtkDataObject::DIRECTION(), this->Direction, 9);
  outInfo->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  vtkInformation* scalarInfo = vtkDataObject::GetActiveFieldInformation(
    rinfo, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
  int type = VTK_UNSIGNED_CHAR, comps = 1;
  if (scalarInfo)
  {
    type = scalarInfo->Get(vtkDataObject::FIELD_ARRAY_TYPE());
    comps = scalarInfo->Get(vtkDataObject::FIELD_NUMBER_OF_COMPONENTS());
  }
  const double slope = this->Reader->GetRescaleSlope(), inter = this->Reader->GetRescaleIntercept();
  if (this->ApplyRescale && slope != 0 && (slope != 1 || inter != 0) && type != VTK_DOUBLE)
  {
    type = VTK_FLOAT;
  }
  // With the array's name, so that array domains downstream see it before the first update.
  const vtkIdType points =
    vtkIdType(ext[1] - ext[0] + 1) * (ext[3] - ext[2] + 1) * (ext[5] - ext[4] + 1);
  vtkDataObject::SetActiveAttributeInfo(outInfo, vtkDataObject::FIELD_ASSOCIATION_POINTS,
    vtkDataSetAttributes::SCALARS, this->OutputArrayName().c_str(), type, comps, points);
  return 1;
}

int vtkNIfTIWorldReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  output->Initialize();
  int ext[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), ext);
  this->UpdateProgress(0.0);
  if (this->FileName.empty() || !this->Readable())
  {
    return 0; // the file went away (or never was) since RequestInformation: said which
  }
  this->Reader->UpdateExtent(ext);
  vtkImageData* image = this->Reader->GetOutput();
  vtkDataArray* stored = image->GetPointData()->GetScalars();
  if (this->Reader->GetErrorCode() || !stored)
  {
    vtkErrorMacro(<< "Reading the voxels of '" << this->FileName
                  << "' failed (truncated or corrupt file?).");
    return 0;
  }
  this->UpdateProgress(0.95); // read (the inner reader's events cover the reading itself)
  if (this->CheckAbort())
  {
    return 1;
  }
  int got[6];
  image->GetExtent(got);
  if (std::equal(got, got + 6, ext))
  {
    output->ShallowCopy(image);
  }
  else
  {
    // The reader gave more than was asked for: keep the requested sub-extent.
    output->SetExtent(ext);
    auto part = CopyExtent(image, stored, ext, output->GetNumberOfPoints());
    output->GetPointData()->SetScalars(part);
  }
  output->SetOrigin(this->Origin);
  output->SetSpacing(this->Spacing);
  output->SetDirectionMatrix(this->Direction);
  vtkDataArray* values = output->GetPointData()->GetScalars();
  const double slope = this->Reader->GetRescaleSlope(), inter = this->Reader->GetRescaleIntercept();
  if (this->ApplyRescale && slope != 0 && (slope != 1 || inter != 0))
  {
    auto scaled = Rescaled(values, slope, inter);
    output->GetPointData()->SetScalars(scaled);
    values = scaled;
  }
  values->SetName(this->OutputArrayName().c_str());
  const std::string names =
    this->LabelNamesFile.empty() ? this->LabelNamesBeside() : this->LabelNamesFile;
  if (!names.empty())
  {
    const std::string e = mmvtk::AttachLabelTable(names, output->GetFieldData());
    if (!e.empty())
    {
      vtkErrorMacro(<< "Label names: " << e
                    << ". Give a TSV (value, name[, r, g, b]), an ITK-SNAP "
                       "label description, a 3D Slicer colour table or a FreeSurfer LUT.");
      output->Initialize();
      return 0;
    }
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkNIfTIWorldReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "LabelNamesFile: " << this->LabelNamesFile << "\n";
  os << indent << "ApplyRescale: " << this->ApplyRescale << "\n";
  os << indent << "ArrayName: " << this->ArrayName << "\n";
  os << indent << "Placement: " << this->Placement << "\n";
}
