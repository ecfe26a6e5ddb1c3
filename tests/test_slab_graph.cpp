// Graph G of one slab against an independent brute-force perturbed 3D Delaunay
// tetrahedrization, on small two-plane inputs full of exact degeneracies, and the tiling
// check on larger ones.
#include <algorithm>
#include <string>
#include <vector>

#include "check.hpp"
#include "slab_check.hpp"
#include "slab_graph.hpp"
#include "slab_testing.hpp"
#include "planes.hpp"
#include "strata/delaunay2d/triangulation.hpp"

using namespace strata;
using Rng = strata::test::SplitMix64;

namespace {

std::vector<geom::Point2> distinct_grid_points(Rng& rng, int n, int k) {
  std::vector<geom::Point2> pts;
  while (static_cast<int>(pts.size()) < n) {
    const geom::Point2 p{static_cast<double>(rng.below(k)), static_cast<double>(rng.below(k))};
    if (std::find(pts.begin(), pts.end(), p) == pts.end()) pts.push_back(p);
  }
  return pts;
}

// Builds G for the two point sets and compares it with the brute force; returns false
// (after reporting) on a mismatch.
bool matches_brute_force(const std::vector<geom::Point2>& lo_pts, const std::vector<geom::Point2>& up_pts,
                         double z0, double z1, std::uint32_t section) {
  const slab3d::PlaneMesh lo = test::brute_plane(lo_pts, z0, section);
  const slab3d::PlaneMesh up = test::brute_plane(up_pts, z1, section + 1);
  const slab3d::SlabTets g = slab3d::build_graph(lo, up);
  const slab3d::SlabCheck c = slab3d::check_slab_tiling(lo, up, g);
  if (!c.ok) std::fprintf(stderr, "tiling: %s\n", c.message.c_str());
  CHECK(c.ok);
  const auto got = test::rank_quads(lo, up, g);
  const auto want = test::brute_delaunay3(test::slab_points(lo, up));
  CHECK_EQ(got.size(), want.size());
  const bool same = got == want;
  CHECK(same);
  return c.ok && same;
}

}  // namespace

STRATA_TEST(random_small_integer_points_match_brute_force) {
  Rng rng{1};
  int failures = 0;
  for (int round = 0; round < 150 && failures < 3; ++round) {
    const int k = 3 + rng.below(3);  // coordinates in [0, k): many cocircular quadruples
    auto a = distinct_grid_points(rng, 3 + rng.below(5), k);
    auto b = distinct_grid_points(rng, 3 + rng.below(5), k);
    if (test::all_collinear(a) || test::all_collinear(b)) continue;
    if (!matches_brute_force(a, b, 0.0, 1.0 + rng.below(3), static_cast<std::uint32_t>(rng.below(4))))
      ++failures;
  }
}

STRATA_TEST(identical_planes_match_brute_force) {
  Rng rng{2};
  for (int round = 0; round < 60; ++round) {
    auto a = distinct_grid_points(rng, 3 + rng.below(5), 4);
    if (test::all_collinear(a)) continue;
    auto b = a;
    if (round % 2) std::reverse(b.begin(), b.end());  // same points, other ranks
    matches_brute_force(a, b, -1.0, 2.5, 7);
  }
}

STRATA_TEST(points_vertically_above_each_other_match_brute_force) {
  Rng rng{3};
  for (int round = 0; round < 60; ++round) {
    auto a = distinct_grid_points(rng, 4 + rng.below(4), 5);
    if (test::all_collinear(a)) continue;
    std::vector<geom::Point2> b;
    for (const auto& p : a)
      if (rng.below(3)) b.push_back(p);
    b.push_back({a[0].x + 0.5, a[0].y + 0.25});
    if (b.size() < 3 || test::all_collinear(b)) continue;
    matches_brute_force(a, b, 0.0, 0.125, 0);
  }
}

STRATA_TEST(integer_grids_match_brute_force) {
  const int shapes[][4] = {{2, 2, 2, 2}, {3, 3, 3, 3}, {3, 2, 2, 3}, {4, 2, 3, 3}, {3, 3, 2, 2}, {4, 3, 3, 4}};
  for (const auto& s : shapes) {
    std::vector<geom::Point2> a, b;
    for (int x = 0; x < s[0]; ++x)
      for (int y = 0; y < s[1]; ++y) a.push_back({double(x), double(y)});
    for (int x = 0; x < s[2]; ++x)
      for (int y = 0; y < s[3]; ++y) b.push_back({double(x) + 0.5 * (s[2] % 2), double(y)});
    matches_brute_force(a, b, 0.0, 1.0, 0);
    matches_brute_force(b, a, 0.0, 1.0, 0);
  }
}

