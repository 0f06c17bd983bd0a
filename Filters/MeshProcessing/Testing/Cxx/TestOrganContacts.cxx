// vtkRAOrganContacts on two boxes whose labels share a face but whose surfaces stop short of it,
// as smoothing leaves them: the crack through the shared voxel faces closes to under half a
// voxel, the boxes stay apart, closed and within the angle bounds, and each grows toward its
// label; measured alone (Separate off), nothing moves. Organs pressed deep into a thin one never
// make any of them cross itself, and a thick organ gives way to a sheet that cannot move.
#include "RAMeshFixtures.h"

#include "vtkRAOrganContacts.h"

#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPointData.h"

#include <initializer_list>
#include <string>

namespace
{
// 3 mm voxels; label 1 fills x < 0, label 2 x > 0, over y, z in [-9, 9]; each box stops Short mm
// short of the shared face x = 0, so the crack through it is twice that.
constexpr double Voxel = 3, Half = 9, Length = 20, Short = 1.2;

vtkSmartPointer<vtkPolyData> Box(double x0, double x1, int label)
{
  const double bounds[6] = { x0, x1, -Half, Half, -Half, Half };
  auto box = ratest::SubdividedBox(bounds);
  vtkNew<vtkIntArray> value;
  value->SetName("Label");
  value->InsertNextValue(label);
  box->GetFieldData()->AddArray(value);
  return box;
}

vtkSmartPointer<vtkImageData> Labels()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  const int n = static_cast<int>(2 * Length / Voxel) + 1, m = static_cast<int>(2 * Half / Voxel);
  image->SetDimensions(n, m, m);
  image->SetSpacing(Voxel, Voxel, Voxel);
  image->SetOrigin(-(n / 2) * Voxel - Voxel / 2, -Half + Voxel / 2, -Half + Voxel / 2);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < n; ++i)
      {
        const double x = image->GetOrigin()[0] + i * Voxel;
        *static_cast<unsigned char*>(image->GetScalarPointer(i, j, k)) = x < 0 ? 1 : 2;
      }
  return image;
}

struct Result
{
  vtkRAOrganContacts::Contact Contact;
  vtkSmartPointer<vtkPolyData> A, B;
};

Result Contacts(bool separate)
{
  vtkNew<vtkMultiBlockDataSet> organs;
  organs->SetBlock(0, Box(-Length, -Short, 1));
  organs->GetMetaData(0u)->Set(vtkCompositeDataSet::NAME(), "left");
  organs->SetBlock(1, Box(Short, Length, 2));
  organs->GetMetaData(1u)->Set(vtkCompositeDataSet::NAME(), "right");
  vtkNew<vtkRAOrganContacts> filter;
  filter->SetInputData(0, organs);
  filter->SetInputData(1, Labels());
  filter->SetSeparate(separate);
  filter->Update();
  EXPECT_EQ(filter->GetContacts().size(), 1u);
  auto* out = vtkMultiBlockDataSet::SafeDownCast(filter->GetOutput());
  Result r;
  r.Contact = filter->GetContacts().at(0);
  r.A = vtkPolyData::SafeDownCast(out->GetBlock(0));
  r.B = vtkPolyData::SafeDownCast(out->GetBlock(1));
  return r;
}

/// One subdivided box per bounds, blocks named by their index, separated with no label map.
vtkSmartPointer<vtkRAOrganContacts> SeparateBoxes(std::initializer_list<const double*> boxes)
{
  vtkNew<vtkMultiBlockDataSet> organs;
  unsigned int block = 0;
  for (const double* bounds : boxes)
  {
    organs->SetBlock(block, ratest::SubdividedBox(bounds));
    organs->GetMetaData(block)->Set(vtkCompositeDataSet::NAME(), std::to_string(block).c_str());
    ++block;
  }
  auto filter = vtkSmartPointer<vtkRAOrganContacts>::New();
  filter->SetInputData(0, organs);
  filter->Update();
  return filter;
}

