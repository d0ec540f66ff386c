// SPDX-License-Identifier: BSD-3-Clause
// Included first into tetgen.cxx only (Filters/Core/CMakeLists.txt): the C library's headers as
// they are, then rand and srand renamed to the per-thread sequence of mmTetGenRandom.cxx.
#ifndef mmTetGenRandom_h
#define mmTetGenRandom_h

#include <cstdlib>
#include <stdlib.h>

extern "C" int mm_tetgen_rand() noexcept;
extern "C" void mm_tetgen_srand(unsigned int seed) noexcept;
#define rand mm_tetgen_rand
#define srand mm_tetgen_srand

#endif
