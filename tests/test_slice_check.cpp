// io::check_slices: slice consistency of a surface mesh against a contour stack.
//
// strata's own reconstructions of the examples and of coarse phantoms (with refinement
// points on the contours) pass; meshes and stacks broken on purpose fail, each for its
// specific reason (a cap triangle removed, a contour moved by one ulp or one unit, a
// section added, a contour removed, the mesh moved by one ulp, inside out, a triangle
// crossing a plane, a vertex touching a plane outside its region, a boundary point off
// its segment); hand-built prisms whose slices are known by construction are the
// independent reference for the fan logic; and the command end to end.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "check.hpp"
#include "cli_run.hpp"
#include "mesh_builders.hpp"
#include "phantoms/phantoms.hpp"
#include "strata/geom/mesh_checks.hpp"
#include "strata/geom/predicates.hpp"
#include "strata/io/cnt.hpp"
#include "strata/io/mesh_io.hpp"
#include "strata/io/slice_check.hpp"
#include "strata/io/validate.hpp"
#include "strata/slab3d/reconstruct.hpp"

namespace g = strata::geom;
namespace io = strata::io;
namespace ph = strata::phantoms;
using io::SliceProblem;

namespace {

g::ContourStack example(const std::string& name) {
  return io::load_cnt(std::string(STRATA_EXAMPLES_DIR) + "/" + name + ".cnt").stack;
}

g::ContourStack phantom(const char* name, int points, int sections = 16) {
  ph::Options o;
  o.points = points;
  o.sections = sections;
  return ph::find_generator(name)->make(o).stack;
}

g::SurfaceMesh reconstruct(const g::ContourStack& stack) {
  strata::slab3d::ReconstructOptions ro;
  ro.threads = 1;
  ro.keep_tets = false;
  return strata::slab3d::reconstruct(stack, ro).surface;
}

// The first inconsistent section (or -1).
long first_bad(const io::SliceCheck& r) {
  for (const auto& s : r.sections)
    if (!s.consistent()) return static_cast<long>(s.section);
  return -1;
}

std::size_t total_boundary(const io::SliceCheck& r) {
  std::size_t n = 0;
  for (const auto& s : r.sections) n += s.boundary_edges;
  return n;
}

std::size_t vertices_of(const g::Section& s) {
  std::size_t n = 0;
  for (const auto& c : s.contours) n += c.points.size();
  return n;
}

// A section with at least `k` contours, the middle one among them.
std::size_t section_with_contours(const g::ContourStack& s, std::size_t k) {
  std::vector<std::size_t> found;
  for (std::size_t i = 0; i < s.sections.size(); ++i)
    if (s.sections[i].contours.size() >= k) found.push_back(i);
  REQUIRE(!found.empty());
  return found[found.size() / 2];
}

// Prism over a counter-clockwise polygon, star-shaped from its vertex 0, from z0 to z1;
// caps are fans from vertex 0, outward.
g::SurfaceMesh prism(const std::vector<g::Point2>& poly, double z0, double z1) {
  g::SurfaceMesh m;
  const auto n = static_cast<std::uint32_t>(poly.size());
  for (const auto& p : poly) m.vertices.push_back({p.x, p.y, z0});
  for (const auto& p : poly) m.vertices.push_back({p.x, p.y, z1});
  for (std::uint32_t k = 1; k + 1 < n; ++k) {
    m.triangles.push_back({0, k + 1, k});
    m.triangles.push_back({n, n + k, n + k + 1});
  }
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t j = (i + 1) % n;
    m.triangles.push_back({i, j, n + j});
    m.triangles.push_back({i, n + j, n + i});
  }
  return m;
}

g::ContourStack stack_of(const std::vector<g::Point2>& poly, const std::vector<double>& zs) {
  g::ContourStack s;
  for (const double z : zs) s.sections.push_back({z, {g::Contour{poly}}});
  return s;
}

const std::vector<g::Point2> kSquare = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};

