// The manifold repair's fast paths (manifold.cpp) against its full tests: the vertex test
// that clears every vertex whose surface triangles form one fan (one pass over the kept
// tets) instead of tracing its link, and the walk that finds the tets around a vertex
// instead of a vertex -> tets incidence over the whole slab. With `audit` the repair runs
// the full test wherever a fast one answers -- the fast vertex test at every vertex
// before the repair and after every change it makes, the walk against the slab's
// vertex -> tets incidence -- and counts the disagreements. Inputs: the regression stacks of the
// repair, the pixel phantoms and a few smooth phantoms, with and without skeleton points;
// many of them have non-manifold vertices after elimination (the repair then changes
// tets), so a fast test that accepted one would be caught.
#include <cstdio>
#include <string>
#include <vector>

#include "check.hpp"
#include "manifold.hpp"
#include "phantoms/phantoms.hpp"
#include "planes.hpp"
#include "slab_solid.hpp"
#include "strata/io/cnt.hpp"

using namespace strata;

namespace {

struct Totals {
  std::size_t cases = 0, repaired = 0, vertices = 0, fast = 0;
};

// Planes and slabs after elimination, as build_solid makes them; the repair with and
// without the audit: no disagreement, and the same kept tets and proposals either way.
void audit_case(const geom::ContourStack& stack, bool skeleton, const std::string& name, Totals& totals) {
  slab3d::ReconstructOptions options;
  options.threads = 1;
  options.skeleton_points = skeleton;
  slab3d::Statistics stats;
  const std::vector<slab3d::PlaneMesh> planes = slab3d::triangulate_planes(stack, options, stats);
  std::vector<slab3d::SlabWork> slabs;
  for (std::size_t i = 0; i + 1 < planes.size(); ++i)
    slabs.push_back(slab3d::eliminate_slab(planes[i], planes[i + 1], false));
  std::vector<std::uint32_t> offset(planes.size() + 1, 0);
  for (std::size_t i = 0; i < planes.size(); ++i)
    offset[i + 1] = offset[i] + static_cast<std::uint32_t>(planes[i].vertex_count());
  std::vector<slab3d::SlabOutput> finished;
  for (std::size_t i = 0; i < slabs.size(); ++i)
    finished.push_back(slab3d::finish_slab(planes[i], planes[i + 1], offset[i], offset[i + 1], slabs[i], false, false));
  std::vector<slab3d::SlabWork> plain = slabs, found = slabs;
  std::vector<std::vector<std::uint8_t>> before;
  for (const slab3d::SlabWork& w : slabs) before.push_back(w.keep);
  for (slab3d::SlabWork& w : plain) w.admissible.clear();  // the repair computes (b) itself
  // As build_solid runs it (faces from finish_slab), audited; finding the faces itself;
  // and plain.
  const slab3d::ManifoldRepair audited = slab3d::repair_manifold(planes, slabs, true, &finished);
  const slab3d::ManifoldRepair self = slab3d::repair_manifold(planes, found, false);
  const slab3d::ManifoldRepair fast = slab3d::repair_manifold(planes, plain, false);
  if (audited.fast_mismatches + self.fast_mismatches != 0)
    std::fprintf(stderr, "%s (skeleton %d): %zu / %zu fast answers contradicted\n", name.c_str(), skeleton ? 1 : 0,
                 audited.fast_mismatches, self.fast_mismatches);
  CHECK_EQ(audited.fast_mismatches, std::size_t{0});
  CHECK_EQ(self.fast_mismatches, std::size_t{0});
  CHECK_EQ(fast.fast_mismatches, std::size_t{0});
  CHECK_EQ(self.fast_vertices, audited.fast_vertices);
  CHECK(audited.changed == fast.changed);
  for (std::size_t s = 0; s < slabs.size(); ++s) {
    CHECK(found[s].keep == plain[s].keep);
    // A slab the repair leaves alone keeps its faces (build_solid does not finish it again).
    if (!audited.changed[s]) CHECK(slabs[s].keep == before[s]);
  }
  for (std::size_t s = 0; s < slabs.size(); ++s) CHECK(slabs[s].keep == plain[s].keep);
  CHECK_EQ(audited.removed_tets, fast.removed_tets);
  CHECK_EQ(audited.added_tets, fast.added_tets);
  CHECK_EQ(audited.unrepaired_vertices, fast.unrepaired_vertices);
  CHECK(audited.copy_above == fast.copy_above);
  CHECK(audited.copy_below == fast.copy_below);
  CHECK(audited.steiner.size() == fast.steiner.size());
  CHECK_EQ(audited.fast_decisions, fast.fast_decisions);
  CHECK_EQ(audited.fast_vertices, fast.fast_vertices);
  std::size_t vertices = 0;
  for (const slab3d::PlaneMesh& p : planes) vertices += p.vertex_count();
  ++totals.cases;
  if (audited.removed_tets + audited.added_tets + audited.unrepaired_vertices > 0) ++totals.repaired;
  totals.vertices += vertices;
  totals.fast += audited.fast_vertices;
}

void audit_stack(const geom::ContourStack& stack, const std::string& name, Totals& totals) {
  for (bool skeleton : {false, true}) audit_case(stack, skeleton, name, totals);
}

}  // namespace

STRATA_TEST(fast_vertex_test_agrees_with_the_link_test) {
  Totals totals;
  for (const char* f : {"copy_cover_open_25.cnt", "copy_prism_open_06.cnt", "copy_prism_open_18.cnt",
                        "dummy_ROI-1.cnt", "dummy_ROI-3.cnt", "dummy_ROI-4.cnt", "steiner_hole_open_20.cnt",
                        "steiner_hole_open_23.cnt", "steiner_hole_open_26.cnt", "steiner_outside_open_08.cnt"}) {
    const io::CntDocument d = io::read_cnt(std::string(STRATA_TEST_DATA_DIR) + "/regress/" + f);
    audit_stack(d.stack, f, totals);
  }
  using Make = phantoms::Phantom (*)(const phantoms::Options&);
  const std::pair<Make, const char*> pixel[] = {{&phantoms::pixel_torus, "pixel_torus"},
                                                {&phantoms::pixel_spheres, "pixel_spheres"},
                                                {&phantoms::pixel_organ, "pixel_organ"}};
  for (const auto& m : pixel) {
    for (std::uint64_t seed : {1u, 2u}) {
      for (int size : {24, 64}) {
        phantoms::Options o;
        o.points = size;
        o.sections = size / 4;
        o.seed = seed;
        audit_stack(m.first(o).stack, m.second, totals);
      }
    }
  }
  const std::pair<Make, const char*> smooth[] = {{&phantoms::torus, "torus"},
                                                 {&phantoms::merging_spheres, "merging_spheres"},
                                                 {&phantoms::nested_spheres, "nested_spheres"},
                                                 {&phantoms::islands, "islands"}};
  for (const auto& m : smooth) {
    phantoms::Options o;
    o.points = 48;
    o.sections = 12;
    audit_stack(m.first(o).stack, m.second, totals);
  }
  std::fprintf(stderr, "%zu cases, %zu with repairs; the fast test cleared %zu of %zu vertices\n",
               totals.cases, totals.repaired, totals.fast, totals.vertices);
  // The comparison means something only if the inputs need repairs ...
  CHECK(totals.repaired >= 10);
  // ... and the fast test clears the common case.
  CHECK(totals.fast * 10 >= totals.vertices * 9);
}

STRATA_TEST_MAIN()
