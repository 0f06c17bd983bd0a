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
#include <string>
#include <tuple>
#include <utility>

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

/// The start's voxels of organ (the initial segmentation's non-zero ones).
ra::seg::Mask StartMask(vtkImageData* initial)
{
  using namespace ra::seg;
  const Scalar values = FromImage(initial);
  Mask start(values.G, 0);
  for (std::size_t n = 0; n < start.V.size(); ++n)
  {
    start.V[n] = values.V[n] != 0 ? 1 : 0;
  }
  return start;
}

/// The checks the other segmentation filters make of their seed, with the start's first voxel
/// of organ as the seed; the empty string when they pass.
std::string CheckStart(vtkImageData* ct, const ra::seg::Mask& start)
{
  const int* dims = start.G.Dims.data();
  const auto first = std::find(start.V.begin(), start.V.end(), 1) - start.V.begin();
  const int i = static_cast<int>(first % dims[0]),
            j = static_cast<int>((first / dims[0]) % dims[1]),
            k = static_cast<int>(first / (static_cast<std::size_t>(dims[0]) * dims[1]));
  double seed[3];
  ct->TransformIndexToPhysicalPoint(i, j, k, seed);
  ra::seg::Index3 index;
  return ra::seg::CheckCTAndSeed(ct, seed, index);
}

/// The median and spread (MAD, as a standard deviation) of the smoothed CT inside the start
/// shrunk by a voxel (or the whole start, where that leaves nothing).
std::pair<double, double> OrganIntensity(const ra::seg::Scalar& smoothed,
  const ra::seg::Mask& start,
  double voxel)
{
  using namespace ra::seg;
  const Mask core = Erode(start, voxel);
  const bool thin = Count(core) == 0;
  std::vector<float> inside;
  for (std::size_t n = 0; n < core.V.size(); ++n)
  {
    if (core.V[n] || (thin && start.V[n]))
    {
      inside.push_back(smoothed.V[n]);
    }
  }
  if (inside.empty())
  {
    for (std::size_t n = 0; n < start.V.size(); ++n)
    {
      if (start.V[n])
      {
        inside.push_back(smoothed.V[n]);
      }
    }
  }
  std::nth_element(inside.begin(), inside.begin() + inside.size() / 2, inside.end());
  const double median = inside[inside.size() / 2];
  for (float& v : inside)
  {
    v = std::abs(v - static_cast<float>(median));
  }
  std::nth_element(inside.begin(), inside.begin() + inside.size() / 2, inside.end());
  return { median, std::max(1.0, 1.4826 * inside[inside.size() / 2]) };
}

/// The initial surface: the start's contours, reconstructed (§4) and simplified to triangles
/// of about \a edge; null when no surface can be built.
vtkSmartPointer<vtkPolyData> InitialSurface(vtkImageData* initial,
  const ra::seg::Mask& start,
  double edge)
{
  vtkNew<vtkImageData> binary;
  ra::seg::ToImage(start, initial, binary);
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
    return nullptr;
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
  return simplification->GetOutput();
}

/// Where the organ's boundary lies along a vertex normal: the first change in and out of the
/// organ's intensity band on the smoothed CT, moved to the blurred step's halfway crossing.
class BoundarySearch
{
public:
  BoundarySearch(vtkImageData* ct,
    const ra::seg::Scalar& smoothed,
    const ra::seg::Box& box,
    double organMean,
    double band,
    double lowOrgan,
    double highOrgan,
    double step,
    double reach,
    double sigma)
    : CT(ct)
    , Smoothed(smoothed)
    , Lo(box.Lo)
    , Extent(ct->GetExtent())
    , OrganMean(organMean)
    , Band(band)
    , LowOrgan(lowOrgan)
    , HighOrgan(highOrgan)
    , Step(step)
    , Reach(reach)
    , Samples(std::max(2, static_cast<int>(std::ceil(reach / step))))
    , HalfwayReach(Steps(3, sigma))
    , FarLevel(Steps(2, sigma))
    , BeyondReach(HalfwayReach + FarLevel)
  {
  }

