// A closed triangle mesh whose vertices live on a virtual geometry and which can be edited
// locally (private to the module): edge flips, splits and collapses, and vertex moves, each
// checked so that the mesh stays a 2-manifold without folded triangles. The remesher's quality
// improvement is written in terms of these operations.
#ifndef RAEditableMesh_h
#define RAEditableMesh_h

#include "RAVirtualGeometry.h"

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

namespace ra
{
/// Vectors reused by every Move and clash search of an EditableMesh (the smoothing moves every
/// vertex each pass: fresh vectors there were nine allocations a move).
struct EditScratch
{
  std::vector<std::array<int, 3>> MoveIds;
  std::vector<std::array<Vec3, 3>> MoveCorners;
  std::vector<Box> ClashBoxes;
  std::vector<TrianglePlane> ClashPlanes;
};

class EditableMesh
{
public:
  /// \a points lie on \a geometry; \a locations (when given) are flat triangles near where
  /// they lie, for finding their locations faster than a search of the whole surface does.
  EditableMesh(const VirtualGeometry& geometry,
    std::vector<Vec3> points,
    std::vector<std::array<int, 3>> triangles,
    const std::vector<int>* locations = nullptr);
  /// A copy to go back to (see CopyStateFrom).
  EditableMesh(const EditableMesh& other);
  EditableMesh& operator=(const EditableMesh&) = delete;

  /// A last say on a vertex removal: sees the corners of the triangles it would make, may
  /// refuse them.
  using Accept = std::function<bool(const std::vector<std::array<Vec3, 3>>&)>;

  /// Edge (a, b): the triangle holding the directed edge a->b and the one holding b->a, with their
  /// far corners. False if the edge is not an inner edge of the mesh.
  bool EdgeTriangles(int a, int b, int& t1, int& c, int& t2, int& d) const;

  /// Replaces edge ab by cd. Refused when cd exists already, a or b would keep fewer than three
  /// neighbours, or a new triangle would face more than acos(\a cosMaxTurn) away from the
  /// surface (the virtual geometry's normals at its corners); the same rule guards every edit.
  /// With \a orNoWorse, a flip whose new triangles turn no farther than the farther turned of
  /// the two old ones is let through too (see Move).
  bool Flip(int a, int b, double cosMaxTurn, bool orNoWorse = false);
  /// Inserts a vertex on edge ab, on the virtual geometry near its midpoint. Returns it, or -1.
  /// With \a untangle, a split is also taken when its four triangles cut through fewer others
  /// than the two they replace (smaller triangles follow the surface closer where two sheets of
  /// it come within the target length of each other).
  int Split(int a, int b, bool untangle = false);
  /// Merges b into a, moved to \a x (projected onto the virtual geometry, unless \a project is
  /// false: then x itself, with a's normal, and a triangle that turns too far is let through
  /// when it turned as far before, as Displace's are). Refused unless the link condition holds
  /// and no triangle of the stars folds or turns more than \a maxTurn.
  bool Collapse(int a, int b, const Vec3& x, double cosMaxTurn, bool project = true);
  /// Moves v to the virtual geometry's point nearest \a x; refused when a triangle of its star
  /// would turn more than \a maxTurn.
  /// With \a untangle, a move is also taken when the star cuts through fewer triangles after it
  /// than before (to separate triangles that intersect already). With \a orNoWorse, a triangle
  /// that turns too far is let through when it turned as far or farther before (Facing): on a
  /// crease a star with one such triangle would otherwise refuse every move.
  bool Move(int v, const Vec3& x, double cosMaxTurn, bool untangle = false, bool orNoWorse = false);
  /// Moves v to \a x itself, off the virtual geometry (its normal and location kept), refused
  /// as Move with \a orNoWorse is. For the volume correction that ends the remeshing (no edit
  /// that projects may follow it) and the off-surface repairs before it.
  bool Displace(int v, const Vec3& x, double cosMaxTurn);
  /// How far \a x lies from the virtual geometry (found from vertex v's location).
  double OffSurface(int v, const Vec3& x) const;

