// The reconstruction entry point: a stack of planes of contours in, a solid out
// (Boissonnat & Geiger 1992; the pipeline is spelled out in reconstruct.cpp and in
// DESIGN.md). The solid is a conforming tetrahedral mesh; its boundary is one closed,
// outward-oriented triangle mesh.
//
// Always true (checked exactly by ReconstructOptions::verify and checks.hpp): the tets of
// every slab are the perturbed Delaunay tetrahedrization of its two planes, the kept tets
// are positively oriented and conforming, no kept tet meets a plane outside its region,
// and the surface is exactly the outward boundary of the kept tets plus caps.
// Not always true (known limitations of the elimination rules on coarse or fast-changing
// contours): the surface can be non-manifold at an edge or vertex where two parts of the
// solid touch, and a region triangle whose tets on both sides were removed as non-solid
// connections is covered by nothing (Statistics::uncovered_region_triangles).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "strata/geom/contours.hpp"
#include "strata/geom/mesh.hpp"

namespace strata::slab3d {

/// The input cannot be reconstructed: sections not strictly increasing in z, a coordinate
/// outside geom::in_exact_range(), a degenerate contour (fewer than 3 distinct vertices,
/// all collinear, a vertex repeated or shared), contours that cross or touch. section()
/// is the index of the offending section, contour() the contour in it (or kNoIndex).
class InvalidInputError : public std::invalid_argument {
 public:
  static constexpr std::size_t kNoIndex = static_cast<std::size_t>(-1);
  InvalidInputError(const std::string& what, std::size_t section, std::size_t contour = kNoIndex)
      : std::invalid_argument(what), section_(section), contour_(contour) {}
  std::size_t section() const { return section_; }
  std::size_t contour() const { return contour_; }

 private:
  std::size_t section_;
  std::size_t contour_;
};

struct ReconstructOptions {
  /// Worker threads for the per-plane and per-slab stages; 0 = hardware concurrency.
  /// The output is identical for every value.
  unsigned threads = 0;
  /// Step (d) of the per-plane stage: points along the neighbours' projected external
  /// Voronoi skeletons, so branchings split along them (paper figure 16).
  bool skeleton_points = true;
  /// Fill Reconstruction::tets (the kept tetrahedra). Off saves memory.
  bool keep_tets = true;
  /// After elimination, remove or put back tets so that the surface is a 2-manifold at
  /// every vertex and every region triangle is covered (Statistics::manifold_removed_tets,
  /// manifold_added_tets); where that is not enough, insert Steiner points in the planes
  /// and rebuild (Statistics::added_steiner). Off: the paper's output.
  bool manifold_repair = true;
  /// Run the exact internal checks (tiling of every slab, slice consistency of every
  /// plane) and report them in Statistics::verification. Slow: for tests and fuzzers.
  bool verify = false;
  /// Optional: called after each plane and each slab with the fraction done (0 to 1,
  /// non-decreasing) and the stage ("planes", "skeleton", "slabs", "surface"). Calls are
  /// serialized (never two at once) but may come from worker threads. Returning false
  /// cancels: the work in flight finishes, nothing new starts, reconstruct() throws
  /// Cancelled.
  std::function<bool(double fraction, const char* stage)> progress;
};

/// The progress callback asked to stop (ReconstructOptions::progress returned false).
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("reconstruction cancelled by the progress callback") {}
};

/// Tetrahedra by kind.
struct TetCounts {
  std::size_t t1 = 0;
  std::size_t t2 = 0;
  std::size_t t12 = 0;
  std::size_t total() const { return t1 + t2 + t12; }
};

/// Seconds per stage. planes and total are wall-clock; graph, elimination and surface
/// are summed over slabs (thread time: equal to wall-clock with one thread).
struct StageSeconds {
  double planes = 0.0;
  double graph = 0.0;
  double elimination = 0.0;
  double surface = 0.0;
  double total = 0.0;
};

