// SPDX-License-Identifier: BSD-3-Clause
// Image reading for the real-data tests and benchmarks.
//
// vtkMetaImageReader trusts a header's CompressedDataSize. ../shared/data's frogtissue.mhd says
// 260020 while its .zraw holds 262087 bytes, so the reader inflates only 30,963,285 of the
// 31,960,000 voxels and leaves the last ~7 slices uninitialised (zero in a fresh process,
// stale heap bytes after earlier work). ReadImage() detects a separate compressed data file
// whose size disagrees with the header and reads through a corrected copy of the header.
#ifndef mmTestReaders_h
#define mmTestReaders_h

#include <vtkImageData.h>
#include <vtkMetaImageReader.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <vtksys/SystemTools.hxx>

#include <fstream>
#include <sstream>
#include <string>

namespace mmtest
{
inline std::string CorrectedMetaHeader(const std::string& path)
{
  std::ifstream in(path);
  std::string line, dataFile, text;
  long long declared = -1;
  bool compressed = false;
  std::vector<std::string> lines;
  while (std::getline(in, line))
  {
    lines.push_back(line);
    const auto eq = line.find('=');
    if (eq == std::string::npos)
      continue;
    std::string key = line.substr(0, eq), value = line.substr(eq + 1);
    key.erase(key.find_last_not_of(" \t") + 1);
    value.erase(0, value.find_first_not_of(" \t"));
    if (key == "CompressedData")
      compressed = value == "True";
    else if (key == "CompressedDataSize")
      declared = std::stoll(value);
    else if (key == "ElementDataFile")
      dataFile = value;
  }
  if (!compressed || dataFile.empty() || dataFile == "LOCAL")
    return path;
  const std::string dataPath = vtksys::SystemTools::GetFilenamePath(path) + "/" + dataFile;
  const long long actual = static_cast<long long>(vtksys::SystemTools::FileLength(dataPath));
  if (actual <= 0 || actual == declared)
    return path;
  const std::string fixed = vtksys::SystemTools::GetCurrentWorkingDirectory() + "/" +
    vtksys::SystemTools::GetFilenameWithoutExtension(path) + "-corrected.mhd";
  std::ofstream out(fixed);
  for (const auto& l : lines)
  {
    if (l.rfind("CompressedDataSize", 0) == 0)
      out << "CompressedDataSize = " << actual << "\n";
    else if (l.rfind("ElementDataFile", 0) == 0)
      out << "ElementDataFile = " << vtksys::SystemTools::CollapseFullPath(dataPath) << "\n";
    else
      out << l << "\n";
  }
  return fixed;
}

inline vtkSmartPointer<vtkImageData> ReadImage(const std::string& path)
{
  if (path.find(".nii") != std::string::npos)
  {
    vtkNew<vtkNIFTIImageReader> r;
    r->SetFileName(path.c_str());
    r->Update();
    return r->GetOutput();
  }
  vtkNew<vtkMetaImageReader> r;
  const std::string file =
    path.size() > 4 && path.substr(path.size() - 4) == ".mhd" ? CorrectedMetaHeader(path) : path;
  r->SetFileName(file.c_str());
  r->Update();
  return r->GetOutput();
}
}

#endif
