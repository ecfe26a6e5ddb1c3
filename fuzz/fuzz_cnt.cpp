// Fuzz target: arbitrary bytes through the .cnt reader and the validation. Invalid input
// must end in strata::io::InputError and nothing else (no crash, hang or other
// exception); a valid input must survive write_cnt -> parse_cnt -> validate unchanged
// (same sections, same z, same vertex counts, no warnings the second time).
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string_view>

#include "strata/io/cnt.hpp"
#include "strata/io/validate.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  strata::io::CntDocument doc;
  try {
    doc = strata::io::parse_cnt(bytes, "fuzz.cnt");
    (void)strata::io::validate(doc.stack, &doc.source);
  } catch (const strata::io::InputError&) {
    return 0;
  }
  std::ostringstream out;
  strata::io::write_cnt(out, doc.stack);  // valid: must not throw
  strata::io::CntDocument back = strata::io::parse_cnt(out.str(), "rewritten.cnt");
  const strata::io::Validation again = strata::io::validate(back.stack, &back.source);
  if (!again.warnings.empty()) std::abort();
  const auto& a = doc.stack.sections;
  const auto& b = back.stack.sections;
  if (a.size() != b.size()) std::abort();
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!(a[i].z == b[i].z) || a[i].contours.size() != b[i].contours.size()) std::abort();
    for (std::size_t c = 0; c < a[i].contours.size(); ++c)
      if (a[i].contours[c].points.size() != b[i].contours[c].points.size()) std::abort();
  }
  return 0;
}
