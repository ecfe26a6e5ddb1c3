// Exact geometric predicates, and their symbolically perturbed variants.
//
// Every combinatorial decision in strata is the sign of a polynomial in input
// coordinates, evaluated here: first in floating point with a proven error bound (the
// filter), and only when the filter cannot decide, exactly with expansion arithmetic
// (error-free sums and products; see src/expansion.hpp). No predicate ever looks at a
// rounded intermediate point (circumcenter, crossing) to decide.
//
// Exactness range: the result is the exact sign for inputs whose coordinates satisfy
// geom::in_exact_range() (point.hpp). The filter's bounds and the exact path both rely on
// that range: coordinates are multiples of 2^-202, so every product up to degree 5 is a
// multiple of 2^-1010 (a normal double: no underflow anywhere) and below 2^770 (no
// overflow). Callers validate the range once, on input (the readers, the triangulation
// and the reconstruction entry point all do). Outside the range a call that reaches the
// exact stage throws std::domain_error rather than return a wrong sign (overflow always
// gets there: it makes the filter's bound infinite or NaN).
//
// ---------------------------------------------------------------------------------
// Symbolic perturbation (one scheme for the 2D and the cross-plane predicates)
//
// Each point p carries a rank r(p) (its index; ranks are distinct for distinct points).
// The predicates on circles and spheres are signs of determinants with one "lifted"
// column h(p) = |p|^2. The perturbed variants (suffix _sos) replace it by
//
//     h(p) = |p|^2 + eps^(r(p)+1),   eps > 0 infinitesimal,
//
// so a point of smaller rank is perturbed infinitely more than one of larger rank. Only
// the lifting is perturbed, never x, y or z: orient2d and orient3d are unperturbed, and
// zero from them means exactly collinear / coplanar (a real configuration the
// triangulation handles combinatorially). Because each point appears in one row of a
// determinant, the perturbed determinant is linear in the eps terms: if its exact value
// is zero, its sign is that of the cofactor of h(p) for the first point p, in increasing
// rank, whose cofactor is non-zero. The cofactors are orientations of the other points,
// so a perturbed predicate is zero only when those are all zero (all points collinear
// in 2D, coplanar in 3D), which the documentation of each function states.
//
// Geometrically this is the Delaunay triangulation of points with infinitesimal weights
// (a power diagram): it exists and is unique for any set of distinct points that is not
// all collinear, every point is a vertex, and no four lifted points are cospherical.
// The cross-plane predicates below are the same lifted determinants for points of two
// parallel planes (the z terms cancel), so the Delaunay triangulation DT(S_i) of each
// plane is exactly the restriction to plane i of the perturbed Delaunay
// tetrahedrization of S_1 u S_2. slab3d gives points of section k ranks
// (k << 40) | (index << 8), which restricted to one plane is the order of that plane's
// own vertex indices (a copy of a section fills the low 8 bits: slab3d/src/plane_mesh.hpp).
// ---------------------------------------------------------------------------------
#pragma once

#include "strata/geom/point.hpp"

namespace strata::geom {

// ---- Exact, unperturbed signs (+1, 0, -1) -----------------------------------------

/// +1 if a, b, c turn counter-clockwise, -1 if clockwise, 0 if collinear.
int orient2d(const Point2& a, const Point2& b, const Point2& c);

/// +1 if d lies inside the circle through a, b, c when a, b, c are counter-clockwise
/// (the sign flips when they are clockwise), -1 outside, 0 on the circle (or a, b, c
/// collinear and d on their line). Equals the sign of det[(x, y, x^2+y^2, 1)] over the
/// rows a, b, c, d.
int incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d);

/// +1 if d lies below the plane through a, b, c, where a, b, c appear counter-clockwise
/// seen from above (from +z when the plane is horizontal); -1 above; 0 coplanar. Equals
/// the sign of det[a-d; b-d; c-d]. A tetrahedron abcd is positively oriented when > 0.
int orient3d(const Point3& a, const Point3& b, const Point3& c, const Point3& d);

/// +1 if e lies inside the sphere through a, b, c, d when orient3d(a, b, c, d) > 0 (the
/// sign flips when it is < 0), -1 outside, 0 on the sphere.
int insphere(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
             const Point3& e);

/// Sign of the cross product (b - a) x (d - c): +1 when turning from direction ab to
/// direction cd is counter-clockwise, 0 when ab and cd are parallel.
int cross_of_differences(const Point2& a, const Point2& b, const Point2& c, const Point2& d);

// ---- Perturbed signs (never zero on non-degenerate arguments) ----------------------

/// incircle() with the perturbed lifting. Zero only if a, b, c, d are all collinear, or
/// two arguments have the same rank (the same point given twice: two equal rows). Distinct
/// points must have distinct ranks.
int incircle_sos(const Point2& a, Rank ra, const Point2& b, Rank rb, const Point2& c, Rank rc,
                 const Point2& d, Rank rd);

/// insphere() with the perturbed lifting h = x^2 + y^2 + z^2 + eps^(rank+1). Zero only if
/// the five points are coplanar, or two arguments have the same rank (equal rows).
int insphere_sos(const Point3& a, Rank ra, const Point3& b, Rank rb, const Point3& c, Rank rc,
                 const Point3& d, Rank rd, const Point3& e, Rank re);

// ---- Cross-plane predicates (graph G of two overlaid Voronoi diagrams) -------------
//
// All points are given by their (x, y); which plane a point lies in only matters through
// which arguments are compared with which. "Power distance" of a point X of the plane to
// a site p is |X - p|^2 + eps^(r(p)+1): the perturbed Voronoi diagram of a plane is the
// diagram of these distances, dual to the perturbed Delaunay triangulation.

/// For a triangle a, b, c of one plane and two sites v, w of the other plane: +1 if v is
/// strictly nearer (in perturbed power distance) than w to the centre of the (perturbed)
/// circle through a, b, c; -1 if w is nearer. Zero only if a, b, c are collinear or v and
/// w are the same site. This selects the apex of a t1 tetrahedron: the site nearest to
/// the circumcentre of its facet. Equals the sign of
/// (incircle(a,b,c,v) - incircle(a,b,c,w)) * orient2d(a,b,c) with lifted perturbation.
int nearer_to_circumcenter_sos(const Point2& a, Rank ra, const Point2& b, Rank rb,
                               const Point2& c, Rank rc, const Point2& v, Rank rv,
                               const Point2& w, Rank rw);

/// Let X be the point of the plane at equal power distance from a and b and at equal
/// power distance from c and d (the crossing of the bisector of ab, an edge of one plane,
/// with the bisector of cd, an edge of the other). For a site e of the same plane as a
/// and b: +1 if e's power distance to X exceeds a's (e is outside the circle centred at
/// X through a and b, so X lies on e's far side of the Voronoi edge of ab), -1 if it is
/// smaller. Returns 0 when ab and cd are parallel (the perturbed bisectors are parallel
/// and never cross), or when e is a or b (same rank) -- and only then. The tetrahedron abcd (a t12)
/// is Delaunay iff crossing_excludes_sos(a,b,c,d,e) > 0 for both vertices e opposite ab
/// in DT(plane of ab) and crossing_excludes_sos(c,d,a,b,g) > 0 for both vertices g
/// opposite cd in DT(plane of cd) (a side with no opposite vertex, on the hull, imposes
/// nothing).
int crossing_excludes_sos(const Point2& a, Rank ra, const Point2& b, Rank rb, const Point2& c,
                          Rank rc, const Point2& d, Rank rd, const Point2& e, Rank re);

}  // namespace strata::geom
