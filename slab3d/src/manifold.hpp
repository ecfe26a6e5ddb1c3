// Manifold repair after elimination (b), (c), across all slabs (issue 4).
//
// Every vertex v lies in a plane i; the kept tets around v are those of slab i-1 (v is
// an upper vertex) and slab i (v a lower vertex). Their faces opposite v form the link of
// v, a triangulated sphere (a region "void" stands for the convex-hull side and for a
// missing slab). The boundary surface is a 2-manifold at v exactly when the kept part L
// of that sphere is empty, the whole sphere, or a closed disk: then the boundary edges of
// L (= the surface triangles at v) form one simple cycle. Elimination (b) can leave L
// with holes (an exterior notch reaching down from the other plane and touching v only),
// two pieces, or pieces pinched at a link vertex w (a non-manifold edge vw).
//
// Moves, tried at each non-manifold vertex in this order (most conservative first):
//   1. the complement of L is disconnected (a hole: e.g. an exterior notch of the other
//      plane touching v only): cut the shortest channel of kept tets from the hole to
//      another complement component, or fill the hole with admissible tets;
//   2. L is disconnected (pieces meeting at v): remove the smallest piece, or bridge two
//      pieces with the shortest path of admissible tets;
//   3. L is pinched at a link vertex w (pieces meeting along the edge vw): remove the
//      smallest fan of kept tets around vw, or fill a gap between two fans.
// Removals take t12s and t1 / t2 whose facet the other side also covers; a second try
// also removes a t1 / t2 whose facet is then covered by its twin across the plane
// (swap). Admissible = passes elimination (b): it meets both planes inside the regions,
// so slices never grow beyond the regions. After the vertices, every region triangle
// that (c) left uncovered gets its t1 or t2 back, alone or with a bridge at its apex.
// A move is applied only if it strictly lowers (non-manifold vertices + uncovered region
// triangles) over everything it changes (the vertices of its tets, their facets) and
// uncovers no region triangle; so the repair never makes the result worse, and it
// terminates. A second phase lets each failing vertex take a move followed by one fix at
// every vertex it breaks; it is kept only if it leaves no defect at all. A third phase,
// for the vertices still failing, searches: a move is a chain of toggles (an admissible
// tet added, a leavable one removed or swapped for its twin), the first at the vertex,
// each next one at a vertex the chain so far leaves non-manifold; a beam search over
// chains of up to 8 toggles (the best 32 kept per length) applies the best chain that
// strictly lowers the count, and phase 1 runs again (up to 3 rounds). It evaluates at
// most 4000 chains per repair, so its cost is bounded whatever the input. Deterministic:
// vertices are examined sequentially in a fixed order (a FIFO queue seeded in global
// vertex order), independent of the thread count. When no move helps, the vertex stays
// non-manifold and is counted, and the repair proposes (reconstruct.cpp acts on them):
//   - Steiner points under the notches of a vertex with solid on both sides (the
//     projected sphere centres of the tets of each hole; where a hole's t1 / t2 hangs
//     from v because v is exactly the circumcentre of its facet -- the centre is v
//     itself -- a point inside that facet, in the hole's own plane, instead: the hole's
//     triangles then have other circumcentres and later rounds move them off v); for a
//     hole made only of admissible t12s that (c) removed (cut off around their edge of
//     the other plane), their sphere centres in that other plane; or, where it has no hole but
//     is pinched at a vertex w of its own plane (the solid slit along the region edge
//     vw, the t12 over it gone below and above), the middle of vw;
//   - a copy of its plane on the solid side for a vertex of a cap (solid on one side);
//   - a copy of the next plane for a cone of t1 / t2 hanging from the vertex;
//   - a copy of its plane for holes reaching the vertex from both sides;
//   - for a region triangle left uncovered because its t1 / t2 hangs from a point outside
//     the other plane's region (a Steiner point that took it with a hole's tet), a copy of
//     the triangle's plane on that side, to cover it with a prism.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "plane_mesh.hpp"
#include "strata/geom/point.hpp"
#include "slab_solid.hpp"

namespace strata::slab3d {

/// A point of plane `plane` to insert instead of a Steiner point that adds nothing.
struct SteinerAlternative {
  static constexpr std::uint32_t kNoPlane = 0xFFFFFFFFu;
  std::uint32_t plane = kNoPlane;
  geom::Point2 point{};
};

/// A proposed Steiner point, and what to insert where inserting it adds no point (it
/// lands on an existing vertex, e.g. v itself when v is the circumcentre of the hole's
/// facet, or on a contour; plane kNoPlane: nothing). Placement only.
struct SteinerPoint {
  geom::Point2 point{};
  SteinerAlternative alternative{};
};

struct ManifoldRepair {
  std::size_t removed_tets = 0;         ///< tets removed by the repair
  std::size_t added_tets = 0;           ///< tets put back by the repair
  std::size_t unrepaired_vertices = 0;  ///< vertices still non-manifold at the end
  /// Per plane: points whose insertion would move the tets of a hole off an unrepaired
  /// vertex (an exterior notch of the other plane touching the vertex only): the
  /// projected centres of their spheres, each with its alternative.
  std::vector<std::vector<SteinerPoint>> steiner;
  /// Per plane: insert a copy of the plane just above / below it (see the list above).
  std::vector<std::uint8_t> copy_above, copy_below;
  /// Vertices the fast test cleared before the repair (see fast_decisions).
  std::size_t fast_vertices = 0;
  /// Vertex tests answered by the fast test (a pass over the kept tets collecting every
  /// vertex's surface triangles at once) instead of the link of the vertex.
  std::size_t fast_decisions = 0;
  /// With `audit`: fast answers the full link test contradicts (0 unless a bug).
  std::size_t fast_mismatches = 0;
  /// Per slab: 1 if the repair changed its kept tets (it may have changed them back).
  std::vector<std::uint8_t> changed;
};

/// slabs[s] is the slab between planes[s] and planes[s + 1]. Updates slabs[s].keep.
/// audit: also run the full link test wherever the fast test answers, and count the
/// disagreements in fast_mismatches (slower; for verify runs and tests). The result is
/// the same with or without it.
/// finished (optional): finish_slab() of every slab with the kept tets it has now; its
/// faces save the repair finding the surface itself. Same result with or without.
/// fast_ok (optional, with finished): per global vertex, the fast test's verdict made by
/// the caller from `finished` (build_solid does it slab by slab); the repair then skips
/// its own pass (with audit it makes it too and counts differences in fast_mismatches).
/// Slabs whose tets were dropped (drop_tets) are built again where the repair examines them.
ManifoldRepair repair_manifold(const std::vector<PlaneMesh>& planes, std::vector<SlabWork>& slabs,
                               bool audit = false, const std::vector<SlabOutput>* finished = nullptr,
                               const std::vector<std::uint8_t>* fast_ok = nullptr);

}  // namespace strata::slab3d
