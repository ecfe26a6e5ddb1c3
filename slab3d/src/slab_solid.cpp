#include "slab_solid.hpp"

#include <algorithm>
#include <chrono>

#include "elimination.hpp"
#include "slab_check.hpp"
#include "slab_graph.hpp"

namespace strata::slab3d {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

SlabWork eliminate_slab(const PlaneMesh& lower, const PlaneMesh& upper, bool verify) {
  SlabWork w;
  eliminate_slab(lower, upper, verify, w);
  return w;
}

void eliminate_slab(const PlaneMesh& lower, const PlaneMesh& upper, bool verify, SlabWork& w) {
  w.keep = std::vector<std::uint8_t>();  // the slab's own (drop_tets keeps it)
  w.verification.clear();
  auto clock = std::chrono::steady_clock::now();
  build_graph(lower, upper, w.g);  // (a) graph G, in w's storage
  const SlabTets& g = w.g;
  w.graph_seconds = seconds_since(clock);
  w.graph.t1 = g.t1_count;  // every tet, by kind (SlabTets numbers t1, t2, then t12)
  w.graph.t2 = g.t2_count;
  w.graph.t12 = g.size() - g.first_t12();
  if (verify) {
    const bool exhaustive = lower.vertex_count() + upper.vertex_count() <= 4000;
    const SlabCheck c = check_slab_tiling(lower, upper, g, exhaustive);
    if (!c.ok) w.verification.push_back("slab tiling: " + c.message);
  }
  clock = std::chrono::steady_clock::now();
  w.after_outside = remove_outside(lower, upper, g, w.keep);  // (b) outside edges and facets
  w.admissible = w.keep;
  w.after_non_solid =  // (c) non-solid connections
      remove_non_solid(g, lower.vertex_count() + upper.vertex_count(), w.keep, w.after_outside);
  w.elimination_seconds = seconds_since(clock);
}

SlabOutput process_slab(const PlaneMesh& lower, const PlaneMesh& upper, std::uint32_t lower_offset,
                        std::uint32_t upper_offset, bool keep_tets, bool verify) {
  return finish_slab(lower, upper, lower_offset, upper_offset, eliminate_slab(lower, upper, verify), keep_tets,
                     verify);
}

void rebase_slab(SlabOutput& out, std::uint32_t lower_from, std::uint32_t upper_from, std::uint32_t lower_to,
                 std::uint32_t upper_to) {
  const std::uint32_t lower_shift = lower_to - lower_from, upper_shift = upper_to - upper_from;  // mod 2^32
  auto rebase = [&](std::uint32_t& x) { x += x < upper_from ? lower_shift : upper_shift; };
  for (auto& f : out.faces)
    for (std::uint32_t& x : f) rebase(x);
  for (auto& t : out.tets)
    for (std::uint32_t& x : t) rebase(x);
}

SlabOutput finish_slab(const PlaneMesh& lower, const PlaneMesh& upper, std::uint32_t lower_offset,
                       std::uint32_t upper_offset, const SlabWork& w, bool keep_tets, bool verify) {
  SlabOutput out;
  const SlabTets& g = w.g;
  const std::vector<std::uint8_t>& keep = w.keep;
  out.graph = w.graph;
  out.after_outside = w.after_outside;
  out.after_non_solid = w.after_non_solid;
  out.graph_seconds = w.graph_seconds;
  out.elimination_seconds = w.elimination_seconds;
  out.verification = w.verification;

  auto clock = std::chrono::steady_clock::now();
  const std::uint32_t lv = g.lower_vertices, upper_shift = upper_offset - lv;  // mod 2^32
  auto global = [&](std::uint32_t x) { return x + (x < lv ? lower_offset : upper_shift); };
  out.lower_covered.assign(lower.triangle_count(), 0);
  out.upper_covered.assign(upper.triangle_count(), 0);
  std::copy(keep.begin(), keep.begin() + g.t1_count, out.lower_covered.begin());
  std::copy(keep.begin() + g.t1_count, keep.begin() + g.first_t12(), out.upper_covered.begin());
  // (d) faces no other kept tet shares, and the kept counts (a range per kind)
  auto add_face = [&](const std::array<std::uint32_t, 3>& f) { out.faces.push_back(f); };
  out.kept.t1 = for_each_surface_face(g, keep, lower_offset, upper_offset, 0, g.t1_count, add_face);
  out.kept.t2 = for_each_surface_face(g, keep, lower_offset, upper_offset, g.t1_count, g.first_t12(), add_face);
  out.kept.t12 = for_each_surface_face(g, keep, lower_offset, upper_offset, g.first_t12(),
                                       static_cast<std::uint32_t>(g.size()), add_face);
  if (keep_tets) {
    for (std::uint32_t t = 0; t < g.size(); ++t) {
      if (!keep[t]) continue;
      const std::array<std::uint32_t, 4>& tv = g.v[t];
      out.tets.push_back({global(tv[0]), global(tv[1]), global(tv[2]), global(tv[3])});
      out.kinds.push_back(g.kind(t));
    }
  }
  out.surface_seconds = seconds_since(clock);

  if (verify) {  // slice consistency, this slab's side: kept tets meet planes in the region
    // (a facet inside, an edge not outside, every vertex in the closed region)
    const std::vector<std::uint8_t> lower_in = region_vertices(lower), upper_in = region_vertices(upper);
    for (std::uint32_t t = 0; t < g.size(); ++t) {
      if (!keep[t]) continue;
      bool bad = false;
      for (const std::uint32_t x : g.v[t])
        bad = bad || !(x < g.lower_vertices ? lower_in[x] : upper_in[x - g.lower_vertices]);
      if (t < g.t1_count) bad = bad || !lower.inside[t];
      else if (t < g.first_t12()) bad = bad || !upper.inside[t - g.t1_count];
      else {
        const std::size_t k = t - g.first_t12();
        bad = bad || lower.outside_edge(g.t12_lower_edge[k]) || upper.outside_edge(g.t12_upper_edge[k]);
      }
      if (bad) {
        out.verification.push_back("a kept tet meets a plane outside its region (slab tet " +
                                   std::to_string(t) + ")");
        break;
      }
    }
  }
  return out;
}

}  // namespace strata::slab3d
