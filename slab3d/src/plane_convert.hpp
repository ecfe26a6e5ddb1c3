// Conversion of a delaunay2d triangulation to a PlaneMesh (internal to planes*.cpp).
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "plane_mesh.hpp"
#include "planes.hpp"
#include "strata/delaunay2d/triangulation.hpp"

namespace strata::slab3d::detail {

constexpr std::uint32_t kNone = 0xFFFFFFFFu;

/// The finite triangles of tri as a PlaneMesh; classify(t, f, m) fills inside/contour of
/// finite triangle t (dense id f).
template <class Classify>
PlaneMesh convert(const delaunay2d::Triangulation& tri, double z, geom::Rank rank_base,
                  Classify&& classify) {
  PlaneMesh m;
  m.z = z;
  m.rank_base = rank_base;
  m.points = tri.points();
  const std::size_t count = tri.triangle_count();
  const delaunay2d::Triangle* const tris = tri.triangles().data();
  // Dense ids of the finite triangles, in triangle order (without a branch per triangle:
  // which triangles are infinite is scattered).
  std::vector<std::uint32_t> dense(count);
  std::uint32_t finite = 0;
  for (std::size_t t = 0; t < count; ++t) {
    const delaunay2d::Triangle& tr = tris[t];
    const bool infinite = std::max(tr.v[0], std::max(tr.v[1], tr.v[2])) ==
                          delaunay2d::kInfiniteVertex;
    dense[t] = infinite ? kNone : finite;
    finite += infinite ? 0u : 1u;
  }
  m.corner.resize(3 * std::size_t{finite});
  m.twin.resize(3 * std::size_t{finite});
  m.inside.assign(finite, 0);
  m.contour.assign(3 * std::size_t{finite}, 0);
  // out_edge[v]: the first half-edge out of v in increasing order, or the last one out of
  // v that is on the hull (a hull vertex's outgoing hull half-edge), in the same pass.
  m.out_edge.assign(m.points.size(), kNone);
  std::uint32_t* const corner = m.corner.data();
  std::int32_t* const twin = m.twin.data();
  std::uint32_t* const out = m.out_edge.data();
  for (std::size_t t = 0; t < count; ++t) {
    const std::uint32_t f = dense[t];
    if (f == kNone) continue;
    const delaunay2d::Triangle& tr = tris[t];
    for (int j = 0; j < 3; ++j) {
      const std::uint32_t e = 3 * f + static_cast<std::uint32_t>(j);
      corner[e] = tr.v[j];
      // Half-edge j runs v[j] -> v[j+1]: the edge opposite v[j+2]. Its twin is nb's
      // half-edge v[j+1] -> v[j], the one that starts at v[j+1] (none if nb is infinite).
      const delaunay2d::TriangleId nb = tr.n[j == 0 ? 2 : j - 1];
      const std::uint32_t g = dense[nb];
      std::int32_t te = kNoTwin;
      if (g != kNone) {
        const delaunay2d::Triangle& nt = tris[nb];
        const delaunay2d::VertexId w = tr.v[j == 2 ? 0 : j + 1];
        const std::uint32_t q = static_cast<std::uint32_t>(nt.v[1] == w) |
                                (static_cast<std::uint32_t>(nt.v[2] == w) << 1);
        te = static_cast<std::int32_t>(3 * g + q);
      }
      twin[e] = te;
      std::uint32_t& slot = out[tr.v[j]];
      if (slot == kNone || te < 0) slot = e;
    }
    classify(static_cast<delaunay2d::TriangleId>(t), f, m);
  }
  return m;
}

}  // namespace strata::slab3d::detail
