// The refined plane (steps (a)-(d)): validate() after each step on phantom-like contours,
// classification against an independent even-odd test, skeleton properties, errors.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "check.hpp"
#include "d2d_brute.hpp"
#include "d2d_shapes.hpp"
#include "strata/delaunay2d/plane.hpp"
#include "strata/geom/predicates.hpp"

using namespace strata::delaunay2d;
using strata::geom::Contour;
using strata::geom::Point2;
using namespace strata::test;

namespace {

void require_valid(const PlaneTriangulation& p, const char* what) {
  const Validation v = p.validate();
  if (!v.ok) std::fprintf(stderr, "%s: %s\n", what, v.message.c_str());
  REQUIRE(v.ok);
}

// Even-odd parity of q against the refined contour pieces (exact orient2d, half-open
// rule on y); q must not lie on a piece.
bool inside_by_crossings(const PlaneTriangulation& p, const Point2& q) {
  bool in = false;
  for (const ContourEdge& e : p.contour_edges()) {
    const Point2& a = p.point(e.a);
    const Point2& b = p.point(e.b);
    if ((a.y > q.y) == (b.y > q.y)) continue;
    // Crossing of the ray to +x: q is left of the upward-directed segment.
    const int o = a.y < b.y ? strata::geom::orient2d(a, b, q) : strata::geom::orient2d(b, a, q);
    if (o > 0) in = !in;
  }
  return in;
}

// Every finite triangle whose centroid is strictly inside it: is_inside agrees with the
// even-odd crossing count.
std::size_t check_classification(const PlaneTriangulation& p) {
  const Triangulation& t = p.triangulation();
  std::size_t checked = 0;
  const std::size_t stride = std::max<std::size_t>(1, t.triangle_count() / 400);
  for (TriangleId i = 0; i < t.triangle_count(); i += static_cast<TriangleId>(stride)) {
    if (t.is_infinite(i)) {
      CHECK(!p.is_inside(i));
      continue;
    }
    const auto& v = t.triangle(i).v;
    const Point2 a = t.point(v[0]), b = t.point(v[1]), c = t.point(v[2]);
    const Point2 g{(a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3};
    if (strata::geom::orient2d(a, b, g) <= 0 || strata::geom::orient2d(b, c, g) <= 0 ||
        strata::geom::orient2d(c, a, g) <= 0) {
      continue;
    }
    CHECK_EQ(p.is_inside(i), inside_by_crossings(p, g));
    ++checked;
  }
  return checked;
}

double contour_distance(const PlaneTriangulation& p, const Point2& q) {
  double best = INFINITY;
  for (const ContourEdge& e : p.contour_edges()) {
    const Point2& a = p.point(e.a);
    const Point2& b = p.point(e.b);
    const double dx = b.x - a.x, dy = b.y - a.y;
    double s = ((q.x - a.x) * dx + (q.y - a.y) * dy) / (dx * dx + dy * dy);
    s = std::clamp(s, 0.0, 1.0);
    best = std::min(best, std::hypot(q.x - a.x - s * dx, q.y - a.y - s * dy));
  }
  return best;
}

// After (c): the Voronoi vertex of every inside triangle lies in the region (or on its
// boundary up to rounding: right triangles made by (c) have it on the contour).
void check_ivs_inside(const PlaneTriangulation& p, double scale) {
  const Triangulation& t = p.triangulation();
  for (TriangleId i = 0; i < t.triangle_count(); ++i) {
    if (!p.is_inside(i)) continue;
    const Point2 c = p.circumcenter(i);
    if (!inside_by_crossings(p, c)) {
      const double d = contour_distance(p, c);
      if (!(d <= 1e-9 * scale)) std::fprintf(stderr, "circumcentre %g outside\n", d);
      CHECK(d <= 1e-9 * scale);
    }
  }
}

std::size_t real_edge_count(const Triangulation& t) {
  std::size_t e = 0;
  for (TriangleId i = 0; i < t.triangle_count(); ++i) {
    const Triangle& tr = t.triangle(i);
    for (int k = 0; k < 3; ++k) {
      const VertexId a = tr.v[(k + 1) % 3], b = tr.v[(k + 2) % 3];
      if (a != kInfiniteVertex && b != kInfiniteVertex && a < b) ++e;
    }
  }
  return e;
}

// The contour pieces whose inside triangle has an obtuse angle opposite them (exact:
// (a - c) . (b - c) < 0 as a cross product with b, c turned by 90 degrees).
std::size_t obtuse_pieces_left(const PlaneTriangulation& p) {
  std::size_t count = 0;
  for (const ContourEdge& e : p.contour_edges()) {
    const Triangle& t = p.triangulation().triangle(e.inside);
    VertexId c = kInfiniteVertex;
    for (const VertexId v : t.v) {
      if (v != e.a && v != e.b) c = v;
    }
    const Point2 pa = p.point(e.a), pb = p.point(e.b), pc = p.point(c);
    count += strata::geom::cross_of_differences(pc, pa, {-pc.y, pc.x}, {-pb.y, pb.x}) < 0;
  }
  return count;
}

void check_plane(const std::vector<Contour>& contours, const char* what, double scale) {
  for (const bool coarse : {true, false}) {
    PlaneOptions only_a;
    only_a.containment = false;
    only_a.obtuse = false;
    only_a.coarse_to_fine = coarse;
    const PlaneTriangulation a(contours, 0.0, only_a);
    require_valid(a, what);
    PlaneOptions only_ab = only_a;
    only_ab.containment = true;
    const PlaneTriangulation ab(contours, 0.0, only_ab);
    require_valid(ab, what);
    CHECK(check_classification(ab) > 0);
    PlaneOptions all;
    all.coarse_to_fine = coarse;
    const PlaneTriangulation abc(contours, 0.0, all);
    require_valid(abc, what);
    CHECK(check_classification(abc) > 0);
    CHECK_EQ(abc.stats().unresolved_obtuse, 0u);
    CHECK_EQ(abc.stats().unresolved_obtuse, obtuse_pieces_left(abc));
    check_ivs_inside(abc, scale);
    // Every real edge is exactly one of contour / inside (IVS) / outside (EVS).
    CHECK_EQ(abc.internal_skeleton().size() + abc.external_skeleton().size() +
                 abc.contour_edges().size(),
             real_edge_count(abc.triangulation()));
    for (const VoronoiEdge& e : abc.internal_skeleton()) {
      CHECK(abc.is_inside(e.t0) && abc.is_inside(e.t1));
      CHECK(abc.triangulation().find_edge(e.a, e.b) == e.t0);
    }
    for (const VoronoiEdge& e : abc.external_skeleton()) {
      CHECK(!abc.is_inside(e.t0) && !abc.is_inside(e.t1) &&
            !abc.triangulation().is_infinite(e.t0));
    }
    // Kinds: added points are tagged and lie on their contour's pieces.
    std::size_t containment = 0, obtuse = 0;
    for (VertexId v = 0; v < abc.vertex_count(); ++v) {
      containment += abc.kind(v) == VertexKind::Containment;
      obtuse += abc.kind(v) == VertexKind::Obtuse;
    }
    CHECK_EQ(containment, abc.stats().added_containment);
    CHECK_EQ(obtuse, abc.stats().added_obtuse);
    CHECK_EQ(abc.vertex_count(), abc.stats().contour_vertices + containment + obtuse);
    // (a) does not depend on the insertion order (ranks are the ids, reserved up front),
    // and is the brute-force Delaunay triangulation for small inputs.
    if (a.vertex_count() <= 60) {
      CHECK(triangle_set(a.triangulation()) ==
            brute_force_delaunay(a.triangulation().points()));
    }
    CHECK(triangle_set(a.triangulation()) ==
          triangle_set(Triangulation::from_points(a.triangulation().points())));
  }
}

// The external skeleton of a neighbour with two circles of `points` vertices side by side
// in box (two branches: its segments separate them), clipped to box.
std::vector<Segment2> two_branch_skeleton(const Box& box, int points) {
  const double r = (box.hi.x - box.lo.x) / 5;
  const double cy = (box.lo.y + box.hi.y) / 2;
  const PlaneTriangulation other(
      {circle(box.lo.x + 1.2 * r, cy, r, points), circle(box.hi.x - 1.2 * r, cy, r, points)}, 1.0);
  return other.external_skeleton_segments(box);
}

}  // namespace

STRATA_TEST(square_and_triangle) {
  check_plane({Contour{{{0, 0}, {4, 0}, {4, 4}, {0, 4}}}}, "square", 4);
  check_plane({Contour{{{0, 0}, {0, 4}, {4, 4}, {4, 0}}}}, "square cw", 4);
  check_plane({Contour{{{0, 0}, {10, 0}, {5, 0.5}}}}, "flat triangle", 10);
}

STRATA_TEST(circles_and_nested_rings) {
  check_plane({circle(0, 0, 10, 64)}, "circle", 10);
  check_plane({circle(0, 0, 10, 2000)}, "fine circle", 10);
  check_plane({circle(0, 0, 10, 64), reversed(circle(0.5, 0, 6, 40)), circle(0, 0.3, 3, 30),
               reversed(circle(0, 0, 1, 12))},
              "nested rings", 10);
  check_plane({circle(0, 0, 1, 30), circle(2.5, 0, 1, 30), circle(0, 2.5, 1, 7)}, "three disks",
              4);
}

STRATA_TEST(stars_with_sharp_spikes_terminate) {
  check_plane({star(0, 0, 3, 10, 6, 20.0)}, "star tip 20", 10);
  for (const double tip : {5.0, 1.0, 0.5, 0.1, 0.01}) {
    const std::string what = "star tip " + std::to_string(tip);
    check_plane({star(0, 0, 3, 10, 12, tip)}, what.c_str(), 10);
    const PlaneTriangulation crowded({star(0, 0, 3, 10, 12, tip, 6)}, 0.0);
    require_valid(crowded, (what + " subdivided").c_str());
    CHECK(crowded.stats().added_containment > 0);
    std::fprintf(stderr, "%s subdivided: %zu containment, %zu obtuse points\n", what.c_str(),
                 crowded.stats().added_containment, crowded.stats().added_obtuse);
    check_plane({star(0, 0, 3, 10, 12, tip, 3)}, what.c_str(), 10);
  }
  check_plane({star(0, 0, 2, 10, 40, 1.0), reversed(circle(0, 0, 1, 20))}, "star with hole", 10);
}

STRATA_TEST(combs) {
  check_plane({comb(8, 1, 1, 10, 2)}, "comb", 20);
  check_plane({comb(20, 0.25, 0.05, 30, 1)}, "thin comb", 30);
}

STRATA_TEST(pixel_traced_shapes) {
  const auto disk = traced_disk(12);
  REQUIRE(disk.size() == 1);
  check_plane(disk, "traced disk", 12);
  const auto ring = traced_annulus(14, 7);
  REQUIRE(ring.size() == 2);
  check_plane(ring, "traced annulus", 14);
}

STRATA_TEST(duplicates_and_degenerate_contours) {
  // Consecutive duplicates (also first == last) are merged and counted.
  const Contour dup{{{0, 0}, {0, 0}, {4, 0}, {4, 4}, {4, 4}, {0, 4}, {0, 0}}};
  const PlaneTriangulation p({dup}, 1.5);
  require_valid(p, "merged duplicates");
  CHECK_EQ(p.stats().merged_duplicates, 3u);
  CHECK_EQ(p.stats().contour_vertices, 4u);
  CHECK_EQ(p.contour_vertex(0, 1), p.contour_vertex(0, 0));
  CHECK_EQ(p.contour_vertex(0, 6), p.contour_vertex(0, 0));
  CHECK_EQ(p.z(), 1.5);
  // Degenerate contours are typed errors naming the contour.
  const auto throws_degenerate = [](const std::vector<Contour>& cs, std::uint32_t contour) {
    try {
      PlaneTriangulation q(cs, 0.0);
    } catch (const DegenerateContourError& e) {
      return e.contour() == contour;
    }
    return false;
  };
  CHECK(throws_degenerate({Contour{{{0, 0}, {1, 0}, {0, 0}}}}, 0));
  CHECK(throws_degenerate({circle(0, 0, 10, 8), Contour{{{0, 0}, {1, 1}, {2, 2}}}}, 1));
  CHECK(throws_degenerate({Contour{{{0, 0}, {4, 0}, {2, 2}, {4, 4}, {0, 4}, {2, 2}}}}, 0));
  CHECK(throws_degenerate({Contour{{{0, 0}, {4, 0}, {4, 4}}}, Contour{{{4, 4}, {8, 4}, {8, 8}}}},
                          1));
  CHECK(throws_degenerate({Contour{}}, 0));
  CHECK_THROWS(PlaneTriangulation({Contour{{{0, 0}, {1e200, 0}, {0, 1}}}}, 0.0));
  // Crossing contours: containment cannot finish; a typed error, not a hang.
  bool refinement_error = false;
  try {
    PlaneTriangulation q({Contour{{{0, 0}, {4, 0}, {4, 4}, {0, 4}}},
                          Contour{{{2, 2}, {6, 2}, {6, 6}, {2, 6}}}},
                         0.0);
  } catch (const RefinementError&) {
    refinement_error = true;
  }
  CHECK(refinement_error);
  // An empty section is an empty plane.
  const PlaneTriangulation empty(std::vector<Contour>{}, 0.0);
  CHECK(empty.validate().ok);
  CHECK_EQ(empty.vertex_count(), 0u);
}

STRATA_TEST(contour_order_location_is_constant_time) {
  // A long smooth contour of varying curvature: coarse-to-fine with contour-neighbour
  // hints keeps both the walk and the flips O(1) per vertex.
  Contour c;
  const int n = 50000;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * 3.14159265358979323846 * i / n;
    c.points.push_back({std::cos(a) * (1 + 0.1 * std::sin(7 * a)), std::sin(a)});
  }
  PlaneOptions only_a;
  only_a.containment = false;
  only_a.obtuse = false;
  const PlaneTriangulation p({c}, 0.0, only_a);
  require_valid(p, "smooth contour");
  const double walk = double(p.stats().walk_steps) / double(p.stats().insertions);
  const double flips = double(p.triangulation().stats().flips) / n;
  std::fprintf(stderr, "mean walk %.2f, flips %.2f per vertex\n", walk, flips);
  CHECK(walk < 4.0);
  CHECK(flips < 6.0);
}

