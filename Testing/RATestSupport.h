// Helpers for RapidAnatomy's GoogleTest suites: test data lookup, scratch folders, VTK error
// capture, and rasterising planar contours back onto an image grid (for Dice checks).
#ifndef RATestSupport_h
#define RATestSupport_h

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace ratest
{
/// Absolute path of a file under ../shared/data.
inline std::string Data(const std::string& relative)
{
  return std::string(RA_TEST_DATA_DIR) + "/" + relative;
}

/// A fresh, empty scratch folder for one test, under the build tree.
inline std::string ScratchDir(const std::string& name)
{
  const std::filesystem::path dir = std::filesystem::path(RA_TEST_OUTPUT_DIR) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

/// Records the error and warning messages an algorithm reports instead of printing them.
class MessageLog : public vtkCommand
{
public:
  static MessageLog* New() { return new MessageLog; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings)
      .push_back(data ? static_cast<const char*>(data) : "");
  }
  void Watch(vtkAlgorithm* algorithm)
  {
    algorithm->AddObserver(vtkCommand::ErrorEvent, this);
    algorithm->AddObserver(vtkCommand::WarningEvent, this);
  }
  std::string AllErrors() const
  {
    std::string s;
    for (const auto& e : this->Errors)
    {
      s += e;
    }
    return s;
  }
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
};

/// The loops of a contour polydata (closing id dropped), as point lists.
inline std::vector<std::vector<std::array<double, 3>>> Loops(vtkPolyData* contours)
{
  std::vector<std::vector<std::array<double, 3>>> loops;
  vtkNew<vtkIdList> ids;
  auto* lines = contours->GetLines();
  lines->InitTraversal();
  while (lines->GetNextCell(ids))
  {
    std::vector<std::array<double, 3>> loop;
    vtkIdType n = ids->GetNumberOfIds();
    if (n > 1 && ids->GetId(0) == ids->GetId(n - 1))
    {
      --n;
    }
    for (vtkIdType i = 0; i < n; ++i)
    {
      std::array<double, 3> p;
      contours->GetPoint(ids->GetId(i), p.data());
      loop.push_back(p);
    }
    loops.push_back(loop);
  }
  return loops;
}

/// Even-odd rasterisation of the contours of slice k onto \a grid's voxel centres (1 inside).
/// Contour points are mapped back to continuous index space through the grid's own geometry, so
/// this also checks that contours sit at the right patient positions.
inline std::vector<unsigned char> RasteriseSlice(vtkPolyData* contours,
  vtkImageData* grid,
  int k,
  const std::vector<int>& sliceOfCell)
{
  int dims[3];
  grid->GetDimensions(dims);
  std::vector<unsigned char> mask(static_cast<size_t>(dims[0]) * dims[1], 0);
  vtkNew<vtkMatrix4x4> toIndex;
  toIndex->DeepCopy(grid->GetPhysicalToIndexMatrix());
  const auto loops = Loops(contours);
  for (size_t c = 0; c < loops.size(); ++c)
  {
    if (sliceOfCell[c] != k)
    {
      continue;
    }
    std::vector<std::array<double, 2>> poly;
    for (const auto& p : loops[c])
    {
      const double in[4] = { p[0], p[1], p[2], 1.0 };
      double out[4];
      toIndex->MultiplyPoint(in, out);
      poly.push_back({ out[0], out[1] });
    }
    for (int j = 0; j < dims[1]; ++j)
    {
      // Crossings of the row j with the polygon's edges flip the voxels to their right.
      for (size_t e = 0; e < poly.size(); ++e)
      {
        const auto& a = poly[e];
        const auto& b = poly[(e + 1) % poly.size()];
        if ((a[1] > j) == (b[1] > j))
        {
          continue;
        }
        const double x = a[0] + (j - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
        for (int i = std::max(0, static_cast<int>(std::ceil(x))); i < dims[0]; ++i)
        {
          mask[static_cast<size_t>(j) * dims[0] + i] ^= 1;
        }
      }
    }
  }
  return mask;
}

inline double Dice(size_t both, size_t a, size_t b)
{
  return a + b == 0 ? 1.0 : 2.0 * both / static_cast<double>(a + b);
}

/// Asserts that two triangle meshes are the same to the bit: points in order, triangles in order.
inline void ExpectSameMesh(vtkPolyData* a, vtkPolyData* b)
{
  ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints());
  ASSERT_EQ(a->GetNumberOfPolys(), b->GetNumberOfPolys());
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    ASSERT_TRUE(p[0] == q[0] && p[1] == q[1] && p[2] == q[2]) << "point " << i;
  }
  vtkNew<vtkIdList> p, q;
  for (vtkIdType c = 0; c < a->GetNumberOfCells(); ++c)
  {
    a->GetCellPoints(c, p);
    b->GetCellPoints(c, q);
    ASSERT_EQ(p->GetNumberOfIds(), q->GetNumberOfIds()) << "cell " << c;
    for (vtkIdType k = 0; k < p->GetNumberOfIds(); ++k)
    {
      ASSERT_EQ(p->GetId(k), q->GetId(k)) << "cell " << c;
    }
  }
}
}

#endif
