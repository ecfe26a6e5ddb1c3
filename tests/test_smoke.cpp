// The command answers --version with the version defined in CMakeLists.txt.
#include <cstdio>
#include <string>

#include "check.hpp"
#include "strata/io/version.hpp"

STRATA_TEST(version_matches_cli) {
  std::string cmd = std::string(STRATA_CLI_PATH) + " --version";
  std::FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  char buf[128] = {0};
  const bool got = std::fgets(buf, sizeof buf, p) != nullptr;
  const int status = pclose(p);
  CHECK(got);
  CHECK_EQ(status, 0);
  CHECK_EQ(std::string(buf), std::string("strata ") + strata::version() + "\n");
}

STRATA_TEST_MAIN()
