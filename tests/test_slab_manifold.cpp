// Issue 4: on real, pixel-traced data (traced fuzz inputs, the dummy RT structures as .cnt,
// the pixel phantoms; the RT Structure Sets are in test_slab_manifold_rtstruct.cpp) the
// surface must be a closed 2-manifold and slice consistent. Every case is reconstructed with the
// internal checks on, with and without the manifold repair (manifold.hpp), and checked
// exactly: check_reconstruction() and geom::check_surface().
//
// Cases that pass are asserted to pass. Cases the repair does not fully fix yet (listed in
// kKnownDefects, tests/support/manifold_cases.cpp) are asserted not to get worse and to be reported: the repair never ends
// with more defects (non-manifold vertices + uncovered region triangles) than it started
// with, and every vertex it leaves non-manifold is counted in
// Statistics::nonmanifold_vertices (no silent defect).
#include <cmath>
#include <cstdio>
#include <string>

#include "check.hpp"
#include "manifold_cases.hpp"
#include "phantoms/phantoms.hpp"
#include "strata/geom/mesh_checks.hpp"
#include "strata/io/cnt.hpp"
#include "strata/slab3d/checks.hpp"
#include "strata/slab3d/reconstruct.hpp"

using namespace strata;

STRATA_TEST(regress_dummy_rois) {
  for (const char* f : {"dummy_ROI-1.cnt", "dummy_ROI-3.cnt", "dummy_ROI-4.cnt"}) {
    const io::CntDocument d = io::read_cnt(std::string(STRATA_TEST_DATA_DIR) + "/regress/" + f);
    strata::test::check_manifold_case(d.stack, f);
  }
}

// fuzz_reconstruct inputs (as .cnt) where a hole of the next section reaches a vertex of
// a cap: the repair copies the cap's section, and the slab between the section and its
// copy must be exactly the prisms over its triangles (the copy's ranks interleave with
// the section's), even where four of its points are cocircular across a region boundary.
STRATA_TEST(regress_hole_over_cap_needs_an_exact_prism) {
  for (const char* f : {"copy_prism_open_06.cnt", "copy_prism_open_18.cnt"}) {
    const io::CntDocument d = io::read_cnt(std::string(STRATA_TEST_DATA_DIR) + "/regress/" + f);
    strata::test::check_manifold_case(d.stack, f);
    const slab3d::Reconstruction r = strata::test::run_verified(d.stack, true, true);
    CHECK(r.stats.inserted_sections > 0);
  }
}

// fuzz_reconstruct inputs (as .cnt) where a hole of another section reaches a vertex v
// only (an exterior tet with v as its apex), and the repair had removed a t1 / t2 on an
// inside triangle at v (covered from the other side) next to that hole: the repair took
// the hole for the exterior of v's own plane and proposed no Steiner point under it.
// open_20's v is on the convex hull (its link also meets the void).
STRATA_TEST(regress_hole_next_to_a_removed_inside_facet_gets_steiner_points) {
  for (const char* f : {"steiner_hole_open_20.cnt", "steiner_hole_open_23.cnt", "steiner_hole_open_26.cnt"}) {
    const io::CntDocument d = io::read_cnt(std::string(STRATA_TEST_DATA_DIR) + "/regress/" + f);
    strata::test::check_manifold_case(d.stack, f);
  }
}

// A fuzz_reconstruct input (as .cnt, skeleton points off) whose upper section's hole lies
// beyond the lower section's points (the two contours do not overlap): the hole's t2
// hangs from a contour vertex of the lower section. The Steiner point under the hole is
// outside the lower section's bounding box (and region); the repair used to drop it.
STRATA_TEST(regress_hole_beyond_the_other_section_gets_a_steiner_point) {
  const io::CntDocument d = io::read_cnt(std::string(STRATA_TEST_DATA_DIR) + "/regress/steiner_outside_open_08.cnt");
  strata::test::check_manifold_case(d.stack, "steiner_outside_open_08.cnt");
}

// A fuzz_reconstruct input (rnd3 e0025, as .cnt) where a triangular hole of the last
// section sits right over a sharp corner v of the region below, and every region triangle
// around the hole has its t2 at v. The repair copies v's section (v is a cap); in the copy
// the hole still reaches v only, and its Steiner point (outside the region) also takes the
// t2 of neighbouring triangles of the last section, which nothing else covers: the round
// was rejected. Those triangles now ask for a copy of the last section below it, and the
// copy passes build on the pass that did not help: two copies, every promise kept.
STRATA_TEST(regress_steiner_point_taking_covers_gets_a_copy_of_their_section) {
  const io::CntDocument d = io::read_cnt(std::string(STRATA_TEST_DATA_DIR) + "/regress/copy_cover_open_25.cnt");
  strata::test::check_manifold_case(d.stack, "copy_cover_open_25.cnt");
  const slab3d::Reconstruction r = strata::test::run_verified(d.stack, true, true);
  CHECK(r.stats.inserted_sections >= 2);
}

