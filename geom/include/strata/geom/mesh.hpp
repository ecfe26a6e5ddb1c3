// The outputs of a reconstruction as plain indexed arrays: a triangulated surface and a
// tetrahedral mesh. Produced by slab3d, written by io, checked by mesh_checks.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "strata/geom/point.hpp"

namespace strata::geom {

/// Closed surface: triangles index into vertices, counter-clockwise seen from outside
/// (normals point out; the signed volume is positive).
struct SurfaceMesh {
  std::vector<Point3> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

/// The three kinds of tetrahedra of a slab (Boissonnat & Geiger): t1 has a facet in the
/// lower plane and its apex in the upper one, t2 the reverse, t12 an edge in each.
enum class TetKind : std::uint8_t { T1 = 1, T2 = 2, T12 = 3 };

/// Tetrahedra, each positively oriented (geom::orient3d(v0, v1, v2, v3) > 0 in the
/// convention of predicates.hpp), with per-cell data.
struct TetMesh {
  std::vector<Point3> vertices;
  std::vector<std::array<std::uint32_t, 4>> tets;
  std::vector<TetKind> kinds;          // one per tet
  std::vector<std::uint32_t> slabs;    // one per tet: index of its lower section
};

}  // namespace strata::geom
