// refine_plane_meshes (the per-plane stage streamed through a few reused planes per worker)
// against the plain path it replaces, plane_meshes(refine_planes(...)), which keeps every
// plane: the same meshes, array for array, and the same point counters, for every thread
// count (the runs of sections and their borders move with it), with and without step (d);
// the same exception (lowest failing section, steps (a)-(c) before (d)); and an empty
// result once the progress callback stops.
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "check.hpp"
#include "parallel.hpp"
#include "phantoms/phantoms.hpp"
#include "planes.hpp"
#include "strata/io/cnt.hpp"

using namespace strata;

namespace {

bool same_stats(const delaunay2d::PlaneStats& a, const delaunay2d::PlaneStats& b) {
  return a.contours == b.contours && a.contour_vertices == b.contour_vertices &&
         a.merged_duplicates == b.merged_duplicates && a.added_containment == b.added_containment &&
         a.added_obtuse == b.added_obtuse && a.added_skeleton == b.added_skeleton &&
         a.added_steiner == b.added_steiner && a.unresolved_obtuse == b.unresolved_obtuse &&
         a.refinement_passes == b.refinement_passes && a.walk_steps == b.walk_steps &&
         a.insertions == b.insertions;
}

bool same_mesh(const slab3d::PlaneMesh& a, const slab3d::PlaneMesh& b) {
  return a.z == b.z && a.rank_base == b.rank_base && a.points == b.points && a.corner == b.corner &&
         a.twin == b.twin && a.out_edge == b.out_edge && a.inside == b.inside && a.contour == b.contour;
}

// Returns the skeleton points of step (d) that the planes got.
std::size_t compare(const geom::ContourStack& stack, const std::string& name) {
  std::size_t added = 0;
  for (const bool skeleton : {false, true}) {
    slab3d::ReconstructOptions options;
    options.skeleton_points = skeleton;
    options.threads = 1;
    const slab3d::RefinedPlanes planes = slab3d::refine_planes(stack, options);
    const std::vector<slab3d::PlaneMesh> expected = slab3d::plane_meshes(planes, 1);
    for (const auto& p : planes) added += p->stats().added_skeleton;
    for (const unsigned threads : {1u, 2u, 3u, 7u}) {
      options.threads = threads;
      const slab3d::PlaneMeshes got = slab3d::refine_plane_meshes(stack, options);
      REQUIRE(got.meshes.size() == expected.size());
      REQUIRE(got.stats.size() == planes.size());
      std::size_t differ = 0;
      for (std::size_t i = 0; i < expected.size(); ++i) {
        if (!same_mesh(got.meshes[i], expected[i]) || !same_stats(got.stats[i], planes[i]->stats())) ++differ;
      }
      if (differ != 0)
        std::fprintf(stderr, "%s (skeleton %d, %u threads): %zu planes differ\n", name.c_str(), skeleton ? 1 : 0,
                     threads, differ);
      CHECK_EQ(differ, std::size_t{0});
    }
  }
  return added;
}

geom::Contour square(double x, double y, double side) {
  return geom::Contour{{{x, y}, {x + side, y}, {x + side, y + side}, {x, y + side}}};
}

// The message and section of the exception f throws (InvalidInputError expected).
std::pair<std::string, std::size_t> failure(const std::function<void()>& f) {
  try {
    f();
  } catch (const slab3d::InvalidInputError& e) {
    return {e.what(), e.section()};
  }
  return {"", 0};
}

}  // namespace

STRATA_TEST(streamed_planes_equal_the_kept_planes) {
  using Make = phantoms::Phantom (*)(const phantoms::Options&);
  const std::pair<Make, const char*> makers[] = {{&phantoms::torus, "torus"},
                                                 {&phantoms::merging_spheres, "merging_spheres"},
                                                 {&phantoms::nested_spheres, "nested_spheres"},
                                                 {&phantoms::pixel_organ, "pixel_organ"}};
  std::size_t added = 0;
  for (const auto& [make, name] : makers) {
    phantoms::Options o;
    o.points = 48;
    o.sections = 23;
    added += compare(make(o).stack, name);
  }
  for (const char* f : {"dummy_ROI-4.cnt", "rejected_round_points_e0136.cnt"}) {
    const io::CntDocument d = io::read_cnt(std::string(STRATA_TEST_DATA_DIR) + "/regress/" + f);
    added += compare(d.stack, f);
  }
  for (const char* f : {"pelvis.cnt", "trouser.cnt"}) {
    const io::CntDocument d = io::read_cnt(std::string(STRATA_EXAMPLES_DIR) + "/" + f);
    added += compare(d.stack, f);
  }
  CHECK(added >= 20);  // step (d) really added points (skeleton points are rare)
  // One section, and two (the borders of every run at once).
  phantoms::Options o;
  o.points = 40;
  o.sections = 2;
  geom::ContourStack two = phantoms::torus(o).stack;
  compare(two, "two sections");
  two.sections.resize(1);
  compare(two, "one section");
}

STRATA_TEST(streamed_planes_report_the_same_failure) {
  // Squares in every section; a flat contour (steps (a)-(c) fail) in sections 9 and 4,
  // crossing contours (refinement fails) in section 2: the first failure of (a)-(c) by
  // section wins, as in refine_planes.
  geom::ContourStack stack;
  for (int i = 0; i < 12; ++i) {
    geom::Section s;
    s.z = i;
    s.contours.push_back(square(0, 0, 10 + i % 3));
    stack.sections.push_back(s);
  }
  stack.sections[9].contours.push_back(geom::Contour{{{20, 0}, {21, 0}, {22, 0}}});
  stack.sections[4].contours.push_back(geom::Contour{{{30, 0}, {31, 0}, {32, 0}, {33, 0}}});
  stack.sections[2].contours.push_back(square(5, 5, 10));
  for (const bool skeleton : {false, true}) {
    slab3d::ReconstructOptions options;
    options.skeleton_points = skeleton;
    options.threads = 1;
    const auto expected = failure([&] { slab3d::plane_meshes(slab3d::refine_planes(stack, options), 1); });
    CHECK(!expected.first.empty());
    CHECK_EQ(expected.second, std::size_t{2});
    for (const unsigned threads : {1u, 2u, 3u, 5u}) {
      options.threads = threads;
      const auto got = failure([&] { slab3d::refine_plane_meshes(stack, options); });
      CHECK(got == expected);
    }
  }
  // Without the crossing contours: the flat contour of section 4.
  stack.sections[2].contours.pop_back();
  for (const unsigned threads : {1u, 2u, 4u}) {
    slab3d::ReconstructOptions options;
    options.threads = threads;
    const auto got = failure([&] { slab3d::refine_plane_meshes(stack, options); });
    CHECK_EQ(got.second, std::size_t{4});
    CHECK(got.first.find("degenerate contour in section 4") != std::string::npos);
  }
}

STRATA_TEST(streamed_planes_stop_with_the_meter) {
  phantoms::Options o;
  o.points = 32;
  o.sections = 12;
  const geom::ContourStack stack = phantoms::torus(o).stack;
  int calls = 0;
  const std::function<bool(double, const char*)> callback = [&](double, const char*) { return ++calls < 3; };
  slab3d::ProgressMeter meter(callback, 2 * stack.sections.size());
  slab3d::ReconstructOptions options;
  options.threads = 1;
  const slab3d::PlaneMeshes got = slab3d::refine_plane_meshes(stack, options, &meter);
  CHECK(meter.stopped());
  CHECK(got.meshes.empty());
  CHECK(got.stats.empty());
  CHECK_EQ(calls, 3);
}

STRATA_TEST_MAIN()
