// Fuzz target: every predicate of geom/predicates.hpp against the independent BigInt
// evaluator (tests/support/exact_eval). Aborts, after printing the input as hex floats,
// on the first mismatch.
//
// Input layout (short inputs are padded with zero bytes):
//   byte 0      exponent E = byte - 140, in [-140, 115] (for coordinate kind 1)
//   byte 1      base B (kind 2) from a small table: 0.5, 12, 24, 1, 0.1, 2^-100, 3e40, -7;
//               from byte 1 >= 224 on (a range no earlier corpus file uses) a table at the
//               ends of the exact range: +-2^-150 (kMinMagnitude), 2^-149, 1.5 * 2^-150,
//               the largest double below 2^150 (kMaxMagnitude) and its negative, 2^149, 2^-75
//   byte 2      rank permutation of the six points (index into the 720 permutations, mod)
//   byte 3      plane bit per point (bit i: point i on plane 1), for ranks (plane << 32) | i
//   then 6 points x 3 coordinates x 2 bytes (b0, b1):
//     kind = b0 >> 6
//       0: small integer (int8_t)b1 >> 5 in [-4, 3]         -- grids, collinear, cocircular
//       1: (int8_t)b1 * 2^E                                 -- scaled grids, exact ties
//       2: B moved by (int8_t)b1 ulps                       -- the classic near-degenerate grid
//       3: +-(1 + b1 / 256) * 2^k, k = (b0 & 63) * 299 / 63 - 150 -- the whole exponent range
// Values that leave geom's exactness range are replaced by 0.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "exact_eval.hpp"
#include "strata/geom/predicates.hpp"

