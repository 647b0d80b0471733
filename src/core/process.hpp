#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/stop.hpp"

namespace wmr {

/// The full path of an executable on PATH, if there is one.
std::optional<std::filesystem::path> find_program(std::string_view name);

/// Runs `argv` (argv[0] looked up on PATH) in `working_dir`, with its output and errors in
/// `log_file`, and waits. Returns its exit status, or -1 if it could not start or was killed
/// by a signal. When `stop` asks to stop (checked whenever a signal interrupts the wait), the
/// program is sent SIGTERM and waited for; the caller then finds `stop` raised.
int run_program(const std::vector<std::string>& argv, const std::filesystem::path& working_dir,
                const std::filesystem::path& log_file, const StopToken& stop = {});

}  // namespace wmr
