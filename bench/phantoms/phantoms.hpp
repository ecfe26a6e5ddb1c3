// Deterministic phantom contour stacks: synthetic inputs with known answers, for
// strata-bench, the tests and the files in examples/.
//
// Every generator returns a geom::ContourStack that satisfies the input rules of strata:
// every contour is a simple polygon with at least 3 vertices and non-zero area; contours
// of one section never cross or touch; z strictly increases; every coordinate satisfies
// geom::in_exact_range(). Contours are oriented as NUAGES writes them: outer boundaries
// clockwise seen from +z, holes counter-clockwise (an island inside a hole clockwise
// again), so the region of a section is the even-odd interior of its contours.
//
// Determinism: the same name, options and seed give the same stack, bit for bit. The
// generators use their own PRNG (xoshiro256**, seeded by splitmix64) and their own sine
// and cosine (polynomials evaluated with + and * only), never the standard library's
// distributions or libm, so with IEEE-754 doubles and no fused multiply-add (strata
// compiles with -ffp-contract=off) the output is also identical across platforms. Only
// the analytic ground-truth numbers of Truth may use libm (std::acos) and can differ in
// the last bits between platforms; they never feed back into the contours.
//
// Units: the star-shaped generators work in millimetres and round every coordinate
// (and z) to a multiple of 0.001, so "%.3f" text round-trips exactly and files stay short;
// the pixel-traced ones work in pixel units, with vertices on the half-integer grid.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <limits>
#include <string>
#include <vector>

#include "strata/geom/contours.hpp"

