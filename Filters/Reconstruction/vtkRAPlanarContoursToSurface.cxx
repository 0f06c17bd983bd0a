#include "vtkRAPlanarContoursToSurface.h"

#include "vtkRAContourStack.h"
#include "vtkRASlicePairTriangulator.h"

#include "vtkCellArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <numeric>
#include <sstream>

namespace
{
/// Steiner points sorted by position and triangles by their corners: CGAL's constraint hierarchy
/// iterates in vertex-address order, which changes from run to run, and the same input must give
/// the same mesh, vertex for vertex.
void CanonicalOrder(vtkRASlicePairTriangulator::Result& r)
{
  std::vector<int> order(r.Steiner.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return r.Steiner[a] < r.Steiner[b]; });
  std::vector<int> rank(order.size());
  std::vector<std::array<double, 3>> steiner(order.size());
  for (size_t i = 0; i < order.size(); ++i)
  {
    rank[order[i]] = static_cast<int>(i);
    steiner[i] = r.Steiner[order[i]];
  }
  r.Steiner = std::move(steiner);
  for (auto& t : r.Triangles)
  {
    for (int& v : t)
    {
      if (v < 0)
      {
        v = -(rank[-v - 1] + 1);
      }
    }
    // Start at the smallest id; the orientation is kept.
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
  }
  std::sort(r.Triangles.begin(), r.Triangles.end());
}

/// Meeting points of adjacent slices become vertices of both contours. Inserting them moves
/// edges by rounding errors, which can create new contacts with the other neighbour: repeated
/// until none is left. All vertices lie on a lattice of pitch \a tolerance (see
/// vtkRAContourStack::Prepare), so distinct points are at least this far apart and
/// near-degenerate contacts become exact ones. Whether the contacts settled.
bool SettleContacts(vtkRAContourStack& stack, double tolerance)
{
  std::vector<vtkRAContourStack::Slice>& slices = stack.Slices;
  const int n = static_cast<int>(slices.size());
  // Slices with empty slices between them do not meet.
  auto findContacts = [&](int i,
                        std::vector<vtkRASlicePairTriangulator::Insertion>& lower,
                        std::vector<vtkRASlicePairTriangulator::Insertion>& upper)
  {
    if (stack.Adjacent(i, i + 1))
    {
      vtkRASlicePairTriangulator::FindContacts(
        slices[i].Loops, slices[i + 1].Loops, tolerance, lower, upper);
    }
  };
  // A contact inserted into one slice can lie on an edge of its other neighbour (contours drawn on
  // one pixel grid share lines across many slices), so contacts propagate along the stack.
  // Alternating upward and downward sweeps, each applying what it finds at once, carry them
  // through the whole stack in a few sweeps.
  std::vector<char> dirty(std::max(0, n - 1), 0);
  {
    // The first look at every pair is independent: in parallel.
    std::vector<std::vector<vtkRASlicePairTriangulator::Insertion>> lower(n), upper(n);
    vtkSMPTools::For(0,
      std::max(0, n - 1),
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType i = begin; i < end; ++i)
        {
          findContacts(static_cast<int>(i), lower[i], upper[i]);
        }
      });
    for (int i = 0; i < n; ++i)
    {
      std::vector<vtkRASlicePairTriangulator::Insertion> all = lower[i];
      if (i > 0)
      {
        all.insert(all.end(), upper[i - 1].begin(), upper[i - 1].end());
      }
      if (!all.empty())
      {
        vtkRASlicePairTriangulator::ApplyInsertions(slices[i].Loops, all);
        for (int p : { i - 1, i })
        {
          if (p >= 0 && p + 1 < n)
          {
            dirty[p] = 1;
          }
        }
      }
    }
  }
  // Then the sweeps. The stack is cut into blocks of pairs that share no slice, swept in
  // parallel, each on its own; the pairs between blocks are settled after them.
  const int pairs = n - 1;
  // A fixed number of blocks (not one per thread) keeps the result the same on every machine:
  // blocks do not interact while they sweep.
  const int blocks = std::max(1, std::min(4, pairs / 16));
  std::vector<int> first(blocks), last(blocks); // pairs [first, last) of each block
  for (int b = 0; b < blocks; ++b)
  {
    first[b] = b * pairs / blocks;
    last[b] = (b + 1) * pairs / blocks - (b + 1 < blocks ? 1 : 0); // pair last[b]: a boundary
  }
  // Settles pair i; a changed slice makes its other pair dirty, or reports it through \a below
  // / \a above when that pair is outside [lo, hi).
  auto settle = [&](int i, int lo, int hi, char& below, char& above)
  {
    for (int guard = 0; dirty[i] && guard < 64; ++guard)
    {
      std::vector<vtkRASlicePairTriangulator::Insertion> lower, upper;
      findContacts(i, lower, upper);
      dirty[i] = !lower.empty() || !upper.empty();
      if (!lower.empty())
      {
        vtkRASlicePairTriangulator::ApplyInsertions(slices[i].Loops, lower);
        (i - 1 >= lo ? dirty[i - 1] : below) = 1;
      }
      if (!upper.empty())
      {
        vtkRASlicePairTriangulator::ApplyInsertions(slices[i + 1].Loops, upper);
        (i + 1 < hi ? dirty[i + 1] : above) = 1;
      }
    }
  };
  bool settled = std::none_of(dirty.begin(), dirty.end(), [](char d) { return d != 0; });
  for (int sweep = 0; sweep < 64 && !settled; ++sweep)
  {
    std::vector<char> below(blocks, 0), above(blocks, 0);
    vtkSMPTools::For(0,
      blocks,
      [&](vtkIdType b0, vtkIdType b1)
      {
        for (vtkIdType b = b0; b < b1; ++b)
        {
          const int count = last[b] - first[b];
          for (int k = 0; k < count; ++k)
          {
            const int i = sweep % 2 == 0 ? first[b] + k : last[b] - 1 - k;
            settle(i, first[b], last[b], below[b], above[b]);
          }
        }
      });
    for (int b = 0; b < blocks; ++b)
    {
      if (below[b] && first[b] > 0)
      {
        dirty[first[b] - 1] = 1;
      }
      if (above[b] && last[b] < pairs)
      {
        dirty[last[b]] = 1;
      }
    }
    for (int b = 0; b + 1 < blocks; ++b)
    {
      char unusedBelow = 0, unusedAbove = 0;
      settle(last[b], 0, pairs, unusedBelow, unusedAbove);
    }
    settled = std::none_of(dirty.begin(), dirty.end(), [](char d) { return d != 0; });
  }
  return settled;
}

