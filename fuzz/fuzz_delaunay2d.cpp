// Fuzz target: 2D Delaunay triangulation of point sets decoded from the bytes, snapped to
// a small integer grid or to a few distinct exponents so that collinear and cocircular
// points and duplicates are frequent. Checks Triangulation::validate() (exact perturbed
// empty circle across every edge, orientation, Euler), that incremental insertion in
// input order and from_points() give the same triangles, and for up to 10 distinct points
// equality with the brute-force perturbed Delaunay triangulation.
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "d2d_brute.hpp"
#include "strata/delaunay2d/triangulation.hpp"

namespace {

// Byte 0 picks the coordinate style; then two bytes per point.
std::vector<strata::geom::Point2> decode(const uint8_t* data, size_t size) {
  std::vector<strata::geom::Point2> points;
  if (size < 1) return points;
  const int style = data[0] % 4;
  for (size_t i = 1; i + 1 < size && points.size() < 64; i += 2) {
    const int a = data[i], b = data[i + 1];
    double x = 0, y = 0;
    switch (style) {
      case 0: x = a % 8; y = b % 8; break;                              // tiny grid
      case 1: x = (a % 32) * 0.5; y = (b % 32) * 0.5; break;            // half-integer grid
      case 2: x = (a % 16) * 0x1p-40; y = (b % 16) * 0x1p+40; break;     // unequal exponents
      default: x = (a - 128) * 0x1p-20 + 1.0; y = (b - 128) * 0x1p-20 + 1.0; break;  // ulp-ish
    }
    points.push_back({x, y});
  }
  return points;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace strata;
  const std::vector<geom::Point2> points = decode(data, size);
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
