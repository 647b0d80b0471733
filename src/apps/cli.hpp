#pragma once

#include <iosfwd>

#include "core/stop.hpp"

namespace wmr {

/// Exit codes of the wmr command.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;  // an internal fault, or a run that stopped early on a fault
inline constexpr int kExitBadInput = 2;  // a bad scenario, file or argument

/// The wmr command line: `wmr run|sweep|compare|validate ...`. Writes results to `out`,
/// messages to `err`, and returns the exit code; stops (exit 128 + signal, nothing committed)
/// when `stop` is raised. `main` only forwards to this, so tests can call it.
int run_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err,
            const StopToken& stop = {});

}  // namespace wmr
