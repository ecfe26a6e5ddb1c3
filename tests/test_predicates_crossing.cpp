// crossing_excludes_sos: against the independent evaluator (which solves the crossing X
// of the perturbed bisectors of ab and cd by Cramer's rule, affine in the eps symbols,
// and compares pow_e(X) with pow_a(X) directly), and by the relations the header
// implies:
//
//  (1) Lifting to two planes. With A, B, E at z = z1 and C, D at z = z2 the sphere through
//      A, B, C, D is centred above X, and E is outside it iff pow_e(X) > pow_a(X):
//          crossing(a,b,c,d,e) = -insphere_sos(A,B,C,D,E) * orient3d(A,B,C,D).
//  (2) Invariant under a <-> b and c <-> d; zero iff ab is parallel to cd.
//  (3) Along the perturbed bisector of ab, pow_e - pow_a and pow_c - pow_d are affine and
//      vanish at the circumcentre Y of abe and at X respectively. Comparing their slopes
//      (signs orient2d(a,b,e) and -cross(a,b,c,d) along the direction perp(b - a)) gives,
//      when orient2d(a,b,e) != 0 and ab is not parallel to cd,
//          crossing(a,b,c,d,e) * nearer(a,b,e,c,d) = -orient2d(a,b,e) * cross(a,b,c,d).
//
// And the split filter graph G uses (detail::CrossingFilter, the part fixed by a, b, e
// computed once): whenever it decides, its sign is the exact unperturbed sign, and the
// fast entry built on it equals the public predicate. The near-degenerate and wide
// families make it fail if its error bound is made too small (checked by scaling the
// bound by 0).
//
// Ranks follow slab3d: (plane << 32) | index. Full counts (>= 10^6) run in Release; see
// predicate_cases.hpp.
#include "check.hpp"
#include "exact_eval.hpp"
#include "predicate_cases.hpp"
#include "predicates_internal.hpp"  // detail::CrossingFilter, fast::, the exact stage
#include "strata/geom/predicates.hpp"

namespace geom = strata::geom;
namespace ex = strata::test::exact;
namespace cs = strata::test::cases;
using geom::Point3;

namespace {

constexpr std::size_t kPerFamily = 101000;  // x 10 families

int crossing(const cs::CrossCase& c, int a, int b, int cc, int d, int e) {
  return geom::crossing_excludes_sos(c.p[a], c.r[a], c.p[b], c.r[b], c.p[cc], c.r[cc], c.p[d],
                                     c.r[d], c.p[e], c.r[e]);
}

}  // namespace

STRATA_TEST(crossing_excludes_sos_matches_evaluator_and_relations) {
  cs::Tally exact("crossing_excludes_sos vs evaluator");
  cs::Tally props("crossing_excludes_sos relations");
  cs::Tally split("CrossingFilter vs exact; fast entry vs public");
  std::size_t split_decided = 0, split_asked = 0;
  cs::Gen gen(32);
  // Slots: 0 1 = a b and 4 = e on plane P; 2 3 = c d on plane Q (5 unused).
  const bool on_first[6] = {true, true, false, false, true, true};
  for (int f = 0; f < static_cast<int>(cs::Family2::kCount); ++f) {
    const auto fam = static_cast<cs::Family2>(f);
    for (std::size_t i = 0, n = cs::count(kPerFamily); i < n; ++i) {
      const cs::CrossCase c = cs::make_cross_case(gen, fam, on_first);
      auto d = [&] { return c.describe(fam); };
      const int got = crossing(c, 0, 1, 2, 3, 4);
      const int want = ex::crossing_excludes_sos(c.p[0], c.r[0], c.p[1], c.r[1], c.p[2], c.r[2],
                                                 c.p[3], c.r[3], c.p[4], c.r[4]);
      exact.check(got, want, d);
      const int cross = geom::cross_of_differences(c.p[0], c.p[1], c.p[2], c.p[3]);
      // Zero iff parallel, for distinct a, b and distinct c, d.
      if (c.p[0] != c.p[1] && c.p[2] != c.p[3])
        props.check(got == 0, cross == 0, [&] { return "zero iff parallel: " + d(); });
      if (i % 2 != 0) continue;  // the split filter and the relations on every other case (time)
      {
        const geom::detail::CrossingFilter cf(c.p[0], c.p[1], c.p[4]);
        const int fs = cf.sign(c.p[2], c.p[3]);
        const bool counted = fam == cs::Family2::uniform;
        split_asked += counted;
        if (fs != 0) {
          split_decided += counted;
          split.check(fs, geom::detail::crossing_determinant_exact(c.p[0], c.p[1], c.p[2], c.p[3], c.p[4]),
                      [&] { return "CrossingFilter decides wrongly: " + d(); });
        }
        if (cross != 0) {
          const int fast = geom::fast::crossing_excludes_sos(cf, cross, c.p[0], c.r[0], c.p[1], c.r[1],
                                                             c.p[2], c.r[2], c.p[3], c.r[3], c.p[4], c.r[4]);
          split.check(fast, got, [&] { return "fast entry with CrossingFilter: " + d(); });
        }
      }
      const Point3 A = c.lifted(0), B = c.lifted(1), C = c.lifted(2), D = c.lifted(3),
                   E = c.lifted(4);
      const int lifted =
          -geom::insphere_sos(A, c.r[0], B, c.r[1], C, c.r[2], D, c.r[3], E, c.r[4]) *
          geom::orient3d(A, B, C, D);
      props.check(got, lifted, [&] { return "vs insphere_sos lifted: " + d(); });
      if (cross == 0) continue;
      props.check(crossing(c, 1, 0, 2, 3, 4), got, [&] { return "swap a b: " + d(); });
      props.check(crossing(c, 0, 1, 3, 2, 4), got, [&] { return "swap c d: " + d(); });
      const int o = geom::orient2d(c.p[0], c.p[1], c.p[4]);
      if (o != 0) {
        const int n_abe = geom::nearer_to_circumcenter_sos(c.p[0], c.r[0], c.p[1], c.r[1], c.p[4],
                                                           c.r[4], c.p[2], c.r[2], c.p[3], c.r[3]);
        props.check(got * n_abe, -o * cross, [&] { return "vs nearer(abe; c, d): " + d(); });
      }
    }
  }
  exact.summary();
  props.summary();
  split.summary();
  CHECK_EQ(exact.mismatches(), 0u);
  CHECK_EQ(props.mismatches(), 0u);
  CHECK_EQ(split.mismatches(), 0u);
  // The filter is not vacuous: it decides most uniform cases (a bound scaled up a lot
  // would not).
  CHECK(split_decided * 2 > split_asked);
}

STRATA_TEST_MAIN()
