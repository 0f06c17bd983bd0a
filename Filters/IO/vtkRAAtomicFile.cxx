#include "vtkRAAtomicFile.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <filesystem>
#include <system_error>

#include <unistd.h>

namespace fs = std::filesystem;

namespace
{
std::atomic<unsigned> TemporaryCounter{ 0 };

/// The temporary files being written, for RemoveTemporaryFiles() from a signal handler: fixed
/// slots of plain characters, claimed and released with atomics, since a handler may neither
/// lock nor allocate. More files at once than slots go unlisted (a handler cannot remove them).
constexpr int Slots = 256;
constexpr size_t SlotPath = 4096;
std::atomic<int> SlotState[Slots]; // 0 free, 1 being filled, 2 listed
char SlotPaths[Slots][SlotPath];

int ListTemporary(const std::string& path)
{
  if (path.size() >= SlotPath)
  {
    return -1;
  }
  for (int i = 0; i < Slots; ++i)
  {
    int free = 0;
    if (SlotState[i].compare_exchange_strong(free, 1))
    {
      std::copy(path.begin(), path.end(), SlotPaths[i]);
      SlotPaths[i][path.size()] = '\0';
      SlotState[i].store(2);
      return i;
    }
  }
  return -1;
}

void Unlist(int slot)
{
  if (slot >= 0)
  {
    SlotState[slot].store(0);
  }
}
}

void vtkRAAtomicFile::RemoveTemporaryFiles()
{
  for (int i = 0; i < Slots; ++i)
  {
    if (SlotState[i].load() == 2)
    {
      ::unlink(SlotPaths[i]);
    }
  }
}

std::string vtkRAAtomicFile::GetExtension(const std::string& path)
{
  std::string name = fs::path(path).filename().string();
  std::transform(name.begin(),
    name.end(),
    name.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  // Compressed formats keep the inner extension: "x.nii.gz" is NIfTI, not gzip.
  for (const char* doubled : { ".nii.gz", ".vtk.gz" })
  {
    const std::string d(doubled);
    if (name.size() > d.size() && name.compare(name.size() - d.size(), d.size(), d) == 0)
    {
      return d;
    }
  }
  const auto dot = name.rfind('.');
  return (dot == std::string::npos || dot == 0) ? std::string() : name.substr(dot);
}

vtkRAAtomicFile::vtkRAAtomicFile(const std::string& finalPath)
  : FinalPath(finalPath)
{
  const fs::path target(finalPath);
  const std::string ext = GetExtension(finalPath);
  std::string stem = target.filename().string();
  stem = stem.substr(0, stem.size() - ext.size());
  const std::string tempName = "." + stem + ".partial-" + std::to_string(::getpid()) + "-" +
    std::to_string(TemporaryCounter++) + ext;
  this->TemporaryPath = (target.parent_path() / tempName).string();
  this->Slot = ListTemporary(this->TemporaryPath);
}

vtkRAAtomicFile::~vtkRAAtomicFile()
{
  if (!this->Committed)
  {
    this->Discard();
  }
  Unlist(this->Slot);
}

std::string vtkRAAtomicFile::CheckWritable() const
{
  if (this->FinalPath.empty())
  {
    return "no output file name given";
  }
  fs::path dir = fs::path(this->FinalPath).parent_path();
  if (dir.empty())
  {
    dir = ".";
  }
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
  {
    return "folder '" + dir.string() + "' does not exist";
  }
  if (::access(dir.c_str(), W_OK) != 0)
  {
    return "folder '" + dir.string() + "' is not writable";
  }
  if (fs::is_directory(this->FinalPath, ec))
  {
    return "'" + this->FinalPath + "' is a folder, not a file name";
  }
  return std::string();
}

bool vtkRAAtomicFile::Commit(std::string& error)
{
  std::error_code ec;
  if (!fs::exists(this->TemporaryPath, ec))
  {
    error = "the writer produced no file";
    return false;
  }
  fs::rename(this->TemporaryPath, this->FinalPath, ec);
  if (ec)
  {
    error =
      "cannot rename '" + this->TemporaryPath + "' to '" + this->FinalPath + "': " + ec.message();
    this->Discard();
    return false;
  }
  this->Committed = true;
  Unlist(this->Slot);
  this->Slot = -1;
  return true;
}

void vtkRAAtomicFile::Discard()
{
  std::error_code ec;
  fs::remove(this->TemporaryPath, ec);
}
