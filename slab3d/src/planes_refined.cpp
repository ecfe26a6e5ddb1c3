// The per-plane stage with the refinements of delaunay2d (steps (a)-(d)).
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "parallel.hpp"
#include "plane_convert.hpp"
#include "planes.hpp"

namespace strata::slab3d {
namespace {

std::string located(const char* what, std::size_t section, const std::exception& e) {
  return std::string(what) + " in section " + std::to_string(section) + ": " + e.what();
}

}  // namespace

PlaneMesh plane_mesh_from(const delaunay2d::PlaneTriangulation& plane, geom::Rank rank_base) {
  return detail::convert(plane.triangulation(), plane.z(), rank_base,
                 [&](delaunay2d::TriangleId t, std::uint32_t f, PlaneMesh& m) {
                   m.inside[f] = plane.is_inside(t) ? 1 : 0;
                   for (int j = 0; j < 3; ++j)
                     m.contour[3 * f + j] =
                         plane.edge_kind(t, (j + 2) % 3) == delaunay2d::EdgeKind::Contour;
                 });
}

RefinedPlanes refine_planes(const geom::ContourStack& stack, const ReconstructOptions& options,
                            ProgressMeter* meter) {
  using delaunay2d::PlaneTriangulation;
  const std::size_t n = stack.sections.size();
  const unsigned threads = resolve_threads(options.threads);
  RefinedPlanes planes(n);
  parallel_for(n, threads, [&](std::size_t i) {  // (a) Delaunay, (b) containment, (c) obtuse
    if (meter && meter->stopped()) return;
    try {
      planes[i] = std::make_unique<PlaneTriangulation>(stack.sections[i]);
    } catch (const delaunay2d::DegenerateContourError& e) {
      throw InvalidInputError(located("degenerate contour", i, e), i, e.contour());
    } catch (const delaunay2d::RefinementError& e) {
      throw InvalidInputError(located("contours cross or touch", i, e), i, e.contour());
    } catch (const delaunay2d::CoordinateRangeError& e) {
      throw InvalidInputError(located("coordinate out of range", i, e), i);
    }
    if (meter) meter->step("planes");
  });
  if (meter && meter->stopped()) return {};
  if (options.skeleton_points && n > 1) {  // (d) the neighbours' external skeletons
    // Plane i gets the segments of plane i - 1 then those of plane i + 1, each clipped to
    // the box of plane i; each plane computes its segments for both neighbours in one pass.
    const auto flat = [&](std::size_t i) { return planes[i]->triangulation().dimension() < 2; };
    std::vector<delaunay2d::Box> boxes(n);
    for (std::size_t i = 0; i < n; ++i) boxes[i] = planes[i]->bounding_box();
    std::vector<std::vector<delaunay2d::Segment2>> to_prev(n), to_next(n);
    parallel_for(n, threads, [&](std::size_t j) {
      if (flat(j)) return;
      const bool prev = j > 0 && !flat(j - 1);
      const bool next = j + 1 < n && !flat(j + 1);
      if (prev && next) {
        planes[j]->external_skeleton_segments(boxes[j - 1], boxes[j + 1], to_prev[j], to_next[j]);
      } else if (prev) {
        to_prev[j] = planes[j]->external_skeleton_segments(boxes[j - 1]);
      } else if (next) {
        to_next[j] = planes[j]->external_skeleton_segments(boxes[j + 1]);
      }
    });
    std::vector<std::vector<delaunay2d::Segment2>> segments(n);
    parallel_for(n, threads, [&](std::size_t i) {
      if (flat(i)) return;
      std::vector<delaunay2d::Segment2>& s = segments[i];
      if (i > 0) s = std::move(to_next[i - 1]);
      if (i + 1 < n) s.insert(s.end(), to_prev[i + 1].begin(), to_prev[i + 1].end());
    });
    parallel_for(n, threads, [&](std::size_t i) {
      if (meter && meter->stopped()) return;
      if (!segments[i].empty()) {
        try {
          planes[i]->add_skeleton_points(segments[i]);
        } catch (const delaunay2d::RefinementError& e) {
          throw InvalidInputError(located("refinement failed", i, e), i, e.contour());
        }
      }
      if (meter) meter->step("skeleton");
    });
    if (meter && meter->stopped()) return {};
  }
  return planes;
}

std::vector<PlaneMesh> plane_meshes(const RefinedPlanes& planes, unsigned threads) {
  std::vector<PlaneMesh> meshes(planes.size());
  parallel_for(planes.size(), threads, [&](std::size_t i) {
    meshes[i] = plane_mesh_from(*planes[i], section_rank_base(static_cast<std::uint32_t>(i)));
  });
  return meshes;
}

void add_plane_statistics(const delaunay2d::PlaneStats& s, Statistics& stats) {
  stats.contours += s.contours;
  stats.points += s.contour_vertices;
  stats.added_containment += s.added_containment;
  stats.added_obtuse += s.added_obtuse;
  stats.added_skeleton += s.added_skeleton;
  stats.added_steiner += s.added_steiner;
}

void add_plane_statistics(const RefinedPlanes& planes, Statistics& stats) {
  for (const auto& p : planes) add_plane_statistics(p->stats(), stats);
}

std::vector<PlaneMesh> triangulate_planes(const geom::ContourStack& stack,
                                          const ReconstructOptions& options, Statistics& stats,
                                          ProgressMeter* meter) {
  const RefinedPlanes planes = refine_planes(stack, options, meter);
  if (planes.empty() || (meter && meter->stopped())) return {};
  add_plane_statistics(planes, stats);
  return plane_meshes(planes, resolve_threads(options.threads));
}

}  // namespace strata::slab3d
