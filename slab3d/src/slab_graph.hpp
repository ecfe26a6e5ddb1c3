// Graph G of one slab (Boissonnat & Geiger section 4.2): the tetrahedra of the perturbed
// Delaunay tetrahedrization of the points of two adjacent planes, derived from the
// overlay of their two Voronoi diagrams without any 3D Delaunay code.
//
//   t1  : a triangle of the lower plane + the upper site nearest its circumcentre,
//   t2  : a triangle of the upper plane + the lower site nearest its circumcentre,
//   t12 : an edge ab below and an edge cd above whose Voronoi edges cross.
//
// Vertex numbering inside a slab: lower-plane vertex i is i, upper-plane vertex j is
// lower.vertex_count() + j. Tets are numbered t1 first (tet i is the t1 of lower triangle
// i), then t2 (tet t1_count + j is the t2 of upper triangle j), then the t12.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "plane_mesh.hpp"
#include "strata/geom/mesh.hpp"

namespace strata::slab3d {

/// Neighbour sentinels: no tet across the face (it lies on the convex hull of the two
/// planes' points), or the face is a triangle of one of the two planes (the tet across it,
/// if any, belongs to the adjacent slab).
inline constexpr std::int32_t kHullFace = -1;
inline constexpr std::int32_t kPlaneFace = -2;

struct SlabTets {
  std::uint32_t lower_vertices = 0;  ///< vertices below are [0, lower_vertices)
  std::uint32_t t1_count = 0;
  std::uint32_t t2_count = 0;
  /// v[t]: four slab vertex ids, positively oriented (geom::orient3d > 0). A t1 has its
  /// lower triangle in slots 0-2 and its upper apex in slot 3; a t2 its upper triangle in
  /// slots 0-2 and its lower apex in slot 3; a t12 its lower edge in slots 0-1 and its
  /// upper edge in slots 2-3 (elimination relies on this layout).
  std::vector<std::array<std::uint32_t, 4>> v;
  /// n[t][k]: the tet across the face opposite v[t][k], or kHullFace / kPlaneFace.
  std::vector<std::array<std::int32_t, 4>> n;
  /// Per t12 (index t - t1_count - t2_count): a half-edge of its lower edge ab and of its
  /// upper edge cd (for the region class of the edges).
  std::vector<std::uint32_t> t12_lower_edge;
  std::vector<std::uint32_t> t12_upper_edge;

  std::uint32_t first_t12() const { return t1_count + t2_count; }
  /// The kind of tet t, from its slot range: t1 in [0, t1_count), t2 up to first_t12(),
  /// t12 after.
  geom::TetKind kind(std::size_t t) const {
    return t < t1_count ? geom::TetKind::T1 : t < first_t12() ? geom::TetKind::T2 : geom::TetKind::T12;
  }
  std::size_t size() const { return v.size(); }
};

/// Builds the tets of the slab between `lower` and `upper` (lower.z < upper.z) with their
/// neighbours. Empty when either plane has no triangle. The work is linear in the size of
/// G (walks start from the previous answer). Throws std::logic_error if the walks find an
/// inconsistent overlay (an internal error: it cannot happen for valid triangulations).
SlabTets build_graph(const PlaneMesh& lower, const PlaneMesh& upper);
/// The same into g: its previous contents are replaced, and its vectors' storage is
/// reused (build_solid recycles it from slab to slab: no fresh memory per slab).
void build_graph(const PlaneMesh& lower, const PlaneMesh& upper, SlabTets& g);

/// For tests: slot (0..3) of the face of a t1 (lower) or t2 (upper) that contains the
/// edge of half-edge e of its plane triangle.
int t1_edge_slot(std::uint32_t e);
int t2_edge_slot(std::uint32_t e);

}  // namespace strata::slab3d
