// Pixel-traced phantoms: each section rasterized on a grid (pixel centres at integer
// coordinates) and its boundary traced by marching squares with edge-midpoint vertices.
//
// Marching squares, as done here. A cell has the pixel centres c0 = (i, j), c1 = (i+1, j),
// c2 = (i+1, j+1), c3 = (i, j+1) as corners and edges e_k = c_k -> c_(k+1) in
// counter-clockwise order:
//
//        c3 ---e2--- c2
//        |            |
//        e3          e1
//        |            |
//        c0 ---e0--- c1
//
// An edge whose corners differ is crossed; its midpoint is a vertex. The crossings of a
// cell alternate between "in -> out" and "out -> in" (walking counter-clockwise), and
// each in -> out crossing is joined to the next crossing counter-clockwise. That keeps
// the inside on the left of every segment, and in the two saddle cases (c0, c2 inside
// or c1, c3 inside) it cuts off the two outside corners, so diagonal inside pixels are
// connected. An edge is in -> out in exactly one of its two cells, so every vertex has
// one segment in and one out: the segments form disjoint closed curves, each vertex used
// once, and segments of different cells meet only at shared vertices. Hence simple,
// pairwise disjoint polygons.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "phantoms/phantoms.hpp"
#include "phantoms/support.hpp"