// ---- an independent oracle: the slice at random points, by vertical ray parity ---------
//
// For a point X = (x, y) of plane z and a mesh no triangle of which crosses the plane, the
// solid is present just above X iff the vertical ray up from X crosses an odd number of
// triangles that have a corner above z (a triangle's points at height z are on one of its
// edges, which a generic X misses), just below likewise, and X is in the slice iff it is
// present above or below or lies in a cap triangle of the plane. Exact (orient2d on the
// projections); a sample on a projected edge is skipped. O(triangles) per point.
struct Oracle {
  const g::SurfaceMesh& m;
  // +1 strictly inside the projection of triangle t, 0 on its boundary, -1 outside.
  int in_projection(std::size_t t, const g::Point2& x) const {
    const auto& tr = m.triangles[t];
    g::Point2 p[3];
    for (int k = 0; k < 3; ++k) p[k] = {m.vertices[tr[k]].x, m.vertices[tr[k]].y};
    if ((x.x < p[0].x && x.x < p[1].x && x.x < p[2].x) || (x.x > p[0].x && x.x > p[1].x && x.x > p[2].x) ||
        (x.y < p[0].y && x.y < p[1].y && x.y < p[2].y) || (x.y > p[0].y && x.y > p[1].y && x.y > p[2].y))
      return -1;  // outside the bounding box (exact comparisons)
    const int o = g::orient2d(p[0], p[1], p[2]);
    if (o == 0) return -1;  // vertical: no interior in projection
    int zero = 0;
    for (int k = 0; k < 3; ++k) {
      const int s = g::orient2d(p[k], p[(k + 1) % 3], x) * o;
      if (s < 0) return -1;
      zero += s == 0;
    }
    return zero ? 0 : 1;
  }
  // 1 in the slice, 0 not, -1 undecided (on a projected edge).
  int in_slice(const g::Point2& x, double z) const {
    bool above = false, below = false, cap = false;
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
      const auto& tr = m.triangles[t];
      bool up = false, down = false, all_on = true;
      for (const auto v : tr) {
        up = up || m.vertices[v].z > z;
        down = down || m.vertices[v].z < z;
        all_on = all_on && m.vertices[v].z == z;
      }
      if (!up && !down && !all_on) continue;
      const int in = in_projection(t, x);
      if (in == 0) return -1;
      if (in < 0) continue;
      if (all_on) cap = true;
      if (up) above = !above;
      if (down) below = !below;
    }
    return above || below || cap;
  }
};

// Even-odd membership of x in the contours of a section: 1, 0, or -1 on a contour.
int in_region(const g::Section& s, const g::Point2& x) {
  bool in = false;
  for (const auto& c : s.contours)
    for (std::size_t k = 0; k < c.points.size(); ++k) {
      const g::Point2 &p = c.points[k], &q = c.points[(k + 1) % c.points.size()];
      const int o = g::orient2d(p, q, x);
      if (o == 0 && std::min(p.x, q.x) <= x.x && x.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= x.y &&
          x.y <= std::max(p.y, q.y))
        return -1;
      if ((p.y > x.y) != (q.y > x.y) && (o > 0) == (q.y > p.y)) in = !in;
    }
  return in;
}

