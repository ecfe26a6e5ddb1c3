// Graph G: see slab_graph.hpp. Every decision is one of the exact, perturbed predicates
// of geom asked about input points; no circumcentre or crossing is ever constructed.
#include "slab_graph.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "strata/geom/predicates.hpp"

namespace strata::slab3d {
namespace {

constexpr std::uint32_t kNone = 0xFFFFFFFFu;
constexpr std::int32_t kUnlinked = -3;

// t1 of lower triangle (c0, c1, c2) is (c0, c2, c1, apex); t2 of upper triangle is
// (c0, c1, c2, apex). The face holding edge k of the triangle (edge k goes from corner k
// to corner k+1) is opposite the corner k+2.
constexpr int kT1Slot[3] = {1, 0, 2};
constexpr int kT2Slot[3] = {2, 0, 1};

/// The site of `to` nearest (perturbed power distance) to the circumcentre of triangle t
/// of `from`, by a greedy walk in DT(to) from site s: a site that is not the nearest
/// always has a Delaunay neighbour that is nearer.
std::uint32_t nearest_site(const PlaneMesh& from, std::uint32_t t, const PlaneMesh& to,
                           std::uint32_t s) {
  const std::uint32_t ia = from.corner[3 * t], ib = from.corner[3 * t + 1],
                      ic = from.corner[3 * t + 2];
  const geom::Point2 &a = from.points[ia], &b = from.points[ib], &c = from.points[ic];
  const geom::Rank ra = from.rank(ia), rb = from.rank(ib), rc = from.rank(ic);
  for (;;) {
    const std::uint32_t here = s;
    const bool moved = for_each_neighbor(to, here, [&](std::uint32_t w, std::uint32_t) {
      if (geom::nearer_to_circumcenter_sos(a, ra, b, rb, c, rc, to.points[w], to.rank(w),
                                           to.points[here], to.rank(here)) > 0) {
        s = w;
        return true;
      }
      return false;
    });
    if (!moved) return s;
  }
}

/// For each triangle of `from`, its nearest site of `to`. Triangles are visited in
/// breadth-first adjacency order and each walk starts from the answer of the triangle
/// that discovered it, so walks are short.
std::vector<std::uint32_t> nearest_sites(const PlaneMesh& from, const PlaneMesh& to) {
  const std::size_t count = from.triangle_count();
  std::vector<std::uint32_t> apex(count, kNone);
  std::vector<std::uint32_t> start(count, kNone);
  std::vector<std::uint32_t> queue;
  queue.reserve(count);
  for (std::uint32_t seed = 0; seed < count; ++seed) {
    if (start[seed] != kNone) continue;
    start[seed] = to.corner[0];
    queue.push_back(seed);
    for (std::size_t head = queue.size() - 1; head < queue.size(); ++head) {
      const std::uint32_t t = queue[head];
      apex[t] = nearest_site(from, t, to, start[t]);
      for (int k = 0; k < 3; ++k) {
        const std::int32_t tw = from.twin[3 * t + k];
        if (tw < 0) continue;
        const std::uint32_t u = static_cast<std::uint32_t>(tw) / 3;
        if (start[u] == kNone) {
          start[u] = apex[t];
          queue.push_back(u);
        }
      }
    }
  }
  return apex;
}

void link(SlabTets& g, std::uint32_t t, int slot, std::uint32_t u, int uslot) {
  g.n[t][slot] = static_cast<std::int32_t>(u);
  g.n[u][uslot] = static_cast<std::int32_t>(t);
}

[[noreturn]] void inconsistent(const char* what) {
  throw std::logic_error(std::string("slab3d::build_graph: inconsistent overlay: ") + what);
}

struct ChainEnd {
  std::uint32_t vertex;  // the vertex of the other plane the face contains
  std::uint32_t tet;
  int slot;
  bool operator<(const ChainEnd& o) const {
    return vertex != o.vertex ? vertex < o.vertex : tet < o.tet;
  }
};

/// Links the tets around one edge of a plane, given for each tet the face containing that
/// edge and one vertex x of the other plane: tets that share x are neighbours; a vertex
/// held by one tet only is a hull face (allowed only when the edge is a hull edge).
void link_around_edge(SlabTets& g, std::vector<ChainEnd>& ends, bool hull_edge) {
  std::sort(ends.begin(), ends.end());
  int hull_faces = 0;
  for (std::size_t i = 0; i < ends.size();) {
    std::size_t j = i + 1;
    while (j < ends.size() && ends[j].vertex == ends[i].vertex) ++j;
    if (j - i == 2) {
      link(g, ends[i].tet, ends[i].slot, ends[i + 1].tet, ends[i + 1].slot);
    } else if (j - i == 1) {
      g.n[ends[i].tet][ends[i].slot] = kHullFace;
      ++hull_faces;
    } else {
      inconsistent("three tets share a face");
    }
    i = j;
  }
  if (hull_faces != (hull_edge ? 1 : 0)) inconsistent("a chain around an edge is not closed");
}

}  // namespace

int t1_edge_slot(std::uint32_t e) { return kT1Slot[e % 3]; }
int t2_edge_slot(std::uint32_t e) { return kT2Slot[e % 3]; }

SlabTets build_graph(const PlaneMesh& lower, const PlaneMesh& upper) {
  SlabTets g;
  g.lower_vertices = static_cast<std::uint32_t>(lower.vertex_count());
  if (lower.triangle_count() == 0 || upper.triangle_count() == 0) return g;
  const std::uint32_t nl = g.lower_vertices;

  // t1 and t2: each plane triangle with the nearest site of the other plane.
  const std::vector<std::uint32_t> apex_lower = nearest_sites(lower, upper);
  const std::vector<std::uint32_t> apex_upper = nearest_sites(upper, lower);
  g.t1_count = static_cast<std::uint32_t>(lower.triangle_count());
  g.t2_count = static_cast<std::uint32_t>(upper.triangle_count());
  const std::size_t expected = 3 * (std::size_t{g.t1_count} + g.t2_count);
  g.v.reserve(expected);
  g.n.reserve(expected);
  g.kind.reserve(expected);
  for (std::uint32_t t = 0; t < g.t1_count; ++t) {
    const std::uint32_t* c = &lower.corner[3 * t];
    g.v.push_back({c[0], c[2], c[1], nl + apex_lower[t]});
    g.n.push_back({kUnlinked, kUnlinked, kUnlinked, kPlaneFace});
    g.kind.push_back(geom::TetKind::T1);
  }
  for (std::uint32_t t = 0; t < g.t2_count; ++t) {
    const std::uint32_t* c = &upper.corner[3 * t];
    g.v.push_back({nl + c[0], nl + c[1], nl + c[2], apex_upper[t]});
    g.n.push_back({kUnlinked, kUnlinked, kUnlinked, kPlaneFace});
    g.kind.push_back(geom::TetKind::T2);
  }

  // t12: walk along the Voronoi edge of every lower edge ab, from the circumcentre of
  // the triangle on one side (in the upper cell of that t1's apex) to the other (a ray
  // for a hull edge), across the upper Voronoi cells; each upper Voronoi edge (dual of
  // sw) crossed is the tet a b s w. Consecutive tets of the walk share the face a b s.
  std::vector<std::uint32_t>& upper_edge_of = g.t12_upper_edge;  // canonical half-edges
  for (std::uint32_t e = 0; e < lower.corner.size(); ++e) {
    const std::int32_t te = lower.twin[e];
    if (te >= 0 && static_cast<std::uint32_t>(te) < e) continue;
    const std::uint32_t ia = lower.corner[e], ib = lower.corner[next_he(e)];
    const geom::Point2 &a = lower.points[ia], &b = lower.points[ib];
    const geom::Rank ra = lower.rank(ia), rb = lower.rank(ib);
    const std::uint32_t io1 = lower.corner[prev_he(e)];
    const std::uint32_t io2 = te >= 0 ? lower.corner[prev_he(static_cast<std::uint32_t>(te))] : kNone;

    std::uint32_t prev_tet = e / 3;
    int prev_slot = kT1Slot[e % 3];
    std::uint32_t s = apex_lower[e / 3];
    std::uint32_t came = kNone;
    for (std::size_t steps = 0;; ++steps) {
      if (steps > upper.vertex_count()) inconsistent("a Voronoi edge walk does not end");
      const geom::Point2& ps = upper.points[s];
      const geom::Rank rs = upper.rank(s);
      std::uint32_t exit_w = kNone, exit_h = 0;
      for_each_neighbor(upper, s, [&](std::uint32_t w, std::uint32_t h) {
        if (w == came) return false;
        const geom::Point2& pw = upper.points[w];
        const geom::Rank rw = upper.rank(w);
        // The crossing X of the bisectors of ab and sw lies on the Voronoi edge of ab ...
        if (geom::crossing_excludes_sos(a, ra, b, rb, ps, rs, pw, rw, lower.points[io1],
                                        lower.rank(io1)) <= 0)
          return false;
        if (io2 != kNone && geom::crossing_excludes_sos(a, ra, b, rb, ps, rs, pw, rw,
                                                        lower.points[io2],
                                                        lower.rank(io2)) <= 0)
          return false;
        // ... and on the Voronoi edge of sw.
        const std::uint32_t iq1 = upper.corner[prev_he(h)];
        if (geom::crossing_excludes_sos(ps, rs, pw, rw, a, ra, b, rb, upper.points[iq1],
                                        upper.rank(iq1)) <= 0)
          return false;
        const std::int32_t th = upper.twin[h];
        if (th >= 0) {
          const std::uint32_t iq2 = upper.corner[prev_he(static_cast<std::uint32_t>(th))];
          if (geom::crossing_excludes_sos(ps, rs, pw, rw, a, ra, b, rb, upper.points[iq2],
                                          upper.rank(iq2)) <= 0)
            return false;
        }
        exit_w = w;
        exit_h = h;
        return true;
      });
      if (exit_w == kNone) break;
      const std::uint32_t t = static_cast<std::uint32_t>(g.v.size());
      // orient3d(a, b, s, w) has the sign of (b - a) x (w - s) when a, b lie below s, w.
      if (geom::cross_of_differences(a, b, ps, upper.points[exit_w]) > 0) {
        g.v.push_back({ia, ib, nl + s, nl + exit_w});
      } else {
        g.v.push_back({ib, ia, nl + s, nl + exit_w});
      }
      g.n.push_back({kUnlinked, kUnlinked, kUnlinked, kUnlinked});
      g.kind.push_back(geom::TetKind::T12);
      const std::int32_t th = upper.twin[exit_h];
      g.t12_lower_edge.push_back(e);
      upper_edge_of.push_back(th >= 0 ? std::min(exit_h, static_cast<std::uint32_t>(th)) : exit_h);
      link(g, t, 3, prev_tet, prev_slot);  // face a b s, opposite w
      prev_tet = t;
      prev_slot = 2;  // face a b w, opposite s
      came = s;
      s = exit_w;
    }
    if (te >= 0) {
      const std::uint32_t other = static_cast<std::uint32_t>(te) / 3;
      if (apex_lower[other] != s) inconsistent("a Voronoi edge walk ends in the wrong cell");
      link(g, prev_tet, prev_slot, other, kT1Slot[te % 3]);
    } else {
      g.n[prev_tet][prev_slot] = kHullFace;
    }
  }

  // Around every upper edge cd: its t2s and the t12 that hold it, linked through the
  // lower vertex of their shared faces (the walk along cd's Voronoi edge would meet them
  // in that order).
  const std::uint32_t first_t12 = g.t1_count + g.t2_count;
  const std::size_t t12_count = g.v.size() - first_t12;
  std::vector<std::uint32_t> offset(upper.corner.size() + 1, 0);
  for (std::uint32_t f : upper_edge_of) ++offset[f + 1];
  for (std::size_t i = 1; i < offset.size(); ++i) offset[i] += offset[i - 1];
  std::vector<std::uint32_t> by_edge(t12_count);
  {
    std::vector<std::uint32_t> fill(offset.begin(), offset.end() - 1);
    for (std::uint32_t k = 0; k < t12_count; ++k) by_edge[fill[upper_edge_of[k]]++] = first_t12 + k;
  }
  std::vector<ChainEnd> ends;
  for (std::uint32_t f = 0; f < upper.corner.size(); ++f) {
    const std::int32_t tf = upper.twin[f];
    if (tf >= 0 && static_cast<std::uint32_t>(tf) < f) continue;
    ends.clear();
    ends.push_back({apex_upper[f / 3], g.t1_count + f / 3, kT2Slot[f % 3]});
    if (tf >= 0) {
      const std::uint32_t ft = static_cast<std::uint32_t>(tf);
      ends.push_back({apex_upper[ft / 3], g.t1_count + ft / 3, kT2Slot[ft % 3]});
    }
    for (std::uint32_t k = offset[f]; k < offset[f + 1]; ++k) {
      const std::uint32_t t = by_edge[k];
      ends.push_back({g.v[t][0], t, 1});  // face c d v0, opposite v1
      ends.push_back({g.v[t][1], t, 0});  // face c d v1, opposite v0
    }
    link_around_edge(g, ends, tf < 0);
  }
  for (const auto& nb : g.n) {
    for (std::int32_t x : nb) {
      if (x == kUnlinked) inconsistent("a face has no neighbour");
    }
  }
  return g;
}

}  // namespace strata::slab3d
