#pragma once

#include <iosfwd>

#include "apps/command_args.hpp"
#include "core/stop.hpp"

namespace wmr {

/// `wmr run`: the scenario on its plants, into a staged output folder (logs, summary, plots,
/// frames), then the console summary. Returns the exit code.
int command_run(const CommonArgs& args, std::ostream& out, std::ostream& err,
                const StopToken& stop);

/// `wmr validate`: loads the scenario and makes the checks `wmr run` makes before any work.
int command_validate(const CommonArgs& args, std::ostream& out, std::ostream& err,
                     const StopToken& stop);

}  // namespace wmr