// Number of random sample points per section (in the bounding box of the contours, or of
// `focus` when given, enlarged by a tenth) where the oracle's slice and the region differ.
std::vector<int> oracle_disagreements(const g::SurfaceMesh& m, const g::ContourStack& stack, int samples,
                                      const g::Contour* focus = nullptr) {
  std::uint64_t seed = 0x2545F4914F6CDD1Dull;
  const auto rnd = [&] {
    seed ^= seed << 13;
    seed ^= seed >> 7;
    seed ^= seed << 17;
    return static_cast<double>(seed >> 11) * 0x1p-53;
  };
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  const auto grow = [&](const g::Contour& c) {
    for (const auto& p : c.points)
      x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  };
  if (focus != nullptr) grow(*focus);
  else
    for (const auto& sec : stack.sections)
      for (const auto& c : sec.contours) grow(c);
  const double mx = 0.1 * (x1 - x0), my = 0.1 * (y1 - y0);
  const Oracle oracle{m};
  std::vector<int> out;
  for (const auto& sec : stack.sections) {
    int bad = 0;
    for (int k = 0; k < samples; ++k) {
      const g::Point2 x{x0 - mx + rnd() * (x1 - x0 + 2 * mx), y0 - my + rnd() * (y1 - y0 + 2 * my)};
      const int r = in_region(sec, x), o = oracle.in_slice(x, sec.z);
      if (r >= 0 && o >= 0 && r != o) ++bad;
    }
    out.push_back(bad);
  }
  return out;
}

}  // namespace

// ---- strata's own output passes ------------------------------------------------------

STRATA_TEST(examples_reconstructed_are_slice_consistent) {
  for (const char* name : {"pelvis", "torus", "merging_spheres", "nested_spheres", "trouser", "pixel_organ"}) {
    const g::ContourStack stack = example(name);
    const io::SliceCheck r = io::check_slices(reconstruct(stack), stack);
    if (!r.consistent()) std::fprintf(stderr, "%s: %s\n", name, r.first_problem().c_str());
    CHECK(r.consistent());
    CHECK_EQ(r.sections.size(), stack.sections.size());
    for (std::size_t i = 0; i < stack.sections.size(); ++i)  // every contour segment seen
      CHECK(r.sections[i].boundary_edges >= vertices_of(stack.sections[i]));
  }
}

STRATA_TEST(coarse_phantoms_with_refinement_points_pass) {
  std::size_t rounded = 0, refined = 0;
  for (const char* name : {"torus", "hollow_sphere", "nested_spheres", "trouser", "sphere", "islands"}) {
    const g::ContourStack stack = phantom(name, 6);
    const io::SliceCheck r = io::check_slices(reconstruct(stack), stack);
    if (!r.consistent()) std::fprintf(stderr, "%s: %s\n", name, r.first_problem().c_str());
    CHECK(r.consistent());
    for (const auto& s : r.sections) {
      rounded += s.rounded_points;
      refined += s.refinement_points;
    }
  }
  CHECK(refined > 0);  // the tolerance path is exercised
  CHECK(rounded > 0);
}

// ---- broken on purpose -----------------------------------------------------------------

STRATA_TEST(a_removed_cap_triangle_is_not_closed) {
  const g::ContourStack stack = example("torus");
  g::SurfaceMesh m = reconstruct(stack);
  std::size_t cap = m.triangles.size();
  for (std::size_t t = 0; t < m.triangles.size() && cap == m.triangles.size(); ++t) {
    const auto& tr = m.triangles[t];
    if (m.vertices[tr[0]].z == m.vertices[tr[1]].z && m.vertices[tr[1]].z == m.vertices[tr[2]].z) cap = t;
  }
  REQUIRE(cap < m.triangles.size());
  m.triangles.erase(m.triangles.begin() + static_cast<long>(cap));
  const io::SliceCheck r = io::check_slices(m, stack);
  CHECK(!r.consistent());
  CHECK(r.mesh_problem == SliceProblem::NotClosed);
  CHECK(r.sections.empty());
  CHECK(r.first_problem().find("not closed") != std::string::npos);
}

STRATA_TEST(a_contour_moved_by_one_ulp_or_one_unit_fails) {
  const g::ContourStack stack = example("torus");
  const std::size_t i = stack.sections.size() / 2;
  for (const bool ulp : {true, false}) {
    g::ContourStack moved = stack;
    for (auto& p : moved.sections[i].contours[0].points) p.x = ulp ? std::nextafter(p.x, 1e300) : p.x + 1.0;
    const g::SurfaceMesh m = reconstruct(moved);
    CHECK(io::check_slices(m, moved).consistent());  // control: consistent with its own stack
    const io::SliceCheck r = io::check_slices(m, stack);
    CHECK_EQ(first_bad(r), static_cast<long>(i));
    const io::SectionSlice& s = r.sections[i];
    CHECK(s.problem == SliceProblem::MissingContourVertex);
    CHECK_EQ(s.contour, 0u);
    CHECK(s.has_point && s.point == stack.sections[i].contours[0].points[s.vertex]);
    for (std::size_t k = 0; k < r.sections.size(); ++k)
      if (k != i) CHECK(r.sections[k].consistent());
  }
}

