// One slab from its two planes to its part of the solid: graph G, elimination (b) and (c),
// and the faces of the kept tets that no other kept tet of the slab shares. Faces lying
// in a plane are not emitted here: whether a region triangle is on the surface depends on
// both slabs around its plane (see assemble in reconstruct.cpp).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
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
  /// The tets. May hold only their counts (lower_vertices, t1_count, t2_count; see
  /// drop_tets): keep.size() is then the number of tets, and the manifold repair builds
  /// them again (build_graph) for the slabs it examines.
  SlabTets g;
  std::vector<std::uint8_t> keep;  ///< per tet: kept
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
/// The same into w, every field replaced; the storage of w.g and w.admissible is reused
/// (e.g. a spare that drop_tets filled), w.keep is new.
void eliminate_slab(const PlaneMesh& lower, const PlaneMesh& upper, bool verify, SlabWork& w);

/// w.g holds its tets (not only their counts).
inline bool tets_loaded(const SlabWork& w) { return w.g.size() == w.keep.size(); }

/// Frees w's tets and its admissible set, keeping their counts and w.keep: a slab costs
/// then 1 byte per tet until a stage needs its tets again (build_graph gives them back).
/// With `spare`, their storage moves there instead of being freed, for the next slab
/// (eliminate_slab into the spare): memory freed and taken again slab after slab would
/// be returned to the system and touched afresh each time.
inline void drop_tets(SlabWork& w, SlabWork* spare = nullptr) {
  SlabTets counts;
  counts.lower_vertices = w.g.lower_vertices;
  counts.t1_count = w.g.t1_count;
  counts.t2_count = w.g.t2_count;
  if (spare) {
    spare->g = std::move(w.g);
    spare->admissible = std::move(w.admissible);
  }
  w.g = std::move(counts);
  w.admissible = std::vector<std::uint8_t>();
}

/// From the kept tets of w: faces, coverage, tets (keep_tets), the outside check (verify).
/// Copies w's counters and messages into the output.
SlabOutput finish_slab(const PlaneMesh& lower, const PlaneMesh& upper, std::uint32_t lower_offset,
                       std::uint32_t upper_offset, const SlabWork& w, bool keep_tets, bool verify);
/// The slabs of a reconstruction between rounds of Steiner points (reconstruct.cpp): a
/// slab whose two planes did not change is not rebuilt. Per slab: its kept set (without
/// tets, see drop_tets) and its finish_slab() output, both after (c), before any repair;
/// a slab the repair changed is marked stale, and its kept set after (c) is computed
/// again (eliminate_slab) when a later round reuses it, so each round's repair starts
/// from (c).
struct SlabCache {
  std::vector<SlabWork> work;
  std::vector<SlabOutput> finished;  ///< per slab: finish_slab() of its kept set after (c)
  std::vector<std::uint8_t> stale;   ///< per slab: work.keep is the repair's, not (c)'s
  std::vector<std::uint32_t> offset;  ///< per plane: the global id of its vertex 0 in `finished`
  std::vector<std::uint8_t> plane_changed;  ///< per plane; empty: everything is new
};

/// Renumbers the global vertex ids of out (faces, tets) from planes whose vertex 0 was
/// lower_from / upper_from to lower_to / upper_to (the same planes; the planes before
/// them changed). Precondition: lower_from < upper_from (the lower plane has vertices).
void rebase_slab(SlabOutput& out, std::uint32_t lower_from, std::uint32_t upper_from, std::uint32_t lower_to,
                 std::uint32_t upper_to);

/// eliminate_slab + finish_slab (no manifold repair across slabs).
/// Global vertex id of slab vertex x = offset of its plane + its id in the plane.
/// verify: run check_slab_tiling and check that no kept tet meets a plane outside its
/// region.
SlabOutput process_slab(const PlaneMesh& lower, const PlaneMesh& upper, std::uint32_t lower_offset,
                        std::uint32_t upper_offset, bool keep_tets, bool verify);

/// Slots of the outward face opposite slot k of a positively oriented tet.
inline constexpr int kOutwardFace[4][3] = {{1, 3, 2}, {0, 2, 3}, {0, 3, 1}, {0, 1, 2}};

/// The outward face opposite slot k of a positively oriented tet v.
inline std::array<std::uint32_t, 3> outward_face(const std::array<std::uint32_t, 4>& v, int k) {
  const int* f = kOutwardFace[k];
  return {v[f[0]], v[f[1]], v[f[2]]};
}

/// Calls face(f) for every face of a kept tet t of g (keep[t] != 0, from <= t < to) that
/// no other kept tet shares and that does not lie in a plane, in tet order (and slot order
/// within a tet): f outward, in global vertex ids (slab vertex x plus lower_offset below,
/// or upper_offset - g.lower_vertices above). Returns the number of kept tets in
/// [from, to). Preconditions: from <= to <= g.size(); g as build_graph makes it: the faces
/// in a plane are exactly the face opposite slot 3 (the apex) of every t1 and t2.
template <class Face>
std::size_t for_each_surface_face(const SlabTets& g, const std::vector<std::uint8_t>& keep,
                                  std::uint32_t lower_offset, std::uint32_t upper_offset, std::uint32_t from,
                                  std::uint32_t to, Face&& face) {
  const std::uint32_t lv = g.lower_vertices, upper_shift = upper_offset - lv;  // mod 2^32
  const std::uint8_t* kp = keep.data();
  // No kept tet across the face: a hull face, or a removed neighbour (the plane faces,
  // slot 3 of a t1 / t2, are not tested).
  auto open = [kp](std::int32_t nb) { return nb < 0 || !kp[static_cast<std::uint32_t>(nb)]; };
  auto global = [&](std::uint32_t x) { return x + (x < lv ? lower_offset : upper_shift); };
  std::size_t kept = 0;
  // outward_face(tv, k), unrolled (constant slots: no loop, no switch)
  auto emit = [&](const std::array<std::uint32_t, 4>& tv, const std::array<std::int32_t, 4>& tn, int k) {
    if (!open(tn[k])) return;
    const int* f = kOutwardFace[k];
    face(std::array<std::uint32_t, 3>{global(tv[f[0]]), global(tv[f[1]]), global(tv[f[2]])});
  };
  // Tet t if kept: slots 0..2 of a t1 / t2, every slot of a t12 (`t12` is a constant at
  // both calls: two loops without a test per tet).
  auto visit = [&](std::uint32_t t, bool t12) {
    if (!kp[t]) return;
    ++kept;
    const std::array<std::uint32_t, 4>& tv = g.v[t];
    const std::array<std::int32_t, 4>& tn = g.n[t];
    emit(tv, tn, 0);
    emit(tv, tn, 1);
    emit(tv, tn, 2);
    if (t12) emit(tv, tn, 3);
  };
  const std::uint32_t first_t12 = std::min(std::max(g.first_t12(), from), to);
  for (std::uint32_t t = from; t < first_t12; ++t) visit(t, false);
  for (std::uint32_t t = first_t12; t < to; ++t) visit(t, true);
  return kept;
}

/// for_each_surface_face over every tet of g.
template <class Face>
void for_each_surface_face(const SlabTets& g, const std::vector<std::uint8_t>& keep, std::uint32_t lower_offset,
                           std::uint32_t upper_offset, Face&& face) {
  for_each_surface_face(g, keep, lower_offset, upper_offset, 0, static_cast<std::uint32_t>(g.size()), face);
}

}  // namespace strata::slab3d