  /// Does triangle abc (corners ia, ib, ic) face within acos(cosMaxTurn) of the surface normal?
  /// The surface's normal is the virtual geometry's at the corners, or, where the triangle turns
  /// too far from that, the input triangle's under its centroid: at a crease or a knife-edge
  /// rim the smoothed normals point along the bisector, up to 90 degrees from either side, and
  /// a triangle lying on one side faces the way the surface does there.
  bool Faces(const Vec3& a, const Vec3& b, const Vec3& c, int ia, int ib, int ic, double cosMaxTurn)
    const;
  /// The cosine of the turn of triangle abc (corners ia, ib, ic) from the surface, as Faces
  /// sees it (the nearer of its two normals); -2 for a triangle of no area.
  double Facing(const Vec3& a, const Vec3& b, const Vec3& c, int ia, int ib, int ic) const;
  /// Removes v and fills its star's hole with triangles between its neighbours (ear clipping
  /// in v's tangent plane, best smallest angle first). Refused when the hole's outline is not
  /// one simple loop there, a new edge exists already, a new triangle would turn more than
  /// acos(\a cosMaxTurn) from the surface, or (unless \a untangle lets through a removal that
  /// leaves no more intersections than before) the new triangles would cut through others.
  /// Folded or pinched spots where fronts were forced shut are undone this way.
  bool RemoveVertex(int v,
    double cosMaxTurn,
    bool untangle = false,
    const Accept& accept = nullptr);
  /// Replaces the triangles \a region, a disk (one outline, inner vertices in no other
  /// triangle), by an ear-clipped fill of its outline in the plane across its mean normal; the
  /// inner vertices go. Refused as RemoveVertex's fill is (an outline that does not clip in that
  /// plane, an existing edge, a turned triangle, intersections; with \a untangle, fewer than
  /// the region has). Folds where fronts closed over each other, wider than one vertex's star,
  /// are undone this way; the fill's long edges are left to the refinement. Regions of more than
  /// \a maxTriangles are refused. With \a annulus, a region with two outlines and V - E + F = 0
  /// (a band round a tube) is filled too, by stitching its outlines (StitchLoops).
  bool RetriangulateRegion(const std::vector<int>& region,
    double cosMaxTurn,
    bool untangle,
    size_t maxTriangles = 200,
    bool annulus = false);
  /// The live triangle nearest to \a x within \a radius (or -1), and its closest point.
  int Nearest(const Vec3& x, double radius, Vec3& closest);
  /// Is a live triangle nearer than \a radius to \a x? Safe on several threads at once (it
  /// writes nothing, so a triangle listed in several cells may be tested more than once).
  bool HasTriangleWithin(const Vec3& x, double radius) const
  {
    return this->TriangleWithin(x, radius) >= 0;
  }
  /// A live triangle nearer than \a radius to \a x, or -1; \a first (an earlier answer) is
  /// tested before the search, which it usually makes unnecessary. Safe on several threads at
  /// once, as HasTriangleWithin.
  int TriangleWithin(const Vec3& x, double radius, int first = -1) const;
  /// The distance from \a x to the nearest live triangle that v (nor \a w, if given) is no
  /// corner of, or \a radius when none is nearer.
  double Clearance(int v, const Vec3& x, double radius, int w = -1) const;
  /// Calls \a visit(v) once for every live vertex, on every core, in an order that gives the same
  /// mesh on any number of them (the smoothing passes and the final volume match are sweeps of
  /// one edit per vertex, a large share of a remesh's time). The
  /// vertices go into cubic blocks so wide that what one vertex's edit reads and writes (its star,
  /// the grid cells and triangles its checks meet) lies far from any vertex in another block of
  /// the same colour; the eight colours (the parities of a block's coordinates) take turns, the
  /// blocks of a colour run at once, and a block's vertices go in index order. \a visit may call
  /// Move, Displace, Clearance, Neighbours and the const queries. An edit that would reach outside
  /// the vertex's own neighbourhood (a triangle grown past the blocks' margin, a grid cell not made
  /// yet) is refused with Deferred() set; \a visit must then leave v as it found it, and v is
  /// visited again after the blocks, on one core. A mesh with fewer than 16 blocks is swept on one
  /// core, in index order.
  void ForEachVertexInBlocks(const std::function<void(int)>& visit);
  /// Was an edit on this thread, since the visit began, refused only because ForEachVertexInBlocks
  /// could not run it there (then v is visited again on one core)?
  static bool Deferred();

