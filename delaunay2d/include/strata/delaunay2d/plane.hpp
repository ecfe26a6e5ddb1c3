// One plane of contours triangulated with the refinements of Boissonnat & Geiger:
//
//   (a) Delaunay triangulation of the contour vertices, inserted in contour order;
//   (b) contour containment: points inserted on contour segments until every segment is
//       a union of Delaunay edges (split at power-of-two distances from a segment's
//       original vertex, "concentric shells", so it ends for any angle);
//   (c) no obtuse angle opposite a contour segment in its inside triangle: the projection
//       of the opposite vertex on the segment is inserted, then (b) again, until it holds;
//   (d) on request, points along given segments (the neighbour planes' external Voronoi
//       skeletons projected here) where they pass inside the region, then (b)-(c) again.
//
// Then every finite triangle is inside or outside the region (even-odd nesting parity:
// a flood fill from the hull that toggles at contour edges), and every edge is a
// contour, inside or outside edge. The internal / external Voronoi skeletons (IVS / EVS)
// are the Voronoi edges dual to inside / outside edges.
//
// Vertex ids: the contour vertices first, contour by contour in input order (after merging
// consecutive duplicates), whatever order (a) inserts them in; then the inserted points in
// the order they were added. Perturbation: the rank of a vertex is its id (see
// triangulation.hpp), so the triangulation after (a) depends only on the input.
// Inserted points are constructed (rounded) points: they are placed by floating-point
// arithmetic, but every decision about them is again an exact predicate on the stored
// coordinates. A point inserted on a contour segment lies on it up to rounding; the
// contour then runs through it (it becomes a contour vertex of kind Containment/Obtuse).
//
// Threads: distinct objects are independent; const member functions may run concurrently.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "strata/delaunay2d/triangulation.hpp"
#include "strata/geom/contours.hpp"
#include "strata/geom/point.hpp"

namespace strata::delaunay2d {

/// Why a vertex is in the triangulation.
enum class VertexKind : std::uint8_t {
  Contour,      ///< an input contour vertex
  Containment,  ///< inserted on a contour segment by step (b), or by step (d) where a
                ///< separating skeleton segment crosses it
  Obtuse,       ///< inserted on a contour segment by step (c)
  Skeleton,     ///< inserted inside the region by step (d)
  Steiner,      ///< inserted by add_steiner_points (the reconstruction's repair)
};

/// contour() of a vertex that is on no contour (Skeleton and Steiner points).
inline constexpr std::uint32_t kNoContour = 0xFFFFFFFFu;

/// Class of a Delaunay edge after classification.
enum class EdgeKind : std::uint8_t {
  Contour,  ///< a piece of a contour segment: inside on one side, outside on the other
  Inside,   ///< between two inside triangles
  Outside,  ///< between two outside triangles (infinite triangles are outside)
};

/// A piece of a contour, oriented with the region on its left: `inside` is the triangle
/// that has the directed edge a->b (it is an inside triangle), `outside` the one across.
struct ContourEdge {
  VertexId a;
  VertexId b;
  std::uint32_t contour;  ///< index of the contour in the section
  TriangleId inside;
  TriangleId outside;
};

/// A Voronoi edge, dual to the Delaunay edge ab shared by triangles t0 and t1. t0 is
/// finite and has the directed edge a->b; t1 is across it. If t1 is infinite the Voronoi
/// edge is a ray from the circumcentre of t0, perpendicular to ab, pointing to the right
/// of a->b (out of the hull: t0's third vertex is on the left of a->b).
struct VoronoiEdge {
  TriangleId t0;
  TriangleId t1;
  VertexId a;
  VertexId b;
};

struct Segment2 {
  geom::Point2 a;
  geom::Point2 b;
  /// The Voronoi edge is dual to a Delaunay edge between two different contours: it
  /// separates two regions (two branches, say). Step (d) also splits the contour pieces
  /// of the plane that such a segment crosses (see add_skeleton_points).
  bool separates = false;
};

/// Axis-aligned box lo <= p <= hi.
struct Box {
  geom::Point2 lo;
  geom::Point2 hi;
};

/// Contours are degenerate: a contour with fewer than 3 distinct vertices or all
/// collinear, or a vertex shared by two contours / repeated non-consecutively in one.
class DegenerateContourError : public std::invalid_argument {
 public:
  DegenerateContourError(const std::string& what, std::uint32_t contour, std::size_t vertex)
      : std::invalid_argument(what), contour_(contour), vertex_(vertex) {}
  std::uint32_t contour() const { return contour_; }  ///< contour index in the section
  std::size_t vertex() const { return vertex_; }      ///< vertex index in that contour

