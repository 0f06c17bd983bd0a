#include "vtkRALabelMapIslands.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <numeric>

vtkStandardNewMacro(vtkRALabelMapIslands);

namespace
{
/// A maximal run of one label along a row of the map.
struct Run
{
  int X0, X1; // inclusive
  int Label;
};

/// Union-find over runs, with path halving; the smaller index is the root.
struct Forest
{
  std::vector<int32_t> Parent;
  explicit Forest(size_t n)
    : Parent(n)
  {
    std::iota(this->Parent.begin(), this->Parent.end(), 0);
  }
  int32_t Root(int32_t i)
  {
    while (this->Parent[i] != i)
    {
      this->Parent[i] = this->Parent[this->Parent[i]];
      i = this->Parent[i];
    }
    return i;
  }
  void Join(int32_t a, int32_t b)
  {
    a = this->Root(a);
    b = this->Root(b);
    if (a != b)
    {
      this->Parent[std::max(a, b)] = std::min(a, b);
    }
  }
};

/// A label map as runs of one label along its rows, and the island (a root run) of each run.
struct RunMap
{
  int64_t Nx = 0, Ny = 0, Nz = 0;
  std::vector<int64_t> RowStart; ///< row r's runs are [RowStart[r], RowStart[r + 1])
  std::vector<Run> Runs;
  std::vector<int32_t> Root;

  int64_t Rows() const { return Ny * Nz; }

  /// The island the voxel belongs to, by its row's runs (a binary search on x).
  int32_t IslandAt(int64_t x, int64_t y, int64_t z) const
  {
    const int64_t row = y + Ny * z;
    const auto first = Runs.begin() + RowStart[row], last = Runs.begin() + RowStart[row + 1];
    const auto it = std::upper_bound(
      first, last, static_cast<int>(x), [](int v, const Run& run) { return v < run.X0; });
    return Root[static_cast<size_t>(it - Runs.begin()) - 1];
  }
};

/// Rows as runs of one label: islands are found among runs, a few per row, not among voxels.
void FindRuns(vtkDataArray* scalars, RunMap& map)
{
  const int64_t rows = map.Rows();
  map.RowStart.assign(rows + 1, 0);
  for (int64_t r = 0; r < rows; ++r)
  {
    const vtkIdType base = static_cast<vtkIdType>(r * map.Nx);
    int x = 0;
    while (x < map.Nx)
    {
      const int label = static_cast<int>(scalars->GetTuple1(base + x));
      int end = x;
      while (end + 1 < map.Nx && static_cast<int>(scalars->GetTuple1(base + end + 1)) == label)
      {
        ++end;
      }
      map.Runs.push_back({ x, end, label });
      x = end + 1;
    }
    map.RowStart[r + 1] = static_cast<int64_t>(map.Runs.size());
  }
}

/// 26-connectivity: each row meets the rows before it at (y - 1, z) and (y - 1 .. y + 1, z - 1);
/// two runs of one label connect where their x ranges, grown by one, overlap.
void ConnectRuns(RunMap& map)
{
  const auto& runs = map.Runs;
  const auto& rowStart = map.RowStart;
  Forest forest(runs.size());
  auto joinRows = [&](int64_t row, int64_t other)
  {
    int64_t j = rowStart[other];
    for (int64_t i = rowStart[row]; i < rowStart[row + 1]; ++i)
    {
      while (j < rowStart[other + 1] && runs[j].X1 < runs[i].X0 - 1)
      {
        ++j;
      }
      for (int64_t k = j; k < rowStart[other + 1] && runs[k].X0 <= runs[i].X1 + 1; ++k)
      {
        if (runs[k].Label == runs[i].Label)
        {
          forest.Join(static_cast<int32_t>(i), static_cast<int32_t>(k));
        }
      }
    }
  };
  for (int64_t z = 0; z < map.Nz; ++z)
  {
    for (int64_t y = 0; y < map.Ny; ++y)
    {
      const int64_t row = y + map.Ny * z;
      if (y > 0)
      {
        joinRows(row, row - 1);
      }
      if (z > 0)
      {
        for (int64_t dy = -1; dy <= 1; ++dy)
        {
          if (y + dy >= 0 && y + dy < map.Ny)
          {
            joinRows(row, y + dy + map.Ny * (z - 1));
          }
        }
      }
    }
  }
  map.Root.resize(runs.size());
  for (size_t i = 0; i < runs.size(); ++i)
  {
    map.Root[i] = forest.Root(static_cast<int32_t>(i));
  }
}

/// The islands under \a minimum ml, by root; each label's largest island stays, whatever its
/// size.
std::map<int32_t, vtkRALabelMapIslands::Island> SmallIslands(const RunMap& map,
  double voxelMl,
  double minimum)
{
  std::map<int32_t, int64_t> size; // root -> voxels
  for (size_t i = 0; i < map.Runs.size(); ++i)
  {
    size[map.Root[i]] += map.Runs[i].X1 - map.Runs[i].X0 + 1;
  }
  std::map<int, std::pair<int64_t, int32_t>> largest; // label -> (voxels, root)
  for (const auto& [r, count] : size)
  {
    auto& best = largest[map.Runs[r].Label];
    if (count > best.first)
    {
      best = { count, r };
    }
  }
  std::map<int32_t, vtkRALabelMapIslands::Island> dropped;
  for (const auto& [r, count] : size)
  {
    if (count * voxelMl < minimum && largest[map.Runs[r].Label].second != r)
    {
      vtkRALabelMapIslands::Island island;
      island.Label = map.Runs[r].Label;
      island.Voxels = count;
      island.Volume = count * voxelMl;
      dropped[r] = island;
    }
  }
  return dropped;
}

/// Each dropped island's centre and the label most of its face neighbours have, which it
/// becomes (over the islands' runs only).
void ChooseNewLabels(const RunMap& map,
  vtkDataArray* scalars,
  vtkImageData* input,
  std::map<int32_t, vtkRALabelMapIslands::Island>& dropped)
{
  std::map<int32_t, std::map<int, int64_t>> votes;
  std::map<int32_t, std::array<double, 3>> centre;
  const int64_t nx = map.Nx, ny = map.Ny, nz = map.Nz;
  for (int64_t row = 0; row < map.Rows(); ++row)
  {
    const int64_t y = row % ny, z = row / ny;
    for (int64_t i = map.RowStart[row]; i < map.RowStart[row + 1]; ++i)
    {
      const int32_t root = map.Root[i];
      if (dropped.find(root) == dropped.end())
      {
        continue;
      }
      for (int64_t x = map.Runs[i].X0; x <= map.Runs[i].X1; ++x)
      {
        auto& c = centre[root];
        c[0] += x;
        c[1] += y;
        c[2] += z;
        const int64_t step[6][3] = {
          { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 }, { 0, 0, -1 }
        };
        for (const auto& s : step)
        {
          const int64_t qx = x + s[0], qy = y + s[1], qz = z + s[2];
          if (qx < 0 || qy < 0 || qz < 0 || qx >= nx || qy >= ny || qz >= nz)
          {
            continue;
          }
          if (map.IslandAt(qx, qy, qz) != root)
          {
            ++votes[root][static_cast<int>(scalars->GetTuple1(qx + nx * (qy + ny * qz)))];
          }
        }
      }
    }
  }
  for (auto& [r, island] : dropped)
  {
    int best = 0;
    int64_t bestVotes = -1;
    for (const auto& [value, count] : votes[r])
    {
      if (count > bestVotes)
      {
        best = value;
        bestVotes = count;
      }
    }
    island.BecameLabel = best;
    const auto& c = centre[r];
    input->TransformContinuousIndexToPhysicalPoint(
      c[0] / island.Voxels, c[1] / island.Voxels, c[2] / island.Voxels, island.Center);
  }
}
} // namespace

