// Hand-derived cases for each predicate, and agreement of the filter with the exact
// stage wherever the filter decides. (The differential tests against an independent
// big-integer evaluator are in test_predicates*.cpp.)
#include <cstdint>
#include <random>

#include "check.hpp"
#include "predicates_internal.hpp"
#include "strata/geom/predicates.hpp"

using namespace strata::geom;

STRATA_TEST(hand_derived_signs) {
  CHECK_EQ(orient2d({0, 0}, {1, 0}, {0, 1}), 1);
  CHECK_EQ(orient2d({0, 0}, {0, 1}, {1, 0}), -1);
  CHECK_EQ(orient2d({0, 0}, {1, 1}, {2, 2}), 0);
  CHECK_EQ(incircle({0, 0}, {1, 0}, {0, 1}, {0.5, 0.5}), 1);
  CHECK_EQ(incircle({0, 0}, {1, 0}, {0, 1}, {1, 1}), 0);
  CHECK_EQ(incircle({0, 0}, {1, 0}, {0, 1}, {2, 2}), -1);
  CHECK_EQ(orient3d({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, -1}), 1);
  CHECK_EQ(orient3d({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}), -1);
  // Unit sphere through these four; the origin is inside, (2,0,0) outside.
  const Point3 a{1, 0, 0}, b{0, 1, 0}, c{-1, 0, 0}, d{0, 0, 1};
  const int o = orient3d(a, b, c, d);
  CHECK(o != 0);
  CHECK_EQ(insphere(a, b, c, d, {0, 0, 0}) * o, 1);
  CHECK_EQ(insphere(a, b, c, d, {2, 0, 0}) * o, -1);
  CHECK_EQ(insphere(a, b, c, d, {0, -1, 0}), 0);
  CHECK_EQ(cross_of_differences({0, 0}, {1, 0}, {0, 0}, {0, 1}), 1);
  CHECK_EQ(cross_of_differences({0, 0}, {1, 0}, {5, 5}, {7, 5}), 0);
  // Circumcentre of (0,0),(1,0),(0,1) is (0.5,0.5).
  CHECK_EQ(nearer_to_circumcenter_sos({0, 0}, 0, {1, 0}, 1, {0, 1}, 2, {0.5, 0.5}, 3, {10, 10}, 4), 1);
  CHECK_EQ(nearer_to_circumcenter_sos({0, 0}, 0, {1, 0}, 1, {0, 1}, 2, {10, 10}, 3, {0.5, 0.5}, 4), -1);
  // Bisectors x = 0 (of (-1,0),(1,0)) and y = 0 (of (0,-1),(0,1)) cross at the origin,
  // at squared distance 1 from a; e = (0,2) is at 4, e = (0,0.5) at 0.25.
  CHECK_EQ(crossing_excludes_sos({-1, 0}, 0, {1, 0}, 1, {0, -1}, 2, {0, 1}, 3, {0, 2}, 4), 1);
  CHECK_EQ(crossing_excludes_sos({-1, 0}, 0, {1, 0}, 1, {0, -1}, 2, {0, 1}, 3, {0, 0.5}, 4), -1);
  CHECK_EQ(crossing_excludes_sos({-1, 0}, 0, {1, 0}, 1, {5, -1}, 2, {7, -1}, 3, {0, 2}, 4), 0);
}

STRATA_TEST(perturbed_ties_are_broken_and_antisymmetric) {
  // Four cocircular points: every ordering gives a non-zero answer, and swapping two
  // arguments flips it.
  const Point2 p[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k)
        for (int l = 0; l < 4; ++l) {
          if (i == j || i == k || i == l || j == k || j == l || k == l) continue;
          const int s = incircle_sos(p[i], i, p[j], j, p[k], k, p[l], l);
          CHECK(s != 0);
          CHECK_EQ(incircle_sos(p[j], j, p[i], i, p[k], k, p[l], l), -s);
          CHECK_EQ(incircle_sos(p[i], i, p[j], j, p[l], l, p[k], k), -s);
        }
}

