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
  const ra::Topology topology = ra::ClosedMeshTopology(mesh.Points.size(), mesh.Triangles);
  ra::RefineLongEdges(mesh, h);
  ra::VirtualGeometry geometry;
  geometry.Build(mesh.Points, mesh.Triangles, h);
  this->UpdateProgress(0.1);

  // Where the fronts meet depends on where they start: a front that had to force its last holes
  // shut is tried again from other seeds, and the first clean one wins. Fronts that closed but
  // cut through themselves are kept, fewest crossings first, for the improvement to mend.
  struct Front
  {
    std::vector<ra::Vec3> Points;
    std::vector<std::array<int, 3>> Triangles;
    size_t Crossings = 0;
    int Attempt = 0;
  };
  std::vector<Front> tangled;
  std::unique_ptr<Front> clean;
  std::string why;
  for (int attempt = 0; attempt < 4 && !clean; ++attempt)
  {
    Front front;
    front.Attempt = attempt;
    std::string reason;
    bool ok =
      ra::AdvancingFrontTriangulation(geometry, h, attempt, front.Points, front.Triangles, reason);
    if (ok)
    {
      reason = ra::CheckTriangleMesh(front.Points.size(), front.Triangles, true);
      ok = reason.empty();
    }
    // Fronts closing across a narrow tunnel or gap would fill a handle or join two parts.
    if (ok && ra::ClosedMeshTopology(front.Points.size(), front.Triangles) != topology)
    {
      reason = "the front's mesh has another genus or number of parts than the input";
      ok = false;
    }
    this->AdvancingFrontAttempts = attempt + 1;
    if (!ok)
    {
      why = reason;
      continue;
    }
    front.Crossings = ra::CountSelfIntersections(front.Points, front.Triangles, h);
    if (front.Crossings == 0)
    {
      clean = std::make_unique<Front>(std::move(front));
    }
    else
    {
      why = "self-intersections where the fronts met";
      tangled.push_back(std::move(front));
    }
  }
  std::stable_sort(tangled.begin(),
    tangled.end(),
    [](const Front& x, const Front& y) { return x.Crossings < y.Crossings; });
  this->UpdateProgress(0.5);

  ra::ImprovementOptions options;
  options.EdgeLength = h;
  options.MinimumAngle = this->MinimumAngle;
  options.MaximumAngle = this->MaximumAngle;
  // Features thinner than the edge length (slice-cap rims, narrow lobes) would be cut across:
  // the mesh is pulled onto input vertices farther than half an edge from it.
  options.Input = &mesh.Points;
  options.Tolerance = 0.5 * h;

  // The clean front improved; else the tangled ones, until one comes out clear.
  std::unique_ptr<ra::EditableMesh> editable;
  ra::ImprovementResult result;
  options.Iterations = std::min(this->ImprovementIterations, 3);
  auto improve = [&](const Front& front)
  {
    auto candidate = std::make_unique<ra::EditableMesh>(geometry, front.Points, front.Triangles);
    const ra::ImprovementResult r = ra::ImproveMesh(*candidate, options);
    if (!editable || r < result)
    {
      editable = std::move(candidate);
      result = r;
      this->FrontTriangles = static_cast<vtkIdType>(front.Triangles.size());
      this->FrontSelfIntersections = static_cast<vtkIdType>(front.Crossings);
    }
  };
  if (clean)
  {
    improve(*clean);
  }
  for (size_t i = 0; i < tangled.size() && (!editable || result.Intersections > 0); ++i)
  {
    improve(tangled[i]);
  }
  this->AdvancingFrontCompleted = editable != nullptr;
  if (!editable || result.Intersections > 0)
  {
    // No front completed, or every front's mesh still cuts through itself where the fronts met.
    // Remeshing the input by local operations (each keeps a mesh clear) is kept if it does
    // better.
    options.Iterations = std::max(this->ImprovementIterations, 8);
    auto local = std::make_unique<ra::EditableMesh>(geometry, mesh.Points, mesh.Triangles);
    const ra::ImprovementResult other = ra::ImproveMesh(*local, options);
    if (!editable)
    {
      vtkWarningMacro("The advancing front did not complete ("
        << why << "); remeshing the input by local operations.");
    }
    else
    {
      vtkWarningMacro("The advancing front's mesh still cuts through itself in "
        << result.Intersections << " places; "
        << (other < result ? "remeshing the input by local operations did better and is kept."
                           : "remeshing the input by local operations did not do better."));
    }
    if (!editable || other < result)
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
