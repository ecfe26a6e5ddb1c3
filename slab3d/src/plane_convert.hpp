// Conversion of a delaunay2d triangulation to a PlaneMesh (internal to planes*.cpp).
#pragma once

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
  std::vector<std::uint32_t> dense(tri.triangle_count(), kNone);
  std::uint32_t finite = 0;
  for (delaunay2d::TriangleId t = 0; t < tri.triangle_count(); ++t)
    if (!tri.is_infinite(t)) dense[t] = finite++;
  m.corner.resize(3 * std::size_t{finite});
  m.twin.assign(3 * std::size_t{finite}, kNoTwin);
  m.inside.assign(finite, 0);
  m.contour.assign(3 * std::size_t{finite}, 0);
  for (delaunay2d::TriangleId t = 0; t < tri.triangle_count(); ++t) {
    const std::uint32_t f = dense[t];
    if (f == kNone) continue;
    const delaunay2d::Triangle& tr = tri.triangle(t);
    for (int j = 0; j < 3; ++j) {
      const std::uint32_t e = 3 * f + j;
      m.corner[e] = tr.v[j];
      // Half-edge j runs v[j] -> v[j+1]: the edge opposite v[j+2].
      const int opposite = (j + 2) % 3;
      const delaunay2d::TriangleId nb = tr.n[opposite];
      if (!tri.is_infinite(nb)) {
        const int q = tri.index_in(nb, tr.v[(j + 1) % 3]);  // nb's half-edge v[j+1] -> v[j]
        m.twin[e] = static_cast<std::int32_t>(3 * dense[nb] + static_cast<std::uint32_t>(q));
      }
    }
    classify(t, f, m);
  }
  set_out_edges(m);
  return m;
}

}  // namespace strata::slab3d::detail
