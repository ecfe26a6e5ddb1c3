// End to end on the phantoms: the reconstruction keeps every promise (checks.hpp), its
// surface has the shells and genus of the ideal solid, and its volume approaches the
// ideal solid's volume between the first and the last plane as the resolution grows.
#include <cmath>
#include <cstdio>
#include <string>

#include "check.hpp"
#include "phantoms/phantoms.hpp"
#include "strata/slab3d/checks.hpp"
#include "strata/slab3d/reconstruct.hpp"

using namespace strata;

namespace {

phantoms::Phantom make(const char* name, int points, int sections, std::uint64_t seed = 1) {
  phantoms::Options o;
  o.points = points;
  o.sections = sections;
  o.seed = seed;
  return phantoms::find_generator(name)->make(o);
}

// Reconstructs, checks the promises; with a known truth also shells, genus and volume
// (relative tolerance tol; skipped when tol <= 0).
void check_phantom(const char* name, const phantoms::Phantom& p, double tol) {
  slab3d::ReconstructOptions options;
  options.threads = 1;
  const slab3d::Reconstruction r = slab3d::reconstruct(p.stack, options);
  const std::vector<std::string> problems = slab3d::check_reconstruction(r);
  for (std::size_t i = 0; i < problems.size() && i < 3; ++i) {
    std::fprintf(stderr, "%s: %s\n", name, problems[i].c_str());
  }
  CHECK(problems.empty());
  const slab3d::SurfaceReport report = slab3d::check_surface(r.surface);
  if (p.truth.shells >= 0) {
    long genus = 0;
    for (const auto& c : report.components) genus += c.genus;
    if (report.components.size() != static_cast<std::size_t>(p.truth.shells) ||
        genus != p.truth.genus) {
      std::fprintf(stderr, "%s: %zu shells of genus %ld, want %d of genus %d\n", name,
                   report.components.size(), genus, p.truth.shells, p.truth.genus);
    }
    CHECK_EQ(report.components.size(), static_cast<std::size_t>(p.truth.shells));
    CHECK_EQ(genus, static_cast<long>(p.truth.genus));
  }
  if (tol > 0.0) {
    const double err =
        std::fabs(slab3d::tets_volume(r.tets) / p.truth.volume_between_planes - 1.0);
    if (err > tol) std::fprintf(stderr, "%s: volume off by %g (tolerance %g)\n", name, err, tol);
    CHECK(err <= tol);
  }
}

const char* const kAnalytic[] = {"sphere",          "ellipsoid",     "cylinder",
                                 "sheared_cylinder", "torus",         "spindle_torus",
                                 "merging_spheres", "trouser",       "hollow_sphere",
                                 "nested_spheres",  "islands"};

}  // namespace

STRATA_TEST(analytic_phantoms_reconstruct_to_their_topology_and_volume) {
  for (const char* name : kAnalytic) {
    check_phantom(name, make(name, 24, 12), 0.08);
    check_phantom(name, make(name, 64, 24), 0.03);
  }
}

STRATA_TEST(paper_sized_stand_ins_reconstruct_keeping_every_promise) {
  for (const char* name : {"pelvis", "knee", "heart", "head"}) {
    check_phantom(name, make(name, 0, 0, 1), 0.0);
  }
}

STRATA_TEST(pixel_traced_phantoms_reconstruct_keeping_every_promise) {
  check_phantom("pixel_torus", make("pixel_torus", 64, 12), 0.08);
  check_phantom("pixel_spheres", make("pixel_spheres", 64, 12), 0.08);
  check_phantom("scale", phantoms::scale(5000), 0.0);
}

STRATA_TEST_MAIN()
