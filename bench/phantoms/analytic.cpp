// Analytic phantoms: solids whose sections are discs, ellipses and unions of discs,
// sampled at equal angles around a centre from which the section is star-shaped (so the
// polygon is simple), with the volumes known in closed form or by quadrature of the
// exact section area.
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "phantoms/phantoms.hpp"
#include "phantoms/support.hpp"

namespace strata::phantoms {

namespace {

using detail::ball_slab;
using detail::kPi;
using detail::quantize;
using detail::require;
using detail::Rng;
using detail::slice_centre;

constexpr double kMinSpacing = 0.01;  // never put two vertices of a contour closer than this

void check_options(const Options& o, int min_sections) {
  require(o.points >= 6 && o.points <= 1000000, "points must be in [6, 1000000]");
  require(o.sections >= min_sections && o.sections <= 100000,
          "sections must be in [" + std::to_string(min_sections) + ", 100000]");
  require(static_cast<long long>(o.points) * o.sections <= 100000000LL,
          "points * sections must be at most 10^8");
}

// Vertices for a contour whose smallest radius is r: at most `points`, fewer when the
// vertices would come closer than kMinSpacing; 0 (omit it) when even 6 would.
int vertex_count(int points, double r) {
  const double fit = 2.0 * kPi * r / kMinSpacing;
  if (fit < 6.0) return 0;
  return fit < points ? static_cast<int>(fit) : points;
}

// Appends the contour of a region star-shaped from (cx, cy): radius(c, s) is the distance
// to its boundary in direction (c, s). n vertices at angles (j + phase) / n turns.
// depth = nesting depth: even (outer boundary) is written clockwise, odd (hole) ccw.
template <class Radius>
void add_star(geom::Section& section, double cx, double cy, int n, double phase, int depth,
              Radius radius) {
  if (n < 3) return;
  geom::Contour c;
  c.points.reserve(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    double s = 0.0;
    double co = 0.0;
    detail::sincos_turns((j + phase) / n, s, co);
    const double r = radius(co, s);
    c.points.push_back({quantize(cx + r * co), quantize(cy + r * s)});
  }
  if (depth % 2 == 0) detail::reverse_contour(c);
  section.contours.push_back(std::move(c));
}

void add_circle(geom::Section& section, double cx, double cy, double r, int points, double phase,
                int depth) {
  add_star(section, cx, cy, vertex_count(points, r), phase, depth,
           [r](double, double) { return r; });
}

// Ellipse with semi-axes a (along angle_turns) and b.
void add_ellipse(geom::Section& section, double cx, double cy, double a, double b,
                 double angle_turns, int points, double phase, int depth) {
  double sa = 0.0;
  double ca = 0.0;
  detail::sincos_turns(angle_turns, sa, ca);
  add_star(section, cx, cy, vertex_count(points, std::min(a, b)), phase, depth,
           [&](double c, double s) {
             const double u = (c * ca + s * sa) / a;
             const double v = (s * ca - c * sa) / b;
             return 1.0 / std::sqrt(u * u + v * v);
           });
}

// Union of two discs of radius r centred at (cx, cy) +- (vx, vy), which overlap
// (|v| < r): star-shaped from (cx, cy), the boundary is the farther exit of the two.
void add_two_disc_union(geom::Section& section, double cx, double cy, double vx, double vy,
                        double r, int points, double phase) {
  const double v2 = vx * vx + vy * vy;
  const double neck = std::sqrt(r * r - v2);
  add_star(section, cx, cy, vertex_count(points, neck), phase, 0, [&](double c, double s) {
    const double uv = std::fabs(c * vx + s * vy);
    return uv + std::sqrt(uv * uv - v2 + r * r);
  });
}

// Two discs of radius r whose centres are dist apart, nudged away from tangency so the
// rounded polygons neither touch nor pinch: |dist - 2r| >= 0.02 afterwards.
double keep_off_tangency(double r, double dist) {
  if (dist <= 0.0) return r;
  if (std::fabs(dist - 2.0 * r) < 0.02)
    return dist < 2.0 * r ? 0.5 * dist + 0.011 : 0.5 * dist - 0.011;
  return r;
}

// Area of the intersection of two discs of radius r whose centres are d apart.
double lens_area(double r, double d) {
  if (d >= 2.0 * r) return 0.0;
  return 2.0 * r * r * std::acos(d / (2.0 * r)) - 0.5 * d * std::sqrt(4.0 * r * r - d * d);
}

// Composite Simpson rule on each piece between consecutive breaks (the kinks of f).
template <class F>
double integrate(F f, double lo, double hi, std::vector<double> breaks) {
  breaks.push_back(lo);
  breaks.push_back(hi);
  std::sort(breaks.begin(), breaks.end());
  double total = 0.0;
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    const double a = std::max(lo, breaks[k]);
    const double b = std::min(hi, breaks[k + 1]);
    if (b <= a) continue;
    const int n = 20000;
    const double h = (b - a) / n;
    double sum = f(a) + f(b);
    for (int i = 1; i < n; ++i) sum += f(a + i * h) * (i % 2 ? 4.0 : 2.0);
    total += sum * h / 3.0;
  }
  return total;
}

Phantom finish(geom::ContourStack stack, Truth truth) {
  truth.prism_volume = prism_volume(stack);
  return {std::move(stack), truth};
}

Truth topology(int components, int shells, int genus) {
  Truth t;
  t.components = components;
  t.shells = shells;
  t.genus = genus;
  return t;
}

double first_z(const geom::ContourStack& s) { return s.sections.front().z; }
double last_z(const geom::ContourStack& s) { return s.sections.back().z; }

// The upright cylinder of radius 40 over [0, 100], its axis moved by (kx z, ky z).
Phantom cylinder_like(const Options& o, double kx, double ky, std::uint64_t stream) {
  check_options(o, 2);
  Rng rng(o.seed, stream);
  const double r = 40.0;
  geom::ContourStack st;
  for (int i = 0; i < o.sections; ++i) {
    geom::Section sec;
    sec.z = slice_centre(0.0, 100.0, i, o.sections);
    add_circle(sec, kx * sec.z, ky * sec.z, r, o.points, rng.unit(), 0);
    st.sections.push_back(std::move(sec));
  }
  Truth t = topology(1, 1, 0);
  t.volume = kPi * r * r * 100.0;
  t.volume_between_planes = kPi * r * r * (last_z(st) - first_z(st));
  return finish(std::move(st), t);
}

}  // namespace

