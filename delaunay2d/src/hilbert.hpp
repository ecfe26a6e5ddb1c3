// Spatial (Hilbert curve) order of points, for near-linear incremental insertion of
// unordered input. Internal to delaunay2d.
#pragma once

#include <cstdint>
#include <vector>

#include "strata/geom/point.hpp"

namespace strata::delaunay2d {

/// Indices 0..n-1 of points sorted along a Hilbert curve over their bounding box (ties
/// by index, so the order is deterministic). Coordinates only place points on the curve;
/// no geometric decision depends on it.
std::vector<std::uint32_t> hilbert_order(const std::vector<geom::Point2>& points);

}  // namespace strata::delaunay2d
