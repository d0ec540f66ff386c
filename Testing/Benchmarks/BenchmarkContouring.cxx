// SPDX-License-Identifier: BSD-3-Clause
// Benchmark (not a test): vtkMultiMaterialDualContouring against vtkDiscreteFlyingEdges3D
// (DFE) and vtkDiscreteMarchingCubes (DMC), all labels in one call, in one process; median
// of N runs per backend (Sequential, STDThread); time ratios against DFE; triangles; the
// memory a filter adds (peak resident size of a forked child that runs it once, minus the
// child's resident size at the fork).
//
// Usage: BenchmarkContouring <shared data dir> [runs=5] [--quick]
#include "mmTestReaders.h"
#include "vtkMultiMaterialDualContouring.h"

#include <vtkDataArray.h>
#include <vtkDiscreteFlyingEdges3D.h>
#include <vtkDiscreteMarchingCubes.h>
#include <vtkImageData.h>
#include <vtkMetaImageReader.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnsignedShortArray.h>
#include <vtksys/SystemTools.hxx>

#include <malloc.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace
{
vtkSmartPointer<vtkImageData> Read(const std::string& path)
{
  return mmtest::ReadImage(path);
}

// Voronoi label volume of n^3 voxels with `labels` labels (1..labels) in a background ball.
vtkSmartPointer<vtkImageData> Synthetic(int n, int labels, unsigned seed)
{
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(n, n, n);
  vtkNew<vtkUnsignedShortArray> a;
  a->SetName("labels");
  a->SetNumberOfValues(vtkIdType(n) * n * n);
  std::mt19937 rng(seed);
  std::vector<std::array<double, 3>> sites(labels);
  for (auto& s : sites)
    for (auto& c : s)
      c = std::uniform_real_distribution<double>(0.1, 0.9)(rng);
  vtkSMPTools::For(0, n,
    [&](vtkIdType kb, vtkIdType ke)
    {
      for (vtkIdType k = kb; k < ke; ++k)
        for (int j = 0; j < n; ++j)
          for (int i = 0; i < n; ++i)
          {
            const double x = (i + 0.5) / n, y = (j + 0.5) / n, z = (k + 0.5) / n;
            unsigned short l = 0;
            if ((x - .5) * (x - .5) + (y - .5) * (y - .5) + (z - .5) * (z - .5) < 0.2)
            {
              double best = 1e30;
              for (int s = 0; s < labels; ++s)
              {
                const double d = (x - sites[s][0]) * (x - sites[s][0]) +
                  (y - sites[s][1]) * (y - sites[s][1]) + (z - sites[s][2]) * (z - sites[s][2]);
                if (d < best)
                {
                  best = d;
                  l = static_cast<unsigned short>(s + 1);
                }
              }
            }
            a->SetValue(i + vtkIdType(n) * (j + vtkIdType(n) * k), l);
          }
    });
  img->GetPointData()->SetScalars(a);
  return img;
}

std::vector<double> PresentLabels(vtkImageData* img)
{
  std::set<double> s;
  vtkDataArray* a = img->GetPointData()->GetScalars();
  double last = -1e300;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    const double v = a->GetComponent(i, 0);
    if (v != last)
    {
      s.insert(v);
      last = v;
    }
  }
  s.erase(0.0);
  return std::vector<double>(s.begin(), s.end());
}

long StatusKB(const char* key)
{
  FILE* f = std::fopen("/proc/self/status", "r");
  char line[256];
  long kb = 0;
  while (f && std::fgets(line, sizeof(line), f))
  {
    if (std::strncmp(line, key, std::strlen(key)) == 0)
      kb = std::atol(line + std::strlen(key));
  }
  if (f)
    std::fclose(f);
  return kb;
}

struct Timing
{
  double Median = 0;
  vtkIdType Triangles = 0;
  long PeakMB = 0;
};

Timing Measure(const std::function<vtkIdType()>& run, int runs, bool memory)
{
  std::vector<double> t;
  Timing out;
  for (int r = 0; r < runs; ++r)
  {
    const auto t0 = std::chrono::steady_clock::now();
    out.Triangles = run();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  out.Median = t[t.size() / 2];
  if (memory)
  {
    // Memory the filter adds: the child's high-water mark minus its resident size at the fork
    // (a forked child inherits the parent's resident pages).
    std::fflush(stdout);
    int fds[2];
    if (pipe(fds) == 0)
    {
      const pid_t pid = fork();
      if (pid == 0)
      {
        close(fds[0]);
        // Give the parent's free heap back to the kernel and reset the high-water mark, so
        // the filter's allocations show up as growth.
        malloc_trim(0);
        if (FILE* f = std::fopen("/proc/self/clear_refs", "w"))
        {
          std::fputs("5", f);
          std::fclose(f);
        }
        const long before = StatusKB("VmRSS:");
        run();
        const long grown = (StatusKB("VmHWM:") - before) / 1024;
        if (write(fds[1], &grown, sizeof(grown)) != sizeof(grown))
          _exit(1);
        _exit(0);
      }
      close(fds[1]);
      long grown = 0;
      if (read(fds[0], &grown, sizeof(grown)) == sizeof(grown))
        out.PeakMB = grown;
      close(fds[0]);
      int status;
      waitpid(pid, &status, 0);
    }
  }
  return out;
}

vtkIdType RunOurs(vtkImageData* img)
{
  vtkNew<vtkMultiMaterialDualContouring> f;
  f->SetInputData(img);
  f->Update();
  return f->GetOutput()->GetNumberOfCells();
}

// DFE and DMC, every present label in one call, no normals or gradients.
template <typename Filter>
vtkIdType RunDiscrete(vtkImageData* img, const std::vector<double>& labels)
{
  vtkNew<Filter> f;
  f->SetInputData(img);
  f->SetNumberOfContours(static_cast<int>(labels.size()));
  for (size_t i = 0; i < labels.size(); ++i)
    f->SetValue(static_cast<int>(i), labels[i]);
  f->ComputeNormalsOff();
  f->ComputeGradientsOff();
  f->ComputeScalarsOn();
  f->Update();
  return f->GetOutput()->GetNumberOfCells();
}
}