  /// The smoothed CT at \a p (patient mm).
  double ValueAt(const Vec& p) const
  {
    double ijk[3];
    CT->TransformPhysicalPointToContinuousIndex(p.data(), ijk);
    for (int a = 0; a < 3; ++a)
    {
      ijk[a] -= Extent[2 * a] + Lo[a];
    }
    return static_cast<double>(Interpolate(Smoothed, ijk));
  }

  /// The boundary target of a vertex at \a x with (area-weighted) normal \a normal, and its
  /// weight: 1 where a change was found, a quarter where the walk ran out.
  void Target(const Vec& x, Vec normal, Vec& target, double& weight) const
  {
    Vec n = normal;
    const double length = std::sqrt(Dot(n, n));
    if (length > 0)
    {
      for (double& c : n)
      {
        c /= length;
      }
    }
    auto at = [&](double s) { return Vec{ x[0] + s * n[0], x[1] + s * n[1], x[2] + s * n[2] }; };
    const bool inside = OrganLike(ValueAt(x));
    // Walk outward from an organ-like vertex, inward from another, to the first change. The
    // inward walk reaches three sigmas further: a vertex on the edge sits up to that far
    // outside the band.
    double move = 0;
    bool found = false;
    const double direction = inside ? 1.0 : -1.0;
    for (int s = 1; s <= (inside ? Samples : Samples + HalfwayReach); ++s)
    {
      if (OrganLike(ValueAt(at(direction * s * Step))) != inside)
      {
        move = HalfwayEdge(x, n, direction * (s - 0.5) * Step);
        found = true;
        break;
      }
    }
    if (!found)
    {
      move = direction * Reach / 2;
    }
    target = at(move);
    weight = found ? 1.0 : 0.25;
  }

private:
  int Steps(double sigmas, double sigma) const
  {
    return std::max(1, static_cast<int>(std::ceil(sigmas * sigma / Step)));
  }

  bool OrganLike(double v) const { return v >= LowOrgan && v <= HighOrgan; }

  /// Where the smoothed profile leaves the organ's band lies inside a clear edge by up to two
  /// sigmas (the band hugs the organ's level, the blur spreads the step), and how far inside
  /// depends on the contrast. A blurred step's edge is where the profile crosses halfway between
  /// the levels on its two sides, whatever the blur and the contrast: the change is moved to
  /// the halfway crossing nearest it within three sigmas. The level beyond is read two sigmas
  /// past the crossing (where a blurred step is within 2% of its far level), which moves the
  /// crossing, so the two are found in turn until they agree (a few rounds).
  double HalfwayEdge(const Vec& origin, const Vec& n, double change) const
  {
    // The profile from three sigmas before the change to five past it, in steps.
    std::vector<double> profile(HalfwayReach + BeyondReach + 1);
    for (int k = -HalfwayReach; k <= BeyondReach; ++k)
    {
      const double t = change + k * Step;
      profile[k + HalfwayReach] =
        ValueAt(Vec{ origin[0] + t * n[0], origin[1] + t * n[1], origin[2] + t * n[2] });
    }
    auto at = [&](int k) { return profile[k + HalfwayReach]; };
    double edge = 0; // steps from the change
    double beyond = at(FarLevel);
    for (int round = 0; round < 4; ++round)
    {
      if (std::abs(beyond - OrganMean) <= Band)
      {
        return change; // no contrast to place an edge by
      }
      const double halfway = 0.5 * (OrganMean + beyond);
      const double sign = beyond > OrganMean ? 1.0 : -1.0;
      double nearest = HUGE_VAL;
      for (int k = -HalfwayReach; k < HalfwayReach; ++k)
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
        at(std::clamp(static_cast<int>(std::lround(edge)) + FarLevel, -HalfwayReach, BeyondReach));
      if (next == beyond)
      {
        break;
      }
      beyond = next;
    }
    return change + edge * Step;
  }

  vtkImageData* CT;
  const ra::seg::Scalar& Smoothed;
  const std::array<int, 3> Lo;
  const int* Extent;
  const double OrganMean, Band, LowOrgan, HighOrgan, Step, Reach;
  const int Samples, HalfwayReach, FarLevel, BeyondReach;
};