namespace strata::phantoms {

/// What is known about the ideal solid a phantom samples. NaN or -1 where unknown
/// (the organ-like stand-ins have no analytic solid).
struct Truth {
  static constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();
  /// Volume of the whole ideal solid (including what lies beyond the first and last
  /// sections).
  double volume = kUnknown;
  /// Volume of the ideal solid between the first and the last section plane: what a
  /// reconstruction, which spans exactly those planes, approximates.
  double volume_between_planes = kUnknown;
  /// Computed from the contours (always known): sum over sections of the area of the
  /// section's region times the section's share of z, see prism_volume().
  double prism_volume = kUnknown;
  int components = -1;  ///< connected components of the ideal solid
  int shells = -1;      ///< connected components of its boundary surface
  int genus = -1;       ///< sum of the genera of those boundary surfaces
};

struct Phantom {
  geom::ContourStack stack;
  Truth truth;
};

/// Parameters shared by the generators. Each generator documents how it reads them;
/// the paper-sized stand-ins ignore points and sections (their counts are fixed).
struct Options {
  int points = 64;         ///< vertices per contour (pixel-traced: of the largest contour, about)
  int sections = 16;       ///< number of sections
  std::uint64_t seed = 1;  ///< selects the random outlines; same seed, same stack
};

// ---- Analytic solids (star-shaped contours sampled at equal angles) -------------------
//
// Each samples its solid on `sections` planes placed at the centres of equal slices of
// its z extent (so no plane touches a pole or a flat end) and puts `points` vertices on
// every contour (fewer on contours so small that vertices would come closer than 0.01;
// a hole smaller than that is left out). The seed rotates the starting vertex of each
// contour. All throw std::invalid_argument if points < 6 or > 1'000'000, sections < 2
// (islands: < 10) or > 100'000, or points * sections > 10^8.

/// Ball of radius 50 centred at the origin. 1 component, 1 shell, genus 0.
Phantom sphere(const Options& options);
/// Ellipsoid with semi-axes 60, 40, 30, turned 30 degrees about z and sheared
/// (x += 0.25 z): sections are ellipses whose centres move.
Phantom ellipsoid(const Options& options);
/// Upright cylinder, radius 40, from z = 0 to z = 100.
Phantom cylinder(const Options& options);
/// The cylinder sheared by x += 0.6 z, y += 0.2 z (same volume: Cavalieri).
Phantom sheared_cylinder(const Options& options);
/// Torus lying flat (axis along z), major radius 50, minor radius 20: every section is
/// an annulus (two nested contours), thinning towards the top and bottom. Genus 1.
Phantom torus(const Options& options);
/// Spindle torus (major radius 15 < minor radius 25, axis along z), filled: an apple
/// with a dimple at top and bottom. The sections near the top and bottom are rings
/// (annuli around the dimple), the middle ones discs: the hole closes and reopens
/// between sections. Genus 0 (a ball topologically).
Phantom spindle_torus(const Options& options);
/// Two balls of radius 40 centred at (-25, 0, 0) and (25, 0, 0): the sections near the
/// poles are two discs, the middle ones their union (branching 2 -> 1 -> 2).
Phantom merging_spheres(const Options& options);
/// A trouser, z from 0 to 120: three vertical legs of radius 18 whose axes start
/// together and spread apart; one contour at the bottom, then 2 (one leg leaves), then
/// 3 (the other two part): branching 1 -> 2 -> 3.
Phantom trouser(const Options& options);
/// Hollow ball: outer radius 50, cavity radius 30 (the middle sections are annuli).
/// 1 component, 2 shells.
Phantom hollow_sphere(const Options& options);
/// The hollow ball with a ball of radius 15 floating in its cavity: sections up to
/// three deep (outer, hole, island in the hole). 2 components, 3 shells.
Phantom nested_spheres(const Options& options);
/// An ellipsoid body with five small balls around it that appear and vanish at
/// different heights (positions and sizes from the seed). 6 components. Needs at least
/// 10 sections, so that every ball meets at least two planes.
Phantom islands(const Options& options);

// ---- Stand-ins sized like the data sets of the paper's Figure 17 ---------------------
//
// Irregular organ-like outlines (smooth random Fourier-perturbed radii that drift from
// section to section), several contours per section, branching, holes and islands, with
// exactly the paper's counts: sections, contours, points. Options::points and
// Options::sections are ignored; the seed changes the outlines, not the counts.

Phantom pelvis(const Options& options);  ///< 23 sections, 84 contours, 2059 points
Phantom knee(const Options& options);    ///< 42 sections, 106 contours, 2028 points
Phantom heart(const Options& options);   ///< 29 sections, 58 contours, 1222 points
Phantom head(const Options& options);    ///< 17 sections, 25 contours, 856 points

// ---- Pixel-traced contours (the degenerate case medical data has) --------------------
//
// Each section is rasterized on a pixel grid (pixel (i, j) has its centre at (i, j))
// and its boundary traced by marching squares: every vertex is the midpoint of an edge
// between an inside and an outside pixel centre, so coordinates are multiples of 0.5,
// with long collinear runs and many cocircular quadruples. The largest contour has about
// Options::points vertices (the grid scales with it). Throw std::invalid_argument if
// points < 16 or > 20'000, sections < 2 or > 10'000, or points^2 * sections > 10^10.

/// The torus, rasterized: annuli with a staircase outline. Truth in pixel units.
Phantom pixel_torus(const Options& options);
/// The two merging balls, rasterized (the neck between them is where saddle cells occur).
Phantom pixel_spheres(const Options& options);
/// An organ-like blob with a cavity and an island in the cavity, rasterized; no
/// analytic truth beyond prism_volume.
Phantom pixel_organ(const Options& options);

/// Boundary contours of a binary image by marching squares. mask has width * height
/// entries, row-major (mask[j * width + i] non-zero = pixel (i, j) inside); pixels
/// beyond the image are outside. Diagonal neighbours are connected (an inside region is
/// 8-connected; a hole is 4-connected), the one rule every saddle cell follows, so
/// contours never touch or cross. Vertices are edge midpoints, (i + 0.5, j) or
/// (i, j + 0.5); consecutive collinear vertices are kept. Each contour is oriented
/// NUAGES-style (outer boundaries clockwise, holes counter-clockwise). Contours come in
/// the order of their lowest-then-leftmost edge. Throws std::invalid_argument if the
/// sizes disagree or width or height is not positive.
std::vector<geom::Contour> trace_mask(const std::vector<std::uint8_t>& mask, int width, int height);

// ---- Scaling -----------------------------------------------------------------------------

/// A stack with exactly `vertices` vertices in total, for scaling benchmarks: a grid of
/// organ-like tubes crossing every section, a third of them with a lumen (hole). Each
/// section holds c = round(2 log10(vertices) - 3) contours, clamped to [3, 11], and there
/// are round(sqrt(vertices / (4 c))) sections (at least 2), so points per contour are
/// about 4 times the sections: 10^3 vertices give 9 sections of 3 contours, 10^7 give
/// 477 sections of 11 contours with about 1900 points each. Vertices are allotted by
/// contour size (at least 6 each). Throws std::invalid_argument if vertices < 100 or
/// > 10^9.
Phantom scale(std::uint64_t vertices, std::uint64_t seed = 1);

// ---- Helpers -----------------------------------------------------------------------------

/// Sum over sections of area(R_i) * w_i, where R_i is the even-odd region of section i
/// (computed from the NUAGES orientation: minus the sum of the signed areas) and w_i its
/// share of z: half the distance to each neighbour section, and at the two ends the full
/// spacing to the only neighbour (so uniform spacing h gives w_i = h: prisms of height
/// h centred on the planes). A single section gets w = 0. Precondition: the stack is
/// oriented as the generators write it.
double prism_volume(const geom::ContourStack& stack);

/// Writes the stack as NUAGES .cnt text (`s N`, then per section `v COUNT z Z` and one
/// `{ x y ... }` block per contour, one vertex per line), every number in the shortest
/// decimal form that reads back to the same double. A small local writer meant for
/// generating examples/ and test files; the library's own writer lives in io. Throws
/// std::runtime_error if the stream fails.
void write_cnt_text(const geom::ContourStack& stack, std::ostream& out);

/// A named generator of options (what strata-bench phantom NAME runs).
struct Generator {
  const char* name;
  const char* summary;
  Phantom (*make)(const Options&);
};

/// Every generator above, in a fixed order, by the names of the functions. The entry
/// "scale" reads Options::points as the total number of vertices (and ignores sections).
const std::vector<Generator>& generators();

/// The generator called name, or nullptr.
const Generator* find_generator(const std::string& name);

}  // namespace strata::phantoms
