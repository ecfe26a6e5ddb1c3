#include "hilbert.hpp"

#include <algorithm>
#include <cmath>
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

// Three levels per lookup: from a state and the cell's three bits of x and of y (high
// to low), the six key bits those levels append and the state after them; each entry is
// the three one-level steps above, composed. 21 levels = 7 lookups.
constexpr int kLevelsPerStep = 3;
static_assert(kBits % kLevelsPerStep == 0, "whole steps");
struct HilbertTables3 {
  std::uint8_t digits[256];  // [state << 6 | x3 << 3 | y3]
  std::uint8_t next[256];
};

constexpr HilbertTables3 make_hilbert_tables3() {
  HilbertTables3 t{};
  for (int state = 0; state < 4; ++state) {
    for (int x3 = 0; x3 < 8; ++x3) {
      for (int y3 = 0; y3 < 8; ++y3) {
        unsigned st = static_cast<unsigned>(state);
        unsigned digits = 0;
        for (int level = kLevelsPerStep - 1; level >= 0; --level) {
          const unsigned cell = (((x3 >> level) & 1u) << 1) | ((y3 >> level) & 1u);
          digits = digits * 4 + kHilbert.digit[st * 4 + cell];
          st = kHilbert.next[st * 4 + cell];
        }
        const int index = state << 6 | x3 << 3 | y3;
        t.digits[index] = static_cast<std::uint8_t>(digits);
        t.next[index] = static_cast<std::uint8_t>(st);
      }
    }
  }
  return t;
}

constexpr HilbertTables3 kHilbert3 = make_hilbert_tables3();

// Sorts (key, index) pairs by key, keeping the given order among equal keys (LSD radix
// sort, kDigitBits bits a pass; passes whose digit is the same for every key are skipped). The
// pairs come in index order, so the result is the lexicographic order of the pairs.
template <int kKeyBits, int kDigitBits>
void radix_sort(std::vector<std::pair<std::uint64_t, std::uint32_t>>& keyed) {
  constexpr int kPasses = (kKeyBits + kDigitBits - 1) / kDigitBits;
  constexpr std::size_t kBuckets = std::size_t{1} << kDigitBits;
  const std::size_t n = keyed.size();
  std::vector<std::uint32_t> count(kPasses * kBuckets, 0);
  for (const auto& e : keyed) {
    for (int p = 0; p < kPasses; ++p) {
      ++count[p * kBuckets + ((e.first >> (p * kDigitBits)) & (kBuckets - 1))];
    }
  }
  std::vector<std::pair<std::uint64_t, std::uint32_t>> other(n);
  for (int p = 0; p < kPasses; ++p) {
    std::uint32_t* const c = count.data() + p * kBuckets;
    if (c[(keyed[0].first >> (p * kDigitBits)) & (kBuckets - 1)] == n) continue;  // one digit
    std::uint32_t sum = 0;
    for (std::size_t b = 0; b < kBuckets; ++b) {
      const std::uint32_t k = c[b];
      c[b] = sum;
      sum += k;
    }
    for (const auto& e : keyed) other[c[(e.first >> (p * kDigitBits)) & (kBuckets - 1)]++] = e;
    keyed.swap(other);
  }
}

// The key of cell (x, y) of a grid of 2^kLevels cells a side.
template <int kLevels>
std::uint64_t key_of_cell(std::uint32_t x, std::uint32_t y) {
  std::uint64_t key = 0;
  unsigned state = 0;
  for (int level = kLevels - kLevelsPerStep; level >= 0; level -= kLevelsPerStep) {
    const unsigned index = state << 6 | ((x >> level) & 7u) << 3 | ((y >> level) & 7u);
    key = key << 6 | kHilbert3.digits[index];
    state = kHilbert3.next[index];
  }
  return key;
}

}  // namespace

std::uint64_t hilbert_key(std::uint32_t x, std::uint32_t y) { return key_of_cell<kBits>(x, y); }

namespace {

// hilbert_order on a grid of 2^levels cells a side (levels: a multiple of 3, at most kBits);
// the key of a cell is that of hilbert_key's curve at that depth.
template <int kLevels>
std::vector<std::uint32_t> hilbert_order_levels(const std::vector<geom::Point2>& points) {
  static_assert(kLevels % kLevelsPerStep == 0 && kLevels <= kBits, "whole steps");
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
  const double cells = static_cast<double>((1u << kLevels) - 1);
  // (A subnormal span makes cells / span infinite: then every point is in cell 0, ordered
  // by index, instead of a NaN cell.)
  const double inverse = span > 0 ? cells / span * 0.5 : 0.0;
  const double scale = std::isfinite(inverse) ? inverse : 0.0;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double fx = (points[i].x * 0.5 - lo_x * 0.5) * scale;
    const double fy = (points[i].y * 0.5 - lo_y * 0.5) * scale;
    const auto cx = static_cast<std::uint32_t>(std::clamp(fx, 0.0, cells));
    const auto cy = static_cast<std::uint32_t>(std::clamp(fy, 0.0, cells));
    keyed[i] = {key_of_cell<kLevels>(cx, cy), static_cast<std::uint32_t>(i)};
  }
  // Sorted by key, ties by index (a radix sort keeps the index order of equal keys;
  // std::sort on the pairs for few points, where the passes' counters would dominate).
  if (n < 256) {
    std::sort(keyed.begin(), keyed.end());
  } else {
    // (11-bit digits: 4 passes for 42-bit keys; kLevels-bit: 2 passes for coarser ones.)
    radix_sort<2 * kLevels, kLevels == kBits ? 11 : kLevels>(keyed);
  }
  for (std::size_t i = 0; i < n; ++i) order[i] = keyed[i].second;
  return order;
}

}  // namespace

std::vector<std::uint32_t> hilbert_order(const std::vector<geom::Point2>& points) {
  return hilbert_order_levels<kBits>(points);
}

std::vector<std::uint32_t> hilbert_order_coarse(const std::vector<geom::Point2>& points) {
  return hilbert_order_levels<kHilbertCoarseBits>(points);
}

}  // namespace strata::delaunay2d
