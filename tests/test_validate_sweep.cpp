// The exact sweep of validate.hpp against an independent O(n^2) brute force on integer
// coordinates (128-bit arithmetic, so the oracle is exact by construction): same verdict
// on every section, a reported pair really meets illegally, and on simple sections the
// nesting (depth, parent, orientation) equals ray-crossing parity and the shoelace sign.
// Sections come from generators rich in degeneracies: tiny grids (collinear overlaps,
// vertices on edges, shared vertices), axis-parallel rectangles, rounded star polygons,
// nested rings and near-collinear points with coordinates near 2^34.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "check.hpp"
#include "strata/geom/contours.hpp"
#include "strata/io/validate.hpp"
#include "sweep_internal.hpp"

namespace {

__extension__ typedef __int128 i128;
using strata::geom::Contour;
using strata::geom::Point2;
using strata::geom::Section;
using strata::io::ContourNesting;
using strata::io::SectionSweep;
using strata::io::sweep_section;

struct IPoint {
  std::int64_t x, y;
};
using IPolygon = std::vector<IPoint>;

// ---- The oracle --------------------------------------------------------------------

int orient(const IPoint& a, const IPoint& b, const IPoint& c) {
  const i128 d =
      static_cast<i128>(b.x - a.x) * (c.y - a.y) - static_cast<i128>(b.y - a.y) * (c.x - a.x);
  return d > 0 ? 1 : d < 0 ? -1 : 0;
}
bool on_segment(const IPoint& a, const IPoint& b, const IPoint& p) {  // p collinear with ab
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}
bool closed_segments_intersect(const IPoint& a, const IPoint& b, const IPoint& c, const IPoint& d) {
  const int d1 = orient(c, d, a), d2 = orient(c, d, b), d3 = orient(a, b, c), d4 = orient(a, b, d);
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && on_segment(c, d, a)) || (d2 == 0 && on_segment(c, d, b)) ||
         (d3 == 0 && on_segment(a, b, c)) || (d4 == 0 && on_segment(a, b, d));
}

struct Seg {
  std::size_t contour, vertex;
};

bool illegal(const std::vector<IPolygon>& polys, const Seg& s, const Seg& t) {
  const IPolygon& P = polys[s.contour];
  const IPolygon& Q = polys[t.contour];
  const std::size_t s1 = (s.vertex + 1) % P.size(), t1 = (t.vertex + 1) % Q.size();
  if (s.contour == t.contour && s.vertex == t.vertex) return false;
  if (s.contour == t.contour && (s1 == t.vertex || t1 == s.vertex)) {
    // Consecutive: shared vertex v, far ends u and w; illegal iff they overlap.
    const IPoint v = s1 == t.vertex ? P[s1] : P[s.vertex];
    const IPoint u = s1 == t.vertex ? P[s.vertex] : P[s1];
    const IPoint w = s1 == t.vertex ? Q[t1] : Q[t.vertex];
    if (orient(u, v, w) != 0) return false;
    const i128 dot =
        static_cast<i128>(u.x - v.x) * (w.x - v.x) + static_cast<i128>(u.y - v.y) * (w.y - v.y);
    return dot > 0;
  }
  return closed_segments_intersect(P[s.vertex], P[s1], Q[t.vertex], Q[t1]);
}

bool brute_force_simple(const std::vector<IPolygon>& polys) {
  std::vector<Seg> segs;
  for (std::size_t c = 0; c < polys.size(); ++c)
    for (std::size_t v = 0; v < polys[c].size(); ++v) segs.push_back({c, v});
  for (std::size_t i = 0; i < segs.size(); ++i)
    for (std::size_t j = i + 1; j < segs.size(); ++j)
      if (illegal(polys, segs[i], segs[j])) return false;
  return true;
}

bool inside(const IPolygon& poly, const IPoint& p) {  // p not on the boundary
  bool in = false;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const IPoint& a = poly[i];
    const IPoint& b = poly[(i + 1) % poly.size()];
    if ((a.y > p.y) != (b.y > p.y)) {
      const int o = orient(a, b, p);
      if (b.y > a.y ? o > 0 : o < 0) in = !in;
    }
  }
  return in;
}

int shoelace_sign(const IPolygon& poly) {
  i128 sum = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const IPoint& a = poly[i];
    const IPoint& b = poly[(i + 1) % poly.size()];
    sum += static_cast<i128>(a.x) * b.y - static_cast<i128>(b.x) * a.y;
  }
  return sum > 0 ? 1 : sum < 0 ? -1 : 0;
}