/// Every organ the filter wrote is closed and crosses itself nowhere.
void ExpectEachClosedAndClear(vtkRAOrganContacts* filter)
{
  auto* out = vtkMultiBlockDataSet::SafeDownCast(filter->GetOutput());
  for (unsigned int b = 0; b < out->GetNumberOfBlocks(); ++b)
  {
    vtkNew<vtkRAMeshQuality> q;
    q->SetInputData(vtkPolyData::SafeDownCast(out->GetBlock(b)));
    q->Update();
    EXPECT_EQ(q->GetSelfIntersections(), 0) << "organ " << b;
    EXPECT_TRUE(q->GetWatertight()) << "organ " << b;
  }
}
}

TEST(OrganContacts, MeasuredAloneTheCrackIsTheBoxesDistance)
{
  const Result r = Contacts(false);
  EXPECT_EQ(r.Contact.SharedPoints, 36);
  EXPECT_NEAR(r.Contact.GapMaximum, 2 * Short, 1e-6);
  EXPECT_NEAR(r.Contact.GapMean, 2 * Short, 1e-6);
}

TEST(OrganContacts, ACrackThroughTheSharedFaceClosesToUnderHalfAVoxel)
{
  const Result r = Contacts(true);
  EXPECT_LE(r.Contact.GapMaximum, 0.5 * Voxel);
  EXPECT_LE(r.Contact.GapP95, 0.2 * Voxel);
  EXPECT_EQ(r.Contact.CrossingAfter, 0);
  EXPECT_EQ(r.Contact.AInsideBAfter + r.Contact.BInsideAAfter, 0);
  const double alone = (Length - Short) * 4 * Half * Half;
  for (vtkPolyData* box : { r.A.Get(), r.B.Get() })
  {
    vtkNew<vtkRAMeshQuality> q;
    q->SetInputData(box);
    q->Update();
    EXPECT_TRUE(q->GetWatertight());
    EXPECT_EQ(q->GetNonManifoldEdges(), 0);
    EXPECT_EQ(q->GetSelfIntersections(), 0);
    EXPECT_GE(q->GetMinimumAngle(), 30.0);
    EXPECT_LE(q->GetMaximumAngle(), 120.0);
    // Toward its label (which reaches x = 0), never past it.
    EXPECT_GT(q->GetVolume(), alone);
    EXPECT_LE(q->GetVolume(), Length * 4 * Half * Half);
  }
}

// A thin plate pressed from both sides by two organs reaching past its middle: pushed out of
// one, its vertices land in the other, and pushed back and forth its faces would fold through
// each other. Whatever the pushes leave, no organ crosses itself.
TEST(OrganContacts, APlatePressedFromBothSidesNeverCrossesItself)
{
  const double plate[6] = { -Half, Half, -Half, Half, -1, 1 };
  const double above[6] = { -6, 6, -5, 7, -0.5, 10 };
  const double below[6] = { -5, 7, -6, 6, -10, 0.5 };
  ExpectEachClosedAndClear(SeparateBoxes({ plate, above, below }));
}

// A sheet thinner than the clearance it needs, lying just under a thick organ's surface: pushed
// out, its two faces would land on each other, so it cannot move; the thick organ gives way
// under it instead, and the two end apart with neither crossing itself.
TEST(OrganContacts, AThickOrganGivesWayToASheetThatCannotMove)
{
  const double sheet[6] = { -4, 4, -4, 4, -0.25, -0.15 };
  const double thick[6] = { -9, 9, -9, 9, -10, 0 };
  vtkSmartPointer<vtkRAOrganContacts> filter = SeparateBoxes({ sheet, thick });
  ASSERT_EQ(filter->GetContacts().size(), 1u);
  const vtkRAOrganContacts::Contact c = filter->GetContacts().at(0);
  EXPECT_GT(c.AInsideBBefore, 0);
  EXPECT_EQ(c.CrossingAfter, 0);
  EXPECT_EQ(c.AInsideBAfter + c.BInsideAAfter, 0);
  EXPECT_TRUE(filter->GetSeparated());
  ExpectEachClosedAndClear(filter);
}
