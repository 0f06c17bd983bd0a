#include "vtkRAQuadricSimplification.h"

#include "RAIndexedMesh.h"
#include "RAMeshGeometry.h"
#include "RAQuadricSimplifier.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkRAQuadricSimplification);

int vtkRAQuadricSimplification::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->NumberOfInputFaces = this->NumberOfOutputFaces = 0;
  this->RejectedByTopology = this->RejectedByNormals = this->RejectedByIntersection = 0;
  this->LargestError = 0.0;
  if (this->TargetNumberOfFaces > 0 && this->TargetNumberOfFaces < 4)
  {
    vtkErrorMacro("TargetNumberOfFaces is " << this->TargetNumberOfFaces
                                            << "; a closed surface needs at least 4 triangles.");
    return 0;
  }
  ra::IndexedMesh mesh;
  const std::string problem = ra::ImportTriangleMesh(input, false, mesh);
  if (!problem.empty())
  {
    vtkErrorMacro("Cannot simplify: " << problem << ".");
    return 0;
  }
  if (mesh.MergedPoints > 0 || mesh.DroppedTriangles > 0)
  {
    vtkWarningMacro("Merged " << mesh.MergedPoints << " duplicate points and dropped "
                              << mesh.DroppedTriangles << " triangles with a repeated corner.");
  }
  const vtkIdType inputFaces = static_cast<vtkIdType>(mesh.Triangles.size());
  this->NumberOfInputFaces = inputFaces;
  vtkIdType target = 0;
  if (this->TargetNumberOfFaces > 0)
  {
    target = this->TargetNumberOfFaces;
  }
  if (this->TargetReduction > 0)
  {
    target = std::max(
      target, static_cast<vtkIdType>(std::llround(inputFaces * (1.0 - this->TargetReduction))));
  }
  if (target == 0 && this->MaximumError <= 0)
  {
    vtkWarningMacro("No target (face count, reduction or error) is set: the mesh is copied.");
    target = inputFaces;
  }
  if (target > inputFaces)
  {
    vtkWarningMacro("The target of " << target << " faces is above the input's " << inputFaces
                                     << ": the mesh is copied unchanged.");
  }

  ra::SimplifyOptions options;
  options.TargetFaces = target;
  options.MaximumError = this->MaximumError;
  options.MaximumNormalChange = this->MaximumNormalChange;
  options.PreserveBoundary = this->PreserveBoundary;
  options.PreserveFeatures = this->PreserveFeatures;
  options.FeatureAngle = this->FeatureAngle;
  auto progress = [this](double done)
  {
    this->UpdateProgress(done);
    return this->GetAbortExecute() != 0;
  };
  // Collapses that make triangles cross are rare on organs, and checking every collapse for
  // them is most of the cost: a first run goes without, and only if its result intersects
  // itself does the simplification run again with every collapse checked.
  ra::SimplifyReport report;
  ra::SimplifyMesh(mesh, options, report, progress);
  if (this->PreventSelfIntersections)
  {
    double edges = 0;
    for (const auto& t : report.Triangles)
    {
      edges += ra::Distance(report.Points[t[0]], report.Points[t[1]]);
    }
    const double h = report.Triangles.empty() ? 1.0 : edges / report.Triangles.size();
    if (ra::CountSelfIntersections(report.Points, report.Triangles, h) > 0)
    {
      options.CheckIntersections = true;
      ra::SimplifyMesh(std::move(mesh), options, report, progress);
    }
  }
  this->RejectedByTopology = report.RejectedByTopology;
  this->RejectedByNormals = report.RejectedByNormals;
  this->RejectedByIntersection = report.RejectedByIntersection;
  this->LargestError = report.LargestError;
  if (!report.Shortfall.empty() && target < inputFaces &&
    (this->TargetNumberOfFaces > 0 || this->TargetReduction > 0))
  {
    vtkWarningMacro(<< report.Shortfall);
  }
  output->ShallowCopy(ra::ExportTriangleMesh(report.Points, report.Triangles));
  this->NumberOfOutputFaces = static_cast<vtkIdType>(report.Triangles.size());
  this->UpdateProgress(1.0);
  return 1;
}

void vtkRAQuadricSimplification::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetNumberOfFaces: " << this->TargetNumberOfFaces << "\n";
  os << indent << "TargetReduction: " << this->TargetReduction << "\n";
  os << indent << "MaximumError: " << this->MaximumError << "\n";
  os << indent << "MaximumNormalChange: " << this->MaximumNormalChange << "\n";
  os << indent << "PreventSelfIntersections: " << this->PreventSelfIntersections << "\n";
  os << indent << "PreserveBoundary: " << this->PreserveBoundary << "\n";
  os << indent << "PreserveFeatures: " << this->PreserveFeatures << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "NumberOfInputFaces: " << this->NumberOfInputFaces << "\n";
  os << indent << "NumberOfOutputFaces: " << this->NumberOfOutputFaces << "\n";
  os << indent << "Rejected (topology, normals, intersection): " << this->RejectedByTopology << ", "
     << this->RejectedByNormals << ", " << this->RejectedByIntersection << "\n";
  os << indent << "LargestError: " << this->LargestError << "\n";
}
