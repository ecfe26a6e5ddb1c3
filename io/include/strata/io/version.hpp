// The version of strata, defined once in the top-level CMakeLists.txt (project VERSION);
// the macros are in strata/version.h.
#pragma once

#include "strata/version.h"

namespace strata {
/// "MAJOR.MINOR.PATCH", the same as STRATA_VERSION_STRING.
const char* version();
}  // namespace strata
