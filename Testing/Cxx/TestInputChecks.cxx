// SPDX-License-Identifier: BSD-3-Clause
// The checks made where data enters: NIfTI headers (valid NIfTI-1/-2 in both byte orders, each
// corruption with its exact message, the size check, and 300,000 seeded random corruptions
// that must always return and never read past the bytes given: run under ASan), and the
// winding of label surfaces (outward, inward, open, shared interfaces).
#include "mmMeshCheck.h"
#include "mmNiftiHeader.h"
#include "mmTestMacros.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace
{
template <typename T>
void Put(std::vector<unsigned char>& h, std::size_t at, T v, bool swap = false)
{
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (swap)
  {
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i)
    {
      std::swap(b[i], b[sizeof(T) - 1 - i]);
    }
  }
  std::memcpy(h.data() + at, b, sizeof(T));
}

/// A valid NIfTI-1 header of a 6 x 5 x 4 uint8 image (a single .nii, pixdim 1, no transform).
std::vector<unsigned char> Nifti1(bool swap = false)
{
  std::vector<unsigned char> h(348, 0);
  Put<int32_t>(h, 0, 348, swap);
  const int16_t dim[8] = { 3, 6, 5, 4, 1, 1, 1, 1 };
  for (int i = 0; i < 8; ++i)
  {
    Put<int16_t>(h, 40 + 2 * i, dim[i], swap);
  }
  Put<int16_t>(h, 70, 2, swap);
  Put<int16_t>(h, 72, 8, swap);
  for (int i = 0; i < 4; ++i)
  {
    Put<float>(h, 76 + 4 * i, 1.0f, swap);
  }
  Put<float>(h, 108, 352.0f, swap);
  std::memcpy(h.data() + 344, "n+1\0", 4);
  return h;
}

/// A valid NIfTI-2 header of a 7 x 3 x 2 x 2 int16 image with a rotated sform.
std::vector<unsigned char> Nifti2()
{
  std::vector<unsigned char> h(540, 0);
  Put<int32_t>(h, 0, 540);
  std::memcpy(h.data() + 4, "n+2\0\r\n\032\n", 8);
  Put<int16_t>(h, 12, 4);
  Put<int16_t>(h, 14, 16);
  const int64_t dim[8] = { 4, 7, 3, 2, 2, 1, 1, 1 };
  for (int i = 0; i < 8; ++i)
  {
    Put<int64_t>(h, 16 + 8 * i, dim[i]);
  }
  for (int i = 0; i < 4; ++i)
  {
    Put<double>(h, 104 + 8 * i, 0.5);
  }
  Put<int64_t>(h, 168, 544);
  Put<int32_t>(h, 348, 1);
  const double srow[12] = { 0, -0.5, 0, 10, 0.5, 0, 0, -3, 0, 0, 0.5, 7 };
  for (int i = 0; i < 12; ++i)
  {
    Put<double>(h, 400 + 8 * i, srow[i]);
  }
  return h;
}

std::string Check(const std::vector<unsigned char>& h, mm::NiftiHeader* out = nullptr)
{
  mm::NiftiHeader header;
  const std::string e = mm::CheckNiftiHeader(h.data(), h.size(), header);
  if (out)
  {
    *out = header;
  }
  return e;
}

void Refused(const std::vector<unsigned char>& h, const std::string& expected)
{
  const std::string e = Check(h);
  EXPECT(
    e.find(expected) != std::string::npos, "expected '%s', got '%s'", expected.c_str(), e.c_str());
}

void TestValidHeaders()
{
  mm::NiftiHeader h;
  EXPECT(Check(Nifti1(), &h).empty(), "valid NIfTI-1 refused: %s", Check(Nifti1()).c_str());
  EXPECT(h.Version == 1 && !h.Swapped && h.Datatype == 2 && h.VoxelBytes == 120 &&
      h.VoxelOffset == 352 && h.Dims[0] == 6 && h.Dims[2] == 4 && h.Dims[3] == 1,
    "NIfTI-1 fields");
  EXPECT(Check(Nifti1(true), &h).empty() && h.Swapped && h.VoxelBytes == 120,
    "byte-swapped NIfTI-1: %s", Check(Nifti1(true)).c_str());
  EXPECT(Check(Nifti2(), &h).empty(), "valid NIfTI-2 refused: %s", Check(Nifti2()).c_str());
  EXPECT(h.Version == 2 && h.Datatype == 4 && h.VoxelBytes == 7 * 3 * 2 * 2 * 2 &&
      h.VoxelOffset == 544 && h.SFormCode == 1,
    "NIfTI-2 fields");
  // The size check: exactly enough data passes, one byte less does not.
  mm::NiftiHeader one;
  Check(Nifti1(), &one);
  EXPECT(mm::CheckNiftiSize(one, 352 + 120, false, false, 0).empty(), "exact size refused");
  EXPECT(!mm::CheckNiftiSize(one, 352 + 119, false, false, 0).empty(), "short file accepted");
  EXPECT(mm::CheckNiftiSize(one, 1, true, false, 0).empty(), "gzip of 1 byte may hold 472");
  EXPECT(!mm::CheckNiftiSize(one, 352 + 120, false, false, 100).empty(), "memory limit");
}

