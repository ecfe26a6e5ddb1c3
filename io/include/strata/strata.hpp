// strata: reconstruction of solids from parallel cross-section contours (Boissonnat &
// Geiger 1992). This is the one header an application needs.
//
//   #include <strata/strata.hpp>
//
//   strata::ContourStack stack;
//   stack.sections.push_back({0.0, {{{{0, 0}, {10, 0}, {10, 10}, {0, 10}}}}});  // z, contours
//   stack.sections.push_back({2.5, {{{{1, 1}, {9, 1}, {9, 9}, {1, 9}}}}});
//   strata::Options options;
//   options.progress = [](double done, const char* stage) {
//     std::printf("%3.0f%% %s\n", 100 * done, stage);
//     return true;  // false cancels: reconstruct() then throws strata::Error (Cancelled)
//   };
//   try {
//     strata::Result r = strata::reconstruct(stack, options);
//     // r.surface.vertices / r.surface.triangles: a closed, outward-oriented mesh
//     // r.tets: the tetrahedra of the solid; r.stats: counts and seconds per stage
//   } catch (const strata::Error& e) {
//     // e.what() names the section and contour at fault, e.g.
//     // "section 1 (z = 2.5), contour 0: the contour crosses itself ..."
//   }
//
// Input rules: sections in strictly increasing z; each contour a closed simple polygon
// (last vertex not repeated) with at least 3 distinct vertices and non-zero area;
// contours of one section do not cross or touch; any orientation (holes come from
// nesting, even-odd); coordinates zero or of magnitude in [2^-150, 2^150) (the range in
// which every predicate is exact). reconstruct() checks all of them first.
//
// Thread safety: reconstruct() uses no global state; independent reconstructions may run
// concurrently from several threads. The progress callback is called one call at a time,
// but possibly from one of the reconstruction's worker threads.
#pragma once

#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "strata/geom/contours.hpp"
#include "strata/geom/mesh.hpp"
#include "strata/version.h"

namespace strata {

using geom::Contour;
using geom::ContourStack;
using geom::Point2;
using geom::Point3;
using geom::Section;
using geom::SurfaceMesh;
using geom::TetKind;
using geom::TetMesh;

/// How a part of a section with no partner across a slab is closed. Flat: a cap in its
/// own plane (the paper's choice).
enum class CapStyle { Flat };

/// Called with the fraction done (0 to 1, non-decreasing, ending at 1) and the name of the
/// stage ("validate", "planes", "skeleton", "slabs", "surface"), after each section and
/// each slab. Return false to cancel: reconstruct() then stops at the next section or slab
/// and throws Error (Cancelled).
using ProgressCallback = std::function<bool(double fraction, const char* stage)>;

struct Options {
  CapStyle caps = CapStyle::Flat;
  /// Points along the neighbours' projected external Voronoi skeletons (the paper's
  /// internal points), so that branchings split where the contours part.
  bool internal_points = true;
  /// Worker threads; 0 = all cores. The result is identical for every value.
  unsigned threads = 0;
  /// Fill Result::tets. Off saves memory when only the surface is wanted.
  bool tetrahedra = true;
  /// Optional; see ProgressCallback.
  ProgressCallback progress;
};

/// The paper's Figure 17 figures and more.
struct Statistics {
  std::size_t sections = 0;
  std::size_t contours = 0;
  std::size_t points = 0;               ///< input contour vertices
  std::size_t added_containment = 0;    ///< points added so contours are Delaunay edges
  std::size_t added_obtuse = 0;         ///< points added against obtuse angles
  std::size_t added_internal = 0;       ///< points added along external skeletons
  std::size_t added_steiner = 0;        ///< points added to keep the surface manifold
  std::size_t tets_t1 = 0, tets_t2 = 0, tets_t12 = 0;  ///< before elimination
  std::size_t tets_kept = 0;
  std::size_t surface_triangles = 0;
  /// Defects the reconstruction could not repair (README, "What the output promises"):
  /// vertices where the surface is not a 2-manifold, and region triangles of the input
  /// sections that no tetrahedron covers (a single section bounds no solid). Both 0 when
  /// every promise holds, which is the case for every input known except rare fuzzed ones.
  std::size_t nonmanifold_vertices = 0;
  std::size_t uncovered_region_triangles = 0;
  double seconds_total = 0.0;
  std::vector<std::string> warnings;    ///< repairs made to the input (e.g. repeated vertices)
};

struct Result {
  /// Closed, 2-manifold, outward oriented, slice consistent when stats reports no defect.
  SurfaceMesh surface;
  TetMesh tets;         ///< empty unless Options::tetrahedra
  Statistics stats;
};

/// Why reconstruct() failed.
class Error : public std::runtime_error {
 public:
  enum class Kind {
    InvalidInput,  ///< the input breaks a rule above; section() / contour() say where
    Cancelled,     ///< the progress callback returned false
    Internal,      ///< a bug in strata: please report it with the input
  };
  static constexpr std::size_t kNoIndex = static_cast<std::size_t>(-1);

  Error(Kind kind, const std::string& what, std::size_t section = kNoIndex,
        std::size_t contour = kNoIndex)
      : std::runtime_error(what), kind_(kind), section_(section), contour_(contour) {}
  Kind kind() const { return kind_; }
  std::size_t section() const { return section_; }  ///< kNoIndex when not about one
  std::size_t contour() const { return contour_; }  ///< kNoIndex when not about one

 private:
  Kind kind_;
  std::size_t section_;
  std::size_t contour_;
};

/// Reconstructs the solid bounded by the contours. Throws Error; std::bad_alloc.
Result reconstruct(const ContourStack& contours, const Options& options = {});

/// Reads a NUAGES .cnt file. Throws Error (InvalidInput, naming file and line).
ContourStack read_cnt_file(const std::string& path);

/// "MAJOR.MINOR.PATCH", as STRATA_VERSION_STRING.
const char* version();

}  // namespace strata
