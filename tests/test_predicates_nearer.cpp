// nearer_to_circumcenter_sos: against the independent evaluator (which solves the
// perturbed circumcentre X of abc by Cramer's rule, affine in the eps symbols, and
// compares the power distances |X - p|^2 + eps_p directly), and by the relations the
// header implies:
//
//  (1) Lifting to two planes. With A, B, C at z = z1 and V, W at z = z2 the sphere through
//      A, B, C, V is centred above X, and W is outside it iff pow_w(X) > pow_v(X); since
//      insphere_sos * orient3d > 0 means "inside":
//          nearer(a,b,c,v,w) = -insphere_sos(A,B,C,V,W) * orient3d(A,B,C,V).
//  (2) nearer is a total order on the sites: antisymmetric in v, w, transitive, and
//      independent of the order of a, b, c.
//  (3) If incircle_sos(a,b,c,v) * orient2d(a,b,c) > 0 > incircle_sos(a,b,c,w) *
//      orient2d(a,b,c) (v inside, w outside the perturbed circle), v is nearer.
//  (4) Zero iff a, b, c are collinear.
//
// And the split filter graph G uses (detail::NearerFilter, the triangle's part computed
// once): whenever it decides, its sign is the exact unperturbed sign, and the fast entry
// built on it equals the public predicate on counter-clockwise triangles. The families
// near_circle, near_circle_far, wide and wide_points make it fail if its error bound is
// made too small (checked by scaling the bound by 0).
//
// Ranks follow slab3d: (plane << 32) | index. Full counts (>= 10^6) run in Release; see
// predicate_cases.hpp.
#include "check.hpp"
#include "exact_eval.hpp"
#include "predicate_cases.hpp"
#include "predicates_internal.hpp"  // detail::NearerFilter, fast::, the exact stage
#include "strata/geom/predicates.hpp"

namespace geom = strata::geom;
namespace ex = strata::test::exact;
namespace cs = strata::test::cases;
using geom::Point3;

namespace {

constexpr std::size_t kPerFamily = 101000;  // x 10 families

int nearer(const cs::CrossCase& c, int a, int b, int cc, int v, int w) {
  return geom::nearer_to_circumcenter_sos(c.p[a], c.r[a], c.p[b], c.r[b], c.p[cc], c.r[cc],
                                          c.p[v], c.r[v], c.p[w], c.r[w]);
}

}  // namespace

STRATA_TEST(nearer_to_circumcenter_sos_matches_evaluator_and_relations) {
  cs::Tally exact("nearer_to_circumcenter_sos vs evaluator");
  cs::Tally props("nearer_to_circumcenter_sos relations");
  cs::Tally split("NearerFilter vs exact; fast entry vs public");
  std::size_t split_decided = 0, split_asked = 0;
  cs::Gen gen(31);
  // Slots: 0 1 2 = a b c on plane P; 3 4 5 = v w u on plane Q.
  const bool on_first[6] = {true, true, true, false, false, false};
  for (int f = 0; f < static_cast<int>(cs::Family2::kCount); ++f) {
    const auto fam = static_cast<cs::Family2>(f);
    for (std::size_t i = 0, n = cs::count(kPerFamily); i < n; ++i) {
      const cs::CrossCase c = cs::make_cross_case(gen, fam, on_first);
      auto d = [&] { return c.describe(fam); };
      const int got = nearer(c, 0, 1, 2, 3, 4);
      const int want = ex::nearer_to_circumcenter_sos(c.p[0], c.r[0], c.p[1], c.r[1], c.p[2],
                                                      c.r[2], c.p[3], c.r[3], c.p[4], c.r[4]);
      exact.check(got, want, d);
      const int o = geom::orient2d(c.p[0], c.p[1], c.p[2]);
      props.check(got == 0, o == 0, [&] { return "zero iff collinear: " + d(); });
      if (i % 2 != 0) continue;  // the split filter and the relations on every other case (time)
      {
        // The split filter on (a, b, c) and on (a, c, b), whichever is counter-clockwise.
        const int j = o < 0 ? 2 : 1, k = o < 0 ? 1 : 2;
        const geom::detail::NearerFilter nf(c.p[0], c.p[j], c.p[k]);
        const int fs = nf.sign(c.p[3], c.p[4]);
        const bool counted = fam == cs::Family2::uniform;
        split_asked += counted;
        if (fs != 0) {
          split_decided += counted;
          split.check(fs, geom::detail::nearer_determinant_exact(c.p[0], c.p[j], c.p[k], c.p[3], c.p[4]),
                      [&] { return "NearerFilter decides wrongly: " + d(); });
        }
        if (o != 0) {
          const int fast = geom::fast::nearer_to_circumcenter_ccw_sos(
              nf, c.p[0], c.r[0], c.p[j], c.r[j], c.p[k], c.r[k], c.p[3], c.r[3], c.p[4], c.r[4],
              c.p[3].x - c.p[4].x, c.p[3].y - c.p[4].y);
          split.check(fast, got, [&] { return "fast entry with NearerFilter: " + d(); });
        }
      }
      const Point3 A = c.lifted(0), B = c.lifted(1), C = c.lifted(2), V = c.lifted(3),
                   W = c.lifted(4);
      const int lifted =
          -geom::insphere_sos(A, c.r[0], B, c.r[1], C, c.r[2], V, c.r[3], W, c.r[4]) *
          geom::orient3d(A, B, C, V);
      props.check(got, lifted, [&] { return "vs insphere_sos lifted: " + d(); });
      if (o == 0) continue;
      props.check(nearer(c, 0, 1, 2, 4, 3), -got, [&] { return "swap v w: " + d(); });
      props.check(nearer(c, 1, 2, 0, 3, 4), got, [&] { return "rotate abc: " + d(); });
      props.check(nearer(c, 1, 0, 2, 3, 4), got, [&] { return "swap a b: " + d(); });
      const int in_v =
          geom::incircle_sos(c.p[0], c.r[0], c.p[1], c.r[1], c.p[2], c.r[2], c.p[3], c.r[3]) * o;
      const int in_w =
          geom::incircle_sos(c.p[0], c.r[0], c.p[1], c.r[1], c.p[2], c.r[2], c.p[4], c.r[4]) * o;
      if (in_v != in_w)
        props.check(got, in_v > in_w ? 1 : -1, [&] { return "vs incircle_sos: " + d(); });
      const int wu = nearer(c, 0, 1, 2, 4, 5), vu = nearer(c, 0, 1, 2, 3, 5);
      if (got == wu && vu != got) props.fail([&] { return "not transitive: " + d(); });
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