Phantom sphere(const Options& o) {
  check_options(o, 2);
  Rng rng(o.seed, 1);
  const double r = 50.0;
  geom::ContourStack st;
  for (int i = 0; i < o.sections; ++i) {
    geom::Section sec;
    sec.z = slice_centre(-r, r, i, o.sections);
    add_circle(sec, 0.0, 0.0, std::sqrt(r * r - sec.z * sec.z), o.points, rng.unit(), 0);
    st.sections.push_back(std::move(sec));
  }
  Truth t = topology(1, 1, 0);
  t.volume = 4.0 / 3.0 * kPi * r * r * r;
  t.volume_between_planes = ball_slab(r, 0.0, first_z(st), last_z(st));
  return finish(std::move(st), t);
}

Phantom ellipsoid(const Options& o) {
  check_options(o, 2);
  Rng rng(o.seed, 2);
  const double a = 60.0, b = 40.0, c = 30.0, shear = 0.25, turn = 1.0 / 12.0;
  geom::ContourStack st;
  for (int i = 0; i < o.sections; ++i) {
    geom::Section sec;
    sec.z = slice_centre(-c, c, i, o.sections);
    const double s = std::sqrt(1.0 - (sec.z / c) * (sec.z / c));
    add_ellipse(sec, shear * sec.z, 0.0, a * s, b * s, turn, o.points, rng.unit(), 0);
    st.sections.push_back(std::move(sec));
  }
  Truth t = topology(1, 1, 0);
  t.volume = 4.0 / 3.0 * kPi * a * b * c;
  t.volume_between_planes = ball_slab(c, 0.0, first_z(st), last_z(st)) * a * b / (c * c);
  return finish(std::move(st), t);
}

