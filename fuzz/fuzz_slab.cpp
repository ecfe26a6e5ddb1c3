// Fuzz target: graph G of one slab (slab3d::build_graph) on two planes decoded from the
// bytes, with the degeneracies of section 4.2 made frequent by construction: points
// snapped to tiny integer or half-integer grids (collinear and cocircular runs), a few
// exponents, coordinates at the ends of the exact range (geom::kMinMagnitude and
// kMaxMagnitude), 1-ulp nudges of grid points, identical point sets on both planes (same
// or reversed ranks), upper points vertically above lower points, and upper points at the
// (rounded) Voronoi vertices of the lower plane. Byte 0 in [96, 127] (a range no earlier
// corpus file uses, so those decode as before) selects the extended styles: concentric
// lattice circles (cocircular rings, whose common centre is a Voronoi vertex), lattice
// lines (collinear runs), both also 1-ulp nudged and scaled to near kMaxMagnitude or
// kMinMagnitude; and one more relation: the upper plane is the lower one translated so
// that their bounding boxes touch along a side or at a corner.
//
// Checks: for the planes triangulated by delaunay2d, slab3d::check_slab_tiling (the tets
// tile the convex hull once and are perturbed-Delaunay); for the planes triangulated by
// the 2D brute force, the same check and, when both planes together have at most 11
// points, equality with the brute-force perturbed 3D Delaunay tetrahedrization.
//
// Input: byte 0 = coordinate style, byte 1 = relation of the upper plane to the lower,
// byte 2 = height of the slab, byte 3 = number of lower points; then two bytes per point
// (lower points first, then the upper points the relation calls for).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "degenerate.hpp"
#include "planes.hpp"
#include "slab_check.hpp"
#include "slab_graph.hpp"
#include "slab_testing.hpp"
#include "strata/delaunay2d/triangulation.hpp"
#include "strata/geom/predicates.hpp"

