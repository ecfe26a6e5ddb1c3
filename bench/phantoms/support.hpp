// Internal helpers of the phantom generators: a seeded PRNG, platform-independent sine
// and cosine, coordinate rounding, and star-shaped contour sampling. Not installed.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "strata/geom/contours.hpp"

namespace strata::phantoms::detail {

/// splitmix64 step: used to expand a seed into xoshiro's state.
inline std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// xoshiro256** (Blackman & Vigna), seeded by splitmix64. Same seed, same stream on
/// every platform.
class Rng {
 public:
  explicit Rng(std::uint64_t seed, std::uint64_t stream = 0) {
    std::uint64_t sm = seed ^ (0xD1B54A32D192ED03ull * (stream + 1));
    for (auto& w : s_) w = splitmix64(sm);
  }
  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  /// Uniform in [0, 1), 53 random bits.
  double unit() { return static_cast<double>(next() >> 11) * 0x1p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
};

/// sin and cos of 2*pi*t (t in turns) with + and * only: exact reduction to
/// [-1/8, 1/8] turn, then Taylor polynomials (error below 1e-16). Identical on every
/// IEEE-754 platform when the compiler does not contract into fused multiply-adds.
inline void sincos_turns(double t, double& s, double& c) {
  const double f = t - std::floor(t);          // [0, 1), exact
  const double q = std::floor(f * 4.0 + 0.5);  // quadrant 0..4
  const double r = f - q * 0.25;               // [-1/8, 1/8], exact (Sterbenz)
  const double x = r * 6.283185307179586;      // |x| <= pi/4
  const double x2 = x * x;
  // sin x = x (1 - x^2/3! + x^4/5! - ...), cos x = 1 - x^2/2! + ..., up to x^17 / x^18.
  double ps = 1.0 / 355687428096000.0;   // 1/17!
  ps = 1.0 / 1307674368000.0 - x2 * ps;  // 1/15!
  ps = 1.0 / 6227020800.0 - x2 * ps;     // 1/13!
  ps = 1.0 / 39916800.0 - x2 * ps;       // 1/11!
  ps = 1.0 / 362880.0 - x2 * ps;         // 1/9!
  ps = 1.0 / 5040.0 - x2 * ps;           // 1/7!
  ps = 1.0 / 120.0 - x2 * ps;            // 1/5!
  ps = 1.0 / 6.0 - x2 * ps;              // 1/3!
  const double sn = x - x * x2 * ps;
  double pc = 1.0 / 6402373705728000.0;   // 1/18!
  pc = 1.0 / 20922789888000.0 - x2 * pc;  // 1/16!
  pc = 1.0 / 87178291200.0 - x2 * pc;     // 1/14!
  pc = 1.0 / 479001600.0 - x2 * pc;       // 1/12!
  pc = 1.0 / 3628800.0 - x2 * pc;         // 1/10!
  pc = 1.0 / 40320.0 - x2 * pc;           // 1/8!
  pc = 1.0 / 720.0 - x2 * pc;             // 1/6!
  pc = 1.0 / 24.0 - x2 * pc;              // 1/4!
  pc = 0.5 - x2 * pc;                     // 1/2!
  const double cs = 1.0 - x2 * pc;
  switch (static_cast<int>(q) & 3) {
    case 0:
      s = sn;
      c = cs;
      break;
    case 1:
      s = cs;
      c = -sn;
      break;
    case 2:
      s = -sn;
      c = -cs;
      break;
    default:
      s = -cs;
      c = sn;
      break;
  }
}

/// Rounds to a multiple of 0.001 (the double nearest to k/1000).
inline double quantize(double v) { return std::round(v * 1000.0) / 1000.0; }

/// Twice the signed area (counter-clockwise positive), in double, as a fan from the
/// first vertex (small differences, so little cancellation far from the origin).
inline double twice_signed_area(const geom::Contour& c) {
  double sum = 0.0;
  const std::size_t n = c.points.size();
  if (n < 3) return 0.0;
  const geom::Point2& o = c.points[0];
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const geom::Point2& a = c.points[i];
    const geom::Point2& b = c.points[i + 1];
    sum += (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  }
  return sum;
}

/// A star-shaped contour: n vertices at angles (j + phase) / n turns (j = 0..n-1) and
/// radii radius[j] around centre (cx, cy), counter-clockwise, rounded by quantize().
inline geom::Contour star_contour(double cx, double cy, const std::vector<double>& radius,
                                  double phase) {
  geom::Contour c;
  const std::size_t n = radius.size();
  c.points.reserve(n);
  for (std::size_t j = 0; j < n; ++j) {
    double s = 0.0;
    double co = 0.0;
    sincos_turns((static_cast<double>(j) + phase) / static_cast<double>(n), s, co);
    c.points.push_back({quantize(cx + radius[j] * co), quantize(cy + radius[j] * s)});
  }
  return c;
}

/// Reverses the vertex order (keeping the first vertex first).
inline void reverse_contour(geom::Contour& c) {
  if (c.points.size() > 2) std::reverse(c.points.begin() + 1, c.points.end());
}

/// z of plane i of n placed at the centres of n equal slices of [lo, hi], rounded.
inline double slice_centre(double lo, double hi, int i, int n) {
  return quantize(lo + (hi - lo) * (static_cast<double>(i) + 0.5) / static_cast<double>(n));
}

inline constexpr double kPi = 3.14159265358979323846;

/// Integral over [lo, hi] of the area pi (r^2 - (z - zc)^2) of a ball's sections.
inline double ball_slab(double r, double zc, double lo, double hi) {
  const double a = std::max(lo, zc - r) - zc;
  const double b = std::min(hi, zc + r) - zc;
  if (b <= a) return 0.0;
  return kPi * (r * r * (b - a) - (b * b * b - a * a * a) / 3.0);
}

inline void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("strata::phantoms: " + what);
}

/// Splits total into counts proportional to weights, each at least minimum, summing to
/// total exactly (largest remainders, ties to the lower index). Precondition:
/// total >= minimum * weights.size(), weights positive.
std::vector<int> allocate(long long total, const std::vector<double>& weights, int minimum);

}  // namespace strata::phantoms::detail
