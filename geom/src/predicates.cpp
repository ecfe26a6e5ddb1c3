// Exact predicates: a floating-point filter with a proven error bound, then an exact
// evaluation with expansion arithmetic, then (for the _sos variants) the symbolic
// perturbation of the lifting. See predicates.hpp for the conventions.
//
// Error bounds. Write u = 2^-53 (unit roundoff). Each filter evaluates a polynomial as an
// expression tree of +, -, x over translated coordinates (p - base, one rounding each).
// Expanding the tree, every monomial of the exact polynomial is computed with at most k
// factors (1 + d_i), |d_i| <= u, where k counts the roundings on its path (a product
// adds the counts of its operands plus one, a sum adds one to the larger); the last
// operation is not counted, since rounding never changes a sign. Hence
//     |computed - exact| <= gamma_k * P,   gamma_k = k u / (1 - k u),
// with P the sum of the absolute values of the monomials, which the filter evaluates
// from the same rounded quantities (so P_exact <= P_computed / (1 - u)^(k+2)). We use
// the bound (k + 1) u P_computed, which exceeds all of this for k <= 20. In the exact
// range (point.hpp) no intermediate underflows (every non-zero value is a multiple of
// 2^-1010), so the (1 + d) model holds for every operation. Values of k:
//   orient2d, cross_of_differences: 3;  orient3d: 7;  incircle: 10;
//   nearer / crossing determinants: 10;  insphere: 15.
#include "strata/geom/predicates.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "expansion.hpp"
#include "predicates_internal.hpp"

