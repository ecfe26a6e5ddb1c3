// The surface checks and the writers / readers on real reconstructions: every phantom's
// surface passes every check of geom::check_surface (closed, manifold, oriented,
// outward, no degenerate triangle, no self-intersection: caps and side walls give many
// coplanar and touching neighbours), with the phantom's known genus and number of shells,
// and survives a write / read round trip in every text format bit for bit.
#include <sstream>
#include <string>

#include "check.hpp"
#include "phantoms/phantoms.hpp"
#include "strata/geom/mesh_checks.hpp"
#include "strata/io/mesh_io.hpp"
#include "strata/slab3d/reconstruct.hpp"

namespace g = strata::geom;
namespace io = strata::io;
namespace ph = strata::phantoms;

namespace {

g::SurfaceMesh reconstructed(const char* name, int points, int sections) {
  const ph::Generator* gen = ph::find_generator(name);
  if (gen == nullptr) throw std::runtime_error(std::string("no phantom ") + name);
  ph::Options o;
  o.points = points;
  o.sections = sections;
  strata::slab3d::ReconstructOptions ro;
  ro.threads = 1;
  ro.keep_tets = false;
  return strata::slab3d::reconstruct(gen->make(o).stack, ro).surface;
}

int truth_genus(const char* name, int points, int sections) {
  ph::Options o;
  o.points = points;
  o.sections = sections;
  return ph::find_generator(name)->make(o).truth.genus;
}

int truth_shells(const char* name, int points, int sections) {
  ph::Options o;
  o.points = points;
  o.sections = sections;
  return ph::find_generator(name)->make(o).truth.shells;
}

}  // namespace

STRATA_TEST(phantom_surfaces_pass_every_check) {
  const struct {
    const char* name;
    int points, sections;
  } cases[] = {{"sphere", 48, 12},          {"torus", 40, 10},          {"merging_spheres", 40, 12},
               {"trouser", 32, 16},         {"nested_spheres", 32, 12}, {"hollow_sphere", 32, 10},
               {"spindle_torus", 40, 12},   {"islands", 32, 14},        {"pixel_organ", 80, 10},
               {"pixel_torus", 60, 8},      {"sheared_cylinder", 32, 8}};
  for (const auto& c : cases) {
    const g::SurfaceMesh m = reconstructed(c.name, c.points, c.sections);
    const g::SurfaceCheck r = g::check_surface(m);
    const bool ok = r.passes();
    CHECK(ok);
    if (!ok)
      std::fprintf(stderr, "  %s: closed %d manifold %d oriented %d outward %d degenerate %zu pairs %zu\n", c.name,
                   r.closed(), r.manifold(), r.oriented(), r.outward(), r.degenerate_triangles,
                   r.intersecting_pairs.size());
    const int genus = truth_genus(c.name, c.points, c.sections);
    const int shells = truth_shells(c.name, c.points, c.sections);
    if (genus >= 0) CHECK_EQ(r.topology.genus(), genus);
    if (shells >= 0) CHECK_EQ(r.topology.components.size(), static_cast<std::size_t>(shells));
    CHECK(r.volume > 0);
  }
}

STRATA_TEST(phantom_surface_round_trips) {
  const g::SurfaceMesh m = reconstructed("pelvis", 0, 0);
  REQUIRE(m.triangles.size() > 1000);
  for (const auto f : {io::SurfaceFormat::Obj, io::SurfaceFormat::Off, io::SurfaceFormat::Ply}) {
    for (const auto enc : {io::PlyEncoding::BinaryLittleEndian, io::PlyEncoding::Ascii}) {
      std::ostringstream out(std::ios::binary);
      io::WriteOptions o;
      o.ply = enc;
      io::write_surface(out, m, f, o);
      const g::SurfaceMesh r = io::read_surface(out.str(), f, "pelvis");
      CHECK(r.triangles == m.triangles);
      REQUIRE(r.vertices.size() == m.vertices.size());
      bool same = true;
      for (std::size_t i = 0; i < m.vertices.size(); ++i) same = same && r.vertices[i] == m.vertices[i];
      CHECK(same);
    }
  }
  CHECK(g::check_surface(m).passes());
}

STRATA_TEST_MAIN()
