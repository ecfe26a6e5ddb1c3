// The input of a reconstruction: a stack of parallel sections, each holding zero or more
// closed simple polygons (contours). Shared by the readers (io), the per-plane stage
// (delaunay2d) and the reconstruction entry point (slab3d).
#pragma once

#include <vector>

#include "strata/geom/point.hpp"

namespace strata::geom {

/// A closed polygon: the last vertex connects back to the first (it is not repeated).
/// Orientation is not trusted; holes are derived from nesting (even-odd).
struct Contour {
  std::vector<Point2> points;
};

/// One cross-section: a plane z = const and its contours. Contours of one section never
/// cross or touch; a contour inside another is a hole, inside a hole an island again.
struct Section {
  double z = 0.0;
  std::vector<Contour> contours;
};

/// Sections ordered by strictly increasing z.
struct ContourStack {
  std::vector<Section> sections;
};

}  // namespace strata::geom
