// Meshes with known answers for the mesh-processing unit tests: spheres, tori, soups, and broken
// meshes for the bad-input cases.
#ifndef RAMeshFixtures_h
#define RAMeshFixtures_h

#include "RATestSupport.h"

#include "vtkRAMeshQuality.h"

#include "vtkCleanPolyData.h"
#include "vtkCubeSource.h"
#include "vtkLinearSubdivisionFilter.h"
#include "vtkPointData.h"
#include "vtkSphereSource.h"
#include "vtkTriangleFilter.h"

namespace ratest
{
inline vtkSmartPointer<vtkPolyData> Sphere(double radius, int resolution)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(radius);
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  sphere->Update();
  vtkSmartPointer<vtkPolyData> out = sphere->GetOutput();
  out->GetPointData()->Initialize();
  return out;
}

/// A closed box over \a bounds, each face cut into 2 x 4^3 right-angled triangles: coplanar
/// neighbours everywhere, every angle 45 or 90 degrees.
inline vtkSmartPointer<vtkPolyData> SubdividedBox(const double bounds[6])
{
  vtkNew<vtkCubeSource> cube;
  cube->SetBounds(bounds);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(cube->GetOutputPort());
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(triangles->GetOutputPort());
  vtkNew<vtkLinearSubdivisionFilter> subdivide;
  subdivide->SetInputConnection(clean->GetOutputPort());
  subdivide->SetNumberOfSubdivisions(3);
  subdivide->Update();
  vtkSmartPointer<vtkPolyData> box = subdivide->GetOutput();
  box->GetPointData()->Initialize();
  return box;
}

/// A torus (genus 1), outward oriented, whose seam points are repeated (the first row and
/// column of the parameter grid written again as the last), as many exporters write it.
inline vtkSmartPointer<vtkPolyData> Torus(double ring, double tube, int resolution)
{
  const int nu = resolution, nv = std::max(3, resolution / 2);
  vtkNew<vtkPoints> points;
  for (int i = 0; i <= nu; ++i)
  {
    const double u = 2 * M_PI * (i % nu) / nu;
    for (int j = 0; j <= nv; ++j)
    {
      const double v = 2 * M_PI * (j % nv) / nv;
      points->InsertNextPoint((ring + tube * std::cos(v)) * std::cos(u),
        (ring + tube * std::cos(v)) * std::sin(u),
        tube * std::sin(v));
    }
  }
  vtkNew<vtkCellArray> polys;
  auto id = [nv](int i, int j) { return static_cast<vtkIdType>(i * (nv + 1) + j); };
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      const vtkIdType t1[3] = { id(i, j), id(i + 1, j), id(i + 1, j + 1) };
      const vtkIdType t2[3] = { id(i, j), id(i + 1, j + 1), id(i, j + 1) };
      polys->InsertNextCell(3, t1);
      polys->InsertNextCell(3, t2);
    }
  }
  vtkNew<vtkPolyData> torus;
  torus->SetPoints(points);
  torus->SetPolys(polys);
  return torus;
}

/// Every triangle with its own three points (an STL soup).
inline vtkSmartPointer<vtkPolyData> Soup(vtkPolyData* mesh)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    mesh->GetCellPoints(c, ids);
    vtkIdType out[3];
    for (int k = 0; k < 3; ++k)
    {
      out[k] = points->InsertNextPoint(mesh->GetPoint(ids->GetId(k)));
    }
    polys->InsertNextCell(3, out);
  }
  vtkNew<vtkPolyData> soup;
  soup->SetPoints(points);
  soup->SetPolys(polys);
  return soup;
}

struct QualitySummary
{
  vtkIdType Faces, Boundary, NonManifold, Inconsistent, SelfIntersections;
  int Genus;
  double MinAngle, MaxAngle, Volume, Mean, Hausdorff;
};

/// vtkRAMeshQuality's figures, with distances to \a reference when given.
inline QualitySummary Measure(vtkPolyData* mesh, vtkPolyData* reference = nullptr)
{
  vtkNew<vtkRAMeshQuality> q;
  q->SetInputData(mesh);
  if (reference)
  {
    q->SetInputData(1, reference);
  }
  q->Update();
  return { q->GetNumberOfTriangles(),
    q->GetBoundaryEdges(),
    q->GetNonManifoldEdges(),
    q->GetInconsistentEdges(),
    q->GetSelfIntersections(),
    q->GetGenus(),
    q->GetMinimumAngle(),
    q->GetMaximumAngle(),
    q->GetVolume(),
    q->GetMeanDistance(),
    q->GetHausdorffDistance() };
}

/// Closed, manifold, oriented, no self-intersection, of the given genus.
inline void ExpectClosedManifold(const QualitySummary& q, int genus, const std::string& what)
{
  EXPECT_EQ(q.Boundary, 0) << what;
  EXPECT_EQ(q.NonManifold, 0) << what;
  EXPECT_EQ(q.Inconsistent, 0) << what;
  EXPECT_EQ(q.SelfIntersections, 0) << what;
  EXPECT_EQ(q.Genus, genus) << what;
  EXPECT_GT(q.Volume, 0) << what;
}
}

#endif
