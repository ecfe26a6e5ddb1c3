// strata-bench table: the paper's Figure 17 reproduced on stand-ins of its four data sets
// (bench/phantoms: same numbers of sections, contours and points), side by side with the
// paper's own row, and the speed-up over its time per point (DECstation 5000, 1992).
//
// strata-bench scale: the whole reconstruction on phantoms::scale(N) stacks, N = 10^3 ..
// --max (default 10^6), one thread: microseconds per input vertex per stage, and the peak
// resident memory per vertex (the process peak after each size; sizes run in increasing
// order, so each peak is that size's own), and the minor page faults per vertex of one
// timed run (their mean: first touches of fresh memory, which cost this kind of machine
// several microseconds each).
//
// Both: a warm-up run, then the median of --repeat runs (default 5 for table, 3 for
// scale); --threads N (default 1: CPU time comparable with the paper's); --json.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "bench.hpp"
#include "phantoms/phantoms.hpp"
#include "strata/slab3d/reconstruct.hpp"

namespace strata::bench {
namespace {

struct PaperRow {
  const char* name;
  int sections, contours, points, added;
  double cpu_s, ms_per_point;
  int surface_tiles;
};

// Boissonnat & Geiger 1992, Figure 17 (DECstation 5000).
constexpr PaperRow kPaper[] = {
    {"pelvis", 23, 84, 2059, 622, 6.50, 3.15, 5518},
    {"knee", 42, 106, 2028, 191, 5.33, 2.62, 4386},
    {"heart", 29, 58, 1222, 243, 3.60, 2.94, 2988},
    {"head", 17, 25, 856, 155, 2.35, 2.74, 2032},
};

struct Options {
  int repeat = 5;
  unsigned threads = 1;
  std::uint64_t max_vertices = 1000000;
  bool json = false;
  bool ok = true;
};

Options parse(const std::vector<std::string>& args, int default_repeat) {
  Options o;
  o.repeat = default_repeat;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const bool has_value = i + 1 < args.size();
    if (args[i] == "--json") o.json = true;
    else if (args[i] == "--repeat" && has_value) o.repeat = std::max(1, std::atoi(args[++i].c_str()));
    else if (args[i] == "--threads" && has_value) o.threads = static_cast<unsigned>(std::atoi(args[++i].c_str()));
    else if (args[i] == "--max" && has_value) o.max_vertices = std::strtoull(args[++i].c_str(), nullptr, 10);
    else o.ok = false;
  }
  return o;
}

// The reconstruction whose total time is the median of `repeat` runs after a warm-up;
// `faults_per_run` (if given) receives the mean minor page faults of the timed runs.
slab3d::Reconstruction median_reconstruction(const geom::ContourStack& stack, const Options& o,
                                             double* faults_per_run = nullptr) {
  slab3d::ReconstructOptions ro;
  ro.threads = o.threads;
  ro.keep_tets = false;
  (void)slab3d::reconstruct(stack, ro);  // warm-up
  std::vector<slab3d::Reconstruction> runs;
  const double faults0 = minor_page_faults();
  for (int k = 0; k < o.repeat; ++k) runs.push_back(slab3d::reconstruct(stack, ro));
  if (faults_per_run) *faults_per_run = faults0 < 0 ? -1 : (minor_page_faults() - faults0) / o.repeat;
  std::sort(runs.begin(), runs.end(), [](const auto& a, const auto& b) {
    return a.stats.seconds.total < b.stats.seconds.total;
  });
  return std::move(runs[runs.size() / 2]);
}

// Peak resident set size of this process so far, in bytes (0 where /proc is missing).
double peak_rss_bytes() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmHWM:") {
      double kib = 0;
      status >> kib;
      return kib * 1024.0;
    }
    std::string rest;
    std::getline(status, rest);
  }
  return 0.0;
}

