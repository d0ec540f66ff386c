// SPDX-License-Identifier: BSD-3-Clause
// Private helpers shared by the filters that read a labelled triangle mesh.
#ifndef mmvtkMeshInput_h
#define mmvtkMeshInput_h

#include "Core/mmMeshCheck.h"
#include "mmvtkInputChecks.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkTypeInt64Array.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace mmvtk
{
/**
 * Read the triangles of `mesh` and their "BoundaryLabels" into flat arrays. Returns an empty
 * string on success, else a message naming the problem and the fix.
 */
std::string ReadLabeledTriangles(
  vtkPolyData* mesh, std::vector<int64_t>& tris, std::vector<int64_t>& pairs);

/**
 * ReadLabeledTriangles, or, when `mesh` has no "BoundaryLabels", the mesh as one material:
 * label bg + 1 inside (the winding's normal side is outside), bg outside.
 */
std::string ReadLabeledTrianglesOrOne(
  vtkPolyData* mesh, int64_t bg, std::vector<int64_t>& tris, std::vector<int64_t>& pairs);

/**
 * Outward winding: when every closed label surface of the triangles `tris` (as read by
 * ReadLabeledTriangles) encloses a negative volume, reverse them all and set `warning`; when
 * some are inward and others outward, return an error. Open surfaces have no inside and are
 * left as they are.
 */
std::string OrientOutward(vtkPolyData* mesh, int64_t bg, std::vector<int64_t>& tris,
  const std::vector<int64_t>& pairs, std::string& warning);

/// `tris` as the polygons of a new cell array (to replace a mesh's after OrientOutward).
vtkSmartPointer<vtkCellArray> TrianglesAsCells(const std::vector<int64_t>& tris);

/// Label names from the field arrays "LabelValues" (numeric) and "LabelNames" (strings).
std::map<int64_t, std::string> LabelNames(vtkDataObject* obj);
}

#endif
