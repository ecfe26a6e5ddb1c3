// The strata command end to end: every bundled example reconstructs and `strata check`
// passes on what it wrote; bad input exits with status 2 and a located message; the
// report JSON has the documented keys.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "check.hpp"
#include "cli_run.hpp"

namespace fs = std::filesystem;

namespace {

using Run = strata::test::CliRun;
Run run(const std::string& args) { return strata::test::run_cli(args); }

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path scratch() {
  const fs::path dir = fs::temp_directory_path() / ("strata_cli_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

}  // namespace

STRATA_TEST(every_example_reconstructs_and_checks) {
  const fs::path out = scratch();
  int examples = 0;
  for (const auto& e : fs::directory_iterator(STRATA_EXAMPLES_DIR)) {
    if (e.path().extension() != ".cnt") continue;
    ++examples;
    const fs::path mesh = out / (e.path().stem().string() + ".ply");
    const fs::path report = out / (e.path().stem().string() + ".json");
    const Run r = run("reconstruct " + e.path().string() + " -o " + mesh.string() + " --report " +
                      report.string() + " --quiet");
    CHECK_EQ(r.status, 0);
    CHECK(r.output.find("surface") != std::string::npos);  // the Figure 17 table
    const Run c = run("check " + mesh.string());
    CHECK_EQ(c.status, 0);
    CHECK(c.output.find("\"closed\": true") != std::string::npos);
    const std::string json = slurp(report);
    for (const char* key : {"\"sections\"", "\"contours\"", "\"points\"", "\"added_points\"",
                            "\"tets\"", "\"surface_triangles\"", "\"seconds\"", "\"checks\"",
                            "\"volume\"", "\"area\""})
      CHECK(json.find(key) != std::string::npos);
  }
  CHECK(examples >= 3);
  fs::remove_all(out);
}

STRATA_TEST(bad_input_exits_2_with_location) {
  const fs::path out = scratch();
  const Run missing = run("reconstruct /nonexistent/x.cnt -o " + (out / "x.obj").string());
  CHECK_EQ(missing.status, 2);
  CHECK(missing.output.find("/nonexistent/x.cnt") != std::string::npos);
  const std::string bad = std::string(STRATA_TEST_DATA_DIR) + "/bad/contours_cross.cnt";
  const Run crossing = run("reconstruct " + bad + " -o " + (out / "x.obj").string());
  CHECK_EQ(crossing.status, 2);
  CHECK(crossing.output.find("contours_cross.cnt:") != std::string::npos);
  CHECK(!fs::exists(out / "x.obj"));
  const Run usage = run("reconstruct");
  CHECK_EQ(usage.status, 2);
  const Run unknown_format = run("reconstruct " + std::string(STRATA_EXAMPLES_DIR) +
                                 "/torus.cnt -o " + (out / "x.xyz").string());
  CHECK_EQ(unknown_format.status, 2);
  fs::remove_all(out);
}

STRATA_TEST_MAIN()
