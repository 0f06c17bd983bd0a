// Shared by the fuzz targets: the bytes as a file the readers can open, and VTK kept quiet (a
// refusal is the expected outcome; only a crash, a hang or an allocation past the limit is a find).
#ifndef RAFuzz_h
#define RAFuzz_h

#include "vtkObject.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace rafuzz
{
/// Turns VTK's error and warning output off once.
inline void Quiet()
{
  static const bool done = []()
  {
    vtkObject::GlobalWarningDisplayOff();
    return true;
  }();
  (void)done;
}

/// A file of this process holding \a data, named \a name in a folder of its own (a reader picks
/// its format from the extension; a DICOM series reader takes the folder).
inline std::string Write(const uint8_t* data, size_t size, const std::string& name)
{
  // One folder per process, removed at exit.
  static const struct Folder
  {
    std::filesystem::path Path =
      std::filesystem::temp_directory_path() / ("ra-fuzz-" + std::to_string(::getpid()));
    ~Folder()
    {
      std::error_code ec;
      std::filesystem::remove_all(this->Path, ec);
    }
  } folderOfProcess;
  const std::filesystem::path& folder = folderOfProcess.Path;
  std::filesystem::create_directories((folder / name).parent_path());
  const std::string path = (folder / name).string();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}
}

#endif
