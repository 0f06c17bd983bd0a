// The remesher's private kernel: the topology of closed meshes, and the editable mesh's fill of a
// region (how folds where fronts closed over each other are undone).
#include "RAMeshFixtures.h"

#include "RAEditableMesh.h"
#include "RAIndexedMesh.h"
#include "RAMeshImprovement.h"
#include "RASelfIntersections.h"
#include "RAVirtualGeometry.h"

#include "vtkMath.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <numeric>

namespace
{
struct SphereOnItself
{
  ra::IndexedMesh Mesh;
  ra::VirtualGeometry Geometry;
  explicit SphereOnItself(int resolution = 16)
  {
    EXPECT_EQ(ra::ImportTriangleMesh(ratest::Sphere(10.0, resolution), true, Mesh), "");
    Geometry.Build(Mesh.Points, Mesh.Triangles);
  }
};

/// The triangles of \a mesh whose centroids lie within \a halfWidth of the plane z = 0.
std::vector<int> Equator(const ra::EditableMesh& mesh, double halfWidth)
{
  std::vector<int> band;
  for (size_t t = 0; t < mesh.TriangleCount(); ++t)
  {
    double z = 0;
    for (int v : mesh.Corners(t))
    {
      z += mesh.Position(v).Z / 3.0;
    }
    if (std::abs(z) < halfWidth)
    {
      band.push_back(static_cast<int>(t));
    }
  }
  return band;
}

/// The live triangles of \a mesh make one closed, manifold sphere that does not cut itself.
void ExpectClosedSphere(const ra::EditableMesh& mesh)
{
  const auto live = mesh.LiveTriangles();
  EXPECT_EQ(ra::CheckTriangleMesh(mesh.VertexCount(), live, true), "");
  const ra::Topology topology = ra::ClosedMeshTopology(mesh.VertexCount(), live);
  EXPECT_EQ(topology.Components, 1);
  EXPECT_EQ(topology.EulerCharacteristic, 2);
  EXPECT_EQ(ra::CountSelfIntersections(mesh.Positions(), live, 2.0), 0u);
}
}

TEST(MeshTopology, SpheresAndTori)
{
  ra::IndexedMesh sphere, torus;
  ASSERT_EQ(ra::ImportTriangleMesh(ratest::Sphere(10.0, 12), true, sphere), "");
  ASSERT_EQ(ra::ImportTriangleMesh(ratest::Torus(10, 3, 16), true, torus), "");
  const ra::Topology s = ra::ClosedMeshTopology(sphere.Points.size(), sphere.Triangles);
  const ra::Topology t = ra::ClosedMeshTopology(torus.Points.size(), torus.Triangles);
  EXPECT_EQ(s.Components, 1);
  EXPECT_EQ(s.EulerCharacteristic, 2);
  EXPECT_EQ(t.Components, 1);
  EXPECT_EQ(t.EulerCharacteristic, 0);
  // Two parts, one of them a torus: 2 + 0.
  std::vector<std::array<int, 3>> both = sphere.Triangles;
  const int offset = static_cast<int>(sphere.Points.size());
  for (auto f : torus.Triangles)
  {
    both.push_back({ f[0] + offset, f[1] + offset, f[2] + offset });
  }
  const ra::Topology b = ra::ClosedMeshTopology(sphere.Points.size() + torus.Points.size(), both);
  EXPECT_EQ(b.Components, 2);
  EXPECT_EQ(b.EulerCharacteristic, 2);
  EXPECT_NE(b, s);
}

TEST(EditableMesh, RegionFilledAnewStaysAClosedManifold)
{
  SphereOnItself s;
  ra::EditableMesh mesh(s.Geometry, s.Mesh.Points, s.Mesh.Triangles);
  const size_t before = mesh.LiveTriangles().size();
  // Two rings around a triangle: a disk with inner vertices, which go.
  const std::vector<int> region = mesh.Grown(mesh.Grown({ 40 }));
  ASSERT_TRUE(mesh.RetriangulateRegion(region, std::cos(vtkMath::RadiansFromDegrees(60.0)), false));
  EXPECT_LT(mesh.LiveTriangles().size(), before);
  ExpectClosedSphere(mesh);
}

