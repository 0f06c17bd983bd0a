// vtkRARTStructReader on both real RT Structure Sets: ROI listing, closed planar polylines in LPS,
// slice bookkeeping, and the bad inputs (an ROI without contours, an unknown ROI, a CT slice).
#include "RATestSupport.h"

#include "vtkRARTStructReader.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"

#include <map>

namespace
{
const char* const Pancreas = "rtstruct-pancreas-ct-cb-001/rtstruct.dcm";
const char* const Breast = "dicompyler-breast-rtss/rtss.dcm";

struct Expected
{
  const char* Name;
  int Contours;
  int Slices;
};

void ExpectListing(const std::string& file, const std::vector<Expected>& expected)
{
  vtkNew<vtkRARTStructReader> reader;
  reader->SetFileName(ratest::Data(file).c_str());
  reader->UpdateInformation();
  std::map<std::string, int> index;
  for (int i = 0; i < reader->GetNumberOfROIs(); ++i)
  {
    index[reader->GetROINameByIndex(i)] = i;
  }
  for (const Expected& e : expected)
  {
    ASSERT_TRUE(index.count(e.Name)) << e.Name;
    EXPECT_EQ(reader->GetROIContourCount(index[e.Name]), e.Contours) << e.Name;
    if (e.Slices >= 0)
    {
      EXPECT_EQ(reader->GetROISliceCount(index[e.Name]), e.Slices) << e.Name;
    }
  }
}

vtkSmartPointer<vtkPolyData> ReadROI(const std::string& file,
  const std::string& roi,
  ratest::MessageLog* log)
{
  vtkNew<vtkRARTStructReader> reader;
  log->Watch(reader);
  reader->SetFileName(ratest::Data(file).c_str());
  reader->SetROIName(roi.c_str());
  reader->Update();
  return reader->GetOutput();
}
} // namespace

TEST(RTStructReader, ListsPancreasROIs)
{
  ExpectListing(Pancreas,
    { { "Bowel_sm_planCT", 98, 36 },
      { "Stomach_duo_planCT", 42, 34 },
      { "LUNG_L", 66, 49 },
      { "LUNG_R", 58, 48 },
      { "ROI", 32, 32 } });
}

TEST(RTStructReader, ListsBreastROIs)
{
  ExpectListing(Breast,
    { { "BODY", 141, 98 },
      { "Lt Lung", 165, 80 },
      { "Heart", 33, -1 },
      { "Breast", 48, -1 },
      { "Nodes", 4, -1 },
      { "Scar", 6, -1 },
      { "Borders", 2, -1 },
      { "Areola", 0, 0 } });
}

TEST(RTStructReader, BowelAsClosedPlanarPolylines)
{
  vtkNew<ratest::MessageLog> log;
  vtkSmartPointer<vtkPolyData> bowel = ReadROI(Pancreas, "Bowel_sm_planCT", log);
  ASSERT_TRUE(log->Errors.empty()) << log->AllErrors();
  ASSERT_EQ(bowel->GetNumberOfLines(), 98);
  vtkDataArray* normal = bowel->GetFieldData()->GetArray("SliceNormal");
  ASSERT_NE(normal, nullptr);
  EXPECT_NEAR(normal->GetComponent(0, 2), 1.0, 1e-6); // axial, pointing superior
  vtkDataArray* position = bowel->GetCellData()->GetArray("SlicePosition");
  vtkDataArray* slice = bowel->GetCellData()->GetArray("SliceIndex");
  ASSERT_NE(position, nullptr);
  ASSERT_NE(slice, nullptr);
  ASSERT_NE(bowel->GetCellData()->GetAbstractArray("ROIName"), nullptr);

  vtkNew<vtkIdList> ids;
  std::map<int, int> perSlice;
  bowel->GetLines()->InitTraversal();
  for (vtkIdType c = 0; bowel->GetLines()->GetNextCell(ids); ++c)
  {
    ASSERT_GE(ids->GetNumberOfIds(), 4);
    EXPECT_EQ(ids->GetId(0), ids->GetId(ids->GetNumberOfIds() - 1)) << "closed";
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
    {
      EXPECT_NEAR(bowel->GetPoint(ids->GetId(i))[2], position->GetComponent(c, 0), 1e-3);
    }
    ++perSlice[static_cast<int>(slice->GetComponent(c, 0))];
  }
  EXPECT_EQ(perSlice.size(), 36u);
  int most = 0;
  for (const auto& kv : perSlice)
  {
    most = std::max(most, kv.second);
  }
  EXPECT_EQ(most, 7);
}

TEST(RTStructReader, ROIWithoutContoursIsAnError)
{
  vtkNew<ratest::MessageLog> log;
  ReadROI(Breast, "Areola", log);
  ASSERT_FALSE(log->Errors.empty());
  EXPECT_NE(log->Errors[0].find("'Areola' has no closed planar contours"), std::string::npos)
    << log->Errors[0];
  EXPECT_NE(log->Errors[0].find("rtss.dcm"), std::string::npos);
}

TEST(RTStructReader, UnknownROIListsTheChoices)
{
  vtkNew<ratest::MessageLog> log;
  ReadROI(Breast, "Liver", log);
  ASSERT_FALSE(log->Errors.empty());
  EXPECT_NE(log->Errors[0].find("no ROI named 'Liver'"), std::string::npos);
  EXPECT_NE(log->Errors[0].find("'Lt Lung'"), std::string::npos);
}

TEST(RTStructReader, CTSliceIsNotAStructureSet)
{
  std::string slice;
  for (const auto& e :
    std::filesystem::directory_iterator(ratest::Data("totalseg-abdomen-dicom/series")))
  {
    slice = e.path().string();
  }
  EXPECT_FALSE(vtkRARTStructReader::IsRTStructFile(slice.c_str()));
  EXPECT_TRUE(vtkRARTStructReader::IsRTStructFile(ratest::Data(Pancreas).c_str()));
  vtkNew<vtkRARTStructReader> reader;
  vtkNew<ratest::MessageLog> log;
  log->Watch(reader);
  reader->SetFileName(slice.c_str());
  reader->SetROIName("x");
  reader->Update();
  ASSERT_FALSE(log->Errors.empty());
  EXPECT_NE(log->Errors[0].find("not an RT Structure Set"), std::string::npos);
}
