// The label-map padding the peer recipe and the fidelity reference share: a label that reaches
// the border of its map is closed there, as 3D Slicer closes it, and a map it does not reach is
// used as it is.
#include "RALabelBorder.h"

#include "vtkDiscreteFlyingEdges3D.h"
#include "vtkFeatureEdges.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

namespace
{
/// A 10^3 map of 0 with label 3 over [lo, hi] on every axis.
vtkSmartPointer<vtkImageData> Cube(int lo, int hi)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(10, 10, 10);
  image->SetSpacing(1.0, 1.0, 2.0);
  image->SetOrigin(-5.0, 3.0, 7.0);
  image->AllocateScalars(VTK_SHORT, 1);
  for (int k = 0; k < 10; ++k)
    for (int j = 0; j < 10; ++j)
      for (int i = 0; i < 10; ++i)
      {
        const bool in = i >= lo && i <= hi && j >= lo && j <= hi && k >= lo && k <= hi;
        *static_cast<short*>(image->GetScalarPointer(i, j, k)) = in ? 3 : 0;
      }
  return image;
}

/// Edges of the label's flying-edges surface used by one triangle only (0: closed).
vtkIdType OpenEdges(vtkImageData* labels)
{
  vtkNew<vtkDiscreteFlyingEdges3D> iso;
  iso->SetInputData(labels);
  iso->SetValue(0, 3);
  vtkNew<vtkFeatureEdges> edges;
  edges->SetInputConnection(iso->GetOutputPort());
  edges->BoundaryEdgesOn();
  edges->FeatureEdgesOff();
  edges->ManifoldEdgesOff();
  edges->NonManifoldEdgesOff();
  edges->Update();
  return edges->GetOutput()->GetNumberOfCells();
}
}

TEST(LabelBorder, ALabelAtTheBorderIsClosedThere)
{
  vtkSmartPointer<vtkImageData> cube = Cube(0, 4);
  ASSERT_TRUE(ratest::LabelTouchesBorder(cube, 3));
  EXPECT_GT(OpenEdges(cube), 0);
  vtkSmartPointer<vtkImageData> closed = ratest::ClosedAtTheBorder(cube, 3);
  EXPECT_EQ(OpenEdges(closed), 0);
  // Same voxels in the same place: one voxel more each way, the same origin and spacing.
  int e[6];
  closed->GetExtent(e);
  EXPECT_EQ(e[0], -1);
  EXPECT_EQ(e[5], 10);
  EXPECT_DOUBLE_EQ(closed->GetOrigin()[1], 3.0);
  EXPECT_DOUBLE_EQ(closed->GetSpacing()[2], 2.0);
  EXPECT_EQ(*static_cast<short*>(closed->GetScalarPointer(0, 0, 0)), 3);
  EXPECT_EQ(*static_cast<short*>(closed->GetScalarPointer(-1, 0, 0)), 0);
}

TEST(LabelBorder, ALabelInsideIsLeftAsItIs)
{
  vtkSmartPointer<vtkImageData> cube = Cube(2, 6);
  EXPECT_FALSE(ratest::LabelTouchesBorder(cube, 3));
  EXPECT_EQ(ratest::ClosedAtTheBorder(cube, 3).Get(), cube.Get());
  EXPECT_EQ(OpenEdges(cube), 0);
}
