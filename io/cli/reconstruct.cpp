// strata reconstruct IN.(cnt|dcm) -o OUT: the main job. Reads and validates the contours,
// reconstructs the solid (slab3d::reconstruct), writes the surface (and tets, report),
// and prints the paper's Figure 17 row.
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "strata/geom/mesh_checks.hpp"
#include "strata/io/mesh_io.hpp"
#include "strata/io/report.hpp"
#include "strata/io/rtstruct.hpp"
#include "strata/io/svg.hpp"
#include "strata/io/validate.hpp"
#include "strata/slab3d/reconstruct.hpp"

namespace strata::cli {
namespace {

constexpr const char* kUsage =
    "usage: strata reconstruct IN.cnt -o OUT.(obj|off|ply|stl|vtk) [options]\n"
    "       strata reconstruct PLAN.dcm -o OUT_DIR/ [--roi NAME]... [options]\n"
    "\n"
    "Reconstructs the solid bounded by the contours of IN (a NUAGES .cnt file, or a DICOM\n"
    "RT Structure Set: then every structure with closed planar contours, or those named\n"
    "by --roi, goes to OUT_DIR/<ROI name>.obj) and prints the paper's Figure 17 row:\n"
    "sections, contours, points, added points, CPU time, time per point, surface tiles.\n"
    "\n"
    "options:\n"
    "  -o, --output PATH   surface mesh; the format follows the extension (.obj .off .ply\n"
    "                      .stl .vtk); for a .dcm input, a directory\n"
    "  --format EXT        surface format for a .dcm input (default obj)\n"
    "  --tets PATH         also write the tetrahedra (.vtk unstructured grid or .mesh)\n"
    "  --report PATH       write the report as JSON (counts, timings, checks, volume)\n"
    "  --svg DIR           one SVG per section: contours, triangulation, inside/outside,\n"
    "                      internal (solid) and external (dashed) Voronoi skeletons, and\n"
    "                      the inserted points by kind (for a .cnt input)\n"
    "  --roi NAME          with a .dcm input: reconstruct this structure (repeatable)\n"
    "  --min-area MM2      with a .dcm input: drop contours enclosing less than this area\n"
    "                      (default 0.1 mm^2), with a warning\n"
    "  --threads N         worker threads (default: all cores); the output is the same\n"
    "  --no-skeleton       skip the points on the neighbours' external skeletons (step d)\n"
    "  --verify            also run the exact internal checks (tiling of every slab, slice\n"
    "                      consistency of every plane) and search the surface for\n"
    "                      self-intersections (slower); report slice_consistent\n"
    "  --quiet             no warnings or progress on stderr\n"
    "\n"
    "Exit status: 0 success, 2 invalid input or usage, 1 internal failure.\n";

struct Arguments {
  std::string input;
  std::string output;
  std::string format = "obj";
  std::string tets;
  std::string report;
  std::vector<std::string> rois;
  io::PrepareOptions prepare;
  unsigned threads = 0;
  bool skeleton = true;
  bool quiet = false;
  bool verify = false;
  std::string svg;
};

bool ends_with(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  for (std::size_t i = 0; i < suffix.size(); ++i) {
    const char a = static_cast<char>(std::tolower(static_cast<unsigned char>(s[s.size() - suffix.size() + i])));
    if (a != suffix[i]) return false;
  }
  return true;
}

// Returns -1 when the arguments are fine, else the exit status to return.
int parse(const std::vector<std::string>& args, Arguments& out) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](const char* name) -> const std::string* {
      if (i + 1 >= args.size()) {
        std::fprintf(stderr, "strata reconstruct: %s needs a value\n", name);
        return nullptr;
      }
      return &args[++i];
    };
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return kExitOk;
    } else if (a == "-o" || a == "--output") {
      const std::string* v = value("-o");
      if (!v) return kExitInvalid;
      out.output = *v;
    } else if (a == "--tets" || a == "--report" || a == "--roi" || a == "--format" || a == "--svg") {
      const std::string* v = value(a.c_str());
      if (!v) return kExitInvalid;
      if (a == "--svg") out.svg = *v;
      if (a == "--tets") out.tets = *v;
      if (a == "--report") out.report = *v;
      if (a == "--roi") out.rois.push_back(*v);
      if (a == "--format") out.format = *v;
    } else if (a == "--threads") {
      const std::string* v = value("--threads");
      if (!v) return kExitInvalid;
      char* end = nullptr;
      const unsigned long n = std::strtoul(v->c_str(), &end, 10);
      if (v->empty() || *end != '\0' || n > 1024) {
        std::fprintf(stderr, "strata reconstruct: --threads takes a number from 0 to 1024, not '%s'\n",
                     v->c_str());
        return kExitInvalid;
      }
      out.threads = static_cast<unsigned>(n);
    } else if (a == "--min-area") {
      const std::string* v = value("--min-area");
      if (!v) return kExitInvalid;
      char* end = nullptr;
      const double area = std::strtod(v->c_str(), &end);
      if (v->empty() || *end != '\0' || !std::isfinite(area) || area < 0) {
        std::fprintf(stderr, "strata reconstruct: --min-area takes a number of mm^2 >= 0, not '%s'\n",
                     v->c_str());
        return kExitInvalid;
      }
      out.prepare.min_area_mm2 = area;
    } else if (a == "--no-skeleton") {
      out.skeleton = false;
    } else if (a == "--verify") {
      out.verify = true;
    } else if (a == "--quiet" || a == "-q") {
      out.quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "strata reconstruct: unknown option '%s'\n%s", a.c_str(), kUsage);
      return kExitInvalid;
    } else if (out.input.empty()) {
      out.input = a;
    } else {
      std::fprintf(stderr, "strata reconstruct: more than one input given ('%s', '%s')\n",
                   out.input.c_str(), a.c_str());
      return kExitInvalid;
    }
  }
  if (out.input.empty()) {
    std::fprintf(stderr, "strata reconstruct: no input given\n%s", kUsage);
    return kExitInvalid;
  }
  if (out.output.empty()) {
    std::fprintf(stderr, "strata reconstruct: no output given (-o OUT)\n%s", kUsage);
    return kExitInvalid;
  }
  return -1;
}

