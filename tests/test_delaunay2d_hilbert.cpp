// The Hilbert key behind the spatial insertion orders (delaunay2d/src/hilbert.cpp, a
// table-driven state machine) against the textbook rotate-and-reflect loop, and the
// defining property of the curve: consecutive keys are neighbouring cells.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <utility>
#include <vector>

#include "check.hpp"
#include "hilbert.hpp"

using strata::delaunay2d::hilbert_key;
using strata::delaunay2d::hilbert_order;
using strata::delaunay2d::hilbert_order_coarse;
using strata::delaunay2d::kHilbertBits;
using strata::delaunay2d::kHilbertCoarseBits;

namespace {

constexpr std::uint32_t kSide = 1u << kHilbertBits;
constexpr std::uint32_t kCoarseSide = 1u << kHilbertCoarseBits;

// The direct definition: at each scale add the quadrant's offset, then rotate/reflect the
// coordinates so that the sub-square is in standard position.
// (side: the grid's side, a power of two; kSide unless told.)
std::uint64_t reference_key(std::uint32_t x, std::uint32_t y, std::uint32_t side = kSide) {
  std::uint64_t key = 0;
  for (std::uint32_t s = side / 2; s > 0; s /= 2) {
    const std::uint32_t rx = (x & s) ? 1u : 0u;
    const std::uint32_t ry = (y & s) ? 1u : 0u;
    key += static_cast<std::uint64_t>(s) * s * ((3u * rx) ^ ry);
    if (ry == 0) {
      if (rx == 1) {
        x = side - 1 - x;
        y = side - 1 - y;
      }
      std::swap(x, y);
    }
  }
  return key;
}

std::uint64_t next_random(std::uint64_t& state) {
  state ^= state << 13;
  state ^= state >> 7;
  state ^= state << 17;
  return state;
}

}  // namespace

STRATA_TEST(hilbert_key_matches_the_direct_definition) {
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  int mismatches = 0;
  for (int i = 0; i < 200000; ++i) {
    const std::uint64_t r = next_random(state);
    const std::uint32_t x = static_cast<std::uint32_t>(r) & (kSide - 1);
    const std::uint32_t y = static_cast<std::uint32_t>(r >> 32) & (kSide - 1);
    if (hilbert_key(x, y) != reference_key(x, y)) ++mismatches;
  }
  // Corners and edges of the grid, where every bit is 0 or 1.
  const std::uint32_t edge[] = {0, 1, 2, kSide / 2 - 1, kSide / 2, kSide - 2, kSide - 1};
  for (const std::uint32_t x : edge) {
    for (const std::uint32_t y : edge) {
      if (hilbert_key(x, y) != reference_key(x, y)) ++mismatches;
    }
  }
  CHECK_EQ(mismatches, 0);
}

STRATA_TEST(hilbert_keys_of_a_corner_block_are_a_path_of_neighbours) {
  // The 64 x 64 cells at the origin are the curve's first 4096 cells, in some order along
  // which each step moves to an edge-adjacent cell.
  constexpr std::uint32_t m = 64;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> cell_of(m * m, {kSide, kSide});
  bool in_range = true;
  for (std::uint32_t x = 0; x < m; ++x) {
    for (std::uint32_t y = 0; y < m; ++y) {
      const std::uint64_t k = hilbert_key(x, y);
      if (k >= m * m || cell_of[k].first != kSide) {
        in_range = false;
        continue;
      }
      cell_of[k] = {x, y};
    }
  }
  REQUIRE(in_range);
  int jumps = 0;
  for (std::size_t k = 0; k + 1 < cell_of.size(); ++k) {
    const long dx = std::labs(long(cell_of[k + 1].first) - long(cell_of[k].first));
    const long dy = std::labs(long(cell_of[k + 1].second) - long(cell_of[k].second));
    if (dx + dy != 1) ++jumps;
  }
  CHECK_EQ(jumps, 0);
}