TEST(EditableMesh, RegionsPastTheSizeAskedAreRefused)
{
  // A polar cap of a fine sphere, some 700 triangles: past the default 200, within 2000.
  SphereOnItself s(48);
  ra::EditableMesh mesh(s.Geometry, s.Mesh.Points, s.Mesh.Triangles);
  std::vector<int> cap;
  for (size_t t = 0; t < mesh.TriangleCount(); ++t)
  {
    if (std::all_of(mesh.Corners(t).begin(),
          mesh.Corners(t).end(),
          [&](int v) { return mesh.Position(v).Z > 8.5; }))
    {
      cap.push_back(static_cast<int>(t));
    }
  }
  ASSERT_GT(cap.size(), 200u);
  ASSERT_LT(cap.size(), 2000u);
  const double cos60 = std::cos(vtkMath::RadiansFromDegrees(60.0));
  const size_t before = mesh.LiveTriangles().size();
  EXPECT_FALSE(mesh.RetriangulateRegion(cap, cos60, false));
  EXPECT_EQ(mesh.LiveTriangles().size(), before);
  ASSERT_TRUE(mesh.RetriangulateRegion(cap, cos60, false, 2000));
  EXPECT_LT(mesh.LiveTriangles().size(), before);
  ExpectClosedSphere(mesh);
}

TEST(EditableMesh, RegionThatIsNoDiskIsRefused)
{
  SphereOnItself s;
  ra::EditableMesh mesh(s.Geometry, s.Mesh.Points, s.Mesh.Triangles);
  // A band around the sphere (an annulus: two outlines) and two separate triangles.
  const std::vector<int> band = Equator(mesh, 1.5);
  ASSERT_GT(band.size(), 10u);
  const double cos60 = std::cos(vtkMath::RadiansFromDegrees(60.0));
  EXPECT_FALSE(mesh.RetriangulateRegion(band, cos60, false));
  int far = -1;
  for (size_t t = 0; t < mesh.TriangleCount() && far < 0; ++t)
  {
    if (ra::Distance(mesh.Position(mesh.Corners(t)[0]), mesh.Position(mesh.Corners(0)[0])) > 15)
    {
      far = static_cast<int>(t);
    }
  }
  ASSERT_GE(far, 0);
  EXPECT_FALSE(mesh.RetriangulateRegion({ 0, far }, cos60, false));
  EXPECT_EQ(ra::CheckTriangleMesh(mesh.VertexCount(), mesh.LiveTriangles(), true), "");
}

TEST(EditableMesh, PinchedRegionIsUnpinchedIntoADisk)
{
  // Two triangles of a vertex's star that share only that vertex: their outline passes it twice,
  // so the region is no disk to fill until the rest of the star is taken in.
  SphereOnItself s;
  ra::EditableMesh mesh(s.Geometry, s.Mesh.Points, s.Mesh.Triangles);
  int v = -1;
  for (size_t i = 0; i < mesh.VertexCount() && v < 0; ++i)
  {
    v = mesh.StarOf(i).size() >= 5 && std::abs(mesh.Position(i).Z) < 5 ? static_cast<int>(i) : -1;
  }
  ASSERT_GE(v, 0);
  const std::vector<int>& star = mesh.StarOf(v);
  std::vector<int> pinched = { star[0] };
  for (int t : star)
  {
    int shared = 0;
    for (int a : mesh.Corners(t))
    {
      shared += std::count(mesh.Corners(star[0]).begin(), mesh.Corners(star[0]).end(), a) > 0;
    }
    if (shared == 1)
    {
      pinched.push_back(t);
      break;
    }
  }
  ASSERT_EQ(pinched.size(), 2u);
  const double cos60 = std::cos(vtkMath::RadiansFromDegrees(60.0));
  EXPECT_FALSE(mesh.RetriangulateRegion(pinched, cos60, false));
  std::vector<int> region = mesh.Unpinched(pinched, 2000);
  std::vector<int> starSorted = star;
  std::sort(starSorted.begin(), starSorted.end());
  EXPECT_EQ(region, starSorted) << "the pinch's star, no more";
  EXPECT_EQ(mesh.Unpinched(starSorted, 2000), starSorted) << "a disk is left as it is";
  ASSERT_TRUE(mesh.RetriangulateRegion(region, cos60, false));
  EXPECT_TRUE(mesh.IsVertexDead(v));
  ExpectClosedSphere(mesh);
}

TEST(EditableMesh, BandIsStitchedWhenAsked)
{
  SphereOnItself s;
  ra::EditableMesh mesh(s.Geometry, s.Mesh.Points, s.Mesh.Triangles);
  // Three rings of triangles round the equator: a band with two rows of inner vertices.
  const std::vector<int> band = Equator(mesh, 2.5);
  const double cos60 = std::cos(vtkMath::RadiansFromDegrees(60.0));
  const size_t before = mesh.LiveTriangles().size();
  EXPECT_FALSE(mesh.RetriangulateRegion(band, cos60, false));
  ASSERT_TRUE(mesh.RetriangulateRegion(band, cos60, false, 200, true));
  EXPECT_LT(mesh.LiveTriangles().size(), before);
  ExpectClosedSphere(mesh);
}

