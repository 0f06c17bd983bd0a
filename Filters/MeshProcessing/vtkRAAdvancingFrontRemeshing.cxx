#include "vtkRAAdvancingFrontRemeshing.h"

#include "RAIndexedMesh.h"
#include "RARemeshing.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <cmath>

vtkStandardNewMacro(vtkRAAdvancingFrontRemeshing);

namespace
{
/// A closed surface needs a few triangles across its smallest dimension.
constexpr double FewestTriangles = 20;
}

int vtkRAAdvancingFrontRemeshing::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->LastReport = Report();
  ra::IndexedMesh mesh;
  const std::string problem = ra::ImportTriangleMesh(input, true, mesh);
  if (!problem.empty())
  {
    vtkErrorMacro("Cannot remesh: " << problem << ".");
    return 0;
  }
  if (mesh.MergedPoints > 0 || mesh.DroppedTriangles > 0)
  {
    vtkWarningMacro("Merged " << mesh.MergedPoints << " duplicate points and dropped "
                              << mesh.DroppedTriangles << " triangles with a repeated corner.");
  }

  // The edge length: asked, or from the face count asked, or the input's mean.
  double area = 0, edges = 0;
  for (const auto& t : mesh.Triangles)
  {
    const ra::Vec3 &a = mesh.Points[t[0]], &b = mesh.Points[t[1]], &c = mesh.Points[t[2]];
    area += 0.5 * ra::Norm(ra::AreaVector(a, b, c));
    edges += ra::Distance(a, b) + ra::Distance(b, c) + ra::Distance(c, a);
  }
  double h = this->TargetEdgeLength;
  if (h <= 0 && this->TargetNumberOfFaces > 0)
  {
    h = std::sqrt(4.0 * area / (std::sqrt(3.0) * static_cast<double>(this->TargetNumberOfFaces)));
  }
  if (h <= 0)
  {
    h = edges / (3.0 * mesh.Triangles.size());
  }
  if (!(h > 0) || area / (std::sqrt(3.0) / 4.0 * h * h) < FewestTriangles)
  {
    vtkErrorMacro("The target edge length " << h << " mm is too large for a surface of area "
                                            << area << " mm^2 (fewer than " << FewestTriangles
                                            << " triangles).");
    return 0;
  }
  this->LastReport.EffectiveEdgeLength = h;
  ra::RemeshSettings settings;
  settings.EdgeLength = h;
  settings.MinimumAngle = this->MinimumAngle;
  settings.MaximumAngle = this->MaximumAngle;
  settings.ImprovementIterations = this->ImprovementIterations;
  settings.Graded = this->GradeByCurvature;
  settings.MaximumEdgeTurn = vtkMath::RadiansFromDegrees(this->MaximumEdgeTurn);
  settings.MinimumEdgeLength = this->MinimumEdgeLengthRatio * h;

  ra::RemeshReport remeshed;
  const std::string why = ra::RemeshSurface(
    std::move(mesh), settings, remeshed, [this](double done) { this->UpdateProgress(done); });
  if (remeshed.Specks > 0)
  {
    vtkWarningMacro(
      "Left out " << remeshed.Specks << " of " << remeshed.Specks + remeshed.SurfaceParts
                  << " parts of the surface with less area than " << remeshed.SpeckArea
                  << " mm^2 (one triangle of " << remeshed.SpeckEdge << " mm edges).");
  }
  if (!why.empty())
  {
    vtkErrorMacro("Cannot remesh: " << why << ".");
    return 0;
  }

  Report& report = this->LastReport;
  report.AdvancingFrontCompleted = remeshed.FrontCompleted;
  report.FrontTriangles = remeshed.FrontTriangles;
  report.FrontSelfIntersections = remeshed.FrontCrossings;
  report.AdvancingFrontAttempts = remeshed.Attempts;
  report.RemainingBadTriangles = remeshed.BadTriangles;
  report.RemainingSelfIntersections = remeshed.Intersections;
  report.UniformParts = remeshed.UniformParts;
  report.RetriedParts = remeshed.RetriedParts;
  report.TipRefinedParts = remeshed.TipRefinedParts;
  report.FinerParts = remeshed.FinerParts;
  if (remeshed.Fallbacks > 0 && remeshed.Parts == 1)
  {
    vtkWarningMacro(<< remeshed.FirstFallback);
  }
  else if (remeshed.Fallbacks > 0)
  {
    vtkWarningMacro("In " << remeshed.Fallbacks << " of " << remeshed.Parts
                          << " parts of the surface the advancing front fell short (the first: "
                          << remeshed.FirstFallback << ")");
  }
  if (report.RemainingSelfIntersections > 0)
  {
    vtkWarningMacro(<< report.RemainingSelfIntersections
                    << " pairs of triangles still cut through each other.");
  }
  if (report.RemainingBadTriangles > 0)
  {
    // Said, not hidden: the mesh is valid but not all of it is as well shaped as asked.
    vtkWarningMacro(<< report.RemainingBadTriangles
                    << " triangles remain outside the angle bounds [" << this->MinimumAngle << ", "
                    << this->MaximumAngle << "] degrees.");
  }

  output->ShallowCopy(ra::ExportTriangleMesh(remeshed.Points, remeshed.Triangles));
  vtkNew<vtkDoubleArray> length;
  length->SetName("TargetEdgeLength");
  length->InsertNextValue(h);
  output->GetFieldData()->AddArray(length);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkRAAdvancingFrontRemeshing::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetEdgeLength: " << this->TargetEdgeLength << "\n";
  os << indent << "TargetNumberOfFaces: " << this->TargetNumberOfFaces << "\n";
  os << indent << "MinimumAngle: " << this->MinimumAngle << "\n";
  os << indent << "MaximumAngle: " << this->MaximumAngle << "\n";
  os << indent << "ImprovementIterations: " << this->ImprovementIterations << "\n";
  os << indent << "GradeByCurvature: " << this->GradeByCurvature << "\n";
  os << indent << "MaximumEdgeTurn: " << this->MaximumEdgeTurn << "\n";
  os << indent << "MinimumEdgeLengthRatio: " << this->MinimumEdgeLengthRatio << "\n";
  os << indent << "AdvancingFrontCompleted: " << this->LastReport.AdvancingFrontCompleted << "\n";
  os << indent << "EffectiveEdgeLength: " << this->LastReport.EffectiveEdgeLength << "\n";
  os << indent << "FrontTriangles: " << this->LastReport.FrontTriangles << "\n";
  os << indent << "AdvancingFrontAttempts: " << this->LastReport.AdvancingFrontAttempts << "\n";
  os << indent << "FrontSelfIntersections: " << this->LastReport.FrontSelfIntersections << "\n";
  os << indent << "RemainingBadTriangles: " << this->LastReport.RemainingBadTriangles << "\n";
  os << indent << "RemainingSelfIntersections: " << this->LastReport.RemainingSelfIntersections
     << "\n";
  os << indent << "UniformParts: " << this->LastReport.UniformParts << "\n";
  os << indent << "RetriedParts: " << this->LastReport.RetriedParts << "\n";
  os << indent << "TipRefinedParts: " << this->LastReport.TipRefinedParts << "\n";
  os << indent << "FinerParts: " << this->LastReport.FinerParts << "\n";
}
