#include "RASurfaceFairing.h"

#include "RAMeshImprovement.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>

namespace ra
{
namespace
{
/// Taubin's pair (Taubin 1995, "A signal processing approach to fair surface design"): a
/// shrinking step λ and an inflating step μ with |μ| a little larger, so that the pass band
/// k_PB = 1/λ + 1/μ ≈ 0.1 keeps the shape and removes the ridges.
constexpr double Lambda = 0.5, Mu = -0.53;
/// A move may turn a triangle's normal by this much at most: a fold is never the smoother shape.
constexpr double MaximumNormalTurn = 60.0 / Degrees;
/// Rounds of the common offset that restores the volume (vertices at their bound do not move,
/// so the others take up the rest).
constexpr int VolumeRounds = 3;
/// Rounds of putting vertices back around crossing triangles before the whole fairing is undone.
constexpr int UntangleRounds = 8;

/// Vertex stars and neighbours as compressed rows.
struct Adjacency
{
  std::vector<int> StarStart, Stars, RingStart, Rings;

  Adjacency(size_t vertices, const std::vector<std::array<int, 3>>& triangles)
  {
    StarStart.assign(vertices + 1, 0);
    for (const auto& t : triangles)
    {
      for (int v : t)
      {
        ++StarStart[v + 1];
      }
    }
    for (size_t v = 0; v < vertices; ++v)
    {
      StarStart[v + 1] += StarStart[v];
    }
    Stars.resize(StarStart[vertices]);
    std::vector<int> cursor(StarStart.begin(), StarStart.end() - 1);
    for (size_t f = 0; f < triangles.size(); ++f)
    {
      for (int v : triangles[f])
      {
        Stars[cursor[v]++] = static_cast<int>(f);
      }
    }
    RingStart.assign(vertices + 1, 0);
    std::vector<int> ring;
    for (size_t v = 0; v < vertices; ++v)
    {
      ring.clear();
      for (int i = StarStart[v]; i < StarStart[v + 1]; ++i)
      {
        for (int u : triangles[Stars[i]])
        {
          if (u != static_cast<int>(v))
          {
            ring.push_back(u);
          }
        }
      }
      std::sort(ring.begin(), ring.end());
      ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
      Rings.insert(Rings.end(), ring.begin(), ring.end());
      RingStart[v + 1] = static_cast<int>(Rings.size());
    }
  }
};

class Fairing
{
public:
  Fairing(std::vector<Vec3>& points,
    const std::vector<std::array<int, 3>>& triangles,
    const FairingOptions& options)
    : P(points)
    , T(triangles)
    , Options(options)
    , Start(points)
    , Adj(points.size(), triangles)
    , CosMaxTurn(std::cos(MaximumNormalTurn))
    , CosMinimumAngle(std::cos(options.MinimumAngle / Degrees) - CosineMargin)
    , CosMaximumAngle(std::cos(options.MaximumAngle / Degrees) + CosineMargin)
  {
  }

  FairingReport Run()
  {
    FairingReport report;
    const double volume = EnclosedVolume(P, T);
    report.RoughnessBefore = MeanNormalDeviation(P, T);
    if (Options.MaximumDisplacement <= 0 || T.empty() ||
      CountSelfIntersections(P, T, this->Cell()) > 0)
    {
      report.RoughnessAfter = report.RoughnessBefore;
      return report;
    }
    for (int i = 0; i < Options.Iterations; ++i)
    {
      for (double step : { Lambda, Mu })
      {
        this->Step(step);
      }
    }
    if (Options.PreserveVolume)
    {
      for (int round = 0; round < VolumeRounds; ++round)
      {
        this->Offset(volume);
      }
    }
    if (!this->Untangle(report))
    {
      P = Start; // crossings remained: the input, as it was
      report.Undone = P.size();
    }
    for (size_t v = 0; v < P.size(); ++v)
    {
      report.LargestDisplacement = std::max(report.LargestDisplacement, Distance(P[v], Start[v]));
    }
    report.RoughnessAfter = MeanNormalDeviation(P, T);
    return report;
  }

private:
  std::vector<Vec3>& P;
  const std::vector<std::array<int, 3>>& T;
  const FairingOptions& Options;
  const std::vector<Vec3> Start;
  const Adjacency Adj;
  const double CosMaxTurn;
  /// The angle bounds' cosines, narrowed far above rounding for the quick test, so that what it
  /// passes the arctangents would pass too.
  static constexpr double CosineMargin = 1e-9;
  const double CosMinimumAngle, CosMaximumAngle;
  std::vector<Vec3> Target;

