// The pipeline of Boissonnat & Geiger (1992), section 4.4, in one function:
//
//   1. in each cross-section:  (a) Delaunay triangulation of the contour vertices,
//                              (b) points for contour containment,
//                              (c) points against obtuse angles,
//                              (d) points on the neighbours' external skeletons;
//   2. with each pair of adjacent sections (a slab):
//                              (a) the 3D Delaunay tets, from graph G,
//                              (b) remove external tets and non-solid connections;
//   then the surface: faces of kept tets that no other kept tet shares, plus caps.
#include "strata/slab3d/reconstruct.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <string>
#ifdef STRATA_DEBUG_MANIFOLD
#include <cstdio>
#endif

#include "parallel.hpp"
#include "planes.hpp"
#include "solid.hpp"

namespace strata::slab3d {
namespace {

/// Rounds of Steiner points (see Statistics::added_steiner).
constexpr int kSteinerRounds = 4;
/// Passes of section copies (see reconstruct()).
constexpr int kCopyRounds = 3;

/// Section numbers must fit the rank layout (section_rank_base).
constexpr std::size_t kMaxSections = std::size_t{1} << 24;

/// Checks what the later stages rely on and cannot report themselves: z strictly
/// increasing and exactly representable in the predicates' range; coordinates in range.
void validate(const geom::ContourStack& stack) {
  const auto& s = stack.sections;
  if (s.size() > kMaxSections)
    throw InvalidInputError("the stack has " + std::to_string(s.size()) + " sections; at most " +
                                std::to_string(kMaxSections) + " are supported (the perturbation's ranks)",
                            s.size() - 1);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!std::isfinite(s[i].z) || !geom::in_exact_range(s[i].z))
      throw InvalidInputError("section " + std::to_string(i) + ": z out of range", i);
    if (i > 0 && !(s[i - 1].z < s[i].z))
      throw InvalidInputError("section " + std::to_string(i) + ": z not above the previous section", i);
    for (std::size_t c = 0; c < s[i].contours.size(); ++c) {
      for (const geom::Point2& p : s[i].contours[c].points) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !geom::in_exact_range(p))
          throw InvalidInputError("section " + std::to_string(i) + ", contour " + std::to_string(c) +
                                      ": coordinate out of range",
                                  i, c);
      }
    }
  }
}

/// Defects of a result: non-manifold vertices plus uncovered region triangles.
std::size_t defects(const Statistics& s) { return s.nonmanifold_vertices + s.uncovered_region_triangles; }

/// The refined planes of a reconstruction: the input sections, and the copies the repair
/// inserted (a copy has its source's triangulation, points and all, at its own z).
/// While the planes are exactly those refine_planes(*source) makes, they may be released
/// to save memory during the slabs and rebuilt on demand (ensure_refined()).
struct PlaneSet {
  RefinedPlanes refined;               ///< empty while released
  /// The planes' meshes made with them (refine_plane_meshes), for the first solve();
  /// empty once taken (or when made from `refined`).
  std::vector<PlaneMesh> meshes;
  std::vector<double> z;
  std::vector<std::uint8_t> inserted;  ///< 1 for a copy
  std::vector<geom::Rank> rank_base;   ///< per plane (PlaneMesh::rank_base)
  std::vector<delaunay2d::PlaneStats> stats;
  const geom::ContourStack* source = nullptr;  ///< set while refine_planes(*source) rebuilds them
  std::size_t size() const { return z.size(); }
};

void ensure_refined(PlaneSet& set, const ReconstructOptions& options) {
  if (set.refined.empty() && set.source) set.refined = refine_planes(*set.source, options);
}

PlaneMesh mesh_of(const PlaneSet& set, std::size_t i) {
  PlaneMesh m = plane_mesh_from(*set.refined[i], set.rank_base[i]);
  m.z = set.z[i];
  return m;
}