TEST(EditableMesh, TriangleWithinTriesTheRememberedOneFirstAndIsRightWithout)
{
  SphereOnItself s;
  ra::EditableMesh mesh(s.Geometry, s.Mesh.Points, s.Mesh.Triangles);
  // A point just off the sphere (radius 10) beside triangle 40, and one 3 mm outside.
  const auto f = mesh.Corners(40);
  const ra::Vec3 c = (mesh.Position(f[0]) + mesh.Position(f[1]) + mesh.Position(f[2])) / 3.0;
  const ra::Vec3 near = c * 1.01, far = c * (13.0 / ra::Norm(c));
  const int found = mesh.TriangleWithin(near, 0.5);
  ASSERT_GE(found, 0);
  EXPECT_EQ(mesh.TriangleWithin(near, 0.5, 40), 40);
  // A remembered triangle on the far side, one past the end, or one taken out by an edit: the
  // search finds what it finds without one.
  int opposite = -1;
  for (size_t t = 0; t < mesh.TriangleCount() && opposite < 0; ++t)
  {
    if (ra::Dot(mesh.Position(mesh.Corners(t)[0]), c) < 0)
    {
      opposite = static_cast<int>(t);
    }
  }
  ASSERT_GE(opposite, 0);
  EXPECT_EQ(mesh.TriangleWithin(near, 0.5, opposite), found);
  EXPECT_EQ(mesh.TriangleWithin(near, 0.5, static_cast<int>(mesh.TriangleCount())), found);
  EXPECT_EQ(mesh.TriangleWithin(far, 0.5, 40), -1);
  EXPECT_EQ(mesh.TriangleWithin(far, 0.5), -1);
  const int a = f[0], b = f[1];
  ASSERT_TRUE(mesh.Collapse(a,
    b,
    (mesh.Position(a) + mesh.Position(b)) * 0.5,
    std::cos(vtkMath::RadiansFromDegrees(60.0))));
  ASSERT_TRUE(mesh.IsDead(40));
  const int after = mesh.TriangleWithin(near, 0.5, 40);
  ASSERT_GE(after, 0);
  EXPECT_FALSE(mesh.IsDead(after));
  EXPECT_TRUE(mesh.HasTriangleWithin(near, 0.5));
}

TEST(EditableMesh, OnACreaseAMoveMayLeaveATurnedTriangleNoWorse)
{
  SphereOnItself s;
  ra::EditableMesh mesh(s.Geometry, s.Mesh.Points, s.Mesh.Triangles);
  // Triangle 40's corner u lifted off the sphere (no checks): the triangles of v's star that
  // hold u turn far from the surface, as on a crease the remeshing left.
  const int v = mesh.Corners(40)[0], u = mesh.Corners(40)[1];
  const ra::Vec3 lifted = mesh.Position(u) * 1.5;
  mesh.Restore(u, lifted, mesh.FrameNormal(u), mesh.HintOf(u));
  const double cos45 = std::cos(vtkMath::RadiansFromDegrees(45.0));
  const auto& f = mesh.Corners(40);
  ASSERT_FALSE(mesh.Faces(
    mesh.Position(f[0]), mesh.Position(f[1]), mesh.Position(f[2]), f[0], f[1], f[2], cos45));
  // Along the surface away from u the turned triangles flatten; toward u they steepen.
  const ra::Vec3 n = mesh.FrameNormal(v);
  ra::Vec3 away = mesh.Position(v) - mesh.Position(u);
  away = ra::Normalized(away - n * ra::Dot(away, n));
  const ra::Vec3 start = mesh.Position(v);
  const double step = 0.2 * ra::Distance(start, s.Mesh.Points[u]);
  EXPECT_FALSE(mesh.Move(v, start + away * step, cos45));
  EXPECT_FALSE(mesh.Move(v, start - away * step, cos45, false, true));
  EXPECT_EQ(ra::Distance(mesh.Position(v), start), 0.0);
  EXPECT_TRUE(mesh.Move(v, start + away * step, cos45, false, true));
  EXPECT_GT(ra::Distance(mesh.Position(v), start), 0.5 * step);
  EXPECT_EQ(ra::CheckTriangleMesh(mesh.VertexCount(), mesh.LiveTriangles(), true), "");
}

