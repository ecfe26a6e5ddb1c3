// The per-plane stage with the refinements of delaunay2d (steps (a)-(d)).
#include <memory>
#include <string>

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
    std::vector<std::vector<delaunay2d::Segment2>> segments(n);
    parallel_for(n, threads, [&](std::size_t i) {
      if (planes[i]->triangulation().dimension() < 2) return;
      const delaunay2d::Box box = planes[i]->bounding_box();
      for (std::size_t j : {i - 1, i + 1}) {
        if (j >= n || planes[j]->triangulation().dimension() < 2) continue;  // i - 1 wraps
        auto s = planes[j]->external_skeleton_segments(box);
        segments[i].insert(segments[i].end(), s.begin(), s.end());
      }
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