void TestCorruptHeaders()
{
  auto h = Nifti1();
  Refused(std::vector<unsigned char>(h.begin(), h.begin() + 300), "shorter than a NIfTI header");
  h = Nifti1();
  Put<int32_t>(h, 0, 349);
  Refused(h, "neither 348 nor 540");
  h = Nifti1();
  std::memcpy(h.data() + 344, "abcd", 4);
  Refused(h, "The magic string is not");
  h = Nifti1();
  Put<int16_t>(h, 70, 77);
  Refused(h, "The datatype code 77 is not a NIfTI datatype");
  h = Nifti1();
  Put<int16_t>(h, 70, 32);
  Put<int16_t>(h, 72, 64);
  Refused(h, "The datatype is 32 (complex64), which cannot be read");
  h = Nifti1();
  Put<int16_t>(h, 72, 16);
  Refused(h, "bitpix is 16 but datatype 2 has 8 bits per voxel");
  h = Nifti1();
  Put<int16_t>(h, 40, 0);
  Refused(h, "dim[0] (the number of dimensions) is 0; it must be 1 to 7");
  h = Nifti1();
  Put<int16_t>(h, 44, -5);
  Refused(h, "dim[2] is -5; each of dim[1..3] must be 1 to 2147483647");
  h = Nifti1();
  Put<float>(h, 80, std::numeric_limits<float>::quiet_NaN());
  Refused(h, "pixdim[1] (the voxel size) is nan; it must be a finite, non-zero number");
  h = Nifti1();
  Put<float>(h, 88, 0.0f);
  Refused(h, "pixdim[3] (the voxel size) is 0");
  h = Nifti1();
  Put<float>(h, 108, -1.0f);
  Refused(h, "vox_offset (where the voxels start) is -1; it must be at least 348");
  h = Nifti1();
  Put<int16_t>(h, 254, 1); // sform_code 1, all-zero sform
  Refused(h, "but the sform's 3x3 part is singular (determinant 0)");
  h = Nifti1();
  Put<int16_t>(h, 254, 1);
  Put<float>(h, 280, std::numeric_limits<float>::infinity());
  Refused(h, "sform_code is 1 but the sform holds inf");
  h = Nifti1();
  Put<int16_t>(h, 252, 1);
  Put<float>(h, 256, 0.9f);
  Put<float>(h, 260, 0.9f);
  Refused(h, "above 1: it is not a rotation");
  // NIfTI-2: 64-bit dimensions that overflow 2^64 bytes, and a dimension above 2^31 - 1.
  auto g = Nifti2();
  Put<int64_t>(g, 24, int64_t(1) << 40);
  Refused(g, "dim[1] is 1099511627776");
  g = Nifti2();
  for (int i = 1; i <= 4; ++i)
  {
    Put<int64_t>(g, 16 + 8 * i, 2000000000);
  }
  Refused(g, "need more than 2^64 bytes");
}

void TestRandomCorruptions()
{
  std::mt19937_64 rng(15);
  const std::vector<unsigned char> bases[3] = { Nifti1(), Nifti1(true), Nifti2() };
  int accepted = 0, refused = 0;
  for (int trial = 0; trial < 300000; ++trial)
  {
    std::vector<unsigned char> h = bases[trial % 3];
    const int flips = 1 + static_cast<int>(rng() % 8);
    for (int f = 0; f < flips; ++f)
    {
      // Mostly the fields that matter (the first 120 bytes and the placement), sometimes any.
      const std::size_t at = rng() % 4 ? rng() % 120 : rng() % h.size();
      h[at] = static_cast<unsigned char>(rng());
    }
    if (trial % 7 == 0)
    {
      h.resize(rng() % (h.size() + 1)); // truncated: never read past the end (ASan)
    }
    mm::NiftiHeader out;
    const std::string e = mm::CheckNiftiHeader(h.data(), h.size(), out);
    if (!e.empty())
    {
      ++refused;
      continue;
    }
    ++accepted;
    long double bytes = 1;
    for (int i = 0; i < 7; ++i)
    {
      EXPECT(out.Dims[i] >= 1 && out.Dims[i] <= 2147483647, "trial %d: dim %d", trial, i);
      bytes *= out.Dims[i];
    }
    EXPECT(out.VoxelBytes > 0 && bytes < 1.9e19L && out.VoxelOffset >= 0,
      "trial %d: accepted an impossible size", trial);
  }
  std::printf("random corruptions: %d accepted, %d refused\n", accepted, refused);
  EXPECT(accepted > 1000 && refused > 100000, "both outcomes occur");
}