std::vector<ContourNesting> brute_force_nesting(const std::vector<IPolygon>& polys) {
  std::vector<ContourNesting> out(polys.size());
  std::vector<std::vector<std::size_t>> enclosing(polys.size());
  for (std::size_t c = 0; c < polys.size(); ++c) {
    for (std::size_t d = 0; d < polys.size(); ++d)
      if (d != c && inside(polys[d], polys[c][0])) enclosing[c].push_back(d);
    out[c].depth = enclosing[c].size();
    out[c].orientation = shoelace_sign(polys[c]);
  }
  for (std::size_t c = 0; c < polys.size(); ++c)
    for (std::size_t d : enclosing[c])
      if (out[d].depth + 1 == out[c].depth) out[c].parent = d;
  return out;
}

// ---- Generators -----------------------------------------------------------------------

struct Rng {
  std::uint64_t state;
  std::uint64_t next() {  // splitmix64
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  std::int64_t range(std::int64_t lo, std::int64_t hi) {  // inclusive
    return lo + static_cast<std::int64_t>(next() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  double unit() { return static_cast<double>(next() >> 11) * 0x1p-53; }
};

// Drops vertices equal to the one before them (cyclically): the sweep's precondition.
IPolygon clean(IPolygon p) {
  IPolygon out;
  for (const IPoint& q : p)
    if (out.empty() || q.x != out.back().x || q.y != out.back().y) out.push_back(q);
  while (out.size() > 1 && out.back().x == out.front().x && out.back().y == out.front().y)
    out.pop_back();
  return out;
}

IPolygon random_grid_polygon(Rng& r, std::int64_t grid) {
  IPolygon p(static_cast<std::size_t>(r.range(3, 7)));
  for (auto& q : p) q = {r.range(0, grid), r.range(0, grid)};
  return p;
}

IPolygon rectangle(Rng& r, std::int64_t grid) {
  const std::int64_t x0 = r.range(0, grid - 1), y0 = r.range(0, grid - 1);
  const std::int64_t x1 = r.range(x0 + 1, grid), y1 = r.range(y0 + 1, grid);
  IPolygon p{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  if (r.next() & 1) std::reverse(p.begin(), p.end());
  return p;
}

// A star polygon: n vertices at sorted random angles, radius in [rmin, rmax], rounded.
IPolygon star(Rng& r, IPoint c, double rmin, double rmax, std::size_t n, std::int64_t scale = 1) {
  std::vector<double> angles(n);
  for (auto& a : angles) a = r.unit() * 6.283185307179586;
  std::sort(angles.begin(), angles.end());
  IPolygon p;
  for (double a : angles) {
    const double rad = rmin + (rmax - rmin) * r.unit();
    p.push_back({c.x + scale * std::llround(rad * std::cos(a)),
                 c.y + scale * std::llround(rad * std::sin(a))});
  }
  if (r.next() & 1) std::reverse(p.begin(), p.end());
  return p;
}

constexpr int kKinds = 7;

std::vector<IPolygon> generate(Rng& r, int kind) {
  std::vector<IPolygon> polys;
  switch (kind) {
    case 0:  // a few random polygons on a tiny grid: mostly degenerate
      for (int k = 0, n = static_cast<int>(r.range(1, 3)); k < n; ++k)
        polys.push_back(random_grid_polygon(r, r.range(2, 6)));
      break;
    case 1:  // axis-parallel rectangles: nesting, shared edges, touching corners
      for (int k = 0, n = static_cast<int>(r.range(1, 6)); k < n; ++k)
        polys.push_back(rectangle(r, 12));
      break;
    case 2: {  // nested rings of star polygons, sometimes overlapping bands
      const IPoint c{r.range(-50, 50), r.range(-50, 50)};
      double rad = 2;
      for (int k = 0, n = static_cast<int>(r.range(1, 5)); k < n; ++k) {
        const double w = static_cast<double>(r.range(1, 8));
        polys.push_back(star(r, c, rad, rad + w, static_cast<std::size_t>(r.range(3, 40))));
        rad += w + static_cast<double>(r.range(-2, 4));
      }
      break;
    }
    case 3:  // scattered stars: disjoint, nested or crossing
      for (int k = 0, n = static_cast<int>(r.range(2, 8)); k < n; ++k)
        polys.push_back(star(r, {r.range(0, 60), r.range(0, 60)}, 1,
                             static_cast<double>(r.range(2, 20)),
                             static_cast<std::size_t>(r.range(3, 25))));
      break;
    case 4: {  // near-collinear with large coordinates: only exact arithmetic decides
      const std::int64_t s = std::int64_t{1} << 30;
      const IPoint c{r.range(-4, 4) * s, r.range(-4, 4) * s};
      for (int k = 0, n = static_cast<int>(r.range(1, 3)); k < n; ++k) {
        IPolygon p = star(r, c, 1 + 3 * k, 3 + 3 * k, static_cast<std::size_t>(r.range(3, 12)), s);
        for (auto& q : p) {
          q.x += r.range(-1, 1);
          q.y += r.range(-1, 1);
        }
        polys.push_back(p);
      }
      break;
    }
    case 5: {  // nested convex polygons with few vertices: long edges from a leftmost
               // vertex span the contours inside (a wedge over a hole), and shifted copies
      double rad = static_cast<double>(r.range(2, 6));
      const IPoint c{r.range(-20, 20), r.range(-20, 20)};
      for (int k = 0, n = static_cast<int>(r.range(1, 4)); k < n; ++k) {
        const std::size_t m = static_cast<std::size_t>(r.range(3, 6));
        const double turn = r.unit() * 6.283185307179586;
        IPolygon p;
        for (std::size_t v = 0; v < m; ++v) {
          const double a = turn + 6.283185307179586 * (static_cast<double>(v) + 0.4 * r.unit()) /
                                      static_cast<double>(m);
          p.push_back(
              {c.x + std::llround(rad * std::cos(a)), c.y + std::llround(rad * std::sin(a))});
        }
        if (r.next() & 1) std::reverse(p.begin(), p.end());
        if (r.range(0, 5) == 0)
          for (auto& q : p) q.x += r.range(-3, 3);
        polys.push_back(p);
        rad *= 1.5 + 2.0 * r.unit();
      }
      break;
    }
    default: {  // one big star plus small ones around and inside it
      const IPoint c{0, 0};
      polys.push_back(star(r, c, 300, 400, static_cast<std::size_t>(r.range(30, 150))));
      for (int k = 0, n = static_cast<int>(r.range(1, 20)); k < n; ++k)
        polys.push_back(star(r, {r.range(-450, 450), r.range(-450, 450)}, 1,
                             static_cast<double>(r.range(2, 60)),
                             static_cast<std::size_t>(r.range(3, 30))));
      break;
    }
  }
  std::vector<IPolygon> out;
  const bool swap_xy = r.next() & 1;
  const bool mirror = r.next() & 1;
  for (IPolygon& p : polys) {
    if (swap_xy)
      for (auto& q : p) std::swap(q.x, q.y);
    if (mirror)
      for (auto& q : p) q.x = -q.x;
    IPolygon c = clean(p);
    if (c.size() >= 3) out.push_back(c);
  }
  return out;
}

// The lattice points as doubles, x -> (x + offset) * 2^scale_exp: exact (every value
// stays below 2^53 before scaling), and a translation and a uniform scaling by a power of
// two change no orientation, so the oracle's integer answers still hold.
Section to_section(const std::vector<IPolygon>& polys, int scale_exp = 0, std::int64_t offset = 0) {
  Section s;
  for (const IPolygon& p : polys) {
    Contour c;
    for (const IPoint& q : p)
      c.points.push_back({std::ldexp(static_cast<double>(q.x + offset), scale_exp),
                          std::ldexp(static_cast<double>(q.y - offset), scale_exp)});
    s.contours.push_back(c);
  }
  return s;
}

}  // namespace

STRATA_TEST(sweep_agrees_with_brute_force) {
  Rng r{12345};
  int simple_count[kKinds] = {0}, total[kKinds] = {0};
  for (int round = 0; round < 7000; ++round) {
    const int kind = round % kKinds;
    const std::vector<IPolygon> polys = generate(r, kind);
    // Now and then move the lattice far from the origin or scale it to tiny or huge values.
    const int scale_exp = round % 3 == 0 ? static_cast<int>(r.range(-100, 100)) : 0;
    const std::int64_t offset = round % 5 == 0 ? (std::int64_t{1} << 45) + r.range(0, 999) : 0;
    const SectionSweep sweep = sweep_section(to_section(polys, scale_exp, offset));
    const bool expected = brute_force_simple(polys);
    ++total[kind];
    simple_count[kind] += expected;
    CHECK_EQ(sweep.simple, expected);
    if (sweep.simple != expected) std::fprintf(stderr, "round %d kind %d\n", round, kind);
    if (sweep.simple != expected) continue;
    if (!sweep.simple) {
      const Seg a{sweep.first.contour, sweep.first.vertex},
          b{sweep.second.contour, sweep.second.vertex};
      REQUIRE(a.contour < polys.size() && b.contour < polys.size());
      REQUIRE(a.vertex < polys[a.contour].size() && b.vertex < polys[b.contour].size());
      CHECK(illegal(polys, a, b));
      if (!illegal(polys, a, b)) std::fprintf(stderr, "round %d kind %d\n", round, kind);
      CHECK(a.contour < b.contour || (a.contour == b.contour && a.vertex < b.vertex));
      continue;
    }
    const std::vector<ContourNesting> want = brute_force_nesting(polys);
    REQUIRE(sweep.nesting.size() == want.size());
    for (std::size_t c = 0; c < want.size(); ++c) {
      CHECK_EQ(sweep.nesting[c].depth, want[c].depth);
      CHECK_EQ(sweep.nesting[c].parent, want[c].parent);
      CHECK_EQ(sweep.nesting[c].orientation, want[c].orientation);
      CHECK_EQ(sweep.nesting[c].hole(), want[c].depth % 2 == 1);
    }
  }
  // Both verdicts must be common in every family that can produce them, or the test
  // proves little.
  for (int kind = 0; kind < kKinds; ++kind) {
    CHECK(simple_count[kind] > total[kind] / 20);
    CHECK(simple_count[kind] < total[kind] - total[kind] / 20);
  }
}

// The two status structures (sorted vector, balanced tree) answer every query alike, so
// the sweep reports the same pair, or the same nesting, whichever it uses.
STRATA_TEST(vector_and_tree_status_decide_alike) {
  using strata::io::detail::SweepStatus;
  using strata::io::detail::sweep_section_with;
  Rng r{777};
  int differ = 0, not_simple = 0;
  for (int round = 0; round < 7000; ++round) {
    const std::vector<IPolygon> polys = generate(r, round % kKinds);
    const Section section = to_section(polys);
    const SectionSweep v = sweep_section_with(section, SweepStatus::Vector);
    const SectionSweep t = sweep_section_with(section, SweepStatus::Tree);
    const SectionSweep a = sweep_section(section);
    bool same = v.simple == t.simple && a.simple == t.simple;
    if (same && !t.simple) {
      ++not_simple;
      for (const SectionSweep* x : {&v, &a})
        same = same && x->first.contour == t.first.contour && x->first.vertex == t.first.vertex &&
               x->second.contour == t.second.contour && x->second.vertex == t.second.vertex;
    }
    if (same && t.simple) {
      same = v.nesting.size() == t.nesting.size() && a.nesting.size() == t.nesting.size();
      for (std::size_t c = 0; same && c < t.nesting.size(); ++c)
        for (const SectionSweep* x : {&v, &a})
          same = same && x->nesting[c].depth == t.nesting[c].depth &&
                 x->nesting[c].parent == t.nesting[c].parent &&
                 x->nesting[c].orientation == t.nesting[c].orientation;
    }
    if (!same && ++differ <= 5) std::fprintf(stderr, "round %d: the structures differ\n", round);
  }
  CHECK_EQ(differ, 0);
  CHECK(not_simple > 1000);
}

STRATA_TEST(concentric_squares_nest_even_odd) {
  std::vector<IPolygon> polys;
  for (std::int64_t k = 6; k >= 1; --k) {  // outermost first, alternating orientation
    IPolygon p{{-k, -k}, {k, -k}, {k, k}, {-k, k}};
    if (k % 2) std::reverse(p.begin(), p.end());
    polys.push_back(p);
  }
  const SectionSweep sweep = sweep_section(to_section(polys));
  REQUIRE(sweep.simple);
  for (std::size_t c = 0; c < polys.size(); ++c) {
    CHECK_EQ(sweep.nesting[c].depth, c);
    CHECK_EQ(sweep.nesting[c].parent, c == 0 ? ContourNesting::kNoParent : c - 1);
    CHECK_EQ(sweep.nesting[c].hole(), c % 2 == 1);
  }
}

// A contour's leftmost vertex with both edges going right, over a hole that ends before
// them: the two edges become status neighbours when the hole's last vertex is passed, and
// share a vertex without meeting illegally. In all eight symmetric placements.
STRATA_TEST(wedge_over_a_hole_is_simple) {
  for (int variant = 0; variant < 16; ++variant) {
    std::vector<IPolygon> polys{{{0, 0}, {10, -10}, {20, 0}, {10, 10}}, {{3, 0}, {5, 1}, {5, -1}}};
    for (IPolygon& p : polys) {
      for (auto& q : p) {
        if (variant & 1) std::swap(q.x, q.y);
        if (variant & 2) q.x = -q.x;
        if (variant & 4) q.y = -q.y;
      }
      if (variant & 8) std::reverse(p.begin(), p.end());
    }
    const SectionSweep sweep = sweep_section(to_section(polys));
    REQUIRE(sweep.simple);
    CHECK_EQ(sweep.nesting[0].depth, std::size_t{0});
    CHECK_EQ(sweep.nesting[1].depth, std::size_t{1});
    CHECK_EQ(sweep.nesting[1].parent, std::size_t{0});
  }
}

STRATA_TEST(empty_section_is_simple) {
  const SectionSweep sweep = sweep_section(Section{});
  CHECK(sweep.simple);
  CHECK(sweep.nesting.empty());
}

STRATA_TEST_MAIN()
