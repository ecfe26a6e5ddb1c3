// Input generators for the differential tests of the predicates (tests/test_predicates_*)
// and a mismatch tally that prints the first few failures as exact hex floats.
//
// Case counts: the tests are written for their full count in Release (NDEBUG), where each
// predicate sees >= 10^6 cases in total. Without NDEBUG (Debug, sanitizer builds) every
// count is divided by 16. The environment variable STRATA_PREDICATE_CASES=<factor>
// overrides both (e.g. 0.1 for a quick look, 10 for a long soak).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "strata/geom/point.hpp"

namespace strata::test::cases {

/// +1 for an even permutation of 0..n-1, -1 for an odd one (counted by inversions).
inline int permutation_parity(const int* perm, int n) {
  int inversions = 0;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) inversions += perm[i] > perm[j];
  return inversions % 2 == 0 ? 1 : -1;
}

/// The case-count factor described above.
double scale();
/// full * scale(), at least 1.
std::size_t count(std::size_t full);

/// Families of 2D point tuples. Every tuple is inside geom::in_exact_range().
enum class Family2 {
  uniform,         // coordinates uniform in [-1, 1) with full mantissas
  wide,            // each coordinate +-[1,2) * 2^k, k over the whole exactness range
  wide_points,     // one exponent per point: tiny and huge points mixed
  near_line,       // p[2..] are points of line p0 p1, rounded, nudged by a few ulps
  near_line_mixed, // the same with p0 tiny and p1 huge
  near_circle,     // all points on one circle, rounded, nudged by a few ulps
  near_circle_far, // the same, on a small circle far from the origin (centre ~2^10..2^60)
  grid,            // small integer grid [-2, 2]^2 (collinear / cocircular everywhere)
  lattice_circle,  // integer points of x^2 + y^2 = R (exactly cocircular, R up to 5525)
  duplicates,      // grid or uniform with one point repeated
  kCount
};
/// Families of 3D point tuples.
enum class Family3 {
  uniform,
  wide,
  wide_points,
  near_plane,      // p[3..] on plane p0 p1 p2, rounded, nudged
  near_sphere,     // all on one sphere, rounded, nudged
  near_sphere_far, // the same, on a small sphere far from the origin
  grid,            // integer grid [-2, 2]^3
  lattice_sphere,  // integer points of x^2 + y^2 + z^2 = R
  two_planes,      // (x, y) from the 2D grid / lattice circles, z in {z1, z2}
  duplicates,
  kCount
};
const char* name(Family2 f);
const char* name(Family3 f);

class Gen {
 public:
  explicit Gen(std::uint64_t seed) : rng_(seed) {}

  std::uint64_t bits() { return rng_(); }
  /// Uniform integer in [lo, hi].
  int range(int lo, int hi);
  bool coin(int one_in) { return range(1, one_in) == 1; }
  /// Uniform in [-1, 1), with a full 53-bit mantissa below the leading bit.
  double uniform();
  /// +-m * 2^k, m uniform in [1, 2), k uniform in [kmin, kmax]; 0 with small probability.
  double wide(int kmin = -150, int kmax = 149);
  /// x moved by up to max_ulps ulps either way.
  double nudge(double x, int max_ulps);

  /// Fill p[0..n) from a family. After the family itself, with some probability the
  /// tuple is scaled by an exact 2^k (and, for integer families, shifted by an exact
  /// dyadic offset), which preserves every exact degeneracy. Retries until every
  /// coordinate is in the exactness range.
  void make(Family2 f, geom::Point2* p, int n);
  void make(Family3 f, geom::Point3* p, int n);

  /// Ranks 0..n-1 in random order, then mapped to sparse random values (increasing),
  /// so ranks are distinct but not small integers.
  void ranks(geom::Rank* r, int n);

  std::mt19937_64& engine() { return rng_; }

 private:
  void make_raw(Family2 f, geom::Point2* p, int n);
  void make_raw(Family3 f, geom::Point3* p, int n);
  std::mt19937_64 rng_;
};

/// Counts cases and mismatches of one predicate; prints the first few mismatches.
class Tally {
 public:
  explicit Tally(std::string predicate) : predicate_(std::move(predicate)) {}
  /// Records a case; on got != want calls describe() for the report.
  void check(int got, int want, const std::function<std::string()>& describe);
  /// Records a failed property (not a comparison) with a description.
  void fail(const std::function<std::string()>& describe);
  std::size_t cases() const { return cases_; }
  std::size_t mismatches() const { return mismatches_; }
  /// One line "orient2d: 1200000 cases, 0 mismatches" to stderr.
  void summary() const;

 private:
  std::string predicate_;
  std::size_t cases_ = 0;
  std::size_t mismatches_ = 0;
};

/// Six 2D points for the cross-plane predicates: the slots with on_first[i] lie on one
/// plane P, the others on the other plane Q. Ranks follow slab3d, (plane << 32) | index,
/// with P = 0 or 1 at random and distinct random indices within a plane; z[i] is the
/// height of slot i's plane (distinct small integers). Points of Q are often copies of
/// points of P (a structure contoured identically on both planes).
struct CrossCase {
  geom::Point2 p[6];
  geom::Rank r[6];
  double z[6];
  geom::Point3 lifted(int i) const { return {p[i].x, p[i].y, z[i]}; }
  std::string describe(Family2 f) const;
};
CrossCase make_cross_case(Gen& gen, Family2 fam, const bool (&on_first)[6]);

std::string hex(const geom::Point2* p, int n);
std::string hex(const geom::Point3* p, int n);
std::string ranks_text(const geom::Rank* r, int n);

}  // namespace strata::test::cases