  /// Takes the vertices, triangles and index of \a other, a mesh on the same geometry (a copy
  /// kept to go back to). Between a mesh and a copy of it that has not been edited since (made
  /// by the copy constructor or by CopyStateFrom, either way round) only the triangles the mesh
  /// edited since and their corners are copied: the repairs go back to their best mesh after
  /// every stalled round, and copying a whole mesh of tens of thousands of triangles each time
  /// took more than the repairs themselves. Either way the state is the same, to the order of
  /// every vertex's star.
  void CopyStateFrom(const EditableMesh& other);
  /// Puts v back where an earlier Move found it (no projection, no checks).
  void Restore(int v, const Vec3& x, const Vec3& normal, int hint);

  /// \a region and the live triangles that share a vertex with it (one ring more), sorted.
  std::vector<int> Grown(const std::vector<int>& region) const;
  /// \a region with the star of each vertex its outline passes twice taken in, until the outline
  /// passes none twice or the region has more than \a maxTriangles; sorted. Round a crumple on a
  /// wafer thinner than an edge, a region grown ring by ring wraps round the wafer's rim and
  /// touches itself there, and its outline is no simple loop to fill.
  std::vector<int> Unpinched(const std::vector<int>& region, size_t maxTriangles) const;
  /// Distinct neighbours of v, in no particular order.
  void Neighbours(int v, std::vector<int>& out) const;
  /// Live triangles, compacted.
  std::vector<std::array<int, 3>> LiveTriangles() const;

  ///@{
  /// The mesh as the edits leave it (read only: every change goes through an edit, which keeps
  /// the stars, the grid and the log current).
  const Vec3& Position(int v) const { return X[v]; }
  const std::vector<Vec3>& Positions() const { return X; }
  size_t VertexCount() const { return X.size(); }
  const std::array<int, 3>& Corners(int t) const { return T[t]; }
  const std::vector<std::array<int, 3>>& Triangles() const { return T; }
  size_t TriangleCount() const { return T.size(); }
  bool IsDead(int t) const { return Dead[t] != 0; }
  const std::vector<char>& DeadTriangles() const { return Dead; }
  bool IsVertexDead(int v) const { return VertexDead[v] != 0; }
  const std::vector<int>& StarOf(int v) const { return Star[v]; }
  /// The geometry's frame normal at v (VirtualGeometry::FrameNormal).
  const Vec3& FrameNormal(int v) const { return Normal[v]; }
  /// The flat triangle v is located on.
  int HintOf(int v) const { return Hint[v]; }
  ///@}

  ///@{
  /// Triangles edited (changed, born or killed) since a caller last cleared the log, for figures
  /// kept per triangle; in no order, with repeats, and after CopyStateFrom cut the mesh back,
  /// some past its end. Only kept while EditedEverything is false: a new mesh, a whole copy, or
  /// a log grown longer than the triangles set it, meaning every triangle may have changed.
  const std::vector<int>& EditLog() const { return Edited; }
  bool EditedEverything() const { return EditedAll; }
  void ClearEditLog()
  {
    Edited.clear();
    EditedAll = false;
  }
  ///@}

