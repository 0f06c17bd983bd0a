// Texture coordinates without streaks: the surface cut into charts, each projected along its
// own direction, so that no triangle sees the texture stretched more than twice.
#ifndef RASurfaceCharts_h
#define RASurfaceCharts_h

#include "vtkSmartPointer.h"

class vtkPolyData;

namespace ra
{
/// The rules of the charts.
struct ChartOptions
{
  /// A face joins a chart only within this angle of the chart's direction: an orthographic
  /// projection stretches the texture by 1 / cos(angle), so 59 degrees keeps it under 2x.
  double MaxAngleDegrees = 59;
  /// Passes in which a face takes the chart of most of its neighbours (where the angle allows):
  /// fewer, rounder charts, so fewer seams.
  int SmoothingPasses = 6;
  /// Charts with fewer faces are merged into a neighbour where the angle allows: specks of
  /// texture at a seam would read as a flaw.
  int MinChartFaces = 30;
  /// Merging passes at most: each pass moves faces only into larger charts, and a few suffice;
  /// the bound keeps an odd mesh from cycling.
  int MergePasses = 32;
  /// Texture repeats per mm (1 / tile size).
  double Scale = 1.0 / 60.0;
};

/// What the charts came to.
struct ChartSummary
{
  int Charts = 0;
  long long SeamEdges = 0;
};

/// \a mesh (triangles with point normals) with each vertex split once per chart it touches, point
/// texture coordinates ("TCoords", the chart's plane coordinates times Scale) and tangents (the
/// chart's u axis in each vertex's tangent plane; u x v is the chart's direction, so the
/// bitangent n x t runs along +v). Charts start from the six axis directions.
vtkSmartPointer<vtkPolyData> ProjectCharts(vtkPolyData* mesh,
  const ChartOptions& options,
  ChartSummary* summary = nullptr);

/// How the texture lies on a textured mesh, over its area.
struct TextureStretch
{
  double AreaStretchedOver2x = 0; ///< share of the area whose texture stretches over 2x
  double Stretch95 = 0;           ///< area-weighted 95th percentile of the stretch
  double DensityRatio = 0;        ///< texel density, 95th over 5th percentile (area-weighted)
};

/// Per triangle, the stretch is the larger singular value of the map from the surface to the
/// texture over the smaller, and the density the texture area over the surface area.
TextureStretch MeasureTextureStretch(vtkPolyData* textured);
} // namespace ra

#endif
