// The perturbed predicate insphere_sos: against the independent evaluator (which expands
// the lifted determinant in eps symbolically), and by its properties -- never zero unless
// the five points are coplanar, antisymmetric under swapping two (point, rank) arguments,
// equal to the exact sign when that is non-zero. (Its restriction to one plane is checked
// in test_predicates_incircle_sos, its use by the cross-plane predicates in
// test_predicates_nearer and test_predicates_crossing.) Full counts run in Release; see
// predicate_cases.hpp.
#include <algorithm>
#include <cmath>

#include "check.hpp"
#include "exact_eval.hpp"
#include "predicate_cases.hpp"
#include "strata/geom/predicates.hpp"

namespace geom = strata::geom;
namespace ex = strata::test::exact;
namespace cs = strata::test::cases;
using geom::Point2;
using geom::Point3;
using geom::Rank;

namespace {

constexpr std::size_t kPerFamily = 101000;  // x 10 families

int parity(const int* perm, int n) { return cs::permutation_parity(perm, n); }

int insphere_sos(const Point3* p, const Rank* r) {
  return geom::insphere_sos(p[0], r[0], p[1], r[1], p[2], r[2], p[3], r[3], p[4], r[4]);
}

bool all_coplanar(const Point3* p) {
  for (int skip = 0; skip < 5; ++skip) {
    Point3 q[4];
    for (int i = 0, k = 0; i < 5; ++i)
      if (i != skip) q[k++] = p[i];
    if (ex::orient3d(q[0], q[1], q[2], q[3]) != 0) return false;
  }
  return true;
}

}  // namespace

STRATA_TEST(insphere_sos_matches_evaluator_and_its_properties) {
  cs::Tally exact("insphere_sos vs evaluator");
  cs::Tally props("insphere_sos properties");
  cs::Gen gen(22);
  Point3 p[5];
  Rank r[5];
  for (int f = 0; f < static_cast<int>(cs::Family3::kCount); ++f) {
    const auto fam = static_cast<cs::Family3>(f);
    for (std::size_t i = 0, n = cs::count(kPerFamily); i < n; ++i) {
      gen.make(fam, p, 5);
      gen.ranks(r, 5);
      auto d = [&] { return std::string(cs::name(fam)) + ": " + cs::hex(p, 5) + " " + cs::ranks_text(r, 5); };
      const int got = insphere_sos(p, r);
      const int want =
          ex::insphere_sos(p[0], r[0], p[1], r[1], p[2], r[2], p[3], r[3], p[4], r[4]);
      exact.check(got, want, d);
      if (got == 0 && !all_coplanar(p)) props.fail([&] { return "zero, not coplanar: " + d(); });
      const int plain = geom::insphere(p[0], p[1], p[2], p[3], p[4]);
      if (plain != 0 && got != plain) props.fail([&] { return "disagrees with insphere: " + d(); });
      if (i % 4 != 0) continue;  // the permutation check on every fourth case (time)
      int perm[5] = {0, 1, 2, 3, 4};
      std::shuffle(perm, perm + 5, gen.engine());
      Point3 q[5];
      Rank s[5];
      for (int k = 0; k < 5; ++k) {
        q[k] = p[perm[k]];
        s[k] = r[perm[k]];
      }
      props.check(insphere_sos(q, s), parity(perm, 5) * got, [&] { return "permuted: " + d(); });
    }
  }
  exact.summary();
  props.summary();
  CHECK_EQ(exact.mismatches(), 0u);
  CHECK_EQ(props.mismatches(), 0u);
}

STRATA_TEST_MAIN()
