// strata-bench delaunay: per-vertex cost of the per-plane triangulation.
//
// Input: a grid of wobbly closed contours with radial noise (1000 vertices each, or fewer
// for small n), n vertices in all. Orders:
//   contour  PlaneTriangulation in contour order (coarse to fine along each contour,
//            located from the contour neighbour): (a), and (a)-(c).
//   sorted   the same plane with spatial_order (one Hilbert order over all vertices).
//   random   the vertices shuffled, inserted one by one by Triangulation::insert (the walk
//            from the previous vertex has no locality: O(sqrt n) steps; only up to
//            --max-random vertices, 2e5 by default).
// Reported: processor-time microseconds per input vertex for (a) and for (a)-(c), mean walk steps per
// located point, points added by (b) and (c) in % of the input. The processor time of (a)
// includes the kernel's: the page faults of the first touch of fresh memory (about 68 bytes
// per vertex, 17 faults per 1000 vertices), each ~10 us on the development VM (the
// hypervisor backs the page), so their count is shown too. (a) is timed twice:
//   cold    a new PlaneTriangulation (fresh memory, as a single plane gets it);
//   reused  PlaneTriangulation::assign into an object that already held this plane (its
//           arrays keep their capacity: no fresh memory), as when many planes are
//           triangulated in a row into one object. Same triangulation.
//
// For instruction counts (the machine is shared, wall times drift), one size, one order and
// step (a) only, e.g.
//   valgrind --tool=callgrind build/bin/strata-bench delaunay --min 1e5 --max 1e5
//       --orders contour --a-only
// and divide the instructions of PlaneTriangulation::build by 3n (with --repeat 1 each size
// builds the plane three times: cold, then the reused object filled once and timed once).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "bench.hpp"
#include "strata/delaunay2d/plane.hpp"
#include "strata/delaunay2d/triangulation.hpp"

namespace {

using strata::delaunay2d::PlaneOptions;
using strata::delaunay2d::PlaneTriangulation;
using strata::delaunay2d::Triangulation;
using strata::geom::Contour;
using strata::geom::Point2;
using strata::bench::minor_page_faults;

constexpr double kPi = 3.14159265358979323846;

std::vector<Contour> make_contours(std::size_t n) {
  const std::size_t per = std::min<std::size_t>(n, 1000);
  const std::size_t count = (n + per - 1) / per;
  const std::size_t side = static_cast<std::size_t>(std::ceil(std::sqrt(double(count))));
  std::vector<Contour> out;
  std::size_t left = n;
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t m = std::min(per, left);
    left -= m;
    const double cx = 10.0 * double(k % side);
    const double cy = 10.0 * double(k / side);
    const double phase = 0.7 * double(k);
    Contour c;
    c.points.reserve(m);
    std::uint64_t noise = 0x9E3779B97F4A7C15ull * (k + 1);
    for (std::size_t i = 0; i < m; ++i) {
      noise ^= noise << 13;
      noise ^= noise >> 7;
      noise ^= noise << 17;
      // Radial noise of +-1.5% of the radius: a traced boundary, not a smooth curve, so
      // that (b) and (c) have work to do.
      const double jitter = 0.03 * (double(noise >> 11) * 0x1p-53 - 0.5);
      const double a = 2 * kPi * double(i) / double(m);
      const double r =
          4.0 * (1 + 0.2 * std::sin(3 * a + phase) + 0.08 * std::sin(11 * a) + jitter);
      c.points.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
    }
    out.push_back(std::move(c));
  }
  return out;
}

// Processor time, not wall time: the machine is shared, and the work is single-threaded.
double seconds_since(std::clock_t t0) { return double(std::clock() - t0) / CLOCKS_PER_SEC; }

struct Run {
  std::size_t n = 0;
  const char* order = "";
  double us_a = 0;
  double faults_a = -1;  // page faults of (a) per 1000 vertices (< 0: unknown)
  double us_a_reused = -1;  // (a) by assign() into a reused object (< 0: not measured)
  double faults_a_reused = -1;
  double us_abc = -1;  // < 0: not measured
  double walk = 0;
  double containment_pct = -1;
  double obtuse_pct = -1;
};