STRATA_TEST(random_real_points_match_brute_force) {
  Rng rng{4};
  for (int round = 0; round < 60; ++round) {
    std::vector<geom::Point2> a, b;
    const int na = 3 + rng.below(5), nb = 3 + rng.below(5);
    for (int i = 0; i < na; ++i) a.push_back({rng.unit(), rng.unit()});
    for (int i = 0; i < nb; ++i) b.push_back({rng.unit() * 2 - 0.5, rng.unit()});
    matches_brute_force(a, b, 0.0, rng.unit() + 0.01, 3);
  }
}

// Upper points clustered inside one lower Voronoi cell: many upper edges have no t12, so
// their triangles get the apex by the spread across such edges (from the triangles around
// the cluster, or by a greedy walk when the whole upper plane lies in one cell).
STRATA_TEST(upper_clusters_inside_one_lower_cell_match_brute_force) {
  Rng rng{6};
  for (int round = 0; round < 40; ++round) {
    std::vector<geom::Point2> a, b;
    const int na = 3 + rng.below(5);
    for (int i = 0; i < na; ++i) a.push_back({10 * rng.unit(), 10 * rng.unit()});
    const geom::Point2 centre = a[rng.below(na)];
    const int nb = 4 + rng.below(6);
    for (int i = 0; i < nb; ++i) b.push_back({centre.x + 0.2 * rng.unit() - 0.1, centre.y + 0.2 * rng.unit() - 0.1});
    const int far = round % 3;  // 0: the whole upper plane in one cell
    for (int i = 0; i < far; ++i) b.push_back({10 * rng.unit(), 10 * rng.unit()});
    if (test::all_collinear(a) || test::all_collinear(b)) continue;
    matches_brute_force(a, b, 0.0, 0.5 + rng.unit(), 5);
    matches_brute_force(b, a, 0.0, 0.5 + rng.unit(), 5);
  }
}

// Cells with many vertices, cocircular ones included: the upper plane is a centre and
// points of the circle x^2 + y^2 = 25 (the exit search around a cell starts halfway from
// the entry), the lower plane random integer points.
STRATA_TEST(high_degree_cells_match_brute_force) {
  const std::vector<geom::Point2> circle = {{5, 0},  {4, 3},  {3, 4},  {0, 5},   {-3, 4},  {-4, 3},
                                            {-5, 0}, {-4, -3}, {-3, -4}, {0, -5}, {3, -4}, {4, -3}};
  Rng rng{7};
  for (int round = 0; round < 30; ++round) {
    std::vector<geom::Point2> b = {{0, 0}};
    for (const geom::Point2& p : circle)
      if (rng.below(4) != 0) b.push_back(p);
    std::vector<geom::Point2> a;
    const int na = 3 + rng.below(4);
    while (static_cast<int>(a.size()) < na) {
      const geom::Point2 p{static_cast<double>(rng.below(11)) - 5, static_cast<double>(rng.below(11)) - 5};
      if (std::find(a.begin(), a.end(), p) == a.end()) a.push_back(p);
    }
    if (test::all_collinear(a) || test::all_collinear(b)) continue;
    matches_brute_force(a, b, 0.0, 1.0 + rng.below(2), 1);
    matches_brute_force(b, a, 0.0, 1.0 + rng.below(2), 1);
  }
}