/// The flipping-free Laplacian deformation of a closed triangle mesh toward boundary targets
/// (paper §3): each step solves for the positions that balance the targets against a uniform
/// Laplacian's smoothness, then holds back the moves that would turn a triangle over or make
/// one cut through another.
class Deformation
{
public:
  enum class Outcome
  {
    Moved,   ///< the mesh moved clear of flips and intersections
    Stalled, ///< intersections could not be held back: the mesh stays as it was
    Failed   ///< the linear system could not be factorised
  };

  Deformation(vtkPolyData* mesh, double stiffness)
  {
    X.resize(mesh->GetNumberOfPoints());
    for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
    {
      mesh->GetPoint(i, X[i].data());
    }
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    vtkCellArray* polys = mesh->GetPolys();
    for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
    {
      Triangles.push_back({ ids[0], ids[1], ids[2] });
    }
    Nv = static_cast<int>(X.size());
    for (const Triangle& t : Triangles)
    {
      Corners.push_back({ static_cast<int>(t[0]), static_cast<int>(t[1]), static_cast<int>(t[2]) });
    }
    Neighbours.resize(Nv);
    for (const Triangle& t : Triangles)
    {
      for (int a = 0; a < 3; ++a)
      {
        Neighbours[t[a]].insert(static_cast<int>(t[(a + 1) % 3]));
        Neighbours[t[a]].insert(static_cast<int>(t[(a + 2) % 3]));
      }
    }
    // Uniform Laplacian L and the constant part of the normal equations.
    Eigen::SparseMatrix<double> laplacian(Nv, Nv);
    std::vector<Eigen::Triplet<double>> entries;
    for (int i = 0; i < Nv; ++i)
    {
      entries.emplace_back(i, i, 1.0);
      for (int j : Neighbours[i])
      {
        entries.emplace_back(i, j, -1.0 / Neighbours[i].size());
      }
    }
    laplacian.setFromTriplets(entries.begin(), entries.end());
    Smoothness = stiffness * Eigen::SparseMatrix<double>(laplacian.transpose() * laplacian);
  }

  /// One step toward the targets \a search finds; \a meanMove gets the vertices' mean move.
  Outcome Step(const BoundarySearch& search,
    bool first,
    vtkIdType& avoidedFlips,
    int& avoidedIntersections,
    double& meanMove)
  {
    const Eigen::MatrixXd solution = Solve(search, first);
    if (solution.size() == 0)
    {
      return Outcome::Failed;
    }
    std::vector<double> scale(Nv, 1.0);
    std::vector<Vec> moved(Nv);
    auto apply = [&]()
    {
      for (int i = 0; i < Nv; ++i)
      {
        for (int a = 0; a < 3; ++a)
        {
          moved[i][a] = X[i][a] + scale[i] * (solution(i, a) - X[i][a]);
        }
      }
    };
    apply();
    AvoidFlips(scale, moved, apply, avoidedFlips);
    if (!AvoidIntersections(scale, moved, apply, avoidedIntersections))
    {
      return Outcome::Stalled;
    }
    double total = 0;
    for (int i = 0; i < Nv; ++i)
    {
      const Vec d = Sub(moved[i], X[i]);
      total += std::sqrt(Dot(d, d));
    }
    X = moved;
    meanMove = total / Nv;
    return Outcome::Moved;
  }

  std::vector<Vec> X;
  std::vector<Triangle> Triangles;

private:
  /// The positions balancing the boundary targets against smoothness; empty when the system
  /// cannot be factorised.
  Eigen::MatrixXd Solve(const BoundarySearch& search, bool first)
  {
    // Vertex normals (area weighted; the reconstruction is outward oriented).
    std::vector<Vec> normal(Nv, Vec{ 0, 0, 0 });
    for (const Triangle& t : Triangles)
    {
      const Vec n = FaceNormal(X, t);
      for (vtkIdType v : t)
      {
        for (int a = 0; a < 3; ++a)
        {
          normal[v][a] += n[a];
        }
      }
    }
    Eigen::MatrixXd target(Nv, 3);
    Eigen::VectorXd weight(Nv);
    for (int i = 0; i < Nv; ++i)
    {
      Vec y;
      search.Target(X[i], normal[i], y, weight[i]);
      for (int a = 0; a < 3; ++a)
      {
        target(i, a) = y[a];
      }
    }
    Eigen::SparseMatrix<double> system = Smoothness;
    for (int i = 0; i < Nv; ++i)
    {
      system.coeffRef(i, i) += weight[i];
    }
    // The pattern (the mesh's connectivity) never changes: its ordering is computed once.
    if (first)
    {
      Solver.analyzePattern(system);
    }
    Solver.factorize(system);
    if (Solver.info() != Eigen::Success)
    {
      return Eigen::MatrixXd();
    }
    return Solver.solve(weight.asDiagonal() * target);
  }