  /// Calls \a f(t) for each live triangle listed in a cell of the spatial index that \a box
  /// overlaps (a triangle listed in several of them comes several times).
  template<typename F>
  void ForEachTriangleListed(const Box& box, F&& f) const
  {
    Grid.ForEachListed(box,
      [&](int t)
      {
        if (!Dead[t])
        {
          f(t);
        }
      });
  }

private:
  std::vector<Vec3> X;      ///< vertex positions (on the virtual geometry)
  std::vector<Vec3> Normal; ///< the geometry's frame normals
  std::vector<int> Hint;    ///< flat triangle of each vertex's location
  std::vector<std::array<int, 3>> T;
  std::vector<char> Dead, VertexDead;
  std::vector<std::vector<int>> Star; ///< triangles around each vertex
  std::vector<int> Edited;            ///< see EditLog
  bool EditedAll = true;

  /// Logs an edit of triangle t (see Edited and Journal); in ForEachVertexInBlocks, in the block's
  /// own log, taken in block order after each colour.
  void LogEdit(int t);
  /// In ForEachVertexInBlocks: may the triangles \a corners (the new star of the vertex being
  /// visited, or its old one) be written on this thread? They must lie within the vertex's own
  /// neighbourhood, and, where they leave the grid cells listing them, enter cells that exist.
  bool WithinBlock(const std::vector<std::array<Vec3, 3>>& corners,
    const std::vector<int>& star) const;
  /// The whole state of \a other, taken as a copy of it.
  void CopyAll(const EditableMesh& other);
  /// Triangles \a touched (and their corners, before and after) and any vertices and triangles
  /// \a other has beyond this mesh's taken from \a other, this mesh cut to its size: the rest
  /// is the same in both. The touched triangles are logged as edited.
  void CopyTouched(const EditableMesh& other, const int* touched, size_t count);

  /// Every triangle ever edited (changed, born or killed, with repeats), in order: what a copy
  /// linked to this mesh lacks is what was logged after the link's position.
  std::vector<int> Journal;
  /// This mesh's identity for such links (from 1 up): a fresh one when its whole state is
  /// replaced, which unlinks the copies made of it before.
  uint64_t Id = 0;
  /// The mesh this one is an unedited copy of, and that mesh's journal length when it was (0:
  /// none). Mutable: copying this mesh back into its source moves the link on.
  mutable uint64_t SourceId = 0;
  mutable size_t SourceAt = 0;
  std::vector<uint32_t> TouchMark; ///< scratch for CopyTouched
  uint32_t TouchStamp = 0;

  /// Projects x onto the geometry: position, frame normal, and the flat triangle (returned).
  int Place(const Vec3& x, int hint, Vec3& p, Vec3& n) const;

  /// Chains directed edges head to tail into \a loop: false unless they make one loop that
  /// passes no vertex twice and uses every edge.
  static bool ChainOutline(const std::vector<std::pair<int, int>>& edges, std::vector<int>& loop);
  /// Puts triangles \a ids (no more than \a old has) in the slots of \a old; the slots left
  /// over die. Stars and the spatial index follow.
  void ReplaceTriangles(const std::vector<int>& old, const std::vector<std::array<int, 3>>& ids);
  /// Ear clipping of a hole's outline \a loop (in the orientation of the triangles it bounded)
  /// in the plane through \a origin across \a normal: ears convex there, holding no other loop
  /// vertex, adding no edge a triangle outside \a removed has, facing the surface; the best
  /// smallest angle first. False when the outline does not clip so.
  bool FillHole(const std::vector<int>& loop,
    const Vec3& origin,
    const Vec3& normal,
    double cosMaxTurn,
    const std::vector<int>& removed,
    std::vector<std::array<int, 3>>& ids,
    std::vector<std::array<Vec3, 3>>& corners) const;

