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
  const std::vector<PlaneMesh> planes = triangulate_planes(stack, options, r.stats, &meter);
  if (meter.stopped()) throw Cancelled();
  r.stats.seconds.planes =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // 2. Per slab, (a) graph G and (b) elimination; then the surface and caps.
  build_solid(planes, options, r, &meter);
  if (meter.stopped()) throw Cancelled();
  meter.step("surface");
  if (meter.stopped()) throw Cancelled();

  r.stats.seconds.total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace strata::slab3d
