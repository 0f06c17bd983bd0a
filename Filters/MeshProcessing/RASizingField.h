// The edge length the remesher aims at over a virtual geometry: uniform, as the paper's §5.2
// has it, or graded by curvature, which is ours (private to the module).
#ifndef RASizingField_h
#define RASizingField_h

#include "RAVirtualGeometry.h"

#include <vector>

namespace ra
{
/// A target edge length per vertex of a virtual geometry's flat mesh, interpolated in between.
/// Uniform unless graded: then each vertex takes the length over which the surface's normal
/// turns by a set angle (so a tube, a fin or a rim thinner than the target length gets edges
/// that go round it instead of cutting across it), between a minimum and the target, and the
/// lengths are limited to grow by at most a set rate along the surface (neighbouring triangles
/// of very different sizes cannot both be well shaped).
class SizingField
{
public:
  explicit SizingField(double edgeLength = 1)
    : Largest(edgeLength)
  {
  }

  /// Grades the field over \a geometry: at a vertex, \a maxTurn (radians) over the fastest turn
  /// (radians per mm) of the geometry's normals toward the vertices half a target edge to one
  /// target edge away, clamped to [\a minimum, the target]; then no vertex is more than
  /// \a gradation per mm of surface path above another (a shortest-path sweep).
  void GradeByCurvature(const VirtualGeometry& geometry,
    double maxTurn,
    double minimum,
    double gradation);

  /// Shrinks the field to \a size within \a radius of any of \a spots (then limited to grow by
  /// \a gradation per mm again): where a graded remesh left input vertices off the mesh (a fin
  /// thinner than its shortest edge) or triangles outside the bounds, smaller triangles follow
  /// the surface while the rest keeps its size.
  void RefineAround(const VirtualGeometry& geometry,
    const std::vector<Vec3>& spots,
    double radius,
    double size,
    double gradation);

  bool IsUniform() const { return this->Vertex.empty(); }
  /// The target edge length (the field's largest value).
  double Maximum() const { return this->Largest; }
  /// At a flat triangle (the mean of its corners), or at a location on it.
  double At(int triangle) const;
  double At(const VirtualGeometry::Location& at) const;
  /// How many equilateral triangles of the field's sizes cover \a geometry.
  double ExpectedTriangles(const VirtualGeometry& geometry) const;

private:
  /// Lowers the vertices' sizes until none is more than \a gradation per mm of edge path above
  /// another.
  void LimitGrowth(const VirtualGeometry& geometry, double gradation);

  double Largest;
  std::vector<double> Vertex;
  std::vector<std::array<int, 3>> Corners; ///< the geometry's triangles
};
}

#endif
