#include "planes.hpp"

#include "plane_convert.hpp"

namespace strata::slab3d {

void set_out_edges(PlaneMesh& m) {
  m.out_edge.assign(m.points.size(), detail::kNone);
  for (std::uint32_t e = 0; e < m.corner.size(); ++e) {
    std::uint32_t& slot = m.out_edge[m.corner[e]];
    if (slot == detail::kNone || m.twin[e] < 0) slot = e;
  }
}

PlaneMesh plane_mesh_from(const delaunay2d::Triangulation& tri, double z, std::uint32_t section) {
  return detail::convert(tri, z, section_rank_base(section),
                 [](delaunay2d::TriangleId, std::uint32_t f, PlaneMesh& m) { m.inside[f] = 1; });
}

}  // namespace strata::slab3d
