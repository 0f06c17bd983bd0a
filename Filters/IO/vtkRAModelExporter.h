/**
 * \class vtkRAModelExporter
 * \brief Writes organ models for engines and viewers (paper §6):
 * glTF 2.0 binary (.glb) and Wavefront OBJ with its .mtl and textures.
 *
 * Each organ added becomes one glTF node and mesh (positions, normals, texture coordinates,
 * tangents, a metallic-roughness material with base-colour and normal textures, or a base
 * colour alone) and one OBJ object with its material. The .glb keeps its textures as PNG
 * bytes in buffer views of its binary chunk. Meshes need triangles, point normals,
 * texture coordinates and tangents (vtkRASurfaceTexturing makes them).
 *
 * glTF is metres and +Y up: the exporter maps patient LPS millimetres to glTF as
 * X = left, Y = superior, Z = anterior, scaled by 0.001 (a rotation, so winding and handedness
 * are kept), so the model stands upright facing the viewer in any engine. OBJ keeps LPS mm, like
 * the project's other mesh files. Files are written under a temporary name and renamed when
 * complete; errors name the file.
 */
#ifndef vtkRAModelExporter_h
#define vtkRAModelExporter_h

#include "RapidAnatomyFiltersIOModule.h"
#include "vtkObject.h"
#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkImageData;
class vtkPolyData;

class RAPIDANATOMYFILTERSIO_EXPORT vtkRAModelExporter : public vtkObject
{
public:
  static vtkRAModelExporter* New();
  vtkTypeMacro(vtkRAModelExporter, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Adds an organ. \a name is written as given in the glTF node's extras ({"name": ...}, any
  /// UTF-8) and, with every character other than a letter or digit made an underscore, as the
  /// node, material and OBJ object name. \a color: base colour (linear RGB, 0-1), also in the
  /// extras ({"color": [r, g, b]}); the textures may be null. A \a labelValue of 0 or more is
  /// written in the extras too ({"label": value}).
  void AddOrgan(const char* name,
    vtkPolyData* mesh,
    const double color[3],
    vtkImageData* colorTexture = nullptr,
    vtkImageData* normalTexture = nullptr,
    double roughness = 0.6,
    int labelValue = -1);

  /// The surface of organ \a index (0-based, in the order added). \a clearcoat in [0, 1], the wet
  /// film over tissue, is written as the glTF KHR_materials_clearcoat factor (a smooth coat,
  /// roughness ClearcoatRoughness) and, with the base layer's roughness, as the OBJ's specular
  /// (Ks, Ns); 0 (the default) writes no coat. An \a opacity below 1 (default 1) makes the glTF
  /// material blend (alphaMode BLEND, alpha = opacity) and is the OBJ's dissolve (d).
  void SetOrganSurface(int index, double clearcoat, double opacity);

  /// Roughness of the clear coat (glTF clearcoatRoughnessFactor): a wet film is glossy.
  static constexpr double ClearcoatRoughness = 0.15;

  void RemoveAllOrgans();
  int GetNumberOfOrgans() const { return static_cast<int>(this->Organs.size()); }

  /// Writes a .glb file (textures embedded). Returns false, with an error, on failure.
  bool WriteGLB(const char* path);

  /// Writes an .obj file, the .mtl beside it and one PNG per texture (NAME_color.png,
  /// NAME_normal.png). Returns false, with an error, on failure.
  bool WriteOBJ(const char* path);

protected:
  vtkRAModelExporter() = default;
  ~vtkRAModelExporter() override = default;

private:
  vtkRAModelExporter(const vtkRAModelExporter&) = delete;
  void operator=(const vtkRAModelExporter&) = delete;

  struct Organ
  {
    std::string Name, DisplayName;
    vtkSmartPointer<vtkPolyData> Mesh;
    double Color[3];
    vtkSmartPointer<vtkImageData> ColorTexture, NormalTexture;
    double Roughness;
    int LabelValue;
    double Clearcoat = 0, Opacity = 1;
  };
  std::vector<Organ> Organs;
  /// Empty when every organ can be written, else what is missing.
  std::string Check() const;
};

#endif
