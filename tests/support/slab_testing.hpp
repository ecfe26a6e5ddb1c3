// Header-only helpers for the slab3d tests (they use slab3d internals, so only test
// executables, which see slab3d/src, include this file).
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "delaunay3_bruteforce.hpp"
#include "plane_mesh.hpp"
#include "slab_graph.hpp"
#include "splitmix.hpp"
#include "strata/geom/predicates.hpp"

namespace strata::test {

inline bool all_collinear(const std::vector<geom::Point2>& p) {
  for (std::size_t k = 2; k < p.size(); ++k)
    if (geom::orient2d(p[0], p[1], p[k]) != 0) return false;
  return true;
}

/// The plane mesh of the brute-force perturbed Delaunay triangulation of `points`.
inline slab3d::PlaneMesh brute_plane(const std::vector<geom::Point2>& points, double z,
                                     std::uint32_t section) {
  std::vector<std::uint32_t> flat;
  for (const auto& t : brute_delaunay2(points)) flat.insert(flat.end(), t.begin(), t.end());
  return slab3d::make_plane_mesh(points, flat, z, slab3d::section_rank_base(section));
}

/// The slab's tets as sorted rank quadruples (comparable with brute_delaunay3).
inline std::vector<RankQuad> rank_quads(const slab3d::PlaneMesh& lo, const slab3d::PlaneMesh& up,
                                        const slab3d::SlabTets& g) {
  std::vector<RankQuad> out;
  for (const auto& v : g.v) {
    RankQuad q{};
    for (int k = 0; k < 4; ++k)
      q[k] = v[k] < g.lower_vertices ? lo.rank(v[k]) : up.rank(v[k] - g.lower_vertices);
    std::sort(q.begin(), q.end());
    out.push_back(q);
  }
  std::sort(out.begin(), out.end());
  return out;
}

inline std::vector<RankedPoint3> slab_points(const slab3d::PlaneMesh& lo, const slab3d::PlaneMesh& up) {
  std::vector<RankedPoint3> out;
  for (std::uint32_t i = 0; i < lo.vertex_count(); ++i)
    out.push_back({{lo.points[i].x, lo.points[i].y, lo.z}, lo.rank(i)});
  for (std::uint32_t i = 0; i < up.vertex_count(); ++i)
    out.push_back({{up.points[i].x, up.points[i].y, up.z}, up.rank(i)});
  return out;
}

}  // namespace strata::test
