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
//
// A first byte in [160, 209] (a range no earlier corpus file uses: those decode as
// before) selects the extended generator, which builds the remaining degeneracies: each
// contour of a tube is chosen per section among a star, a cocircular ring (a subset of
// the 12 lattice points of radius 5, scaled by 1/2 or 1: radius 5 reaches the cell's
// border), an axis-aligned box with a vertex every 1/2 or 1 along its sides (collinear
// runs; half-sides up to 5) and a triangle with a vertex at the cell's centre (the
// Voronoi vertex of a whole ring on an adjacent plane); a tube is shifted by up to 1 in
// x and y, so contours of neighbouring cells on adjacent planes have touching bounding
// boxes or vertices exactly above each other (on the same plane, such contours meet and
// the input is skipped); a contour (also a repeated one) may have one vertex moved by
// 1 ulp; and the whole stack may be scaled by 2^100, 2^-100, 2^135 or 2^-140, near the
// ends of the exact range. Its bytes: mode, scale; per cell: choice (as before), shift;
// per section of the tube: shape kind and its bytes (unless repeated), nudge, hole (and
// the hole's bytes; no hole in a centre triangle).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <string>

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

// The run of sections a cell's tube spans, from the cell's choice byte (both generators):
// no tube when choice % 3 == 0, else sections first..last (at least two), and whether
// the tube repeats one contour on all of them.
struct TubeRun {
  bool used;
  int first, last;
  bool repeat;
};
TubeRun tube_run(int choice, int sections) {
  if (choice % 3 == 0) return {false, 0, 0, false};
  const int first = (choice / 3) % (sections - 1);
  const int last = first + 1 + (choice / 7) % (sections - first - 1);
  return {true, first, last, (choice & 0x40) != 0};
}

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

// The extended generator's contour shapes (see the top), around (cx, cy).
strata::geom::Contour ring_contour(double cx, double cy, Bytes& in) {
  // The 12 lattice points of x^2 + y^2 = 25, counter-clockwise.
  static const int lattice[12][2] = {{5, 0}, {4, 3}, {3, 4}, {0, 5}, {-3, 4}, {-4, 3},
                                     {-5, 0}, {-4, -3}, {-3, -4}, {0, -5}, {3, -4}, {4, -3}};
  const int flags = in.next();
  const int mask = in.next() | (flags & 0x0f) << 8;
  const double scale = (flags & 0x10) ? 0.5 : 1.0;
  int count = 0;
  for (int i = 0; i < 12; ++i) count += (mask >> i) & 1;
  strata::geom::Contour c;
  for (int i = 0; i < 12; ++i)
    if (count < 3 || ((mask >> i) & 1))
      c.points.push_back({cx + scale * lattice[i][0], cy + scale * lattice[i][1]});
  return c;
}

strata::geom::Contour box_contour(double cx, double cy, Bytes& in) {
  const int a = in.next(), b = in.next();
  const double w = 1.0 + (a % 9) * 0.5, h = 1.0 + (b % 9) * 0.5;  // half-sides 1 .. 5
  const double step = (a & 0x80) ? 0.5 : 1.0;
  const int nx = static_cast<int>(2 * w / step), ny = static_cast<int>(2 * h / step);
  strata::geom::Contour c;
  for (int i = 0; i < nx; ++i) c.points.push_back({cx - w + i * step, cy - h});
  for (int i = 0; i < ny; ++i) c.points.push_back({cx + w, cy - h + i * step});
  for (int i = 0; i < nx; ++i) c.points.push_back({cx + w - i * step, cy + h});
  for (int i = 0; i < ny; ++i) c.points.push_back({cx - w, cy + h - i * step});
  return c;
}

strata::geom::Contour centre_triangle(double cx, double cy, Bytes& in) {
  const int a = in.next();
  double v[3][2] = {{0, 0}, {1.0 + (a % 4) * 0.5, 0.5}, {0.5, 1.0 + (a / 4 % 4) * 0.5}};
  for (int turn = 0; turn < (a / 16) % 4; ++turn)
    for (auto& q : v) {
      const double x = q[0];
      q[0] = -q[1];
      q[1] = x;
    }
  strata::geom::Contour c;
  for (const auto& q : v) c.points.push_back({cx + q[0], cy + q[1]});
  return c;
}

// Moves one vertex of c by 1 ulp (one time in four).
void maybe_nudge(strata::geom::Contour& c, Bytes& in) {
  const int a = in.next();
  if (a % 4 != 0 || c.points.empty()) return;
  strata::geom::Point2& q = c.points[static_cast<size_t>(a / 16) % c.points.size()];
  double& v = (a & 4) ? q.y : q.x;
  v = std::nextafter(v, (a & 8) ? INFINITY : -INFINITY);
}