 private:
  std::uint32_t contour_;
  std::size_t vertex_;
};

/// A refinement could not finish: contours cross or touch (a segment can never become a
/// Delaunay edge), or a segment got shorter than the coordinates can resolve.
class RefinementError : public std::runtime_error {
 public:
  RefinementError(const std::string& what, std::uint32_t contour)
      : std::runtime_error(what), contour_(contour) {}
  std::uint32_t contour() const { return contour_; }

 private:
  std::uint32_t contour_;
};

struct PlaneOptions {
  /// Run step (b). Off (only for benchmarks of (a)) nothing is classified: every
  /// triangle reads outside and contour_edges() is empty.
  bool containment = true;
  bool obtuse = true;       ///< run step (c) (needs containment)
  /// Step (a) inserts each contour coarse to fine (every 2^k-th vertex, then the
  /// midpoints, ...), each vertex located from its already inserted contour neighbour:
  /// O(1) location like plain contour order, but without its quadratic flip cascades on
  /// long smooth contours. false: plain contour order (for the benchmark).
  bool coarse_to_fine = true;
  /// Step (a) inserts all contour vertices in one spatial (Hilbert) order instead, for
  /// contours given in no useful order. Same triangulation (ranks are the ids, which
  /// stay in contour order); only the cost differs.
  bool spatial_order = false;
};

/// Counters for the report (Figure 17 of the paper) and the benchmark.
struct PlaneStats {
  std::size_t contours = 0;
  std::size_t contour_vertices = 0;    ///< input vertices after merging duplicates
  std::size_t merged_duplicates = 0;   ///< consecutive equal vertices merged
  std::size_t added_containment = 0;   ///< step (b)
  std::size_t added_obtuse = 0;        ///< step (c)
  std::size_t added_skeleton = 0;      ///< step (d)
  std::size_t added_steiner = 0;       ///< add_steiner_points
  std::size_t unresolved_obtuse = 0;   ///< obtuse angles (c) left: projection hit a vertex
  std::size_t refinement_passes = 0;   ///< rounds of (b) + (c) until nothing changed
  std::uint64_t walk_steps = 0;        ///< location walk, summed over all insertions
  std::uint64_t insertions = 0;        ///< located points (walk_steps / insertions = mean)
};

class PlaneTriangulation {
 public:
  /// Runs steps (a), (b), (c) and the classification on the contours of a section.
  /// Consecutive equal vertices of a contour are merged (counted). Throws
  /// CoordinateRangeError (a coordinate outside geom::in_exact_range),
  /// DegenerateContourError, RefinementError. An empty section gives an empty plane.
  explicit PlaneTriangulation(const geom::Section& section, const PlaneOptions& options = {});
  PlaneTriangulation(const std::vector<geom::Contour>& contours, double z,
                     const PlaneOptions& options = {});

  /// Replaces this plane by PlaneTriangulation(contours, z, options) -- the same result --
  /// reusing the memory of its arrays: triangulating many planes in a row into one object
  /// touches no fresh memory once it has grown to the largest plane (the first touch of a
  /// page is a large part of the cost of step (a); see bench/bench_delaunay.cpp). Throws
  /// as the constructor; the plane is then left empty (no vertices, valid).
  void assign(const std::vector<geom::Contour>& contours, double z,
              const PlaneOptions& options = {});

  double z() const { return z_; }
  const Triangulation& triangulation() const { return tri_; }
  std::size_t vertex_count() const { return tri_.vertex_count(); }
  const geom::Point2& point(VertexId v) const { return tri_.point(v); }

  VertexKind kind(VertexId v) const { return kind_.empty() ? VertexKind::Contour : kind_[v]; }
  /// Contour the vertex lies on (Contour, Containment, Obtuse), kNoContour for Skeleton.
  std::uint32_t contour(VertexId v) const {
    return contour_.empty() ? input_contour(v) : contour_[v];
  }
  /// The vertex of input vertex `index` of contour `contour` (merged duplicates share one).
  /// Throws std::out_of_range for a bad contour or index.
  VertexId contour_vertex(std::uint32_t contour, std::size_t index) const;
  /// Next vertex along the contour through v, in input order (kInfiniteVertex for
  /// Skeleton points). Follows refined pieces: containment/obtuse points included.
  VertexId next_on_contour(VertexId v) const {
    return next_.empty() ? input_next(v) : next_[v];
  }

