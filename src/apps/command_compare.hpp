#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "apps/command_args.hpp"
#include "core/stop.hpp"

namespace wmr {

/// `wmr compare`: every named controller on the scenario's plants, with compare.csv,
/// compare.md and the plots. Returns the exit code.
int command_compare(const CommonArgs& args, const std::vector<std::string>& controller_names,
                    std::ostream& out, std::ostream& err, const StopToken& stop);

}  // namespace wmr
