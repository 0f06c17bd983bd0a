// vtkRAPlanarContoursToSurface on synthetic stacks whose answer is known: tubes (holes), branching,
// appearing and vanishing contours, crossing and identical contours, uneven and single slices,
// oblique planes, and the bad inputs.
#include "RAContourChecks.h"
#include "RASurfaceChecks.h"

#include "vtkRASlicePairTriangulator.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkOBBTree.h"
#include "vtkPoints.h"

namespace
{
using Shape = std::vector<std::array<double, 2>>;

Shape Circle(double cx, double cy, double r, int n = 48, bool clockwise = false)
{
  Shape s;
  for (int i = 0; i < n; ++i)
  {
    const double a = 2 * M_PI * i / n * (clockwise ? -1 : 1);
    s.push_back({ cx + r * std::cos(a), cy + r * std::sin(a) });
  }
  return s;
}

/// A stack of slices; each slice a list of loops, at the given heights along \a normal.
vtkSmartPointer<vtkPolyData> Stack(const std::vector<std::vector<Shape>>& slices,
  const std::vector<double>& heights,
  const double normal[3] = nullptr)
{
  double n[3] = { 0, 0, 1 }, u[3] = { 1, 0, 0 }, v[3] = { 0, 1, 0 };
  if (normal)
  {
    std::copy(normal, normal + 3, n);
    vtkMath::Normalize(n);
    vtkMath::Perpendiculars(n, u, v, 0.0);
  }
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  for (size_t s = 0; s < slices.size(); ++s)
  {
    for (const Shape& loop : slices[s])
    {
      const vtkIdType first = points->GetNumberOfPoints();
      lines->InsertNextCell(static_cast<vtkIdType>(loop.size() + 1));
      for (const auto& p : loop)
      {
        double x[3];
        for (int k = 0; k < 3; ++k)
        {
          x[k] = p[0] * u[k] + p[1] * v[k] + heights[s] * n[k];
        }
        lines->InsertCellPoint(points->InsertNextPoint(x));
      }
      lines->InsertCellPoint(first);
    }
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetLines(lines);
  if (normal)
  {
    vtkNew<vtkDoubleArray> na;
    na->SetName("SliceNormal");
    na->SetNumberOfComponents(3);
    na->InsertNextTuple(n);
    pd->GetFieldData()->AddArray(na);
  }
  return pd;
}

/// A closed polyline through \a corners (counter-clockwise), a vertex every \a step or less.
Shape Polygon(const Shape& corners, double step = 1.0)
{
  Shape s;
  for (size_t i = 0; i < corners.size(); ++i)
  {
    const auto &a = corners[i], &b = corners[(i + 1) % corners.size()];
    const int n =
      std::max(1, static_cast<int>(std::ceil(std::hypot(b[0] - a[0], b[1] - a[1]) / step)));
    for (int k = 0; k < n; ++k)
    {
      const double t = static_cast<double>(k) / n;
      s.push_back({ a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]) });
    }
  }
  return s;
}

std::vector<double> Heights(int n, double gap = 3.0)
{
  std::vector<double> h;
  for (int i = 0; i < n; ++i)
  {
    h.push_back(i * gap);
  }
  return h;
}
} // namespace

TEST(PlanarContoursToSurface, CylinderIsClosedAndKeepsItsCrossSections)
{
  std::vector<std::vector<Shape>> slices(6, { Circle(0, 0, 20) });
  auto r = ratest::Reconstruct(Stack(slices, Heights(6)), 2.0);
  ASSERT_TRUE(r.Errors.empty()) << r.Errors[0];
  ratest::ExpectValidClosedSurface(r.Surface, "cylinder", 0);
  // Every re-spaced contour vertex is a mesh vertex: each slice height carries a full ring.
  for (double h : Heights(6))
  {
    int onSlice = 0;
    for (vtkIdType p = 0; p < r.Surface->GetNumberOfPoints(); ++p)
    {
      onSlice += std::fabs(r.Surface->GetPoint(p)[2] - h) < 1e-9;
    }
    EXPECT_GE(onSlice, static_cast<int>(2 * M_PI * 20 / 2.0) - 1) << "height " << h;
  }
  // Domed caps stay within half a gap of the end slices.
  double bounds[6];
  r.Surface->GetBounds(bounds);
  EXPECT_NEAR(bounds[4], -1.5, 0.05);
  EXPECT_NEAR(bounds[5], 15.0 + 1.5, 0.05);
}

