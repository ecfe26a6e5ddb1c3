// Contour shapes for the delaunay2d tests (built here, independent of bench/phantoms):
// circles, stars with sharp spikes, combs, nested rings, shapes traced on a pixel grid.
#pragma once

#include <vector>

#include "strata/geom/contours.hpp"

namespace strata::test {

/// n vertices on a circle, counter-clockwise.
geom::Contour circle(double cx, double cy, double r, int n);

/// A star of `spikes` spikes whose tips have an opening angle of `tip_degrees`, tips on
/// radius r_out, the spike bases on radius about r_in. With subdivide > 0 the rising side
/// of each spike gets that many extra vertices (at 1/2, 1/4, ... of the way from the tip:
/// they crowd the other side, which containment must then split).
geom::Contour star(double cx, double cy, double r_in, double r_out, int spikes, double tip_degrees,
                   int subdivide = 0);

/// A comb: `teeth` teeth of width w separated by gaps g, length h, on a spine of height s.
geom::Contour comb(int teeth, double w, double g, double h, double s);

/// The boundary cycles (outer and holes) of the pixel set {(i, j) : inside(i + .5, j + .5)}
/// on the unit grid, every grid point on the boundary a vertex (long collinear runs and
/// many cocircular quadruples). Pixels touching only at corners are avoided by the caller.
std::vector<geom::Contour> traced_disk(int radius);          // digital disk
std::vector<geom::Contour> traced_annulus(int outer, int inner);

/// Reverses a contour's orientation.
geom::Contour reversed(geom::Contour c);

}  // namespace strata::test
