// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file mmSimplexEditorDetail.h
 * @brief Private helpers of the simplex editor's files (editor, guard, operators, resolution
 * control): numbers and label sets as message text, a vertex's or an edge's position in a face,
 * the chain of a face's vertices between two positions, and the distance of two points.
 * Not part of the core's interface.
 */
#ifndef mmSimplexEditorDetail_h
#define mmSimplexEditorDetail_h

#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

namespace mm
{
namespace detail
{
template <typename T>
inline std::string Str(const T& x)
{
  std::ostringstream os;
  os << x;
  return os.str();
}

inline std::string SetStr(const std::vector<int64_t>& s)
{
  std::string out = "{";
  for (size_t i = 0; i < s.size(); ++i)
    out += (i ? ", " : "") + Str(s[i]);
  return out + "}";
}

// Position of the unordered edge {a, b} in the cycle f (edge i runs from f[i] to f[i+1]), -1.
inline int EdgePosition(const std::vector<int64_t>& f, int64_t a, int64_t b)
{
  const int k = static_cast<int>(f.size());
  for (int i = 0; i < k; ++i)
  {
    const int64_t x = f[i], y = f[(i + 1) % k];
    if ((x == a && y == b) || (x == b && y == a))
      return i;
  }
  return -1;
}

inline int Position(const std::vector<int64_t>& f, int64_t v)
{
  for (size_t i = 0; i < f.size(); ++i)
    if (f[i] == v)
      return static_cast<int>(i);
  return -1;
}

// f[from], f[from+1], ..., f[to] (cyclic, inclusive).
inline std::vector<int64_t> Chain(const std::vector<int64_t>& f, int from, int to)
{
  const int k = static_cast<int>(f.size());
  std::vector<int64_t> out;
  for (int i = from;; i = (i + 1) % k)
  {
    out.push_back(f[i]);
    if (i == to)
      break;
  }
  return out;
}

inline double Dist(const double* a, const double* b)
{
  return std::sqrt(
    (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}
}
}

#endif