TEST(EditableMesh, OffSurfaceEditsKeepThePointTheyAreGiven)
{
  SphereOnItself s;
  ra::EditableMesh mesh(s.Geometry, s.Mesh.Points, s.Mesh.Triangles);
  const double cos85 = std::cos(vtkMath::RadiansFromDegrees(85.0));
  const int a = mesh.Corners(40)[0], b = mesh.Corners(40)[1];
  // The midpoint of an edge is a chord's, inside the sphere: how far is what OffSurface says.
  const ra::Vec3 mid = (mesh.Position(a) + mesh.Position(b)) * 0.5;
  EXPECT_NEAR(mesh.OffSurface(a, mid), 10.0 - ra::Norm(mid), 0.05);
  EXPECT_NEAR(mesh.OffSurface(a, mesh.Position(a)), 0.0, 1e-9);
  // Collapsed there without projecting, the merged vertex stays on the chord; a collapse that
  // projects puts it on the sphere.
  ra::EditableMesh projected(mesh);
  ASSERT_TRUE(mesh.Collapse(a, b, mid, cos85, false));
  EXPECT_EQ(ra::Distance(mesh.Position(a), mid), 0.0);
  EXPECT_TRUE(mesh.IsVertexDead(b));
  ASSERT_TRUE(projected.Collapse(a, b, mid, cos85));
  EXPECT_NEAR(ra::Norm(projected.Position(a)), 10.0, 0.05);
  EXPECT_EQ(ra::CheckTriangleMesh(mesh.VertexCount(), mesh.LiveTriangles(), true), "");
  EXPECT_EQ(ra::CountSelfIntersections(mesh.Positions(), mesh.LiveTriangles(), 4.0), 0u);
}

namespace
{
/// The state CopyStateFrom takes equal in both meshes, and b's index right for it.
void ExpectSameState(const ra::EditableMesh& a, ra::EditableMesh& b, const std::string& when)
{
  SCOPED_TRACE(when);
  ASSERT_EQ(a.VertexCount(), b.VertexCount());
  ASSERT_EQ(a.TriangleCount(), b.TriangleCount());
  for (size_t v = 0; v < a.VertexCount(); ++v)
  {
    ASSERT_EQ(ra::Distance(a.Position(v), b.Position(v)), 0.0) << "vertex " << v;
    ASSERT_EQ(ra::Distance(a.FrameNormal(v), b.FrameNormal(v)), 0.0) << "vertex " << v;
    ASSERT_EQ(a.HintOf(v), b.HintOf(v)) << "vertex " << v;
    ASSERT_EQ(a.IsVertexDead(v), b.IsVertexDead(v)) << "vertex " << v;
    ASSERT_EQ(a.StarOf(v), b.StarOf(v)) << "vertex " << v; // in the same order
  }
  EXPECT_EQ(a.Triangles(), b.Triangles());
  EXPECT_EQ(a.DeadTriangles(), b.DeadTriangles());
  // The index: b's nearest live triangle to a point just off each live vertex is the one a
  // search of every live triangle finds (ties to the lowest id, as Nearest breaks them).
  for (size_t i = 0; i < a.VertexCount(); ++i)
  {
    if (a.IsVertexDead(i))
    {
      continue;
    }
    const ra::Vec3 x = a.Position(i) * 1.02 + ra::Vec3(0.01, 0.02, 0.03);
    int expected = -1;
    double nearest = 3.0 * 3.0;
    for (size_t t = 0; t < a.TriangleCount(); ++t)
    {
      double u, v, w;
      const auto& f = a.Corners(t);
      const double d = ra::ClosestPointOnTriangle(
        x, a.Position(f[0]), a.Position(f[1]), a.Position(f[2]), u, v, w);
      if (!a.IsDead(t) && d < nearest)
      {
        nearest = d;
        expected = static_cast<int>(t);
      }
    }
    ra::Vec3 p;
    ASSERT_EQ(b.Nearest(x, 3.0, p), expected) << "point " << i;
  }
}

/// Edits of every kind around vertex \a v, to be undone by copies.
void EditAround(ra::EditableMesh& mesh, int v)
{
  const double cos60 = std::cos(vtkMath::RadiansFromDegrees(60.0));
  std::vector<int> nb;
  mesh.Neighbours(v, nb);
  ASSERT_GE(nb.size(), 4u);
  const int w = mesh.Split(v, nb[0]);
  ASSERT_GE(w, 0);
  EXPECT_TRUE(mesh.Move(nb[1], mesh.Position(nb[1]) * 0.97 + mesh.Position(v) * 0.03, cos60));
  EXPECT_TRUE(mesh.Flip(v, nb[2], cos60) || mesh.Flip(v, nb[3], cos60));
  mesh.Neighbours(w, nb);
  EXPECT_TRUE(mesh.Collapse(w, nb[0], (mesh.Position(w) + mesh.Position(nb[0])) * 0.5, cos60) ||
    mesh.Collapse(w, nb[1], (mesh.Position(w) + mesh.Position(nb[1])) * 0.5, cos60));
}
}

