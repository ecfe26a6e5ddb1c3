#include "plane_mesh.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace strata::slab3d {

PlaneMesh make_plane_mesh(std::vector<geom::Point2> points,
                          const std::vector<std::uint32_t>& triangles_ccw, double z,
                          geom::Rank rank_base) {
  PlaneMesh m;
  m.z = z;
  m.rank_base = rank_base;
  m.points = std::move(points);
  m.corner = triangles_ccw;
  const std::size_t halfedges = m.corner.size();
  m.twin.assign(halfedges, kNoTwin);
  m.inside.assign(halfedges / 3, 0);
  m.contour.assign(halfedges, 0);

  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(halfedges);
  for (std::uint32_t e = 0; e < halfedges; ++e) {
    keyed[e] = {(std::uint64_t{m.corner[e]} << 32) | m.corner[next_he(e)], e};
  }
  std::sort(keyed.begin(), keyed.end());
  for (std::size_t i = 1; i < keyed.size(); ++i) {
    if (keyed[i].first == keyed[i - 1].first) {
      throw std::invalid_argument("make_plane_mesh: a directed edge is used twice");
    }
  }
  for (std::uint32_t e = 0; e < halfedges; ++e) {
    const std::uint64_t reverse = (std::uint64_t{m.corner[next_he(e)]} << 32) | m.corner[e];
    auto it = std::lower_bound(keyed.begin(), keyed.end(),
                               std::pair<std::uint64_t, std::uint32_t>{reverse, 0});
    if (it != keyed.end() && it->first == reverse) m.twin[e] = static_cast<std::int32_t>(it->second);
  }
  constexpr std::uint32_t kUnset = 0xFFFFFFFFu;
  m.out_edge.assign(m.points.size(), kUnset);
  for (std::uint32_t e = 0; e < halfedges; ++e) {
    std::uint32_t& slot = m.out_edge[m.corner[e]];
    if (slot == kUnset || m.twin[e] < 0) slot = e;
  }
  return m;
}

}  // namespace strata::slab3d