// fuzz_reconstruct inputs (as .cnt) where a hole of one section (a diamond or a right
// triangle of a star hole or a box's hole) is centred exactly on a contour vertex v of the
// next section: the hole's t1 / t2 hangs from v, and its sphere centre projected on v's
// plane -- the only Steiner point the repair proposed -- is v itself, so nothing was
// inserted. The repair now proposes, where that point adds nothing, a point inside the
// hole's facet in the hole's own plane; later rounds (and copies) move the hole off v.
// ext_boxes is the former reconstruct_open/open_ext_boxes_half_steps_with_holes (a cap);
// e0246 has solid on both sides of v; in e0370 and e0553 v is a vertex of a copy; r512
// from the first random set. s0643: the projected centre lies on a contour edge of v's
// own plane (skipped when inserted), and the same alternative fixes it.
STRATA_TEST(regress_hole_centred_on_a_vertex_gets_a_point_in_its_own_plane) {
  for (const char* f : {"steiner_centred_hole_ext_boxes.cnt", "steiner_centred_hole_e0246.cnt",
                        "steiner_centred_hole_e0370.cnt", "steiner_centred_hole_e0553.cnt",
                        "steiner_centred_hole_r512.cnt", "steiner_on_contour_s0643.cnt"}) {
    const io::CntDocument d = io::read_cnt(std::string(STRATA_TEST_DATA_DIR) + "/regress/" + f);
    strata::test::check_manifold_case(d.stack, f);
  }
}

// rnd3 e0198 of fuzz_reconstruct (as .cnt; the defect needs skeleton points off, which the
// replay uses for odd-sized inputs and `strata reconstruct` only with --no-skeleton). After
// the repair's section copies, a diamond vertex v of a copy is reached by a hole made of two
// admissible t12s on a contour edge ab of the next section, which elimination (c) removed
// (an outside edge of v's plane cuts them off from ab's facet tet); filling them pinches a
// and b. Their sphere centres, in ab's plane (outside its region), now open the hole there.
STRATA_TEST(regress_hole_of_cut_off_t12s_gets_points_in_the_other_plane) {
  const io::CntDocument d = io::read_cnt(std::string(STRATA_TEST_DATA_DIR) + "/regress/steiner_cut_off_hole_e0198.cnt");
  strata::test::check_manifold_case(d.stack, "steiner_cut_off_hole_e0198.cnt");
}

STRATA_TEST(pixel_phantoms) {
  using Make = phantoms::Phantom (*)(const phantoms::Options&);
  const std::pair<Make, const char*> makers[] = {
      {&phantoms::pixel_torus, "pixel_torus"}, {&phantoms::pixel_spheres, "pixel_spheres"},
      {&phantoms::pixel_organ, "pixel_organ"}};
  for (const auto& m : makers) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      for (int size : {24, 64}) {
        phantoms::Options o;
        o.points = size;
        o.sections = size / 4;
        o.seed = seed;
        strata::test::check_manifold_case(m.first(o).stack,
                   std::string(m.second) + "/" + std::to_string(seed) + "/" + std::to_string(size));
      }
    }
  }
}

// A contour with no partner above or below (B on the middle section) is covered from
// neither side after elimination; the repair inserts a copy of its section halfway to
// the next one, so B becomes a slab half a spacing thick. Square A runs through all
// three sections: a 4 x 4 x 2 box. Volume 4*4*2 + 4*4*0.5 = 40.
STRATA_TEST(lone_contour_becomes_a_half_spacing_slab) {
  geom::ContourStack stack;
  const geom::Contour a{{{0, 0}, {0, 4}, {4, 4}, {4, 0}}}, b{{{10, 0}, {10, 4}, {14, 4}, {14, 0}}};
  for (int k = 0; k < 3; ++k) {
    geom::Section s;
    s.z = k;
    s.contours.push_back(a);
    if (k == 1) s.contours.push_back(b);
    stack.sections.push_back(s);
  }
  for (int skeleton = 0; skeleton < 2; ++skeleton) {
    const slab3d::Reconstruction r = strata::test::run_verified(stack, skeleton != 0, true);
    for (const std::string& p : slab3d::check_reconstruction(r)) std::fprintf(stderr, "  %s\n", p.c_str());
    CHECK(slab3d::check_reconstruction(r).empty());
    const geom::SurfaceCheck sc = geom::check_surface(r.surface);
    CHECK(sc.passes());
    CHECK_EQ(r.stats.inserted_sections, std::size_t{1});
    CHECK_EQ(r.stats.uncovered_region_triangles, std::size_t{0});
    CHECK_EQ(r.stats.sections, std::size_t{3});
    CHECK_EQ(r.stats.points, std::size_t{16});  // the input's, not the copy's
    CHECK(std::fabs(sc.volume - 40.0) < 1e-9);
    // Without the repair B is flat: uncovered, and not part of the surface.
    const slab3d::Reconstruction off = strata::test::run_verified(stack, skeleton != 0, false);
    CHECK(off.stats.uncovered_region_triangles > 0);
    CHECK(std::fabs(geom::check_surface(off.surface).volume - 32.0) < 1e-9);
  }
}

STRATA_TEST_MAIN()
