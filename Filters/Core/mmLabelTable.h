// SPDX-License-Identifier: BSD-3-Clause
/**
 * Label description files: value -> name and colour.
 *
 * Four formats are read; the format is recognised from the text:
 * - TSV: tab-separated `value<TAB>name[<TAB>r<TAB>g<TAB>b]`. An optional header line names the
 *   columns (`value`/`index`/`label`/`id`, `name`, `r`/`red`, `g`/`green`, `b`/`blue`); other
 *   columns (e.g. voxel counts) are ignored. Colours are 0..255, or 0..1 when every component is
 *   at most 1 and one of them is fractional.
 * - ITK-SNAP label description: `IDX R G B A VIS MSH "LABEL"` (colours 0..255).
 * - 3D Slicer colour table (`.ctbl`, `.txt`) and FreeSurfer LUT (`FreeSurferColorLUT.txt`):
 *   whitespace-separated `value name r g b [a]` (colours 0..255); the name has no spaces.
 * Lines that are empty or start with `#` are skipped everywhere.
 */
#ifndef mmLabelTable_h
#define mmLabelTable_h

#include <cstdint>
#include <string>
#include <vector>

namespace mm
{
struct LabelEntry
{
  int64_t Value = 0;
  std::string Name;
  bool HasColor = false;
  double Color[3] = { 0, 0, 0 }; ///< 0..1
};

enum class LabelTableFormat
{
  TSV,
  ITKSnap,
  ColorTable, ///< 3D Slicer colour table or FreeSurfer LUT
};

/// Parses text; returns "" on success, else "line N: what is wrong". Entries are sorted by
/// value; a value given twice is an error.
std::string ParseLabelTable(
  const std::string& text, std::vector<LabelEntry>& out, LabelTableFormat* format = nullptr);

/// Reads and parses a file (plain text). The error names the file and the line.
std::string ReadLabelTable(
  const std::string& path, std::vector<LabelEntry>& out, LabelTableFormat* format = nullptr);

const char* LabelTableFormatName(LabelTableFormat f);
}

#endif
