// The per-plane stage seen from slab3d: every section triangulated once by delaunay2d
// (steps (a)-(d)), then converted to the flat PlaneMesh that both of its slabs read.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "plane_mesh.hpp"
#include "strata/delaunay2d/plane.hpp"
#include "strata/delaunay2d/triangulation.hpp"
#include "strata/geom/contours.hpp"
#include "strata/slab3d/reconstruct.hpp"

namespace strata::slab3d {

class ProgressMeter;  // parallel.hpp

/// The finite triangles of a refined, classified plane, with the given rank base
/// (section_rank_base or copy_rank_base, plane_mesh.hpp).
PlaneMesh plane_mesh_from(const delaunay2d::PlaneTriangulation& plane, geom::Rank rank_base);

/// The finite triangles of a bare triangulation (no contours: every triangle inside, no
/// contour edge), at height z, ranked as section `section`. For tests and benchmarks of
/// graph G.
PlaneMesh plane_mesh_from(const delaunay2d::Triangulation& tri, double z, std::uint32_t section);

/// The refined planes, one per section (kept so that points can be added later).
using RefinedPlanes = std::vector<std::unique_ptr<delaunay2d::PlaneTriangulation>>;

/// Steps (a)-(d) of every section, as triangulate_planes; no statistics.
RefinedPlanes refine_planes(const geom::ContourStack& stack, const ReconstructOptions& options,
                            ProgressMeter* meter = nullptr);

/// The flat meshes and point counters of every section after steps (a)-(d).
struct PlaneMeshes {
  std::vector<PlaneMesh> meshes;               ///< plane_mesh_from(plane i, section_rank_base(i))
  std::vector<delaunay2d::PlaneStats> stats;  ///< plane i's stats()
};

/// The same meshes and stats as plane_meshes(refine_planes(stack, options, meter)) (and
/// the same exceptions), without keeping every PlaneTriangulation: each worker streams
/// its run of consecutive sections through three reused planes (step (d) of plane i needs
/// the external skeletons of planes i - 1 and i + 1 after their (c)), converting each
/// plane as soon as its (d) is done. So the planes' arrays are mapped once per worker
/// instead of once per plane. A stopped `meter` gives empty vectors.
PlaneMeshes refine_plane_meshes(const geom::ContourStack& stack, const ReconstructOptions& options,
                                ProgressMeter* meter = nullptr);

/// The flat meshes of refined planes (in parallel on `threads`); the plain path that
/// refine_plane_meshes replaces, kept as the tests' reference for it.
std::vector<PlaneMesh> plane_meshes(const RefinedPlanes& planes, unsigned threads);

/// Adds the point counters of one plane (contours, points, added points) to stats.
void add_plane_statistics(const delaunay2d::PlaneStats& plane, Statistics& stats);

/// Runs delaunay2d on every section (in parallel): (a)-(c), then, if
/// options.skeleton_points, (d) with the external skeletons of both neighbours taken
/// after their (c). Fills the point counters of stats. Throws InvalidInputError.
/// `meter` (optional) is stepped once per plane and pass; a stopped meter makes the
/// remaining planes skip, and the caller checks meter->stopped() afterwards.
std::vector<PlaneMesh> triangulate_planes(const geom::ContourStack& stack,
                                          const ReconstructOptions& options, Statistics& stats,
                                          ProgressMeter* meter = nullptr);

}  // namespace strata::slab3d
