// Validation on the phantoms (bench/phantoms), which promise valid stacks written in the
// NUAGES orientation: every one must validate without a warning, and the orientation
// derived from nesting must be the one they wrote (outer clockwise, holes
// counter-clockwise) -- an independent check of the sweep's nesting on smooth outlines
// and on pixel-traced ones (staircases, long collinear runs). Random binary images traced
// by phantoms::trace_mask give the same check on many small degenerate sections. The
// phantoms' own .cnt text is read back exactly, and write_cnt keeps their vertex order.
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "check.hpp"
#include "phantoms/phantoms.hpp"
#include "strata/io/cnt.hpp"
#include "strata/io/validate.hpp"

namespace {

using strata::geom::ContourStack;

// Every contour is oriented as NUAGES writes them (outer boundaries and islands
// clockwise, holes counter-clockwise), judged by the nesting validate() derived.
void check_nuages_orientation(const ContourStack& stack, const strata::io::Validation& v) {
  REQUIRE(v.nesting.size() == stack.sections.size());
  for (std::size_t i = 0; i < stack.sections.size(); ++i) {
    REQUIRE(v.nesting[i].size() == stack.sections[i].contours.size());
    for (const auto& n : v.nesting[i]) CHECK_EQ(n.orientation, n.hole() ? +1 : -1);
  }
}

bool same_stack(const ContourStack& a, const ContourStack& b) {
  if (a.sections.size() != b.sections.size()) return false;
  for (std::size_t i = 0; i < a.sections.size(); ++i) {
    const auto& s = a.sections[i];
    const auto& t = b.sections[i];
    if (!(s.z == t.z) || s.contours.size() != t.contours.size()) return false;
    for (std::size_t c = 0; c < s.contours.size(); ++c)
      if (s.contours[c].points.size() != t.contours[c].points.size()) return false;
    for (std::size_t c = 0; c < s.contours.size(); ++c)
      for (std::size_t k = 0; k < s.contours[c].points.size(); ++k)
        if (s.contours[c].points[k] != t.contours[c].points[k]) return false;
  }
  return true;
}

}  // namespace

STRATA_TEST(every_phantom_validates_with_its_nuages_orientation) {
  for (const auto& g : strata::phantoms::generators()) {
    strata::phantoms::Options options;
    options.points = std::string(g.name) == "scale" ? 20000 : 64;
    options.sections = 16;
    const ContourStack original = g.make(options).stack;
    ContourStack stack = original;
    const strata::io::Validation v = strata::io::validate(stack);
    CHECK(v.warnings.empty());
    check_nuages_orientation(stack, v);
    // Their text reads back exactly; ours keeps their (already NUAGES) vertex order.
    std::ostringstream theirs, ours;
    strata::phantoms::write_cnt_text(original, theirs);
    CHECK(same_stack(strata::io::parse_cnt(theirs.str(), g.name).stack, original));
    strata::io::write_cnt(ours, original);
    CHECK(same_stack(strata::io::parse_cnt(ours.str(), g.name).stack, original));
  }
}

STRATA_TEST(traced_random_images_validate_with_their_orientation) {
  std::uint64_t state = 99;
  auto next = [&state] {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return state;
  };
  int sections = 0, holes = 0;
  for (int round = 0; round < 400; ++round) {
    const int w = 3 + static_cast<int>(next() % 20), h = 3 + static_cast<int>(next() % 20);
    const unsigned density = 30 + static_cast<unsigned>(next() % 40);  // percent inside
    std::vector<std::uint8_t> mask(static_cast<std::size_t>(w * h));
    for (auto& m : mask) m = next() % 100 < density ? 1 : 0;
    ContourStack stack;
    stack.sections.resize(1);
    stack.sections[0].contours = strata::phantoms::trace_mask(mask, w, h);
    if (stack.sections[0].contours.empty()) continue;
    const strata::io::Validation v = strata::io::validate(stack);
    CHECK(v.warnings.empty());
    check_nuages_orientation(stack, v);
    ++sections;
    for (const auto& n : v.nesting[0]) holes += n.hole();
  }
  CHECK(sections > 300);
  CHECK(holes > 100);
}

STRATA_TEST_MAIN()
