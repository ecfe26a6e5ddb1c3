// Slice consistency of a closed surface mesh against a stack of contours (DESIGN.md,
// promise 2): the solid S bounded by the mesh meets each plane z = z_i exactly in the
// region R_i of section i (even-odd nesting of its contours), the contours as refined by
// points inserted on their segments.
//
// How it is decided. For each section plane, the mesh edges lying in the plane (both
// ends at z == z_i exactly) are the only places where the slice can change, provided no
// triangle crosses the plane (a triangle with corners strictly on both sides of it is
// reported, not handled: the slice would then run through triangle interiors). For each
// such edge, the fan of triangles around it (ordered by exact orient3d / orient2d on the
// input coordinates) says whether S is present on each of its two in-plane sides (a cap
// triangle on that side, or the solid just above or just below). The slice boundary is
// the set of in-plane edges where presence differs, directed with S on the left. It must
// equal the contours: every contour vertex is a mesh vertex on the plane with exactly
// its coordinates; walking each contour with its region on the left, the boundary
// leaves each vertex a along its segment ab through refinement points to b, each point
// strictly further along ab than the previous one (exact dot-product signs); no
// boundary edge is left over. Then the slice's boundary is the refined contours with the
// solid on the region's side of every piece, so its area is the region. Every mesh vertex
// on the plane that no present in-plane edge touches, and every in-plane edge present on
// neither side (the solid touches the plane in a point or a segment), must lie in the
// closed region (exact point-in-polygon parity, exact crossing tests).
//
// Exactness. Every decision is an exact predicate on the mesh's and the contours'
// coordinates, except one: a refinement point is a rounded point (strata places it by
// floating-point arithmetic), so it is accepted as lying on its segment ab when it is
// exactly on it (orient2d == 0) or within kRefinementTolerance * max(|a|, |b|) (largest
// coordinate magnitude) of the line ab; that distance is evaluated in floating point
// (only a point within about 0.1 % of the tolerance distance can be misjudged). Contour
// vertices must match exactly, so a mesh or a contour moved by one ulp fails.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "strata/geom/contours.hpp"
#include "strata/geom/mesh.hpp"
#include "strata/geom/point.hpp"

namespace strata::io {

/// The arguments cannot be checked: a triangle index out of range, a coordinate outside
/// geom::in_exact_range(), or a stack that is not valid (z not strictly increasing, a
/// contour with fewer than 3 vertices, contours that cross or touch: see validate.hpp).
class SliceCheckError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// A refinement point may lie off its segment by this much, relative to the largest
/// coordinate magnitude of the segment's ends: 2^-40 (about 8000 ulps; strata's
/// refinement is off by a few ulps per level of splitting).
inline constexpr double kRefinementTolerance = 0x1p-40;

/// Why a section (or the whole mesh) is not slice consistent.
enum class SliceProblem : std::uint8_t {
  None,
  /// The mesh is not a closed oriented surface: some edge is traversed a different number
  /// of times in each direction (a hole, a flipped triangle). Slice consistency needs a
  /// closed mesh; no section is examined.
  NotClosed,
  /// A triangle has corners strictly above and strictly below the plane: the slice runs
  /// through its interior, which this check does not construct.
  CrossingTriangle,
  /// The section has contours but no mesh vertex lies on its plane.
  NoVertexOnPlane,
  /// An in-plane edge around which presence cannot be decided: a degenerate (collinear)
  /// triangle in the plane, two triangles in one half-plane around the edge, or triangles
  /// that disagree about the side of the solid (a self-intersecting mesh).
  DegenerateEdge,
  /// A contour vertex is not a mesh vertex on the plane (a contour moved, a mesh moved).
  MissingContourVertex,
  /// Along a contour segment the slice boundary stops, leaves the segment, or has the
  /// solid on the wrong side.
  BoundaryOffContour,
  /// A slice boundary edge lies on no contour segment (a hole in the slice, a piece
  /// sticking out, a contour missing from the stack).
  ExtraBoundary,
  /// The solid touches the plane (a vertex or an edge, no area) outside the region.
  TouchesOutside,
};

/// A short name of the problem ("none", "not_closed", "crossing_triangle", ...).
const char* slice_problem_name(SliceProblem p);

/// The verdict for one section.
struct SectionSlice {
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  static constexpr std::uint32_t kNoVertex = 0xFFFFFFFFu;
  std::size_t section = 0;
  double z = 0.0;
  SliceProblem problem = SliceProblem::None;
  std::string message;  ///< what is wrong and where (empty when consistent)
  // The first offending item, when the problem has one (else kNone / kNoVertex / false):
  std::size_t contour = kNone;   ///< contour index in the section
  std::size_t vertex = kNone;    ///< vertex of `contour` (a missing contour vertex)
  std::size_t segment = kNone;   ///< segment from vertex `segment` to the next of `contour`
  std::size_t triangle = kNone;  ///< mesh triangle index
  /// Mesh vertex indices (after merging equal coordinates: the smallest index of each);
  /// edge[1] is kNoVertex when the item is one vertex.
  std::array<std::uint32_t, 2> edge{kNoVertex, kNoVertex};
  bool has_point = false;
  geom::Point2 point;            ///< (x, y) in the plane
  // Counts, when the section was examined:
  std::size_t plane_vertices = 0;    ///< distinct mesh vertices on the plane
  std::size_t boundary_edges = 0;    ///< slice boundary edges found
  std::size_t refinement_points = 0; ///< boundary vertices that are not contour vertices
  std::size_t rounded_points = 0;    ///< of those, accepted within the tolerance only
  bool consistent() const { return problem == SliceProblem::None; }
};

/// The verdict for the whole stack.
struct SliceCheck {
  /// NotClosed when the mesh is not closed (then `sections` is empty), else None.
  SliceProblem mesh_problem = SliceProblem::None;
  std::string mesh_message;
  std::array<std::uint32_t, 2> mesh_edge{SectionSlice::kNoVertex, SectionSlice::kNoVertex};
  std::vector<SectionSlice> sections;  ///< one per section of the stack, in order
  bool consistent() const {
    if (mesh_problem != SliceProblem::None) return false;
    for (const SectionSlice& s : sections)
      if (!s.consistent()) return false;
    return true;
  }
  /// The first problem's message (mesh, then sections in order); empty when consistent.
  std::string first_problem() const;
};

/// Decides whether the solid bounded by `mesh` is slice consistent with `stack` (see the
/// top of this file). Mesh vertices with identical coordinates are treated as one vertex.
/// Triangles with a repeated vertex are ignored. The plane of a section with no contour
/// must not be met by the solid at all. Mesh vertices on no plane of the stack are allowed
/// (the solid between planes is not constrained). A section whose region strata leaves
/// flat (no partner above or below: no tets, Statistics::uncovered_region_triangles) is
/// reported as not consistent: the surface does not represent it.
/// Preconditions: `stack` valid as after validate() (z strictly increasing, contours
/// simple, not touching each other, no repeated consecutive vertex). Reports every
/// problem of the mesh by the result. O((V + T) log(V + T)) for V vertices and T
/// triangles, plus, per section, O(n log n) for its n contour vertices and O(n) per mesh
/// vertex that touches the plane without area (none in strata's output).
/// Throws SliceCheckError (index or exactness range, invalid stack), std::bad_alloc.
SliceCheck check_slices(const geom::SurfaceMesh& mesh, const geom::ContourStack& stack);

}  // namespace strata::io
