// Topology predicates shared by the meshes that edit themselves (private to the module): the
// quadric simplifier's collapse and the editable mesh's collapse ask the same question of an edge.
#ifndef RAMeshTopology_h
#define RAMeshTopology_h

#include <cstdint>

namespace ra
{
/// The link condition of edge ab (Dey, Edelsbrunner et al.): the vertices adjacent to both a and b
/// are exactly the far corners of the edge's \a edgeFaces faces. A collapse that breaks it pinches
/// the surface or glues two sheets together.
///
/// \a facesOfA and \a facesOfB call their argument with each face of a's and of b's star,
/// \a corners(f) lists face f's three vertices, and \a mark is per-vertex scratch that needs no
/// clearing: each use takes fresh values from \a stamp.
template<typename StarA, typename StarB, typename Corners, typename Marks, typename Stamp>
bool LinkConditionHolds(int a,
  int b,
  int edgeFaces,
  StarA&& facesOfA,
  StarB&& facesOfB,
  Corners&& corners,
  Marks& mark,
  Stamp& stamp)
{
  const uint32_t ofA = ++stamp;
  facesOfA(
    [&](int f)
    {
      for (int v : corners(f))
      {
        mark[v] = ofA;
      }
    });
  const uint32_t counted = ++stamp;
  int common = 0;
  facesOfB(
    [&](int f)
    {
      for (int v : corners(f))
      {
        if (v != a && v != b && mark[v] == ofA)
        {
          mark[v] = counted;
          ++common;
        }
      }
    });
  return common == edgeFaces;
}
}

#endif