TEST(PlanarContoursToSurface, ArmOfOneSliceRisesAsACapRim)
{
  // The middle slice's contour has an arm 2.5 mm wide and 12 mm long that neither neighbour has:
  // in both slice pairs it is a strip of one slice's region whose other boundary (the square's,
  // at the arm's root) lies up to 12 mm away. Interpolated between the two boundaries alone, the
  // strip stayed within 0.25 mm of its slice on either side: a wafer about 0.45 mm thick at the
  // arm's middle, which no remesh can follow. It rises as a cap's rim does instead (half the gap
  // at half the gap from its edge): a plate close to the gap's thickness.
  const Shape square = Polygon({ { -20, -20 }, { 20, -20 }, { 20, 20 }, { -20, 20 } });
  const Shape withArm = Polygon({ { -20, -20 },
                                  { 20, -20 },
                                  { 20, -1.25 },
                                  { 32, -1.25 },
                                  { 32, 1.25 },
                                  { 20, 1.25 },
                                  { 20, 20 },
                                  { -20, 20 } },
    0.5);
  const double gap = 1.5;
  auto r =
    ratest::Reconstruct(Stack({ { square }, { withArm }, { square } }, Heights(3, gap)), 0.5);
  ASSERT_TRUE(r.Errors.empty()) << r.Errors[0];
  ratest::ExpectValidClosedSurface(r.Surface, "square with an arm", 0);
  vtkNew<vtkOBBTree> tree;
  tree->SetDataSet(r.Surface);
  tree->BuildLocator();
  vtkNew<vtkPoints> hits;
  for (double x : { 24.0, 27.0, 30.0 })
  {
    const double from[3] = { x, 0.0, -5.0 }, to[3] = { x, 0.0, 8.0 };
    tree->IntersectWithLine(from, to, hits, nullptr);
    ASSERT_EQ(hits->GetNumberOfPoints(), 2) << "x " << x;
    const double thickness = std::abs(hits->GetPoint(1)[2] - hits->GetPoint(0)[2]);
    EXPECT_GE(thickness, 0.7 * gap) << "x " << x;
    EXPECT_LE(thickness, gap + 1e-9) << "x " << x;
    std::cout << "arm thickness at x = " << x << ": " << thickness << " mm\n";
  }
}

TEST(PlanarContoursToSurface, TubeWithHoleHasGenusOne)
{
  std::vector<std::vector<Shape>> slices(5, { Circle(0, 0, 20), Circle(0, 0, 8, 24) });
  auto r = ratest::Reconstruct(Stack(slices, Heights(5)), 2.0);
  ASSERT_TRUE(r.Errors.empty());
  ratest::ExpectValidClosedSurface(r.Surface, "tube", 1);
}

TEST(PlanarContoursToSurface, BranchingOneAboveTwo)
{
  std::vector<std::vector<Shape>> slices = { { Circle(-12, 0, 8), Circle(12, 0, 8) },
    { Circle(-11, 0, 9), Circle(11, 0, 9) },
    { Circle(0, 0, 22) },
    { Circle(0, 0, 20) } };
  auto r = ratest::Reconstruct(Stack(slices, Heights(4)), 1.5);
  ASSERT_TRUE(r.Errors.empty());
  ratest::ExpectValidClosedSurface(r.Surface, "branching", 0);
  // And the reverse: two above one, with a contour that vanishes mid-stack.
  std::vector<std::vector<Shape>> reverse = { { Circle(0, 0, 20) },
    { Circle(-11, 0, 9), Circle(11, 0, 9), Circle(0, 25, 3) },
    { Circle(-12, 0, 8), Circle(12, 0, 8) } };
  auto r2 = ratest::Reconstruct(Stack(reverse, Heights(3)), 1.5);
  ASSERT_TRUE(r2.Errors.empty());
  ratest::ExpectValidClosedSurface(r2.Surface, "reverse branching", 0);
}

