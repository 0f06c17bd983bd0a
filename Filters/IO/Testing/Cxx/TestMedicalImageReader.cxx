// vtkRAMedicalImageReader on real scans: geometry (LPS, slice order and step, direction), HU
// values, series selection, and every bad input.
#include "RATestSupport.h"

#include "vtkRAMedicalImageReader.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkPointData.h"

#include <gdcmAttribute.h>
#include <gdcmReader.h>
#include <gdcmWriter.h>

#include <fstream>

namespace fs = std::filesystem;

namespace
{
const char* const SeriesDir = "totalseg-abdomen-dicom/series";

struct ReadResult
{
  vtkSmartPointer<vtkImageData> Image;
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
};

ReadResult Read(const std::string& path, const std::string& series = "")
{
  vtkNew<vtkRAMedicalImageReader> reader;
  vtkNew<ratest::MessageLog> log;
  log->Watch(reader);
  reader->SetFileName(path.c_str());
  reader->SetSeriesInstanceUID(series.c_str());
  reader->Update();
  ReadResult r;
  r.Errors = log->Errors;
  r.Warnings = log->Warnings;
  if (r.Errors.empty())
  {
    r.Image = reader->GetOutput();
  }
  return r;
}

void ExpectError(const std::string& path, const std::string& fragment)
{
  const ReadResult r = Read(path);
  ASSERT_FALSE(r.Errors.empty()) << path << " was accepted";
  EXPECT_NE(r.Errors[0].find(fragment), std::string::npos) << r.Errors[0];
  EXPECT_NE(r.Errors[0].find(path), std::string::npos) << "message must name the input";
}

std::vector<fs::path> SeriesFiles()
{
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(ratest::Data(SeriesDir)))
  {
    files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

} // namespace

TEST(MedicalImageReader, DicomSeriesGeometryFromPositions)
{
  const ReadResult r = Read(ratest::Data(SeriesDir));
  ASSERT_TRUE(r.Errors.empty()) << r.Errors[0];
  int dims[3];
  r.Image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 512);
  EXPECT_EQ(dims[1], 512);
  EXPECT_EQ(dims[2], 20);
  // The step comes from Image Position Patient (2 mm), not SliceThickness (3 mm).
  EXPECT_NEAR(r.Image->GetSpacing()[2], 2.0, 1e-6);
  EXPECT_NEAR(r.Image->GetSpacing()[0], 0.9765625, 1e-6);
  // LPS origin of the lowest slice.
  EXPECT_NEAR(r.Image->GetOrigin()[0], -249.51, 0.01);
  EXPECT_NEAR(r.Image->GetOrigin()[1], -437.51, 0.01);
  EXPECT_NEAR(r.Image->GetOrigin()[2], -804.5, 0.01);
  vtkMatrix3x3* d = r.Image->GetDirectionMatrix();
  EXPECT_NEAR(d->Determinant(), 1.0, 1e-6);
  // Rescale intercept -1024 applied: air reads as -1024 HU.
  double range[2];
  r.Image->GetPointData()->GetScalars()->GetRange(range);
  EXPECT_EQ(range[0], -1024);
  EXPECT_GT(range[1], 500);
  EXPECT_TRUE(r.Warnings.empty());
}

TEST(MedicalImageReader, DicomSlicesOrderedByPositionNotName)
{
  // Same slices, names in reverse order of position, some with an extension and some without.
  const ReadResult original = Read(ratest::Data(SeriesDir));
  ASSERT_TRUE(original.Errors.empty());
  const std::string dir = ratest::ScratchDir("dicom-renamed");
  const auto files = SeriesFiles();
  for (size_t i = 0; i < files.size(); ++i)
  {
    const std::string name = "img" + std::to_string(1000 - i) + (i % 2 ? ".dcm" : "");
    fs::create_symlink(files[i], fs::path(dir) / name);
  }
  std::ofstream(fs::path(dir) / "README.txt") << "not a DICOM file\n";
  const ReadResult renamed = Read(dir);
  ASSERT_TRUE(renamed.Errors.empty()) << renamed.Errors[0];
  vtkDataArray* a = original.Image->GetPointData()->GetScalars();
  vtkDataArray* b = renamed.Image->GetPointData()->GetScalars();
  ASSERT_EQ(a->GetNumberOfTuples(), b->GetNumberOfTuples());
  for (vtkIdType v = 0; v < a->GetNumberOfTuples(); v += 997)
  {
    ASSERT_EQ(a->GetComponent(v, 0), b->GetComponent(v, 0)) << "voxel " << v;
  }
}

