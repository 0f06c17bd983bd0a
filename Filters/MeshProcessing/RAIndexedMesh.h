// Indexed triangle meshes in and out of vtkPolyData for the mesh-processing filters (private to
// the module), with the input checks they all share.
#ifndef RAIndexedMesh_h
#define RAIndexedMesh_h

#include "RAMeshGeometry.h"

#include "vtkSmartPointer.h"

#include <array>
#include <string>
#include <vector>

class vtkPolyData;

namespace ra
{
struct IndexedMesh
{
  std::vector<Vec3> Points;
  std::vector<std::array<int, 3>> Triangles;
  /// What the import changed, for warnings: points merged with an identical one, triangles
  /// dropped because two of their corners were the same point.
  int MergedPoints = 0;
  int DroppedTriangles = 0;
  /// Edges used by one triangle only (an open mesh).
  int BoundaryEdges = 0;
};

/// Reads the triangles of \a input. Points at identical coordinates are merged and triangles that
/// collapse to an edge or a point are dropped (both counted). Returns an empty string, or what is
/// wrong: no triangles, cells other than triangles, NaN or infinite coordinates, an edge shared by
/// more than two triangles or twice in the same direction (non-manifold or inconsistently
/// oriented), a vertex where separate fans of triangles meet, or (with \a requireClosed) a
/// boundary.
std::string ImportTriangleMesh(vtkPolyData* input, bool requireClosed, IndexedMesh& mesh);

/// The checks of ImportTriangleMesh on triangles over \a points vertices (edges, vertex fans,
/// with \a requireClosed a boundary); counts the boundary edges into \a boundaryEdges if given.
std::string CheckTriangleMesh(size_t points,
  const std::vector<std::array<int, 3>>& triangles,
  bool requireClosed,
  int* boundaryEdges = nullptr);

/// The topology of a closed triangle mesh: its connected parts and its Euler characteristic
/// V - E + F (2 per sphere-like part, 2 less per handle), counting only vertices in use.
struct Topology
{
  int Components = 0;
  long EulerCharacteristic = 0;
  bool operator==(const Topology& o) const
  {
    return Components == o.Components && EulerCharacteristic == o.EulerCharacteristic;
  }
  bool operator!=(const Topology& o) const { return !(*this == o); }
};
Topology ClosedMeshTopology(size_t points, const std::vector<std::array<int, 3>>& triangles);

/// For each triangle, the triangle across each edge k (corners k, k + 1), or -1 on a boundary.
std::vector<std::array<int, 3>> EdgeNeighbours(size_t points,
  const std::vector<std::array<int, 3>>& triangles);

/// The connected parts of \a mesh (triangles sharing a vertex are in one part), each with its
/// own points, in the order of their first triangles.
std::vector<IndexedMesh> ConnectedParts(const IndexedMesh& mesh);

/// Bisects edges longer than \a maxLength at their midpoints (longest edge first, both triangles of
/// the edge) until none is left: the surface does not change, its triangles get no larger than the
/// scale of the work done on it. The mesh must be closed and oriented.
void RefineLongEdges(IndexedMesh& mesh, double maxLength);

/// The mesh as vtkPolyData (points used by a triangle only, in first-use order).
vtkSmartPointer<vtkPolyData> ExportTriangleMesh(const std::vector<Vec3>& points,
  const std::vector<std::array<int, 3>>& triangles);
}

#endif
