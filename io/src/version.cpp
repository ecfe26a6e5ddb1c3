#include "strata/io/version.hpp"

namespace strata {
const char* version() { return STRATA_VERSION_STRING; }
}  // namespace strata