namespace strata::geom {

namespace {

using exact::Expansion;

// kU, kOrient2dBound, kIncircleBound and decide() are in predicates_inline.hpp, with the
// 2D filters (inlined into the triangulation).
using detail::decide;
using detail::kU;
constexpr double kOrient3dBound = 8.0 * kU;
constexpr double kInsphereBound = 16.0 * kU;

// ---- exact building blocks on raw (untranslated) coordinates ----------------------

// p.x * q.y - q.x * p.y
Expansion<4> cross2(const Point2& p, const Point2& q) {
  return exact::product(p.x, q.y) - exact::product(q.x, p.y);
}

// det[(x, y, 1)] of a, b, c = orient2d's determinant.
Expansion<12> orient2d_expansion(const Point2& a, const Point2& b, const Point2& c) {
  return (cross2(a, b) + cross2(b, c)) + cross2(c, a);
}

Expansion<4> lift2(const Point2& p) { return exact::product(p.x, p.x) + exact::product(p.y, p.y); }

// D4 = det[(x, y, x^2 + y^2, 1)] over rows a, b, c, d, expanded along the lifted column.
Expansion<384> lifted4(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const auto ta = lift2(a) * orient2d_expansion(b, c, d);
  const auto tb = lift2(b) * orient2d_expansion(a, c, d);
  const auto tc = lift2(c) * orient2d_expansion(a, b, d);
  const auto td = lift2(d) * orient2d_expansion(a, b, c);
  return (ta - tb) + (tc - td);
}

// det[(x, y, z)] over rows p, q, r.
Expansion<24> det3_expansion(const Point3& p, const Point3& q, const Point3& r) {
  const auto m_x = exact::product(q.y, r.z) - exact::product(q.z, r.y);
  const auto m_y = exact::product(q.x, r.z) - exact::product(q.z, r.x);
  const auto m_z = exact::product(q.x, r.y) - exact::product(q.y, r.x);
  return (exact::scale(m_x, p.x) - exact::scale(m_y, p.y)) + exact::scale(m_z, p.z);
}

// det[(x, y, z, 1)] over rows a, b, c, d = orient3d's determinant, expanded along the
// column of ones.
Expansion<96> orient3d_expansion(const Point3& a, const Point3& b, const Point3& c,
                                 const Point3& d) {
  return (det3_expansion(a, c, d) - det3_expansion(b, c, d)) +
         (det3_expansion(a, b, c) - det3_expansion(a, b, d));
}

Expansion<6> lift3(const Point3& p) {
  return (exact::product(p.x, p.x) + exact::product(p.y, p.y)) + exact::product(p.z, p.z);
}

// D5 = det[(x, y, z, x^2+y^2+z^2, 1)] over rows a..e, expanded along the lifted column.
Expansion<5760> lifted5(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                        const Point3& e) {
  const auto ta = lift3(a) * orient3d_expansion(b, c, d, e);
  const auto tb = lift3(b) * orient3d_expansion(a, c, d, e);
  const auto tc = lift3(c) * orient3d_expansion(a, b, d, e);
  const auto td = lift3(d) * orient3d_expansion(a, b, c, e);
  const auto te = lift3(e) * orient3d_expansion(a, b, c, d);
  return ((tb - ta) + (td - tc)) - te;
}

// ---- exact stage on translated coordinates --------------------------------------
//
// Most inputs that reach the exact path are near-degenerate: their points are close
// together, so the differences p - base are exact (Sterbenz). Then the filter's own
// formula, evaluated with expansions on those single-double differences, is exact and
// much shorter than the raw form. Differences that are not exact send the predicate to
// the raw form above. Both compute the same polynomial (translation invariance).

// Exact differences: d(a, b) returns fl(a - b) and clears `exact` if it was rounded.
struct ExactDifferences {
  bool exact = true;
  double operator()(double a, double b) {
    double x, y;
    exact::two_sum(a, -b, x, y);
    if (y != 0.0) exact = false;
    return x;
  }
};

inline Expansion<4> cross_of(double x1, double y1, double x2, double y2) {
  return exact::product(x1, y2) - exact::product(x2, y1);
}
inline Expansion<4> square_sum(double x, double y) {
  return exact::product(x, x) + exact::product(y, y);
}

// sign(h1 * m1 - h2 * m2 + h3 * m3) for the translated 3x3 lifted determinant with rows
// (x_i, y_i, h_i), h as expansions.
template <int H1, int H2, int H3>
Expansion<8 * (H1 + H2 + H3)> lifted3(double x1, double y1, const Expansion<H1>& h1, double x2,
                                      double y2, const Expansion<H2>& h2, double x3, double y3,
                                      const Expansion<H3>& h3) {
  const auto t1 = h1 * cross_of(x2, y2, x3, y3);
  const auto t2 = h2 * cross_of(x1, y1, x3, y3);
  const auto t3 = h3 * cross_of(x1, y1, x2, y2);
  return (t1 - t2) + t3;
}

template <int H1, int H2, int H3>
int lifted3_sign(double x1, double y1, const Expansion<H1>& h1, double x2, double y2,
                 const Expansion<H2>& h2, double x3, double y3, const Expansion<H3>& h3) {
  return lifted3(x1, y1, h1, x2, y2, h2, x3, y3, h3).sign();
}

// ---- the exactness range ----------------------------------------------------------
//
// The filter cannot return a wrong sign inside the range; outside it, overflow makes the
// filter undecided (inf/NaN bounds) and sends the call here, where the range is checked
// so that a result is never a wrong sign. Entry points check the range on input, so
// this only fires on a caller's bug.
template <class... P>
void require_exact_range(const char* predicate, const P&... points) {
  if (!(in_exact_range(points) && ...))
    throw std::domain_error(std::string("geom::") + predicate +
                            ": a coordinate is outside the exact range (0 or 2^-150 <= |c| < 2^150)");
}

// ---- symbolic perturbation ----------------------------------------------------------

// One point of a perturbed predicate: its rank and the sign of the coefficient of its
// eps term (evaluated lazily: most ties are settled by the first point).
template <class CoefficientFn>
struct PerturbedPoint {
  Rank rank;
  CoefficientFn coefficient;
};

// The sign of the first non-zero coefficient in increasing rank, or 0.
template <class... Fns>
int first_nonzero_in_rank_order(const PerturbedPoint<Fns>&... points) {
  constexpr int n = sizeof...(Fns);
  Rank ranks[n] = {points.rank...};
  int order[n];
  for (int i = 0; i < n; ++i) order[i] = i;
  std::sort(order, order + n, [&](int x, int y) { return ranks[x] < ranks[y]; });
  for (int k = 0; k < n; ++k) {
    int index = 0;
    int s = 0;
    // Evaluate the coefficient of the k-th point in rank order.
    ((index++ == order[k] ? (s = points.coefficient(), 0) : 0), ...);
    if (s != 0) return s;
  }
  return 0;
}

template <class Fn>
PerturbedPoint<Fn> perturbed(Rank rank, Fn fn) {
  return PerturbedPoint<Fn>{rank, fn};
}

}  // namespace

// ---- filters and exact stages ----------------------------------------------------

namespace detail {

// orient2d_filter and incircle_filter: inline, in predicates_inline.hpp.

int orient2d_exact(const Point2& a, const Point2& b, const Point2& c) {
  require_exact_range("orient2d", a, b, c);
  ExactDifferences d;
  const double acx = d(a.x, c.x), bcy = d(b.y, c.y), acy = d(a.y, c.y), bcx = d(b.x, c.x);
  if (d.exact) return cross_of(acx, acy, bcx, bcy).sign();
  return orient2d_expansion(a, b, c).sign();
}

// cross_filter, nearer_determinant_filter, crossing_determinant_filter: inline, in
// predicates_cross_inline.hpp.

int cross_exact(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  require_exact_range("cross_of_differences", a, b, c, d);
  ExactDifferences diff;
  const double x1 = diff(b.x, a.x), y1 = diff(b.y, a.y), x2 = diff(d.x, c.x), y2 = diff(d.y, c.y);
  if (diff.exact) return cross_of(x1, y1, x2, y2).sign();
  // (b - a) x (d - c) = b x d - b x c - a x d + a x c
  return ((cross2(b, d) - cross2(b, c)) + (cross2(a, c) - cross2(a, d))).sign();
}

// Double-double numbers (hi + lo, |lo| <= ulp(hi)/2) for the first-order stage below.
struct DoubleDouble {
  double hi, lo;
};
inline DoubleDouble dd_product(double a, double b) {
  DoubleDouble r;
  exact::two_product(a, b, r.hi, r.lo);
  return r;
}
// |result - (a + b)| <= 4 u^2 (|a| + |b|).
inline DoubleDouble dd_add(DoubleDouble a, DoubleDouble b) {
  double s, e;
  exact::two_sum(a.hi, b.hi, s, e);
  e += a.lo + b.lo;
  DoubleDouble r;
  exact::two_sum(s, e, r.hi, r.lo);
  return r;
}
inline DoubleDouble dd_neg(DoubleDouble a) { return {-a.hi, -a.lo}; }
// |result - a b| <= 6 u^2 |a| |b|.
inline DoubleDouble dd_mul(DoubleDouble a, DoubleDouble b) {
  double p, e;
  exact::two_product(a.hi, b.hi, p, e);
  e += a.hi * b.lo + a.lo * b.hi;
  DoubleDouble r;
  exact::two_sum(p, e, r.hi, r.lo);
  return r;
}

// The exact path of incircle, in stages (after Shewchuk's adaptive incircle, with our own
// bounds). With r = fl(p - d) the rounded differences and t their exact tails, the exact
// value is P(r + t), P the degree-4 polynomial of the filter, perm = sum |m(r)| over its
// monomials m (the filter's permanent).
//  1. E = B + C1: B = P(r) in double-double arithmetic (error <= 40 u^2 perm: every dd
//     operation errs by <= 6 u^2 times the permanent of its operands, at most 5 levels
//     deep), C1 = sum dP/dr_i * t_i, the first-order tail correction, in doubles
//     (|t_i| <= u'|r_i|, u' = u/(1-u): the order >= 2 terms sum to <= 6.01 u'^2 perm and
//     C1's roundings to <= 10 u * 4 u' perm). So |P - E| <= 2u|E| + 128 u^2 perm, and the
//     sign of E is the answer when |E| exceeds that.
//  2. If every tail is zero, P(r) exactly with expansions on the single-double
//     differences (the common case of grid coordinates, where E may be exactly zero).
//  3. Otherwise the exact expansion of the raw determinant.
int incircle_exact(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  require_exact_range("incircle", a, b, c, d);
  double adx, ady, bdx, bdy, cdx, cdy;
  double adxt, adyt, bdxt, bdyt, cdxt, cdyt;
  exact::two_sum(a.x, -d.x, adx, adxt);
  exact::two_sum(a.y, -d.y, ady, adyt);
  exact::two_sum(b.x, -d.x, bdx, bdxt);
  exact::two_sum(b.y, -d.y, bdy, bdyt);
  exact::two_sum(c.x, -d.x, cdx, cdxt);
  exact::two_sum(c.y, -d.y, cdy, cdyt);

  auto lift = [](double x, double y) { return dd_add(dd_product(x, x), dd_product(y, y)); };
  auto minor = [](double x1, double y1, double x2, double y2) {
    return dd_add(dd_product(x1, y2), dd_neg(dd_product(x2, y1)));
  };
  const DoubleDouble b_dd =
      dd_add(dd_add(dd_mul(lift(adx, ady), minor(bdx, bdy, cdx, cdy)),
                    dd_mul(lift(bdx, bdy), minor(cdx, cdy, adx, ady))),
             dd_mul(lift(cdx, cdy), minor(adx, ady, bdx, bdy)));

  const double bc = bdx * cdy - cdx * bdy, ca = cdx * ady - adx * cdy, ab = adx * bdy - bdx * ady;
  const double alift = adx * adx + ady * ady;
  const double blift = bdx * bdx + bdy * bdy;
  const double clift = cdx * cdx + cdy * cdy;
  const double d_bc = (bdx * cdyt + bdxt * cdy) - (cdx * bdyt + cdxt * bdy);
  const double d_ca = (cdx * adyt + cdxt * ady) - (adx * cdyt + adxt * cdy);
  const double d_ab = (adx * bdyt + adxt * bdy) - (bdx * adyt + bdxt * ady);
  const double d_alift = 2.0 * (adx * adxt + ady * adyt);
  const double d_blift = 2.0 * (bdx * bdxt + bdy * bdyt);
  const double d_clift = 2.0 * (cdx * cdxt + cdy * cdyt);
  const double first_order = (alift * d_bc + d_alift * bc) + (blift * d_ca + d_blift * ca) +
                             (clift * d_ab + d_clift * ab);
  const double permanent = (std::fabs(bdx * cdy) + std::fabs(cdx * bdy)) * alift +
                           (std::fabs(cdx * ady) + std::fabs(adx * cdy)) * blift +
                           (std::fabs(adx * bdy) + std::fabs(bdx * ady)) * clift;
  const double e = b_dd.hi + (b_dd.lo + first_order);
  const double bound = 2.0 * kU * std::fabs(e) + 128.0 * kU * kU * permanent;
  if (e > bound) return 1;
  if (-e > bound) return -1;

  if (adxt == 0.0 && adyt == 0.0 && bdxt == 0.0 && bdyt == 0.0 && cdxt == 0.0 && cdyt == 0.0) {
    return lifted3_sign(adx, ady, square_sum(adx, ady), bdx, bdy, square_sum(bdx, bdy), cdx, cdy,
                        square_sum(cdx, cdy));
  }
  return lifted4(a, b, c, d).sign();
}

int orient3d_filter(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  const double adx = a.x - d.x, ady = a.y - d.y, adz = a.z - d.z;
  const double bdx = b.x - d.x, bdy = b.y - d.y, bdz = b.z - d.z;
  const double cdx = c.x - d.x, cdy = c.y - d.y, cdz = c.z - d.z;
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double det =
      adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
  const double permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * std::fabs(adz) +
                           (std::fabs(cdxady) + std::fabs(adxcdy)) * std::fabs(bdz) +
                           (std::fabs(adxbdy) + std::fabs(bdxady)) * std::fabs(cdz);
  return decide(det, kOrient3dBound * permanent);
}

int orient3d_exact(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  require_exact_range("orient3d", a, b, c, d);
  // Three (or four) points in one plane z = h, the usual case in strata (sections), is
  // where the filter fails most (four points of one section: exactly 0). There the
  // determinant factors exactly: with a, b, c at height h,
  //   det[a - d; b - d; c - d] = (h - d.z) * orient2d(a, b, c),
  // and swapping two points flips the sign. Exact comparisons and orient2d only.
  const auto flat = [](const Point3& p) { return Point2{p.x, p.y}; };
  const auto height_sign = [](double h, double z) { return static_cast<int>(h > z) - static_cast<int>(h < z); };
  if (a.z == b.z && b.z == c.z) return height_sign(a.z, d.z) * orient2d(flat(a), flat(b), flat(c));
  if (a.z == b.z && b.z == d.z) return -height_sign(a.z, c.z) * orient2d(flat(a), flat(b), flat(d));  // (a,b,d,c)
  if (a.z == c.z && c.z == d.z) return -height_sign(a.z, b.z) * orient2d(flat(a), flat(d), flat(c));  // (a,d,c,b)
  if (b.z == c.z && c.z == d.z) return -height_sign(d.z, a.z) * orient2d(flat(d), flat(b), flat(c));  // (d,b,c,a)
  ExactDifferences diff;
  const double adx = diff(a.x, d.x), ady = diff(a.y, d.y), adz = diff(a.z, d.z);
  const double bdx = diff(b.x, d.x), bdy = diff(b.y, d.y), bdz = diff(b.z, d.z);
  const double cdx = diff(c.x, d.x), cdy = diff(c.y, d.y), cdz = diff(c.z, d.z);
  if (diff.exact) {
    const auto t1 = exact::scale(cross_of(bdx, bdy, cdx, cdy), adz);
    const auto t2 = exact::scale(cross_of(adx, ady, cdx, cdy), bdz);
    const auto t3 = exact::scale(cross_of(adx, ady, bdx, bdy), cdz);
    return ((t1 - t2) + t3).sign();
  }
  return orient3d_expansion(a, b, c, d).sign();
}

int insphere_filter(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                    const Point3& e) {
  const double aex = a.x - e.x, aey = a.y - e.y, aez = a.z - e.z;
  const double bex = b.x - e.x, bey = b.y - e.y, bez = b.z - e.z;
  const double cex = c.x - e.x, cey = c.y - e.y, cez = c.z - e.z;
  const double dex = d.x - e.x, dey = d.y - e.y, dez = d.z - e.z;

  const double aexbey = aex * bey, bexaey = bex * aey;
  const double bexcey = bex * cey, cexbey = cex * bey;
  const double cexdey = cex * dey, dexcey = dex * cey;
  const double dexaey = dex * aey, aexdey = aex * dey;
  const double aexcey = aex * cey, cexaey = cex * aey;
  const double bexdey = bex * dey, dexbey = dex * bey;
  const double ab = aexbey - bexaey, bc = bexcey - cexbey, cd = cexdey - dexcey;
  const double da = dexaey - aexdey, ac = aexcey - cexaey, bd = bexdey - dexbey;

  const double abc = aez * bc - bez * ac + cez * ab;
  const double bcd = bez * cd - cez * bd + dez * bc;
  const double cda = cez * da + dez * ac + aez * cd;
  const double dab = dez * ab + aez * bd + bez * da;

  const double alift = aex * aex + aey * aey + aez * aez;
  const double blift = bex * bex + bey * bey + bez * bez;
  const double clift = cex * cex + cey * cey + cez * cez;
  const double dlift = dex * dex + dey * dey + dez * dez;

  const double det = (dlift * abc - clift * dab) + (blift * cda - alift * bcd);

  const double abp = std::fabs(aexbey) + std::fabs(bexaey);
  const double bcp = std::fabs(bexcey) + std::fabs(cexbey);
  const double cdp = std::fabs(cexdey) + std::fabs(dexcey);
  const double dap = std::fabs(dexaey) + std::fabs(aexdey);
  const double acp = std::fabs(aexcey) + std::fabs(cexaey);
  const double bdp = std::fabs(bexdey) + std::fabs(dexbey);
  const double fa = std::fabs(aez), fb = std::fabs(bez), fc = std::fabs(cez), fd = std::fabs(dez);
  const double permanent = (fa * bcp + fb * acp + fc * abp) * dlift +
                           (fd * abp + fa * bdp + fb * dap) * clift +
                           (fc * dap + fd * acp + fa * cdp) * blift +
                           (fb * cdp + fc * bdp + fd * bcp) * alift;
  return decide(det, kInsphereBound * permanent);
}

int insphere_exact(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                   const Point3& e) {
  require_exact_range("insphere", a, b, c, d, e);
  ExactDifferences diff;
  const double aex = diff(a.x, e.x), aey = diff(a.y, e.y), aez = diff(a.z, e.z);
  const double bex = diff(b.x, e.x), bey = diff(b.y, e.y), bez = diff(b.z, e.z);
  const double cex = diff(c.x, e.x), cey = diff(c.y, e.y), cez = diff(c.z, e.z);
  const double dex = diff(d.x, e.x), dey = diff(d.y, e.y), dez = diff(d.z, e.z);
  if (diff.exact) {
    const auto ab = cross_of(aex, aey, bex, bey), bc = cross_of(bex, bey, cex, cey);
    const auto cd = cross_of(cex, cey, dex, dey), da = cross_of(dex, dey, aex, aey);
    const auto ac = cross_of(aex, aey, cex, cey), bd = cross_of(bex, bey, dex, dey);
    const auto abc = (exact::scale(bc, aez) - exact::scale(ac, bez)) + exact::scale(ab, cez);
    const auto bcd = (exact::scale(cd, bez) - exact::scale(bd, cez)) + exact::scale(bc, dez);
    const auto cda = (exact::scale(da, cez) + exact::scale(ac, dez)) + exact::scale(cd, aez);
    const auto dab = (exact::scale(ab, dez) + exact::scale(bd, aez)) + exact::scale(da, bez);
    auto lift = [](double x, double y, double z) {
      return (exact::product(x, x) + exact::product(y, y)) + exact::product(z, z);
    };
    const auto det = (lift(dex, dey, dez) * abc - lift(cex, cey, cez) * dab) +
                     (lift(bex, bey, bez) * cda - lift(aex, aey, aez) * bcd);
    return det.sign();
  }
  return lifted5(a, b, c, d, e).sign();
}

int nearer_determinant_exact(const Point2& a, const Point2& b, const Point2& c,
                             const Point2& v, const Point2& w) {
  require_exact_range("nearer_to_circumcenter_sos", a, b, c, v, w);
  ExactDifferences diff;
  const double x1 = diff(b.x, a.x), y1 = diff(b.y, a.y);
  const double x2 = diff(c.x, a.x), y2 = diff(c.y, a.y);
  const double x3 = diff(v.x, w.x), y3 = diff(v.y, w.y);
  const double vx = diff(v.x, a.x), vy = diff(v.y, a.y), wx = diff(w.x, a.x), wy = diff(w.y, a.y);
  if (diff.exact) {
    return -lifted3_sign(x1, y1, square_sum(x1, y1), x2, y2, square_sum(x2, y2), x3, y3,
                         square_sum(vx, vy) - square_sum(wx, wy));
  }
  return (lifted4(a, b, c, v) - lifted4(a, b, c, w)).sign();
}

int crossing_determinant_exact(const Point2& a, const Point2& b, const Point2& c,
                               const Point2& d, const Point2& e) {
  require_exact_range("crossing_excludes_sos", a, b, c, d, e);
  ExactDifferences diff;
  const double x1 = diff(b.x, a.x), y1 = diff(b.y, a.y);
  const double x2 = diff(d.x, c.x), y2 = diff(d.y, c.y);
  const double x3 = diff(e.x, a.x), y3 = diff(e.y, a.y);
  const double cx = diff(c.x, a.x), cy = diff(c.y, a.y), dx = diff(d.x, a.x), dy = diff(d.y, a.y);
  if (diff.exact) {
    return lifted3_sign(x1, y1, square_sum(x1, y1), x2, y2,
                        square_sum(dx, dy) - square_sum(cx, cy), x3, y3, square_sum(x3, y3));
  }
  return (lifted4(b, d, e, a) - lifted4(b, c, e, a)).sign();
}

}  // namespace detail

// ---- public predicates --------------------------------------------------------------

int orient2d(const Point2& a, const Point2& b, const Point2& c) { return fast::orient2d(a, b, c); }

int cross_of_differences(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const int s = detail::cross_filter(a, b, c, d);
  return s != 0 ? s : detail::cross_exact(a, b, c, d);
}

int incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const int s = detail::incircle_filter(a, b, c, d);
  return s != 0 ? s : detail::incircle_exact(a, b, c, d);
}

