#include "RAContourRepair.h"

#include <geos_c.h>

#include <algorithm>
#include <functional>
#include <memory>

namespace ra
{
namespace
{
/// One GEOS context and the geometries made in it, freed together.
class Geos
{
public:
  Geos()
    : Handle(GEOS_init_r())
  {
  }
  ~Geos()
  {
    for (GEOSGeometry* g : this->Owned)
    {
      GEOSGeom_destroy_r(this->Handle, g);
    }
    GEOS_finish_r(this->Handle);
  }
  Geos(const Geos&) = delete;
  Geos& operator=(const Geos&) = delete;

  /// Takes ownership of \a g (null passes through).
  GEOSGeometry* Keep(GEOSGeometry* g)
  {
    if (g)
    {
      this->Owned.push_back(g);
    }
    return g;
  }

  /// A polygon of one ring (nullptr for fewer than 3 points).
  GEOSGeometry* Polygon(const std::vector<ContourPoint>& loop)
  {
    if (loop.size() < 3)
    {
      return nullptr;
    }
    GEOSCoordSequence* seq = GEOSCoordSeq_create_r(this->Handle, loop.size() + 1, 2);
    for (unsigned i = 0; i <= loop.size(); ++i)
    {
      const ContourPoint& p = loop[i % loop.size()];
      GEOSCoordSeq_setXY_r(this->Handle, seq, i, p[0], p[1]);
    }
    GEOSGeometry* ring = GEOSGeom_createLinearRing_r(this->Handle, seq);
    return ring ? this->Keep(GEOSGeom_createPolygon_r(this->Handle, ring, nullptr, 0)) : nullptr;
  }

  /// The area a loop encloses, whichever way its parts wind (GEOS's "structure" repair).
  GEOSGeometry* Valid(GEOSGeometry* polygon)
  {
    GEOSMakeValidParams* params = GEOSMakeValidParams_create_r(this->Handle);
    GEOSMakeValidParams_setMethod_r(this->Handle, params, GEOS_MAKE_VALID_STRUCTURE);
    GEOSMakeValidParams_setKeepCollapsed_r(this->Handle, params, 0);
    GEOSGeometry* valid = GEOSMakeValidWithParams_r(this->Handle, polygon, params);
    GEOSMakeValidParams_destroy_r(this->Handle, params);
    return this->Keep(valid);
  }

  double Area(const GEOSGeometry* g)
  {
    double area = 0;
    return g && GEOSArea_r(this->Handle, g, &area) ? area : 0.0;
  }

  /// Calls \a f on each polygon of \a g (a polygon, multipolygon or collection).
  void EachPolygon(const GEOSGeometry* g, const std::function<void(const GEOSGeometry*)>& f)
  {
    if (!g)
    {
      return;
    }
    const int type = GEOSGeomTypeId_r(this->Handle, g);
    if (type == GEOS_POLYGON)
    {
      f(g);
    }
    else if (type == GEOS_MULTIPOLYGON || type == GEOS_GEOMETRYCOLLECTION)
    {
      for (int i = 0; i < GEOSGetNumGeometries_r(this->Handle, g); ++i)
      {
        this->EachPolygon(GEOSGetGeometryN_r(this->Handle, g, i), f);
      }
    }
  }

  /// The ring as loop points (its closing point dropped).
  std::vector<ContourPoint> Points(const GEOSGeometry* ring)
  {
    const GEOSCoordSequence* seq = GEOSGeom_getCoordSeq_r(this->Handle, ring);
    unsigned n = 0;
    GEOSCoordSeq_getSize_r(this->Handle, seq, &n);
    std::vector<ContourPoint> points;
    for (unsigned i = 0; i + 1 < n; ++i)
    {
      double x = 0, y = 0;
      GEOSCoordSeq_getXY_r(this->Handle, seq, i, &x, &y);
      points.push_back({ x, y });
    }
    return points;
  }

