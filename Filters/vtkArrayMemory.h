// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkArrayMemory.h
 * @brief Size a fresh output array in memory from mm::AllocateLarge (huge pages from 1 MB up).
 */
#ifndef vtkArrayMemory_h
#define vtkArrayMemory_h

#include "Core/mmMemory.h"

#include <vtkAOSDataArrayTemplate.h>
#include <vtkAbstractArray.h>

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
}

#endif
