// The perturbed predicate incircle_sos: against the independent evaluator (which expands
// the lifted determinant in eps symbolically), and by its properties -- never zero unless
// all four points are collinear, antisymmetric under swapping two (point, rank)
// arguments, equal to the exact sign when that is non-zero -- and insphere_sos on points
// of one plane agrees with it. Full counts run in Release; see predicate_cases.hpp.
#include <algorithm>
#include <cmath>

#include "check.hpp"
#include "exact_eval.hpp"
#include "predicate_cases.hpp"
#include "predicates_inline.hpp"  // the filters (internal), for incircle_filter2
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

int incircle_sos(const Point2* p, const Rank* r) {
  return geom::incircle_sos(p[0], r[0], p[1], r[1], p[2], r[2], p[3], r[3]);
}
int insphere_sos(const Point3* p, const Rank* r) {
  return geom::insphere_sos(p[0], r[0], p[1], r[1], p[2], r[2], p[3], r[3], p[4], r[4]);
}

bool all_collinear(const Point2* p) {
  return ex::orient2d(p[0], p[1], p[2]) == 0 && ex::orient2d(p[0], p[1], p[3]) == 0 &&
         ex::orient2d(p[0], p[2], p[3]) == 0 && ex::orient2d(p[1], p[2], p[3]) == 0;
}
}  // namespace

STRATA_TEST(incircle_sos_matches_evaluator_and_its_properties) {
  cs::Tally exact("incircle_sos vs evaluator");
  cs::Tally props("incircle_sos properties");
  cs::Gen gen(21);
  Point2 p[4];
  Rank r[4];
  for (int f = 0; f < static_cast<int>(cs::Family2::kCount); ++f) {
    const auto fam = static_cast<cs::Family2>(f);
    for (std::size_t i = 0, n = cs::count(kPerFamily); i < n; ++i) {
      gen.make(fam, p, 4);
      gen.ranks(r, 4);
      auto d = [&] { return std::string(cs::name(fam)) + ": " + cs::hex(p, 4) + " " + cs::ranks_text(r, 4); };
      const int got = incircle_sos(p, r);
      const int want = ex::incircle_sos(p[0], r[0], p[1], r[1], p[2], r[2], p[3], r[3]);
      exact.check(got, want, d);
      // Zero only if all four are collinear.
      if (got == 0 && !all_collinear(p)) props.fail([&] { return "zero, not collinear: " + d(); });
      // Agrees with the unperturbed sign when that is not zero.
      const int plain = geom::incircle(p[0], p[1], p[2], p[3]);
      if (plain != 0 && got != plain) props.fail([&] { return "disagrees with incircle: " + d(); });
      // A random permutation of the (point, rank) pairs multiplies by its parity.
      if (i % 4 != 0) continue;  // on every fourth case (time)
      int perm[4] = {0, 1, 2, 3};
      std::shuffle(perm, perm + 4, gen.engine());
      Point2 q[4];
      Rank s[4];
      for (int k = 0; k < 4; ++k) {
        q[k] = p[perm[k]];
        s[k] = r[perm[k]];
      }
      props.check(incircle_sos(q, s), parity(perm, 4) * got, [&] { return "permuted: " + d(); });
    }
  }
  exact.summary();
  props.summary();
  CHECK_EQ(exact.mismatches(), 0u);
  CHECK_EQ(props.mismatches(), 0u);
}

