// vtkRAMedicalImageWriter: geometry and values survive a write/read round trip in every format,
// and a failed write leaves no file.
#include "RATestSupport.h"

#include "vtkRAMedicalImageReader.h"
#include "vtkRAMedicalImageWriter.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkPointData.h"

namespace
{
vtkSmartPointer<vtkImageData> MakeImage()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(7, 5, 4);
  image->SetSpacing(0.8, 1.25, 3.0);
  image->SetOrigin(-12.5, 30.0, 101.0);
  // An oblique, left-handed direction (a flipped axis), as some scanners write.
  const double c = std::cos(0.3), s = std::sin(0.3);
  const double d[9] = { c, -s, 0, s, c, 0, 0, 0, -1 };
  image->SetDirectionMatrix(d);
  image->AllocateScalars(VTK_SHORT, 1);
  auto* v = static_cast<short*>(image->GetScalarPointer());
  for (int n = 0; n < 7 * 5 * 4; ++n)
  {
    v[n] = static_cast<short>(n * 37 - 1000);
  }
  return image;
}

size_t CountFiles(const std::string& dir)
{
  size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir))
  {
    (void)e;
    ++n;
  }
  return n;
}
} // namespace

TEST(MedicalImageWriter, RoundTripKeepsGeometry)
{
  const std::string dir = ratest::ScratchDir("image-writer");
  vtkSmartPointer<vtkImageData> image = MakeImage();
  for (const char* ext : { ".nii.gz", ".nii", ".nrrd", ".mha" })
  {
    const std::string path = dir + "/volume" + ext;
    vtkNew<vtkRAMedicalImageWriter> writer;
    writer->SetFileName(path.c_str());
    writer->SetInputData(image);
    ASSERT_EQ(writer->Write(), 1) << ext;

    vtkNew<vtkRAMedicalImageReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkImageData* back = reader->GetOutput();
    ASSERT_EQ(back->GetScalarType(), VTK_SHORT) << ext;
    for (int a = 0; a < 3; ++a)
    {
      EXPECT_EQ(back->GetDimensions()[a], image->GetDimensions()[a]) << ext;
      EXPECT_NEAR(back->GetSpacing()[a], image->GetSpacing()[a], 1e-5) << ext;
      EXPECT_NEAR(back->GetOrigin()[a], image->GetOrigin()[a], 1e-4) << ext;
    }
    for (int e = 0; e < 9; ++e)
    {
      EXPECT_NEAR(
        back->GetDirectionMatrix()->GetData()[e], image->GetDirectionMatrix()->GetData()[e], 1e-5)
        << ext << " direction element " << e;
    }
    for (vtkIdType n = 0; n < 7 * 5 * 4; ++n)
    {
      ASSERT_EQ(back->GetPointData()->GetScalars()->GetComponent(n, 0),
        image->GetPointData()->GetScalars()->GetComponent(n, 0));
    }
  }
  EXPECT_EQ(CountFiles(dir), 4u) << "no temporary files left behind";
}

TEST(MedicalImageWriter, FailureLeavesNothing)
{
  const std::string dir = ratest::ScratchDir("image-writer-fail");
  vtkSmartPointer<vtkImageData> image = MakeImage();
  for (const std::string path : { dir + "/missing/volume.nii.gz", dir + "/volume.mhd" })
  {
    vtkNew<vtkRAMedicalImageWriter> writer;
    vtkNew<ratest::MessageLog> log;
    log->Watch(writer);
    writer->SetFileName(path.c_str());
    writer->SetInputData(image);
    writer->Write();
    ASSERT_FALSE(log->Errors.empty()) << path;
    EXPECT_NE(log->Errors[0].find(path), std::string::npos);
  }
  EXPECT_EQ(CountFiles(dir), 0u);
}
