// SPDX-License-Identifier: BSD-3-Clause
#include "mmCubeTables.h"

namespace mm
{
namespace
{
bool Connected(unsigned mask)
{
  if (mask == 0)
  {
    return false;
  }
  unsigned seen = mask & (~mask + 1u); // lowest set bit
  for (bool grew = true; grew;)
  {
    grew = false;
    for (const auto& e : CubeEdges)
    {
      const unsigned a = 1u << e[0], b = 1u << e[1];
      if ((mask & a) && (mask & b) && (((seen & a) != 0) != ((seen & b) != 0)))
      {
        seen |= a | b;
        grew = true;
      }
    }
  }
  return seen == mask;
}

std::array<bool, 256> BuildSimpleMaskTable()
{
  std::array<bool, 256> table{};
  for (unsigned m = 1; m < 255; ++m)
  {
    bool ok = Connected(m) && Connected(~m & 0xffu);
    for (int f = 0; ok && f < 6; ++f)
    {
      const int* c = FaceCorners[f];
      const bool a = (m >> c[0]) & 1u, b = (m >> c[1]) & 1u, cc = (m >> c[2]) & 1u,
                 d = (m >> c[3]) & 1u;
      if (a == cc && b == d && a != b)
      {
        ok = false;
      }
    }
    table[m] = ok;
  }
  return table;
}
}

const std::array<bool, 256>& SimpleMaskTable()
{
  static const std::array<bool, 256> table = BuildSimpleMaskTable();
  return table;
}
}
