// The .cnt reader on valid inputs (token layout, numbers, source lines), validation
// repairs and nesting on the files of tests/data/cnt/, the writer's exact round trip and
// NUAGES orientation, and the `strata info` summary of a known file.
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "check.hpp"
#include "splitmix.hpp"
#include "strata/io/cnt.hpp"
#include "strata/io/validate.hpp"

namespace {

using strata::geom::ContourStack;
using strata::geom::Point2;
using strata::io::ContourNesting;
using strata::io::InputError;

std::string data(const std::string& name) {
  return std::string(STRATA_TEST_DATA_DIR) + "/cnt/" + name;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::string expect_error(const std::string& text) {
  try {
    auto doc = strata::io::parse_cnt(text, "t.cnt");
    (void)strata::io::validate(doc.stack, &doc.source);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

using Rng = strata::test::SplitMix64;

// Random nested star polygons with full-precision coordinates, random orientations.
ContourStack random_stack(Rng& r) {
  ContourStack stack;
  const int sections = 1 + static_cast<int>(r.next() % 5);
  double z = (r.unit() - 0.5) * 1e3;
  for (int i = 0; i < sections; ++i) {
    strata::geom::Section s;
    z += 0.1 + r.unit() * 7.3;
    s.z = z;
    const int rings = static_cast<int>(r.next() % 4);
    const double cx = (r.unit() - 0.5) * 1e4, cy = (r.unit() - 0.5) * 1e-2;
    for (int k = 0; k < rings; ++k) {
      strata::geom::Contour c;
      const int n = 8 + static_cast<int>(r.next() % 30);
      const double r0 = 2.0 * std::pow(2.5, k);  // rings far enough apart never touch
      for (int v = 0; v < n; ++v) {
        const double a = 6.283185307179586 * (v + 0.3 * r.unit()) / n;
        const double rad = r0 * (1.0 + 0.2 * r.unit());
        c.points.push_back({cx + rad * std::cos(a), cy + rad * std::sin(a)});
      }
      if (r.next() & 1) std::reverse(c.points.begin(), c.points.end());
      s.contours.push_back(c);
    }
    stack.sections.push_back(s);
  }
  return stack;
}

}  // namespace

STRATA_TEST(tokens_may_be_laid_out_freely) {
  const auto doc = strata::io::parse_cnt(
      "s 2 v 6 z -1.5 {0 0 1 0 0 1}{5 5 6\t5 5 6}\r\nv 3 z 1e1\n{\n+0.5 -0.25\n2e0 0\n0 3.}", "x");
  REQUIRE(doc.stack.sections.size() == 2);
  const auto& s0 = doc.stack.sections[0];
  const auto& s1 = doc.stack.sections[1];
  CHECK_EQ(s0.z, -1.5);
  REQUIRE(s0.contours.size() == 2);
  CHECK_EQ(s0.contours[1].points.size(), std::size_t{3});
  CHECK_EQ(s0.contours[1].points[1].x, 6.0);
  CHECK_EQ(s1.z, 10.0);
  REQUIRE(s1.contours.size() == 1);
  CHECK_EQ(s1.contours[0].points[0].x, 0.5);
  CHECK_EQ(s1.contours[0].points[0].y, -0.25);
  CHECK_EQ(s1.contours[0].points[2].y, 3.0);
  CHECK_EQ(doc.source.file, std::string("x"));
  CHECK_EQ(doc.source.section_line[0], 1u);
  CHECK_EQ(doc.source.section_line[1], 2u);
  CHECK_EQ(doc.source.contour_line[1][0], 3u);
  CHECK_EQ(doc.source.vertex_line[1][0][0], 4u);
  CHECK_EQ(doc.source.vertex_line[1][0][2], 6u);
}

STRATA_TEST(sections_may_be_empty) {
  const auto doc = strata::io::parse_cnt("s 3\nv 0 z 12\nv 3 z 13 {0 0 1 0 0 1}\nv 0 z 14\n");
  REQUIRE(doc.stack.sections.size() == 3);
  CHECK(doc.stack.sections[0].contours.empty());
  CHECK(doc.stack.sections[2].contours.empty());
  CHECK_EQ(doc.stack.sections[2].z, 14.0);
  const auto none = strata::io::parse_cnt("s 0");
  CHECK(none.stack.sections.empty());
}

STRATA_TEST(numbers_read_exactly) {
  const auto doc = strata::io::parse_cnt(
      "s 1 v 3 z 0.1 {143.72 13.72 -0 1e-5 0.30000000000000004 2.2250738585072014e-308}");
  const auto& p = doc.stack.sections[0].contours[0].points;
  CHECK(same_bits(doc.stack.sections[0].z, 0.1));
  CHECK(same_bits(p[0].x, 143.72));
  CHECK(same_bits(p[1].x, -0.0));
  CHECK(same_bits(p[1].y, 1e-5));
  CHECK(same_bits(p[2].x, 0.1 + 0.2));
  CHECK(same_bits(p[2].y, 2.2250738585072014e-308));
}

STRATA_TEST(errors_are_located_without_a_file) {
  CHECK_EQ(
      expect_error("s 1\nv 3 z 0\n{ 0 0 1 1 2 2 }"),
      std::string(
          "t.cnt:3: section 0, contour 0: the contour has zero area: its 3 vertices are collinear"));
  strata::geom::ContourStack stack;
  stack.sections.resize(2);
  stack.sections[1].z = -1.0;
  try {
    (void)strata::io::validate(stack);
    CHECK(false);
  } catch (const InputError& e) {
    CHECK_EQ(std::string(e.what()),
             std::string("<input>: section 1: z = -1 is not above the previous section's z = 0 "
                         "(z must increase strictly)"));
  }
}

STRATA_TEST(repeated_vertices_are_removed_with_warnings) {
  auto doc = strata::io::read_cnt(data("repeated_vertices.cnt"));
  const auto v = strata::io::validate(doc.stack, &doc.source);
  const auto& pts = doc.stack.sections[0].contours[0].points;
  REQUIRE(pts.size() == 4);
  CHECK(pts[0] == (Point2{0, 0}));
  CHECK(pts[1] == (Point2{4, 0}));
  CHECK(pts[2] == (Point2{4, 4}));
  CHECK(pts[3] == (Point2{0, 4}));
  REQUIRE(v.warnings.size() == 3);
  CHECK_EQ(v.warnings[0].where.line, std::size_t{5});
  CHECK_EQ(v.warnings[1].where.line, std::size_t{8});
  CHECK_EQ(v.warnings[2].text(), data("repeated_vertices.cnt") +
                                     ":10: section 0, contour 0: vertex (0, 0) repeats the first "
                                     "vertex (contours close implicitly); removed");
  // The lines of the kept vertices stay in step.
  const auto& lines = doc.source.vertex_line[0][0];
  REQUIRE(lines.size() == 4);
  CHECK_EQ(lines[0], 4u);
  CHECK_EQ(lines[1], 6u);
  CHECK_EQ(lines[2], 7u);
  CHECK_EQ(lines[3], 9u);
}

STRATA_TEST(nesting_of_the_nested_example) {
  const auto in = strata::io::load_cnt(data("nested.cnt"));
  REQUIRE(in.validation.nesting.size() == 3);
  const auto& n0 = in.validation.nesting[0];
  REQUIRE(n0.size() == 4);
  for (std::size_t c = 0; c < 4; ++c) {
    CHECK_EQ(n0[c].depth, c);
    CHECK_EQ(n0[c].parent, c == 0 ? ContourNesting::kNoParent : c - 1);
  }
  CHECK_EQ(n0[0].orientation, -1);  // as written: clockwise
  CHECK_EQ(n0[1].orientation, +1);
  CHECK(in.validation.nesting[1].empty());
  const auto& n2 = in.validation.nesting[2];
  REQUIRE(n2.size() == 2);
  CHECK_EQ(n2[0].depth, std::size_t{0});
  CHECK_EQ(n2[1].depth, std::size_t{0});
  CHECK(in.validation.warnings.empty());
}

STRATA_TEST(writer_round_trips_exactly_with_nuages_orientation) {
  Rng r{2026};
  int written = 0;
  for (int round = 0; round < 300; ++round) {
    const ContourStack original = random_stack(r);
    std::ostringstream out;
    try {
      strata::io::write_cnt(out, original);
    } catch (const InputError& e) {
      std::fprintf(stderr, "%s\n", e.what());
      continue;  // the generator made an invalid stack (rings touching): not this test's case
    }
    ++written;
    auto doc = strata::io::parse_cnt(out.str(), "round-trip");
    const ContourStack& back = doc.stack;
    REQUIRE(back.sections.size() == original.sections.size());
    for (std::size_t i = 0; i < back.sections.size(); ++i) {
      const auto& a = original.sections[i];
      const auto& b = back.sections[i];
      CHECK(same_bits(a.z, b.z));
      REQUIRE(a.contours.size() == b.contours.size());
      for (std::size_t c = 0; c < a.contours.size(); ++c) {
        const auto& p = a.contours[c].points;
        const auto& q = b.contours[c].points;
        REQUIRE(p.size() == q.size());
        bool same = true, reversed = true;
        for (std::size_t k = 0; k < p.size(); ++k) {
          const Point2& f = q[k];
          const Point2& g = q[(q.size() - k) % q.size()];
          same = same && same_bits(p[k].x, f.x) && same_bits(p[k].y, f.y);
          reversed = reversed && same_bits(p[k].x, g.x) && same_bits(p[k].y, g.y);
        }
        CHECK(same || reversed);
      }
    }
    const auto v = strata::io::validate(doc.stack, &doc.source);
    CHECK(v.warnings.empty());
    for (const auto& section : v.nesting)
      for (const ContourNesting& n : section) CHECK_EQ(n.orientation, n.hole() ? +1 : -1);
    // Writing what was read gives the same bytes.
    std::ostringstream again;
    strata::io::write_cnt(again, back);
    CHECK_EQ(again.str(), out.str());
  }
  CHECK_EQ(written, 300);
}

STRATA_TEST(writer_rejects_an_invalid_stack) {
  ContourStack stack;
  stack.sections.resize(1);
  stack.sections[0].contours.push_back({{{0, 0}, {4, 4}, {4, 0}, {0, 4}}});
  std::ostringstream out;
  CHECK_THROWS(strata::io::write_cnt(out, stack));
}

STRATA_TEST(info_summarizes_the_nested_example) {
  const std::string cmd =
      std::string(STRATA_CLI_PATH) + " info --json '" + data("nested.cnt") + "'";
  std::FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  std::string out;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int status = pclose(p);
  CHECK(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  const std::string want =
      "{\"file\": \"" + data("nested.cnt") +
      "\", \"sections\": 3, \"contours\": 6, \"outer\": 3, \"holes\": 2, \"islands\": 1, "
      "\"max_depth\": 3, \"points\": 23, \"z_range\": [0, 5], \"spacing\": {\"min\": 2.5, "
      "\"max\": 2.5, \"mean\": 2.5}, \"bounds\": {\"x\": [0, 210], \"y\": [0, 100], \"z\": [0, 5]}, "
      "\"warnings\": [], \"per_section\": [{\"z\": 0, \"contours\": 4, \"holes\": 2, \"points\": 16}, "
      "{\"z\": 2.5, \"contours\": 0, \"holes\": 0, \"points\": 0}, {\"z\": 5, \"contours\": 2, "
      "\"holes\": 0, \"points\": 7}]}\n";
  CHECK_EQ(out, want);
}

STRATA_TEST_MAIN()