STRATA_TEST(filter_agrees_with_exact) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto p2 = [&] { return Point2{u(rng), u(rng)}; };
  auto p3 = [&] { return Point3{u(rng), u(rng), u(rng)}; };
  auto grid2 = [&] { return Point2{double(int(rng() % 5)), double(int(rng() % 5))}; };
  for (int i = 0; i < 20000; ++i) {
    const bool grid = i % 2 == 1;
    const Point2 a = grid ? grid2() : p2(), b = grid ? grid2() : p2(), c = grid ? grid2() : p2(),
                 d = grid ? grid2() : p2(), e = grid ? grid2() : p2();
    int f = detail::orient2d_filter(a, b, c);
    if (f) CHECK_EQ(f, detail::orient2d_exact(a, b, c));
    f = detail::incircle_filter(a, b, c, d);
    if (f) CHECK_EQ(f, detail::incircle_exact(a, b, c, d));
    f = detail::cross_filter(a, b, c, d);
    if (f) CHECK_EQ(f, detail::cross_exact(a, b, c, d));
    f = detail::nearer_determinant_filter(a, b, c, d, e);
    if (f) CHECK_EQ(f, detail::nearer_determinant_exact(a, b, c, d, e));
    f = detail::crossing_determinant_filter(a, b, c, d, e);
    if (f) CHECK_EQ(f, detail::crossing_determinant_exact(a, b, c, d, e));
    const Point3 A = p3(), B = p3(), C = p3(), D = p3(), E = p3();
    f = detail::orient3d_filter(A, B, C, D);
    if (f) CHECK_EQ(f, detail::orient3d_exact(A, B, C, D));
    f = detail::insphere_filter(A, B, C, D, E);
    if (f) CHECK_EQ(f, detail::insphere_exact(A, B, C, D, E));
  }
}

// For a, b, c on plane z0 and v, w on plane z1: w is inside the sphere through a, b, c, v
// iff w is nearer than v to the circumcentre of abc (both perturbed the same way).
STRATA_TEST(cross_plane_predicates_match_insphere_sos) {
  std::mt19937_64 rng(777);
  int checked = 0;
  for (int i = 0; i < 20000; ++i) {
    auto g = [&] { return double(int(rng() % 4)); };
    const Point2 a{g(), g()}, b{g(), g()}, c{g(), g()}, v{g(), g()}, w{g(), g()};
    const Point2 d = w;
    if (orient2d(a, b, c) == 0 || v == w) continue;
    const Point3 A{a.x, a.y, 0}, B{b.x, b.y, 0}, C{c.x, c.y, 0}, V{v.x, v.y, 1}, W{w.x, w.y, 1};
    const Rank ra = 0, rb = 1, rc = 2, rv = (1ull << 32), rw = (1ull << 32) + 1;
    const int nearer = nearer_to_circumcenter_sos(a, ra, b, rb, c, rc, v, rv, w, rw);
    const int in = insphere_sos(A, ra, B, rb, C, rc, V, rv, W, rw) * orient3d(A, B, C, V);
    CHECK(nearer != 0);
    CHECK_EQ(nearer, -in);
    // crossing: a, b on plane 0 with e; c', d' on plane 1.
    const Point2 e = c;
    const Point2 cc = v;
    if (cross_of_differences(a, b, cc, d) == 0 || cc == d) continue;
    const Point3 E{e.x, e.y, 0}, CC{cc.x, cc.y, 1}, DD{d.x, d.y, 1};
    const int excl = crossing_excludes_sos(a, ra, b, rb, cc, rv, d, rw, e, rc);
    const int in2 = insphere_sos(A, ra, B, rb, CC, rv, DD, rw, E, rc) * orient3d(A, B, CC, DD);
    CHECK(excl != 0);
    CHECK_EQ(excl, -in2);
    ++checked;
  }
  CHECK(checked > 1000);
}

// Found by the independent verification: one site against itself, a point given twice,
// and coordinates outside the exact range (which must never give a wrong sign).
STRATA_TEST(same_site_twice_and_out_of_range) {
  const Point2 a{0, 0}, b{1, 0}, c{0, 1}, v{5, 5};
  CHECK_EQ(nearer_to_circumcenter_sos(a, 0, b, 1, c, 2, v, 7, v, 7), 0);
  CHECK_EQ(incircle_sos(a, 0, b, 1, c, 2, a, 0), 0);
  const Point3 A{0, 0, 0}, B{1, 0, 0}, C{0, 1, 0}, D{0, 0, 1};
  CHECK_EQ(insphere_sos(A, 0, B, 1, C, 2, D, 3, A, 0), 0);
  CHECK_EQ(crossing_excludes_sos({-1, 0}, 0, {1, 0}, 1, {0, -1}, 2, {0, 1}, 3, {-1, 0}, 0), 0);
  CHECK_THROWS(orient2d({0, 0}, {0x1p+700, 0}, {0, 0x1p+700}));
  CHECK_THROWS(orient2d({0, 0}, {0x1p-540, 0}, {0, 0x1p-540}));
  CHECK_THROWS(incircle({0x1p+300, 0}, {0, 0x1p+300}, {0x1p+299, 0x1p+299}, {0x1.8p+299, 0x1.8p+299}));
}

STRATA_TEST_MAIN()