// Long chains of t12 around one upper edge (its Voronoi edge crossing many lower cells,
// and the other way round, one lower edge's Voronoi edge crossing many upper cells): a
// few far upper points over a dense lower grid (build_graph links short chains pair by
// pair and long ones through a table per lower vertex: both are compared here).
STRATA_TEST(long_chains_around_upper_edges_match_brute_force) {
  Rng rng{8};
  int longest = 0;
  for (int round = 0; round < 8; ++round) {
    std::vector<geom::Point2> a;
    const int n = 5;
    for (int x = 0; x < n; ++x)
      for (int y = 0; y < n; ++y)
        if (round < 2 || rng.below(6) != 0) a.push_back({double(x), double(y)});
    std::vector<geom::Point2> b;
    const int nb = 3 + rng.below(2);
    while (static_cast<int>(b.size()) < nb) {
      const geom::Point2 p{static_cast<double>(rng.below(15)) - 5, static_cast<double>(rng.below(15)) - 5};
      if (std::find(b.begin(), b.end(), p) == b.end()) b.push_back(p);
    }
    if (test::all_collinear(a) || test::all_collinear(b)) continue;
    matches_brute_force(a, b, 0.0, 1.0, 2);
    matches_brute_force(b, a, 0.0, 1.0, 2);
    // The property that makes this test: some upper edge has a long chain.
    const slab3d::PlaneMesh lo = test::brute_plane(a, 0.0, 2);
    const slab3d::PlaneMesh up = test::brute_plane(b, 1.0, 3);
    const slab3d::SlabTets g = slab3d::build_graph(lo, up);
    std::vector<int> per_edge(up.corner.size(), 0);
    for (std::uint32_t f : g.t12_upper_edge) longest = std::max(longest, ++per_edge[f]);
  }
  CHECK(longest >= 8);  // longer than the chains build_graph matches pair by pair
}

STRATA_TEST(larger_slabs_tile_the_hull) {
  Rng rng{5};
  for (int round = 0; round < 6; ++round) {
    const int k = round % 2 ? 8 : 1000;
    auto a = distinct_grid_points(rng, 30 + rng.below(20), k);
    auto b = distinct_grid_points(rng, 30 + rng.below(20), k);
    const slab3d::PlaneMesh lo = test::brute_plane(a, 0.0, 0);
    const slab3d::PlaneMesh up = test::brute_plane(b, 1.0, 1);
    const slab3d::SlabTets g = slab3d::build_graph(lo, up);
    const slab3d::SlabCheck c = slab3d::check_slab_tiling(lo, up, g);
    if (!c.ok) std::fprintf(stderr, "round %d: %s\n", round, c.message.c_str());
    CHECK(c.ok);
  }
}

STRATA_TEST(large_delaunay2d_planes_tile_the_hull) {
  // Planes triangulated by delaunay2d (ranks = vertex ids): random points, a pixel-like
  // half-integer grid on both planes (every vertex above another, cocircular everywhere),
  // and a grid against a shifted grid.
  Rng rng{7};
  std::vector<std::pair<std::vector<geom::Point2>, std::vector<geom::Point2>>> cases;
  {
    std::vector<geom::Point2> a, b;
    for (int i = 0; i < 1500; ++i) a.push_back({rng.unit() * 10, rng.unit() * 10});
    for (int i = 0; i < 1200; ++i) b.push_back({rng.unit() * 12 - 1, rng.unit() * 9});
    cases.push_back({a, b});
  }
  {
    std::vector<geom::Point2> a;
    for (int x = 0; x < 30; ++x)
      for (int y = 0; y < 30; ++y) a.push_back({0.5 * x, 0.5 * y});
    cases.push_back({a, a});
    std::vector<geom::Point2> b;
    for (int x = 0; x < 25; ++x)
      for (int y = 0; y < 31; ++y) b.push_back({0.5 * x + 0.25, 0.5 * y});
    cases.push_back({a, b});
  }
  for (const auto& c : cases) {
    const slab3d::PlaneMesh lo = slab3d::plane_mesh_from(delaunay2d::Triangulation::from_points(c.first), 0.0, 3);
    const slab3d::PlaneMesh up = slab3d::plane_mesh_from(delaunay2d::Triangulation::from_points(c.second), 2.0, 4);
    const slab3d::SlabTets g = slab3d::build_graph(lo, up);
    const slab3d::SlabCheck check = slab3d::check_slab_tiling(lo, up, g, true);
    if (!check.ok) std::fprintf(stderr, "  %s\n", check.message.c_str());
    CHECK(check.ok);
    CHECK(g.size() > g.first_t12());
  }
}

