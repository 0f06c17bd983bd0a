/**
 * \class vtkRAMedicalImageWriter
 * \brief Writes a scalar vtkImageData (a CT volume or a label map) as NIfTI (.nii, .nii.gz), NRRD
 * (.nrrd) or MetaImage (.mha), keeping spacing, origin and direction (patient LPS; ITK writes the
 * NIfTI qform/sform in RAS as the format requires).
 *
 * The file appears atomically: it is written under a temporary name in the same folder and renamed
 * only when complete (vtkRAAtomicFile). Detached-header formats (.mhd/.raw, .nhdr) are refused
 * because a rename cannot move their pair of files as one.
 */
#ifndef vtkRAMedicalImageWriter_h
#define vtkRAMedicalImageWriter_h

#include "RapidAnatomyFiltersIOModule.h"
#include "vtkWriter.h"

#include <string>

class vtkImageData;

class RAPIDANATOMYFILTERSIO_EXPORT vtkRAMedicalImageWriter : public vtkWriter
{
public:
  static vtkRAMedicalImageWriter* New();
  vtkTypeMacro(vtkRAMedicalImageWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Output path; its extension picks the format.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /// Compress the voxel data (NIfTI needs a .gz name for it). Default on.
  vtkSetMacro(UseCompression, bool);
  vtkGetMacro(UseCompression, bool);
  vtkBooleanMacro(UseCompression, bool);
  ///@}

protected:
  vtkRAMedicalImageWriter();
  ~vtkRAMedicalImageWriter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  std::string FileName;
  bool UseCompression = true;

private:
  vtkRAMedicalImageWriter(const vtkRAMedicalImageWriter&) = delete;
  void operator=(const vtkRAMedicalImageWriter&) = delete;
};

#endif