STRATA_TEST(a_section_the_mesh_does_not_have_fails) {
  const g::ContourStack stack = example("merging_spheres");
  const g::SurfaceMesh m = reconstruct(stack);
  {  // between two sections: the side triangles cross it
    g::ContourStack more = stack;
    g::Section extra = more.sections[3];
    extra.z = 0.5 * (more.sections[3].z + more.sections[4].z);
    more.sections.insert(more.sections.begin() + 4, extra);
    const io::SliceCheck r = io::check_slices(m, more);
    CHECK_EQ(first_bad(r), 4);
    CHECK(r.sections[4].problem == SliceProblem::CrossingTriangle);
    CHECK(r.sections[4].triangle != io::SectionSlice::kNone);
    CHECK(r.sections[4].message.find("crosses the plane") != std::string::npos);
  }
  {  // above the top: no vertex there
    g::ContourStack more = stack;
    g::Section extra = more.sections.back();
    extra.z += 1.0;
    more.sections.push_back(extra);
    const io::SliceCheck r = io::check_slices(m, more);
    CHECK_EQ(first_bad(r), static_cast<long>(more.sections.size() - 1));
    CHECK(r.sections.back().problem == SliceProblem::NoVertexOnPlane);
  }
  {  // an empty section between two is crossed too
    g::ContourStack more = stack;
    g::Section extra;
    extra.z = 0.5 * (more.sections[3].z + more.sections[4].z);
    more.sections.insert(more.sections.begin() + 4, extra);
    CHECK(io::check_slices(m, more).sections[4].problem == SliceProblem::CrossingTriangle);
  }
}

STRATA_TEST(a_contour_removed_from_the_stack_fails) {
  // The innermost contour of a section of the nested spheres (an island in a cavity), and
  // the cavity's contour of the hollow phantom: the slice has boundary the stack lacks.
  for (const char* name : {"nested_spheres", "torus"}) {
    const g::ContourStack stack = example(name);
    const g::SurfaceMesh m = reconstruct(stack);
    const std::size_t i = section_with_contours(stack, name[0] == 'n' ? 3 : 2);
    std::vector<io::ContourNesting> nest = io::sweep_section(stack.sections[i]).nesting;
    std::size_t deepest = 0;
    for (std::size_t c = 0; c < nest.size(); ++c)
      if (nest[c].depth > nest[deepest].depth) deepest = c;
    g::ContourStack fewer = stack;
    fewer.sections[i].contours.erase(fewer.sections[i].contours.begin() + static_cast<long>(deepest));
    const io::SliceCheck r = io::check_slices(m, fewer);
    CHECK_EQ(first_bad(r), static_cast<long>(i));
    CHECK(r.sections[i].problem == SliceProblem::ExtraBoundary);
    CHECK(r.sections[i].message.find("lies on no contour segment") != std::string::npos);
  }
  {  // a whole section emptied: its caps are slice the stack does not have
    const g::ContourStack stack = example("torus");
    g::ContourStack fewer = stack;
    fewer.sections[0].contours.clear();
    const io::SliceCheck r = io::check_slices(reconstruct(stack), fewer);
    CHECK_EQ(first_bad(r), 0);
    CHECK(r.sections[0].problem == SliceProblem::ExtraBoundary);
  }
}