TEST(EditableMesh, CopiesTakeOnlyWhatWasEditedAndEndAsWholeCopiesDo)
{
  SphereOnItself s;
  ra::EditableMesh mesh(s.Geometry, s.Mesh.Points, s.Mesh.Triangles);
  const ra::EditableMesh start(mesh); // never linked to again: the state to compare with
  ra::EditableMesh kept(mesh), saved(mesh);
  EditAround(mesh, 10);
  EditAround(mesh, 100);
  ASSERT_GT(mesh.TriangleCount(), start.TriangleCount()); // the splits' triangles
  // Back to the copy: the triangles and vertices born since go.
  mesh.CopyStateFrom(kept);
  ExpectSameState(start, mesh, "back to the copy");
  // Edited again, and the copy brought up to date from it.
  EditAround(mesh, 50);
  kept.CopyStateFrom(mesh);
  ExpectSameState(mesh, kept, "the copy brought up to date");
  // The older copy, still unedited, is still one: back to the start through it.
  EditAround(mesh, 150);
  mesh.CopyStateFrom(saved);
  ExpectSameState(start, mesh, "back to the older copy");
  // And forward again to the newer one, which lacks the edits undone meanwhile.
  mesh.CopyStateFrom(kept);
  ExpectSameState(kept, mesh, "forward to the newer copy");
  // A copy edited itself is no copy any more: taking it is a whole copy, and the same.
  EditAround(kept, 200);
  mesh.CopyStateFrom(kept);
  ExpectSameState(kept, mesh, "from an edited copy");
  EXPECT_EQ(ra::CheckTriangleMesh(mesh.VertexCount(), mesh.LiveTriangles(), true), "");
}

namespace
{
/// Moves v toward its neighbours' centroid (so the order of the moves matters, as in a
/// smoothing) plus a step along the surface drawn from its id, of up to 3 mm (a third of the
/// sphere's edges, so that some moves are refused and some stars leave their vertex's reach).
void DrawnMove(ra::EditableMesh& mesh, int v, std::vector<int>& nb)
{
  mesh.Neighbours(v, nb);
  ra::Vec3 centroid;
  for (int u : nb)
  {
    centroid += mesh.Position(u) / static_cast<double>(nb.size());
  }
  const ra::Vec3 n = mesh.FrameNormal(v);
  const ra::Vec3 a = ra::Normalized(ra::Cross(n, ra::Vec3(0.3, 0.5, 0.8)));
  const ra::Vec3 b = ra::Cross(n, a);
  const double angle = 2.39996 * v, length = 0.5 * (v % 7);
  mesh.Move(v,
    centroid + (a * std::cos(angle) + b * std::sin(angle)) * length,
    std::cos(vtkMath::RadiansFromDegrees(45.0)));
}

/// One sweep of DrawnMove by ForEachVertexInBlocks; counts each vertex's visits that were not
/// put off, and those that were.
void SweepInBlocks(ra::EditableMesh& mesh, std::vector<int>& visits, std::vector<int>& putOff)
{
  visits.assign(mesh.VertexCount(), 0);
  putOff.assign(mesh.VertexCount(), 0);
  mesh.ForEachVertexInBlocks(
    [&](int v)
    {
      thread_local std::vector<int> nb;
      DrawnMove(mesh, v, nb);
      (ra::EditableMesh::Deferred() ? putOff : visits)[v] += 1;
    });
}
}

// The smoothing's and the volume match's sweeps run on every core, block by block: the mesh must
// be the one a single core makes, every vertex visited once (one put off is visited again), the
// mesh clear (moves checked on two threads at once must not miss each other), and the journal
// complete (a copy from before, brought up to date, equals the mesh).
TEST(EditableMesh, SweepsInBlocksGiveTheMeshOneCoreGives)
{
  ra::IndexedMesh sphere;
  ASSERT_EQ(ra::ImportTriangleMesh(ratest::Sphere(100.0, 64), true, sphere), "");
  ra::VirtualGeometry geometry;
  geometry.Build(sphere.Points, sphere.Triangles);
  ra::EditableMesh one(geometry, sphere.Points, sphere.Triangles);
  ra::EditableMesh two(geometry, sphere.Points, sphere.Triangles);
  ra::EditableMesh inOrder(geometry, sphere.Points, sphere.Triangles);
  const ra::EditableMesh before(two);
  ra::EditableMesh copy(two);
  std::vector<int> visits, putOff;
  vtkSMPTools::LocalScope(vtkSMPTools::Config{ 1 }, [&]() { SweepInBlocks(one, visits, putOff); });
  SweepInBlocks(two, visits, putOff);
  ExpectSameState(one, two, "one thread and two");
  size_t moved = 0;
  for (size_t v = 0; v < two.VertexCount(); ++v)
  {
    EXPECT_EQ(visits[v], 1) << "vertex " << v;
    moved += ra::Distance(two.Position(v), before.Position(v)) > 0;
  }
  EXPECT_GT(moved, two.VertexCount() / 2);
  // The longer steps take some stars out of their vertex's reach: those were put off and
  // visited again (402 of them).
  EXPECT_GT(std::accumulate(putOff.begin(), putOff.end(), 0), 0);
  EXPECT_EQ(ra::CountSelfIntersections(two.Positions(), two.LiveTriangles(), 10.0), 0u);
  EXPECT_EQ(ra::CheckTriangleMesh(two.VertexCount(), two.LiveTriangles(), true), "");
  copy.CopyStateFrom(two);
  ExpectSameState(two, copy, "a copy from before, brought up to date");
  // The sweep went by blocks: vertex after vertex, the same moves meet the centroids otherwise.
  std::vector<int> nb;
  bool differs = false;
  for (size_t v = 0; v < inOrder.VertexCount(); ++v)
  {
    DrawnMove(inOrder, static_cast<int>(v), nb);
    differs = differs || ra::Distance(inOrder.Position(v), two.Position(v)) > 0;
  }
  EXPECT_TRUE(differs);
}

