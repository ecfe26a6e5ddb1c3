// Internal: organ-like stacks described as tracks (one outline followed through a run of
// sections) placed in lanes (disjoint discs of the plane). Used by the paper-sized
// stand-ins and the scaling generator.
#pragma once

#include <cstdint>
#include <vector>

#include "strata/geom/contours.hpp"

namespace strata::phantoms::detail {

enum class Role {
  Whole,  ///< the lane's outline (one per lane and section at most, not with Left/Right)
  Hole,   ///< a hole in the Whole track `parent`, present in each of its sections
  Left,   ///< one of two branches side by side in the lane
  Right,  ///< the other branch
};

/// A disc of the plane that holds the tracks of one structure; lanes do not overlap,
/// and every contour of a lane stays inside its disc.
struct Lane {
  double x, y, radius;
};

struct Track {
  int lane;
  int first, last;  ///< section range, inclusive
  Role role;
  int parent = -1;  ///< Hole: index of its Whole track
  double ox = 0.0;  ///< Hole: offset of its centre from the parent's, in lane radii
  double oy = 0.0;
  double size = 0.55;  ///< base radius in lane radii (Hole: in parent radii)
};

struct Layout {
  std::vector<Lane> lanes;
  std::vector<Track> tracks;
  int sections = 0;
  double z0 = 0.0;
  double spacing = 1.0;
  long long points = 0;  ///< total number of vertices, distributed by contour size
};

/// Realizes the layout: every track gets a random smooth outline (from seed) that
/// drifts along its run; points are allocated by size (at least 6 per contour); holes
/// and branches are shrunk where needed so no two contours touch. Contours are written
/// per section in track order, outer ones clockwise and holes counter-clockwise.
geom::ContourStack build_organs(const Layout& layout, std::uint64_t seed);

}  // namespace strata::phantoms::detail