TEST(PlanarContoursToSurface, CrossingAndIdenticalContours)
{
  // Shifted circles cross in xy; identical ones give vertical walls; a square shares edges.
  Shape square = {
    { -10, -10 }, { 0, -10 }, { 10, -10 }, { 10, 0 }, { 10, 10 }, { 0, 10 }, { -10, 10 }, { -10, 0 }
  };
  std::vector<std::vector<Shape>> slices = { { Circle(0, 0, 15) },
    { Circle(6, 3, 15) },
    { Circle(6, 3, 15) },
    { square },
    { square },
    { Circle(0, 0, 9) } };
  auto r = ratest::Reconstruct(Stack(slices, Heights(6)), 2.0);
  ASSERT_TRUE(r.Errors.empty()) << r.Errors[0];
  ratest::ExpectValidClosedSurface(r.Surface, "crossing", 0);
}

TEST(PlanarContoursToSurface, UnevenGapsSingleSliceAndObliquePlanes)
{
  std::vector<std::vector<Shape>> slices(4, { Circle(0, 0, 10) });
  auto uneven = ratest::Reconstruct(Stack(slices, { 0.0, 1.0, 4.5, 5.0 }), 1.0);
  ASSERT_TRUE(uneven.Errors.empty());
  ratest::ExpectValidClosedSurface(uneven.Surface, "uneven gaps", 0);

  auto slab = ratest::Reconstruct(Stack({ { Circle(0, 0, 10) } }, { 7.0 }), 1.0);
  ASSERT_TRUE(slab.Errors.empty());
  ratest::ExpectValidClosedSurface(slab.Surface, "single slice: a thin closed slab", 0);

  const double oblique[3] = { 0.3, -0.2, 0.93 };
  auto tilted = ratest::Reconstruct(
    Stack({ { Circle(0, 0, 10) }, { Circle(2, 1, 12) }, { Circle(1, 0, 6) } }, Heights(3), oblique),
    1.0);
  ASSERT_TRUE(tilted.Errors.empty());
  ratest::ExpectValidClosedSurface(tilted.Surface, "oblique slices", 0);
}

/// \a contours with the slice grid's index of each contour (first + step per slice of \a slices).
vtkSmartPointer<vtkPolyData> Indexed(vtkPolyData* contours,
  const std::vector<std::vector<Shape>>& slices,
  const std::vector<int>& indices)
{
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName("SliceIndex");
  for (size_t s = 0; s < slices.size(); ++s)
  {
    for (size_t k = 0; k < slices[s].size(); ++k)
    {
      a->InsertNextValue(indices[s]);
    }
  }
  contours->GetCellData()->AddArray(a);
  return contours;
}

TEST(PlanarContoursToSurface, EmptySlicesBetweenPartsAreNotBridged)
{
  // A label in two parts, slices 0-4 and 9-12 of its grid (3 mm apart), the upper part off to
  // one side: with the grid's indices, the lower part is capped above slice 4 and the upper
  // below slice 9, half a step beyond each, where a surface joining slices 4 and 9 would cross
  // the empty slices between them.
  std::vector<std::vector<Shape>> slices;
  std::vector<double> heights;
  std::vector<int> indices;
  for (int k : { 0, 1, 2, 3, 4, 9, 10, 11, 12 })
  {
    slices.push_back({ Circle(k < 9 ? 0 : 12, 0, 8) });
    heights.push_back(3.0 * k);
    indices.push_back(k);
  }
  for (int direction : { 1, -1 })
  {
    // The grid's index may run against the slices' normal (a scan stored head first).
    std::vector<int> along;
    for (int k : indices)
    {
      along.push_back(direction * k + 100);
    }
    auto r = ratest::Reconstruct(Indexed(Stack(slices, heights), slices, along), 1.0);
    ASSERT_TRUE(r.Errors.empty()) << r.Errors[0];
    ratest::ExpectValidClosedSurface(r.Surface, "two parts", 0);
    vtkNew<vtkRAMeshQuality> quality;
    quality->SetInputData(r.Surface);
    quality->Update();
    EXPECT_EQ(quality->GetNumberOfComponents(), 2) << "direction " << direction;
    double bounds[6];
    for (vtkIdType p = 0; p < r.Surface->GetNumberOfPoints(); ++p)
    {
      const double z = r.Surface->GetPoint(p)[2];
      EXPECT_FALSE(z > 12.0 + 1.5 + 1e-9 && z < 27.0 - 1.5 - 1e-9)
        << "a vertex at " << z << " mm, between the parts";
    }
    r.Surface->GetBounds(bounds);
    EXPECT_NEAR(bounds[4], -1.5, 0.2) << "the bottom cap rises half a step";
  }
  // Without the grid's indices the slices are taken as consecutive (contours drawn by hand
  // need not sit on every slice of a scan), and so are slices whose contours give one index:
  // one part.
  const std::vector<int> same(indices.size(), 7);
  const std::vector<vtkSmartPointer<vtkPolyData>> unindexed = { Stack(slices, heights),
    Indexed(Stack(slices, heights), slices, same) };
  for (vtkPolyData* contours : unindexed)
  {
    auto r = ratest::Reconstruct(contours, 1.0);
    ASSERT_TRUE(r.Errors.empty()) << r.Errors[0];
    vtkNew<vtkRAMeshQuality> quality;
    quality->SetInputData(r.Surface);
    quality->Update();
    EXPECT_EQ(quality->GetNumberOfComponents(), 1);
  }
}

