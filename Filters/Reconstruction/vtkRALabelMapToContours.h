/**
 * \class vtkRALabelMapToContours
 * \brief One label of a label map → the closed planar contours of every slice (input of paper §4).
 *
 * Paper §4 reconstructs from "a list of closed loop straight-line segments which do not intersect
 * each other" on each image plane. This filter makes exactly that from a label map: for every
 * slice along the image's third axis it takes the label's mask, smooths it slightly (a Gaussian of
 * SmoothingSigma pixels, so that contours are sub-voxel instead of staircase) and extracts the 0.5
 * iso-line (topology-preserving, see SmoothingSigma) with oriented marching squares
 * (vtkRAMarchingSquares). Outer boundaries and holes both appear, islands are kept, and slices
 * without the label produce nothing.
 *
 * Output: closed vtkPolyLine cells (last id repeats the first) in patient millimetres, through the
 * image's origin, spacing and direction matrix. Material lies to the left of each loop seen from
 * "SliceNormal" (outer loops counter-clockwise, holes clockwise). Cell data "SliceIndex" (the
 * image's k index) and "SlicePosition" (mm along the normal); field data "SliceNormal", "Label".
 *
 * Slices are independent and processed in parallel with vtkSMPTools. An empty label map, or a
 * label that does not occur, is an error naming the labels present.
 */
#ifndef vtkRALabelMapToContours_h
#define vtkRALabelMapToContours_h

#include "RapidAnatomyFiltersReconstructionModule.h"
#include "vtkPolyDataAlgorithm.h"

class RAPIDANATOMYFILTERSRECONSTRUCTION_EXPORT vtkRALabelMapToContours : public vtkPolyDataAlgorithm
{
public:
  static vtkRALabelMapToContours* New();
  vtkTypeMacro(vtkRALabelMapToContours, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The label value to contour. Default 1.
  vtkSetMacro(Label, int);
  vtkGetMacro(Label, int);
  ///@}

  ///@{
  /// Standard deviation, in pixels, of the in-plane Gaussian applied to the mask before contouring;
  /// 0 contours the raw mask (45-degree corner cuts). The smoothed field is clamped to the mask's
  /// side of the iso value at every pixel, so smoothing moves the boundary within a pixel but never
  /// changes which pixel centres are inside: one-pixel islands and gaps survive. Default 0.7.
  vtkSetClampMacro(SmoothingSigma, double, 0.0, 5.0);
  vtkGetMacro(SmoothingSigma, double);
  ///@}

protected:
  vtkRALabelMapToContours();
  ~vtkRALabelMapToContours() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Label = 1;
  double SmoothingSigma = 0.7;

private:
  vtkRALabelMapToContours(const vtkRALabelMapToContours&) = delete;
  void operator=(const vtkRALabelMapToContours&) = delete;
};

#endif
