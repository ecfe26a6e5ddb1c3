// Checks the test oracle itself (tests/support/bigint + exact_eval) before anything is
// compared with it: BigInt against 64-bit arithmetic, the evaluator against brute-force
// formulas on small integers, its symbolic perturbation against the same determinants
// with a real, tiny eps = 2^-s, and its sign conventions against the header's geometric
// meaning (inside/outside, below/above). Counts scale as in predicate_cases.hpp.
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "bigint.hpp"
#include "check.hpp"
#include "exact_eval.hpp"
#include "predicate_cases.hpp"

using strata::geom::Point2;
using strata::geom::Point3;
using strata::geom::Rank;
using strata::test::BigInt;
namespace ex = strata::test::exact;

namespace {

std::mt19937_64& rng() {
  static std::mt19937_64 g(20261213);
  return g;
}
std::int64_t small(std::int64_t bound) {  // uniform in [-bound, bound]
  return static_cast<std::int64_t>(rng()() % static_cast<std::uint64_t>(2 * bound + 1)) - bound;
}
int sgn(std::int64_t v) { return (v > 0) - (v < 0); }

// Leibniz determinant over BigInt (n <= 5): 120 signed products, no shared code with the
// evaluator's Laplace expansion.
BigInt leibniz(const std::vector<std::vector<BigInt>>& m) {
  const int n = static_cast<int>(m.size());
  std::vector<int> perm(n);
  for (int i = 0; i < n; ++i) perm[i] = i;
  BigInt sum;
  // Heap-free enumeration: next_permutation over sorted start, parity by inversions.
  do {
    int inversions = 0;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) inversions += perm[i] > perm[j];
    BigInt term(1);
    for (int i = 0; i < n; ++i) term = term * m[i][perm[i]];
    sum = (inversions % 2 == 0) ? sum + term : sum - term;
  } while (std::next_permutation(perm.begin(), perm.end()));
  return sum;
}

BigInt big(std::int64_t v) { return BigInt(v); }
BigInt pow2(int k) { return BigInt::from_shifted(1, k, false); }

}  // namespace

STRATA_TEST(bigint_matches_int64) {
  for (std::size_t i = 0, n = strata::test::cases::count(200000); i < n; ++i) {
    const std::int64_t a = small(1 << 30), b = small(1 << 30), c = small(1 << 30);
    CHECK(BigInt(a) * BigInt(b) + BigInt(c) == BigInt(a * b + c));
    CHECK(BigInt(a) - BigInt(b) == BigInt(a - b));
    CHECK_EQ(compare(BigInt(a), BigInt(b)), sgn(a - b));
    CHECK_EQ((BigInt(a) * BigInt(b)).sign(), sgn(a) * sgn(b));
  }
  CHECK(BigInt(INT64_MIN) + BigInt(1) == BigInt(INT64_MIN + 1));
  CHECK_EQ(BigInt(INT64_MIN).to_hex(), std::string("-0x8000000000000000"));
  CHECK_EQ(pow2(100).to_hex(), std::string("0x10000000000000000000000000"));
  CHECK_EQ(pow2(100).bit_length(), 101);
  CHECK_THROWS(pow2(2000) * pow2(1000));
}

STRATA_TEST(bigint_ring_identities_on_large_values) {
  auto random_big = [] {
    BigInt r;
    const int parts = 1 + static_cast<int>(rng()() % 12);
    for (int i = 0; i < parts; ++i)
      r = r * pow2(60) + BigInt(static_cast<std::int64_t>(rng()() >> 4) - (1LL << 59));
    return r;
  };
  for (std::size_t i = 0, n = strata::test::cases::count(20000); i < n; ++i) {
    const BigInt a = random_big(), b = random_big(), c = random_big();
    CHECK((a + b) * c == a * c + b * c);
    CHECK((a - b) * (a + b) == a * a - b * b);
    CHECK(a * (b * c) == (a * b) * c);
    CHECK((a - a).is_zero());
    CHECK_EQ(compare(a * a + b * b, BigInt(0)) >= 0, true);
  }
}