TEST(MedicalImageReader, PicksLargestSeriesAndSaysSo)
{
  const std::string dir = ratest::ScratchDir("dicom-two-series");
  const auto files = SeriesFiles();
  for (const auto& f : files)
  {
    fs::create_symlink(f, fs::path(dir) / f.filename());
  }
  // A second, 3-slice series: copies of three slices under another Series Instance UID.
  for (int i = 0; i < 3; ++i)
  {
    gdcm::Reader reader;
    reader.SetFileName(files[i].c_str());
    ASSERT_TRUE(reader.Read());
    gdcm::Attribute<0x0020, 0x000e> uid;
    uid.SetValue("1.2.826.0.1.3680043.2.1125.42");
    reader.GetFile().GetDataSet().Replace(uid.GetAsDataElement());
    // The anonymised slices carry no SOP Class; GDCM needs one to write a meta header.
    gdcm::Attribute<0x0008, 0x0016> sopClass;
    sopClass.SetValue("1.2.840.10008.5.1.4.1.1.2");
    reader.GetFile().GetDataSet().Replace(sopClass.GetAsDataElement());
    gdcm::Attribute<0x0008, 0x0018> sopInstance;
    sopInstance.SetValue("1.2.826.0.1.3680043.2.1125.42." + std::to_string(i + 1));
    reader.GetFile().GetDataSet().Replace(sopInstance.GetAsDataElement());
    gdcm::Writer writer;
    writer.SetFile(reader.GetFile());
    const std::string out = dir + "/second" + std::to_string(i);
    writer.SetFileName(out.c_str());
    ASSERT_TRUE(writer.Write());
  }
  const ReadResult largest = Read(dir);
  ASSERT_TRUE(largest.Errors.empty()) << largest.Errors[0];
  EXPECT_EQ(largest.Image->GetDimensions()[2], 20);
  ASSERT_EQ(largest.Warnings.size(), 1u);
  EXPECT_NE(largest.Warnings[0].find("2 series found"), std::string::npos) << largest.Warnings[0];

  const ReadResult chosen = Read(dir, "1.2.826.0.1.3680043.2.1125.42");
  ASSERT_TRUE(chosen.Errors.empty()) << chosen.Errors[0];
  EXPECT_EQ(chosen.Image->GetDimensions()[2], 3);

  const ReadResult unknown = Read(dir, "9.9.9");
  ASSERT_FALSE(unknown.Errors.empty());
  EXPECT_NE(unknown.Errors[0].find("no series with UID 9.9.9"), std::string::npos);
}

TEST(MedicalImageReader, NiftiKeepsGeometryAndTypes)
{
  const ReadResult ct = Read(ratest::Data("totalseg-abdomen-3mm/ct.nii.gz"));
  const ReadResult liver = Read(ratest::Data("totalseg-abdomen-3mm/liver.nii.gz"));
  ASSERT_TRUE(ct.Errors.empty() && liver.Errors.empty());
  int dims[3];
  ct.Image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 122);
  EXPECT_EQ(dims[1], 101);
  EXPECT_EQ(dims[2], 112);
  EXPECT_EQ(ct.Image->GetScalarType(), VTK_INT);
  EXPECT_EQ(liver.Image->GetScalarType(), VTK_UNSIGNED_CHAR);
  for (int a = 0; a < 3; ++a)
  {
    EXPECT_DOUBLE_EQ(ct.Image->GetSpacing()[a], 3.0);
    EXPECT_DOUBLE_EQ(ct.Image->GetOrigin()[a], liver.Image->GetOrigin()[a]);
  }
  // The RAS affine becomes an LPS direction: x and y flip.
  vtkMatrix3x3* d = ct.Image->GetDirectionMatrix();
  EXPECT_NEAR(d->GetElement(0, 0), -1.0, 1e-6);
  EXPECT_NEAR(d->GetElement(1, 1), -1.0, 1e-6);
  EXPECT_NEAR(d->GetElement(2, 2), 1.0, 1e-6);
  size_t count = 0;
  auto* s = liver.Image->GetPointData()->GetScalars();
  for (vtkIdType v = 0; v < s->GetNumberOfTuples(); ++v)
  {
    count += s->GetComponent(v, 0) == 1;
  }
  EXPECT_EQ(count, 41602u);
}

