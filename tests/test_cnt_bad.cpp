// Every file of tests/data/bad/ is rejected with its exact, located message: by the
// library (InputError and its fields) and by `strata info` (exit status 2, the message on
// stderr, nothing on stdout). Every file there must have an entry below, and every entry a
// file, so a new bad input cannot go untested.
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "check.hpp"
#include "strata/io/cnt.hpp"
#include "strata/io/input_error.hpp"
#include "strata/io/validate.hpp"

namespace {

using strata::io::InputError;
using strata::io::InputLocation;
constexpr std::size_t kNone = InputLocation::kNone;

struct Expected {
  const char* file;
  std::size_t line, section, contour;
  const char* message;
};

// Checked by hand once against the files (coordinates, lines and indices).
const Expected kExpected[] = {
    {"binary_garbage.cnt", 1, kNone, kNone,
     "expected 's' and the number of sections, found '\\x00\\x01\\xfe'"},
    {"contour_unclosed.cnt", 6, 0, 0,
     "unexpected end of file in the contour opened at line 3 (missing '}')"},
    {"contours_cross.cnt", 3, 0, 0,
     "segment 2 from vertex 2 (4, 4) to vertex 3 (0, 4) crosses contour 1, segment 3 from vertex 3 (2, 6) to vertex 0 (2, 2) (line 8)"},
    {"contours_overlap_edges.cnt", 3, 0, 0,
     "segment 1 from vertex 1 (4, 0) to vertex 2 (4, 4) touches contour 1, segment 0 from vertex 0 (4, 1) to vertex 1 (6, 1) (line 5)"},
    {"contours_share_vertex.cnt", 3, 0, 0,
     "segment 2 from vertex 2 (4, 4) to vertex 3 (0, 4) touches contour 1, segment 0 from vertex 0 (4, 4) to vertex 1 (6, 5) (line 5)"},
    {"contours_touch_vertex_on_edge.cnt", 3, 0, 0,
     "segment 1 from vertex 1 (4, 0) to vertex 2 (4, 4) touches contour 1, segment 0 from vertex 0 (4, 2) to vertex 1 (6, 1) (line 5)"},
    {"coordinate_hex.cnt", 3, 0, 0, "expected a number or '}', found '0x10'"},
    {"coordinate_missing_y.cnt", 7, 0, 0, "the contour ends after an x without its y"},
    {"coordinate_nan.cnt", 5, 0, 0, "'nan' is not a finite number"},
    {"coordinate_not_a_number.cnt", 5, 0, 0, "expected a number (y), found 'x'"},
    {"coordinate_overflow.cnt", 5, 0, 0, "'1e999' is out of the range of double"},
    {"coordinate_too_small.cnt", 5, 0, 0,
     "coordinate 1e-300 of vertex 1 is outside the range of exact predicates (0 or 2^-150 <= |c| < 2^150)"},
    {"empty.cnt", 1, kNone, kNone, "expected 's' and the number of sections, found end of file"},
    {"extra_section.cnt", 4, kNone, kNone,
     "extra text after the last of the 1 announced sections: 'v'"},
    {"hole_touches_outer.cnt", 3, 0, 0,
     "segment 0 from vertex 0 (0, 0) to vertex 1 (10, 0) touches contour 1, segment 0 from vertex 0 (2, 2) to vertex 1 (5, 0) (line 5)"},
    {"missing_z.cnt", 2, 0, kNone, "expected 'z' after the number of vertices, found '0'"},
    {"no_header.cnt", 1, kNone, kNone, "expected 's' and the number of sections, found 'v'"},
    {"repeats_leave_two.cnt", 3, 0, 0, "the contour has fewer than 3 distinct vertices (2)"},
    {"section_count_absurd.cnt", 1, kNone, kNone,
     "99999999999999999999 sections announced, but the remaining 9 bytes can hold at most 1"},
    {"section_count_negative.cnt", 1, kNone, kNone,
     "expected the number of sections after 's', found '-2'"},
    {"section_count_not_a_number.cnt", 1, kNone, kNone,
     "expected the number of sections after 's', found 'x'"},
    {"self_crossing.cnt", 4, 0, 0,
     "the contour is not simple: segment 0 from vertex 0 (0, 0) to vertex 1 (4, 4) crosses segment 2 from vertex 2 (4, 0) to vertex 3 (0, 4) (line 6)"},
    {"self_touching_edge.cnt", 4, 0, 0,
     "the contour is not simple: segment 0 from vertex 0 (0, 0) to vertex 1 (4, 0) touches segment 3 from vertex 3 (2, 0) to vertex 4 (0, 4) (line 7)"},
    {"self_touching_vertex.cnt", 4, 0, 0,
     "the contour is not simple: segment 0 from vertex 0 (0, 0) to vertex 1 (2, 2) touches segment 4 from vertex 4 (2, 2) to vertex 5 (0, 4) (line 8)"},
    {"spike.cnt", 4, 0, 0,
     "the contour is not simple: segment 0 from vertex 0 (0, 0) to vertex 1 (4, 0) touches segment 2 from vertex 2 (2, 0) to vertex 3 (2, 3) (line 6)"},
    {"stray_token.cnt", 4, 0, kNone,
     "expected '{' (a contour) or 'v' (the next section), found '7'"},
    {"truncated_sections.cnt", 5, kNone, kNone,
     "unexpected end of file: 2 of the 3 announced sections read"},
    {"two_distinct_vertices.cnt", 3, 0, 0, "the contour has fewer than 3 distinct vertices (2)"},
    {"two_vertices.cnt", 3, 0, 0, "the contour has fewer than 3 distinct vertices (2)"},
    {"vertex_count_absurd.cnt", 2, 0, kNone,
     "1000000000 vertices announced, but the remaining 21 bytes can hold at most 5"},
    {"vertex_count_mismatch.cnt", 2, 0, kNone,
     "the section header announces 4 vertices, its contours hold 3"},
    {"z_decreasing.cnt", 6, 2, kNone,
     "z = 1.25 is not above the previous section's z = 2.5 (z must increase strictly)"},
    {"z_infinite.cnt", 2, 0, kNone, "'-inf' is not a finite number"},
    {"z_not_a_number.cnt", 2, 0, kNone, "expected the section's z, found 'abc'"},
    {"z_out_of_range.cnt", 2, 0, kNone,
     "z = 1e+200 is outside the range of exact predicates (0 or 2^-150 <= |c| < 2^150)"},
    {"z_repeated.cnt", 4, 1, kNone,
     "z = 1 is not above the previous section's z = 1 (z must increase strictly)"},
    {"zero_area.cnt", 3, 0, 0, "the contour has zero area: its 4 vertices are collinear"},
};

std::string bad_path(const std::string& name) {
  return std::string(STRATA_TEST_DATA_DIR) + "/bad/" + name;
}

std::string expected_what(const Expected& e) {
  InputLocation where;
  where.file = bad_path(e.file);
  where.line = e.line;
  where.section = e.section;
  where.contour = e.contour;
  return strata::io::format_located(where, e.message);
}

struct Run {
  int status = -1;
  std::string output;
};

// Runs a command line; stdout and stderr are captured separately.
Run run(const std::string& command, std::string* stderr_text) {
  const std::string err_file =
      (std::filesystem::temp_directory_path() / "strata_test_cnt_bad_stderr.txt").string();
  Run r;
  std::FILE* p = popen((command + " 2>" + err_file).c_str(), "r");
  if (p == nullptr) return r;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int status = pclose(p);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (stderr_text != nullptr) {
    stderr_text->clear();
    if (std::FILE* f = std::fopen(err_file.c_str(), "rb")) {
      while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) stderr_text->append(buf, n);
      std::fclose(f);
    }
  }
  std::remove(err_file.c_str());
  return r;
}

}  // namespace

