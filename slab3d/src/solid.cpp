#include "solid.hpp"

#include <algorithm>
#include <chrono>
#include <mutex>
#ifdef STRATA_DEBUG_MANIFOLD
#include <cstdio>
#endif

#include "link_cycle.hpp"  // geom (internal): the fast vertex test
#include "manifold.hpp"
#include "parallel.hpp"
#include "slab_solid.hpp"

namespace strata::slab3d {
namespace {

void add(TetCounts& a, const TetCounts& b) {
  a.t1 += b.t1;
  a.t2 += b.t2;
  a.t12 += b.t12;
}

// The manifold repair's fast vertex test (manifold.cpp, fast_verdicts) for the vertices
// of plane p (global ids from o), from the outputs before the repair of the slab below p
// (null: none) and above p, written to ok[o ..]: the same directed link edges, from the
// faces of the two slabs with a vertex in p and from p's triangles covered from one side
// only, in the same order, and the same verdict (the repair takes it instead of its own
// pass; with verify it checks it). Returns whether the repair has nothing to examine at
// p: every vertex passes and no region triangle of p is uncovered (then the slabs around
// p need not keep their tets for it).
class FastPlane {
 public:
  static constexpr std::uint32_t kEdges = 16;  // as fast_verdicts: more is undecided
  bool operator()(const PlaneMesh& p, std::uint32_t o, const SlabOutput* below, const SlabOutput* above,
                  std::uint8_t* ok) {
    const std::uint32_t nv = static_cast<std::uint32_t>(p.vertex_count());
    count_.assign(nv, 0);
    if (edges_.size() < std::size_t{nv} * kEdges) edges_.resize(std::size_t{nv} * kEdges);
    bool clear = true;
    auto add_face = [&](const std::array<std::uint32_t, 3>& id) {
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t x = id[k] - o;  // mod 2^32
        if (x >= nv) continue;
        std::uint8_t& c = count_[x];
        if (c < kEdges) edges_[x * std::size_t{kEdges} + c] = {id[(k + 1) % 3], id[(k + 2) % 3]};
        if (c <= kEdges) ++c;  // kEdges + 1: too many, undecided
      }
    };
    for (const SlabOutput* s : {below, above})
      if (s)
        for (const auto& f : s->faces) add_face(f);
    const std::uint8_t* up = above && !above->lower_covered.empty() ? above->lower_covered.data() : nullptr;
    const std::uint8_t* down = below && !below->upper_covered.empty() ? below->upper_covered.data() : nullptr;
    for (std::uint32_t t = 0; t < p.triangle_count(); ++t) {
      const bool a = up && up[t], b = down && down[t];
      if (a == b) {
        if (!a && p.inside[t]) clear = false;  // uncovered: the repair's cover pass looks at it
        continue;
      }
      const std::uint32_t* c = &p.corner[3 * t];
      if (a) add_face({o + c[0], o + c[2], o + c[1]});
      else add_face({o + c[0], o + c[1], o + c[2]});
    }
    for (std::uint32_t x = 0; x < nv; ++x) {
      const std::uint32_t c = count_[x];
      ok[x] = c <= kEdges &&
              (c == 0 || geom::detail::edges_form_one_directed_cycle(&edges_[x * std::size_t{kEdges}], c));
      clear = clear && ok[x];
    }
    return clear;
  }

 private:
  std::vector<std::uint8_t> count_;
  std::vector<std::array<std::uint32_t, 2>> edges_;
};

}  // namespace

