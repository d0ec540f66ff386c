// SPDX-License-Identifier: BSD-3-Clause
// Resolution control: cell statistics and the automatic TO1/TO2/exchange passes toward a target
// cell area or count (ControlResolution, described in mmResolutionControl.h).
#include "mmResolutionControl.h"
#include "mmExactPredicates.h"
#include "mmIntersections.h"
#include "mmSimplexEditorDetail.h"
#include "mmSimplexTopology.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace mm
{
using namespace detail;

CellStatistics ComputeCellStatistics(const SimplexEditor& e)
{
  CellStatistics st;
  std::vector<double> areas;
  int64_t hexagons = 0, sides = 0;
  st.MinSides = std::numeric_limits<int64_t>::max();
  for (int64_t f = 0; f < e.NumberOfEditorFaces(); ++f)
  {
    if (!e.FaceAlive(f))
      continue;
    const int64_t twin = e.Twin(f);
    if (twin >= 0 && e.FaceLabel(twin) < e.FaceLabel(f))
      continue;
    areas.push_back(e.FaceArea(f));
    const int64_t k = static_cast<int64_t>(e.FaceVertices(f).size());
    hexagons += k == 6;
    sides += k;
    st.MinSides = std::min(st.MinSides, k);
    st.MaxSides = std::max(st.MaxSides, k);
  }
  for (int64_t v = 0; v < e.NumberOfEditorVertices(); ++v)
    st.Vertices += e.VertexAlive(v);
  st.Faces = static_cast<int64_t>(areas.size());
  if (areas.empty())
  {
    st.MinSides = 0;
    return st;
  }
  for (double a : areas)
    st.TotalArea += a;
  st.MeanArea = st.TotalArea / double(areas.size());
  double var = 0;
  for (double a : areas)
    var += (a - st.MeanArea) * (a - st.MeanArea);
  st.AreaCV = st.MeanArea > 0 ? std::sqrt(var / double(areas.size())) / st.MeanArea : 0;
  st.HexagonFraction = double(hexagons) / double(areas.size());
  st.MeanSides = double(sides) / double(areas.size());
  return st;
}

namespace
{
/**
 * An operator's message as a reason to count: numbers become N (the digits of a name such as
 * TO1 or 2-simplex are kept) and parentheses that list label sets ({...}) are left out.
 */
std::string Reason(const std::string& error)
{
  std::string out;
  for (size_t i = 0; i < error.size(); ++i)
  {
    const char c = error[i];
    const size_t close = c == '(' ? error.find(')', i) : std::string::npos;
    if (close != std::string::npos && error.find('{', i) < close)
    {
      i = close;
      while (!out.empty() && out.back() == ' ')
        out.pop_back();
      continue;
    }
    const bool digit = std::isdigit(static_cast<unsigned char>(c)) != 0;
    const bool named = i > 0 && std::isalpha(static_cast<unsigned char>(error[i - 1])) != 0;
    if (!digit || named || (i + 1 < error.size() && error[i + 1] == '-'))
      out += c;
    else if (out.empty() || out.back() != 'N')
      out += 'N';
  }
  return out;
}

/**
 * Counts an operator's outcome: accepted (error empty) in `accepted`, refused in r.Refused and
 * under its reason in r.Refusals.
 */
bool Accept(const std::string& error, int64_t& accepted, ResolutionResult& r)
{
  if (error.empty())
  {
    ++accepted;
    return true;
  }
  ++r.Refused;
  ++r.Refusals[Reason(error)];
  return false;
}

/**
 * The area band of ControlResolution leaves the count a few percent off its target: merge the
 * pairs with the smallest merged area (too many cells) or split the largest cells (too few),
 * as many as the difference, until the count is within 1 % (or no operator is accepted).
 */
template <typename Unique>
void TrimToCount(SimplexEditor& e, int64_t target, const Unique& unique, ResolutionResult& r)
{
  for (int round = 0; round < 32; ++round)
  {
    const int64_t diff = ComputeCellStatistics(e).Faces - target;
    if (std::llabs(diff) * 100 <= target)
      break;
    int64_t done = 0;
    if (diff < 0)
    {
      std::vector<std::pair<double, int64_t>> large;
      for (int64_t f = 0; f < e.NumberOfEditorFaces(); ++f)
        if (unique(f))
          large.emplace_back(-e.FaceArea(f), f);
      std::sort(large.begin(), large.end());
      for (size_t i = 0; i < large.size() && done < -diff; ++i)
      {
        if (!e.FaceAlive(large[i].second))
          continue;
        const bool ok = Accept(e.TO2(large[i].second), r.Splits, r);
        done += ok ? 1 : 0;
      }
    }
    else
    {
      struct Pair
      {
        double Area;
        int64_t U, W, F, G;
      };
      std::vector<Pair> pairs;
      for (int64_t f = 0; f < e.NumberOfEditorFaces(); ++f)
      {
        if (!unique(f))
          continue;
        const auto& c = e.FaceVertices(f);
        for (size_t i = 0; i < c.size(); ++i)
        {
          const int64_t u = c[i], w = c[(i + 1) % c.size()];
          const int64_t g = e.FaceAcross(f, u, w);
          if (g > f && e.FaceAlive(g))
            pairs.push_back({ e.FaceArea(f) + e.FaceArea(g), u, w, f, g });
        }
      }
      std::sort(
        pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.Area < b.Area; });
      for (size_t i = 0; i < pairs.size() && done < diff; ++i)
      {
        const Pair& c = pairs[i];
        if (!e.FaceAlive(c.F) || !e.FaceAlive(c.G) || !e.VertexAlive(c.U) || !e.VertexAlive(c.W))
          continue;
        const bool ok = Accept(e.TO1Edge(c.U, c.W), r.Merges, r);
        done += ok ? 1 : 0;
      }
    }
    if (!done)
      break;
  }
}

// One pass of ControlResolution's operators; each returns how many operations it accepted, or
// -1 when progress() asked to abort. The band: split faces above 1.5x the target area, merge
// pairs below 1.2x it, exchange toward 6-sided faces.
template <typename Unique>
int64_t SplitPass(SimplexEditor& e, double targetArea, const Unique& unique, ResolutionResult& r,
  const std::function<bool(double)>& progress, int pass, int maxPasses)
{
  int64_t changed = 0;
  // Splits, largest first.
  std::vector<std::pair<double, int64_t>> large;
  for (int64_t f = 0; f < e.NumberOfEditorFaces(); ++f)
    if (unique(f))
    {
      const double a = e.FaceArea(f);
      if (a > 1.5 * targetArea)
        large.emplace_back(-a, f);
    }
  std::sort(large.begin(), large.end());
  for (size_t i = 0; i < large.size(); ++i)
  {
    const int64_t f = large[i].second;
    if (!e.FaceAlive(f) || e.FaceArea(f) <= 1.5 * targetArea)
      continue;
    changed += Accept(e.TO2(f), r.Splits, r);
    if (progress && i % 256 == 0 &&
      !progress((pass + 0.5 * double(i) / double(large.size())) / maxPasses))
      return -1;
  }
  return changed;
}

template <typename Unique>
int64_t MergePass(SimplexEditor& e, double targetArea, const Unique& unique, ResolutionResult& r,
  const std::function<bool(double)>& progress, int pass, int maxPasses)
{
  int64_t changed = 0;
  // Merges, smallest merged area first, preferring merged faces near 6 sides.
  struct Candidate
  {
    double Key;
    int64_t U, W, F, G;
  };
  // Nothing changes while the candidates are listed: each face's area is worked out once.
  std::vector<double> areas(e.NumberOfEditorFaces(), -1.0);
  auto area = [&](int64_t f)
  {
    if (areas[f] < 0)
      areas[f] = e.FaceArea(f);
    return areas[f];
  };
  std::vector<Candidate> small;
  for (int64_t f = 0; f < e.NumberOfEditorFaces(); ++f)
  {
    if (!unique(f))
      continue;
    const double af = area(f);
    if (af >= 1.2 * targetArea)
      continue;
    const auto& c = e.FaceVertices(f);
    for (size_t i = 0; i < c.size(); ++i)
    {
      const int64_t u = c[i], w = c[(i + 1) % c.size()];
      small.push_back({ af, u, w, f, -1 });
    }
  }
  std::vector<Candidate> merges;
  for (const auto& c : small)
  {
    const int64_t g = e.FaceAcross(c.F, c.U, c.W);
    if (g < 0 || !e.FaceAlive(g))
      continue;
    const double sum = c.Key + area(g);
    if (sum >= 1.2 * targetArea)
      continue;
    const double sides = double(e.FaceVertices(c.F).size() + e.FaceVertices(g).size()) - 4.0;
    merges.push_back({ sum * (1.0 + 0.1 * std::fabs(sides - 6.0)), c.U, c.W, c.F, g });
  }
  std::sort(merges.begin(), merges.end(),
    [](const Candidate& a, const Candidate& b) { return a.Key < b.Key; });
  for (size_t i = 0; i < merges.size(); ++i)
  {
    const auto& c = merges[i];
    if (!e.FaceAlive(c.F) || !e.FaceAlive(c.G) || !e.VertexAlive(c.U) || !e.VertexAlive(c.W) ||
      e.FaceArea(c.F) + e.FaceArea(c.G) >= 1.2 * targetArea)
      continue;
    changed += Accept(e.TO1Edge(c.U, c.W), r.Merges, r);
    if (progress && i % 256 == 0 &&
      !progress((pass + 0.5 + 0.5 * double(i) / double(merges.size())) / maxPasses))
      return -1;
  }
  return changed;
}

template <typename Unique>
int64_t ExchangePass(SimplexEditor& e, const Unique& unique, ResolutionResult& r)
{
  int64_t changed = 0;
  // Exchanges toward 6-sided faces: sum over the four faces of (sides - 6)^2 must drop.
  for (int64_t f = 0; f < e.NumberOfEditorFaces(); ++f)
  {
    if (!unique(f))
      continue;
    const auto c = e.FaceVertices(f);
    if (c.size() <= 6)
      continue;
    for (size_t i = 0; i < c.size(); ++i)
    {
      const int64_t u = c[i], w = c[(i + 1) % c.size()];
      if (!e.FaceAlive(f) || !e.VertexAlive(u) || !e.VertexAlive(w))
        break;
      const int64_t g = e.FaceAcross(f, u, w);
      if (g < 0)
        continue;
      // The faces at the ends: u's and w's third faces.
      int64_t ends[2] = { -1, -1 };
      for (int x = 0; x < 2; ++x)
      {
        const int64_t v = x == 0 ? u : w;
        const auto& fv = e.FaceVertices(f);
        const int64_t prevOrNext = fv[(Position(fv, v) + (x == 0 ? fv.size() - 1 : 1)) % fv.size()];
        const int64_t across = e.FaceAcross(f, v, prevOrNext);
        ends[x] = across;
      }
      if (ends[0] < 0 || ends[1] < 0)
        continue;
      auto dev = [&](int64_t h, int d)
      {
        const double k = double(e.FaceVertices(h).size()) + d - 6.0;
        return k * k;
      };
      const double before = dev(f, 0) + dev(g, 0) + dev(ends[0], 0) + dev(ends[1], 0);
      const double after = dev(f, -1) + dev(g, -1) + dev(ends[0], 1) + dev(ends[1], 1);
      if (after >= before)
        continue;
      changed += Accept(e.Exchange(u, w), r.Exchanges, r);
      break;
    }
  }
  return changed;
}
}

