// The Delaunay triangulation of a set of points of the plane, over flat index arrays.
//
// Every combinatorial decision is an exact predicate of geom asked about input points:
// geom::orient2d (unperturbed: zero means really collinear) and geom::incircle_sos with
// the perturbation rank of a vertex equal to its id. So the triangulation is THE
// perturbed Delaunay triangulation of the points (unique for distinct points that are not
// all collinear), whatever the insertion order, as long as ranks stay attached to points.
//
// Layout.
//   * Vertices have dense ids 0..n-1 in the order they were added (insert() calls, or the
//     input order of from_points()). Exactly duplicated points are merged: a duplicate
//     gets the id of the vertex already there and is counted in stats().duplicates.
//   * Triangles have three vertex ids, counter-clockwise, and three neighbour ids,
//     neighbour i across the edge opposite vertex i. The hull is closed with one infinite
//     vertex (kInfiniteVertex): every hull edge has an infinite triangle on its outer
//     side, so every triangle has three neighbours. In an infinite triangle
//     (a, b, kInfiniteVertex) counter-clockwise means the finite edge a->b has the outer
//     side (the unbounded region) on its left.
//   * Triangle ids are dense 0..triangle_count()-1 and stable while no point is inserted;
//     insertion renumbers nothing but reuses and appends triangles.
//   * incident_triangle(v) gives one triangle around v, to start walks around it.
//
// Dimension. With fewer than three vertices, or all vertices collinear, there are no
// triangles (dimension() < 2); the vertices are kept and triangles appear as soon as a
// point off their line is inserted.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "strata/geom/point.hpp"

namespace strata::delaunay2d {

using VertexId = std::uint32_t;
using TriangleId = std::uint32_t;

/// The vertex "at infinity" closing the hull. Never a valid index into points().
inline constexpr VertexId kInfiniteVertex = 0xFFFFFFFFu;
/// No such triangle (incident_triangle() before the first triangle exists, ...).
inline constexpr TriangleId kNoTriangle = 0xFFFFFFFFu;

/// v: counter-clockwise vertex ids (at most one is kInfiniteVertex).
/// n: n[i] is the neighbour across the edge opposite v[i], i.e. edge (v[i+1], v[i+2]).
struct Triangle {
  std::array<VertexId, 3> v;
  std::array<TriangleId, 3> n;
};

/// A coordinate is outside geom::in_exact_range(): the predicates could not be exact.
class CoordinateRangeError : public std::invalid_argument {
 public:
  CoordinateRangeError(const std::string& what, geom::Point2 point)
      : std::invalid_argument(what), point_(point) {}
  geom::Point2 point() const { return point_; }

 private:
  geom::Point2 point_;
};

/// Where a point falls in the triangulation.
struct Location {
  enum class Kind : std::uint8_t {
    Face,     ///< strictly inside the finite triangle `triangle`
    Edge,     ///< in the relative interior of edge `index` of `triangle` (finite triangle)
    Vertex,   ///< equal to vertex `index` of `triangle`
    Outside,  ///< strictly beyond the hull edge of the infinite triangle `triangle`
    None,     ///< dimension() < 2: there are no triangles
  };
  Kind kind = Kind::None;
  TriangleId triangle = kNoTriangle;
  int index = -1;
  std::uint32_t steps = 0;  ///< triangles visited by the walk
};

/// Result of one insertion.
struct InsertResult {
  VertexId vertex;  ///< id of the new vertex, or of the existing equal one
  bool inserted;    ///< false when the point duplicated an existing vertex
};

/// Counters accumulated over the life of a triangulation.
struct TriangulationStats {
  std::uint64_t insertions = 0;   ///< points given to insert / from_points (with duplicates)
  std::uint64_t duplicates = 0;   ///< points merged into an existing vertex
  std::uint64_t walk_steps = 0;   ///< triangles visited by point location, summed
  std::uint64_t flips = 0;        ///< edge flips during legalisation
};

/// Outcome of a consistency check: ok, or the first violated property named in message.
struct Validation {
  bool ok = true;
  std::string message;
};

class Triangulation {
 public:
  Triangulation() = default;

  /// Triangulates points, inserting them in a spatial (Hilbert) order so that the total
  /// work is near linear for unordered input; ids are still the input order (of first
  /// occurrences; duplicates merged). If `ids` is given it receives, for each input
  /// point, its vertex id. Throws CoordinateRangeError (nothing built) if a coordinate
  /// is outside geom::in_exact_range().
  static Triangulation from_points(const std::vector<geom::Point2>& points,
                                   std::vector<VertexId>* ids = nullptr);

  /// Reserves room for n vertices (and their triangles).
  void reserve(std::size_t n);

  /// Removes every vertex and triangle and resets stats(): the triangulation is as if
  /// default-constructed, but its arrays keep their capacity, so that filling it again
  /// (many planes in a row) reuses memory already mapped instead of touching fresh
  /// pages. Never throws.
  void clear() noexcept;

  /// Inserts p, locating it by a walk that starts at the triangle of the previously
  /// inserted (or merged) vertex, so that points given in contour order cost O(1) each.
  /// Returns the new id, or the id of an equal existing vertex (inserted = false).
  /// Throws CoordinateRangeError (triangulation unchanged) if p is out of range.
  /// Note: location is O(1) in contour order, but the flips are not always: the vertices
  /// of a long smooth curve of varying curvature, in order, cost hundreds of flips each
  /// (516 per vertex measured on 20000). PlaneTriangulation inserts coarse to fine.
  InsertResult insert(const geom::Point2& p);

