// strata-bench subcommands register themselves here: one file bench_NAME.cpp per command.
//
//   static const strata::bench::Command kCommand{"predicates", "ns per call of each predicate",
//                                                &run_predicates};
#pragma once

#include <string>
#include <vector>

namespace strata::bench {

using CommandFn = int (*)(const std::vector<std::string>& args);

struct Command {
  Command(const char* name, const char* summary, CommandFn run);
};

struct CommandEntry {
  const char* name;
  const char* summary;
  CommandFn run;
};
std::vector<CommandEntry>& commands();

/// A one-line description of this machine and build, for every report.
std::string machine_json();

/// Minor page faults of this process so far (first touches of fresh memory), or -1 where
/// the system does not say (getrusage is POSIX).
double minor_page_faults();

}  // namespace strata::bench
