#include "hilbert.hpp"

#include <algorithm>
#include <utility>

namespace strata::delaunay2d {

namespace {

constexpr int kBits = 21;

// Position of cell (x, y) along the Hilbert curve of a 2^kBits square: at each scale,
// add the quadrant's offset, then rotate/reflect so the sub-square is in standard position.
std::uint64_t hilbert_key(std::uint32_t x, std::uint32_t y) {
  constexpr std::uint32_t side = 1u << kBits;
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

}  // namespace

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
