// Small geometry kernel shared by the mesh-processing filters (private to the module): a 3-vector,
// triangle measures, a triangle-triangle intersection test aware of shared vertices, and a uniform
// grid of triangles for local self-intersection queries.
#ifndef RAMeshGeometry_h
#define RAMeshGeometry_h

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace ra
{
constexpr double Pi = 3.14159265358979323846;
constexpr double TwoPi = 2 * Pi;
constexpr double Degrees = 180.0 / Pi; ///< degrees per radian

struct Vec3
{
  double X = 0, Y = 0, Z = 0;
  Vec3() = default;
  Vec3(double x, double y, double z)
    : X(x)
    , Y(y)
    , Z(z)
  {
  }
  double operator[](int i) const { return i == 0 ? X : (i == 1 ? Y : Z); }
  Vec3 operator+(const Vec3& o) const { return { X + o.X, Y + o.Y, Z + o.Z }; }
  Vec3 operator-(const Vec3& o) const { return { X - o.X, Y - o.Y, Z - o.Z }; }
  Vec3 operator*(double s) const { return { X * s, Y * s, Z * s }; }
  Vec3 operator/(double s) const { return { X / s, Y / s, Z / s }; }
  Vec3 operator-() const { return { -X, -Y, -Z }; }
  Vec3& operator+=(const Vec3& o)
  {
    X += o.X;
    Y += o.Y;
    Z += o.Z;
    return *this;
  }
  Vec3& operator-=(const Vec3& o)
  {
    X -= o.X;
    Y -= o.Y;
    Z -= o.Z;
    return *this;
  }
  Vec3& operator*=(double s)
  {
    X *= s;
    Y *= s;
    Z *= s;
    return *this;
  }
};

inline Vec3 operator*(double s, const Vec3& v)
{
  return v * s;
}
inline double Dot(const Vec3& a, const Vec3& b)
{
  return a.X * b.X + a.Y * b.Y + a.Z * b.Z;
}
inline Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return { a.Y * b.Z - a.Z * b.Y, a.Z * b.X - a.X * b.Z, a.X * b.Y - a.Y * b.X };
}
inline double Norm2(const Vec3& a)
{
  return Dot(a, a);
}
inline double Norm(const Vec3& a)
{
  return std::sqrt(Dot(a, a));
}
inline Vec3 Normalized(const Vec3& a)
{
  const double n = Norm(a);
  return n > 0 ? a / n : Vec3();
}
inline double Distance(const Vec3& a, const Vec3& b)
{
  return Norm(a - b);
}

/// Key of the directed edge a -> b (vertex ids below 2^32).
inline uint64_t EdgeKey(int a, int b)
{
  return static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32 | static_cast<uint32_t>(b);
}

/// Key of grid cell (x, y, z): 21 bits per axis, so cells of a millimetre cover two kilometres.
inline uint64_t CellKey(int64_t x, int64_t y, int64_t z)
{
  return (static_cast<uint64_t>(x) & 0x1FFFFF) | (static_cast<uint64_t>(y) & 0x1FFFFF) << 21 |
    (static_cast<uint64_t>(z) & 0x1FFFFF) << 42;
}

/// Grid cell (CellKey) -> the ids listed in it, by open addressing: linear probing in a
/// power-of-two table of keys mixed by a multiplicative hash. A lookup is a probe or two, where
/// std::unordered_map walks a bucket chain with a division per node (a front asks for tens of
/// cells per candidate triangle).
class CellTable
{
public:
  /// Empties the table, sized for about \a expected cells.
  void Clear(size_t expected)
  {
    size_t capacity = 64;
    while (capacity < 2 * expected)
    {
      capacity *= 2;
    }
    this->Keys.clear();
    this->Lists.clear();
    this->Rebuild(capacity);
  }

  /// The list of cell \a key, or null when the cell holds none.
  const std::vector<int>* Find(uint64_t key) const
  {
    for (size_t i = this->Home(key);; i = (i + 1) & this->Mask)
    {
      if (this->Keys[i] == key)
      {
        return &this->Lists[this->Index[i]];
      }
      if (this->Keys[i] == Empty)
      {
        return nullptr;
      }
    }
  }
  std::vector<int>* Find(uint64_t key)
  {
    return const_cast<std::vector<int>*>(static_cast<const CellTable*>(this)->Find(key));
  }

