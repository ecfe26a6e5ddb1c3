// Fuzz target: 2D Delaunay triangulation of point sets decoded from the bytes, snapped to
// a small integer grid or to a few distinct exponents so that collinear and cocircular
// points and duplicates are frequent, or built to be degenerate: concentric lattice
// circles (cocircular rings), lattice lines (collinear runs), coordinates at both ends of
// the exact range (geom::kMinMagnitude, kMaxMagnitude) and 1-ulp nudges of all of these.
// Checks Triangulation::validate() (exact perturbed empty circle across every edge,
// orientation, Euler), that incremental insertion in input order and from_points() give
// the same triangles, and for up to 10 distinct points equality with the brute-force
// perturbed Delaunay triangulation.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "d2d_brute.hpp"
#include "degenerate.hpp"
#include "strata/delaunay2d/triangulation.hpp"
#include "strata/geom/point.hpp"

namespace {

using strata::fuzz::nudge;

// One point from the bytes (a, b) of the style. Styles 0-3 are the original ones (their
// corpus files decode as before); 4-8 build the degeneracies by construction.
strata::geom::Point2 point(int style, int a, int b) {
  double x = 0, y = 0;
  switch (style) {
    case 0: x = a % 8; y = b % 8; break;                              // tiny grid
    case 1: x = (a % 32) * 0.5; y = (b % 32) * 0.5; break;            // half-integer grid
    case 2: x = (a % 16) * 0x1p-40; y = (b % 16) * 0x1p+40; break;     // unequal exponents
    case 3: x = (a - 128) * 0x1p-20 + 1.0; y = (b - 128) * 0x1p-20 + 1.0; break;  // ulp-ish
    case 4:  // grid of multiples of 2^147 (up to 7 * 2^147 < kMaxMagnitude), signs, 1-ulp nudges
      x = nudge((a % 8) * ((a & 8) ? -0x1p+147 : 0x1p+147), a);
      y = nudge((b % 8) * ((b & 8) ? -0x1p+147 : 0x1p+147), b);
      break;
    case 5:  // multiples of kMinMagnitude = 2^-150, signs, 1-ulp nudges
      x = nudge((a % 8) * ((a & 8) ? -0x1p-150 : 0x1p-150), a);
      y = nudge((b % 8) * ((b & 8) ? -0x1p-150 : 0x1p-150), b);
      break;
    case 6: {  // concentric cocircular rings, on the integer or half-integer grid, x 1-ulp nudges
      const strata::fuzz::Ring& r = strata::fuzz::ring(a);
      const int k = b % r.n;
      const double scale = (a & 0x10) ? 0.5 : 1.0;
      x = nudge(8.0 + scale * r.x[k], a);
      y = 8.0 + scale * r.y[k];
      break;
    }
    case 7: {  // collinear runs: t steps along one of 8 lattice lines, 1-ulp nudges of x
      int lx = 0, ly = 0;
      strata::fuzz::line_point(a, b % 16 - 8, lx, ly);
      x = nudge(lx, a);
      y = ly;
      break;
    }
    default:  // half-integer grid, 1-ulp nudges of both coordinates
      x = nudge((a % 16) * 0.5, a);
      y = nudge((b % 16) * 0.5, b);
      break;
  }
  return {x, y};
}

// Byte 0 picks the coordinate style: byte0 % 16 in 4..8 is that style, else byte0 % 4
// (the original four styles, so the existing corpus decodes unchanged); then two bytes
// per point. Points outside the exact range are dropped.
std::vector<strata::geom::Point2> decode(const uint8_t* data, size_t size) {
  std::vector<strata::geom::Point2> points;
  if (size < 1) return points;
  const int selector = data[0] % 16;
  const int style = (selector >= 4 && selector <= 8) ? selector : data[0] % 4;
  for (size_t i = 1; i + 1 < size && points.size() < 64; i += 2) {
    const strata::geom::Point2 p = point(style, data[i], data[i + 1]);
    if (strata::geom::in_exact_range(p)) points.push_back(p);
  }
  return points;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace strata;
  const std::vector<geom::Point2> points = decode(data, size);
  static const bool trace = std::getenv("STRATA_FUZZ_TRACE") != nullptr;  // what a seed builds
  if (trace) {
    std::fprintf(stderr, "%zu points:", points.size());
    for (const auto& q : points) std::fprintf(stderr, " (%a, %a)", q.x, q.y);
    std::fprintf(stderr, "\n");
  }
  delaunay2d::Triangulation incremental;
  for (const auto& p : points) incremental.insert(p);
  if (!incremental.validate().ok) std::abort();
  std::vector<delaunay2d::VertexId> ids;
  const delaunay2d::Triangulation bulk = delaunay2d::Triangulation::from_points(points, &ids);
  if (!bulk.validate().ok) std::abort();
  if (bulk.vertex_count() != incremental.vertex_count()) std::abort();
  // Both number vertices by first occurrence, so their triangle sets compare directly.
  if (test::triangle_set(bulk) != test::triangle_set(incremental)) std::abort();
  if (bulk.vertex_count() <= 10) {
    if (test::brute_force_delaunay(bulk.points()) != test::triangle_set(bulk)) std::abort();
  }
  return 0;
}
