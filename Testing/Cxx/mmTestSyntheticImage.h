// SPDX-License-Identifier: BSD-3-Clause
// A known-truth test image made from a label map: one intensity per label, touching labels at
// least `Contrast` apart, a smooth multiplicative bias field, a Gaussian partial-volume blur and
// Gaussian noise; seeded and deterministic. Two labels can be given one intensity (an invisible
// border). This is the generative model of SynthSeg (Billot et al., Medical Image Analysis
// 2023) reduced to what the deformation tests need: the image's edges are exactly the labels'
// surfaces, so a deformation that is right stays on them.
#ifndef mmTestSyntheticImage_h
#define mmTestSyntheticImage_h

#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkImageGaussianSmooth.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace mmtest
{
struct SyntheticImageOptions
{
  double Contrast = 100; ///< least intensity difference between touching labels
  double CNR = 6;        ///< contrast-to-noise ratio: the noise's sigma is Contrast / CNR
  double Blur = 0.6;     ///< Gaussian partial-volume blur, sigma in voxels (0: none)
  double Bias = 0.1;     ///< the multiplicative bias field's amplitude (1 +- Bias)
  unsigned Seed = 1;
  /// Pairs of labels given one intensity: their shared border is invisible.
  std::vector<std::pair<int, int>> SameIntensity;
};

/// Per label (background 0 included) its intensity: labels joined by SameIntensity form one
/// group; each group, in label order, takes a level k * Contrast (k = 1 .. the largest number of
/// touching groups + 1) in a seeded random order, the first that no touching group holds.
inline std::map<int, double> SyntheticIntensities(
  const std::vector<int>& voxels, const int d[3], const SyntheticImageOptions& o)
{
  std::map<int, int> group; // label -> representative
  for (int v : voxels)
    group.emplace(v, v);
  auto find = [&](int l)
  {
    while (group[l] != l)
      l = group[l];
    return l;
  };
  for (const auto& p : o.SameIntensity)
    if (group.count(p.first) && group.count(p.second))
      group[find(p.second)] = find(p.first);
  std::map<int, std::set<int>> touching;
  const int64_t step[3] = { 1, d[0], int64_t(d[0]) * d[1] };
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i)
      {
        const int64_t p = i + step[1] * j + step[2] * k;
        const int at[3] = { i, j, k };
        for (int a = 0; a < 3; ++a)
          if (at[a] + 1 < d[a] && voxels[p] != voxels[p + step[a]])
          {
            const int g = find(voxels[p]), h = find(voxels[p + step[a]]);
            if (g != h)
            {
              touching[g].insert(h);
              touching[h].insert(g);
            }
          }
      }
  std::mt19937 rng(o.Seed);
  std::map<int, int> level;
  // Levels 1 .. the largest number of touching groups + 1: always enough for a greedy choice,
  // and few, so that the intensities span a small multiple of the contrast (as in a real image).
  size_t most = 0;
  for (const auto& t : touching)
    most = std::max(most, t.second.size());
  const int levels = static_cast<int>(most) + 1;
  for (const auto& g : group)
  {
    if (find(g.first) != g.first)
      continue;
    std::vector<int> order(levels);
    for (int k = 0; k < levels; ++k)
      order[k] = k + 1;
    std::shuffle(order.begin(), order.end(), rng);
    for (int k : order)
    {
      bool free = true;
      for (int h : touching[g.first])
        free = free && !(level.count(h) && level[h] == k);
      if (free)
      {
        level[g.first] = k;
        break;
      }
    }
  }
  std::map<int, double> out;
  for (const auto& g : group)
    out[g.first] = o.Contrast * level[find(g.first)];
  return out;
}

/// The image of `labels` (same grid, origin, spacing and direction; float scalars named
/// "Intensity").
inline vtkSmartPointer<vtkImageData> SyntheticImage(
  vtkImageData* labels, const SyntheticImageOptions& o)
{
  int d[3];
  labels->GetDimensions(d);
  const int64_t count = int64_t(d[0]) * d[1] * d[2];
  vtkDataArray* in = labels->GetPointData()->GetScalars();
  std::vector<int> voxels(count);
  for (int64_t i = 0; i < count; ++i)
    voxels[i] = static_cast<int>(in->GetComponent(i, 0));
  const auto intensity = SyntheticIntensities(voxels, d, o);
  std::mt19937 rng(o.Seed + 1);
  std::uniform_real_distribution<double> phase(0, 2 * M_PI);
  double phi[3];
  for (double& p : phi)
    p = phase(rng);
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->CopyStructure(labels);
  image->SetDirectionMatrix(labels->GetDirectionMatrix());
  vtkNew<vtkFloatArray> values;
  values->SetName("Intensity");
  values->SetNumberOfTuples(count);
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i)
      {
        // One period of a product of sines over the grid: smooth, within 1 +- Bias.
        const double b = 1 +
          o.Bias * std::sin(2 * M_PI * i / d[0] + phi[0]) * std::sin(2 * M_PI * j / d[1] + phi[1]) *
            std::sin(2 * M_PI * k / d[2] + phi[2]);
        const int64_t p = i + int64_t(d[0]) * (j + int64_t(d[1]) * k);
        values->SetValue(p, static_cast<float>(b * intensity.at(voxels[p])));
      }
  image->GetPointData()->SetScalars(values);
  if (o.Blur > 0)
  {
    vtkNew<vtkImageGaussianSmooth> blur;
    blur->SetInputData(image);
    blur->SetDimensionality(3);
    blur->SetStandardDeviations(o.Blur, o.Blur, o.Blur);
    blur->SetRadiusFactors(4, 4, 4);
    blur->Update();
    image->GetPointData()->SetScalars(blur->GetOutput()->GetPointData()->GetScalars());
    image->GetPointData()->GetScalars()->SetName("Intensity");
  }
  if (o.CNR > 0)
  {
    std::normal_distribution<double> noise(0, o.Contrast / o.CNR);
    vtkDataArray* s = image->GetPointData()->GetScalars();
    for (int64_t p = 0; p < count; ++p)
      s->SetComponent(p, 0, s->GetComponent(p, 0) + noise(rng));
  }
  return image;
}
}

#endif