  /// Inside the region (odd nesting depth). False for infinite triangles.
  bool is_inside(TriangleId t) const { return !inside_.empty() && inside_[t] != 0; }
  /// Class of edge i (opposite vertex i) of triangle t. Edges to the infinite vertex
  /// are Outside.
  EdgeKind edge_kind(TriangleId t, int i) const {
    if ((contour_bits(t) >> i) & 1u) return EdgeKind::Contour;
    return is_inside(t) ? EdgeKind::Inside : EdgeKind::Outside;
  }
  /// Every piece of every contour, region on the left, grouped by contour, in order.
  const std::vector<ContourEdge>& contour_edges() const { return contour_edges_; }

  /// IVS: Voronoi edges dual to inside edges (both triangles finite).
  std::vector<VoronoiEdge> internal_skeleton() const;
  /// EVS: Voronoi edges dual to outside edges, including rays (t1 infinite) of hull
  /// edges that are not contour edges. Edges between two infinite triangles are not
  /// Voronoi edges and are not listed.
  std::vector<VoronoiEdge> external_skeleton() const;
  /// Circumcentre of finite triangle t (a constructed point: for placing points and
  /// drawing, never for deciding).
  geom::Point2 circumcenter(TriangleId t) const;
  /// The EVS as segments between circumcentres and rays from them, all clipped to `clip`
  /// (pieces outside it are dropped). This is the input of step (d) for the neighbour
  /// planes: pass a box that covers their regions (e.g. the union of bounding boxes).
  /// Segment2::separates is set on those dual to an edge between two different contours.
  std::vector<Segment2> external_skeleton_segments(const Box& clip) const;
  /// external_skeleton_segments(clip0) into out0 and external_skeleton_segments(clip1)
  /// into out1 (both replaced), in one pass: the same segments in the same order.
  void external_skeleton_segments(const Box& clip0, const Box& clip1,
                                  std::vector<Segment2>& out0,
                                  std::vector<Segment2>& out1) const;
  /// Bounding box of the vertices (all zero when empty).
  Box bounding_box() const;

  /// Step (d): along each segment (clipped to bounding_box(); non-finite ones skipped),
  /// where it passes through inside triangles, inserts points of kind Skeleton. The rule,
  /// on the triangulation as it was before the call: at a sample x in an inside triangle T,
  /// let s be half the circumradius of T (the local thickness of the region) and d the
  /// distance from x to the contour (estimated from the pieces at the nearest vertex and
  /// at T's corners); x is inserted if d >= s and no vertex is nearer than s. Samples are
  /// max(s, d) / 2 apart. Before those, where a segment that separates two contours
  /// (Segment2::separates) crosses a contour piece in its middle half, the piece is split
  /// there (a Containment point, counted in stats().added_containment): else the triangles
  /// on that piece straddle the line between two branches (paper figure 16). Then (b) and
  /// (c) are restored and the plane classified again. Returns the number of Skeleton points
  /// inserted. Triangle ids change. Call it once with the
  /// segments of both neighbours (computed from their planes after (c)). Throws
  /// RefinementError.
  std::size_t add_skeleton_points(const std::vector<Segment2>& segments);

  /// Inserts the given points (kind Steiner; inside or outside the region, anywhere in
  /// the exact range), except those lying exactly on a contour (on a vertex or a contour
  /// segment: decided exactly) or on another vertex; then restores (b) and (c) and
  /// classifies the plane again. The region and its contours are unchanged. Used by the
  /// reconstruction to move the apex of a tet off a contour vertex. Returns the number
  /// of points inserted. Triangle ids change. Throws RefinementError, and
  /// CoordinateRangeError for a point outside the exact range.
  std::size_t add_steiner_points(const std::vector<geom::Point2>& points);

  const PlaneStats& stats() const { return stats_; }

  /// Triangulation::validate() plus: every contour piece is an edge and separates an
  /// inside from an outside triangle, no other edge does, classification is the nesting
  /// parity, contour_edges() is consistent, and (after (c)) no contour piece has an
  /// obtuse angle opposite it in its inside triangle (so the IVS lies inside).
  Validation validate() const;

