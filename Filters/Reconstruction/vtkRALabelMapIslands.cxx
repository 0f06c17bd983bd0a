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
/// Union-find over voxel ids (32 bits: a 512 x 512 x 8000 map), with path halving.
struct Forest
{
  std::vector<int32_t> Parent;
  explicit Forest(int64_t n)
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
}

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
  const int64_t nx = dims[0], ny = dims[1], nz = dims[2], n = nx * ny * nz;
  const double* spacing = input->GetSpacing();
  const double voxelMl = spacing[0] * spacing[1] * spacing[2] / 1000.0;
  if (this->MinimumIslandVolume <= 0 || n == 0)
  {
    return 1;
  }
  if (n >= INT32_MAX)
  {
    vtkErrorMacro(<< "label map of " << n << " voxels is too large to search for islands");
    return 0;
  }
  std::vector<int> label(n);
  for (int64_t i = 0; i < n; ++i)
  {
    label[i] = static_cast<int>(scalars->GetTuple1(i));
  }

  // Raster scan joining each voxel to its 13 neighbours already seen (26-connectivity).
  Forest forest(n);
  for (int64_t z = 0; z < nz; ++z)
  {
    for (int64_t y = 0; y < ny; ++y)
    {
      for (int64_t x = 0; x < nx; ++x)
      {
        const int64_t i = x + nx * (y + ny * z);
        for (int dz = -1; dz <= 0; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
            {
              if (dz == 0 && (dy > 0 || (dy == 0 && dx >= 0)))
              {
                continue;
              }
              const int64_t qx = x + dx, qy = y + dy, qz = z + dz;
              if (qx < 0 || qy < 0 || qz < 0 || qx >= nx || qy >= ny)
              {
                continue;
              }
              const int64_t j = qx + nx * (qy + ny * qz);
              if (label[j] == label[i])
              {
                forest.Join(i, j);
              }
            }
      }
    }
    this->UpdateProgress(0.6 * (z + 1.0) / nz);
  }
  // Every voxel points at its island's root from here on.
  std::vector<int32_t>& root = forest.Parent;
  std::map<int64_t, int64_t> size; // root -> voxels
  for (int64_t i = 0; i < n; ++i)
  {
    root[i] = root[root[i]];
    ++size[root[i]];
  }
  // Each label's largest island stays, whatever its size.
  std::map<int, std::pair<int64_t, int64_t>> largest; // label -> (voxels, root)
  for (const auto& [r, count] : size)
  {
    auto& best = largest[label[r]];
    if (count > best.first)
    {
      best = { count, r };
    }
  }
  std::map<int64_t, Island> dropped;
  for (const auto& [r, count] : size)
  {
    if (count * voxelMl < this->MinimumIslandVolume && largest[label[r]].second != r)
    {
      Island island;
      island.Label = label[r];
      island.Voxels = count;
      island.Volume = count * voxelMl;
      dropped[r] = island;
    }
  }
  if (dropped.empty())
  {
    return 1;
  }

  // Neighbour votes and centres of the dropped islands.
  std::map<int64_t, std::map<int, int64_t>> votes;
  std::map<int64_t, std::array<double, 3>> centre;
  for (int64_t z = 0; z < nz; ++z)
    for (int64_t y = 0; y < ny; ++y)
      for (int64_t x = 0; x < nx; ++x)
      {
        const int64_t i = x + nx * (y + ny * z);
        if (!dropped.count(root[i]))
        {
          continue;
        }
        auto& c = centre[root[i]];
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
          const int64_t j = qx + nx * (qy + ny * qz);
          if (root[j] != root[i])
          {
            ++votes[root[i]][label[j]];
          }
        }
      }
  vtkDataArray* out = output->GetPointData()->GetScalars();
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
  for (int64_t i = 0; i < n; ++i)
  {
    const auto d = dropped.find(root[i]);
    if (d != dropped.end())
    {
      out->SetTuple1(i, d->second.BecameLabel);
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
