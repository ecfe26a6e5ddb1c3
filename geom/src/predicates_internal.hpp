// The two stages of each predicate, exposed for tests and strata-bench only: the
// floating-point filter (returns +1/-1 when its error bound proves the sign, 0 when it
// cannot decide) and the exact evaluation (always the exact sign).
#pragma once

#include "predicates_cross_inline.hpp"  // cross, nearer and crossing filters (inline), cross_exact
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

/// The exact stages of the filters in predicates_cross_inline.hpp.
int nearer_determinant_exact(const Point2& a, const Point2& b, const Point2& c,
                             const Point2& v, const Point2& w);
int crossing_determinant_exact(const Point2& a, const Point2& b, const Point2& c,
                               const Point2& d, const Point2& e);

}  // namespace strata::geom::detail