STRATA_TEST(separating_skeleton_splits_the_contour_pieces_it_crosses) {
  // Plane A: two disks at x = 7 and x = 23; its EVS between them is the line x = 15. Plane
  // B: a 30 x 10 rectangle with vertices every 10, so no vertex lies on x = 15. Step (d)
  // must split B's pieces (10,0)-(20,0) and (20,10)-(10,10) where x = 15 crosses them.
  const PlaneTriangulation a({circle(7, 5, 4, 24), circle(23, 5, 4, 24)}, 0.0);
  require_valid(a, "plane A");
  const PlaneTriangulation lone({circle(7, 5, 4, 24)}, 0.0);
  Contour rect;
  for (double x = 0; x < 30; x += 10) rect.points.push_back({x, 0});
  for (double x = 30; x > 0; x -= 10) rect.points.push_back({x, 10});
  PlaneTriangulation b({rect}, 1.0);
  require_valid(b, "plane B");
  const Box box = b.bounding_box();
  for (const Segment2& s : lone.external_skeleton_segments(box)) CHECK(!s.separates);
  const auto segments = a.external_skeleton_segments(box);
  std::size_t separating = 0;
  for (const Segment2& s : segments) {
    if (!s.separates) continue;
    ++separating;
    CHECK(std::fabs(s.a.x - 15) < 1e-9 && std::fabs(s.b.x - 15) < 1e-9);
  }
  CHECK(separating > 0);
  b.add_skeleton_points(segments);
  require_valid(b, "plane B after (d)");
  int on_bottom = 0, on_top = 0;
  for (VertexId v = 0; v < b.vertex_count(); ++v) {
    if (b.kind(v) != VertexKind::Containment) continue;
    const Point2& p = b.point(v);
    if (std::fabs(p.x - 15) < 1e-9 && p.y == 0) ++on_bottom;
    if (std::fabs(p.x - 15) < 1e-9 && p.y == 10) ++on_top;
  }
  CHECK_EQ(on_bottom, 1);
  CHECK_EQ(on_top, 1);
  check_classification(b);
}

