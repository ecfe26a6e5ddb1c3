// Verification beside the code: the tets of one slab, before elimination, tile the convex
// hull of the two planes' points and are Delaunay for the perturbed points. Exact
// predicates only. Used by the tests and the fuzzers; never on the hot path.
#pragma once

#include <string>

#include "slab_graph.hpp"

namespace strata::slab3d {

struct SlabCheck {
  bool ok = true;
  std::string message;  ///< the first violated property, empty when ok
};

/// Checks, for the output of build_graph(lower, upper):
///  * t1 i / t2 j have lower triangle i / upper triangle j as their plane facet, the
///    kinds match the planes of the vertices, and every vertex of both planes is used;
///  * every tet has positive volume (geom::orient3d > 0);
///  * neighbour links are mutual, each interior face is shared by exactly two tets lying
///    on opposite sides of it, no face is held by three tets, faces in a plane are
///    kPlaneFace and nothing else is;
///  * each tet is Delaunay: the vertex opposite across each interior face lies outside
///    its perturbed circumsphere (geom::insphere_sos);
///  * if `hull_faces_exhaustive`, every kHullFace face has all points on its inner side
///    (O(hull faces x points)).
/// Together: a Delaunay tiling of the convex hull, covering it once.
SlabCheck check_slab_tiling(const PlaneMesh& lower, const PlaneMesh& upper, const SlabTets& g,
                            bool hull_faces_exhaustive = true);

}  // namespace strata::slab3d
