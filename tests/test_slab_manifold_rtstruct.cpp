// The manifold repair on every structure of the bundled RT Structure Sets (but the two
// largest, in test_rtstruct_large_slow.cpp), with and without skeleton points: every
// promise holds (see manifold_cases.hpp). Apart from test_slab_manifold for time.
#include <string>

#include "check.hpp"
#include "manifold_cases.hpp"
#include "strata/io/rtstruct.hpp"

using namespace strata;

// dicompyler_rtss.dcm's BODY (52k points) and Lt Lung (20k) are in
// test_rtstruct_large_slow.cpp (for time).
STRATA_TEST(rtstruct_structures) {
  for (const char* f : {"rtutils_dummy_rt.dcm", "rtutils_rt.dcm", "pydicom_rtstruct.dcm", "dicompyler_rtss.dcm"}) {
    const io::RtStructSet set = io::read_rtstruct(std::string(STRATA_TEST_DATA_DIR) + "/rtstruct/" + f);
    for (const io::RtRoi& roi : set.rois) {
      if (roi.name == "BODY" || roi.name == "Lt Lung") continue;
      const io::PreparedRoi p = io::prepare_roi(roi);
      std::size_t points = 0;
      for (const auto& s : p.stack.sections)
        for (const auto& c : s.contours) points += c.points.size();
      if (points == 0) continue;
      test::check_manifold_case(p.stack, std::string(f) + "/" + roi.name);
    }
  }
}

STRATA_TEST_MAIN()
