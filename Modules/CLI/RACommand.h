// Shared plumbing of the rapid-anatomy subcommands: running VTK algorithms with a progress bar and
// their errors turned into one-line messages, and reading/writing through the IO module.
#ifndef RACommand_h
#define RACommand_h

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

class vtkAlgorithm;
class vtkImageData;
class vtkPolyData;
class vtkRAModelExporter;
namespace CLI
{
class App;
}

namespace ra
{
/// A failure the user can act on: printed as "rapid-anatomy: error: <what>", exit status 1.
class CommandError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// The command's work is written, but only in part (a scene with organs that failed): printed
/// as "rapid-anatomy: <what>", exit status ExitStatus.
class PartialResult : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
  static constexpr int ExitStatus = 3;
};

/// While alive, this thread's messages name \a organ and draw no progress bar (organs built side
/// by side would garble one another's).
class ScopedOrganContext
{
public:
  explicit ScopedOrganContext(const std::string& organ);
  ~ScopedOrganContext();
  ScopedOrganContext(const ScopedOrganContext&) = delete;
  ScopedOrganContext& operator=(const ScopedOrganContext&) = delete;
};

/// The message of a vtkErrorMacro text, without its file, line and object address.
std::string VtkErrorText(const char* text);

/// Updates \a algorithm; draws a progress bar on stderr (a terminal only) when it runs past a
/// second, prints its warnings, and throws CommandError with its first error message, prefixed
/// with "\a source: " when a source (the input file) is named.
void Execute(vtkAlgorithm* algorithm, const std::string& what, const std::string& source = "");

/// Where contours come from: a label of a label map, or an ROI of an RT Structure Set.
struct ContourSource
{
  std::string Labels;
  int Label = 1;
  std::string RTStruct, ROI;
};

/// Adds --labels, --label, --rtstruct, --roi to a subcommand.
void AddContourSourceOptions(CLI::App& cmd, ContourSource& source);

/// Throws unless exactly one source is given, with an ROI for an RT Structure Set.
void CheckContourSource(const ContourSource& source);

/// Reads an image (DICOM folder or file) with vtkRAMedicalImageReader.
vtkSmartPointer<vtkImageData> ReadImage(const std::string& path, const std::string& seriesUID = "");

/// vtkRALabelMapToContours' own default smoothing, so the CLI never restates it.
double DefaultContourSmoothing();

/// One label of a label map as planar contours (vtkRALabelMapToContours).
vtkSmartPointer<vtkPolyData> ContoursFromLabelMap(vtkImageData* labels,
  int label,
  double smoothingSigma,
  const std::string& source);

/// One ROI of an RT Structure Set as planar contours (vtkRARTStructReader).
vtkSmartPointer<vtkPolyData> ContoursFromRTStruct(const std::string& path, const std::string& roi);

/// Reads a mesh or contours: .vtp, .vtk, .stl, .ply, .obj.
vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& path);

/// Options of the reconstruction filter that the tool exposes.
struct ReconstructionOptions
{
  double PointSpacing = 0.0; ///< 0: automatic
  bool AdvancingRule = true;
  int MinimumVotes = 0;     ///< 0: the filter's default
  double MinimumScore = -1; ///< < 0: the filter's default
};

/// Adds --point-spacing, --no-advancing-rule, --min-votes, --min-score to a subcommand.
void AddReconstructionOptions(CLI::App& cmd, ReconstructionOptions& options);

/// Planar contours to a surface (vtkRAPlanarContoursToSurface).
vtkSmartPointer<vtkPolyData> ReconstructSurface(vtkPolyData* contours,
  const ReconstructionOptions& options,
  const std::string& source);

/// The report.json figures of a mesh stage (vtkRAMeshQuality): vertices, faces, angle range and
/// histogram, watertight, manifold, self-intersections, genus, volume; with a \a reference, the
/// mean and Hausdorff distance to it.
nlohmann::json DescribeMesh(vtkPolyData* mesh, vtkPolyData* reference = nullptr);

