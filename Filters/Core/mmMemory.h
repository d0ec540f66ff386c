// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file mmMemory.h
 * @brief Large buffers in transparent huge pages, allocated before they are first written.
 *
 * Filling a large output touches every page once; on virtual machines each first-touch fault
 * is expensive (about 10 microseconds measured on the 2-core test VM, half of a cold run on
 * a 32-million-voxel label map). Where transparent huge pages are in "madvise" mode, 2 MB pages
 * cut the number of faults by up to 512. Plain malloc elsewhere, and for buffers under 1 MB.
 */
#ifndef mmMemory_h
#define mmMemory_h

#include <cstddef>
#include <cstdint>
#include <cstdlib>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace mm
{
/**
 * Memory for a large buffer that is written soon after (its elements are not initialised).
 * From 1 MB up it is 2 MB-aligned, its size rounded up to whole 2 MB pages, and advised for
 * transparent huge pages: filled, it costs one fault per 2 MB instead of 512. (Advising an
 * ordinary allocation misses buffers under 4 MB, which rarely hold an aligned 2 MB page; on
 * the test VM their faults were most of a 400,000-triangle run's time.) Smaller buffers come
 * from malloc. Release with std::free(); nullptr when out of memory.
 */
inline void* AllocateLarge(size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr size_t huge = size_t(2) << 20;
  if (bytes >= huge / 2)
  {
    const size_t rounded = (bytes + huge - 1) & ~(huge - 1);
    void* p = nullptr;
    if (posix_memalign(&p, huge, rounded) != 0)
    {
      return nullptr;
    }
    madvise(p, rounded, MADV_HUGEPAGE);
    return p;
  }
#endif
  return std::malloc(bytes > 0 ? bytes : 1);
}

/// std::free as a deleter, for AllocateLarge()'s buffers.
struct FreeDeleter
{
  void operator()(void* p) const { std::free(p); }
};
}

#endif
