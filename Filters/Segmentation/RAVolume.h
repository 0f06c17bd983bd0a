// Private kernel of the segmentation module: plain voxel volumes in index space (spacing kept,
// origin and direction left to the vtkImageData they came from) and the 3-D operations the
// segmentation filters share. ITK does the heavy lifting inside RAVolume.cxx; no ITK type leaves
// it.
#ifndef RAVolume_h
#define RAVolume_h

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

class vtkImageData;

namespace ra
{
namespace seg
{
using Index3 = std::array<int, 3>;

/// Voxel grid geometry: dimensions and spacing (mm).
struct Grid
{
  std::array<int, 3> Dims{ 0, 0, 0 };
  std::array<double, 3> Spacing{ 1, 1, 1 };

  std::size_t Size() const
  {
    return static_cast<std::size_t>(this->Dims[0]) * this->Dims[1] * this->Dims[2];
  }
  std::size_t SliceSize() const { return static_cast<std::size_t>(this->Dims[0]) * this->Dims[1]; }
  std::size_t Offset(int i, int j, int k) const
  {
    return i +
      static_cast<std::size_t>(this->Dims[0]) * (j + static_cast<std::size_t>(this->Dims[1]) * k);
  }
  bool Contains(const Index3& ijk) const
  {
    for (int a = 0; a < 3; ++a)
    {
      if (ijk[a] < 0 || ijk[a] >= this->Dims[a])
      {
        return false;
      }
    }
    return true;
  }
  double VoxelVolume() const { return this->Spacing[0] * this->Spacing[1] * this->Spacing[2]; }
};

template<class T>
struct Volume
{
  Grid G;
  std::vector<T> V;

