/**
 * \class vtkRAContoursToLabelMap
 * \brief Writes closed planar contours into a label map, slice by slice: the correction step of
 * interactive contour editing (paper §3).
 *
 * Input 0: a label map. Input 1: closed planar contours in patient mm (vtkRALabelMapToContours'
 * or the contour editor's), each on a k plane of the label map. Every slice a contour lies on
 * loses its voxels of Label and gets Label where a voxel's centre is inside an odd number of that
 * slice's loops (so holes stay holes); slices listed in the contours' field data
 * "ClearedSlices" (edited down to no contour) lose their voxels of Label; other slices and other
 * labels are untouched.
 * A contour with fewer than 3 points, or off the slices, is an error.
 */
#ifndef vtkRAContoursToLabelMap_h
#define vtkRAContoursToLabelMap_h

#include "RapidAnatomyFiltersSegmentationModule.h"
#include "vtkImageAlgorithm.h"

class vtkPolyData;

class RAPIDANATOMYFILTERSSEGMENTATION_EXPORT vtkRAContoursToLabelMap : public vtkImageAlgorithm
{
public:
  static vtkRAContoursToLabelMap* New();
  vtkTypeMacro(vtkRAContoursToLabelMap, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The contours (input 1).
  void SetContoursConnection(vtkAlgorithmOutput* output);
  void SetContoursData(vtkPolyData* contours);

  ///@{
  /// The label the contours stand for. Default 1.
  vtkSetMacro(Label, int);
  vtkGetMacro(Label, int);
  ///@}

  /// After an update: how many slices the contours replaced.
  vtkGetMacro(ReplacedSlices, int);

protected:
  vtkRAContoursToLabelMap();
  ~vtkRAContoursToLabelMap() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Label = 1;
  int ReplacedSlices = 0;

private:
  vtkRAContoursToLabelMap(const vtkRAContoursToLabelMap&) = delete;
  void operator=(const vtkRAContoursToLabelMap&) = delete;
};

#endif