// A stem usable as a file name: letters, digits, '-', '_' and '.' kept, others '_'.
std::string file_safe(const std::string& name) {
  std::string s;
  for (char c : name) {
    const unsigned char u = static_cast<unsigned char>(c);
    s += (std::isalnum(u) || c == '-' || c == '_' || c == '.') ? c : '_';
  }
  if (s.empty() || s == "." || s == "..") s = "roi";
  return s;
}

// Reconstructs one stack and writes its outputs; fills `report`.
void reconstruct_one(const std::string& name, const geom::ContourStack& stack,
                     const Arguments& args, const std::string& surface_path,
                     const std::string& tets_path, double read_seconds,
                     const io::PlaneFrame* frame, io::ReconstructionReport& report) {
  slab3d::ReconstructOptions options;
  options.threads = args.threads;
  options.skeleton_points = args.skeleton;
  options.keep_tets = !tets_path.empty();
  options.verify = args.verify;
  if (!args.quiet && isatty(2)) {
    options.progress = [&name](double fraction, const char* stage) {
      std::fprintf(stderr, "\r%s: %-9s %3.0f%%", name.c_str(), stage, 100.0 * fraction);
      std::fflush(stderr);
      return true;
    };
  }
  slab3d::Reconstruction r = slab3d::reconstruct(stack, options);
  if (options.progress) std::fputs("\r\033[K", stderr);
  if (frame != nullptr && frame->orientation != io::PlaneOrientation::Axial) {
    for (auto& p : r.surface.vertices) p = frame->to_patient(p);
    for (auto& p : r.tets.vertices) p = frame->to_patient(p);
  }
  // Closed, manifold, oriented, outward, volume and area for the report and the warning;
  // the self-intersection search (most of the cost) only with --verify.
  const geom::SurfaceCheck check = geom::check_surface(r.surface, args.verify ? 1 : 0);
  for (const std::string& path : {surface_path, tets_path}) {
    const std::filesystem::path parent = std::filesystem::path(path).parent_path();
    if (!path.empty() && !parent.empty()) std::filesystem::create_directories(parent);
  }
  io::write_surface(surface_path, r.surface);
  if (!tets_path.empty()) io::write_tets(tets_path, r.tets);
  std::optional<bool> slice_consistent;
  if (args.verify) slice_consistent = r.stats.verification.empty();
  report = io::make_report(name, r.stats, check, slice_consistent);
  report.stage_seconds.insert(report.stage_seconds.begin(), {"read", read_seconds});
  report.total_seconds += read_seconds;
  if (args.verify && !args.quiet)
    for (const std::string& problem : r.stats.verification)
      std::fprintf(stderr, "strata reconstruct: verification: %s: %s\n", name.c_str(), problem.c_str());
  std::size_t planes_with_contours = 0;
  for (const auto& section : stack.sections) planes_with_contours += section.contours.empty() ? 0 : 1;
  if (!check.passes() && planes_with_contours != 1 && !args.quiet) {
    std::fprintf(stderr,
                 "strata reconstruct: warning: %s: the surface fails a check (closed %d, "
                 "manifold %d, oriented %d, outward %d%s)\n",
                 name.c_str(), check.closed(), check.manifold(), check.oriented(),
                 check.outward(),
                 !args.verify ? "" : check.self_intersecting() ? ", self-intersecting 1" : ", self-intersecting 0");
  }
  if (planes_with_contours == 1 && !args.quiet) {
    std::fprintf(stderr,
                 "strata reconstruct: warning: %s: contours on a single plane bound no solid "
                 "(the surface is empty; a solid needs two sections)\n",
                 name.c_str());
  } else if (r.stats.uncovered_region_triangles > 0 && !args.quiet) {
    std::fprintf(stderr,
                 "strata reconstruct: warning: %s: %zu region triangles lie in no tetrahedron "
                 "(the solid is flat there, as for a stack of a single section)\n",
                 name.c_str(), r.stats.uncovered_region_triangles);
  }
}