int main(int argc, char* argv[])
{
  const std::string dir = argc > 1 ? argv[1] : "../shared/data";
  const int runs = argc > 2 ? std::atoi(argv[2]) : 5;
  const bool once = argc > 3 && std::string(argv[3]) == "--once";
  const bool quick = once || (argc > 3 && std::string(argv[3]) == "--quick");
  struct Volume
  {
    std::string Name;
    vtkSmartPointer<vtkImageData> Image;
  };
  std::vector<Volume> volumes;
  auto add = [&](const std::string& name, const std::string& file)
  {
    const std::string path = dir + "/" + file;
    if (vtksys::SystemTools::FileExists(path))
      volumes.push_back({ name, Read(path) });
    else
      std::printf("skipping %s (no %s)\n", name.c_str(), path.c_str());
  };
  if (!once)
  {
    add("CIT168 (32 labels)", "brain_cit168_subcortical/CIT168_maxprob_thr25_on_T1w_grid.mha");
    add("AAL (116 labels)", "brain_colin27_aal/aal.nii.gz");
    add("TotalSegmentator (61 labels)",
      "ct_abdomen_totalsegmentator/example_seg_fast_force_split.nii.gz");
  }
  add("frog (25 labels)", "frog_tissue_labels/frogtissue.mhd");
  if (!volumes.empty() && volumes.back().Name.rfind("frog", 0) == 0)
  {
    // The frog's body mask: one label, DFE's best case.
    auto mask = vtkSmartPointer<vtkImageData>::New();
    mask->DeepCopy(volumes.back().Image);
    vtkDataArray* a = mask->GetPointData()->GetScalars();
    auto* u = vtkUnsignedCharArray::SafeDownCast(a);
    for (vtkIdType i = 0; u && i < u->GetNumberOfValues(); ++i)
      u->SetValue(i, u->GetValue(i) ? 1 : 0);
    volumes.push_back({ "frog body mask (1 label)", mask });
  }
  if (once)
  {
    // One run of ours on the frog body mask, for callgrind:
    //   valgrind --tool=callgrind --toggle-collect='*RunOurs*' BenchmarkContouring <dir> 1 --once
    if (volumes.empty() || volumes.back().Name.rfind("frog body", 0) != 0)
    {
      std::printf("--once needs the frog (%s/frog_tissue_labels)\n", dir.c_str());
      return 1;
    }
    std::printf("frog body mask: %lld triangles\n", (long long)RunOurs(volumes.back().Image));
    return 0;
  }
  if (!quick)
  {
    volumes.push_back({ "synthetic 128^3, 100 labels", Synthetic(128, 100, 1) });
    volumes.push_back({ "synthetic 192^3, 100 labels", Synthetic(192, 100, 1) });
    volumes.push_back({ "synthetic 256^3, 100 labels", Synthetic(256, 100, 1) });
  }

  std::printf(
    "\n| volume | voxels | backend | ours (s) | DFE (s) | DMC (s) | ours/DFE | ours/DMC | "
    "triangles ours | triangles DFE | added peak MB ours / DFE / DMC |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& v : volumes)
  {
    const auto labels = PresentLabels(v.Image);
    for (const char* backend : { "Sequential", "STDThread" })
    {
      vtkSMPTools::SetBackend(backend);
      const bool mem = std::string(backend) == "Sequential";
      const Timing ours = Measure([&] { return RunOurs(v.Image); }, runs, mem);
      const Timing dfe =
        Measure([&] { return RunDiscrete<vtkDiscreteFlyingEdges3D>(v.Image, labels); }, runs, mem);
      const Timing dmc =
        Measure([&] { return RunDiscrete<vtkDiscreteMarchingCubes>(v.Image, labels); },
          quick ? 1 : runs, mem);
      char memory[64] = "-";
      if (mem)
        std::snprintf(
          memory, sizeof(memory), "%ld / %ld / %ld", ours.PeakMB, dfe.PeakMB, dmc.PeakMB);
      std::printf("| %s | %lld | %s | %.3f | %.3f | %.3f | **%.3f** | %.3f | %lld | %lld | %s |\n",
        v.Name.c_str(), (long long)v.Image->GetNumberOfPoints(), backend, ours.Median, dfe.Median,
        dmc.Median, ours.Median / dfe.Median, ours.Median / dmc.Median, (long long)ours.Triangles,
        (long long)dfe.Triangles, memory);
      std::fflush(stdout);
    }
  }
  return 0;
}
