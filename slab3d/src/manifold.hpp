// Manifold repair after elimination (b), (c), across all slabs (issue 4).
//
// Every vertex v lies in a plane i; the kept tets around v are those of slab i-1 (v is
// an upper vertex) and slab i (v a lower vertex). Their faces opposite v form the link of
// v, a triangulated sphere (a region "void" stands for the convex-hull side and for a
// missing slab). The boundary surface is a 2-manifold at v exactly when the kept part L
// of that sphere is empty, the whole sphere, or a closed disk: then the boundary edges of
// L (= the surface triangles at v) form one simple cycle. Elimination (b) can leave L
// with holes (an exterior notch reaching down from the other plane and touching v only),
// two pieces, or pieces pinched at a link vertex w (a non-manifold edge vw).
//
// Rule (removal only): while some v fails, remove kept tets around v that are
// *removable* -- a t12 (it meets each plane only in an edge), or a t1 / t2 whose facet
// triangle is also covered by the kept tet of the adjacent slab across it -- chosen as:
//   1. the complement of L is disconnected: the shortest path of removable kept tets
//      (across faces containing v) joining one complement component to another;
//   2. else L is disconnected: the smallest component of L, if all removable;
//   3. else L is pinched at a link vertex w: the smallest fan of kept tets around edge
//      vw, if all removable.
// Slice consistency holds throughout: removing a t12 uncovers no region triangle, and a
// t1 / t2 is removed only while the other side still covers its facet (the triangle
// becomes a cap); removal never makes a kept tet meet a plane outside its region. A choice
// is applied only if it strictly lowers the number of non-manifold vertices among the
// vertices of the removed tets (the only links it changes); otherwise it is undone and v
// counts as unrepaired. So the repair never makes the surface worse, and it terminates:
// every applied repair lowers the global count of non-manifold vertices. Work: O(total link size * repairs), linear in practice.
// Deterministic: vertices are examined sequentially in a fixed order (a FIFO queue seeded
// in global vertex order), independent of the thread count.
// When no removable choice exists the vertex stays non-manifold and is counted.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "plane_mesh.hpp"
#include "slab_solid.hpp"

namespace strata::slab3d {

struct ManifoldRepair {
  std::size_t removed_tets = 0;         ///< tets removed by the repair
  std::size_t unrepaired_vertices = 0;  ///< vertices still non-manifold at the end
};

/// slabs[s] is the slab between planes[s] and planes[s + 1]. Updates slabs[s].keep.
ManifoldRepair repair_manifold(const std::vector<PlaneMesh>& planes, std::vector<SlabWork>& slabs);

}  // namespace strata::slab3d
