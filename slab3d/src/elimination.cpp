#include "elimination.hpp"

#include <algorithm>
#include <array>
#include <memory>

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
// returns): kVisited for the tets of the current search; kDecided0 / kDecided1 for a tet
// whose verdict in a plane the current pass already has, kSolid0 / kSolid1 when that
// verdict is solid (the 0 bits: a t1 / t2 in the one plane it meets in a vertex, or a
// t12 in the lower plane; the 1 bits: a t12 in the upper plane). Keeping them in keep's
// bytes costs no per-tet array of stamps.
constexpr std::uint8_t kKept = 1, kVisited = 2, kDecided0 = 4, kDecided1 = 8, kSolid0 = 16, kSolid1 = 32;

/// The decided / solid bit of tet u in plane p (u meets p in a vertex or an edge).
inline std::uint8_t decided_bit(const KindRanges& r, std::uint32_t u, int p) {
  return p == 1 && r.t12(u) ? kDecided1 : kDecided0;
}
inline std::uint8_t solid_bit(const KindRanges& r, std::uint32_t u, int p) {
  return p == 1 && r.t12(u) ? kSolid1 : kSolid0;
}

/// Kept tet u (flags ku), reached from a tet meeting plane p in sigma across faces
/// containing sigma, is known to be connected to a kept tet with a facet in p across
/// faces containing sigma: it has such a facet, or this pass found it solid in p (its
/// own sigma in p then contains sigma: its component for it lies in sigma's).
inline bool known_solid(const KindRanges& r, std::uint32_t u, std::uint8_t ku, int p) {
  return r.facet(u, p) || (ku & solid_bit(r, u, p));
}