// `reused` already holds this plane (or is empty on the first call: then it is filled once
// untimed first).
Run run_plane(const std::vector<Contour>& contours, std::size_t n, bool spatial, bool a_only_run,
              PlaneTriangulation& reused) {
  Run r;
  r.n = n;
  r.order = spatial ? "sorted" : "contour";
  PlaneOptions a_only;
  a_only.containment = false;
  a_only.obtuse = false;
  a_only.spatial_order = spatial;
  double faults0 = minor_page_faults();
  auto t0 = std::clock();
  {
    const PlaneTriangulation p(contours, 0.0, a_only);
    r.us_a = seconds_since(t0) * 1e6 / double(n);
    const double faults1 = minor_page_faults();
    if (faults0 >= 0 && faults1 >= 0) r.faults_a = (faults1 - faults0) * 1e3 / double(n);
    r.walk = double(p.stats().walk_steps) / double(std::max<std::uint64_t>(1, p.stats().insertions));
  }
  if (reused.vertex_count() == 0) reused.assign(contours, 0.0, a_only);
  faults0 = minor_page_faults();
  t0 = std::clock();
  reused.assign(contours, 0.0, a_only);
  r.us_a_reused = seconds_since(t0) * 1e6 / double(n);
  const double faults1 = minor_page_faults();
  if (faults0 >= 0 && faults1 >= 0) r.faults_a_reused = (faults1 - faults0) * 1e3 / double(n);
  if (a_only_run) return r;
  PlaneOptions all;
  all.spatial_order = spatial;
  t0 = std::clock();
  const PlaneTriangulation p(contours, 0.0, all);
  r.us_abc = seconds_since(t0) * 1e6 / double(n);
  r.containment_pct = 100.0 * double(p.stats().added_containment) / double(n);
  r.obtuse_pct = 100.0 * double(p.stats().added_obtuse) / double(n);
  return r;
}

Run run_random(const std::vector<Contour>& contours, std::size_t n) {
  std::vector<Point2> pts;
  pts.reserve(n);
  for (const Contour& c : contours) pts.insert(pts.end(), c.points.begin(), c.points.end());
  std::uint64_t state = 88172645463325252ull;
  for (std::size_t i = pts.size(); i > 1; --i) {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    std::swap(pts[i - 1], pts[state % i]);
  }
  Run r;
  r.n = n;
  r.order = "random";
  const double faults0 = minor_page_faults();
  const auto t0 = std::clock();
  Triangulation t;
  t.reserve(n);
  for (const Point2& p : pts) t.insert(p);
  r.us_a = seconds_since(t0) * 1e6 / double(n);
  const double faults1 = minor_page_faults();
  if (faults0 >= 0 && faults1 >= 0) r.faults_a = (faults1 - faults0) * 1e3 / double(n);
  r.walk = double(t.stats().walk_steps) / double(n);
  return r;
}

// The best (least processor time) of k runs, field by field; faults go with the best (a).
template <class F>
Run best_of(int k, F&& once) {
  Run best = once();
  for (int i = 1; i < k; ++i) {
    const Run r = once();
    if (r.us_a < best.us_a) {
      best.us_a = r.us_a;
      best.faults_a = r.faults_a;
    }
    if (r.us_a_reused >= 0 && r.us_a_reused < best.us_a_reused) {
      best.us_a_reused = r.us_a_reused;
      best.faults_a_reused = r.faults_a_reused;
    }
    if (r.us_abc >= 0 && r.us_abc < best.us_abc) best.us_abc = r.us_abc;
  }
  return best;
}