  /// The list of cell \a key, made empty when new.
  std::vector<int>& operator[](uint64_t key)
  {
    if (2 * (this->Lists.size() + 1) > this->Keys.size())
    {
      this->Rebuild(2 * this->Keys.size());
    }
    size_t i = this->Home(key);
    for (; this->Keys[i] != Empty; i = (i + 1) & this->Mask)
    {
      if (this->Keys[i] == key)
      {
        return this->Lists[this->Index[i]];
      }
    }
    this->Keys[i] = key;
    this->Index[i] = static_cast<int>(this->Lists.size());
    this->Lists.emplace_back();
    return this->Lists.back();
  }

private:
  static constexpr uint64_t Empty = ~uint64_t{ 0 }; // CellKey uses 63 bits
  size_t Home(uint64_t key) const { return (key * 0x9E3779B97F4A7C15ull) >> this->Shift; }

  /// A table of \a capacity slots (a power of two) holding the cells listed so far.
  void Rebuild(size_t capacity)
  {
    std::vector<uint64_t> keys = std::move(this->Keys);
    std::vector<int> index = std::move(this->Index);
    this->Keys.assign(capacity, Empty);
    this->Index.assign(capacity, -1);
    this->Mask = capacity - 1;
    this->Shift = 64;
    for (size_t c = capacity; c > 1; c /= 2)
    {
      --this->Shift;
    }
    for (size_t j = 0; j < keys.size(); ++j)
    {
      if (keys[j] != Empty)
      {
        size_t i = this->Home(keys[j]);
        while (this->Keys[i] != Empty)
        {
          i = (i + 1) & this->Mask;
        }
        this->Keys[i] = keys[j];
        this->Index[i] = index[j];
      }
    }
  }

  std::vector<uint64_t> Keys = std::vector<uint64_t>(64, Empty);
  std::vector<int> Index = std::vector<int>(64, -1);
  std::vector<std::vector<int>> Lists;
  size_t Mask = 63;
  int Shift = 58;
};

/// Twice the area vector of triangle abc (right-handed).
inline Vec3 AreaVector(const Vec3& a, const Vec3& b, const Vec3& c)
{
  return Cross(b - a, c - a);
}

/// A triangle is degenerate when its area is below this share of its two first edges' squared
/// lengths: relative, so that the rule holds at any scale.
constexpr double DegenerateAreaShare = 1e-12;

/// Is triangle abc, whose area vector is \a area, too flat to have a direction?
inline bool IsDegenerate(const Vec3& area, const Vec3& a, const Vec3& b, const Vec3& c)
{
  return !(Norm(area) > DegenerateAreaShare * (Norm2(b - a) + Norm2(c - a)));
}

/// Interior angles of triangle abc at a, b, c, in radians (0 for a degenerate corner).
inline std::array<double, 3> Angles(const Vec3& a, const Vec3& b, const Vec3& c)
{
  const Vec3* p[3] = { &a, &b, &c };
  std::array<double, 3> angle{};
  for (int k = 0; k < 3; ++k)
  {
    const Vec3 u = *p[(k + 1) % 3] - *p[k], v = *p[(k + 2) % 3] - *p[k];
    angle[k] = std::atan2(Norm(Cross(u, v)), Dot(u, v));
  }
  return angle;
}

/// A triangle's squared sides (side k opposite corner k) and its extreme corners: the smallest
/// angle lies opposite the shortest side and the largest opposite the longest (law of sines), so
/// the angle checks need only those two corners.
struct Sides
{
  const Vec3* P[3];
  double Squared[3];
  int Shortest, Longest;
  Sides(const Vec3& a, const Vec3& b, const Vec3& c)
    : P{ &a, &b, &c }
  {
    for (int k = 0; k < 3; ++k)
    {
      Squared[k] = Norm2(*P[(k + 2) % 3] - *P[(k + 1) % 3]);
    }
    Shortest = static_cast<int>(std::min_element(Squared, Squared + 3) - Squared);
    Longest = static_cast<int>(std::max_element(Squared, Squared + 3) - Squared);
  }
  /// The dot product of the two sides leaving corner k.
  double DotAt(int k) const { return Dot(*P[(k + 1) % 3] - *P[k], *P[(k + 2) % 3] - *P[k]); }
};

