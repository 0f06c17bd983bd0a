/**
 * \class vtkRALabelMapIslands
 * \brief Removes the specks and pinholes of a label map: every connected island of a label
 * (26-connected voxels of one value) smaller than MinimumIslandVolume becomes the label that
 * surrounds it.
 *
 * Label maps, hand-drawn or from a network, carry stray voxels of one organ inside another or in
 * the background, and pinholes of background inside an organ; each becomes a tiny extra part (or
 * cavity) of the model. Background counts as a label here, so a pinhole inside an organ is filled
 * with the organ and a speck in the background vanishes. The largest island of every label is
 * always kept, so no organ disappears, however small; islands at or over the volume stay (real
 * parts: lobes, vertebrae, the many parts of a vessel tree cut by the field of view). A dropped
 * island takes the value most of its face neighbours outside it hold.
 *
 * The output is the input with the dropped islands relabelled; GetIslands() lists each dropped
 * island (label, voxels, volume in ml, centre in patient mm, the label it became).
 */
#ifndef vtkRALabelMapIslands_h
#define vtkRALabelMapIslands_h

#include "RapidAnatomyFiltersReconstructionModule.h"
#include "vtkImageAlgorithm.h"

#include <vector>

class RAPIDANATOMYFILTERSRECONSTRUCTION_EXPORT vtkRALabelMapIslands : public vtkImageAlgorithm
{
public:
  static vtkRALabelMapIslands* New();
  vtkTypeMacro(vtkRALabelMapIslands, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Islands below this volume (ml) are dropped; 0 keeps every island. Default 0.1 ml: a speck of
  /// a few voxels at CT resolution, below any organ part a model should show.
  vtkSetClampMacro(MinimumIslandVolume, double, 0.0, 1e6);
  vtkGetMacro(MinimumIslandVolume, double);
  ///@}

  struct Island
  {
    int Label = 0;
    long long Voxels = 0;
    double Volume = 0; ///< ml
    double Center[3] = { 0, 0, 0 };
    int BecameLabel = 0;
  };
  /// The islands the last update dropped, by label then size.
  const std::vector<Island>& GetIslands() const { return this->Islands; }

protected:
  vtkRALabelMapIslands() = default;
  ~vtkRALabelMapIslands() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double MinimumIslandVolume = 0.1;
  std::vector<Island> Islands;

private:
  vtkRALabelMapIslands(const vtkRALabelMapIslands&) = delete;
  void operator=(const vtkRALabelMapIslands&) = delete;
};

#endif
