#include "apps/in_process_cli.hpp"

#include <sstream>

#include "apps/cli.hpp"

namespace wmr::test {

CliResult cli(std::vector<std::string> args) {
  args.insert(args.begin(), "wmr");
  std::vector<const char*> argv;
  argv.reserve(args.size());
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int code = run_cli(static_cast<int>(argv.size()), argv.data(), out, err);
  return {code, out.str(), err.str()};
}

}  // namespace wmr::test