/// keep[t] &= kKept for t < n (one scan: the compiler vectorises it).
void clear_flags(std::uint8_t* keep, std::uint32_t n) {
  for (std::uint32_t t = 0; t < n; ++t) keep[t] &= kKept;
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
  const std::array<std::uint32_t, 4>* const tv = g.v.data();
  const std::array<std::int32_t, 4>* const tn = g.n.data();
  // After the first pass only a tet whose sigma lies in a removed tet can change its
  // verdict: else no tet holding sigma was removed and its component is the same.
  // dirty[x]: slab vertex x belongs to a tet removed by the previous pass (sized at the
  // second pass; dirty_list: the vertices marked).
  std::vector<std::uint8_t> dirty;
  std::vector<std::uint32_t> dirty_list, removed;
  // The search queue: a component holds distinct tets, so n entries suffice (not
  // initialised: only the entries a search writes are read).
  const std::unique_ptr<std::uint32_t[]> component(new std::uint32_t[n > 0 ? n : 1]);
  // A kept neighbour across face slot k of t, known solid in p.
  auto known_across = [&](std::uint32_t t, int k, int p) {
    const std::int32_t nb = tn[t][k];
    if (nb < 0) return false;
    const std::uint32_t w = static_cast<std::uint32_t>(nb);
    const std::uint8_t kw = kp[w];
    return (kw & kKept) && known_solid(r, w, kw, p);
  };
  std::uint32_t* const q = component.get();
  std::size_t size = 0;  // of the current search
  // Neighbour nb of a found tet across a face containing sigma (in plane p): known solid
  // (true: the search stops), or found (queued).
  auto reach = [&](std::int32_t nb, int p) {
    if (nb < 0) return false;
    const std::uint32_t w = static_cast<std::uint32_t>(nb);
    const std::uint8_t kw = kp[w];
    if ((kw & (kKept | kVisited)) != kKept) return false;  // removed, or found already
    if (known_solid(r, w, kw, p)) return true;
    kp[w] = static_cast<std::uint8_t>(kw | kVisited);
    q[size++] = w;
    return false;
  };
  // After a search in plane p: every tet found meeting p exactly in sigma (an edge: the
  // t12 found; a vertex: the t1 / t2 found) gets the verdict. The search stops at the
  // first tet known solid: the tets found so far are connected to it, hence solid.
  auto settle = [&](int p, bool edge, bool solid) {
    for (std::size_t i = 0; i < size; ++i) {
      const std::uint32_t u = q[i];
      std::uint8_t ku = static_cast<std::uint8_t>(kp[u] & ~kVisited);
      if (edge ? r.t12(u) : r.vertex(u, p)) {
        ku = static_cast<std::uint8_t>(ku | decided_bit(r, u, p) | (solid ? solid_bit(r, u, p) : 0));
        if (!solid) removed.push_back(u);
      }
      kp[u] = ku;
    }
  };
  // Decides t12 t in plane p, where it meets the plane in its edge (slots 2p, 2p + 1).
  // Precondition: t kept, not yet decided in p this pass. Across a face holding the edge
  // (slots o, o + 1: opposite its two vertices in the other plane) lies a tet with a
  // facet in p (known solid) or a t12 with the same edge in p, in the same slots.
  auto search_edge = [&](std::uint32_t t, int p) {  // decide_edge's search
    const int o = p == 0 ? 2 : 0;
    size = 0;
    q[size++] = t;
    kp[t] |= kVisited;
    bool solid = false;
    for (std::size_t head = 0; head < size && !solid; ++head) {
      const std::array<std::int32_t, 4>& nu = tn[q[head]];
      solid = reach(nu[o], p) || reach(nu[o + 1], p);
    }
    settle(p, true, solid);
  };
  auto decide_edge = [&](std::uint32_t t, int p) {
    const int o = p == 0 ? 2 : 0;
    if (known_across(t, o, p) || known_across(t, o + 1, p))  // the common case
      kp[t] = static_cast<std::uint8_t>(kp[t] | (p == 0 ? kDecided0 | kSolid0 : kDecided1 | kSolid1));
    else
      search_edge(t, p);
  };
  // Decides t1 / t2 t in plane p, where it meets the plane in its apex x (slot 3: the
  // faces containing it are slots 0..2). Precondition: t kept, not yet decided this pass.
  auto search_vertex = [&](std::uint32_t t, int p, std::uint32_t x) {  // decide_vertex's search
    size = 0;
    q[size++] = t;
    kp[t] |= kVisited;
    bool solid = false;
    for (std::size_t head = 0; head < size && !solid; ++head) {
      const std::uint32_t u = q[head];
      const std::array<std::uint32_t, 4>& vu = tv[u];
      const std::array<std::int32_t, 4>& nu = tn[u];
      for (int k = 0; k < 4 && !solid; ++k)
        if (vu[k] != x) solid = reach(nu[k], p);  // (else the face lacks x)
    }
    settle(p, false, solid);
  };
  auto decide_vertex = [&](std::uint32_t t, int p, std::uint32_t x) {
    if (known_across(t, 0, p) || known_across(t, 1, p) || known_across(t, 2, p))  // the common case
      kp[t] = static_cast<std::uint8_t>(kp[t] | kDecided0 | kSolid0);
    else
      search_vertex(t, p, x);
  };
  for (std::uint32_t pass = 1;; ++pass) {
    removed.clear();
    // The t12 first (both edges), then the t1 (apex in the upper plane) and t2 (apex in
    // the lower plane): a t1 / t2 then finds its t12 neighbours decided (the verdicts do
    // not depend on the order). A t1 / t2 is kept and undecided when its flags are kKept.
    if (pass == 1) {
      for (std::uint32_t t = r.n12; t < n; ++t) {
        if (!(kp[t] & kKept)) continue;
        if (!(kp[t] & kDecided0)) decide_edge(t, 0);
        if (!(kp[t] & kDecided1)) decide_edge(t, 1);
      }
      for (std::uint32_t t = 0; t < r.n1; ++t)
        if (kp[t] == kKept) decide_vertex(t, 1, tv[t][3]);
      for (std::uint32_t t = r.n1; t < r.n12; ++t)
        if (kp[t] == kKept) decide_vertex(t, 0, tv[t][3]);
    } else {  // only where every vertex of sigma is dirty
      const std::uint8_t* d = dirty.data();
      for (std::uint32_t t = r.n12; t < n; ++t) {
        const std::array<std::uint32_t, 4>& v = tv[t];
        const bool lower = d[v[0]] && d[v[1]], upper = d[v[2]] && d[v[3]];
        if (!(lower || upper) || !(kp[t] & kKept)) continue;
        if (lower && !(kp[t] & kDecided0)) decide_edge(t, 0);
        if (upper && !(kp[t] & kDecided1)) decide_edge(t, 1);
      }
      for (std::uint32_t t = 0; t < r.n12; ++t) {
        const std::uint32_t x = tv[t][3];
        if (d[x] && kp[t] == kKept) decide_vertex(t, t < r.n1 ? 1 : 0, x);
      }
    }
    clear_flags(kp, n);  // the pass's flags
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
      for (std::uint32_t x : tv[u]) {
        if (dirty[x]) continue;
        dirty[x] = 1;
        dirty_list.push_back(x);
      }
    }
  }
  return passes;
}

}  // namespace strata::slab3d
