#pragma once

#include <string>
#include <vector>

namespace wmr::test {

/// What `wmr <args>` did when run in this process (apps/cli.hpp's run_cli).
struct CliResult {
  int code = 0;
  std::string out;
  std::string err;
};

/// Runs the command line on `args` (without the program's name) in this process.
CliResult cli(std::vector<std::string> args);

}  // namespace wmr::test
