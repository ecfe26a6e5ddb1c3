// Fuzz target: the whole reconstruction on valid contour stacks generated from the bytes,
// checked against every promise of DESIGN.md (slab3d::check_reconstruction with the exact
// internal checks on: tiling of every slab, slice consistency, closed and manifold
// outward surface, conforming tets), against geom::check_surface, and slice consistency
// once more from the surface alone (io::check_slices).
//
// Generation: 2 to 4 sections and a 3 x 3 grid of 10 x 10 cells; each used cell holds a
// tube of star-shaped contours (vertices on the half-integer grid: the degenerate case
// pixel-traced medical data has) on a run of at least two consecutive sections, some
// with a star-shaped hole, some repeating the same contour on every section (identical
// contours on adjacent planes). Contours of one section lie in distinct cells and never
// meet. Inputs that still break an input rule after rounding are skipped (io::validate).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstdio>

#include "strata/geom/mesh_checks.hpp"
#include "strata/io/input_error.hpp"
#include "strata/io/slice_check.hpp"
#include "strata/io/validate.hpp"
#include "strata/slab3d/checks.hpp"
#include "strata/slab3d/reconstruct.hpp"

namespace {

struct Bytes {
  const uint8_t* data;
  size_t size;
  size_t at = 0;
  int next() { return at < size ? data[at++] : 0; }
};

strata::geom::Contour star(double cx, double cy, double scale, int k, Bytes& in) {
  strata::geom::Contour c;
  for (int i = 0; i < k; ++i) {
    const double angle = 2.0 * 3.14159265358979 * i / k;
    const double r = scale * (2.0 + (in.next() % 6) * 0.5);  // 2 .. 4.5 times scale
    const double x = std::round(2.0 * (cx + r * std::cos(angle))) / 2.0;
    const double y = std::round(2.0 * (cy + r * std::sin(angle))) / 2.0;
    c.points.push_back({x, y});
  }
  return c;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace strata;
  Bytes in{data, size};
  geom::ContourStack stack;
  const int sections = 2 + in.next() % 3;
  stack.sections.resize(sections);
  for (int s = 0; s < sections; ++s) stack.sections[s].z = 5.0 * s;
  // Each used cell holds a tube: a contour on a run of at least two consecutive
  // sections, so every contour has a partner across at least one slab.
  for (int cell = 0; cell < 9; ++cell) {
    const int choice = in.next();
    if (choice % 3 == 0) continue;
    const int first = (choice / 3) % (sections - 1);
    const int last = first + 1 + (choice / 7) % (sections - first - 1);
    const double cx = 10.0 * (cell % 3) + 5.0, cy = 10.0 * (cell / 3) + 5.0;
    const bool repeat = (choice & 0x40) != 0;  // identical contours on all its sections
    const int k = 3 + in.next() % 4;
    geom::Contour previous;
    for (int s = first; s <= last && s < sections; ++s) {
      geom::Contour c = (repeat && s > first) ? previous : star(cx, cy, 1.0, k, in);
      stack.sections[s].contours.push_back(c);
      if (in.next() % 5 == 0) stack.sections[s].contours.push_back(star(cx, cy, 0.25, 3 + in.next() % 3, in));
      previous = c;
    }
  }
  try {
    io::validate(stack);
  } catch (const io::InputError&) {
    return 0;  // rounding made it invalid: not an input the reconstruction must take
  }
  slab3d::ReconstructOptions options;
  options.threads = 1;
  options.verify = true;
  options.skeleton_points = (size % 2) == 0;
  const slab3d::Reconstruction r = slab3d::reconstruct(stack, options);
  // With STRATA_FUZZ_REPORTED_OK set (the CI smoke run), a broken promise is fatal only
  // if the statistics do not report it (a silent defect); the known, reported defects
  // of the manifold repair (issue 4) are left to long campaigns without it.
  static const bool reported_ok = std::getenv("STRATA_FUZZ_REPORTED_OK") != nullptr;
  const bool reported = r.stats.nonmanifold_vertices > 0 || r.stats.uncovered_region_triangles > 0;
  const bool fatal = !reported_ok || !reported;
  const auto problems = slab3d::check_reconstruction(r);
  if (!problems.empty()) {
    std::fprintf(stderr, "broken promise%s: %s\n", reported ? " (reported)" : " (NOT reported)",
                 problems.front().c_str());
    if (fatal) std::abort();
  }
  if (!r.surface.triangles.empty() && !geom::check_surface(r.surface).passes()) {
    std::fprintf(stderr, "surface check failed%s\n", reported ? " (reported)" : " (NOT reported)");
    if (fatal) std::abort();
  }
  // Slice consistency again, from the surface alone (what `strata check --contours` does).
  const io::SliceCheck slices = io::check_slices(r.surface, stack);
  if (!slices.consistent()) {
    std::fprintf(stderr, "not slice consistent%s: %s\n", reported ? " (reported)" : " (NOT reported)",
                 slices.first_problem().c_str());
    if (fatal) std::abort();
  }
  return 0;
}