  Volume() = default;
  explicit Volume(const Grid& g, T value = T())
    : G(g)
    , V(g.Size(), value)
  {
  }
  T& operator()(int i, int j, int k) { return this->V[this->G.Offset(i, j, k)]; }
  T operator()(int i, int j, int k) const { return this->V[this->G.Offset(i, j, k)]; }
};

using Mask = Volume<std::uint8_t>;
using Scalar = Volume<float>;

struct Box;

/// The first component of \a image's scalars as floats (any scalar type), in \a part only when
/// given.
Scalar FromImage(vtkImageData* image, const Box* part = nullptr);

/// A 0/1 mask as a uint8 vtkImageData with \a like's origin, spacing and direction.
void ToImage(const Mask& mask, vtkImageData* like, vtkImageData* output);

/// Gaussian smoothing, sigma in mm (recursive filter, per axis); sigma <= 0 copies.
Scalar Smooth(const Scalar& image, double sigma);
/// The same with a sigma per axis (mm; an axis whose sigma is <= 0 is left alone).
Scalar Smooth(const Scalar& image, const std::array<double, 3>& sigma);

/// Integer factors per axis that coarsen \a g toward voxels of \a spacing mm without exceeding
/// it (1 on axes already that coarse).
std::array<int, 3> CoarseningFactors(const Grid& g, double spacing);

/// \a image on a grid \a factors times coarser: each coarse voxel is the mean of its block of
/// fine voxels (the last block of an axis may be shorter), so nothing aliases.
Scalar BlockMean(const Scalar& image, const std::array<int, 3>& factors);

/// A mask of BlockMean's coarse grid back on the \a fine grid it came from: the mask
/// interpolated trilinearly between the coarse voxels' centres and kept where at least half in,
/// so the boundary is smooth rather than a staircase of coarse voxels.
Mask Refine(const Mask& coarse, const std::array<int, 3>& factors, const Grid& fine);

/// Gradient magnitude (central differences in mm) of \a image.
Scalar GradientMagnitude(const Scalar& image);

/// Euclidean distance (mm) from every voxel to the nearest voxel of \a mask (0 inside).
Scalar DistanceToMask(const Mask& mask);

/// Morphology with balls of \a radius mm (exact Euclidean distances, any spacing).
Mask Dilate(const Mask& mask, double radius);
Mask Erode(const Mask& mask, double radius);
inline Mask Open(const Mask& mask, double radius)
{
  return radius > 0 ? Dilate(Erode(mask, radius), radius) : mask;
}
inline Mask Close(const Mask& mask, double radius)
{
  return radius > 0 ? Erode(Dilate(mask, radius), radius) : mask;
}

/// The 6-connected component of \a mask that holds \a seed; when the seed is not in the mask,
/// the component nearest to it within \a searchRadius mm (empty when none).
Mask ComponentAt(const Mask& mask, const Index3& seed, double searchRadius);

/// Opening by the six-neighbourhood (one voxel along each axis): removes what is thinner than
/// two voxels across, specks and one-voxel fingers, and keeps everything else as it was.
Mask OpenByOneVoxel(const Mask& mask);

/// \a mask smoothed by a Gaussian one voxel wide along each axis and kept where at least half
/// in: evens out the steps that a slice-by-slice segmentation leaves from one slice to the next
/// and the one-voxel jags of a voxel classification. Returns \a mask itself where smoothing
/// would leave nothing (an organ a voxel or two across).
Mask SmoothByOneVoxel(const Mask& mask);

/// The largest 6-connected component of \a mask (empty when the mask is).
Mask LargestComponent(const Mask& mask);

/// Fills the cavities of \a mask (background not 6-connected to the volume's border), and in
/// every axial slice the holes not connected to the slice's border.
Mask FillHoles(const Mask& mask);

std::size_t Count(const Mask& mask);

/// Adds to \a mask the voxels just outside it, in each axial slice, that are at least half
/// organ. A voxel straddling the organ's edge takes the two tissues' intensities in proportion
/// to how much of it each fills, so it is at least half organ when its intensity lies nearer the
/// organ's than the surroundings': nearer the mean of the mask's boundary voxels in its 3x3
/// in-slice neighbourhood than the mean of the voxels one layer further out there. Candidates
/// are the voxels 4-adjacent to the mask in their slice with intensities in [\a lower,
/// \a upper]; all are decided on the mask as given. A mask found by a boundary in the smoothed
/// image, or by a smooth surface, leaves these out. In-slice only: across thick slices a voxel
/// beyond the organ's last slice is too far from it to be judged so (in 3-D the demo liver's
/// surface came out rougher).
void AddPartialVolumeBoundary(const Scalar& image, Mask& mask, float lower, float upper);

/// AddPartialVolumeBoundary on the CT \a image whose grid \a mask shares, reading only the
/// part around the mask.
void AddPartialVolumeBoundary(vtkImageData* image, Mask& mask, float lower, float upper);

/// An inclusive voxel box.
struct Box
{
  Index3 Lo{ 0, 0, 0 }, Hi{ -1, -1, -1 };
  bool Empty() const { return this->Hi[0] < this->Lo[0]; }
};

/// The box of \a mask's voxels (empty when there are none).
Box BoundingBox(const Mask& mask);

/// \a box grown by \a margin mm on every side, clipped to \a grid.
Box Grown(const Box& box, double margin, const Grid& grid);

/// The part of \a volume inside \a box (morphology on a crop costs what the organ does, not
/// what the scan does).
template<class T>
Volume<T> Crop(const Volume<T>& volume, const Box& box)
{
  Grid g;
  g.Spacing = volume.G.Spacing;
  for (int a = 0; a < 3; ++a)
  {
    g.Dims[a] = box.Hi[a] - box.Lo[a] + 1;
  }
  Volume<T> out(g);
  for (int k = 0; k < g.Dims[2]; ++k)
    for (int j = 0; j < g.Dims[1]; ++j)
    {
      const T* from = &volume.V[volume.G.Offset(box.Lo[0], box.Lo[1] + j, box.Lo[2] + k)];
      std::copy(from, from + g.Dims[0], &out.V[g.Offset(0, j, k)]);
    }
  return out;
}

/// Writes \a part (a crop at \a box) back into \a whole.
template<class T>
void Paste(const Volume<T>& part, const Box& box, Volume<T>& whole)
{
  const Grid& g = part.G;
  for (int k = 0; k < g.Dims[2]; ++k)
    for (int j = 0; j < g.Dims[1]; ++j)
    {
      const T* from = &part.V[g.Offset(0, j, k)];
      std::copy(
        from, from + g.Dims[0], &whole.V[whole.G.Offset(box.Lo[0], box.Lo[1] + j, box.Lo[2] + k)]);
    }
}
} // namespace seg
} // namespace ra

#endif
