// The manifold repair's test cases (issue 4): run a stack with --verify and check every
// promise, except for the inputs listed as known defects, which must stay reported and
// no worse than without the repair. Shared by test_slab_manifold*.cpp.
#pragma once

#include <string>

#include "strata/geom/contours.hpp"
#include "strata/slab3d/reconstruct.hpp"

namespace strata::test {

/// reconstruct() with verify on, two threads, the given skeleton and repair options.
slab3d::Reconstruction run_verified(const geom::ContourStack& stack, bool skeleton, bool repair);

/// With and without skeleton points: every promise holds (check_reconstruction, the
/// surface checks, no non-manifold vertex), or, for a known defect named
/// "name/skeleton", the defect stays reported and no worse than without the repair.
void check_manifold_case(const geom::ContourStack& stack, const std::string& name);

}  // namespace strata::test
