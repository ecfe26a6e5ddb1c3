// Arbitrary bytes into the RT Structure Set reader and the preparation of every ROI it
// finds. The only acceptable outcomes are a result, a DicomError or an RtGeometryError;
// anything else (another exception, a crash, a sanitizer report) is a bug.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "strata/io/rtstruct.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace strata::io;
  try {
    const RtStructSet set = read_rtstruct_bytes(data, size, "fuzz");
    for (const RtRoi& roi : set.rois) {
      try {
        const PreparedRoi p = prepare_roi(roi);
        for (std::size_t s = 1; s < p.stack.sections.size(); ++s)
          if (!(p.stack.sections[s].z > p.stack.sections[s - 1].z)) std::abort();
        for (const auto& sec : p.stack.sections)
          for (const auto& c : sec.contours)
            if (c.points.size() < 3) std::abort();
      } catch (const RtGeometryError&) {
      }
    }
  } catch (const DicomError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_rtstruct: unexpected exception: %s\n", e.what());
    std::abort();
  }
  return 0;
}
