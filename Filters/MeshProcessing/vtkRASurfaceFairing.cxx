#include "vtkRASurfaceFairing.h"

#include "RAIndexedMesh.h"
#include "RASurfaceFairing.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkRASurfaceFairing);

namespace
{
/// Which vertices lie within \a reach mm (rounded up to whole voxels) of a voxel of another organ
/// (a label neither 0 nor \a own): only their moves need the label map's say.
std::vector<char> NearOtherOrgans(vtkImageData* labels,
  int own,
  const std::vector<ra::Vec3>& points,
  double reach)
{
  const double* h = labels->GetSpacing();
  const int* e = labels->GetExtent();
  int r[3];
  for (int k = 0; k < 3; ++k)
  {
    r[k] = static_cast<int>(std::ceil(reach / h[k]));
  }
  vtkDataArray* values = labels->GetPointData()->GetScalars();
  std::vector<char> near(points.size(), 0);
  for (size_t v = 0; v < points.size(); ++v)
  {
    double p[3] = { points[v].X, points[v].Y, points[v].Z }, ijk[3];
    labels->TransformPhysicalPointToContinuousIndex(p, ijk);
    int c[3];
    for (int k = 0; k < 3; ++k)
    {
      c[k] = static_cast<int>(std::lround(ijk[k]));
    }
    for (int z = std::max(e[4], c[2] - r[2]); z <= std::min(e[5], c[2] + r[2]) && !near[v]; ++z)
    {
      for (int y = std::max(e[2], c[1] - r[1]); y <= std::min(e[3], c[1] + r[1]) && !near[v]; ++y)
      {
        for (int x = std::max(e[0], c[0] - r[0]); x <= std::min(e[1], c[0] + r[0]); ++x)
        {
          int at[3] = { x, y, z };
          const int label = static_cast<int>(values->GetComponent(labels->ComputePointId(at), 0));
          if (label != 0 && label != own)
          {
            near[v] = 1;
            break;
          }
        }
      }
    }
  }
  return near;
}

/// Whether \a x lies in a voxel of another organ: beyond the voxel faces between the labels.
bool InOtherOrgan(vtkImageData* labels, int own, const ra::Vec3& x)
{
  double p[3] = { x.X, x.Y, x.Z }, ijk[3];
  labels->TransformPhysicalPointToContinuousIndex(p, ijk);
  const int* e = labels->GetExtent();
  int at[3];
  for (int k = 0; k < 3; ++k)
  {
    at[k] = static_cast<int>(std::lround(ijk[k]));
    if (at[k] < e[2 * k] || at[k] > e[2 * k + 1])
    {
      return false;
    }
  }
  const int label = static_cast<int>(
    labels->GetPointData()->GetScalars()->GetComponent(labels->ComputePointId(at), 0));
  return label != 0 && label != own;
}
}

vtkRASurfaceFairing::vtkRASurfaceFairing()
{
  this->SetNumberOfInputPorts(2);
}

void vtkRASurfaceFairing::SetLabelMapConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkRASurfaceFairing::SetLabelMapData(vtkImageData* labels)
{
  this->SetInputData(1, labels);
}

int vtkRASurfaceFairing::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

int vtkRASurfaceFairing::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->RoughnessBefore = this->RoughnessAfter = this->LargestDisplacement = 0.0;
  this->VerticesPutBack = 0;
  ra::IndexedMesh mesh;
  const std::string problem = ra::ImportTriangleMesh(input, true, mesh);
  if (!problem.empty())
  {
    vtkErrorMacro("Cannot fair: " << problem << ".");
    return 0;
  }

  ra::FairingOptions options;
  options.Iterations = this->NumberOfIterations;
  options.MaximumDisplacement = this->MaximumDisplacement;
  options.MinimumAngle = this->MinimumAngle;
  options.MaximumAngle = this->MaximumAngle;
  options.PreserveVolume = this->PreserveVolume;
  vtkImageData* labels = vtkImageData::GetData(inputVector[1]);
  std::vector<char> nearOthers;
  if (labels && labels->GetPointData()->GetScalars())
  {
    nearOthers = NearOtherOrgans(labels, this->Label, mesh.Points, this->MaximumDisplacement);
    const int own = this->Label;
    const bool hold = this->HoldContacts;
    options.MayMove = [&nearOthers, labels, own, hold](int v, const ra::Vec3& x)
    { return nearOthers[v] == 0 || (!hold && !InOtherOrgan(labels, own, x)); };
  }
  const ra::FairingReport report = ra::FairSurface(mesh.Points, mesh.Triangles, options);
  this->RoughnessBefore = report.RoughnessBefore;
  this->RoughnessAfter = report.RoughnessAfter;
  this->LargestDisplacement = report.LargestDisplacement;
  this->VerticesPutBack = static_cast<vtkIdType>(report.Undone);

  if (mesh.MergedPoints == 0 && mesh.DroppedTriangles == 0 &&
    static_cast<vtkIdType>(mesh.Points.size()) == input->GetNumberOfPoints())
  {
    // The input's own vertices, moved: its cells and field data stay as they are.
    output->ShallowCopy(input);
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.Points.size()));
    for (size_t v = 0; v < mesh.Points.size(); ++v)
    {
      const ra::Vec3& p = mesh.Points[v];
      points->SetPoint(static_cast<vtkIdType>(v), p.X, p.Y, p.Z);
    }
    output->SetPoints(points);
    output->GetPointData()->SetNormals(nullptr);
  }
  else
  {
    output->ShallowCopy(ra::ExportTriangleMesh(mesh.Points, mesh.Triangles));
    output->GetFieldData()->ShallowCopy(input->GetFieldData());
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkRASurfaceFairing::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Label: " << this->Label << "\n";
  os << indent << "MaximumDisplacement: " << this->MaximumDisplacement << "\n";
  os << indent << "NumberOfIterations: " << this->NumberOfIterations << "\n";
  os << indent << "MinimumAngle: " << this->MinimumAngle << "\n";
  os << indent << "MaximumAngle: " << this->MaximumAngle << "\n";
  os << indent << "PreserveVolume: " << this->PreserveVolume << "\n";
  os << indent << "HoldContacts: " << this->HoldContacts << "\n";
  os << indent << "RoughnessBefore: " << this->RoughnessBefore << "\n";
  os << indent << "RoughnessAfter: " << this->RoughnessAfter << "\n";
  os << indent << "LargestDisplacement: " << this->LargestDisplacement << "\n";
  os << indent << "VerticesPutBack: " << this->VerticesPutBack << "\n";
}
