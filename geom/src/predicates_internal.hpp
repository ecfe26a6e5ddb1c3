// The two stages of each predicate, exposed for tests and strata-bench only: the
// floating-point filter (returns +1/-1 when its error bound proves the sign, 0 when it
// cannot decide) and the exact evaluation (always the exact sign).
#pragma once

#include "predicates_inline.hpp"  // orient2d_filter, incircle_filter (inline), orient2d_exact
#include "strata/geom/point.hpp"

namespace strata::geom::detail {

int incircle_exact(const Point2& a, const Point2& b, const Point2& c, const Point2& d);
int orient3d_filter(const Point3& a, const Point3& b, const Point3& c, const Point3& d);
int orient3d_exact(const Point3& a, const Point3& b, const Point3& c, const Point3& d);
int insphere_filter(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                    const Point3& e);
int insphere_exact(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                   const Point3& e);
int cross_filter(const Point2& a, const Point2& b, const Point2& c, const Point2& d);
int cross_exact(const Point2& a, const Point2& b, const Point2& c, const Point2& d);

/// Unperturbed sign of the lifted determinant behind nearer_to_circumcenter_sos (before
/// the orientation factor): D4(a,b,c,v) - D4(a,b,c,w), D4 = det[(x, y, x^2+y^2, 1)].
int nearer_determinant_filter(const Point2& a, const Point2& b, const Point2& c,
                              const Point2& v, const Point2& w);
int nearer_determinant_exact(const Point2& a, const Point2& b, const Point2& c,
                             const Point2& v, const Point2& w);
/// Unperturbed sign of the determinant behind crossing_excludes_sos (before the factor
/// cross_of_differences(a,b,c,d)): D4(b,d,e,a) - D4(b,c,e,a).
int crossing_determinant_filter(const Point2& a, const Point2& b, const Point2& c,
                                const Point2& d, const Point2& e);
int crossing_determinant_exact(const Point2& a, const Point2& b, const Point2& c,
                               const Point2& d, const Point2& e);

}  // namespace strata::geom::detail
