// The strata command: `strata COMMAND ...`. Commands live in io/cli/*.cpp.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "strata/version.h"

namespace strata::cli {
std::vector<CommandEntry>& commands() {
  static std::vector<CommandEntry> list;
  return list;
}
}  // namespace strata::cli

namespace {
void print_usage(std::FILE* out) {
  std::fprintf(out,
               "strata %s: 3D reconstruction from parallel cross-section contours\n"
               "(Boissonnat & Geiger 1992)\n\n"
               "usage: strata COMMAND [options]     strata COMMAND --help for its options\n\n"
               "commands:\n",
               STRATA_VERSION_STRING);
  auto list = strata::cli::commands();
  std::sort(list.begin(), list.end(),
            [](const auto& a, const auto& b) { return std::strcmp(a.name, b.name) < 0; });
  for (const auto& c : list) std::fprintf(out, "  %-12s %s\n", c.name, c.summary);
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    print_usage(stderr);
    return strata::cli::kExitInvalid;
  }
  const std::string first = argv[1];
  if (first == "--help" || first == "-h" || first == "help") {
    print_usage(stdout);
    return strata::cli::kExitOk;
  }
  if (first == "--version") {
    std::printf("strata %s\n", STRATA_VERSION_STRING);
    return strata::cli::kExitOk;
  }
  for (const auto& c : strata::cli::commands()) {
    if (first == c.name) {
      try {
        return c.run(std::vector<std::string>(argv + 2, argv + argc));
      } catch (const std::exception& e) {
        std::fprintf(stderr, "strata %s: internal error: %s\n", c.name, e.what());
        return strata::cli::kExitFailure;
      }
    }
  }
  std::fprintf(stderr, "strata: unknown command '%s' (try strata --help)\n", first.c_str());
  return strata::cli::kExitInvalid;
}
