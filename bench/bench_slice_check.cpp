// strata-bench slice-check: CPU cost of io::check_slices (strata check --contours) per
// surface triangle, on reconstructions of the "scale" phantom (organ-like tubes) and of
// the examples' sized stand-ins, beside the cost of geom::check_surface on the same mesh.
//
//   strata-bench slice-check [--points N[,N...]] [--json]
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench.hpp"
#include "phantoms/phantoms.hpp"
#include "strata/geom/mesh_checks.hpp"
#include "strata/io/slice_check.hpp"
#include "strata/slab3d/reconstruct.hpp"

namespace {

template <class F>
double seconds(F&& f) {
  const std::clock_t t0 = std::clock();
  f();
  return static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
}

int run(const std::vector<std::string>& args) {
  std::vector<std::size_t> sizes = {10000, 100000, 500000};
  bool json = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--json") {
      json = true;
    } else if (args[i] == "--points" && i + 1 < args.size()) {
      sizes.clear();
      const std::string list = args[++i];
      for (std::size_t start = 0; start <= list.size();) {
        const std::size_t comma = std::min(list.find(',', start), list.size());
        sizes.push_back(std::strtoull(list.substr(start, comma - start).c_str(), nullptr, 10));
        start = comma + 1;
      }
    } else {
      std::fprintf(stderr, "usage: strata-bench slice-check [--points N[,N...]] [--json]\n");
      return 2;
    }
  }
  if (json) std::printf("{\"machine\": %s, \"runs\": [", strata::bench::machine_json().c_str());
  else std::printf("%10s %10s %9s %14s %14s\n", "points", "triangles", "sections", "check_slices", "check_surface");
  bool first = true;
  int status = 0;
  for (const std::size_t n : sizes) {
    const strata::geom::ContourStack stack = strata::phantoms::scale(n).stack;
    strata::slab3d::ReconstructOptions ro;
    ro.threads = 1;
    ro.keep_tets = false;
    const strata::geom::SurfaceMesh mesh = strata::slab3d::reconstruct(stack, ro).surface;
    const double nt = static_cast<double>(mesh.triangles.size());
    strata::io::SliceCheck r;
    const double t_slices = seconds([&] { r = strata::io::check_slices(mesh, stack); });
    const double t_surface = seconds([&] { (void)strata::geom::check_surface(mesh); });
    if (!r.consistent()) {
      std::fprintf(stderr, "warning: %zu points: not slice consistent: %s\n", n, r.first_problem().c_str());
      status = 1;
    }
    if (json) {
      std::printf("%s{\"points\": %zu, \"triangles\": %zu, \"sections\": %zu, \"slice_consistent\": %s, "
                  "\"ns_per_triangle\": {\"check_slices\": %.1f, \"check_surface\": %.1f}}",
                  first ? "" : ", ", n, mesh.triangles.size(), stack.sections.size(),
                  r.consistent() ? "true" : "false", 1e9 * t_slices / nt, 1e9 * t_surface / nt);
    } else {
      std::printf("%10zu %10zu %9zu %11.0f ns %11.0f ns   (per triangle)\n", n, mesh.triangles.size(),
                  stack.sections.size(), 1e9 * t_slices / nt, 1e9 * t_surface / nt);
    }
    first = false;
  }
  if (json) std::printf("]}\n");
  return status;
}

const strata::bench::Command kCommand{"slice-check",
                                      "CPU ns per surface triangle of io::check_slices (strata check --contours)",
                                      &run};

}  // namespace