STRATA_TEST(every_bad_file_has_an_expectation) {
  std::vector<std::string> files;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(STRATA_TEST_DATA_DIR) + "/bad"))
    files.push_back(entry.path().filename().string());
  std::vector<std::string> listed;
  for (const Expected& e : kExpected) listed.push_back(e.file);
  std::sort(files.begin(), files.end());
  std::sort(listed.begin(), listed.end());
  CHECK(std::adjacent_find(listed.begin(), listed.end()) == listed.end());
  for (const auto& f : files)
    if (!std::binary_search(listed.begin(), listed.end(), f)) CHECK_EQ(f, std::string("(listed)"));
  for (const auto& f : listed)
    if (!std::binary_search(files.begin(), files.end(), f)) CHECK_EQ(f, std::string("(a file)"));
}

STRATA_TEST(library_rejects_each_bad_file_with_its_location) {
  for (const Expected& e : kExpected) {
    bool threw = false;
    try {
      (void)strata::io::load_cnt(bad_path(e.file));
    } catch (const InputError& error) {
      threw = true;
      CHECK_EQ(std::string(error.what()), expected_what(e));
      CHECK_EQ(error.message(), std::string(e.message));
      CHECK_EQ(error.file(), bad_path(e.file));
      CHECK_EQ(error.line(), e.line);
      CHECK_EQ(error.section(), e.section);
      CHECK_EQ(error.contour(), e.contour);
    }
    if (!threw) CHECK_EQ(std::string(e.file), std::string("(should have thrown)"));
  }
}

STRATA_TEST(strata_info_exits_2_with_the_message) {
  for (const Expected& e : kExpected) {
    std::string err;
    const Run r = run(std::string(STRATA_CLI_PATH) + " info '" + bad_path(e.file) + "'", &err);
    CHECK_EQ(r.status, 2);
    CHECK_EQ(r.output, std::string());
    CHECK_EQ(err, "strata info: " + expected_what(e) + "\n");
  }
}

STRATA_TEST(missing_file_is_an_input_error) {
  const std::string path = bad_path("no/such/file.cnt");
  bool threw = false;
  try {
    (void)strata::io::read_cnt(path);
  } catch (const InputError& error) {
    threw = true;
    CHECK_EQ(std::string(error.what()), path + ": cannot open the file");
    CHECK_EQ(error.line(), std::size_t{0});
  }
  CHECK(threw);
  std::string err;
  const Run r = run(std::string(STRATA_CLI_PATH) + " info '" + path + "'", &err);
  CHECK_EQ(r.status, 2);
  CHECK_EQ(err, "strata info: " + path + ": cannot open the file\n");
}

STRATA_TEST(usage_errors_exit_2) {
  std::string err;
  CHECK_EQ(run(std::string(STRATA_CLI_PATH) + " info", &err).status, 2);
  CHECK(err.find("usage: strata info") != std::string::npos);
  CHECK_EQ(run(std::string(STRATA_CLI_PATH) + " info --frobnicate x.cnt", &err).status, 2);
  CHECK(err.find("unknown option '--frobnicate'") != std::string::npos);
  const Run help = run(std::string(STRATA_CLI_PATH) + " info --help", &err);
  CHECK_EQ(help.status, 0);
  CHECK(help.output.find("usage: strata info IN.cnt [--json]") == 0);
}

STRATA_TEST_MAIN()