STRATA_TEST(separating_segment_from_a_hull_piece_splits_it_walked_either_way) {
  // B: the 30 x 10 rectangle above; its piece (10,0)-(20,0) is on the hull and on the
  // bounding box (where clipped segments end). A separating segment from the middle of
  // that piece into B crosses no piece on the way from it (a walk finds a crossing when it
  // leaves a triangle by a piece): only the walk from its other end reaches the piece. So
  // either orientation of the segment splits the piece at (15, 0), and nothing else.
  Contour rect;
  for (double x = 0; x < 30; x += 10) rect.points.push_back({x, 0});
  for (double x = 30; x > 0; x -= 10) rect.points.push_back({x, 10});
  for (int reversed = 0; reversed < 2; ++reversed) {
    PlaneTriangulation b({rect}, 1.0);
    require_valid(b, "plane B");
    const std::size_t before = b.vertex_count();
    Segment2 s{{15, 0}, {15, 5}, true};
    if (reversed) std::swap(s.a, s.b);
    b.add_skeleton_points({s});
    require_valid(b, "plane B after (d)");
    int at_crossing = 0, other = 0;
    for (VertexId v = 0; v < b.vertex_count(); ++v) {
      if (b.kind(v) != VertexKind::Containment) continue;
      const Point2& p = b.point(v);
      if (p.x == 15 && p.y == 0) {
        ++at_crossing;
      } else if (v >= before) {
        ++other;
      }
    }
    CHECK_EQ(at_crossing, 1);
    CHECK_EQ(other, 0);
    check_classification(b);
  }
}

