// Independent exact evaluator of every predicate of geom/predicates.hpp, for the tests,
// the fuzzers and the benchmark. Written from the header's definitions only, without
// looking at geom/src/, and by different formulas where possible:
//
//  * Each double is m * 2^e exactly. All coordinates of one call are scaled by a common
//    power of two into integers (BigInt), which multiplies every column of a determinant
//    by a positive constant and so keeps every sign.
//  * orient2d, incircle, orient3d, insphere are determinants over rows (x, y, [z], [h], 1)
//    with h = |p|^2, evaluated by Laplace expansion along the h column (or the last
//    column) on untranslated coordinates.
//  * The _sos variants: the same determinant with h = |p|^2 + eps^(rank+1); its exact
//    value, then the cofactor of h for each point in increasing rank (cofactors of points
//    of equal rank are summed, as their eps terms are the same symbol).
//  * The cross-plane predicates are evaluated from their geometric definitions: the
//    perturbed circumcentre / bisector crossing X is solved by Cramer's rule as an affine
//    function of the eps symbols (exact: the system matrix is unperturbed), then the power
//    distances |X - p|^2 + eps_p are compared directly.
//
// Valid for any finite doubles whose exact integer images fit the BigInt capacity, which
// includes geom::in_exact_range(); throws std::overflow_error otherwise, never guesses.
#pragma once

#include <string>

#include "strata/geom/point.hpp"

namespace strata::test::exact {

int orient2d(const geom::Point2& a, const geom::Point2& b, const geom::Point2& c);
int incircle(const geom::Point2& a, const geom::Point2& b, const geom::Point2& c,
             const geom::Point2& d);
int orient3d(const geom::Point3& a, const geom::Point3& b, const geom::Point3& c,
             const geom::Point3& d);
int insphere(const geom::Point3& a, const geom::Point3& b, const geom::Point3& c,
             const geom::Point3& d, const geom::Point3& e);
int cross_of_differences(const geom::Point2& a, const geom::Point2& b, const geom::Point2& c,
                         const geom::Point2& d);

int incircle_sos(const geom::Point2& a, geom::Rank ra, const geom::Point2& b, geom::Rank rb,
                 const geom::Point2& c, geom::Rank rc, const geom::Point2& d, geom::Rank rd);
int insphere_sos(const geom::Point3& a, geom::Rank ra, const geom::Point3& b, geom::Rank rb,
                 const geom::Point3& c, geom::Rank rc, const geom::Point3& d, geom::Rank rd,
                 const geom::Point3& e, geom::Rank re);

int nearer_to_circumcenter_sos(const geom::Point2& a, geom::Rank ra, const geom::Point2& b,
                               geom::Rank rb, const geom::Point2& c, geom::Rank rc,
                               const geom::Point2& v, geom::Rank rv, const geom::Point2& w,
                               geom::Rank rw);
int crossing_excludes_sos(const geom::Point2& a, geom::Rank ra, const geom::Point2& b,
                          geom::Rank rb, const geom::Point2& c, geom::Rank rc,
                          const geom::Point2& d, geom::Rank rd, const geom::Point2& e,
                          geom::Rank re);

/// "{0x1.8p-1, -0x1p+3}" -- exact hex-float text for failure reports.
std::string hex(const geom::Point2& p);
std::string hex(const geom::Point3& p);

}  // namespace strata::test::exact
