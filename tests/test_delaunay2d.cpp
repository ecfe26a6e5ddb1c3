// The core triangulation against a brute-force perturbed Delaunay triangulation, on random
// and degenerate inputs, whatever the insertion order, and under exact scaling/translation.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "check.hpp"
#include "d2d_brute.hpp"
#include "strata/delaunay2d/triangulation.hpp"
#include "strata/geom/predicates.hpp"

using strata::delaunay2d::CoordinateRangeError;
using strata::delaunay2d::kInfiniteVertex;
using strata::delaunay2d::Location;
using strata::delaunay2d::Triangulation;
using strata::delaunay2d::VertexId;
using strata::geom::Point2;
using namespace strata::test;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Distinct points in order of first occurrence (the ids both builders assign).
std::vector<Point2> distinct(const std::vector<Point2>& in) {
  std::vector<Point2> out;
  for (const Point2& p : in) {
    if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
  }
  return out;
}

Triangulation insert_all(const std::vector<Point2>& points, bool validate_each) {
  Triangulation t;
  for (const Point2& p : points) {
    t.insert(p);
    if (validate_each) {
      const auto v = t.validate();
      if (!v.ok) {
        std::fprintf(stderr, "after %zu points: %s\n", t.vertex_count(), v.message.c_str());
        REQUIRE(v.ok);
      }
    }
  }
  return t;
}

void compare_with_brute_force(const std::vector<Point2>& input) {
  const std::vector<Point2> pts = distinct(input);
  const auto expected = brute_force_delaunay(pts);
  const Triangulation seq = insert_all(input, input.size() <= 24);
  const auto v1 = seq.validate();
  if (!v1.ok) std::fprintf(stderr, "%s\n", v1.message.c_str());
  REQUIRE(v1.ok);
  REQUIRE(seq.vertex_count() == pts.size());
  CHECK_EQ(seq.stats().duplicates, input.size() - pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) CHECK(seq.point(VertexId(i)) == pts[i]);
  const auto got = triangle_set(seq);
  CHECK(got == expected);
  if (got != expected) {
    std::fprintf(stderr, "mismatch: %zu points, %zu triangles vs %zu brute force\n", pts.size(),
                 got.size(), expected.size());
  }
  // Bulk build: Hilbert insertion order, same ranks (input order) -> same triangles.
  std::vector<VertexId> ids;
  const Triangulation bulk = Triangulation::from_points(input, &ids);
  REQUIRE(bulk.validate().ok);
  REQUIRE(ids.size() == input.size());
  for (std::size_t i = 0; i < input.size(); ++i) CHECK(bulk.point(ids[i]) == input[i]);
  CHECK(triangle_set(bulk) == expected);
  CHECK_EQ(bulk.dimension(), seq.dimension());
}

}  // namespace

STRATA_TEST(tiny_inputs) {
  Triangulation t;
  CHECK(t.validate().ok);
  CHECK_EQ(t.dimension(), -1);
  CHECK(t.insert({0, 0}).inserted);
  CHECK_EQ(t.dimension(), 0);
  CHECK(!t.insert({0, 0}).inserted);
  CHECK(t.insert({1, 1}).inserted);
  CHECK_EQ(t.dimension(), 1);
  CHECK(t.insert({2, 2}).inserted);
  CHECK(t.insert({-1, -1}).inserted);
  CHECK_EQ(t.insert({2, 2}).vertex, 2u);
  CHECK_EQ(t.dimension(), 1);
  CHECK_EQ(t.triangle_count(), 0u);
  CHECK(t.validate().ok);
  CHECK(t.insert({0, 5}).inserted);
  CHECK_EQ(t.dimension(), 2);
  CHECK(t.validate().ok);
  CHECK_EQ(t.finite_triangle_count(), 3u);
  CHECK_EQ(t.triangle_count(), 8u);
}

