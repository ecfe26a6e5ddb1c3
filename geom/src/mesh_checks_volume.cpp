// Volume and area of a surface, and the exact sign of its signed volume.
//
// The sign: 6 V = sum over triangles (a, b, c) of det[a; b; c] = a . (b x c), a sum of six
// triple products per triangle, +-x y z of input coordinates. Each triple product is
// split without error into four doubles (two_product twice: x*y = p + e exactly, then
// p*z and e*z each exactly into two), and every such double m * 2^k (m a 53-bit integer)
// is added into a fixed-point accumulator: 32-bit digits held in 64-bit signed limbs,
// covering 2^-1074 (the smallest double) up to far beyond the largest sum. Additions are
// exact integer operations; carries are propagated often enough that no limb overflows.
// So the sign is exact for any number of triangles and any cancellation.
//
// No underflow or overflow: with coordinates in the exactness range (point.hpp), every
// coordinate is a multiple of 2^-202 and below 2^150, so every partial product is a
// multiple of 2^-606 (no subnormal rounding in two_product) and below 2^450.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "mesh_checks_internal.hpp"
#include "strata/geom/mesh_checks.hpp"

namespace strata::geom {
namespace {

// Error-free product (Dekker): a * b == p + e exactly, for |a|, |b| < 2^996.
void two_product(double a, double b, double& p, double& e) {
  constexpr double kSplitter = 134217729.0;  // 2^27 + 1
  p = a * b;
  double c = kSplitter * a;
  const double ahi = c - (c - a);
  const double alo = a - ahi;
  c = kSplitter * b;
  const double bhi = c - (c - b);
  const double blo = b - bhi;
  e = ((ahi * bhi - p) + ahi * blo + alo * bhi) + alo * blo;
}

class ExactAccumulator {
 public:
  ExactAccumulator() : limbs_(kLimbs, 0) {}

  void add(double d) {
    std::uint64_t bits;
    std::memcpy(&bits, &d, sizeof bits);
    const auto field = static_cast<int>((bits >> 52) & 0x7FF);
    std::uint64_t mag = bits & ((std::uint64_t{1} << 52) - 1);
    if (field == 0 && mag == 0) return;  // +-0
    // d = +-mag * 2^(bit - 1074): normal numbers carry the hidden bit.
    int bit = 0;
    if (field != 0) {
      mag |= std::uint64_t{1} << 52;
      bit = field - 1;
    }
    const bool negative = (bits >> 63) != 0;
    const int limb = bit / 32;
    const int shift = bit % 32;
    // mag << shift spans three 32-bit digits.
    const std::uint64_t lo = (mag & 0xFFFFFFFFu) << shift;         // < 2^63
    const std::uint64_t hi = ((mag >> 32) << shift) + (lo >> 32);  // < 2^53 + 2^31
    const std::int64_t d0 = static_cast<std::int64_t>(lo & 0xFFFFFFFFu);
    const std::int64_t d1 = static_cast<std::int64_t>(hi & 0xFFFFFFFFu);
    const std::int64_t d2 = static_cast<std::int64_t>(hi >> 32);
    if (negative) {
      limbs_[limb] -= d0;
      limbs_[limb + 1] -= d1;
      limbs_[limb + 2] -= d2;
    } else {
      limbs_[limb] += d0;
      limbs_[limb + 1] += d1;
      limbs_[limb + 2] += d2;
    }
    if (++pending_ == kNormalizeEvery) normalize();
  }

  int sign() {
    normalize();
    const std::int64_t top = limbs_[kLimbs - 1];
    if (top != 0) return top > 0 ? 1 : -1;
    for (int i = kLimbs - 2; i >= 0; --i)
      if (limbs_[i] != 0) return 1;  // lower digits are in [0, 2^32) after normalize()
    return 0;
  }

