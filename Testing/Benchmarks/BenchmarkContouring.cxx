// SPDX-License-Identifier: BSD-3-Clause
// Benchmark (not a test): vtkMultiMaterialDualContouring against vtkDiscreteFlyingEdges3D
// (DFE) and vtkDiscreteMarchingCubes (DMC), all labels in one call, in one process; per
// backend (Sequential, STDThread) one warm-up run of each filter, then N rounds in which each
// runs once in turn, the median per filter; time ratios against DFE; triangles; the memory a
// filter adds (peak resident size of a forked child that runs it once, minus the child's
// resident size at the fork); the median minor page faults of a run, ours and DFE. With --quick
// DMC runs twice, after the others.
//
// Usage: BenchmarkContouring <shared data dir> [runs=5] [--quick]
//        BenchmarkContouring <shared data dir> --callgrind [ours]
//        BenchmarkContouring <shared data dir> --scale [runs=3]
//        BenchmarkContouring <shared data dir> --threads [runs=9]
// MM_BENCHMARK_ONLY=<part of a name> times only the volumes whose names hold it (first and
// fourth forms).
// The second form runs itself under valgrind's callgrind (Sequential) and prints the
// instructions of one Update() of ours and of DFE (only ours with "ours") on every volume,
// per voxel and per output triangle, beside vtkSurfaceNets3D's counts (VTK 9.3, measured once
// on this machine; VTK 9.2 has no such class). The third form times ours alone on Voronoi
// volumes of 512^3 and 768x768x512 voxels (188 labels): both backends, the 2-thread speed-up
// and the memory it adds against the bound of issue 17. The fourth times ours on every real
// volume with both backends: the 2-thread speed-up, warm and interleaved, and how many cores
// the 2-thread runs kept busy (see MeasureSpeedUp).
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
#include <vtkXMLImageDataReader.h>
#include <vtksys/SystemTools.hxx>

#include <valgrind/callgrind.h>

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
#include <map>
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

