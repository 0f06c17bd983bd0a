// vtkRAMeshQuality's two self-intersection tests, CGAL's and the kernel's grid, give the same
// count and mark the same triangles: on two spheres that pass through each other, on a box whose
// faces are many coplanar triangles, and on a clean sphere.
#include "RAMeshFixtures.h"

#include "vtkAppendPolyData.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

namespace
{
vtkSmartPointer<vtkPolyData> Shifted(vtkPolyData* mesh, double dx)
{
  vtkNew<vtkTransform> shift;
  shift->Translate(dx, 0.3 * dx, 0.1 * dx);
  vtkNew<vtkTransformPolyDataFilter> move;
  move->SetInputData(mesh);
  move->SetTransform(shift);
  move->Update();
  return move->GetOutput();
}

vtkSmartPointer<vtkPolyData> Together(vtkPolyData* a, vtkPolyData* b)
{
  vtkNew<vtkAppendPolyData> both;
  both->AddInputData(a);
  both->AddInputData(b);
  both->Update();
  return both->GetOutput();
}

vtkSmartPointer<vtkPolyData> SubdividedBox()
{
  const double bounds[6] = { -5, 5, -4, 4, -3, 3 };
  return ratest::SubdividedBox(bounds);
}

struct Count
{
  vtkIdType Pairs = -1;
  std::vector<int> Marks;
};

Count Counted(vtkPolyData* mesh, bool grid)
{
  vtkNew<vtkRAMeshQuality> q;
  q->SetInputData(mesh);
  if (grid)
  {
    q->SetSelfIntersectionTestToGrid();
  }
  q->Update();
  Count c;
  c.Pairs = q->GetSelfIntersections();
  if (vtkDataArray* marks = q->GetOutput()->GetCellData()->GetArray("SelfIntersecting"))
  {
    for (vtkIdType f = 0; f < marks->GetNumberOfTuples(); ++f)
    {
      c.Marks.push_back(static_cast<int>(marks->GetComponent(f, 0)));
    }
  }
  return c;
}

void ExpectTheSame(vtkPolyData* mesh, bool intersecting)
{
  const Count cgal = Counted(mesh, false), grid = Counted(mesh, true);
  EXPECT_EQ(grid.Pairs, cgal.Pairs);
  EXPECT_EQ(grid.Marks, cgal.Marks);
  EXPECT_EQ(cgal.Pairs > 0, intersecting);
}
}

TEST(MeshQuality, GridAndCGALFindTheSameCrossings)
{
  const auto sphere = ratest::Sphere(10, 32);
  ExpectTheSame(Together(sphere, Shifted(sphere, 7)), true);
  const auto box = SubdividedBox();
  ExpectTheSame(Together(box, Shifted(box, 3)), true);
}

TEST(MeshQuality, GridAndCGALAgreeThatACleanMeshHasNone)
{
  ExpectTheSame(ratest::Sphere(10, 32), false);
  ExpectTheSame(SubdividedBox(), false);
}