  /// As insert(p), but the walk starts at a triangle incident to vertex `near`
  /// (precondition: near < vertex_count()).
  InsertResult insert_near(const geom::Point2& p, VertexId near);

  /// Locates p by a visibility walk from `start` (kNoTriangle: from the last vertex).
  /// Pure query. Precondition: p is in exact range.
  Location locate(const geom::Point2& p, TriangleId start = kNoTriangle) const;

  // ---- Access ---------------------------------------------------------------------
  std::size_t vertex_count() const { return points_.size(); }
  const geom::Point2& point(VertexId v) const { return points_[v]; }
  const std::vector<geom::Point2>& points() const { return points_; }

  /// Number of triangles, finite and infinite (2n - 2 - ... : 2n - 2 in dimension 2).
  std::size_t triangle_count() const { return triangles_.size(); }
  const Triangle& triangle(TriangleId t) const { return triangles_[t]; }
  const std::vector<Triangle>& triangles() const { return triangles_; }
  /// True if t has the infinite vertex.
  bool is_infinite(TriangleId t) const {
    const Triangle& tr = triangles_[t];
    return tr.v[0] == kInfiniteVertex || tr.v[1] == kInfiniteVertex ||
           tr.v[2] == kInfiniteVertex;
  }
  std::size_t finite_triangle_count() const;

  /// One triangle having v as a vertex (kNoTriangle while dimension() < 2).
  TriangleId incident_triangle(VertexId v) const { return vertex_triangle_[v]; }
  /// The triangles around finite vertex v, counter-clockwise, starting at
  /// incident_triangle(v) (empty while dimension() < 2).
  std::vector<TriangleId> triangles_around(VertexId v) const;
  /// Position (0..2) of vertex v in triangle t, or -1.
  int index_in(TriangleId t, VertexId v) const {
    const Triangle& tr = triangles_[t];
    return tr.v[0] == v ? 0 : tr.v[1] == v ? 1 : tr.v[2] == v ? 2 : -1;
  }
  /// The triangle that has the directed edge a->b (b follows a counter-clockwise), with
  /// *edge set to the index of the edge (the position of the third vertex); kNoTriangle
  /// if ab is not an edge. a must be finite; b may be kInfiniteVertex.
  TriangleId find_edge(VertexId a, VertexId b, int* edge = nullptr) const;

  /// -1 empty, 0 one vertex, 1 all vertices collinear (no triangles), 2 otherwise.
  int dimension() const { return dimension_; }
  const TriangulationStats& stats() const { return stats_; }

  /// Checks: neighbour symmetry, one infinite vertex per infinite triangle, exact
  /// positive orientation of finite triangles, Euler characteristic V - E + F = 2 (with
  /// the infinite vertex), vertex -> triangle consistency, the perturbed empty-circle
  /// condition across every edge (which implies the global Delaunay property), and that
  /// every vertex is used. O(n).
  Validation validate() const;

 private:
  friend class PlaneTriangulation;  // reads the log of touched vertices during refinement

  InsertResult insert_point(const geom::Point2& p, TriangleId start);
  // Inserts vertex v whose point is already in points_ (ids reserved ahead, as by
  // from_points). If it duplicates a vertex, returns that one; v is then left unused.
  InsertResult insert_reserved(VertexId v, TriangleId start);
  void place(VertexId v, const Location& loc);
  // place() with the log of touched vertices on (kLog) or off; the three steps it runs.
  template <bool kLog>
  void place_logged(VertexId v, const Location& loc);
  template <bool kLog>
  void split_face(TriangleId t, VertexId p);
  template <bool kLog>
  void split_edge(TriangleId t, int e, VertexId p);
  template <bool kLog>
  void legalize(VertexId p);
  void insert_pending(VertexId v);
  void build_fan(VertexId q);
  bool conflict(TriangleId t, VertexId p) const;
  int orient(VertexId a, VertexId b, VertexId c) const;
  TriangleId start_triangle(TriangleId start) const;
  // Sizes the vertex -> triangle map for n vertices (none placed yet).
  void reset_incident(std::size_t n) { vertex_triangle_.assign(n, kNoTriangle); }
  void set_vertex_triangle(VertexId v, TriangleId t) {
    if (v != kInfiniteVertex) vertex_triangle_[v] = t;
  }
  // Records the vertices of triangles rewritten by a split or flip (when logging is on):
  // any edge whose triangles changed has both endpoints among them.
  void log_touched(VertexId a, VertexId b, VertexId c, VertexId d) {
    if (touched_ != nullptr) {
      for (const VertexId v : {a, b, c, d}) {
        if (v != kInfiniteVertex) touched_->push_back(v);
      }
    }
  }

  std::vector<geom::Point2> points_;
  std::vector<Triangle> triangles_;
  std::vector<TriangleId> vertex_triangle_;
  std::vector<VertexId> pending_;  // vertices, lexicographically sorted, while dimension() < 2
  VertexId last_ = kInfiniteVertex;
  int dimension_ = -1;
  TriangulationStats stats_;
  // Edges to flip (found illegal): (triangle << 2) | index of the new vertex, the entries
  // below flip_top_ (the vector's size is only room; see legalize).
  std::vector<std::uint64_t> flip_stack_ = std::vector<std::uint64_t>(16);
  std::size_t flip_top_ = 0;
  std::uint64_t* flip_room(std::size_t k);  // room for k more entries; the stack's data
  void grow_flip_stack(std::size_t k);
  std::vector<VertexId>* touched_ = nullptr;  // see log_touched
};

}  // namespace strata::delaunay2d
