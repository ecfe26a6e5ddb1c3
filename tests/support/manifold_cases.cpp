#include "manifold_cases.hpp"

#include <cstdio>
#include <set>
#include <vector>

#include "check.hpp"
#include "strata/geom/mesh_checks.hpp"
#include "strata/slab3d/checks.hpp"

namespace strata::test {
namespace {

// "name/skeleton" of the cases still failing after the repair (issue 4, open).
// rtutils_rt.dcm/ROI-1 is a single section: a region with no neighbour section bounds no
// solid (it is reported as uncovered region triangles).
const std::set<std::string> kKnownDefects = {"rtutils_rt.dcm/ROI-1/0", "rtutils_rt.dcm/ROI-1/1"};

}  // namespace

slab3d::Reconstruction run_verified(const geom::ContourStack& stack, bool skeleton, bool repair) {
  slab3d::ReconstructOptions o;
  o.threads = 2;
  o.verify = true;
  o.skeleton_points = skeleton;
  o.manifold_repair = repair;
  return slab3d::reconstruct(stack, o);
}

void check_manifold_case(const geom::ContourStack& stack, const std::string& name) {
  for (int skeleton = 0; skeleton < 2; ++skeleton) {
    const std::string key = name + "/" + std::to_string(skeleton);
    const slab3d::Reconstruction r = run_verified(stack, skeleton != 0, true);
    const std::vector<std::string> problems = slab3d::check_reconstruction(r);
    const geom::SurfaceCheck sc = geom::check_surface(r.surface);
    std::fprintf(stderr, "  %-32s %5zu tets removed, %zu unrepaired vertices, %zu problems\n", key.c_str(),
                 r.stats.manifold_removed_tets, r.stats.nonmanifold_vertices, problems.size());
    if (kKnownDefects.count(key) == 0) {
      for (std::size_t i = 0; i < problems.size() && i < 4; ++i) std::fprintf(stderr, "    %s\n", problems[i].c_str());
      CHECK(problems.empty());
      CHECK(sc.passes());
      CHECK_EQ(r.stats.nonmanifold_vertices, std::size_t{0});
      continue;
    }
    // The repair (tet choice, then Steiner points) never ends with more defects than
    // elimination (c) left: non-manifold vertices plus uncovered region triangles.
    const slab3d::Reconstruction off = run_verified(stack, skeleton != 0, false);
    const geom::SurfaceCheck sc_off = geom::check_surface(off.surface);
    CHECK(sc.topology.nonmanifold_vertices + r.stats.uncovered_region_triangles <=
          sc_off.topology.nonmanifold_vertices + off.stats.uncovered_region_triangles);
    if (!sc.topology.manifold()) CHECK(r.stats.nonmanifold_vertices > 0);  // reported, not silent
    // A case that became good must leave the list (so the list stays honest).
    if (problems.empty()) std::fprintf(stderr, "    %s now passes: remove it from kKnownDefects\n", key.c_str());
    CHECK(!problems.empty());
  }
}

}  // namespace strata::test
