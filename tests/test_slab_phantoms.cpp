// Phantoms with known answers through the whole reconstruction: the promises of
// DESIGN.md (checked exactly), the number of boundary shells, the genus, and the volume
// against the analytic volume between the end planes, with an error that must shrink as
// the sampling is refined.
#include <cmath>
#include <string>
#include <vector>

#include "check.hpp"
#include "phantoms/phantoms.hpp"
#include "strata/slab3d/checks.hpp"
#include "strata/slab3d/reconstruct.hpp"

using namespace strata;

namespace {

slab3d::Reconstruction run(const geom::ContourStack& stack, unsigned threads = 2, bool skeleton = true) {
  slab3d::ReconstructOptions o;
  o.threads = threads;
  o.verify = true;
  o.skeleton_points = skeleton;
  return slab3d::reconstruct(stack, o);
}

// Reconstructs the phantom at two samplings; checks promises, topology, and volume.
void check_phantom(phantoms::Phantom (*make)(const phantoms::Options&), const char* name,
                   double coarse_tolerance, double fine_tolerance) {
  double errors[2] = {0, 0};
  const int levels[2][2] = {{24, 10}, {64, 20}};  // points per contour, sections
  for (int level = 0; level < 2; ++level) {
    phantoms::Options o;
    o.points = levels[level][0];
    o.sections = levels[level][1];
    const phantoms::Phantom p = make(o);
    const slab3d::Reconstruction r = run(p.stack);
    const auto problems = slab3d::check_reconstruction(r);
    for (std::size_t i = 0; i < problems.size() && i < 5; ++i)
      std::fprintf(stderr, "  %s level %d: %s\n", name, level, problems[i].c_str());
    CHECK(problems.empty());
    const slab3d::SurfaceReport rep = slab3d::check_surface(r.surface);
    long genus = 0;
    for (const auto& c : rep.components) genus += c.genus;
    if (p.truth.shells >= 0) CHECK_EQ(static_cast<int>(rep.components.size()), p.truth.shells);
    if (p.truth.genus >= 0) CHECK_EQ(genus, static_cast<long>(p.truth.genus));
    const double volume = slab3d::tets_volume(r.tets);
    errors[level] = std::fabs(volume - p.truth.volume_between_planes) / p.truth.volume_between_planes;
    std::fprintf(stderr, "  %-16s level %d: %zu points, %zu tets kept, %zu shells, genus %ld, volume error %.4f\n",
                 name, level, r.stats.points, r.stats.tets_kept.total(), rep.components.size(), genus,
                 errors[level]);
    CHECK(errors[level] < (level == 0 ? coarse_tolerance : fine_tolerance));
    CHECK_EQ(r.stats.uncovered_region_triangles, std::size_t{0});
  }
  CHECK(errors[1] < errors[0]);
}

}  // namespace

STRATA_TEST(cylinder_genus_0) { check_phantom(phantoms::cylinder, "cylinder", 0.05, 0.01); }
STRATA_TEST(sheared_cylinder_genus_0) { check_phantom(phantoms::sheared_cylinder, "sheared_cylinder", 0.05, 0.01); }
STRATA_TEST(sphere_genus_0) { check_phantom(phantoms::sphere, "sphere", 0.06, 0.02); }
STRATA_TEST(torus_lying_flat_genus_1) { check_phantom(phantoms::torus, "torus", 0.08, 0.02); }
STRATA_TEST(two_merging_spheres) { check_phantom(phantoms::merging_spheres, "merging_spheres", 0.08, 0.02); }
STRATA_TEST(trouser_1_2_3) { check_phantom(phantoms::trouser, "trouser", 0.08, 0.02); }
STRATA_TEST(hollow_sphere_two_shells) { check_phantom(phantoms::hollow_sphere, "hollow_sphere", 0.08, 0.02); }
STRATA_TEST(nested_spheres_three_shells) { check_phantom(phantoms::nested_spheres, "nested_spheres", 0.1, 0.03); }
STRATA_TEST(islands_appear_and_vanish) { check_phantom(phantoms::islands, "islands", 0.15, 0.05); }

