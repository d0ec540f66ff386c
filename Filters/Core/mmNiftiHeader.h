// SPDX-License-Identifier: BSD-3-Clause
// mmNiftiHeader: checks a NIfTI-1 or NIfTI-2 header before any voxel is allocated.
#ifndef mmNiftiHeader_h
#define mmNiftiHeader_h

#include <cstddef>
#include <cstdint>
#include <string>

namespace mm
{
/// What a NIfTI header says, after CheckNiftiHeader found it consistent.
struct NiftiHeader
{
  int Version = 0;         ///< 1 or 2
  bool Swapped = false;    ///< stored in the other byte order
  int Datatype = 0;        ///< the NIfTI datatype code
  int64_t Dims[7] = { 0 }; ///< dim[1..7], 1 where dim[0] stops
  int64_t VoxelOffset = 0; ///< where the voxels start in a single file (.nii)
  uint64_t VoxelBytes = 0; ///< bytes of voxel data the header announces
  int QFormCode = 0, SFormCode = 0;
};

/// The number of header bytes CheckNiftiHeader needs (a NIfTI-2 header; NIfTI-1 uses 348).
constexpr std::size_t NiftiHeaderBytes = 540;

/**
 * Parse and check the `n` first bytes of a NIfTI file: sizeof_hdr and magic, the datatype
 * code and its bits per voxel, the dimensions (each 1 to 2^31-1, the product without
 * overflow), the voxel offset, and the placement the reader will use (a sform or qform that
 * is finite and not singular, or finite positive pixdim when neither is set). Returns an
 * empty string on success, else what is wrong and how to fix it. Never reads past `n`.
 */
std::string CheckNiftiHeader(const unsigned char* bytes, std::size_t n, NiftiHeader& header);

/**
 * Check that the voxels the header announces fit the file: `dataBytes` is the size of the
 * file that holds them (the .nii or the .img), `compressed` whether it is gzip (then at most
 * 1032 bytes can come from each stored byte, deflate's limit), and `memoryBytes` what the
 * machine has (0: unknown). Returns an empty string or the reason.
 */
std::string CheckNiftiSize(const NiftiHeader& header, uint64_t dataBytes, bool compressed,
  bool separateImage, uint64_t memoryBytes);
}

#endif