void build_solid(const std::vector<PlaneMesh>& planes, const ReconstructOptions& options,
                 Reconstruction& r, ProgressMeter* meter,
                 RepairProposals* proposals, SlabCache* cache, const std::vector<std::uint8_t>* inserted_planes) {
  const std::size_t n = planes.size();
  std::vector<std::uint32_t> offset(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
    offset[i + 1] = offset[i] + static_cast<std::uint32_t>(planes[i].vertex_count());

  // Per slab (independent): (a) graph G, (b) outside tets, (c) non-solid connections,
  // (d) the faces of kept tets that no other kept tet shares.
  const std::size_t slab_count = n > 1 ? n - 1 : 0;
  const unsigned threads = resolve_threads(options.threads);
  SlabCache local;
  SlabCache& c = cache ? *cache : local;
  const bool reuse = c.work.size() == slab_count && c.finished.size() == slab_count &&
                     c.stale.size() == slab_count && c.plane_changed.size() == n && c.offset.size() == n + 1;
  if (!reuse) {
    c.work.assign(slab_count, SlabWork{});
    c.finished.assign(slab_count, SlabOutput{});
    c.stale.assign(slab_count, 0);
  }
  std::vector<SlabWork>& work = c.work;
  // Per slab, (d) right after (a)-(c), while its tets are in cache. (d) comes before the
  // repair: the repair takes the slabs' faces for its fast vertex test, and only the
  // slabs it changes are finished again. A slab of a previous call whose planes did not
  // change keeps its output; its kept set is (c)'s again (the repair of that call may
  // have changed it: then computed again). Once both planes of a slab are judged
  // (FastPlane, as soon as the slabs on both sides of the plane are done), its tets are
  // dropped (drop_tets: only their counts and kept set stay) unless the repair will
  // examine a plane of it: the memory of a slab's tets is reused by later slabs, and the
  // repair builds again any other slab it examines.
  std::mutex judge_mutex;
  std::vector<std::uint8_t> done(slab_count, 0), judged(n, 0), sides(slab_count, 0), needed(slab_count, 0);
  std::vector<std::uint8_t> fast_ok(offset[n], 0);  // per vertex: the repair's fast test passes
  auto judge = [&](std::size_t i, FastPlane& fast_plane, SlabWork& spare) {
    std::size_t ready[2];
    std::size_t count = 0;
    {
      std::lock_guard<std::mutex> lock(judge_mutex);
      done[i] = 1;
      for (std::size_t q = i; q <= i + 1; ++q) {
        if (judged[q] || (q >= 1 && !done[q - 1]) || (q < slab_count && !done[q])) continue;
        judged[q] = 1;
        ready[count++] = q;
      }
    }
    bool clear[2] = {true, true};
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t q = ready[k];
      clear[k] = fast_plane(planes[q], offset[q], q >= 1 ? &c.finished[q - 1] : nullptr,
                            q < slab_count ? &c.finished[q] : nullptr, fast_ok.data() + offset[q]);
    }
    std::lock_guard<std::mutex> lock(judge_mutex);
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t q = ready[k];
      for (std::size_t s = q >= 1 ? q - 1 : q; s <= q && s < slab_count; ++s) {
        if (!clear[k]) needed[s] = 1;
        if (++sides[s] == 2 && !needed[s]) drop_tets(work[s], &spare);
      }
    }
  };
  // Per worker: FastPlane's buffers, and the storage of the tets of the last slab it
  // dropped, reused for its next slab.
  std::vector<FastPlane> fast_planes(std::max(1u, threads));
  std::vector<SlabWork> spares(std::max(1u, threads));
  parallel_for_workers(slab_count, threads, [&](std::size_t i, std::size_t worker) {
    if (meter && meter->stopped()) return;
    const bool same = reuse && !c.plane_changed[i] && !c.plane_changed[i + 1];
    if (!same || c.stale[i]) {
      SlabWork w = std::move(spares[worker]);
      spares[worker] = SlabWork{};
      eliminate_slab(planes[i], planes[i + 1], options.verify, w);
      work[i] = std::move(w);
      if (!same)
        c.finished[i] = finish_slab(planes[i], planes[i + 1], offset[i], offset[i + 1], work[i],
                                    options.keep_tets, options.verify);
      c.stale[i] = 0;
    }
    if (same && (c.offset[i] != offset[i] || c.offset[i + 1] != offset[i + 1]))  // planes below changed
      rebase_slab(c.finished[i], c.offset[i], c.offset[i + 1], offset[i], offset[i + 1]);
    judge(i, fast_planes[worker], spares[worker]);
    if (meter) meter->step("slabs");
  });
  if (meter && meter->stopped()) return;
  c.offset = offset;
  // Across slabs, sequentially (deterministic): removals that make the boundary a
  // 2-manifold at every vertex (manifold.hpp).
  const auto repair_clock = std::chrono::steady_clock::now();
  ManifoldRepair repair =
      options.manifold_repair ? repair_manifold(planes, work, options.verify, &c.finished, &fast_ok) : ManifoldRepair{};
  if (proposals) {
    *proposals = RepairProposals{};
    proposals->copy_above.assign(n, 0);
    proposals->copy_below.assign(n, 0);
    if (repair.unrepaired_vertices > 0) {
      proposals->steiner = std::move(repair.steiner);
      proposals->copy_above = std::move(repair.copy_above);
      proposals->copy_below = std::move(repair.copy_below);
    }
  }
  const double repair_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - repair_clock).count();
  // The slabs' outputs: c.finished, or the slab finished again with the repair's kept set.
  std::vector<const SlabOutput*> slabs(slab_count);
  for (std::size_t i = 0; i < slab_count; ++i) slabs[i] = &c.finished[i];
  std::vector<std::size_t> changed;
  for (std::size_t i = 0; i < repair.changed.size(); ++i)
    if (repair.changed[i]) changed.push_back(i);
  std::vector<SlabOutput> repaired(changed.size());
  parallel_for(changed.size(), threads, [&](std::size_t k) {
    const std::size_t i = changed[k];
    if (!tets_loaded(work[i])) build_graph(planes[i], planes[i + 1], work[i].g);  // (else built by the repair)
    repaired[k] = finish_slab(planes[i], planes[i + 1], offset[i], offset[i + 1], work[i], options.keep_tets,
                              options.verify);
    c.stale[i] = 1;
  });
  for (std::size_t k = 0; k < changed.size(); ++k) slabs[changed[k]] = &repaired[k];
  for (SlabWork& w : work) // the tets the repair built
    if (!w.g.v.empty()) drop_tets(w);

  // The surface: slab faces, then the caps, plane by plane.
  const auto clock = std::chrono::steady_clock::now();
  Statistics& st = r.stats;
  // The caps (the slab faces stay in the slabs' outputs: the surface is numbered and
  // written from them directly, with no copy of all faces).
  std::vector<std::array<std::uint32_t, 3>> caps;
  std::size_t slab_faces = 0;
  std::size_t passes = 0;
  for (const SlabOutput* s : slabs) passes = std::max(passes, s->after_non_solid.size());
  st.tets_after_non_solid.assign(passes, TetCounts{});
  for (std::size_t i = 0; i < slab_count; ++i) {
    const SlabOutput& s = *slabs[i];
    if (s.graph.total() > 0) ++st.slabs;
    add(st.tets_graph, s.graph);
    add(st.tets_after_outside, s.after_outside);
    for (std::size_t p = 0; p < passes; ++p) {
      if (!s.after_non_solid.empty())
        add(st.tets_after_non_solid[p], s.after_non_solid[std::min(p, s.after_non_solid.size() - 1)]);
    }
    add(st.tets_kept, s.kept);
    st.seconds.graph += s.graph_seconds;
    st.seconds.elimination += s.elimination_seconds;
    st.seconds.surface += s.surface_seconds;
    for (const auto& m : s.verification)
      st.verification.push_back("slab " + std::to_string(i) + ": " + m);
    slab_faces += s.faces.size();
  }
  st.seconds.elimination += repair_seconds;
  st.manifold_removed_tets = repair.removed_tets;
  st.manifold_added_tets = repair.added_tets;
  st.nonmanifold_vertices = repair.unrepaired_vertices;
  if (repair.fast_mismatches > 0) {  // audited (verify) only
    st.verification.push_back("manifold repair: the fast vertex test contradicts the link test at " +
                              std::to_string(repair.fast_mismatches) + " of " +
                              std::to_string(repair.fast_decisions) + " decisions");
  }
  if (options.verify && repair.unrepaired_vertices > 0) {
    st.verification.push_back("manifold repair: " + std::to_string(repair.unrepaired_vertices) +
                              " vertices stay non-manifold (no repair found)");
  }
  for (std::size_t i = 0; i < n; ++i) {
    const PlaneMesh& p = planes[i];
    const std::uint32_t o = offset[i];
    for (std::uint32_t t = 0; t < p.triangle_count(); ++t) {
      if (!p.inside[t]) continue;
      const bool above = i + 1 < n && !slabs[i]->lower_covered.empty() && slabs[i]->lower_covered[t];
      const bool below = i > 0 && !slabs[i - 1]->upper_covered.empty() && slabs[i - 1]->upper_covered[t];
      const std::uint32_t* c = &p.corner[3 * t];
      if (above && !below) {
        caps.push_back({o + c[0], o + c[2], o + c[1]});  // solid above: faces down
      } else if (below && !above) {
        caps.push_back({o + c[0], o + c[1], o + c[2]});  // solid below: faces up
      } else if (!above && !below) {
        if (inserted_planes && (*inserted_planes)[i]) continue;  // not an input section
#ifdef STRATA_DEBUG_MANIFOLD
        std::fprintf(stderr, "uncovered: plane %zu of %zu, triangle %u (%u %u %u)\n", i, n, t, c[0], c[1], c[2]);
        for (int side = 0; side < 2; ++side) {
          const std::size_t sl = side == 0 ? i : i - 1;
          if ((side == 0 && i + 1 >= n) || (side == 1 && i == 0)) continue;
          if (!cache || !tets_loaded(cache->work[sl])) continue;  // (tets dropped: see drop_tets)
          const SlabTets& g = cache->work[sl].g;
          if (g.size() == 0) continue;
          const std::uint32_t tet = side == 0 ? t : g.t1_count + t;
          std::fprintf(stderr, "  slab %zu tet %u v %u %u %u %u nb", sl, tet, g.v[tet][0], g.v[tet][1], g.v[tet][2], g.v[tet][3]);
          for (int k = 0; k < 4; ++k) {
            const std::int32_t nb = g.n[tet][k];
            std::fprintf(stderr, " %d%s", nb, nb >= 0 && cache->work[sl].keep[nb] ? "K" : "");
          }
          std::fprintf(stderr, "\n");
        }
#endif
        ++st.uncovered_region_triangles;
        if (proposals && i + 1 < n) proposals->copy_above[i] = 1;
        else if (proposals && i > 0) proposals->copy_below[i] = 1;
        continue;
      } else {
        continue;
      }
      ++st.cap_triangles;
    }
  }
  if (options.verify && st.uncovered_region_triangles > 0) {
    st.verification.push_back("slice consistency: " + std::to_string(st.uncovered_region_triangles) +
                              " region triangles are covered by no kept tet");
  }

  // Used vertices, in global order; surface and tets index them.
  const std::uint32_t total = offset[n];
  std::vector<std::uint32_t> index(total, 0xFFFFFFFFu);
  for (const SlabOutput* s : slabs)
    for (const auto& f : s->faces)
      for (std::uint32_t x : f) index[x] = 0;
  for (const auto& f : caps)
    for (std::uint32_t x : f) index[x] = 0;
  // Numbers the marked vertices (ids[x] == 0) in global order, plane by plane, and lists
  // their points (reserved first: no regrowth, no fresh pages beyond the result's own).
  auto number = [&](std::vector<std::uint32_t>& ids, std::vector<geom::Point3>& points) {
    points.reserve(points.size() + static_cast<std::size_t>(std::count(ids.begin(), ids.end(), 0u)));
    std::uint32_t next = 0;
    for (std::size_t i = 0; i < n; ++i) {
      for (std::uint32_t x = offset[i]; x < offset[i + 1]; ++x) {
        if (ids[x] != 0) continue;
        ids[x] = next++;
        const geom::Point2& q = planes[i].points[x - offset[i]];
        points.push_back({q.x, q.y, planes[i].z});
      }
    }
  };
  number(index, r.surface.vertices);
  r.surface.triangles.reserve(slab_faces + caps.size());
  for (const SlabOutput* s : slabs)
    for (const auto& f : s->faces) r.surface.triangles.push_back({index[f[0]], index[f[1]], index[f[2]]});
  for (const auto& f : caps) r.surface.triangles.push_back({index[f[0]], index[f[1]], index[f[2]]});
  st.surface_triangles = r.surface.triangles.size();

  if (options.keep_tets) {
    std::vector<std::uint32_t> tindex(total, 0xFFFFFFFFu);
    for (const SlabOutput* s : slabs)
      for (const auto& t : s->tets)
        for (std::uint32_t x : t) tindex[x] = 0;
    number(tindex, r.tets.vertices);
    std::size_t tet_count = 0;
    for (const SlabOutput* s : slabs) tet_count += s->tets.size();
    r.tets.tets.reserve(r.tets.tets.size() + tet_count);
    r.tets.kinds.reserve(r.tets.kinds.size() + tet_count);
    r.tets.slabs.reserve(r.tets.slabs.size() + tet_count);
    for (std::size_t i = 0; i < slab_count; ++i) {
      for (std::size_t k = 0; k < slabs[i]->tets.size(); ++k) {
        const auto& t = slabs[i]->tets[k];
        r.tets.tets.push_back({tindex[t[0]], tindex[t[1]], tindex[t[2]], tindex[t[3]]});
        r.tets.kinds.push_back(slabs[i]->kinds[k]);
        r.tets.slabs.push_back(static_cast<std::uint32_t>(i));
      }
    }
  }
  st.seconds.surface += std::chrono::duration<double>(std::chrono::steady_clock::now() - clock).count();
}

}  // namespace strata::slab3d