TEST(PlanarContoursToSurface, RepairsClinicalDefects)
{
  // Each defect clinicians' contours carry, on the middle slice of five circles: repaired with a
  // warning naming the slice, and the surface sound and about the clean stack's volume.
  const Shape circle = Circle(0, 0, 10);
  auto volumeOf = [](vtkPolyData* surface)
  {
    vtkNew<vtkRAMeshQuality> q;
    q->SetInputData(surface);
    q->Update();
    return q->GetVolume();
  };
  auto clean = ratest::Reconstruct(
    Stack({ { circle }, { circle }, { circle }, { circle }, { circle } }, Heights(5)), 1.0);
  ASSERT_TRUE(clean.Errors.empty());
  const double cleanVolume = volumeOf(clean.Surface);

  // A curl: the outline loops out and crosses its own last edge, about a millimetre across.
  Shape twist = circle;
  {
    const auto& p = circle[10];
    const auto& q = circle[11];
    const double t[2] = { q[0] - p[0], q[1] - p[1] };
    const double length = std::hypot(t[0], t[1]);
    const double tx = t[0] / length, ty = t[1] / length, nx = ty, ny = -tx; // outward
    twist.insert(twist.begin() + 11,
      { { p[0] + 1.5 * length * tx + 0.7 * nx, p[1] + 1.5 * length * ty + 0.7 * ny },
        { p[0] + 0.5 * length * tx + 0.7 * nx, p[1] + 0.5 * length * ty + 0.7 * ny } });
  }
  Shape spike = circle; // out past the outline and back across it
  spike.insert(spike.begin() + 5, { { 14, 6 }, { 7, 2 }, { 12.5, 3 } });
  Shape twice = circle; // the outline traced round twice
  twice.insert(twice.end(), circle.begin(), circle.end());
  Shape eight = { { -10, -5 }, { 10, 5 }, { 10, -5 }, { -10, 5 } }; // a bow-tie as big as the slice
  struct Case
  {
    const char* Name;
    std::vector<Shape> Middle;
    double MinimumRatio, MaximumRatio; // volume against the clean stack
    int Genus = 0;
  };
  const std::vector<Case> cases = {
    { "self-crossing twist", { twist }, 0.97, 1.03 },
    { "spike folding back across the outline", { spike }, 0.97, 1.06 },
    { "loop traced twice", { twice }, 0.97, 1.03 },
    { "two identical loops", { circle, circle }, 0.97, 1.03 },
    { "two partly overlapping loops", { Circle(-3, 0, 10), Circle(3, 0, 10) }, 1.02, 1.25 },
    // Two lobes meeting at a point, pulled apart: circles above and below join them, a handle.
    { "figure of eight", { eight }, 0.7, 1.0, 1 },
  };
  for (const Case& c : cases)
  {
    auto r = ratest::Reconstruct(
      Stack({ { circle }, { circle }, c.Middle, { circle }, { circle } }, Heights(5)), 1.0);
    ASSERT_TRUE(r.Errors.empty()) << c.Name << ": " << r.Errors[0];
    ASSERT_FALSE(r.Warnings.empty()) << c.Name;
    EXPECT_NE(r.Warnings[0].find("contours repaired on 1 slices (at 6 mm"), std::string::npos)
      << c.Name << ": " << r.Warnings[0];
    ratest::ExpectValidClosedSurface(r.Surface, c.Name, c.Genus);
    const double ratio = volumeOf(r.Surface) / cleanVolume;
    EXPECT_GE(ratio, c.MinimumRatio) << c.Name;
    EXPECT_LE(ratio, c.MaximumRatio) << c.Name;
    vtkDataArray* repairs = r.Surface->GetFieldData()->GetArray("ContourRepairs");
    ASSERT_NE(repairs, nullptr) << c.Name;
    EXPECT_GE(repairs->GetComponent(0, 0), 1) << c.Name;
  }
  // Clean contours carry no repair record (their output is what it always was).
  EXPECT_EQ(clean.Surface->GetFieldData()->GetArray("ContourRepairs"), nullptr);
}