  /// Holds back the moves of triangles that would turn over or collapse: their corners' moves
  /// halved, round by round, and dropped in the last.
  template<typename Apply>
  void AvoidFlips(std::vector<double>& scale,
    const std::vector<Vec>& moved,
    Apply& apply,
    vtkIdType& avoided) const
  {
    for (int round = 0; round < 12; ++round)
    {
      bool flips = false;
      for (const Triangle& t : Triangles)
      {
        const Vec before = FaceNormal(X, t), after = FaceNormal(moved, t);
        if (Dot(before, after) <= 1e-3 * Dot(before, before))
        {
          flips = true;
          for (vtkIdType v : t)
          {
            scale[v] = round < 11 ? scale[v] / 2 : 0.0;
            ++avoided;
          }
        }
      }
      if (!flips)
      {
        break;
      }
      apply();
    }
  }

  /// Holds back the moves of triangles that would intersect another (their vertices and
  /// neighbours, a ring wider each round) until none does; false when rounds run out.
  template<typename Apply>
  bool AvoidIntersections(std::vector<double>& scale,
    const std::vector<Vec>& moved,
    Apply& apply,
    int& avoided) const
  {
    std::vector<char> intersecting;
    for (int round = 0; round < 6; ++round)
    {
      if (ra::FindIntersectingTriangles(moved, Corners, intersecting) == 0)
      {
        return true;
      }
      ++avoided;
      std::vector<char> frozen(Nv, 0);
      for (std::size_t t = 0; t < Triangles.size(); ++t)
      {
        if (intersecting[t])
        {
          for (vtkIdType v : Triangles[t])
          {
            frozen[v] = 1;
          }
        }
      }
      for (int ring = 0; ring <= round; ++ring)
      {
        std::vector<char> grown = frozen;
        for (int i = 0; i < Nv; ++i)
        {
          if (frozen[i])
          {
            for (int j : Neighbours[i])
            {
              grown[j] = 1;
            }
          }
        }
        frozen.swap(grown);
      }
      for (int i = 0; i < Nv; ++i)
      {
        if (frozen[i])
        {
          scale[i] = 0;
        }
      }
      apply();
    }
    return false;
  }

  int Nv = 0;
  std::vector<std::array<int, 3>> Corners; ///< the triangles', for the intersection search
  std::vector<std::set<int>> Neighbours;
  Eigen::SparseMatrix<double> Smoothness;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> Solver;
};

/// The interior of the closed surface \a x, \a triangles on the CT's grid \a g: the surface in
/// the box's continuous voxel coordinates (direction, origin, spacing and extent undone), filled
/// slice by slice, pasted into the whole grid.
ra::seg::Mask Interior(vtkImageData* ct,
  const std::vector<Vec>& x,
  const std::vector<Triangle>& triangles,
  const ra::seg::Box& box,
  const ra::seg::Grid& g)
{
  using namespace ra::seg;
  const int* extent = ct->GetExtent();
  std::vector<Vec> local(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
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
  return result;
}
} // namespace