/// Is triangle abc outside the angle bounds whose cosines are \a cosMinimum and \a cosMaximum?
/// Cosines, no arctangent: only the corner opposite the shortest side can be below the bounds
/// and only the one opposite the longest above them. A side of length zero leaves a corner
/// without an angle: degenerate, so outside.
inline bool OutsideAngles(const Vec3& a,
  const Vec3& b,
  const Vec3& c,
  double cosMinimum,
  double cosMaximum)
{
  const Sides s(a, b, c);
  auto cosineAt = [&](int k)
  { return s.DotAt(k) / std::sqrt(s.Squared[(k + 1) % 3] * s.Squared[(k + 2) % 3]); };
  return s.Squared[s.Shortest] == 0 || Norm2(Cross(b - a, c - a)) == 0 ||
    cosineAt(s.Shortest) > cosMinimum || cosineAt(s.Longest) < cosMaximum;
}

/// Do triangles (i0, i1, i2) and (j0, j1, j2) with positions \a p, \a q intersect anywhere other
/// than in the vertices they share? The triangles are closed: touching counts, two distinct
/// vertices at one position count, and triangles sharing an edge count when folded flat onto each
/// other; degenerate triangles are taken as their sides. The same answers as CGAL's
/// self-intersection test: exact predicates, after a floating-point rejection of clearly
/// separated pairs (RATriangleIntersection.cxx).
bool TrianglesIntersect(const std::array<int, 3>& i,
  const std::array<Vec3, 3>& p,
  const std::array<int, 3>& j,
  const std::array<Vec3, 3>& q);

/// What the floating-point rejection of TrianglesIntersect needs of a triangle's plane, computed
/// once where one triangle is tested against many (a clash search tests each triangle it meets
/// against every new triangle near it).
struct TrianglePlane
{
  Vec3 Normal;      ///< (t1 - t0) x (t2 - t0), not normalised
  double Scale = 0; ///< the rounding margin per unit of distance
  double Sides = 0; ///< 1-norms of the two sides from t0
};
TrianglePlane PlaneOf(const std::array<Vec3, 3>& t);

/// TrianglesIntersect with the planes of \a p and \a q given (PlaneOf): the same answers.
bool TrianglesIntersect(const std::array<int, 3>& i,
  const std::array<Vec3, 3>& p,
  const TrianglePlane& pPlane,
  const std::array<int, 3>& j,
  const std::array<Vec3, 3>& q,
  const TrianglePlane& qPlane);

