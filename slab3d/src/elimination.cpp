#include "elimination.hpp"

#include <algorithm>

namespace strata::slab3d {
namespace {

// How many vertices a tet of kind `kind` has in the plane where the tets of kind
// facet_kind have their facet (T1: the lower plane, T2: the upper): 3, 2 for a t12, or 1
// (the apex of the other single-plane kind). Where they are: see SlabTets.
inline int meets_in(geom::TetKind kind, geom::TetKind facet_kind) {
  return kind == facet_kind ? 3 : kind == geom::TetKind::T12 ? 2 : 1;
}

/// A quick sufficient test: a kept tet with a facet in plane p is reachable from t
/// across faces containing sigma = t's vertices in p in at most two steps (one for a t12:
/// its neighbours across the faces holding its edge; two for a t1 / t2 at its apex,
/// through a t12 holding the apex). When it fails, the full search decides.
bool touches_facet_tet(const SlabTets& g, const std::vector<std::uint8_t>& keep, std::uint32_t t, int p,
                       int size, geom::TetKind facet_kind) {
  auto kept_kind = [&](std::int32_t nb, geom::TetKind kind) {
    return nb >= 0 && keep[static_cast<std::uint32_t>(nb)] && g.kind[static_cast<std::uint32_t>(nb)] == kind;
  };
  // Slots of a t12 whose faces hold its edge in plane p: the faces opposite its two
  // vertices in the other plane (lower vertices are slots 0, 1; upper 2, 3).
  const int other0 = p == 0 ? 2 : 0;
  if (size == 2) return kept_kind(g.n[t][other0], facet_kind) || kept_kind(g.n[t][other0 + 1], facet_kind);
  // A t1 (apex in the upper plane) or a t2 (apex in the lower plane): slot 3 is the apex.
  for (int k = 0; k < 3; ++k) {
    const std::int32_t u = g.n[t][k];
    if (!kept_kind(u, geom::TetKind::T12)) continue;
    const std::uint32_t w = static_cast<std::uint32_t>(u);
    if (kept_kind(g.n[w][other0], facet_kind) || kept_kind(g.n[w][other0 + 1], facet_kind)) return true;
  }
  return false;
}

}  // namespace

TetCounts count_kept(const SlabTets& g, const std::vector<std::uint8_t>& keep) {
  // The kinds are in ranges (t1, then t2, then t12: SlabTets), so this sums keep over
  // each range instead of reading the kind of every tet.
  auto kept_in = [&](std::size_t from, std::size_t to) {
    std::size_t c = 0;
    for (std::size_t t = from; t < to; ++t) c += keep[t] != 0;
    return c;
  };
  TetCounts c;
  c.t1 = kept_in(0, g.t1_count);
  c.t2 = kept_in(g.t1_count, g.first_t12());
  c.t12 = kept_in(g.first_t12(), g.size());
  return c;
}

void remove_outside(const PlaneMesh& lower, const PlaneMesh& upper, const SlabTets& g,
                    std::vector<std::uint8_t>& keep) {
  keep.assign(g.size(), 1);
  // A t1 / t2 meets the other plane in its apex: outside if the apex lies strictly
  // outside that plane's region (only a Steiner point of the repair can).
  const std::vector<std::uint8_t> lower_in = region_vertices(lower), upper_in = region_vertices(upper);
  for (std::uint32_t t = 0; t < g.t1_count; ++t) keep[t] = lower.inside[t] && upper_in[g.v[t][3] - g.lower_vertices];
  for (std::uint32_t t = 0; t < g.t2_count; ++t)
    keep[g.t1_count + t] = upper.inside[t] && lower_in[g.v[g.t1_count + t][3]];
  const std::uint32_t first = g.first_t12();
  for (std::size_t k = 0; k < g.t12_lower_edge.size(); ++k) {
    if (lower.outside_edge(g.t12_lower_edge[k]) || upper.outside_edge(g.t12_upper_edge[k]))
      keep[first + k] = 0;
  }
}

std::vector<TetCounts> remove_non_solid(const SlabTets& g, std::vector<std::uint8_t>& keep) {
  std::vector<TetCounts> passes;
  const std::size_t n = g.size();
  std::vector<std::uint32_t> decided(2 * n, 0);  // pass stamp per (tet, plane)
  std::vector<std::uint32_t> visited(n, 0);      // search stamp per tet
  std::uint32_t search = 0;
  // After the first pass only a tet whose sigma lies in a removed tet can change its
  // verdict: else no tet holding sigma was removed and its component is the same.
  // dirty[x] == pass: slab vertex x belongs to a tet removed by the previous pass (sized
  // on demand: a vertex beyond its end is not dirty).
  std::vector<std::uint32_t> dirty;
  std::vector<std::uint32_t> component, removed;
  for (std::uint32_t pass = 1;; ++pass) {
    removed.clear();
    for (std::uint32_t t = 0; t < n; ++t) {
      if (!keep[t]) continue;
      for (int p = 0; p < 2; ++p) {
        if (decided[2 * t + p] == pass) continue;
        // sigma = the vertices of t in plane p; a facet there needs no test.
        const geom::TetKind facet_kind = p == 0 ? geom::TetKind::T1 : geom::TetKind::T2;
        if (g.kind[t] == facet_kind) continue;
        const int size = meets_in(g.kind[t], facet_kind);
        const std::uint32_t sigma[2] = {g.v[t][size == 1 ? 3 : 2 * p], g.v[t][size == 1 ? 3 : 2 * p + 1]};
        if (pass > 1) {
          auto is_dirty = [&](std::uint32_t x) { return x < dirty.size() && dirty[x] == pass; };
          if (!is_dirty(sigma[0]) || (size == 2 && !is_dirty(sigma[1]))) continue;
        }
        if (touches_facet_tet(g, keep, t, p, size, facet_kind)) continue;  // the common case
        // The kept tets around sigma reachable across faces containing sigma.
        ++search;
        component.clear();
        component.push_back(t);
        visited[t] = search;
        bool solid = false;
        for (std::size_t head = 0; head < component.size(); ++head) {
          const std::uint32_t u = component[head];
          if (g.kind[u] == facet_kind) solid = true;
          for (int k = 0; k < 4; ++k) {
            const std::uint32_t x = g.v[u][k];
            if (x == sigma[0] || (size == 2 && x == sigma[1])) continue;  // face lacks sigma
            const std::int32_t nb = g.n[u][k];
            if (nb < 0) continue;
            const std::uint32_t w = static_cast<std::uint32_t>(nb);
            if (!keep[w] || visited[w] == search) continue;
            visited[w] = search;
            component.push_back(w);
          }
        }
        // Every tet of the component meeting plane p exactly in sigma gets the same verdict.
        for (std::uint32_t u : component) {
          if (meets_in(g.kind[u], facet_kind) != size) continue;
          decided[2 * u + p] = pass;
          if (!solid) removed.push_back(u);
        }
      }
    }
    for (std::uint32_t u : removed) keep[u] = 0;
    passes.push_back(count_kept(g, keep));
    if (removed.empty()) break;
    for (std::uint32_t u : removed) {
      for (std::uint32_t x : g.v[u]) {
        if (x >= dirty.size()) dirty.resize(x + 1, 0);  // grows geometrically
        dirty[x] = pass + 1;
      }
    }
  }
  return passes;
}

}  // namespace strata::slab3d