STRATA_TEST(sign_conventions_match_the_header) {
  // orient2d: counter-clockwise is positive.
  CHECK_EQ(ex::orient2d({0, 0}, {1, 0}, {0, 1}), 1);
  CHECK_EQ(ex::orient2d({0, 0}, {0, 1}, {1, 0}), -1);
  CHECK_EQ(ex::orient2d({0, 0}, {1, 1}, {3, 3}), 0);
  // incircle: inside the CCW circle is positive, flips with orientation.
  CHECK_EQ(ex::incircle({1, 0}, {0, 1}, {-1, 0}, {0.5, 0}), 1);
  CHECK_EQ(ex::incircle({1, 0}, {0, 1}, {-1, 0}, {2, 0}), -1);
  CHECK_EQ(ex::incircle({1, 0}, {0, 1}, {-1, 0}, {0, -1}), 0);
  CHECK_EQ(ex::incircle({0, 1}, {1, 0}, {-1, 0}, {0.5, 0}), -1);
  // orient3d: d below the CCW-from-above triangle is positive.
  CHECK_EQ(ex::orient3d({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, -1}), 1);
  CHECK_EQ(ex::orient3d({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}), -1);
  CHECK_EQ(ex::orient3d({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {7, -3, 0}), 0);
  // insphere: inside is positive for a positive tetrahedron.
  const Point3 t[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, -1}};
  CHECK_EQ(ex::insphere(t[0], t[1], t[2], t[3], {0.25, 0.25, -0.25}), 1);
  CHECK_EQ(ex::insphere(t[0], t[1], t[2], t[3], {5, 5, 5}), -1);
  CHECK_EQ(ex::insphere(t[0], t[1], t[2], t[3], {1, 1, 0}), 0);  // (0.5,0.5,-0.5) centre
  CHECK_EQ(ex::insphere(t[1], t[0], t[2], t[3], {0.25, 0.25, -0.25}), -1);
  // cross_of_differences: turning from ab to cd counter-clockwise is positive.
  CHECK_EQ(ex::cross_of_differences({0, 0}, {1, 0}, {5, 5}, {5, 6}), 1);
  CHECK_EQ(ex::cross_of_differences({0, 0}, {1, 0}, {5, 6}, {5, 5}), -1);
  CHECK_EQ(ex::cross_of_differences({0, 0}, {1, 0}, {5, 5}, {7, 5}), 0);
  // nearer_to_circumcenter: circumcentre of this triangle is the origin.
  CHECK_EQ(ex::nearer_to_circumcenter_sos({1, 0}, 0, {0, 1}, 1, {-1, 0}, 2, {0.1, 0}, 3, {0.5, 0}, 4), 1);
  CHECK_EQ(ex::nearer_to_circumcenter_sos({0, 1}, 1, {1, 0}, 0, {-1, 0}, 2, {0.5, 0}, 4, {0.1, 0}, 3), -1);
  CHECK_EQ(ex::nearer_to_circumcenter_sos({0, 0}, 0, {1, 1}, 1, {2, 2}, 2, {0.5, 0}, 4, {0.1, 0}, 3), 0);
  // crossing: bisector of (-1,0)(1,0) is x = 0, of (0,-1)(0,3) is y = 1: X = (0, 1), and
  // |X - a|^2 = 2. e = (0, 5) is outside that circle, e = (0, 0.5) inside.
  CHECK_EQ(ex::crossing_excludes_sos({-1, 0}, 0, {1, 0}, 1, {0, -1}, 2, {0, 3}, 3, {0, 5}, 4), 1);
  CHECK_EQ(ex::crossing_excludes_sos({-1, 0}, 0, {1, 0}, 1, {0, -1}, 2, {0, 3}, 3, {0, 0.5}, 4), -1);
  CHECK_EQ(ex::crossing_excludes_sos({-1, 0}, 0, {1, 0}, 1, {0, -1}, 2, {1, -1}, 3, {0, 5}, 4), 0);
}

STRATA_TEST(unperturbed_evaluator_matches_int64_brute_force) {
  // Coordinates in [-512, 512]: every formula below is exact in int64.
  for (std::size_t it = 0, n = strata::test::cases::count(20000); it < n; ++it) {
    const int bound = (it % 3 == 0) ? 3 : 512;  // tiny grids give many exact zeros
    std::int64_t q[15];
    for (auto& v : q) v = small(bound);
    const Point2 a{double(q[0]), double(q[1])}, b{double(q[2]), double(q[3])},
        c{double(q[4]), double(q[5])}, d{double(q[6]), double(q[7])};
    const std::int64_t o2 = (q[2] - q[0]) * (q[5] - q[1]) - (q[3] - q[1]) * (q[4] - q[0]);
    CHECK_EQ(ex::orient2d(a, b, c), sgn(o2));
    const std::int64_t cr = (q[2] - q[0]) * (q[7] - q[5]) - (q[3] - q[1]) * (q[6] - q[4]);
    CHECK_EQ(ex::cross_of_differences(a, b, c, d), sgn(cr));
    // incircle translated to d (Shewchuk's form).
    std::int64_t m[3][3];
    for (int i = 0; i < 3; ++i) {
      const std::int64_t x = q[2 * i] - q[6], y = q[2 * i + 1] - q[7];
      m[i][0] = x;
      m[i][1] = y;
      m[i][2] = x * x + y * y;
    }
    const std::int64_t ic = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                            m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                            m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    CHECK_EQ(ex::incircle(a, b, c, d), sgn(ic));
    // orient3d = det[a-d; b-d; c-d]; insphere as det of rows (p-e, |p-e|^2).
    Point3 p[5];
    for (int i = 0; i < 5; ++i) p[i] = {double(q[3 * i]), double(q[3 * i + 1]), double(q[3 * i + 2])};
    std::int64_t r[3][3];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) r[i][k] = q[3 * i + k] - q[9 + k];
    const std::int64_t o3 = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) -
                            r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) +
                            r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
    CHECK_EQ(ex::orient3d(p[0], p[1], p[2], p[3]), sgn(o3));
    std::vector<std::vector<BigInt>> s(4, std::vector<BigInt>(4));
    for (int i = 0; i < 4; ++i) {
      std::int64_t l = 0;
      for (int k = 0; k < 3; ++k) {
        const std::int64_t t = q[3 * i + k] - q[12 + k];
        s[i][k] = big(t);
        l += t * t;
      }
      s[i][3] = big(l);
    }
    CHECK_EQ(ex::insphere(p[0], p[1], p[2], p[3], p[4]), leibniz(s).sign());
  }
}

