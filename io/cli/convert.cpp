// strata convert IN OUT.cnt: contours from a .cnt or an RT Structure Set (one ROI) into a
// NUAGES .cnt file, validated on the way.
#include <cstdio>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "strata/io/cnt.hpp"
#include "strata/io/rtstruct.hpp"
#include "strata/io/validate.hpp"

namespace strata::cli {
namespace {

constexpr const char* kUsage =
    "usage: strata convert IN.(cnt|dcm) OUT.cnt [--roi NAME]\n"
    "\n"
    "Writes the contours of IN as a NUAGES .cnt file (outer contours clockwise, holes\n"
    "counter-clockwise, each coordinate the shortest decimal that reads back exactly). For\n"
    "a DICOM RT Structure Set, --roi names the structure (required when it has more than\n"
    "one with closed planar contours); its contours are prepared as `strata reconstruct`\n"
    "does (keyholes and pinches split, tiny contours dropped) and rotated so that its\n"
    "planes are z = const.\n"
    "\n"
    "Exit status: 0 success, 2 invalid input or usage, 1 internal failure.\n";

bool is_dcm(const std::string& path) {
  return path.size() >= 4 && (path.compare(path.size() - 4, 4, ".dcm") == 0 ||
                              path.compare(path.size() - 4, 4, ".DCM") == 0);
}

int run_convert(const std::vector<std::string>& args) {
  std::vector<std::string> files;
  std::string roi;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--help" || args[i] == "-h") {
      std::fputs(kUsage, stdout);
      return kExitOk;
    }
    if (args[i] == "--roi") {
      if (i + 1 >= args.size()) {
        std::fputs("strata convert: --roi needs a value\n", stderr);
        return kExitInvalid;
      }
      roi = args[++i];
    } else if (!args[i].empty() && args[i][0] == '-') {
      std::fprintf(stderr, "strata convert: unknown option '%s'\n%s", args[i].c_str(), kUsage);
      return kExitInvalid;
    } else {
      files.push_back(args[i]);
    }
  }
  if (files.size() != 2) {
    std::fprintf(stderr, "strata convert: expected IN and OUT\n%s", kUsage);
    return kExitInvalid;
  }
  try {
    geom::ContourStack stack;
    if (is_dcm(files[0])) {
      const io::RtStructSet set = io::read_rtstruct(files[0]);
      const io::RtRoi* chosen = nullptr;
      std::size_t with_contours = 0;
      for (const io::RtRoi& r : set.rois) {
        bool closed = false;
        for (const auto& c : r.contours) closed = closed || c.type == io::ContourType::ClosedPlanar;
        if (!closed) continue;
        ++with_contours;
        if (roi.empty() || r.name == roi) chosen = chosen ? chosen : &r;
      }
      if (!roi.empty() && chosen == nullptr) {
        std::fprintf(stderr, "strata convert: %s: no structure named '%s' with closed planar contours\n",
                     files[0].c_str(), roi.c_str());
        return kExitInvalid;
      }
      if (roi.empty() && with_contours != 1) {
        std::fprintf(stderr, "strata convert: %s: %zu structures with closed planar contours; pick one with --roi\n",
                     files[0].c_str(), with_contours);
        return kExitInvalid;
      }
      stack = io::prepare_roi(*chosen).stack;
    } else {
      stack = io::load_cnt(files[0]).stack;
    }
    io::validate(stack);
    io::write_cnt(files[1], stack);
  } catch (const io::InputError& e) {
    std::fprintf(stderr, "strata convert: %s\n", e.what());
    return kExitInvalid;
  }
  return kExitOk;
}

const Command kConvert{"convert", "write contours (.cnt or one RTSTRUCT ROI) as a .cnt file",
                       &run_convert};

}  // namespace
}  // namespace strata::cli
