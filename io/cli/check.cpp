// strata check MESH: the promise checks of a surface mesh, printed as JSON.
#include <cstdio>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "json.hpp"
#include "strata/geom/mesh_checks.hpp"
#include "strata/io/mesh_io.hpp"

namespace strata::cli {
namespace {

constexpr const char* kUsage =
    "usage: strata check MESH.(obj|off|ply|stl) [--contours IN.cnt]\n"
    "\n"
    "Checks a triangulated surface exactly (no tolerances) and prints a JSON object:\n"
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
    "  --contours IN.cnt   slice consistency against the input contours: not available yet\n"
    "                      (it comes with the reconstruction); exits with status 2.\n";

constexpr std::size_t kMaxPairsShown = 16;

int run_check(const std::vector<std::string>& args) {
  std::string mesh_path;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return kExitOk;
    }
    if (a == "--contours") {
      std::fputs("strata check: --contours (slice consistency) is not available yet\n", stderr);
      return kExitInvalid;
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
  try {
    mesh = io::read_surface(mesh_path);
    check = geom::check_surface(mesh, kMaxPairsShown);
  } catch (const io::MeshIoError& e) {
    std::fprintf(stderr, "strata check: %s\n", e.what());
    return kExitInvalid;
  } catch (const geom::MeshCheckError& e) {
    std::fprintf(stderr, "strata check: %s: %s\n", mesh_path.c_str(), e.what());
    return kExitInvalid;
  }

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
  w.end_object();
  w.key("passed").value(check.passes());
  w.end_object();
  std::fputs(w.str().c_str(), stdout);
  return check.passes() ? kExitOk : kExitInvalid;
}

const Command kCheck{"check", "check a surface mesh: closed, manifold, oriented, outward, no self-intersection",
                     &run_check};

}  // namespace
}  // namespace strata::cli
