// Runs the built strata command (STRATA_CLI_PATH) for the end-to-end tests.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace strata::test {

struct CliRun {
  int status = -1;     ///< exit status, -1 if it did not exit normally
  std::string output;  ///< stdout and stderr together
};

/// `strata ARGS` through the shell, with stderr merged into stdout.
inline CliRun run_cli(const std::string& args) {
  CliRun r;
  std::FILE* p = popen((std::string(STRATA_CLI_PATH) + " " + args + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int raw = pclose(p);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

}  // namespace strata::test
