// vtkRASurfaceFairing on a sphere remeshed and then rippled one "slice" apart: the ripples go,
// the bound, the angles, the volume and the topology hold; no bound leaves the mesh as it was; a
// label map's other organ keeps the vertices next to it out of its voxels, or holds them.
#include "RAMeshFixtures.h"

#include "vtkRAAdvancingFrontRemeshing.h"
#include "vtkRASurfaceFairing.h"

#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkPoints.h"

#include <cmath>

namespace
{
constexpr double Radius = 20, Edge = 2, Gap = 3, Ripple = 0.25;

/// A well-shaped sphere whose radius ripples with the height, a period of one slice gap: the
/// terraces a remesh of contours keeps.
vtkSmartPointer<vtkPolyData> RippledSphere()
{
  vtkNew<vtkRAAdvancingFrontRemeshing> remesh;
  remesh->SetInputData(ratest::Sphere(Radius, 64));
  remesh->SetTargetEdgeLength(Edge);
  remesh->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(remesh->GetOutput());
  vtkPoints* p = out->GetPoints();
  for (vtkIdType v = 0; v < p->GetNumberOfPoints(); ++v)
  {
    double x[3];
    p->GetPoint(v, x);
    const double s = 1 + Ripple / Radius * std::sin(2 * M_PI * x[2] / Gap);
    p->SetPoint(v, x[0] * s, x[1] * s, x[2] * s);
  }
  return out;
}

double Roughness(vtkPolyData* mesh)
{
  vtkNew<vtkRAMeshQuality> q;
  q->SetInputData(mesh);
  q->ComputeSelfIntersectionsOff();
  q->Update();
  return q->GetMeanNormalDeviation();
}

double LargestMove(vtkPolyData* a, vtkPolyData* b)
{
  double largest = 0;
  for (vtkIdType v = 0; v < a->GetNumberOfPoints(); ++v)
  {
    double x[3], y[3];
    a->GetPoint(v, x);
    b->GetPoint(v, y);
    largest = std::max(largest, std::sqrt(vtkMath::Distance2BetweenPoints(x, y)));
  }
  return largest;
}
}

TEST(SurfaceFairing, RipplesGoWithinTheBoundAndTheAngles)
{
  vtkSmartPointer<vtkPolyData> rippled = RippledSphere();
  const auto before = ratest::Measure(rippled);
  vtkNew<vtkRASurfaceFairing> fair;
  fair->SetInputData(rippled);
  fair->SetMaximumDisplacement(Gap / 2);
  fair->Update();
  vtkPolyData* out = fair->GetOutput();
  const auto after = ratest::Measure(out);
  ratest::ExpectClosedManifold(after, 0, "faired sphere");
  EXPECT_EQ(after.Faces, before.Faces);
  EXPECT_LT(Roughness(out), 0.6 * Roughness(rippled));
  EXPECT_NEAR(fair->GetRoughnessBefore(), Roughness(rippled), 1e-9);
  EXPECT_LE(LargestMove(rippled, out), Gap / 2 + 1e-9);
  EXPECT_GE(after.MinAngle, std::min(30.0, before.MinAngle));
  EXPECT_LE(after.MaxAngle, std::max(120.0, before.MaxAngle));
  EXPECT_NEAR(after.Volume / before.Volume, 1.0, 1e-3);
  std::cout << "rippled sphere: roughness " << Roughness(rippled) << " -> " << Roughness(out)
            << " degrees, largest move " << LargestMove(rippled, out) << " mm, angles ["
            << after.MinAngle << ", " << after.MaxAngle << "]\n";
}

TEST(SurfaceFairing, NoBoundNoChange)
{
  vtkSmartPointer<vtkPolyData> rippled = RippledSphere();
  vtkNew<vtkRASurfaceFairing> fair;
  fair->SetInputData(rippled);
  fair->Update();
  EXPECT_EQ(LargestMove(rippled, fair->GetOutput()), 0.0);
}

namespace
{
/// Label 1 is the sphere's organ, label 2 a neighbour filling the voxels x > Radius / 2, whose
/// faces toward the sphere's lie at x = Radius / 2 + 0.5.
constexpr double NeighbourFaces = Radius / 2 + 0.5;

vtkSmartPointer<vtkImageData> SphereAndNeighbour()
{
  auto labels = vtkSmartPointer<vtkImageData>::New();
  labels->SetOrigin(-30, -30, -30);
  labels->SetSpacing(1, 1, 1);
  labels->SetDimensions(61, 61, 61);
  labels->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  for (int z = 0; z < 61; ++z)
    for (int y = 0; y < 61; ++y)
      for (int x = 0; x < 61; ++x)
      {
        const double px = x - 30.0, py = y - 30.0, pz = z - 30.0;
        const bool inside = px * px + py * py + pz * pz <= Radius * Radius;
        labels->SetScalarComponentFromDouble(x, y, z, 0, px > Radius / 2 ? 2 : (inside ? 1 : 0));
      }
  return labels;
}

vtkSmartPointer<vtkPolyData> FairBeside(vtkPolyData* rippled, bool holdContacts)
{
  vtkNew<vtkRASurfaceFairing> fair;
  fair->SetInputData(rippled);
  fair->SetLabelMapData(SphereAndNeighbour());
  fair->SetLabel(1);
  fair->SetMaximumDisplacement(Gap / 2);
  fair->SetHoldContacts(holdContacts);
  fair->PreserveVolumeOff();
  fair->Update();
  return fair->GetOutput();
}
}

TEST(SurfaceFairing, NoVertexMovesIntoAnotherOrgan)
{
  vtkSmartPointer<vtkPolyData> rippled = RippledSphere();
  vtkSmartPointer<vtkPolyData> out = FairBeside(rippled, false);
  int movedNear = 0;
  for (vtkIdType v = 0; v < rippled->GetNumberOfPoints(); ++v)
  {
    double x[3], y[3];
    rippled->GetPoint(v, x);
    out->GetPoint(v, y);
    if (vtkMath::Distance2BetweenPoints(x, y) == 0)
    {
      continue;
    }
    EXPECT_LT(y[0], NeighbourFaces) << "vertex " << v << " moved into the neighbour's voxels";
    movedNear += x[0] > Radius / 2 - Gap / 2;
  }
  EXPECT_GT(movedNear, 10) << "next to the neighbour the sphere is faired too";
}

TEST(SurfaceFairing, VerticesNextToAnotherOrganHoldStill)
{
  vtkSmartPointer<vtkPolyData> rippled = RippledSphere();
  vtkSmartPointer<vtkPolyData> out = FairBeside(rippled, true);
  int held = 0, moved = 0;
  for (vtkIdType v = 0; v < rippled->GetNumberOfPoints(); ++v)
  {
    double x[3], y[3];
    rippled->GetPoint(v, x);
    out->GetPoint(v, y);
    const bool same = vtkMath::Distance2BetweenPoints(x, y) == 0;
    if (x[0] > Radius / 2 + 1)
    {
      EXPECT_TRUE(same) << "vertex " << v << " inside the neighbour's reach moved";
      held += same;
    }
    else if (x[0] < Radius / 2 - Gap)
    {
      moved += !same;
    }
  }
  EXPECT_GT(held, 0);
  EXPECT_GT(moved, 100) << "away from the neighbour the sphere is faired";
}
