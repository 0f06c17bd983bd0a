/**
 * \class vtkRASurfaceTexturing
 * \brief Everything a mesh needs for texture and bump mapping (paper §6.3): point normals,
 * texture coordinates by orthographic projection and tangents.
 *
 * Normals are computed (vtkPolyDataNormals, no splitting, consistent and outward) unless the mesh
 * has them; texture coordinates come from vtkTextureMapToPlane with its automatic least-squares
 * plane, the paper's orthographic projection, scaled so that the texture repeats every TileSize
 * mm (a liver shows tissue detail, not one stretched picture); tangents come from
 * vtkPolyDataTangents. An empty mesh is an error.
 */
#ifndef vtkRASurfaceTexturing_h
#define vtkRASurfaceTexturing_h

#include "RapidAnatomyRenderingRealisticModule.h"
#include "vtkPolyDataAlgorithm.h"

class RAPIDANATOMYRENDERINGREALISTIC_EXPORT vtkRASurfaceTexturing : public vtkPolyDataAlgorithm
{
public:
  static vtkRASurfaceTexturing* New();
  vtkTypeMacro(vtkRASurfaceTexturing, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Length (mm) over which the texture repeats once. Default 60.
  vtkSetClampMacro(TileSize, double, 1e-3, 1e6);
  vtkGetMacro(TileSize, double);
  ///@}

protected:
  vtkRASurfaceTexturing() = default;
  ~vtkRASurfaceTexturing() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double TileSize = 60;

private:
  vtkRASurfaceTexturing(const vtkRASurfaceTexturing&) = delete;
  void operator=(const vtkRASurfaceTexturing&) = delete;
};

#endif
