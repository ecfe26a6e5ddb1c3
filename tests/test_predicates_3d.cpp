// Differential test of orient3d (and of orient3d and insphere at the limits of the
// exactness range) against the independent BigInt evaluator (tests/support/exact_eval).
// Zero mismatches allowed. Full counts (>= 10^6 cases per predicate) run in Release; see
// predicate_cases.hpp.
#include <cmath>

#include "check.hpp"
#include "exact_eval.hpp"
#include "predicate_cases.hpp"
#include "strata/geom/predicates.hpp"

namespace geom = strata::geom;
namespace ex = strata::test::exact;
namespace cs = strata::test::cases;
using geom::Point3;

namespace {
constexpr std::size_t kPerFamily = 101000;  // x 10 families, + the grids below
}

STRATA_TEST(orient3d_matches_exact_evaluator) {
  cs::Tally tally("orient3d");
  cs::Gen gen(11);
  Point3 p[4];
  for (int f = 0; f < static_cast<int>(cs::Family3::kCount); ++f) {
    const auto fam = static_cast<cs::Family3>(f);
    for (std::size_t i = 0, n = cs::count(kPerFamily); i < n; ++i) {
      gen.make(fam, p, 4);
      tally.check(geom::orient3d(p[0], p[1], p[2], p[3]), ex::orient3d(p[0], p[1], p[2], p[3]),
                  [&] { return std::string(cs::name(fam)) + ": " + cs::hex(p, 4); });
    }
  }
  // The 3D analogue of the classic grid: a near (0.5, 0.5, 0.5) on the line x = y = z,
  // which lies in the plane of b, c, d.
  const Point3 b{12, 12, 12}, c{24, 24, 24}, d{0, 0, 1};
  const int grid = cs::scale() >= 1.0 ? 256 : 64;
  for (int i = 0; i < grid; ++i)
    for (int j = 0; j < grid; ++j) {
      const Point3 a{0.5 + i * 0x1p-53, 0.5 + j * 0x1p-53, 0.5};
      const Point3 t[2][4] = {{a, b, c, d}, {b, d, a, c}};
      for (const auto& s : t)
        tally.check(geom::orient3d(s[0], s[1], s[2], s[3]), ex::orient3d(s[0], s[1], s[2], s[3]),
                    [&] { return "grid: " + cs::hex(s, 4); });
    }
  tally.summary();
  CHECK_EQ(tally.mismatches(), 0u);
}

// Three or four points at one height (a section: the case orient3d answers by a
// factored formula), with the odd point in each position, on grids where orient2d of the
// three is often exactly 0, at heights that are close, far and at the range's limits.
STRATA_TEST(orient3d_three_points_at_one_height) {
  cs::Tally tally("orient3d three at one height");
  cs::Gen gen(17);
  const double heights[] = {0.0, 1.0, -2.5, 0x1p-100, 1.0 + 0x1p-52, 1e10, -3.0, geom::kMinMagnitude};
  const double coords[] = {0.0, 0.5, 1.0, 1.5, 2.0, -1.0, 3.0, 1e-3, 0x1p-60, 7.25};
  std::size_t zeros = 0;
  for (std::size_t i = 0, n = cs::count(200000); i < n; ++i) {
    const double h = heights[gen.range(0, 7)];
    const double other = gen.range(0, 4) == 0 ? h : heights[gen.range(0, 7)];
    const int odd = static_cast<int>(gen.range(0, 3));
    Point3 p[4];
    for (int k = 0; k < 4; ++k)
      p[k] = {coords[gen.range(0, 9)], coords[gen.range(0, 9)], k == odd ? other : h};
    const int want = ex::orient3d(p[0], p[1], p[2], p[3]);
    zeros += want == 0 ? 1 : 0;
    tally.check(geom::orient3d(p[0], p[1], p[2], p[3]), want, [&] { return cs::hex(p, 4); });
  }
  tally.summary();
  CHECK_EQ(tally.mismatches(), 0u);
  CHECK(zeros > 0);  // the degenerate answers were asked too
}

STRATA_TEST(exactness_range_extremes_3d) {
  cs::Tally tally("3d range extremes");
  const double lo = geom::kMinMagnitude, hi = std::nextafter(geom::kMaxMagnitude, 0.0);
  const double vals[] = {0.0, lo, -lo, hi, -hi, 1.0, std::nextafter(lo, 1.0), 3 * lo, hi / 3};
  cs::Gen gen(13);
  for (std::size_t i = 0, n = cs::count(100000); i < n; ++i) {
    Point3 p[5];
    for (auto& q : p) q = {vals[gen.range(0, 8)], vals[gen.range(0, 8)], vals[gen.range(0, 8)]};
    auto d = [&] { return cs::hex(p, 5); };
    tally.check(geom::orient3d(p[0], p[1], p[2], p[3]), ex::orient3d(p[0], p[1], p[2], p[3]), d);
    tally.check(geom::insphere(p[0], p[1], p[2], p[3], p[4]),
                ex::insphere(p[0], p[1], p[2], p[3], p[4]), d);
  }
  tally.summary();
  CHECK_EQ(tally.mismatches(), 0u);
}

STRATA_TEST_MAIN()
