#pragma once

#include <iosfwd>
#include <string>

#include "apps/command_args.hpp"
#include "core/stop.hpp"
#include "experiment/sweep.hpp"

namespace wmr {

/// `wmr sweep`: the scenario over the product of the swept values (or one shard of it), each
/// run in its own folder, with sweep.csv, sweep.md and the plots. Returns the exit code.
int command_sweep(const CommonArgs& args, SweepOptions options, const std::string& shard,
                  std::ostream& out, std::ostream& err, const StopToken& stop);

}  // namespace wmr
