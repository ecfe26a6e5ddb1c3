// The promises of DESIGN.md checked on a reconstruction, exactly where they are
// combinatorial or a predicate sign. Used by the tests and the fuzzers.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "strata/geom/mesh.hpp"
#include "strata/slab3d/reconstruct.hpp"

namespace strata::slab3d {

/// One connected component of a surface.
struct SurfaceComponent {
  std::size_t vertices = 0;
  std::size_t edges = 0;
  std::size_t triangles = 0;
  long euler = 0;       ///< V - E + F
  long genus = 0;       ///< (2 - euler) / 2 for a closed orientable surface
  double volume = 0.0;  ///< enclosed signed volume (floating point; < 0 for a cavity)
};

struct SurfaceReport {
  std::vector<SurfaceComponent> components;  ///< ordered by their smallest vertex index
  std::vector<std::string> problems;         ///< empty when every promise holds
  bool ok() const { return problems.empty(); }
};

/// Closed, edge-manifold and consistently oriented (every edge in exactly two triangles,
/// which traverse it in opposite directions), vertex-manifold (the link of every vertex
/// is one cycle), no degenerate triangle (repeated vertex), every vertex used, positive
/// total enclosed volume (a component bounding a cavity has negative volume; that each
/// face points out of the solid is checked exactly by check_reconstruction). The topology
/// is geom::analyze_topology's (components: triangles connected through shared vertices);
/// each problem says how many edges, vertices or triangles have it. O(n log n).
SurfaceReport check_surface(const geom::SurfaceMesh& surface);

/// Every tet positively oriented (exact geom::orient3d), a face is held by at most two
/// tets and then they lie on opposite sides of it (conforming, no overlap across a face),
/// kinds and slabs sized like tets. Returns the problems found (empty when fine).
std::vector<std::string> check_tets(const geom::TetMesh& tets);

/// check_surface + check_tets + the surface is exactly the boundary of the kept tets
/// (faces held by one tet, outward), + stats.verification. Needs keep_tets.
std::vector<std::string> check_reconstruction(const Reconstruction& r);

/// Sum of the volumes of the tets (floating point).
double tets_volume(const geom::TetMesh& tets);

}  // namespace strata::slab3d