/// Point counters of the input sections (copies not counted again).
Statistics plane_statistics(const PlaneSet& set) {
  Statistics st;
  for (std::size_t i = 0; i < set.size(); ++i)
    if (!set.inserted[i]) add_plane_statistics(set.stats[i], st);
  return st;
}

/// ORs the copy requests of `from` into `into` (sized n).
void merge_copies(const RepairProposals& from, RepairProposals& into, std::size_t n) {
  into.copy_above.resize(n, 0);
  into.copy_below.resize(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (i < from.copy_above.size()) into.copy_above[i] |= from.copy_above[i];
    if (i < from.copy_below.size()) into.copy_below[i] |= from.copy_below[i];
  }
}

/// True if `p` asks for any section copy.
bool asks_copies(const RepairProposals& p) {
  auto any = [](const std::vector<std::uint8_t>& f) { return std::find(f.begin(), f.end(), 1) != f.end(); };
  return any(p.copy_above) || any(p.copy_below);
}

/// Step 2 on refined planes, with the rounds of Steiner points: per slab, (a) graph G
/// and (b) elimination; then the surface and caps. Where the manifold repair cannot fix
/// a vertex by choosing tets, it proposes points to insert in that vertex's plane; the
/// plane is refined again and its slabs rebuilt. A round is kept only if it has fewer
/// defects than the best so far. `proposals` (optional) receives the section copies
/// (below).
/// On return the planes are those of the best round (the points of the rounds after it,
/// which did not lower the defects, are taken out again) and `proposals` holds the copies
/// asked for by the rounds up to the best one: the section copies (reconstruct()) start
/// from the planes the kept result was built on, and take no copy a rejected round asked
/// for where the best round asked for its own (on dummy_ROI-4 that extra copy costs 5 %
/// of volume). The exception: where the rounds up to the best asked for no copy at all,
/// their defects all got Steiner points, which did not help; the defect a point moved (to
/// the new point, or to a neighbour section) then often has solid on one side only, and a
/// later round asks for the copy the best round's repair could not see was needed
/// (tests/data/regress/README.md, "rejected rounds"). `proposals` then holds the copies
/// of every round, and each plane they copy keeps the points of every round (the requests
/// were made on the planes with those points).
Reconstruction solve(PlaneSet& set, const ReconstructOptions& options, ProgressMeter& meter,
                     RepairProposals* proposals, double& planes_seconds) {
  const std::size_t n = set.size();
  const unsigned threads = resolve_threads(options.threads);
  // The meshes (and stats) that came with the set (input_planes), taken once; else made
  // from the refined planes (rebuilt if they were released).
  std::vector<PlaneMesh> planes = std::move(set.meshes);
  set.meshes.clear();
  if (planes.size() != n) {
    ensure_refined(set, options);
    planes.resize(n);
    parallel_for(n, threads, [&](std::size_t i) { planes[i] = mesh_of(set, i); });
    set.stats.resize(n);
    for (std::size_t i = 0; i < n; ++i) set.stats[i] = set.refined[i]->stats();
  }
  if (set.source) set.refined.clear();  // rebuilt only if a repair needs them
  Reconstruction r;
  RepairProposals round_proposals;
  SlabCache cache;
  bool have_best = false;
  std::size_t best_defects = 0;
  Statistics best_planes;
  // The best round's planes: a plane's state when the best round was built, saved
  // before a later round first changes it (empty: unchanged since the best round).
  RefinedPlanes best_refined(n);
  std::vector<delaunay2d::PlaneStats> best_stats(n);
  const geom::ContourStack* best_source = set.source;
  RepairProposals asked;  // the copies asked for by the rounds so far
  for (int round = 0;; ++round) {
    const bool last = round == kSteinerRounds || !options.manifold_repair;
    Reconstruction attempt;
    build_solid(planes, options, attempt, &meter, &round_proposals, &cache, &set.inserted);
    if (meter.stopped()) throw Cancelled();
    const std::size_t found = defects(attempt.stats);
#ifdef STRATA_DEBUG_MANIFOLD
    std::fprintf(stderr, "round %d: %zu defects (%zu non-manifold, %zu uncovered)\n", round, found,
                 attempt.stats.nonmanifold_vertices, attempt.stats.uncovered_region_triangles);
#endif
    const bool now_best = !have_best || found < best_defects;
    if (now_best) {
      have_best = true;
      best_defects = found;
      r.surface = std::move(attempt.surface);
      r.tets = std::move(attempt.tets);
      r.stats = std::move(attempt.stats);
      best_planes = plane_statistics(set);
      for (auto& p : best_refined) p.reset();  // planes saved from now on are this round's
      best_source = set.source;
    }
    merge_copies(round_proposals, asked, n);
    if (proposals && now_best) {
      proposals->copy_above = asked.copy_above;
      proposals->copy_below = asked.copy_below;
    }
    if (last || found == 0) break;
    const auto clock = std::chrono::steady_clock::now();
    ensure_refined(set, options);
    std::size_t inserted = 0;
    cache.plane_changed.assign(n, 0);
    auto save = [&](std::size_t i) {
      if (best_refined[i]) return;
      best_refined[i] = std::make_unique<delaunay2d::PlaneTriangulation>(*set.refined[i]);
      best_stats[i] = set.stats[i];
    };
    // Each proposed point in turn (add_steiner_points takes a list one point at a time,
    // so this is the same as passing the plane's list); where one adds nothing (it lands
    // on a vertex or a contour: exact location), its alternative goes in after all of them.
    std::vector<std::vector<geom::Point2>> alternatives(n);
    for (std::size_t i = 0; i < round_proposals.steiner.size(); ++i) {
      for (const SteinerPoint& p : round_proposals.steiner[i]) {
        save(i);
        const std::size_t added = set.refined[i]->add_steiner_points({p.point});
        inserted += added;
        if (added > 0) cache.plane_changed[i] = 1;
        if (added == 0 && p.alternative.plane < n) alternatives[p.alternative.plane].push_back(p.alternative.point);
#ifdef STRATA_DEBUG_MANIFOLD
        std::fprintf(stderr, "steiner plane %zu: (%.17g %.17g) %s\n", i, p.point.x, p.point.y,
                     added ? "inserted" : "not inserted");
#endif
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (alternatives[i].empty()) continue;
      save(i);
      const std::size_t added = set.refined[i]->add_steiner_points(alternatives[i]);
#ifdef STRATA_DEBUG_MANIFOLD
      for (const geom::Point2& q : alternatives[i]) std::fprintf(stderr, "alternative plane %zu: (%.17g %.17g)\n", i, q.x, q.y);
#endif
      inserted += added;
      if (added > 0) cache.plane_changed[i] = 1;
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (!cache.plane_changed[i]) continue;
      set.source = nullptr;  // no longer what refine_planes makes
      set.stats[i] = set.refined[i]->stats();
      planes[i] = mesh_of(set, i);
    }
    planes_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - clock).count();
    if (inserted == 0) break;
  }
  // The copies of the rejected rounds, where the best round asked for none (above); the
  // planes they copy keep every round's points.
  std::vector<std::uint8_t> keep(n, 0);
  if (proposals && !asks_copies(*proposals) && asks_copies(asked)) {
    proposals->copy_above = asked.copy_above;
    proposals->copy_below = asked.copy_below;
    for (std::size_t i = 0; i < n; ++i) keep[i] = asked.copy_above[i] | asked.copy_below[i];
  }
  // Back to the best round's planes.
  bool kept_points = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (!best_refined[i]) continue;
    if (keep[i]) {
      kept_points = true;
      continue;
    }
    set.refined[i] = std::move(best_refined[i]);
    set.stats[i] = best_stats[i];
  }
  set.source = kept_points ? nullptr : best_source;
  if (set.source) set.refined.clear();  // what refine_planes(*source) makes
  r.stats.contours = best_planes.contours;
  r.stats.points = best_planes.points;
  r.stats.added_containment = best_planes.added_containment;
  r.stats.added_obtuse = best_planes.added_obtuse;
  r.stats.added_skeleton = best_planes.added_skeleton;
  r.stats.added_steiner = best_planes.added_steiner;
  return r;
}