TEST(PlanarContoursToSurface, BadInputs)
{
  // Two points: skipped with a warning; the rest still reconstructs.
  auto few = ratest::Reconstruct(
    Stack({ { Circle(0, 0, 10) }, { Circle(0, 0, 10), { { 1, 1 }, { 2, 2 } } } }, Heights(2)), 1.0);
  ASSERT_TRUE(few.Errors.empty());
  ASSERT_FALSE(few.Warnings.empty());
  EXPECT_NE(few.Warnings[0].find("fewer than 3 points"), std::string::npos);
  ratest::ExpectValidClosedSurface(few.Surface, "after skipping a 2-point contour", 0);

  // Nothing at all.
  vtkNew<vtkPolyData> empty;
  auto none = ratest::Reconstruct(empty);
  ASSERT_FALSE(none.Errors.empty());
  EXPECT_NE(none.Errors[0].find("no contours"), std::string::npos);

  // Contours touching along an edge on one slice: united into one.
  Shape left = { { -10, 0 }, { 0, -5 }, { 0, 5 } }, right = { { 0, -5 }, { 10, 0 }, { 0, 5 } };
  auto touching = ratest::Reconstruct(Stack({ { left, right } }, { 0.0 }), 1.0);
  ASSERT_TRUE(touching.Errors.empty()) << touching.Errors[0];
  ASSERT_FALSE(touching.Warnings.empty());
  EXPECT_NE(touching.Warnings[0].find("contours repaired"), std::string::npos)
    << touching.Warnings[0];
  ratest::ExpectValidClosedSurface(touching.Surface, "touching contours, united", 0);
}

TEST(PlanarContoursToSurface, ProximityMatchingVotesAndScores)
{
  // §4.2 on two loops: coincident points match; far, or opposite in direction, do not.
  vtkRAContourStack::Loop a, near, far, reversed;
  for (const auto& p : Circle(0, 0, 20, 64))
  {
    a.Points.push_back(p);
    near.Points.push_back({ p[0] * 1.0005, p[1] * 1.0005 });
    far.Points.push_back({ p[0] * 1.5, p[1] * 1.5 });
  }
  reversed.Points.assign(near.Points.rbegin(), near.Points.rend());
  vtkRASlicePairTriangulator::Matching m;
  m.DistanceThreshold = 3 * 2.0; // T_dist = 3 P_spacing, P_spacing ~ 2 mm here
  auto count = [&](const vtkRAContourStack::Loop& upper)
  {
    std::vector<std::vector<char>> lowerMatched, upperMatched;
    vtkRASlicePairTriangulator::MatchPoints({ a }, { upper }, m, lowerMatched, upperMatched);
    return std::count(lowerMatched[0].begin(), lowerMatched[0].end(), 1);
  };
  EXPECT_EQ(count(near), 64);
  EXPECT_EQ(count(far), 0);
  EXPECT_EQ(count(reversed), 0) << "only consistently oriented portions match";
  m.MinimumScore = 1e6;
  EXPECT_EQ(count(near), 0) << "S_min";
}

