// `strata info` and `strata convert` on the real RT Structure Sets of tests/data/rtstruct:
// the counts agree with the inventory in tests/data/rtstruct/README.md (read with an
// independent DICOM toolkit).
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "check.hpp"
#include "cli_run.hpp"

namespace {

using Run = strata::test::CliRun;
Run run(const std::string& args) { return strata::test::run_cli(args); }

const std::string kData = std::string(STRATA_TEST_DATA_DIR) + "/rtstruct/";

}  // namespace

STRATA_TEST(info_lists_the_inventory) {
  const Run r = run("info " + kData + "dicompyler_rtss.dcm --json");
  CHECK_EQ(r.status, 0);
  CHECK(r.output.find("\"name\": \"BODY\", \"closed_planar_contours\": 141, \"other_contours\": 0, "
                   "\"points\": 51846, \"planes\": 98") != std::string::npos);
  CHECK(r.output.find("\"name\": \"Lt Lung\", \"closed_planar_contours\": 165, \"other_contours\": 0, "
                   "\"points\": 19956, \"planes\": 80") != std::string::npos);
  CHECK(r.output.find("\"name\": \"Areola\", \"closed_planar_contours\": 0") != std::string::npos);
  const Run p = run("info " + kData + "pydicom_rtstruct.dcm --json");
  CHECK_EQ(p.status, 0);
  CHECK(p.output.find("\"name\": \"patient\", \"closed_planar_contours\": 3, \"other_contours\": 0, "
                   "\"points\": 17, \"planes\": 3") != std::string::npos);
  CHECK(p.output.find("\"name\": \"Isocenter 1\", \"closed_planar_contours\": 0, \"other_contours\": 1")
        != std::string::npos);
}

STRATA_TEST(convert_writes_a_valid_cnt) {
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / ("strata_convert_" + std::to_string(getpid()) + ".cnt");
  const Run c = run("convert " + kData + "pydicom_rtstruct.dcm " + out.string() + " --roi patient");
  CHECK_EQ(c.status, 0);
  const Run i = run("info " + out.string() + " --json");
  CHECK_EQ(i.status, 0);
  CHECK(i.output.find("\"sections\": 3") != std::string::npos);
  const Run ambiguous = run("convert " + kData + "dicompyler_rtss.dcm " + out.string());
  CHECK_EQ(ambiguous.status, 2);
  CHECK(ambiguous.output.find("--roi") != std::string::npos);
  const Run missing = run("convert " + kData + "pydicom_rtstruct.dcm " + out.string() + " --roi nope");
  CHECK_EQ(missing.status, 2);
  std::filesystem::remove(out);
}

STRATA_TEST_MAIN()