// Voronoi label volume of nx*ny*nz voxels (uint16, labels 1..labels) inside a background
// ellipsoid, the large volumes of the scaling mode. Each voxel tests only the sites that can
// be nearest within its 8^3 block (those not farther from the block than the block's
// farthest point from its best site), so 300 M voxels take seconds.
vtkSmartPointer<vtkImageData> Voronoi(int nx, int ny, int nz, int labels, unsigned seed)
{
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(nx, ny, nz);
  vtkNew<vtkUnsignedShortArray> a;
  a->SetName("labels");
  a->SetNumberOfValues(vtkIdType(nx) * ny * nz);
  std::mt19937 rng(seed);
  std::vector<std::array<double, 3>> sites(labels);
  for (auto& site : sites)
    for (auto& c : site)
      c = std::uniform_real_distribution<double>(0.1, 0.9)(rng);
  const int b = 8, bx = (nx + b - 1) / b, by = (ny + b - 1) / b, bz = (nz + b - 1) / b;
  const int n[3] = { nx, ny, nz };
  vtkSMPTools::For(0, vtkIdType(bx) * by * bz,
    [&](vtkIdType first, vtkIdType last)
    {
      std::vector<int> candidates;
      for (vtkIdType block = first; block < last; ++block)
      {
        const int lo[3] = { int(block % bx) * b, int(block / bx % by) * b,
          int(block / (vtkIdType(bx) * by)) * b };
        double box[3][2];
        for (int d = 0; d < 3; ++d)
        {
          box[d][0] = (lo[d] + 0.5) / n[d];
          box[d][1] = (std::min(lo[d] + b, n[d]) - 0.5) / n[d];
        }
        double bound = 1e30;
        std::vector<double> nearest(labels);
        for (int s = 0; s < labels; ++s)
        {
          double dmin = 0, dmax = 0;
          for (int d = 0; d < 3; ++d)
          {
            const double c = sites[s][d];
            const double gap = std::max({ box[d][0] - c, 0.0, c - box[d][1] });
            const double far = std::max(c - box[d][0], box[d][1] - c);
            dmin += gap * gap;
            dmax += far * far;
          }
          nearest[s] = dmin;
          bound = std::min(bound, dmax);
        }
        candidates.clear();
        for (int s = 0; s < labels; ++s)
          if (nearest[s] <= bound)
            candidates.push_back(s);
        for (int k = lo[2]; k < std::min(lo[2] + b, nz); ++k)
          for (int j = lo[1]; j < std::min(lo[1] + b, ny); ++j)
            for (int i = lo[0]; i < std::min(lo[0] + b, nx); ++i)
            {
              const double x = (i + 0.5) / nx, y = (j + 0.5) / ny, z = (k + 0.5) / nz;
              unsigned short l = 0;
              if ((x - .5) * (x - .5) + (y - .5) * (y - .5) + (z - .5) * (z - .5) < 0.2)
              {
                double best = 1e30;
                for (int s : candidates)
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
              a->SetValue(i + vtkIdType(nx) * (j + vtkIdType(ny) * k), l);
            }
      }
    });
  img->GetPointData()->SetScalars(a);
  return img;
}

// Voronoi label volume of n^3 voxels with `labels` labels (1..labels) in a background ball.
vtkSmartPointer<vtkImageData> Synthetic(int n, int labels, unsigned seed)
{
  return Voronoi(n, n, n, labels, seed);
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
  long Faults = 0; // median minor page faults per run (4 KB or 2 MB pages)
};

long MinorFaults()
{
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}

// Memory a run adds: the high-water mark of a forked child that runs it once, minus the
// child's resident size at the fork (a forked child inherits the parent's resident pages).
long AddedPeakMB(const std::function<vtkIdType()>& run)
{
  std::fflush(stdout);
  int fds[2];
  if (pipe(fds) != 0)
    return 0;
  const pid_t pid = fork();
  if (pid == 0)
  {
    close(fds[0]);
    // Give the parent's free heap back to the kernel and reset the high-water mark, so the
    // filter's allocations show up as growth.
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
  if (read(fds[0], &grown, sizeof(grown)) != sizeof(grown))
    grown = 0;
  close(fds[0]);
  int status;
  waitpid(pid, &status, 0);
  return grown;
}

double Seconds(const std::function<vtkIdType()>& run, vtkIdType& triangles, long& faults)
{
  const long f0 = MinorFaults();
  const auto t0 = std::chrono::steady_clock::now();
  triangles = run();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  faults = MinorFaults() - f0;
  return s;
}

// The filters of one table row, timed alike: one warm-up run of each, then `runs` rounds in
// which each filter runs once in turn, so that none of them always runs first after a
// backend switch or right after another filter freed its memory (on this VM the first run
// after a switch is 30-40 % slower); the median per filter.
std::vector<Timing> MeasureInTurn(
  const std::vector<std::function<vtkIdType()>>& filters, int runs, bool memory)
{
  std::vector<Timing> out(filters.size());
  std::vector<std::vector<double>> t(filters.size());
  std::vector<std::vector<long>> faults(filters.size());
  runs = std::max(runs, 1);
  for (int r = 0; r <= runs; ++r)
  {
    for (size_t f = 0; f < filters.size(); ++f)
    {
      long n;
      const double s = Seconds(filters[f], out[f].Triangles, n);
      if (r > 0)
      {
        t[f].push_back(s);
        faults[f].push_back(n);
      }
    }
  }
  for (size_t f = 0; f < filters.size(); ++f)
  {
    std::sort(t[f].begin(), t[f].end());
    std::sort(faults[f].begin(), faults[f].end());
    out[f].Median = t[f][t[f].size() / 2];
    out[f].Faults = faults[f][faults[f].size() / 2];
    out[f].PeakMB = memory ? AddedPeakMB(filters[f]) : 0;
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

// The volumes of the callgrind mode, with vtkSurfaceNets3D's instructions for one Update()
// (VTK v9.3.0 at -O3 against this VTK 9.2, smoothing off, triangles, all labels in one call,
// Sequential); 0 where it was not measured.
struct CallgrindVolume
{
  const char* Name;
  const char* File; // under the shared data dir; "@sample" is the repository's sample
  double SurfaceNetsG;
  int Cast = 0; // a VTK type the labels are converted to first (0: as stored, all uint8)
};
const CallgrindVolume CallgrindVolumes[] = {
  { "CIT168 sample", "@sample", 0.055 },
  { "CIT168 full T1w grid", "brain_cit168_subcortical/CIT168_maxprob_thr25_on_T1w_grid.mha",
    0.158 },
  { "AAL (116)", "brain_colin27_aal/aal.nii.gz", 0.896 },
  { "TotalSegmentator (61)", "ct_abdomen_totalsegmentator/example_seg_fast_force_split.nii.gz",
    0.367 },
  { "TotalSegmentator (41)", "ct_abdomen_totalsegmentator/example_seg.nii.gz", 0.123 },
  { "frog (25)", "frog_tissue_labels/frogtissue.mhd", 2.145 },
  { "frog body mask (1)", "frog_tissue_labels/frogtissue.mhd", 0 },
  // The label types of other atlases (int16 NIfTI, FreeSurfer's int32, float): the same labels.
  { "AAL (116) as int16", "brain_colin27_aal/aal.nii.gz", 0, VTK_SHORT },
  { "AAL (116) as int32", "brain_colin27_aal/aal.nii.gz", 0, VTK_INT },
  { "AAL (116) as float", "brain_colin27_aal/aal.nii.gz", 0, VTK_FLOAT },
};

// The image with its labels converted to `type` (same values).
vtkSmartPointer<vtkImageData> CastLabels(vtkImageData* img, int type)
{
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->ShallowCopy(img);
  vtkDataArray* in = img->GetPointData()->GetScalars();
  vtkSmartPointer<vtkDataArray> a = vtk::TakeSmartPointer(vtkDataArray::CreateDataArray(type));
  a->SetName(in->GetName());
  a->SetNumberOfTuples(in->GetNumberOfTuples());
  for (vtkIdType i = 0; i < in->GetNumberOfTuples(); ++i)
    a->SetComponent(i, 0, in->GetComponent(i, 0));
  out->GetPointData()->SetScalars(a);
  return out;
}

vtkSmartPointer<vtkImageData> BodyMask(vtkImageData* frog)
{
  auto mask = vtkSmartPointer<vtkImageData>::New();
  mask->DeepCopy(frog);
  auto* u = vtkUnsignedCharArray::SafeDownCast(mask->GetPointData()->GetScalars());
  for (vtkIdType i = 0; u && i < u->GetNumberOfValues(); ++i)
    u->SetValue(i, u->GetValue(i) ? 1 : 0);
  return mask;
}

// Under callgrind: each measured Update() is collected alone and dumped with its name; the
// triangle and voxel counts go to stdout for the parent.
int CallgrindChild(const std::string& dir, bool oursOnly)
{
  vtkSMPTools::SetBackend("Sequential");
  const char* only = std::getenv("MM_CALLGRIND_ONLY"); // a part of one volume's name
  for (const auto& v : CallgrindVolumes)
  {
    if (only && !std::strstr(v.Name, only))
      continue;
    const std::string path = std::string(v.File) == "@sample"
      ? std::string(MM_SOURCE_DIR) + "/Testing/Data/cit168_labels.vti"
      : dir + "/" + v.File;
    if (!vtksys::SystemTools::FileExists(path))
      continue;
    vtkSmartPointer<vtkImageData> img;
    if (path.size() > 4 && path.substr(path.size() - 4) == ".vti")
    {
      vtkNew<vtkXMLImageDataReader> r;
      r->SetFileName(path.c_str());
      r->Update();
      img = r->GetOutput();
    }
    else
      img = Read(path);
    if (std::string(v.Name).find("mask") != std::string::npos)
      img = BodyMask(img);
    if (v.Cast)
      img = CastLabels(img, v.Cast);
    const auto labels = PresentLabels(img);
    for (int which = 0; which < (oursOnly ? 1 : 2); ++which)
    {
      const std::string tag = std::string(which ? "dfe|" : "ours|") + v.Name;
      CALLGRIND_ZERO_STATS;
      CALLGRIND_TOGGLE_COLLECT;
      const vtkIdType tris =
        which ? RunDiscrete<vtkDiscreteFlyingEdges3D>(img, labels) : RunOurs(img);
      CALLGRIND_TOGGLE_COLLECT;
      CALLGRIND_DUMP_STATS_AT(tag.c_str());
      std::printf(
        "COUNT|%s|%lld|%lld\n", tag.c_str(), (long long)img->GetNumberOfPoints(), (long long)tris);
      std::fflush(stdout);
    }
  }
  return 0;
}

// Runs the child under callgrind, reads its dumps and prints the table.
int CallgrindParent(const char* self, const std::string& dir, bool oursOnly)
{
  const std::string out = "/tmp/mm-callgrind-" + std::to_string(getpid());
  const std::string cmd =
    "valgrind --tool=callgrind --collect-atstart=no --callgrind-out-file=" + out + " '" + self +
    "' '" + dir + "' --callgrind" + (oursOnly ? " ours" : "") + " 2>/dev/null";
  std::printf("running: %s\n", cmd.c_str());
  std::fflush(stdout);
  FILE* p = popen(cmd.c_str(), "r");
  if (!p)
    return 1;
  std::map<std::string, std::pair<long long, long long>> counts; // tag -> voxels, triangles
  char line[1024];
  while (std::fgets(line, sizeof(line), p))
  {
    // COUNT|ours or dfe|volume name|voxels|triangles
    std::vector<std::string> f;
    std::string l(line), cur;
    for (char ch : l)
    {
      if (ch == '|' || ch == '\n')
      {
        f.push_back(cur);
        cur.clear();
      }
      else
        cur += ch;
    }
    if (f.size() >= 5 && f[0] == "COUNT")
      counts[f[1] + "|" + f[2]] = { std::atoll(f[3].c_str()), std::atoll(f[4].c_str()) };
  }
  if (pclose(p) != 0)
  {
    std::printf("valgrind failed (apt-get install valgrind)\n");
    return 1;
  }
  // Dump files: <out>.1, <out>.2, ...: "desc: Trigger: Client Request: <tag>" and "summary: N".
  std::map<std::string, long long> instructions;
  for (int n = 1;; ++n)
  {
    const std::string f = out + "." + std::to_string(n);
    FILE* d = std::fopen(f.c_str(), "r");
    if (!d)
      break;
    std::string tag;
    long long total = -1;
    while (std::fgets(line, sizeof(line), d))
    {
      const std::string l(line);
      const std::string trig = "desc: Trigger: Client Request: ";
      if (l.rfind(trig, 0) == 0)
        tag = l.substr(trig.size(), l.find_last_not_of("\r\n") + 1 - trig.size());
      else if (l.rfind("summary: ", 0) == 0 || (total < 0 && l.rfind("totals: ", 0) == 0))
        total = std::atoll(l.c_str() + l.find(' ') + 1);
    }
    std::fclose(d);
    std::remove(f.c_str());
    if (!tag.empty() && total >= 0)
      instructions[tag] = total;
  }
  std::remove(out.c_str());
  std::printf("\n| volume | voxels | ours G | ours / voxel | ours / triangle | triangles ours | "
              "DFE G | DFE / voxel | DFE / triangle | SurfaceNets G | ours / SurfaceNets |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& v : CallgrindVolumes)
  {
    const std::string ours = std::string("ours|") + v.Name, dfe = std::string("dfe|") + v.Name;
    if (!counts.count(ours) || !instructions.count(ours))
      continue;
    const double vox = double(counts[ours].first), tri = double(counts[ours].second);
    const double io = double(instructions[ours]);
    char dfeCols[128] = "- | - | -";
    if (instructions.count(dfe))
    {
      const double id = double(instructions[dfe]);
      std::snprintf(dfeCols, sizeof(dfeCols), "%.3f | %.0f | %.0f", id / 1e9, id / vox,
        id / std::max(1.0, double(counts[dfe].second)));
    }
    char sn[64] = "- | -";
    if (v.SurfaceNetsG > 0)
      std::snprintf(sn, sizeof(sn), "%.3f | **%.2f**", v.SurfaceNetsG, io / 1e9 / v.SurfaceNetsG);
    std::printf("| %s | %.0f | %.3f | %.1f | %.0f | %.0f | %s | %s |\n", v.Name, vox, io / 1e9,
      io / vox, io / std::max(1.0, tri), tri, dfeCols, sn);
  }
  return 0;
}

// --scale: the large Voronoi volumes (188 labels, uint16) of the memory figures, ours
// only (DFE would run 188 full passes): time Sequential and STDThread (median of `runs`), the
// 2-thread speed-up, the memory ours adds and the bound 85 MB per million triangles + 0.5 byte
// per voxel.
// The 2-thread speed-up, two ways. Warm: one run per backend to warm up, then `runs` runs of
// each, the ratio of the medians (each backend in its steady state, as a user who re-runs a
// pipeline sees it). Interleaved: `runs` pairs of a Sequential and a STDThread run, the median
// of the pairs' ratios (every STDThread run follows a Sequential one: on this VM the second
// core is then idle and its memory cold, the worst case). Cores busy: the median over the
// STDThread runs of the process's CPU time (user + system, all threads) over the wall time,
// warm and interleaved; 2 when both cores worked throughout, less when the scheduler left one
// idle (after a Sequential run the guest kernel takes tens of milliseconds to use the second
// core fully) or the threads waited.
struct SpeedUp
{
  double Seq = 0, Std = 0, Warm = 0, Pairs = 0, Lo = 0, Hi = 0;
  double BusyWarm = 0, BusyPairs = 0;
  vtkIdType Triangles = 0;
};

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double CpuSeconds()
{
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
    1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// One run of ours: its wall time; busy receives its CPU time over its wall time.
double TimeOurs(vtkImageData* img, const char* backend, vtkIdType& triangles, double& busy)
{
  vtkSMPTools::SetBackend(backend);
  const double c0 = CpuSeconds();
  const auto t0 = std::chrono::steady_clock::now();
  triangles = RunOurs(img);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  busy = (CpuSeconds() - c0) / s;
  return s;
}

SpeedUp MeasureSpeedUp(vtkImageData* img, int runs)
{
  SpeedUp out;
  std::vector<double> t[2], ratio, busyWarm, busyPairs;
  const char* backends[2] = { "Sequential", "STDThread" };
  double busy;
  for (int b = 0; b < 2; ++b)
  {
    for (int r = 0; r <= runs; ++r)
    {
      const double s = TimeOurs(img, backends[b], out.Triangles, busy);
      if (r > 0)
      {
        t[b].push_back(s);
        if (b == 1)
          busyWarm.push_back(busy);
      }
    }
  }
  out.Seq = Median(t[0]);
  out.Std = Median(t[1]);
  out.Warm = out.Seq / out.Std;
  for (int r = 0; r < runs; ++r)
  {
    const double s = TimeOurs(img, backends[0], out.Triangles, busy);
    ratio.push_back(s / TimeOurs(img, backends[1], out.Triangles, busy));
    busyPairs.push_back(busy);
  }
  out.BusyWarm = Median(busyWarm);
  out.BusyPairs = Median(busyPairs);
  out.Pairs = Median(ratio);
  out.Lo = *std::min_element(ratio.begin(), ratio.end());
  out.Hi = *std::max_element(ratio.begin(), ratio.end());
  return out;
}

void PrintSpeedUpHeader()
{
  std::printf("\n| volume | voxels | triangles | Sequential (s) | STDThread (s) | speed-up warm | "
              "speed-up interleaved (median, range) | cores busy warm / interleaved |\n"
              "|---|---|---|---|---|---|---|---|\n");
}

void PrintSpeedUp(const std::string& name, vtkImageData* img, const SpeedUp& s)
{
  std::printf("| %s | %lld | %lld | %.3f | %.3f | **%.2fx** | %.2fx (%.2f-%.2f) | %.2f / %.2f |\n",
    name.c_str(), (long long)img->GetNumberOfPoints(), (long long)s.Triangles, s.Seq, s.Std, s.Warm,
    s.Pairs, s.Lo, s.Hi, s.BusyWarm, s.BusyPairs);
  std::fflush(stdout);
}

int Scale(int runs)
{
  std::printf("\n| volume | voxels | triangles | Sequential (s) | STDThread (s) | speed-up warm | "
              "speed-up interleaved | cores busy warm / interleaved | added peak MB | bound MB |\n"
              "|---|---|---|---|---|---|---|---|---|---|\n");
  const int dims[][3] = { { 512, 512, 512 }, { 768, 768, 512 } };
  for (const auto& d : dims)
  {
    vtkSMPTools::SetBackend("STDThread");
    auto img = Voronoi(d[0], d[1], d[2], 188, 7);
    vtkSMPTools::SetBackend("Sequential");
    const long peakMB = AddedPeakMB([&] { return RunOurs(img); }); // in a child
    const SpeedUp s = MeasureSpeedUp(img, runs);
    const double voxels = double(img->GetNumberOfPoints());
    const double bound = 85.0 * double(s.Triangles) / 1e6 + 0.5 * voxels / 1048576.0;
    std::printf("| Voronoi %dx%dx%d, 188 labels | %.0f | %lld | %.3f | %.3f | **%.2fx** | %.2fx "
                "(%.2f-%.2f) | %.2f / %.2f | %ld | %.0f |\n",
      d[0], d[1], d[2], voxels, (long long)s.Triangles, s.Seq, s.Std, s.Warm, s.Pairs, s.Lo, s.Hi,
      s.BusyWarm, s.BusyPairs, peakMB, bound);
    std::fflush(stdout);
  }
  return 0;
}

// --threads: the 2-thread speed-up of ours on every real volume (interleaved runs).
int Threads(const std::string& dir, int runs)
{
  PrintSpeedUpHeader();
  const char* only = std::getenv("MM_BENCHMARK_ONLY"); // a part of the volumes' names to run
  for (const auto& v : CallgrindVolumes)
  {
    if (only && !std::strstr(v.Name, only))
      continue;
    if (v.Cast || std::string(v.File) == "@sample" ||
      !vtksys::SystemTools::FileExists(dir + "/" + v.File))
      continue;
    vtkSmartPointer<vtkImageData> img = Read(dir + "/" + v.File);
    if (std::string(v.Name).find("mask") != std::string::npos)
      img = BodyMask(img);
    PrintSpeedUp(v.Name, img, MeasureSpeedUp(img, runs));
  }
  return 0;
}

int main(int argc, char* argv[])
{
  if (argc > 2 && std::string(argv[2]) == "--scale")
    return Scale(argc > 3 ? std::atoi(argv[3]) : 3);
  if (argc > 2 && std::string(argv[2]) == "--threads")
    return Threads(argc > 1 ? argv[1] : "../shared/data", argc > 3 ? std::atoi(argv[3]) : 9);
  if (argc > 2 && std::string(argv[2]) == "--callgrind")
  {
    const bool oursOnly = argc > 3 && std::string(argv[3]) == "ours";
    return RUNNING_ON_VALGRIND ? CallgrindChild(argv[1], oursOnly)
                               : CallgrindParent(argv[0], argv[1], oursOnly);
  }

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
    "triangles ours | triangles DFE | added peak MB ours / DFE / DMC | page faults ours / DFE "
    "|\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  const char* only = std::getenv("MM_BENCHMARK_ONLY"); // a part of the volumes' names to run
  for (const auto& v : volumes)
  {
    if (only && v.Name.find(only) == std::string::npos)
    {
      continue;
    }
    const auto labels = PresentLabels(v.Image);
    for (const char* backend : { "Sequential", "STDThread" })
    {
      vtkSMPTools::SetBackend(backend);
      const bool mem = std::string(backend) == "Sequential";
      std::vector<std::function<vtkIdType()>> filters{ [&] { return RunOurs(v.Image); },
        [&] { return RunDiscrete<vtkDiscreteFlyingEdges3D>(v.Image, labels); } };
      if (!quick)
        filters.push_back([&] { return RunDiscrete<vtkDiscreteMarchingCubes>(v.Image, labels); });
      const std::vector<Timing> timed = MeasureInTurn(filters, runs, mem);
      const Timing& ours = timed[0];
      const Timing& dfe = timed[1];
      Timing dmc;
      if (quick) // DMC after the others, a warm-up and one timed run (it is no target)
        dmc = MeasureInTurn(
          { [&] { return RunDiscrete<vtkDiscreteMarchingCubes>(v.Image, labels); } }, 1, mem)[0];
      else
        dmc = timed[2];
      char memory[64] = "-";
      if (mem)
        std::snprintf(
          memory, sizeof(memory), "%ld / %ld / %ld", ours.PeakMB, dfe.PeakMB, dmc.PeakMB);
      std::printf("| %s | %lld | %s | %.3f | %.3f | %.3f | **%.3f** | %.3f | %lld | %lld | %s | "
                  "%ld / %ld |\n",
        v.Name.c_str(), (long long)v.Image->GetNumberOfPoints(), backend, ours.Median, dfe.Median,
        dmc.Median, ours.Median / dfe.Median, ours.Median / dmc.Median, (long long)ours.Triangles,
        (long long)dfe.Triangles, memory, ours.Faults, dfe.Faults);
      std::fflush(stdout);
    }
  }
  return 0;
}
