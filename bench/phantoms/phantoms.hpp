// Deterministic phantom contour stacks (see bench/README section in the top README).
#pragma once

#include "strata/geom/contours.hpp"

namespace strata::phantoms {}  // generators are added by the bench work
