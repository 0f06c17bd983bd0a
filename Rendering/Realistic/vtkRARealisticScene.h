/**
 * \class vtkRARealisticScene
 * \brief Organs in one renderer with the paper's shading modes (§6.1): OpenGL-default Gouraud,
 * per-pixel Phong and bump shading, optional texture mapping (§6.3), and a movable light.
 *
 * Each organ gets texture coordinates and tangents (vtkRASurfaceTexturing), its procedural
 * colour texture and normal map (vtkRAOrganTextureSource), and its look's colour, highlight
 * (strength, and sharpness from its roughness: wet, glossy tissue has a small bright highlight)
 * and opacity (a translucent gallbladder shows what lies behind it). Shading modes:
 *  - Gouraud: lighting evaluated at the vertices (diffuse + Blinn-Phong specular, on the CPU into
 *    vertex colours, re-evaluated whenever the camera or the light moves) and interpolated across
 *    triangles — what fixed-function OpenGL did (it replaces VTK's per-pixel result in the
 *    fragment shader, which keeps the positions and normals the shadow lookup needs);
 *  - Phong: VTK's per-fragment lighting with interpolated normals;
 *  - Bump: Phong with the organ's normal map in tangent space.
 * The light is a positional scene light aimed at the organs, a spot whose cone just covers them
 * (what the shadow map needs); MoveLight() turns it around the scene's centre and toward or away
 * from it. Shadows (§6.2) come from vtkRAShadowMapPass: hard, box-filtered or jittered PCF.
 */
#ifndef vtkRARealisticScene_h
#define vtkRARealisticScene_h

#include "RapidAnatomyRenderingRealisticModule.h"
#include "vtkObject.h"

#include <memory>

class vtkLight;
class vtkPolyData;
class vtkRenderer;
class vtkRAShadowMapPass;

class RAPIDANATOMYRENDERINGREALISTIC_EXPORT vtkRARealisticScene : public vtkObject
{
public:
  static vtkRARealisticScene* New();
  vtkTypeMacro(vtkRARealisticScene, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Shading
  {
    Gouraud = 0,
    Phong = 1,
    Bump = 2
  };

  /// Adds an organ; \a organ (any name or file name: "liver", "kidney_left", "ts-liver/model.vtp")
  /// picks its look from Resources/organ-looks.json, else a neutral tissue.
  void AddOrgan(vtkPolyData* mesh, const char* organ);

  ///@{
  /// The shading mode (Gouraud, Phong, Bump). Default Phong.
  void SetShading(int shading);
  int GetShading() const;
  ///@}

  ///@{
  /// Texture mapping on or off. Default on.
  void SetTexturing(bool on);
  bool GetTexturing() const;
  ///@}

  ///@{
  /// How organs added from now on get texture coordinates: vtkRASurfaceTexturing::CHARTS
  /// (default) or ::ORTHOGRAPHIC (the paper's single projection).
  void SetTextureMapping(int mapping);
  int GetTextureMapping() const;
  ///@}

  enum ShadowFilter
  {
    NoShadows = -1,
    HardShadows = 0,
    BoxShadows = 1,
    JitteredShadows = 2
  };

  ///@{
  /// Shadows (vtkRAShadowMapPass filters; NoShadows: none). Default NoShadows. Shadows darken
  /// the direct light per pixel in every mode: in Gouraud, the interpolated vertex lighting's
  /// direct share (Diffuse / (Ambient + Diffuse) of it; the vertex colours do not keep the
  /// ambient apart).
  void SetShadows(int filter);
  int GetShadows() const;
  ///@}

  ///@{
  /// Anisotropic filtering of the textures (1: trilinear mipmaps only). Default 1: VTK's 4 costs
  /// a software renderer twice the frame time for little gain on organ-sized textures; raise it
  /// on a GPU.
  void SetTextureAnisotropy(double anisotropy);
  double GetTextureAnisotropy() const;
  ///@}

  /// The shadow pass, for its map size, radius and bias.
  vtkRAShadowMapPass* GetShadowPass() const;

  ///@{
  /// Light intensity and colour.
  void SetLightIntensity(double intensity);
  void SetLightColor(double r, double g, double b);
  ///@}

  /// Puts the light at \a x, \a y, \a z (patient mm), aimed at the organs.
  void SetLightPosition(double x, double y, double z);

  /// Turns the light by \a azimuth and \a elevation degrees around the scene's centre and scales
  /// its distance by \a distanceFactor (< 1: toward the organs).
  void MoveLight(double azimuth, double elevation, double distanceFactor = 1.0);

  vtkRenderer* GetRenderer() const;
  vtkLight* GetLight() const;

  /// Places the camera and the light for the organs added (front view, light above the camera).
  void ResetView();

protected:
  vtkRARealisticScene();
  ~vtkRARealisticScene() override;

private:
  vtkRARealisticScene(const vtkRARealisticScene&) = delete;
  void operator=(const vtkRARealisticScene&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
