/**
 * \class vtkRAShadowMapBakerPass
 * \brief VTK's shadow-map baking (vtkShadowMapBakerPass) made to agree with the lookup: light
 * views rendered square, depths that textures leave alone (paper §6.2).
 *
 * VTK 9.1's baker renders each light's view with the projection of the renderer's own aspect
 * ratio, but vtkShadowMapPass looks the map up through the light camera's projection at aspect
 * 1 (the map is square). In any window that is not square the two disagree: away from the
 * light's axis a fragment reads the depth of another point or the map's unwritten texels, and
 * lit surfaces turn dark in bands with straight edges (in a 4:3 window, 48% of the phantom
 * liver's lit pixels stayed lit).
 * This baker gives the renderer a square viewport while it bakes, so the light views are
 * rendered at aspect 1. The baker writes the depth where the lighting goes, so a texture, applied
 * after the lighting, multiplied it by the texture's colour: textured organs came out all in
 * shadow. The depth is written again at the end of the shader. vtkRAShadowMapPass uses it; it
 * serves VTK's vtkShadowMapPass the same way (SetShadowMapBakerPass).
 */
#ifndef vtkRAShadowMapBakerPass_h
#define vtkRAShadowMapBakerPass_h

#include "RapidAnatomyRenderingRealisticModule.h"
#include "vtkShadowMapBakerPass.h"

#include <string> // for PostReplaceShaderValues

class RAPIDANATOMYRENDERINGREALISTIC_EXPORT vtkRAShadowMapBakerPass : public vtkShadowMapBakerPass
{
public:
  static vtkRAShadowMapBakerPass* New();
  vtkTypeMacro(vtkRAShadowMapBakerPass, vtkShadowMapBakerPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Bakes the maps as vtkShadowMapBakerPass does, with the renderer's viewport made square.
  void Render(const vtkRenderState* s) override;

  /// Writes the depth again at the end of the fragment shader, after the mapper's own code.
  bool PostReplaceShaderValues(std::string& vertexShader,
    std::string& geometryShader,
    std::string& fragmentShader,
    vtkAbstractMapper* mapper,
    vtkProp* prop) override;

protected:
  vtkRAShadowMapBakerPass();
  ~vtkRAShadowMapBakerPass() override = default;

private:
  vtkRAShadowMapBakerPass(const vtkRAShadowMapBakerPass&) = delete;
  void operator=(const vtkRAShadowMapBakerPass&) = delete;
};

#endif
