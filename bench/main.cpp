// strata-bench: timing harness. Each subcommand lives in its own bench_*.cpp.
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#include <sys/resource.h>
#endif

#include "bench.hpp"

namespace strata::bench {

std::vector<CommandEntry>& commands() {
  static std::vector<CommandEntry> list;
  return list;
}

Command::Command(const char* name, const char* summary, CommandFn run) {
  commands().push_back({name, summary, run});
}

std::string machine_json() {
  std::string compiler =
#if defined(__clang__)
      "clang " __clang_version__;
#elif defined(__GNUC__)
      "gcc " __VERSION__;
#else
      "unknown";
#endif
#ifdef NDEBUG
  const char* build = "Release";
#else
  const char* build = "Debug";
#endif
  return std::string("{\"cores\": ") + std::to_string(std::thread::hardware_concurrency()) +
         ", \"compiler\": \"" + compiler + "\", \"build\": \"" + build + "\"}";
}

double minor_page_faults() {
#if defined(__unix__) || defined(__APPLE__)
  rusage u{};
  if (getrusage(RUSAGE_SELF, &u) == 0) return double(u.ru_minflt);
#endif
  return -1;
}

}  // namespace strata::bench

int main(int argc, char** argv) {
  using strata::bench::commands;
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    std::printf("usage: strata-bench COMMAND [options]   (each command takes --json)\n\ncommands:\n");
    for (const auto& c : commands()) std::printf("  %-12s %s\n", c.name, c.summary);
    return argc < 2 ? 2 : 0;
  }
  for (const auto& c : commands()) {
    if (std::strcmp(c.name, argv[1]) == 0) {
      std::vector<std::string> args(argv + 2, argv + argc);
      return c.run(args);
    }
  }
  std::fprintf(stderr, "strata-bench: unknown command '%s' (try --help)\n", argv[1]);
  return 2;
}