int orient3d(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  const int s = detail::orient3d_filter(a, b, c, d);
  return s != 0 ? s : detail::orient3d_exact(a, b, c, d);
}

int insphere(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
             const Point3& e) {
  const int s = detail::insphere_filter(a, b, c, d, e);
  return s != 0 ? s : detail::insphere_exact(a, b, c, d, e);
}

// D4 with h -> h + eps(p): the coefficient of eps(p) is the cofactor of p's lifted entry,
// (-1)^(row + 3) times the orientation of the other three rows.
int incircle_sos(const Point2& a, Rank ra, const Point2& b, Rank rb, const Point2& c, Rank rc,
                 const Point2& d, Rank rd) {
  return fast::incircle_sos(a, ra, b, rb, c, rc, d, rd);
}

// The filter of incircle() could not decide (or was not asked: the result is the same).
int detail::incircle_sos_exact(const Point2& a, Rank ra, const Point2& b, Rank rb,
                               const Point2& c, Rank rc, const Point2& d, Rank rd) {
  const int s = detail::incircle_exact(a, b, c, d);
  if (s != 0) return s;
  if (ra == rb || ra == rc || ra == rd || rb == rc || rb == rd || rc == rd) return 0;  // equal rows
  return first_nonzero_in_rank_order(
      perturbed(ra, [&] { return orient2d(b, c, d); }),
      perturbed(rb, [&] { return -orient2d(a, c, d); }),
      perturbed(rc, [&] { return orient2d(a, b, d); }),
      perturbed(rd, [&] { return -orient2d(a, b, c); }));
}