STRATA_TEST(a_mesh_moved_by_one_ulp_fails) {
  const g::ContourStack stack = example("pelvis");
  const g::SurfaceMesh m = reconstruct(stack);
  {
    g::SurfaceMesh moved = m;
    for (auto& v : moved.vertices)  // (zero stays: one ulp of it is out of range)
      if (v.y != 0) v.y = std::nextafter(v.y, -1e300);
    const io::SliceCheck r = io::check_slices(moved, stack);
    CHECK_EQ(first_bad(r), 0);
    CHECK(r.sections[0].problem == SliceProblem::MissingContourVertex);
  }
  {  // up by one ulp (merging_spheres: its first planes are not at z = 0)
    const g::ContourStack spheres = example("merging_spheres");
    g::SurfaceMesh moved = reconstruct(spheres);
    for (auto& v : moved.vertices)
      if (v.z != 0) v.z = std::nextafter(v.z, 1e300);
    const io::SliceCheck r = io::check_slices(moved, spheres);
    CHECK(r.sections[0].problem == SliceProblem::NoVertexOnPlane);
    CHECK(r.sections[1].problem == SliceProblem::CrossingTriangle);
  }
}

STRATA_TEST(an_inside_out_mesh_fails) {
  const g::ContourStack stack = example("torus");
  g::SurfaceMesh m = reconstruct(stack);
  strata::test::flip_all(m);
  const io::SliceCheck r = io::check_slices(m, stack);
  CHECK_EQ(first_bad(r), 0);
  CHECK(r.sections[0].problem == SliceProblem::BoundaryOffContour);
  CHECK(r.sections[0].message.find("wrong side") != std::string::npos);
}

STRATA_TEST(agrees_with_a_ray_parity_oracle) {
  // Consistent by check_slices => no sample disagrees; a sample disagreeing => the section
  // is reported. On the broken variants the oracle does find the moved region.
  for (const char* name : {"torus", "nested_spheres", "merging_spheres"}) {
    const g::ContourStack stack = example(name);
    const g::SurfaceMesh m = reconstruct(stack);
    const io::SliceCheck r = io::check_slices(m, stack);
    CHECK(r.consistent());
    for (const int bad : oracle_disagreements(m, stack, 60)) CHECK_EQ(bad, 0);
    // The same mesh against the stack with its innermost contour of one section shrunk
    // (by 0.7 about its vertices' mean: the star-shaped phantom contours stay simple and
    // clear of the others, and random samples find the difference) and removed.
    const std::size_t i = section_with_contours(stack, 1);
    const std::vector<io::ContourNesting> nest = io::sweep_section(stack.sections[i]).nesting;
    std::size_t deepest = 0;
    for (std::size_t c = 0; c < nest.size(); ++c)
      if (nest[c].depth > nest[deepest].depth) deepest = c;
    const g::Contour focus = stack.sections[i].contours[deepest];
    for (int variant = 0; variant < 2; ++variant) {
      g::ContourStack other = stack;
      auto& cs = other.sections[i].contours;
      if (variant == 0) {
        g::Point2 mean{0, 0};
        for (const auto& p : focus.points) mean.x += p.x, mean.y += p.y;
        mean.x /= static_cast<double>(focus.points.size());
        mean.y /= static_cast<double>(focus.points.size());
        for (auto& p : cs[deepest].points) p = {mean.x + 0.7 * (p.x - mean.x), mean.y + 0.7 * (p.y - mean.y)};
      } else {
        cs.erase(cs.begin() + static_cast<long>(deepest));
      }
      const io::SliceCheck v = io::check_slices(m, other);
      const std::vector<int> bad = oracle_disagreements(m, other, 100, &focus);
      for (std::size_t k = 0; k < bad.size(); ++k)
        if (bad[k] > 0) CHECK(!v.sections[k].consistent());
      CHECK(bad[i] > 0);  // the oracle sees it too
      CHECK(!v.sections[i].consistent());
    }
  }
}

// ---- hand-built meshes: slices known by construction ---------------------------------