/// Options of the quadric simplification the tool exposes (0: not used).
struct SimplificationOptions
{
  vtkIdType TargetFaces = 0;
  double Ratio = 0;        ///< fraction of the faces to keep
  double MaximumError = 0; ///< mm
};

/// vtkRAQuadricSimplification.
vtkSmartPointer<vtkPolyData> SimplifyMesh(vtkPolyData* mesh,
  const SimplificationOptions& options,
  const std::string& source);

/// Options of the remeshing the tool exposes (0: automatic).
struct RemeshingOptions
{
  double EdgeLength = 0;
  vtkIdType TargetFaces = 0;
  bool GradeByCurvature = false;
};

/// vtkRAAdvancingFrontRemeshing.
vtkSmartPointer<vtkPolyData> RemeshSurface(vtkPolyData* mesh,
  const RemeshingOptions& options,
  const std::string& source);

void WriteMesh(vtkPolyData* mesh, const std::string& path);
void WriteImage(vtkImageData* image, const std::string& path);
void WriteJSON(const nlohmann::json& value, const std::string& path);

/// Fails early, before any work, when \a path cannot be written (folder missing, read-only).
void CheckOutputFile(const std::string& path);
/// Creates \a dir (and parents) if needed; throws when it cannot.
void MakeDirectory(const std::string& dir);

/// Geometry of an image as JSON: dimensions, spacing, origin, direction, value range.
nlohmann::json DescribeImage(vtkImageData* image);

/// Sampling of the synthetic phantom (vtkRAAbdominalPhantomSource).
struct PhantomOptions
{
  int Slices = 60;
  double SliceSpacing = 3.0;
  int Size = 256;
  double PixelSpacing = 1.5;
  unsigned int Seed = 1;
  double Noise = 12.0;
};

/// Generates the phantom and writes DIR/ct.nii.gz, DIR/labels.nii.gz and DIR/labels.json;
/// returns the CT and the label map.
std::pair<vtkSmartPointer<vtkImageData>, vtkSmartPointer<vtkImageData>> WritePhantom(
  const PhantomOptions& options,
  const std::string& dir);

/// What `build` (and the demo) model: a label of a label map, or an RTSTRUCT ROI.
struct BuildInput
{
  std::string Name;
  vtkSmartPointer<vtkImageData> LabelMap;
  int Label = 1;
  std::string LabelSource;
  std::string RTStruct, ROI;
  ReconstructionOptions Reconstruction;
  /// Size of the final model: faces to aim at (default: a real-time budget, never more than the
  /// reconstruction has), or an edge length (mm) that overrides it.
  vtkIdType TargetFaces = 30000;
  double EdgeLength = 0;
  bool GradeByCurvature = false;
  /// Fair the remeshed model within half the slice gap (vtkRASurfaceFairing): no terraces.
  bool Fairing = true;
  /// Fairing leaves the model as remeshed next to other organs' voxels (a scene's separation of
  /// touching organs starts from there); otherwise it only keeps out of those voxels.
  bool HoldContacts = false;
  /// Texture coordinates of the exports: vtkRASurfaceTexturing::CHARTS or ::ORTHOGRAPHIC.
  int TextureMapping = 0;
  /// When the label map came from segmentation: its stage, reported first.
  nlohmann::json Segmentation;
};

/// Where and how to segment an organ from a CT (the segment subcommand, build --ct).
struct SegmentationOptions
{
  std::string CT, Organ, Seed, Method, Edits;
};

/// Adds --ct, --organ, --seed (\a required), --method, --edits.
void AddSegmentationOptions(CLI::App& cmd, SegmentationOptions& options, bool required);

struct SegmentationResult
{
  vtkSmartPointer<vtkImageData> Labels;
  vtkSmartPointer<vtkPolyData> Surface; ///< deformation only
  nlohmann::json Stage;                 ///< the report's "segmentation" stage
};

/// The mixture-of-Gaussians start, then propagation or deformation (the preset's method unless
/// one is given); warns when the volume is outside the preset's expected range.
SegmentationResult SegmentOrgan(vtkImageData* ct, const SegmentationOptions& options);

