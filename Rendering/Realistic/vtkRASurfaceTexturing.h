/**
 * \class vtkRASurfaceTexturing
 * \brief Everything a mesh needs for texture and bump mapping (paper §6.3): point normals,
 * texture coordinates and tangents.
 *
 * Normals are computed (vtkPolyDataNormals, no splitting, consistent and outward) unless the mesh
 * has them. Texture coordinates repeat the texture every TileSize mm (a liver shows tissue
 * detail, not one stretched picture), by one of two mappings:
 * - Charts (default): the surface is cut into charts, each a connected region whose faces lie
 *   within 59 degrees of one of the six axis directions (most of a region's neighbours decide a
 *   face's chart, small charts merge), and each chart is projected along its own direction. An
 *   orthographic projection stretches the texture by 1 / cos(angle), so no triangle sees it
 *   stretched twice, and the texel density varies less than 2x. Vertices on a seam between
 *   charts are split, one copy per chart; tangents are each chart's u axis in the tangent plane.
 * - Orthographic: the paper's single projection onto the least-squares plane
 *   (vtkTextureMapToPlane, tangents by vtkPolyDataTangents), which streaks the texture wherever
 *   the surface turns towards the projection direction; kept for comparison.
 * After an update, the Get...Stretch figures tell how the texture lies. An empty mesh is an
 * error.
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

  enum Mappings
  {
    CHARTS = 0,
    ORTHOGRAPHIC = 1
  };

  ///@{
  /// How texture coordinates are made: CHARTS (default) or ORTHOGRAPHIC (the paper's).
  vtkSetClampMacro(Mapping, int, CHARTS, ORTHOGRAPHIC);
  vtkGetMacro(Mapping, int);
  void SetMappingToCharts() { this->SetMapping(CHARTS); }
  void SetMappingToOrthographic() { this->SetMapping(ORTHOGRAPHIC); }
  ///@}

  ///@{
  /// How the texture lies on the last output, over its area: the share whose texture is
  /// stretched over 2x (the larger singular value of the surface-to-texture map over the
  /// smaller), the 95th percentile of that stretch, and the texel density's 95th over its 5th
  /// percentile; with charts, their number and the edges on seams between them.
  vtkGetMacro(AreaStretchedOver2x, double);
  vtkGetMacro(Stretch95, double);
  vtkGetMacro(DensityRatio, double);
  vtkGetMacro(Charts, int);
  vtkGetMacro(SeamEdges, vtkIdType);
  ///@}

  ///@{
  /// Length (mm) over which the texture repeats once. Default 60.
  vtkSetClampMacro(TileSize, double, 1e-3, 1e6);
  vtkGetMacro(TileSize, double);
  ///@}

protected:
  vtkRASurfaceTexturing() = default;
  ~vtkRASurfaceTexturing() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// The paper's projection onto the least-squares plane, with vtkPolyDataTangents.
  void ProjectOrthographically(vtkPolyData* mesh, vtkPolyData* output);

  double TileSize = 60;
  int Mapping = CHARTS;
  double AreaStretchedOver2x = 0, Stretch95 = 0, DensityRatio = 0;
  int Charts = 0;
  vtkIdType SeamEdges = 0;

private:
  vtkRASurfaceTexturing(const vtkRASurfaceTexturing&) = delete;
  void operator=(const vtkRASurfaceTexturing&) = delete;
};

#endif