STRATA_TEST(prism_against_its_own_and_other_stacks) {
  const g::SurfaceMesh m = prism(kSquare, 0, 2);
  const io::SliceCheck ok = io::check_slices(m, stack_of(kSquare, {0, 2}));
  CHECK(ok.consistent());
  CHECK_EQ(total_boundary(ok), 8u);
  // Planes outside the prism, empty: nothing there. Planes with contours outside: no vertex.
  g::ContourStack s = stack_of(kSquare, {0, 2});
  s.sections.push_back({3, {}});
  s.sections.insert(s.sections.begin(), g::Section{-1, {}});
  CHECK(io::check_slices(m, s).consistent());
  // A plane through the middle: every side triangle crosses it; the first one reported.
  const io::SliceCheck mid = io::check_slices(m, stack_of(kSquare, {0, 1, 2}));
  CHECK(mid.sections[0].consistent() && mid.sections[2].consistent());
  CHECK(mid.sections[1].problem == SliceProblem::CrossingTriangle);
  CHECK_EQ(mid.sections[1].triangle, 4u);  // the first side triangle (after the 4 caps)
  CHECK(mid.sections[1].message.find("none on it") != std::string::npos);
  // A smaller square, a translated square, a square with a hole: each wrong.
  const std::vector<g::Point2> small = {{1, 1}, {3, 1}, {3, 3}, {1, 3}};
  CHECK(io::check_slices(m, stack_of(small, {0, 2})).sections[0].problem == SliceProblem::MissingContourVertex);
  g::ContourStack holed = stack_of(kSquare, {0, 2});
  holed.sections[0].contours.push_back(g::Contour{small});
  CHECK(io::check_slices(m, holed).sections[0].problem == SliceProblem::MissingContourVertex);
  // The cube of the tests, and an inside-out prism.
  CHECK(io::check_slices(strata::test::cube(0, 0, 0, 4), stack_of(kSquare, {0, 4})).consistent());
  g::SurfaceMesh flipped = m;
  strata::test::flip_all(flipped);
  CHECK(io::check_slices(flipped, stack_of(kSquare, {0, 2})).sections[0].problem ==
        SliceProblem::BoundaryOffContour);
}

STRATA_TEST(prism_with_points_on_its_contour_segments) {
  // The mesh's outline has a point on the segment (0,0)-(4,0) that the stack does not:
  // exactly on it (accepted exactly), one ulp off (accepted within the tolerance), one
  // unit off (the slice is another region: rejected), beyond the segment's end.
  struct Case {
    g::Point2 p;
    bool consistent;
    std::size_t rounded;
  };
  const double tiny = 0x1p-51;  // the ulp of 2 is 2^-52: a couple of ulps off the segment
  for (const Case& c : {Case{{2, 0}, true, 0}, Case{{3, 0}, true, 0}, Case{{2, tiny}, true, 1},
                        Case{{2, -tiny}, true, 1}, Case{{2, 1}, false, 0}, Case{{2, -0.001}, false, 0}}) {
    const std::vector<g::Point2> poly = {{0, 4}, {0, 0}, c.p, {4, 0}, {4, 4}};  // star-shaped from (0, 4)
    const io::SliceCheck r = io::check_slices(prism(poly, 0, 2), stack_of(kSquare, {0, 2}));
    CHECK_EQ(r.consistent(), c.consistent);
    if (c.consistent) {
      CHECK_EQ(r.sections[0].refinement_points, 1u);
      CHECK_EQ(r.sections[0].rounded_points, c.rounded);
      CHECK_EQ(r.sections[1].rounded_points, c.rounded);
    } else {
      CHECK(r.sections[0].problem == SliceProblem::BoundaryOffContour);
      CHECK_EQ(r.sections[0].segment, 0u);
      CHECK(r.sections[0].message.find("leaves the segment") != std::string::npos);
    }
  }
}

