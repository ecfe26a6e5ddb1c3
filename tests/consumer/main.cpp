// Uses the installed strata package: prints the version and one exact predicate.
#include <cstdio>

#include "strata/geom/predicates.hpp"
#include "strata/io/version.hpp"

int main() {
  const int s = strata::geom::orient2d({0, 0}, {1, 0}, {0, 1});
  std::printf("strata %s: orient2d = %d\n", strata::version(), s);
  return s == 1 ? 0 : 1;
}
