// The refined planes of every section, as slab3d::triangulate_planes builds them.
#include <string>
#include <vector>

#include "strata/delaunay2d/plane.hpp"
#include "strata/io/svg.hpp"
#include "strata/slab3d/reconstruct.hpp"

namespace strata::io {
namespace {

std::string located(const char* what, std::size_t section, const std::exception& e) {
  return std::string(what) + " in section " + std::to_string(section) + ": " + e.what();
}

}  // namespace

// Kept step for step in line with slab3d/src/planes_refined.cpp (sequential here; the
// result does not depend on the order).
std::vector<delaunay2d::PlaneTriangulation> refined_section_planes(
    const geom::ContourStack& stack, bool skeleton_points) {
  using delaunay2d::PlaneTriangulation;
  using slab3d::InvalidInputError;
  const std::size_t n = stack.sections.size();
  std::vector<PlaneTriangulation> planes;
  planes.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {  // (a) Delaunay, (b) containment, (c) obtuse
    try {
      planes.emplace_back(stack.sections[i]);
    } catch (const delaunay2d::DegenerateContourError& e) {
      throw InvalidInputError(located("degenerate contour", i, e), i, e.contour());
    } catch (const delaunay2d::RefinementError& e) {
      throw InvalidInputError(located("contours cross or touch", i, e), i, e.contour());
    } catch (const delaunay2d::CoordinateRangeError& e) {
      throw InvalidInputError(located("coordinate out of range", i, e), i);
    }
  }
  if (!skeleton_points || n < 2) return planes;
  std::vector<std::vector<delaunay2d::Segment2>> segments(n);  // all taken after (c)
  for (std::size_t i = 0; i < n; ++i) {
    if (planes[i].triangulation().dimension() < 2) continue;
    const delaunay2d::Box box = planes[i].bounding_box();
    for (std::size_t j : {i - 1, i + 1}) {
      if (j >= n || planes[j].triangulation().dimension() < 2) continue;  // i - 1 wraps
      auto s = planes[j].external_skeleton_segments(box);
      segments[i].insert(segments[i].end(), s.begin(), s.end());
    }
  }
  for (std::size_t i = 0; i < n; ++i) {  // (d)
    if (segments[i].empty()) continue;
    try {
      planes[i].add_skeleton_points(segments[i]);
    } catch (const delaunay2d::RefinementError& e) {
      throw InvalidInputError(located("refinement failed", i, e), i, e.contour());
    }
  }
  return planes;
}

}  // namespace strata::io