/// A box [x0, x1] x [0, 1] x [0, 1]: its 8 corners appended to `pts`, 12 outward triangles.
void Box(double x0, double x1, std::vector<double>& pts, std::vector<int64_t>& tris)
{
  const int64_t b = static_cast<int64_t>(pts.size() / 3);
  for (int k = 0; k < 8; ++k)
  {
    pts.insert(pts.end(), { k & 1 ? x1 : x0, k & 2 ? 1.0 : 0.0, k & 4 ? 1.0 : 0.0 });
  }
  const int64_t f[12][3] = { { 0, 2, 1 }, { 1, 2, 3 }, { 4, 5, 6 }, { 5, 7, 6 }, { 0, 1, 4 },
    { 1, 5, 4 }, { 2, 6, 3 }, { 3, 6, 7 }, { 0, 4, 2 }, { 2, 4, 6 }, { 1, 3, 5 }, { 3, 7, 5 } };
  for (const auto& t : f)
  {
    tris.insert(tris.end(), { b + t[0], b + t[1], b + t[2] });
  }
}

void TestWindings()
{
  std::vector<double> pts;
  std::vector<int64_t> tris;
  Box(0, 1, pts, tris);
  Box(3, 5, pts, tris);
  std::vector<int64_t> pairs;
  for (int t = 0; t < 24; ++t)
  {
    pairs.insert(pairs.end(), { t < 12 ? 1 : 2, 0 });
  }
  auto w = mm::LabelWindings(pts.data(), 24, tris.data(), pairs.data(), 0);
  EXPECT(w.size() == 2 && w[0].Label == 1 && std::fabs(w[0].Volume - 1) < 1e-12 && w[0].Closed &&
      w[1].Label == 2 && std::fabs(w[1].Volume - 2) < 1e-12 && w[1].Closed,
    "two outward boxes");
  // The same boxes with the pairs swapped (0, L): both inward.
  std::vector<int64_t> swapped(pairs);
  for (int t = 0; t < 24; ++t)
  {
    std::swap(swapped[2 * t], swapped[2 * t + 1]);
  }
  w = mm::LabelWindings(pts.data(), 24, tris.data(), swapped.data(), 0);
  EXPECT(w.size() == 2 && std::fabs(w[0].Volume + 1) < 1e-12 && std::fabs(w[1].Volume + 2) < 1e-12,
    "swapped pairs are inward");
  // Without its last triangle, box 2 is open.
  w = mm::LabelWindings(pts.data(), 23, tris.data(), pairs.data(), 0);
  EXPECT(w.size() == 2 && w[0].Closed && !w[1].Closed, "an open box is not closed");
  // Two boxes sharing the face x = 1: the shared face's triangles (pair 1, 2) count for both.
  std::vector<double> q;
  std::vector<int64_t> a, b;
  Box(0, 1, q, a);
  Box(1, 2, q, b);
  // Box b's face x = 1 (triangles 8, 9) coincides with box a's face x = 1 (triangles 10, 11):
  // keep a's (normal +x: from 1 into 2) and merge b's corners at x = 1 onto a's.
  std::vector<int64_t> shared, sharedPairs;
  for (int t = 0; t < 12; ++t)
  {
    shared.insert(shared.end(), a.begin() + 3 * t, a.begin() + 3 * t + 3);
    sharedPairs.insert(sharedPairs.end(), { 1, t >= 10 ? 2 : 0 });
  }
  const int64_t onto[8] = { 1, 8 + 1, 3, 8 + 3, 5, 8 + 5, 7, 8 + 7 };
  for (int t = 0; t < 12; ++t)
  {
    if (t == 8 || t == 9)
    {
      continue;
    }
    for (int c = 0; c < 3; ++c)
    {
      shared.push_back(onto[b[3 * t + c] - 8]);
    }
    sharedPairs.insert(sharedPairs.end(), { 2, 0 });
  }
  w = mm::LabelWindings(q.data(), 22, shared.data(), sharedPairs.data(), 0);
  EXPECT(w.size() == 2 && std::fabs(w[0].Volume - 1) < 1e-12 && w[0].Closed &&
      std::fabs(w[1].Volume - 1) < 1e-12 && w[1].Closed,
    "shared interface: volumes %g %g", w.size() > 0 ? w[0].Volume : 0.0,
    w.size() > 1 ? w[1].Volume : 0.0);
}
}

int main()
{
  TestValidHeaders();
  TestCorruptHeaders();
  TestRandomCorruptions();
  TestWindings();
  if (mmtest::Failures())
  {
    std::printf("%d failure(s)\n", mmtest::Failures());
    return 1;
  }
  std::printf("all input checks passed\n");
  return 0;
}