 private:
  void build(const std::vector<geom::Contour>& contours);
  void clear() noexcept;  // empty, capacities kept
  void refine();
  // The pieces to look at, after mark_pieces(): those that are not edges (vertex order);
  // with inside_left (after classify()), first those that see an obtuse angle in their
  // inside triangle, in the order of that triangle and edge.
  std::vector<VertexId> missing_pieces() const;
  std::vector<VertexId> obtuse_pieces(const std::vector<std::uint8_t>& inside_left) const;
  void restore_containment(std::vector<VertexId>& work, std::vector<VertexId>& touched);
  bool fix_obtuse_angles(std::vector<VertexId>& work, std::vector<VertexId>& touched,
                         const std::vector<std::uint8_t>& inside_left);
  void classify();         // mark_pieces() then classify_marked()
  void mark_pieces();      // contour_edge_bits_ and piece_at_ of the current triangles
  void classify_marked();  // the rest of classify()
  template <class Visit>
  void for_each_external_dual_edge(Visit&& visit) const;
  template <class Emit>
  void for_each_external_voronoi_edge(Emit&& emit) const;
  VertexId split_missing_piece(VertexId a);
  VertexId insert_on_piece(VertexId a, const geom::Point2& p, VertexKind kind);
  VertexId add_vertex_record(VertexKind kind, std::uint32_t contour);
  void make_records_explicit();
  std::uint32_t input_contour(VertexId v) const;  // contour of input vertex v (binary search)
  VertexId input_next(VertexId v) const;
  bool has_edge(VertexId a, VertexId b) const;
  bool obtuse_opposite(VertexId a, VertexId b, VertexId c) const;
  unsigned contour_bits(TriangleId t) const {  // bit i: edge i of t is a contour piece
    return contour_edge_bits_.empty() ? 0u : contour_edge_bits_[t];
  }

  double z_ = 0.0;
  PlaneOptions options_;
  Triangulation tri_;
  // Input vertices are numbered contour by contour: contour c has the ids
  // first_[c] .. first_[c + 1] - 1, in input order (first_ has one entry per contour and
  // a last one, the number of input vertices).
  std::vector<VertexId> first_;
  // Per-vertex records. Empty (implicit) until a refinement or an added point needs them
  // (step (a) alone never does): then every vertex is an input vertex, of kind Contour,
  // on the contour given by first_, linked to its neighbours in input order. Else one
  // entry per vertex.
  std::vector<VertexKind> kind_;
  std::vector<std::uint32_t> contour_;
  std::vector<VertexId> next_;
  std::vector<VertexId> prev_;
  // contour_vertex(): per contour, the vertex of each input index, or empty when the
  // contour merged no duplicates (then input index k is vertex first_[c] + k).
  std::vector<std::vector<VertexId>> contour_vertices_;
  // Per triangle; both empty when step (b) is off (nothing classified: all outside).
  std::vector<std::uint8_t> inside_;
  std::vector<std::uint8_t> contour_edge_bits_;  // per triangle: bit i = edge i is contour
  std::vector<ContourEdge> contour_edges_;
  // Per vertex x, set by mark_pieces(): 3 t + i where edge i of triangle t is the piece
  // x -> next(x) directed as in t (0xFFFFFFFF: that piece is not an edge).
  std::vector<std::uint32_t> piece_at_;
  PlaneStats stats_;
  // Storage of add_skeleton_points' table of located walk ends, kept between calls (its
  // capacity only: its contents mean nothing outside the call) so that a plane reused
  // through assign() touches no fresh memory for it. A copy starts empty.
  struct LocatedEnd {
    geom::Point2 x;
    TriangleId triangle;
  };
  struct LocatedEnds {
    std::vector<LocatedEnd> slots;
    LocatedEnds() = default;
    LocatedEnds(const LocatedEnds&) noexcept {}
    LocatedEnds& operator=(const LocatedEnds&) noexcept { return *this; }
    LocatedEnds(LocatedEnds&&) noexcept = default;
    LocatedEnds& operator=(LocatedEnds&&) noexcept = default;
    ~LocatedEnds() = default;
  };
  LocatedEnds located_ends_;
};

}  // namespace strata::delaunay2d