Phantom cylinder(const Options& o) { return cylinder_like(o, 0.0, 0.0, 3); }

Phantom sheared_cylinder(const Options& o) { return cylinder_like(o, 0.6, 0.2, 4); }

Phantom torus(const Options& o) {
  check_options(o, 2);
  Rng rng(o.seed, 5);
  const double big = 50.0, r = 20.0;
  geom::ContourStack st;
  for (int i = 0; i < o.sections; ++i) {
    geom::Section sec;
    sec.z = slice_centre(-r, r, i, o.sections);
    const double s = std::sqrt(r * r - sec.z * sec.z);
    // Same vertex count and phase on both rings: each inner vertex lies on the ray of an
    // outer vertex, closer in, so the inner (convex) polygon is inside the outer one.
    const int n = vertex_count(o.points, big - s);
    const double phase = rng.unit();
    add_star(sec, 0.0, 0.0, n, phase, 0, [&](double, double) { return big + s; });
    add_star(sec, 0.0, 0.0, n, phase, 1, [&](double, double) { return big - s; });
    st.sections.push_back(std::move(sec));
  }
  Truth t = topology(1, 1, 1);
  t.volume = 2.0 * kPi * kPi * big * r * r;
  auto primitive = [&](double z) {  // of 4 pi R sqrt(r^2 - z^2)
    return 2.0 * kPi * big * (z * std::sqrt(r * r - z * z) + r * r * std::asin(z / r));
  };
  t.volume_between_planes = primitive(last_z(st)) - primitive(first_z(st));
  return finish(std::move(st), t);
}

Phantom spindle_torus(const Options& o) {
  check_options(o, 2);
  Rng rng(o.seed, 11);
  const double big = 15.0, r = 25.0;
  auto half_width = [&](double z) { return std::sqrt(r * r - z * z); };
  geom::ContourStack st;
  for (int i = 0; i < o.sections; ++i) {
    geom::Section sec;
    sec.z = slice_centre(-r, r, i, o.sections);
    const double s = half_width(sec.z);
    const double phase = rng.unit();
    // A hole too small to sample (radius below ~0.01) is left out: the disc is closed.
    const int n = s < big ? vertex_count(o.points, big - s) : 0;
    if (n >= 6) {  // annulus, both rings on the same rays (see torus)
      add_star(sec, 0.0, 0.0, n, phase, 0, [&](double, double) { return big + s; });
      add_star(sec, 0.0, 0.0, n, phase, 1, [&](double, double) { return big - s; });
    } else {
      add_circle(sec, 0.0, 0.0, big + s, o.points, phase, 0);
    }
    st.sections.push_back(std::move(sec));
  }
  Truth t = topology(1, 1, 0);
  auto area = [&](double z) {
    const double s = half_width(std::min(std::fabs(z), r));
    const double in = std::max(0.0, big - s);
    return kPi * ((big + s) * (big + s) - in * in);
  };
  const double zk = std::sqrt(r * r - big * big);
  t.volume = integrate(area, -r, r, {-zk, zk});
  t.volume_between_planes = integrate(area, first_z(st), last_z(st), {-zk, zk});
  return finish(std::move(st), t);
}

