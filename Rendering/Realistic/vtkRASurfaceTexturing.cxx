#include "vtkRASurfaceTexturing.h"

#include "RASurfaceCharts.h"

#include "vtkDataArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkPolyDataTangents.h"
#include "vtkTextureMapToPlane.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkRASurfaceTexturing);

int vtkRASurfaceTexturing::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!input || input->GetNumberOfPolys() == 0)
  {
    vtkErrorMacro("The mesh has no triangles to texture.");
    return 0;
  }
  vtkNew<vtkPolyData> mesh;
  mesh->ShallowCopy(input);
  if (!mesh->GetPointData()->GetNormals())
  {
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputData(mesh);
    normals->SplittingOff();
    normals->ConsistencyOn();
    normals->AutoOrientNormalsOn();
    normals->ComputeCellNormalsOff();
    normals->Update();
    mesh->ShallowCopy(normals->GetOutput());
  }
  this->UpdateProgress(0.3);

  if (this->Mapping == CHARTS)
  {
    ra::ChartOptions options;
    options.Scale = 1.0 / this->TileSize;
    ra::ChartSummary summary;
    output->ShallowCopy(ra::ProjectCharts(mesh, options, &summary));
    this->Charts = summary.Charts;
    this->SeamEdges = summary.SeamEdges;
  }
  else
  {
    this->Charts = 1;
    this->SeamEdges = 0;
    this->ProjectOrthographically(mesh, output);
  }
  if (!output->GetPointData()->GetTangents() || !output->GetPointData()->GetTCoords())
  {
    vtkErrorMacro("Tangents or texture coordinates could not be computed.");
    return 0;
  }
  const ra::TextureStretch stretch = ra::MeasureTextureStretch(output);
  this->AreaStretchedOver2x = stretch.AreaStretchedOver2x;
  this->Stretch95 = stretch.Stretch95;
  this->DensityRatio = stretch.DensityRatio;
  this->UpdateProgress(1.0);
  return 1;
}

void vtkRASurfaceTexturing::ProjectOrthographically(vtkPolyData* mesh, vtkPolyData* output)
{
  // The projection plane's extent in mm decides how often the texture repeats.
  double bounds[6];
  mesh->GetBounds(bounds);
  const double extent =
    std::max({ bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4] });
  const double repeats = std::max(1.0, extent / this->TileSize);
  vtkNew<vtkTextureMapToPlane> plane;
  plane->SetInputData(mesh);
  plane->AutomaticPlaneGenerationOn();
  plane->SetSRange(0, repeats);
  plane->SetTRange(0, repeats);
  plane->Update();
  this->UpdateProgress(0.6);

  vtkNew<vtkPolyDataTangents> tangents;
  tangents->SetInputConnection(plane->GetOutputPort());
  tangents->ComputePointTangentsOn();
  tangents->Update();
  output->ShallowCopy(tangents->GetOutput());
}

void vtkRASurfaceTexturing::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TileSize: " << this->TileSize << "\n";
  os << indent << "Mapping: " << (this->Mapping == CHARTS ? "charts" : "orthographic") << "\n";
  os << indent << "AreaStretchedOver2x: " << this->AreaStretchedOver2x << "\n";
  os << indent << "Stretch95: " << this->Stretch95 << "\n";
  os << indent << "DensityRatio: " << this->DensityRatio << "\n";
  os << indent << "Charts: " << this->Charts << ", SeamEdges: " << this->SeamEdges << "\n";
}