/// The report of the paper's figure 17, and more.
struct Statistics {
  std::size_t sections = 0;
  std::size_t contours = 0;
  std::size_t points = 0;               ///< input contour vertices (duplicates merged)
  std::size_t added_containment = 0;    ///< per-plane step (b)
  std::size_t added_obtuse = 0;         ///< per-plane step (c)
  std::size_t added_skeleton = 0;       ///< per-plane step (d)
  /// Points added where a vertex could not be made manifold by choosing tets: an
  /// exterior notch of one plane touching a contour vertex of the next only at that
  /// vertex gets a point below it (in or beside the region: slices are unchanged), and
  /// both slabs of that plane are rebuilt. At most kSteinerRounds rounds.
  std::size_t added_steiner = 0;
  /// Copies of refined planes inserted halfway (or at thirds) to a neighbour where
  /// defects remained: at a cap (a vertex with solid on one side only), under a cone of
  /// tets hanging from a vertex, between holes reaching a vertex from both sides, or
  /// where a region was covered from neither side (a contour with no partner above or
  /// below: it becomes a slab half a spacing thick). A copy has its source's
  /// triangulation, so the slab between them is an exact prism. Their points are surface
  /// / tet vertices too; TetMesh::slabs counts them as sections. sections, contours and
  /// points stay the input's; no promise is made about the slices at the copies.
  std::size_t inserted_sections = 0;
  std::size_t slabs = 0;                ///< pairs of adjacent non-empty sections
  TetCounts tets_graph;                 ///< graph G, before elimination
  TetCounts tets_after_outside;         ///< after elimination (b)
  /// After each pass of elimination (c), summed over slabs (a slab that reached its fixed
  /// point earlier counts with its final numbers). The last entry is the kept set before
  /// the manifold repair.
  std::vector<TetCounts> tets_after_non_solid;
  TetCounts tets_kept;                  ///< after the manifold repair
  /// Tets removed after (c) so that the surface is a 2-manifold at every vertex (a kept
  /// part of a vertex's link that is not a disk: an exterior notch touching the vertex
  /// only, pieces meeting at the vertex or along an edge). A t1 / t2 is removed only
  /// when the tet across its facet covers it (kept, or put back): slices never shrink.
  std::size_t manifold_removed_tets = 0;
  /// Tets put back after (c) for the same reason (admissible ones only: they meet both
  /// planes inside the regions), or to cover a region triangle (c) left uncovered.
  std::size_t manifold_added_tets = 0;
  /// Vertices where no such removal repairs the surface: it stays non-manifold there
  /// (0 in every case known; with verify, reported in verification too).
  std::size_t nonmanifold_vertices = 0;
  std::size_t surface_triangles = 0;
  std::size_t cap_triangles = 0;        ///< surface triangles lying in a section plane
  /// Region triangles covered by no kept tet from either side (the solid is flat there:
  /// a region with no partner above or below). Not part of the surface; see DESIGN.md.
  std::size_t uncovered_region_triangles = 0;
  StageSeconds seconds;
  /// With ReconstructOptions::verify: one message per failed internal check (empty: all
  /// passed).
  std::vector<std::string> verification;
};

struct Reconstruction {
  /// Boundary of the solid: faces of kept tets no other kept tet shares, plus caps.
  /// Vertices are the used plane vertices, ordered by section then by vertex id.
  geom::SurfaceMesh surface;
  /// The kept tetrahedra (empty unless ReconstructOptions::keep_tets), vertices ordered
  /// as in surface, slabs[] = index of the lower section.
  geom::TetMesh tets;
  Statistics stats;
};

/// Reconstructs the solid bounded by the contours of `stack` (sections in increasing z,
/// at most 2^24 of them; sections may be empty). Deterministic: same input, same output,
/// any thread count.
/// Throws InvalidInputError on bad input; std::logic_error on an internal inconsistency
/// (a bug); std::bad_alloc.
Reconstruction reconstruct(const geom::ContourStack& stack, const ReconstructOptions& options = {});

}  // namespace strata::slab3d
