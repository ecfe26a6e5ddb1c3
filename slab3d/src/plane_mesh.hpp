// One plane as slab3d sees it: the (perturbed) Delaunay triangulation of the plane's
// points over flat half-edge arrays, plus the region classification of its triangles and
// edges. Built once per plane and shared by the slab below and the slab above.
//
// Half-edge rule (as in delaunator): finite triangle t owns half-edges 3t, 3t+1, 3t+2;
// half-edge e goes from corner[e] to corner[next_he(e)], with its triangle on its left
// (triangles are counter-clockwise seen from +z); twin[e] is the opposite half-edge, or
// -1 on the convex hull.
#pragma once

#include <cstdint>
#include <vector>

#include "strata/geom/point.hpp"

namespace strata::slab3d {

inline constexpr std::int32_t kNoTwin = -1;

/// Low bits of a rank that tell copies of one plane apart (PlaneMesh::rank).
inline constexpr int kRankCopyBits = 8;
/// The rank base of input section `section` (section < 2^24).
inline geom::Rank section_rank_base(std::uint32_t section) { return geom::Rank{section} << 40; }
/// The rank base of copy number k (1 <= k < 2^kRankCopyBits) of a plane whose rank base is
/// `base` (a section's, or another copy's of the same section). Vertex i of every copy then
/// ranks right after vertex i of the section, so the perturbed Delaunay tets of the slab
/// between a plane and a copy of it (same triangulation, points and all) are exactly a
/// triangulation of the prisms over its triangles, each tet inside one prism, even where
/// points of the plane are cocircular. (With every rank of one plane below every rank of
/// the other, a cocircular quadrilateral's eight cospherical points may give tets joining
/// opposite sides of the quadrilateral, across a region boundary.)
inline geom::Rank copy_rank_base(geom::Rank base, std::uint32_t k) {
  return ((base >> kRankCopyBits) << kRankCopyBits) | geom::Rank{k};
}

struct PlaneMesh {
  double z = 0.0;
  /// Rank of vertex i in the symbolic perturbation: rank_base | (i << kRankCopyBits).
  /// rank_base = section << 40 for an input section; a copy of a plane (manifold repair)
  /// has its source's base plus a small number below 2^kRankCopyBits, so that vertex i of
  /// the copy ranks right after vertex i of the source (see copy_rank_base()).
  geom::Rank rank_base = 0;
  std::vector<geom::Point2> points;
  std::vector<std::uint32_t> corner;  ///< 3 per triangle: start vertex of each half-edge
  std::vector<std::int32_t> twin;     ///< 3 per triangle
  /// Per vertex: one outgoing half-edge; for a hull vertex the one whose twin is -1, so
  /// that rotating counter-clockwise from it meets every triangle around the vertex.
  std::vector<std::uint32_t> out_edge;
  /// Per triangle: 1 if the triangle lies in the region (odd nesting depth), else 0.
  std::vector<std::uint8_t> inside;
  /// Per half-edge: 1 if the edge is (a piece of) a contour segment.
  std::vector<std::uint8_t> contour;

  std::size_t triangle_count() const { return corner.size() / 3; }
  std::size_t vertex_count() const { return points.size(); }
  geom::Rank rank(std::uint32_t v) const { return rank_base | (geom::Rank{v} << kRankCopyBits); }
  /// An edge is outside when it is not a contour edge and its triangle(s) are outside
  /// (a non-contour edge never separates an inside from an outside triangle).
  bool outside_edge(std::uint32_t e) const { return !contour[e] && !inside[e / 3]; }
};

/// Per vertex of m: 1 if it lies in the closed region (some triangle around it is inside:
/// contour vertices and points inside), 0 if strictly outside (a Steiner point the
/// repair placed outside the region).
inline std::vector<std::uint8_t> region_vertices(const PlaneMesh& m) {
  std::vector<std::uint8_t> in(m.vertex_count(), 0);
  for (std::size_t t = 0; t < m.triangle_count(); ++t)
    if (m.inside[t])
      for (int k = 0; k < 3; ++k) in[m.corner[3 * t + k]] = 1;
  return in;
}

inline std::uint32_t next_he(std::uint32_t e) { return e % 3 == 2 ? e - 2 : e + 1; }
inline std::uint32_t prev_he(std::uint32_t e) { return e % 3 == 0 ? e + 2 : e - 1; }

/// Calls f(w, h) for every Delaunay neighbour w of vertex s, counter-clockwise, where h is
/// a half-edge of the edge sw (s->w, or w->s for the last neighbour of a hull vertex).
/// Stops early when f returns true; returns whether it stopped early.
template <class F>
bool for_each_neighbor(const PlaneMesh& m, std::uint32_t s, F&& f) {
  const std::uint32_t start = m.out_edge[s];
  std::uint32_t e = start;
  for (;;) {
    if (f(m.corner[next_he(e)], e)) return true;
    const std::uint32_t h = prev_he(e);
    const std::int32_t t = m.twin[h];
    if (t < 0) return f(m.corner[h], h);
    e = static_cast<std::uint32_t>(t);
    if (e == start) return false;
  }
}

/// Builds the half-edge structure from counter-clockwise triangles over `points` (which
/// must form a triangulation of their convex hull). inside/contour are sized and zeroed.
/// Throws std::invalid_argument if an edge is used by more than two triangles or in the
/// same direction twice.
PlaneMesh make_plane_mesh(std::vector<geom::Point2> points,
                          const std::vector<std::uint32_t>& triangles_ccw, double z,
                          geom::Rank rank_base);

}  // namespace strata::slab3d
