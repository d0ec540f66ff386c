// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file mmMemory.h
 * @brief Ask for transparent huge pages on a large buffer before it is first written.
 *
 * Filling a large output touches every page once; on virtual machines each first-touch fault
 * is expensive (about 10 microseconds measured on the 2-core test VM, half of a cold run on
 * a 32-million-voxel label map). Where transparent huge pages are in "madvise" mode, 2 MB pages
 * cut the number of faults by up to 512. A no-op elsewhere, and for buffers under 4 MB.
 */
#ifndef mmMemory_h
#define mmMemory_h

#include <cstddef>
#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace mm
{
inline void AdviseHugePages(void* data, size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr uintptr_t huge = uintptr_t(2) << 20;
  if (!data || bytes < 2 * huge)
  {
    return;
  }
  const uintptr_t begin = (reinterpret_cast<uintptr_t>(data) + huge - 1) & ~(huge - 1);
  const uintptr_t end = (reinterpret_cast<uintptr_t>(data) + bytes) & ~(huge - 1);
  if (end > begin)
  {
    madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  }
#else
  (void)data;
  (void)bytes;
#endif
}
}

#endif