  /// Triangles between two outlines \a a and \a b of a band (each in the orientation of the
  /// triangles it bounded), \a a walked forward and \a b backward from its vertex nearest a's
  /// first, each step taking the triangle with the shorter new edge of the two that advance one
  /// outline: facing the way the triangles outside \a removed do at its corners, adding no edge
  /// one of them has. False when a step has neither.
  bool StitchLoops(const std::vector<int>& a,
    const std::vector<int>& b,
    double cosMaxTurn,
    const std::vector<int>& removed,
    std::vector<std::array<int, 3>>& ids,
    std::vector<std::array<Vec3, 3>>& corners) const;
  /// Is ab an edge of a triangle not in \a removed (one that stays)?
  bool HasKeptEdge(int a, int b, const std::vector<int>& removed) const;
  /// Chains directed edges head to tail into loops: false unless each vertex starts at most one
  /// edge and every edge is used (ChainOutline's rule for each loop).
  static bool ChainOutlines(const std::vector<std::pair<int, int>>& edges,
    std::vector<std::vector<int>>& loops);

  /// The normal of the input triangle under \a x (located from vertex \a near's hint).
  Vec3 InputNormalUnder(const Vec3& x, int near) const;
  /// Move and Displace: v to \a p with frame normal \a n on flat triangle \a hint, when its
  /// star stays unfolded and clear.
  bool MoveTo(int v,
    const Vec3& p,
    const Vec3& n,
    int hint,
    double cosMaxTurn,
    bool untangle,
    bool orNoWorse);
  /// Would moving v to x keep every triangle of its star (but \a skip1, \a skip2) unfolded?
  /// (With \a orNoWorse, or turning no farther than before: see Move.)
  bool StarStaysValid(int v,
    const Vec3& x,
    int skip1,
    int skip2,
    double cosMaxTurn,
    bool orNoWorse = false) const;

  /// Would the triangles \a ids at \a corners, replacing \a replaced, stay clear of every other
  /// triangle and of each other?
  /// How many intersections (up to \a limit) the triangles \a ids at \a corners, replacing
  /// \a replaced, would have with the others and among themselves.
  int Clashes(const std::vector<std::array<int, 3>>& ids,
    const std::vector<std::array<Vec3, 3>>& corners,
    const std::vector<int>& replaced,
    int limit);
  bool StaysClear(const std::vector<std::array<int, 3>>& ids,
    const std::vector<std::array<Vec3, 3>>& corners,
    const std::vector<int>& replaced);
  /// Untangling: would the triangles \a ids at \a corners cut through fewer others than the
  /// \a replaced ones do now (with \a orAsMany, no more)?
  bool ClashesLess(const std::vector<std::array<int, 3>>& ids,
    const std::vector<std::array<Vec3, 3>>& corners,
    const std::vector<int>& replaced,
    bool orAsMany = false);
  /// Keeps the spatial index current after triangle t changed (or was born).
  void Reindex(int t);
  void Unindex(int t);

  /// The smallest angle a split may make, radians (one degree).
  static constexpr double MinimumSplitAngle = 1.0 * 3.14159265358979323846 / 180.0;

  const VirtualGeometry& Geometry;
  TriangleGrid Grid; ///< of the live triangles, for the self-intersection checks
  /// What the clash and nearest-triangle searches read of each triangle they meet, kept
  /// together: the grid lists triangles in no spatial order, so three arrays cost three cache
  /// misses per candidate where one record costs one.
  struct Slot
  {
    Box Bounds;
    uint32_t Queried = 0;  ///< the search that last met it
    uint32_t Replaced = 0; ///< the edit that last replaced it
  };
  std::vector<Slot> Slots;
  /// Stamps, one per search: atomic, so that searches on several threads at once
  /// (ForEachVertexInBlocks) never share one.
  std::atomic<uint32_t> QueryCounter{ 0 }, ReplacedStamp{ 0 };
  mutable std::vector<uint32_t> Mark;
  mutable std::atomic<uint32_t> Stamp{ 0 };
  /// ForEachVertexInBlocks is running: edits check WithinBlock, log per block and take the
  /// visiting thread's scratch, not Scratch.
  bool InBlocks = false;
  EditScratch Scratch;
};
}

#endif
