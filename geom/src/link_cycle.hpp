// The fast test behind two vertex-manifold checks (geom::analyze_topology on any surface,
// and the manifold repair's slab3d fast pass): do a vertex's link edges, directed as the
// outward (or any consistently oriented) faces order them, form one directed cycle?
// Internal to the strata library.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace strata::geom::detail {

/// The n >= 1 edges e[k] = (tail, head), followed from e[0], each step by the first edge
/// leaving the vertex reached: true when the walk comes back to e[0]'s tail after exactly
/// n steps. Then they form one directed cycle through n distinct vertices, each the tail
/// of one edge and the head of one: were a tail met twice before the return, the walk,
/// being deterministic, would cycle among vertices met after the start and never come
/// back; so the n steps used n distinct edges, all of them. (True therefore implies that
/// the undirected link is one cycle; false decides nothing.)
inline bool edges_form_one_directed_cycle(const std::array<std::uint32_t, 2>* e, std::size_t n) {
  const std::uint32_t start = e[0][0];
  std::uint32_t at = e[0][1];
  std::size_t steps = 1;
  while (at != start && steps < n) {
    std::size_t j = 0;
    while (j < n && e[j][0] != at) ++j;
    if (j == n) return false;  // no edge leaves `at`
    at = e[j][1];
    ++steps;
  }
  return at == start && steps == n;
}

}  // namespace strata::geom::detail
