// The working state of ImproveMesh (private to the module): the mesh being improved, its
// triangles' scores against the angle bounds, and the edits the improvement is made of, each a
// method. ImproveMesh (RAMeshImprovement.cxx) runs them as a recipe; their definitions are
// grouped by stage in RAMeshRefinement.cxx, RAMeshRepair.cxx, RAMeshSearch.cxx and
// RAMeshOffSurface.cxx, the bookkeeping in RAMeshImprover.cxx.
#ifndef RAMeshImprover_h
#define RAMeshImprover_h

#include "RAMeshImprovement.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace ra
{
/// Smallest and largest angle of a triangle, degrees. The cross product of any two sides is
/// twice the area: two arctangents and one cross product instead of three of each. The
/// improvement scores every candidate move by this, so it is its hottest arithmetic.
inline std::pair<double, double> AngleRange(const Vec3& a, const Vec3& b, const Vec3& c)
{
  const Sides s(a, b, c);
  const double area2 = Norm(Cross(b - a, c - a));
  const double smallest = std::atan2(area2, s.DotAt(s.Shortest));
  const double largest = s.Longest == s.Shortest ? smallest : std::atan2(area2, s.DotAt(s.Longest));
  return { Degrees * std::min(smallest, largest), Degrees * std::max(smallest, largest) };
}

/// The rules of the improvement's edits, each named once. Turn limits bound how far from the
/// surface an edit may turn a triangle (degrees): least for the refinement, which edits
/// everywhere; more for the repairs, which edit only round bad triangles; most for untangling,
/// since a triangle cutting through another is worse than one turned.
struct ImprovementTuning
{
  /// Edge lengths kept within [CollapseBelow, SplitAbove] of the one asked for (CGAL's
  /// isotropic remeshing: low = 4/5 target, high = 4/3 target).
  static constexpr double SplitAbove = 4.0 / 3.0;
  static constexpr double CollapseBelow = 0.8;
  /// The valence a flip works toward: six triangles round a vertex of a regular mesh.
  static constexpr int RegularValence = 6;
  static constexpr double RefineCollapseTurn = 30;
  static constexpr double RefineFlipTurn = 20;
  /// Smoothing, pulls, the repairs' and the search's moves.
  static constexpr double MoveTurn = 45;
  /// The repairs' and the search's flips, and their collapses and vertex removals.
  static constexpr double FlipTurn = 25;
  static constexpr double CollapseTurn = 35;
  /// Untangling and region fills.
  static constexpr double UntangleTurn = 60;
  /// The off-surface repairs' flips; no relaxation (ImprovementTuning::Turn) goes further.
  static constexpr double MostTurn = 75;
  /// A score gain smaller than this is rounding, not a better triangle.
  static constexpr double Gain = 1e-6;
  /// Shares of a move tried, the whole way first: a shorter one may pass where it does not.
  static constexpr double MoveSteps[] = { 1.0, 0.5, 0.25 };
  /// Triangles with an angle outside [DegenerateBelow, DegenerateAbove] degrees are
  /// degenerate: a tetrahedral mesher may give up on them.
  static constexpr double DegenerateBelow = 1;
  static constexpr double DegenerateAbove = 179;
  /// What a bad triangle costs the search: more than all the good ones an edit touches.
  static constexpr double BadPenalty = 101;
  /// The clearance off-surface edits and the volume offsets keep from triangles a vertex is
  /// no corner of, as a share of the edge length.
  static constexpr double Clearance = 0.05;
  /// How far a search move may take a vertex, as a share of its mean edge.
  static constexpr double SearchReach = 0.4;
};

class MeshImprover
{
public:
  /// Stars up to this size are scored from cotangents first (StarScore); larger ones, rare, one
  /// triangle at a time.
  static constexpr size_t MaximumQuickStar = 32;
  /// Far above the relative rounding of a cotangent and of an arctangent (1e-15), far below any
  /// difference of angles an edit weighs.
  static constexpr double CotangentMargin = 1e-9;
  MeshImprover(EditableMesh& mesh, const ImprovementOptions& o)
    : Mesh(mesh)
    , Options(o)
    , Untangled(o.StartsClear)
  {
    if (o.Input)
    {
      Witness.assign(o.Input->size(), -1);
    }
  }

  /// >= 1 when the triangle is within the bounds; lower is worse.
  double Score(const Vec3& a, const Vec3& b, const Vec3& c) const
  {
    const auto r = AngleRange(a, b, c);
    return std::min(
      r.first / Options.MinimumAngle, (180.0 - r.second) / (180.0 - Options.MaximumAngle));
  }
  double Score(int t) const
  {
    const auto& f = Mesh.Corners(t);
    // A triangle facing away from the surface is the worst there is.
    if (!Mesh.Faces(
          Mesh.Position(f[0]), Mesh.Position(f[1]), Mesh.Position(f[2]), f[0], f[1], f[2], 0.0))
    {
      return -1.0;
    }
    return Score(Mesh.Position(f[0]), Mesh.Position(f[1]), Mesh.Position(f[2]));
  }

  /// Worst score of v's star with v at x. The worst is the star's smallest angle's or its
  /// largest's, so cotangents (no arctangent) pick the triangles that can hold them, and only
  /// those are scored: the same value as scoring every triangle.
  double StarScore(int v, const Vec3& x) const
  {
    const std::vector<int>& star = Mesh.StarOf(v);
    if (star.size() > MaximumQuickStar)
    {
      return StarScoreOfEach(v, x);
    }
    struct Cotangents
    {
      double Smallest, Largest; ///< of the smallest and the largest angle
      bool Degenerate;
    };
    std::array<Cotangents, MaximumQuickStar> cot;
    std::array<std::array<Vec3, 3>, MaximumQuickStar> corners;
    double mostSmall = -HUGE_VAL, leastLarge = HUGE_VAL;
    for (size_t i = 0; i < star.size(); ++i)
    {
      std::array<Vec3, 3>& c = corners[i];
      for (int k = 0; k < 3; ++k)
      {
        const int corner = Mesh.Corners(star[i])[k];
        c[k] = corner == v ? x : Mesh.Position(corner);
      }
      const Sides s(c[0], c[1], c[2]);
      const double area2 = Norm(Cross(c[1] - c[0], c[2] - c[0]));
      const double smallest = s.DotAt(s.Shortest) / area2, largest = s.DotAt(s.Longest) / area2;
      // No area: the cotangents are infinite or not numbers.
      cot[i] = { smallest, largest, !std::isfinite(smallest) || !std::isfinite(largest) };
      if (!cot[i].Degenerate)
      {
        mostSmall = std::max(mostSmall, cot[i].Smallest);
        leastLarge = std::min(leastLarge, cot[i].Largest);
      }
    }
    // A cotangent this far (relative) from the extreme is an angle farther from it than the
    // arctangent's and the cotangent's rounding can reorder.
    auto near = [](double c, double extreme)
    { return std::abs(c - extreme) <= CotangentMargin * (1.0 + std::abs(extreme)); };
    double worst = HUGE_VAL;
    for (size_t i = 0; i < star.size(); ++i)
    {
      if (cot[i].Degenerate || near(cot[i].Smallest, mostSmall) || near(cot[i].Largest, leastLarge))
      {
        worst = std::min(worst, Score(corners[i][0], corners[i][1], corners[i][2]));
      }
    }
    return worst;
  }

  /// StarScore by scoring each triangle of the star.
  double StarScoreOfEach(int v, const Vec3& x) const
  {
    double worst = HUGE_VAL;
    for (int t : Mesh.StarOf(v))
    {
      Vec3 c[3] = { Mesh.Position(Mesh.Corners(t)[0]),
        Mesh.Position(Mesh.Corners(t)[1]),
        Mesh.Position(Mesh.Corners(t)[2]) };
      for (int k = 0; k < 3; ++k)
      {
        if (Mesh.Corners(t)[k] == v)
        {
          c[k] = x;
        }
      }
      worst = std::min(worst, Score(c[0], c[1], c[2]));
    }
    return worst;
  }

  /// Whether the refinement may edit at v: everywhere, unless Active lists where (vertices made
  /// after it was set count as listed).
  bool IsActive(int v) const
  {
    return Active.empty() || static_cast<size_t>(v) >= Active.size() || Active[v];
  }

  /// Calls f(a, b) once for each live edge with an active end.
  template<typename F>
  void ForEachEdge(F&& f)
  {
    const size_t n = Mesh.TriangleCount();
    for (size_t t = 0; t < n; ++t)
    {
      if (Mesh.IsDead(t))
      {
        continue;
      }
      for (int k = 0; k < 3; ++k)
      {
        const int a = Mesh.Corners(t)[k], b = Mesh.Corners(t)[(k + 1) % 3];
        if (a < b && (IsActive(a) || IsActive(b)))
        {
          f(a, b);
        }
        if (Mesh.IsDead(t))
        {
          break;
        }
      }
    }
  }

  /// The edge length asked for edge ab.
  double Size(int a, int b) const
  {
    return Options.Sizing
      ? 0.5 * (Options.Sizing->At(Mesh.HintOf(a)) + Options.Sizing->At(Mesh.HintOf(b)))
      : Options.EdgeLength;
  }

  void SplitLong();

  void CollapseShort();

  int Valence(int v) const { return static_cast<int>(Mesh.StarOf(v).size()); }

  void FlipForValence();

  Vec3 TangentialCentroid(int v, std::vector<int>& nb) const;

  /// Each vertex toward its neighbours' centroid in the tangent plane, on every core
  /// (EditableMesh::ForEachVertexInBlocks: the vertices go block by block, not in index order).
  void Smooth();

  /// Pairs of live triangles that cut through each other, in IntersectingPairs' order. The
  /// pairs are kept between calls, and only the triangles edited since are tested again.
  std::vector<std::pair<int, int>> Intersections();

  /// The edge (f[k], f[k + 1]) of triangle f that is the longest, or the shortest.
  int Edge(const std::array<int, 3>& f, bool longest) const;

  /// Moves apart triangles that cut through each other (where the fronts met): their corners
  /// toward their neighbours' centroid, else their shortest edges collapsed. Every edit is
  /// checked to leave the stars clear, so one that succeeds has separated the pair there.
  void ResolveIntersections();

  /// Crumples: where fronts closed over a fold of their own, a patch of tiny triangles turned
  /// every way, which no edit of one or two triangles gets out of. Each cluster of triangles
  /// outside the bounds (joined at corners), grown by one to \a rings rings of neighbours until it
  /// fills, is filled anew flat across the surface (EditableMesh::RetriangulateRegion), or with \a
  /// bands, where it is a band round a tube, by stitching its two outlines. The vertices left round
  /// the fills, and their neighbours, become the Active ones for the refinement that brings the
  /// fill's long edges to size. Returns how many clusters were filled.
  int RefillBadClusters(int rings, bool bands);

  /// One round of the size, valence and smoothing edits that follow the front.
  void Refine();

  /// Pairs of triangles still cutting through each other (none, without a scan, once a scan
  /// found none: every edit keeps a clear mesh clear).
  int CountIntersections();

  /// Pulls the mesh onto the input's vertices that lie farther than Tolerance from it, in up to
  /// \a passes passes (a pulled vertex can leave a neighbour the nearest to another far vertex).
  /// Passes after the first look again only at the vertices that were far: the pulls move the
  /// mesh toward the input, so a vertex within the tolerance stays there. With \a split, a far
  /// vertex that no corner can reach gets a new one (see PullOnce, and \a anyEdge there).
  /// Returns how many vertices the last pass found far.
  size_t PullTowardInput(int passes, bool split = false, bool anyEdge = false);

  /// The input vertices the mesh is now farther than the tolerance from, of those any pull
  /// found far (the meshes a round gave up on included).
  std::vector<int> OffInput();

  /// One pass of PullTowardInput over the input vertices \a candidates (thin features the target
  /// length cuts across): the nearest corner of the nearest triangle moves onto the vertex, or
  /// half or a quarter of the way, when its star stays as well shaped as it was (or within the
  /// bounds). Where none can and \a split is set, the triangle's longest edge (with \a anyEdge,
  /// the longest whose split is allowed) is split and the new vertex moved so, when its star
  /// stays within the bounds (else it stays where the split put it, for the repairs). Returns
  /// the vertices that were too far.
  std::vector<int> PullOnce(const std::vector<int>& candidates, bool split, bool anyEdge);

  /// Live triangles whose score is below 1 (those the repairs work on), ascending.
  std::vector<int> PoorTriangles();
  /// Live triangles with an angle below 1 or above 179 degrees.
  int CountDegenerate();
  /// Live triangles outside the angle bounds (as CountBadTriangles counts them).
  int CountOutside();

  /// One round of repairs on the triangles outside the bounds; returns how many were bad.
  int Repair();

  /// Moves the corners of the triangles outside the bounds, and their neighbours, by \a step
  /// along the surface in directions drawn from \a seed: repairs are deterministic and local,
  /// and where they stall this gives them another start. A move is kept when the vertex's star
  /// stays about as good as it was.
  void Shake(double step, unsigned seed);

  /// What a triangle costs the search: nothing within the bounds, else a hundred and how far it
  /// falls short, so that an edit (which touches far fewer than a hundred triangles) is never
  /// kept for making more bad triangles. The angles alone: every edit the search makes keeps
  /// triangles from turning away from the surface, and some on a crease start so.
  static double Penalty(double score)
  {
    return score >= 1.0 ? 0.0 : ImprovementTuning::BadPenalty - score;
  }
  double Penalty(int t) const
  {
    const auto& f = Mesh.Corners(t);
    return Penalty(Score(Mesh.Position(f[0]), Mesh.Position(f[1]), Mesh.Position(f[2])));
  }
  double StarPenalty(int v) const
  {
    double sum = 0;
    for (int t : Mesh.StarOf(v))
    {
      sum += Penalty(t);
    }
    return sum;
  }

  /// A randomised local search around the triangles still outside the bounds, where the
  /// repairs and shakes stalled: \a tries random edits (a move of a vertex along the surface, a
  /// flip, a split of a bad triangle's longest edge, a collapse of its shortest), each kept when
  /// the triangles it touches cost no more than before (Penalty), or, for moves and flips, a
  /// little more, by a margin drawn as in simulated annealing that shrinks to nothing over the
  /// tries. The repairs ask every edit for a strict gain of the worst triangle; here the good
  /// vertices around a bad spot drift, and the spot itself may get briefly worse, which opens
  /// ways out of the corners the repairs stall in. Ends on the mesh with the fewest bad
  /// triangles met. Deterministic: the generator is seeded.
  void Search(int tries, unsigned seed);

  /// Moves v by up to 0.4 of its mean edge along the surface, in a direction drawn from \a u,
  /// by a share drawn from \a w; undone when its star costs more than \a allowance over before.
  void SearchMove(int v, double u, double w, double allowance, std::vector<int>& nb);

  /// Flips edge ab when the two triangles it makes cost no more than \a allowance over the two
  /// it has.
  void SearchFlip(int a, int b, double allowance);

  /// In the worst bad triangle at v: splits its longest edge (\a split) or collapses its
  /// shortest, when the triangles the edit makes, at the edge's midpoint, cost less than those
  /// it replaces.
  void SearchSplitOrCollapse(int v, bool split);

  /// Off-surface repairs (after the search, where triangles outside the bounds are left): the
  /// corners of the triangles outside the bounds may leave the virtual geometry by up to
  /// OffSurfaceReach of their edges' mean length. At a knife-edge or a fin thinner than an edge
  /// every position on the surface leaves some triangle of a star badly shaped, while one a little
  /// off it, inside the fin, does not. Each edit is checked as Displace's are (turn, clash), the
  /// turn up to OffSurfaceTurn, and by KeepsApart.
  static constexpr double OffSurfaceTurn = 85.0;

  /// The distance from \a p to the nearest of the triangles \a ids at \a corners that \a u is no
  /// corner of (HUGE_VAL: none).
  static double NearestOther(const Vec3& p,
    int u,
    const std::vector<std::array<int, 3>>& ids,
    const std::vector<std::array<Vec3, 3>>& corners);

  /// Off-surface edits may not bring the mesh near itself (a tetrahedral mesher gives up where
  /// two facets nearly overlap, as a fin folded flat makes them). Vertex v (with w merged
  /// into it, for a collapse) at x must stay a twentieth of an edge from every triangle it is no
  /// corner of, and the corners of its new triangles \a newIds (at \a newCorners, replacing
  /// \a oldIds at \a oldCorners) as far from those of them they are no corner of, unless they
  /// were nearer before (the rule MatchVolume's offsets keep). The gap is a share of the target
  /// edge, not of the triangles' own: tiny triangles would let facets come too near.
  bool KeepsApart(int v,
    int w,
    const Vec3& x,
    const std::vector<std::array<int, 3>>& oldIds,
    const std::vector<std::array<Vec3, 3>>& oldCorners,
    const std::vector<std::array<int, 3>>& newIds,
    const std::vector<std::array<Vec3, 3>>& newCorners) const;

  /// KeepsApart for v moved to x.
  bool MoveKeepsApart(int v, const Vec3& x) const;

  /// KeepsApart for edge ab collapsed into a at x (t1, t2: the triangles on the edge).
  bool CollapseKeepsApart(int a, int b, int t1, int t2, const Vec3& x) const;

  /// Mean length of v's edges; \a nb gets its neighbours.
  double MeanEdge(int v, std::vector<int>& nb) const;

  /// Moves v off the surface to the best of a few dozen nearby points (its neighbours' centroid
  /// in space, and random offsets of 3-30% of its edges drawn from \a salt) where its star's
  /// worst triangle is better; the best first, down the list until one passes the checks and
  /// stays within the reach.
  bool MoveOffSurface(int v, uint64_t salt, std::vector<int>& nb);

  /// Collapses t's shortest edge, off the surface: to its midpoint or either end, whichever
  /// leaves the merged star's worst triangle best, when that is better than the two stars' worst.
  bool CollapseOffSurface(int t);

  /// Rounds of off-surface repairs on the triangles outside the bounds: a flip that betters the
  /// pair, else each corner moved (MoveOffSurface), then the shortest edge collapsed
  /// (CollapseOffSurface). Ends when a round changes nothing; returns the edits made.
  int RepairOffSurface(int rounds, unsigned seed);

  /// Search's moves go off the surface too (half of them), within the reach (see
  /// SearchOffSurfaceMove).
  bool SearchOffSurface = false;

  /// Moves v off the surface by up to 0.4 of its mean edge in a direction drawn from \a u, \a z
  /// and a share drawn from \a w, within the reach; undone as SearchMove's are.
  void SearchOffSurfaceMove(int v,
    double u,
    double z,
    double w,
    double allowance,
    std::vector<int>& nb);

  /// The largest turn from the surface a repair may give a triangle, as the edits want it.
  /// Relax widens it for the triangles left on sharp creases, whose neighbours turn that much
  /// already.
  double Turn(double degrees) const
  {
    return std::cos(std::min(degrees + Relax, ImprovementTuning::MostTurn) / Degrees);
  }

private:
  /// What the repairs and the measures of a round ask of a triangle, as bits.
  enum : unsigned char
  {
    Poor = 1,       ///< score below 1
    Degenerate = 2, ///< an angle below 1 or above 179 degrees
    Outside = 4     ///< outside the angle bounds
  };
  unsigned char Classify(int t) const;

  /// Brings Flags, Count and Listed up to date with the mesh's log of edited triangles. A round
  /// of repairs edits a few dozen triangles of tens of thousands, so the work lists and measures
  /// follow the edits rather than scan. A whole scan is left for where the mesh was copied back
  /// (EditedAll).
  void Track();

public:
  // What the stages set and read between edits.
  bool Refilled = false; ///< regions were filled anew, with long edges
  /// Where the refinement may edit (IsActive); empty: everywhere.
  std::vector<unsigned char> Active;
  /// Splits of a triangle's longest edge that PullOnce was refused (the only place where
  /// \a anyEdge changes what it does).
  size_t RefusedLongestSplits = 0;
  double Relax = 0; ///< degrees the turn limits are widened by (Turn)

private:
  EditableMesh& Mesh;
  const ImprovementOptions& Options;
  const double CosDegenerate[2] = { std::cos(ImprovementTuning::DegenerateBelow / Degrees),
    std::cos(ImprovementTuning::DegenerateAbove / Degrees) };
  const double CosBounds[2] = { std::cos(Options.MinimumAngle / Degrees),
    std::cos(Options.MaximumAngle / Degrees) };
  std::vector<unsigned char> Flags; ///< Classify's bits for each triangle, as Track last saw it
  std::array<int, 3> Count{};       ///< live triangles with each bit
  std::vector<int> Listed;          ///< every triangle with a bit, and some without, any order
  bool Untangled = false;           ///< a scan found no intersections (edits keep it so)
  /// The intersecting pairs Intersections last found (while CrossingsKnown), and the triangles
  /// edited since, which Track moves here from the mesh's log.
  std::vector<IntersectingPair> Crossings;
  std::vector<int> CrossingsEdited;
  bool CrossingsKnown = false;
  /// For each input vertex, the triangle the last pull pass found within the tolerance of it
  /// (or -1): tested first the next time, it spares most vertices the search.
  std::vector<int> Witness;
  std::vector<int> EverFar; ///< input vertices a first pull pass found far, with repeats
  /// Search's starting temperature, in the units of Penalty's shortfall (a score of 1 minus
  /// the triangle's).
  static constexpr double SearchTemperature = 0.05;
};
}

#endif
