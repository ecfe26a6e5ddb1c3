#include "elimination.hpp"

#include <algorithm>

namespace strata::slab3d {
namespace {

// The kinds are in ranges (SlabTets): t1 in [0, n1), t2 in [n1, n12), t12 in [n12, n). A t1
// has its facet in the lower plane (p = 0) and its apex (slot 3) in the upper one, a t2 the
// reverse; a t12 has its edge in plane p in slots 2p, 2p + 1. Elimination never reads the
// kinds: it tests these ranges.
struct KindRanges {
  std::uint32_t n1, n12;
  explicit KindRanges(const SlabTets& g) : n1(g.t1_count), n12(g.first_t12()) {}
  /// u has its facet in plane p.
  bool facet(std::uint32_t u, int p) const { return p == 0 ? u < n1 : u >= n1 && u < n12; }
  /// u meets plane p in one vertex (its apex).
  bool vertex(std::uint32_t u, int p) const { return facet(u, 1 - p); }
  bool t12(std::uint32_t u) const { return u >= n12; }
};

// While remove_non_solid runs, keep[t] holds flags besides kKept (all cleared before it
// returns): kVisited for the tets of the current search, kDecided0 / kDecided1 for a tet
// whose verdict in a plane the current pass already has (kDecided0: a t1 / t2 in the one
// plane it meets in a vertex, or a t12 in the lower plane; kDecided1: a t12 in the upper
// plane). Keeping them in keep's bytes costs no per-tet array of stamps.
constexpr std::uint8_t kKept = 1, kVisited = 2, kDecided0 = 4, kDecided1 = 8;

/// A quick sufficient test: a kept tet with a facet in plane p is reachable from t
/// across faces containing sigma = t's vertices in p in at most two steps (one for a t12:
/// its neighbours across the faces holding its edge; two for a t1 / t2 at its apex,
/// through a t12 holding the apex). When it fails, the full search decides.
inline bool touches_facet_tet(const SlabTets& g, const KindRanges& r, const std::uint8_t* keep, std::uint32_t t,
                              int p, bool edge) {
  auto kept_facet = [&](std::int32_t nb) {
    return nb >= 0 && (keep[static_cast<std::uint32_t>(nb)] & kKept) && r.facet(static_cast<std::uint32_t>(nb), p);
  };
  // Slots of a t12 whose faces hold its edge in plane p: the faces opposite its two
  // vertices in the other plane (lower vertices are slots 0, 1; upper 2, 3).
  const int other0 = p == 0 ? 2 : 0;
  if (edge) return kept_facet(g.n[t][other0]) || kept_facet(g.n[t][other0 + 1]);
  // A t1 (apex in the upper plane) or a t2 (apex in the lower plane): slot 3 is the apex.
  for (int k = 0; k < 3; ++k) {
    const std::int32_t u = g.n[t][k];
    if (u < 0) continue;
    const std::uint32_t w = static_cast<std::uint32_t>(u);
    if (!r.t12(w) || !(keep[w] & kKept)) continue;
    if (kept_facet(g.n[w][other0]) || kept_facet(g.n[w][other0 + 1])) return true;
  }
  return false;
}

}  // namespace

TetCounts remove_outside(const PlaneMesh& lower, const PlaneMesh& upper, const SlabTets& g,
                         std::vector<std::uint8_t>& keep) {
  keep.resize(g.size());  // every entry is written below
  TetCounts c;
  // A t1 / t2 meets the other plane in its apex: outside if the apex lies strictly
  // outside that plane's region (only a Steiner point of the repair can).
  const std::vector<std::uint8_t> lower_in = region_vertices(lower), upper_in = region_vertices(upper);
  for (std::uint32_t t = 0; t < g.t1_count; ++t) {
    const bool k = lower.inside[t] && upper_in[g.v[t][3] - g.lower_vertices];
    keep[t] = k;
    c.t1 += k;
  }
  for (std::uint32_t t = 0; t < g.t2_count; ++t) {
    const bool k = upper.inside[t] && lower_in[g.v[g.t1_count + t][3]];
    keep[g.t1_count + t] = k;
    c.t2 += k;
  }
  const std::uint32_t first = g.first_t12();
  for (std::size_t k = 0; k < g.t12_lower_edge.size(); ++k) {
    const bool in = !lower.outside_edge(g.t12_lower_edge[k]) && !upper.outside_edge(g.t12_upper_edge[k]);
    keep[first + k] = in;
    c.t12 += in;
  }
  return c;
}

std::vector<TetCounts> remove_non_solid(const SlabTets& g, std::size_t vertex_count, std::vector<std::uint8_t>& keep,
                                        TetCounts counts) {
  std::vector<TetCounts> passes;
  const std::uint32_t n = static_cast<std::uint32_t>(g.size());
  const KindRanges r(g);
  std::uint8_t* const kp = keep.data();
  // After the first pass only a tet whose sigma lies in a removed tet can change its
  // verdict: else no tet holding sigma was removed and its component is the same.
  // dirty[x]: slab vertex x belongs to a tet removed by the previous pass (sized at the
  // second pass; dirty_list: the vertices marked).
  std::vector<std::uint8_t> dirty;
  std::vector<std::uint32_t> dirty_list, component, removed, decided_list;
  // Decides t in plane p, where it meets the plane in sigma = {s0, s1} (an edge) or s0 == s1
  // (a vertex). Precondition: t kept, not yet decided in p this pass.
  auto decide = [&](std::uint32_t t, int p, std::uint32_t s0, std::uint32_t s1) {
    const bool edge = s0 != s1;
    if (touches_facet_tet(g, r, kp, t, p, edge)) return;  // the common case
    // The kept tets around sigma reachable across faces containing sigma.
    component.clear();
    component.push_back(t);
    kp[t] |= kVisited;
    // It stops at the first tet with a facet in plane p: the tets found so far are
    // connected to it, hence solid; the others are decided by their own test.
    bool solid = false;
    for (std::size_t head = 0; head < component.size() && !solid; ++head) {
      const std::uint32_t u = component[head];
      const std::array<std::uint32_t, 4>& vu = g.v[u];
      const std::array<std::int32_t, 4>& nu = g.n[u];
      for (int k = 0; k < 4; ++k) {
        const std::uint32_t x = vu[k];
        if (x == s0 || x == s1) continue;  // face lacks sigma
        const std::int32_t nb = nu[k];
        if (nb < 0) continue;
        const std::uint32_t w = static_cast<std::uint32_t>(nb);
        const std::uint8_t kw = kp[w];
        if ((kw & (kKept | kVisited)) != kKept) continue;  // removed, or found already
        if (r.facet(w, p)) {
          solid = true;
          break;
        }
        kp[w] = static_cast<std::uint8_t>(kw | kVisited);
        component.push_back(w);
      }
    }
    // Every tet of the component (found) meeting plane p exactly in sigma gets the same verdict.
    for (std::uint32_t u : component) {
      kp[u] = static_cast<std::uint8_t>(kp[u] & ~kVisited);
      if (edge ? !r.t12(u) : !r.vertex(u, p)) continue;
      const std::uint8_t bit = p == 1 && r.t12(u) ? kDecided1 : kDecided0;
      if (!(kp[u] & bit)) {
        kp[u] = static_cast<std::uint8_t>(kp[u] | bit);
        decided_list.push_back(u);
      }
      if (!solid) removed.push_back(u);
    }
  };
  for (std::uint32_t pass = 1;; ++pass) {
    removed.clear();
    // t1: the apex in the upper plane; t2: the apex in the lower plane; t12: both edges.
    // A t1 / t2 is kept and undecided when its flags are exactly kKept.
    if (pass == 1) {
      for (std::uint32_t t = 0; t < r.n1; ++t)
        if (kp[t] == kKept) decide(t, 1, g.v[t][3], g.v[t][3]);
      for (std::uint32_t t = r.n1; t < r.n12; ++t)
        if (kp[t] == kKept) decide(t, 0, g.v[t][3], g.v[t][3]);
      for (std::uint32_t t = r.n12; t < n; ++t) {
        if (!(kp[t] & kKept)) continue;
        if (!(kp[t] & kDecided0)) decide(t, 0, g.v[t][0], g.v[t][1]);
        if (!(kp[t] & kDecided1)) decide(t, 1, g.v[t][2], g.v[t][3]);
      }
    } else {  // only where every vertex of sigma is dirty
      const std::uint8_t* d = dirty.data();
      for (std::uint32_t t = 0; t < r.n12; ++t) {
        const std::uint32_t x = g.v[t][3];
        if (d[x] && kp[t] == kKept) decide(t, t < r.n1 ? 1 : 0, x, x);
      }
      for (std::uint32_t t = r.n12; t < n; ++t) {
        const std::array<std::uint32_t, 4>& tv = g.v[t];
        const bool lower = d[tv[0]] && d[tv[1]], upper = d[tv[2]] && d[tv[3]];
        if (!(lower || upper) || !(kp[t] & kKept)) continue;
        if (lower && !(kp[t] & kDecided0)) decide(t, 0, tv[0], tv[1]);
        if (upper && !(kp[t] & kDecided1)) decide(t, 1, tv[2], tv[3]);
      }
    }
    for (std::uint32_t u : decided_list) kp[u] = static_cast<std::uint8_t>(kp[u] & kKept);
    decided_list.clear();
    // The counts follow the removals (a t12 may be listed twice: once per plane).
    for (std::uint32_t u : removed) {
      if (!kp[u]) continue;
      kp[u] = 0;
      --(u < r.n1 ? counts.t1 : u < r.n12 ? counts.t2 : counts.t12);
    }
    passes.push_back(counts);
    if (removed.empty()) break;
    if (dirty.empty()) dirty.assign(vertex_count, 0);
    for (std::uint32_t x : dirty_list) dirty[x] = 0;
    dirty_list.clear();
    for (std::uint32_t u : removed) {
      for (std::uint32_t x : g.v[u]) {
        if (dirty[x]) continue;
        dirty[x] = 1;
        dirty_list.push_back(x);
      }
    }
  }
  return passes;
}

}  // namespace strata::slab3d
