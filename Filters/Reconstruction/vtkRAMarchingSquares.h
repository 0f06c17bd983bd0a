/**
 * \class vtkRAMarchingSquares
 * \brief Oriented iso-lines of a 2-D scalar field as closed, simple, non-touching loops.
 *
 * The contour extraction behind vtkRALabelMapToContours (and the segmentation's per-slice contour):
 * paper §4 needs closed loops that "do not intersect each other", with the material on a known
 * side. Every segment keeps the region above the iso value on its left, so outer boundaries run
 * counter-clockwise and holes clockwise in (x, y) field coordinates. Saddle cells are resolved with
 * the cell-centre value, so two loops never cross; crossing points are kept a little away from
 * grid nodes, so they never touch either.
 *
 * The field must be below the iso value on its whole border (pad it), which closes every loop.
 */
#ifndef vtkRAMarchingSquares_h
#define vtkRAMarchingSquares_h

#include "RapidAnatomyFiltersReconstructionModule.h"

#include <array>
#include <vector>

class RAPIDANATOMYFILTERSRECONSTRUCTION_EXPORT vtkRAMarchingSquares
{
public:
  using Loop = std::vector<std::array<double, 2>>;

  /// \a field is row-major, \a width x \a height; returns loops in field coordinates (x = column)
  /// plus (\a offsetX, \a offsetY), for a field cut out of a larger one at that corner: the
  /// coordinates are then exactly those the larger field would give.
  static std::vector<Loop> Extract(const float* field,
    int width,
    int height,
    double iso,
    int offsetX = 0,
    int offsetY = 0);
};

#endif
