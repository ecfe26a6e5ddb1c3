// Independent, slow oracles for slab3d tests: the perturbed Delaunay triangulation of a
// small point set by trying every triple (2D) or every 4-subset (3D) against every other
// point with the exact perturbed predicates of geom. O(n^4) / O(n^5): keep n small.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "strata/geom/point.hpp"

namespace strata::test {

struct RankedPoint3 {
  geom::Point3 p;
  geom::Rank rank;
};

using RankQuad = std::array<geom::Rank, 4>;

/// Every 4-subset with non-zero volume (geom::orient3d) whose perturbed circumsphere
/// (geom::insphere_sos) has no other point inside. Each quadruple sorted increasingly,
/// the list sorted. Points must be distinct with distinct ranks.
std::vector<RankQuad> brute_delaunay3(const std::vector<RankedPoint3>& points);

/// Every non-collinear triple whose perturbed circumcircle (geom::incircle_sos, rank =
/// index) has no other point inside, counter-clockwise, lowest index first, the list
/// sorted. Points must be distinct.
std::vector<std::array<std::uint32_t, 3>> brute_delaunay2(const std::vector<geom::Point2>& points);

}  // namespace strata::test