  double Cell() const
  {
    double sum = 0;
    for (const auto& t : T)
    {
      sum += Distance(P[t[0]], P[t[1]]);
    }
    return std::max(1e-6, sum / static_cast<double>(T.size()));
  }

  /// \a x, pulled back to within the bound of vertex \a v's start.
  Vec3 Bounded(int v, const Vec3& x) const
  {
    const Vec3 off = x - Start[v];
    const double d = Norm(off);
    return d <= Options.MaximumDisplacement ? x
                                            : Start[v] + off * (Options.MaximumDisplacement / d);
  }

  /// May vertex \a v move to \a x? Each triangle of its star keeps its angles within the bounds
  /// (or no further outside them than now) and turns its normal less than MaximumNormalTurn.
  bool Allows(int v, const Vec3& x) const
  {
    for (int i = Adj.StarStart[v]; i < Adj.StarStart[v + 1]; ++i)
    {
      const auto& t = T[Adj.Stars[i]];
      std::array<Vec3, 3> now{ P[t[0]], P[t[1]], P[t[2]] }, then = now;
      for (int k = 0; k < 3; ++k)
      {
        if (t[k] == v)
        {
          then[k] = x;
        }
      }
      const Vec3 before = AreaVector(now[0], now[1], now[2]);
      const Vec3 after = AreaVector(then[0], then[1], then[2]);
      if (IsDegenerate(after, then[0], then[1], then[2]) ||
        Dot(before, after) < CosMaxTurn * Norm(before) * Norm(after))
      {
        return false;
      }
      if (!OutsideAngles(then[0], then[1], then[2], CosMinimumAngle, CosMaximumAngle))
      {
        continue;
      }
      const auto a0 = Angles(now[0], now[1], now[2]), a1 = Angles(then[0], then[1], then[2]);
      const double lowest =
        std::min(Options.MinimumAngle / Degrees, *std::min_element(a0.begin(), a0.end()));
      const double highest =
        std::max(Options.MaximumAngle / Degrees, *std::max_element(a0.begin(), a0.end()));
      if (*std::min_element(a1.begin(), a1.end()) < lowest ||
        *std::max_element(a1.begin(), a1.end()) > highest)
      {
        return false;
      }
    }
    return true;
  }

  /// One Laplacian step of weight \a step: every target from the same positions (so the order
  /// of the vertices does not matter), then each move made where it is allowed.
  void Step(double step)
  {
    Target.resize(P.size());
    vtkSMPTools::For(0,
      static_cast<vtkIdType>(P.size()),
      [&](vtkIdType first, vtkIdType last)
      {
        for (vtkIdType v = first; v < last; ++v)
        {
          const int begin = Adj.RingStart[v], end = Adj.RingStart[v + 1];
          Vec3 mean;
          for (int i = begin; i < end; ++i)
          {
            mean += P[Adj.Rings[i]];
          }
          Target[v] = end > begin ? P[v] + (mean / (end - begin) - P[v]) * step : P[v];
        }
      });
    this->MoveTowardTargets();
  }

  /// Each vertex to its target, within the bound, where the angles allow it (and MayMove, unless
  /// \a everyVertex: the volume's offset is a hundredth of a millimetre and may move them all).
  void MoveTowardTargets(bool everyVertex = false)
  {
    for (size_t v = 0; v < P.size(); ++v)
    {
      const Vec3 x = this->Bounded(static_cast<int>(v), Target[v]);
      if (this->Allows(static_cast<int>(v), x) &&
        (everyVertex || !Options.MayMove || Options.MayMove(static_cast<int>(v), x)))
      {
        P[v] = x;
      }
    }
  }

