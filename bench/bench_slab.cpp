// strata-bench slab / pipeline: microseconds per input vertex per stage of the
// reconstruction, and tetrahedra per vertex (median over --repeat runs).
//
//   slab      graph G + elimination + surface on stacks of random-point planes (bare
//             Delaunay triangulations, every triangle inside): the slab stage alone.
//   pipeline  the whole reconstruct() on phantoms::scale(N) stacks, or on FILE.cnt.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "bench.hpp"
#include "phantoms/phantoms.hpp"
#include "planes.hpp"
#include "solid.hpp"
#include "strata/delaunay2d/triangulation.hpp"
#include "strata/io/validate.hpp"
#include "strata/slab3d/reconstruct.hpp"

namespace strata::bench {
namespace {

struct Args {
  std::vector<std::string> files;
  unsigned threads = 0;  // 0: run 1 thread and all threads
  int repeat = 3;
  bool json = false;
  bool skeleton = true;
  std::uint64_t max_points = 1000000;
  bool ok = true;
};

Args parse(const std::vector<std::string>& a) {
  Args r;
  for (std::size_t i = 0; i < a.size(); ++i) {
    auto value = [&]() -> std::string {
      if (i + 1 >= a.size()) {
        r.ok = false;
        return "0";
      }
      return a[++i];
    };
    if (a[i] == "--threads") r.threads = static_cast<unsigned>(std::strtoul(value().c_str(), nullptr, 10));
    else if (a[i] == "--repeat") r.repeat = std::max(1, std::atoi(value().c_str()));
    else if (a[i] == "--max") r.max_points = std::strtoull(value().c_str(), nullptr, 10);
    else if (a[i] == "--json") r.json = true;
    else if (a[i] == "--no-skeleton") r.skeleton = false;
    else if (!a[i].empty() && a[i][0] == '-') r.ok = false;
    else r.files.push_back(a[i]);
  }
  return r;
}

struct Run {
  std::string input;
  std::size_t points = 0;
  unsigned threads = 1;
  slab3d::StageSeconds s;
  double tets = 0;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

Run median_run(const std::vector<Run>& runs) {
  Run m = runs.front();
  auto pick = [&](double slab3d::StageSeconds::*f) {
    std::vector<double> v;
    for (const Run& r : runs) v.push_back(r.s.*f);
    m.s.*f = median(v);
  };
  pick(&slab3d::StageSeconds::planes);
  pick(&slab3d::StageSeconds::graph);
  pick(&slab3d::StageSeconds::elimination);
  pick(&slab3d::StageSeconds::surface);
  pick(&slab3d::StageSeconds::total);
  return m;
}

void print(const std::vector<Run>& runs, bool json) {
  if (json) {
    std::printf("{\"machine\": %s, \"runs\": [", machine_json().c_str());
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const Run& r = runs[i];
      const double k = 1e6 / static_cast<double>(r.points);
      std::printf("%s\n  {\"input\": \"%s\", \"points\": %zu, \"threads\": %u, \"us_per_vertex\": "
                  "{\"planes\": %.3f, \"graph\": %.3f, \"elimination\": %.3f, \"surface\": %.3f, "
                  "\"total\": %.3f}, \"tets_per_vertex\": %.2f}",
                  i ? "," : "", r.input.c_str(), r.points, r.threads, r.s.planes * k, r.s.graph * k,
                  r.s.elimination * k, r.s.surface * k, r.s.total * k, r.tets / static_cast<double>(r.points));
    }
    std::printf("\n]}\n");
    return;
  }
  std::printf("%-28s %9s %3s | us/vertex: %7s %7s %7s %7s %7s | tets/v\n", "input", "points", "thr", "planes",
              "graph", "elim", "surface", "total");
  for (const Run& r : runs) {
    const double k = 1e6 / static_cast<double>(r.points);
    std::printf("%-28s %9zu %3u |            %7.3f %7.3f %7.3f %7.3f %7.3f | %.2f\n", r.input.c_str(), r.points,
                r.threads, r.s.planes * k, r.s.graph * k, r.s.elimination * k, r.s.surface * k, r.s.total * k,
                r.tets / static_cast<double>(r.points));
  }
}

std::vector<unsigned> thread_counts(const Args& a) {
  if (a.threads != 0) return {a.threads};
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  return hw > 1 ? std::vector<unsigned>{1, hw} : std::vector<unsigned>{1};
}

// ---- slab -----------------------------------------------------------------------------

int run_slab(const std::vector<std::string>& argv) {
  const Args a = parse(argv);
  if (!a.ok) {
    std::fprintf(stderr, "usage: strata-bench slab [--threads N] [--repeat K] [--max N] [--json]\n");
    return 2;
  }
  std::vector<Run> out;
  for (std::uint64_t n = 1000; n <= a.max_points; n *= 10) {
    // sqrt(n / 4)... sections of random points: 10^6 -> 500 planes of 2000 points.
    const std::size_t per_plane = std::max<std::size_t>(50, static_cast<std::size_t>(2 * std::sqrt(double(n))));
    const std::size_t sections = std::max<std::size_t>(2, n / per_plane);
    std::uint64_t state = 12345;
    auto rnd = [&] {
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      return static_cast<double>(state >> 11) * 0x1p-53;
    };
    std::vector<std::vector<geom::Point2>> pts(sections);
    for (auto& p : pts)
      for (std::size_t k = 0; k < per_plane; ++k) p.push_back({rnd() * 100, rnd() * 100});
    for (unsigned threads : thread_counts(a)) {
      std::vector<Run> reps;
      for (int rep = 0; rep < a.repeat; ++rep) {
        const auto t0 = std::chrono::steady_clock::now();
        std::vector<slab3d::PlaneMesh> planes(sections);
        for (std::size_t i = 0; i < sections; ++i)
          planes[i] = slab3d::plane_mesh_from(delaunay2d::Triangulation::from_points(pts[i]), double(i),
                                              static_cast<std::uint32_t>(i));
        const auto t1 = std::chrono::steady_clock::now();
        slab3d::ReconstructOptions o;
        o.threads = threads;
        o.keep_tets = false;
        slab3d::Reconstruction r;
        slab3d::build_solid(planes, o, r);
        const auto t2 = std::chrono::steady_clock::now();
        Run run;
        run.input = "random-planes-" + std::to_string(sections) + "x" + std::to_string(per_plane);
        run.points = sections * per_plane;
        run.threads = threads;
        run.s = r.stats.seconds;
        run.s.planes = std::chrono::duration<double>(t1 - t0).count();
        run.s.total = std::chrono::duration<double>(t2 - t0).count();
        run.tets = static_cast<double>(r.stats.tets_graph.total());
        reps.push_back(run);
      }
      out.push_back(median_run(reps));
    }
  }
  print(out, a.json);
  return 0;
}

// ---- pipeline -------------------------------------------------------------------------

int run_pipeline(const std::vector<std::string>& argv) {
  const Args a = parse(argv);
  if (!a.ok) {
    std::fprintf(stderr,
                 "usage: strata-bench pipeline [FILE.cnt] [--threads N] [--repeat K] [--max N] [--no-skeleton] [--json]\n");
    return 2;
  }
  std::vector<std::pair<std::string, geom::ContourStack>> inputs;
  if (!a.files.empty()) {
    for (const std::string& f : a.files) {
      try {
        inputs.push_back({f, io::load_cnt(f).stack});
      } catch (const std::exception& e) {
        std::fprintf(stderr, "strata-bench pipeline: %s\n", e.what());
        return 2;
      }
    }
  } else {
    for (std::uint64_t n = 1000; n <= a.max_points; n *= 10)
      inputs.push_back({"scale-" + std::to_string(n), phantoms::scale(n).stack});
  }
  std::vector<Run> out;
  for (const auto& [name, stack] : inputs) {
    for (unsigned threads : thread_counts(a)) {
      std::vector<Run> reps;
      for (int rep = 0; rep < a.repeat; ++rep) {
        slab3d::ReconstructOptions o;
        o.threads = threads;
        o.keep_tets = false;
        o.skeleton_points = a.skeleton;
        const slab3d::Reconstruction r = slab3d::reconstruct(stack, o);
        Run run;
        run.input = name;
        run.points = r.stats.points;
        run.threads = threads;
        run.s = r.stats.seconds;
        run.tets = static_cast<double>(r.stats.tets_graph.total());
        reps.push_back(run);
      }
      out.push_back(median_run(reps));
    }
  }
  print(out, a.json);
  return 0;
}

const Command kSlab{"slab", "us per vertex of graph G, elimination, surface (random planes)", &run_slab};
const Command kPipeline{"pipeline", "us per input vertex per stage of reconstruct() [FILE.cnt]", &run_pipeline};

}  // namespace
}  // namespace strata::bench
