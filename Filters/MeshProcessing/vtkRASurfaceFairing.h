/**
 * \class vtkRASurfaceFairing
 * \brief Fairs a closed triangle mesh within a distance bound, keeping its triangles' angles:
 * the slice terraces of surfaces built from planar contours go, the data stays.
 *
 * A surface reconstructed from contours and remeshed faithfully follows every slice step: ridges
 * one slice gap apart run over it. They are the contours' sampling, not anatomy, and where the
 * surface may lie is bounded by the gap: this filter smooths the mesh by Taubin's λ|μ steps
 * (uniform weights), with every vertex kept within MaximumDisplacement of where it started and
 * every move made only where the triangles around the vertex stay within [MinimumAngle,
 * MaximumAngle] (or get no worse, where they already are outside) and do not fold. Afterwards
 * the enclosed volume is restored by a common offset along the normals (PreserveVolume), and
 * where triangles came to cross, their corners and neighbours are put back until none do.
 *
 * With MaximumDisplacement half the slice gap (what `rapid-anatomy build` sets), the model stays
 * within half a gap of the reconstruction. 0 (default): the mesh is passed through.
 *
 * Given the label map the surface was built from (input 1, optional) and its Label, no vertex
 * within MaximumDisplacement and a voxel of another organ (a label neither 0 nor Label) moves
 * into that organ's voxels: fairing rounds off the grooves where neighbours lie, and would fair
 * organs that touch in the map into each other. With HoldContacts, those vertices do not move
 * at all.
 *
 * Input: a closed, manifold, oriented triangle mesh (what vtkRAAdvancingFrontRemeshing writes);
 * its connectivity and field data are kept, point normals dropped (the points moved).
 */
#ifndef vtkRASurfaceFairing_h
#define vtkRASurfaceFairing_h

#include "RapidAnatomyFiltersMeshProcessingModule.h"
#include "vtkPolyDataAlgorithm.h"

class vtkImageData;

class RAPIDANATOMYFILTERSMESHPROCESSING_EXPORT vtkRASurfaceFairing : public vtkPolyDataAlgorithm
{
public:
  static vtkRASurfaceFairing* New();
  vtkTypeMacro(vtkRASurfaceFairing, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// mm a vertex may end from where it started. 0 (default): no fairing.
  vtkSetClampMacro(MaximumDisplacement, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumDisplacement, double);
  ///@}

  ///@{
  /// The label map (input 1, optional): see above.
  void SetLabelMapConnection(vtkAlgorithmOutput* output);
  void SetLabelMapData(vtkImageData* labels);
  ///@}

  ///@{
  /// The surface's own label in the label map. Default 1.
  vtkSetMacro(Label, int);
  vtkGetMacro(Label, int);
  ///@}

  ///@{
  /// With the label map: vertices near another organ's voxels keep the remesh's place (on), or
  /// move but never into those voxels (off, default). A scene turns it on: its separation of
  /// touching organs starts from their remeshed surfaces, which meet along the labels' boundary.
  vtkSetMacro(HoldContacts, bool);
  vtkGetMacro(HoldContacts, bool);
  vtkBooleanMacro(HoldContacts, bool);
  ///@}

  ///@{
  /// λ|μ pairs of steps. Default 40.
  vtkSetClampMacro(NumberOfIterations, int, 0, 10000);
  vtkGetMacro(NumberOfIterations, int);
  ///@}

  ///@{
  /// Angle bounds, degrees, that no move may break. Defaults 30 and 120.
  vtkSetClampMacro(MinimumAngle, double, 0.0, 60.0);
  vtkGetMacro(MinimumAngle, double);
  vtkSetClampMacro(MaximumAngle, double, 60.0, 180.0);
  vtkGetMacro(MaximumAngle, double);
  ///@}

  ///@{
  /// Restore the enclosed volume after smoothing. Default on.
  vtkSetMacro(PreserveVolume, bool);
  vtkGetMacro(PreserveVolume, bool);
  vtkBooleanMacro(PreserveVolume, bool);
  ///@}

  ///@{
  /// After an update: the mean angle between neighbouring faces' normals (degrees) before and
  /// after, the largest displacement (mm), and the vertices put back where triangles crossed.
  vtkGetMacro(RoughnessBefore, double);
  vtkGetMacro(RoughnessAfter, double);
  vtkGetMacro(LargestDisplacement, double);
  vtkGetMacro(VerticesPutBack, vtkIdType);
  ///@}

protected:
  vtkRASurfaceFairing();
  ~vtkRASurfaceFairing() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Label = 1;

  double MaximumDisplacement = 0.0;
  int NumberOfIterations = 40;
  double MinimumAngle = 30.0;
  double MaximumAngle = 120.0;
  bool PreserveVolume = true;
  bool HoldContacts = false;

  double RoughnessBefore = 0.0;
  double RoughnessAfter = 0.0;
  double LargestDisplacement = 0.0;
  vtkIdType VerticesPutBack = 0;

private:
  vtkRASurfaceFairing(const vtkRASurfaceFairing&) = delete;
  void operator=(const vtkRASurfaceFairing&) = delete;
};

#endif