void vtkRALabelMapIslands::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MinimumIslandVolume: " << this->MinimumIslandVolume << "\n";
  os << indent << "Islands dropped: " << this->Islands.size() << "\n";
}

int vtkRALabelMapIslands::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  this->Islands.clear();
  vtkDataArray* scalars = input ? input->GetPointData()->GetScalars() : nullptr;
  if (!scalars || scalars->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro(<< "needs a label map (one scalar per voxel)");
    return 0;
  }
  output->DeepCopy(input);
  int dims[3];
  input->GetDimensions(dims);
  const int64_t nx = dims[0], ny = dims[1], nz = dims[2];
  const double* spacing = input->GetSpacing();
  const double voxelMl = spacing[0] * spacing[1] * spacing[2] / 1000.0;
  if (this->MinimumIslandVolume <= 0 || nx * ny * nz == 0)
  {
    return 1;
  }

  RunMap map;
  map.Nx = nx;
  map.Ny = ny;
  map.Nz = nz;
  FindRuns(scalars, map);
  if (map.Runs.size() >= static_cast<size_t>(INT32_MAX))
  {
    vtkErrorMacro(<< "label map of " << map.Runs.size()
                  << " runs is too large to search for islands");
    return 0;
  }
  this->UpdateProgress(0.3);
  ConnectRuns(map);
  this->UpdateProgress(0.6);
  std::map<int32_t, Island> dropped = SmallIslands(map, voxelMl, this->MinimumIslandVolume);
  if (dropped.empty())
  {
    return 1;
  }
  ChooseNewLabels(map, scalars, input, dropped);
  vtkDataArray* out = output->GetPointData()->GetScalars();
  const auto& rowStart = map.RowStart;
  const auto& runs = map.Runs;
  const auto& root = map.Root;
  const int64_t rows = map.Rows();
  for (int64_t row = 0; row < rows; ++row)
  {
    for (int64_t i = rowStart[row]; i < rowStart[row + 1]; ++i)
    {
      const auto d = dropped.find(root[i]);
      if (d != dropped.end())
      {
        for (int64_t x = runs[i].X0; x <= runs[i].X1; ++x)
        {
          out->SetTuple1(x + nx * row, d->second.BecameLabel);
        }
      }
    }
  }
  for (const auto& [r, island] : dropped)
  {
    this->Islands.push_back(island);
  }
  std::sort(this->Islands.begin(),
    this->Islands.end(),
    [](const Island& a, const Island& b)
    { return a.Label != b.Label ? a.Label < b.Label : a.Voxels > b.Voxels; });
  this->UpdateProgress(1.0);
  return 1;
}