int run_table(const std::vector<std::string>& args) {
  const Options o = parse(args, 5);
  if (!o.ok) {
    std::fputs("usage: strata-bench table [--repeat K] [--threads N] [--json]\n", stderr);
    return 2;
  }
  using Generator = phantoms::Phantom (*)(const phantoms::Options&);
  const Generator generators[] = {&phantoms::pelvis, &phantoms::knee, &phantoms::heart, &phantoms::head};
  if (o.json) std::printf("{\"machine\": %s, \"threads\": %u, \"repeat\": %d, \"rows\": [", machine_json().c_str(), o.threads, o.repeat);
  else
    std::printf("%-8s %9s %9s %7s %7s %9s %9s %8s %9s\n", "", "sections", "contours", "points",
                "added", "cpu time", "time/pt", "tiles", "speed-up");
  for (std::size_t i = 0; i < 4; ++i) {
    const PaperRow& p = kPaper[i];
    const geom::ContourStack stack = generators[i](phantoms::Options{}).stack;
    const slab3d::Reconstruction r = median_reconstruction(stack, o);
    const auto& s = r.stats;
    const std::size_t added = s.added_containment + s.added_obtuse + s.added_skeleton + s.added_steiner;
    const double ms_per_point = 1e3 * s.seconds.total / static_cast<double>(s.points);
    const double speedup = p.ms_per_point / ms_per_point;
    if (o.json) {
      std::printf("%s\n  {\"name\": \"%s\", \"sections\": %zu, \"contours\": %zu, \"points\": %zu, "
                  "\"added_points\": %zu, \"cpu_s\": %.6g, \"ms_per_point\": %.6g, "
                  "\"surface_tiles\": %zu, \"speedup\": %.1f, \"paper\": {\"sections\": %d, "
                  "\"contours\": %d, \"points\": %d, \"added_points\": %d, \"cpu_s\": %.2f, "
                  "\"ms_per_point\": %.2f, \"surface_tiles\": %d}}",
                  i ? "," : "", p.name, s.sections, s.contours, s.points, added, s.seconds.total,
                  ms_per_point, s.surface_triangles, speedup, p.sections, p.contours, p.points,
                  p.added, p.cpu_s, p.ms_per_point, p.surface_tiles);
    } else {
      std::printf("%-8s %9zu %9zu %7zu %7zu %8.4fs %7.4fms %8zu %8.0fx\n", p.name, s.sections,
                  s.contours, s.points, added, s.seconds.total, ms_per_point, s.surface_triangles,
                  speedup);
      std::printf("%-8s %9d %9d %7d %7d %8.2fs %7.2fms %8d\n", "  paper", p.sections, p.contours,
                  p.points, p.added, p.cpu_s, p.ms_per_point, p.surface_tiles);
    }
  }
  if (o.json) std::printf("\n]}\n");
  else std::printf("(median of %d runs, %u thread(s); paper: DECstation 5000, 1992)\n", o.repeat, o.threads);
  return 0;
}

int run_scale(const std::vector<std::string>& args) {
  const Options o = parse(args, 3);
  if (!o.ok) {
    std::fputs("usage: strata-bench scale [--max N] [--repeat K] [--threads N] [--json]\n", stderr);
    return 2;
  }
  if (o.json) std::printf("{\"machine\": %s, \"threads\": %u, \"runs\": [", machine_json().c_str(), o.threads);
  else
    std::printf("%10s %9s %9s %9s %9s %9s %10s %9s\n", "vertices", "planes", "graph", "elim",
                "surface", "total", "peak B/v", "faults/v");
  bool first = true;
  for (std::uint64_t n = 1000; n <= o.max_vertices; n *= 10) {
    const geom::ContourStack stack = phantoms::scale(n).stack;
    double faults = 0;
    const slab3d::Reconstruction r = median_reconstruction(stack, o, &faults);
    const auto& s = r.stats;
    const double per = 1e6 / static_cast<double>(s.points);
    const double peak = peak_rss_bytes() / static_cast<double>(s.points);
    const double faults_per_vertex = faults < 0 ? -1 : faults / static_cast<double>(s.points);
    if (o.json) {
      std::printf("%s\n  {\"vertices\": %zu, \"us_per_vertex\": {\"planes\": %.4g, \"graph\": %.4g, "
                  "\"elimination\": %.4g, \"surface\": %.4g, \"total\": %.4g}, "
                  "\"peak_bytes_per_vertex\": %.0f, \"page_faults_per_vertex\": %.4g}",
                  first ? "" : ",", s.points, s.seconds.planes * per, s.seconds.graph * per,
                  s.seconds.elimination * per, s.seconds.surface * per, s.seconds.total * per, peak,
                  faults_per_vertex);
    } else {
      std::printf("%10zu %9.3f %9.3f %9.3f %9.3f %9.3f %10.0f %9.4f   (us per vertex)\n",
                  s.points, s.seconds.planes * per, s.seconds.graph * per,
                  s.seconds.elimination * per, s.seconds.surface * per, s.seconds.total * per, peak,
                  faults_per_vertex);
    }
    std::fflush(stdout);
    first = false;
  }
  if (o.json) std::printf("\n]}\n");
  return 0;
}

const Command kTable{"table", "the paper's Figure 17 on stand-ins of its data sets, beside the paper's row",
                     &run_table};
const Command kScale{"scale", "us per vertex per stage, peak memory and page faults per vertex, 10^3..10^6+",
                     &run_scale};

}  // namespace
}  // namespace strata::bench
