// SPDX-License-Identifier: BSD-3-Clause
// EXPECT(condition, printf-style message): count and report a failed check, go on.
#ifndef mmTestMacros_h
#define mmTestMacros_h

#include <cstdio>

namespace mmtest
{
inline int& Failures()
{
  static int failures = 0;
  return failures;
}
}

#define EXPECT(cond, ...)                                                                          \
  do                                                                                               \
  {                                                                                                \
    if (!(cond))                                                                                   \
    {                                                                                              \
      std::printf("FAIL %s:%d: %s: ", __FILE__, __LINE__, #cond);                                  \
      std::printf(__VA_ARGS__);                                                                    \
      std::printf("\n");                                                                           \
      ++mmtest::Failures();                                                                        \
    }                                                                                              \
  } while (0)

#endif
