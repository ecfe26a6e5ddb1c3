// strata-bench mesh-checks: cost per triangle of the surface checks (topology, exact
// volume sign, self-intersection search) on tori of 10^5 .. 10^6 triangles, in CPU time.
//
//   strata-bench mesh-checks [--triangles N[,N...]] [--json]
#include <cmath>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench.hpp"
#include "strata/geom/mesh_checks.hpp"

namespace {

using strata::geom::SurfaceMesh;

// A torus of about `triangles` triangles (tube resolution a quarter of the ring's), with
// its vertices moved by a small deterministic jitter so nothing is perfectly regular.
SurfaceMesh torus(std::size_t triangles) {
  const int nv = std::max(3, static_cast<int>(std::sqrt(static_cast<double>(triangles) / 8.0)));
  const int nu = std::max(3, static_cast<int>(triangles / (2 * static_cast<std::size_t>(nv))));
  const double R = 3.0, r = 1.0, pi = 3.14159265358979323846;
  SurfaceMesh m;
  std::uint64_t s = 0x9E3779B97F4A7C15ull;
  const auto jitter = [&]() {
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    return (static_cast<double>(s >> 11) * 0x1p-53 - 0.5) * 0.1;
  };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * pi * (i + jitter()) / nu, v = 2 * pi * (j + jitter()) / nv;
      m.vertices.push_back({(R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
                            r * std::sin(v)});
    }
  const auto id = [&](int i, int j) { return static_cast<std::uint32_t>(((i + nu) % nu) * nv + (j + nv) % nv); };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

// CPU seconds of the process (the checks are single-threaded), so a busy machine
// inflates the figures less than wall-clock time would.
template <class F>
double seconds(F&& f) {
  const std::clock_t t0 = std::clock();
  f();
  return static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
}

int run(const std::vector<std::string>& args) {
  std::vector<std::size_t> sizes = {100000, 300000, 1000000};
  bool json = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--json") {
      json = true;
    } else if (args[i] == "--triangles" && i + 1 < args.size()) {
      sizes.clear();
      std::string list = args[++i];
      for (std::size_t start = 0; start <= list.size();) {
        const std::size_t comma = std::min(list.find(',', start), list.size());
        sizes.push_back(std::strtoull(list.substr(start, comma - start).c_str(), nullptr, 10));
        start = comma + 1;
      }
    } else {
      std::fprintf(stderr, "usage: strata-bench mesh-checks [--triangles N[,N...]] [--json]\n");
      return 2;
    }
  }
  if (json) std::printf("{\"machine\": %s, \"runs\": [", strata::bench::machine_json().c_str());
  else std::printf("%10s %12s %12s %12s %8s\n", "triangles", "topology", "volume_sign", "self_isect", "pairs");
  bool first = true;
  for (const std::size_t n : sizes) {
    const SurfaceMesh m = torus(n);
    const double nt = static_cast<double>(m.triangles.size());
    std::size_t pairs = 0;
    int sign = 0;
    const double t_topo = seconds([&] { (void)strata::geom::analyze_topology(m); });
    const double t_vol = seconds([&] { sign = strata::geom::signed_volume_sign(m); });
    const double t_si = seconds([&] { pairs = strata::geom::self_intersections(m).size(); });
    if (sign <= 0) std::fprintf(stderr, "warning: torus volume sign %d\n", sign);
    if (json) {
      std::printf("%s{\"triangles\": %zu, \"ns_per_triangle\": {\"topology\": %.1f, \"volume_sign\": %.1f, "
                  "\"self_intersections\": %.1f}, \"intersecting_pairs\": %zu}",
                  first ? "" : ", ", m.triangles.size(), 1e9 * t_topo / nt, 1e9 * t_vol / nt, 1e9 * t_si / nt, pairs);
    } else {
      std::printf("%10zu %9.0f ns %9.0f ns %9.0f ns %8zu   (per triangle)\n", m.triangles.size(), 1e9 * t_topo / nt,
                  1e9 * t_vol / nt, 1e9 * t_si / nt, pairs);
    }
    first = false;
  }
  if (json) std::printf("]}\n");
  return 0;
}

const strata::bench::Command kCommand{"mesh-checks", "CPU ns per triangle of the surface checks (10^5..10^6 triangles)",
                                      &run};

}  // namespace
