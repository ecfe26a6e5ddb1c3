// Spatial (Hilbert curve) order of points, for near-linear incremental insertion of
// unordered input. Internal to delaunay2d.
#pragma once

#include <cstdint>
#include <vector>

#include "strata/geom/point.hpp"

namespace strata::delaunay2d {

/// Bits per coordinate of the Hilbert grid (2^21 cells a side).
inline constexpr int kHilbertBits = 21;

/// Position of cell (x, y) (precondition: x, y < 2^kHilbertBits) along the Hilbert curve
/// that hilbert_order follows. Exposed for tests.
std::uint64_t hilbert_key(std::uint32_t x, std::uint32_t y);

/// Indices 0..n-1 of points sorted along a Hilbert curve over their bounding box (ties
/// by index, so the order is deterministic). Coordinates only place points on the curve;
/// no geometric decision depends on it.
std::vector<std::uint32_t> hilbert_order(const std::vector<geom::Point2>& points);

/// Bits per coordinate of hilbert_order_coarse's grid.
inline constexpr int kHilbertCoarseBits = 9;

/// hilbert_order on a grid of 2^kHilbertCoarseBits cells a side over the same bounding
/// box (the curve at that depth; points of one cell in index order). Cheaper (18-bit keys:
/// two sort passes of 512 buckets instead of four of 2048), for orders that only keep walks
/// short (step (d)'s walks: 9 bits cost fewer instructions there, sort and walks together,
/// than 12 or 6).
std::vector<std::uint32_t> hilbert_order_coarse(const std::vector<geom::Point2>& points);

}  // namespace strata::delaunay2d