// D5 with h -> h + eps(p): coefficient (-1)^(row + 4) times orient3d of the other four.
int insphere_sos(const Point3& a, Rank ra, const Point3& b, Rank rb, const Point3& c, Rank rc,
                 const Point3& d, Rank rd, const Point3& e, Rank re) {
  const int s = insphere(a, b, c, d, e);
  if (s != 0) return s;
  const Rank r[5] = {ra, rb, rc, rd, re};
  for (int i = 0; i < 5; ++i)
    for (int j = i + 1; j < 5; ++j)
      if (r[i] == r[j]) return 0;  // equal rows
  return first_nonzero_in_rank_order(
      perturbed(ra, [&] { return -orient3d(b, c, d, e); }),
      perturbed(rb, [&] { return orient3d(a, c, d, e); }),
      perturbed(rc, [&] { return -orient3d(a, b, d, e); }),
      perturbed(rd, [&] { return orient3d(a, b, c, e); }),
      perturbed(re, [&] { return -orient3d(a, b, c, d); }));
}

// V = D4(a,b,c,v) - D4(a,b,c,w) = orient(a,b,c) * (pow_w(X) - pow_v(X)), X the power
// centre of abc; nearer = sign(V) * orient2d(a,b,c). The eps coefficients of V, summed
// over both determinants: a: (c-b)x(v-w), b: (c-a)x(w-v)... written with
// cross_of_differences(p,q,r,s) = (q-p)x(s-r).
int nearer_to_circumcenter_sos(const Point2& a, Rank ra, const Point2& b, Rank rb,
                               const Point2& c, Rank rc, const Point2& v, Rank rv,
                               const Point2& w, Rank rw) {
  const int orientation = orient2d(a, b, c);
  if (orientation == 0 || rv == rw) return 0;  // no circle, or one site against itself
  const int s = detail::nearer_determinant_filter(a, b, c, v, w);
  return s != 0 ? s * orientation : detail::nearer_sos_exact(a, ra, b, rb, c, rc, v, rv, w, rw, orientation);
}