int run_reconstruct(const std::vector<std::string>& argv) {
  Arguments args;
  if (const int status = parse(argv, args); status >= 0) return status;
  std::vector<io::ReconstructionReport> reports;
  const auto t0 = std::chrono::steady_clock::now();
  auto seconds_since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  };

  try {
    if (ends_with(args.input, ".dcm")) {
      const io::RtStructSet set = io::read_rtstruct(args.input);
      const double read_seconds = seconds_since(t0);
      std::filesystem::create_directories(args.output);
      std::set<std::string> wanted(args.rois.begin(), args.rois.end());
      std::set<std::string> found;
      std::size_t done = 0;
      for (const io::RtRoi& roi : set.rois) {
        if (!wanted.empty() && !wanted.count(roi.name)) continue;
        found.insert(roi.name);
        const io::PreparedRoi prepared = io::prepare_roi(roi, args.prepare);
        if (!args.quiet)
          for (const std::string& w : prepared.warnings)
            std::fprintf(stderr, "strata reconstruct: warning: %s\n", w.c_str());
        std::size_t contours = 0;
        for (const auto& s : prepared.stack.sections) contours += s.contours.size();
        if (contours == 0) continue;
        const std::string stem = args.output + "/" + file_safe(roi.name);
        io::ReconstructionReport report;
        reconstruct_one(roi.name, prepared.stack, args, stem + "." + args.format,
                        args.tets.empty() ? "" : stem + ".vtk", read_seconds, &prepared.frame,
                        report);
        reports.push_back(report);
        ++done;
      }
      for (const std::string& name : wanted) {
        if (!found.count(name)) {
          std::fprintf(stderr, "strata reconstruct: %s: no structure named '%s'\n",
                       args.input.c_str(), name.c_str());
          return kExitInvalid;
        }
      }
      if (done == 0) {
        std::fprintf(stderr, "strata reconstruct: %s: no structure with closed planar contours\n",
                     args.input.c_str());
        return kExitInvalid;
      }
    } else {
      if (!args.rois.empty()) {
        std::fputs("strata reconstruct: --roi applies to DICOM RT Structure Sets only\n", stderr);
        return kExitInvalid;
      }
      io::LoadedContours loaded = io::load_cnt(args.input);
      const double read_seconds = seconds_since(t0);
      if (!args.quiet)
        for (const io::InputWarning& w : loaded.validation.warnings)
          std::fprintf(stderr, "strata reconstruct: warning: %s\n", w.text().c_str());
      const std::string name = std::filesystem::path(args.input).stem().string();
      io::ReconstructionReport report;
      reconstruct_one(name, loaded.stack, args, args.output, args.tets, read_seconds, nullptr,
                      report);
      if (!args.svg.empty()) io::write_section_svgs(args.svg, loaded.stack, args.skeleton);
      reports.push_back(report);
    }
  } catch (const io::InputError& e) {
    std::fprintf(stderr, "strata reconstruct: %s\n", e.what());
    return kExitInvalid;
  } catch (const slab3d::InvalidInputError& e) {
    std::fprintf(stderr, "strata reconstruct: %s: %s\n", args.input.c_str(), e.what());
    return kExitInvalid;
  } catch (const io::UnknownFormatError& e) {
    std::fprintf(stderr, "strata reconstruct: %s\n", e.what());
    return kExitInvalid;
  } catch (const io::MeshIoError& e) {
    std::fprintf(stderr, "strata reconstruct: %s\n", e.what());
    return kExitFailure;
  } catch (const io::SvgWriteError& e) {
    std::fprintf(stderr, "strata reconstruct: %s\n", e.what());
    return kExitFailure;
  } catch (const std::filesystem::filesystem_error& e) {
    std::fprintf(stderr, "strata reconstruct: %s\n", e.what());
    return kExitFailure;
  }

  if (!args.report.empty()) {
    try {
      if (reports.size() == 1) {
        io::write_report_json(args.report, reports.front());
      } else {
        // One report per structure: REPORT.json becomes REPORT.<ROI>.json.
        const std::filesystem::path base(args.report);
        for (const auto& r : reports) {
          std::filesystem::path p = base;
          p.replace_filename(base.stem().string() + "." + file_safe(r.name) + base.extension().string());
          io::write_report_json(p.string(), r);
        }
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "strata reconstruct: %s\n", e.what());
      return kExitFailure;
    }
  }
  std::fputs(io::figure17_table(reports).c_str(), stdout);
  return kExitOk;
}

const Command kReconstruct{"reconstruct", "reconstruct a solid from contours (.cnt or RTSTRUCT .dcm)",
                           &run_reconstruct};

}  // namespace
}  // namespace strata::cli
