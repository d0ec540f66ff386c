// SPDX-License-Identifier: BSD-3-Clause
// Every 2x2x2 corner configuration with 2, 3 and 4 labels (256 + 6,561 + 65,536), padded
// into a 4x4x4 block: every label's surface is closed, 2-manifold, outward oriented, has no
// duplicate triangles, and its Euler characteristic is 2 chi(K_L) (see mmTestUtilities.h).
// Both connectivity rules (diagonal contacts joined, or kept apart) are checked.
#include "mmTestMacros.h"
#include "mmTestUtilities.h"

#include <cstdlib>

int main(int argc, char* argv[])
{
  const int maxLabels = argc > 1 ? std::atoi(argv[1]) : 4;
  for (int join = 1; join >= 0; --join)
    for (int n = 2; n <= maxLabels; ++n)
    {
      int64_t configs = 1;
      for (int c = 0; c < 8; ++c)
        configs *= n;
      int64_t tris = 0, decomposed = 0;
      int localFailures = 0;
      for (int64_t code = 0; code < configs; ++code)
      {
        mmtest::Volume v{ { 2, 2, 2 }, std::vector<int>(8) };
        int64_t x = code;
        for (int c = 0; c < 8; ++c)
        {
          v.Labels[c] = static_cast<int>(x % n); // 0 is the background
          x /= n;
        }
        int c8[8];
        std::copy(v.Labels.begin(), v.Labels.end(), c8);
        decomposed += mm::DualContouring<int>::NeedsDecomposition(c8, 0) ? 1 : 0;
        const int f = mmtest::CheckBlock(mmtest::Pad(v), "config " + std::to_string(code), &tris,
          mm::Placement::MassPoint, join != 0);
        EXPECT(f == 0, "%s, %d labels: configuration %lld",
          join ? "join diagonals" : "face contacts only", n, (long long)code);
        localFailures += f;
        if (f && localFailures > 20)
          break;
      }
      std::printf("%s, %d labels: %lld configurations, %lld decomposed cubes, %lld triangles, "
                  "%d violations\n",
        join ? "join diagonals" : "face contacts only", n, (long long)configs,
        (long long)decomposed, (long long)tris, localFailures);
    }
  return mmtest::Failures() ? EXIT_FAILURE : EXIT_SUCCESS;
}
