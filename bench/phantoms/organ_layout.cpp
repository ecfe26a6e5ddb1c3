// Organ-like outlines: r(theta) = R(t) e(theta) (1 + sum_k a_k(t) cos(k theta + phi_k(t)))
// around a drifting centre, with R a smooth profile along the track, e an ellipse of
// random aspect and axis, and six harmonics k = 2..7 whose amplitudes sum to at most
// 0.25. Star-shaped from the centre by construction, so sampling at equal angles gives
// a simple polygon; containment of holes and separation of branches are enforced on
// the sampled radii with the bound below.
#include "phantoms/organ_layout.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "phantoms/support.hpp"

namespace strata::phantoms::detail {

namespace {

constexpr int kHarmonics = 6;

struct Outline {
  double amp[kHarmonics];
  double phase0[kHarmonics];
  double phase_drift[kHarmonics];
  double amp_freq[kHarmonics];
  double amp_phase[kHarmonics];
  double aspect, axis0, axis_drift;
  double size_freq, size_phase;
};

Outline random_outline(Rng& rng) {
  Outline o{};
  double sum = 0.0;
  for (int k = 0; k < kHarmonics; ++k) {
    o.amp[k] = rng.uniform(0.2, 1.0) / ((k + 2.0) * std::sqrt(k + 2.0));  // ~ k^-1.5
    sum += o.amp[k];
    o.phase0[k] = rng.unit();
    o.phase_drift[k] = rng.uniform(-0.3, 0.3);
    o.amp_freq[k] = rng.uniform(0.3, 1.5);
    o.amp_phase[k] = rng.unit();
  }
  const double total = rng.uniform(0.12, 0.25);
  for (double& a : o.amp) a *= total / sum;
  o.aspect = rng.uniform(0.7, 1.0);
  o.axis0 = rng.unit();
  o.axis_drift = rng.uniform(-0.15, 0.15);
  o.size_freq = rng.uniform(0.5, 1.5);
  o.size_phase = rng.unit();
  return o;
}

// Not std::hypot: only the correctly rounded operations, for identical output everywhere.
double distance(double ax, double ay, double bx, double by) {
  return std::sqrt((ax - bx) * (ax - bx) + (ay - by) * (ay - by));
}

double sin_turns(double t) {
  double s = 0.0, c = 0.0;
  sincos_turns(t, s, c);
  return s;
}

// Smooth size profile along a track, in [0.58, 1.1]: swells in the middle, wobbles.
double profile(const Outline& o, double t) {
  return (0.5 + 0.5 * sin_turns(0.5 * (0.1 + 0.8 * t))) *
         (1.0 + 0.1 * sin_turns(o.size_freq * t + o.size_phase));
}

struct LaneMotion {
  double fx, px, fy, py;  // drift frequencies and phases
  double branch_axis;     // direction of the Left -> Right offset, in turns
};

struct Item {  // one contour: a track in one section
  int track;
  double cx, cy;  // centre
  double base;    // base radius R
  double t;       // position along the track, 0..1
  double start;   // angle of the first vertex, in 1/n turns
  int n = 0;      // vertices
  std::vector<double> radius;
  std::vector<double> dir_c, dir_s;  // direction of each vertex from the centre
  double max_r = 0.0, min_r = 0.0;
};

double track_t(const Track& tr, int i) {
  return tr.last == tr.first ? 0.5 : static_cast<double>(i - tr.first) / (tr.last - tr.first);
}

}  // namespace

geom::ContourStack build_organs(const Layout& layout, std::uint64_t seed) {
  const int nt = static_cast<int>(layout.tracks.size());
  std::vector<Outline> outlines;
  for (int k = 0; k < nt; ++k) {
    Rng rng(seed, 1000 + static_cast<std::uint64_t>(k));
    outlines.push_back(random_outline(rng));
  }
  std::vector<LaneMotion> motion;
  for (std::size_t l = 0; l < layout.lanes.size(); ++l) {
    Rng rng(seed, 500 + l);
    motion.push_back(
        {rng.uniform(0.3, 1.2), rng.unit(), rng.uniform(0.3, 1.2), rng.unit(), rng.unit()});
  }
  const double span = std::max(1, layout.sections - 1);

  // The centre and base radius of track k in section i (parents before holes).
  auto place = [&](int k, int i, double& cx, double& cy, double& base) {
    const Track& tr = layout.tracks[static_cast<std::size_t>(k)];
    const Lane& lane = layout.lanes[static_cast<std::size_t>(tr.lane)];
    const LaneMotion& m = motion[static_cast<std::size_t>(tr.lane)];
    const double u = i / span;
    const double p = profile(outlines[static_cast<std::size_t>(k)], track_t(tr, i));
    cx = lane.x + 0.08 * lane.radius * sin_turns(m.fx * u + m.px);
    cy = lane.y + 0.08 * lane.radius * sin_turns(m.fy * u + m.py);
    base = tr.size * lane.radius * p;
    if (tr.role == Role::Left || tr.role == Role::Right) {
      double s = 0.0, c = 0.0;
      sincos_turns(m.branch_axis, s, c);
      const double side = tr.role == Role::Left ? -0.42 : 0.42;
      cx += side * lane.radius * c;
      cy += side * lane.radius * s;
    } else if (tr.role == Role::Hole) {
      const Track& parent = layout.tracks[static_cast<std::size_t>(tr.parent)];
      const double pp = profile(outlines[static_cast<std::size_t>(tr.parent)], track_t(parent, i));
      cx += (tr.ox * lane.radius) * pp;
      cy += (tr.oy * lane.radius) * pp;
      base = tr.size * parent.size * lane.radius * pp * p;
    }
  };

  // Pass 1: every contour's size, for the allocation of points.
  std::vector<double> weights;
  for (int i = 0; i < layout.sections; ++i) {
    for (int k = 0; k < nt; ++k) {
      const Track& tr = layout.tracks[static_cast<std::size_t>(k)];
      if (i < tr.first || i > tr.last) continue;
      double cx = 0.0, cy = 0.0, base = 0.0;
      place(k, i, cx, cy, base);
      weights.push_back(base);
    }
  }
  const std::vector<int> counts = allocate(layout.points, weights, 6);

  // Pass 2: sample, enforce clearances, emit; one section at a time.
  geom::ContourStack stack;
  stack.sections.reserve(static_cast<std::size_t>(layout.sections));
  std::size_t next_count = 0;
  for (int i = 0; i < layout.sections; ++i) {
    std::vector<Item> items;
    std::vector<int> item_of(static_cast<std::size_t>(nt), -1);
    for (int k = 0; k < nt; ++k) {
      const Track& tr = layout.tracks[static_cast<std::size_t>(k)];
      if (i < tr.first || i > tr.last) continue;
      Item it;
      it.track = k;
      place(k, i, it.cx, it.cy, it.base);
      it.t = track_t(tr, i);
      it.n = counts[next_count++];
      const Outline& o = outlines[static_cast<std::size_t>(k)];
      Rng rng(seed ^ 0x5EEDull,
              (static_cast<std::uint64_t>(i) << 20) + static_cast<std::uint64_t>(k));
      it.start = rng.unit();
      double amp[kHarmonics], phi[kHarmonics];
      for (int h = 0; h < kHarmonics; ++h) {
        double s = 0.0, c = 0.0;
        sincos_turns(o.amp_freq[h] * it.t + o.amp_phase[h], s, c);
        amp[h] = o.amp[h] * (0.75 + 0.25 * c);
        phi[h] = o.phase0[h] + o.phase_drift[h] * it.t;
      }
      double axis_s = 0.0, axis_c = 0.0, phi_s[kHarmonics], phi_c[kHarmonics];
      sincos_turns(o.axis0 + o.axis_drift * it.t, axis_s, axis_c);
      for (int h = 0; h < kHarmonics; ++h) sincos_turns(phi[h], phi_s[h], phi_c[h]);
      it.radius.resize(static_cast<std::size_t>(it.n));
      it.dir_c.resize(static_cast<std::size_t>(it.n));
      it.dir_s.resize(static_cast<std::size_t>(it.n));
      for (int j = 0; j < it.n; ++j) {
        double s1 = 0.0, c1 = 0.0;
        sincos_turns((j + it.start) / it.n, s1, c1);
        it.dir_c[static_cast<std::size_t>(j)] = c1;
        it.dir_s[static_cast<std::size_t>(j)] = s1;
        // Ellipse factor from the angle to the axis; harmonics cos(k theta + phi_k) from
        // the powers of (cos theta, sin theta) by complex multiplication.
        const double c = c1 * axis_c + s1 * axis_s, s = s1 * axis_c - c1 * axis_s;
        const double e = o.aspect / std::sqrt(o.aspect * o.aspect * c * c + s * s);
        double ck = c1 * c1 - s1 * s1, sk = 2.0 * s1 * c1;  // k = 2
        double wave = 1.0;
        for (int h = 0; h < kHarmonics; ++h) {
          wave += amp[h] * (ck * phi_c[h] - sk * phi_s[h]);
          const double cn = ck * c1 - sk * s1;
          sk = sk * c1 + ck * s1;
          ck = cn;
        }
        it.radius[static_cast<std::size_t>(j)] = it.base * e * wave;
      }
      item_of[static_cast<std::size_t>(k)] = static_cast<int>(items.size());
      items.push_back(std::move(it));
    }
    auto refresh = [](Item& it) {
      it.max_r = *std::max_element(it.radius.begin(), it.radius.end());
      it.min_r = *std::min_element(it.radius.begin(), it.radius.end());
    };
    auto shrink = [&](Item& it, double factor) {
      for (double& r : it.radius) r *= factor;
      refresh(it);
    };
    for (Item& it : items) refresh(it);
    // A polygon whose vertices lie at equal angles 1/n turn apart, at distances >= m
    // from the centre, contains the disc of radius m cos(pi / n) about it; a polygon
    // with vertices at distances <= M lies in the disc of radius M. The margins (0.95,
    // 0.97) keep rounding to 0.001 far from mattering.
    auto inradius = [](const Item& it) {
      double s = 0.0, c = 0.0;
      sincos_turns(0.5 / it.n, s, c);
      return it.min_r * c;
    };
    for (Item& it : items) {  // stay in the lane
      const Track& tr = layout.tracks[static_cast<std::size_t>(it.track)];
      if (tr.role == Role::Hole) continue;
      const Lane& lane = layout.lanes[static_cast<std::size_t>(tr.lane)];
      const double off = distance(it.cx, it.cy, lane.x, lane.y);
      const double room = 0.97 * lane.radius - off;
      if (room <= 0.0) throw std::logic_error("strata::phantoms: contour centre outside its lane");
      if (it.max_r > room) shrink(it, room / it.max_r);
    }
    auto separate = [&](Item& a, Item& b) {
      const double d = distance(a.cx, a.cy, b.cx, b.cy);
      const double need = a.max_r + b.max_r;
      if (need > 0.95 * d) {
        shrink(a, 0.95 * d / need);
        shrink(b, 0.95 * d / need);
      }
    };
    for (Item& a : items) {  // branches side by side
      const Track& ta = layout.tracks[static_cast<std::size_t>(a.track)];
      if (ta.role != Role::Left) continue;
      for (Item& b : items) {
        const Track& tb = layout.tracks[static_cast<std::size_t>(b.track)];
        if (tb.role == Role::Right && tb.lane == ta.lane) separate(a, b);
      }
    }
    for (Item& h : items) {  // holes inside their parent, pulled in if needed
      const Track& th = layout.tracks[static_cast<std::size_t>(h.track)];
      if (th.role != Role::Hole) continue;
      const int pi = item_of[static_cast<std::size_t>(th.parent)];
      if (pi < 0) throw std::logic_error("strata::phantoms: hole outside its parent's run");
      const Item& p = items[static_cast<std::size_t>(pi)];
      const double off = distance(h.cx, h.cy, p.cx, p.cy);
      const double room = 0.95 * inradius(p);
      if (off + h.max_r > room) {
        const double f = room / (off + h.max_r);
        h.cx = p.cx + (h.cx - p.cx) * f;
        h.cy = p.cy + (h.cy - p.cy) * f;
        shrink(h, f);
      }
    }
    for (std::size_t a = 0; a < items.size(); ++a) {  // holes of one parent apart
      const Track& ta = layout.tracks[static_cast<std::size_t>(items[a].track)];
      if (ta.role != Role::Hole) continue;
      for (std::size_t b = a + 1; b < items.size(); ++b) {
        const Track& tb = layout.tracks[static_cast<std::size_t>(items[b].track)];
        if (tb.role == Role::Hole && tb.parent == ta.parent) separate(items[a], items[b]);
      }
    }

    geom::Section sec;
    sec.z = quantize(layout.z0 + layout.spacing * i);
    for (const Item& it : items) {
      geom::Contour c;
      c.points.reserve(static_cast<std::size_t>(it.n));
      for (int j = 0; j < it.n; ++j) {
        const std::size_t jj = static_cast<std::size_t>(j);
        const double co = it.dir_c[jj], s = it.dir_s[jj];
        const double r = it.radius[jj];
        c.points.push_back({quantize(it.cx + r * co), quantize(it.cy + r * s)});
      }
      if (layout.tracks[static_cast<std::size_t>(it.track)].role != Role::Hole) {
        reverse_contour(c);
      }
      sec.contours.push_back(std::move(c));
    }
    stack.sections.push_back(std::move(sec));
  }
  return stack;
}

}  // namespace strata::phantoms::detail
