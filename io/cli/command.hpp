// Subcommands of the strata program register themselves here: one file io/cli/NAME.cpp
// each. A command returns the process exit status: 0 success, 2 invalid input or usage,
// 1 internal failure.
#pragma once

#include <string>
#include <vector>

namespace strata::cli {

using CommandFn = int (*)(const std::vector<std::string>& args);

struct CommandEntry {
  const char* name;
  const char* summary;  // one line, shown by `strata --help`
  CommandFn run;
};

std::vector<CommandEntry>& commands();

struct Command {
  Command(const char* name, const char* summary, CommandFn run) {
    commands().push_back({name, summary, run});
  }
};

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitInvalid = 2;

}  // namespace strata::cli