STRATA_TEST(skeleton_points_follow_the_neighbours_evs) {
  // Plane A: two disks side by side; plane B: one blob covering both. The EVS of A,
  // projected on B, separates the two lobes; (d) puts points along it inside B.
  const PlaneTriangulation a({circle(-2, 0, 1.5, 60), circle(2, 0, 1.5, 60)}, 0.0);
  require_valid(a, "plane A");
  PlaneTriangulation b({circle(0, 0, 4, 120)}, 1.0);
  require_valid(b, "plane B");
  Box box = b.bounding_box();
  const auto segments = a.external_skeleton_segments(box);
  REQUIRE(!segments.empty());
  for (const Segment2& s : segments) {
    CHECK(s.a.x >= box.lo.x && s.a.x <= box.hi.x && s.b.y >= box.lo.y && s.b.y <= box.hi.y);
  }
  const std::size_t before = b.vertex_count();
  const std::size_t added = b.add_skeleton_points(segments);
  require_valid(b, "plane B after (d)");
  CHECK(added > 0);
  CHECK_EQ(b.stats().added_skeleton, added);
  std::size_t skeleton = 0;
  for (VertexId v = 0; v < b.vertex_count(); ++v) {
    if (b.kind(v) != VertexKind::Skeleton) continue;
    ++skeleton;
    CHECK_EQ(b.contour(v), kNoContour);
    CHECK(inside_by_crossings(b, b.point(v)));
    CHECK(contour_distance(b, b.point(v)) > 0.05);
    // Along the separating line x = 0 (the bisector of the two disks).
    CHECK(std::fabs(b.point(v).x) < 0.5);
  }
  CHECK_EQ(skeleton, added);
  CHECK(b.vertex_count() >= before + added);
  check_classification(b);
  CHECK_EQ(b.stats().unresolved_obtuse, 0u);
  // Far-away or degenerate segments change nothing.
  PlaneTriangulation c({circle(0, 0, 4, 120)}, 1.0);
  CHECK_EQ(c.add_skeleton_points({Segment2{{100, 100}, {200, 100}}, Segment2{{0, 0}, {0, 0}}}),
           0u);
  require_valid(c, "untouched");
}

