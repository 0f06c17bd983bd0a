#include "vtkRAMeshWriter.h"

#include "vtkRAAtomicFile.h"

#include "vtkErrorCode.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkOBJWriter.h"
#include "vtkObjectFactory.h"
#include "vtkPLYWriter.h"
#include "vtkPolyData.h"
#include "vtkSTLWriter.h"
#include "vtkXMLPolyDataWriter.h"

#include <mutex>

vtkStandardNewMacro(vtkRAMeshWriter);

bool vtkRAMeshWriter::IsSupportedExtension(const char* path)
{
  const std::string ext = vtkRAAtomicFile::GetExtension(path ? path : "");
  return ext == ".vtp" || ext == ".stl" || ext == ".ply" || ext == ".obj";
}

int vtkRAMeshWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

void vtkRAMeshWriter::WriteData()
{
  vtkPolyData* mesh = vtkPolyData::SafeDownCast(this->GetInput());
  if (!mesh)
  {
    vtkErrorMacro(<< this->FileName << ": no mesh to write.");
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return;
  }
  const std::string ext = vtkRAAtomicFile::GetExtension(this->FileName);
  vtkRAAtomicFile file(this->FileName);
  const std::string problem = file.CheckWritable();
  if (!problem.empty())
  {
    vtkErrorMacro(<< this->FileName << ": " << problem << ".");
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return;
  }

  // vtkXMLWriter is not a vtkWriter, so each format writes through its own call.
  const char* tmp = file.GetTemporaryPath().c_str();
  bool written = false;
  unsigned long code = vtkErrorCode::NoError;
  auto run = [&](auto* w)
  {
    w->SetInputData(mesh);
    w->SetFileName(tmp);
    written = w->Write() == 1 && w->GetErrorCode() == vtkErrorCode::NoError;
    code = w->GetErrorCode();
  };
  if (ext == ".vtp")
  {
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetDataModeToAppended();
    w->SetCompressorTypeToZLib();
    run(w.Get());
  }
  else if (ext == ".stl")
  {
    vtkNew<vtkSTLWriter> w;
    w->SetFileTypeToBinary();
    run(w.Get());
  }
  else if (ext == ".ply")
  {
    // VTK 9.1's PLY code keeps one process-wide heap, which ply_close frees: two PLY files
    // written at once (a scene's organs, side by side) free it twice. One at a time.
    static std::mutex plyLock;
    const std::lock_guard<std::mutex> lock(plyLock);
    vtkNew<vtkPLYWriter> w;
    w->SetFileTypeToBinary();
    run(w.Get());
  }
  else if (ext == ".obj")
  {
    vtkNew<vtkOBJWriter> w;
    run(w.Get());
  }
  else
  {
    vtkErrorMacro(<< this->FileName << ": unsupported mesh extension '" << ext
                  << "' (use .vtp, .stl, .ply or .obj).");
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return;
  }
  if (!written)
  {
    vtkErrorMacro(<< this->FileName << ": write failed ("
                  << vtkErrorCode::GetStringFromErrorCode(code) << ").");
    this->SetErrorCode(code ? code : vtkErrorCode::UnknownError);
    return;
  }
  std::string error;
  if (!file.Commit(error))
  {
    vtkErrorMacro(<< this->FileName << ": " << error << ".");
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
  }
}

void vtkRAMeshWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
