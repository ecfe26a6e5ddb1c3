#include "hilbert.hpp"

#include <algorithm>
#include <utility>

namespace strata::delaunay2d {

namespace {

constexpr int kBits = kHilbertBits;

// Position of cell (x, y) along the Hilbert curve of a 2^kBits square, two bits of key per
// level from the top. Definition: at each scale, with (rx, ry) the cell's bits there, the
// key digit is (3 rx) ^ ry; then, if ry == 0, the remaining bits are reflected (when
// rx == 1: x -> ~x, y -> ~y) and swapped, so the sub-square is in standard position.
// These transforms (swap, complement both) commute and form a group of four, so the
// transform accumulated so far is a 2-bit state (bit 0 swap, bit 1 complement) and each
// level is one lookup in 16-entry tables: no branches on the coordinates' bits (the
// direct form mispredicted about 12 branches per point).
struct HilbertTables {
  std::uint8_t digit[16];  // [state * 4 + (bx << 1 | by)], bits of the untransformed cell
  std::uint8_t next[16];   // state for the next level
};

constexpr HilbertTables make_hilbert_tables() {
  HilbertTables t{};
  for (int state = 0; state < 4; ++state) {
    for (int b = 0; b < 4; ++b) {
      int rx = b >> 1;
      int ry = b & 1;
      if (state & 1) {
        const int tmp = rx;
        rx = ry;
        ry = tmp;
      }
      if (state & 2) {
        rx ^= 1;
        ry ^= 1;
      }
      const int local = ry == 0 ? (rx == 1 ? 3 : 1) : 0;  // reflect and swap / swap / none
      t.digit[state * 4 + b] = static_cast<std::uint8_t>((3 * rx) ^ ry);
      t.next[state * 4 + b] = static_cast<std::uint8_t>(state ^ local);
    }
  }
  return t;
}

constexpr HilbertTables kHilbert = make_hilbert_tables();

}  // namespace

std::uint64_t hilbert_key(std::uint32_t x, std::uint32_t y) {
  std::uint64_t key = 0;
  unsigned state = 0;
  for (int level = kBits - 1; level >= 0; --level) {
    const unsigned cell = (((x >> level) & 1u) << 1) | ((y >> level) & 1u);
    const unsigned index = state * 4 + cell;
    key = key * 4 + kHilbert.digit[index];
    state = kHilbert.next[index];
  }
  return key;
}

std::vector<std::uint32_t> hilbert_order(const std::vector<geom::Point2>& points) {
  const std::size_t n = points.size();
  std::vector<std::uint32_t> order(n);
  if (n == 0) return order;
  double lo_x = points[0].x, hi_x = points[0].x, lo_y = points[0].y, hi_y = points[0].y;
  for (const geom::Point2& p : points) {
    lo_x = std::min(lo_x, p.x);
    hi_x = std::max(hi_x, p.x);
    lo_y = std::min(lo_y, p.y);
    hi_y = std::max(hi_y, p.y);
  }
  // One scale for both axes (keeps the curve's locality); spans may overflow to inf for
  // huge coordinates, so scale each bound first.
  const double span = std::max(hi_x * 0.5 - lo_x * 0.5, hi_y * 0.5 - lo_y * 0.5);
  const double cells = static_cast<double>((1u << kBits) - 1);
  const double scale = span > 0 ? cells / span * 0.5 : 0.0;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double fx = (points[i].x * 0.5 - lo_x * 0.5) * scale;
    const double fy = (points[i].y * 0.5 - lo_y * 0.5) * scale;
    const auto cx = static_cast<std::uint32_t>(std::clamp(fx, 0.0, cells));
    const auto cy = static_cast<std::uint32_t>(std::clamp(fy, 0.0, cells));
    keyed[i] = {hilbert_key(cx, cy), static_cast<std::uint32_t>(i)};
  }
  std::sort(keyed.begin(), keyed.end());
  for (std::size_t i = 0; i < n; ++i) order[i] = keyed[i].second;
  return order;
}

}  // namespace strata::delaunay2d