STRATA_TEST(a_part_sticking_out_or_a_doubled_sheet_fails) {
  // A second, small box standing on plane 0 beside the prism: its bottom is slice outside
  // the region (a closed mesh, a cap outside R_0).
  g::SurfaceMesh m = prism(kSquare, 0, 2);
  strata::test::append(m, strata::test::cube(10, 0, 0, 1));
  const io::SliceCheck r = io::check_slices(m, stack_of(kSquare, {0, 2}));
  CHECK(r.sections[0].problem == SliceProblem::ExtraBoundary);
  CHECK(r.sections[0].has_point && r.sections[0].point.x >= 10);
  CHECK(r.sections[1].consistent());
  // A triangle and its reverse in plane 2 outside the square: closed as a cycle, but a
  // sheet of no thickness (two caps on one side of each of its edges).
  g::SurfaceMesh sheet = prism(kSquare, 0, 2);
  const auto n = static_cast<std::uint32_t>(sheet.vertices.size());
  sheet.vertices.insert(sheet.vertices.end(), {{10, 0, 2}, {11, 0, 2}, {10, 1, 2}});
  sheet.triangles.push_back({n, n + 1, n + 2});
  sheet.triangles.push_back({n, n + 2, n + 1});
  const io::SliceCheck d = io::check_slices(sheet, stack_of(kSquare, {0, 2}));
  CHECK(d.mesh_problem == SliceProblem::None);
  CHECK(d.sections[0].consistent());
  CHECK(d.sections[1].problem == SliceProblem::DegenerateEdge);
  CHECK(d.sections[1].message.find("overlap") != std::string::npos);
}

STRATA_TEST(two_boxes_sharing_an_edge_in_a_plane) {
  // Box A = [0,1]^2 x [0,1] and box B = [1,2] x [0,1] x [-1,0] (appended: their common
  // vertices are duplicated, and merged by coordinates). At z = 0 the fan of the common
  // edge x = 1 has four triangles (a non-manifold edge): A's cap and wall, B's cap and
  // wall. The slice there is the rectangle [0,2] x [0,1], its boundary passing (1,0) and
  // (1,1), points exactly on the rectangle's segments.
  g::SurfaceMesh m = strata::test::cube(0, 0, 0, 1);
  strata::test::append(m, strata::test::cube(1, 0, -1, 1));
  g::ContourStack s;
  s.sections.push_back({-1, {g::Contour{{{1, 0}, {2, 0}, {2, 1}, {1, 1}}}}});
  s.sections.push_back({0, {g::Contour{{{0, 0}, {2, 0}, {2, 1}, {0, 1}}}}});
  s.sections.push_back({1, {g::Contour{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}}}});
  const io::SliceCheck r = io::check_slices(m, s);
  if (!r.consistent()) std::fprintf(stderr, "%s\n", r.first_problem().c_str());
  CHECK(r.consistent());
  CHECK_EQ(r.sections[1].boundary_edges, 6u);
  CHECK_EQ(r.sections[1].refinement_points, 2u);
  CHECK_EQ(r.sections[1].rounded_points, 0u);
  // Against A's square alone at z = 0: B's cap is slice outside the region.
  s.sections[1].contours[0] = s.sections[2].contours[0];
  const io::SliceCheck bad = io::check_slices(m, s);
  CHECK(bad.sections[1].problem == SliceProblem::BoundaryOffContour);
  CHECK(bad.sections[1].point == (g::Point2{1, 0}));  // where the boundary goes on to (2, 0)
  CHECK(bad.sections[1].message.find("towards (2, 0)") != std::string::npos);
  CHECK(bad.sections[0].consistent() && bad.sections[2].consistent());
}

