/**
 * \class vtkRAMeshWriter
 * \brief Writes a surface mesh as VTP, binary STL, binary PLY or OBJ, chosen by the file
 * extension, atomically (temporary name, then rename).
 *
 * The output stage of the paper's pipeline (Fig. 1): the meshes go to VTK viewers (.vtp keeps
 * every point and cell array), to 3D printers and CAD (.stl), and to game engines and physics
 * solvers (.ply, .obj). A failed write leaves no file behind.
 */
#ifndef vtkRAMeshWriter_h
#define vtkRAMeshWriter_h

#include "RapidAnatomyFiltersIOModule.h"
#include "vtkWriter.h"

#include <string>

class RAPIDANATOMYFILTERSIO_EXPORT vtkRAMeshWriter : public vtkWriter
{
public:
  static vtkRAMeshWriter* New();
  vtkTypeMacro(vtkRAMeshWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Output path: .vtp, .stl, .ply or .obj.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  /// True when the extension of \a path is one this writer handles.
  static bool IsSupportedExtension(const char* path);

protected:
  vtkRAMeshWriter() = default;
  ~vtkRAMeshWriter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  std::string FileName;

private:
  vtkRAMeshWriter(const vtkRAMeshWriter&) = delete;
  void operator=(const vtkRAMeshWriter&) = delete;
};

#endif
