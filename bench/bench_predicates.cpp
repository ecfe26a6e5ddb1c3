// strata-bench predicates [--json] [--degenerate] [--quick]
//
// For each predicate: ns per call on random input and on near-degenerate input, the share
// of calls its floating-point filter settled (geom::detail::*_filter, predicates_internal.hpp,
// on the predicate's main determinant), and ns per call of the exact stage alone
// (geom::detail::*_exact) on the same input. --degenerate adds a third input, "degenerate"
// (exact ties: integer grids and lattice circles / spheres, where the _sos predicates go
// down to their perturbation terms). --quick times shorter (for smoke runs).
//
// Inputs: "random" is uniform in [-1, 1)^d with full mantissas; "near_degenerate" puts
// the points within a few ulps of a line (orient2d), a circle (incircle, incircle_sos,
// the cross-plane tests), a plane (orient3d) or a sphere (insphere, insphere_sos), or
// two differences within ulps of parallel (cross_of_differences).
//
// Each figure is the best of 3 timed runs over a fixed set of 4096 tuples, each run
// lasting >= 40 ms of CPU time (>= 5 ms with --quick). Deterministic inputs (fixed seed).
#include <algorithm>
#include <cmath>
#include <ctime>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "bench.hpp"
#include "predicates_internal.hpp"
#include "strata/geom/predicates.hpp"

namespace strata::bench {
namespace {

using geom::Point2;
using geom::Point3;
using geom::Rank;

constexpr int kTuples = 4096;
constexpr int kMaxArity = 5;

enum class Input { random, near_degenerate, degenerate };
const char* name(Input i) {
  switch (i) {
    case Input::random: return "random";
    case Input::near_degenerate: return "near_degenerate";
    case Input::degenerate: return "degenerate";
  }
  return "?";
}

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : g_(seed) {}
  double uniform() { return std::ldexp(static_cast<double>(g_() >> 11), -52) - 1.0; }
  int range(int lo, int hi) { return lo + static_cast<int>(g_() % static_cast<std::uint64_t>(hi - lo + 1)); }
  double nudge(double x, int ulps) {
    const int k = range(-ulps, ulps);
    for (int i = 0; i < std::abs(k); ++i) x = std::nextafter(x, k < 0 ? -INFINITY : INFINITY);
    return x;
  }
  std::mt19937_64& engine() { return g_; }

