// The sweep of validate.hpp with a chosen status structure, for the tests that check the
// two structures decide alike.
#pragma once

#include "strata/geom/contours.hpp"
#include "strata/io/validate.hpp"

namespace strata::io::detail {

/// The status of the sweep: a sorted vector when at most a few segments are ever active
/// at once (Automatic), or always the vector, or always a balanced tree.
enum class SweepStatus { Automatic, Vector, Tree };

/// sweep_section() with the given status structure; the result is the same for all three.
SectionSweep sweep_section_with(const geom::Section& section, SweepStatus status);

}  // namespace strata::io::detail