STRATA_TEST(skeleton_points_on_random_planes) {
  // Random shapes crossed by random segments and by another shape's EVS: (d) keeps every
  // invariant, its points lie inside the region, away from the contour, and spaced.
  Rng rng(21);
  for (int round = 0; round < 60; ++round) {
    std::vector<Contour> cs;
    switch (round % 4) {
      case 0: cs = {star(0, 0, 3, 10, 5 + int(rng.below(4)), 1 + 8 * rng.unit(), int(rng.below(3)))}; break;
      case 1: cs = {comb(3 + int(rng.below(6)), 1, 0.5 + rng.unit(), 6, 1)}; break;
      case 2: cs = traced_annulus(9 + int(rng.below(4)), 3 + int(rng.below(3))); break;
      default: cs = {circle(0, 0, 8, 20 + int(rng.below(80))), reversed(circle(1, 0, 3, 12))}; break;
    }
    PlaneTriangulation p(cs, 0.0);
    require_valid(p, "before (d)");
    const Box box = p.bounding_box();
    std::vector<Segment2> segments;
    const auto random_point = [&] {
      return Point2{box.lo.x + (box.hi.x - box.lo.x) * (1.4 * rng.unit() - 0.2),
                    box.lo.y + (box.hi.y - box.lo.y) * (1.4 * rng.unit() - 0.2)};
    };
    for (int k = 0; k < 6; ++k) segments.push_back({random_point(), random_point()});
    const auto evs = two_branch_skeleton(box, 30);
    segments.insert(segments.end(), evs.begin(), evs.end());
    const std::size_t added = p.add_skeleton_points(segments);
    require_valid(p, "after (d)");
    check_classification(p);
    check_ivs_inside(p, 10);
    CHECK_EQ(p.stats().unresolved_obtuse, 0u);
    std::vector<Point2> skeleton;
    for (VertexId v = 0; v < p.vertex_count(); ++v) {
      if (p.kind(v) != VertexKind::Skeleton) continue;
      skeleton.push_back(p.point(v));
      CHECK(inside_by_crossings(p, p.point(v)));
      CHECK(contour_distance(p, p.point(v)) > 0);
    }
    CHECK_EQ(skeleton.size(), added);
    for (std::size_t i = 0; i < skeleton.size(); ++i) {
      for (std::size_t j = i + 1; j < skeleton.size(); ++j) CHECK(!(skeleton[i] == skeleton[j]));
    }
  }
}