std::string number(double v) {
  if (v < 0) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string fixed3(double v) {
  if (v < 0) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

int run(const std::vector<std::string>& args) {
  bool json = false;
  std::size_t max_n = 1000000;
  std::size_t max_random = 200000;
  std::size_t min_n = 1000;
  std::string orders = "contour,sorted,random";
  bool a_only = false;
  int repeat = 1;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--json") {
      json = true;
    } else if (args[i] == "--max" && i + 1 < args.size()) {
      max_n = static_cast<std::size_t>(std::atof(args[++i].c_str()));
    } else if (args[i] == "--min" && i + 1 < args.size()) {
      min_n = static_cast<std::size_t>(std::atof(args[++i].c_str()));
    } else if (args[i] == "--orders" && i + 1 < args.size()) {
      orders = args[++i];
    } else if (args[i] == "--repeat" && i + 1 < args.size()) {
      repeat = std::max(1, std::atoi(args[++i].c_str()));
    } else if (args[i] == "--a-only") {
      a_only = true;
    } else if (args[i] == "--max-random" && i + 1 < args.size()) {
      max_random = static_cast<std::size_t>(std::atof(args[++i].c_str()));
    } else {
      std::fprintf(stderr,
                   "usage: strata-bench delaunay [--json] [--min N] [--max N] [--max-random N]\n"
                   "                             [--orders contour,sorted,random] [--a-only]\n"
                   "                             [--repeat K]\n"
                   "  sizes N0, 10 N0, ... from --min (default 1e3) up to --max (default 1e6;\n"
                   "  1e7 takes ~1 min); --a-only skips (a)-(c); --repeat: best of K runs (the\n"
                   "  later ones may reuse memory the first one faulted in); (a) reused: assign()\n"
                   "  into an object that already held the plane (no fresh memory)\n");
      return 2;
    }
  }
  const auto wanted = [&](const char* order) {
    return ("," + orders + ",").find(std::string(",") + order + ",") != std::string::npos;
  };
  std::vector<Run> runs;
  for (std::size_t n = std::max<std::size_t>(1, min_n); n <= max_n; n *= 10) {
    const std::vector<Contour> contours = make_contours(n);
    const std::size_t before = runs.size();
    if (wanted("contour")) {
      PlaneTriangulation reused({}, 0.0);
      runs.push_back(best_of(repeat, [&] { return run_plane(contours, n, false, a_only, reused); }));
    }
    if (wanted("sorted")) {
      PlaneTriangulation reused({}, 0.0);
      runs.push_back(best_of(repeat, [&] { return run_plane(contours, n, true, a_only, reused); }));
    }
    if (wanted("random") && n <= max_random)
      runs.push_back(best_of(repeat, [&] { return run_random(contours, n); }));
    if (!json) {
      for (std::size_t k = before; k < runs.size(); ++k) {
        const Run& r = runs[k];
        std::printf("n=%-9zu %-8s (a) %7.3f us/vertex (%4s faults/1000), reused %7s (%4s)  "
                    "(a)-(c) %7s us/vertex  walk %6.2f  added: containment %s%%, obtuse %s%%\n",
                    r.n, r.order, r.us_a, number(r.faults_a).c_str(), fixed3(r.us_a_reused).c_str(),
                    number(r.faults_a_reused).c_str(), number(r.us_abc).c_str(), r.walk,
                    number(r.containment_pct).c_str(), number(r.obtuse_pct).c_str());
      }
      std::fflush(stdout);
    }
  }
  if (json) {
    std::printf("{\"machine\": %s, \"runs\": [", strata::bench::machine_json().c_str());
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const Run& r = runs[k];
      std::printf("%s\n  {\"n\": %zu, \"order\": \"%s\", \"us_per_vertex_a\": %s, "
                  "\"page_faults_per_1000_a\": %s, \"us_per_vertex_a_reused\": %s, "
                  "\"page_faults_per_1000_a_reused\": %s, \"us_per_vertex_abc\": %s, "
                  "\"walk_steps_mean\": %s, \"added_pct\": {\"containment\": %s, \"obtuse\": %s}}",
                  k ? "," : "", r.n, r.order, number(r.us_a).c_str(), number(r.faults_a).c_str(),
                  number(r.us_a_reused).c_str(), number(r.faults_a_reused).c_str(),
                  number(r.us_abc).c_str(),
                  number(r.walk).c_str(), number(r.containment_pct).c_str(),
                  number(r.obtuse_pct).c_str());
    }
    std::printf("\n]}\n");
  }
  return 0;
}

const strata::bench::Command kCommand{"delaunay", "per-plane Delaunay + refinements, us per vertex",
                                      &run};

}  // namespace