STRATA_TEST(pixel_traced_phantoms_keep_the_promises) {
  // Half-integer grids: cocircular quadruples and vertically stacked vertices everywhere.
  for (auto make : {phantoms::pixel_torus, phantoms::pixel_spheres, phantoms::pixel_organ}) {
    // Known limitation (see the slab3d report): pixel_organ sampled coarser than this
    // (points 48, sections 8) pinches its cavity shell to the outer shell at one vertex.
    phantoms::Options o;
    o.points = 64;
    o.sections = 12;
    const phantoms::Phantom p = make(o);
    const slab3d::Reconstruction r = run(p.stack);
    const auto problems = slab3d::check_reconstruction(r);
    for (std::size_t i = 0; i < problems.size() && i < 5; ++i) std::fprintf(stderr, "  %s\n", problems[i].c_str());
    CHECK(problems.empty());
    const slab3d::SurfaceReport rep = slab3d::check_surface(r.surface);
    long genus = 0;
    for (const auto& c : rep.components) genus += c.genus;
    CHECK_EQ(static_cast<int>(rep.components.size()), p.truth.shells);
    CHECK_EQ(genus, static_cast<long>(p.truth.genus));
  }
}

STRATA_TEST(paper_sized_stand_ins_keep_the_promises) {
  for (auto make : {phantoms::pelvis, phantoms::knee, phantoms::heart, phantoms::head}) {
    const phantoms::Phantom p = make(phantoms::Options{});
    const slab3d::Reconstruction r = run(p.stack);
    const auto problems = slab3d::check_reconstruction(r);
    for (std::size_t i = 0; i < problems.size() && i < 5; ++i) std::fprintf(stderr, "  %s\n", problems[i].c_str());
    CHECK(problems.empty());
    CHECK(slab3d::tets_volume(r.tets) > 0.9 * p.truth.prism_volume);
  }
}

STRATA_TEST(identical_output_for_any_thread_count) {
  phantoms::Options o;
  o.points = 40;
  o.sections = 12;
  const phantoms::Phantom p = phantoms::trouser(o);
  const slab3d::Reconstruction a = run(p.stack, 1);
  for (unsigned threads : {2u, 5u}) {
    const slab3d::Reconstruction b = run(p.stack, threads);
    CHECK(a.surface.triangles == b.surface.triangles);
    CHECK(a.tets.tets == b.tets.tets);
    CHECK_EQ(a.surface.vertices.size(), b.surface.vertices.size());
    bool same_points = a.surface.vertices.size() == b.surface.vertices.size();
    for (std::size_t i = 0; same_points && i < a.surface.vertices.size(); ++i)
      same_points = a.surface.vertices[i] == b.surface.vertices[i];
    CHECK(same_points);
  }
}

STRATA_TEST(bad_input_throws_typed_errors) {
  geom::ContourStack s;
  s.sections.resize(2);
  s.sections[0].z = 1.0;
  s.sections[1].z = 1.0;  // not increasing
  s.sections[0].contours.push_back({{{0, 0}, {1, 0}, {0, 1}}});
  s.sections[1].contours.push_back({{{0, 0}, {1, 0}, {0, 1}}});
  CHECK_THROWS(slab3d::reconstruct(s));
  try {
    slab3d::reconstruct(s);
  } catch (const slab3d::InvalidInputError& e) {
    CHECK_EQ(e.section(), std::size_t{1});
  }
  s.sections[1].z = 2.0;
  s.sections[1].contours[0].points[1].x = std::nan("");
  CHECK_THROWS(slab3d::reconstruct(s));
  s.sections[1].contours[0].points = {{0, 0}, {1, 1}, {2, 2}};  // collinear
  bool typed = false;
  try {
    slab3d::reconstruct(s);
  } catch (const slab3d::InvalidInputError& e) {
    typed = e.section() == 1;
  }
  CHECK(typed);
  geom::ContourStack empty;
  const auto r = slab3d::reconstruct(empty);
  CHECK(r.surface.triangles.empty());
}

STRATA_TEST_MAIN()