TEST(EditableMesh, MatchVolumeGivesBackWhatTheChordsCutOff)
{
  SphereOnItself s;
  ra::EditableMesh mesh(s.Geometry, s.Mesh.Points, s.Mesh.Triangles);
  const double inscribed = ra::EnclosedVolume(mesh.Positions(), mesh.LiveTriangles());
  const double sphere = 4.0 / 3.0 * vtkMath::Pi() * 1000.0;
  ASSERT_LT(inscribed, 0.97 * sphere); // the flat triangles are chords under the sphere
  ra::ImprovementOptions options;
  options.EdgeLength = 4.0;
  options.MinimumAngle = 0; // none outside the bounds: every vertex may move
  options.MaximumAngle = 180;
  const double reached = ra::MatchVolume(mesh, options, sphere);
  EXPECT_NEAR(reached, sphere, 1e-3 * sphere);
  EXPECT_NEAR(ra::EnclosedVolume(mesh.Positions(), mesh.LiveTriangles()), reached, 1e-9 * sphere);
  // Outward, and by about the same for every vertex.
  for (size_t v = 0; v < mesh.VertexCount(); ++v)
  {
    EXPECT_GT(ra::Norm(mesh.Position(v)), ra::Norm(s.Mesh.Points[v]));
  }
  EXPECT_EQ(ra::CountSelfIntersections(mesh.Positions(), mesh.LiveTriangles(), 4.0), 0u);
  // With the remesher's bounds, no triangle goes outside them on the way.
  ra::EditableMesh bounded(s.Geometry, s.Mesh.Points, s.Mesh.Triangles);
  options.MinimumAngle = 30;
  options.MaximumAngle = 120;
  const int bad = ra::CountBadTriangles(bounded, 30, 120);
  EXPECT_GT(ra::MatchVolume(bounded, options, sphere), inscribed);
  EXPECT_LE(ra::CountBadTriangles(bounded, 30, 120), bad);
}

TEST(TriangleIntersection, ContactAtOnePositionCountsUnlessTheVertexIsShared)
{
  const ra::Vec3 o(0, 0, 0), a(1, 0, 0), b(0, 1, 0), c(-1, 0, 0.5), d(0, -1, 0.5);
  // The same corner position under two ids: the triangles touch there (CGAL counts it).
  EXPECT_TRUE(ra::TrianglesIntersect({ 0, 1, 2 }, { o, a, b }, { 3, 4, 5 }, { o, c, d }));
  // One vertex, shared: meeting there is what neighbours do.
  EXPECT_FALSE(ra::TrianglesIntersect({ 0, 1, 2 }, { o, a, b }, { 0, 4, 5 }, { o, c, d }));
  // Apart, and crossing.
  EXPECT_FALSE(
    ra::TrianglesIntersect({ 0, 1, 2 }, { o, a, b }, { 3, 4, 5 }, { ra::Vec3(0, 0, 1), c, d }));
  EXPECT_TRUE(ra::TrianglesIntersect({ 0, 1, 2 },
    { o, a, b },
    { 3, 4, 5 },
    { ra::Vec3(0.2, 0.2, -1), ra::Vec3(0.3, 0.2, 1), ra::Vec3(0.2, 0.3, 1) }));
}