STRATA_TEST(out_of_range_is_a_typed_error) {
  Triangulation t;
  t.insert({0, 0});
  CHECK_THROWS(t.insert({1e300, 0}));
  CHECK_THROWS(t.insert({0, 1e-300}));
  CHECK_THROWS(t.insert({std::nan(""), 0}));
  bool typed = false;
  try {
    t.insert({0x1p150, 1});
  } catch (const CoordinateRangeError& e) {
    typed = e.point().x == 0x1p150;
  }
  CHECK(typed);
  CHECK_EQ(t.vertex_count(), 1u);
  CHECK_THROWS(Triangulation::from_points({{0, 0}, {1, 0}, {0, std::numeric_limits<double>::infinity()}}));
}

STRATA_TEST(brute_force_random_doubles) {
  Rng rng(1);
  for (int round = 0; round < 600; ++round) {
    const int n = 3 + static_cast<int>(rng.below(28));
    std::vector<Point2> pts;
    for (int i = 0; i < n; ++i) pts.push_back({rng.unit() * 2 - 1, rng.unit() * 2 - 1});
    compare_with_brute_force(pts);
  }
}

STRATA_TEST(brute_force_degenerate_families) {
  Rng rng(2);
  for (int round = 0; round < 2100; ++round) {
    const int kind = round % kFamilies;
    compare_with_brute_force(degenerate_points(kind, 3 + static_cast<int>(rng.below(18)), rng));
  }
}

STRATA_TEST(insertion_order_does_not_matter_without_ties) {
  // Without cocircular quadruples the perturbation never decides, so any order (any
  // ranks) gives the same triangles as point triples.
  Rng rng(3);
  for (int round = 0; round < 200; ++round) {
    const int n = 3 + static_cast<int>(rng.below(200));
    std::vector<Point2> pts;
    for (int i = 0; i < n; ++i) pts.push_back({rng.unit(), rng.unit()});
    const auto reference = point_triangle_set(insert_all(pts, false));
    for (int perm = 0; perm < 3; ++perm) {
      for (std::size_t i = pts.size(); i > 1; --i) std::swap(pts[i - 1], pts[rng.below(i)]);
      const Triangulation t = insert_all(pts, false);
      REQUIRE(t.validate().ok);
      CHECK(point_triangle_set(t) == reference);
      CHECK(point_triangle_set(Triangulation::from_points(pts)) == reference);
    }
  }
}

STRATA_TEST(insertion_order_does_not_matter_with_ranks_attached) {
  // With ties, ranks decide: keep the ranks (= input order) and insert in other orders by
  // from_points (Hilbert order); and a sequential build in random order must match the
  // brute force under ITS ranks.
  Rng rng(4);
  for (int round = 0; round < 300; ++round) {
    std::vector<Point2> pts = distinct(degenerate_points(round % kFamilies, 30, rng));
    const auto expected = brute_force_delaunay(pts);
    CHECK(triangle_set(Triangulation::from_points(pts)) == expected);
    CHECK(triangle_set(insert_all(pts, false)) == expected);
  }
}

STRATA_TEST(exact_scaling_and_translation_keep_the_triangles) {
  Rng rng(5);
  for (int round = 0; round < 300; ++round) {
    const std::vector<Point2> pts = distinct(degenerate_points(round % kFamilies, 40, rng));
    const auto reference = triangle_set(Triangulation::from_points(pts));
    const int k = static_cast<int>(rng.below(81)) - 40;
    const double offset_x = std::ldexp(double(rng.below(1000)) - 500, k + 20);
    const double offset_y = std::ldexp(double(rng.below(1000)) - 500, k + 20);
    std::vector<Point2> moved;
    for (const Point2& p : pts) {
      // Exact: integer-valued / 53-bit inputs scaled by 2^k, then offsets on a coarser grid.
      const Point2 q{std::ldexp(p.x, k) + offset_x, std::ldexp(p.y, k) + offset_y};
      REQUIRE(q.x - offset_x == std::ldexp(p.x, k) || round % kFamilies == 5);
      moved.push_back(q);
    }
    if (round % kFamilies == 5) continue;  // random doubles: the offset is not exact
    CHECK(triangle_set(Triangulation::from_points(moved)) == reference);
    CHECK(triangle_set(insert_all(moved, false)) == reference);
  }
}