STRATA_TEST(evaluator_is_invariant_under_power_of_two_scaling_and_dyadic_shift) {
  // Scaling all coordinates by 2^k and translating by a common dyadic offset that keeps
  // them exact never changes a sign; this exercises the common-exponent conversion.
  for (std::size_t it = 0, n = strata::test::cases::count(20000); it < n; ++it) {
    std::int64_t q[15];
    for (auto& v : q) v = small(it % 2 ? 4 : 1000);
    const int k = static_cast<int>(rng()() % 280) - 140;
    const double off = std::ldexp(static_cast<double>(small(1 << 20)), k + 12);
    auto s = [&](std::int64_t v) { return std::ldexp(static_cast<double>(v), k) + off; };
    auto u = [&](std::int64_t v) { return static_cast<double>(v); };
    const Point2 a{u(q[0]), u(q[1])}, b{u(q[2]), u(q[3])}, c{u(q[4]), u(q[5])}, d{u(q[6]), u(q[7])};
    const Point2 A{s(q[0]), s(q[1])}, B{s(q[2]), s(q[3])}, C{s(q[4]), s(q[5])}, D{s(q[6]), s(q[7])};
    CHECK_EQ(ex::orient2d(A, B, C), ex::orient2d(a, b, c));
    CHECK_EQ(ex::incircle(A, B, C, D), ex::incircle(a, b, c, d));
    CHECK_EQ(ex::cross_of_differences(A, B, C, D), ex::cross_of_differences(a, b, c, d));
    Point3 p[5], P[5];
    for (int i = 0; i < 5; ++i) {
      p[i] = {u(q[3 * i]), u(q[3 * i + 1]), u(q[3 * i + 2])};
      P[i] = {s(q[3 * i]), s(q[3 * i + 1]), s(q[3 * i + 2])};
    }
    CHECK_EQ(ex::orient3d(P[0], P[1], P[2], P[3]), ex::orient3d(p[0], p[1], p[2], p[3]));
    CHECK_EQ(ex::insphere(P[0], P[1], P[2], P[3], P[4]), ex::insphere(p[0], p[1], p[2], p[3], p[4]));
    const Rank r[5] = {3, 0, 4, 1, 2};
    CHECK_EQ(ex::incircle_sos(A, r[0], B, r[1], C, r[2], D, r[3]),
             ex::incircle_sos(a, r[0], b, r[1], c, r[2], d, r[3]));
    CHECK_EQ(ex::nearer_to_circumcenter_sos(A, r[0], B, r[1], C, r[2], D, r[3], {s(q[8]), s(q[9])}, r[4]),
             ex::nearer_to_circumcenter_sos(a, r[0], b, r[1], c, r[2], d, r[3], {u(q[8]), u(q[9])}, r[4]));
    CHECK_EQ(ex::crossing_excludes_sos(A, r[0], B, r[1], C, r[2], D, r[3], {s(q[8]), s(q[9])}, r[4]),
             ex::crossing_excludes_sos(a, r[0], b, r[1], c, r[2], d, r[3], {u(q[8]), u(q[9])}, r[4]));
  }
}