TEST(TriangleIntersection, FloatingPointFiltersKeepTheExactAnswers)
{
  const ra::Vec3 o(0, 0, 0), a(1, 0, 0), b(0, 1, 0);
  // Sharing vertex o, each straddling the other's plane (the plane test cannot tell): apart
  // around o, so they meet there alone ...
  EXPECT_FALSE(ra::TrianglesIntersect({ 0, 1, 2 },
    { o, ra::Vec3(1, 0, 0.1), ra::Vec3(0.5, 0.87, -0.1) },
    { 0, 3, 4 },
    { o, ra::Vec3(-1, 0, 0.1), ra::Vec3(-0.5, -0.87, -0.1) }));
  // ... folded through each other, the far side of one crossing the other ...
  EXPECT_TRUE(ra::TrianglesIntersect({ 0, 1, 2 },
    { o, a, b },
    { 0, 3, 4 },
    { o, ra::Vec3(0.5, 0.2, -0.5), ra::Vec3(0.2, 0.5, 0.5) }));
  // ... or apart around o but with a corner each at one position (distinct ids): they touch.
  EXPECT_TRUE(
    ra::TrianglesIntersect({ 0, 1, 2 }, { o, b, a }, { 0, 3, 4 }, { o, a, ra::Vec3(0.5, -1, 0) }));
  // Sharing edge o-a: folded exactly flat onto each other they overlap; a far corner a
  // millionth of a millimetre off the plane, and they do not.
  EXPECT_TRUE(
    ra::TrianglesIntersect({ 0, 1, 2 }, { o, a, b }, { 1, 0, 6 }, { a, o, ra::Vec3(0.5, 0.5, 0) }));
  EXPECT_FALSE(ra::TrianglesIntersect(
    { 0, 1, 2 }, { o, a, b }, { 1, 0, 6 }, { a, o, ra::Vec3(0.5, 0.5, 1e-6) }));
  EXPECT_FALSE(ra::TrianglesIntersect(
    { 0, 1, 2 }, { o, a, b }, { 1, 0, 6 }, { a, o, ra::Vec3(0.5, 0.5, 1e-300) }));
}

TEST(TriangleIntersection, ClosedTrianglesAsCGALSeesThem)
{
  const ra::Vec3 o(0, 0, 0), a(2, 0, 0), b(0, 2, 0);
  // Coplanar overlap, no shared ids.
  EXPECT_TRUE(ra::TrianglesIntersect({ 0, 1, 2 },
    { o, a, b },
    { 3, 4, 5 },
    { ra::Vec3(0.5, 0.5, 0), ra::Vec3(3, 0.5, 0), ra::Vec3(0.5, 3, 0) }));
  // A corner resting on the other's interior (axis-aligned staircases do this exactly).
  EXPECT_TRUE(ra::TrianglesIntersect({ 0, 1, 2 },
    { o, a, b },
    { 3, 4, 5 },
    { ra::Vec3(0.5, 0.5, 0), ra::Vec3(0.5, 0.5, 1), ra::Vec3(1, 0.5, 1) }));
  // Sharing edge o-a: folded flat onto each other, and at a right angle.
  EXPECT_TRUE(
    ra::TrianglesIntersect({ 0, 1, 2 }, { o, a, b }, { 1, 0, 6 }, { a, o, ra::Vec3(1, 1, 0) }));
  EXPECT_FALSE(
    ra::TrianglesIntersect({ 0, 1, 2 }, { o, a, b }, { 1, 0, 6 }, { a, o, ra::Vec3(1, 0, 1) }));
  // A zero-area triangle (a segment) through the other.
  EXPECT_TRUE(ra::TrianglesIntersect({ 0, 1, 2 },
    { o, a, b },
    { 3, 4, 5 },
    { ra::Vec3(0.5, 0.5, -1), ra::Vec3(0.5, 0.5, 1), ra::Vec3(0.5, 0.5, 0.5) }));
}

TEST(TriangleIntersection, FindIntersectingTrianglesMarksCrossingsOnly)
{
  // A closed sphere has none; a triangle pushed through it from outside crosses two of its faces.
  ra::IndexedMesh sphere;
  ASSERT_EQ(ra::ImportTriangleMesh(ratest::Sphere(10.0, 16), true, sphere), "");
  std::vector<std::array<double, 3>> points;
  for (const ra::Vec3& p : sphere.Points)
  {
    points.push_back({ p.X, p.Y, p.Z });
  }
  std::vector<char> marked;
  EXPECT_EQ(ra::FindIntersectingTriangles(points, sphere.Triangles, marked), 0u);
  EXPECT_EQ(marked.size(), sphere.Triangles.size());
  EXPECT_EQ(std::count(marked.begin(), marked.end(), 1), 0);

  // A spike from the centre to beyond the sphere's surface, through one of its faces.
  const int n = static_cast<int>(points.size());
  points.push_back({ 0.3, 0.2, -0.5 });
  points.push_back({ -0.2, 0.3, 0.5 });
  points.push_back({ 15.0, 0.4, 0.1 });
  auto triangles = sphere.Triangles;
  triangles.push_back({ n, n + 1, n + 2 });
  const std::size_t pairs = ra::FindIntersectingTriangles(points, triangles, marked);
  EXPECT_GE(pairs, 1u);
  EXPECT_EQ(marked.back(), 1);
  EXPECT_EQ(static_cast<std::size_t>(std::count(marked.begin(), marked.end(), 1)), pairs + 1);
}

