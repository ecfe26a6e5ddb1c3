// Phantoms with known answers through the whole reconstruction: the promises of
// DESIGN.md (checked exactly), the number of boundary shells, the genus, and the volume
// against the analytic volume between the end planes, with an error that must shrink as
// the sampling is refined.
#include <algorithm>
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
  const int levels[2][2] = {{24, 10}, {48, 16}};  // points per contour, sections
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


double segment_distance(const geom::Point2& p, const geom::Point2& a, const geom::Point2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0;
  t = std::max(0.0, std::min(1.0, t));
  const double ex = a.x + t * dx - p.x, ey = a.y + t * dy - p.y;
  return std::sqrt(ex * ex + ey * ey);
}

double contour_distance(const geom::Point2& p, const geom::Contour& c) {
  double d = 1e300;
  for (std::size_t i = 0; i < c.points.size(); ++i)
    d = std::min(d, segment_distance(p, c.points[i], c.points[(i + 1) % c.points.size()]));
  return d;
}

bool inside_contour(const geom::Point2& p, const geom::Contour& c) {  // even-odd ray cast
  bool in = false;
  for (std::size_t i = 0, j = c.points.size() - 1; i < c.points.size(); j = i++) {
    const auto &a = c.points[i], &b = c.points[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

// For the slab below a section where contours branch: counts the kept tets that join a
// branch to a trunk vertex nearer (by more than `slack`) to another branch of the same
// section, i.e. lying across the external skeleton between the branches.
std::size_t crossed_branch_connections(const slab3d::Reconstruction& r, const geom::Section& trunk,
                                       const geom::Section& branches, std::uint32_t slab, double slack) {
  std::size_t bad = 0;
  for (std::size_t t = 0; t < r.tets.tets.size(); ++t) {
    if (r.tets.slabs[t] != slab) continue;
    std::vector<geom::Point2> low, up;
    for (std::uint32_t x : r.tets.tets[t]) {
      const geom::Point3& q = r.tets.vertices[x];
      (q.z == trunk.z ? low : up).push_back({q.x, q.y});
    }
    for (const auto& u : up) {
      // The branch of u: the contour it lies inside or nearest to.
      std::size_t own = 0;
      double best = 1e300;
      for (std::size_t c = 0; c < branches.contours.size(); ++c) {
        const double d = inside_contour(u, branches.contours[c]) ? 0.0 : contour_distance(u, branches.contours[c]);
        if (d < best) best = d, own = c;
      }
      for (const auto& p : low) {
        const double d_own = contour_distance(p, branches.contours[own]) *
                             (inside_contour(p, branches.contours[own]) ? 0.0 : 1.0);
        for (std::size_t c = 0; c < branches.contours.size(); ++c) {
          if (c == own) continue;
          const double d_other = inside_contour(p, branches.contours[c]) ? 0.0 : contour_distance(p, branches.contours[c]);
          if (d_own > d_other + slack) ++bad;
        }
      }
    }
  }
  return bad;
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

STRATA_TEST(branches_connect_to_their_own_part_of_the_trunk) {
  // Paper figure 16: with points on the neighbours' projected external skeletons, a
  // trunk contour splits along the skeleton between the branches, so no tet joins a
  // branch to the part of the trunk across the other branch's side.
  for (auto make : {phantoms::trouser, phantoms::merging_spheres}) {
    phantoms::Options o;
    o.points = 64;
    o.sections = 24;
    const phantoms::Phantom p = make(o);
    const auto& sec = p.stack.sections;
    const slab3d::Reconstruction with = run(p.stack, 2, true);
    int branchings = 0;
    for (std::uint32_t i = 0; i + 1 < sec.size(); ++i) {
      for (int dir = 0; dir < 2; ++dir) {  // upward (i -> i+1) and downward branchings
        const geom::Section& trunk = sec[dir ? i + 1 : i];
        const geom::Section& branches = sec[dir ? i : i + 1];
        if (!(branches.contours.size() > trunk.contours.size() && !trunk.contours.empty())) continue;
        ++branchings;
        // Slack: the longest contour edge of the branch section (the skeleton is sampled).
        double slack = 0;
        for (const auto& c : branches.contours)
          for (std::size_t k = 0; k < c.points.size(); ++k) {
            const auto &a = c.points[k], &b = c.points[(k + 1) % c.points.size()];
            slack = std::max(slack, std::hypot(a.x - b.x, a.y - b.y));
          }
        const std::size_t bad = crossed_branch_connections(with, trunk, branches, i, slack);
        std::fprintf(stderr, "  branching at section %u: %zu crossed connections\n", i, bad);
        CHECK_EQ(bad, std::size_t{0});
      }
    }
    CHECK(branchings > 0);
  }
}

STRATA_TEST(figure_16_trunk_parts_join_their_own_branch) {
  // A wide trunk below two small branches (paper figures 13-16): every trunk part must
  // join the branch on its side of the skeleton between the branches (x = 15 here).
  // With trunk vertices every 6 or 10 units no trunk vertex lies on x = 15: the trunk
  // pieces across it, and the trunk triangles on them, straddle the skeleton, and 2-3 tets
  // crossed until step (d) split the contour pieces that a separating skeleton crosses.
  auto circle = [](double cx, double cy, double r, int n) {
    geom::Contour c;
    for (int k = 0; k < n; ++k) {
      const double a = 2 * 3.14159265358979323846 * k / n;
      c.points.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
    }
    return c;
  };
  for (double step : {2.5, 3.75, 5.0, 6.0, 7.5, 10.0}) {
    geom::Contour trunk;  // a 30 x 10 rectangle, vertices every `step`
    for (double x = 0; x < 30; x += step) trunk.points.push_back({x, 0});
    trunk.points.push_back({30, 0});
    for (double x = 30; x > 0; x -= step) trunk.points.push_back({x, 10});
    trunk.points.push_back({0, 10});
    geom::ContourStack stack;
    stack.sections.push_back({-1.0, {trunk}});
    stack.sections.push_back({0.0, {trunk}});
    stack.sections.push_back({1.0, {circle(7, 5, 4, 24), circle(23, 5, 4, 24)}});
    stack.sections.push_back({2.0, {circle(7, 5, 4, 24), circle(23, 5, 4, 24)}});
    const double slack = 2 * 3.14159265358979323846 * 4 / 24;  // one branch edge
    const slab3d::Reconstruction r = run(stack, 2, true);
    const auto problems = slab3d::check_reconstruction(r);
    for (std::size_t i = 0; i < problems.size() && i < 5; ++i) std::fprintf(stderr, "  %s\n", problems[i].c_str());
    CHECK(problems.empty());
    CHECK_EQ(slab3d::check_surface(r.surface).components.size(), std::size_t{1});
    CHECK_EQ(crossed_branch_connections(r, stack.sections[1], stack.sections[2], 1, slack), std::size_t{0});
  }
}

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
