/**
 * \class vtkRAMedicalImageReader
 * \brief Reads a CT/MR volume or a label map — a DICOM series folder, NIfTI (.nii, .nii.gz),
 * NRRD or MetaImage (.mha/.mhd) — into vtkImageData in patient LPS millimetres.
 *
 * This is the entry point of the paper's pipeline (Fig. 1, "input stack of medical scanned
 * images"). Geometry is what makes a model patient-specific, so it is kept whole: spacing, origin
 * and the direction matrix go to the output (vtkImageData::GetDirectionMatrix), and every
 * downstream filter maps index to patient space through them.
 *
 * DICOM series: the folder (searched recursively) may hold files with or without an extension and
 * several series. Slices are ordered by Image Position Patient projected on the slice normal,
 * never by file name or Instance Number, and the slice step comes from those positions, not from
 * SliceThickness (which describes the reconstruction kernel, not the spacing). Rescale slope and
 * intercept are applied, so CT values are Hounsfield units. With several series the one with the
 * most slices is read (and a warning names it) unless SeriesInstanceUID selects another.
 *
 * Other formats are read through ITK's ImageIO layer, which already maps NIfTI's RAS affine to LPS.
 * The voxel type of the file is kept (integer label maps stay integer).
 *
 * Errors (missing path, no DICOM in a folder, truncated or non-image files, a single slice,
 * non-positive spacing, vector images) are reported with vtkErrorMacro naming the file and the
 * problem; RequestInformation/RequestData then fail and no output is produced.
 */
#ifndef vtkRAMedicalImageReader_h
#define vtkRAMedicalImageReader_h

#include "RapidAnatomyFiltersIOModule.h"
#include "vtkImageAlgorithm.h"

#include <memory>
#include <string>

class RAPIDANATOMYFILTERSIO_EXPORT vtkRAMedicalImageReader : public vtkImageAlgorithm
{
public:
  static vtkRAMedicalImageReader* New();
  vtkTypeMacro(vtkRAMedicalImageReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// A DICOM series folder or an image file.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /// Series to read when a DICOM folder holds several; empty (default) picks the largest.
  vtkSetStdStringFromCharMacro(SeriesInstanceUID);
  vtkGetCharFromStdStringMacro(SeriesInstanceUID);
  ///@}

  /// After UpdateInformation(): "dicom-series" or "volume" (a single-file image).
  const char* GetInputKind() const;

  /// After UpdateInformation(): the file format in words ("NIfTI", "DICOM", ...).
  const char* GetFormatName() const;

  ///@{
  /// After UpdateInformation() on a DICOM folder: the series found and their slice counts.
  int GetNumberOfSeries() const;
  const char* GetSeriesUID(int index) const;
  int GetSeriesSliceCount(int index) const;
  /// The series actually read.
  const char* GetSelectedSeriesUID() const;
  ///@}

protected:
  vtkRAMedicalImageReader();
  ~vtkRAMedicalImageReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;
  std::string SeriesInstanceUID;

private:
  bool ReadSeriesInformation();
  bool ReadVolumeInformation();
  vtkRAMedicalImageReader(const vtkRAMedicalImageReader&) = delete;
  void operator=(const vtkRAMedicalImageReader&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
