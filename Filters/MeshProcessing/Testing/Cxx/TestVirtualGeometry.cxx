// The virtual geometry (paper §5.2) over coarse spheres: the quartic patches interpolate the
// mesh's vertices, follow the sphere far more closely than the flat triangles do, have normals
// close to the sphere's, and neighbouring patches meet without gaps.
#include "RAMeshFixtures.h"

#include "RAIndexedMesh.h"
#include "RAVirtualGeometry.h"

#include <random>

TEST(VirtualGeometry, PatchesFollowTheSphereBetterThanFlatTriangles)
{
  const double radius = 10.0;
  ra::IndexedMesh mesh;
  ASSERT_EQ(ra::ImportTriangleMesh(ratest::Sphere(radius, 12), true, mesh), "");
  ra::VirtualGeometry geometry;
  geometry.Build(mesh.Points, mesh.Triangles);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double flatWorst = 0, patchWorst = 0, normalWorst = 0;
  for (size_t t = 0; t < mesh.Triangles.size(); ++t)
  {
    for (int s = 0; s < 20; ++s)
    {
      double u = unit(random), v = unit(random);
      if (u + v > 1)
      {
        u = 1 - u;
        v = 1 - v;
      }
      const ra::VirtualGeometry::Location at{ static_cast<int>(t), 1 - u - v, u, v };
      ra::Vec3 p, n;
      geometry.Evaluate(at, p, n);
      const auto& tri = mesh.Triangles[t];
      const ra::Vec3 flat =
        mesh.Points[tri[0]] * (1 - u - v) + mesh.Points[tri[1]] * u + mesh.Points[tri[2]] * v;
      flatWorst = std::max(flatWorst, std::abs(ra::Norm(flat) - radius));
      patchWorst = std::max(patchWorst, std::abs(ra::Norm(p) - radius));
      normalWorst = std::max(normalWorst, std::acos(std::min(1.0, ra::Dot(n, ra::Normalized(p)))));
    }
    // Corners are interpolated.
    ra::Vec3 p, n;
    geometry.Evaluate({ static_cast<int>(t), 1, 0, 0 }, p, n);
    EXPECT_LT(ra::Distance(p, mesh.Points[mesh.Triangles[t][0]]), 1e-9);
  }
  EXPECT_LT(patchWorst, 0.25 * flatWorst) << "flat " << flatWorst << " mm, patches " << patchWorst;
  EXPECT_LT(vtkMath::DegreesFromRadians(normalWorst), 8.0);
}

TEST(VirtualGeometry, NeighbouringPatchesShareTheirEdges)
{
  ra::IndexedMesh mesh;
  ASSERT_EQ(ra::ImportTriangleMesh(ratest::Torus(10, 3, 16), true, mesh), "");
  ra::VirtualGeometry geometry;
  geometry.Build(mesh.Points, mesh.Triangles);
  // The edge between corners 0 and 1 of each triangle, evaluated from both sides.
  double worst = 0;
  for (size_t t = 0; t < mesh.Triangles.size(); ++t)
  {
    const auto& tri = mesh.Triangles[t];
    for (size_t o = 0; o < mesh.Triangles.size(); ++o)
    {
      const auto& other = mesh.Triangles[o];
      for (int k = 0; k < 3; ++k)
      {
        if (other[k] == tri[1] && other[(k + 1) % 3] == tri[0])
        {
          for (double s : { 0.2, 0.5, 0.7 })
          {
            ra::Vec3 p, q, n;
            geometry.Evaluate({ static_cast<int>(t), 1 - s, s, 0 }, p, n);
            double b[3] = { 0, 0, 0 };
            b[k] = s; // other's corner k is our corner 1
            b[(k + 1) % 3] = 1 - s;
            geometry.Evaluate({ static_cast<int>(o), b[0], b[1], b[2] }, q, n);
            worst = std::max(worst, ra::Distance(p, q));
          }
        }
      }
    }
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(VirtualGeometry, LocateFindsTheClosestFlatTriangle)
{
  ra::IndexedMesh mesh;
  ASSERT_EQ(ra::ImportTriangleMesh(ratest::Sphere(10, 24), true, mesh), "");
  ra::VirtualGeometry geometry;
  geometry.Build(mesh.Points, mesh.Triangles);
  std::mt19937 random(3);
  std::normal_distribution<double> gauss;
  for (int i = 0; i < 200; ++i)
  {
    const ra::Vec3 x = ra::Normalized({ gauss(random), gauss(random), gauss(random) }) * 10.3;
    const auto walk = geometry.Locate(x, i % 7); // from an arbitrary, usually far hint
    const auto search = geometry.Locate(x, -1);  // from the grid
    const auto& tw = mesh.Triangles[walk.Triangle];
    const auto& ts = mesh.Triangles[search.Triangle];
    const ra::Vec3 pw =
      mesh.Points[tw[0]] * walk.U + mesh.Points[tw[1]] * walk.V + mesh.Points[tw[2]] * walk.W;
    const ra::Vec3 ps =
      mesh.Points[ts[0]] * search.U + mesh.Points[ts[1]] * search.V + mesh.Points[ts[2]] * search.W;
    EXPECT_NEAR(ra::Distance(pw, x), ra::Distance(ps, x), 1e-9);
  }
}
