// The per-slab stage and the assembled solid on planes built here from convex contours
// (their Delaunay triangulation needs no refinement: every polygon edge is a hull edge,
// every triangle inside), so these tests do not depend on the per-plane refinements.
#include <cmath>
#include <vector>

#include "check.hpp"
#include "planes.hpp"
#include "slab_testing.hpp"
#include "solid.hpp"
#include "strata/delaunay2d/triangulation.hpp"
#include "strata/slab3d/checks.hpp"

using namespace strata;

namespace {

constexpr double kPi = 3.14159265358979323846;

slab3d::PlaneMesh convex_plane(const std::vector<geom::Point2>& polygon, double z, std::uint32_t section) {
  if (polygon.empty()) {
    slab3d::PlaneMesh m;
    m.z = z;
    m.rank_base = slab3d::section_rank_base(section);
    return m;
  }
  const auto tri = delaunay2d::Triangulation::from_points(polygon);
  slab3d::PlaneMesh m = slab3d::plane_mesh_from(tri, z, section);
  for (std::size_t e = 0; e < m.corner.size(); ++e) m.contour[e] = m.twin[e] < 0;
  return m;
}

std::vector<geom::Point2> regular_polygon(int n, double r, double cx = 0, double cy = 0, double phase = 0) {
  std::vector<geom::Point2> p;
  for (int k = 0; k < n; ++k) {
    const double a = phase + 2 * kPi * k / n;
    p.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
  }
  return p;
}

double polygon_area(const std::vector<geom::Point2>& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& u = p[i];
    const auto& v = p[(i + 1) % p.size()];
    a += u.x * v.y - v.x * u.y;
  }
  return 0.5 * std::fabs(a);
}

slab3d::Reconstruction solid(const std::vector<slab3d::PlaneMesh>& planes, unsigned threads = 1) {
  slab3d::ReconstructOptions o;
  o.threads = threads;
  o.verify = true;
  slab3d::Reconstruction r;
  slab3d::build_solid(planes, o, r);
  return r;
}

void expect_promises(const slab3d::Reconstruction& r, std::size_t components, long genus) {
  const auto problems = slab3d::check_reconstruction(r);
  for (const auto& p : problems) std::fprintf(stderr, "  problem: %s\n", p.c_str());
  CHECK(problems.empty());
  const auto rep = slab3d::check_surface(r.surface);
  CHECK_EQ(rep.components.size(), components);
  for (const auto& c : rep.components) CHECK_EQ(c.genus, genus);
}

}  // namespace

STRATA_TEST(prism_of_identical_cocircular_polygons) {
  // Identical regular polygons: every vertex of both planes on one circle, each vertex
  // exactly above another. Every tet is inside: the solid is the prism.
  for (int n : {3, 4, 6, 12, 40}) {
    const auto poly = regular_polygon(n, 2.0);
    std::vector<slab3d::PlaneMesh> planes;
    for (int k = 0; k < 4; ++k) planes.push_back(convex_plane(poly, 0.5 * k, k));
    const auto r = solid(planes);
    expect_promises(r, 1, 0);
    const double want = polygon_area(poly) * 1.5;
    CHECK(std::fabs(slab3d::tets_volume(r.tets) - want) < 1e-9 * want);
    CHECK(std::fabs(slab3d::check_surface(r.surface).components[0].volume - want) < 1e-9 * want);
    CHECK_EQ(r.stats.tets_kept.total(), r.stats.tets_graph.total());
    CHECK_EQ(r.stats.uncovered_region_triangles, std::size_t{0});
  }
}

STRATA_TEST(sphere_of_polygons_volume_converges) {
  // A ball of radius 1 sampled by k sections of n-gons; the error must shrink.
  double previous_error = 1e9;
  for (int level : {1, 2, 3}) {
    const int sections = 8 * level, n = 16 * level;
    std::vector<slab3d::PlaneMesh> planes;
    for (int k = 0; k < sections; ++k) {
      const double z = -1 + (k + 0.5) * 2.0 / sections;
      planes.push_back(convex_plane(regular_polygon(n, std::sqrt(1 - z * z), 0, 0, 0.1 * k), z, k));
    }
    const auto r = solid(planes);
    expect_promises(r, 1, 0);
    // Sections cut the ball's caps away: compare with the sliced ball between the end
    // planes (a frustum-like bound), using the exact volume of the ball minus caps.
    const double h = 1 - (sections - 0.5) * 2.0 / sections + 1;  // cap height beyond end plane
    const double cap = kPi * h * h * (3 - h) / 3;
    const double want = 4 * kPi / 3 - 2 * cap;
    const double error = std::fabs(slab3d::tets_volume(r.tets) - want) / want;
    std::fprintf(stderr, "  level %d: volume error %.5f, %zu tets, %zu surface triangles\n", level, error, r.tets.tets.size(), r.surface.triangles.size());
    CHECK(error < 0.1 / level);
    CHECK(error < previous_error);
    previous_error = error;
  }
}