Phantom merging_spheres(const Options& o) {
  check_options(o, 2);
  Rng rng(o.seed, 6);
  const double r = 40.0, d = 25.0;
  geom::ContourStack st;
  for (int i = 0; i < o.sections; ++i) {
    geom::Section sec;
    sec.z = slice_centre(-r, r, i, o.sections);
    const double s = keep_off_tangency(std::sqrt(r * r - sec.z * sec.z), 2.0 * d);
    if (s > d) {
      add_two_disc_union(sec, 0.0, 0.0, d, 0.0, s, o.points, rng.unit());
    } else {
      add_circle(sec, -d, 0.0, s, o.points, rng.unit(), 0);
      add_circle(sec, d, 0.0, s, o.points, rng.unit(), 0);
    }
    st.sections.push_back(std::move(sec));
  }
  Truth t = topology(1, 1, 0);
  const double gap = 2.0 * d;
  t.volume = 8.0 / 3.0 * kPi * r * r * r -
             kPi * (4.0 * r + gap) * (2.0 * r - gap) * (2.0 * r - gap) / 12.0;
  const double zk = std::sqrt(r * r - d * d);
  t.volume_between_planes = integrate(
      [&](double z) {
        const double s2 = std::max(0.0, r * r - z * z);
        return 2.0 * kPi * s2 - lens_area(std::sqrt(s2), gap);
      },
      first_z(st), last_z(st), {-zk, zk});
  return finish(std::move(st), t);
}

namespace {

// The trouser's leg axes at height z: leg 1 at (-a, 0), legs 2 and 3 at (a, -+b).
struct Legs {
  double a, b;
};
Legs trouser_legs(double z) {
  return {30.0 * std::min(z, 80.0) / 80.0, std::max(0.0, 30.0 * (z - 60.0) / 60.0)};
}
constexpr double kLeg = 18.0;

double trouser_area(double z) {
  const Legs l = trouser_legs(z);
  const double disc = kPi * kLeg * kLeg;
  if (l.a < kLeg) return 2.0 * disc - lens_area(kLeg, 2.0 * l.a);  // legs 2 and 3 coincide
  return disc + 2.0 * disc - lens_area(kLeg, 2.0 * l.b);
}

}  // namespace

Phantom trouser(const Options& o) {
  check_options(o, 2);
  Rng rng(o.seed, 7);
  const double height = 120.0;
  geom::ContourStack st;
  for (int i = 0; i < o.sections; ++i) {
    geom::Section sec;
    sec.z = slice_centre(0.0, height, i, o.sections);
    const Legs l = trouser_legs(sec.z);
    double r = keep_off_tangency(kLeg, 2.0 * l.a);
    r = keep_off_tangency(r, std::sqrt(4.0 * l.a * l.a + l.b * l.b));
    r = keep_off_tangency(r, 2.0 * l.b);
    if (l.a < r) {  // one contour: the union of the discs at (-a, 0) and (a, 0)
      add_two_disc_union(sec, 0.0, 0.0, l.a, 0.0, r, o.points, rng.unit());
    } else {
      add_circle(sec, -l.a, 0.0, r, o.points, rng.unit(), 0);
      if (l.b < r) {
        add_two_disc_union(sec, l.a, 0.0, 0.0, l.b, r, o.points, rng.unit());
      } else {
        add_circle(sec, l.a, -l.b, r, o.points, rng.unit(), 0);
        add_circle(sec, l.a, l.b, r, o.points, rng.unit(), 0);
      }
    }
    st.sections.push_back(std::move(sec));
  }
  Truth t = topology(1, 1, 0);
  const std::vector<double> kinks = {48.0, 60.0, 80.0, 96.0};
  t.volume = integrate(trouser_area, 0.0, height, kinks);
  t.volume_between_planes = integrate(trouser_area, first_z(st), last_z(st), kinks);
  return finish(std::move(st), t);
}

