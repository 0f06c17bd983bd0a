/**
 * \class vtkRARTStructReader
 * \brief Reads one ROI of a DICOM RT Structure Set into closed planar polylines (paper §4's input).
 *
 * Clinicians deliver contours, not label maps, from their planning systems; this reader takes them
 * as drawn. Each CLOSED_PLANAR contour of the chosen ROI becomes one closed vtkPolyLine (its last
 * point id repeats the first) in patient LPS millimetres, which is DICOM's patient coordinate
 * system. Cell data: "SlicePosition" (mm along the ROI's slice normal), "SliceIndex" (rank of that
 * position) and "ROIName". Field data: "ROIName", "ROINumber", "SliceNormal".
 *
 * Select the ROI by ROIName or ROINumber. After UpdateInformation() the ROIs of the file can be
 * listed (name, number, contour and slice counts) without choosing one. Contours with fewer than
 * three points and non-planar types (POINT, OPEN_PLANAR) are skipped with a warning; an ROI with no
 * usable contour, an unknown ROI, or a file that is not an RT Structure Set is an error.
 */
#ifndef vtkRARTStructReader_h
#define vtkRARTStructReader_h

#include "RapidAnatomyFiltersIOModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <memory>
#include <string>

class RAPIDANATOMYFILTERSIO_EXPORT vtkRARTStructReader : public vtkPolyDataAlgorithm
{
public:
  static vtkRARTStructReader* New();
  vtkTypeMacro(vtkRARTStructReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The RT Structure Set file.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /// ROI to read by name (exact, case-sensitive); used when ROINumber is negative.
  vtkSetStdStringFromCharMacro(ROIName);
  vtkGetCharFromStdStringMacro(ROIName);
  ///@}

  ///@{
  /// ROI to read by its ROI Number (3006,0022); -1 (default) selects by ROIName.
  vtkSetMacro(ROINumber, int);
  vtkGetMacro(ROINumber, int);
  ///@}

  ///@{
  /// After UpdateInformation(): the ROIs of the file.
  int GetNumberOfROIs() const;
  const char* GetROINameByIndex(int index) const;
  int GetROINumberByIndex(int index) const;
  /// Closed planar contours with at least three points.
  int GetROIContourCount(int index) const;
  /// Distinct slice positions of those contours.
  int GetROISliceCount(int index) const;
  ///@}

  /// Cheap test used to route files: does \a path hold an RT Structure Set?
  static bool IsRTStructFile(const char* path);

protected:
  vtkRARTStructReader();
  ~vtkRARTStructReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;
  std::string ROIName;
  int ROINumber = -1;

private:
  vtkRARTStructReader(const vtkRARTStructReader&) = delete;
  void operator=(const vtkRARTStructReader&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
