// One slab from its two planes to its part of the solid: graph G, elimination (b) and (c),
// and the faces of the kept tets that no other kept tet of the slab shares. Faces lying
// in a plane are not emitted here: whether a region triangle is on the surface depends on
// both slabs around its plane (see assemble in reconstruct.cpp).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "plane_mesh.hpp"
#include "slab_graph.hpp"
#include "strata/geom/mesh.hpp"
#include "strata/slab3d/reconstruct.hpp"

namespace strata::slab3d {

struct SlabOutput {
  /// Outward faces (global vertex ids) not in a plane.
  std::vector<std::array<std::uint32_t, 3>> faces;
  /// Kept tets (global vertex ids, positively oriented) and their kinds, if requested.
  std::vector<std::array<std::uint32_t, 4>> tets;
  std::vector<geom::TetKind> kinds;
  /// Per lower triangle: its t1 is kept. Per upper triangle: its t2 is kept.
  std::vector<std::uint8_t> lower_covered;
  std::vector<std::uint8_t> upper_covered;
  TetCounts graph, after_outside;
  std::vector<TetCounts> after_non_solid;
  TetCounts kept;  ///< the kept tets (after any manifold repair)
  double graph_seconds = 0.0, elimination_seconds = 0.0, surface_seconds = 0.0;
  std::vector<std::string> verification;  ///< failed checks (verify only)
};

/// A slab after graph G and elimination (b), (c): the tets and which are kept.
struct SlabWork {
  SlabTets g;
  std::vector<std::uint8_t> keep;
  /// Per tet: it passes elimination (b) (keep after remove_outside), for the manifold
  /// repair. May be left empty: the repair then computes it.
  std::vector<std::uint8_t> admissible;
  TetCounts graph, after_outside;
  std::vector<TetCounts> after_non_solid;
  double graph_seconds = 0.0, elimination_seconds = 0.0;
  std::vector<std::string> verification;
};

/// Graph G (and its tiling check if verify), (b) and (c).
SlabWork eliminate_slab(const PlaneMesh& lower, const PlaneMesh& upper, bool verify);

/// From the kept tets of w: faces, coverage, tets (keep_tets), the outside check (verify).
/// Copies w's counters and messages into the output.
SlabOutput finish_slab(const PlaneMesh& lower, const PlaneMesh& upper, std::uint32_t lower_offset,
                       std::uint32_t upper_offset, const SlabWork& w, bool keep_tets, bool verify);
/// The slabs of a reconstruction between rounds of Steiner points (reconstruct.cpp): a
/// slab whose two planes did not change is not rebuilt; its kept set after (c) is saved
/// so that each round's repair starts from it.
struct SlabCache {
  std::vector<SlabWork> work;
  std::vector<std::vector<std::uint8_t>> keep_after_c;
  std::vector<std::uint8_t> plane_changed;  ///< per plane; empty: everything is new
};

/// eliminate_slab + finish_slab (no manifold repair across slabs).
/// Global vertex id of slab vertex x = offset of its plane + its id in the plane.
/// verify: run check_slab_tiling and check that no kept tet meets a plane outside its
/// region.
SlabOutput process_slab(const PlaneMesh& lower, const PlaneMesh& upper, std::uint32_t lower_offset,
                        std::uint32_t upper_offset, bool keep_tets, bool verify);

/// The outward face opposite slot k of a positively oriented tet v.
inline std::array<std::uint32_t, 3> outward_face(const std::array<std::uint32_t, 4>& v, int k) {
  switch (k) {
    case 0: return {v[1], v[3], v[2]};
    case 1: return {v[0], v[2], v[3]};
    case 2: return {v[0], v[3], v[1]};
    default: return {v[0], v[1], v[2]};
  }
}

/// Calls face(f) for every face of a kept tet of g (keep[t] != 0) that no other kept tet
/// shares and that does not lie in a plane, in tet order: f outward, in global vertex ids
/// (slab vertex x plus lower_offset below, or upper_offset - g.lower_vertices above).
template <class Face>
void for_each_surface_face(const SlabTets& g, const std::vector<std::uint8_t>& keep, std::uint32_t lower_offset,
                           std::uint32_t upper_offset, Face&& face) {
  const std::uint32_t lv = g.lower_vertices, upper_shift = upper_offset - lv;  // mod 2^32
  const std::uint32_t size = static_cast<std::uint32_t>(g.size());
  for (std::uint32_t t = 0; t < size; ++t) {
    if (!keep[t]) continue;
    const std::array<std::uint32_t, 4>& tv = g.v[t];
    const std::array<std::int32_t, 4>& tn = g.n[t];
    for (int k = 0; k < 4; ++k) {
      const std::int32_t nb = tn[k];
      if (nb == kPlaneFace || (nb >= 0 && keep[static_cast<std::uint32_t>(nb)])) continue;
      const std::array<std::uint32_t, 3> f = outward_face(tv, k);
      face(std::array<std::uint32_t, 3>{f[0] + (f[0] < lv ? lower_offset : upper_shift),
                                        f[1] + (f[1] < lv ? lower_offset : upper_shift),
                                        f[2] + (f[2] < lv ? lower_offset : upper_shift)});
    }
  }
}

}  // namespace strata::slab3d
