// SPDX-License-Identifier: BSD-3-Clause
#include "mmNiftiHeader.h"

#include <cmath>
#include <cstring>
#include <sstream>

namespace mm
{
namespace
{
/// Reads fixed-size numbers at byte offsets of the header, in its byte order.
struct Bytes
{
  const unsigned char* Data;
  bool Swap;

  template <typename T>
  T Get(std::size_t offset) const
  {
    unsigned char b[sizeof(T)];
    std::memcpy(b, this->Data + offset, sizeof(T));
    if (this->Swap)
    {
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i)
      {
        std::swap(b[i], b[sizeof(T) - 1 - i]);
      }
    }
    T v;
    std::memcpy(&v, b, sizeof(T));
    return v;
  }
};

/// Bits per voxel of the datatypes VTK's NIfTI reader reads; 0 for the others.
int BitsOf(int datatype)
{
  switch (datatype)
  {
    case 2:   // uint8
    case 256: // int8
      return 8;
    case 4:   // int16
    case 512: // uint16
      return 16;
    case 8:    // int32
    case 16:   // float32
    case 768:  // uint32
    case 2304: // RGBA32
      return 32;
    case 64:   // float64
    case 1024: // int64
    case 1280: // uint64
      return 64;
    case 128: // RGB24
      return 24;
    default:
      return 0;
  }
}

const char* UnsupportedName(int datatype)
{
  switch (datatype)
  {
    case 0:
      return "0 (unknown)";
    case 1:
      return "1 (binary)";
    case 32:
      return "32 (complex64)";
    case 1536:
      return "1536 (float128)";
    case 1792:
      return "1792 (complex128)";
    case 2048:
      return "2048 (complex256)";
    default:
      return nullptr;
  }
}

const char* const Fix = " (check the header with fslhd or nibabel, and rewrite the file)";

std::string CheckPlacement(
  const NiftiHeader& h, const double pixdim[4], const double quatern[6], const double srow[12])
{
  std::ostringstream os;
  for (int a = 1; a <= 3; ++a)
  {
    if (!std::isfinite(pixdim[a]) || pixdim[a] == 0)
    {
      os << "pixdim[" << a << "] (the voxel size) is " << pixdim[a]
         << "; it must be a finite, non-zero number" << Fix << ".";
      return os.str();
    }
  }
  if (h.SFormCode > 0)
  {
    for (int i = 0; i < 12; ++i)
    {
      if (!std::isfinite(srow[i]))
      {
        os << "sform_code is " << h.SFormCode << " but the sform holds " << srow[i] << Fix << ".";
        return os.str();
      }
    }
    const double* r0 = srow;
    const double* r1 = srow + 4;
    const double* r2 = srow + 8;
    const double det = r0[0] * (r1[1] * r2[2] - r1[2] * r2[1]) -
      r0[1] * (r1[0] * r2[2] - r1[2] * r2[0]) + r0[2] * (r1[0] * r2[1] - r1[1] * r2[0]);
    double scale = 1;
    for (int c = 0; c < 3; ++c)
    {
      scale *= std::sqrt(r0[c] * r0[c] + r1[c] * r1[c] + r2[c] * r2[c]);
    }
    if (!(std::fabs(det) > 1e-6 * scale) || scale == 0)
    {
      os << "sform_code is " << h.SFormCode << " but the sform's 3x3 part is singular (determinant "
         << det << "): it maps the image onto a plane, a line or a point" << Fix
         << ", or set sform_code to 0 to use the qform.";
      return os.str();
    }
  }
  else if (h.QFormCode > 0)
  {
    for (int i = 0; i < 6; ++i)
    {
      if (!std::isfinite(quatern[i]))
      {
        os << "qform_code is " << h.QFormCode << " but the qform holds " << quatern[i] << Fix
           << ".";
        return os.str();
      }
    }
    const double q = quatern[0] * quatern[0] + quatern[1] * quatern[1] + quatern[2] * quatern[2];
    if (q > 1.0 + 1e-6)
    {
      os << "qform_code is " << h.QFormCode << " but quatern_b^2 + quatern_c^2 + quatern_d^2 is "
         << q << ", above 1: it is not a rotation" << Fix << ".";
      return os.str();
    }
  }
  return std::string();
}
/// The header's raw fields the checks read (NIfTI-1 and -2 alike, as int64 and double).
struct RawFields
{
  int Bitpix;
  int64_t Dim[8];
  double Pixdim[4], VoxOffset, Quatern[6], Srow[12];
};

/// Step 1: the header size (348 or 540, in either byte order, setting b.Swap), the version and
/// the magic string ("n+1"/"ni1", single file or pair); size and single returned.
std::string CheckVersion(
  const unsigned char* bytes, std::size_t n, NiftiHeader& h, Bytes& b, int32_t& size, bool& single)
{
  std::ostringstream os;
  if (n < 348)
  {
    os << "The file is " << n << " bytes long, shorter than a NIfTI header (348 bytes).";
    return os.str();
  }
  std::memcpy(&size, bytes, 4);
  if (size != 348 && size != 540)
  {
    b.Swap = true;
    size = b.Get<int32_t>(0);
  }
  if (size != 348 && size != 540)
  {
    return "The first 4 bytes (sizeof_hdr) are neither 348 nor 540 in either byte order: this "
           "is not a NIfTI-1 or NIfTI-2 file.";
  }
  h.Swapped = b.Swap;
  h.Version = size == 348 ? 1 : 2;
  if (h.Version == 2 && n < 540)
  {
    os << "The file is " << n << " bytes long, shorter than a NIfTI-2 header (540 bytes).";
    return os.str();
  }
  const char* magic = reinterpret_cast<const char*>(bytes + (h.Version == 1 ? 344 : 4));
  single = magic[0] == 'n' && magic[1] == '+';
  if (!(single || (magic[0] == 'n' && magic[1] == 'i')) || magic[2] != '0' + h.Version)
  {
    os << "The magic string is not \"n+" << h.Version << "\" or \"ni" << h.Version
       << "\": this is not a valid NIfTI-" << h.Version << " header (an ANALYZE 7.5 file?).";
    return os.str();
  }
  return std::string();
}

/// Step 2: the fields, at NIfTI-1 (int16 dims, float reals) or NIfTI-2 (int64, double) offsets;
/// sets the datatype and the form codes.
RawFields ReadFields(const Bytes& b, NiftiHeader& h)
{
  const bool v1 = h.Version == 1;
  const std::size_t intSize = v1 ? 2 : 8, realSize = v1 ? 4 : 8, codeSize = v1 ? 2 : 4;
  auto integer = [&](std::size_t at, std::size_t size) -> int64_t {
    return size == 2 ? b.Get<int16_t>(at) : size == 4 ? b.Get<int32_t>(at) : b.Get<int64_t>(at);
  };
  auto real = [&](std::size_t at) -> double
  { return v1 ? static_cast<double>(b.Get<float>(at)) : b.Get<double>(at); };
  RawFields f;
  h.Datatype = b.Get<int16_t>(v1 ? 70 : 12);
  f.Bitpix = b.Get<int16_t>(v1 ? 72 : 14);
  for (int i = 0; i < 8; ++i)
    f.Dim[i] = integer((v1 ? 40 : 16) + intSize * i, intSize);
  for (int i = 0; i < 4; ++i)
    f.Pixdim[i] = real((v1 ? 76 : 104) + realSize * i);
  f.VoxOffset =
    v1 ? real(108) : static_cast<double>(integer(168, 8)); // float in NIfTI-1, int64 in -2
  h.QFormCode = static_cast<int>(integer(v1 ? 252 : 344, codeSize));
  h.SFormCode = static_cast<int>(integer(v1 ? 254 : 348, codeSize));
  for (int i = 0; i < 6; ++i)
    f.Quatern[i] = real((v1 ? 256 : 352) + realSize * i);
  for (int i = 0; i < 12; ++i)
    f.Srow[i] = real((v1 ? 280 : 400) + realSize * i);
  return f;
}

/// Step 3: a datatype VTK reads, with the bitpix it implies.
std::string CheckDatatype(const NiftiHeader& h, int bitpix)
{
  std::ostringstream os;
  if (BitsOf(h.Datatype) && bitpix != BitsOf(h.Datatype))
  {
    os << "bitpix is " << bitpix << " but datatype " << h.Datatype << " has " << BitsOf(h.Datatype)
       << " bits per voxel" << Fix << ".";
    return os.str();
  }
  if (!BitsOf(h.Datatype))
  {
    const char* name = UnsupportedName(h.Datatype);
    if (name)
    {
      os << "The datatype is " << name
         << ", which cannot be read as image values; convert the image to an integer or "
            "float type first (e.g. fslmaths in -odt int).";
    }
    else
    {
      os << "The datatype code " << h.Datatype << " is not a NIfTI datatype: the header is corrupt"
         << Fix << ".";
    }
  }
  return os.str();
}

/// Step 4: 1 to 7 dimensions, each 1 to 2^31-1, under 2^64 bytes in all; sets Dims and
/// VoxelBytes.
std::string CheckDimensions(NiftiHeader& h, const int64_t dim[8])
{
  std::ostringstream os;
  if (dim[0] < 1 || dim[0] > 7)
  {
    os << "dim[0] (the number of dimensions) is " << dim[0] << "; it must be 1 to 7" << Fix << ".";
    return os.str();
  }
  long double total = BitsOf(h.Datatype) / 8.0L;
  for (int i = 1; i <= 7; ++i)
  {
    h.Dims[i - 1] = i <= dim[0] ? dim[i] : 1;
    if (h.Dims[i - 1] < 1 || h.Dims[i - 1] > 2147483647)
    {
      os << "dim[" << i << "] is " << h.Dims[i - 1] << "; each of dim[1.." << dim[0]
         << "] must be 1 to 2147483647" << Fix << ".";
      return os.str();
    }
    total *= static_cast<long double>(h.Dims[i - 1]);
  }
  if (total > 1.8e19L)
  {
    os << "The dimensions " << h.Dims[0] << " x " << h.Dims[1] << " x " << h.Dims[2]
       << " ... need more than 2^64 bytes" << Fix << ".";
    return os.str();
  }
  h.VoxelBytes = static_cast<uint64_t>(total);
  return std::string();
}

/// Step 5: where the voxels start (after the header in a single file); sets VoxelOffset.
std::string CheckVoxelOffset(NiftiHeader& h, double voxOffset, bool single, int32_t size)
{
  if (!std::isfinite(voxOffset) || voxOffset < 0 || (single && voxOffset < size) ||
    voxOffset > 9.0e18)
  {
    std::ostringstream os;
    os << "vox_offset (where the voxels start) is " << voxOffset << "; it must be at least "
       << (single ? size : 0) << Fix << ".";
    return os.str();
  }
  h.VoxelOffset = static_cast<int64_t>(voxOffset);
  return std::string();
}
}