// Whether every tet of the slab between plane `lo` and a copy `up` of it (same points)
// lies in the prism over one triangle of lo: its vertices' ids are corners of one triangle.
bool is_exact_prism(const slab3d::PlaneMesh& lo, const slab3d::SlabTets& g) {
  for (const auto& v : g.v) {
    std::vector<std::uint32_t> ids;
    for (std::uint32_t x : v) ids.push_back(x < g.lower_vertices ? x : x - g.lower_vertices);
    bool inside_one = false;
    for (std::size_t t = 0; t < lo.triangle_count() && !inside_one; ++t) {
      inside_one = true;
      for (std::uint32_t id : ids)
        inside_one = inside_one && (lo.corner[3 * t] == id || lo.corner[3 * t + 1] == id || lo.corner[3 * t + 2] == id);
    }
    if (!inside_one) return false;
  }
  return true;
}

// The manifold repair inserts copies of a plane (same triangulation) and relies on the
// slab between a plane and its copy being exactly the prisms over its triangles. On
// integer points (cocircular quadruples everywhere) that holds with the copy's ranks of
// slab3d::copy_rank_base (each vertex of the copy right after its source), and not with
// all the copy's ranks above the plane's (a second section's ranks).
STRATA_TEST(slab_between_a_plane_and_its_copy_is_a_prism) {
  Rng rng{9};
  int broken_with_section_ranks = 0;
  for (int round = 0; round < 60; ++round) {
    const auto a = distinct_grid_points(rng, 5 + rng.below(8), 4 + rng.below(3));
    if (test::all_collinear(a)) continue;
    const slab3d::PlaneMesh lo = test::brute_plane(a, 0.0, 2);
    slab3d::PlaneMesh up = lo;
    up.z = 1.0 + rng.below(3);
    up.rank_base = slab3d::copy_rank_base(lo.rank_base, 1 + static_cast<std::uint32_t>(rng.below(3)));
    const slab3d::SlabTets g = slab3d::build_graph(lo, up);
    CHECK(slab3d::check_slab_tiling(lo, up, g).ok);
    CHECK(test::rank_quads(lo, up, g) == test::brute_delaunay3(test::slab_points(lo, up)));
    CHECK(is_exact_prism(lo, g));
    // The same copy ranked as the next section.
    slab3d::PlaneMesh next = up;
    next.rank_base = slab3d::section_rank_base(3);
    const slab3d::SlabTets h = slab3d::build_graph(lo, next);
    CHECK(slab3d::check_slab_tiling(lo, next, h).ok);
    if (!is_exact_prism(lo, h)) ++broken_with_section_ranks;
  }
  CHECK(broken_with_section_ranks > 0);
}

STRATA_TEST(one_empty_plane_gives_no_tets) {
  const slab3d::PlaneMesh lo = test::brute_plane({{0, 0}, {1, 0}, {0, 1}}, 0.0, 0);
  const slab3d::PlaneMesh up = test::brute_plane({}, 1.0, 1);
  CHECK(slab3d::build_graph(lo, up).size() == 0);
}

STRATA_TEST(tiling_check_catches_corruption) {
  Rng rng{6};
  auto a = distinct_grid_points(rng, 12, 6);
  auto b = distinct_grid_points(rng, 12, 6);
  const slab3d::PlaneMesh lo = test::brute_plane(a, 0.0, 0);
  const slab3d::PlaneMesh up = test::brute_plane(b, 1.0, 1);
  const slab3d::SlabTets good = slab3d::build_graph(lo, up);
  REQUIRE(slab3d::check_slab_tiling(lo, up, good).ok);
  REQUIRE(good.size() > good.t1_count + good.t2_count);
  {  // a t1 with another apex: no longer Delaunay / tiling
    slab3d::SlabTets g = good;
    g.v[0][3] = g.v[0][3] == g.lower_vertices ? g.lower_vertices + 1 : g.lower_vertices;
    CHECK(!slab3d::check_slab_tiling(lo, up, g).ok);
  }
  {  // an inverted tet
    slab3d::SlabTets g = good;
    std::swap(g.v.back()[0], g.v.back()[1]);
    CHECK(!slab3d::check_slab_tiling(lo, up, g).ok);
  }
  {  // a missing t12: its neighbours point at a wrong tet
    slab3d::SlabTets g = good;
    g.v.pop_back();
    g.n.pop_back();
    CHECK(!slab3d::check_slab_tiling(lo, up, g).ok);
  }
  {  // a broken link
    slab3d::SlabTets g = good;
    g.n[0][0] = slab3d::kHullFace;
    CHECK(!slab3d::check_slab_tiling(lo, up, g).ok);
  }
}

STRATA_TEST_MAIN()
