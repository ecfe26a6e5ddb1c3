// The per-slab stage and the assembly of the solid, from already triangulated planes.
// reconstruct() = validation + triangulate_planes() + build_solid(); tests call
// build_solid() directly with hand-made planes.
#pragma once

#include <vector>

#include "plane_mesh.hpp"
#include "slab_solid.hpp"
#include "strata/slab3d/reconstruct.hpp"

namespace strata::slab3d {

class ProgressMeter;  // parallel.hpp

/// planes[i] is section i (any may be empty). Runs every slab (graph G, elimination,
/// faces) on the thread pool, then assembles the surface: the slabs' faces, plus every
/// region triangle whose plane is covered by a kept tet from exactly one side (a cap,
/// facing the uncovered side). Fills r.surface, r.tets and the tet, surface and timing
/// statistics (seconds.graph / elimination / surface).
/// `meter` (optional) is stepped once per slab; when it is stopped the remaining slabs
/// are skipped and build_solid() returns early (the caller throws Cancelled).
/// `cache` (optional): reuses the slabs of a previous call whose planes did not change
/// (cache->plane_changed), and is updated for the next call.
/// `steiner` (optional): filled per plane with the points that the manifold repair
/// proposes to insert (see manifold.hpp) when it leaves vertices non-manifold.
void build_solid(const std::vector<PlaneMesh>& planes, const ReconstructOptions& options,
                 Reconstruction& r, ProgressMeter* meter = nullptr,
                 std::vector<std::vector<geom::Point2>>* steiner = nullptr, SlabCache* cache = nullptr);

}  // namespace strata::slab3d