namespace strata::phantoms {

std::vector<geom::Contour> trace_mask(const std::vector<std::uint8_t>& mask, int width,
                                      int height) {
  if (width <= 0 || height <= 0 ||
      mask.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {
    throw std::invalid_argument("strata::phantoms::trace_mask: mask size disagrees");
  }
  const long long w = width, h = height;
  auto in = [&](long long i, long long j) {
    return i >= 0 && j >= 0 && i < w && j < h && mask[static_cast<std::size_t>(j * w + i)] != 0;
  };
  // Edge ids: horizontal (i, j)-(i+1, j) for i in [-1, w), j in [0, h); then vertical
  // (i, j)-(i, j+1) for i in [0, w), j in [-1, h). Only those can be crossed.
  const long long nh = (w + 1) * h;
  auto hid = [&](long long i, long long j) { return j * (w + 1) + (i + 1); };
  auto vid = [&](long long i, long long j) { return nh + (j + 1) * w + i; };
  std::vector<long long> next(static_cast<std::size_t>(nh + w * (h + 1)), -1);
  for (long long j = -1; j < h; ++j) {
    for (long long i = -1; i < w; ++i) {
      const bool c[4] = {in(i, j), in(i + 1, j), in(i + 1, j + 1), in(i, j + 1)};
      if (c[0] == c[1] && c[1] == c[2] && c[2] == c[3]) continue;
      const long long e[4] = {hid(i, j), vid(i + 1, j), hid(i, j + 1), vid(i, j)};
      for (int k = 0; k < 4; ++k) {
        if (!(c[k] && !c[(k + 1) % 4])) continue;  // not an in -> out crossing
        int m = (k + 1) % 4;
        while (c[m] == c[(m + 1) % 4]) m = (m + 1) % 4;  // next crossing ccw
        next[static_cast<std::size_t>(e[k])] = e[m];
      }
    }
  }
  auto vertex = [&](long long id) -> geom::Point2 {
    if (id < nh) {
      const long long j = id / (w + 1), i = id % (w + 1) - 1;
      return {static_cast<double>(i) + 0.5, static_cast<double>(j)};
    }
    const long long r = id - nh;
    const long long j = r / w - 1, i = r % w;
    return {static_cast<double>(i), static_cast<double>(j) + 0.5};
  };
  // Start each contour at its lowest, then leftmost vertex: scan rows of y = j
  // (horizontal edges) and y = j + 0.5 (vertical edges) upwards, left to right.
  std::vector<geom::Contour> out;
  std::vector<char> seen(next.size(), 0);
  auto trace_from = [&](long long start) {
    if (next[static_cast<std::size_t>(start)] < 0 || seen[static_cast<std::size_t>(start)]) return;
    geom::Contour c;
    for (long long id = start; !seen[static_cast<std::size_t>(id)];
         id = next[static_cast<std::size_t>(id)]) {
      seen[static_cast<std::size_t>(id)] = 1;
      c.points.push_back(vertex(id));
    }
    detail::reverse_contour(c);  // traced ccw around the inside: NUAGES wants outer cw
    out.push_back(std::move(c));
  };
  for (long long j = -1; j < h; ++j) {
    if (j >= 0) {
      for (long long i = -1; i < w; ++i) trace_from(hid(i, j));
    }
    for (long long i = 0; i < w; ++i) trace_from(vid(i, j));
  }
  return out;
}

namespace {

using detail::kPi;
using detail::require;
using detail::Rng;

void check_pixel_options(const Options& o) {
  require(o.points >= 16 && o.points <= 20000, "points must be in [16, 20000]");
  require(o.sections >= 2 && o.sections <= 10000, "sections must be in [2, 10000]");
  require(static_cast<double>(o.points) * o.points * o.sections <= 1e10,
          "points^2 * sections must be at most 10^10 (the pixels rasterized)");
}

// Rasterizes inside(x, y, z) on a size x size grid for each of `sections` planes at the
// centres of equal slices of [lo, hi], and traces every section.
template <class Inside>
geom::ContourStack rasterize(int size, double lo, double hi, int sections, Inside inside) {
  geom::ContourStack st;
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(size) * static_cast<std::size_t>(size));
  for (int s = 0; s < sections; ++s) {
    geom::Section sec;
    sec.z = detail::slice_centre(lo, hi, s, sections);
    for (int j = 0; j < size; ++j) {
      for (int i = 0; i < size; ++i) {
        mask[static_cast<std::size_t>(j) * static_cast<std::size_t>(size) +
             static_cast<std::size_t>(i)] =
            inside(static_cast<double>(i), static_cast<double>(j), sec.z) ? 1 : 0;
      }
    }
    sec.contours = trace_mask(mask, size, size);
    st.sections.push_back(std::move(sec));
  }
  return st;
}

Phantom finish(geom::ContourStack st, Truth t) {
  t.prism_volume = prism_volume(st);
  return {std::move(st), t};
}

}  // namespace

Phantom pixel_torus(const Options& o) {
  check_pixel_options(o);
  Rng rng(o.seed, 20);
  // A circle of radius r pixels gives about 8 r vertices; the outer one has r = 70 k.
  const double k = o.points / 560.0;
  const double big = 50.0 * k, r = 20.0 * k;
  const int size = 2 * static_cast<int>(std::ceil(70.0 * k)) + 6;
  const double cx = size / 2 + rng.unit(), cy = size / 2 + rng.unit();
  geom::ContourStack st = rasterize(size, -r, r, o.sections, [&](double x, double y, double z) {
    const double rho = std::sqrt((x - cx) * (x - cx) + (y - cy) * (y - cy));
    return (rho - big) * (rho - big) + z * z < r * r;
  });
  Truth t;
  t.components = 1;
  t.shells = 1;
  t.genus = 1;
  t.volume = 2.0 * kPi * kPi * big * r * r;
  auto primitive = [&](double z) {
    return 2.0 * kPi * big * (z * std::sqrt(r * r - z * z) + r * r * std::asin(z / r));
  };
  t.volume_between_planes = primitive(st.sections.back().z) - primitive(st.sections.front().z);
  return finish(std::move(st), t);
}

Phantom pixel_spheres(const Options& o) {
  check_pixel_options(o);
  Rng rng(o.seed, 21);
  // The union's outline has an L1 length of about 2 (130 + 80) k = 420 k.
  const double k = o.points / 420.0;
  const double r = 40.0 * k, d = 25.0 * k;
  const int size = 2 * static_cast<int>(std::ceil(65.0 * k)) + 6;
  const double cx = size / 2 + rng.unit(), cy = size / 2 + rng.unit();
  geom::ContourStack st = rasterize(size, -r, r, o.sections, [&](double x, double y, double z) {
    const double dy2 = (y - cy) * (y - cy) + z * z;
    const double a = x - cx + d, b = x - cx - d;
    return a * a + dy2 < r * r || b * b + dy2 < r * r;
  });
  Truth t;
  t.components = 1;
  t.shells = 1;
  t.genus = 0;
  const double gap = 2.0 * d;
  t.volume = 8.0 / 3.0 * kPi * r * r * r -
             kPi * (4.0 * r + gap) * (2.0 * r - gap) * (2.0 * r - gap) / 12.0;
  // Between the planes: Simpson's rule on the exact section area (two discs minus their
  // lens), split where the discs start to overlap.
  auto area = [&](double z) {
    const double s2 = std::max(0.0, r * r - z * z);
    const double s = std::sqrt(s2);
    double lens = 0.0;
    if (gap < 2.0 * s) {
      lens = 2.0 * s2 * std::acos(gap / (2.0 * s)) - 0.5 * gap * std::sqrt(4.0 * s2 - gap * gap);
    }
    return 2.0 * kPi * s2 - lens;
  };
  const double lo = st.sections.front().z, hi = st.sections.back().z;
  const double zk = std::sqrt(r * r - d * d);
  double total = 0.0;
  const double pieces[4] = {lo, std::clamp(-zk, lo, hi), std::clamp(zk, lo, hi), hi};
  for (int p = 0; p < 3; ++p) {
    const double a = pieces[p], b = pieces[p + 1];
    if (b <= a) continue;
    const int n = 20000;
    const double step = (b - a) / n;
    double sum = area(a) + area(b);
    for (int i = 1; i < n; ++i) sum += area(a + i * step) * (i % 2 ? 4.0 : 2.0);
    total += sum * step / 3.0;
  }
  t.volume_between_planes = total;
  return finish(std::move(st), t);
}

namespace {

// r(theta) = base (1 + sum_k a_k cos(k theta + phi_k)), k = 2..5, given the direction
// (c, s) = (cos theta, sin theta); cos(k theta), sin(k theta) by complex powers.
// The phases drift with z: call at() once per section before radius().
struct Wavy {
  double amp[4];
  double phase[4];
  double drift[4];
  double pc[4], ps[4];  // cos and sin of the phases at the current z
  void at(double z_frac) {
    for (int k = 0; k < 4; ++k) detail::sincos_turns(phase[k] + drift[k] * z_frac, ps[k], pc[k]);
  }
  double radius(double c, double s, double base) const {
    double ck = c, sk = s, wave = 1.0;
    for (int k = 0; k < 4; ++k) {
      const double c2 = ck * c - sk * s, s2 = sk * c + ck * s;  // (k + 2) theta
      ck = c2;
      sk = s2;
      wave += amp[k] * (ck * pc[k] - sk * ps[k]);
    }
    return base * wave;
  }
  double area_factor() const {  // (1/2) integral of r^2 over a turn, over pi base^2
    double sum = 0.0;
    for (double a : amp) sum += a * a;
    return 1.0 + 0.5 * sum;
  }
};

Wavy random_wavy(Rng& rng, double total) {
  Wavy w{};
  double sum = 0.0;
  for (int k = 0; k < 4; ++k) {
    w.amp[k] = rng.uniform(0.3, 1.0) / (k + 2.0);
    sum += w.amp[k];
    w.phase[k] = rng.unit();
    w.drift[k] = rng.uniform(-0.25, 0.25);
  }
  for (double& a : w.amp) a *= total / sum;
  return w;
}

}  // namespace

Phantom pixel_organ(const Options& o) {
  check_pixel_options(o);
  Rng rng(o.seed, 22);
  // Outer outline: base 60 k (1 + waves of total amplitude 0.2), about 480 k vertices.
  const double k = o.points / 480.0;
  const double outer = 60.0 * k, cavity = 0.45 * outer, core = 0.15 * outer;
  const double z_outer = 60.0 * k, z_cavity = 0.6 * z_outer;
  Wavy wo = random_wavy(rng, 0.2), wc = random_wavy(rng, 0.2);
  double prepared = std::nan("");
  const int size = 2 * static_cast<int>(std::ceil(1.2 * outer)) + 6;
  const double cx = size / 2 + rng.unit(), cy = size / 2 + rng.unit();
  // The cavity stays inside the outline (0.45 * 1.2 sqrt(1 - (z / 0.6 Z)^2) is below
  // 0.8 sqrt(1 - (z / Z)^2) for every |z| < 0.6 Z) and the core inside the cavity.
  geom::ContourStack st =
      rasterize(size, -z_outer, z_outer, o.sections, [&](double x, double y, double z) {
        if (!(z == prepared)) {
          wo.at(z / z_outer);
          wc.at(z / z_outer);
          prepared = z;
        }
        const double dx = x - cx, dy = y - cy;
        const double rho2 = dx * dx + dy * dy;
        if (rho2 + z * z < core * core) return true;
        const double rho = std::sqrt(rho2);
        const double c = rho > 0.0 ? dx / rho : 1.0, s = rho > 0.0 ? dy / rho : 0.0;
        const double fo = 1.0 - (z / z_outer) * (z / z_outer);
        if (fo <= 0.0 || rho >= wo.radius(c, s, outer * std::sqrt(fo))) return false;
        const double fc = 1.0 - (z / z_cavity) * (z / z_cavity);
        return fc <= 0.0 || rho >= wc.radius(c, s, cavity * std::sqrt(fc));
      });
  Truth t;
  t.components = 2;
  t.shells = 3;
  t.genus = 0;
  const double lo = st.sections.front().z, hi = st.sections.back().z;
  const double fo = wo.area_factor() * outer * outer / (z_outer * z_outer);
  const double fc = wc.area_factor() * cavity * cavity / (z_cavity * z_cavity);
  t.volume =
      4.0 / 3.0 * kPi *
      (fo * z_outer * z_outer * z_outer - fc * z_cavity * z_cavity * z_cavity + core * core * core);
  t.volume_between_planes = fo * detail::ball_slab(z_outer, 0.0, lo, hi) -
                            fc * detail::ball_slab(z_cavity, 0.0, lo, hi) +
                            detail::ball_slab(core, 0.0, lo, hi);
  return finish(std::move(st), t);
}

}  // namespace strata::phantoms
