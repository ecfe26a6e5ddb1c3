// The per-slab stage and the assembly of the solid, from already triangulated planes.
// reconstruct() = validation + triangulate_planes() + build_solid(); tests call
// build_solid() directly with hand-made planes.
#pragma once

#include <vector>

#include "manifold.hpp"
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
/// What the manifold repair proposes where it leaves defects (see manifold.hpp).
struct RepairProposals {
  std::vector<std::vector<SteinerPoint>> steiner;  ///< per plane: points to insert
  /// Per plane: insert a copy of the section just above / below it (an unrepaired vertex
  /// of a cap, or a region triangle covered from neither side).
  std::vector<std::uint8_t> copy_above, copy_below;
};

/// `proposals` (optional): filled when the result has defects.
/// `inserted_planes` (optional): per plane, 1 for a copy the repair inserted (not an
/// input section): its uncovered region triangles are not counted (no promise there).
void build_solid(const std::vector<PlaneMesh>& planes, const ReconstructOptions& options,
                 Reconstruction& r, ProgressMeter* meter = nullptr, RepairProposals* proposals = nullptr,
                 SlabCache* cache = nullptr, const std::vector<std::uint8_t>* inserted_planes = nullptr);

}  // namespace strata::slab3d