// hilbert_order against its definition: indices sorted by (key, index), the key of a point
// being that of its cell on the grid hilbert_order lays over the bounding box (the same
// mapping, restated; the order of the pairs is what the radix sort must reproduce).
// (side: that grid's side, kSide for hilbert_order, 2^kHilbertCoarseBits for the coarse one.)
std::vector<std::uint32_t> reference_order(const std::vector<strata::geom::Point2>& points,
                                           std::uint32_t side = kSide) {
  double lo_x = points[0].x, hi_x = points[0].x, lo_y = points[0].y, hi_y = points[0].y;
  for (const auto& p : points) {
    lo_x = std::min(lo_x, p.x);
    hi_x = std::max(hi_x, p.x);
    lo_y = std::min(lo_y, p.y);
    hi_y = std::max(hi_y, p.y);
  }
  const double span = std::max(hi_x * 0.5 - lo_x * 0.5, hi_y * 0.5 - lo_y * 0.5);
  const double cells = static_cast<double>(side - 1);
  const double scale = span > 0 ? cells / span * 0.5 : 0.0;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed;
  for (std::uint32_t i = 0; i < points.size(); ++i) {
    const double fx = (points[i].x * 0.5 - lo_x * 0.5) * scale;
    const double fy = (points[i].y * 0.5 - lo_y * 0.5) * scale;
    keyed.push_back({reference_key(static_cast<std::uint32_t>(std::clamp(fx, 0.0, cells)),
                                   static_cast<std::uint32_t>(std::clamp(fy, 0.0, cells)), side),
                     i});
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::uint32_t> order;
  for (const auto& k : keyed) order.push_back(k.second);
  return order;
}

STRATA_TEST(hilbert_order_sorts_by_key_then_index) {  // and hilbert_order_coarse on its grid
  // Sizes on both sides of the switch to the radix sort, with repeated points (equal
  // keys: ties by index), clustered points (keys sharing their high digits) and spread ones.
  std::uint64_t state = 0x2545F4914F6CDD1Dull;
  int mismatches = 0;
  int coarse_mismatches = 0;
  for (const std::size_t n : {1u, 2u, 7u, 255u, 256u, 257u, 1000u, 5000u, 20000u}) {
    for (int kind = 0; kind < 3; ++kind) {
      std::vector<strata::geom::Point2> pts;
      for (std::size_t i = 0; i < n; ++i) {
        const std::uint64_t r = next_random(state);
        const double x = static_cast<double>(r & 0xFFFF) / 7.0;
        const double y = static_cast<double>((r >> 16) & 0xFFFF) / 3.0;
        if (kind == 0) pts.push_back({x, y});
        if (kind == 1) pts.push_back({std::floor(x / 512), std::floor(y / 1024)});  // repeats
        if (kind == 2) pts.push_back({1e6 + x * 1e-6, -5.0 + y * 1e-9});           // a cluster
      }
      if (hilbert_order(pts) != reference_order(pts)) ++mismatches;
      if (hilbert_order_coarse(pts) != reference_order(pts, kCoarseSide)) ++coarse_mismatches;
    }
  }
  CHECK_EQ(mismatches, 0);
  CHECK_EQ(coarse_mismatches, 0);
  CHECK(hilbert_order({}).empty());
  CHECK(hilbert_order_coarse({}).empty());
}

STRATA_TEST(hilbert_order_of_a_subnormal_span_is_the_index_order) {
  // cells / span overflows to infinity: every point falls in cell 0 (no NaN cell index,
  // which would be undefined behaviour: UBSan's float-cast-overflow), in index order.
  const std::vector<strata::geom::Point2> points{{1e-320, 0}, {0, 0}, {5e-321, 1e-321}};
  for (const auto& order : {hilbert_order(points), strata::delaunay2d::hilbert_order_coarse(points)}) {
    REQUIRE(order.size() == points.size());
    for (std::uint32_t i = 0; i < order.size(); ++i) CHECK_EQ(order[i], i);
  }
}

STRATA_TEST_MAIN()