// For a, b, c, d on the plane z = z1 and e on z = z2: subtracting z1 times the column of
// ones from the z column leaves (z2 - z1) in e's row only; expanding along it gives
//   det5[(x, y, z, h, 1)] = (z2 - z1) * det4[(x, y, h', 1)],  h' = x^2 + y^2 + eps^(r+1)
// (the z1^2 in h cancels against the ones column too). Hence
//   insphere_sos(A, B, C, D, E) = sign(z2 - z1) * incircle_sos(a, b, c, d)
// for any E off the plane and any ranks, and the same without perturbation. This is what
// makes DT(S_i) the restriction of the 3D perturbed tetrahedrization to plane i.
STRATA_TEST(insphere_sos_restricted_to_a_plane_is_incircle_sos) {
  cs::Tally tally("insphere_sos on one plane vs incircle_sos");
  cs::Gen gen(23);
  Point2 p[5];
  Rank r[5];
  const cs::Family2 fams[] = {cs::Family2::grid, cs::Family2::lattice_circle,
                              cs::Family2::duplicates, cs::Family2::near_circle,
                              cs::Family2::uniform};
  for (std::size_t i = 0, n = cs::count(400000); i < n; ++i) {
    const auto fam = fams[i % 5];
    gen.make(fam, p, 5);
    gen.ranks(r, 5);
    const double z1 = gen.coin(2) ? double(gen.range(-8, 8)) : gen.uniform();
    double z2 = z1;
    while (z2 == z1) z2 = gen.coin(2) ? double(gen.range(-8, 8)) : gen.uniform();
    Point3 q[5];
    for (int k = 0; k < 4; ++k) q[k] = {p[k].x, p[k].y, z1};
    q[4] = {p[4].x, p[4].y, z2};
    // E may be in any argument position: permute, carrying ranks, and undo the parity.
    int perm[5] = {0, 1, 2, 3, 4};
    std::shuffle(perm, perm + 5, gen.engine());
    Point3 s[5];
    Rank t[5];
    for (int k = 0; k < 5; ++k) {
      s[k] = q[perm[k]];
      t[k] = r[perm[k]];
    }
    const int zsign = z2 > z1 ? 1 : -1;
    auto d = [&] { return std::string(cs::name(fam)) + ": " + cs::hex(s, 5) + " " + cs::ranks_text(t, 5); };
    tally.check(parity(perm, 5) * insphere_sos(s, t), zsign * incircle_sos(p, r), d);
    tally.check(parity(perm, 5) * geom::insphere(s[0], s[1], s[2], s[3], s[4]),
                zsign * geom::incircle(p[0], p[1], p[2], p[3]), d);
  }
  tally.summary();
  CHECK_EQ(tally.mismatches(), 0u);
}

// The two-lane filter (SSE2 where available) is the scalar filter lane by lane: the same
// sign or the same "undecided" on every case of every family, and never a sign that
// disagrees with the exact one.
STRATA_TEST(incircle_filter2_is_two_scalar_filters) {
  cs::Tally tally("incircle_filter2 vs incircle_filter");
  cs::Gen gen(29);
  Point2 p[7];
  std::size_t undecided = 0;
  for (int f = 0; f < static_cast<int>(cs::Family2::kCount); ++f) {
    const auto fam = static_cast<cs::Family2>(f);
    for (std::size_t i = 0, n = cs::count(20000); i < n; ++i) {
      gen.make(fam, p, 7);
      // Lane 0: (p0, p1, p2; p6), lane 1: (p3, p4, p5; p6), d shared as in the triangulation.
      unsigned decided = 4;
      const unsigned in =
          geom::detail::incircle_filter2(p[0], p[1], p[2], p[3], p[4], p[5], p[6], &decided);
      CHECK(in <= 3u && decided <= 3u && (in & ~decided) == 0u);
      const int s0 = (decided & 1u) ? ((in & 1u) ? 1 : -1) : 0;
      const int s1 = (decided & 2u) ? ((in & 2u) ? 1 : -1) : 0;
      auto d = [&] { return std::string(cs::name(fam)) + ": " + cs::hex(p, 7); };
      tally.check(s0, geom::detail::incircle_filter(p[0], p[1], p[2], p[6]), d);
      tally.check(s1, geom::detail::incircle_filter(p[3], p[4], p[5], p[6]), d);
      if (s0 != 0) tally.check(s0, ex::incircle(p[0], p[1], p[2], p[6]), d);
      if (s1 != 0) tally.check(s1, ex::incircle(p[3], p[4], p[5], p[6]), d);
      undecided += (s0 == 0) + (s1 == 0);
    }
  }
  tally.summary();
  CHECK_EQ(tally.mismatches(), 0u);
  CHECK(undecided > 0);  // the degenerate families reach the exact stage
}

STRATA_TEST_MAIN()
