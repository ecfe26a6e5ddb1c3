// Uses the installed strata package as an application would: one header, one call.
#include <cstdio>

#include <strata/strata.hpp>

int main() {
  strata::ContourStack stack;
  const strata::Contour square{{{0, 0}, {10, 0}, {10, 10}, {0, 10}}};
  stack.sections.push_back({0.0, {square}});
  stack.sections.push_back({2.5, {square}});
  const strata::Result r = strata::reconstruct(stack);
  std::printf("strata %s: %zu surface triangles, %zu tets\n", strata::version(),
              r.surface.triangles.size(), r.tets.tets.size());
  return r.surface.triangles.empty() ? 1 : 0;
}