namespace
{
/// The one-core search the untangling used to list its pairs with: each live triangle in turn
/// queries a grid of the triangles before it, cell by cell (z, y, x), then is listed in it.
std::vector<std::pair<int, int>> OneCorePairs(const std::vector<ra::Vec3>& points,
  const std::vector<std::array<int, 3>>& triangles,
  double cell,
  const std::vector<char>* dead)
{
  std::vector<std::pair<int, int>> pairs;
  ra::TriangleGrid grid;
  grid.Reset(cell, triangles.size());
  std::vector<uint32_t> stamp(triangles.size(), 0);
  uint32_t counter = 0;
  for (size_t i = 0; i < triangles.size(); ++i)
  {
    if (dead && (*dead)[i])
    {
      continue;
    }
    const std::array<ra::Vec3, 3> p = {
      points[triangles[i][0]], points[triangles[i][1]], points[triangles[i][2]]
    };
    const ra::Box box = ra::TriangleBox(p);
    grid.Query(box,
      stamp,
      counter,
      [&](int j)
      {
        const std::array<ra::Vec3, 3> q = {
          points[triangles[j][0]], points[triangles[j][1]], points[triangles[j][2]]
        };
        if (box.Overlaps(ra::TriangleBox(q)) &&
          ra::TrianglesIntersect(triangles[i], p, triangles[j], q))
        {
          pairs.push_back({ static_cast<int>(i), j });
        }
      });
    grid.Insert(static_cast<int>(i), box);
  }
  return pairs;
}
}

TEST(TriangleIntersection, CountSelfIntersectionsMatchesEveryPairTested)
{
  // A sphere with triangles strewn across its surface: the cell-list count must find each
  // crossing pair exactly once, whatever the cell size, as testing all pairs does.
  ra::IndexedMesh sphere;
  ASSERT_EQ(ra::ImportTriangleMesh(ratest::Sphere(10.0, 16), true, sphere), "");
  std::vector<ra::Vec3> points = sphere.Points;
  auto triangles = sphere.Triangles;
  for (int k = 0; k < 24; ++k)
  {
    const double a = 0.7 * k, b = 0.3 * k;
    const ra::Vec3 c(
      10 * std::cos(a) * std::cos(b), 10 * std::sin(a) * std::cos(b), 10 * std::sin(b));
    const int n = static_cast<int>(points.size());
    points.push_back(c * 0.8);
    points.push_back(c * 1.2 + ra::Vec3(1.5, 0, 0));
    points.push_back(c * 1.1 + ra::Vec3(0, 2, 1));
    triangles.push_back({ n, n + 1, n + 2 });
  }
  size_t expected = 0;
  for (size_t i = 0; i < triangles.size(); ++i)
  {
    for (size_t j = i + 1; j < triangles.size(); ++j)
    {
      const std::array<ra::Vec3, 3> p = {
        points[triangles[i][0]], points[triangles[i][1]], points[triangles[i][2]]
      };
      const std::array<ra::Vec3, 3> q = {
        points[triangles[j][0]], points[triangles[j][1]], points[triangles[j][2]]
      };
      expected += ra::TrianglesIntersect(triangles[i], p, triangles[j], q);
    }
  }
  EXPECT_GE(expected, 24u);
  // Some triangles left out as dead, for the pair lists.
  std::vector<char> dead(triangles.size(), 0);
  for (size_t t = 0; t < dead.size(); t += 7)
  {
    dead[t] = 1;
  }
  for (double cell : { 0.3, 2.0, 100.0 })
  {
    EXPECT_EQ(ra::CountSelfIntersections(points, triangles, cell), expected) << "cell " << cell;
    // The pairs found on every core, in the order the one-core search meets them (the
    // untangling mends them in that order).
    const std::vector<char>* masks[] = { nullptr, &dead };
    for (const std::vector<char>* d : masks)
    {
      const std::vector<std::pair<int, int>> serial = OneCorePairs(points, triangles, cell, d);
      EXPECT_EQ(serial.size(), d ? serial.size() : expected);
      EXPECT_EQ(ra::IntersectingPairs(points, triangles, cell, d), serial) << "cell " << cell;
    }
  }
}
