// The reconstruction report: a plain struct the reconstruction fills, written as JSON
// (`strata reconstruct --report FILE.json`) and as the row of the paper's Figure 17
// (Boissonnat & Geiger 1992: sections, contours, points, added points, CPU time, time per
// point, surface tiles).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "strata/geom/mesh_checks.hpp"
#include "strata/slab3d/reconstruct.hpp"

namespace strata::io {

struct ReconstructionReport {
  std::string name;               // shown in the Figure 17 row (e.g. the input file's stem)
  std::uint64_t sections = 0;
  std::uint64_t contours = 0;
  std::uint64_t points = 0;       // input contour vertices (after removing duplicates)

  struct AddedPoints {
    std::uint64_t containment = 0;  // splits that make every contour segment a Delaunay edge
    std::uint64_t obtuse = 0;       // projections that remove obtuse angles opposite segments
    std::uint64_t skeleton = 0;     // points on the neighbours' projected external skeleton
    std::uint64_t steiner = 0;      // points added by the manifold repair
    std::uint64_t total() const { return containment + obtuse + skeleton + steiner; }
  } added_points;

  struct Tets {
    std::uint64_t t1 = 0, t2 = 0, t12 = 0;  // before elimination
    std::uint64_t kept = 0;                 // after elimination
  } tets;

  std::uint64_t surface_triangles = 0;

  /// What the manifold repair did after elimination, and the defects it left (both 0
  /// when every promise holds).
  struct Repair {
    std::uint64_t removed_tets = 0, added_tets = 0, inserted_sections = 0;
    std::uint64_t nonmanifold_vertices = 0, uncovered_region_triangles = 0;
  } repair;

  /// Wall-clock seconds per stage, in pipeline order (e.g. {"read", 0.01},
  /// {"triangulate", 0.2}, ...), and the total (which may exceed the sum of the stages).
  std::vector<std::pair<std::string, double>> stage_seconds;
  double total_seconds = 0.0;

  struct Checks {
    bool closed = false;
    bool manifold = false;
    bool oriented = false;
    /// Unset when not computed; written as null.
    std::optional<bool> slice_consistent;
  } checks;

  double volume = 0.0;
  double area = 0.0;
};

/// A report filled from a reconstruction's statistics and the checks of its surface:
/// counts from `stats` (tets t1/t2/t12 from graph G, kept = stats.tets_kept.total()),
/// stage seconds {planes, graph, elimination, surface} and total, checks closed /
/// manifold / oriented and volume, area from `surface`. slice_consistent is left unset
/// unless `slice_consistent` is given. Does not throw beyond std::bad_alloc.
ReconstructionReport make_report(const std::string& name, const slab3d::Statistics& stats,
                                 const geom::SurfaceCheck& surface,
                                 std::optional<bool> slice_consistent = std::nullopt);

/// The report as a JSON object (pretty-printed, keys in a fixed order, ending with a
/// newline): sections, contours, points, added_points{containment, obtuse, skeleton, steiner,
/// total}, tets{t1, t2, t12, kept}, surface_triangles, repair{removed_tets, added_tets,
/// inserted_sections, nonmanifold_vertices, uncovered_region_triangles}, seconds{<stage>..., total},
/// checks{closed, manifold, oriented, slice_consistent}, volume, area. Non-finite numbers
/// are written as null. Throws std::invalid_argument if a stage is named "total" or two
/// stages share a name.
std::string report_json(const ReconstructionReport& report);

/// Writes report_json() to `path`. Throws what report_json() throws, and
/// std::runtime_error naming the path when the file cannot be written.
void write_report_json(const std::string& path, const ReconstructionReport& report);

/// The paper's Figure 17 as a text table: a header and one row per report, columns
/// name, cross sections, contours, points, added points, CPU time (s), time per point
/// (ms, CPU time / input points), surface tiles. Ends with a newline.
std::string figure17_table(const std::vector<ReconstructionReport>& reports);

}  // namespace strata::io
