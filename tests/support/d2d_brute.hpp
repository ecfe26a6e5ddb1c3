// Independent slow references for the delaunay2d tests: the perturbed Delaunay
// triangulation by brute force (all triples, exact perturbed empty circle), canonical
// triangle sets, and small deterministic generators of degenerate point sets.
#pragma once

#include <array>
#include <cstdint>
#include <set>
#include <vector>

#include "strata/delaunay2d/triangulation.hpp"
#include "strata/geom/point.hpp"

namespace strata::test {

/// A triangle as three ids, counter-clockwise, rotated so the smallest id comes first.
using IdTriangle = std::array<std::uint32_t, 3>;

IdTriangle canonical(std::uint32_t a, std::uint32_t b, std::uint32_t c);

/// All finite triangles of t, canonical.
std::set<IdTriangle> triangle_set(const delaunay2d::Triangulation& t);

/// The perturbed Delaunay triangles of distinct points (rank = index) by brute force:
/// every non-collinear triple whose perturbed circumcircle holds no other point. O(n^4).
std::set<IdTriangle> brute_force_delaunay(const std::vector<geom::Point2>& points);

/// The same set with ids replaced by points (to compare triangulations whose ids differ).
std::set<std::array<std::array<double, 2>, 3>> point_triangle_set(
    const delaunay2d::Triangulation& t);

/// Deterministic 64-bit generator (xorshift*), portable across platforms.
struct Rng {
  std::uint64_t state;
  explicit Rng(std::uint64_t seed) : state(seed * 0x9E3779B97F4A7C15ull + 1) {}
  std::uint64_t next() {
    state ^= state >> 12;
    state ^= state << 25;
    state ^= state >> 27;
    return state * 2685821657736338717ull;
  }
  /// Uniform in [0, n).
  std::uint64_t below(std::uint64_t n) { return next() % n; }
  /// Uniform in [0, 1) with 53 bits.
  double unit() { return static_cast<double>(next() >> 11) * 0x1p-53; }
};

/// Degenerate families: small integer grids, cocircular rings (exact Pythagorean points on
/// radius 5, 25, 65), collinear runs, exact duplicates, mixes of those. `kind` selects the
/// family (0..kFamilies-1); size is a rough point count.
inline constexpr int kFamilies = 7;
std::vector<geom::Point2> degenerate_points(int kind, int size, Rng& rng);

}  // namespace strata::test
