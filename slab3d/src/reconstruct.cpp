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

}  // namespace

Reconstruction reconstruct(const geom::ContourStack& stack, const ReconstructOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  validate(stack);
  Reconstruction r;
  r.stats.sections = stack.sections.size();

  const std::size_t n = stack.sections.size();
  // Units: each plane once for (a)-(c), once more for (d), each slab, the surface.
  const bool skeleton_pass = options.skeleton_points && n > 1;
  ProgressMeter meter(options.progress, n * (skeleton_pass ? 2 : 1) + (n > 1 ? n - 1 : 0) + 1);

  // 1. Per plane, (a)-(d): each section triangulated once, shared by both of its slabs.
  RefinedPlanes refined = refine_planes(stack, options, &meter);
  if (meter.stopped()) throw Cancelled();
  const unsigned threads = resolve_threads(options.threads);
  std::vector<PlaneMesh> planes = plane_meshes(refined, threads);
  double planes_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // 2. Per slab, (a) graph G and (b) elimination; then the surface and caps. Where the
  // manifold repair cannot fix a vertex by choosing tets, it proposes points to insert
  // in that vertex's plane; the plane is refined again and the solid rebuilt.
  // Every round is kept only if it has fewer defects (non-manifold vertices + uncovered
  // region triangles) than the best so far.
  std::vector<std::vector<geom::Point2>> steiner;
  SlabCache cache;
  bool have_best = false;
  std::size_t best_defects = 0;
  Statistics best_planes;
  for (int round = 0;; ++round) {
    const bool last = round == kSteinerRounds || !options.manifold_repair;
    Reconstruction attempt;
    attempt.stats.sections = r.stats.sections;
    build_solid(planes, options, attempt, &meter, last ? nullptr : &steiner, &cache);
    if (meter.stopped()) throw Cancelled();
    const std::size_t defects = attempt.stats.nonmanifold_vertices + attempt.stats.uncovered_region_triangles;
    if (!have_best || defects < best_defects) {
      have_best = true;
      best_defects = defects;
      r.surface = std::move(attempt.surface);
      r.tets = std::move(attempt.tets);
      r.stats = std::move(attempt.stats);
      best_planes = Statistics{};
      add_plane_statistics(refined, best_planes);
    }
    if (last || defects == 0) break;
    const auto clock = std::chrono::steady_clock::now();
    std::size_t inserted = 0;
    cache.plane_changed.assign(n, 0);
    for (std::size_t i = 0; i < steiner.size(); ++i) {
      if (steiner[i].empty()) continue;
      const std::size_t k = refined[i]->add_steiner_points(steiner[i]);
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
  meter.step("surface");
  if (meter.stopped()) throw Cancelled();

  r.stats.seconds.total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace strata::slab3d
