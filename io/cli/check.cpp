// strata check MESH: the promise checks of a surface mesh, printed as JSON.
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "json.hpp"
#include "strata/geom/mesh_checks.hpp"
#include "strata/io/mesh_io.hpp"
#include "strata/io/slice_check.hpp"
#include "strata/io/validate.hpp"

namespace strata::cli {
namespace {

constexpr const char* kUsage =
    "usage: strata check MESH.(obj|off|ply|stl) [--contours IN.cnt]\n"
    "\n"
    "Checks a triangulated surface exactly (no tolerances; but see --contours) and prints a\n"
    "JSON object:\n"
    "  closed              every edge in exactly two triangles\n"
    "  manifold            no edge in three triangles or more, every vertex link one cycle\n"
    "  oriented            neighbouring triangles traverse their common edge oppositely\n"
    "  outward             the signed volume is positive (its exact sign)\n"
    "  self_intersecting   two triangles meet other than in their shared vertices or edge\n"
    "  degenerate_triangles  triangles whose corners are collinear\n"
    "  components, euler, genus (null unless every component is a closed oriented\n"
    "  manifold), volume, area, and details (counts of offending edges and vertices, the\n"
    "  first intersecting triangle pairs, 0-based).\n"
    "\n"
    "Exit status: 0 if the mesh passes every check, 2 if it fails one or cannot be read\n"
    "(or on bad usage), 1 on internal failure.\n"
    "\n"
    "  --contours IN.cnt   also slice consistency (DESIGN.md promise 2): the solid meets each\n"
    "                      plane z = z_i of IN.cnt exactly in the region of its contours (even-odd),\n"
    "                      the contours as refined by points inserted on their segments. Sets\n"
    "                      slice_consistent (null without --contours) and details.slices: per\n"
    "                      section consistent, problem, message, and the first offending contour,\n"
    "                      segment, point, edge (vertex indices) or triangle.\n"
    "                      Exact: which side of every mesh edge lying in a plane the solid is on\n"
    "                      (orient3d, orient2d on the file's coordinates), contour vertices matched\n"
    "                      by identical coordinates (one ulp off fails), order along segments.\n"
    "                      The one tolerance: a boundary vertex that is not a contour vertex (a\n"
    "                      point strata inserted on a segment, rounded) may lie off the segment's\n"
    "                      line by 2^-40 x the largest coordinate of the segment's ends.\n"
    "                      Not handled: a triangle with corners strictly on both sides of a plane\n"
    "                      (reported: not consistent). The mesh must be closed (every edge used\n"
    "                      as often in each direction), else not consistent. Vertices with equal\n"
    "                      coordinates count as one. STL stores floats: check .obj, .off or .ply.\n";

constexpr std::size_t kMaxPairsShown = 16;

// details.slices: the verdict of check_slices, one entry per section.
void write_slices(io::detail::JsonWriter& w, const std::string& contours_path, const io::SliceCheck& r) {
  w.key("slices").begin_object();
  w.key("contours_file").value(contours_path);
  w.key("mesh_problem").value(io::slice_problem_name(r.mesh_problem));
  if (r.mesh_problem != io::SliceProblem::None) w.key("mesh_message").value(r.mesh_message);
  w.key("first_problem");
  if (r.consistent()) w.null();
  else w.value(r.first_problem());
  w.key("sections").begin_array();
  for (const io::SectionSlice& s : r.sections) {
    w.begin_object();
    w.key("section").value(s.section);
    w.key("z").value(s.z);
    w.key("consistent").value(s.consistent());
    w.key("plane_vertices").value(s.plane_vertices);
    w.key("boundary_edges").value(s.boundary_edges);
    w.key("refinement_points").value(s.refinement_points);
    w.key("rounded_points").value(s.rounded_points);
    if (!s.consistent()) {
      w.key("problem").value(io::slice_problem_name(s.problem));
      w.key("message").value(s.message);
      if (s.contour != io::SectionSlice::kNone) w.key("contour").value(s.contour);
      if (s.vertex != io::SectionSlice::kNone) w.key("vertex").value(s.vertex);
      if (s.segment != io::SectionSlice::kNone) w.key("segment").value(s.segment);
      if (s.triangle != io::SectionSlice::kNone) w.key("triangle").value(s.triangle);
      if (s.has_point) {
        w.key("point").begin_array();
        w.value(s.point.x);
        w.value(s.point.y);
        w.end_array();
      }
      if (s.edge[0] != io::SectionSlice::kNoVertex) {
        w.key("edge").begin_array();
        w.value(s.edge[0]);
        if (s.edge[1] != io::SectionSlice::kNoVertex) w.value(s.edge[1]);
        w.end_array();
      }
    }
    w.end_object();
  }
  w.end_array();
  w.end_object();
}

int run_check(const std::vector<std::string>& args) {
  std::string mesh_path;
  std::string contours_path;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return kExitOk;
    }
    if (a == "--contours") {
      if (i + 1 >= args.size()) {
        std::fprintf(stderr, "strata check: --contours needs a file\n%s", kUsage);
        return kExitInvalid;
      }
      contours_path = args[++i];
      continue;
    }
    if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "strata check: unknown option '%s'\n%s", a.c_str(), kUsage);
      return kExitInvalid;
    }
    if (!mesh_path.empty()) {
      std::fprintf(stderr, "strata check: more than one mesh given\n%s", kUsage);
      return kExitInvalid;
    }
    mesh_path = a;
  }
  if (mesh_path.empty()) {
    std::fprintf(stderr, "strata check: no mesh given\n%s", kUsage);
    return kExitInvalid;
  }

  geom::SurfaceMesh mesh;
  geom::SurfaceCheck check;
  std::optional<io::SliceCheck> slices;
  try {
    mesh = io::read_surface(mesh_path);
    check = geom::check_surface(mesh, kMaxPairsShown);
    if (!contours_path.empty()) slices = io::check_slices(mesh, io::load_cnt(contours_path).stack);
  } catch (const io::MeshIoError& e) {
    std::fprintf(stderr, "strata check: %s\n", e.what());
    return kExitInvalid;
  } catch (const geom::MeshCheckError& e) {
    std::fprintf(stderr, "strata check: %s: %s\n", mesh_path.c_str(), e.what());
    return kExitInvalid;
  } catch (const io::InputError& e) {
    std::fprintf(stderr, "strata check: %s\n", e.what());
    return kExitInvalid;
  } catch (const io::SliceCheckError& e) {
    std::fprintf(stderr, "strata check: %s: %s\n", mesh_path.c_str(), e.what());
    return kExitInvalid;
  }
  const bool slices_ok = !slices || slices->consistent();
  const bool passed = check.passes() && slices_ok;

  const geom::MeshTopology& t = check.topology;
  io::detail::JsonWriter w;
  w.begin_object();
  w.key("file").value(mesh_path);
  w.key("vertices").value(mesh.vertices.size());
  w.key("triangles").value(mesh.triangles.size());
  w.key("closed").value(check.closed());
  w.key("manifold").value(check.manifold());
  w.key("oriented").value(check.oriented());
  w.key("outward").value(check.outward());
  w.key("self_intersecting").value(check.self_intersecting());
  w.key("slice_consistent");
  if (slices) w.value(slices->consistent());
  else w.null();
  w.key("degenerate_triangles").value(check.degenerate_triangles);
  w.key("components").value(t.components.size());
  w.key("genus");
  if (t.genus() >= 0) w.value(t.genus());
  else w.null();
  w.key("euler").value(t.euler());
  w.key("volume").value(check.volume);
  w.key("area").value(check.area);
  w.key("details").begin_object();
  w.key("boundary_edges").value(t.boundary_edges);
  w.key("nonmanifold_edges").value(t.nonmanifold_edges);
  w.key("nonmanifold_vertices").value(t.nonmanifold_vertices);
  w.key("misoriented_edges").value(t.misoriented_edges);
  w.key("repeated_index_triangles").value(t.index_degenerate_triangles);
  w.key("intersecting_pairs").begin_array();
  for (const auto& [a, b] : check.intersecting_pairs) {
    w.begin_array();
    w.value(a);
    w.value(b);
    w.end_array();
  }
  w.end_array();
  if (slices) write_slices(w, contours_path, *slices);
  w.end_object();
  w.key("passed").value(passed);
  w.end_object();
  std::fputs(w.str().c_str(), stdout);
  if (!slices_ok)
    std::fprintf(stderr, "strata check: %s is not slice consistent with %s: %s\n", mesh_path.c_str(),
                 contours_path.c_str(), slices->first_problem().c_str());
  return passed ? kExitOk : kExitInvalid;
}

const Command kCheck{"check", "check a surface mesh: closed, manifold, oriented, outward, no self-intersection",
                     &run_check};

}  // namespace
}  // namespace strata::cli
