/**
 * \class vtkRAAtomicFile
 * \brief Write-then-rename guard: a writer fills a temporary file beside the target, and only a
 * successful Commit() gives it the final name.
 *
 * A failed or interrupted run therefore never leaves a half-written model or label map where a
 * user (or the next pipeline stage) would pick it up. The temporary name keeps the target's
 * extension (".nii.gz" included) because ITK and VTK writers choose their format and compression
 * from it. Destroying an uncommitted guard removes the temporary file.
 */
#ifndef vtkRAAtomicFile_h
#define vtkRAAtomicFile_h

#include "RapidAnatomyFiltersIOModule.h"

#include <string>

class RAPIDANATOMYFILTERSIO_EXPORT vtkRAAtomicFile
{
public:
  explicit vtkRAAtomicFile(const std::string& finalPath);
  ~vtkRAAtomicFile();
  vtkRAAtomicFile(const vtkRAAtomicFile&) = delete;
  vtkRAAtomicFile& operator=(const vtkRAAtomicFile&) = delete;

  const std::string& GetFinalPath() const { return this->FinalPath; }
  const std::string& GetTemporaryPath() const { return this->TemporaryPath; }

  /// Empty when the target's folder exists and is writable, else a sentence saying why not.
  std::string CheckWritable() const;

  /// Renames the temporary file onto the final path. On failure returns false and sets error.
  bool Commit(std::string& error);

  /// Removes the temporary file (also done by the destructor when not committed).
  void Discard();

  /// The file extension as writers see it: ".nii.gz", ".vtp", ... (lower case).
  static std::string GetExtension(const std::string& path);

  /// Removes every temporary file of this process not yet committed or discarded. Safe to call
  /// from a signal handler (it only unlinks), so an interrupted run leaves only complete files.
  static void RemoveTemporaryFiles();

private:
  std::string FinalPath;
  std::string TemporaryPath;
  bool Committed = false;
  int Slot = -1; ///< where RemoveTemporaryFiles finds the temporary path
};

#endif
