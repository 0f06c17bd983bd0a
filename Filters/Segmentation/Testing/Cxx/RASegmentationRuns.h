// The segmentation chains the tests run: mixture start, then propagation or deformation.
#ifndef RASegmentationRuns_h
#define RASegmentationRuns_h

#include "vtkImageData.h"
#include "vtkPolyData.h"
#include "vtkRAFlippingFreeDeformationSegmentation.h"
#include "vtkRAMixtureOfGaussiansSegmentation.h"
#include "vtkRAOrganPreset.h"
#include "vtkRAPropagationLearningSegmentation.h"
#include "vtkSmartPointer.h"

#include <array>
#include <string>

namespace ratest
{
struct Segmented
{
  vtkSmartPointer<vtkImageData> Start, Labels;
  vtkSmartPointer<vtkPolyData> Surface; ///< deformation only
};

/// Segments \a organ from \a ct at \a seed with \a method ("propagation" or "deformation").
inline Segmented Segment(vtkImageData* ct,
  const std::string& organ,
  const std::string& method,
  const std::array<double, 3>& seed)
{
  vtkNew<vtkRAOrganPreset> preset;
  preset->Load(organ.c_str());
  vtkNew<vtkRAMixtureOfGaussiansSegmentation> start;
  start->SetInputData(ct);
  start->SetPreset(preset);
  start->SetSeedPoint(seed.data());
  start->Update();
  Segmented out;
  out.Start = start->GetOutput();
  if (method == "propagation")
  {
    vtkNew<vtkRAPropagationLearningSegmentation> propagation;
    propagation->SetInputData(ct);
    propagation->SetInitialSegmentationConnection(start->GetOutputPort());
    propagation->SetPreset(preset);
    propagation->SetSeedPoint(seed.data());
    propagation->Update();
    out.Labels = propagation->GetOutput();
  }
  else
  {
    vtkNew<vtkRAFlippingFreeDeformationSegmentation> deformation;
    deformation->SetInputData(ct);
    deformation->SetInitialSegmentationConnection(start->GetOutputPort());
    deformation->SetPreset(preset);
    deformation->Update();
    out.Labels = deformation->GetOutput();
    out.Surface = deformation->GetSurfaceOutput();
  }
  return out;
}
}

#endif
