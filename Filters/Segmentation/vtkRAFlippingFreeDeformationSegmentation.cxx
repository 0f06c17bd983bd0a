#include "vtkRAFlippingFreeDeformationSegmentation.h"

#include "RASeedCheck.h"
#include "RASelfIntersections.h"
#include "RASliceRaster.h"
#include "RAVolume.h"
#include "vtkRALabelMapToContours.h"
#include "vtkRAMeshQuality.h"
#include "vtkRAOrganPreset.h"
#include "vtkRAPlanarContoursToSurface.h"
#include "vtkRAQuadricSimplification.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>

vtkStandardNewMacro(vtkRAFlippingFreeDeformationSegmentation);

namespace
{
using Vec = std::array<double, 3>;
using Triangle = std::array<vtkIdType, 3>;

Vec Sub(const Vec& a, const Vec& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
Vec Cross(const Vec& a, const Vec& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
double Dot(const Vec& a, const Vec& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/// Trilinear interpolation in index space, clamped to the volume.
float Interpolate(const ra::seg::Scalar& image, const double ijk[3])
{
  const auto& g = image.G;
  int i0[3];
  double f[3];
  for (int a = 0; a < 3; ++a)
  {
    const double x = std::min(std::max(ijk[a], 0.0), g.Dims[a] - 1.0);
    i0[a] = std::min(static_cast<int>(x), std::max(0, g.Dims[a] - 2));
    f[a] = g.Dims[a] > 1 ? x - i0[a] : 0.0;
  }
  double value = 0;
  for (int c = 0; c < 8; ++c)
  {
    int p[3];
    double w = 1;
    for (int a = 0; a < 3; ++a)
    {
      const int bit = (c >> a) & 1;
      p[a] = std::min(i0[a] + bit, g.Dims[a] - 1);
      w *= bit ? f[a] : 1 - f[a];
    }
    if (w > 0)
    {
      value += w * image(p[0], p[1], p[2]);
    }
  }
  return static_cast<float>(value);
}

Vec FaceNormal(const std::vector<Vec>& x, const Triangle& t)
{
  return Cross(Sub(x[t[1]], x[t[0]]), Sub(x[t[2]], x[t[0]]));
}

vtkSmartPointer<vtkPolyData> MakePolyData(const std::vector<Vec>& x,
  const std::vector<Triangle>& triangles)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(x.size()));
  for (std::size_t i = 0; i < x.size(); ++i)
  {
    points->SetPoint(static_cast<vtkIdType>(i), x[i].data());
  }
  vtkNew<vtkCellArray> cells;
  for (const Triangle& t : triangles)
  {
    cells->InsertNextCell(3, t.data());
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(cells);
  return mesh;
}
} // namespace

vtkRAFlippingFreeDeformationSegmentation::vtkRAFlippingFreeDeformationSegmentation()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
}

void vtkRAFlippingFreeDeformationSegmentation::SetInitialSegmentationConnection(
  vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkRAFlippingFreeDeformationSegmentation::SetInitialSegmentationData(vtkImageData* labels)
{
  this->SetInputData(1, labels);
}

vtkPolyData* vtkRAFlippingFreeDeformationSegmentation::GetSurfaceOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(1));
}

void vtkRAFlippingFreeDeformationSegmentation::SetPreset(vtkRAOrganPreset* preset)
{
  if (!preset)
  {
    return;
  }
  this->SetSmoothingSigma(preset->GetSmoothingSigma());
  this->SetLowerIntensity(preset->GetLowerIntensity());
  this->SetUpperIntensity(preset->GetUpperIntensity());
}

int vtkRAFlippingFreeDeformationSegmentation::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkRAFlippingFreeDeformationSegmentation::FillOutputPortInformation(int port,
  vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkImageData" : "vtkPolyData");
  return 1;
}

int vtkRAFlippingFreeDeformationSegmentation::RequestInformation(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkDataObject::SetPointDataActiveScalarInfo(
    outputVector->GetInformationObject(0), VTK_UNSIGNED_CHAR, 1);
  return 1;
}