/// Dice coefficient of label \a a of \a first and label \a b of \a second (same grid).
double LabelDice(vtkImageData* first, int a, vtkImageData* second, int b);

/// --texture-mapping charts|orthographic, into \a mapping (vtkRASurfaceTexturing's values).
void AddTextureMappingOption(CLI::App& cmd, int& mapping);

/// An organ's model with texture coordinates and tangents, and how its texture lies.
struct TexturedModel
{
  vtkSmartPointer<vtkPolyData> Mesh;
  nlohmann::json Texture; ///< mapping, charts, seam edges, stretch and texel density
  double Seconds = 0;     ///< the texturing's time
};

/// \a model textured by \a mapping (vtkRASurfaceTexturing::CHARTS or ::ORTHOGRAPHIC).
TexturedModel TextureModel(vtkPolyData* model, const std::string& name, int mapping);

/// Adds \a model to \a exporter with the procedural textures, roughness, coat and opacity of the
/// look its \a name names (Resources/organ-looks.json); a \a labelValue of 0 or more goes into the
/// glTF node's extras.
void AddTexturedOrgan(vtkRAModelExporter* exporter,
  const TexturedModel& model,
  const std::string& name,
  int labelValue = -1);

/// Writes DIR/model.glb and DIR/model.obj (+ .mtl, textures) of one organ, and with \a page
/// DIR/index.html, the page that shows it in a browser or a headset; returns the stage.
nlohmann::json ExportModel(const TexturedModel& model,
  const std::string& name,
  const std::string& dir,
  bool page = true);

/// Writes \a html, the page that shows the scene \a glb (embedded) under \a title.
void WriteScenePage(const std::string& glb, const std::string& html, const std::string& title);

/// Runs the pipeline into \a dir: contours.vtp, surface_initial.vtp, surface_simplified.vtp,
/// model.{vtp,stl,obj,ply} (the remeshed surface), report.json (returned).
nlohmann::json BuildModel(const BuildInput& input, const std::string& dir);

/// What BuildSurfaces made: the report so far, the remeshed model and the reconstruction.
struct BuiltModel
{
  nlohmann::json Report;
  vtkSmartPointer<vtkPolyData> Model, Reconstruction;
  TexturedModel Textured; ///< the model as exported (WriteModel makes it)
};

/// BuildModel up to the model: every stage but the model files and the export (which a scene
/// writes once its organs are apart).
BuiltModel BuildSurfaces(const BuildInput& input, const std::string& dir);

/// The rest of BuildModel: model.{vtp,stl,ply}, the export textured by \a mapping (with \a page,
/// its index.html) and report.json.
void WriteModel(BuiltModel& built, const std::string& dir, int mapping, bool page = true);

/// Subcommand registration, one per file.
void AddInfoCommand(CLI::App& app);
void AddContoursCommand(CLI::App& app);
void AddPhantomCommand(CLI::App& app);
void AddDemoCommand(CLI::App& app);
void AddSurfaceCommand(CLI::App& app);
void AddBuildCommand(CLI::App& app);
void AddSimplifyCommand(CLI::App& app);
void AddRemeshCommand(CLI::App& app);
void AddSegmentCommand(CLI::App& app);
void AddEditCommand(CLI::App& app);
void AddViewCommand(CLI::App& app);
void AddReportCommand(CLI::App& app);
void AddSceneCommand(CLI::App& app);

/// Is there an X display to render pictures on?
bool HasDisplay();

/// A picture of all \a organs together as the viewer shows them, as a PNG data URI.
std::string ScenePicture(const std::vector<std::pair<vtkPolyData*, std::string>>& organs);

/// The report page of build folders \a dirs, with \a preface (HTML) before the organs'
/// sections; returns what `report` prints.
nlohmann::json WriteReportPage(const std::vector<std::string>& dirs,
  const std::string& output,
  const std::string& preface);
}

#endif
