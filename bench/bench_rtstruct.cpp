// strata-bench rtstruct FILE [--repeat N] [--json]: time to read an RT Structure Set
// (DICOM parsing and decimal conversion, from the file) and to prepare all its ROIs,
// per MB of file and per contour point. The best of N runs is reported.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "bench.hpp"
#include "strata/io/rtstruct.hpp"

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int run_rtstruct(const std::vector<std::string>& args) {
  std::string path;
  int repeat = 10;
  bool json = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--json") json = true;
    else if (args[i] == "--repeat" && i + 1 < args.size()) repeat = std::max(1, std::atoi(args[++i].c_str()));
    else if (path.empty()) path = args[i];
    else {
      std::fprintf(stderr, "usage: strata-bench rtstruct FILE [--repeat N] [--json]\n");
      return 2;
    }
  }
  if (path.empty()) {
    std::fprintf(stderr, "usage: strata-bench rtstruct FILE [--repeat N] [--json]\n");
    return 2;
  }
  using namespace strata::io;
  double best_read = 1e300, best_prepare = 1e300;
  std::size_t points = 0, rois = 0, failed = 0;
  try {
    for (int r = 0; r < repeat; ++r) {
      auto t0 = std::chrono::steady_clock::now();
      const RtStructSet set = read_rtstruct(path);
      best_read = std::min(best_read, seconds_since(t0));
      points = 0;
      for (const RtRoi& roi : set.rois)
        for (const RtContour& c : roi.contours) points += c.points.size();
      rois = set.rois.size();
      failed = 0;
      t0 = std::chrono::steady_clock::now();
      for (const RtRoi& roi : set.rois) {
        try {
          (void)prepare_roi(roi);
        } catch (const RtGeometryError&) {
          ++failed;
        }
      }
      best_prepare = std::min(best_prepare, seconds_since(t0));
    }
  } catch (const DicomError& e) {
    std::fprintf(stderr, "strata-bench rtstruct: %s\n", e.what());
    return 2;
  }
  const double mb = static_cast<double>(std::filesystem::file_size(path)) / (1024.0 * 1024.0);
  if (json) {
    std::printf("{\"bench\": \"rtstruct\", \"file\": \"%s\", \"mb\": %.3f, \"rois\": %zu, "
                "\"points\": %zu, \"read_ms\": %.3f, \"read_ms_per_mb\": %.3f, "
                "\"prepare_ms\": %.3f, \"prepare_us_per_point\": %.4f, \"prepare_failed\": %zu, "
                "\"machine\": %s}\n",
                path.c_str(), mb, rois, points, best_read * 1e3, best_read * 1e3 / mb,
                best_prepare * 1e3, points ? best_prepare * 1e6 / static_cast<double>(points) : 0.0,
                failed, strata::bench::machine_json().c_str());
  } else {
    std::printf("%s: %.3f MB, %zu ROIs, %zu points (best of %d)\n", path.c_str(), mb, rois,
                points, repeat);
    std::printf("  read     %8.3f ms  %8.3f ms/MB\n", best_read * 1e3, best_read * 1e3 / mb);
    std::printf("  prepare  %8.3f ms  %8.4f us/point  (%zu ROI(s) refused)\n", best_prepare * 1e3,
                points ? best_prepare * 1e6 / static_cast<double>(points) : 0.0, failed);
  }
  return 0;
}

const strata::bench::Command kCommand{"rtstruct", "read + prepare an RT Structure Set (ms/MB)",
                                      &run_rtstruct};

}  // namespace
