// Repair of one slice's contours (paper §4.1's "pruning irregularities", private to the
// module): clinicians' contours cross themselves, fold back, are traced twice or drawn twice, and
// overlap one another; the reconstruction needs simple loops that neither cross nor touch.
#ifndef RAContourRepair_h
#define RAContourRepair_h

#include <array>
#include <string>
#include <vector>

namespace ra
{
using ContourPoint = std::array<double, 2>;

/// What a repair did to one slice.
struct ContourRepairs
{
  int SelfCrossing = 0; ///< loops that crossed or folded back on themselves, resolved
  int Duplicates = 0;   ///< loops identical to another, merged
  int Overlapping = 0;  ///< pairs of loops that partly overlap, united
  int Touching = 0;     ///< places where the result's loops touched, pulled apart
  int Dropped = 0;      ///< loops with no area (under 3 distinct points, or collinear)
  int Total() const { return SelfCrossing + Duplicates + Overlapping + Touching + Dropped; }
};

/// Rewrites \a loops (closed, without the repeated first point) as simple, pairwise disjoint
/// loops bounding the same material, with GEOS: each loop's area by its structure (every region
/// it encloses is material, whichever way it winds, as treatment-planning systems read a loop),
/// identical loops merged, loops inside others holes by their depth, partly overlapping loops
/// of one depth united. Places where the result's loops touch are pulled apart by \a gap (mm), a
/// hair's breadth. The loops' orientation is left to the caller. Returns false with \a error
/// when GEOS fails.
bool RepairContours(std::vector<std::vector<ContourPoint>>& loops,
  double gap,
  ContourRepairs& repairs,
  std::string& error);
}

#endif
