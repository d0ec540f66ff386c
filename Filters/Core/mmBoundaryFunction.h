// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file mmBoundaryFunction.h
 * @brief Feng-style boundary function: per-point crossing weights from blurred indicators.
 *
 * For every label s, the indicator of s is blurred once with a fixed 3x3x3 kernel (centre
 * 0.196488, face 0.105987, edge 0.0571701, corner 0.030838, normalised by the taps that lie
 * inside the block). The weight of a point is the largest minus the second-largest blurred
 * indicator at that point. Used as crossing weights (t = w_p / (w_p + w_q)) it moves the
 * crossings off the voxel mid-points toward the smoother boundary without changing which
 * edges cross, so topology and manifoldness are unaffected. Points whose 26 neighbours all
 * share their label get weight 1 (they never end a crossing edge).
 */
#ifndef mmBoundaryFunction_h
#define mmBoundaryFunction_h

#include <vtkSMPTools.h>

#include <cstdint>

namespace mm
{
template <typename T>
void ComputeBoundaryFunction(const T* labels, const int dims[3], float* weights)
{
  static const double kernel[4] = { 0.196488, 0.105987, 0.0571701, 0.030838 };
  const int64_t nx = dims[0], ny = dims[1], nz = dims[2];
  vtkSMPTools::For(0, nz,
    [&](int64_t kb, int64_t ke)
    {
      for (int64_t k = kb; k < ke; ++k)
      {
        for (int64_t j = 0; j < ny; ++j)
        {
          for (int64_t i = 0; i < nx; ++i)
          {
            const int64_t p = i + nx * (j + ny * k);
            const T self = labels[p];
            T lab[27];
            double acc[27];
            int n = 0;
            double total = 0;
            bool uniform = true;
            for (int dk = -1; dk <= 1; ++dk)
            {
              const int64_t kk = k + dk;
              if (kk < 0 || kk >= nz)
                continue;
              for (int dj = -1; dj <= 1; ++dj)
              {
                const int64_t jj = j + dj;
                if (jj < 0 || jj >= ny)
                  continue;
                for (int di = -1; di <= 1; ++di)
                {
                  const int64_t ii = i + di;
                  if (ii < 0 || ii >= nx)
                    continue;
                  const T v = labels[ii + nx * (jj + ny * kk)];
                  const double w = kernel[(di != 0) + (dj != 0) + (dk != 0)];
                  total += w;
                  uniform = uniform && v == self;
                  int s = 0;
                  while (s < n && lab[s] != v)
                    ++s;
                  if (s == n)
                  {
                    lab[n] = v;
                    acc[n++] = 0;
                  }
                  acc[s] += w;
                }
              }
            }
            if (uniform)
            {
              weights[p] = 1.0f;
              continue;
            }
            double best1 = 0, best2 = 0;
            for (int s = 0; s < n; ++s)
            {
              const double b = acc[s] / total;
              if (b > best1)
              {
                best2 = best1;
                best1 = b;
              }
              else if (b > best2)
              {
                best2 = b;
              }
            }
            weights[p] = static_cast<float>(best1 - best2);
          }
        }
      }
    });
}
}

#endif
