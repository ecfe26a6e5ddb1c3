// strata info IN.cnt [--json]: what a contour file holds (after validation).
#include <algorithm>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "strata/io/rtstruct.hpp"
#include "cnt_text.hpp"
#include "strata/io/validate.hpp"

namespace strata::cli {
namespace {

constexpr const char* kUsage =
    "usage: strata info IN.cnt [--json]\n"
    "       strata info PLAN.dcm [--json]   (RT Structure Set: one line per structure)\n"
    "\n"
    "Reads and validates a NUAGES contour file and prints what it holds: sections,\n"
    "contours (outer boundaries, holes and islands from even-odd nesting), points\n"
    "(after removing repeated vertices), bounds, z range and slice spacing.\n"
    "Invalid input: the located error on stderr, exit status 2.\n"
    "\n"
    "options:\n"
    "  --json     print the summary as one JSON object\n"
    "  --help     this text\n";

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

struct SectionSummary {
  double z = 0.0;
  std::size_t contours = 0, holes = 0, points = 0;
};

struct Summary {
  std::size_t sections = 0, contours = 0, outer = 0, holes = 0, islands = 0, max_depth = 0;
  std::size_t points = 0;
  double xmin = 0, xmax = 0, ymin = 0, ymax = 0, zmin = 0, zmax = 0;
  double spacing_min = 0, spacing_max = 0, spacing_mean = 0;
  std::vector<SectionSummary> per_section;
};

Summary summarize(const io::LoadedContours& in) {
  Summary s;
  const auto& sections = in.stack.sections;
  s.sections = sections.size();
  bool any_point = false;
  for (std::size_t i = 0; i < sections.size(); ++i) {
    SectionSummary row;
    row.z = sections[i].z;
    row.contours = sections[i].contours.size();
    for (std::size_t c = 0; c < sections[i].contours.size(); ++c) {
      const io::ContourNesting& nest = in.validation.nesting[i][c];
      s.max_depth = std::max(s.max_depth, nest.depth);
      if (nest.depth == 0)
        ++s.outer;
      else if (nest.hole())
        ++s.holes, ++row.holes;
      else
        ++s.islands;
      for (const auto& p : sections[i].contours[c].points) {
        if (!any_point) {
          s.xmin = s.xmax = p.x;
          s.ymin = s.ymax = p.y;
          any_point = true;
        }
        s.xmin = std::min(s.xmin, p.x);
        s.xmax = std::max(s.xmax, p.x);
        s.ymin = std::min(s.ymin, p.y);
        s.ymax = std::max(s.ymax, p.y);
      }
      row.points += sections[i].contours[c].points.size();
    }
    s.contours += row.contours;
    s.points += row.points;
    s.per_section.push_back(row);
  }
  if (!sections.empty()) {
    s.zmin = sections.front().z;
    s.zmax = sections.back().z;
  }
  if (sections.size() >= 2) {
    s.spacing_min = std::numeric_limits<double>::infinity();
    for (std::size_t i = 1; i < sections.size(); ++i) {
      const double d = sections[i].z - sections[i - 1].z;
      s.spacing_min = std::min(s.spacing_min, d);
      s.spacing_max = std::max(s.spacing_max, d);
    }
    s.spacing_mean = (s.zmax - s.zmin) / static_cast<double>(sections.size() - 1);
  }
  return s;
}

void print_text(const std::string& path, const Summary& s, std::size_t warnings) {
  using io::format_double;
  std::printf("file       %s\n", path.c_str());
  std::printf("sections   %zu\n", s.sections);
  std::printf("contours   %zu (outer %zu, holes %zu, islands %zu; nesting depth up to %zu)\n",
              s.contours, s.outer, s.holes, s.islands, s.max_depth);
  std::printf("points     %zu\n", s.points);
  if (s.sections > 0)
    std::printf("z range    %s .. %s\n", format_double(s.zmin).c_str(),
                format_double(s.zmax).c_str());
  if (s.sections >= 2)
    std::printf("spacing    mean %s (min %s, max %s)\n", format_double(s.spacing_mean).c_str(),
                format_double(s.spacing_min).c_str(), format_double(s.spacing_max).c_str());
  if (s.points > 0)
    std::printf("bounds     x %s .. %s, y %s .. %s\n", format_double(s.xmin).c_str(),
                format_double(s.xmax).c_str(), format_double(s.ymin).c_str(),
                format_double(s.ymax).c_str());
  std::printf("warnings   %zu\n", warnings);
}

void print_json(const std::string& path, const Summary& s, const io::Validation& v) {
  using io::format_double;
  std::string o = "{\"file\": " + json_string(path);
  o += ", \"sections\": " + std::to_string(s.sections);
  o += ", \"contours\": " + std::to_string(s.contours);
  o += ", \"outer\": " + std::to_string(s.outer);
  o += ", \"holes\": " + std::to_string(s.holes);
  o += ", \"islands\": " + std::to_string(s.islands);
  o += ", \"max_depth\": " + std::to_string(s.max_depth);
  o += ", \"points\": " + std::to_string(s.points);
  if (s.sections > 0)
    o += ", \"z_range\": [" + format_double(s.zmin) + ", " + format_double(s.zmax) + "]";
  else
    o += ", \"z_range\": null";
  if (s.sections >= 2)
    o += ", \"spacing\": {\"min\": " + format_double(s.spacing_min) +
         ", \"max\": " + format_double(s.spacing_max) +
         ", \"mean\": " + format_double(s.spacing_mean) + "}";
  else
    o += ", \"spacing\": null";
  if (s.points > 0)
    o += ", \"bounds\": {\"x\": [" + format_double(s.xmin) + ", " + format_double(s.xmax) +
         "], \"y\": [" + format_double(s.ymin) + ", " + format_double(s.ymax) + "], \"z\": [" +
         format_double(s.zmin) + ", " + format_double(s.zmax) + "]}";
  else
    o += ", \"bounds\": null";
  o += ", \"warnings\": [";
  for (std::size_t i = 0; i < v.warnings.size(); ++i)
    o += (i ? ", " : "") + json_string(v.warnings[i].text());
  o += "], \"per_section\": [";
  for (std::size_t i = 0; i < s.per_section.size(); ++i) {
    const auto& r = s.per_section[i];
    o += std::string(i ? ", " : "") + "{\"z\": " + format_double(r.z) +
         ", \"contours\": " + std::to_string(r.contours) +
         ", \"holes\": " + std::to_string(r.holes) + ", \"points\": " + std::to_string(r.points) +
         "}";
  }
  o += "]}\n";
  std::fputs(o.c_str(), stdout);
}

bool is_dcm(const std::string& path) {
  return path.size() >= 4 && (path.compare(path.size() - 4, 4, ".dcm") == 0 ||
                              path.compare(path.size() - 4, 4, ".DCM") == 0);
}

const char* orientation_name(io::PlaneOrientation o) {
  switch (o) {
    case io::PlaneOrientation::Axial: return "axial";
    case io::PlaneOrientation::Sagittal: return "sagittal";
    case io::PlaneOrientation::Coronal: return "coronal";
    case io::PlaneOrientation::Oblique: return "oblique";
  }
  return "?";
}

// strata info PLAN.dcm: one line (or JSON object) per ROI: contours by type, points,
// planes, orientation and slice spacing.
int info_rtstruct(const std::string& path, bool json) {
  io::RtStructSet set;
  try {
    set = io::read_rtstruct(path);
  } catch (const io::DicomError& e) {
    std::fprintf(stderr, "strata info: %s\n", e.what());
    return kExitInvalid;
  }
  std::string out = json ? "{\"file\": " + json_string(path) + ", \"rois\": [" : "";
  if (!json) {
    char head[160];
    std::snprintf(head, sizeof head, "%-6s %-24s %8s %8s %8s %7s %-9s %s\n", "number", "name",
                  "closed", "other", "points", "planes", "orient", "spacing (mm)");
    out += head;
  }
  for (std::size_t i = 0; i < set.rois.size(); ++i) {
    const io::RtRoi& roi = set.rois[i];
    std::size_t closed = 0, other = 0, points = 0;
    for (const auto& c : roi.contours) {
      (c.type == io::ContourType::ClosedPlanar ? closed : other) += 1;
      points += c.points.size();
    }
    std::string orientation = "-";
    std::size_t planes = 0;
    double min_spacing = 0, max_spacing = 0;
    if (closed > 0) {
      try {
        const io::RoiPlanes rp = io::roi_planes(roi);
        orientation = orientation_name(rp.frame.orientation);
        planes = rp.positions.size();
        for (std::size_t k = 1; k < rp.positions.size(); ++k) {
          const double d = rp.positions[k] - rp.positions[k - 1];
          min_spacing = k == 1 ? d : std::min(min_spacing, d);
          max_spacing = std::max(max_spacing, d);
        }
      } catch (const io::RtGeometryError& e) {
        orientation = std::string("invalid: ") + e.what();
      }
    }
    char line[512];
    if (json) {
      std::snprintf(line, sizeof line,
                    "%s{\"number\": %ld, \"name\": %s, \"closed_planar_contours\": %zu, "
                    "\"other_contours\": %zu, \"points\": %zu, \"planes\": %zu, "
                    "\"orientation\": %s, \"min_spacing\": %.6g, \"max_spacing\": %.6g}",
                    i ? ", " : "", roi.number, json_string(roi.name).c_str(), closed, other, points,
                    planes, json_string(orientation).c_str(), min_spacing, max_spacing);
    } else {
      std::snprintf(line, sizeof line, "%-6ld %-24s %8zu %8zu %8zu %7zu %-9s %.4g .. %.4g\n",
                    roi.number, roi.name.c_str(), closed, other, points, planes,
                    orientation.c_str(), min_spacing, max_spacing);
    }
    out += line;
  }
  if (json) out += "]}\n";
  std::fputs(out.c_str(), stdout);
  for (const std::string& w : set.warnings) std::fprintf(stderr, "strata info: warning: %s\n", w.c_str());
  return kExitOk;
}

int run_info(const std::vector<std::string>& args) {
  bool json = false;
  std::vector<std::string> inputs;
  for (const std::string& a : args) {
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return kExitOk;
    }
    if (a == "--json") {
      json = true;
    } else if (a.size() > 1 && a[0] == '-') {
      std::fprintf(stderr, "strata info: unknown option '%s'\n%s", a.c_str(), kUsage);
      return kExitInvalid;
    } else {
      inputs.push_back(a);
    }
  }
  if (inputs.size() != 1) {
    std::fprintf(stderr, "strata info: expected one input file\n%s", kUsage);
    return kExitInvalid;
  }
  if (is_dcm(inputs[0])) return info_rtstruct(inputs[0], json);
  io::LoadedContours in;
  try {
    in = io::load_cnt(inputs[0]);
  } catch (const io::InputError& e) {
    std::fprintf(stderr, "strata info: %s\n", e.what());
    return kExitInvalid;
  }
  for (const auto& w : in.validation.warnings)
    std::fprintf(stderr, "strata info: warning: %s\n", w.text().c_str());
  const Summary s = summarize(in);
  if (json)
    print_json(inputs[0], s, in.validation);
  else
    print_text(inputs[0], s, in.validation.warnings.size());
  std::fflush(stdout);
  return std::ferror(stdout) ? kExitFailure : kExitOk;
}

const Command kInfo{"info", "what a .cnt or RTSTRUCT file holds: sections, contours, nesting, bounds",
                    &run_info};

}  // namespace
}  // namespace strata::cli