STRATA_TEST(sheared_cylinder_of_offset_polygons) {
  std::vector<slab3d::PlaneMesh> planes;
  const auto base = regular_polygon(24, 1.0);
  for (int k = 0; k < 10; ++k) {
    std::vector<geom::Point2> p;
    for (const auto& q : base) p.push_back({q.x + 0.3 * k, q.y});
    planes.push_back(convex_plane(p, k, k));
  }
  const auto r = solid(planes);
  expect_promises(r, 1, 0);
  const double want = polygon_area(base) * 9;  // Cavalieri: shear keeps the volume
  CHECK(std::fabs(slab3d::tets_volume(r.tets) - want) < 0.02 * want);
}

STRATA_TEST(two_separate_columns_and_empty_sections) {
  // Two disjoint polygons on every plane would need a non-convex plane; here instead a
  // column, an empty section, and a second column: two components, each capped.
  std::vector<slab3d::PlaneMesh> planes;
  for (int k = 0; k < 3; ++k) planes.push_back(convex_plane(regular_polygon(8, 1.0), k, k));
  planes.push_back(convex_plane({}, 3, 3));
  for (int k = 4; k < 7; ++k) planes.push_back(convex_plane(regular_polygon(5, 1.0, 0.5, 0), k, k));
  const auto r = solid(planes);
  expect_promises(r, 2, 0);
}

STRATA_TEST(output_is_identical_for_any_thread_count) {
  std::vector<slab3d::PlaneMesh> planes;
  for (int k = 0; k < 12; ++k) {
    const double z = k * 0.25;
    planes.push_back(convex_plane(regular_polygon(30 + 3 * k, 1 + 0.3 * std::sin(k), 0.1 * k, 0, 0.2 * k), z, k));
  }
  const auto a = solid(planes, 1);
  for (unsigned threads : {2u, 3u, 8u}) {
    const auto b = solid(planes, threads);
    CHECK(a.surface.triangles == b.surface.triangles);
    CHECK(a.tets.tets == b.tets.tets);
    CHECK_EQ(a.surface.vertices.size(), b.surface.vertices.size());
  }
  expect_promises(a, 1, 0);
}

STRATA_TEST(promise_checks_catch_broken_meshes) {
  std::vector<slab3d::PlaneMesh> planes;
  for (int k = 0; k < 3; ++k) planes.push_back(convex_plane(regular_polygon(6, 1.0), k, k));
  const auto good = solid(planes);
  REQUIRE(slab3d::check_reconstruction(good).empty());
  {
    auto r = good;
    r.surface.triangles.pop_back();  // a hole
    CHECK(!slab3d::check_surface(r.surface).ok());
    CHECK(!slab3d::check_reconstruction(r).empty());
  }
  {
    auto r = good;
    std::swap(r.surface.triangles[0][0], r.surface.triangles[0][1]);  // one flipped
    CHECK(!slab3d::check_surface(r.surface).ok());
  }
  {
    auto r = good;
    for (auto& t : r.surface.triangles) std::swap(t[0], t[1]);  // all inward
    CHECK(!slab3d::check_surface(r.surface).ok());
  }
  {
    auto r = good;
    std::swap(r.tets.tets[0][0], r.tets.tets[0][1]);  // inverted tet
    CHECK(!slab3d::check_tets(r.tets).empty());
  }
  {
    auto r = good;
    r.tets.tets.pop_back();  // the surface is no longer the boundary of the tets
    r.tets.kinds.pop_back();
    r.tets.slabs.pop_back();
    CHECK(!slab3d::check_reconstruction(r).empty());
  }
  {  // two cubes sharing a vertex: not vertex-manifold
    geom::SurfaceMesh s;
    s.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
    s.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}, {0, 5, 4}, {0, 4, 6}, {0, 6, 5}, {4, 5, 6}};
    const auto rep = slab3d::check_surface(s);
    CHECK(!rep.ok());
  }
}

STRATA_TEST_MAIN()
