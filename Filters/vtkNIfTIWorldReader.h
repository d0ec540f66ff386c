// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkNIfTIWorldReader
 * @brief NIfTI-1/2 reader (.nii, .nii.gz) that places the image in world coordinates
 *
 * vtkNIFTIImageReader always outputs origin (0, 0, 0) and axis-aligned axes; the header's
 * placement is only available as its QFormMatrix / SFormMatrix. This reader applies the sform
 * (when its code is non-zero), else the qform, else the plain pixdim spacing: the output has
 * the header's world origin, spacing and direction matrix (NIfTI's RAS+ world: +x right,
 * +y anterior, +z superior, in the file's units, usually mm). A cropped atlas and its template
 * therefore overlap as loaded. An sform with shear cannot be an image grid: its axes are made
 * orthonormal (Gram-Schmidt in i, j, k order) with a warning giving the largest position error.
 *
 * Voxel values: the first volume of a 4D file (vtkNIFTIImageReader's behaviour); with
 * ApplyRescale (default on) a header scl_slope other than 0 or 1, or a non-zero scl_inter,
 * turns the values into float (v = slope * stored + intercept). The point array is named
 * after ArrayName (by default "Labels" for a label map with names, else "Intensity").
 *
 * LabelNamesFile: optional label description (TSV, ITK-SNAP, 3D Slicer colour table,
 * FreeSurfer LUT; see mmLabelTable.h) stored as field arrays LabelValues / LabelNames /
 * LabelColors, which every filter of the plugin passes on. Empty: a description beside the
 * image is used if there is one (the image's stem with .tsv, .txt, .ctbl, .label or .lut, then
 * FreeSurferColorLUT.txt in its folder), and the reader says which file it read.
 *
 * The reader produces sub-extents (for parallel runs) by reading only the requested slices.
 */
#ifndef vtkNIfTIWorldReader_h
#define vtkNIfTIWorldReader_h

#include "MultiMaterialMeshingFiltersModule.h"
#include "vtkImageAlgorithm.h"

#include <string>

class vtkNIFTIImageReader;

class MULTIMATERIALMESHINGFILTERS_EXPORT vtkNIfTIWorldReader : public vtkImageAlgorithm
{
public:
  static vtkNIfTIWorldReader* New();
  vtkTypeMacro(vtkNIfTIWorldReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The .nii or .nii.gz file.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}
  ///@{
  /// Optional label names file (empty = none).
  vtkSetStdStringFromCharMacro(LabelNamesFile);
  vtkGetCharFromStdStringMacro(LabelNamesFile);
  ///@}
  ///@{
  /// Apply the header's scl_slope / scl_inter (default on).
  vtkSetMacro(ApplyRescale, bool);
  vtkGetMacro(ApplyRescale, bool);
  vtkBooleanMacro(ApplyRescale, bool);
  ///@}
  ///@{
  /// Name of the output point array. Empty (the default): "Labels" when the image has label
  /// names (LabelNamesFile, or a names file found beside it), else "Intensity".
  vtkSetStdStringFromCharMacro(ArrayName);
  vtkGetCharFromStdStringMacro(ArrayName);
  ///@}

  /// Whether the file looks like NIfTI (header check).
  static int CanReadFile(const char* fname);

  /// Which placement the last RequestInformation used: "sform", "qform" or "pixdim".
  const char* GetPlacement() const { return this->Placement.c_str(); }

protected:
  vtkNIfTIWorldReader();
  ~vtkNIfTIWorldReader() override;
  int FillInputPortInformation(int, vtkInformation*) override { return 1; }
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;
  std::string LabelNamesFile;
  std::string ArrayName;
  bool ApplyRescale = true;

private:
  vtkNIfTIWorldReader(const vtkNIfTIWorldReader&) = delete;
  void operator=(const vtkNIfTIWorldReader&) = delete;
  std::string OutputArrayName(); // ArrayName, or the automatic name when it is empty
  bool Readable(); // the file exists and has a NIfTI header; else an error saying which
  bool HeaderChecked();
  std::string LabelNamesBeside();
  bool Placed(double origin[3], double spacing[3], double direction[9]);

  vtkNIFTIImageReader* Reader;
  std::string Placement;
  std::string FoundLabelNames;
  double Origin[3] = { 0, 0, 0 }, Spacing[3] = { 1, 1, 1 };
  double Direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
};

#endif
