// The Hilbert key behind the spatial insertion orders (delaunay2d/src/hilbert.cpp, a
// table-driven state machine) against the textbook rotate-and-reflect loop, and the
// defining property of the curve: consecutive keys are neighbouring cells.
#include <cstdint>
#include <cstdlib>
#include <utility>
#include <vector>

#include "check.hpp"
#include "hilbert.hpp"

using strata::delaunay2d::hilbert_key;
using strata::delaunay2d::kHilbertBits;

namespace {

constexpr std::uint32_t kSide = 1u << kHilbertBits;

// The direct definition: at each scale add the quadrant's offset, then rotate/reflect the
// coordinates so that the sub-square is in standard position.
std::uint64_t reference_key(std::uint32_t x, std::uint32_t y) {
  std::uint64_t key = 0;
  for (std::uint32_t s = kSide / 2; s > 0; s /= 2) {
    const std::uint32_t rx = (x & s) ? 1u : 0u;
    const std::uint32_t ry = (y & s) ? 1u : 0u;
    key += static_cast<std::uint64_t>(s) * s * ((3u * rx) ^ ry);
    if (ry == 0) {
      if (rx == 1) {
        x = kSide - 1 - x;
        y = kSide - 1 - y;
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

STRATA_TEST_MAIN()
