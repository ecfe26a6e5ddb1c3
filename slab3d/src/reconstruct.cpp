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

#include <chrono>
#include <cmath>
#include <string>

#include "parallel.hpp"
#include "planes.hpp"
#include "solid.hpp"

namespace strata::slab3d {
namespace {

/// Rounds of Steiner points (see Statistics::added_steiner).
constexpr int kSteinerRounds = 4;

/// Checks what the later stages rely on and cannot report themselves: z strictly
/// increasing and exactly representable in the predicates' range; coordinates in range.
void validate(const geom::ContourStack& stack) {
  const auto& s = stack.sections;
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

/// Steps 1 and 2 on one stack, with the rounds of Steiner points. `proposals` (optional)
/// receives the proposals of the kept round.
Reconstruction reconstruct_stack(const geom::ContourStack& stack, const ReconstructOptions& options,
                                 ProgressMeter& meter, RepairProposals* proposals) {
  const auto start = std::chrono::steady_clock::now();
  Reconstruction r;
  r.stats.sections = stack.sections.size();
  const std::size_t n = stack.sections.size();

  // 1. Per plane, (a)-(d): each section triangulated once, shared by both of its slabs.
  RefinedPlanes refined = refine_planes(stack, options, &meter);
  if (meter.stopped()) throw Cancelled();
  const unsigned threads = resolve_threads(options.threads);
  std::vector<PlaneMesh> planes = plane_meshes(refined, threads);
  double planes_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // 2. Per slab, (a) graph G and (b) elimination; then the surface and caps. Where the
  // manifold repair cannot fix a vertex by choosing tets, it proposes points to insert
  // in that vertex's plane; the plane is refined again and its slabs rebuilt. A round is
  // kept only if it has fewer defects than the best so far.
  RepairProposals round_proposals;
  SlabCache cache;
  bool have_best = false;
  std::size_t best_defects = 0;
  Statistics best_planes;
  for (int round = 0;; ++round) {
    const bool last = round == kSteinerRounds || !options.manifold_repair;
    Reconstruction attempt;
    attempt.stats.sections = r.stats.sections;
    build_solid(planes, options, attempt, &meter, &round_proposals, &cache);
    if (meter.stopped()) throw Cancelled();
    const std::size_t found = defects(attempt.stats);
    if (!have_best || found < best_defects) {
      have_best = true;
      best_defects = found;
      r.surface = std::move(attempt.surface);
      r.tets = std::move(attempt.tets);
      r.stats = std::move(attempt.stats);
      best_planes = Statistics{};
      add_plane_statistics(refined, best_planes);
      if (proposals) *proposals = round_proposals;
    }
    if (last || found == 0) break;
    const auto clock = std::chrono::steady_clock::now();
    std::size_t inserted = 0;
    cache.plane_changed.assign(n, 0);
    for (std::size_t i = 0; i < round_proposals.steiner.size(); ++i) {
      if (round_proposals.steiner[i].empty()) continue;
      const std::size_t k = refined[i]->add_steiner_points(round_proposals.steiner[i]);
      if (k == 0) continue;
      inserted += k;
      cache.plane_changed[i] = 1;
      planes[i] = plane_mesh_from(*refined[i], static_cast<std::uint32_t>(i));
    }
    planes_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - clock).count();
    if (inserted == 0) break;
  }
  r.stats.contours = best_planes.contours;
  r.stats.points = best_planes.points;
  r.stats.added_containment = best_planes.added_containment;
  r.stats.added_obtuse = best_planes.added_obtuse;
  r.stats.added_skeleton = best_planes.added_skeleton;
  r.stats.added_steiner = best_planes.added_steiner;
  r.stats.seconds.planes = planes_seconds;
  return r;
}

/// The stack with a copy of section i inserted halfway to its neighbour above (below)
/// wherever proposals.copy_above[i] (copy_below[i]) is set and the halfway z is strictly
/// between and exactly representable in the predicates' range.
geom::ContourStack with_copies(const geom::ContourStack& stack, const RepairProposals& proposals,
                               std::size_t& inserted) {
  geom::ContourStack out;
  inserted = 0;
  const auto& s = stack.sections;
  auto halfway = [](double a, double b, double& z) {
    z = a + 0.5 * (b - a);
    return a < z && z < b && geom::in_exact_range(z);
  };
  for (std::size_t i = 0; i < s.size(); ++i) {
    double z = 0;
    const bool below = i < proposals.copy_below.size() && proposals.copy_below[i] && i > 0 &&
                       !(proposals.copy_above.size() > i - 1 && proposals.copy_above[i - 1]) &&
                       halfway(s[i - 1].z, s[i].z, z);
    if (below) {
      out.sections.push_back(s[i]);
      out.sections.back().z = z;
      ++inserted;
    }
    out.sections.push_back(s[i]);
    if (i < proposals.copy_above.size() && proposals.copy_above[i] && i + 1 < s.size() &&
        halfway(s[i].z, s[i + 1].z, z)) {
      out.sections.push_back(s[i]);
      out.sections.back().z = z;
      ++inserted;
    }
  }
  return out;
}

}  // namespace

Reconstruction reconstruct(const geom::ContourStack& stack, const ReconstructOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  validate(stack);
  const std::size_t n = stack.sections.size();
  // Units: each plane once for (a)-(c), once more for (d), each slab, the surface. A
  // second pass (below) reports 1.0 until it ends.
  const bool skeleton_pass = options.skeleton_points && n > 1;
  ProgressMeter meter(options.progress, n * (skeleton_pass ? 2 : 1) + (n > 1 ? n - 1 : 0) + 1);

  RepairProposals proposals;
  Reconstruction r = reconstruct_stack(stack, options, meter, options.manifold_repair ? &proposals : nullptr);
  // Defects left at caps (a vertex with solid on one side only, e.g. a hole that begins
  // right above the last section of a part) and region triangles covered from neither
  // side (a contour with no partner above or below): a copy of that section halfway to
  // its neighbour makes a thin prism there, so the section has solid on both sides (or,
  // for a lone contour, a slab of half the spacing). The pass is kept only if it has
  // fewer defects.
  if (options.manifold_repair && defects(r.stats) > 0 && n > 1) {
    std::size_t inserted = 0;
    const geom::ContourStack thick = with_copies(stack, proposals, inserted);
    if (inserted > 0) {
      Reconstruction t = reconstruct_stack(thick, options, meter, nullptr);
      if (defects(t.stats) < defects(r.stats)) {
        const Statistics& input = r.stats;
        t.stats.sections = input.sections;
        t.stats.contours = input.contours;
        t.stats.points = input.points;
        t.stats.inserted_sections = inserted;
        t.stats.seconds.planes += r.stats.seconds.planes;
        t.stats.seconds.graph += r.stats.seconds.graph;
        t.stats.seconds.elimination += r.stats.seconds.elimination;
        t.stats.seconds.surface += r.stats.seconds.surface;
        r = std::move(t);
      }
    }
  }
  meter.step("surface");
  if (meter.stopped()) throw Cancelled();
  r.stats.seconds.total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace strata::slab3d