 private:
  // Bit 0 of the accumulator has weight 2^-1074, the smallest subnormal; a double's
  // mantissa then starts at bit (exponent field - 1), at most 2045, and ends below bit
  // 2098; 80 digits (2560 bits) leave more than 400 bits for carries.
  static constexpr int kLimbs = 80;
  // Each add changes a limb by less than 2^32 and limbs start a round in [0, 2^32) (all
  // but the top one, which only receives carries), so up to 2^28 adds could never
  // overflow; normalizing every 2^16 adds costs nothing measurable and is exercised by
  // the tests.
  static constexpr std::uint32_t kNormalizeEvery = 1u << 16;

  void normalize() {
    constexpr std::int64_t kBase = std::int64_t{1} << 32;
    for (int i = 0; i + 1 < kLimbs; ++i) {
      std::int64_t low = limbs_[i] % kBase;
      if (low < 0) low += kBase;
      const std::int64_t carry = (limbs_[i] - low) / kBase;
      limbs_[i] = low;
      limbs_[i + 1] += carry;
    }
    pending_ = 0;
  }

  std::vector<std::int64_t> limbs_;
  std::uint32_t pending_ = 0;
};

void add_triple(ExactAccumulator& acc, double x, double y, double z, bool negate) {
  double p, e, pp, pe, ep, ee;
  two_product(x, y, p, e);
  two_product(p, z, pp, pe);
  two_product(e, z, ep, ee);
  const double s = negate ? -1.0 : 1.0;
  acc.add(s * pp);
  acc.add(s * pe);
  acc.add(s * ep);
  acc.add(s * ee);
}

}  // namespace

namespace {

// The per-triangle terms of the sums below, shared by the separate functions and by
// volume_and_area_checked() so that both take the same values.

// Adds a . (b x c) to sum and the magnitudes of its six products to magnitude.
inline void add_triple_products(const Point3& a, const Point3& b, const Point3& c, double& sum,
                                double& magnitude) {
  const double p[6] = {a.x * b.y * c.z, a.x * b.z * c.y, a.y * b.z * c.x,
                       a.y * b.x * c.z, a.z * b.x * c.y, a.z * b.y * c.x};
  sum += ((p[0] - p[1]) + (p[2] - p[3])) + (p[4] - p[5]);
  magnitude += ((std::fabs(p[0]) + std::fabs(p[1])) + (std::fabs(p[2]) + std::fabs(p[3]))) +
               (std::fabs(p[4]) + std::fabs(p[5]));
}

// The sign volume_sign_filter() proves from the sums of add_triple_products over
// `terms` = 6N products (precondition: terms <= 2^30), else 0.
inline int filtered_sign(double sum, double magnitude, double terms) {
  const double bound = (terms + 4.0) * 0x1p-53 * magnitude * (1.0 + 1e-6);
  return sum > bound ? 1 : sum < -bound ? -1 : 0;
}

// Six times the signed volume of the tetrahedron (o, a, b, c).
inline double volume_term(const Point3& o, const Point3& a, const Point3& b, const Point3& c) {
  const double ax = a.x - o.x, ay = a.y - o.y, az = a.z - o.z;
  const double bx = b.x - o.x, by = b.y - o.y, bz = b.z - o.z;
  const double cx = c.x - o.x, cy = c.y - o.y, cz = c.z - o.z;
  return ax * (by * cz - bz * cy) + ay * (bz * cx - bx * cz) + az * (bx * cy - by * cx);
}

// The area of triangle abc.
inline double area_term(const Point3& a, const Point3& b, const Point3& c) {
  const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z;
  const double vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
  const double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
  return 0.5 * std::sqrt(nx * nx + ny * ny + nz * nz);
}

// The sign of sum over triangles of a . (b x c) when floating point proves it, else 0.
// The 6N triple products and their sum, in double, err by at most gamma(6N + 2) * T, T the
// sum of the products' magnitudes (the standard bounds for products and a recursive
// sum; gamma(k) = k u / (1 - k u)). In the exactness range no product underflows, so
// the bounds hold; computing T in double underestimates it by at most a factor
// 1 - gamma(6N + 1). For 6N <= 2^30 both factors are within 10^-6 of 1, covered by the
// slack below; larger meshes go straight to the exact sum.
int volume_sign_filter(const SurfaceMesh& mesh) {
  const double terms = 6.0 * static_cast<double>(mesh.triangles.size());
  if (terms > 0x1p30) return 0;
  double sum = 0.0, magnitude = 0.0;
  for (const auto& f : mesh.triangles) {
    add_triple_products(mesh.vertices[f[0]], mesh.vertices[f[1]], mesh.vertices[f[2]], sum, magnitude);
  }
  return filtered_sign(sum, magnitude, terms);
}

}  // namespace

namespace {

// The exact sign of sum over triangles of a . (b x c).
int exact_volume_sign(const SurfaceMesh& mesh) {
  ExactAccumulator acc;
  for (const auto& f : mesh.triangles) {
    const Point3& a = mesh.vertices[f[0]];
    const Point3& b = mesh.vertices[f[1]];
    const Point3& c = mesh.vertices[f[2]];
    // a . (b x c)
    add_triple(acc, a.x, b.y, c.z, false);
    add_triple(acc, a.x, b.z, c.y, true);
    add_triple(acc, a.y, b.z, c.x, false);
    add_triple(acc, a.y, b.x, c.z, true);
    add_triple(acc, a.z, b.x, c.y, false);
    add_triple(acc, a.z, b.y, c.x, true);
  }
  return acc.sign();
}

}  // namespace

int signed_volume_sign(const SurfaceMesh& mesh) {
  detail::require_valid_indices(mesh);
  detail::require_exact_range(mesh);
  if (const int s = volume_sign_filter(mesh); s != 0) return s;
  return exact_volume_sign(mesh);
}

// The loops of volume_sign_filter(), signed_volume() and surface_area() in one: each sum
// takes the same terms in the same order, so the same values.
detail::VolumeArea detail::volume_and_area_checked(const SurfaceMesh& mesh) {
  VolumeArea r;
  const double terms = 6.0 * static_cast<double>(mesh.triangles.size());
  double sign_sum = 0.0, magnitude = 0.0, volume = 0.0, area = 0.0;
  const Point3 o = mesh.triangles.empty() ? Point3{} : mesh.vertices[mesh.triangles[0][0]];
  for (const auto& f : mesh.triangles) {
    const Point3& a = mesh.vertices[f[0]];
    const Point3& b = mesh.vertices[f[1]];
    const Point3& c = mesh.vertices[f[2]];
    add_triple_products(a, b, c, sign_sum, magnitude);
    volume += volume_term(o, a, b, c);
    area += area_term(a, b, c);
  }
  if (!(terms > 0x1p30)) r.sign = filtered_sign(sign_sum, magnitude, terms);
  if (r.sign == 0) r.sign = exact_volume_sign(mesh);
  r.volume = mesh.triangles.empty() ? 0.0 : volume / 6.0;
  r.area = area;
  return r;
}

double signed_volume(const SurfaceMesh& mesh) {
  detail::require_valid_indices(mesh);
  if (mesh.triangles.empty()) return 0.0;
  const Point3 o = mesh.vertices[mesh.triangles[0][0]];
  double sum = 0.0;
  for (const auto& f : mesh.triangles) {
    sum += volume_term(o, mesh.vertices[f[0]], mesh.vertices[f[1]], mesh.vertices[f[2]]);
  }
  return sum / 6.0;
}

double surface_area(const SurfaceMesh& mesh) {
  detail::require_valid_indices(mesh);
  double sum = 0.0;
  for (const auto& f : mesh.triangles) {
    sum += area_term(mesh.vertices[f[0]], mesh.vertices[f[1]], mesh.vertices[f[2]]);
  }
  return sum;
}

}  // namespace strata::geom
