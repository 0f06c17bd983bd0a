/**
 * \class vtkRAShadowMapPass
 * \brief Shadow mapping with percentage-closer filtering (paper §6.2): hard, uniform box and
 * jittered (rotated Poisson disk) soft shadows, as a VTK render pass.
 *
 * VTK 9.1's vtkShadowMapPass shades with an exponential shadow map; the paper filters depth
 * comparisons instead. This pass keeps VTK's shadow-map baking (one depth map per
 * shadow-casting light, self-shadowing and shadows between organs included), through
 * vtkRAShadowMapBakerPass, which bakes at the aspect ratio the lookup assumes, and
 * replaces the lookup in the fragment shader: every tap compares the fragment's depth in the
 * light's view, looked up from a point moved off the surface along its normal by about the
 * filter's footprint (normal-offset shadow mapping: no acne on curved organs without a bias
 * large enough to detach the shadows) and less a small DepthBias, with the map's; the results
 * are averaged
 *  - Hard: one tap;
 *  - Box: a BoxSize × BoxSize grid of taps spanning FilterRadius texels;
 *  - Jittered: JitteredTaps taps of a Poisson disk of radius FilterRadius texels, rotated per
 *    pixel by a hash of its position, so banding turns into fine noise.
 * Use it as vtkShadowMapPass is used: a vtkSequencePass of GetShadowMapBakerPass() and this
 * pass, under a vtkCameraPass. Lights must be spot lights or directional (the baker's rule).
 */
#ifndef vtkRAShadowMapPass_h
#define vtkRAShadowMapPass_h

#include "RapidAnatomyRenderingRealisticModule.h"
#include "vtkShadowMapPass.h"

class RAPIDANATOMYRENDERINGREALISTIC_EXPORT vtkRAShadowMapPass : public vtkShadowMapPass
{
public:
  static vtkRAShadowMapPass* New();
  vtkTypeMacro(vtkRAShadowMapPass, vtkShadowMapPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Filters
  {
    Hard = 0,
    Box = 1,
    Jittered = 2
  };

  ///@{
  /// The filter (Hard, Box, Jittered). Default Jittered.
  vtkSetClampMacro(Filter, int, Hard, Jittered);
  vtkGetMacro(Filter, int);
  ///@}

  ///@{
  /// Penumbra radius in shadow-map texels (Box and Jittered). Default 6.
  vtkSetClampMacro(FilterRadius, double, 0.0, 64.0);
  vtkGetMacro(FilterRadius, double);
  ///@}

  ///@{
  /// Taps per side of the box filter. Default 4 (16 taps).
  vtkSetClampMacro(BoxSize, int, 1, 16);
  vtkGetMacro(BoxSize, int);
  ///@}

  ///@{
  /// Taps of the jittered filter (at most 32). Default 8: with the per-pixel rotation, the noise
  /// of 8 taps reads as a soft edge, at half the cost of 16.
  vtkSetClampMacro(JitteredTaps, int, 1, 32);
  vtkGetMacro(JitteredTaps, int);
  ///@}

  ///@{
  /// Depth bias, a fraction of the light's depth range, on top of the normal offset. Default
  /// 0.002.
  vtkSetClampMacro(DepthBias, double, 0.0, 0.1);
  vtkGetMacro(DepthBias, double);
  ///@}

  ///@{
  /// Shadow map size in texels (forwarded to the baker). Default 2048.
  void SetMapSize(unsigned int size);
  unsigned int GetMapSize();
  ///@}

  bool PreReplaceShaderValues(std::string& vertexShader,
    std::string& geometryShader,
    std::string& fragmentShader,
    vtkAbstractMapper* mapper,
    vtkProp* prop) override;
  bool SetShaderParameters(vtkShaderProgram* program,
    vtkAbstractMapper* mapper,
    vtkProp* prop,
    vtkOpenGLVertexArrayObject* VAO = nullptr) override;

protected:
  vtkRAShadowMapPass();
  ~vtkRAShadowMapPass() override = default;

  int Filter = Jittered;
  double FilterRadius = 6.0;
  int BoxSize = 4;
  int JitteredTaps = 8;
  double DepthBias = 0.002;

private:
  vtkRAShadowMapPass(const vtkRAShadowMapPass&) = delete;
  void operator=(const vtkRAShadowMapPass&) = delete;
};

#endif
