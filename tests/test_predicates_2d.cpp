// Differential test of the exact 2D predicates (orient2d, incircle, cross_of_differences)
// against the independent BigInt evaluator (tests/support/exact_eval). Zero mismatches
// allowed. Full counts (>= 10^6 cases per predicate) run in Release; see
// predicate_cases.hpp for the reduced Debug counts and STRATA_PREDICATE_CASES.
#include <cmath>

#include "check.hpp"
#include "exact_eval.hpp"
#include "predicate_cases.hpp"
#include "strata/geom/predicates.hpp"

namespace geom = strata::geom;
namespace ex = strata::test::exact;
namespace cs = strata::test::cases;
using geom::Point2;

namespace {

constexpr std::size_t kPerFamily = 101000;  // x 10 families, + the grids below

// The classic example of a naive orient2d failing (Kettner et al.): p on a 256 x 256
// grid of steps 2^-53 around (0.5, 0.5), q = (12, 12), r = (24, 24). `step` selects the
// grid spacing (2^-53 is one ulp of 0.5). Calls f(p) for each grid point (a 64 x 64
// corner of the grid in reduced-count builds).
template <class F>
void classic_grid(double step, F&& f) {
  const int n = cs::scale() >= 1.0 ? 256 : 64;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) f(Point2{0.5 + i * step, 0.5 + j * step});
}

}  // namespace

STRATA_TEST(orient2d_matches_exact_evaluator) {
  cs::Tally tally("orient2d");
  cs::Gen gen(1);
  Point2 p[3];
  for (int f = 0; f < static_cast<int>(cs::Family2::kCount); ++f) {
    const auto fam = static_cast<cs::Family2>(f);
    for (std::size_t i = 0, n = cs::count(kPerFamily); i < n; ++i) {
      gen.make(fam, p, 3);
      tally.check(geom::orient2d(p[0], p[1], p[2]), ex::orient2d(p[0], p[1], p[2]),
                  [&] { return std::string(cs::name(fam)) + ": " + cs::hex(p, 3); });
    }
  }
  const Point2 q{12, 12}, r{24, 24};
  const std::size_t grids = cs::scale() >= 1.0 ? 2 : 1;
  for (std::size_t g = 0; g < grids; ++g) {
    classic_grid(g == 0 ? 0x1p-53 : 0x1p-50, [&](const Point2& a) {
      // a in each argument position, both orientations of q r.
      const Point2 t[6][3] = {{a, q, r}, {q, r, a}, {r, a, q}, {a, r, q}, {r, q, a}, {q, a, r}};
      for (const auto& s : t)
        tally.check(geom::orient2d(s[0], s[1], s[2]), ex::orient2d(s[0], s[1], s[2]),
                    [&] { return "classic grid: " + cs::hex(s, 3); });
    });
  }
  tally.summary();
  CHECK_EQ(tally.mismatches(), 0u);
}

STRATA_TEST(incircle_matches_exact_evaluator) {
  cs::Tally tally("incircle");
  cs::Gen gen(2);
  Point2 p[4];
  for (int f = 0; f < static_cast<int>(cs::Family2::kCount); ++f) {
    const auto fam = static_cast<cs::Family2>(f);
    for (std::size_t i = 0, n = cs::count(kPerFamily); i < n; ++i) {
      gen.make(fam, p, 4);
      tally.check(geom::incircle(p[0], p[1], p[2], p[3]), ex::incircle(p[0], p[1], p[2], p[3]),
                  [&] { return std::string(cs::name(fam)) + ": " + cs::hex(p, 4); });
    }
  }
  // d on the grid around (0.5, 0.5), a corner of the square (0.5, 0.5) (23.5, 23.5):
  // exactly cocircular at the grid origin, within ulps of the circle near it.
  const Point2 a{23.5, 0.5}, b{23.5, 23.5}, c{0.5, 23.5};
  classic_grid(0x1p-53, [&](const Point2& d) {
    const Point2 t[3][4] = {{a, b, c, d}, {d, a, b, c}, {b, d, c, a}};
    for (const auto& s : t)
      tally.check(geom::incircle(s[0], s[1], s[2], s[3]), ex::incircle(s[0], s[1], s[2], s[3]),
                  [&] { return "square grid: " + cs::hex(s, 4); });
  });
  tally.summary();
  CHECK_EQ(tally.mismatches(), 0u);
}

STRATA_TEST(cross_of_differences_matches_exact_evaluator) {
  cs::Tally tally("cross_of_differences");
  cs::Gen gen(3);
  Point2 p[4];
  for (int f = 0; f < static_cast<int>(cs::Family2::kCount); ++f) {
    const auto fam = static_cast<cs::Family2>(f);
    for (std::size_t i = 0, n = cs::count(kPerFamily); i < n; ++i) {
      gen.make(fam, p, 4);
      // Near-line families make p[0..3] nearly collinear: differences nearly parallel.
      tally.check(geom::cross_of_differences(p[0], p[1], p[2], p[3]),
                  ex::cross_of_differences(p[0], p[1], p[2], p[3]),
                  [&] { return std::string(cs::name(fam)) + ": " + cs::hex(p, 4); });
    }
  }
  const Point2 q{12, 12}, c{1, 1}, d{25, 25};
  classic_grid(0x1p-53, [&](const Point2& a) {
    const Point2 t[3][4] = {{a, q, c, d}, {c, d, a, q}, {q, a, d, c}};
    for (const auto& s : t)
      tally.check(geom::cross_of_differences(s[0], s[1], s[2], s[3]),
                  ex::cross_of_differences(s[0], s[1], s[2], s[3]),
                  [&] { return "classic grid: " + cs::hex(s, 4); });
  });
  tally.summary();
  CHECK_EQ(tally.mismatches(), 0u);
}

STRATA_TEST(exactness_range_extremes) {
  // Coordinates at the documented limits, 2^-150 and just below 2^150, in every
  // combination of a small pattern: products of degree up to 4 at both extremes.
  cs::Tally tally("2d range extremes");
  const double lo = geom::kMinMagnitude, hi = std::nextafter(geom::kMaxMagnitude, 0.0);
  const double vals[] = {0.0, lo, -lo, hi, -hi, 1.0, std::nextafter(lo, 1.0), 3 * lo, hi / 3};
  cs::Gen gen(4);
  for (std::size_t i = 0, n = cs::count(200000); i < n; ++i) {
    Point2 p[4];
    for (auto& q : p) q = {vals[gen.range(0, 8)], vals[gen.range(0, 8)]};
    auto d = [&] { return cs::hex(p, 4); };
    tally.check(geom::orient2d(p[0], p[1], p[2]), ex::orient2d(p[0], p[1], p[2]), d);
    tally.check(geom::incircle(p[0], p[1], p[2], p[3]), ex::incircle(p[0], p[1], p[2], p[3]), d);
    tally.check(geom::cross_of_differences(p[0], p[1], p[2], p[3]),
                ex::cross_of_differences(p[0], p[1], p[2], p[3]), d);
  }
  tally.summary();
  CHECK_EQ(tally.mismatches(), 0u);
}

STRATA_TEST_MAIN()