TEST(MedicalImageReader, LiverIsOnThePatientsRight)
{
  // A mirrored reader would put the liver on the left; LPS +x is the patient's left.
  const ReadResult ct = Read(ratest::Data("totalseg-abdomen-3mm/ct.nii.gz"));
  const ReadResult liver = Read(ratest::Data("totalseg-abdomen-3mm/liver.nii.gz"));
  ASSERT_TRUE(ct.Errors.empty() && liver.Errors.empty());
  double liverSum[3] = { 0, 0, 0 }, bodySum[3] = { 0, 0, 0 }, hu = 0;
  size_t liverCount = 0, bodyCount = 0;
  int dims[3];
  ct.Image->GetDimensions(dims);
  auto* c = ct.Image->GetPointData()->GetScalars();
  auto* l = liver.Image->GetPointData()->GetScalars();
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
      {
        const vtkIdType v = (static_cast<vtkIdType>(k) * dims[1] + j) * dims[0] + i;
        double p[3];
        ct.Image->TransformIndexToPhysicalPoint(i, j, k, p);
        if (c->GetComponent(v, 0) > -300)
        {
          for (int a = 0; a < 3; ++a)
            bodySum[a] += p[a];
          ++bodyCount;
        }
        if (l->GetComponent(v, 0) == 1)
        {
          for (int a = 0; a < 3; ++a)
            liverSum[a] += p[a];
          hu += c->GetComponent(v, 0);
          ++liverCount;
        }
      }
  ASSERT_GT(liverCount, 0u);
  EXPECT_LT(liverSum[0] / liverCount, bodySum[0] / bodyCount - 30.0);
  // Soft tissue, not air or bone: the mask and the CT are registered by the reader.
  EXPECT_GT(hu / liverCount, 20.0);
  EXPECT_LT(hu / liverCount, 200.0);
}

TEST(MedicalImageReader, FrogMetaImage)
{
  const ReadResult frog = Read(ratest::Data("frog-tissue/frogtissue.mhd"));
  ASSERT_TRUE(frog.Errors.empty());
  int dims[3];
  frog.Image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 500);
  EXPECT_EQ(dims[1], 470);
  EXPECT_EQ(dims[2], 136);
  EXPECT_DOUBLE_EQ(frog.Image->GetSpacing()[2], 1.5);
  double range[2];
  frog.Image->GetPointData()->GetScalars()->GetRange(range);
  EXPECT_GE(range[1], 15);
}

TEST(MedicalImageReader, BadInputs)
{
  const std::string dir = ratest::ScratchDir("bad-images");
  ExpectError(dir + "/missing.nii.gz", "no such file");
  ExpectError(dir, "no DICOM");

  std::ofstream(dir + "/text.nii.gz") << "this is not an image\n";
  ExpectError(dir + "/text.nii.gz", "not a readable image");

  {
    std::ifstream in(ratest::Data("totalseg-abdomen-3mm/ct.nii.gz"), std::ios::binary);
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), {});
    std::ofstream(dir + "/truncated.nii.gz", std::ios::binary)
      .write(bytes.data(), bytes.size() / 3);
  }
  ExpectError(dir + "/truncated.nii.gz", "truncated");

  const std::string one = dir + "/one-slice";
  fs::create_directories(one);
  fs::create_symlink(SeriesFiles()[0], fs::path(one) / "slice");
  ExpectError(one, "only one slice");

  // MetaImage headers with zero and negative spacing over a valid raw file.
  std::ofstream(dir + "/voxels.raw", std::ios::binary)
    .write(std::string(8 * 8 * 4, '\0').data(), 256);
  for (const char* spacing : { "1 1 0", "1 -2 1" })
  {
    const std::string header =
      dir + "/spacing" + std::to_string(spacing[2] == '1' ? 0 : 1) + ".mhd";
    std::ofstream(header) << "ObjectType = Image\nNDims = 3\nDimSize = 8 8 4\nElementSpacing = "
                          << spacing << "\nElementType = MET_UCHAR\nElementDataFile = voxels.raw\n";
    ExpectError(header, "not positive");
  }
}