// The extended generator (first byte in [160, 209]); `in` is past the first byte.
strata::geom::ContourStack extended_stack(int sections, Bytes& in) {
  using strata::geom::Contour;
  strata::geom::ContourStack stack;
  static const int exponents[8] = {0, 0, 0, 0, 100, -100, 135, -140};
  const int exponent = exponents[in.next() % 8];
  stack.sections.resize(sections);
  for (int s = 0; s < sections; ++s) stack.sections[s].z = 5.0 * s;
  for (int cell = 0; cell < 9; ++cell) {
    const TubeRun run = tube_run(in.next(), sections);
    if (!run.used) continue;
    const int first = run.first, last = run.last;
    const bool repeat = run.repeat;  // identical contours (up to 1 ulp)
    const int shift = in.next();
    const double cx = 10.0 * (cell % 3) + 5.0 + (shift % 5 - 2) * 0.5;
    const double cy = 10.0 * (cell / 3) + 5.0 + (shift / 5 % 5 - 2) * 0.5;
    Contour previous;
    for (int s = first; s <= last; ++s) {
      Contour c;
      int kind = -1;
      if (repeat && s > first) {
        c = previous;
      } else {
        kind = in.next() % 4;
        switch (kind) {
          case 0: c = star(cx, cy, 1.0, 3 + in.next() % 4, in); break;
          case 1: c = ring_contour(cx, cy, in); break;
          case 2: c = box_contour(cx, cy, in); break;
          default: c = centre_triangle(cx, cy, in); break;
        }
      }
      previous = c;
      maybe_nudge(c, in);
      stack.sections[s].contours.push_back(c);
      if (kind != 3 && in.next() % 5 == 0)
        stack.sections[s].contours.push_back(star(cx, cy, 0.25, 3 + in.next() % 3, in));
    }
  }
  for (auto& section : stack.sections) {
    section.z = std::ldexp(section.z, exponent);
    for (auto& c : section.contours)
      for (auto& q : c.points) q = {std::ldexp(q.x, exponent), std::ldexp(q.y, exponent)};
  }
  return stack;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace strata;
  Bytes in{data, size};
  geom::ContourStack stack;
  const int mode = in.next();
  const int sections = 2 + mode % 3;
  if (mode >= 160 && mode < 210) {
    stack = extended_stack(sections, in);
  } else {
    stack.sections.resize(sections);
    for (int s = 0; s < sections; ++s) stack.sections[s].z = 5.0 * s;
    // Each used cell holds a tube: a contour on a run of at least two consecutive
    // sections, so every contour has a partner across at least one slab.
    for (int cell = 0; cell < 9; ++cell) {
      const TubeRun run = tube_run(in.next(), sections);
      if (!run.used) continue;
      const int first = run.first, last = run.last;
      const double cx = 10.0 * (cell % 3) + 5.0, cy = 10.0 * (cell / 3) + 5.0;
      const bool repeat = run.repeat;  // identical contours on all its sections
      const int k = 3 + in.next() % 4;
      geom::Contour previous;
      for (int s = first; s <= last && s < sections; ++s) {
        geom::Contour c = (repeat && s > first) ? previous : star(cx, cy, 1.0, k, in);
        stack.sections[s].contours.push_back(c);
        if (in.next() % 5 == 0)
          stack.sections[s].contours.push_back(star(cx, cy, 0.25, 3 + in.next() % 3, in));
        previous = c;
      }
    }
  }
  // STRATA_FUZZ_TRACE set: say what each input exercises (to check a seed's intent); set
  // to "cnt": also write the (valid) stack as a .cnt file to stdout, for `strata`, with
  // the vertices in the generated order (io::write_cnt would reorient the contours, which
  // changes the ranks, hence the symbolic perturbation, hence the output).
  static const char* const trace_env = std::getenv("STRATA_FUZZ_TRACE");
  static const bool trace = trace_env != nullptr;
  try {
    io::validate(stack);
  } catch (const io::InputError& e) {
    if (trace) std::fprintf(stderr, "skipped, invalid: %s\n", e.what());
    return 0;  // rounding made it invalid: not an input the reconstruction must take
  }
  if (trace) {
    std::size_t contours = 0, vertices = 0;
    for (const auto& section : stack.sections)
      for (const auto& c : section.contours) ++contours, vertices += c.points.size();
    std::fprintf(stderr, "%zu sections, %zu contours, %zu vertices\n", stack.sections.size(),
                 contours, vertices);
    // The options below, as `strata reconstruct` spells them (its default computes
    // skeleton points: an odd-sized input needs --no-skeleton to be reproduced).
    std::fprintf(stderr, "skeleton points %s (strata reconstruct%s)\n", size % 2 == 0 ? "on" : "off",
                 size % 2 == 0 ? "" : " --no-skeleton");
    if (std::string(trace_env) == "cnt") {
      std::printf("s %zu\n", stack.sections.size());
      for (const auto& section : stack.sections) {
        std::size_t n = 0;
        for (const auto& c : section.contours) n += c.points.size();
        std::printf("v %zu z %.17g\n", n, section.z);
        for (const auto& c : section.contours) {
          std::printf("{\n");
          for (const auto& q : c.points) std::printf("%.17g %.17g\n", q.x, q.y);
          std::printf("}\n");
        }
      }
      std::fflush(stdout);  // before a possible abort
    }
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
