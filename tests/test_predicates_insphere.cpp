// Differential test of insphere against the independent BigInt evaluator
// (tests/support/exact_eval). Zero mismatches allowed. Full counts (>= 10^6 cases) run in
// Release; see predicate_cases.hpp.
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

STRATA_TEST(insphere_matches_exact_evaluator) {
  cs::Tally tally("insphere");
  cs::Gen gen(12);
  Point3 p[5];
  for (int f = 0; f < static_cast<int>(cs::Family3::kCount); ++f) {
    const auto fam = static_cast<cs::Family3>(f);
    for (std::size_t i = 0, n = cs::count(kPerFamily); i < n; ++i) {
      gen.make(fam, p, 5);
      tally.check(geom::insphere(p[0], p[1], p[2], p[3], p[4]),
                  ex::insphere(p[0], p[1], p[2], p[3], p[4]),
                  [&] { return std::string(cs::name(fam)) + ": " + cs::hex(p, 5); });
    }
  }
  // e on a grid of ulps around (0.5, 0.5, 0.5), a vertex of the cube [0.5, 23.5]^3 whose
  // other four vertices below are cospherical with it.
  const Point3 a{23.5, 0.5, 0.5}, b{0.5, 23.5, 0.5}, c{0.5, 0.5, 23.5}, d{23.5, 23.5, 23.5};
  const int grid = cs::scale() >= 1.0 ? 128 : 32;
  for (int i = 0; i < grid; ++i)
    for (int j = 0; j < grid; ++j) {
      const Point3 e{0.5 + i * 0x1p-53, 0.5 + j * 0x1p-53, 0.5 + (i ^ j) * 0x1p-53};
      const Point3 t[2][5] = {{a, b, c, d, e}, {e, c, a, d, b}};
      for (const auto& s : t)
        tally.check(geom::insphere(s[0], s[1], s[2], s[3], s[4]),
                    ex::insphere(s[0], s[1], s[2], s[3], s[4]),
                    [&] { return "cube grid: " + cs::hex(s, 5); });
    }
  tally.summary();
  CHECK_EQ(tally.mismatches(), 0u);
}

STRATA_TEST_MAIN()
