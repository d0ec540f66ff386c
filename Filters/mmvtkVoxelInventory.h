// SPDX-License-Identifier: BSD-3-Clause
// The voxel inventory of a label image: voxels per label (ghosts skipped, the contoured labels
// only), the field arrays Multi-Material Surface Smoothing's volume target reads, and the
// LabelInventory text the label picker shows (names, colours, voxels and mm^3).
#ifndef mmvtkVoxelInventory_h
#define mmvtkVoxelInventory_h

#include <vtkType.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

class vtkDataArray;
class vtkFieldData;
class vtkImageData;

namespace mmvtk
{
/**
 * Voxel counts per output label (value -> count) of the samples of `array` (a grid of `dims`)
 * inside `box` (inclusive sample indices); labels outside a non-empty selection count as
 * background and are not reported. Iso mode: value >= isoValue is 1, else 0.
 */
void RawVoxelCounts(vtkDataArray* array, const int dims[3], const int box[6], bool iso,
  double isoValue, std::map<double, int64_t>& raw);

/// The same over the whole array, the samples marked as ghosts (DUPLICATEPOINT) left out.
void RawVoxelCounts(
  vtkDataArray* array, const unsigned char* ghosts, std::map<double, int64_t>& raw);

/// The counts of the labels contoured: background (iso: outside) and unselected labels left out.
std::map<double, int64_t> ContouredCounts(
  const std::map<double, int64_t>& raw, bool iso, double bg, const std::vector<double>& selected);

/// Field arrays LabelVoxelValues / LabelVoxelCounts (Multi-Material Surface Smoothing's Label
/// Voxels volume target), replaced if present.
void SetVoxelCountArrays(vtkFieldData* fd, const std::map<double, int64_t>& counts);

/**
 * The LabelInventory text of `input`'s labels with these voxel counts: names and colours from
 * `labelNamesFile` when it is set and reads, else from the input's field data; the header line
 * gives the volume of one voxel (the picker shows mm^3).
 */
std::string VoxelInventory(
  vtkImageData* input, const std::map<double, int64_t>& counts, const std::string& labelNamesFile);
}

#endif
