// SPDX-License-Identifier: BSD-3-Clause
// A random sequence per thread for TetGen. TetGen 1.5 shuffles points with the C library's
// rand() right after srand(n) (tetgen.cxx, three places). That sequence is shared by every thread:
// two labels meshed at once (mmTetrahedralMesh's labels apart) would draw from one interleaved
// sequence, and the meshes would depend on the timing. tetgen.cxx is compiled with rand and srand
// renamed to these (Filters/Core/CMakeLists.txt): the same calls, a sequence per thread, so every
// label's mesh is the one it gets alone.
#include <cstdint>

namespace
{
thread_local uint64_t State = 1;
}

extern "C" int mm_tetgen_rand() noexcept
{
  // Knuth's MMIX linear congruential generator; the high 31 bits (rand()'s range in glibc).
  State = State * 6364136223846793005ULL + 1442695040888963407ULL;
  return static_cast<int>(State >> 33);
}

extern "C" void mm_tetgen_srand(unsigned int seed) noexcept
{
  State = seed;
}