namespace {

// The lifted determinant with a real perturbation: h = |p|^2 + 2^-(s (rank+1)), scaled by
// 2^(s (kRanks+1)) to stay integral. With coordinates in a tiny grid every cofactor is far
// below 2^s, so the first non-zero term of the eps expansion dominates all later ones and
// this numeric sign equals the symbolic one.
constexpr int kShift = 48;
constexpr int kRanks = 5;

BigInt numeric_lift(std::int64_t sq, Rank rank) {
  return big(sq) * pow2(kShift * (kRanks + 1)) + pow2(kShift * (kRanks - static_cast<int>(rank)));
}

int numeric_incircle_sos(const std::int64_t (&q)[10], const Rank* r, const int* idx) {
  std::vector<std::vector<BigInt>> m(4, std::vector<BigInt>(4));
  for (int i = 0; i < 4; ++i) {
    const std::int64_t x = q[2 * idx[i]], y = q[2 * idx[i] + 1];
    m[i] = {big(x), big(y), numeric_lift(x * x + y * y, r[idx[i]]), big(1)};
  }
  return leibniz(m).sign();
}

int numeric_insphere_sos(const std::int64_t (&q)[15], const Rank* r) {
  std::vector<std::vector<BigInt>> m(5, std::vector<BigInt>(5));
  for (int i = 0; i < 5; ++i) {
    const std::int64_t x = q[3 * i], y = q[3 * i + 1], z = q[3 * i + 2];
    m[i] = {big(x), big(y), big(z), numeric_lift(x * x + y * y + z * z, r[i]), big(1)};
  }
  return leibniz(m).sign();
}

}  // namespace

STRATA_TEST(symbolic_perturbation_matches_a_real_tiny_eps) {
  for (std::size_t it = 0, n = strata::test::cases::count(6000); it < n; ++it) {
    Rank r[5] = {0, 1, 2, 3, 4};
    std::shuffle(r, r + 5, rng());
    std::int64_t q2[10];
    for (auto& v : q2) v = small(2);
    Point2 p2[5];
    for (int i = 0; i < 5; ++i) p2[i] = {double(q2[2 * i]), double(q2[2 * i + 1])};
    const int idx[4] = {0, 1, 2, 3};
    CHECK_EQ(ex::incircle_sos(p2[0], r[0], p2[1], r[1], p2[2], r[2], p2[3], r[3]),
             numeric_incircle_sos(q2, r, idx));
    std::int64_t q3[15];
    for (auto& v : q3) v = small(2);
    Point3 p3[5];
    for (int i = 0; i < 5; ++i) p3[i] = {double(q3[3 * i]), double(q3[3 * i + 1]), double(q3[3 * i + 2])};
    CHECK_EQ(ex::insphere_sos(p3[0], r[0], p3[1], r[1], p3[2], r[2], p3[3], r[3], p3[4], r[4]),
             numeric_insphere_sos(q3, r));

    // nearer_to_circumcenter by the header's formula: sign of (D(abcv) - D(abcw)) *
    // orient2d(abc), both determinants with the real eps.
    const int iv[4] = {0, 1, 2, 3}, iw[4] = {0, 1, 2, 4};
    std::vector<std::vector<BigInt>> mv(4, std::vector<BigInt>(4)), mw = mv;
    for (int i = 0; i < 4; ++i) {
      for (int pass = 0; pass < 2; ++pass) {
        const int j = pass == 0 ? iv[i] : iw[i];
        const std::int64_t x = q2[2 * j], y = q2[2 * j + 1];
        (pass == 0 ? mv : mw)[i] = {big(x), big(y), numeric_lift(x * x + y * y, r[j]), big(1)};
      }
    }
    const int o = ex::orient2d(p2[0], p2[1], p2[2]);
    const int want = (leibniz(mv) - leibniz(mw)).sign() * o;
    CHECK_EQ(ex::nearer_to_circumcenter_sos(p2[0], r[0], p2[1], r[1], p2[2], r[2], p2[3], r[3],
                                            p2[4], r[4]),
             want);

    // crossing_excludes by the 3D picture: a, b, e at z = 0 and c, d at z = 1; e is
    // excluded iff it is outside the perturbed sphere through a, b, c, d.
    std::int64_t q5[15] = {q2[0], q2[1], 0, q2[2], q2[3], 0, q2[4], q2[5], 1,
                           q2[6], q2[7], 1, q2[8], q2[9], 0};
    Point3 t[5];
    for (int i = 0; i < 5; ++i) t[i] = {double(q5[3 * i]), double(q5[3 * i + 1]), double(q5[3 * i + 2])};
    const int o3 = ex::orient3d(t[0], t[1], t[2], t[3]);
    CHECK_EQ(ex::crossing_excludes_sos(p2[0], r[0], p2[1], r[1], p2[2], r[2], p2[3], r[3], p2[4], r[4]),
             -numeric_insphere_sos(q5, r) * o3);
  }
}

STRATA_TEST_MAIN()
