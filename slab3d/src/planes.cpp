#include "planes.hpp"

#include "plane_convert.hpp"

namespace strata::slab3d {

PlaneMesh plane_mesh_from(const delaunay2d::Triangulation& tri, double z, std::uint32_t section) {
  return detail::convert(tri, z, section_rank_base(section),
                 [](delaunay2d::TriangleId, std::uint32_t f, PlaneMesh& m) { m.inside[f] = 1; });
}

}  // namespace strata::slab3d
