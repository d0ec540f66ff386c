// SPDX-License-Identifier: BSD-3-Clause
#include "mmSimplexDeformation.h"

#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace mm
{
double WorldImage::Sample(const double x[3]) const
{
  // Continuous index: D^T (x - origin) / spacing.
  double d[3] = { x[0] - this->Origin[0], x[1] - this->Origin[1], x[2] - this->Origin[2] };
  double c[3];
  for (int a = 0; a < 3; ++a)
  {
    c[a] =
      (this->Direction[a] * d[0] + this->Direction[3 + a] * d[1] + this->Direction[6 + a] * d[2]) /
      this->Spacing[a];
  }
  int i0[3];
  double f[3];
  for (int a = 0; a < 3; ++a)
  {
    if (!(c[a] >= 0) || c[a] > this->Dims[a] - 1)
      return 0.0;
    i0[a] = std::min(static_cast<int>(c[a]), std::max(0, this->Dims[a] - 2));
    f[a] = c[a] - i0[a];
  }
  const int64_t sx = 1, sy = this->Dims[0], sz = int64_t(this->Dims[0]) * this->Dims[1];
  const int64_t base = i0[0] + sy * i0[1] + sz * i0[2];
  double v = 0;
  for (int corner = 0; corner < 8; ++corner)
  {
    const int dx = corner & 1, dy = (corner >> 1) & 1, dz = (corner >> 2) & 1;
    if ((dx && this->Dims[0] == 1) || (dy && this->Dims[1] == 1) || (dz && this->Dims[2] == 1))
      continue;
    const double w = (dx ? f[0] : 1 - f[0]) * (dy ? f[1] : 1 - f[1]) * (dz ? f[2] : 1 - f[2]);
    v += w * this->Values[base + dx * sx + dy * sy + dz * sz];
  }
  return v;
}

namespace
{
// The three neighbours of v in slot s, counter-clockwise seen from outside the label: the
// successors of v in its faces taken in the faces' cyclic order.
void OrderNeighbours(
  const SimplexMesh& mesh, const std::vector<int64_t>& vf, int64_t v, int s, int64_t out[3])
{
  const int64_t m = mesh.Pairs[2 * v + s];
  int64_t pred[3], succ[3];
  for (int j = 0; j < 3; ++j)
  {
    const int64_t f = vf[6 * v + 3 * s + j];
    const int64_t b = mesh.FaceOffsets[f], e = mesh.FaceOffsets[f + 1];
    for (int64_t i = b; i < e; ++i)
    {
      if (mesh.FaceVerts[i] != v)
        continue;
      pred[j] = mesh.FaceVerts[i > b ? i - 1 : e - 1];
      succ[j] = mesh.FaceVerts[i + 1 < e ? i + 1 : b];
      if (mesh.FacePairs[2 * f] != m)
        std::swap(pred[j], succ[j]);
    }
  }
  // Face order: the face after F is the one whose successor is F's predecessor.
  int cur = 0;
  for (int c = 0; c < 3; ++c)
  {
    out[c] = succ[cur];
    int next = 0;
    for (int j = 0; j < 3; ++j)
      if (succ[j] == pred[cur])
        next = j;
    cur = next;
  }
}

struct Frame
{
  double C[3], N[3], R, Psi;
};

// Centroid, unit normal (counter-clockwise order), circumradius and normalised height.
inline Frame FrameOf(const double* p, const double* a, const double* b, const double* c)
{
  Frame fr;
  for (int d = 0; d < 3; ++d)
    fr.C[d] = (a[d] + b[d] + c[d]) / 3.0;
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double w[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  double n[3] = { u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0] };
  const double twiceArea = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  for (int d = 0; d < 3; ++d)
    fr.N[d] = twiceArea > 0 ? n[d] / twiceArea : 0.0;
  const double la = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  const double lb = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  const double v[3] = { c[0] - b[0], c[1] - b[1], c[2] - b[2] };
  const double lc = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  fr.R = twiceArea > 0 ? la * lb * lc / (2.0 * twiceArea) : 0.0;
  const double h =
    (p[0] - fr.C[0]) * fr.N[0] + (p[1] - fr.C[1]) * fr.N[1] + (p[2] - fr.C[2]) * fr.N[2];
  fr.Psi = fr.R > 0 ? h / fr.R : 0.0;
  return fr;
}
}

SimplexDeformer::SimplexDeformer(const SimplexMesh& mesh, const WorldImage* edges,
  const DeformationParameters& p, const WorldImage* intensity)
  : Mesh(mesh)
  , Edges(edges)
  , Intensity(p.EdgePolarity ? intensity : nullptr)
  , Params(p)
  , P(mesh.Points)
  , Prev(mesh.Points)
{
  const int64_t nv = mesh.NumberOfVertices();
  this->Ordered.assign(6 * nv, -1);
  const std::vector<int64_t> vf = VertexFaceTable(mesh);
  vtkSMPTools::For(0, nv, 2048,
    [&](int64_t b, int64_t e)
    {
      for (int64_t v = b; v < e; ++v)
        for (int s = 0; s < 2; ++s)
          if (vf[6 * v + 3 * s] >= 0)
            OrderNeighbours(mesh, vf, v, s, &this->Ordered[6 * v + 3 * s]);
    });
  // Polarity per material: the sign of (inside - outside) intensity across the initial
  // surface, summed over the material's vertices and the search window.
  this->Polarity.assign(2 * nv, 0);
  if (this->Intensity && p.SearchSamples > 0 && p.SearchDistance > 0)
  {
    std::map<int64_t, double> contrast;
    for (int64_t v = 0; v < nv; ++v)
      for (int s = 0; s < 2; ++s)
      {
        const int64_t* nb = &this->Ordered[6 * v + 3 * s];
        if (nb[0] < 0)
          continue;
        const Frame fr =
          FrameOf(&this->P[3 * v], &this->P[3 * nb[0]], &this->P[3 * nb[1]], &this->P[3 * nb[2]]);
        double sum = 0;
        for (int k = 1; k <= 4; ++k)
        {
          const double d = 0.25 * k * p.SearchDistance;
          const double in[3] = { this->P[3 * v] - d * fr.N[0], this->P[3 * v + 1] - d * fr.N[1],
            this->P[3 * v + 2] - d * fr.N[2] };
          const double out[3] = { this->P[3 * v] + d * fr.N[0], this->P[3 * v + 1] + d * fr.N[1],
            this->P[3 * v + 2] + d * fr.N[2] };
          sum += this->Intensity->Sample(in) - this->Intensity->Sample(out);
        }
        contrast[mesh.Pairs[2 * v + s]] += sum;
      }

    for (int64_t v = 0; v < nv; ++v)
      for (int s = 0; s < 2; ++s)
      {
        if (this->Ordered[6 * v + 3 * s] < 0)
          continue;
        const double c = contrast[mesh.Pairs[2 * v + s]];
        this->Polarity[2 * v + s] = c > 0 ? 1 : (c < 0 ? -1 : 0);
      }
  }
}

void SimplexDeformer::SetState(
  const std::vector<double>& current, const std::vector<double>& previous)
{
  this->P = current;
  this->Prev = previous;
}

void SimplexDeformer::Normal(int64_t v, int s, double n[3]) const
{
  const int64_t* nb = &this->Ordered[6 * v + 3 * s];
  const Frame fr =
    FrameOf(&this->P[3 * v], &this->P[3 * nb[0]], &this->P[3 * nb[1]], &this->P[3 * nb[2]]);
  std::copy(fr.N, fr.N + 3, n);
}

IterationStatistics SimplexDeformer::Step()
{
  const int64_t nv = this->Mesh.NumberOfVertices();
  const auto& P = this->P;
  // Local frames (and normalised heights) per (vertex, slot), used by both passes.
  std::vector<Frame> frames(2 * nv);
  vtkSMPTools::For(0, nv, 2048,
    [&](int64_t b, int64_t e)
    {
      for (int64_t v = b; v < e; ++v)
        for (int s = 0; s < 2; ++s)
        {
          const int64_t* nb = &this->Ordered[6 * v + 3 * s];
          if (nb[0] < 0)
            continue;
          frames[2 * v + s] = FrameOf(&P[3 * v], &P[3 * nb[0]], &P[3 * nb[1]], &P[3 * nb[2]]);
        }
    });
  std::vector<double> next(3 * nv);
  vtkSMPThreadLocal<std::vector<double>> samples;
  std::vector<double> fint(nv, 0.0), fext(nv, 0.0);
  const auto& prm = this->Params;
  vtkSMPTools::For(0, nv, 2048,
    [&](int64_t b, int64_t e)
    {
      std::vector<double>& vals = samples.Local();
      for (int64_t v = b; v < e; ++v)
      {
        double sum[3] = { 0, 0, 0 };
        int copies = 0;
        double fi = 0, fe = 0;
        for (int s = 0; s < 2; ++s)
        {
          const int64_t* nb = &this->Ordered[6 * v + 3 * s];
          if (nb[0] < 0)
            continue;
          const int64_t m = this->Mesh.Pairs[2 * v + s];
          const Frame& fr = frames[2 * v + s];
          // Reference height: mean psi over v and its neighbours in this label.
          double target = frames[2 * v + s].Psi;
          for (int k = 0; k < 3; ++k)
          {
            const int64_t w = nb[k];
            const int sw = this->Mesh.Pairs[2 * w] == m ? 0 : 1;
            target += frames[2 * w + sw].Psi;
          }
          target /= 4.0;
          double f[3], g[3] = { 0, 0, 0 };
          // The height that continues the neighbours' curvature, bounded by the local edge
          // length: with nearly collinear neighbours R is huge and target * R meaningless.
          double edge = 0;
          for (int k = 0; k < 3; ++k)
          {
            const double* q = &P[3 * nb[k]];
            edge += std::sqrt((q[0] - P[3 * v]) * (q[0] - P[3 * v]) +
                      (q[1] - P[3 * v + 1]) * (q[1] - P[3 * v + 1]) +
                      (q[2] - P[3 * v + 2]) * (q[2] - P[3 * v + 2])) /
              3.0;
          }
          const double height = std::max(-edge, std::min(edge, target * fr.R));
          for (int d = 0; d < 3; ++d)
            f[d] = fr.C[d] + height * fr.N[d] - P[3 * v + d];
          if (this->Edges && prm.Beta != 0 && prm.SearchSamples > 0)
          {
            const int ns = prm.SearchSamples;
            const double h = prm.SearchDistance / ns;
            const int pol = this->Polarity[2 * v + s];
            vals.resize(pol ? 2 * (2 * ns + 1) : 2 * ns + 1);
            double* ivals = pol ? vals.data() + 2 * ns + 1 : nullptr;
            for (int k = -ns; k <= ns; ++k)
            {
              const double sd = h * k;
              const double x[3] = { P[3 * v] + sd * fr.N[0], P[3 * v + 1] + sd * fr.N[1],
                P[3 * v + 2] + sd * fr.N[2] };
              vals[k + ns] = this->Edges->Sample(x);
              if (pol)
                ivals[k + ns] = this->Intensity->Sample(x);
            }
            // The current offset from the initial position along the normal (capture range).
            const double* p0 = &this->Mesh.Points[3 * v];
            const double offset = (P[3 * v] - p0[0]) * fr.N[0] + (P[3 * v + 1] - p0[1]) * fr.N[1] +
              (P[3 * v + 2] - p0[2]) * fr.N[2];
            // The strongest edge (nearest on ties) whose intensity changes the material's way.
            int bestK = ns + 1;
            for (int k = -ns; k <= ns; ++k)
            {
              if (prm.CaptureRange > 0 && std::fabs(offset + h * k) > prm.CaptureRange)
                continue;
              if (pol)
              {
                const double fall =
                  ivals[std::max(k - 1, -ns) + ns] - ivals[std::min(k + 1, ns) + ns];
                if (fall * pol <= 0)
                  continue;
              }
              if (bestK > ns || vals[k + ns] > vals[bestK + ns] ||
                (vals[k + ns] == vals[bestK + ns] && std::abs(k) < std::abs(bestK)))
                bestK = k;
            }
            if (bestK > ns)
              bestK = 0; // no edge of the right direction: no image force (weight 0 below)
            // Sub-sample peak: the vertex of the parabola through the best sample and its
            // neighbours.
            double bestS = h * bestK;
            if (bestK > -ns && bestK < ns)
            {
              const double a = vals[bestK + ns - 1], b = vals[bestK + ns], c = vals[bestK + ns + 1];
              const double den = a - 2 * b + c;
              if (den < 0 && b >= a && b >= c) // a local maximum: offset within half a step
                bestS += h * 0.5 * (a - c) / den;
            }
            // Weighted by the edge's contrast over the value here, so that a vertex already on
            // the strongest edge, or in a region without a clear edge, is not pushed around.
            // Where the value here belongs to an edge of the wrong direction, the contrast is
            // taken over the profile's mean instead.
            const double top = vals[bestK + ns];
            double here = vals[ns];
            if (pol && (ivals[ns - 1] - ivals[ns + 1]) * pol <= 0)
            {
              here = 0;
              for (int k = 0; k <= 2 * ns; ++k)
                here += vals[k] / (2 * ns + 1);
            }
            const double weight =
              top > 0 && bestK != 0 ? std::max(0.0, std::min(1.0, (top - here) / top)) : 0.0;
            for (int d = 0; d < 3; ++d)
              g[d] = weight * bestS * fr.N[d];
          }
          for (int d = 0; d < 3; ++d)
            sum[d] += P[3 * v + d] + (1.0 - prm.Gamma) * (P[3 * v + d] - this->Prev[3 * v + d]) +
              prm.Alpha * f[d] + prm.Beta * g[d];
          fi += std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
          fe += std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
          ++copies;
        }
        for (int d = 0; d < 3; ++d)
          next[3 * v + d] = copies ? sum[d] / copies : P[3 * v + d];
        fint[v] = copies ? fi / copies : 0;
        fext[v] = copies ? fe / copies : 0;
      }
    });
  IterationStatistics st;
  for (int64_t v = 0; v < nv; ++v)
  {
    const double dx = next[3 * v] - P[3 * v], dy = next[3 * v + 1] - P[3 * v + 1],
                 dz = next[3 * v + 2] - P[3 * v + 2];
    const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
    st.MeanDisplacement += d;
    st.MaxDisplacement = std::max(st.MaxDisplacement, d);
    st.MeanInternal += fint[v];
    st.MeanExternal += fext[v];
  }
  if (nv)
  {
    st.MeanDisplacement /= double(nv);
    st.MeanInternal /= double(nv);
    st.MeanExternal /= double(nv);
  }
  this->Prev.swap(this->P);
  this->P.swap(next);
  return st;
}
}
