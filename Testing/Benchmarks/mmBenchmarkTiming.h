// SPDX-License-Identifier: BSD-3-Clause
// Wall-clock timing shared by the benchmarks.
#ifndef mmBenchmarkTiming_h
#define mmBenchmarkTiming_h

#include <algorithm>
#include <chrono>
#include <functional>
#include <vector>

namespace mmbench
{
/// Seconds one call of `fn` takes.
inline double Seconds(const std::function<void()>& fn)
{
  const auto a = std::chrono::steady_clock::now();
  fn();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
}

/// Median over `runs` timed calls of `fn`, each after an untimed `setup` (if any), following
/// one untimed warm-up (first-touch page faults of fresh allocations).
inline double Median(int runs, const std::function<void()>& setup, const std::function<void()>& fn)
{
  std::vector<double> t;
  if (setup)
    setup();
  fn();
  for (int r = 0; r < runs; ++r)
  {
    if (setup)
      setup();
    t.push_back(Seconds(fn));
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}
}

#endif