TEST(PlanarContoursToSurface, ThinSlicesShareTheirCommonOutline)
{
  // Half a millimetre apart, each slice's outline is its neighbour's on the left (a half circle)
  // and a little wider on the right, as thin slices through an organ are. Where outlines
  // coincide their vertices must too: vertices out of step would cross the neighbour's outline
  // once an edge, and every crossing would add a vertex to both slices.
  const double spacing = 1.0, radius = 20.0;
  const int n = 40;
  std::vector<std::vector<Shape>> slices;
  for (int s = 0; s < n; ++s)
  {
    Shape d;
    for (int i = 0; i < 400; ++i)
    {
      const double a = 2 * M_PI * i / 400, c = std::cos(a);
      d.push_back({ c * (c > 0 ? radius + 0.37 * s : radius), radius * std::sin(a) });
    }
    slices.push_back({ d });
  }
  const std::vector<double> heights = Heights(n, 0.5);
  auto r = ratest::Reconstruct(Stack(slices, heights), spacing);
  ASSERT_TRUE(r.Errors.empty()) << r.Errors[0];
  ratest::ExpectValidClosedSurface(r.Surface, "thin slices", 0);
  // About one vertex a P_spacing of outline on every slice, as re-spacing leaves them.
  for (int s = 0; s < n; ++s)
  {
    int onSlice = 0;
    for (vtkIdType p = 0; p < r.Surface->GetNumberOfPoints(); ++p)
    {
      onSlice += std::fabs(r.Surface->GetPoint(p)[2] - heights[s]) < 1e-9;
    }
    const double perimeter = M_PI * radius + M_PI * (radius + radius + 0.37 * s) / 2;
    EXPECT_LE(onSlice, 1.15 * perimeter / spacing) << "slice " << s;
    EXPECT_GE(onSlice, 0.85 * perimeter / spacing) << "slice " << s;
  }
}

TEST(PlanarContoursToSurface, AdvancingRuleStitchesMatchedRegions)
{
  // Nearly identical contours cross many times: thin matched slivers, stitched by §4.3's rule.
  std::vector<std::vector<Shape>> slices;
  for (int s = 0; s < 4; ++s)
  {
    Shape wobbly;
    for (int i = 0; i < 90; ++i)
    {
      const double t = 2 * M_PI * i / 90, r = 20 + 0.02 * std::sin(7 * t + s);
      wobbly.push_back({ r * std::cos(t), r * std::sin(t) });
    }
    slices.push_back({ wobbly });
  }
  vtkNew<vtkRAPlanarContoursToSurface> on, off;
  for (vtkRAPlanarContoursToSurface* f : { on.Get(), off.Get() })
  {
    f->SetInputData(Stack(slices, Heights(4)));
    f->SetPointSpacing(1.4);
  }
  off->AdvancingRuleOff();
  on->Update();
  off->Update();
  EXPECT_GT(on->GetStitchedRegions(), 0);
  EXPECT_EQ(off->GetStitchedRegions(), 0);
  ratest::ExpectValidClosedSurface(on->GetOutput(), "stitched", 0);
  ratest::ExpectValidClosedSurface(off->GetOutput(), "not stitched", 0);
}

TEST(PlanarContoursToSurface, ContactAtASharpTipIsSharedOnce)
{
  // A vertex of the other slice one lattice pitch below a sharp tip lies within half a pitch of
  // both edges at the tip, so it is inserted into both: the loop would run x, tip, x. The tip
  // (a pitch from x) gives way to x, which the loop then visits once.
  const double pitch = 3e-5;
  const vtkRAContourStack::Point2 tip{ 0, 0 }, x{ 0, -pitch };
  vtkRAContourStack::Loop loop;
  loop.Points = { tip, { -0.5, -2.7 }, { 0.5, -2.7 } };
  const double t = pitch / 2.7;
  std::vector<vtkRAContourStack::Loop> loops{ loop };
  vtkRASlicePairTriangulator::ApplyInsertions(loops, { { 0, 0, t, x }, { 0, 2, 1 - t, x } });
  ASSERT_EQ(loops.size(), 1u);
  const auto& p = loops[0].Points;
  EXPECT_EQ(std::count(p.begin(), p.end(), x), 1);
  EXPECT_EQ(std::count(p.begin(), p.end(), tip), 0);
  EXPECT_EQ(p.size(), 3u);
}