int detail::nearer_sos_exact(const Point2& a, Rank ra, const Point2& b, Rank rb, const Point2& c,
                             Rank rc, const Point2& v, Rank rv, const Point2& w, Rank rw,
                             int orientation) {
  int s = detail::nearer_determinant_exact(a, b, c, v, w);
  if (s == 0) {
    s = first_nonzero_in_rank_order(
        perturbed(ra, [&] { return cross_of_differences(b, c, w, v); }),
        perturbed(rb, [&] { return cross_of_differences(a, c, v, w); }),
        perturbed(rc, [&] { return cross_of_differences(a, b, w, v); }),
        perturbed(rv, [&] { return -orientation; }),
        perturbed(rw, [&] { return orientation; }));
  }
  return s * orientation;
}

// detM = D4(b,d,e,a) - D4(b,c,e,a) = (pow_e(X) - pow_a(X)) * ((b-a) x (d-c)).
int crossing_excludes_sos(const Point2& a, Rank ra, const Point2& b, Rank rb, const Point2& c,
                          Rank rc, const Point2& d, Rank rd, const Point2& e, Rank re) {
  const int direction = cross_of_differences(a, b, c, d);
  if (direction == 0 || re == ra || re == rb) return 0;  // parallel, or e is a or b itself
  const int s = detail::crossing_determinant_filter(a, b, c, d, e);
  return s != 0 ? s * direction : detail::crossing_sos_exact(a, ra, b, rb, c, rc, d, rd, e, re, direction);
}

int detail::crossing_sos_exact(const Point2& a, Rank ra, const Point2& b, Rank rb, const Point2& c,
                               Rank rc, const Point2& d, Rank rd, const Point2& e, Rank re,
                               int direction) {
  int s = detail::crossing_determinant_exact(a, b, c, d, e);
  if (s == 0) {
    s = first_nonzero_in_rank_order(
        perturbed(ra, [&] { return cross_of_differences(d, c, b, e); }),
        perturbed(rb, [&] { return cross_of_differences(c, d, a, e); }),
        perturbed(rc, [&] { return orient2d(b, e, a); }),
        perturbed(rd, [&] { return -orient2d(b, e, a); }),
        perturbed(re, [&] { return direction; }));
  }
  return s * direction;
}

}  // namespace strata::geom