std::string CheckNiftiHeader(const unsigned char* bytes, std::size_t n, NiftiHeader& h)
{
  h = NiftiHeader();
  Bytes b{ bytes, false };
  int32_t size = 0;
  bool single = false;
  std::string error = CheckVersion(bytes, n, h, b, size, single);
  if (!error.empty())
    return error;
  const RawFields f = ReadFields(b, h);
  error = CheckDatatype(h, f.Bitpix);
  if (error.empty())
    error = CheckDimensions(h, f.Dim);
  if (error.empty())
    error = CheckVoxelOffset(h, f.VoxOffset, single, size);
  return error.empty() ? CheckPlacement(h, f.Pixdim, f.Quatern, f.Srow) : error;
}

std::string CheckNiftiSize(const NiftiHeader& h, uint64_t dataBytes, bool compressed,
  bool separateImage, uint64_t memoryBytes)
{
  std::ostringstream os;
  const long double needed = static_cast<long double>(h.VoxelBytes) + h.VoxelOffset;
  const long double available = compressed ? 1032.0L * dataBytes + 1024 : dataBytes;
  const char* what = separateImage ? "the .img file" : "the file";
  if (needed > available)
  {
    os << "The header announces " << h.Dims[0] << " x " << h.Dims[1] << " x " << h.Dims[2];
    for (int i = 3; i < 7; ++i)
    {
      if (h.Dims[i] > 1)
      {
        os << " x " << h.Dims[i];
      }
    }
    os << " voxels (" << h.VoxelBytes << " bytes from offset " << h.VoxelOffset << "), but " << what
       << " is " << dataBytes << " bytes" << (compressed ? " of gzip, which cannot hold them" : "")
       << ": it is truncated or its header is corrupt.";
    return os.str();
  }
  if (memoryBytes && h.VoxelBytes > memoryBytes)
  {
    os << "The image needs " << h.VoxelBytes / (1024.0 * 1024 * 1024)
       << " GiB, more than this machine's memory (" << memoryBytes / (1024.0 * 1024 * 1024)
       << " GiB). Crop or downsample it first.";
    return os.str();
  }
  return std::string();
}
}