/// \a more appended to \a result (its Steiner points numbered after the result's).
void Append(vtkRASlicePairTriangulator::Result& result,
  const vtkRASlicePairTriangulator::Result& more)
{
  const int base = static_cast<int>(result.Steiner.size());
  result.Steiner.insert(result.Steiner.end(), more.Steiner.begin(), more.Steiner.end());
  for (std::array<int, 3> t : more.Triangles)
  {
    for (int& v : t)
    {
      v = v >= 0 ? v : v - base;
    }
    result.Triangles.push_back(t);
  }
  result.StitchedRegions += more.StitchedRegions;
  result.OtherRegions += more.OtherRegions;
}

/// The meshes between each pair of neighbouring slices (pair p joins slice p-1 below and slice
/// p; pairs 0 and n are the caps, a single slice's \a single thick), on every core. Where
/// empty slices lie between two slices, each is capped a grid step beyond itself instead. False
/// with where and why a pair failed.
bool TriangulatePairs(const vtkRAContourStack& stack,
  double spacing,
  double single,
  const vtkRASlicePairTriangulator::Matching& matching,
  std::vector<vtkRASlicePairTriangulator::Result>& results,
  std::string& where,
  std::string& error)
{
  const std::vector<vtkRAContourStack::Slice>& slices = stack.Slices;
  const int n = static_cast<int>(slices.size());
  // The grid step at the bottom and the top of the stack, for their caps.
  const double stepBelow = n > 1 ? stack.Step(0, 1) : single;
  const double stepAbove = n > 1 ? stack.Step(n - 2, n - 1) : single;
  const std::vector<vtkRAContourStack::Loop> none;
  results.assign(n + 1, vtkRASlicePairTriangulator::Result());
  std::vector<std::string> errors(n + 1);
  std::vector<char> ok(n + 1, 1);
  vtkSMPTools::For(0,
    n + 1,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType p = begin; p < end; ++p)
      {
        const auto& lower = p > 0 ? slices[p - 1].Loops : none;
        const auto& upper = p < n ? slices[p].Loops : none;
        const double zLower = p > 0 ? slices[p - 1].Height : slices[0].Height - stepBelow;
        const double zUpper = p < n ? slices[p].Height : slices[n - 1].Height + stepAbove;
        if (p == 0 || p == n || stack.Adjacent(p - 1, p))
        {
          ok[p] = vtkRASlicePairTriangulator::Triangulate(
            lower, zLower, upper, zUpper, spacing, matching, results[p], errors[p]);
          continue;
        }
        const double step = stack.Step(p - 1, p);
        vtkRASlicePairTriangulator::Result top;
        ok[p] = vtkRASlicePairTriangulator::Triangulate(
                  lower, zLower, none, zLower + step, spacing, matching, results[p], errors[p]) &&
          vtkRASlicePairTriangulator::Triangulate(
            none, zUpper - step, upper, zUpper, spacing, matching, top, errors[p]);
        Append(results[p], top);
      }
    });
  for (int p = 0; p <= n; ++p)
  {
    if (!ok[p])
    {
      std::ostringstream at;
      if (p > 0 && p < n)
      {
        at << "between the slices at " << slices[p - 1].Height << " and " << slices[p].Height
           << " mm";
      }
      else
      {
        at << "at the cap of the slice at " << slices[p > 0 ? n - 1 : 0].Height << " mm";
      }
      where = at.str();
      error = errors[p];
      return false;
    }
  }
  return true;
}
}

vtkStandardNewMacro(vtkRAPlanarContoursToSurface);

