#include "vtkRAShadowMapBakerPass.h"

#include "vtkObjectFactory.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"

vtkStandardNewMacro(vtkRAShadowMapBakerPass);

vtkRAShadowMapBakerPass::vtkRAShadowMapBakerPass() = default;

void vtkRAShadowMapBakerPass::Render(const vtkRenderState* s)
{
  vtkRenderer* renderer = s->GetRenderer();
  int width = 0, height = 0, x = 0, y = 0;
  renderer->GetTiledSizeAndOrigin(&width, &height, &x, &y);
  if (width <= 0 || height <= 0 || width == height)
  {
    this->Superclass::Render(s);
    return;
  }
  // The light cameras take their aspect from the renderer's tiled viewport (vtkOpenGLCamera::
  // GetKeyMatrices): a square one, only while baking. The map's own viewport is set by the
  // baker's framebuffer, so the window's drawing is not affected.
  double viewport[4];
  renderer->GetViewport(viewport);
  double square[4] = { viewport[0], viewport[1], viewport[2], viewport[3] };
  if (width > height)
  {
    square[2] = viewport[0] + (viewport[2] - viewport[0]) * height / width;
  }
  else
  {
    square[3] = viewport[1] + (viewport[3] - viewport[1]) * width / height;
  }
  renderer->SetViewport(square);
  this->Superclass::Render(s);
  renderer->SetViewport(viewport);
}

bool vtkRAShadowMapBakerPass::PostReplaceShaderValues(std::string& vertexShader,
  std::string& geometryShader,
  std::string& fragmentShader,
  vtkAbstractMapper* mapper,
  vtkProp* prop)
{
  if (!this->Superclass::PostReplaceShaderValues(
        vertexShader, geometryShader, fragmentShader, mapper, prop))
  {
    return false;
  }
  // The baker's ldepth is declared in main()'s outer scope, where the lighting goes; the last
  // brace closes main().
  const std::size_t end = fragmentShader.rfind('}');
  if (fragmentShader.find("float ldepth") == std::string::npos || end == std::string::npos)
  {
    vtkErrorMacro("VTK's shadow-map baking shader has changed: no depth to write.");
    return false;
  }
  fragmentShader.insert(end, "  gl_FragData[0].r = exp(depthC * ldepth);\n");
  return true;
}

void vtkRAShadowMapBakerPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