/// The planes with a copy of plane i inserted halfway to its neighbour above (below)
/// wherever proposals.copy_above[i] (copy_below[i]) is set; when both planes of a gap
/// ask for a copy, they go at one and two thirds of it. A copy is skipped if its z is not
/// strictly between its neighbours' or not in the predicates' exact range.
PlaneSet with_copies(PlaneSet& set, const ReconstructOptions& options, const RepairProposals& proposals,
                     std::size_t& inserted) {
  ensure_refined(set, options);
  PlaneSet out;
  inserted = 0;
  auto flag = [](const std::vector<std::uint8_t>& f, std::size_t i) { return i < f.size() && f[i] != 0; };
  // A copy's vertex i ranks right after its source's vertex i (copy_rank_base with the
  // next free copy number of the source's section): the slab between a plane and its
  // copy is then exactly the prism over the plane's triangles, even where four of its
  // points are cocircular.
  std::map<geom::Rank, std::uint32_t> last_copy;  // per section: highest copy number used
  for (geom::Rank b : set.rank_base) {
    std::uint32_t& last = last_copy[copy_rank_base(b, 0)];
    last = std::max(last, static_cast<std::uint32_t>(b - copy_rank_base(b, 0)));
  }
  auto push = [&](std::size_t from, double z, geom::Rank base) {
    out.refined.push_back(std::make_unique<delaunay2d::PlaneTriangulation>(*set.refined[from]));
    out.z.push_back(z);
    out.inserted.push_back(base != set.rank_base[from] ? 1 : set.inserted[from]);
    out.rank_base.push_back(base);
  };
  auto add_copy = [&](std::size_t from, double z, double next) {
    if (!(out.z.back() < z) || !(z < next) || !geom::in_exact_range(z)) return;
    std::uint32_t& last = last_copy[copy_rank_base(set.rank_base[from], 0)];
    if (last + 1 >= (std::uint32_t{1} << kRankCopyBits)) return;
    push(from, z, copy_rank_base(set.rank_base[from], ++last));
    ++inserted;
  };
  for (std::size_t i = 0; i < set.size(); ++i) {
    push(i, set.z[i], set.rank_base[i]);
    if (i + 1 == set.size()) break;
    const bool up = flag(proposals.copy_above, i), down = flag(proposals.copy_below, i + 1);
    const double a = set.z[i], b = set.z[i + 1], gap = b - a;
    if (up && down) {
      add_copy(i, a + gap / 3, b);
      add_copy(i + 1, a + 2 * (gap / 3), b);
    } else if (up) {
      add_copy(i, a + 0.5 * gap, b);
    } else if (down) {
      add_copy(i + 1, a + 0.5 * gap, b);
    }
  }
  return out;
}