STRATA_TEST(a_vertex_touching_an_empty_plane_fails) {
  // A tetrahedron: base triangle at z = 1 (a cap), apex at z = 0. Section 0 is empty, so
  // the apex touches the plane outside the (empty) region; with the apex's plane absent
  // from the stack the mesh is consistent.
  g::SurfaceMesh m;
  m.vertices = {{0, 0, 1}, {4, 0, 1}, {0, 4, 1}, {1, 1, 0}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
  if (g::signed_volume_sign(m) < 0) strata::test::flip_all(m);
  g::ContourStack s;
  s.sections.push_back({1, {g::Contour{{{0, 0}, {4, 0}, {0, 4}}}}});
  CHECK(io::check_slices(m, s).consistent());
  s.sections.insert(s.sections.begin(), g::Section{0, {}});
  const io::SliceCheck r = io::check_slices(m, s);
  CHECK(r.sections[0].problem == SliceProblem::TouchesOutside);
  CHECK(r.sections[0].has_point && r.sections[0].point == (g::Point2{1, 1}));
  CHECK(r.sections[1].consistent());
  // Upside down (apex at z = 2 above the base): the same verdicts.
  g::SurfaceMesh up = m;
  up.vertices[3].z = 2;
  strata::test::flip_all(up);
  g::ContourStack s2;
  s2.sections.push_back({1, {g::Contour{{{0, 0}, {4, 0}, {0, 4}}}}});
  CHECK(io::check_slices(up, s2).consistent());
  s2.sections.push_back({2, {}});
  CHECK(io::check_slices(up, s2).sections[1].problem == SliceProblem::TouchesOutside);
}

STRATA_TEST(bad_arguments_throw) {
  g::SurfaceMesh m = prism(kSquare, 0, 2);
  m.triangles.push_back({0, 1, 99});
  CHECK_THROWS(io::check_slices(m, stack_of(kSquare, {0, 2})));
  g::SurfaceMesh far = prism(kSquare, 0, 2);
  far.vertices[0].x = 0x1p200;
  CHECK_THROWS(io::check_slices(far, stack_of(kSquare, {0, 2})));
  CHECK_THROWS(io::check_slices(prism(kSquare, 0, 2), stack_of(kSquare, {2, 0})));
  const std::vector<g::Point2> bow = {{0, 0}, {4, 4}, {4, 0}, {0, 4}};  // self-crossing
  CHECK_THROWS(io::check_slices(prism(kSquare, 0, 2), stack_of(bow, {0, 2})));
}

// ---- the command -------------------------------------------------------------------------

STRATA_TEST(command_end_to_end) {
  const std::string dir = std::string(STRATA_EXAMPLES_DIR);
  const std::string obj = "slice_check_torus.obj";
  std::remove(obj.c_str());
  REQUIRE(strata::test::run_cli("reconstruct " + dir + "/torus.cnt -o " + obj + " --quiet").status == 0);
  const auto ok = strata::test::run_cli("check " + obj + " --contours " + dir + "/torus.cnt");
  CHECK_EQ(ok.status, 0);
  CHECK(ok.output.find("\"slice_consistent\": true") != std::string::npos);
  CHECK(ok.output.find("\"passed\": true") != std::string::npos);
  // Against another example: the first section's contour vertices are not in the mesh.
  const auto bad = strata::test::run_cli("check " + obj + " --contours " + dir + "/pelvis.cnt");
  CHECK_EQ(bad.status, 2);
  CHECK(bad.output.find("\"slice_consistent\": false") != std::string::npos);
  CHECK(bad.output.find("is not slice consistent with") != std::string::npos);
  // A moved contour, written to a file.
  g::ContourStack moved = example("torus");
  for (auto& p : moved.sections[2].contours[1].points) p.y = std::nextafter(p.y, 1e300);
  io::write_cnt("slice_check_moved.cnt", moved);
  const auto ulp = strata::test::run_cli("check " + obj + " --contours slice_check_moved.cnt");
  CHECK_EQ(ulp.status, 2);
  CHECK(ulp.output.find("\"problem\": \"missing_contour_vertex\"") != std::string::npos);
  CHECK(ulp.output.find("section 2 (z=") != std::string::npos);
  std::remove(obj.c_str());
  std::remove("slice_check_moved.cnt");
}

STRATA_TEST_MAIN()
