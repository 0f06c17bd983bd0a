/**
 * \class vtkRAOrganTextureSource
 * \brief Procedural, seeded organ textures for texture mapping and bump shading (paper §6.1.3,
 * §6.3): output 0 a colour texture (RGB), output 1 its normal map (tangent-space RGB).
 *
 * Both come from lattice-periodic noise, so the textures tile without seams: a mottle of smooth
 * value noise (Perlin's fractal sum) and the lobules of parenchyma, the cells of a Worley
 * pattern with grooves between them. The colour varies around the organ's base colour with the
 * mottle and darkens in the grooves; the normal map is the gradient of their blend, scaled by
 * BumpDepth and the look's normal strength. Each kind of
 * tissue has a look of its own in the table Resources/organ-looks.json, compiled in (liver,
 * gallbladder, kidney, spleen, pancreas, stomach, bowel, bladder, adrenal, arteries red, veins
 * blue, bone, muscle, lung, heart, fat); anything else gets a neutral pink tissue. The same Seed
 * gives the same texture on every machine.
 */
#ifndef vtkRAOrganTextureSource_h
#define vtkRAOrganTextureSource_h

#include "RapidAnatomyRenderingRealisticModule.h"
#include "vtkImageAlgorithm.h"

#include <string>

class RAPIDANATOMYRENDERINGREALISTIC_EXPORT vtkRAOrganTextureSource : public vtkImageAlgorithm
{
public:
  static vtkRAOrganTextureSource* New();
  vtkTypeMacro(vtkRAOrganTextureSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The organ whose look is made (any name; see GetLookName). Default "generic".
  vtkSetStdStringFromCharMacro(Organ);
  vtkGetCharFromStdStringMacro(Organ);
  ///@}

  ///@{
  /// Texture size in pixels (square, a power of two keeps mipmaps exact). Default 512.
  vtkSetClampMacro(Size, int, 8, 8192);
  vtkGetMacro(Size, int);
  ///@}

  ///@{
  /// Noise seed. Default 1.
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);
  ///@}

  ///@{
  /// Relief of the normal map, times the look's own normal strength (0: flat). Default 1.
  vtkSetClampMacro(BumpDepth, double, 0.0, 20.0);
  vtkGetMacro(BumpDepth, double);
  ///@}

  /// The look a name asks for, from the table in Resources/organ-looks.json: the first look
  /// whose match words the name contains (case-insensitive, so file names, label names and ROI
  /// names work: "kidney_left" -> "kidney", "Hepatic vein" -> "vein"), else "generic".
  static const char* GetLookName(const char* name);

  /// The organ's glTF roughness (wet, glossy tissue low).
  static double GetOrganRoughness(const char* organ);

  /// The organ's highlight strength (the wet film over tissue; also the glTF clear coat).
  static double GetOrganSpecular(const char* organ);

  /// The organ's opacity (1 opaque; a thin-walled, fluid-filled organ is translucent).
  static double GetOrganOpacity(const char* organ);

  /// The organ's base colour (sRGB in [0, 1]), also used without a texture.
  static void GetOrganColor(const char* organ, double rgb[3]);

  vtkImageData* GetColorOutput();
  vtkImageData* GetNormalOutput();

protected:
  vtkRAOrganTextureSource();
  ~vtkRAOrganTextureSource() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string Organ = "generic";
  int Size = 512;
  unsigned int Seed = 1;
  double BumpDepth = 1.0;

private:
  vtkRAOrganTextureSource(const vtkRAOrganTextureSource&) = delete;
  void operator=(const vtkRAOrganTextureSource&) = delete;
};

#endif
