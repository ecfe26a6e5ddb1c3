#include "strata/io/report.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>
#include <stdexcept>

#include "json.hpp"

namespace strata::io {

ReconstructionReport make_report(const std::string& name, const slab3d::Statistics& stats,
                                 const geom::SurfaceCheck& surface, std::optional<bool> slice_consistent) {
  ReconstructionReport r;
  r.name = name;
  r.sections = stats.sections;
  r.contours = stats.contours;
  r.points = stats.points;
  r.added_points.containment = stats.added_containment;
  r.added_points.obtuse = stats.added_obtuse;
  r.added_points.skeleton = stats.added_skeleton;
  r.added_points.steiner = stats.added_steiner;
  r.tets.t1 = stats.tets_graph.t1;
  r.tets.t2 = stats.tets_graph.t2;
  r.tets.t12 = stats.tets_graph.t12;
  r.tets.kept = stats.tets_kept.total();
  r.surface_triangles = stats.surface_triangles;
  r.repair.removed_tets = stats.manifold_removed_tets;
  r.repair.added_tets = stats.manifold_added_tets;
  r.repair.inserted_sections = stats.inserted_sections;
  r.repair.nonmanifold_vertices = stats.nonmanifold_vertices;
  r.repair.uncovered_region_triangles = stats.uncovered_region_triangles;
  r.stage_seconds = {{"planes", stats.seconds.planes},
                     {"graph", stats.seconds.graph},
                     {"elimination", stats.seconds.elimination},
                     {"surface", stats.seconds.surface}};
  r.total_seconds = stats.seconds.total;
  r.checks.closed = surface.closed();
  r.checks.manifold = surface.manifold();
  r.checks.oriented = surface.oriented();
  r.checks.slice_consistent = slice_consistent;
  r.volume = surface.volume;
  r.area = surface.area;
  return r;
}

std::string report_json(const ReconstructionReport& r) {
  std::set<std::string> names;
  for (const auto& [name, s] : r.stage_seconds) {
    (void)s;
    if (name == "total") throw std::invalid_argument("report: a stage may not be named 'total'");
    if (!names.insert(name).second)
      throw std::invalid_argument("report: stage '" + name + "' appears twice");
  }
  detail::JsonWriter w;
  w.begin_object();
  w.key("sections").value(r.sections);
  w.key("contours").value(r.contours);
  w.key("points").value(r.points);
  w.key("added_points").begin_object();
  w.key("containment").value(r.added_points.containment);
  w.key("obtuse").value(r.added_points.obtuse);
  w.key("skeleton").value(r.added_points.skeleton);
  w.key("steiner").value(r.added_points.steiner);
  w.key("total").value(r.added_points.total());
  w.end_object();
  w.key("tets").begin_object();
  w.key("t1").value(r.tets.t1);
  w.key("t2").value(r.tets.t2);
  w.key("t12").value(r.tets.t12);
  w.key("kept").value(r.tets.kept);
  w.end_object();
  w.key("surface_triangles").value(r.surface_triangles);
  w.key("repair").begin_object();
  w.key("removed_tets").value(r.repair.removed_tets);
  w.key("added_tets").value(r.repair.added_tets);
  w.key("inserted_sections").value(r.repair.inserted_sections);
  w.key("nonmanifold_vertices").value(r.repair.nonmanifold_vertices);
  w.key("uncovered_region_triangles").value(r.repair.uncovered_region_triangles);
  w.end_object();
  w.key("seconds").begin_object();
  for (const auto& [name, s] : r.stage_seconds) w.key(name).value(s);
  w.key("total").value(r.total_seconds);
  w.end_object();
  w.key("checks").begin_object();
  w.key("closed").value(r.checks.closed);
  w.key("manifold").value(r.checks.manifold);
  w.key("oriented").value(r.checks.oriented);
  w.key("slice_consistent");
  if (r.checks.slice_consistent) w.value(*r.checks.slice_consistent);
  else w.null();
  w.end_object();
  w.key("volume").value(r.volume);
  w.key("area").value(r.area);
  w.end_object();
  return w.str();
}

void write_report_json(const std::string& path, const ReconstructionReport& report) {
  const std::string text = report_json(report);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(path + ": cannot create file: " + std::strerror(errno));
  out << text;
  out.close();
  if (!out) throw std::runtime_error(path + ": write failed");
}

namespace {
std::string fixed(double v, int decimals, const char* unit) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f%s", decimals, v, unit);
  return buf;
}
}  // namespace

std::string figure17_table(const std::vector<ReconstructionReport>& reports) {
  // Columns of the paper's Figure 17, with a leading name column.
  const std::vector<std::string> head1 = {"", "cross", "", "", "added", "cpu", "time/", "surface"};
  const std::vector<std::string> head2 = {"", "sections", "contours", "points", "points",
                                          "time", "point", "tiles"};
  std::vector<std::vector<std::string>> rows = {head1, head2};
  for (const auto& r : reports) {
    const double per_point =
        r.points > 0 ? 1000.0 * r.total_seconds / static_cast<double>(r.points) : 0.0;
    rows.push_back({r.name, std::to_string(r.sections), std::to_string(r.contours),
                    std::to_string(r.points), std::to_string(r.added_points.total()),
                    fixed(r.total_seconds, 2, "s"),
                    r.points > 0 ? fixed(per_point, 2, "ms") : std::string("-"),
                    std::to_string(r.surface_triangles)});
  }
  std::vector<std::size_t> width(head1.size(), 0);
  for (const auto& row : rows)
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  std::string out;
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c) {
      const std::size_t pad = width[c] - row[c].size();
      if (c == 0) {
        line += row[c] + std::string(pad, ' ');
      } else {
        line += "  " + std::string(pad, ' ') + row[c];
      }
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
  }
  return out;
}

}  // namespace strata::io
