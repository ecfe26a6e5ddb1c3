// Points of the plane and of space, and the range of coordinates on which every
// predicate of strata is exact.
#pragma once

#include <cmath>
#include <cstdint>

namespace strata::geom {

struct Point2 {
  double x = 0.0;
  double y = 0.0;
};

struct Point3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

inline bool operator==(const Point2& a, const Point2& b) { return a.x == b.x && a.y == b.y; }
inline bool operator!=(const Point2& a, const Point2& b) { return !(a == b); }
inline bool operator==(const Point3& a, const Point3& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z;
}
inline bool operator!=(const Point3& a, const Point3& b) { return !(a == b); }

/// The rank of a point in the symbolic perturbation (see predicates.hpp): a total order
/// on the points of one computation. Smaller rank = larger (dominant) perturbation.
using Rank = std::uint64_t;

/// Exactness range. Every predicate returns the exact sign when each input coordinate c
/// is zero or satisfies kMinMagnitude <= |c| < kMaxMagnitude (2^-150 and 2^150). Then
/// every coordinate is a multiple of 2^-202 (its ulp), every term the exact path forms
/// (degree <= 5 in the coordinates) is a multiple of 2^-1010 >= 2^-1074, the smallest
/// subnormal, so no bit is lost to underflow, and every term is below 2^770, so nothing
/// overflows. The argument is spelled out in predicates.hpp. Outside the range the result is
/// unspecified: callers (the triangulation, the readers, the reconstruction entry
/// point) check the range with in_exact_range() and report an error instead.
inline constexpr double kMaxMagnitude = 0x1p+150;
inline constexpr double kMinMagnitude = 0x1p-150;

// (Bitwise, not short-circuit: no branch per coordinate when a loop checks many.)
inline bool in_exact_range(double c) {
  const double m = std::fabs(c);
  return (static_cast<int>(c == 0.0) | (static_cast<int>(m >= kMinMagnitude) & static_cast<int>(m < kMaxMagnitude))) != 0;
}
inline bool in_exact_range(const Point2& p) {
  return (static_cast<int>(in_exact_range(p.x)) & static_cast<int>(in_exact_range(p.y))) != 0;
}
inline bool in_exact_range(const Point3& p) {
  return in_exact_range(p.x) && in_exact_range(p.y) && in_exact_range(p.z);
}

}  // namespace strata::geom
