// The "virtual geometry" of paper §5.2 (private to the module): a smooth surface over a triangle
// mesh, one patch per triangle: a cubic PN triangle built from the vertex positions and normals
// only, degree-elevated to a quartic Bézier net, so that neighbouring patches share their
// boundary curve exactly (C0). Along each
// edge the patches' tangent planes are aligned with one normal field shared by both sides (the
// Gregory-style interior points: one copy per edge, blended rationally), so the surface is
// visually smooth (G1 at the corners and at the third-points of every edge, nearly so between).
//
// Points are addressed by (triangle, barycentric coordinates) of the underlying flat mesh: the
// remesher moves points over the flat mesh and lifts them onto the patches. Projection of a
// point in space walks from a hint triangle to the closest flat triangle (falling back to a
// bounding-box tree when the walk ends far from the surface), then evaluates the patch there.
#ifndef RAVirtualGeometry_h
#define RAVirtualGeometry_h

#include "RAMeshGeometry.h"

#include <array>
#include <atomic>
#include <memory>
#include <mutex>
#include <vector>

namespace ra
{
class VirtualGeometry
{
public:
  struct Location
  {
    int Triangle = -1;
    double U = 1, V = 0, W = 0; ///< barycentric coordinates of the flat triangle's corners
  };

  /// \a triangles must form a closed, oriented 2-manifold over \a points. The vertex normals
  /// (angle-weighted) are averaged over about \a normalRadius mm of surface first, when it is
  /// positive, so that the patches follow the organ rather than the terraces and slivers of a
  /// reconstruction below it.
  void Build(const std::vector<Vec3>& points,
    const std::vector<std::array<int, 3>>& triangles,
    double normalRadius = 0.0);

  /// Closest location on the flat mesh to \a x, searching from \a hint (a triangle; -1: none).
  Location Locate(const Vec3& x, int hint = -1) const;

  /// The patch surface point and its unit normal at a location.
  void Evaluate(const Location& at, Vec3& point, Vec3& normal) const;

  /// Locate then Evaluate.
  Location Project(const Vec3& x, int hint, Vec3& point, Vec3& normal) const
  {
    const Location at = this->Locate(x, hint);
    this->Evaluate(at, point, normal);
    return at;
  }

  /// The vertex normals interpolated at a location: the orientation of the surface at the scale
  /// the normals were smoothed to, for decisions (which side is free, is a triangle folded).
  Vec3 FrameNormal(const Location& at) const;

  const std::vector<Vec3>& Points() const { return this->P; }
  const std::vector<std::array<int, 3>>& Triangles() const { return this->T; }
  /// The vertex normals the patches are built from (smoothed as Build was asked).
  const std::vector<Vec3>& Normals() const { return this->N; }
  /// The triangle across edge k (corners k, k+1) of each triangle.
  const std::vector<std::array<int, 3>>& Neighbours() const { return this->Neighbour; }
  /// Mean edge length of the flat mesh.
  double MeanEdgeLength() const { return this->MeanEdge; }

private:
  /// Closest point of triangle t to x, as barycentric coordinates, and its squared distance.
  double ClosestOnTriangle(int t, const Vec3& x, double& u, double& v, double& w) const;

  /// The closest triangle to \a x over the whole flat mesh, starting from \a best (at squared
  /// distance \a bestD2; none: HUGE_VAL): of equally close triangles, the lowest id, so the
  /// answer does not depend on where the search starts.
  void Nearest(const Vec3& x, Location& best, double& bestD2) const;

  /// Bounding-box tree over the flat triangles: a node holds Order[First, First + Count) and,
  /// unless it is a leaf, its children at Child and Child + 1.
  struct TreeNode
  {
    Box Bounds;
    int First = 0, Count = 0, Child = -1;
  };
  void BuildTree();

  struct Patch
  {
    // Quartic control net: corners and edge points shared with the neighbours, and two copies of
    // each interior point (index [k][0] serves the edge opposite corner k+1, [k][1] corner k+2).
    std::array<Vec3, 15> Net;
    std::array<std::array<Vec3, 2>, 3> Interior;
  };

  std::vector<Vec3> P, N;
  std::vector<std::array<int, 3>> T;
  std::vector<std::array<int, 3>> Neighbour; ///< across edge k (corners k, k+1)
  std::vector<int> FanStart, Fan;            ///< triangles around each vertex
  /// The patch of triangle f, its control net built on first use. Safe to call from several
  /// threads at once (the remesher runs fronts from two seeds together): nets are built under a
  /// lock into fixed blocks, so a patch never moves once published.
  const Patch& PatchAt(int f) const;
  mutable std::unique_ptr<std::atomic<const Patch*>[]> PatchOf; ///< null until built
  mutable std::vector<std::unique_ptr<Patch[]>> Blocks;
  mutable size_t BlockUsed = 0; ///< patches taken from the last block
  mutable std::mutex Building;
  std::vector<TreeNode> Tree; ///< read by searches on several threads at once
  std::vector<int> Order;     ///< triangle ids, each node's a contiguous run
  double MeanEdge = 1;
};
}

#endif