std::string ControlResolution(SimplexEditor& e, double targetArea, int64_t targetCount,
  int maxPasses, ResolutionResult& r, const std::function<bool(double)>& progress)
{
  r = ResolutionResult();
  r.Before = ComputeCellStatistics(e);
  if (targetArea <= 0 && targetCount > 0)
    targetArea = r.Before.TotalArea / double(targetCount);
  if (!(targetArea > 0))
    return "the target cell area or count must be positive";
  r.TargetArea = targetArea;
  auto unique = [&](int64_t f)
  {
    if (!e.FaceAlive(f))
      return false;
    const int64_t twin = e.Twin(f);
    return !(twin >= 0 && e.FaceLabel(twin) < e.FaceLabel(f));
  };
  // Every operation is checked against the centroid triangle dual before it commits; the
  // result is meant to be converted with Centroid placement (GuardedPlacement = 0).
  e.SetGuardCrossings(true);
  for (int pass = 0; pass < maxPasses; ++pass)
  {
    const int64_t splits = SplitPass(e, targetArea, unique, r, progress, pass, maxPasses);
    const int64_t merges =
      splits < 0 ? -1 : MergePass(e, targetArea, unique, r, progress, pass, maxPasses);
    if (splits < 0 || merges < 0)
      return "aborted";
    const int64_t exchanges = ExchangePass(e, unique, r);
    r.Passes = pass + 1;
    if (splits + merges + exchanges == 0)
      break;
  }
  if (targetCount > 0)
    TrimToCount(e, targetCount, unique, r);
  e.SetGuardCrossings(false);
  r.After = ComputeCellStatistics(e);
  return std::string();
}
}
