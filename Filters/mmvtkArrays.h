// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file mmvtkArrays.h
 * @brief Size a fresh output array in memory from mm::AllocateLarge (huge pages from 1 MB up),
 * and put an output's global ids after its other arrays.
 */
#ifndef mmvtkArrays_h
#define mmvtkArrays_h

#include "Core/mmMemory.h"

#include <vtkAOSDataArrayTemplate.h>
#include <vtkAbstractArray.h>
#include <vtkCellData.h>
#include <vtkDataSet.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cstddef>
#include <new>

namespace mmvtk
{
/**
 * Give `array` (its number of components already set) `tuples` uninitialised tuples whose
 * memory comes from mm::AllocateLarge: an output that is written once costs one page fault
 * per 2 MB instead of 512. The array owns the memory (freed with free(), and grown by
 * realloc should a later filter append to it).
 */
template <typename V>
void AllocateTuples(vtkAOSDataArrayTemplate<V>* array, vtkIdType tuples)
{
  const vtkIdType n = tuples * array->GetNumberOfComponents();
  void* p = mm::AllocateLarge(sizeof(V) * static_cast<size_t>(std::max<vtkIdType>(n, 1)));
  if (!p)
  {
    throw std::bad_alloc();
  }
  array->SetArray(static_cast<V*>(p), n, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
}

/**
 * Move the global-id array of `attributes` behind all its other arrays. VTK 9.2's
 * vtkStaticCleanPolyData copies the cell data of polygons through a second vtkCellData that
 * CopyAllocate built without the global ids (they are not copied by default) and then reads
 * it with the first one's array indices: every array after the global ids is read from the
 * wrong slot, and past the end it crashes. With the global ids last the two index lists agree.
 */
void GlobalIdsLast(vtkDataSetAttributes* attributes);

/// GlobalIdsLast on the point and the cell data of an output.
void GlobalIdsLast(vtkDataSet* output);
}

#endif