/// Step 1: the meshes and stats of the refined planes of the input sections (the planes
/// themselves released: refine_plane_meshes), at their z, with their section rank bases;
/// `meter` (optional) counts them.
PlaneSet input_planes(const geom::ContourStack& stack, const ReconstructOptions& options, ProgressMeter* meter) {
  PlaneSet set;
  PlaneMeshes made = refine_plane_meshes(stack, options, meter);
  set.meshes = std::move(made.meshes);
  set.stats = std::move(made.stats);
  const std::size_t n = stack.sections.size();
  for (const geom::Section& s : stack.sections) set.z.push_back(s.z);
  set.inserted.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) set.rank_base.push_back(section_rank_base(static_cast<std::uint32_t>(i)));
  set.source = &stack;
  return set;
}

/// Step 2 on the planes of step 1 (`set`, n > 0 planes): solve(), then the section copies
/// (below).
Reconstruction solve_with_copies(PlaneSet& set, const ReconstructOptions& options, ProgressMeter& meter,
                                 double& planes_seconds) {
  const std::size_t n = set.size();
  RepairProposals proposals;
  Reconstruction r = solve(set, options, meter, options.manifold_repair ? &proposals : nullptr, planes_seconds);
  // Defects left at caps (a vertex with solid on one side only, e.g. a hole that begins
  // right above the last section of a part), cones hanging from a vertex, and region
  // triangles covered from neither side (a contour with no partner above or below): a
  // copy of that plane halfway to its neighbour makes an exact prism there (the copy has
  // the same triangulation), so the section has solid on both sides (or, for a lone
  // contour, a slab of half the spacing). Up to kCopyRounds passes, each kept only if it
  // has fewer defects.
  // A pass that does not lower the defects may still ask for copies a further pass needs
  // (a copy moves a hole to the copy, whose Steiner point then uncovers triangles of the
  // next section that only a copy of that section covers): one such pass is built on
  // (`pending`) before giving up; its result is kept only if it has fewer defects.
  std::size_t inserted_total = 0, inserted_pending = 0;
  PlaneSet pending;
  PlaneSet* base = &set;
  bool looked_ahead = false;
  for (int round = 0; round < kCopyRounds && options.manifold_repair && defects(r.stats) > 0 && n > 1; ++round) {
    std::size_t inserted = 0;
    PlaneSet thick = with_copies(*base, options, proposals, inserted);
    if (inserted == 0) break;
    RepairProposals next;
    Reconstruction t = solve(thick, options, meter, &next, planes_seconds);
#ifdef STRATA_DEBUG_MANIFOLD
    std::fprintf(stderr, "copy pass: %zu sections inserted, defects %zu -> %zu\n", inserted, defects(r.stats),
                 defects(t.stats));
#endif
    if (defects(t.stats) >= defects(r.stats)) {
      if (looked_ahead) break;
      looked_ahead = true;
      inserted_pending += inserted;
      pending = std::move(thick);
      base = &pending;
      proposals = std::move(next);
      continue;
    }
    inserted_total += inserted_pending + inserted;
    inserted_pending = 0;
    t.stats.inserted_sections = inserted_total;
    t.stats.seconds.graph += r.stats.seconds.graph;
    t.stats.seconds.elimination += r.stats.seconds.elimination;
    t.stats.seconds.surface += r.stats.seconds.surface;
    r = std::move(t);
    set = std::move(thick);
    base = &set;
    proposals = std::move(next);
  }
  return r;
}

}  // namespace

Reconstruction reconstruct(const geom::ContourStack& stack, const ReconstructOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  validate(stack);
  const std::size_t n = stack.sections.size();
  // Units: each plane once for (a)-(c), once more for (d), each slab, the surface. Extra
  // passes (below) report 1.0 until they end.
  const bool skeleton_pass = options.skeleton_points && n > 1;
  ProgressMeter meter(options.progress, n * (skeleton_pass ? 2 : 1) + (n > 1 ? n - 1 : 0) + 1);

  // 1. Per plane, (a)-(d): each section triangulated once, shared by both of its slabs.
  PlaneSet set = input_planes(stack, options, &meter);
  if (meter.stopped()) throw Cancelled();
  double planes_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // 2. Per slab: graph G, elimination, repair, surface (with Steiner rounds and section
  // copies; the copies start from the planes and requests of the best Steiner round, see
  // solve()).
  Reconstruction r = solve_with_copies(set, options, meter, planes_seconds);
  r.stats.sections = n;
  r.stats.seconds.planes = planes_seconds;
  meter.step("surface");
  if (meter.stopped()) throw Cancelled();
  r.stats.seconds.total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace strata::slab3d
