// SPDX-License-Identifier: BSD-3-Clause
// Private helpers: a multi-material 2-simplex mesh (mm::SimplexMesh) to and from vtkPolyData.
//
// Layout: points = simplex vertices; polygons = faces (a shared interface face once);
// point data "BoundaryLabels" (2 components, the label pair of the triangle the vertex is dual
// to); cell data "FaceLabels" (2 components: (m, n) for a face shared by labels m and n,
// (m, background) for a face of label m alone) and "SourcePointIds" (the triangle-mesh vertex
// each face is dual to, which the inverse conversion restores).
#ifndef mmvtkSimplexMeshIO_h
#define mmvtkSimplexMeshIO_h

#include "Core/mmSimplexMesh.h"

#include "mmvtkInputChecks.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>

#include <sstream>
#include <string>
#include <vector>

namespace mmvtk
{
/// True when the mesh looks like a simplex mesh: point-data BoundaryLabels, no cell-data ones.
bool IsSimplexMesh(vtkPolyData* mesh);

void ReadPoints(vtkPolyData* mesh, std::vector<double>& coords);

/// The cell array FaceLabels as label pairs (2 per polygon) when it has one 2-component tuple
/// per polygon, else empty.
std::vector<int64_t> ReadFaceLabels(vtkPolyData* mesh);

/**
 * Read a simplex mesh. Without point data "BoundaryLabels" the mesh is taken as one material
 * (label background + 1); without "FaceLabels" the faces' labels are those common to their
 * vertices; without "SourcePointIds" the sources are derived. Returns an empty string, else
 * a message naming the problem and the fix.
 */
std::string ReadSimplexMesh(vtkPolyData* mesh, int64_t background, mm::SimplexMesh& out);

/// A 2-component label-pair array of n tuples, of the type of `prototype` (vtkIntArray if null).
vtkSmartPointer<vtkDataArray> NewLabelArray(vtkDataArray* prototype, const char* name, vtkIdType n);

/// Write a simplex mesh; label arrays get the type of `prototype` (vtkIntArray if null).
void WriteSimplexMesh(const mm::SimplexMesh& mesh, vtkDataArray* prototype, vtkPolyData* out);
}

#endif