int vtkRAPlanarContoursToSurface::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);

  vtkRAContourStack stack;
  std::string error;
  std::vector<std::string> warnings;
  if (!stack.Build(input, this->SliceTolerance, error, warnings))
  {
    vtkErrorMacro("Cannot reconstruct: " << error << ".");
    return 0;
  }
  vtkRAContourStack::Options options;
  options.Spacing = this->PointSpacing > 0 ? this->PointSpacing : stack.GetMedianEdgeLength();
  options.SpikeAngle = this->SpikeAngle;
  options.MinimumArea = this->MinimumContourArea;
  options.Quantum = 1e-5 * options.Spacing;
  this->EffectivePointSpacing = options.Spacing;
  if (!stack.Prepare(options, error, warnings))
  {
    vtkErrorMacro("Cannot reconstruct: " << error << ".");
    return 0;
  }
  for (const std::string& w : warnings)
  {
    vtkWarningMacro(<< w << ".");
  }
  this->UpdateProgress(0.1);

  auto& slices = stack.Slices;
  const int n = static_cast<int>(slices.size());
  if (!SettleContacts(stack, options.Quantum))
  {
    vtkErrorMacro("Cannot reconstruct: contact points between adjacent slices do not settle.");
    return 0;
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int i = 0; i < n; ++i)
  {
    for (auto& loop : slices[i].Loops)
    {
      loop.Ids.resize(loop.Points.size());
      for (size_t k = 0; k < loop.Points.size(); ++k)
      {
        double x[3];
        stack.ToWorld(loop.Points[k][0], loop.Points[k][1], slices[i].Height, x);
        loop.Ids[k] = static_cast<int>(points->InsertNextPoint(x));
      }
    }
  }
  this->UpdateProgress(0.2);

  vtkRASlicePairTriangulator::Matching matching;
  matching.Enabled = this->AdvancingRule;
  matching.DistanceThreshold = this->MatchDistanceFactor * options.Spacing;
  matching.AngleThreshold = this->MatchAngle;
  matching.MinimumVotes = this->MinimumVotes;
  matching.MinimumScore = this->MinimumScore;
  const double single =
    this->SingleSliceThickness > 0 ? this->SingleSliceThickness : 2.0 * options.Spacing;
  std::vector<vtkRASlicePairTriangulator::Result> results;
  std::string where;
  if (!TriangulatePairs(stack, options.Spacing, single, matching, results, where, error))
  {
    vtkErrorMacro("Cannot reconstruct " << where << ": " << error << ".");
    return 0;
  }
  this->UpdateProgress(0.9);

  this->StitchedRegions = this->OtherRegions = 0;
  vtkNew<vtkCellArray> polys;
  for (auto& r : results)
  {
    CanonicalOrder(r);
    this->StitchedRegions += r.StitchedRegions;
    this->OtherRegions += r.OtherRegions;
    const vtkIdType base = points->GetNumberOfPoints();
    for (const auto& s : r.Steiner)
    {
      double x[3];
      stack.ToWorld(s[0], s[1], s[2], x);
      points->InsertNextPoint(x);
    }
    for (const auto& t : r.Triangles)
    {
      vtkIdType ids[3];
      for (int k = 0; k < 3; ++k)
      {
        ids[k] = t[k] >= 0 ? t[k] : base + (-t[k] - 1);
      }
      polys->InsertNextCell(3, ids);
    }
  }
  output->SetPoints(points);
  output->SetPolys(polys);
  for (const auto& count : { std::make_pair("StitchedRegions", this->StitchedRegions),
         std::make_pair("OtherRegions", this->OtherRegions) })
  {
    vtkNew<vtkIntArray> a;
    a->SetName(count.first);
    a->InsertNextValue(count.second);
    output->GetFieldData()->AddArray(a);
  }
  // Only where contours were repaired, so that the output of clean contours is unchanged.
  if (stack.Repairs > 0)
  {
    vtkNew<vtkIntArray> a;
    a->SetName("ContourRepairs");
    a->InsertNextValue(stack.Repairs);
    output->GetFieldData()->AddArray(a);
  }

  this->UpdateProgress(1.0);
  return 1;
}

void vtkRAPlanarContoursToSurface::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PointSpacing: " << this->PointSpacing
     << (this->PointSpacing > 0 ? "" : " (auto)") << "\n";
  os << indent << "SliceTolerance: " << this->SliceTolerance << "\n";
  os << indent << "SpikeAngle: " << this->SpikeAngle << "\n";
  os << indent << "MinimumContourArea: " << this->MinimumContourArea << "\n";
  os << indent << "SingleSliceThickness: " << this->SingleSliceThickness << "\n";
  os << indent << "MatchDistanceFactor: " << this->MatchDistanceFactor << "\n";
  os << indent << "MatchAngle: " << this->MatchAngle << "\n";
  os << indent << "MinimumVotes: " << this->MinimumVotes << "\n";
  os << indent << "MinimumScore: " << this->MinimumScore << "\n";
  os << indent << "AdvancingRule: " << this->AdvancingRule << "\n";
}
