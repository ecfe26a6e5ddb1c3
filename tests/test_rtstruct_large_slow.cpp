// The two large structures of dicompyler_rtss.dcm (BODY: 52k points, 98 planes; Lt Lung:
// 20k points, 80 planes, 158 contours) reconstructed with the internal checks on: every
// promise holds (issue 4: Lt Lung needed section copies between holes of both
// neighbours). Labelled slow: seconds in Release, too long under the sanitizers.
#include <cstdio>
#include <string>

#include "check.hpp"
#include "strata/geom/mesh_checks.hpp"
#include "strata/io/rtstruct.hpp"
#include "strata/io/slice_check.hpp"
#include "strata/slab3d/checks.hpp"
#include "strata/slab3d/reconstruct.hpp"

using namespace strata;

STRATA_TEST(dicompyler_body_and_lung_keep_every_promise) {
  const io::RtStructSet set = io::read_rtstruct(std::string(STRATA_TEST_DATA_DIR) + "/rtstruct/dicompyler_rtss.dcm");
  int done = 0;
  for (const io::RtRoi& roi : set.rois) {
    if (roi.name != "BODY" && roi.name != "Lt Lung") continue;
    const io::PreparedRoi p = io::prepare_roi(roi);
    slab3d::ReconstructOptions o;
    o.threads = 2;
    o.verify = true;
    const slab3d::Reconstruction r = slab3d::reconstruct(p.stack, o);
    const std::vector<std::string> problems = slab3d::check_reconstruction(r);
    for (std::size_t i = 0; i < problems.size() && i < 4; ++i)
      std::fprintf(stderr, "  %s: %s\n", roi.name.c_str(), problems[i].c_str());
    CHECK(problems.empty());
    CHECK(geom::check_surface(r.surface).passes());
    CHECK(io::check_slices(r.surface, p.stack).consistent());
    CHECK_EQ(r.stats.nonmanifold_vertices, std::size_t{0});
    CHECK_EQ(r.stats.uncovered_region_triangles, std::size_t{0});
    ++done;
  }
  CHECK_EQ(done, 2);
}

STRATA_TEST_MAIN()