 private:
  std::mt19937_64 g_;
};

// One tuple of up to five points (3D; 2D predicates use x, y) with ranks.
struct Tuple {
  Point3 p[kMaxArity];
  Rank r[kMaxArity];
  Point2 q(int i) const { return {p[i].x, p[i].y}; }
};

// Integer points of x^2 + y^2 = 5525 (and of x^2 + y^2 + z^2 = 81): exactly cocircular
// (cospherical) with many points.
std::vector<Point3> lattice(int r2, bool three_d) {
  std::vector<Point3> out;
  const int r = static_cast<int>(std::sqrt(static_cast<double>(r2))) + 1;
  for (int x = -r; x <= r; ++x)
    for (int y = -r; y <= r; ++y)
      for (int z = three_d ? -r : 0; z <= (three_d ? r : 0); ++z)
        if (x * x + y * y + z * z == r2) out.push_back({double(x), double(y), double(z)});
  return out;
}

void on_circle(Rng& g, Point3* p, int n, double cx, double cy, double r) {
  for (int i = 0; i < n; ++i) {
    const double t = 3.14159265358979 * g.uniform();
    p[i] = {g.nudge(cx + r * std::cos(t), 2), g.nudge(cy + r * std::sin(t), 2), 0.0};
  }
}

// What a predicate's inputs look like. `kind` selects the geometry of the near-degenerate
// and degenerate sets: 'l' line, 'c' circle, 'p' plane, 's' sphere, 'x' parallel
// differences.
std::vector<Tuple> make_inputs(Input input, char kind, int arity, bool three_d, std::uint64_t seed) {
  Rng g(seed);
  std::vector<Tuple> out(kTuples);
  static const std::vector<Point3> circle = lattice(5525, false);
  static const std::vector<Point3> small_circle = lattice(325, false);
  static const std::vector<Point3> sphere = lattice(81, true);
  for (Tuple& t : out) {
    std::vector<Rank> ranks(arity);
    for (int i = 0; i < arity; ++i) ranks[i] = static_cast<Rank>(i) * 7 + static_cast<Rank>(g.range(0, 6));
    std::shuffle(ranks.begin(), ranks.end(), g.engine());
    for (int i = 0; i < arity; ++i) t.r[i] = ranks[i];
    if (input == Input::random) {
      for (int i = 0; i < arity; ++i) t.p[i] = {g.uniform(), g.uniform(), three_d ? g.uniform() : 0.0};
      continue;
    }
    if (input == Input::degenerate) {
      if (kind == 'l' || kind == 'p' || kind == 'x') {  // small integer grid
        for (int i = 0; i < arity; ++i)
          t.p[i] = {double(g.range(-2, 2)), double(g.range(-2, 2)), three_d ? double(g.range(-2, 2)) : 0.0};
      } else {
        const auto& set = three_d ? sphere : (kind == 'n' ? small_circle : circle);
        for (int i = 0; i < arity; ++i) t.p[i] = set[static_cast<std::size_t>(g.range(0, int(set.size()) - 1))];
        // nearer: v and w on a second, concentric lattice circle -- equidistant sites.
        if (kind == 'n')
          for (int i = 3; i < arity; ++i) t.p[i] = circle[static_cast<std::size_t>(g.range(0, int(circle.size()) - 1))];
      }
      continue;
    }
    switch (kind) {
      case 'l': {
        for (int i = 0; i < 2; ++i) t.p[i] = {g.uniform(), g.uniform(), 0.0};
        const double s = 2.0 * g.uniform();
        t.p[2] = {g.nudge(t.p[0].x + s * (t.p[1].x - t.p[0].x), 3),
                  g.nudge(t.p[0].y + s * (t.p[1].y - t.p[0].y), 3), 0.0};
        break;
      }
      case 'x': {
        for (int i = 0; i < 3; ++i) t.p[i] = {g.uniform(), g.uniform(), 0.0};
        const double s = 2.0 * g.uniform();
        t.p[3] = {g.nudge(t.p[2].x + s * (t.p[1].x - t.p[0].x), 3),
                  g.nudge(t.p[2].y + s * (t.p[1].y - t.p[0].y), 3), 0.0};
        break;
      }
      case 'c':
        on_circle(g, t.p, arity, g.uniform(), g.uniform(), 0.5 + 0.25 * g.uniform());
        break;
      case 'n': {  // abc on one circle, v and w on a concentric one
        const double cx = g.uniform(), cy = g.uniform();
        on_circle(g, t.p, 3, cx, cy, 0.5 + 0.25 * g.uniform());
        on_circle(g, t.p + 3, arity - 3, cx, cy, 0.5 + 0.25 * g.uniform());
        break;
      }
      case 'p': {
        for (int i = 0; i < 3; ++i) t.p[i] = {g.uniform(), g.uniform(), g.uniform()};
        const double s = g.uniform(), u = g.uniform();
        const Point3& a = t.p[0];
        const Point3& b = t.p[1];
        const Point3& c = t.p[2];
        t.p[3] = {g.nudge(a.x + s * (b.x - a.x) + u * (c.x - a.x), 2),
                  g.nudge(a.y + s * (b.y - a.y) + u * (c.y - a.y), 2),
                  g.nudge(a.z + s * (b.z - a.z) + u * (c.z - a.z), 2)};
        break;
      }
      case 's': {
        const double cx = g.uniform(), cy = g.uniform(), cz = g.uniform();
        for (int i = 0; i < arity; ++i) {
          double u[3], len = 0.0;
          do {
            for (double& c : u) c = g.uniform();
            len = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
          } while (len < 0.1 || len > 1.0);
          t.p[i] = {g.nudge(cx + u[0] / len, 2), g.nudge(cy + u[1] / len, 2), g.nudge(cz + u[2] / len, 2)};
        }
        break;
      }
      default: break;
    }
  }
  return out;
}

using Call = std::function<int(const Tuple&)>;

// Best of 3 runs of at least min_seconds each: ns per call. Timed in process CPU time
// (std::clock), not wall time, so that other jobs on a shared machine inflate the
// figures less.
double time_calls(const std::vector<Tuple>& in, const Call& f, double min_seconds) {
  double best = 1e300;
  volatile int sink = 0;
  for (int rep = 0; rep < 3; ++rep) {
    std::size_t calls = 0;
    int acc = 0;
    const std::clock_t start = std::clock();
    double elapsed = 0.0;
    do {
      for (const Tuple& t : in) acc += f(t);
      calls += in.size();
      elapsed = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
    } while (elapsed < min_seconds);
    sink = sink + acc;
    best = std::min(best, elapsed * 1e9 / static_cast<double>(calls));
  }
  return best;
}

struct Predicate {
  const char* name;
  char kind;
  int arity;
  bool three_d;
  Call call;    // the public predicate
  Call filter;  // its main determinant's filter: non-zero = settled
  Call exact;   // the exact stage of the same determinant
};

std::vector<Predicate> predicates() {
  namespace d = geom::detail;
  std::vector<Predicate> v;
  v.push_back({"orient2d", 'l', 3, false,
               [](const Tuple& t) { return geom::orient2d(t.q(0), t.q(1), t.q(2)); },
               [](const Tuple& t) { return d::orient2d_filter(t.q(0), t.q(1), t.q(2)); },
               [](const Tuple& t) { return d::orient2d_exact(t.q(0), t.q(1), t.q(2)); }});
  v.push_back({"incircle", 'c', 4, false,
               [](const Tuple& t) { return geom::incircle(t.q(0), t.q(1), t.q(2), t.q(3)); },
               [](const Tuple& t) { return d::incircle_filter(t.q(0), t.q(1), t.q(2), t.q(3)); },
               [](const Tuple& t) { return d::incircle_exact(t.q(0), t.q(1), t.q(2), t.q(3)); }});
  v.push_back({"orient3d", 'p', 4, true,
               [](const Tuple& t) { return geom::orient3d(t.p[0], t.p[1], t.p[2], t.p[3]); },
               [](const Tuple& t) { return d::orient3d_filter(t.p[0], t.p[1], t.p[2], t.p[3]); },
               [](const Tuple& t) { return d::orient3d_exact(t.p[0], t.p[1], t.p[2], t.p[3]); }});
  v.push_back({"insphere", 's', 5, true,
               [](const Tuple& t) { return geom::insphere(t.p[0], t.p[1], t.p[2], t.p[3], t.p[4]); },
               [](const Tuple& t) { return d::insphere_filter(t.p[0], t.p[1], t.p[2], t.p[3], t.p[4]); },
               [](const Tuple& t) { return d::insphere_exact(t.p[0], t.p[1], t.p[2], t.p[3], t.p[4]); }});
  v.push_back({"cross_of_differences", 'x', 4, false,
               [](const Tuple& t) { return geom::cross_of_differences(t.q(0), t.q(1), t.q(2), t.q(3)); },
               [](const Tuple& t) { return d::cross_filter(t.q(0), t.q(1), t.q(2), t.q(3)); },
               [](const Tuple& t) { return d::cross_exact(t.q(0), t.q(1), t.q(2), t.q(3)); }});
  v.push_back({"incircle_sos", 'c', 4, false,
               [](const Tuple& t) {
                 return geom::incircle_sos(t.q(0), t.r[0], t.q(1), t.r[1], t.q(2), t.r[2], t.q(3), t.r[3]);
               },
               [](const Tuple& t) { return d::incircle_filter(t.q(0), t.q(1), t.q(2), t.q(3)); },
               [](const Tuple& t) { return d::incircle_exact(t.q(0), t.q(1), t.q(2), t.q(3)); }});
  v.push_back({"insphere_sos", 's', 5, true,
               [](const Tuple& t) {
                 return geom::insphere_sos(t.p[0], t.r[0], t.p[1], t.r[1], t.p[2], t.r[2], t.p[3], t.r[3],
                                           t.p[4], t.r[4]);
               },
               [](const Tuple& t) { return d::insphere_filter(t.p[0], t.p[1], t.p[2], t.p[3], t.p[4]); },
               [](const Tuple& t) { return d::insphere_exact(t.p[0], t.p[1], t.p[2], t.p[3], t.p[4]); }});
  v.push_back({"nearer_to_circumcenter_sos", 'n', 5, false,
               [](const Tuple& t) {
                 return geom::nearer_to_circumcenter_sos(t.q(0), t.r[0], t.q(1), t.r[1], t.q(2), t.r[2],
                                                         t.q(3), t.r[3], t.q(4), t.r[4]);
               },
               [](const Tuple& t) {
                 return d::nearer_determinant_filter(t.q(0), t.q(1), t.q(2), t.q(3), t.q(4));
               },
               [](const Tuple& t) {
                 return d::nearer_determinant_exact(t.q(0), t.q(1), t.q(2), t.q(3), t.q(4));
               }});
  v.push_back({"crossing_excludes_sos", 'c', 5, false,
               [](const Tuple& t) {
                 return geom::crossing_excludes_sos(t.q(0), t.r[0], t.q(1), t.r[1], t.q(2), t.r[2],
                                                    t.q(3), t.r[3], t.q(4), t.r[4]);
               },
               [](const Tuple& t) {
                 return d::crossing_determinant_filter(t.q(0), t.q(1), t.q(2), t.q(3), t.q(4));
               },
               [](const Tuple& t) {
                 return d::crossing_determinant_exact(t.q(0), t.q(1), t.q(2), t.q(3), t.q(4));
               }});
  return v;
}

int run(const std::vector<std::string>& args) {
  bool json = false, degenerate = false, quick = false;
  for (const auto& a : args) {
    if (a == "--json") {
      json = true;
    } else if (a == "--degenerate") {
      degenerate = true;
    } else if (a == "--quick") {
      quick = true;
    } else {
      std::fprintf(stderr,
                   "usage: strata-bench predicates [--json] [--degenerate] [--quick]\n");
      return 2;
    }
  }
  const double min_seconds = quick ? 0.005 : 0.04;
  std::vector<Input> inputs = {Input::random, Input::near_degenerate};
  if (degenerate) inputs.push_back(Input::degenerate);

  std::string out;
  char buf[512];
  if (json) {
    out = "{\"machine\": " + machine_json() + ", \"predicates\": [";
  } else {
    std::printf("%-28s %-16s %10s %12s %12s\n", "predicate", "input", "ns/call", "filter_share",
                "exact ns");
  }
  bool first = true;
  std::uint64_t seed = 1;
  for (const Predicate& p : predicates()) {
    for (Input in : inputs) {
      const auto tuples = make_inputs(in, p.kind, p.arity, p.three_d, seed++);
      std::size_t settled = 0;
      for (const Tuple& t : tuples) settled += p.filter(t) != 0;
      const double share = static_cast<double>(settled) / static_cast<double>(tuples.size());
      const double ns = time_calls(tuples, p.call, min_seconds);
      const double exact_ns = time_calls(tuples, p.exact, min_seconds);
      if (json) {
        std::snprintf(buf, sizeof buf,
                      "%s\n  {\"name\": \"%s\", \"input\": \"%s\", \"ns_per_call\": %.2f, "
                      "\"filter_share\": %.4f, \"exact_ns_per_call\": %.2f}",
                      first ? "" : ",", p.name, name(in), ns, share, exact_ns);
        out += buf;
      } else {
        std::printf("%-28s %-16s %10.2f %12.4f %12.2f\n", p.name, name(in), ns, share, exact_ns);
        std::fflush(stdout);
      }
      first = false;
    }
  }
  if (json) std::printf("%s\n]}\n", out.c_str());
  return 0;
}

const Command kCommand{"predicates", "ns per call, filter share and exact cost of each predicate", &run};

}  // namespace
}  // namespace strata::bench
