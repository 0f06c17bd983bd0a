#include "vtkRAAdvancingFrontRemeshing.h"

#include "RAAdvancingFront.h"
#include "RAEditableMesh.h"
#include "RAIndexedMesh.h"
#include "RAMeshImprovement.h"
#include "RAVirtualGeometry.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <memory>

vtkStandardNewMacro(vtkRAAdvancingFrontRemeshing);

int vtkRAAdvancingFrontRemeshing::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->AdvancingFrontCompleted = false;
  this->FrontTriangles = 0;
  this->AdvancingFrontAttempts = 0;
  this->FrontSelfIntersections = 0;
  this->RemainingBadTriangles = 0;
  this->EffectiveEdgeLength = 0;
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
  // A closed surface needs a few triangles across its smallest dimension.
  if (!(h > 0) || area / (std::sqrt(3.0) / 4.0 * h * h) < 20)
  {
    vtkErrorMacro("The target edge length " << h << " mm is too large for a surface of area "
                                            << area << " mm^2 (fewer than 20 triangles).");
    return 0;
  }
  this->EffectiveEdgeLength = h;

  // Large input triangles (the caps and slivers of a reconstruction) would make large patches:
  // bisect them to the target size first (the surface is unchanged).
  ra::RefineLongEdges(mesh, h);
  ra::VirtualGeometry geometry;
  geometry.Build(mesh.Points, mesh.Triangles, h);
  this->UpdateProgress(0.1);

  // Where the fronts meet depends on where they start; a front that had to force its last holes
  // shut (folds, pinched vertices) is tried again from other seeds, and the first clean mesh wins.
  std::vector<ra::Vec3> points;
  std::vector<std::array<int, 3>> triangles;
  std::string why;
  bool completed = false;
  int bestRank = 3; // 0 clean, 1 closed and manifold but self-intersecting, 2 broken
  for (int attempt = 0; attempt < 4 && bestRank > 0; ++attempt)
  {
    std::vector<ra::Vec3> p;
    std::vector<std::array<int, 3>> t;
    std::string reason;
    bool ok = ra::AdvancingFrontTriangulation(geometry, h, attempt, p, t, reason);
    if (ok)
    {
      reason = ra::CheckTriangleMesh(p.size(), t, true);
      ok = reason.empty();
    }
    int rank = ok ? 0 : 2;
    this->AdvancingFrontAttempts = attempt + 1;
    const size_t crossings = ok ? ra::CountSelfIntersections(p, t, h) : 0;
    if (crossings > 0)
    {
      rank = 1;
      reason = "self-intersections where the fronts met";
    }
    if (rank < bestRank)
    {
      bestRank = rank;
      this->FrontSelfIntersections = static_cast<vtkIdType>(crossings);
      points = std::move(p);
      triangles = std::move(t);
      why = reason;
    }
  }
  completed = bestRank == 0;
  this->FrontTriangles = static_cast<vtkIdType>(triangles.size());
  this->AdvancingFrontCompleted = completed;
  if (bestRank == 1)
  {
    // Closed and manifold but touching itself in places: the improvement below moves those
    // triangles apart more cheaply than starting over from the input.
    completed = true;
  }
  if (!completed)
  {
    vtkWarningMacro("The advancing front did not complete (" << why << ", " << triangles.size()
                                                             << " triangles); remeshing the "
                                                                "input by local operations.");
    points = mesh.Points;
    triangles = mesh.Triangles;
  }
  this->UpdateProgress(0.5);

  ra::ImprovementOptions options;
  options.EdgeLength = h;
  options.MinimumAngle = this->MinimumAngle;
  options.MaximumAngle = this->MaximumAngle;
  options.Iterations =
    completed ? std::min(this->ImprovementIterations, 3) : std::max(this->ImprovementIterations, 8);
  // Features thinner than the edge length (slice-cap rims, narrow lobes) would be cut across:
  // the mesh is pulled onto input vertices farther than half an edge from it.
  options.Input = &mesh.Points;
  options.Tolerance = 0.5 * h;
  auto editable =
    std::make_unique<ra::EditableMesh>(geometry, std::move(points), std::move(triangles));
  ra::ImprovementResult result = ra::ImproveMesh(*editable, options);
  if (result.Intersections > 0 && completed)
  {
    // Where the fronts met the mesh still cuts through itself. Remeshing the input by local
    // operations (each keeps a mesh clear) may do better there: the better of the two is kept.
    options.Iterations = std::max(this->ImprovementIterations, 8);
    auto local = std::make_unique<ra::EditableMesh>(geometry, mesh.Points, mesh.Triangles);
    const ra::ImprovementResult other = ra::ImproveMesh(*local, options);
    const bool better = other < result;
    vtkWarningMacro("The advancing front's mesh still cuts through itself in "
      << result.Intersections << " places; "
      << (better ? "remeshing the input by local operations did better and is kept."
                 : "remeshing the input by local operations did not do better."));
    if (better)
    {
      editable = std::move(local);
      result = other;
      this->AdvancingFrontCompleted = false;
    }
  }
  this->RemainingBadTriangles = result.BadTriangles;
  this->RemainingSelfIntersections = result.Intersections;
  if (result.Intersections > 0)
  {
    vtkWarningMacro(<< result.Intersections << " pairs of triangles still cut through each other.");
  }
  if (this->RemainingBadTriangles > 0)
  {
    // Said, not hidden: the mesh is valid but not all of it is as well shaped as asked.
    vtkWarningMacro(<< this->RemainingBadTriangles << " triangles remain outside the angle bounds ["
                    << this->MinimumAngle << ", " << this->MaximumAngle << "] degrees.");
  }

  output->ShallowCopy(ra::ExportTriangleMesh(editable->X, editable->LiveTriangles()));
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
  os << indent << "AdvancingFrontCompleted: " << this->AdvancingFrontCompleted << "\n";
  os << indent << "EffectiveEdgeLength: " << this->EffectiveEdgeLength << "\n";
  os << indent << "FrontTriangles: " << this->FrontTriangles << "\n";
  os << indent << "AdvancingFrontAttempts: " << this->AdvancingFrontAttempts << "\n";
  os << indent << "FrontSelfIntersections: " << this->FrontSelfIntersections << "\n";
  os << indent << "RemainingBadTriangles: " << this->RemainingBadTriangles << "\n";
  os << indent << "RemainingSelfIntersections: " << this->RemainingSelfIntersections << "\n";
}