STRATA_TEST(skeleton_points_do_not_depend_on_where_the_walks_start) {
  // Step (d) locates its samples canonically: a point on an edge, on a vertex or beyond
  // the hull gets the same triangle whichever triangle the walk to it starts from. So
  // segments that add nothing (short ones beyond the hull, in the corners of the box),
  // walked in among the others, change where the next walks start but not the result.
  // Pixel-traced shapes crossed along grid lines and diagonals put samples exactly on
  // edges and vertices.
  Rng rng(77);
  int compared = 0;
  for (int round = 0; round < 24; ++round) {
    // (Each draw in its own statement: the order of evaluation of arguments is unspecified.)
    std::vector<Contour> cs;
    if (round % 2 == 0) {
      const int outer = 7 + int(rng.below(5));
      const int inner = 2 + int(rng.below(3));
      cs = traced_annulus(outer, inner);
    } else {
      cs = {circle(0, 0, 8, 16 + int(rng.below(40)))};
    }
    PlaneTriangulation plain(cs, 0.0);
    PlaneTriangulation decoyed(cs, 0.0);
    const Box box = plain.bounding_box();
    std::vector<Segment2> segments;
    const auto grid = [&](double lo, double hi) {
      const double u = rng.unit();
      const double step = rng.below(2) ? 1.0 : 0.5;
      return std::floor(lo) + std::floor((hi - lo + 1) * u) * step;
    };
    for (int k = 0; k < 12; ++k) {
      const double x0 = grid(box.lo.x, box.hi.x), y0 = grid(box.lo.y, box.hi.y);
      const double x1 = grid(box.lo.x, box.hi.x), y1 = grid(box.lo.y, box.hi.y);
      switch (k % 3) {
        case 0: segments.push_back({{x0, y0}, {x1, y0}, k % 2 == 0}); break;   // along a row
        case 1: segments.push_back({{x0, y0}, {x0, y1}, k % 2 == 0}); break;   // a column
        default: segments.push_back({{x0, y0}, {x0 + (y1 - y0), y1}, true}); break;  // diagonal
      }
    }
    const auto evs = two_branch_skeleton(box, 24);
    segments.insert(segments.end(), evs.begin(), evs.end());
    // Decoys: tiny segments at the box's corners (beyond the hull of these shapes).
    std::vector<Segment2> with_decoys;
    const double e = (box.hi.x - box.lo.x) * 1e-3;
    for (std::size_t k = 0; k < segments.size(); ++k) {
      with_decoys.push_back(segments[k]);
      const Point2 corner{k % 2 ? box.lo.x : box.hi.x, (k / 2) % 2 ? box.lo.y : box.hi.y};
      const double sx = corner.x == box.lo.x ? 1 : -1, sy = corner.y == box.lo.y ? 1 : -1;
      with_decoys.push_back({{corner.x + sx * e, corner.y + sy * e},
                             {corner.x + 2 * sx * e, corner.y + 3 * sy * e}, k % 3 == 0});
    }
    const std::size_t added = plain.add_skeleton_points(segments);
    CHECK_EQ(decoyed.add_skeleton_points(with_decoys), added);
    require_valid(decoyed, "after (d) with decoys");
    CHECK_EQ(decoyed.vertex_count(), plain.vertex_count());
    if (decoyed.vertex_count() != plain.vertex_count()) continue;
    int different = 0;
    for (VertexId v = 0; v < plain.vertex_count(); ++v) {
      if (!(decoyed.point(v) == plain.point(v)) || decoyed.kind(v) != plain.kind(v)) ++different;
    }
    CHECK_EQ(different, 0);
    CHECK_EQ(decoyed.stats().added_containment, plain.stats().added_containment);
    ++compared;
  }
  CHECK(compared > 0);
}