vtkRAFlippingFreeDeformationSegmentation::vtkRAFlippingFreeDeformationSegmentation()
{
  this->SmoothingSigma = 2.0;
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
  const Mask start = StartMask(initial);
  if (Count(start) == 0)
  {
    vtkErrorMacro("Cannot segment: the initial segmentation is empty.");
    return 0;
  }
  const std::string problem = CheckStart(ct, start);
  if (!problem.empty())
  {
    vtkErrorMacro("Cannot segment: " << problem << ".");
    return 0;
  }
  const Grid& g = start.G;
  const double voxel = *std::max_element(g.Spacing.begin(), g.Spacing.end());
  const double smallest = *std::min_element(g.Spacing.begin(), g.Spacing.end());
  const double edge = this->TargetEdgeLength > 0 ? this->TargetEdgeLength : 2 * voxel;
  const double reach = this->SearchDistance > 0 ? this->SearchDistance : 2 * voxel;

  // The work happens in the box of the start grown by how far the surface can travel: the
  // rest of the scan is never sampled (profiles that leave the box see its border).
  const Box box =
    Grown(BoundingBox(start), 4 * reach + 3 * this->SmoothingSigma + edge + 2 * voxel, g);
  const Scalar smoothed = Smooth(FromImage(ct, &box), this->SmoothingSigma);
  // The organ's intensity model, clipped to the window.
  std::tie(this->OrganMean, this->OrganStandardDeviation) =
    OrganIntensity(smoothed, Crop(start, box), voxel);
  const double band = this->IntensityTolerance * this->OrganStandardDeviation;
  const double lowOrgan = std::max(this->LowerIntensity, this->OrganMean - band);
  const double highOrgan = std::min(this->UpperIntensity, this->OrganMean + band);
  this->UpdateProgress(0.05);

  const vtkSmartPointer<vtkPolyData> mesh = InitialSurface(initial, start, edge);
  if (!mesh)
  {
    vtkErrorMacro("Cannot segment: no surface could be built from the initial segmentation.");
    return 0;
  }
  this->UpdateProgress(0.15);

  const BoundarySearch search(ct,
    smoothed,
    box,
    this->OrganMean,
    band,
    lowOrgan,
    highOrgan,
    smallest / 2,
    reach,
    this->SmoothingSigma);
  Deformation deformation(mesh, this->Stiffness);
  for (int iteration = 0; iteration < this->MaximumIterations; ++iteration)
  {
    double meanMove = 0;
    const Deformation::Outcome outcome = deformation.Step(
      search, iteration == 0, this->AvoidedFlips, this->AvoidedIntersections, meanMove);
    if (outcome == Deformation::Outcome::Failed)
    {
      vtkErrorMacro("The deformation's linear system could not be factorised.");
      return 0;
    }
    if (outcome == Deformation::Outcome::Stalled)
    {
      break;
    }
    this->Iterations = iteration + 1;
    this->UpdateProgress(0.15 + 0.75 * (iteration + 1) / this->MaximumIterations);
    if (meanMove < smallest / 20)
    {
      break;
    }
  }
  surfaceOut->ShallowCopy(MakePolyData(deformation.X, deformation.Triangles));

  Mask result = Interior(ct, deformation.X, deformation.Triangles, box, g);
  // The surface follows the boundary of the smoothed image and is itself smooth: the voxels the
  // organ half fills at its edge are decided on the CT's own values.
  AddPartialVolumeBoundary(
    ct, result, static_cast<float>(this->LowerIntensity), static_cast<float>(this->UpperIntensity));
  // Where the surface runs thinner than two voxels (a finger along a vessel, a fold), its
  // interior on the grid breaks into specks and one-voxel strands: they are not organ a voxel
  // grid can show, and their contours make the §4 reconstruction fold like a knife.
  result = LargestComponent(OpenByOneVoxel(result));
  this->SegmentedVolume = Count(result) * g.VoxelVolume() / 1000.0;
  ToImage(result, ct, labelsOut);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkRAFlippingFreeDeformationSegmentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetEdgeLength: " << this->TargetEdgeLength << "\n";
  os << indent << "SearchDistance: " << this->SearchDistance << "\n";
  os << indent << "IntensityTolerance: " << this->IntensityTolerance << "\n";
  os << indent << "Stiffness: " << this->Stiffness << "\n";
  os << indent << "MaximumIterations: " << this->MaximumIterations << "\n";
  os << indent << "Iterations: " << this->Iterations << "\n";
  os << indent << "AvoidedFlips: " << this->AvoidedFlips << "\n";
  os << indent << "AvoidedIntersections: " << this->AvoidedIntersections << "\n";
  os << indent << "OrganMean: " << this->OrganMean << "\n";
  os << indent << "OrganStandardDeviation: " << this->OrganStandardDeviation << "\n";
}
