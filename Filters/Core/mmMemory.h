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
#include <cstdlib>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace mm
{
/**
 * Memory for a large buffer that is written soon after (its elements are not initialised).
 * From 1 MB up it is 2 MB-aligned, its size rounded up to whole 2 MB pages, and advised for
 * transparent huge pages: filled, it costs one fault per 2 MB instead of 512. Buffers under
 * 4 MB rarely hold an aligned 2 MB page of their own, so AdviseHugePages() alone misses them;
 * on the test VM their faults were most of a 400,000-triangle run's time. Smaller buffers
 * come from malloc. Release with std::free(); nullptr when out of memory.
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