  GEOSContextHandle_t Handle;

private:
  std::vector<GEOSGeometry*> Owned;
};

/// Twice the signed area of a loop.
double Area2(const std::vector<ContourPoint>& p)
{
  double a = 0;
  for (size_t i = 0; i < p.size(); ++i)
  {
    const ContourPoint& u = p[i];
    const ContourPoint& v = p[(i + 1) % p.size()];
    a += u[0] * v[1] - v[0] * u[1];
  }
  return a;
}
} // namespace

bool RepairContours(std::vector<std::vector<ContourPoint>>& loops,
  double gap,
  ContourRepairs& repairs,
  std::string& error)
{
  Geos geos;
  GEOSContextHandle_t h = geos.Handle;
  // Each loop's own area.
  std::vector<GEOSGeometry*> regions;
  for (const auto& loop : loops)
  {
    GEOSGeometry* polygon = geos.Polygon(loop);
    if (!polygon)
    {
      ++repairs.Dropped;
      continue;
    }
    const bool simple = GEOSisValid_r(h, polygon) == 1;
    GEOSGeometry* region = simple ? polygon : geos.Valid(polygon);
    if (!region || geos.Area(region) <= 0)
    {
      ++repairs.Dropped;
      continue;
    }
    repairs.SelfCrossing += !simple;
    regions.push_back(region);
  }
  // Identical loops count once.
  std::vector<GEOSGeometry*> distinct;
  for (GEOSGeometry* r : regions)
  {
    const bool seen = std::any_of(distinct.begin(),
      distinct.end(),
      [&](GEOSGeometry* d) { return GEOSEquals_r(h, d, r) == 1; });
    repairs.Duplicates += seen;
    if (!seen)
    {
      distinct.push_back(r);
    }
  }
  // Depth: how many other loops hold each; loops that partly overlap share a depth and unite.
  const size_t n = distinct.size();
  std::vector<int> depth(n, 0);
  for (size_t i = 0; i < n; ++i)
  {
    for (size_t j = 0; j < n; ++j)
    {
      if (i != j && GEOSCovers_r(h, distinct[j], distinct[i]) == 1)
      {
        ++depth[i];
      }
    }
  }
  for (size_t i = 0; i < n; ++i)
  {
    for (size_t j = i + 1; j < n; ++j)
    {
      if (depth[i] == depth[j] && GEOSIntersects_r(h, distinct[i], distinct[j]) == 1 &&
        GEOSTouches_r(h, distinct[i], distinct[j]) == 0)
      {
        ++repairs.Overlapping;
      }
    }
  }
  // Material: depth 0, less depth 1, with depth 2, less depth 3, ...
  const int deepest = n ? *std::max_element(depth.begin(), depth.end()) : 0;
  GEOSGeometry* material = geos.Keep(GEOSGeom_createEmptyPolygon_r(h));
  for (int d = 0; d <= deepest; ++d)
  {
    std::vector<GEOSGeometry*> level;
    for (size_t i = 0; i < n; ++i)
    {
      if (depth[i] == d)
      {
        level.push_back(GEOSGeom_clone_r(h, distinct[i]));
      }
    }
    if (level.empty())
    {
      continue;
    }
    GEOSGeometry* collection = geos.Keep(GEOSGeom_createCollection_r(
      h, GEOS_GEOMETRYCOLLECTION, level.data(), static_cast<unsigned>(level.size())));
    GEOSGeometry* united = geos.Keep(GEOSUnaryUnion_r(h, collection));
    material = geos.Keep(
      d % 2 == 0 ? GEOSUnion_r(h, material, united) : GEOSDifference_r(h, material, united));
    if (!material)
    {
      error = "the contour repair failed (GEOS)";
      return false;
    }
  }
  // Rings that touch (a hole meeting its outline at a point, two islands kissing) are pulled
  // apart by a hair: shrunk by the gap, then grown back by less, so the touch opens.
  auto touching = [&](const GEOSGeometry* g)
  {
    std::vector<std::vector<ContourPoint>> rings;
    geos.EachPolygon(g,
      [&](const GEOSGeometry* polygon)
      {
        rings.push_back(geos.Points(GEOSGetExteriorRing_r(h, polygon)));
        for (int k = 0; k < GEOSGetNumInteriorRings_r(h, polygon); ++k)
        {
          rings.push_back(geos.Points(GEOSGetInteriorRingN_r(h, polygon, k)));
        }
      });
    return rings;
  };
  std::vector<std::vector<ContourPoint>> rings = touching(material);
  bool touches = false;
  {
    // Distinct rings sharing a point: the boundary of the union is then not simple as rings.
    std::vector<ContourPoint> all;
    for (const auto& ring : rings)
    {
      std::vector<ContourPoint> sorted = ring;
      std::sort(sorted.begin(), sorted.end());
      sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
      all.insert(all.end(), sorted.begin(), sorted.end());
    }
    std::sort(all.begin(), all.end());
    touches = std::adjacent_find(all.begin(), all.end()) != all.end();
    for (const auto& ring : rings)
    {
      std::vector<ContourPoint> sorted = ring;
      std::sort(sorted.begin(), sorted.end());
      touches = touches || std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
    }
  }
  if (touches)
  {
    GEOSGeometry* shrunk = geos.Keep(GEOSBuffer_r(h, material, -gap, 2));
    GEOSGeometry* grown = shrunk ? geos.Keep(GEOSBuffer_r(h, shrunk, 0.5 * gap, 2)) : nullptr;
    if (grown && geos.Area(grown) > 0)
    {
      material = grown;
      ++repairs.Touching;
      rings = touching(material);
    }
  }
  loops.clear();
  for (auto& ring : rings)
  {
    if (ring.size() >= 3 && Area2(ring) != 0.0)
    {
      loops.push_back(std::move(ring));
    }
  }
  return true;
}
}
