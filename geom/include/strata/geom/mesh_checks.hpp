// Checks of a triangulated surface: the promises of DESIGN.md (closed, 2-manifold,
// consistently oriented, outward, free of self-intersections), its topology (Euler
// characteristic and genus of each connected component), its volume and area.
//
// Every yes/no answer is exact: combinatorial ones look at indices only, geometric ones
// use the exact predicates of predicates.hpp (orient2d, orient3d) on input coordinates,
// or an exact sum (signed_volume_sign). There is no tolerance anywhere. The geometric
// checks require every coordinate to satisfy in_exact_range() (point.hpp) and throw
// MeshCheckError otherwise; every function throws MeshCheckError for a triangle index out
// of range.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include "strata/geom/mesh.hpp"

namespace strata::geom {

/// The mesh cannot be checked: an index out of range, or a coordinate outside the range
/// on which the predicates are exact.
class MeshCheckError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// One connected component: triangles connected through shared vertices.
struct ComponentTopology {
  std::uint32_t first_triangle = 0;  // smallest triangle index in the component
  std::size_t triangles = 0;
  std::size_t vertices = 0;          // distinct vertices used by its triangles
  std::size_t edges = 0;             // distinct undirected edges
  std::int64_t euler = 0;            // vertices - edges + triangles
  /// Closed, manifold (edges and vertices) and consistently oriented: the component is a
  /// closed orientable surface, and genus is meaningful.
  bool closed_orientable_manifold = false;
  /// (2 - euler) / 2 when closed_orientable_manifold, else -1.
  std::int64_t genus = -1;
};

/// Combinatorial structure of a triangle mesh (indices only; coordinates are not read).
/// Triangles with a repeated vertex index are counted in index_degenerate_triangles and
/// otherwise ignored; vertices no triangle uses are ignored.
struct MeshTopology {
  std::size_t triangles = 0;
  std::size_t used_vertices = 0;
  std::size_t edges = 0;                     // distinct undirected edges
  std::size_t index_degenerate_triangles = 0;  // a vertex index repeated in one triangle
  std::size_t boundary_edges = 0;            // in exactly one triangle
  std::size_t nonmanifold_edges = 0;         // in three triangles or more
  std::size_t nonmanifold_vertices = 0;      // link not a single cycle (or single path)
  std::size_t misoriented_edges = 0;         // an edge traversed twice in one direction
  std::vector<ComponentTopology> components;  // ordered by first_triangle
  /// Per triangle: its index in components, or kNoComponent for an index-degenerate one.
  std::vector<std::uint32_t> component_of_triangle;
  static constexpr std::uint32_t kNoComponent = 0xFFFFFFFFu;

  /// Every edge in exactly two triangles.
  bool closed() const { return boundary_edges == 0 && nonmanifold_edges == 0; }
  /// No edge in more than two triangles.
  bool edge_manifold() const { return nonmanifold_edges == 0; }
  /// The triangles around every vertex form one fan: the link of the vertex is one cycle
  /// (or one path, for a vertex on the boundary).
  bool vertex_manifold() const { return nonmanifold_vertices == 0; }
  bool manifold() const { return edge_manifold() && vertex_manifold(); }
  /// No directed edge (u, v) appears in two triangles: neighbours across every edge
  /// used twice traverse it in opposite directions.
  bool oriented() const { return misoriented_edges == 0; }
  std::int64_t euler() const;  // sum over components
  /// Sum of the components' genera; -1 if any component is not a closed orientable manifold.
  std::int64_t genus() const;
};

/// The topology of `mesh`. O(n log n) in the number of triangles. Throws MeshCheckError
/// for an index out of range.
MeshTopology analyze_topology(const SurfaceMesh& mesh);

/// The exact sign (+1, 0, -1) of the signed volume sum over triangles (a, b, c) of
/// det[a; b; c] / 6 (the volume enclosed, positive when the triangles are oriented
/// counter-clockwise seen from outside, for a closed surface). Computed exactly: each
/// determinant is expanded into 24 exact floating-point products (error-free
/// transformations) and all are added into a fixed-point accumulator wide enough for the
/// whole exponent range, so the sign is right whatever the cancellation. O(n). Throws
/// MeshCheckError (index or exactness range).
int signed_volume_sign(const SurfaceMesh& mesh);

/// The signed volume as a double (rounded; relative to the first vertex for accuracy).
double signed_volume(const SurfaceMesh& mesh);
/// The total area as a double (rounded).
double surface_area(const SurfaceMesh& mesh);

/// True if the three corners of triangle t are collinear (exactly; this includes
/// repeated indices and coincident coordinates).
bool triangle_is_degenerate(const SurfaceMesh& mesh, std::uint32_t t);

/// True if triangles s and t (s != t) intersect other than in what they share by index:
/// with no common vertex, if they meet at all (touching counts); with one common vertex
/// v, if they meet in a point other than v; with a common edge, if they meet outside that
/// edge (coplanar and folded onto each other); with all three vertices in common, always.
/// False if either triangle is degenerate (see triangle_is_degenerate). Exact (orient3d,
/// orient2d). Throws MeshCheckError (index or exactness range).
bool triangles_intersect(const SurfaceMesh& mesh, std::uint32_t s, std::uint32_t t);

/// Pairs (s, t), s < t, with triangles_intersect(mesh, s, t), sorted; at most
/// `max_pairs` of them (the first found in a fixed order, then sorted). Degenerate
/// triangles are skipped. Candidates come from a uniform grid on the triangles' bounding
/// boxes (cell size about the mean triangle extent, coarsened until the grid holds at
/// most 16 entries per triangle), so the cost is near-linear for a surface whose
/// triangles are of similar size (a few microseconds per triangle: strata-bench
/// mesh-checks); the exact test decides each candidate. Worst case quadratic, when most
/// bounding boxes overlap (a stack of large parallel triangles). Throws MeshCheckError
/// (index or exactness range).
std::vector<std::pair<std::uint32_t, std::uint32_t>> self_intersections(
    const SurfaceMesh& mesh, std::size_t max_pairs = std::numeric_limits<std::size_t>::max());

/// All the checks at once (what `strata check` prints).
struct SurfaceCheck {
  MeshTopology topology;
  std::size_t degenerate_triangles = 0;  // geometrically degenerate (collinear corners)
  int volume_sign = 0;                   // signed_volume_sign()
  double volume = 0.0;
  double area = 0.0;
  /// At most the max_pairs asked for; empty if none.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> intersecting_pairs;

  bool closed() const { return topology.closed(); }
  bool manifold() const { return topology.manifold(); }
  bool oriented() const { return topology.oriented(); }
  /// Positive signed volume (the normals point out, overall; a cavity counts negatively).
  bool outward() const { return volume_sign > 0; }
  bool self_intersecting() const { return !intersecting_pairs.empty(); }
  /// Closed, manifold, oriented, outward, no degenerate triangle, no self-intersection,
  /// and at least one triangle.
  bool passes() const {
    return topology.triangles > 0 && closed() && manifold() && oriented() && outward() &&
           degenerate_triangles == 0 && !self_intersecting();
  }
};

/// Runs every check on `mesh`, recording up to `max_pairs` intersecting pairs. Throws
/// MeshCheckError (index or exactness range).
SurfaceCheck check_surface(const SurfaceMesh& mesh, std::size_t max_pairs = 16);

}  // namespace strata::geom