STRATA_TEST(skeleton_points_from_a_segment_entering_from_beyond_the_hull) {
  // The segment starts in a corner of the bounding box, beyond the hull, and crosses the
  // disk diagonally: the walk must enter the hull and sample the inside part only.
  PlaneTriangulation p({circle(0, 0, 4, 120)}, 0.0);
  const std::size_t added = p.add_skeleton_points({Segment2{{-3.95, -3.9}, {3.9, 3.95}}});
  require_valid(p, "after (d)");
  CHECK(added > 0);
  std::vector<Point2> pts;
  for (VertexId v = 0; v < p.vertex_count(); ++v) {
    if (p.kind(v) != VertexKind::Skeleton) continue;
    pts.push_back(p.point(v));
    CHECK(inside_by_crossings(p, p.point(v)));
    CHECK(std::fabs(p.point(v).x - p.point(v).y) < 0.1);  // on the segment's line
  }
  CHECK_EQ(pts.size(), added);
  // Spaced: fewer points than the inside length (8) over the smallest spacing step 1/1024.
  CHECK(added < 200);
  // A segment beyond the hull, parallel to a hull edge line, adds nothing.
  PlaneTriangulation q({circle(0, 0, 4, 120)}, 0.0);
  CHECK_EQ(q.add_skeleton_points({Segment2{{-3.99, -3.99}, {-3.99, 3.99}}}), 0u);
  require_valid(q, "untouched");
}

STRATA_TEST(steiner_points_keep_the_region) {
  // Points inside, outside, on a contour segment and on a vertex: the plane stays valid,
  // the classification stays the nesting parity (check_classification decides it by
  // crossings, independently), and only the non-duplicate points are counted.
  PlaneTriangulation p({circle(0, 0, 4, 40), circle(0, 0, 2, 24)}, 0.0);
  require_valid(p, "annulus");
  const std::size_t before = p.vertex_count();
  const Point2 on_vertex = p.point(p.contour_vertex(0, 3));
  const Point2 a = p.point(p.contour_vertex(0, 0)), b = p.point(p.contour_vertex(0, 1));
  const Point2 on_segment{0.5 * (a.x + b.x), 0.5 * (a.y + b.y)};
  const std::vector<Point2> points = {{3, 0.1}, {0.3, 0.2}, {6, 6}, on_segment, on_vertex, {3, 0.1}};
  const std::size_t added = p.add_steiner_points(points);
  require_valid(p, "annulus after Steiner points");
  CHECK_EQ(added, std::size_t{3});  // not the points on the contour, nor the repeat
  CHECK_EQ(p.stats().added_steiner, added);
  std::size_t steiner = 0;
  for (VertexId v = 0; v < p.vertex_count(); ++v) {
    if (p.kind(v) != VertexKind::Steiner) continue;
    ++steiner;
    CHECK_EQ(p.contour(v), kNoContour);
  }
  CHECK_EQ(steiner, added);
  CHECK(p.vertex_count() >= before + added);
  check_classification(p);
  CHECK_THROWS(p.add_steiner_points({{1e300, 0}}));
}

STRATA_TEST(random_polygons_validate) {
  // Star-shaped random polygons (radius varies per vertex), with random holes.
  Rng rng(11);
  for (int round = 0; round < 150; ++round) {
    const int n = 3 + static_cast<int>(rng.below(60));
    Contour c;
    for (int i = 0; i < n; ++i) {
      const double a = 2 * 3.14159265358979323846 * (i + 0.8 * rng.unit()) / n;
      const double r = 5 + 5 * rng.unit();
      c.points.push_back({r * std::cos(a), r * std::sin(a)});
    }
    std::vector<Contour> cs{c};
    double clearance = INFINITY;  // distance from the origin to the polygon
    for (int i = 0; i < n; ++i) {
      const Point2 p = c.points[i], q = c.points[(i + 1) % n];
      const double dx = q.x - p.x, dy = q.y - p.y;
      const double s = std::clamp(-(p.x * dx + p.y * dy) / (dx * dx + dy * dy), 0.0, 1.0);
      clearance = std::min(clearance, std::hypot(p.x + s * dx, p.y + s * dy));
    }
    if (rng.below(2) && clearance > 1) {
      cs.push_back(circle(0, 0, clearance * (0.3 + 0.6 * rng.unit()), 5 + int(rng.below(20))));
    }
    check_plane(cs, "random polygon", 10);
  }
}

