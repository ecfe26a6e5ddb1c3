// The floating-point filters of the 2D predicates, inline, and fast entry points that
// inline them: the filter decides almost every call made by the triangulation, so its
// cost is the cost of the predicate, and a call into predicates.cpp (plus the layers
// incircle_sos -> incircle -> filter) doubled it. The exact stages stay out of line.
//
// Internal to the strata library (a src/ header, not a public one): the filters' error
// bounds assume that every +, -, x rounds once, which the library's build guarantees with
// -ffp-contract=off (a fused multiply-add would change the roundings the bounds count).
// A public inline version would be compiled with the consumer's flags instead. So the
// public functions of predicates.hpp stay out of line and call the same filters; code
// inside the library (delaunay2d) may call geom::fast:: directly.
//
// Results are exactly those of the public functions of the same name: the same filter
// (the same expression, evaluated in the same order), then the same exact stage.
#pragma once

#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "strata/geom/point.hpp"

namespace strata::geom {

namespace detail {

// Error bounds: (k + 1) u times the permanent, k the rounding depth of each filter, as
// derived in the comment at the top of predicates.cpp (orient2d: k = 3, incircle: k = 10).
constexpr double kU = 0x1p-53;
constexpr double kOrient2dBound = 4.0 * kU;
constexpr double kIncircleBound = 11.0 * kU;

// Decides when |det| exceeds the bound; 0 means "ask the exact path". Without branches:
// the sign is as good as random in a triangulation, so a branch on it would be
// mispredicted about half the time (and the caller branches on the result anyway).
inline int decide(double det, double bound) {
  return static_cast<int>(det > bound) - static_cast<int>(-det > bound);
}

// +1 / -1 when the filter proves the sign of orient2d, 0 when it cannot decide.
inline int orient2d_filter(const Point2& a, const Point2& b, const Point2& c) {
  const double left = (a.x - c.x) * (b.y - c.y);
  const double right = (a.y - c.y) * (b.x - c.x);
  const double det = left - right;
  return decide(det, kOrient2dBound * (std::fabs(left) + std::fabs(right)));
}

// orient2d_filter(a, b, c) given the differences a - c = (acx, acy) and b - c = (bcx, bcy)
// (the same subtractions it makes, so the same result, bit for bit): a walk that tests
// the three edges of a triangle against one point subtracts each vertex once.
inline int orient2d_filter_diff(double acx, double acy, double bcx, double bcy) {
  const double left = acx * bcy;
  const double right = acy * bcx;
  const double det = left - right;
  return decide(det, kOrient2dBound * (std::fabs(left) + std::fabs(right)));
}

// +1 / -1 when the filter proves the sign of incircle, 0 when it cannot decide.
inline int incircle_filter(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const double adx = a.x - d.x, ady = a.y - d.y;
  const double bdx = b.x - d.x, bdy = b.y - d.y;
  const double cdx = c.x - d.x, cdy = c.y - d.y;
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double alift = adx * adx + ady * ady;
  const double blift = bdx * bdx + bdy * bdy;
  const double clift = cdx * cdx + cdy * cdy;
  const double det =
      alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady);
  const double permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * alift +
                           (std::fabs(cdxady) + std::fabs(adxcdy)) * blift +
                           (std::fabs(adxbdy) + std::fabs(bdxady)) * clift;
  return decide(det, kIncircleBound * permanent);
}

// Two incircle filters at once, for (a0, b0, c0, d) and (a1, b1, c1, d) (the triangulation
// tests two edges after every flip). Lane k (k = 0, 1) is incircle_filter(ak, bk, ck, d):
// bit k of the result is set iff that filter returns +1, bit k of *decided iff it returns
// +1 or -1 (when it is clear the exact stage must decide). With SSE2 lane k evaluates the
// filter's expression with the same operations in the same order (IEEE +, -, x on doubles
// round the same in a vector lane as in a scalar register; no fused multiply-add: packed
// multiplies and adds are separate instructions, and the library builds with
// -ffp-contract=off), so each lane computes the same det and permanent, bit for bit, and
// the error bound of incircle_filter (k = 10, kIncircleBound) holds unchanged. Without
// SSE2, the two scalar filters.
inline unsigned incircle_filter2(const Point2& a0, const Point2& b0, const Point2& c0,
                                 const Point2& a1, const Point2& b1, const Point2& c1,
                                 const Point2& d, unsigned* decided) {
#if defined(__SSE2__)
  const __m128d dx = _mm_set1_pd(d.x), dy = _mm_set1_pd(d.y);
  const __m128d adx = _mm_sub_pd(_mm_setr_pd(a0.x, a1.x), dx);
  const __m128d ady = _mm_sub_pd(_mm_setr_pd(a0.y, a1.y), dy);
  const __m128d bdx = _mm_sub_pd(_mm_setr_pd(b0.x, b1.x), dx);
  const __m128d bdy = _mm_sub_pd(_mm_setr_pd(b0.y, b1.y), dy);
  const __m128d cdx = _mm_sub_pd(_mm_setr_pd(c0.x, c1.x), dx);
  const __m128d cdy = _mm_sub_pd(_mm_setr_pd(c0.y, c1.y), dy);
  const __m128d bdxcdy = _mm_mul_pd(bdx, cdy), cdxbdy = _mm_mul_pd(cdx, bdy);
  const __m128d cdxady = _mm_mul_pd(cdx, ady), adxcdy = _mm_mul_pd(adx, cdy);
  const __m128d adxbdy = _mm_mul_pd(adx, bdy), bdxady = _mm_mul_pd(bdx, ady);
  const __m128d alift = _mm_add_pd(_mm_mul_pd(adx, adx), _mm_mul_pd(ady, ady));
  const __m128d blift = _mm_add_pd(_mm_mul_pd(bdx, bdx), _mm_mul_pd(bdy, bdy));
  const __m128d clift = _mm_add_pd(_mm_mul_pd(cdx, cdx), _mm_mul_pd(cdy, cdy));
  // det = (alift (bdxcdy - cdxbdy) + blift (cdxady - adxcdy)) + clift (adxbdy - bdxady)
  const __m128d det = _mm_add_pd(
      _mm_add_pd(_mm_mul_pd(alift, _mm_sub_pd(bdxcdy, cdxbdy)),
                 _mm_mul_pd(blift, _mm_sub_pd(cdxady, adxcdy))),
      _mm_mul_pd(clift, _mm_sub_pd(adxbdy, bdxady)));
  const __m128d sign = _mm_set1_pd(-0.0);
  // permanent = ((|bdxcdy| + |cdxbdy|) alift + (|cdxady| + |adxcdy|) blift)
  //             + (|adxbdy| + |bdxady|) clift
  const __m128d permanent = _mm_add_pd(
      _mm_add_pd(
          _mm_mul_pd(_mm_add_pd(_mm_andnot_pd(sign, bdxcdy), _mm_andnot_pd(sign, cdxbdy)), alift),
          _mm_mul_pd(_mm_add_pd(_mm_andnot_pd(sign, cdxady), _mm_andnot_pd(sign, adxcdy)), blift)),
      _mm_mul_pd(_mm_add_pd(_mm_andnot_pd(sign, adxbdy), _mm_andnot_pd(sign, bdxady)), clift));
  const __m128d bound = _mm_mul_pd(_mm_set1_pd(kIncircleBound), permanent);
  // decide() per lane: +1 if det > bound, -1 if -det > bound, else 0.
  const unsigned pos = static_cast<unsigned>(_mm_movemask_pd(_mm_cmpgt_pd(det, bound)));
  const unsigned neg =
      static_cast<unsigned>(_mm_movemask_pd(_mm_cmpgt_pd(_mm_xor_pd(det, sign), bound)));
  *decided = pos | neg;
  return pos;
#else
  const int s0 = incircle_filter(a0, b0, c0, d);
  const int s1 = incircle_filter(a1, b1, c1, d);
  *decided = static_cast<unsigned>(s0 != 0) | (static_cast<unsigned>(s1 != 0) << 1);
  return static_cast<unsigned>(s0 > 0) | (static_cast<unsigned>(s1 > 0) << 1);
#endif
}

// Out of line (predicates.cpp): the exact stages.
int orient2d_exact(const Point2& a, const Point2& b, const Point2& c);
/// incircle_sos() after its filter could not decide: the exact sign, then the
/// perturbation. Same result as incircle_sos().
int incircle_sos_exact(const Point2& a, Rank ra, const Point2& b, Rank rb, const Point2& c,
                       Rank rc, const Point2& d, Rank rd);

}  // namespace detail

namespace fast {

/// = geom::orient2d(a, b, c), with the filter inlined.
inline int orient2d(const Point2& a, const Point2& b, const Point2& c) {
  const int s = detail::orient2d_filter(a, b, c);
  return s != 0 ? s : detail::orient2d_exact(a, b, c);
}

/// = geom::incircle_sos(a, ra, ..., d, rd), with the filter inlined.
inline int incircle_sos(const Point2& a, Rank ra, const Point2& b, Rank rb, const Point2& c,
                        Rank rc, const Point2& d, Rank rd) {
  const int s = detail::incircle_filter(a, b, c, d);
  return s != 0 ? s : detail::incircle_sos_exact(a, ra, b, rb, c, rc, d, rd);
}

}  // namespace fast

}  // namespace strata::geom