namespace {

using strata::geom::Point2;

struct Decoded {
  std::vector<Point2> lower, upper;
  double z0 = 0.0, z1 = 1.0;
};

// One coordinate from one byte in the given style.
double coordinate(int style, int b) {
  switch (style) {
    case 0: return b % 6;                                  // tiny integer grid
    case 1: return (b % 24) * 0.5;                         // half-integer grid
    case 2: return (b % 8) * ((b & 8) ? 0x1p-30 : 0x1p+30);  // two exponents
    case 3: return (b % 8) * 0x1p+147;                     // near kMaxMagnitude
    case 4: return (b % 8) * 0x1p-150;                     // near kMinMagnitude
    case 5: {                                              // grid point, maybe 1 ulp off
      const double x = (b % 16) * 0.5;
      if (x == 0.0) return 0.0;  // 1 ulp off 0 is a subnormal, outside the exact range
      if (b & 0x40) return std::nextafter(x, 1e300);
      if (b & 0x80) return std::nextafter(x, -1e300);
      return x;
    }
    case 6: {                                              // near the top, 1 ulp off
      const double x = (b % 8) * 0x1p+146;
      if (x == 0.0) return 0.0;
      return (b & 0x80) ? std::nextafter(x, 0.0) : x;
    }
    default: return 1.0 + ((b % 16) - 8) * 0x1p-52;        // 1-ulp steps around 1
  }
}

double slab_height(int style, int b) {
  const double h = 1 + b % 4;
  switch (style) {
    case 3: case 6: return h * 0x1p+140;
    case 4: return h * 0x1p-150;
    case 7: return h * 0x1p-52;
    default: return (b & 4) ? h * 0.125 : h;
  }
}

// Extended styles (byte 0 in [96, 127], style = byte 0 % 8): one point from two bytes.
Point2 extended_point(int style, int a, int b) {
  using strata::fuzz::nudge;
  // Styles 0, 1, 4, 5: rings; 2, 3, 6, 7: lines; 4, 6 scaled by 2^140 (coordinates up to
  // 46 * 2^140 < 2^146), 5, 7 by 2^-145 (down to 2^-146); 1-ulp nudges (bits 0x40, 0x80 of
  // a for x, of b for y) in styles 1 and 3, and in 4-7 when bit 0x20 of a is set.
  double x = 0, y = 0;
  if (style % 4 < 2) {
    const strata::fuzz::Ring& r = strata::fuzz::ring(a);
    const int k = b % r.n;
    const double half = (a & 0x10) ? 0.5 : 1.0;
    x = 8.0 + half * r.x[k];
    y = 8.0 + half * r.y[k];
  } else {
    int lx = 0, ly = 0;
    strata::fuzz::line_point(a, b % 16 - 8, lx, ly);
    x = lx;
    y = ly;
  }
  const double scale = style == 4 || style == 6 ? 0x1p+140 : style == 5 || style == 7 ? 0x1p-145 : 1.0;
  x *= scale;
  y *= scale;
  if (style == 1 || style == 3 || (style >= 4 && (a & 0x20))) {
    x = nudge(x, a);
    y = nudge(y, b);
  }
  return {x, y};
}

double extended_height(int style, int b) {
  const double h = (1 + b % 4) * ((b & 4) ? 0.125 : 1.0);
  return style == 4 || style == 6 ? h * 0x1p+140 : style == 5 || style == 7 ? h * 0x1p-145 : h;
}

void push_distinct(std::vector<Point2>& pts, Point2 p) {
  if (!strata::geom::in_exact_range(p)) return;
  if (std::find(pts.begin(), pts.end(), p) == pts.end()) pts.push_back(p);
}

Decoded decode(const uint8_t* data, size_t size) {
  Decoded d;
  if (size < 4) return d;
  const bool extended = data[0] >= 96 && data[0] < 128;
  const int style = data[0] % 8;
  const int relation = data[1] % (extended ? 6 : 5);
  d.z1 = extended ? extended_height(style, data[2]) : slab_height(style, data[2]);
  const size_t n_lower = 3 + data[3] % 20;
  size_t i = 4;
  auto next_point = [&](Point2& p) {
    if (i + 1 >= size) return false;
    p = extended ? extended_point(style, data[i], data[i + 1])
                 : Point2{coordinate(style, data[i]), coordinate(style, data[i + 1])};
    i += 2;
    return true;
  };
  Point2 p;
  while (d.lower.size() < n_lower && next_point(p)) push_distinct(d.lower, p);
  switch (relation) {
    case 0:  // independent upper plane
      while (d.upper.size() < 24 && next_point(p)) push_distinct(d.upper, p);
      break;
    case 1:  // identical point set, same ranks
      d.upper = d.lower;
      break;
    case 2:  // identical point set, other ranks
      d.upper.assign(d.lower.rbegin(), d.lower.rend());
      break;
    case 3: {  // a subset of the lower points (each kept if its bit is set), plus extras
      for (size_t k = 0; k < d.lower.size(); ++k) {
        const uint8_t bits = i < size ? data[i] : 0xff;
        if (bits >> (k % 8) & 1) d.upper.push_back(d.lower[k]);
        if (k % 8 == 7) ++i;
      }
      ++i;
      while (d.upper.size() < 24 && next_point(p)) push_distinct(d.upper, p);
      break;
    }
    case 5: {  // the lower points translated by the bounding box's width (bit 0 of the next
               // byte) and/or height (bit 1; neither: both): the boxes touch, plus extras
      double x0 = d.lower.empty() ? 0 : d.lower[0].x, x1 = x0;
      double y0 = d.lower.empty() ? 0 : d.lower[0].y, y1 = y0;
      for (const Point2& q : d.lower) {
        x0 = std::min(x0, q.x), x1 = std::max(x1, q.x);
        y0 = std::min(y0, q.y), y1 = std::max(y1, q.y);
      }
      const int how = i < size ? data[i++] % 4 : 0;
      const double dx = (how & 1) || how == 0 ? x1 - x0 : 0.0;
      const double dy = (how & 2) || how == 0 ? y1 - y0 : 0.0;
      for (const Point2& q : d.lower) push_distinct(d.upper, {q.x + dx, q.y + dy});
      while (d.upper.size() < 24 && next_point(p)) push_distinct(d.upper, p);
      break;
    }
    default: {  // upper points at the rounded circumcentres of lower Delaunay triangles
      const auto tri = strata::delaunay2d::Triangulation::from_points(d.lower);
      for (const auto& t : strata::test::brute_delaunay2(tri.points())) {
        const Point2 a = tri.points()[t[0]], b = tri.points()[t[1]], c = tri.points()[t[2]];
        const double bx = b.x - a.x, by = b.y - a.y, cx = c.x - a.x, cy = c.y - a.y;
        const double den = 2 * (bx * cy - by * cx);
        if (den == 0 || d.lower.size() > 12) break;
        const double b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
        push_distinct(d.upper, {a.x + (cy * b2 - by * c2) / den, a.y + (bx * c2 - cx * b2) / den});
      }
      while (d.upper.size() < 24 && next_point(p)) push_distinct(d.upper, p);
      break;
    }
  }
  return d;
}

[[noreturn]] void fail(const char* what, const std::string& message) {
  std::fprintf(stderr, "fuzz_slab: %s: %s\n", what, message.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace strata;
  const Decoded d = decode(data, size);
  static const bool trace = std::getenv("STRATA_FUZZ_TRACE") != nullptr;  // what a seed builds
  if (trace) {
    std::fprintf(stderr, "z1 %a, lower %zu upper %zu:", d.z1, d.lower.size(), d.upper.size());
    for (const Point2& q : d.lower) std::fprintf(stderr, " (%a, %a)", q.x, q.y);
    std::fprintf(stderr, " /");
    for (const Point2& q : d.upper) std::fprintf(stderr, " (%a, %a)", q.x, q.y);
    std::fprintf(stderr, "\n");
  }
  if (d.lower.size() < 3 || d.upper.size() < 3) return 0;
  if (test::all_collinear(d.lower) || test::all_collinear(d.upper)) return 0;
  const std::uint32_t section = size > 2 ? data[2] >> 4 : 0;

  // Planes from delaunay2d (ranks = vertex ids, by first occurrence = input order here).
  const auto tri_lo = delaunay2d::Triangulation::from_points(d.lower);
  const auto tri_up = delaunay2d::Triangulation::from_points(d.upper);
  const slab3d::PlaneMesh lo = slab3d::plane_mesh_from(tri_lo, d.z0, section);
  const slab3d::PlaneMesh up = slab3d::plane_mesh_from(tri_up, d.z1, section + 1);
  const slab3d::SlabTets g = slab3d::build_graph(lo, up);
  const slab3d::SlabCheck c = slab3d::check_slab_tiling(lo, up, g);
  if (!c.ok) fail("delaunay2d planes", c.message);

  // Planes from the 2D brute force, then the 3D brute force for small slabs.
  if (d.lower.size() + d.upper.size() <= 16) {
    const slab3d::PlaneMesh blo = test::brute_plane(d.lower, d.z0, section);
    const slab3d::PlaneMesh bup = test::brute_plane(d.upper, d.z1, section + 1);
    const slab3d::SlabTets bg = slab3d::build_graph(blo, bup);
    const slab3d::SlabCheck bc = slab3d::check_slab_tiling(blo, bup, bg);
    if (!bc.ok) fail("brute-force planes", bc.message);
    if (d.lower.size() + d.upper.size() <= 11) {
      if (test::rank_quads(blo, bup, bg) != test::brute_delaunay3(test::slab_points(blo, bup)))
        fail("brute-force planes", "tets differ from the brute-force 3D Delaunay");
    }
  }
  return 0;
}