// assign() into one object, plane after plane (larger, smaller, failing, empty): each time
// exactly what the constructor gives, and the arrays keep their capacity.
STRATA_TEST(assign_reuses_one_object_with_the_constructors_result) {
  const auto same = [](const PlaneTriangulation& x, const PlaneTriangulation& y) {
    const Triangulation& s = x.triangulation();
    const Triangulation& t = y.triangulation();
    if (s.points() != t.points() || s.triangle_count() != t.triangle_count()) return false;
    for (TriangleId i = 0; i < s.triangle_count(); ++i) {
      if (s.triangle(i).v != t.triangle(i).v || s.triangle(i).n != t.triangle(i).n) return false;
      if (x.is_inside(i) != y.is_inside(i)) return false;
      for (int k = 0; k < 3; ++k) {
        if (x.edge_kind(i, k) != y.edge_kind(i, k)) return false;
      }
    }
    for (VertexId v = 0; v < s.vertex_count(); ++v) {
      if (x.kind(v) != y.kind(v) || x.contour(v) != y.contour(v) ||
          x.next_on_contour(v) != y.next_on_contour(v)) {
        return false;
      }
    }
    return x.contour_edges().size() == y.contour_edges().size() &&
           x.stats().added_containment == y.stats().added_containment &&
           x.stats().added_obtuse == y.stats().added_obtuse &&
           x.stats().walk_steps == y.stats().walk_steps &&
           x.stats().merged_duplicates == y.stats().merged_duplicates && x.z() == y.z();
  };
  const std::vector<std::vector<Contour>> planes = {
      {circle(0, 0, 10, 400), reversed(circle(0.5, 0, 6, 200))},
      {star(0, 0, 3, 10, 12, 1.0)},
      traced_annulus(14, 7),
      {Contour{{{0, 0}, {0, 0}, {4, 0}, {4, 4}, {0, 4}, {0, 0}}}},
      {circle(0, 0, 1, 30), circle(2.5, 0, 1, 30), circle(0, 2.5, 1, 7)},
  };
  PlaneOptions only_a;
  only_a.containment = false;
  only_a.obtuse = false;
  PlaneTriangulation reused(std::vector<Contour>{}, 0.0);
  std::size_t capacity = 0;
  for (const PlaneOptions& options : {PlaneOptions{}, only_a}) {
    for (std::size_t k = 0; k < planes.size(); ++k) {
      const double z = 0.5 * double(k);
      reused.assign(planes[k], z, options);
      require_valid(reused, "assigned plane");
      CHECK(same(reused, PlaneTriangulation(planes[k], z, options)));
      // Memory is kept: the triangle array never shrinks below the largest plane so far.
      CHECK(reused.triangulation().triangles().capacity() >= capacity);
      capacity = std::max(capacity, reused.triangulation().triangle_count());
    }
  }
  // A failing assign leaves an empty, valid plane, which can be assigned again.
  CHECK_THROWS(reused.assign({Contour{{{0, 0}, {1, 0}, {0, 0}}}}, 0.0));
  CHECK_EQ(reused.vertex_count(), 0u);
  CHECK(reused.validate().ok);
  CHECK(reused.contour_edges().empty());
  reused.assign(planes[1], 2.0);
  CHECK(same(reused, PlaneTriangulation(planes[1], 2.0)));
  reused.assign({}, 3.0);
  CHECK_EQ(reused.vertex_count(), 0u);
  CHECK(reused.validate().ok);
}

STRATA_TEST(two_box_external_skeleton_equals_two_one_box_calls) {
  // The one-pass form for both neighbours gives, per box, the one-box form's segments in
  // its order, bit for bit: a box covering the plane, one cutting through it, one beside it (which only
  // rays may reach).
  const PlaneTriangulation a({circle(-2, 0, 1.5, 60), circle(2, 0, 1.5, 60), circle(0, 4, 1, 30)},
                             0.0);
  require_valid(a, "three disks");
  const Box boxes[] = {Box{{-10, -10}, {10, 10}}, Box{{-1, -3}, {0.5, 6}}, Box{{20, 20}, {30, 30}}};
  const auto same = [](const std::vector<Segment2>& x, const std::vector<Segment2>& y) {
    if (x.size() != y.size()) return false;
    for (std::size_t k = 0; k < x.size(); ++k) {
      if (!(x[k].a == y[k].a) || !(x[k].b == y[k].b) || x[k].separates != y[k].separates) {
        return false;
      }
    }
    return true;
  };
  std::size_t total = 0;
  for (const Box& b0 : boxes) {
    for (const Box& b1 : boxes) {
      std::vector<Segment2> s0{Segment2{}}, s1;  // replaced, not appended to
      a.external_skeleton_segments(b0, b1, s0, s1);
      CHECK(same(s0, a.external_skeleton_segments(b0)));
      CHECK(same(s1, a.external_skeleton_segments(b1)));
      total += s0.size() + s1.size();
    }
  }
  CHECK(total > 0);
}

STRATA_TEST_MAIN()