/// Closest point of triangle abc to x as barycentric coordinates (u, v, w); returns the squared
/// distance (Ericson, Real-Time Collision Detection, 5.1.5).
inline double ClosestPointOnTriangle(const Vec3& x,
  const Vec3& a,
  const Vec3& b,
  const Vec3& c,
  double& u,
  double& v,
  double& w)
{
  const Vec3 ab = b - a, ac = c - a, ap = x - a;
  const double d1 = Dot(ab, ap), d2 = Dot(ac, ap);
  auto result = [&](double uu, double vv, double ww)
  {
    u = uu;
    v = vv;
    w = ww;
    return Norm2(a * uu + b * vv + c * ww - x);
  };
  if (d1 <= 0 && d2 <= 0)
  {
    return result(1, 0, 0);
  }
  const Vec3 bp = x - b;
  const double d3 = Dot(ab, bp), d4 = Dot(ac, bp);
  if (d3 >= 0 && d4 <= d3)
  {
    return result(0, 1, 0);
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
  {
    const double s = d1 / (d1 - d3);
    return result(1 - s, s, 0);
  }
  const Vec3 cp = x - c;
  const double d5 = Dot(ab, cp), d6 = Dot(ac, cp);
  if (d6 >= 0 && d5 <= d6)
  {
    return result(0, 0, 1);
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
  {
    const double s = d2 / (d2 - d6);
    return result(1 - s, 0, s);
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
  {
    const double s = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return result(0, 1 - s, s);
  }
  const double denom = 1.0 / (va + vb + vc);
  const double vv = vb * denom, ww = vc * denom;
  return result(1 - vv - ww, vv, ww);
}

/// Axis-aligned box.
struct Box
{
  Vec3 Min{ HUGE_VAL, HUGE_VAL, HUGE_VAL }, Max{ -HUGE_VAL, -HUGE_VAL, -HUGE_VAL };
  void Add(const Vec3& p)
  {
    Min = { std::min(Min.X, p.X), std::min(Min.Y, p.Y), std::min(Min.Z, p.Z) };
    Max = { std::max(Max.X, p.X), std::max(Max.Y, p.Y), std::max(Max.Z, p.Z) };
  }
  /// No point added: the box covers nothing.
  bool Empty() const { return !(Min.X <= Max.X); }
  bool Overlaps(const Box& o) const
  {
    return Min.X <= o.Max.X && o.Min.X <= Max.X && Min.Y <= o.Max.Y && o.Min.Y <= Max.Y &&
      Min.Z <= o.Max.Z && o.Min.Z <= Max.Z;
  }
  /// Does this box hold all of \a o (an empty \a o included)?
  bool Contains(const Box& o) const
  {
    return o.Empty() ||
      (Min.X <= o.Min.X && o.Max.X <= Max.X && Min.Y <= o.Min.Y && o.Max.Y <= Max.Y &&
        Min.Z <= o.Min.Z && o.Max.Z <= Max.Z);
  }
  /// The largest side (0 for an empty box).
  double Side() const
  {
    return Empty() ? 0.0 : std::max({ Max.X - Min.X, Max.Y - Min.Y, Max.Z - Min.Z });
  }
};

/// Squared distance from \a x to box \a b (0 inside it).
inline double BoxDistance2(const Vec3& x, const Box& b)
{
  const double dx = std::max({ b.Min.X - x.X, 0.0, x.X - b.Max.X });
  const double dy = std::max({ b.Min.Y - x.Y, 0.0, x.Y - b.Max.Y });
  const double dz = std::max({ b.Min.Z - x.Z, 0.0, x.Z - b.Max.Z });
  return dx * dx + dy * dy + dz * dz;
}

inline Box TriangleBox(const std::array<Vec3, 3>& p)
{
  Box b;
  for (const Vec3& v : p)
  {
    b.Add(v);
  }
  return b;
}

/// Uniform grid of triangle ids, hashed so that only occupied cells cost memory (a surface fills
/// few cells of its bounding box): each triangle is listed in every cell its bounding box
/// overlaps. Insertions and removals are local, so meshes that change a few triangles at a time
/// (edge collapses, flips) keep it current cheaply.
class TriangleGrid
{
public:
  /// \a cell: cell size; \a expected: about how many triangles will be inserted.
  void Reset(double cell, size_t expected)
  {
    this->Inverse = 1.0 / std::max(cell, 1e-12);
    this->Cells.Clear(expected);
  }

  void Insert(int id, const Box& b)
  {
    this->Visit(b, true, [&](std::vector<int>& c) { c.push_back(id); });
  }

  void Remove(int id, const Box& b)
  {
    this->Visit(b,
      false,
      [&](std::vector<int>& c)
      {
        auto it = std::find(c.begin(), c.end(), id);
        if (it != c.end())
        {
          *it = c.back();
          c.pop_back();
        }
      });
  }

  /// Calls \a f(id) once for every triangle listed in a cell that \a b overlaps; \a stamp is a
  /// caller-owned scratch array (one entry per triangle id) used to skip repeats.
  template<typename F>
  void Query(const Box& b, std::vector<uint32_t>& stamp, uint32_t& counter, F&& f)
  {
    ++counter;
    this->Visit(b,
      false,
      [&](std::vector<int>& c)
      {
        for (int id : c)
        {
          if (stamp[id] != counter)
          {
            stamp[id] = counter;
            f(id);
          }
        }
      });
  }

  double CellSize() const { return 1.0 / this->Inverse; }

  /// Has every cell \a b overlaps been made (so that listing a triangle there adds no cell)?
  bool HasCells(const Box& b) const
  {
    bool all = true;
    this->ForEachCell(b, [&](uint64_t key) { all = all && this->Cells.Find(key) != nullptr; });
    return all;
  }

  /// Do boxes \a a and \a b cover the same cells (so a triangle moving from one to the other
  /// stays listed where it was)?
  bool SameCells(const Box& a, const Box& b) const
  {
    if (a.Empty() || b.Empty())
    {
      return a.Empty() && b.Empty();
    }
    for (int k = 0; k < 3; ++k)
    {
      if (std::floor(a.Min[k] * this->Inverse) != std::floor(b.Min[k] * this->Inverse) ||
        std::floor(a.Max[k] * this->Inverse) != std::floor(b.Max[k] * this->Inverse))
      {
        return false;
      }
    }
    return true;
  }

  /// Calls \a f(id) for every listing of a triangle in a cell that \a b overlaps (a triangle in
  /// several of them comes several times); for readers on several threads at once.
  template<typename F>
  void ForEachListed(const Box& b, F&& f) const
  {
    this->ForEachCell(b,
      [&](uint64_t key)
      {
        if (const std::vector<int>* listed = this->Cells.Find(key))
        {
          for (int id : *listed)
          {
            f(id);
          }
        }
      });
  }

private:
  /// Calls \a f(key) for every cell \a b overlaps (none for an empty box).
  template<typename F>
  void ForEachCell(const Box& b, F&& f) const
  {
    if (b.Empty())
    {
      return;
    }
    int64_t lo[3], hi[3];
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = static_cast<int64_t>(std::floor(b.Min[a] * this->Inverse));
      hi[a] = static_cast<int64_t>(std::floor(b.Max[a] * this->Inverse));
    }
    for (int64_t z = lo[2]; z <= hi[2]; ++z)
      for (int64_t y = lo[1]; y <= hi[1]; ++y)
        for (int64_t x = lo[0]; x <= hi[0]; ++x)
        {
          f(CellKey(x, y, z));
        }
  }

  template<typename F>
  void Visit(const Box& b, bool create, F&& f)
  {
    this->ForEachCell(b,
      [&](uint64_t key)
      {
        if (create)
        {
          f(this->Cells[key]);
          return;
        }
        if (std::vector<int>* listed = this->Cells.Find(key))
        {
          f(*listed);
        }
      });
  }

  double Inverse = 1;
  CellTable Cells;
};

/// How many pairs of triangles intersect other than in shared corners or edges
/// (TrianglesIntersect), on every core: the grid of cells \a cell wide is a sorted list of
/// (cell, triangle) entries, and each pair is tested only in the cell at the low corner of its
/// boxes' overlap (RASelfIntersections.cxx).
size_t CountSelfIntersections(const std::vector<Vec3>& points,
  const std::vector<std::array<int, 3>>& triangles,
  double cell);

/// The pairs CountSelfIntersections counts, as (i, j) with i the later triangle, triangles marked
/// in \a dead (when given) left out. In the order a one-core search that lists the triangles one
/// by one in a grid meets them (the later triangle, then the low corner of the two boxes' cells,
/// then the earlier triangle), the order the untangling has always mended them in.
std::vector<std::pair<int, int>> IntersectingPairs(const std::vector<Vec3>& points,
  const std::vector<std::array<int, 3>>& triangles,
  double cell,
  const std::vector<char>* dead);

/// One pair IntersectingPairs finds, with what orders it there: the later triangle, the low
/// corner (cells \a cell wide) of the two boxes' overlap, taken z, y, x, then the earlier one.
struct IntersectingPair
{
  int Later, Earlier;
  int64_t Corner[3];
  bool operator<(const IntersectingPair& o) const
  {
    if (Later != o.Later)
    {
      return Later < o.Later;
    }
    for (int a = 2; a >= 0; --a)
    {
      if (Corner[a] != o.Corner[a])
      {
        return Corner[a] < o.Corner[a];
      }
    }
    return Earlier < o.Earlier;
  }
};

/// IntersectingPairs with each pair's order, sorted.
std::vector<IntersectingPair> SortedIntersectingPairs(const std::vector<Vec3>& points,
  const std::vector<std::array<int, 3>>& triangles,
  double cell,
  const std::vector<char>* dead);

/// Triangles \a i and \a j, whose boxes are \a boxI and \a boxJ, as the whole search keys their
/// pair: the one to sort it by where the two intersect (TrianglesIntersect, the earlier first).
IntersectingPair KeyedPair(int i, int j, const Box& boxI, const Box& boxJ, double cell);
}

#endif