  /// Moves every vertex along its normal by the common offset that would restore \a volume.
  void Offset(double volume)
  {
    std::vector<Vec3> normal(P.size());
    double area = 0;
    for (const auto& t : T)
    {
      const Vec3 n = AreaVector(P[t[0]], P[t[1]], P[t[2]]);
      area += 0.5 * Norm(n);
      for (int v : t)
      {
        normal[v] += n;
      }
    }
    const double offset = (volume - EnclosedVolume(P, T)) / std::max(area, 1e-300);
    Target.resize(P.size());
    for (size_t v = 0; v < P.size(); ++v)
    {
      Target[v] = Norm(normal[v]) > 0 ? P[v] + Normalized(normal[v]) * offset : P[v];
    }
    this->MoveTowardTargets(true);
  }

  /// Puts back the corners of crossing triangles, and their neighbours, until none cross and no
  /// triangle is outside the angle bounds that was inside them; false if that does not settle.
  bool Untangle(FairingReport& report)
  {
    const double cell = this->Cell();
    for (int round = 0; round < UntangleRounds; ++round)
    {
      std::vector<char> back(P.size(), 0);
      bool any = false;
      for (const auto& pair : IntersectingPairs(P, T, cell, nullptr))
      {
        for (int f : { pair.first, pair.second })
        {
          for (int v : T[f])
          {
            back[v] = 1;
            any = true;
          }
        }
      }
      for (size_t f = 0; f < T.size(); ++f)
      {
        if (this->LeftTheBounds(static_cast<int>(f)))
        {
          for (int v : T[f])
          {
            back[v] = 1;
            any = true;
          }
        }
      }
      if (!any)
      {
        return true;
      }
      for (size_t v = 0; v < P.size(); ++v)
      {
        if (back[v])
        {
          for (int i = Adj.RingStart[v]; i < Adj.RingStart[v + 1]; ++i)
          {
            back[Adj.Rings[i]] |= 2;
          }
        }
      }
      for (size_t v = 0; v < P.size(); ++v)
      {
        if (back[v] && Distance(P[v], Start[v]) > 0)
        {
          P[v] = Start[v];
          ++report.Undone;
        }
      }
    }
    return false;
  }

  /// Is triangle \a f outside the angle bounds now, where it was inside them at the start?
  bool LeftTheBounds(int f) const
  {
    const auto& t = T[f];
    auto outside = [&](const std::vector<Vec3>& p)
    {
      const auto a = Angles(p[t[0]], p[t[1]], p[t[2]]);
      return *std::min_element(a.begin(), a.end()) < Options.MinimumAngle / Degrees ||
        *std::max_element(a.begin(), a.end()) > Options.MaximumAngle / Degrees;
    };
    return outside(P) && !outside(Start);
  }
};
}

FairingReport FairSurface(std::vector<Vec3>& points,
  const std::vector<std::array<int, 3>>& triangles,
  const FairingOptions& options)
{
  return Fairing(points, triangles, options).Run();
}

double MeanNormalDeviation(const std::vector<Vec3>& points,
  const std::vector<std::array<int, 3>>& triangles)
{
  std::vector<std::pair<uint64_t, int>> edges;
  edges.reserve(3 * triangles.size());
  for (size_t f = 0; f < triangles.size(); ++f)
  {
    const auto& t = triangles[f];
    for (int k = 0; k < 3; ++k)
    {
      const int a = t[k], b = t[(k + 1) % 3];
      edges.emplace_back(EdgeKey(std::min(a, b), std::max(a, b)), static_cast<int>(f));
    }
  }
  std::sort(edges.begin(), edges.end());
  double sum = 0;
  size_t count = 0;
  for (size_t i = 0; i + 1 < edges.size(); ++i)
  {
    if (edges[i].first != edges[i + 1].first)
    {
      continue;
    }
    const auto& s = triangles[edges[i].second];
    const auto& t = triangles[edges[i + 1].second];
    const Vec3 m = Normalized(AreaVector(points[s[0]], points[s[1]], points[s[2]]));
    const Vec3 n = Normalized(AreaVector(points[t[0]], points[t[1]], points[t[2]]));
    sum += std::acos(std::clamp(Dot(m, n), -1.0, 1.0)) * Degrees;
    ++count;
    ++i;
  }
  return count > 0 ? sum / static_cast<double>(count) : 0.0;
}
}
