// Pictures of the per-plane stage (`strata reconstruct ... --svg DIR`): one SVG per section
// showing what steps (a)-(d) did, as in figures 8, 18 and 19 of Boissonnat & Geiger 1992.
//
// What a picture shows (each element carries a class attribute naming what it is):
//   * finite Delaunay triangles, one <polygon> each: class "tri-in" (inside the region,
//     filled lightly) or "tri-out" (outside, almost white);
//   * the contours, bold, one <path class="contour"> per contour (through the inserted
//     containment / obtuse points);
//   * the internal Voronoi skeleton (IVS), solid, one <line class="ivs"> per Voronoi edge;
//   * the external Voronoi skeleton (EVS), dashed, one <line class="evs"> per Voronoi edge
//     (rays included), clipped to the drawing frame (an edge wholly outside it is left out);
//   * every vertex as a marker by kind: class "pt-contour" (small dot), "pt-containment"
//     (square), "pt-obtuse" (triangle), "pt-skeleton" (diamond), each in its own colour;
//   * a legend (class "legend", with the number of points of each kind) and a title
//     (section index and z).
// Coordinates are scaled uniformly into a fixed square frame, y up. Only numbers from the
// data are written (no user-controlled text). Output is deterministic.
#pragma once

#include <cstddef>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "strata/delaunay2d/plane.hpp"
#include "strata/geom/contours.hpp"

namespace strata::io {

/// A picture could not be written: the directory or file `path()` cannot be created or
/// written. what() names the path and the reason.
class SvgWriteError : public std::runtime_error {
 public:
  SvgWriteError(std::string path, const std::string& reason);
  const std::string& path() const noexcept { return path_; }

 private:
  std::string path_;
};

/// The planes of every section exactly as the reconstruction refines them
/// (slab3d::triangulate_planes): steps (a)-(c) on each section, then, if
/// `skeleton_points` and there are at least two sections, step (d) with the external
/// skeletons of both neighbours taken after their (c), each clipped to this section's
/// bounding box. Sequential. Throws slab3d::InvalidInputError (as slab3d::reconstruct does:
/// degenerate contours, contours that cross or touch, coordinates out of range).
std::vector<delaunay2d::PlaneTriangulation> refined_section_planes(
    const geom::ContourStack& stack, bool skeleton_points);

/// Writes the SVG of one plane to `out`. `view` is the part of the plane drawn (scaled
/// uniformly to the frame and centred; a box of zero extent is widened); `section` is only
/// shown in the title. Throws nothing beyond what the stream does (check `out` after).
void write_plane_svg(std::ostream& out, const delaunay2d::PlaneTriangulation& plane,
                     std::size_t section, const delaunay2d::Box& view);

/// Creates directory `dir` (and its parents) if needed and writes DIR/section_000.svg,
/// section_001.svg, ... (at least three digits), one per section of `stack`, from
/// refined_section_planes(stack, skeleton_points). Every picture uses the same view, the
/// union of the bounding boxes of all planes, so that sections can be compared. Existing
/// files of those names are overwritten. Throws slab3d::InvalidInputError (see
/// refined_section_planes; nothing is written then) and SvgWriteError.
void write_section_svgs(const std::string& dir, const geom::ContourStack& stack,
                        bool skeleton_points);

}  // namespace strata::io
