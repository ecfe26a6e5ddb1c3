// Elimination (Boissonnat & Geiger section 4.3) on the tets of one slab:
//   (b) remove every tet whose intersection with either plane has an outside part: an
//       outside facet (a triangular hole included), an outside edge, or an apex strictly
//       outside the region (a Steiner point the repair placed there);
//   (c) non-solid connections: a tet that meets a plane only in an edge or a vertex sigma
//       is kept only if, among the kept tets around sigma, it is connected across faces
//       containing sigma to a tet that has a facet in that plane. Repeated to a fixed point.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "slab_graph.hpp"
#include "strata/slab3d/reconstruct.hpp"

namespace strata::slab3d {

/// Step (b): keep is resized to g.size(), keep[t] = 0 for every tet with an outside facet,
/// edge or apex in either plane, 1 for the others. Returns the kept counts by kind.
TetCounts remove_outside(const PlaneMesh& lower, const PlaneMesh& upper, const SlabTets& g,
                         std::vector<std::uint8_t>& keep);

/// Step (c), to the fixed point. Each pass decides every tet against the kept set of the
/// previous pass (so the result does not depend on visiting order); returns the kept
/// counts after each pass (the last pass removes nothing). Preconditions: every keep[t]
/// is 0 or 1 (as remove_outside leaves it), `counts` holds the numbers of kept tets
/// (keep[t] != 0) of each kind, and every vertex id of g is below vertex_count (lower plus
/// upper plane vertices).
std::vector<TetCounts> remove_non_solid(const SlabTets& g, std::size_t vertex_count, std::vector<std::uint8_t>& keep,
                                        TetCounts counts);

}  // namespace strata::slab3d