namespace {

using strata::geom::Point2;
using strata::geom::Point3;
using strata::geom::Rank;
namespace geom = strata::geom;
namespace ex = strata::test::exact;

struct Decoded {
  Point3 p[6];
  Point2 q[6];
  Rank r[6];
};

double coordinate(std::uint8_t b0, std::uint8_t b1, int e, double base) {
  const int s = static_cast<std::int8_t>(b1);
  double v = 0.0;
  switch (b0 >> 6) {
    case 0: v = static_cast<double>(s >> 5); break;
    case 1: v = std::ldexp(static_cast<double>(s), e); break;
    case 2: {
      v = base;
      for (int i = 0; i < std::abs(s); ++i) v = std::nextafter(v, s < 0 ? -INFINITY : INFINITY);
      break;
    }
    default: {
      const int k = (b0 & 63) * 299 / 63 - 150;
      v = std::ldexp(1.0 + b1 / 256.0, k);
      if (b0 & 1) v = -v;
      break;
    }
  }
  return geom::in_exact_range(v) ? v : 0.0;
}

Decoded decode(const std::uint8_t* data, std::size_t size) {
  std::uint8_t buf[4 + 36] = {0};
  std::memcpy(buf, data, size < sizeof buf ? size : sizeof buf);
  static const double bases[8] = {0.5, 12.0, 24.0, 1.0, 0.1, 0x1p-100, 3e40, -7.0};
  static const double limits[8] = {0x1p-150, -0x1p-150, 0x1p-149, 0x1.8p-150,
                                   0x1.fffffffffffffp+149, -0x1.fffffffffffffp+149, 0x1p+149,
                                   0x1p-75};
  const int e = buf[0] - 140;
  const double base = buf[1] >= 224 ? limits[buf[1] % 8] : bases[buf[1] % 8];
  Decoded d;
  for (int i = 0; i < 6; ++i) {
    double c[3];
    for (int k = 0; k < 3; ++k) {
      const std::uint8_t* b = buf + 4 + 6 * i + 2 * k;
      c[k] = coordinate(b[0], b[1], e, base);
    }
    d.p[i] = {c[0], c[1], c[2]};
    d.q[i] = {c[0], c[1]};
  }
  // Ranks: a permutation of 0..5 (Lehmer code of buf[2]), with a plane bit on top.
  int avail[6] = {0, 1, 2, 3, 4, 5};
  int code = buf[2];
  for (int i = 0, left = 6; i < 6; ++i, --left) {
    const int j = code % left;
    code /= left;
    const int index = avail[j];
    for (int k = j; k + 1 < left; ++k) avail[k] = avail[k + 1];
    d.r[i] = (static_cast<Rank>((buf[3] >> i) & 1u) << 32) | static_cast<Rank>(index);
  }
  return d;
}

[[noreturn]] void mismatch(const char* what, int got, int want, const Decoded& d, int n) {
  std::fprintf(stderr, "MISMATCH %s: got %d, exact %d\n", what, got, want);
  for (int i = 0; i < n; ++i)
    std::fprintf(stderr, "  p%d = {%a, %a, %a} rank %llu\n", i, d.p[i].x, d.p[i].y, d.p[i].z,
                 static_cast<unsigned long long>(d.r[i]));
  std::abort();
}

void expect(const char* what, int got, int want, const Decoded& d, int n) {
  if (got != want) mismatch(what, got, want, d, n);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Decoded d = decode(data, size);
  const Point2* q = d.q;
  const Point3* p = d.p;
  const Rank* r = d.r;
  expect("orient2d", geom::orient2d(q[0], q[1], q[2]), ex::orient2d(q[0], q[1], q[2]), d, 3);
  expect("incircle", geom::incircle(q[0], q[1], q[2], q[3]), ex::incircle(q[0], q[1], q[2], q[3]),
         d, 4);
  expect("cross_of_differences", geom::cross_of_differences(q[0], q[1], q[2], q[3]),
         ex::cross_of_differences(q[0], q[1], q[2], q[3]), d, 4);
  expect("orient3d", geom::orient3d(p[0], p[1], p[2], p[3]), ex::orient3d(p[0], p[1], p[2], p[3]),
         d, 4);
  expect("insphere", geom::insphere(p[0], p[1], p[2], p[3], p[4]),
         ex::insphere(p[0], p[1], p[2], p[3], p[4]), d, 5);
  expect("incircle_sos", geom::incircle_sos(q[0], r[0], q[1], r[1], q[2], r[2], q[3], r[3]),
         ex::incircle_sos(q[0], r[0], q[1], r[1], q[2], r[2], q[3], r[3]), d, 4);
  expect("insphere_sos",
         geom::insphere_sos(p[0], r[0], p[1], r[1], p[2], r[2], p[3], r[3], p[4], r[4]),
         ex::insphere_sos(p[0], r[0], p[1], r[1], p[2], r[2], p[3], r[3], p[4], r[4]), d, 5);
  expect("nearer_to_circumcenter_sos",
         geom::nearer_to_circumcenter_sos(q[0], r[0], q[1], r[1], q[2], r[2], q[3], r[3], q[4], r[4]),
         ex::nearer_to_circumcenter_sos(q[0], r[0], q[1], r[1], q[2], r[2], q[3], r[3], q[4], r[4]),
         d, 5);
  expect("crossing_excludes_sos",
         geom::crossing_excludes_sos(q[0], r[0], q[1], r[1], q[2], r[2], q[3], r[3], q[4], r[4]),
         ex::crossing_excludes_sos(q[0], r[0], q[1], r[1], q[2], r[2], q[3], r[3], q[4], r[4]), d,
         5);
  // The same points with the sixth one swapped in: a second tuple per input.
  expect("incircle_sos (2)", geom::incircle_sos(q[5], r[5], q[1], r[1], q[0], r[0], q[3], r[3]),
         ex::incircle_sos(q[5], r[5], q[1], r[1], q[0], r[0], q[3], r[3]), d, 6);
  expect("crossing_excludes_sos (2)",
         geom::crossing_excludes_sos(q[2], r[2], q[3], r[3], q[0], r[0], q[1], r[1], q[5], r[5]),
         ex::crossing_excludes_sos(q[2], r[2], q[3], r[3], q[0], r[0], q[1], r[1], q[5], r[5]), d, 6);
  return 0;
}
