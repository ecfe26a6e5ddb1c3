// The version of strata, defined once in the top-level CMakeLists.txt (project VERSION).
#pragma once

namespace strata {
/// "MAJOR.MINOR.PATCH".
const char* version();
}  // namespace strata
