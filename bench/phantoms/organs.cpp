// Stand-ins for the four data sets of the paper's Figure 17, and the scaling stack:
// organ-like layouts of tracks (see organ_layout.hpp) with exact counts.
#include <algorithm>
#include <cmath>

#include "phantoms/organ_layout.hpp"
#include "phantoms/phantoms.hpp"
#include "phantoms/support.hpp"

namespace strata::phantoms {

namespace {

using detail::Lane;
using detail::Layout;
using detail::Role;
using detail::Track;

Phantom realize(const Layout& layout, std::uint64_t seed) {
  Phantom p;
  p.stack = detail::build_organs(layout, seed);
  p.truth.prism_volume = prism_volume(p.stack);
  return p;
}

Track whole(int lane, int first, int last, double size = 0.55) {
  return {lane, first, last, Role::Whole, -1, 0.0, 0.0, size};
}
Track hole(int parent, int lane, int first, int last, double ox, double oy, double size) {
  return {lane, first, last, Role::Hole, parent, ox, oy, size};
}
Track branch(Role side, int lane, int first, int last) {
  return {lane, first, last, side, -1, 0.0, 0.0, 0.28};
}

}  // namespace

// Two hip bones with a foramen (hole) each, the sacrum parting into two, an island.
Phantom pelvis(const Options& o) {
  Layout l;
  l.sections = 23;
  l.spacing = 8.0;
  l.points = 2059;
  l.lanes = {{-70.0, 0.0, 60.0}, {70.0, 0.0, 60.0}, {0.0, 80.0, 40.0}, {0.0, -50.0, 20.0}};
  l.tracks = {whole(0, 0, 22),
              hole(0, 0, 4, 9, 0.05, -0.08, 0.3),
              whole(1, 0, 22),
              hole(2, 1, 5, 10, -0.05, -0.06, 0.3),
              whole(2, 10, 16),
              branch(Role::Left, 2, 17, 22),
              branch(Role::Right, 2, 17, 21),
              whole(3, 0, 7)};
  return realize(l, o.seed);
}

// Tibia with marrow, condyles (two branches) joining into the femur with marrow, the
// fibula, the patella and a tendon as islands.
Phantom knee(const Options& o) {
  Layout l;
  l.sections = 42;
  l.spacing = 4.0;
  l.points = 2028;
  l.lanes = {{0.0, 0.0, 50.0}, {70.0, -25.0, 18.0}, {0.0, 80.0, 25.0}, {-60.0, 40.0, 15.0}};
  l.tracks = {whole(0, 0, 14),
              hole(0, 0, 0, 8, 0.0, 0.0, 0.35),
              branch(Role::Left, 0, 16, 21),
              branch(Role::Right, 0, 16, 21),
              whole(0, 22, 41),
              hole(4, 0, 30, 41, 0.03, 0.02, 0.35),
              whole(1, 0, 11),
              whole(2, 17, 29),
              whole(3, 3, 15)};
  return realize(l, o.seed);
}

// Myocardium with two chambers (holes), the aorta above it parting into two.
Phantom heart(const Options& o) {
  Layout l;
  l.sections = 29;
  l.spacing = 5.0;
  l.points = 1222;
  l.lanes = {{0.0, 0.0, 60.0}, {0.0, 95.0, 30.0}};
  l.tracks = {
      whole(0, 0, 20),  hole(0, 0, 2, 17, -0.15, 0.0, 0.17), hole(0, 0, 5, 14, 0.16, 0.03, 0.15),
      whole(1, 21, 25), branch(Role::Left, 1, 26, 28),       branch(Role::Right, 1, 26, 28)};
  return realize(l, o.seed);
}

// Skull outline with a cavity in the middle sections, and a small island.
Phantom head(const Options& o) {
  Layout l;
  l.sections = 17;
  l.spacing = 10.0;
  l.points = 856;
  l.lanes = {{0.0, 0.0, 90.0}, {0.0, 120.0, 25.0}};
  l.tracks = {whole(0, 0, 16), hole(0, 0, 5, 10, 0.0, 0.05, 0.55), whole(1, 6, 7)};
  return realize(l, o.seed);
}

Phantom scale(std::uint64_t vertices, std::uint64_t seed) {
  detail::require(vertices >= 100 && vertices <= 1000000000ull,
                  "scale needs between 100 and 10^9 vertices");
  const double n = static_cast<double>(vertices);
  // Contours per section: round(2 log10(vertices) - 3) clamped to [3, 11], from integer
  // thresholds (ceil(10^((c + 2.5) / 2))) rather than libm's log10.
  const std::uint64_t thresholds[] = {1779, 5624, 17783, 56235, 177828, 562342, 1778280, 5623414};
  int contours = 3;
  for (std::uint64_t t : thresholds) contours += vertices >= t ? 1 : 0;
  const int sections = std::max(2, static_cast<int>(std::lround(std::sqrt(n / (4.0 * contours)))));
  const double per_contour = n / (static_cast<double>(sections) * contours);
  const int holes = contours / 3;
  const int lanes = contours - holes;
  const int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(lanes))));
  // Lanes grow with the points per contour so vertices stay ~0.1 apart or more.
  const double radius = 50.0 * std::max(1.0, per_contour / 2000.0);
  Layout l;
  l.sections = sections;
  l.spacing = 2.0;
  l.points = static_cast<long long>(vertices);
  for (int k = 0; k < lanes; ++k) {
    l.lanes.push_back(
        {(k % columns) * (2.0 * radius + 10.0), (k / columns) * (2.0 * radius + 10.0), radius});
    const int parent = static_cast<int>(l.tracks.size());
    l.tracks.push_back(whole(k, 0, sections - 1));
    if (k < holes) l.tracks.push_back(hole(parent, k, 0, sections - 1, 0.0, 0.0, 0.45));
  }
  return realize(l, seed);
}

}  // namespace strata::phantoms