namespace {

// Balls of radii 50 (outer), 30 (cavity) and, with a core, 15, all centred at the origin.
Phantom hollow(const Options& o, bool core, std::uint64_t stream) {
  check_options(o, 2);
  Rng rng(o.seed, stream);
  const double outer = 50.0, cavity = 30.0, inner = 15.0;
  geom::ContourStack st;
  for (int i = 0; i < o.sections; ++i) {
    geom::Section sec;
    sec.z = slice_centre(-outer, outer, i, o.sections);
    const double z2 = sec.z * sec.z;
    add_circle(sec, 0.0, 0.0, std::sqrt(outer * outer - z2), o.points, rng.unit(), 0);
    if (z2 < cavity * cavity) {
      add_circle(sec, 0.0, 0.0, std::sqrt(cavity * cavity - z2), o.points, rng.unit(), 1);
    }
    if (core && z2 < inner * inner) {
      add_circle(sec, 0.0, 0.0, std::sqrt(inner * inner - z2), o.points, rng.unit(), 2);
    }
    st.sections.push_back(std::move(sec));
  }
  Truth t = core ? topology(2, 3, 0) : topology(1, 2, 0);
  const double lo = first_z(st), hi = last_z(st);
  t.volume = 4.0 / 3.0 * kPi * (outer * outer * outer - cavity * cavity * cavity);
  t.volume_between_planes = ball_slab(outer, 0.0, lo, hi) - ball_slab(cavity, 0.0, lo, hi);
  if (core) {
    t.volume += 4.0 / 3.0 * kPi * inner * inner * inner;
    t.volume_between_planes += ball_slab(inner, 0.0, lo, hi);
  }
  return finish(std::move(st), t);
}

}  // namespace

Phantom hollow_sphere(const Options& o) { return hollow(o, false, 8); }

Phantom nested_spheres(const Options& o) { return hollow(o, true, 9); }

Phantom islands(const Options& o) {
  check_options(o, 10);
  Rng rng(o.seed, 10);
  const double a = 45.0, b = 35.0, c = 50.0;
  const double turn = rng.unit();
  struct Ball {
    double x, y, z, r;
  };
  std::vector<Ball> balls;
  for (int k = 0; k < 5; ++k) {
    // Angular slots of 1/5 turn, jittered by at most 0.12 of a slot: neighbours stay
    // more than 2 * 20 apart at distance >= 75, and clear of the body (extent <= 45).
    const double angle = (k + rng.uniform(-0.12, 0.12)) / 5.0;
    const double dist = rng.uniform(75.0, 85.0);
    const double r = rng.uniform(12.0, 20.0);
    double s = 0.0, co = 0.0;
    detail::sincos_turns(angle, s, co);
    balls.push_back({dist * co, dist * s, rng.uniform(-c + r, c - r), r});
  }
  geom::ContourStack st;
  for (int i = 0; i < o.sections; ++i) {
    geom::Section sec;
    sec.z = slice_centre(-c, c, i, o.sections);
    const double s = std::sqrt(1.0 - (sec.z / c) * (sec.z / c));
    add_ellipse(sec, 0.0, 0.0, a * s, b * s, turn, o.points, rng.unit(), 0);
    for (const Ball& ball : balls) {
      const double dz = sec.z - ball.z;
      if (dz * dz < ball.r * ball.r) {
        add_circle(sec, ball.x, ball.y, std::sqrt(ball.r * ball.r - dz * dz), o.points, rng.unit(),
                   0);
      }
    }
    st.sections.push_back(std::move(sec));
  }
  Truth t = topology(6, 6, 0);
  const double lo = first_z(st), hi = last_z(st);
  t.volume = 4.0 / 3.0 * kPi * a * b * c;
  t.volume_between_planes = ball_slab(c, 0.0, lo, hi) * a * b / (c * c);
  for (const Ball& ball : balls) {
    t.volume += 4.0 / 3.0 * kPi * ball.r * ball.r * ball.r;
    t.volume_between_planes += ball_slab(ball.r, ball.z, lo, hi);
  }
  return finish(std::move(st), t);
}

}  // namespace strata::phantoms
