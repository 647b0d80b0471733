#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/stop.hpp"
#include "core/text.hpp"
#include "scenario/scenario.hpp"

namespace wmr {

/// Splits `KEY=VALUE`. Throws InputError on a missing '=' or an empty key.
Override parse_override(std::string_view assignment);

/// Reads, overrides and validates a scenario file. Throws InputError with a message of the
/// form `file:line:col: key: problem`.
Scenario load_scenario(const std::filesystem::path& file,
                       const std::vector<Override>& overrides = {}, const StopToken& stop = {});

/// The same for YAML text already in memory. `display_name` names it in messages and gives
/// the default scenario name; relative paths in it resolve from `base_dir`.
Scenario parse_scenario(std::string_view yaml_text, const std::string& display_name,
                        const std::filesystem::path& base_dir,
                        const std::vector<Override>& overrides = {}, const StopToken& stop = {});

}  // namespace wmr