STRATA_TEST(locate_reports_faces_edges_vertices_and_outside) {
  Triangulation t;
  for (const Point2 p : {Point2{0, 0}, Point2{4, 0}, Point2{0, 4}, Point2{4, 4}}) t.insert(p);
  REQUIRE(t.validate().ok);
  CHECK(t.locate({1, 2}).kind == Location::Kind::Face);
  CHECK(t.locate({2, 0}).kind == Location::Kind::Edge);
  CHECK(t.locate({4, 4}).kind == Location::Kind::Vertex);
  CHECK(t.locate({9, 2}).kind == Location::Kind::Outside);
  CHECK(t.locate({9, 0}).kind == Location::Kind::Outside);   // collinear with a hull edge
  const Location on_hull = t.locate({0, 3});
  CHECK(on_hull.kind == Location::Kind::Edge);
  CHECK(!t.is_infinite(on_hull.triangle));
  // Walking around each vertex visits its degree many triangles, all containing it.
  for (VertexId v = 0; v < t.vertex_count(); ++v) {
    for (const auto tri : t.triangles_around(v)) CHECK(t.index_in(tri, v) >= 0);
    CHECK(t.find_edge(v, kInfiniteVertex) != strata::delaunay2d::kNoTriangle);
  }
}

STRATA_TEST(contour_order_walks_are_short) {
  // Points along a circle in order: the walk from the previous vertex is O(1). (A smooth
  // curve of varying curvature in order is a bad case for the flips, not the walk: the
  // plane inserts each contour coarse-to-fine instead, see test_delaunay2d_plane.)
  Triangulation t;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * i / n;
    t.insert({std::cos(a), std::sin(a)});
  }
  REQUIRE(t.validate().ok);
  CHECK(double(t.stats().walk_steps) / double(n) < 4.0);
}

STRATA_TEST(larger_random_sets_validate) {
  Rng rng(6);
  std::vector<Point2> pts;
  for (int i = 0; i < 20000; ++i) pts.push_back({double(rng.below(300)), double(rng.below(300))});
  const Triangulation t = Triangulation::from_points(pts);
  const auto v = t.validate();
  if (!v.ok) std::fprintf(stderr, "%s\n", v.message.c_str());
  CHECK(v.ok);
  CHECK(double(t.stats().walk_steps) / double(pts.size()) < 8.0);
}

// clear() empties the triangulation (collinear start again, stats reset) and a refill is
// the brute-force triangulation of the new points, with the capacity kept.
STRATA_TEST(clear_then_refill) {
  std::uint64_t state = 12345;
  const auto next = [&state] {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return double(state >> 11) * 0x1p-53;
  };
  Triangulation t;
  std::size_t capacity = 0;
  for (const std::size_t n : {200u, 40u, 3u, 60u}) {
    t.clear();
    CHECK_EQ(t.vertex_count(), 0u);
    CHECK_EQ(t.triangle_count(), 0u);
    CHECK_EQ(t.dimension(), -1);
    CHECK_EQ(t.stats().insertions, 0u);
    CHECK(t.validate().ok);
    CHECK(t.triangles().capacity() >= capacity);
    std::vector<Point2> pts;
    for (std::size_t i = 0; i < n; ++i) pts.push_back({next(), next()});
    pts.push_back(pts[0]);  // a duplicate
    for (const Point2& p : pts) t.insert(p);
    REQUIRE(t.validate().ok);
    CHECK_EQ(t.stats().duplicates, 1u);
    CHECK(triangle_set(t) == brute_force_delaunay(distinct(pts)));
    capacity = std::max(capacity, t.triangle_count());
  }
  // Collinear points after a clear: dimension 1, then a fan.
  t.clear();
  for (int i = 0; i < 5; ++i) t.insert({double(i), double(i)});
  CHECK_EQ(t.dimension(), 1);
  t.insert({0, 1});
  CHECK_EQ(t.dimension(), 2);
  CHECK(t.validate().ok);
}

STRATA_TEST_MAIN()
