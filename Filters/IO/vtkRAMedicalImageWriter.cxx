#include "vtkRAMedicalImageWriter.h"

#include "vtkRAAtomicFile.h"

#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMatrix3x3.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

#include <itkMetaImageIO.h>
#include <itkNiftiImageIO.h>
#include <itkNrrdImageIO.h>

namespace
{
bool ToITKType(int vtkType, itk::IOComponentEnum& out)
{
  using C = itk::IOComponentEnum;
  switch (vtkType)
  {
    case VTK_UNSIGNED_CHAR:
      out = C::UCHAR;
      return true;
    case VTK_SIGNED_CHAR:
    case VTK_CHAR:
      out = C::CHAR;
      return true;
    case VTK_UNSIGNED_SHORT:
      out = C::USHORT;
      return true;
    case VTK_SHORT:
      out = C::SHORT;
      return true;
    case VTK_UNSIGNED_INT:
      out = C::UINT;
      return true;
    case VTK_INT:
      out = C::INT;
      return true;
    case VTK_FLOAT:
      out = C::FLOAT;
      return true;
    case VTK_DOUBLE:
      out = C::DOUBLE;
      return true;
    default:
      return false;
  }
}
} // namespace

vtkStandardNewMacro(vtkRAMedicalImageWriter);

vtkRAMedicalImageWriter::vtkRAMedicalImageWriter() = default;

int vtkRAMedicalImageWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

void vtkRAMedicalImageWriter::WriteData()
{
  vtkImageData* image = vtkImageData::SafeDownCast(this->GetInput());
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  if (!scalars || scalars->GetNumberOfTuples() == 0)
  {
    vtkErrorMacro(<< this->FileName << ": nothing to write (the input image has no voxels).");
    this->SetErrorCode(vtkErrorCode::UserError);
    return;
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro(<< this->FileName << ": the input has " << scalars->GetNumberOfComponents()
                  << " components per voxel; only scalar images are written.");
    this->SetErrorCode(vtkErrorCode::UserError);
    return;
  }
  itk::IOComponentEnum componentType;
  if (!ToITKType(scalars->GetDataType(), componentType))
  {
    vtkErrorMacro(<< this->FileName << ": voxel type " << scalars->GetDataTypeAsString()
                  << " cannot be stored in a medical image file.");
    this->SetErrorCode(vtkErrorCode::UserError);
    return;
  }

  vtkRAAtomicFile file(this->FileName);
  const std::string problem = file.CheckWritable();
  if (!problem.empty())
  {
    vtkErrorMacro(<< this->FileName << ": " << problem << ".");
    this->SetErrorCode(vtkErrorCode::UserError);
    return;
  }
  const std::string ext = vtkRAAtomicFile::GetExtension(this->FileName);
  itk::ImageIOBase::Pointer io;
  if (ext == ".nii" || ext == ".nii.gz")
  {
    io = itk::NiftiImageIO::New();
  }
  else if (ext == ".nrrd")
  {
    io = itk::NrrdImageIO::New();
  }
  else if (ext == ".mha")
  {
    io = itk::MetaImageIO::New();
  }
  else
  {
    vtkErrorMacro(<< this->FileName << ": unsupported image extension '" << ext
                  << "' (use .nii.gz, .nii, .nrrd or .mha).");
    this->SetErrorCode(vtkErrorCode::UserError);
    return;
  }

  int dims[3];
  image->GetDimensions(dims);
  io->SetNumberOfDimensions(3);
  vtkMatrix3x3* direction = image->GetDirectionMatrix();
  for (unsigned a = 0; a < 3; ++a)
  {
    io->SetDimensions(a, dims[a]);
    io->SetSpacing(a, image->GetSpacing()[a]);
    // ITK's origin is the physical position of voxel (0,0,0) of the stored extent.
    double ijk[3] = { static_cast<double>(image->GetExtent()[0]),
      static_cast<double>(image->GetExtent()[2]),
      static_cast<double>(image->GetExtent()[4]) };
    double xyz[3];
    image->TransformContinuousIndexToPhysicalPoint(ijk, xyz);
    io->SetOrigin(a, xyz[a]);
    std::vector<double> axis(3);
    for (int r = 0; r < 3; ++r)
    {
      axis[r] = direction->GetElement(r, a);
    }
    io->SetDirection(a, axis);
  }
  io->SetPixelType(itk::IOPixelEnum::SCALAR);
  io->SetNumberOfComponents(1);
  io->SetComponentType(componentType);
  io->SetUseCompression(this->UseCompression);
  io->SetFileName(file.GetTemporaryPath());
  itk::ImageIORegion region(3);
  for (unsigned a = 0; a < 3; ++a)
  {
    region.SetIndex(a, 0);
    region.SetSize(a, dims[a]);
  }
  io->SetIORegion(region);
  try
  {
    io->WriteImageInformation();
    io->Write(scalars->GetVoidPointer(0));
  }
  catch (const itk::ExceptionObject& e)
  {
    vtkErrorMacro(<< this->FileName << ": write failed (" << e.GetDescription() << ").");
    this->SetErrorCode(vtkErrorCode::UserError);
    return;
  }
  std::string error;
  if (!file.Commit(error))
  {
    vtkErrorMacro(<< this->FileName << ": " << error << ".");
    this->SetErrorCode(vtkErrorCode::UserError);
  }
}

void vtkRAMedicalImageWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "UseCompression: " << this->UseCompression << "\n";
}
