// Random wobbly stacks (pixel-rounded star contours that turn and change from section to
// section, one or two per section): no internal error, every slab tiles its hull, the
// tets are conforming and positively oriented, and the surface is exactly the boundary
// of the kept tets. The stronger promises (edge- and vertex-manifold, every region
// triangle covered) do NOT hold on all of these inputs: the counts are printed, and the
// slab3d report to the lead describes the two failure modes.
#include <cmath>
#include <string>
#include <vector>

#include "check.hpp"
#include "slab_testing.hpp"
#include "strata/slab3d/checks.hpp"
#include "strata/slab3d/reconstruct.hpp"

using namespace strata;

namespace {

geom::ContourStack wobbly_stack(std::uint64_t seed, int points) {
  test::SplitMix64 rng{seed};
  geom::ContourStack stack;
  const int sections = 3 + rng.below(6);
  const int contours = 1 + rng.below(2);
  for (int i = 0; i < sections; ++i) {
    geom::Section s;
    s.z = i;
    for (int c = 0; c < contours; ++c) {
      const double x0 = c * 40 + rng.unit() * 5, y0 = rng.unit() * 5, radius = 8 + rng.unit() * 6;
      const int n = points / 2 + rng.below(points);
      std::vector<geom::Point2> p;
      for (int k = 0; k < n; ++k) {
        const double a = 2 * 3.14159265358979323846 * k / n;
        const double r = radius * (1 + 0.25 * std::sin(3 * a + i) + 0.1 * std::cos(5 * a));
        const geom::Point2 q{std::round((x0 + r * std::cos(a)) * 2) / 2, std::round((y0 + r * std::sin(a)) * 2) / 2};
        if (p.empty() || q != p.back()) p.push_back(q);
      }
      if (p.size() > 1 && p.front() == p.back()) p.pop_back();
      s.contours.push_back({p});
    }
    stack.sections.push_back(s);
  }
  return stack;
}

}  // namespace

STRATA_TEST(random_wobbly_stacks_keep_the_structural_invariants) {
  int runs = 0, not_manifold = 0, uncovered = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const geom::ContourStack stack = wobbly_stack(seed, 16 + static_cast<int>(seed % 4) * 12);
    slab3d::ReconstructOptions o;
    o.verify = true;
    o.threads = 2;
    slab3d::Reconstruction r;
    try {
      r = slab3d::reconstruct(stack, o);
    } catch (const slab3d::InvalidInputError&) {
      continue;  // e.g. a rounded contour that touches itself
    }
    ++runs;
    bool structural = true;
    for (const std::string& m : r.stats.verification)
      if (m.find("slab tiling") != std::string::npos || m.find("outside its region") != std::string::npos)
        structural = false;
    CHECK(structural);
    CHECK(slab3d::check_tets(r.tets).empty());
    // The boundary equality is part of check_reconstruction; isolate it from the rest.
    bool boundary_ok = true;
    for (const std::string& m : slab3d::check_reconstruction(r))
      if (m.find("not the boundary") != std::string::npos) boundary_ok = false;
    CHECK(boundary_ok);
    if (!slab3d::check_surface(r.surface).ok()) ++not_manifold;
    if (r.stats.uncovered_region_triangles > 0) ++uncovered;
  }
  std::fprintf(stderr, "  %d stacks: %d not manifold, %d with uncovered region triangles (known limitations)\n",
               runs, not_manifold, uncovered);
  CHECK(runs >= 20);
}

STRATA_TEST_MAIN()
