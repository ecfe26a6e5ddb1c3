// The floating-point filters of the cross-plane predicates (cross_of_differences,
// nearer_to_circumcenter_sos, crossing_excludes_sos), inline, and fast entry points for
// graph G (slab3d), which asks them about 40 times per input vertex: there the call into
// predicates.cpp and the sign factor each public function recomputes (the orientation of
// a triangle that is counter-clockwise by construction; the direction of two bisectors,
// the same for every question about one crossing) cost as much as the filter. The split
// filters (NearerFilter, CrossingFilter) go further: the arithmetic that depends only on
// one triangle, or one lower edge and its far vertex, is done once, with the same proven
// error bound (derived at each struct).
//
// Internal to the strata library, for the reason given in predicates_inline.hpp (the
// error bounds assume the library's -ffp-contract=off build). Results are exactly those of
// the public functions: the same filter expression (or, for the split filters, the same
// polynomial regrouped, with its own bound), then the same exact stage and perturbation.
#pragma once

#include <cmath>

#include "predicates_inline.hpp"
#include "strata/geom/point.hpp"

namespace strata::geom {

namespace detail {

// Error bounds, (k + 1) u times the permanent (k the rounding depth), derived at the top of
// predicates.cpp: the 2x2 cross product k = 3, the lifted 3x3 differences k = 10.
constexpr double kCrossBound = 4.0 * kU;
constexpr double kLiftedDifferenceBound = 11.0 * kU;

// +1 / -1 when the filter proves the sign of (b - a) x (d - c), 0 when it cannot decide.
inline int cross_filter(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const double left = (b.x - a.x) * (d.y - c.y);
  const double right = (b.y - a.y) * (d.x - c.x);
  const double det = left - right;
  return decide(det, kCrossBound * (std::fabs(left) + std::fabs(right)));
}

/// Unperturbed sign of the lifted determinant behind nearer_to_circumcenter_sos (before
/// the orientation factor): D4(a,b,c,v) - D4(a,b,c,w), D4 = det[(x, y, x^2+y^2, 1)].
/// Rows, translated by a: (b-a, |b-a|^2), (c-a, |c-a|^2), (v-w, |v-a|^2 - |w-a|^2);
/// their determinant is -(D4(a,b,c,v) - D4(a,b,c,w)).
inline int nearer_determinant_filter(const Point2& a, const Point2& b, const Point2& c,
                                     const Point2& v, const Point2& w) {
  const double x1 = b.x - a.x, y1 = b.y - a.y;
  const double x2 = c.x - a.x, y2 = c.y - a.y;
  const double x3 = v.x - w.x, y3 = v.y - w.y;
  const double vx = v.x - a.x, vy = v.y - a.y, wx = w.x - a.x, wy = w.y - a.y;
  const double h1 = x1 * x1 + y1 * y1;
  const double h2 = x2 * x2 + y2 * y2;
  const double hv = vx * vx + vy * vy, hw = wx * wx + wy * wy;
  const double h3 = hv - hw;
  const double x2y3 = x2 * y3, x3y2 = x3 * y2;
  const double x1y3 = x1 * y3, x3y1 = x3 * y1;
  const double x1y2 = x1 * y2, x2y1 = x2 * y1;
  const double det = (h1 * (x2y3 - x3y2) - h2 * (x1y3 - x3y1)) + h3 * (x1y2 - x2y1);
  const double permanent = h1 * (std::fabs(x2y3) + std::fabs(x3y2)) +
                           h2 * (std::fabs(x1y3) + std::fabs(x3y1)) +
                           (hv + hw) * (std::fabs(x1y2) + std::fabs(x2y1));
  return -decide(det, kLiftedDifferenceBound * permanent);
}

/// Unperturbed sign of the determinant behind crossing_excludes_sos (before the factor
/// cross_of_differences(a,b,c,d)): D4(b,d,e,a) - D4(b,c,e,a). Rows, translated by a:
/// (b-a, |b-a|^2), (d-c, |d-a|^2 - |c-a|^2), (e-a, |e-a|^2).
inline int crossing_determinant_filter(const Point2& a, const Point2& b, const Point2& c,
                                       const Point2& d, const Point2& e) {
  const double x1 = b.x - a.x, y1 = b.y - a.y;
  const double x2 = d.x - c.x, y2 = d.y - c.y;
  const double x3 = e.x - a.x, y3 = e.y - a.y;
  const double cx = c.x - a.x, cy = c.y - a.y, dx = d.x - a.x, dy = d.y - a.y;
  const double h1 = x1 * x1 + y1 * y1;
  const double hc = cx * cx + cy * cy, hd = dx * dx + dy * dy;
  const double h2 = hd - hc;
  const double h3 = x3 * x3 + y3 * y3;
  const double x2y3 = x2 * y3, x3y2 = x3 * y2;
  const double x1y3 = x1 * y3, x3y1 = x3 * y1;
  const double x1y2 = x1 * y2, x2y1 = x2 * y1;
  const double det = (h1 * (x2y3 - x3y2) + h3 * (x1y2 - x2y1)) - h2 * (x1y3 - x3y1);
  const double permanent = h1 * (std::fabs(x2y3) + std::fabs(x3y2)) +
                           (hc + hd) * (std::fabs(x1y3) + std::fabs(x3y1)) +
                           h3 * (std::fabs(x1y2) + std::fabs(x2y1));
  return decide(det, kLiftedDifferenceBound * permanent);
}

/// The part of a split filter fixed by a corner a and two points p, q (the rows
/// (p - a, |p-a|^2) and (q - a, |q-a|^2)), with x1, y1 = p - a, x2, y2 = q - a,
/// h1 = |p-a|^2, h2 = |q-a|^2: the 2x2 minors hx = h1 x2 - h2 x1, hy = h1 y2 - h2 y1,
/// cross = x1 y2 - x2 y1 and their permanents. NearerFilter and CrossingFilter take their
/// A, B, C (P, Q, R) from it.
struct FixedRows {
  FixedRows() = default;
  FixedRows(const Point2& a, const Point2& p, const Point2& q) : ax(a.x), ay(a.y) {
    const double x1 = p.x - a.x, y1 = p.y - a.y;
    const double x2 = q.x - a.x, y2 = q.y - a.y;
    const double h1 = x1 * x1 + y1 * y1;
    const double h2 = x2 * x2 + y2 * y2;
    hx = h1 * x2 - h2 * x1;
    hy = h1 * y2 - h2 * y1;
    const double x1y2 = x1 * y2, x2y1 = x2 * y1;
    cross = x1y2 - x2y1;
    phx = h1 * std::fabs(x2) + h2 * std::fabs(x1);
    phy = h1 * std::fabs(y2) + h2 * std::fabs(y1);
    pcross = std::fabs(x1y2) + std::fabs(x2y1);
  }
  /// |v-a|^2 and |w-a|^2.
  void lift(const Point2& v, const Point2& w, double& hv, double& hw) const {
    const double vx = v.x - ax, vy = v.y - ay, wx = w.x - ax, wy = w.y - ay;
    hv = vx * vx + vy * vy;
    hw = wx * wx + wy * wy;
  }
  double ax = 0, ay = 0;            // the corner a the rows are translated by
  double hx = 0, hy = 0, cross = 0;  // the minors
  double phx = 0, phy = 0, pcross = 0;  // their permanents
};

/// nearer_determinant_filter split in two: the part that depends only on the triangle
/// abc, computed once (`NearerFilter f(a, b, c)`), and per question `f.sign(v, w)`. The
/// determinant is the same polynomial regrouped along the row (v - w, |v-a|^2 - |w-a|^2):
///     det = y3 * A - x3 * B + h3 * C,   A = h1 x2 - h2 x1,  B = h1 y2 - h2 y1,
///                                       C = x1 y2 - x2 y1,
/// which expands into exactly the monomials of the unsplit filter (h1 x2 y3, -h2 x1 y3,
/// -h1 x3 y2, h2 x3 y1, h3 x1 y2, -h3 x2 y1), and the permanent regroups the same way:
///     P = |y3| (h1 |x2| + h2 |x1|) + |x3| (h1 |y2| + h2 |y1|) + (hv + hw) (|x1 y2| + |x2 y1|).
/// Error bound (the rules at the top of predicates.cpp): rounding depths, counting each
/// translated coordinate as 1: h1, h2, hv, hw 4; h3 = hv - hw 5; A, B 4 + 1 + 1 + 1 = 7;
/// C 3 + 1 = 4; y3 A, x3 B 1 + 7 + 1 = 9; y3 A - x3 B 10; h3 C 5 + 4 + 1 = 10; the last
/// sum is not counted, so k = 10, as for the unsplit filter, and every monomial's path
/// has at most 10 roundings. The permanent's own evaluation has depth at most 11 <= k + 2
/// (|y3| PA: 1 + 7 + 1; the two sums), all of its terms are non-negative, so P computed
/// is at least the exact permanent times (1 - u)^11. Hence the same bound
/// kLiftedDifferenceBound * P certifies the sign. A decision may differ from the unsplit
/// filter's only in being 0 where the other decides or the reverse; a non-zero answer is
/// the exact sign either way.
struct NearerFilter {
  NearerFilter() = default;
  NearerFilter(const Point2& a, const Point2& b, const Point2& c) : rows(a, b, c) {}
  /// = the sign nearer_determinant_filter(a, b, c, v, w) proves, or 0.
  int sign(const Point2& v, const Point2& w) const { return sign(v, w, v.x - w.x, v.y - w.y); }
  /// The same given x3 = v.x - w.x and y3 = v.y - w.y (rounded: the values sign(v, w)
  /// computes), for a caller asking about one v, w and many triangles.
  int sign(const Point2& v, const Point2& w, double x3, double y3) const {
    double hv, hw;
    rows.lift(v, w, hv, hw);
    const double h3 = hv - hw;
    const double det = (y3 * rows.hx - x3 * rows.hy) + h3 * rows.cross;  // A = hx, B = hy, C = cross
    const double permanent = (std::fabs(y3) * rows.phx + std::fabs(x3) * rows.phy) + (hv + hw) * rows.pcross;
    return -decide(det, kLiftedDifferenceBound * permanent);
  }
  FixedRows rows;  // of (a, b, c)
};

/// crossing_determinant_filter split in two the same way: the rows (b - a, |b-a|^2) and
/// (e - a, |e-a|^2) are fixed (`CrossingFilter f(a, b, e)`), the row (d - c,
/// |d-a|^2 - |c-a|^2) varies (`f.sign(c, d)`):
///     det = x2 P - y2 Q - h2 R,   P = h1 y3 - h3 y1,  Q = h1 x3 - h3 x1,  R = x1 y3 - x3 y1,
///     permanent = |x2| (h1 |y3| + h3 |y1|) + |y2| (h1 |x3| + h3 |x1|) + (hc + hd) (|x1 y3| + |x3 y1|),
/// the monomials of the unsplit filter regrouped; the depths are those of NearerFilter
/// (P, Q 7; R 4; h2 = hd - hc 5; k = 10; the permanent 11), so the same bound holds.
struct CrossingFilter {
  CrossingFilter() = default;
  CrossingFilter(const Point2& a, const Point2& b, const Point2& e) : rows(a, b, e) {}
  /// = the sign crossing_determinant_filter(a, b, c, d, e) proves, or 0.
  int sign(const Point2& c, const Point2& d) const {
    const double x2 = d.x - c.x, y2 = d.y - c.y;
    double hc, hd;
    rows.lift(c, d, hc, hd);
    const double h2 = hd - hc;
    const double det = (x2 * rows.hy - y2 * rows.hx) - h2 * rows.cross;  // P = hy, Q = hx, R = cross
    const double permanent = (std::fabs(x2) * rows.phy + std::fabs(y2) * rows.phx) + (hc + hd) * rows.pcross;
    return decide(det, kLiftedDifferenceBound * permanent);
  }
  FixedRows rows;  // of (a, b, e)
};

// Out of line (predicates.cpp): the exact stages.
int cross_exact(const Point2& a, const Point2& b, const Point2& c, const Point2& d);
/// nearer_to_circumcenter_sos after its filter could not decide, given
/// orientation = orient2d(a, b, c) != 0 and rv != rw.
int nearer_sos_exact(const Point2& a, Rank ra, const Point2& b, Rank rb, const Point2& c,
                     Rank rc, const Point2& v, Rank rv, const Point2& w, Rank rw, int orientation);
/// crossing_excludes_sos after its filter could not decide, given
/// direction = cross_of_differences(a, b, c, d) != 0 and re != ra, rb.
int crossing_sos_exact(const Point2& a, Rank ra, const Point2& b, Rank rb, const Point2& c,
                       Rank rc, const Point2& d, Rank rd, const Point2& e, Rank re, int direction);

}  // namespace detail

namespace fast {

/// = geom::cross_of_differences(a, b, c, d), with the filter inlined.
inline int cross_of_differences(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const int s = detail::cross_filter(a, b, c, d);
  return s != 0 ? s : detail::cross_exact(a, b, c, d);
}

/// = geom::nearer_to_circumcenter_sos(a, ra, b, rb, c, rc, v, rv, w, rw) when triangle abc
/// is counter-clockwise (precondition, not checked: orient2d(a, b, c) > 0, as every
/// triangle of a Delaunay triangulation or slab3d::PlaneMesh is).
inline int nearer_to_circumcenter_ccw_sos(const Point2& a, Rank ra, const Point2& b, Rank rb,
                                          const Point2& c, Rank rc, const Point2& v, Rank rv,
                                          const Point2& w, Rank rw) {
  if (rv == rw) return 0;
  const int s = detail::nearer_determinant_filter(a, b, c, v, w);
  return s != 0 ? s : detail::nearer_sos_exact(a, ra, b, rb, c, rc, v, rv, w, rw, 1);
}

/// The same, with f = detail::NearerFilter(a, b, c) computed beforehand, and
/// x3 = v.x - w.x, y3 = v.y - w.y.
inline int nearer_to_circumcenter_ccw_sos(const detail::NearerFilter& f, const Point2& a, Rank ra,
                                          const Point2& b, Rank rb, const Point2& c, Rank rc,
                                          const Point2& v, Rank rv, const Point2& w, Rank rw,
                                          double x3, double y3) {
  if (rv == rw) return 0;
  const int s = f.sign(v, w, x3, y3);
  return s != 0 ? s : detail::nearer_sos_exact(a, ra, b, rb, c, rc, v, rv, w, rw, 1);
}

/// = geom::crossing_excludes_sos(a, ra, ..., e, re) given
/// direction = geom::cross_of_differences(a, b, c, d) (precondition: that value, nonzero).
inline int crossing_excludes_sos(int direction, const Point2& a, Rank ra, const Point2& b, Rank rb,
                                 const Point2& c, Rank rc, const Point2& d, Rank rd, const Point2& e,
                                 Rank re) {
  if (re == ra || re == rb) return 0;
  const int s = detail::crossing_determinant_filter(a, b, c, d, e);
  return s != 0 ? s * direction : detail::crossing_sos_exact(a, ra, b, rb, c, rc, d, rd, e, re, direction);
}

/// The same, with f = detail::CrossingFilter(a, b, e) computed beforehand.
inline int crossing_excludes_sos(const detail::CrossingFilter& f, int direction, const Point2& a,
                                 Rank ra, const Point2& b, Rank rb, const Point2& c, Rank rc,
                                 const Point2& d, Rank rd, const Point2& e, Rank re) {
  if (re == ra || re == rb) return 0;
  const int s = f.sign(c, d);
  return s != 0 ? s * direction : detail::crossing_sos_exact(a, ra, b, rb, c, rc, d, rd, e, re, direction);
}

}  // namespace fast

}  // namespace strata::geom