int vtkRAFlippingFreeDeformationSegmentation::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  using namespace ra::seg;
  vtkImageData* ct = vtkImageData::GetData(inputVector[0]);
  vtkImageData* initial = vtkImageData::GetData(inputVector[1]);
  vtkImageData* labelsOut = vtkImageData::GetData(outputVector, 0);
  vtkPolyData* surfaceOut = vtkPolyData::GetData(outputVector, 1);
  this->Iterations = 0;
  this->AvoidedFlips = 0;
  this->AvoidedIntersections = 0;
  this->SegmentedVolume = 0;

  int dims[3], initialDims[3];
  ct->GetDimensions(dims);
  initial->GetDimensions(initialDims);
  if (!std::equal(dims, dims + 3, initialDims) || !initial->GetPointData()->GetScalars())
  {
    vtkErrorMacro("The initial segmentation's grid (" << initialDims[0] << " x " << initialDims[1]
                                                      << " x " << initialDims[2]
                                                      << ") is not the CT's.");
    return 0;
  }
  // The same checks as the other filters, with the initial segmentation's first voxel of organ as
  // the seed.
  Mask start;
  {
    const Scalar values = FromImage(initial);
    start = Mask(values.G, 0);
    for (std::size_t n = 0; n < start.V.size(); ++n)
    {
      start.V[n] = values.V[n] != 0 ? 1 : 0;
    }
  }
  if (Count(start) == 0)
  {
    vtkErrorMacro("Cannot segment: the initial segmentation is empty.");
    return 0;
  }
  {
    const auto first = std::find(start.V.begin(), start.V.end(), 1) - start.V.begin();
    const int i = static_cast<int>(first % dims[0]),
              j = static_cast<int>((first / dims[0]) % dims[1]),
              k = static_cast<int>(first / (static_cast<std::size_t>(dims[0]) * dims[1]));
    double seed[3];
    ct->TransformIndexToPhysicalPoint(i, j, k, seed);
    Index3 index;
    const std::string problem = CheckCTAndSeed(ct, seed, index);
    if (!problem.empty())
    {
      vtkErrorMacro("Cannot segment: " << problem << ".");
      return 0;
    }
  }
  const Grid& g = start.G;
  const double voxel = *std::max_element(g.Spacing.begin(), g.Spacing.end());
  const double smallest = *std::min_element(g.Spacing.begin(), g.Spacing.end());
  const double edge = this->TargetEdgeLength > 0 ? this->TargetEdgeLength : 2 * voxel;
  const double reach = this->SearchDistance > 0 ? this->SearchDistance : 2 * voxel;

  // The organ's intensity model: median and spread (MAD) of the smoothed CT inside the initial
  // segmentation shrunk by a voxel, clipped to the window.
  // The work happens in the box of the start grown by how far the surface can travel: the
  // rest of the scan is never sampled (profiles that leave the box see its border).
  const Box box =
    Grown(BoundingBox(start), 4 * reach + 3 * this->SmoothingSigma + edge + 2 * voxel, g);
  const Mask startCrop = Crop(start, box);
  const Scalar smoothed = Smooth(FromImage(ct, &box), this->SmoothingSigma);
  {
    const Mask core = Erode(startCrop, voxel);
    const bool thin = Count(core) == 0;
    std::vector<float> inside;
    for (std::size_t n = 0; n < core.V.size(); ++n)
    {
      if (core.V[n] || (thin && startCrop.V[n]))
      {
        inside.push_back(smoothed.V[n]);
      }
    }
    if (inside.empty())
    {
      for (std::size_t n = 0; n < startCrop.V.size(); ++n)
      {
        if (startCrop.V[n])
        {
          inside.push_back(smoothed.V[n]);
        }
      }
    }
    std::nth_element(inside.begin(), inside.begin() + inside.size() / 2, inside.end());
    this->OrganMean = inside[inside.size() / 2];
    for (float& v : inside)
    {
      v = std::abs(v - static_cast<float>(this->OrganMean));
    }
    std::nth_element(inside.begin(), inside.begin() + inside.size() / 2, inside.end());
    this->OrganStandardDeviation = std::max(1.0, 1.4826 * inside[inside.size() / 2]);
  }
  const double band = this->IntensityTolerance * this->OrganStandardDeviation;
  const double lowOrgan = std::max(this->LowerIntensity, this->OrganMean - band);
  const double highOrgan = std::min(this->UpperIntensity, this->OrganMean + band);
  this->UpdateProgress(0.05);

  // The initial surface: the start's contours, reconstructed (§4) and simplified to the size.
  vtkNew<vtkImageData> binary;
  ToImage(start, initial, binary);
  vtkNew<vtkRALabelMapToContours> contours;
  contours->SetInputData(binary);
  contours->SetLabel(1);
  vtkNew<vtkRAPlanarContoursToSurface> reconstruction;
  reconstruction->SetInputConnection(contours->GetOutputPort());
  // Its notes about specks dropped from the start's contours are not the user's concern: the
  // start is an intermediate of this filter.
  vtkNew<vtkCallbackCommand> quiet;
  reconstruction->AddObserver(vtkCommand::WarningEvent, quiet);
  reconstruction->Update();
  vtkPolyData* reconstructed = reconstruction->GetOutput();
  if (!reconstructed || reconstructed->GetNumberOfPolys() < 4)
  {
    vtkErrorMacro("Cannot segment: no surface could be built from the initial segmentation.");
    return 0;
  }
  vtkNew<vtkRAMeshQuality> area;
  area->ComputeSelfIntersectionsOff();
  area->SetInputData(reconstructed);
  area->Update();
  const double triangleArea = std::sqrt(3.0) / 4 * edge * edge;
  vtkNew<vtkRAQuadricSimplification> simplification;
  simplification->SetInputData(reconstructed);
  simplification->SetTargetNumberOfFaces(std::max<vtkIdType>(4,
    std::min(
      reconstructed->GetNumberOfPolys(), static_cast<vtkIdType>(area->GetArea() / triangleArea))));
  simplification->Update();
  vtkPolyData* mesh = simplification->GetOutput();
  this->UpdateProgress(0.15);

  std::vector<Vec> x(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    mesh->GetPoint(i, x[i].data());
  }
  std::vector<Triangle> triangles;
  {
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    vtkCellArray* polys = mesh->GetPolys();
    for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
    {
      triangles.push_back({ ids[0], ids[1], ids[2] });
    }
  }
  const int nv = static_cast<int>(x.size());
  std::vector<std::array<int, 3>> corners; // the triangles' corners, for the intersection search
  for (const Triangle& t : triangles)
  {
    corners.push_back({ static_cast<int>(t[0]), static_cast<int>(t[1]), static_cast<int>(t[2]) });
  }
  std::vector<std::set<int>> neighbours(nv);
  for (const Triangle& t : triangles)
  {
    for (int a = 0; a < 3; ++a)
    {
      neighbours[t[a]].insert(static_cast<int>(t[(a + 1) % 3]));
      neighbours[t[a]].insert(static_cast<int>(t[(a + 2) % 3]));
    }
  }
  // Uniform Laplacian L and the constant part of the normal equations.
  Eigen::SparseMatrix<double> laplacian(nv, nv);
  {
    std::vector<Eigen::Triplet<double>> entries;
    for (int i = 0; i < nv; ++i)
    {
      entries.emplace_back(i, i, 1.0);
      for (int j : neighbours[i])
      {
        entries.emplace_back(i, j, -1.0 / neighbours[i].size());
      }
    }
    laplacian.setFromTriplets(entries.begin(), entries.end());
  }
  const Eigen::SparseMatrix<double> smoothness =
    this->Stiffness * Eigen::SparseMatrix<double>(laplacian.transpose() * laplacian);

  const int* extent = ct->GetExtent();
  auto valueAt = [&](const Vec& p)
  {
    double ijk[3];
    ct->TransformPhysicalPointToContinuousIndex(p.data(), ijk);
    for (int a = 0; a < 3; ++a)
    {
      ijk[a] -= extent[2 * a] + box.Lo[a];
    }
    return static_cast<double>(Interpolate(smoothed, ijk));
  };
  auto organLike = [&](double v) { return v >= lowOrgan && v <= highOrgan; };
  const double step = smallest / 2;
  const int samples = std::max(2, static_cast<int>(std::ceil(reach / step)));
  // Where the smoothed profile leaves the organ's band lies inside a clear edge by up to two
  // sigmas (the band hugs the organ's level, the blur spreads the step), and how far inside
  // depends on the contrast. A blurred step's edge is where the profile crosses halfway between
  // the levels on its two sides, whatever the blur and the contrast: the change is moved to the
  // halfway crossing nearest it within three sigmas. The level beyond is read two sigmas past
  // the crossing (where a blurred step is within 2% of its far level), which moves the crossing,
  // so the two are found in turn until they agree (a few rounds).
  auto steps = [&](double sigmas)
  { return std::max(1, static_cast<int>(std::ceil(sigmas * this->SmoothingSigma / step))); };
  const int halfwayReach = steps(3), farLevel = steps(2), beyondReach = halfwayReach + farLevel;
  auto halfwayEdge = [&](const Vec& origin, const Vec& n, double change)
  {
    // The profile from three sigmas before the change to five past it, in steps.
    std::vector<double> profile(halfwayReach + beyondReach + 1);
    for (int k = -halfwayReach; k <= beyondReach; ++k)
    {
      const double t = change + k * step;
      profile[k + halfwayReach] =
        valueAt(Vec{ origin[0] + t * n[0], origin[1] + t * n[1], origin[2] + t * n[2] });
    }
    auto at = [&](int k) { return profile[k + halfwayReach]; };
    double edge = 0; // steps from the change
    double beyond = at(farLevel);
    for (int round = 0; round < 4; ++round)
    {
      if (std::abs(beyond - this->OrganMean) <= band)
      {
        return change; // no contrast to place an edge by
      }
      const double halfway = 0.5 * (this->OrganMean + beyond);
      const double sign = beyond > this->OrganMean ? 1.0 : -1.0;
      double nearest = HUGE_VAL;
      for (int k = -halfwayReach; k < halfwayReach; ++k)
      {
        const double a = sign * (at(k) - halfway), b = sign * (at(k + 1) - halfway);
        if (a <= 0 && b > 0 && std::abs(k + a / (a - b)) < nearest)
        {
          edge = k + a / (a - b);
          nearest = std::abs(edge);
        }
      }
      if (nearest == HUGE_VAL)
      {
        return change;
      }
      const double next =
        at(std::clamp(static_cast<int>(std::lround(edge)) + farLevel, -halfwayReach, beyondReach));
      if (next == beyond)
      {
        break;
      }
      beyond = next;
    }
    return change + edge * step;
  };

  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  for (int iteration = 0; iteration < this->MaximumIterations; ++iteration)
  {
    // Vertex normals (area weighted; the reconstruction is outward oriented).
    std::vector<Vec> normal(nv, Vec{ 0, 0, 0 });
    for (const Triangle& t : triangles)
    {
      const Vec n = FaceNormal(x, t);
      for (vtkIdType v : t)
      {
        for (int a = 0; a < 3; ++a)
        {
          normal[v][a] += n[a];
        }
      }
    }
    // Boundary targets along the normals.
    Eigen::MatrixXd target(nv, 3);
    Eigen::VectorXd weight(nv);
    for (int i = 0; i < nv; ++i)
    {
      Vec n = normal[i];
      const double length = std::sqrt(Dot(n, n));
      if (length > 0)
      {
        for (double& c : n)
        {
          c /= length;
        }
      }
      auto at = [&](double s) {
        return Vec{ x[i][0] + s * n[0], x[i][1] + s * n[1], x[i][2] + s * n[2] };
      };
      const bool inside = organLike(valueAt(x[i]));
      // Walk outward from an organ-like vertex, inward from another, to the first change. The
      // inward walk reaches three sigmas further: a vertex on the edge sits up to that far
      // outside the band.
      double move = 0;
      bool found = false;
      const double direction = inside ? 1.0 : -1.0;
      for (int s = 1; s <= (inside ? samples : samples + halfwayReach); ++s)
      {
        if (organLike(valueAt(at(direction * s * step))) != inside)
        {
          move = halfwayEdge(x[i], n, direction * (s - 0.5) * step);
          found = true;
          break;
        }
      }
      if (!found)
      {
        move = direction * reach / 2;
      }
      const Vec y = at(move);
      for (int a = 0; a < 3; ++a)
      {
        target(i, a) = y[a];
      }
      weight[i] = found ? 1.0 : 0.25;
    }
    Eigen::SparseMatrix<double> system = smoothness;
    for (int i = 0; i < nv; ++i)
    {
      system.coeffRef(i, i) += weight[i];
    }
    // The pattern (the mesh's connectivity) never changes: its ordering is computed once.
    if (iteration == 0)
    {
      solver.analyzePattern(system);
    }
    solver.factorize(system);
    if (solver.info() != Eigen::Success)
    {
      vtkErrorMacro("The deformation's linear system could not be factorised.");
      return 0;
    }
    const Eigen::MatrixXd solution = solver.solve(weight.asDiagonal() * target);

    // Flipping avoidance: hold back the moves of triangles that would turn over or collapse.
    std::vector<double> scale(nv, 1.0);
    std::vector<Vec> moved(nv);
    auto apply = [&]()
    {
      for (int i = 0; i < nv; ++i)
      {
        for (int a = 0; a < 3; ++a)
        {
          moved[i][a] = x[i][a] + scale[i] * (solution(i, a) - x[i][a]);
        }
      }
    };
    apply();
    for (int round = 0; round < 12; ++round)
    {
      bool flips = false;
      for (const Triangle& t : triangles)
      {
        const Vec before = FaceNormal(x, t), after = FaceNormal(moved, t);
        if (Dot(before, after) <= 1e-3 * Dot(before, before))
        {
          flips = true;
          for (vtkIdType v : t)
          {
            scale[v] = round < 11 ? scale[v] / 2 : 0.0;
            ++this->AvoidedFlips;
          }
        }
      }
      if (!flips)
      {
        break;
      }
      apply();
    }
    // Self-intersection avoidance: the moves of triangles that would intersect another are
    // held back (their vertices and neighbours, a ring wider each round) until none does.
    bool accepted = false;
    std::vector<char> intersecting;
    for (int round = 0; round < 6 && !accepted; ++round)
    {
      if (ra::FindIntersectingTriangles(moved, corners, intersecting) == 0)
      {
        accepted = true;
        break;
      }
      ++this->AvoidedIntersections;
      std::vector<char> frozen(nv, 0);
      for (std::size_t t = 0; t < triangles.size(); ++t)
      {
        if (intersecting[t])
        {
          for (vtkIdType v : triangles[t])
          {
            frozen[v] = 1;
          }
        }
      }
      for (int ring = 0; ring <= round; ++ring)
      {
        std::vector<char> grown = frozen;
        for (int i = 0; i < nv; ++i)
        {
          if (frozen[i])
          {
            for (int j : neighbours[i])
            {
              grown[j] = 1;
            }
          }
        }
        frozen.swap(grown);
      }
      for (int i = 0; i < nv; ++i)
      {
        if (frozen[i])
        {
          scale[i] = 0;
        }
      }
      apply();
    }
    if (!accepted)
    {
      break;
    }
    double total = 0;
    for (int i = 0; i < nv; ++i)
    {
      const Vec d = Sub(moved[i], x[i]);
      total += std::sqrt(Dot(d, d));
    }
    x = moved;
    this->Iterations = iteration + 1;
    this->UpdateProgress(0.15 + 0.75 * (iteration + 1) / this->MaximumIterations);
    if (total / nv < smallest / 20)
    {
      break;
    }
  }

  vtkSmartPointer<vtkPolyData> surface = MakePolyData(x, triangles);
  surfaceOut->ShallowCopy(surface);

  // The interior on the CT's grid: the surface in the box's continuous voxel coordinates
  // (direction, origin, spacing and extent undone), filled slice by slice.
  std::vector<Vec> local(nv);
  for (int i = 0; i < nv; ++i)
  {
    ct->TransformPhysicalPointToContinuousIndex(x[i].data(), local[i].data());
    for (int a = 0; a < 3; ++a)
    {
      local[i][a] -= extent[2 * a] + box.Lo[a];
    }
  }
  Mask inside(
    Grid{ { box.Hi[0] - box.Lo[0] + 1, box.Hi[1] - box.Lo[1] + 1, box.Hi[2] - box.Lo[2] + 1 },
      g.Spacing },
    0);
  RasterizeClosedSurface(local, triangles, inside.G.Dims, inside.V);
  Mask result(g, 0);
  Paste(inside, box, result);
  // The surface follows the boundary of the smoothed image and is itself smooth: the voxels the
  // organ half fills at its edge are decided on the CT's own values.
  AddPartialVolumeBoundary(
    ct, result, static_cast<float>(this->LowerIntensity), static_cast<float>(this->UpperIntensity));
  // Where the surface runs thinner than two voxels (a finger along a vessel, a fold), its
  // interior on the grid breaks into specks and one-voxel strands: they are not organ a voxel
  // grid can show, and their contours make the §4 reconstruction fold like a knife (remeshing
  // the TotalSegmentator liver fell to [16.8°, 118.2°] with them, [31.2°, 106.7°] without).
  result = LargestComponent(OpenByOneVoxel(result));
  this->SegmentedVolume = Count(result) * g.VoxelVolume() / 1000.0;
  ToImage(result, ct, labelsOut);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkRAFlippingFreeDeformationSegmentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SmoothingSigma: " << this->SmoothingSigma << "\n";
  os << indent << "TargetEdgeLength: " << this->TargetEdgeLength << "\n";
  os << indent << "SearchDistance: " << this->SearchDistance << "\n";
  os << indent << "IntensityTolerance: " << this->IntensityTolerance << "\n";
  os << indent << "Stiffness: " << this->Stiffness << "\n";
  os << indent << "MaximumIterations: " << this->MaximumIterations << "\n";
  os << indent << "LowerIntensity: " << this->LowerIntensity << "\n";
  os << indent << "UpperIntensity: " << this->UpperIntensity << "\n";
  os << indent << "Iterations: " << this->Iterations << "\n";
  os << indent << "AvoidedFlips: " << this->AvoidedFlips << "\n";
  os << indent << "AvoidedIntersections: " << this->AvoidedIntersections << "\n";
  os << indent << "OrganMean: " << this->OrganMean << "\n";
  os << indent << "OrganStandardDeviation: " << this->OrganStandardDeviation << "\n";
  os << indent << "SegmentedVolume: " << this->SegmentedVolume << "\n";
}
